//! Chapter 14, inverse kinematics: dragging and reaching.

use crate::helpers::{Ball, place_segment, segment_sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::geom::Point;
use kinetica_core::kinematics::{BouncingBall, Segment, reach_chain, touches};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// PlayBall's constants.
    pub struct PlayBallParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.9 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// PlayBall: an arm of six `Segment(50, 10)`s whose base (the last segment) is fixed at the
/// bottom centre reaches for a red ball (r = 40) that starts at (0, 0) with vx = 10 and
/// bounces around under `gravity` 0.5 with `bounce` −0.9. Each frame: move the ball, reach
/// for its centre, re-assemble the arm from the base, then `checkHit`: when the tip is
/// inside the ball it gets a random sideways nudge and an upward kick of 1.
#[derive(Debug)]
pub struct PlayBall {
    /// The arm; `segments[0]` is the free tip, the last one the base.
    pub segments: Vec<Segment>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The ball's physics.
    pub ball: BouncingBall,
    /// Its sprite.
    pub sprite: Ball,
    /// The constants.
    pub p: PlayBallParams,
}

impl BookDemo for PlayBall {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-play-ball",
        "PlayBall",
        14,
        "Arm reaches for a bouncing ball and kicks it on contact",
    );
    type Params = PlayBallParams;

    fn new(stage: &mut Stage<Self>, p: PlayBallParams) -> DemoResult<Self> {
        let ball = BouncingBall::play_ball();
        let sprite = Ball::new(stage, ball.radius, 0xFF0000)?.at(stage, ball.x, ball.y)?;
        let mut segments = vec![Segment::new(50.0, 10.0); 6];
        if let Some(base) = segments.last_mut() {
            *base = base.at(stage.stage_width() / 2.0, stage.stage_height());
        }
        let ids =
            segments.iter().map(|seg| segment_sprite(stage, seg)).collect::<Result<_, _>>()?;
        Ok(PlayBall { segments, ids, ball, sprite, p })
    }

    fn params_mut(&mut self) -> Option<&mut PlayBallParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = &mut self.ball;
        ball.step(self.p.gravity, self.p.bounce, stage.stage_width(), stage.stage_height());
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

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        let b = &self.ball;
        vec![Overlay::Velocity { at: b.position(), velocity: Point::new(b.vx, b.vy) }]
    }
}
