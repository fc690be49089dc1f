//! Chapter 11, billiard-ball physics.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::collision::billiard::{
    Response, Separation, collide, collide_all, momentum_1d, momentum_1d_shortcut,
};
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// Billiard1's and Billiard2's constants.
    pub struct Billiard1Params {
        /// Mass of ball 0 (r = 40).
        pub mass0: f64 = 2.0 => live("Mass of ball 0", 0.1, 10.0, 0.1);
        /// Mass of ball 1 (r = 25).
        pub mass1: f64 = 1.0 => live("Mass of ball 1", 0.1, 10.0, 0.1);
        /// Ball 0's starting vx.
        pub vx0: f64 = 1.0 => restart("Start vx of ball 0", -5.0, 5.0, 0.1);
        /// Ball 1's starting vx.
        pub vx1: f64 = -1.0 => restart("Start vx of ball 1", -5.0, 5.0, 0.1);
        /// Billiard2's `vxTotal` shortcut instead of the two full formulas.
        pub shortcut: bool = false;
    }
}

/// Billiard1: two red balls on the stage's middle line, ball 0 (r = 40, `mass0` = 2) at
/// x = 50 with vx = `vx0` = 1 and ball 1 (r = 25, `mass1` = 1) at x = 300 with vx = `vx1` = −1.
/// Each frame both move; when `|x1 − x0| < r0 + r1` the two full conservation-of-momentum
/// formulas (both from the old velocities) give the new velocities, and each ball moves on
/// by its new vx to come apart. They meet on frame 93 and leave at −1/3 and 5/3; there are
/// no walls, so both drift off the stage.
#[derive(Debug)]
pub struct Billiard1 {
    /// Ball 0 and ball 1.
    pub balls: [Body; 2],
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: Billiard1Params,
}

