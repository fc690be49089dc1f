//! Chapter 5, velocity and acceleration.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, ParamSpec};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, Stage};

/// Velocity1: a red ball (r = 40) from (50, 100) moving right at `vx` = 5 px per frame; it
/// leaves the stage and never comes back.
#[derive(Debug, Default)]
pub struct Velocity1 {
    /// The ball.
    pub ball: Ball,
    /// Pixels per frame.
    pub vx: f64,
}

impl Demo for Velocity1 {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?;
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = stage.get_mut(self.ball.id)?;
        ball.set_x(ball.x() + self.vx);
        Ok(())
    }
}

impl BookDemo for Velocity1 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch05-velocity1", "Velocity1", 5, "Ball moves right at a constant vx=5")
            .params(&[ParamSpec::new("vx", "Velocity x", -20.0, 20.0, 5.0, 0.5)]);

    fn set_param(&mut self, name: &str, value: f64) {
        if name == "vx" {
            self.vx = value;
        }
    }
}
