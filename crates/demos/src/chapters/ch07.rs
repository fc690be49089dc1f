//! Chapter 7, user interaction: dragging and throwing.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, InputKind, Overlay, ParamSpec};
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::throw::VelocityTracker;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, Stage};

/// Throwing: a red ball (r = 40) from the centre with vx ∈ [−5, 5), vy = −10, falling under
/// `gravity` = 0.5 and bouncing off the walls with `bounce` = −0.7. Pressing the ball drags
/// it; while dragged the frame only tracks its velocity (`v = pos − old`), so releasing it
/// throws it with the last frame's motion.
///
/// The book swaps two ENTER_FRAME handlers in the mouse handlers; here `dragging` picks the
/// branch, which runs in the same frames.
#[derive(Debug, Default)]
pub struct Throwing {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// Velocity factor on a wall hit.
    pub bounce: f64,
    /// Added to vy each frame.
    pub gravity: f64,
    /// The drag's velocity sampler, while dragging.
    pub tracker: Option<VelocityTracker>,
}

impl Demo for Throwing {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        self.ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        self.ball.vel = Point::new(stage.random() * 10.0 - 5.0, -10.0);
        stage.add_event_listener(self.ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            me.tracker = Some(VelocityTracker::new(me.ball.pos(stage)?));
            Ok(stage.start_drag(me.ball.id, false, None)?)
        });
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if let Some(tracker) = &mut self.tracker {
            self.ball.vel = tracker.track(self.ball.pos(stage)?);
            return Ok(());
        }
        self.ball.vel.y += self.gravity;
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp && self.tracker.take().is_some() {
            stage.stop_drag();
        }
        Ok(())
    }
}

impl BookDemo for Throwing {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-throwing",
        "Throwing",
        7,
        "Drag the ball and throw it; it falls and bounces",
    )
    .input(InputKind::Mouse, "drag the ball and let go while moving")
    .params(&[
        ParamSpec::new("gravity", "Gravity", 0.0, 2.0, 0.5, 0.05),
        ParamSpec::new("bounce", "Bounce", -1.0, 0.0, -0.7, 0.05),
    ]);

    fn set_param(&mut self, name: &str, value: f64) {
        match name {
            "gravity" => self.gravity = value,
            "bounce" => self.bounce = value,
            _ => {}
        }
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball
            .pos(stage)
            .map(|at| vec![Overlay::Velocity { at, velocity: self.ball.vel }])
            .unwrap_or_default()
    }
}