impl BookDemo for Billiard1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-billiard1",
        "Billiard1",
        11,
        "1-D elastic collision of two balls of different mass",
    );
    type Params = Billiard1Params;

    fn new(stage: &mut Stage<Self>, p: Billiard1Params) -> DemoResult<Self> {
        let y = stage.stage_height() / 2.0;
        let balls = [
            Body::new(50.0, y, 40.0).with_mass(p.mass0).with_velocity(p.vx0, 0.0),
            Body::new(300.0, y, 25.0).with_mass(p.mass1).with_velocity(p.vx1, 0.0),
        ];
        let ids = ball_sprites(stage, &balls, |_| 0xFF0000)?;
        Ok(Billiard1 { balls, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut Billiard1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let [b0, b1] = &mut self.balls;
        (b0.mass, b1.mass) = (self.p.mass0, self.p.mass1);
        b0.pos.x += b0.vel.x;
        b1.pos.x += b1.vel.x;
        if (b1.pos.x - b0.pos.x).abs() < b0.radius + b1.radius {
            let exchange = if self.p.shortcut { momentum_1d_shortcut } else { momentum_1d };
            (b0.vel.x, b1.vel.x) = exchange(b0.mass, b0.vel.x, b1.mass, b1.vel.x);
            b0.pos.x += b0.vel.x;
            b1.pos.x += b1.vel.x;
        }
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}

/// Billiard2: Billiard1 with the book's shortcut: `vxTotal = vx0 − vx1`, the full formula
/// for ball 0 only, then `vx1 = vxTotal + vx0`, so no temporaries. The same collision on
/// frame 93 with the same velocities (5/3 comes out bit for bit).
pub struct Billiard2;

impl Variant for Billiard2 {
    type Base = Billiard1;
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch11-billiard2", "Billiard2", 11, "Billiard1 with the vxTotal shortcut");
    const PARAMS: Billiard1Params = Billiard1Params { shortcut: true, ..Billiard1Params::BOOK };
}

crate::params! {
    /// Billiard3's and Billiard4's constants.
    pub struct Billiard3Params {
        /// Mass of the big ball (r = 150).
        pub mass0: f64 = 2.0 => live("Mass of the big ball", 0.1, 10.0, 0.1);
        /// Mass of the small ball (r = 90).
        pub mass1: f64 = 1.0 => live("Mass of the small ball", 0.1, 10.0, 0.1);
        /// Wall bounce.
        pub bounce: f64 = -1.0 => live("Wall bounce", -1.0, 0.0, 0.05);
    }
}

/// Billiard3: two red balls in two dimensions, ball 0 (r = 150, `mass0` = 2) at
/// (W − 200, H − 200) and ball 1 (r = 90, `mass1` = 1) at (100, 100), each with
/// v ∈ [−5, 5)² (ball 0's vx, vy, then ball 1's). Each frame both move, then
/// `checkCollision`: rotate ball 1's offset and both velocities into the frame where the
/// line between the centres is the x axis, exchange the x velocities by conservation of
/// momentum, move each rotated x by its new velocity, rotate back (ball 1 placed from ball 0's
/// old position first); then each ball bounces off the walls (`bounce` −1).
///
/// The balls are big (300 and 180 px across): on a 550 × 400 stage they wedge against the
/// walls and each other, and the velocity separation cannot free them, so in many runs they
/// end up stuck together for good. This demo (and Billiard4) runs on 800 × 600, the size of
/// the book's own setup example, where they bounce freely. The listing declares
/// `bounce = −1` and then writes the literal −1 in its walls; here the walls read `bounce`
/// (−1 unless changed), as Billiard4's do.
#[derive(Debug)]
pub struct Billiard3 {
    /// Ball 0 (the big one) and ball 1.
    pub balls: [Body; 2],
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: Billiard3Params,
}

impl BookDemo for Billiard3 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-billiard3",
        "Billiard3",
        11,
        "2-D collision by rotating into the collision frame",
    )
    .size(800.0, 600.0);
    type Params = Billiard3Params;

    fn new(stage: &mut Stage<Self>, p: Billiard3Params) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut v = || stage.random() * 10.0 - 5.0;
        let (vx0, vy0, vx1, vy1) = (v(), v(), v(), v());
        let balls = [
            Body::new(w - 200.0, h - 200.0, 150.0).with_mass(p.mass0).with_velocity(vx0, vy0),
            Body::new(100.0, 100.0, 90.0).with_mass(p.mass1).with_velocity(vx1, vy1),
        ];
        let ids = ball_sprites(stage, &balls, |_| 0xFF0000)?;
        Ok(Billiard3 { balls, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut Billiard3Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let [b0, b1] = &mut self.balls;
        (b0.mass, b1.mass) = (self.p.mass0, self.p.mass1);
        b0.advance();
        b1.advance();
        collide(b0, b1, Response::BILLIARD4);
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        for b in &mut self.balls {
            walls.bounce(&mut b.pos, &mut b.vel, Point::new(b.radius, b.radius), self.p.bounce);
        }
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}

/// Billiard4: Billiard3 refactored, the four rotations done by one `rotate(x, y, sin, cos,
/// reverse)` helper returning a Point, and the walls using `bounce`. The behaviour is the
/// same, frame for frame, on the same 800 × 600 stage.
pub struct Billiard4;

impl Variant for Billiard4 {
    type Base = Billiard3;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-billiard4",
        "Billiard4",
        11,
        "Billiard3 refactored with a rotate() helper",
    )
    .size(800.0, 600.0);
    const PARAMS: Billiard3Params = Billiard3Params::BOOK;
}

crate::params! {
    /// MultiBilliard's and MultiBilliard2's constants.
    pub struct MultiBilliardParams {
        /// Number of balls.
        pub count: usize = 20 => restart("Balls", 1.0, 60.0, 1.0);
        /// Wall bounce.
        pub bounce: f64 = -1.0 => live("Wall bounce", -1.0, 0.0, 0.05);
        /// Resolve only approaching pairs (not in the book).
        pub approach_only: bool = false
            => live("Only approaching pairs (not in the book)", 0.0, 1.0, 1.0);
        /// Radii are 20 plus up to this (MultiBilliard: 20).
        pub radius_range: f64 = 50.0;
        /// MultiBilliard's layout: ball i at (i·100, i·50) instead of a random position.
        pub grid: bool = false;
        /// How a colliding pair is moved apart (MultiBilliard: by the new velocities).
        pub separation: Separation = Separation::Overlap;
    }
}

/// MultiBilliard: `count` = 8 red balls, radius ∈ [20, 40) and mass = radius, ball i at
/// (i·100, i·50) with v ∈ [−5, 5)² (per ball: radius, vx, vy). Each frame every ball moves and
/// bounces off the walls (`bounce` −1), then every pair (j > i) goes through Billiard4's
/// `checkCollision`, which moves a colliding pair apart by its new velocities.
///
/// The book spaces the balls "to ensure that they were not touching each other to start
/// with", which needs a stage at least 740 px wide: on 550 × 400, balls 6 and 7 would start
/// off the right edge, the first wall check would put them on it 50 px apart, and they would
/// mostly stay stuck together. So this demo runs on 800 × 600 (the size of the book's own setup
/// example), where all eight fit (ball 0, pushed in from the corner, may graze ball 1 for a
/// frame or two). Crowded balls can still stick now and then (the
/// book's "potential problem"); `approach_only` (not in the book) unsticks them, and
/// MultiBilliard2's overlap fix is the book's answer.
pub struct MultiBilliard;

impl Variant for MultiBilliard {
    type Base = MultiBilliard2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-multi-billiard",
        "MultiBilliard",
        11,
        "8 balls colliding, mass equal to radius",
    )
    .size(800.0, 600.0);
    const PARAMS: MultiBilliardParams = MultiBilliardParams {
        count: 8,
        radius_range: 20.0,
        grid: true,
        separation: Separation::Velocity,
        ..MultiBilliardParams::BOOK
    };
}

