//! Chapter 5, velocity and acceleration.

use crate::helpers::{Ball, arrow, draw_ship, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::trig::{angle_to, deg_to_rad, rad_to_deg};
use kinetica_core::motion::velocity::{Ship, vector};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// Velocity1's constant.
    pub struct Velocity1Params {
        /// Pixels per frame along x.
        pub vx: f64 = 5.0 => live("Velocity x", -20.0, 20.0, 0.5);
        /// Pixels per frame along y (Velocity2's second component).
        pub vy: f64 = 0.0 => live("Velocity y", -20.0, 20.0, 0.5);
    }
}

/// Velocity1: a red ball (r = 40) from (50, 100) moving right at `vx` = 5 px per frame
/// (`vy` = 0); it leaves the stage and never comes back.
#[derive(Debug)]
pub struct Velocity1 {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: Velocity1Params,
}

impl BookDemo for Velocity1 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch05-velocity1", "Velocity1", 5, "Ball moves right at a constant vx=5");
    type Params = Velocity1Params;

    fn new(stage: &mut Stage<Self>, p: Velocity1Params) -> DemoResult<Self> {
        Ok(Velocity1 { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut Velocity1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = stage.get_mut(self.ball.id)?;
        ball.set_x(ball.x() + self.p.vx);
        ball.set_y(ball.y() + self.p.vy);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let velocity = Point::new(self.p.vx, self.p.vy);
        self.ball.pos(stage).map(|at| vec![Overlay::Velocity { at, velocity }]).unwrap_or_default()
    }
}

/// Velocity2: Velocity1 on both axes, `vx = vy = 5`: the ball moves diagonally.
pub struct Velocity2;

impl Variant for Velocity2 {
    type Base = Velocity1;
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch05-velocity2", "Velocity2", 5, "Ball moves diagonally with vx=vy=5");
    const PARAMS: Velocity1Params = Velocity1Params { vx: 5.0, vy: 5.0 };
}

crate::params! {
    /// VelocityAngle's constants.
    pub struct VelocityAngleParams {
        /// Heading in degrees, clockwise from +x.
        pub angle: f64 = 45.0 => live("Angle (degrees)", -180.0, 180.0, 1.0);
        /// Pixels per frame along the heading.
        pub speed: f64 = 3.0 => live("Speed", 0.0, 20.0, 0.5);
    }
}

/// VelocityAngle: a red ball from (50, 100) moving at `speed` = 3 along `angle` = 45°, the
/// velocity recomputed every frame as `vx = cos(angle)·speed`, `vy = sin(angle)·speed`.
///
/// Book bug: the listing computes `radians = angle · π / 2`, never uses it, and passes 45 to
/// `cos`/`sin` as radians (a 58.3° heading). The port converts with `angle · π / 180`, as the
/// text intends: vx = vy = 2.1213 px per frame.
#[derive(Debug)]
pub struct VelocityAngle {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: VelocityAngleParams,
}

impl BookDemo for VelocityAngle {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-velocity-angle",
        "VelocityAngle",
        5,
        "Velocity from an angle and a speed via cos/sin",
    );
    type Params = VelocityAngleParams;

    fn new(stage: &mut Stage<Self>, p: VelocityAngleParams) -> DemoResult<Self> {
        Ok(VelocityAngle { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut VelocityAngleParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball.vel = vector(deg_to_rad(self.p.angle), self.p.speed);
        self.ball.advance(stage)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

crate::params! {
    /// FollowMouse's and FollowMouse2's constants.
    pub struct FollowMouseParams {
        /// Pixels per frame toward the mouse (FollowMouse) or per frame² (FollowMouse2).
        pub speed: f64 = 5.0 => live("Speed (force for FollowMouse2)", 0.0, 20.0, 0.5);
        /// Accelerate toward the mouse by `speed` instead of moving at it (FollowMouse2).
        pub accelerate: bool = false;
    }
}

/// FollowMouse: the Arrow, from (0, 0), turns to the mouse every frame
/// (`rotation = atan2(dy, dx)` in degrees) and moves `speed` = 5 px along that heading.
#[derive(Debug)]
pub struct FollowMouse {
    /// The arrow.
    pub arrow: ObjectId,
    /// Its velocity (FollowMouse2 keeps it from frame to frame).
    pub vel: Point,
    /// The constants.
    pub p: FollowMouseParams,
}

impl BookDemo for FollowMouse {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-follow-mouse",
        "FollowMouse",
        5,
        "Arrow turns toward the mouse and moves at speed 5",
    )
    .mouse("move the mouse: the arrow chases it");
    type Params = FollowMouseParams;

    fn new(stage: &mut Stage<Self>, p: FollowMouseParams) -> DemoResult<Self> {
        Ok(FollowMouse { arrow: arrow(stage)?, vel: Point::ZERO, p })
    }

    fn params_mut(&mut self) -> Option<&mut FollowMouseParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let a = stage.get_mut(self.arrow)?;
        let angle = angle_to(a.position(), mouse);
        a.set_rotation(rad_to_deg(angle));
        if self.p.accelerate {
            self.vel += vector(angle, self.p.speed);
        } else {
            self.vel = vector(angle, self.p.speed);
        }
        a.set_position(a.x() + self.vel.x, a.y() + self.vel.y);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let at = stage.get(self.arrow).map_or(Point::ZERO, |a| a.position());
        vec![
            Overlay::Velocity { at, velocity: self.vel },
            Overlay::Marker { at: stage.mouse_position() },
        ]
    }
}

crate::params! {
    /// RotationalVelocity's constants.
    pub struct RotationalVelocityParams {
        /// Degrees per frame, clockwise, at the start.
        pub vr: f64 = 5.0 => restart("Rotational velocity", -30.0, 30.0, 0.5);
        /// `vr *= friction` every frame (1 = none; chapter 6's variant).
        pub friction: f64 = 1.0 => live("Friction", 0.8, 1.0, 0.01);
    }
}

/// RotationalVelocity: the Arrow at the stage centre spins `vr` = 5° per frame, clockwise;
/// `rotation` reads back in (−180, 180] as Flash normalises it.
#[derive(Debug)]
pub struct RotationalVelocity {
    /// The arrow.
    pub arrow: ObjectId,
    /// The current spin, degrees per frame.
    pub vr: f64,
    /// The constants.
    pub p: RotationalVelocityParams,
}

impl BookDemo for RotationalVelocity {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-rotational-velocity",
        "RotationalVelocity",
        5,
        "Arrow spins 5 degrees per frame",
    );
    type Params = RotationalVelocityParams;

    fn new(stage: &mut Stage<Self>, p: RotationalVelocityParams) -> DemoResult<Self> {
        let arrow = arrow(stage)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(arrow)?.set_position(w / 2.0, h / 2.0);
        Ok(RotationalVelocity { arrow, vr: p.vr, p })
    }

    fn params_mut(&mut self) -> Option<&mut RotationalVelocityParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.vr *= self.p.friction;
        let a = stage.get_mut(self.arrow)?;
        a.set_rotation(a.rotation() + self.vr);
        Ok(())
    }
}

