//! Chapter 2, the basics of ActionScript 3 animation: events, the display list, keys.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, InputKind};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, Stage};

/// KeyCodes: a red ball (r = 40) at the centre; each arrow KEY_DOWN (auto-repeat included)
/// moves it 10 px; other keys do nothing.
#[derive(Debug, Default)]
pub struct KeyCodes {
    /// The ball.
    pub ball: Ball,
}

impl Demo for KeyCodes {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        self.ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data().filter(|_| event.kind() == EventType::KeyDown) else {
            return Ok(());
        };
        let ball = stage.get_mut(self.ball.id)?;
        match key.key_code {
            Keyboard::UP => ball.set_y(ball.y() - 10.0),
            Keyboard::DOWN => ball.set_y(ball.y() + 10.0),
            Keyboard::LEFT => ball.set_x(ball.x() - 10.0),
            Keyboard::RIGHT => ball.set_x(ball.x() + 10.0),
            _ => {}
        }
        Ok(())
    }
}

impl BookDemo for KeyCodes {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch02-key-codes", "KeyCodes", 2, "Arrow keys move the ball 10 px per press")
            .input(InputKind::Keyboard, "arrow keys move the ball");
}
