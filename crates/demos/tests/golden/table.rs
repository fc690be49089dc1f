//! The demo golden cases: id, seed, frames and input script of each demo's golden image,
//! shared by the CPU golden test (`golden.rs`, which also uses each case's tolerance against
//! the frozen PNG) and the CPU/GPU parity test (`gpu_parity.rs`, which renders the same
//! states on both backends).

use kinetica_test_support::Tolerance;

/// One golden case.
pub struct Golden {
    /// The demo id in the catalog.
    pub id: &'static str,
    /// The seed the demo starts with.
    pub seed: u64,
    /// Frames advanced before the render (0 = the initial state).
    pub frames: u64,
    /// Input script in the stage's format; empty for none.
    pub script: &'static str,
    /// How closely the CPU render must match the frozen PNG.
    pub tolerance: Tolerance,
}

/// Anti-aliased edges may move by a level or two between tiny-skia builds; nothing else may.
pub const AA: Tolerance = Tolerance::new(2, 0);

/// A press, a stroke to the right and down, and a release (SprayPaint and its variant).
const SPRAY: &str = "1 move 150 150\n1 down 150 150\n4 move 220 180\n7 move 290 210\n\
    10 move 360 240\n13 move 400 300\n15 up 400 300\n";

/// A press on the ball at the centre, a drag up and right, and a release (DragAndMove1/2).
const DRAG_AND_MOVE: &str = "1 move 275 200\n1 down 275 200\n2 move 300 180\n4 move 330 160\n\
    6 move 350 150\n8 up 350 150\n";
/// Drags TwoSegments' slider0 up 15.67 px (0 -> 30) and then slider1 down 31.33 px (0 -> -60).
/// The chapter 13 drags start on frame 2, once a parameter set before the run has moved its
/// handle away, so a changed parameter is not overwritten by the drag.
const TWO_SLIDERS: &str = "2 move 328 70\n2 down 328 70\n3 move 328 62\n4 move 328 54.3333333\n\
    5 up 328 54.3333333\n6 move 348 70\n6 down 348 70\n7 move 348 85\n\
    8 move 348 101.3333333\n9 up 348 101.3333333\n";

