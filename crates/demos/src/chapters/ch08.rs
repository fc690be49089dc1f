//! Chapter 8, easing and springing.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, InputKind, Overlay, ParamSpec};
use kinetica_core::motion::spring::Spring;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, Stage};

/// Chain: three red balls (r = 20, from (0, 0)) hang from the mouse on springs, each
/// springing to the one before's *already updated* position (`spring` 0.1, `friction` 0.8,
/// `gravity` 5), joined by a 1 px black line drawn on the document under them. With the mouse
/// still they settle 50 px apart below it.
#[derive(Debug)]
pub struct Chain {
    /// The balls, ball0 first.
    pub balls: [Ball; 3],
    /// Spring constant, friction and gravity.
    pub spring: Spring,
}

impl Default for Chain {
    fn default() -> Self {
        Chain { balls: Default::default(), spring: Spring::new(0.1, 0.8).with_gravity(5.0) }
    }
}

impl Demo for Chain {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        for ball in &mut self.balls {
            *ball = Ball::new(stage, 20.0, 0xFF0000)?;
        }
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let mut line = vec![mouse];
        for ball in &mut self.balls {
            let mut pos = ball.pos(stage)?;
            self.spring.step(&mut pos, &mut ball.vel, line[line.len() - 1]);
            ball.set_pos(stage, pos)?;
            line.push(pos);
        }
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        g.line_style(1.0, 0, 1.0);
        g.move_to(mouse.x, mouse.y);
        for p in &line[1..] {
            g.line_to(p.x, p.y);
        }
        Ok(())
    }
}

impl BookDemo for Chain {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-chain", "Chain", 8, "Three balls on springs hang from the mouse")
            .input(InputKind::Mouse, "move the mouse: the chain hangs from it")
            .params(&[
                ParamSpec::new("spring", "Spring", 0.01, 0.5, 0.1, 0.01),
                ParamSpec::new("friction", "Friction", 0.0, 1.0, 0.8, 0.01),
                ParamSpec::new("gravity", "Gravity", 0.0, 20.0, 5.0, 0.5),
            ]);

    fn set_param(&mut self, name: &str, value: f64) {
        let s = &mut self.spring;
        match name {
            "spring" => s.stiffness = value,
            "friction" => s.friction = value,
            "gravity" => s.gravity = value,
            _ => {}
        }
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        for b in &self.balls {
            if let Ok(at) = b.pos(stage) {
                v.push(Overlay::Velocity { at, velocity: b.vel });
            }
        }
        v
    }
}
