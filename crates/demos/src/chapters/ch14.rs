//! Chapter 14, inverse kinematics: dragging and reaching.

use crate::helpers::{Ball, place_segment, segment_sprite};
use crate::registry::{BookDemo, DemoInfo, Overlay, ParamSpec};
use kinetica_core::kinematics::{BouncingBall, Segment, reach_chain, touches};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, ObjectId, Stage};

/// PlayBall: an arm of six `Segment(50, 10)`s whose base (the last segment) is fixed at the
/// bottom centre reaches for a red ball (r = 40) that starts at (0, 0) with vx = 10 and
/// bounces around under `gravity` 0.5 with `bounce` −0.9. Each frame: move the ball, reach
/// for its centre, re-assemble the arm from the base, then `checkHit`: when the tip is
/// inside the ball it gets a random sideways nudge and an upward kick of 1.
#[derive(Debug, Default)]
pub struct PlayBall {
    /// The arm; `segments[0]` is the free tip, the last one the base.
    pub segments: Vec<Segment>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The ball's physics.
    pub ball: Option<BouncingBall>,
    /// Its sprite.
    pub sprite: Ball,
    /// Added to vy each frame.
    pub gravity: f64,
    /// Velocity factor on a wall hit.
    pub bounce: f64,
}

impl Demo for PlayBall {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = BouncingBall::play_ball();
        self.sprite = Ball::new(stage, ball.radius, 0xFF0000)?.at(stage, ball.x, ball.y)?;
        self.ball = Some(ball);
        self.segments = vec![Segment::new(50.0, 10.0); 6];
        if let Some(base) = self.segments.last_mut() {
            *base = base.at(stage.stage_width() / 2.0, stage.stage_height());
        }
        for seg in &self.segments {
            self.ids.push(segment_sprite(stage, seg)?);
        }
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = self.ball.as_mut().ok_or("not started")?;
        ball.step(self.gravity, self.bounce, stage.stage_width(), stage.stage_height());
        reach_chain(&mut self.segments, ball.position());
        let tip = self.segments[0].pin();
        if touches(tip, ball) {
            let nudge = stage.random();
            ball.kick_if_touched(tip, nudge);
        }
        self.sprite.set_pos(stage, ball.position())?;
        for (&id, seg) in self.ids.iter().zip(&self.segments) {
            place_segment(stage, id, seg)?;
        }
        Ok(())
    }
}

impl BookDemo for PlayBall {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-play-ball",
        "PlayBall",
        14,
        "Arm reaches for a bouncing ball and kicks it on contact",
    )
    .params(&[
        ParamSpec::new("gravity", "Gravity", 0.0, 2.0, 0.5, 0.05),
        ParamSpec::new("bounce", "Bounce", -1.0, 0.0, -0.9, 0.05),
    ]);

    fn set_param(&mut self, name: &str, value: f64) {
        match name {
            "gravity" => self.gravity = value,
            "bounce" => self.bounce = value,
            _ => {}
        }
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.map_or_else(Vec::new, |b| {
            let v = kinetica_core::geom::Point::new(b.vx, b.vy);
            vec![Overlay::Velocity { at: b.position(), velocity: v }]
        })
    }
}