crate::params! {
    /// Acceleration1's constant.
    pub struct Acceleration1Params {
        /// Added to vx every frame.
        pub ax: f64 = 0.2 => live("Acceleration x", -1.0, 1.0, 0.05);
    }
}

/// Acceleration1: a red ball from (50, 100) at rest, `vx += ax` (0.2) then `x += vx` every
/// frame: it speeds up to the right.
#[derive(Debug)]
pub struct Acceleration1 {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The constants.
    pub p: Acceleration1Params,
}

impl BookDemo for Acceleration1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-acceleration1",
        "Acceleration1",
        5,
        "Ball accelerates to the right, ax=0.2",
    );
    type Params = Acceleration1Params;

    fn new(stage: &mut Stage<Self>, p: Acceleration1Params) -> DemoResult<Self> {
        Ok(Acceleration1 { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut Acceleration1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball.vel.x += self.p.ax;
        self.ball.advance(stage)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

crate::params! {
    /// The keyboard-acceleration family's constants (Acceleration2 and its successors).
    pub struct KeyAccelerationParams {
        /// The acceleration a held arrow key gives, pixels per frame².
        pub force: f64 = 0.2 => live("Key force", 0.0, 1.0, 0.05);
        /// Added to vy every frame (Gravity).
        pub gravity: f64 = 0.0 => live("Gravity", 0.0, 1.0, 0.01);
        /// Subtracted from vy every frame: a balloon's lift (GravityLiftWind).
        pub lift: f64 = 0.0 => live("Lift", 0.0, 1.0, 0.01);
        /// Added to vx every frame (GravityLiftWind).
        pub wind: f64 = 0.0 => live("Wind", -1.0, 1.0, 0.01);
        /// UP and DOWN accelerate on y too (Acceleration3 on).
        pub vertical: bool = false;
    }
}

/// Acceleration2: a red ball at the centre; stage KEY_DOWN LEFT sets `ax = −0.2`, RIGHT
/// `ax = 0.2`, and any KEY_UP sets it back to 0. Every frame `vx += ax; x += vx`: no bounds,
/// no friction. Its successors (Acceleration3, Gravity, GravityLiftWind) share this code.
#[derive(Debug)]
pub struct Acceleration2 {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The acceleration the keys give.
    pub acc: Point,
    /// The constants.
    pub p: KeyAccelerationParams,
}

impl BookDemo for Acceleration2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-acceleration2",
        "Acceleration2",
        5,
        "Left/right arrow keys set the horizontal acceleration",
    )
    .keys("hold LEFT or RIGHT to accelerate");
    type Params = KeyAccelerationParams;

    fn new(stage: &mut Stage<Self>, p: KeyAccelerationParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        Ok(Acceleration2 { ball, acc: Point::ZERO, p })
    }

    fn params_mut(&mut self) -> Option<&mut KeyAccelerationParams> {
        Some(&mut self.p)
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data() else { return Ok(()) };
        if event.kind() == EventType::KeyUp {
            self.acc = Point::ZERO;
            return Ok(());
        }
        let force = self.p.force;
        match key.key_code {
            Keyboard::LEFT => self.acc.x = -force,
            Keyboard::RIGHT => self.acc.x = force,
            Keyboard::UP if self.p.vertical => self.acc.y = -force,
            Keyboard::DOWN if self.p.vertical => self.acc.y = force,
            _ => {}
        }
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let vel = &mut self.ball.vel;
        vel.x += self.acc.x + self.p.wind;
        vel.y += self.acc.y;
        vel.y += self.p.gravity - self.p.lift;
        self.ball.advance(stage)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

/// Acceleration3: Acceleration2 on both axes, UP `ay = −0.2`, DOWN `ay = 0.2`; any KEY_UP
/// clears both.
pub struct Acceleration3;

impl Variant for Acceleration3 {
    type Base = Acceleration2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-acceleration3",
        "Acceleration3",
        5,
        "Arrow keys accelerate the ball on both axes",
    )
    .keys("hold the arrow keys to accelerate");
    const PARAMS: KeyAccelerationParams =
        KeyAccelerationParams { vertical: true, ..KeyAccelerationParams::BOOK };
}

/// Gravity: Acceleration3 plus `vy += gravity` (0.1) after the keys' acceleration, "the
/// physics of the old Lunar Lander game".
pub struct Gravity;

impl Variant for Gravity {
    type Base = Acceleration2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-gravity",
        "Gravity",
        5,
        "Acceleration3 plus gravity 0.1 (\"Lunar Lander physics\")",
    )
    .keys("UP fights gravity, LEFT/RIGHT steer");
    const PARAMS: KeyAccelerationParams =
        KeyAccelerationParams { vertical: true, gravity: 0.1, ..KeyAccelerationParams::BOOK };
}

/// GravityLiftWind: Gravity with the two forces the book asks the reader to add, a lift of
/// 0.12 (slightly stronger than gravity, so the "balloon" rises) and a wind of 0.05 on x.
/// The book gives no values; these are the port's.
pub struct GravityLiftWind;

impl Variant for GravityLiftWind {
    type Base = Acceleration2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-gravity-lift-wind",
        "GravityLiftWind",
        5,
        "Gravity with lift (upward force) and wind (an x force)",
    )
    .keys("the arrow keys add their force to gravity, lift and wind");
    const PARAMS: KeyAccelerationParams = KeyAccelerationParams {
        vertical: true,
        gravity: 0.1,
        lift: 0.12,
        wind: 0.05,
        ..KeyAccelerationParams::BOOK
    };
}

