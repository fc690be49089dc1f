//! Chapter 5, velocity and acceleration.

use crate::helpers::{Ball, draw_ship, sprite};
use crate::registry::{BookDemo, DemoInfo, InputKind, Overlay, ParamSpec};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::motion::velocity::Ship;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, ObjectId, Stage};

/// Velocity1: a red ball (r = 40) from (50, 100) moving right at `vx` = 5 px per frame; it
/// leaves the stage and never comes back.
#[derive(Debug, Default)]
pub struct Velocity1 {
    /// The ball.
    pub ball: Ball,
    /// Pixels per frame.
    pub vx: f64,
}

impl Demo for Velocity1 {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?;
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = stage.get_mut(self.ball.id)?;
        ball.set_x(ball.x() + self.vx);
        Ok(())
    }
}

impl BookDemo for Velocity1 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch05-velocity1", "Velocity1", 5, "Ball moves right at a constant vx=5")
            .params(&[ParamSpec::new("vx", "Velocity x", -20.0, 20.0, 5.0, 0.5)]);

    fn set_param(&mut self, name: &str, value: f64) {
        if name == "vx" {
            self.vx = value;
        }
    }
}

/// ShipSim: the white stroked ship at the centre of a black stage. LEFT/RIGHT turn it 5° per
/// frame, UP thrusts 0.2 px/frame² along the heading and shows the flame; any KEY_UP stops
/// turning and thrust and hides the flame. No friction, no edges.
#[derive(Debug, Default)]
pub struct ShipSim {
    /// The sprite.
    pub sprite: ObjectId,
    /// The physics (turn, thrust, move in the book's order).
    pub ship: Ship,
    /// Thrust while UP is held.
    pub thrust: f64,
}

impl Demo for ShipSim {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.sprite = sprite(stage, |g| draw_ship(g, false))?;
        let centre = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        self.ship = Ship::new(centre);
        stage.get_mut(self.sprite)?.set_position(centre.x, centre.y);
        Ok(())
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
                self.ship.thrust = self.thrust;
                draw_ship(stage.graphics(self.sprite)?, true);
            }
            _ => {}
        }
        Ok(())
    }
}

impl BookDemo for ShipSim {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch05-ship-sim",
        "ShipSim",
        5,
        "Rotate and thrust a ship with a flame; black background",
    )
    .input(InputKind::Keyboard, "LEFT/RIGHT turn, UP thrusts")
    .background(0x000000)
    .params(&[ParamSpec::new("thrust", "Thrust", 0.0, 1.0, 0.2, 0.01)]);

    fn set_param(&mut self, name: &str, value: f64) {
        if name == "thrust" {
            self.thrust = value;
        }
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Velocity { at: self.ship.pos, velocity: self.ship.vel }]
    }
}
