//! Golden images: every catalog demo rendered by the CPU backend at a stated frame, with a
//! fixed seed and (for interactive demos) an input script, compared with its frozen PNG in
//! `tests/golden/`. The table and what each image must show are in `tests/golden/README.md`.
//!
//! On a mismatch `ID.actual.png` and `ID.diff.png` are written beside the expected image.
//! `scripts/bless-demo ID` (or `KINETICA_BLESS_DEMO=ID cargo test -p kinetica-demos --test
//! golden`) re-freezes ONE demo on purpose; nothing regenerates them all.

use kinetica_core::stage::InputScript;
use kinetica_demos::{catalog, find};
use kinetica_render::{CpuRenderer, Tolerance, compare};
use std::path::PathBuf;

/// One golden case.
struct Golden {
    id: &'static str,
    seed: u64,
    /// Frames advanced before the render (0 = the initial state).
    frames: u64,
    /// Input script in the stage's format; empty for none.
    script: &'static str,
    tolerance: Tolerance,
}

/// Anti-aliased edges may move by a level or two between tiny-skia builds; nothing else may.
const AA: Tolerance = Tolerance::new(2, 0);

const GOLDENS: &[Golden] = &[
    Golden {
        id: "ch02-reparenting",
        seed: 1,
        frames: 3,
        script: "2 move 60 60\n2 down 60 60\n2 up 60 60\n",
        tolerance: AA,
    },
    Golden {
        id: "ch02-key-codes",
        seed: 1,
        frames: 4,
        script: "1 keydown 38\n2 keydown 37\n3 keydown 37\n4 keydown 65 97\n",
        tolerance: AA,
    },
    Golden {
        id: "ch03-rotate-to-mouse",
        seed: 1,
        frames: 2,
        script: "1 move 400 325\n",
        tolerance: AA,
    },
    Golden {
        id: "ch04-drawing-curves",
        seed: 1,
        frames: 1,
        script: "1 move 200 0\n",
        tolerance: AA,
    },
    Golden { id: "ch04-gradient-fill-radial", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch05-velocity1", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden {
        id: "ch05-ship-sim",
        seed: 1,
        frames: 30,
        script: "1 keydown 39\n10 keyup 39\n11 keydown 38\n",
        tolerance: AA,
    },
    Golden { id: "ch06-fountain", seed: 3, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch06-bouncing", seed: 7, frames: 60, script: "", tolerance: AA },
    Golden {
        id: "ch07-throwing",
        seed: 2,
        frames: 12,
        script: "1 move 275 200\n1 down 275 200\n2 move 295 190\n3 move 315 180\n4 up 315 180\n",
        tolerance: AA,
    },
    Golden { id: "ch08-chain", seed: 1, frames: 60, script: "1 move 300 60\n", tolerance: AA },
    Golden {
        id: "ch09-point-hit-test-shape",
        seed: 1,
        frames: 2,
        script: "1 move 280 205\n",
        tolerance: AA,
    },
    Golden {
        id: "ch10-angle-bounce-final",
        seed: 1,
        frames: 40,
        script: "1 move 175 200\n",
        tolerance: AA,
    },
    Golden { id: "ch11-multi-billiard2", seed: 4, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch12-node-garden-lines", seed: 5, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch13-real-walk", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch14-play-ball", seed: 1, frames: 45, script: "", tolerance: AA },
    Golden {
        id: "ch15-trees2",
        seed: 6,
        frames: 20,
        script: "1 keydown 38\n1 keydown 32\n10 keyup 32\n",
        tolerance: AA,
    },
    Golden {
        id: "ch16-cube-move-center",
        seed: 1,
        frames: 10,
        script: "1 move 375 250\n1 keydown 39\n2 keydown 39\n3 keydown 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch17-extruded-a-lighting",
        seed: 1,
        frames: 8,
        script: "1 move 375 300\n",
        tolerance: AA,
    },
    Golden { id: "ch18-skew-xy", seed: 1, frames: 1, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch19-time-based", seed: 1, frames: 7, script: "", tolerance: AA },
];

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

#[test]
fn demo_goldens_match() {
    let bless = std::env::var("KINETICA_BLESS_DEMO").ok();
    let mut failures = Vec::new();
    for g in GOLDENS {
        if bless.as_deref().is_some_and(|b| b != g.id) {
            continue;
        }
        let mut demo = find(g.id).expect("golden id in the catalog").create(g.seed).unwrap();
        let script = InputScript::parse(g.script).expect("golden script parses");
        demo.run_script(&script, g.frames);
        assert_eq!(demo.frame(), g.frames);
        assert!(demo.take_errors().is_empty(), "{}: listener errors", g.id);
        let actual = CpuRenderer::new().render(&demo.render_list()).expect("renders");
        let path = dir().join(format!("{}.png", g.id));
        if bless.as_deref() == Some(g.id) {
            actual.save(&path).expect("write golden");
            eprintln!("blessed {}", path.display());
            continue;
        }
        let Ok(expected) = image::open(&path) else {
            actual.save(dir().join(format!("{}.actual.png", g.id))).ok();
            failures.push(format!("{}: no golden at {}", g.id, path.display()));
            continue;
        };
        let result = compare(&expected.to_rgba8(), &actual, g.tolerance);
        if !result.passed {
            actual.save(dir().join(format!("{}.actual.png", g.id))).ok();
            if let Some(diff) = &result.diff {
                diff.save(dir().join(format!("{}.diff.png", g.id))).ok();
            }
            failures.push(format!("{} (tolerance {:?}): {result}", g.id, g.tolerance));
        }
    }
    if let Some(b) = bless {
        assert!(GOLDENS.iter().any(|g| g.id == b), "no golden named {b}");
    }
    assert!(failures.is_empty(), "golden mismatches:\n{}", failures.join("\n"));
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