/// FollowMouse2: FollowMouse with a force instead of a speed: every frame the heading to the
/// mouse gives `a = (cos, sin) · force` (0.5, the `speed` slider), `v += a`, and the velocity
/// persists. With no friction the arrow overshoots and orbits the mouse.
pub struct FollowMouse2;

impl Variant for FollowMouse2 {
    type Base = FollowMouse;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-follow-mouse2",
        "FollowMouse2",
        5,
        "Arrow accelerates toward the mouse; no friction, so it overshoots",
    )
    .mouse("move the mouse: the arrow swings around it");
    const PARAMS: FollowMouseParams = FollowMouseParams { speed: 0.5, accelerate: true };
}

crate::params! {
    /// ShipSim's constants (with chapter 6's wrap and friction).
    pub struct ShipSimParams {
        /// Acceleration along the heading while UP is held.
        pub thrust: f64 = 0.2 => live("Thrust", 0.0, 1.0, 0.01);
        /// Velocity kept per frame, after the thrust (ShipSimFriction: 0.97).
        pub friction: f64 = 1.0 => live("Friction", 0.8, 1.0, 0.01);
        /// Wrap at the edges by the ship's half width and height (ShipSim2).
        pub wrap: bool = false;
    }
}

/// ShipSim: the white stroked ship at the centre of a black stage. LEFT/RIGHT turn it 5° per
/// frame, UP thrusts 0.2 px/frame² along the heading and shows the flame; any KEY_UP stops
/// turning and thrust and hides the flame. No friction, no edges.
#[derive(Debug)]
pub struct ShipSim {
    /// The sprite.
    pub sprite: ObjectId,
    /// The physics (turn, thrust, move in the book's order).
    pub ship: Ship,
    /// The constants.
    pub p: ShipSimParams,
}

