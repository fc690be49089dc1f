//! CPU/GPU parity for the demos: every demo golden case (the table in `golden/table.rs`, the
//! same id, seed, frames and input script as the CPU golden test) is drawn by the GPU backend
//! on this machine's adapter and compared with the CPU backend's render of the same state.
//!
//! The two tolerances of the root package's `tests/gpu_parity.rs`, both must hold:
//! - `interior`: at most 3 levels per channel except on a budget of anti-aliased edge
//!   pixels. Both backends compute fills, gradients and colour transforms with the same
//!   arithmetic, so a wrong colour, ramp or colour transform shows over whole areas.
//! - `shape`: at most [`PARITY_SHAPE_CHANNEL`](kinetica_test_support::PARITY_SHAPE_CHANNEL) levels (how far 4× MSAA's coverage steps can differ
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
use kinetica_render::{CpuRenderer, GpuRenderer};
use kinetica_test_support::{ParityRun, gpu_or_skip};
use std::path::PathBuf;
use table::GOLDENS;

/// (interior budget, shape budget) in pixels per demo: the counts measured on llvmpipe
/// (LLVM 15.0.6, Vulkan, Mesa 22.3.6) on 2026-12-13, in the comments, plus about 25%
/// (interior rounded up to tens; shape at least 4, as a driver update may move a few edge
/// pixels). Every interior outlier seen is an anti-aliased edge; gradients (ch04, ch17) and
/// colour transforms agree within 3 levels inside shapes. The 100 of ch04-gradient-fill and
/// ch04-gradient-fill-radial are the column x = 0, where the border's hairline lies on the
/// stage edge: the CPU darkens the column by half, the GPU draws that hairline outside the
/// stage (64 levels).
fn budgets(id: &str) -> (usize, usize) {
    match id {
        "ch02-test" => (300, 4),                 // 240, 0 (2026-12-17, llvmpipe)
        "ch02-rules-preview" => (290, 12),       // 232, 9 (2026-12-17, llvmpipe)
        "ch02-broken-for-loop" => (250, 5),      // 194, 4 (2026-12-17, llvmpipe)
        "ch02-clip-event-motion" => (250, 5),    // 194, 4 (2026-12-17, llvmpipe)
        "ch02-event-demo" => (620, 9),           // 495, 7 (2026-12-17, llvmpipe)
        "ch02-first-animation" => (250, 5),      // 194, 4 (2026-12-17, llvmpipe)
        "ch02-reparenting" => (250, 8),          // 200, 6
        "ch02-reparenting2" => (250, 8),         // 200, 6 (2026-12-17, llvmpipe)
        "ch02-mouse-events" => (300, 4),         // 240, 0 (2026-12-17, llvmpipe)
        "ch02-keyboard-events" => (0, 4),        // 0, 0 (2026-12-17, llvmpipe)
        "ch02-key-codes" => (250, 5),            // 194, 4
        "ch03-rotate-to-mouse" => (710, 4),      // 565, 0
        "ch03-rotate-to-mouse-atan" => (690, 7), // 552, 5 (2026-12-17, lavapipe)
        // Chapter 3's waves, circles and distances, measured 2026-12-17 on llvmpipe.
        "ch03-bobbing" => (260, 9),                   // 204, 7
        "ch03-bobbing-params" => (250, 5),            // 195, 4
        "ch03-wave1" => (260, 14),                    // 206, 11
        "ch03-pulse" => (350, 5),                     // 278, 4
        "ch03-pulse-other-props" => (250, 4),         // 194, 0
        "ch03-random" => (260, 14),                   // 203, 11
        "ch03-random-other-props" => (340, 7),        // 268, 5
        "ch03-wave2" => (2140, 29),                   // 1709, 23 (540 px of 1-px line)
        "ch03-circle" => (250, 13),                   // 199, 10
        "ch03-circle-summary" => (250, 19),           // 199, 15
        "ch03-oval" => (250, 9),                      // 199, 7
        "ch03-oval-summary" => (270, 12),             // 212, 9
        "ch03-distance" => (10, 4),                   // 4, 0
        "ch03-mouse-distance" => (280, 4),            // 223, 0
        "ch04-drawing-app" => (760, 4),               // 601, 0 (2026-12-17, llvmpipe)
        "ch04-drawing-curves" => (610, 28),           // 484, 22
        "ch04-curve-through-point" => (610, 28),      // 484, 22 (2026-12-17, llvmpipe)
        "ch04-multi-curves1" => (2360, 17),           // 1882, 13 (2026-12-17, llvmpipe)
        "ch04-multi-curves2" => (2690, 17),           // 2148, 13 (2026-12-17, llvmpipe)
        "ch04-multi-curves3" => (2690, 20),           // 2147, 16 (2026-12-17, llvmpipe)
        "ch04-multi-curves3-fill" => (2800, 44),      // 2237, 35 (2026-12-17, llvmpipe)
        "ch04-gradient-fill" => (130, 4),             // 100, 0 (2026-12-17, llvmpipe)
        "ch04-gradient-fill2" => (10, 4),             // 3, 1 (2026-12-17, llvmpipe)
        "ch04-gradient-fill-three-colors" => (10, 4), // 3, 1 (2026-12-17, llvmpipe)
        "ch04-gradient-fill-alpha" => (10, 4),        // 3, 1 (2026-12-17, llvmpipe)
        "ch04-gradient-fill-rotate45" => (10, 4),     // 3, 1 (2026-12-17, llvmpipe)
        "ch04-gradient-fill-rotate-axes" => (10, 4),  // 3, 1 (2026-12-17, llvmpipe)
        "ch04-gradient-fill-radial" => (130, 4),      // 100, 0
        // Bitmaps, pictures and filtered layers: 0, 0 each (2026-12-17, lavapipe).
        "ch04-transform-color" | "ch04-filters" | "ch04-animated-filters" => (0, 4),
        "ch04-bitmap-red-square" | "ch04-load-asset" | "ch04-embed-asset" => (0, 4),
        "ch04-spray-paint" | "ch04-spray-paint-blur" => (0, 4),
        "ch05-velocity1" => (250, 5),              // 194, 4
        "ch05-ship-sim" => (180, 4),               // 141, 0
        "ch06-fountain" => (1130, 4),              // 900, 0
        "ch06-bouncing" => (250, 18),              // 199, 14
        "ch07-mouse-events" => (250, 5),           // 194, 4 (2026-12-17, llvmpipe)
        "ch07-mouse-move-drag" => (250, 5),        // 194, 4 (2026-12-17, llvmpipe)
        "ch07-drag" => (250, 5),                   // 194, 4 (2026-12-17, llvmpipe)
        "ch07-drag-lock-center" => (250, 5),       // 194, 4 (2026-12-17, llvmpipe)
        "ch07-drag-bounds" => (160, 4),            // 128, 2 (2026-12-17, llvmpipe)
        "ch07-drag-and-move1" => (260, 8),         // 206, 6 (2026-12-17, llvmpipe)
        "ch07-drag-and-move2" => (260, 23),        // 201, 18 (2026-12-17, llvmpipe)
        "ch07-throwing" => (260, 23),              // 201, 18
        "ch08-easing1" => (250, 12),               // 199, 9 (2026-12-17, llvmpipe)
        "ch08-easing2" => (260, 14),               // 205, 11 (2026-12-17, llvmpipe)
        "ch08-easing-off" => (260, 12),            // 204, 9 (2026-12-17, llvmpipe)
        "ch08-ease-to-mouse" => (260, 8),          // 202, 6 (2026-12-17, llvmpipe)
        "ch08-mouse-trailer" => (480, 19),         // 378, 15 (2026-12-17, llvmpipe)
        "ch08-ease-alpha" => (250, 4),             // 194, 0 (2026-12-17, llvmpipe)
        "ch08-ease-rotation" => (730, 4),          // 580, 0 (2026-12-17, llvmpipe)
        "ch08-ease-color" => (250, 5),             // 194, 4 (2026-12-17, llvmpipe)
        "ch08-spring1" => (260, 18),               // 205, 14 (2026-12-17, llvmpipe)
        "ch08-spring2" => (260, 18),               // 202, 14 (2026-12-17, llvmpipe)
        "ch08-spring3" => (260, 9),                // 206, 7 (2026-12-17, llvmpipe)
        "ch08-spring3-initial-vx" => (250, 9),     // 199, 7 (2026-12-17, llvmpipe)
        "ch08-spring4" => (250, 4),                // 199, 3 (2026-12-17, llvmpipe)
        "ch08-spring5" => (320, 15),               // 250, 12 (2026-12-17, llvmpipe)
        "ch08-chain" => (470, 4),                  // 371, 0
        "ch08-chain-array" => (800, 4),            // 634, 2 (2026-12-17, llvmpipe)
        "ch08-multi-spring" => (1040, 7),          // 828, 5 (2026-12-17, llvmpipe)
        "ch08-offset-spring" => (370, 4),          // 289, 0 (2026-12-17, llvmpipe)
        "ch08-double-spring" => (420, 13),         // 331, 10 (2026-12-17, llvmpipe)
        "ch08-double-spring-triangle" => (620, 4), // 489, 3 (2026-12-17, llvmpipe)
        "ch09-point-hit-test" => (250, 5),         // 194, 4 (2026-12-17, lavapipe)
        "ch09-point-hit-test-shape" => (250, 5),   // 194, 4
        "ch10-angle-bounce-final" => (660, 15),    // 522, 12
        "ch11-multi-billiard2" => (4380, 67),      // 3500, 53
        "ch12-node-garden-lines" => (4840, 4),     // 3865, 2
        // Chapter 13's segments, sliders and walk cycles, measured 2026-12-17 on lavapipe.
        "ch13-segment-sizes" => (590, 19),              // 471, 15
        "ch13-single-segment" => (560, 4),              // 441, 1
        "ch13-two-segments" => (1170, 43),              // 932, 34
        "ch13-two-segments2" => (1150, 25),             // 919, 20
        "ch13-two-segments2-elbow-limit" => (1130, 25), // 902, 20
        "ch13-walking1" => (1120, 9),                   // 891, 7
        "ch13-walking2" => (950, 10),                   // 759, 8
        "ch13-walking3" => (1050, 4),                   // 838, 3
        "ch13-walking4" => (2080, 14),                  // 1660, 11
        "ch13-walking4-gallop" => (2160, 17),           // 1724, 13
        "ch13-walking5" => (2060, 17),                  // 1643, 13
        "ch13-real-walk-stage-a" => (1270, 33),         // 1010, 26
        "ch13-real-walk-stage-b" => (1300, 23),         // 1039, 18
        "ch13-real-walk-stage-c" => (1280, 23),         // 1022, 18
        "ch13-real-walk-stage-d" => (1290, 10),         // 1030, 8
        "ch09-object-hit-test" => (490, 10),            // 388, 8 (2026-12-17, lavapipe)
        "ch09-boxes" => (260, 4),                       // 208, 1 (2026-12-17, lavapipe)
        "ch09-distance" => (400, 10),                   // 317, 8 (2026-12-17, lavapipe)
        "ch09-distance2" => (560, 4),                   // 448, 0 (2026-12-17, lavapipe)
        "ch09-bubbles" => (1770, 8),                    // 1415, 6 (2026-12-17, lavapipe)
        "ch09-bubbles2" => (5300, 40),                  // 4239, 32 (2026-12-17, lavapipe)
        "ch10-rotate1" => (250, 8),                     // 198, 6 (2026-12-17, lavapipe)
        "ch10-rotate2" => (250, 17),                    // 199, 13 (2026-12-17, lavapipe)
        "ch10-rotate3" => (1580, 87),                   // 1257, 69 (2026-12-17, lavapipe)
        "ch10-angle-bounce" | "ch10-angle-bounce-opt" => (940, 19), // 748, 15 (2026-12-17)
        "ch10-angle-bounce-rotate" => (650, 13),        // 520, 10 (2026-12-17, lavapipe)
        "ch10-angle-bounce-hit-test" => (660, 15),      // 521, 12 (2026-12-17, lavapipe)
        "ch10-angle-bounce-bounds" => (650, 15),        // 516, 12 (2026-12-17, lavapipe)
        "ch11-billiard1" => (410, 15),                  // 326, 12 (2026-12-17, llvmpipe)
        "ch11-billiard2" => (410, 15),                  // 326, 12
        "ch11-billiard3" => (1500, 50),                 // 1193, 40
        "ch11-billiard4" => (1420, 48),                 // 1135, 38
        "ch11-multi-billiard" => (1390, 44),            // 1111, 35
        "ch10-multi-angle-bounce" => (1140, 4),         // 907, 0 (2026-12-17, lavapipe)
        "ch12-particle-template" => (870, 4),           // 694, 2
        "ch12-gravity" => (810, 4),                     // 645, 3
        "ch12-gravity-bounce" => (890, 4),              // 706, 0
        "ch12-gravity-random" => (2830, 35),            // 2257, 28
        "ch12-orbit" => (690, 13),                      // 550, 10
        "ch12-orbit-draw" => (2900, 33),                // 2314, 26
        "ch12-node-garden" => (820, 4),                 // 651, 2
        "ch12-nodes-mass" => (4440, 32),                // 3547, 25
        // 5840, 90 (2026-12-17, llvmpipe); book order: after ch12-node-garden.
        "ch12-node-garden-connections" => (7300, 113),
        // 1017, 7 with the six on-stage sliders (2026-12-17, lavapipe); 844, 10 before.
        "ch13-real-walk" => (1280, 13),
        // Chapter 14's arms, measured 2026-12-17 on llvmpipe. The inline reach's base pivots on
        // the stage corner: its hairlines along the top edge give the 147 shape pixels.
        "ch14-one-segment" => (500, 7),      // 396, 5
        "ch14-one-segment-drag" => (610, 4), // 486, 3
        // 806, 13
        "ch14-two-segment-drag-inline" => (1010, 17),
        "ch14-two-segment-drag" => (1060, 12),   // 844, 9
        "ch14-multi-segment-drag" => (1530, 32), // 1223, 25
        // 2878, 61
        "ch14-multi-segment-drag50" => (3600, 77),
        // 776, 147
        "ch14-two-segment-reach-inline" => (970, 184),
        "ch14-two-segment-reach" => (1120, 4),    // 889, 3
        "ch14-multi-segment-reach" => (1570, 24), // 1249, 19
        // 1427, 27
        "ch14-multi-segment-reach-ball" => (1790, 34),
        "ch14-play-ball" => (1880, 33),         // 1502, 26
        "ch14-cosines" => (1080, 5),            // 859, 4
        "ch14-cosines-other-bend" => (1070, 7), // 855, 5
        "ch15-perspective1" => (250, 5),        // 194, 4
        "ch15-perspective2" => (170, 4),        // 135, 2
        "ch15-velocity-3d" => (140, 4),         // 106, 3
        "ch15-bounce-3d" => (140, 4),           // 111, 0
        "ch15-multi-bounce-3d" => (2170, 15),   // 1734, 12
        // 5609, 137 (chapter 15 all measured 2026-12-17, llvmpipe); the hairlines give most.
        "ch15-multi-bounce-3d-outlined" => (7020, 172),
        "ch15-zsort" => (6470, 169),             // 5174, 135
        "ch15-fireworks" => (1040, 4),           // 826, 1
        "ch15-trees" => (2600, 4),               // 2077, 3
        "ch15-trees2" => (1630, 7),              // 1304, 5
        "ch15-easing-3d" => (160, 4),            // 126, 2
        "ch15-spring-3d" => (170, 4),            // 135, 2
        "ch15-rotate-y" => (2520, 28),           // 2013, 22
        "ch15-rotate-x" => (2290, 23),           // 1828, 18
        "ch15-rotate-xy" => (2100, 12),          // 1673, 9
        "ch15-collision-3d" => (1550, 45),       // 1239, 36
        "ch16-lines-3d1" => (9350, 125),         // 7480, 100 (2026-12-17, llvmpipe)
        "ch16-lines-3d1-no-dots" => (9740, 137), // 7788, 109 (2026-12-17, llvmpipe)
        "ch16-lines-3d2" => (9740, 137),         // 7788, 109 (2026-12-17, llvmpipe)
        "ch16-square-3d" => (1420, 4),           // 1129, 0 (2026-12-17, llvmpipe)
        "ch16-spinning-e" => (2130, 240),        // 1697, 192 (2026-12-17, llvmpipe)
        "ch16-filled-e" => (2150, 240),          // 1715, 192 (2026-12-17, llvmpipe)
        "ch16-triangles" => (1580, 4),           // 1262, 0 (2026-12-17, llvmpipe)
        "ch16-cube" => (1620, 4),                // 1290, 0 (2026-12-17, llvmpipe)
        "ch16-cube-move-points" => (1450, 4),    // 1155, 0 (2026-12-17, llvmpipe)
        "ch16-cube-move-center" => (1630, 4),    // 1299, 0
        "ch16-pyramid" => (2010, 4),             // 1604, 0 (2026-12-17, llvmpipe)
        "ch16-extruded-a" => (4060, 4),          // 3243, 0 (2026-12-17, llvmpipe)
        "ch16-cylinder" => (4350, 4),            // 3479, 0 (2026-12-17, llvmpipe)
        "ch17-extruded-a-culling" => (3430, 4),  // 2738, 0 (2026-12-17, llvmpipe)
        // 2895, 0 (2026-12-17, llvmpipe)
        "ch17-extruded-a-depth-sort" => (3620, 4),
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
        "ch18-rotate-xy" => (2120, 18),          // 1696, 14 (2026-12-17, lavapipe)
        "ch18-matrix-rotate" => (480, 4),        // 379, 0 (2026-12-17, lavapipe)
        "ch18-skew-x" => (250, 4),               // 200, 0 (2026-12-17, lavapipe)
        "ch19-brownian1" => (330, 4),            // 261, 2 (2026-12-17, lavapipe)
        "ch19-brownian2" => (120, 4),            // 91, 0 (2026-12-17, lavapipe)
        "ch19-random1" => (330, 4),              // 261, 3 (2026-12-17, lavapipe)
        "ch19-random2" => (1700, 34),            // 1360, 27 (2026-12-17, lavapipe)
        "ch19-random3" => (1460, 25),            // 1163, 20 (2026-12-17, lavapipe)
        "ch19-random4" => (1650, 19),            // 1315, 15 (2026-12-17, lavapipe)
        "ch19-random5" => (1760, 28),            // 1401, 22 (2026-12-17, lavapipe)
        "ch19-random6" => (1750, 42),            // 1399, 33 (2026-12-17, lavapipe)
        "ch19-random7" => (1850, 34),            // 1474, 27 (2026-12-17, lavapipe)
        "ch19-timer1" => (0, 4),                 // 0, 0 (2026-12-17, lavapipe)
        "ch19-timer1-repeat-count" => (0, 4),    // 0, 0 (2026-12-17, lavapipe)
        "ch19-time-based-gravity" => (260, 14),  // 205, 11 (2026-12-17, lavapipe)
        "ch19-same-mass" => (3630, 87),          // 2902, 69 (2026-12-17, lavapipe)
        "ch19-sound-events" => (260, 15),        // 203, 12 (2026-12-17, lavapipe)
        // A demo added to the table without a measured budget must be measured first.
        _ => (0, 0),
    }
}

fn out_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("demo_gpu_parity")
}

fn renderer() -> Option<GpuRenderer> {
    gpu_or_skip("demo GPU parity")
}

#[test]
fn every_demo_golden_matches_on_the_gpu() {
    let Some(mut gpu) = renderer() else { return };
    eprintln!("demo GPU parity on {}", gpu.adapter_name().unwrap_or_default());
    let mut cpu = CpuRenderer::new();
    let mut run = ParityRun::new(out_dir());
    for g in GOLDENS {
        let mut demo = find(g.id).expect("golden id in the catalog").create(g.seed).unwrap();
        let script = InputScript::parse(g.script).expect("golden script parses");
        demo.run_script(&script, g.frames);
        assert_eq!(demo.frame(), g.frames, "{}", g.id);
        let list = demo.render_list();
        let expected = cpu.render(&list).expect("CPU renders");
        let actual = gpu.render(&list).unwrap_or_else(|e| panic!("{}: {e}", g.id));
        run.check(g.id, &expected, &actual, budgets(g.id));
    }
    run.finish();
}
