//! CPU/GPU parity for the demos: every demo golden case (the table in `golden/table.rs`, the
//! same id, seed, frames and input script as the CPU golden test) is drawn by the GPU backend
//! on this machine's adapter and compared with the CPU backend's render of the same state.
//!
//! The two tolerances of the root package's `tests/gpu_parity.rs`, both must hold:
//! - `interior`: at most 3 levels per channel except on a budget of anti-aliased edge
//!   pixels. Both backends compute fills, gradients and colour transforms with the same
//!   arithmetic, so a wrong colour, ramp or colour transform shows over whole areas.
//! - `shape`: at most [`PARITY_SHAPE_CHANNEL`](kinetica_render::compare::PARITY_SHAPE_CHANNEL) levels (how far 4× MSAA's coverage steps can differ
//!   from tiny-skia's analytic coverage on a full-contrast edge) except a small budget; a
//!   missing stroke, cap or wrong fill rule changes whole pixels by more and fails.
//!
//! Budgets are per demo: the counts measured on llvmpipe/lavapipe (in the comments) plus
//! about 25%. `KINETICA_PARITY_SAVE=1` writes every pair of images to the target's tmp
//! directory (always written for a failing demo).
//!
//! Without an adapter the test fails loudly; set `KINETICA_SKIP_GPU=1` to skip on purpose.

// The table's tolerances are for CPU-versus-frozen-image checks; parity states its own.
#[allow(dead_code)]
#[path = "golden/table.rs"]
mod table;

use kinetica_core::stage::InputScript;
use kinetica_demos::find;
use kinetica_render::{CpuRenderer, GpuRenderer, parity};
use std::path::PathBuf;
use table::GOLDENS;

/// (interior budget, shape budget) in pixels per demo: the counts measured on llvmpipe
/// (LLVM 15.0.6, Vulkan, Mesa 22.3.6) on 2026-12-13, in the comments, plus about 25%
/// (interior rounded up to tens; shape at least 4, as a driver update may move a few edge
/// pixels). Every interior outlier seen is an anti-aliased edge; gradients (ch04, ch17) and
/// colour transforms agree within 3 levels inside shapes. ch04-gradient-fill-radial's 100 are
/// the column x = 0, where the border's hairline lies on the stage edge: the CPU darkens the
/// column by half, the GPU draws that hairline outside the stage (64 levels).
fn budgets(id: &str) -> (usize, usize) {
    match id {
        "ch02-reparenting" => (250, 8),          // 200, 6
        "ch02-key-codes" => (250, 5),            // 194, 4
        "ch03-rotate-to-mouse" => (710, 4),      // 565, 0
        "ch03-rotate-to-mouse-atan" => (690, 7), // 552, 5 (2026-12-17, lavapipe)
        // Chapter 3's waves, circles and distances, measured 2026-12-17 on llvmpipe.
        "ch03-bobbing" => (260, 9),              // 204, 7
        "ch03-bobbing-params" => (250, 5),       // 195, 4
        "ch03-wave1" => (260, 14),               // 206, 11
        "ch03-pulse" => (350, 5),                // 278, 4
        "ch03-pulse-other-props" => (250, 4),    // 194, 0
        "ch03-random" => (260, 14),              // 203, 11
        "ch03-random-other-props" => (340, 7),   // 268, 5
        "ch03-wave2" => (2140, 29),              // 1709, 23 (540 px of 1-px line)
        "ch03-circle" => (250, 13),              // 199, 10
        "ch03-circle-summary" => (250, 19),      // 199, 15
        "ch03-oval" => (250, 9),                 // 199, 7
        "ch03-oval-summary" => (270, 12),        // 212, 9
        "ch03-distance" => (10, 4),              // 4, 0
        "ch03-mouse-distance" => (280, 4),       // 223, 0
        "ch04-drawing-curves" => (610, 28),      // 484, 22
        "ch04-gradient-fill-radial" => (130, 4), // 100, 0
        // Bitmaps, pictures and filtered layers: 0, 0 each (2026-12-17, lavapipe).
        "ch04-transform-color" | "ch04-filters" | "ch04-animated-filters" => (0, 4),
        "ch04-bitmap-red-square" | "ch04-load-asset" | "ch04-embed-asset" => (0, 4),
        "ch04-spray-paint" | "ch04-spray-paint-blur" => (0, 4),
        "ch05-velocity1" => (250, 5),            // 194, 4
        "ch05-ship-sim" => (180, 4),             // 141, 0
        "ch06-fountain" => (1130, 4),            // 900, 0
        "ch06-bouncing" => (250, 18),            // 199, 14
        "ch07-throwing" => (260, 23),            // 201, 18
        "ch08-chain" => (470, 4),                // 371, 0
        "ch09-object-hit-test" => (490, 10),     // 388, 8 (2026-12-17, lavapipe)
        "ch09-boxes" => (260, 4),                // 208, 1 (2026-12-17, lavapipe)
        "ch09-point-hit-test" => (250, 5),       // 194, 4 (2026-12-17, lavapipe)
        "ch09-point-hit-test-shape" => (250, 5), // 194, 4
        "ch09-distance" => (400, 10),            // 317, 8 (2026-12-17, lavapipe)
        "ch09-distance2" => (560, 4),            // 448, 0 (2026-12-17, lavapipe)
        "ch09-bubbles" => (1770, 8),             // 1415, 6 (2026-12-17, lavapipe)
        "ch09-bubbles2" => (5300, 40),           // 4239, 32 (2026-12-17, lavapipe)
        "ch10-rotate1" => (250, 8),              // 198, 6 (2026-12-17, lavapipe)
        "ch10-rotate2" => (250, 17),             // 199, 13 (2026-12-17, lavapipe)
        "ch10-rotate3" => (1580, 87),            // 1257, 69 (2026-12-17, lavapipe)
        "ch10-angle-bounce" | "ch10-angle-bounce-opt" => (940, 19), // 748, 15 (2026-12-17)
        "ch10-angle-bounce-rotate" => (650, 13), // 520, 10 (2026-12-17, lavapipe)
        "ch10-angle-bounce-hit-test" => (660, 15), // 521, 12 (2026-12-17, lavapipe)
        "ch10-angle-bounce-bounds" => (650, 15), // 516, 12 (2026-12-17, lavapipe)
        "ch10-angle-bounce-final" => (660, 15),  // 522, 12
        "ch10-multi-angle-bounce" => (1140, 4),  // 907, 0 (2026-12-17, lavapipe)
        "ch11-multi-billiard2" => (4380, 67),    // 3500, 53
        "ch12-node-garden-lines" => (4840, 4),   // 3865, 2
        // 1017, 7 with the six on-stage sliders (2026-12-17, lavapipe); 844, 10 before.
        "ch13-real-walk" => (1280, 13),
        "ch14-play-ball" => (1880, 33),          // 1502, 26
        "ch15-trees2" => (1630, 7),              // 1304, 5
        "ch16-cube-move-center" => (1630, 4),    // 1299, 0
        "ch17-extruded-a-lighting" => (3610, 4), // 2884, 0
        "ch18-skew-xy" => (500, 4),              // 398, 1
        "ch19-timer2" | "ch19-timer2-update-after-event" => (250, 5), // 194, 4 (2026-12-17)
        "ch19-time-based" => (250, 5),           // 194, 4
        "ch05-velocity2" => (250, 5),            // 194, 4 (2026-12-17, lavapipe)
        "ch05-velocity-angle" => (270, 18),      // 212, 14 (2026-12-17, lavapipe)
        "ch05-follow-mouse" => (700, 50),        // 560, 40 (2026-12-17, lavapipe)
        "ch05-rotational-velocity" => (660, 4),  // 521, 0 (2026-12-17, lavapipe)
        "ch05-acceleration1" => (250, 5),        // 194, 4 (2026-12-17, lavapipe)
        "ch05-acceleration2" => (250, 5),        // 194, 4 (2026-12-17, lavapipe)
        "ch05-acceleration3" => (250, 5),        // 194, 4 (2026-12-17, lavapipe)
        "ch05-gravity" => (260, 19),             // 206, 15 (2026-12-17, lavapipe)
        "ch05-gravity-lift-wind" => (260, 14),   // 205, 11 (2026-12-17, lavapipe)
        "ch05-follow-mouse2" => (760, 17),       // 605, 13 (2026-12-17, lavapipe)
        "ch06-removal" => (1080, 42),            // 860, 33 (2026-12-17, lavapipe)
        "ch06-fountain-wind" => (1120, 4),       // 892, 1 (2026-12-17, lavapipe)
        "ch06-ship-sim2" => (110, 8),            // 86, 6 (2026-12-17, lavapipe)
        "ch06-bouncing-damped" => (250, 18),     // 199, 14 (2026-12-17, lavapipe)
        "ch06-bouncing2" => (260, 17),           // 202, 13 (2026-12-17, lavapipe)
        "ch06-friction1" => (250, 12),           // 200, 9 (2026-12-17, lavapipe)
        "ch06-friction2" => (260, 14),           // 204, 11 (2026-12-17, lavapipe)
        "ch06-ship-sim-friction" => (150, 4),    // 118, 2 (2026-12-17, lavapipe)
        "ch06-rotational-velocity-friction" => (620, 4), // 494, 0 (2026-12-17, lavapipe)
        // A demo added to the table without a measured budget must be measured first.
        _ => (0, 0),
    }
}

