//! Chapter 10, coordinate rotation and bouncing off angles.

use crate::helpers::{Ball, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::collision::angle_bounce::AngledLine;
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// AngleBounceFinal's constants.
    pub struct AngleBounceParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.3 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a bounce.
        pub bounce: f64 = -0.6 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// AngleBounceFinal: a red ball (r = 40) from (100, 100) falls (`gravity` 0.3) onto a 300 px
/// line at (50, 200) whose rotation follows the mouse, `(W/2 − mouseX) · 0.1` degrees. Each
/// frame: tilt the line, move, bounce off the walls (`bounce` −0.6), then bounce off the line
/// only when the ball's centre is inside the line's `getBounds` x-range and it was above the
/// line last frame.
///
/// The book prints no listing for this class; as the spec recommends, the walls are
/// MultiAngleBounce's (checked before the line) with its constants.
#[derive(Debug)]
pub struct AngleBounceFinal {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The line sprite.
    pub line: ObjectId,
    /// The constants.
    pub p: AngleBounceParams,
}

impl BookDemo for AngleBounceFinal {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-final",
        "AngleBounceFinal",
        10,
        "Bounds check plus walls and the under-the-line fix",
    )
    .mouse("move the mouse left/right to tilt the line");
    type Params = AngleBounceParams;

    fn new(stage: &mut Stage<Self>, p: AngleBounceParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        let line = sprite(stage, |g| {
            g.line_style(1.0, 0, 1.0);
            g.line_to(300.0, 0.0);
        })?;
        let l = stage.get_mut(line)?;
        l.set_position(50.0, 200.0);
        l.set_rotation(30.0);
        Ok(AngleBounceFinal { ball, line, p })
    }

    fn params_mut(&mut self) -> Option<&mut AngleBounceParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let rotation = (stage.stage_width() / 2.0 - stage.mouse_position().x) * 0.1;
        let line = stage.get_mut(self.line)?;
        line.set_rotation(rotation);
        let surface =
            AngledLine::segment(Point::new(line.x(), line.y()), line.rotation(), 0.0, 300.0, 1.0);
        self.ball.vel.y += self.p.gravity;
        let mut pos = self.ball.advance(stage)?;
        let (half, vel) = (self.ball.half(), &mut self.ball.vel);
        Bounds::stage(stage.stage_width(), stage.stage_height()).bounce(
            &mut pos,
            vel,
            half,
            self.p.bounce,
        );
        surface.bounce(&mut pos, vel, half.y, self.p.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}
