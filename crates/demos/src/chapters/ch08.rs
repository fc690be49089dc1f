//! Chapter 8, easing and springing.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use kinetica_core::Stage;
use kinetica_core::motion::spring::Spring;
use kinetica_core::stage::ListenerResult;

crate::params! {
    /// Chain's constants.
    pub struct ChainParams {
        /// Spring constant.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.8 => live("Friction", 0.0, 1.0, 0.01);
        /// Added to vy each frame.
        pub gravity: f64 = 5.0 => live("Gravity", 0.0, 20.0, 0.5);
    }
}

/// Chain: three red balls (r = 20, from (0, 0)) hang from the mouse on springs, each
/// springing to the one before's *already updated* position (`spring` 0.1, `friction` 0.8,
/// `gravity` 5), joined by a 1 px black line drawn on the document under them. With the mouse
/// still they settle 50 px apart below it.
#[derive(Debug)]
pub struct Chain {
    /// The balls, ball0 first.
    pub balls: [Ball; 3],
    /// The constants.
    pub p: ChainParams,
}

impl BookDemo for Chain {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-chain", "Chain", 8, "Three balls on springs hang from the mouse")
            .mouse("move the mouse: the chain hangs from it");
    type Params = ChainParams;

    fn new(stage: &mut Stage<Self>, p: ChainParams) -> DemoResult<Self> {
        let ball = |stage: &mut Stage<Self>| Ball::new(stage, 20.0, 0xFF0000);
        Ok(Chain { balls: [ball(stage)?, ball(stage)?, ball(stage)?], p })
    }

    fn params_mut(&mut self) -> Option<&mut ChainParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction).with_gravity(self.p.gravity);
        let mouse = stage.mouse_position();
        let mut line = vec![mouse];
        for ball in &mut self.balls {
            let mut pos = ball.pos(stage)?;
            spring.step(&mut pos, &mut ball.vel, line[line.len() - 1]);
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

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        v.extend(self.balls.iter().flat_map(|b| b.overlays(stage)));
        v
    }
}