fn out_dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("demo_gpu_parity");
    std::fs::create_dir_all(&d).ok();
    d
}

fn renderer() -> Option<GpuRenderer> {
    GpuRenderer::new_headless_or_skip("demo GPU parity")
}

#[test]
fn every_demo_golden_matches_on_the_gpu() {
    let Some(mut gpu) = renderer() else { return };
    eprintln!("demo GPU parity on {}", gpu.adapter_name().unwrap_or_default());
    let mut cpu = CpuRenderer::new();
    let save = std::env::var_os("KINETICA_PARITY_SAVE").is_some();
    let mut failures = Vec::new();
    for g in GOLDENS {
        let mut demo = find(g.id).expect("golden id in the catalog").create(g.seed).unwrap();
        let script = InputScript::parse(g.script).expect("golden script parses");
        demo.run_script(&script, g.frames);
        assert_eq!(demo.frame(), g.frames, "{}", g.id);
        let list = demo.render_list();
        let expected = cpu.render(&list).expect("CPU renders");
        let actual = gpu.render(&list).unwrap_or_else(|e| panic!("{}: {e}", g.id));
        let (interior_budget, shape_budget) = budgets(g.id);
        let check = parity(&expected, &actual, interior_budget, shape_budget);
        eprintln!("{:28} {check}", g.id);
        if !check.passed() || save {
            actual.save(out_dir().join(format!("{}.gpu.png", g.id))).ok();
            expected.save(out_dir().join(format!("{}.cpu.png", g.id))).ok();
            if let Some(d) = &check.interior.diff {
                d.save(out_dir().join(format!("{}.diff.png", g.id))).ok();
            }
        }
        if !check.passed() {
            failures.push(format!("{}: {check}", g.id));
        }
    }
    assert!(
        failures.is_empty(),
        "GPU differs from CPU (images in {}):\n{}",
        out_dir().display(),
        failures.join("\n")
    );
}
