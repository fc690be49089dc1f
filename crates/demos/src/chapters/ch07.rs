//! Chapter 7, user interaction: dragging and throwing.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::Stage;
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::throw::VelocityTracker;
use kinetica_core::stage::ListenerResult;

crate::params! {
    /// Throwing's constants.
    pub struct ThrowingParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// Throwing: a red ball (r = 40) from the centre with vx ∈ [−5, 5), vy = −10, falling under
/// `gravity` = 0.5 and bouncing off the walls with `bounce` = −0.7. Pressing the ball drags
/// it; while dragged the frame only tracks its velocity (`v = pos − old`), so releasing it
/// throws it with the last frame's motion.
///
/// The book swaps two ENTER_FRAME handlers in the mouse handlers; here `tracker` picks the
/// branch, which runs in the same frames.
#[derive(Debug)]
pub struct Throwing {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The drag's velocity sampler, while dragging.
    pub tracker: Option<VelocityTracker>,
    /// The constants.
    pub p: ThrowingParams,
}

impl BookDemo for Throwing {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-throwing",
        "Throwing",
        7,
        "Drag the ball and throw it; it falls and bounces",
    )
    .mouse("drag the ball and let go while moving");
    type Params = ThrowingParams;

    fn new(stage: &mut Stage<Self>, p: ThrowingParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(stage.random() * 10.0 - 5.0, -10.0);
        stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            me.tracker = Some(VelocityTracker::new(me.ball.pos(stage)?));
            Ok(stage.start_drag(me.ball.id, false, None)?)
        });
        Ok(Throwing { ball, tracker: None, p })
    }

    fn params_mut(&mut self) -> Option<&mut ThrowingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if let Some(tracker) = &mut self.tracker {
            self.ball.vel = tracker.track(self.ball.pos(stage)?);
            return Ok(());
        }
        self.ball.vel.y += self.p.gravity;
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp && self.tracker.take().is_some() {
            stage.stop_drag();
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}
