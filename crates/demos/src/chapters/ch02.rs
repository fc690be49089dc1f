//! Chapter 2, the basics of ActionScript 3 animation: events, the display list, keys.

use crate::helpers::{Ball, parent_box};
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// Reparenting: two outline boxes at (60, 60) and (170, 60); the red ball (r = 40) starts as
/// a child of the first. Clicking the ball adds it to the second box: its local (0, 0) is
/// kept, so it jumps 110 px right with its graphics intact (T36).
#[derive(Debug)]
pub struct Reparenting {
    /// The two boxes.
    pub parents: [ObjectId; 2],
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for Reparenting {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-reparenting",
        "Reparenting",
        2,
        "Clicking the ball moves it from one box to the other",
    )
    .mouse("click the ball");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let mut parents = [ObjectId::default(); 2];
        for (parent, x) in parents.iter_mut().zip([60.0, 170.0]) {
            *parent = parent_box(stage, x, 60.0)?;
        }
        let ball = Ball::new(stage, 40.0, 0xFF0000)?;
        stage.add_child(parents[0], ball.id)?;
        stage.add_event_listener(ball.id, EventType::Click, |me: &mut Self, stage, _| {
            Ok(stage.add_child(me.parents[1], me.ball.id)?)
        });
        Ok(Reparenting { parents, ball })
    }
}

/// KeyCodes: a red ball (r = 40) at the centre; each arrow KEY_DOWN (auto-repeat included)
/// moves it 10 px; other keys do nothing.
#[derive(Debug)]
pub struct KeyCodes {
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for KeyCodes {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch02-key-codes", "KeyCodes", 2, "Arrow keys move the ball 10 px per press")
            .keys("arrow keys move the ball");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(KeyCodes { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)? })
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
