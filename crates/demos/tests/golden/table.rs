//! The demo golden cases: id, seed, frames and input script of each demo's golden image,
//! shared by the CPU golden test (`golden.rs`, which also uses each case's tolerance against
//! the frozen PNG) and the CPU/GPU parity test (`gpu_parity.rs`, which renders the same
//! states on both backends).

use kinetica_render::Tolerance;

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

/// One case per catalog demo.
pub const GOLDENS: &[Golden] = &[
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
        id: "ch04-drawing-curves",
        seed: 1,
        frames: 1,
        script: "1 move 200 0\n",
        tolerance: AA,
    },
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
        id: "ch07-throwing",
        seed: 2,
        frames: 12,
        script: "1 move 275 200\n1 down 275 200\n2 move 295 190\n3 move 315 180\n4 up 315 180\n",
        tolerance: AA,
    },
    Golden { id: "ch08-chain", seed: 1, frames: 60, script: "1 move 300 60\n", tolerance: AA },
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
    Golden { id: "ch11-multi-billiard2", seed: 4, frames: 40, script: "", tolerance: AA },
    Golden { id: "ch12-node-garden-lines", seed: 5, frames: 30, script: "", tolerance: AA },
    Golden {
        id: "ch13-real-walk",
        seed: 1,
        frames: 60,
        // Drags the speed slider's handle up 29 px: speed 0.12 -> 0.2126.
        script: "1 move 18 69\n1 down 18 69\n2 move 18 55\n3 move 18 40\n4 up 18 40\n",
        tolerance: AA,
    },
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
    Golden { id: "ch19-timer2", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch19-timer2-update-after-event", seed: 1, frames: 3, script: "", tolerance: AA },
    Golden { id: "ch19-time-based", seed: 1, frames: 7, script: "", tolerance: AA },
];
