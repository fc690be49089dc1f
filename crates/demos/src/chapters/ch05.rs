//! Chapter 5, velocity and acceleration.

use crate::helpers::{Ball, draw_ship, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::motion::velocity::Ship;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// Velocity1's constant.
    pub struct Velocity1Params {
        /// Pixels per frame.
        pub vx: f64 = 5.0 => live("Velocity x", -20.0, 20.0, 0.5);
    }
}

/// Velocity1: a red ball (r = 40) from (50, 100) moving right at `vx` = 5 px per frame; it
/// leaves the stage and never comes back.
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
        Ok(())
    }
}

crate::params! {
    /// ShipSim's constant.
    pub struct ShipSimParams {
        /// Acceleration along the heading while UP is held.
        pub thrust: f64 = 0.2 => live("Thrust", 0.0, 1.0, 0.01);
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
        self.ship.step();
        let s = stage.get_mut(self.sprite)?;
        s.set_rotation(self.ship.rotation);
        s.set_position(self.ship.pos.x, self.ship.pos.y);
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
