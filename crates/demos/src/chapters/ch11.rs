//! Chapter 11, billiard-ball physics.

use crate::helpers::{ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, Overlay, ParamSpec};
use kinetica_core::collision::billiard::{Response, collide_all};
use kinetica_core::motion::Body;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, ObjectId, Stage};

/// MultiBilliard2: `count` = 20 red balls, radius ∈ [20, 70) and mass = radius, at random
/// positions (they may start overlapping) with v ∈ [−5, 5)². Each frame every ball moves and
/// bounces off the walls (`bounce` −1), then every pair (j > i) collides with the book's
/// momentum exchange and the overlap-separation fix.
///
/// The book's `checkCollision` resolves any overlapping pair, approaching or not, so crowded
/// balls can "freak out" for a few frames; `approach_only` = 1 turns on the usual fix (only
/// pairs moving together), which the book does not have.
#[derive(Debug, Default)]
pub struct MultiBilliard2 {
    /// The balls' physics.
    pub balls: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// Number of balls.
    pub count: usize,
    /// Wall bounce.
    pub bounce: f64,
    /// 1 = resolve only approaching pairs.
    pub approach_only: bool,
}

impl Demo for MultiBilliard2 {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        for _ in 0..self.count {
            let radius = stage.random() * 50.0 + 20.0;
            let (x, y) = (stage.random() * w, stage.random() * h);
            let (vx, vy) = (stage.random() * 10.0 - 5.0, stage.random() * 10.0 - 5.0);
            self.balls.push(Body::new(x, y, radius).with_mass(radius).with_velocity(vx, vy));
        }
        self.ids = ball_sprites(stage, &self.balls, |_| 0xFF0000)?;
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        for b in &mut self.balls {
            b.advance();
            let half = kinetica_core::geom::Point::new(b.radius, b.radius);
            walls.bounce(&mut b.pos, &mut b.vel, half, self.bounce);
        }
        let response = Response { approach_only: self.approach_only, ..Response::BOOK };
        collide_all(&mut self.balls, response);
        Ok(sync(stage, &self.ids, &self.balls)?)
    }
}

impl BookDemo for MultiBilliard2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch11-multi-billiard2",
        "MultiBilliard2",
        11,
        "20 random balls with the overlap-separation fix",
    )
    .params(&[
        ParamSpec::new("count", "Balls", 1.0, 60.0, 20.0, 1.0).restarting(),
        ParamSpec::new("bounce", "Wall bounce", -1.0, 0.0, -1.0, 0.05),
        ParamSpec::new(
            "approach_only",
            "Only approaching pairs (not in the book)",
            0.0,
            1.0,
            0.0,
            1.0,
        ),
    ]);

    fn set_param(&mut self, name: &str, value: f64) {
        match name {
            "count" => self.count = value as usize,
            "bounce" => self.bounce = value,
            "approach_only" => self.approach_only = value >= 0.5,
            _ => {}
        }
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}
