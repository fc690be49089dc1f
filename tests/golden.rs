//! Golden-image test: renders every scene of `tests/golden/scenes.rs` with the CPU backend
//! and compares it with its frozen PNG under `tests/golden/expected/`.
//!
//! On a mismatch the actual render and a diff image are written beside the expected one
//! (`NAME.actual.png`, `NAME.diff.png`) and the first differing pixels are printed.
//! `scripts/bless-golden NAME` re-freezes one scene on purpose; nothing regenerates them all.

#[path = "golden/scenes.rs"]
mod scenes;

use image::RgbaImage;
use kinetica::render::{CpuRenderer, compare};
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/expected")
}

fn render(build: fn() -> kinetica::Stage) -> RgbaImage {
    let stage = build();
    CpuRenderer::new().render(&stage.render_list()).expect("scene renders")
}

#[test]
fn golden_scenes_match() {
    let bless = std::env::var("KINETICA_BLESS").ok();
    let mut failures = Vec::new();
    for scene in scenes::SCENES {
        let actual = render(scene.build);
        let expected_path = dir().join(format!("{}.png", scene.name));
        if bless.as_deref() == Some(scene.name) {
            actual.save(&expected_path).expect("write expected image");
            eprintln!("blessed {}", expected_path.display());
            continue;
        }
        let Ok(expected) = image::open(&expected_path) else {
            failures.push(format!(
                "{}: no expected image at {}",
                scene.name,
                expected_path.display()
            ));
            actual.save(dir().join(format!("{}.actual.png", scene.name))).ok();
            continue;
        };
        let result = compare(&expected.to_rgba8(), &actual, scene.tolerance);
        if !result.passed {
            actual.save(dir().join(format!("{}.actual.png", scene.name))).ok();
            if let Some(diff) = &result.diff {
                diff.save(dir().join(format!("{}.diff.png", scene.name))).ok();
            }
            failures.push(format!("{} (tolerance {:?}): {result}", scene.name, scene.tolerance));
        }
    }
    assert!(failures.is_empty(), "golden mismatches:\n{}", failures.join("\n"));
}

#[test]
fn every_scene_has_a_unique_name_and_a_readme_entry() {
    let readme = std::fs::read_to_string(dir().join("../README.md")).expect("golden README");
    let mut names: Vec<_> = scenes::SCENES.iter().map(|s| s.name).collect();
    for n in &names {
        assert!(readme.contains(&format!("`{n}`")), "README lists no `{n}`");
    }
    names.sort();
    names.dedup();
    assert_eq!(names.len(), scenes::SCENES.len());
}