/// One case per catalog demo.
pub const GOLDENS: &[Golden] = &[
    Golden { id: "ch02-test", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden {
        id: "ch02-rules-preview",
        seed: 1,
        frames: 150,
        script: "1 move 300 100\n",
        tolerance: AA,
    },
    Golden { id: "ch02-broken-for-loop", seed: 1, frames: 1, script: "", tolerance: AA },
    Golden { id: "ch02-clip-event-motion", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden {
        id: "ch02-event-demo",
        seed: 1,
        frames: 2,
        script: "1 move 275 200\n1 down 275 200\n2 up 275 200\n",
        tolerance: AA,
    },
    Golden { id: "ch02-first-animation", seed: 1, frames: 30, script: "", tolerance: AA },
    Golden {
        id: "ch02-reparenting",
        seed: 1,
        frames: 3,
        script: "2 move 60 60\n2 down 60 60\n2 up 60 60\n",
        tolerance: AA,
    },
    Golden {
        id: "ch02-reparenting2",
        seed: 1,
        frames: 3,
        script: "2 move 60 60\n2 down 60 60\n2 up 60 60\n",
        tolerance: AA,
    },
    Golden {
        id: "ch02-mouse-events",
        seed: 1,
        frames: 5,
        script: "1 move 275 200\n2 down 275 200\n3 up 275 200\n4 wheel 275 200 3\n5 move 400 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch02-keyboard-events",
        seed: 1,
        frames: 2,
        script: "1 keydown 65 97\n2 keyup 65 97\n",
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
        id: "ch03-rotate-to-mouse-atan",
        seed: 1,
        frames: 2,
        // The mouse left of and above the arrow: atan points down-right, away from it.
        script: "1 move 150 100\n",
        tolerance: AA,
    },
    // Frame 16: angle 1.5, the ball near the bottom of its swing (y = 249.87).
    Golden { id: "ch03-bobbing", seed: 1, frames: 16, script: "", tolerance: AA },
    // Frame 48: angle 4.7, near the top (y = 150.01).
    Golden { id: "ch03-bobbing-params", seed: 1, frames: 48, script: "", tolerance: AA },
    Golden { id: "ch03-wave1", seed: 1, frames: 100, script: "", tolerance: AA },
    // Frame 16: scale 1 + 0.5 sin 1.5 = 1.4987.
    Golden { id: "ch03-pulse", seed: 1, frames: 16, script: "", tolerance: AA },
    // Frame 34: alpha 0.5 + 0.5 sin 3.3 = 0.42.
    Golden { id: "ch03-pulse-other-props", seed: 1, frames: 34, script: "", tolerance: AA },
    Golden { id: "ch03-random", seed: 1, frames: 60, script: "", tolerance: AA },
    // Frame 15: the scale angle at 1.54, the ball at its largest (1.4998).
    Golden { id: "ch03-random-other-props", seed: 1, frames: 15, script: "", tolerance: AA },
    Golden { id: "ch03-wave2", seed: 1, frames: 540, script: "", tolerance: AA },
    // Frame 17: angle 1.6, just past a quarter turn.
    Golden { id: "ch03-circle", seed: 1, frames: 17, script: "", tolerance: AA },
    Golden { id: "ch03-circle-summary", seed: 1, frames: 17, script: "", tolerance: AA },
    Golden { id: "ch03-oval", seed: 1, frames: 17, script: "", tolerance: AA },
    Golden { id: "ch03-oval-summary", seed: 1, frames: 17, script: "", tolerance: AA },
    Golden { id: "ch03-distance", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden {
        id: "ch03-mouse-distance",
        seed: 1,
        frames: 1,
        script: "1 move 400 100\n",
        tolerance: AA,
    },
    Golden {
        id: "ch04-drawing-app",
        seed: 1,
        frames: 7,
        // Press at (100, 100), drag through three points, release, then move on undrawn.
        script: "1 move 100 100\n1 down 100 100\n2 move 200 150\n3 move 300 120\n\
                 4 move 350 250\n5 up 350 250\n6 move 450 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch04-drawing-curves",
        seed: 1,
        frames: 1,
        script: "1 move 200 0\n",
        tolerance: AA,
    },
    Golden {
        id: "ch04-curve-through-point",
        seed: 1,
        frames: 1,
        script: "1 move 200 100\n",
        tolerance: AA,
    },
    Golden { id: "ch04-multi-curves1", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-multi-curves2", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-multi-curves3", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-multi-curves3-fill", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill2", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill-three-colors", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill-alpha", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill-rotate45", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill-rotate-axes", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-gradient-fill-radial", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-transform-color", seed: 1, frames: 1, script: "", tolerance: AA },
    Golden { id: "ch04-filters", seed: 1, frames: 1, script: "", tolerance: AA },
    Golden {
        id: "ch04-animated-filters",
        seed: 1,
        frames: 2,
        script: "1 move 330 260\n",
        tolerance: AA,
    },
    Golden { id: "ch04-bitmap-red-square", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch04-spray-paint", seed: 1, frames: 16, script: SPRAY, tolerance: AA },
    Golden { id: "ch04-spray-paint-blur", seed: 1, frames: 16, script: SPRAY, tolerance: AA },
    Golden { id: "ch04-load-asset", seed: 1, frames: 2, script: "", tolerance: AA },
    Golden { id: "ch04-embed-asset", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch05-velocity1", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden { id: "ch05-velocity2", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden { id: "ch05-velocity-angle", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden {
        id: "ch05-follow-mouse",
        seed: 1,
        frames: 30,
        script: "1 move 400 300\n",
        tolerance: AA,
    },
    Golden { id: "ch05-rotational-velocity", seed: 1, frames: 10, script: "", tolerance: AA },
    Golden { id: "ch05-acceleration1", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden {
        id: "ch05-acceleration2",
        seed: 1,
        frames: 20,
        script: "1 keydown 39\n",
        tolerance: AA,
    },
    Golden {
        id: "ch05-acceleration3",
        seed: 1,
        frames: 20,
        script: "1 keydown 39\n1 keydown 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch05-gravity",
        seed: 1,
        frames: 30,
        script: "1 keydown 38\n10 keyup 38\n",
        tolerance: AA,
    },
    Golden {
        id: "ch05-gravity-lift-wind",
        seed: 1,
        frames: 40,
        script: "1 keydown 37\n15 keyup 37\n",
        tolerance: AA,
    },
    Golden {
        id: "ch05-follow-mouse2",
        seed: 1,
        frames: 40,
        script: "1 move 300 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch05-ship-sim",
        seed: 1,
        frames: 30,
        script: "1 keydown 39\n10 keyup 39\n11 keydown 38\n",
        tolerance: AA,
    },
    Golden { id: "ch06-removal", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch06-fountain", seed: 3, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch06-fountain-wind", seed: 3, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch06-ship-sim2", seed: 1, frames: 70, script: "1 keydown 38\n", tolerance: AA },
    Golden { id: "ch06-bouncing", seed: 7, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch06-bouncing-damped", seed: 7, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch06-bouncing2", seed: 7, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch06-friction1", seed: 7, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch06-friction2", seed: 7, frames: 30, script: "", tolerance: AA },
    Golden {
        id: "ch06-ship-sim-friction",
        seed: 1,
        frames: 70,
        script: "1 keydown 38\n40 keyup 38\n",
        tolerance: AA,
    },
    Golden {
        id: "ch06-rotational-velocity-friction",
        seed: 1,
        frames: 30,
        script: "",
        tolerance: AA,
    },
    Golden {
        id: "ch07-mouse-events",
        seed: 1,
        frames: 3,
        script: "1 move 130 100\n1 down 130 100\n2 up 130 100\n3 move 400 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch07-mouse-move-drag",
        seed: 1,
        frames: 6,
        script: "1 move 120 100\n1 down 120 100\n2 move 200 180\n3 move 300 250\n4 up 300 250\n\
            5 move 400 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch07-drag",
        seed: 1,
        frames: 5,
        script: "1 move 120 100\n1 down 120 100\n2 move 220 150\n3 move 320 200\n4 up 320 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch07-drag-lock-center",
        seed: 1,
        frames: 5,
        script: "1 move 130 100\n1 down 130 100\n2 move 230 150\n3 move 330 200\n4 up 330 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch07-drag-bounds",
        seed: 1,
        frames: 4,
        script: "1 move 100 100\n1 down 100 100\n2 move 300 300\n3 move 500 380\n",
        tolerance: AA,
    },
    Golden { id: "ch07-drag-and-move1", seed: 1, frames: 12, script: DRAG_AND_MOVE, tolerance: AA },
    Golden { id: "ch07-drag-and-move2", seed: 1, frames: 12, script: DRAG_AND_MOVE, tolerance: AA },
    Golden {
        id: "ch07-throwing",
        seed: 2,
        frames: 12,
        script: "1 move 275 200\n1 down 275 200\n2 move 295 190\n3 move 315 180\n4 up 315 180\n",
        tolerance: AA,
    },
    Golden { id: "ch08-easing1", seed: 1, frames: 5, script: "", tolerance: AA },
    Golden {
        id: "ch08-easing2",
        seed: 1,
        frames: 11,
        script: "3 move 100 72\n3 down 100 72\n4 move 250 200\n5 move 400 300\n6 move 470 330\n\
            7 up 470 330\n",
        tolerance: AA,
    },
    Golden { id: "ch08-easing-off", seed: 1, frames: 8, script: "", tolerance: AA },
    Golden {
        id: "ch08-ease-to-mouse",
        seed: 1,
        frames: 6,
        script: "1 move 450 320\n",
        tolerance: AA,
    },
    Golden {
        id: "ch08-mouse-trailer",
        seed: 1,
        frames: 14,
        script: "1 move 450 100\n8 move 300 320\n",
        tolerance: AA,
    },
    Golden { id: "ch08-ease-alpha", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch08-ease-rotation", seed: 1, frames: 4, script: "", tolerance: AA },
    Golden { id: "ch08-ease-color", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch08-spring1", seed: 1, frames: 5, script: "", tolerance: AA },
    Golden { id: "ch08-spring2", seed: 1, frames: 8, script: "", tolerance: AA },
    Golden { id: "ch08-spring3", seed: 1, frames: 10, script: "", tolerance: AA },
    Golden { id: "ch08-spring3-initial-vx", seed: 1, frames: 14, script: "", tolerance: AA },
    Golden { id: "ch08-spring4", seed: 1, frames: 15, script: "1 move 420 120\n", tolerance: AA },
    Golden { id: "ch08-spring5", seed: 1, frames: 90, script: "1 move 300 60\n", tolerance: AA },
    Golden { id: "ch08-chain", seed: 1, frames: 60, script: "1 move 300 60\n", tolerance: AA },
    Golden {
        id: "ch08-chain-array",
        seed: 1,
        frames: 60,
        script: "1 move 300 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch08-multi-spring",
        seed: 2,
        frames: 30,
        // Drags the handle at (172, 372) to (100, 150).
        script: "1 move 172 372\n1 down 172 372\n2 move 150 300\n3 move 120 220\n\
            4 move 100 150\n5 up 100 150\n",
        tolerance: AA,
    },
    Golden {
        id: "ch08-offset-spring",
        seed: 1,
        frames: 30,
        script: "1 move 300 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch08-double-spring",
        seed: 21,
        frames: 20,
        // Drags ball0 from (315, 275) to (200, 300).
        script: "1 move 315 275\n1 down 315 275\n3 move 260 290\n6 move 200 300\n8 up 200 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch08-double-spring-triangle",
        seed: 1,
        frames: 40,
        // Drags ball0 from (516, 388) to (350, 250).
        script: "1 move 516 388\n1 down 516 388\n4 move 420 320\n8 move 350 250\n10 up 350 250\n",
        tolerance: AA,
    },
    Golden {
        id: "ch09-object-hit-test",
        seed: 1,
        frames: 2,
        // Diagonally 84.85 px apart: the boxes overlap, the circles do not.
        script: "1 move 335 260\n",
        tolerance: AA,
    },
    // 27 boxes: 25 stacked on the floor and each other, one falling.
    Golden { id: "ch09-boxes", seed: 1, frames: 1500, script: "", tolerance: AA },
    Golden {
        id: "ch09-point-hit-test",
        seed: 1,
        frames: 2,
        script: "1 move 305 230\n",
        tolerance: AA,
    },
    Golden {
        id: "ch09-point-hit-test-shape",
        seed: 1,
        frames: 2,
        script: "1 move 280 205\n",
        tolerance: AA,
    },
    Golden { id: "ch09-distance", seed: 1, frames: 2, script: "1 move 325 250\n", tolerance: AA },
    Golden {
        id: "ch09-distance2",
        seed: 3,
        frames: 2,
        // Radii 64.04 and 39.48: 99.25 px apart, just overlapping.
        script: "1 move 350 265\n",
        tolerance: AA,
    },
    Golden { id: "ch09-bubbles", seed: 1, frames: 100, script: "", tolerance: AA },
    Golden { id: "ch09-bubbles2", seed: 1, frames: 200, script: "", tolerance: AA },
    // Frame 30: the angle read was 29 × 0.05 = 1.45 rad.
    Golden { id: "ch10-rotate1", seed: 1, frames: 30, script: "", tolerance: AA },
    // From (403.3, 31.4), 1.5 rad clockwise about the centre.
    Golden { id: "ch10-rotate2", seed: 2, frames: 30, script: "", tolerance: AA },
    Golden {
        id: "ch10-rotate3",
        seed: 1,
        frames: 10,
        // 125 px right of the centre: 0.125 rad a frame, clockwise.
        script: "1 move 400 200\n",
        tolerance: AA,
    },
    // Frame 70: past the line's drawn end, rolling on its infinite extension.
    Golden { id: "ch10-angle-bounce", seed: 1, frames: 70, script: "", tolerance: AA },
    Golden { id: "ch10-angle-bounce-opt", seed: 1, frames: 70, script: "", tolerance: AA },
    // The mouse 100 px left of the centre tilts the line 10°; frame 120 is past its end.
    Golden {
        id: "ch10-angle-bounce-rotate",
        seed: 1,
        frames: 120,
        script: "1 move 175 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch10-angle-bounce-hit-test",
        seed: 1,
        frames: 120,
        script: "1 move 175 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch10-angle-bounce-bounds",
        seed: 1,
        frames: 120,
        script: "1 move 175 200\n",
        tolerance: AA,
    },
    Golden {
        id: "ch10-angle-bounce-final",
        seed: 1,
        frames: 40,
        script: "1 move 175 200\n",
        tolerance: AA,
    },
    Golden { id: "ch10-multi-angle-bounce", seed: 1, frames: 100, script: "", tolerance: AA },
    // Frame 120: 27 frames after the collision, the big ball drifting back left, the small
    // one away to the right.
    Golden { id: "ch11-billiard1", seed: 1, frames: 120, script: "", tolerance: AA },
    Golden { id: "ch11-billiard2", seed: 1, frames: 120, script: "", tolerance: AA },
    Golden { id: "ch11-billiard3", seed: 1, frames: 90, script: "", tolerance: AA },
    Golden { id: "ch11-billiard4", seed: 2, frames: 90, script: "", tolerance: AA },
    Golden { id: "ch11-multi-billiard", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch11-multi-billiard2", seed: 4, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch12-particle-template", seed: 1, frames: 5, script: "", tolerance: AA },
    Golden { id: "ch12-gravity", seed: 1, frames: 120, script: "", tolerance: AA },
    Golden { id: "ch12-gravity-bounce", seed: 1, frames: 300, script: "", tolerance: AA },
    Golden { id: "ch12-gravity-random", seed: 1, frames: 300, script: "", tolerance: AA },
    Golden { id: "ch12-orbit", seed: 1, frames: 22, script: "", tolerance: AA },
    Golden { id: "ch12-orbit-draw", seed: 1, frames: 160, script: "", tolerance: AA },
    Golden { id: "ch12-node-garden", seed: 5, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch12-node-garden-connections", seed: 5, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch12-node-garden-lines", seed: 5, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch12-nodes-mass", seed: 5, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch13-segment-sizes", seed: 1, frames: 1, script: "", tolerance: AA },
    Golden {
        id: "ch13-single-segment",
        seed: 1,
        frames: 5,
        // Drags the slider's handle down 23.5 px: rotation 0 -> -45.
        script: "2 move 308 70\n2 down 308 70\n3 move 308 82\n4 move 308 93.5\n5 up 308 93.5\n",
        tolerance: AA,
    },
    Golden { id: "ch13-two-segments", seed: 1, frames: 10, script: TWO_SLIDERS, tolerance: AA },
    Golden { id: "ch13-two-segments2", seed: 1, frames: 10, script: TWO_SLIDERS, tolerance: AA },
    Golden {
        id: "ch13-two-segments2-elbow-limit",
        seed: 1,
        frames: 10,
        // slider0 to 30 as in TWO_SLIDERS; slider1 (-160..0) from the top down 35.25 px: -60.
        script: "2 move 328 70\n2 down 328 70\n3 move 328 62\n4 move 328 54.3333333\n\
            5 up 328 54.3333333\n6 move 348 23\n6 down 348 23\n7 move 348 40\n\
            8 move 348 58.25\n9 up 348 58.25\n",
        tolerance: AA,
    },
    // Frame 30: cycle 1.5, both joints near +90.
    Golden { id: "ch13-walking1", seed: 1, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch13-walking2", seed: 1, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch13-walking3", seed: 1, frames: 30, script: "", tolerance: AA },
    Golden { id: "ch13-walking4", seed: 1, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch13-walking4-gallop", seed: 1, frames: 40, script: "", tolerance: AA },
    Golden {
        id: "ch13-walking5",
        seed: 1,
        frames: 30,
        // Drags the thigh-base handle up 20 px: 90 -> 128.3.
        script: "2 move 58 60\n2 down 58 60\n3 move 58 50\n4 move 58 40\n5 up 58 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch13-real-walk-stage-a",
        seed: 1,
        frames: 30,
        // Drags the thigh-range handle to the top: 45 -> 90.
        script: "2 move 38 60\n2 down 38 60\n3 move 38 30\n4 move 38 13\n5 up 38 13\n",
        tolerance: AA,
    },
    Golden {
        id: "ch13-real-walk-stage-b",
        seed: 1,
        frames: 30,
        // Drags the gravity handle down 9.4 px: 0.2 -> 0.1.
        script: "2 move 118 88\n2 down 118 88\n3 move 118 92\n4 move 118 97.4\n5 up 118 97.4\n",
        tolerance: AA,
    },
    Golden {
        id: "ch13-real-walk-stage-c",
        seed: 1,
        frames: 60,
        // Drags the calf-range handle to the bottom: 45 -> 0, straight legs.
        script: "2 move 78 60\n2 down 78 60\n3 move 78 90\n4 move 78 110\n5 up 78 110\n",
        tolerance: AA,
    },
    Golden {
        id: "ch13-real-walk-stage-d",
        seed: 1,
        frames: 90,
        // Drags the calf-offset handle up 10 px: -1.57 -> -0.902.
        script: "2 move 98 83\n2 down 98 83\n3 move 98 78\n4 move 98 73\n5 up 98 73\n",
        tolerance: AA,
    },
    Golden {
        id: "ch13-real-walk",
        seed: 1,
        frames: 60,
        // Drags the speed slider's handle up 29 px: speed 0.12 -> 0.2126.
        script: "1 move 18 69\n1 down 18 69\n2 move 18 55\n3 move 18 40\n4 up 18 40\n",
        tolerance: AA,
    },
    // The segment at the centre turned 45° toward the mouse.
    Golden {
        id: "ch14-one-segment",
        seed: 1,
        frames: 2,
        script: "1 move 400 300\n",
        tolerance: AA,
    },
    // Dragged right: the segment hangs back-left from its pin on the mouse.
    Golden {
        id: "ch14-one-segment-drag",
        seed: 1,
        frames: 8,
        script: "1 move 330 230\n3 move 380 250\n5 move 430 240\n7 move 470 200\n",
        tolerance: AA,
    },
    // The mouse sweeps an arc around the centre (frames 1–23); the pair trails it.
    Golden {
        id: "ch14-two-segment-drag-inline",
        seed: 1,
        frames: 24,
        script: "1 move 145 200\n3 move 157 145\n5 move 191 100\n7 move 241 74\n9 move 297 71\n11 move 349 93\n\
            13 move 387 134\n15 move 404 188\n17 move 397 244\n19 move 366 291\n21 move 319 322\n\
            23 move 263 329\n",
        tolerance: AA,
    },
    Golden {
        id: "ch14-two-segment-drag",
        seed: 1,
        frames: 24,
        script: "1 move 145 200\n3 move 157 145\n5 move 191 100\n7 move 241 74\n9 move 297 71\n11 move 349 93\n\
            13 move 387 134\n15 move 404 188\n17 move 397 244\n19 move 366 291\n21 move 319 322\n\
            23 move 263 329\n",
        tolerance: AA,
    },
    Golden {
        id: "ch14-multi-segment-drag",
        seed: 1,
        frames: 24,
        script: "1 move 145 200\n3 move 157 145\n5 move 191 100\n7 move 241 74\n9 move 297 71\n11 move 349 93\n\
            13 move 387 134\n15 move 404 188\n17 move 397 244\n19 move 366 291\n21 move 319 322\n\
            23 move 263 329\n",
        tolerance: AA,
    },
    Golden {
        id: "ch14-multi-segment-drag50",
        seed: 1,
        frames: 24,
        script: "1 move 145 200\n3 move 157 145\n5 move 191 100\n7 move 241 74\n9 move 297 71\n11 move 349 93\n\
            13 move 387 134\n15 move 404 188\n17 move 397 244\n19 move 366 291\n21 move 319 322\n\
            23 move 263 329\n",
        tolerance: AA,
    },
    // The base in the top-left corner; the tip on (150, 120).
    Golden {
        id: "ch14-two-segment-reach-inline",
        seed: 1,
        frames: 20,
        script: "1 move 150 120\n",
        tolerance: AA,
    },
    Golden {
        id: "ch14-two-segment-reach",
        seed: 1,
        frames: 20,
        script: "1 move 400 120\n",
        tolerance: AA,
    },
    Golden {
        id: "ch14-multi-segment-reach",
        seed: 1,
        frames: 30,
        script: "1 move 420 100\n",
        tolerance: AA,
    },
    Golden { id: "ch14-multi-segment-reach-ball", seed: 1, frames: 45, script: "", tolerance: AA },
    Golden { id: "ch14-play-ball", seed: 1, frames: 45, script: "", tolerance: AA },
    // Target (85, 60) from the base: the elbow bends clockwise; the other bend mirrors it.
    Golden { id: "ch14-cosines", seed: 1, frames: 2, script: "1 move 360 260\n", tolerance: AA },
    Golden {
        id: "ch14-cosines-other-bend",
        seed: 1,
        frames: 2,
        script: "1 move 360 260\n",
        tolerance: AA,
    },
    Golden {
        id: "ch15-perspective1",
        seed: 1,
        frames: 100,
        // The mouse to (375, 250), DOWN held for 100 frames (one auto-repeated KEY_DOWN a
        // frame): z = −500, scale −1, the ball mirrored through the centre, opposite the mouse.
        script: "1 move 375 250\n\
            1 keydown 40\n2 keydown 40\n3 keydown 40\n4 keydown 40\n5 keydown 40\n\
            6 keydown 40\n7 keydown 40\n8 keydown 40\n9 keydown 40\n10 keydown 40\n\
            11 keydown 40\n12 keydown 40\n13 keydown 40\n14 keydown 40\n15 keydown 40\n\
            16 keydown 40\n17 keydown 40\n18 keydown 40\n19 keydown 40\n20 keydown 40\n\
            21 keydown 40\n22 keydown 40\n23 keydown 40\n24 keydown 40\n25 keydown 40\n\
            26 keydown 40\n27 keydown 40\n28 keydown 40\n29 keydown 40\n30 keydown 40\n\
            31 keydown 40\n32 keydown 40\n33 keydown 40\n34 keydown 40\n35 keydown 40\n\
            36 keydown 40\n37 keydown 40\n38 keydown 40\n39 keydown 40\n40 keydown 40\n\
            41 keydown 40\n42 keydown 40\n43 keydown 40\n44 keydown 40\n45 keydown 40\n\
            46 keydown 40\n47 keydown 40\n48 keydown 40\n49 keydown 40\n50 keydown 40\n\
            51 keydown 40\n52 keydown 40\n53 keydown 40\n54 keydown 40\n55 keydown 40\n\
            56 keydown 40\n57 keydown 40\n58 keydown 40\n59 keydown 40\n60 keydown 40\n\
            61 keydown 40\n62 keydown 40\n63 keydown 40\n64 keydown 40\n65 keydown 40\n\
            66 keydown 40\n67 keydown 40\n68 keydown 40\n69 keydown 40\n70 keydown 40\n\
            71 keydown 40\n72 keydown 40\n73 keydown 40\n74 keydown 40\n75 keydown 40\n\
            76 keydown 40\n77 keydown 40\n78 keydown 40\n79 keydown 40\n80 keydown 40\n\
            81 keydown 40\n82 keydown 40\n83 keydown 40\n84 keydown 40\n85 keydown 40\n\
            86 keydown 40\n87 keydown 40\n88 keydown 40\n89 keydown 40\n90 keydown 40\n\
            91 keydown 40\n92 keydown 40\n93 keydown 40\n94 keydown 40\n95 keydown 40\n\
            96 keydown 40\n97 keydown 40\n98 keydown 40\n99 keydown 40\n100 keydown 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch15-perspective2",
        seed: 1,
        frames: 20,
        // The mouse to (375, 250), UP held for 20 frames: z = 100, scale 0.714.
        script: "1 move 375 250\n\
            1 keydown 38\n2 keydown 38\n3 keydown 38\n4 keydown 38\n5 keydown 38\n\
            6 keydown 38\n7 keydown 38\n8 keydown 38\n9 keydown 38\n10 keydown 38\n\
            11 keydown 38\n12 keydown 38\n13 keydown 38\n14 keydown 38\n15 keydown 38\n\
            16 keydown 38\n17 keydown 38\n18 keydown 38\n19 keydown 38\n20 keydown 38\n",
        tolerance: AA,
    },
    Golden {
        id: "ch15-velocity-3d",
        seed: 1,
        frames: 30,
        // RIGHT frames 1–5, SHIFT (away) frames 1–10, UP frames 3–5.
        script: "1 keydown 39\n1 keydown 16\n2 keydown 39\n2 keydown 16\n3 keydown 39\n\
            3 keydown 16\n3 keydown 38\n4 keydown 39\n4 keydown 16\n4 keydown 38\n\
            5 keydown 39\n5 keydown 16\n5 keydown 38\n6 keydown 16\n7 keydown 16\n\
            8 keydown 16\n9 keydown 16\n10 keydown 16\n10 keyup 16\n",
        tolerance: AA,
    },
    Golden { id: "ch15-bounce-3d", seed: 1, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch15-multi-bounce-3d", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch15-multi-bounce-3d-outlined", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch15-zsort", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch15-fireworks", seed: 1, frames: 80, script: "", tolerance: AA },
    Golden {
        id: "ch15-trees",
        seed: 6,
        frames: 40,
        // UP held for 30 frames, one auto-repeated KEY_DOWN a frame.
        script: "1 keydown 38\n2 keydown 38\n3 keydown 38\n4 keydown 38\n5 keydown 38\n\
            6 keydown 38\n7 keydown 38\n8 keydown 38\n9 keydown 38\n10 keydown 38\n\
            11 keydown 38\n12 keydown 38\n13 keydown 38\n14 keydown 38\n15 keydown 38\n\
            16 keydown 38\n17 keydown 38\n18 keydown 38\n19 keydown 38\n20 keydown 38\n\
            21 keydown 38\n22 keydown 38\n23 keydown 38\n24 keydown 38\n25 keydown 38\n\
            26 keydown 38\n27 keydown 38\n28 keydown 38\n29 keydown 38\n30 keydown 38\n\
            30 keyup 38\n",
        tolerance: AA,
    },
    Golden {
        id: "ch15-trees2",
        seed: 6,
        frames: 20,
        script: "1 keydown 38\n1 keydown 32\n10 keyup 32\n",
        tolerance: AA,
    },
    Golden { id: "ch15-easing-3d", seed: 1, frames: 20, script: "", tolerance: AA },
    Golden {
        id: "ch15-spring-3d",
        seed: 1,
        frames: 40,
        // A click on frame 20 picks a second target.
        script: "20 move 100 100\n20 down 100 100\n20 up 100 100\n",
        tolerance: AA,
    },
    // Mouse 100 px right of centre: 0.1 rad per frame about y, 1.5 rad by frame 15.
    Golden { id: "ch15-rotate-y", seed: 1, frames: 15, script: "1 move 375 200\n", tolerance: AA },
    Golden { id: "ch15-rotate-x", seed: 1, frames: 15, script: "1 move 275 300\n", tolerance: AA },
    Golden { id: "ch15-rotate-xy", seed: 1, frames: 15, script: "1 move 375 300\n", tolerance: AA },
    Golden { id: "ch15-collision-3d", seed: 1, frames: 60, script: "", tolerance: AA },
    // Chapter 16: the mouse 100 px right of and 50 px below the centre spins every model
    // 0.1 rad per frame about y and 0.05 about x.
    Golden { id: "ch16-lines-3d1", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden {
        id: "ch16-lines-3d1-no-dots",
        seed: 1,
        frames: 10,
        script: "1 move 375 250\n",
        tolerance: AA,
    },
    Golden { id: "ch16-lines-3d2", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch16-square-3d", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden {
        id: "ch16-spinning-e",
        seed: 1,
        frames: 10,
        script: "1 move 375 250\n",
        tolerance: AA,
    },
    Golden { id: "ch16-filled-e", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch16-triangles", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch16-cube", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    // RIGHT on frames 1-6, DOWN on 7-9: every point moves (+5, 0), then (+5, +5).
    Golden {
        id: "ch16-cube-move-points",
        seed: 1,
        frames: 12,
        script: "1 move 375 250\n1 keydown 39\n2 keydown 39\n3 keydown 39\n4 keydown 39\n\
            5 keydown 39\n6 keydown 39\n7 keydown 40\n8 keydown 40\n9 keydown 40\n",
        tolerance: AA,
    },
    Golden {
        id: "ch16-cube-move-center",
        seed: 1,
        frames: 10,
        script: "1 move 375 250\n1 keydown 39\n2 keydown 39\n3 keydown 40\n",
        tolerance: AA,
    },
    Golden { id: "ch16-pyramid", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    Golden {
        id: "ch16-extruded-a",
        seed: 1,
        frames: 10,
        script: "1 move 375 250\n",
        tolerance: AA,
    },
    Golden { id: "ch16-cylinder", seed: 1, frames: 10, script: "1 move 375 250\n", tolerance: AA },
    // Chapter 17: ExtrudedALighting's case, culled only, then sorted too.
    Golden {
        id: "ch17-extruded-a-culling",
        seed: 1,
        frames: 8,
        script: "1 move 375 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch17-extruded-a-depth-sort",
        seed: 1,
        frames: 8,
        script: "1 move 375 300\n",
        tolerance: AA,
    },
    Golden {
        id: "ch17-extruded-a-lighting",
        seed: 1,
        frames: 8,
        script: "1 move 375 300\n",
        tolerance: AA,
    },
    Golden { id: "ch18-rotate-xy", seed: 1, frames: 20, script: "1 move 400 300\n", tolerance: AA },
    Golden { id: "ch18-matrix-rotate", seed: 1, frames: 10, script: "", tolerance: AA },
    Golden { id: "ch18-skew-x", seed: 1, frames: 1, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch18-skew-xy", seed: 1, frames: 1, script: "1 move 375 250\n", tolerance: AA },
    Golden { id: "ch19-brownian1", seed: 1, frames: 60, script: "", tolerance: AA },
    Golden { id: "ch19-brownian2", seed: 1, frames: 120, script: "", tolerance: AA },
    Golden { id: "ch19-random1", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random2", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random3", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random4", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random5", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random6", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-random7", seed: 1, frames: 0, script: "", tolerance: AA },
    Golden { id: "ch19-timer1", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch19-timer1-repeat-count", seed: 1, frames: 200, script: "", tolerance: AA },
    Golden { id: "ch19-timer2", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch19-timer2-update-after-event", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch19-time-based", seed: 1, frames: 7, script: "", tolerance: AA },
    Golden { id: "ch19-time-based-gravity", seed: 1, frames: 25, script: "", tolerance: AA },
    Golden { id: "ch19-same-mass", seed: 4, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch19-sound-events", seed: 1, frames: 40, script: "", tolerance: AA },
];
