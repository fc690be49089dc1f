//! The document-class style: a program whose state is one struct, run by a [`Player`].

use super::{ListenerResult, Stage};
use crate::events::{Event, EventType, MouseEvent};

/// A program in the style of the book's document classes: `init` once, then `enter_frame`
/// every frame and `on_event` for input. The hooks get `&mut self` and the stage together, and
/// `init` may also register ordinary listeners on `Stage<Self>`, which get the same two.
pub trait Demo: Sized + 'static {
    /// Builds the scene; called exactly once, before the first frame.
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult;

    /// Called once per frame from an ENTER_FRAME listener on the stage root, registered
    /// after `init` returns (so listeners added in `init` run first).
    fn enter_frame(&mut self, _stage: &mut Stage<Self>) -> ListenerResult {
        Ok(())
    }

    /// Receives every mouse event that reaches the stage (they bubble there), key events and
    /// RESIZE, in the bubble phase of the stage root.
    fn on_event(&mut self, _stage: &mut Stage<Self>, _event: &mut Event) -> ListenerResult {
        Ok(())
    }
}

/// Owns a [`Demo`] and its stage and drives them.
#[derive(Debug)]
pub struct Player<D: Demo> {
    /// The program's state.
    pub demo: D,
    /// Its stage.
    pub stage: Stage<D>,
}

impl<D: Demo> Player<D> {
    /// Runs `demo.init` on `stage` and hooks up `enter_frame` and `on_event`.
    ///
    /// # Errors
    /// Whatever `init` returns.
    pub fn new(mut demo: D, mut stage: Stage<D>) -> Result<Self, Box<dyn std::error::Error>> {
        demo.init(&mut stage)?;
        let root = stage.root();
        let ef = stage.listener(|d: &mut D, s, _e| d.enter_frame(s));
        stage.add_listener(root, EventType::EnterFrame, ef)?;
        let on = stage.listener(|d: &mut D, s, e| d.on_event(s, e));
        let kinds = MouseEvent::TYPES.into_iter().chain([
            EventType::KeyDown,
            EventType::KeyUp,
            EventType::Resize,
        ]);
        for k in kinds {
            stage.add_listener(root, k, on)?;
        }
        Ok(Player { demo, stage })
    }

    /// One frame.
    pub fn advance_frame(&mut self) {
        self.stage.advance_frame(&mut self.demo);
    }

    /// `n` frames.
    pub fn run_frames(&mut self, n: u64) {
        for _ in 0..n {
            self.advance_frame();
        }
    }

    /// Replays `script` up to `last_frame`; see [`Stage::run_script`].
    pub fn run_script(&mut self, script: &super::InputScript, last_frame: u64) {
        self.stage.run_script(&mut self.demo, script, last_frame);
    }
}
