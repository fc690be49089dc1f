//! Chapter 6, boundaries and friction.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, Overlay, ParamSpec};
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, Stage};

/// Bouncing: a red ball (r = 40) from the centre with vx, vy random in [−5, 5), bouncing off
/// all four walls of the live stage size with `bounce` = −1 (the book's V1 suggests −0.7).
#[derive(Debug, Default)]
pub struct Bouncing {
    /// The ball; its `vel` is the velocity.
    pub ball: Ball,
    /// Velocity factor on a wall hit.
    pub bounce: f64,
}

impl Demo for Bouncing {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        self.ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        self.ball.vel.x = stage.random() * 10.0 - 5.0;
        self.ball.vel.y = stage.random() * 10.0 - 5.0;
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.bounce);
        self.ball.set_pos(stage, pos)?;
        Ok(())
    }
}

impl BookDemo for Bouncing {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-bouncing",
        "Bouncing",
        6,
        "Ball bounces off all four walls, bounce -1",
    )
    .params(&[ParamSpec::new("bounce", "Bounce", -1.0, 0.0, -1.0, 0.05)]);

    fn set_param(&mut self, name: &str, value: f64) {
        if name == "bounce" {
            self.bounce = value;
        }
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        match self.ball.pos(stage) {
            Ok(at) => vec![Overlay::Velocity { at, velocity: self.ball.vel }],
            Err(_) => Vec::new(),
        }
    }
}
