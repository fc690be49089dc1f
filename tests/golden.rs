//! Golden-image test: renders every scene of `tests/golden/scenes.rs` with the CPU backend
//! and compares it with its frozen PNG under `tests/golden/expected/`.
//!
//! On a mismatch the actual render and a diff image are written beside the expected one
//! (`NAME.actual.png`, `NAME.diff.png`) and the first differing pixels are printed.
//! `scripts/bless-golden NAME` re-freezes one scene on purpose; nothing regenerates them all.

#[path = "golden/scenes.rs"]
mod scenes;

use image::RgbaImage;
use kinetica::render::CpuRenderer;
use kinetica_test_support::GoldenDir;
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
    let mut goldens = GoldenDir::new(dir(), "KINETICA_BLESS");
    for scene in scenes::SCENES {
        goldens.check(scene.name, &render(scene.build), scene.tolerance);
    }
    goldens.finish(scenes::SCENES.iter().map(|s| s.name));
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
