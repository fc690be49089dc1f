//! Chapter 6, boundaries and friction.

use super::ch05::{RotationalVelocity, RotationalVelocityParams, ShipSim, ShipSimParams};
use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::friction::{damp, subtract_friction};
use kinetica_core::stage::{ListenerId, ListenerResult};
use kinetica_core::{DisplayError, Stage};

crate::params! {
    /// Fountain's constants.
    pub struct FountainParams {
        /// Number of particles.
        pub count: usize = 100 => restart("Particles", 1.0, 2000.0, 1.0);
        /// Added to vy every frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Added to vx every frame (FountainWind).
        pub wind: f64 = 0.0 => live("Wind", -1.0, 1.0, 0.01);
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
            ball.vel.x += self.p.wind;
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
    /// Bouncing's constants (with Bouncing2's gravity).
    pub struct BouncingParams {
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -1.0 => live("Bounce", -1.0, 0.0, 0.05);
        /// Added to vy every frame, before moving (Bouncing2).
        pub gravity: f64 = 0.0 => live("Gravity", 0.0, 2.0, 0.05);
        /// Start with vy = −10 and only vx random (Bouncing2's throw).
        pub toss: bool = false;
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
        ball.vel.x = stage.random() * 10.0 - 5.0;
        ball.vel.y = if p.toss { -10.0 } else { stage.random() * 10.0 - 5.0 };
        Ok(Bouncing { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut BouncingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball.vel.y += self.p.gravity;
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

crate::params! {
    /// Removal's constants.
    pub struct RemovalParams {
        /// Number of balls.
        pub count: usize = 20 => restart("Balls", 1.0, 200.0, 1.0);
    }
}

/// Removal: `count` = 20 red balls (r = 10) at random positions drifting with
/// v ∈ [−1, 1)². Every frame the array is walked backwards; a ball completely off the
/// (live) stage is removed from the display list and the array, and when none is left the
/// ENTER_FRAME listener removes itself.
///
/// Book bug: the printed loop `for (i = length − 1; i > 0; i--)` never visits ball 0, so it
/// never moves and the listener is never removed; the port loops down to 0, as intended.
#[derive(Debug)]
pub struct Removal {
    /// The balls still on the list.
    pub balls: Vec<Ball>,
    /// The ENTER_FRAME listener, registered on the document (the stage root).
    pub listener: ListenerId,
}

impl BookDemo for Removal {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-removal",
        "Removal",
        6,
        "20 drifting balls are removed once fully off-stage",
    );
    type Params = RemovalParams;

    fn new(stage: &mut Stage<Self>, p: RemovalParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let (x, y) = (stage.random() * w, stage.random() * h);
            let mut ball = Ball::new(stage, 10.0, 0xFF0000)?.at(stage, x, y)?;
            ball.vel = Point::new(stage.random() * 2.0 - 1.0, stage.random() * 2.0 - 1.0);
            balls.push(ball);
        }
        let root = stage.root();
        let listener = stage.add_event_listener(
            root,
            EventType::EnterFrame,
            move |me: &mut Self, stage, _| {
                let edges = Bounds::stage(stage.stage_width(), stage.stage_height());
                for i in (0..me.balls.len()).rev() {
                    let ball = me.balls[i];
                    if edges.is_outside(ball.advance(stage)?, ball.half()) {
                        stage.dispose(ball.id)?;
                        me.balls.remove(i);
                    }
                }
                if me.balls.is_empty() {
                    let me_listener = stage.current_listener().ok_or("inside a listener")?;
                    stage.remove_event_listener(root, EventType::EnterFrame, me_listener, false);
                }
                Ok(())
            },
        );
        Ok(Removal { balls, listener })
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.balls.iter().flat_map(|b| b.overlays(stage)).collect()
    }
}

/// FountainWind: Fountain with the wind the book suggests (`vx += wind`), 0.15 px/frame²
/// to the right; the book gives no value, this one is the port's.
pub struct FountainWind;

impl Variant for FountainWind {
    type Base = Fountain;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-fountain-wind",
        "FountainWind",
        6,
        "Fountain with wind, other directions, from a wall or the ceiling",
    );
    const PARAMS: FountainParams = FountainParams { wind: 0.15, ..FountainParams::BOOK };
}

/// ShipSim2: ShipSim with screen wrap: a ship completely off one edge (by its half width or
/// height, as `ship.width / 2` reads them) reappears just beyond the opposite one, velocity
/// kept.
pub struct ShipSim2;

impl Variant for ShipSim2 {
    type Base = ShipSim;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-ship-sim2",
        "ShipSim2",
        6,
        "ShipSim with screen wrap at the edges; black background",
    )
    .keys("LEFT/RIGHT turn, UP thrusts; fly off an edge")
    .background(0x000000);
    const PARAMS: ShipSimParams = ShipSimParams { wrap: true, ..ShipSimParams::BOOK };
}

/// BouncingDamped: Bouncing with `bounce = −0.7`: each wall hit loses energy.
pub struct BouncingDamped;

impl Variant for BouncingDamped {
    type Base = Bouncing;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-bouncing-damped",
        "BouncingDamped",
        6,
        "Bouncing with bounce -0.7: energy lost on each hit",
    );
    const PARAMS: BouncingParams = BouncingParams { bounce: -0.7, ..BouncingParams::BOOK };
}

