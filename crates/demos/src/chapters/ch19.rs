//! Chapter 19, tips and tricks: time-based animation.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::Stage;
use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::time::FrameClock;
use kinetica_core::stage::ListenerResult;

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

crate::params! {
    /// Timer2's constants.
    pub struct Timer2Params {
        /// The stage's frame rate; the book sets 1, then suggests 5 and 10.
        pub fps: f64 = 1.0 => restart("Frame rate", 1.0, 60.0, 1.0);
        /// The timer's delay in ms.
        pub delay: f64 = 20.0 => restart("Timer delay (ms)", 1.0, 1000.0, 1.0);
        /// Call `updateAfterEvent()` in the tick handler (the variant).
        pub update_after_event: bool = false;
    }
}

/// Timer2: at `stage.frameRate = 1` a `Timer(20)` moves a red ball (r = 40, from x = 0,
/// y = H/2) `vx` = 5 px per tick. Flash delivers at most 10 ticks a frame, so the ball
/// jumps about 50 px once a second: the screen is only redrawn at the frame.
#[derive(Debug)]
pub struct Timer2 {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: Timer2Params,
}

impl BookDemo for Timer2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer2",
        "Timer2",
        19,
        "At 1 fps, a 20 ms timer moves the ball in jumps",
    )
    .frame_rate(1.0);
    type Params = Timer2Params;

    fn new(stage: &mut Stage<Self>, p: Timer2Params) -> DemoResult<Self> {
        stage.set_frame_rate(p.fps)?;
        let h = stage.stage_height();
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 0.0, h / 2.0)?;
        ball.vel.x = 5.0;
        let timer = stage.create_timer(p.delay, 0)?;
        stage.add_event_listener(timer, EventType::Timer, |me: &mut Self, stage, _| {
            let b = stage.get_mut(me.ball.id)?;
            b.set_x(b.x() + me.ball.vel.x);
            if me.p.update_after_event {
                stage.update_after_event();
            }
            Ok(())
        });
        stage.start_timer(timer)?;
        Ok(Timer2 { ball, p })
    }
}

/// Timer2 with `event.updateAfterEvent()` in the tick handler: the screen is redrawn after
/// every tick, so the ball glides 5 px at a time instead of jumping, though it is still
/// slow because Flash caps the ticks per frame (about 10 at 1 fps).
pub struct Timer2UpdateAfterEvent;

impl Variant for Timer2UpdateAfterEvent {
    type Base = Timer2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer2-update-after-event",
        "Timer2UpdateAfterEvent",
        19,
        "Timer2 with updateAfterEvent: smoother, but still slow",
    )
    .frame_rate(1.0);
    const PARAMS: Timer2Params = Timer2Params { update_after_event: true, ..Timer2Params::BOOK };
}
