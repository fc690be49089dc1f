//! Chapter 11, billiard-ball physics.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::collision::billiard::{Response, collide_all};
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// MultiBilliard2's constants.
    pub struct MultiBilliardParams {
        /// Number of balls.
        pub count: usize = 20 => restart("Balls", 1.0, 60.0, 1.0);
        /// Wall bounce.
        pub bounce: f64 = -1.0 => live("Wall bounce", -1.0, 0.0, 0.05);
        /// Resolve only approaching pairs (not in the book).
        pub approach_only: bool = false
            => live("Only approaching pairs (not in the book)", 0.0, 1.0, 1.0);
    }
}

/// MultiBilliard2: `count` = 20 red balls, radius ∈ [20, 70) and mass = radius, at random
/// positions (they may start overlapping) with v ∈ [−5, 5)². Each frame every ball moves and
/// bounces off the walls (`bounce` −1), then every pair (j > i) collides with the book's
/// momentum exchange and the overlap-separation fix.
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
        for _ in 0..p.count {
            let radius = stage.random() * 50.0 + 20.0;
            let (x, y) = (stage.random() * w, stage.random() * h);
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
        let response = Response { approach_only: self.p.approach_only, ..Response::BOOK };
        collide_all(&mut self.balls, response);
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}