/// Bouncing2: Bouncing plus gravity: each frame `vy += gravity` (0.5), move, then bounce
/// with `bounce` −0.7; the ball starts at the centre with vx ∈ [−5, 5) and vy = −10. The
/// listing is online only; its constants are the ones chapter 7's DragAndMove1 inherits.
pub struct Bouncing2;

impl Variant for Bouncing2 {
    type Base = Bouncing;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-bouncing2",
        "Bouncing2",
        6,
        "Bouncing plus gravity (listing online only; constants inferred)",
    );
    const PARAMS: BouncingParams = BouncingParams { bounce: -0.7, gravity: 0.5, toss: true };
}

crate::params! {
    /// The friction demos' constants.
    pub struct FrictionParams {
        /// Subtracted from the speed (Friction1) or the factor kept (Friction2).
        pub friction: f64 = 0.1 => live("Friction", 0.0, 1.0, 0.01);
        /// `v *= friction` instead of subtracting from the speed (Friction2).
        pub multiply: bool = false;
    }
}

/// Friction1: a red ball at the centre with v ∈ [−5, 5)², no bounds. Every frame the speed
/// loses `friction` = 0.1 (to 0, never below) keeping its direction: `speed = |v|`,
/// `angle = atan2(vy, vx)`, `v = (cos, sin) · max(speed − friction, 0)`, then move. "The
/// right way": it glides to a stop in a straight line.
#[derive(Debug)]
pub struct Friction1 {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The constants.
    pub p: FrictionParams,
}

impl BookDemo for Friction1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-friction1",
        "Friction1",
        6,
        "Subtractive friction 0.1 brings the ball to a stop",
    );
    type Params = FrictionParams;

    fn new(stage: &mut Stage<Self>, p: FrictionParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(stage.random() * 10.0 - 5.0, stage.random() * 10.0 - 5.0);
        Ok(Friction1 { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut FrictionParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if self.p.multiply {
            damp(&mut self.ball.vel, self.p.friction);
        } else {
            subtract_friction(&mut self.ball.vel, self.p.friction);
        }
        self.ball.advance(stage)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

/// Friction2: Friction1 with the quick way, `vx *= friction; vy *= friction` (0.9): the ball
/// slows the same way, never quite stopping.
pub struct Friction2;

impl Variant for Friction2 {
    type Base = Friction1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-friction2",
        "Friction2",
        6,
        "Multiplicative friction 0.9 slows the ball",
    );
    const PARAMS: FrictionParams = FrictionParams { friction: 0.9, multiply: true };
}

/// ShipSimFriction: ShipSim2 with `friction` = 0.97 applied after the thrust and before the
/// move: the ship drifts to a stop, and under constant thrust tops out at 6.47 px per frame.
///
/// Book bug: its printed wrap puts a ship leaving on the right at `right + width / 2`, just
/// outside the edge it left; the port uses ShipSim2's wrap, as the text intends.
pub struct ShipSimFriction;

impl Variant for ShipSimFriction {
    type Base = ShipSim;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-ship-sim-friction",
        "ShipSimFriction",
        6,
        "ShipSim2 with friction 0.97; black background",
    )
    .keys("LEFT/RIGHT turn, UP thrusts; let go and it drifts to a stop")
    .background(0x000000);
    const PARAMS: ShipSimParams = ShipSimParams { wrap: true, friction: 0.97, thrust: 0.2 };
}

/// RotationalVelocityFriction: chapter 5's spinning arrow with `vr *= friction` each frame
/// (the book suggests it; 0.97 is the port's value): the spin slows to a stop.
pub struct RotationalVelocityFriction;

impl Variant for RotationalVelocityFriction {
    type Base = RotationalVelocity;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch06-rotational-velocity-friction",
        "RotationalVelocityFriction",
        6,
        "Spinning arrow slowed by `vr *= friction`",
    );
    const PARAMS: RotationalVelocityParams =
        RotationalVelocityParams { friction: 0.97, ..RotationalVelocityParams::BOOK };
}
