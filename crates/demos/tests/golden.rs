//! Golden images: every catalog demo rendered by the CPU backend at a stated frame, with a
//! fixed seed and (for interactive demos) an input script, compared with its frozen PNG in
//! `tests/golden/`. The table and what each image must show are in `tests/golden/README.md`.
//!
//! On a mismatch `ID.actual.png` and `ID.diff.png` are written beside the expected image.
//! `scripts/bless-demo ID` (or `KINETICA_BLESS_DEMO=ID cargo test -p kinetica-demos --test
//! golden`) re-freezes ONE demo on purpose; nothing regenerates them all.

use kinetica_core::stage::InputScript;
use kinetica_demos::{catalog, find};
use kinetica_render::CpuRenderer;
use kinetica_test_support::GoldenDir;
use std::path::PathBuf;

#[path = "golden/table.rs"]
mod table;
use table::GOLDENS;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

#[test]
fn demo_goldens_match() {
    let mut goldens = GoldenDir::new(dir(), "KINETICA_BLESS_DEMO");
    for g in GOLDENS {
        if goldens.skips(g.id) {
            continue;
        }
        let mut demo = find(g.id).expect("golden id in the catalog").create(g.seed).unwrap();
        let script = InputScript::parse(g.script).expect("golden script parses");
        demo.run_script(&script, g.frames);
        assert_eq!(demo.frame(), g.frames);
        assert!(demo.take_errors().is_empty(), "{}: listener errors", g.id);
        let actual = CpuRenderer::new().render(&demo.render_list()).expect("renders");
        goldens.check(g.id, &actual, g.tolerance);
    }
    goldens.finish(GOLDENS.iter().map(|g| g.id));
}

#[test]
fn every_demo_has_one_golden_listed_in_the_readme() {
    let readme = std::fs::read_to_string(dir().join("README.md")).expect("golden README");
    for e in catalog() {
        let n = GOLDENS.iter().filter(|g| g.id == e.info.id).count();
        assert_eq!(n, 1, "{} has {n} goldens", e.info.id);
        assert!(readme.contains(&format!("`{}`", e.info.id)), "README lists no `{}`", e.info.id);
    }
    assert_eq!(GOLDENS.len(), catalog().len());
}
