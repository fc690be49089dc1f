//! The document-class style: a program whose state is one struct, run by a [`Player`].

use super::{ListenerResult, Stage};
use crate::events::{Event, EventType, MouseEvent};

/// A program in the style of the book's document classes: built once on its stage (the
/// constructor the book's `public function Main()` is), then `enter_frame` every frame and
/// `on_event` for input. The hooks get `&mut self` and the stage together; the constructor
/// may also register ordinary listeners on `Stage<Self>`, which get the same two.
pub trait Demo: Sized + 'static {
    /// Called once per frame from an ENTER_FRAME listener on the stage root, registered
    /// after the program is built (so listeners added while building run first).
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
    /// Builds the program with `build` on `stage` (in one step: there is no half-made
    /// state to guard), then hooks up `enter_frame` and `on_event`.
    ///
    /// ```
    /// use kinetica_core::{Demo, Player, Stage};
    /// struct Counter { frames: u32 }
    /// impl Demo for Counter {
    ///     fn enter_frame(&mut self, _: &mut Stage<Self>) -> kinetica_core::stage::ListenerResult {
    ///         self.frames += 1;
    ///         Ok(())
    ///     }
    /// }
    /// let build = |_: &mut Stage<Counter>| Ok::<_, std::convert::Infallible>(Counter { frames: 0 });
    /// let mut p = Player::new(Stage::new(100.0, 100.0), build).unwrap();
    /// p.run_frames(3);
    /// assert_eq!(p.demo.frames, 3);
    /// ```
    ///
    /// # Errors
    /// Whatever `build` returns.
    pub fn new<E>(
        mut stage: Stage<D>,
        build: impl FnOnce(&mut Stage<D>) -> Result<D, E>,
    ) -> Result<Self, E> {
        let demo = build(&mut stage)?;
        attach(&mut stage, D::enter_frame, D::on_event);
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

/// A per-frame hook of a program whose state is `S`.
pub type FrameHook<S> = fn(&mut S, &mut Stage<S>) -> ListenerResult;
/// An input hook of a program whose state is `S`.
pub type EventHook<S> = fn(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult;

/// Registers a document-class program's hooks on the stage root, as [`Player`] does: an
/// ENTER_FRAME listener calling `enter_frame`, and one listener calling `on_event` for every
/// mouse event, KEY_DOWN, KEY_UP and RESIZE. For hosts that drive their own program trait
/// (the demo registry) with the same wiring.
pub fn attach<S: 'static>(stage: &mut Stage<S>, enter_frame: FrameHook<S>, on_event: EventHook<S>) {
    let root = stage.root();
    let ef = stage.listener(move |d: &mut S, s, _e| enter_frame(d, s));
    // The root always exists, so registering on it cannot fail.
    let _ = stage.add_listener(root, EventType::EnterFrame, ef);
    let on = stage.listener(move |d: &mut S, s, e| on_event(d, s, e));
    let kinds = MouseEvent::TYPES.into_iter().chain([
        EventType::KeyDown,
        EventType::KeyUp,
        EventType::Resize,
    ]);
    for k in kinds {
        let _ = stage.add_listener(root, k, on);
    }
}
