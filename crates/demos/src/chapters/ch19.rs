//! Chapter 19, tips and tricks: time-based animation.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::time::FrameClock;
use kinetica_core::stage::ListenerResult;
use kinetica_core::Stage;

crate::params! {
    /// TimeBased's constants.
    pub struct TimeBasedParams {
        /// The frame rate to run at.
        pub fps: f64 = 10.0 => restart("Frame rate", 1.0, 120.0, 1.0);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// TimeBased: a red ball (r = 40) from the centre with a velocity of (300, −300) px per
/// **second**, moved each frame by `v · elapsed`, the `getTimer()` time since the last
/// frame, and bouncing off the walls with `bounce` −0.7. The stage runs at 10 fps (the
/// book's `stage.frameRate = 10`); restart it at another `fps` and the ball keeps the same
/// speed.
#[derive(Debug)]
pub struct TimeBased {
    /// The ball; `vel` is in px per second.
    pub ball: Ball,
    /// The `getTimer()` reading of the last frame.
    pub clock: FrameClock,
    /// The constants.
    pub p: TimeBasedParams,
}

impl BookDemo for TimeBased {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-time-based",
        "TimeBased",
        19,
        "Runs at 10 fps (adjustable): bouncing ball with velocity in px/s",
    )
    .frame_rate(10.0);
    type Params = TimeBasedParams;

    fn new(stage: &mut Stage<Self>, p: TimeBasedParams) -> DemoResult<Self> {
        stage.set_frame_rate(p.fps)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(300.0, -300.0);
        Ok(TimeBased { ball, clock: FrameClock::new(stage.get_timer()), p })
    }

    fn params_mut(&mut self) -> Option<&mut TimeBasedParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let dt = self.clock.elapsed_seconds(stage.get_timer());
        let mut pos = self.ball.pos(stage)? + self.ball.vel * dt;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        // Shown per frame, like every other demo's overlay: px/s times the frame time.
        let per_frame = self.ball.vel * (1.0 / stage.frame_rate());
        self.ball
            .pos(stage)
            .map(|at| vec![Overlay::Velocity { at, velocity: per_frame }])
            .unwrap_or_default()
    }
}
