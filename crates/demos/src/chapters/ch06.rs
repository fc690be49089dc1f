//! Chapter 6, boundaries and friction.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{DisplayError, Stage};

crate::params! {
    /// Fountain's constants.
    pub struct FountainParams {
        /// Number of particles.
        pub count: usize = 100 => restart("Particles", 1.0, 2000.0, 1.0);
        /// Added to vy every frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
    }
}

/// Fountain: `count` = 100 particles (`Ball(2)` in random colours) spray up from the bottom
/// centre with vx ∈ [−1, 1), vy ∈ (−20, −10] under `gravity` = 0.5; one that is completely
/// off the (live) stage starts over at the bottom centre with a new random velocity.
#[derive(Debug)]
pub struct Fountain {
    /// The particles.
    pub balls: Vec<Ball>,
    /// The constants.
    pub p: FountainParams,
}

fn launch<S>(stage: &mut Stage<S>, ball: &mut Ball) -> Result<(), DisplayError> {
    let start = Point::new(stage.stage_width() / 2.0, stage.stage_height());
    ball.set_pos(stage, start)?;
    ball.vel = Point::new(stage.random() * 2.0 - 1.0, stage.random() * -10.0 - 10.0);
    Ok(())
}

impl BookDemo for Fountain {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-fountain",
        "Fountain",
        6,
        "100 particles spray up under gravity, respawning once off-stage",
    );
    type Params = FountainParams;

    fn new(stage: &mut Stage<Self>, p: FountainParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            // `Math.random() * 0xffffffff` as a uint colour: the low 24 bits are the RGB.
            let color = (stage.random() * f64::from(u32::MAX)) as u32 & 0xFF_FFFF;
            let mut ball = Ball::new(stage, 2.0, color)?;
            launch(stage, &mut ball)?;
            balls.push(ball);
        }
        Ok(Fountain { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut FountainParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let edges = Bounds::stage(stage.stage_width(), stage.stage_height());
        for ball in &mut self.balls {
            ball.vel.y += self.p.gravity;
            let pos = ball.advance(stage)?;
            if edges.is_outside(pos, ball.half()) {
                launch(stage, ball)?;
            }
        }
        Ok(())
    }
}

crate::params! {
    /// Bouncing's constant.
    pub struct BouncingParams {
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -1.0 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// Bouncing: a red ball (r = 40) from the centre with vx, vy random in [−5, 5), bouncing off
/// all four walls of the live stage size with `bounce` = −1 (the book's V1 suggests −0.7).
#[derive(Debug)]
pub struct Bouncing {
    /// The ball; its `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: BouncingParams,
}

impl BookDemo for Bouncing {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-bouncing",
        "Bouncing",
        6,
        "Ball bounces off all four walls, bounce -1",
    );
    type Params = BouncingParams;

    fn new(stage: &mut Stage<Self>, p: BouncingParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(stage.random() * 10.0 - 5.0, stage.random() * 10.0 - 5.0);
        Ok(Bouncing { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut BouncingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        self.ball.set_pos(stage, pos)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}