impl BookDemo for ShipSim {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-ship-sim",
        "ShipSim",
        5,
        "Rotate and thrust a ship with a flame; black background",
    )
    .keys("LEFT/RIGHT turn, UP thrusts")
    .background(0x000000);
    type Params = ShipSimParams;

    fn new(stage: &mut Stage<Self>, p: ShipSimParams) -> DemoResult<Self> {
        let sprite = sprite(stage, |g| draw_ship(g, false))?;
        let centre = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        stage.get_mut(sprite)?.set_position(centre.x, centre.y);
        Ok(ShipSim { sprite, ship: Ship::new(centre), p })
    }

    fn params_mut(&mut self) -> Option<&mut ShipSimParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ship.friction = self.p.friction;
        self.ship.step();
        let s = stage.get_mut(self.sprite)?;
        s.set_rotation(self.ship.rotation);
        s.set_position(self.ship.pos.x, self.ship.pos.y);
        if self.p.wrap {
            // `ship.width / 2`: the rotated ship's bounds, strokes included, as Flash reads them.
            let half = Point::new(stage.width(self.sprite)?, stage.height(self.sprite)?) * 0.5;
            let edges = Bounds::stage(stage.stage_width(), stage.stage_height());
            if edges.wrap(&mut self.ship.pos, half) {
                stage.get_mut(self.sprite)?.set_position(self.ship.pos.x, self.ship.pos.y);
            }
        }
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data() else { return Ok(()) };
        if event.kind() == EventType::KeyUp {
            self.ship.vr = 0.0;
            self.ship.thrust = 0.0;
            draw_ship(stage.graphics(self.sprite)?, false);
            return Ok(());
        }
        match key.key_code {
            Keyboard::LEFT => self.ship.vr = -Ship::TURN_SPEED,
            Keyboard::RIGHT => self.ship.vr = Ship::TURN_SPEED,
            Keyboard::UP => {
                self.ship.thrust = self.p.thrust;
                draw_ship(stage.graphics(self.sprite)?, true);
            }
            _ => {}
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Velocity { at: self.ship.pos, velocity: self.ship.vel }]
    }
}