/// MultiBilliard2: `count` = 20 red balls, radius ∈ [20, 70) and mass = radius, at random
/// positions (they may start overlapping) with v ∈ [−5, 5)². Each frame every ball moves and
/// bounces off the walls (`bounce` −1), then every pair (j > i) collides with the book's
/// momentum exchange and the overlap-separation fix.
///
/// MultiBilliard is the same code with the book's first layout and Billiard4's separation
/// (`count`, `radius_range`, `grid`, `separation`).
///
/// The book's `checkCollision` resolves any overlapping pair, approaching or not, so crowded
/// balls can "freak out" for a few frames; `approach_only` turns on the usual fix (only
/// pairs moving together), which the book does not have.
#[derive(Debug)]
pub struct MultiBilliard2 {
    /// The balls' physics.
    pub balls: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: MultiBilliardParams,
}

impl BookDemo for MultiBilliard2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-multi-billiard2",
        "MultiBilliard2",
        11,
        "20 random balls with the overlap-separation fix",
    );
    type Params = MultiBilliardParams;

    fn new(stage: &mut Stage<Self>, p: MultiBilliardParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut balls = Vec::with_capacity(p.count);
        for i in 0..p.count {
            let radius = stage.random() * p.radius_range + 20.0;
            let (x, y) = if p.grid {
                (i as f64 * 100.0, i as f64 * 50.0)
            } else {
                (stage.random() * w, stage.random() * h)
            };
            let (vx, vy) = (stage.random() * 10.0 - 5.0, stage.random() * 10.0 - 5.0);
            balls.push(Body::new(x, y, radius).with_mass(radius).with_velocity(vx, vy));
        }
        let ids = ball_sprites(stage, &balls, |_| 0xFF0000)?;
        Ok(MultiBilliard2 { balls, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut MultiBilliardParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        for b in &mut self.balls {
            b.advance();
            let half = Point::new(b.radius, b.radius);
            walls.bounce(&mut b.pos, &mut b.vel, half, self.p.bounce);
        }
        let response = Response {
            separation: self.p.separation,
            approach_only: self.p.approach_only,
            ..Response::BOOK
        };
        collide_all(&mut self.balls, response);
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}
