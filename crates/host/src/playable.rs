//! What a host plays: a stage and the program state its listeners borrow, seen through the
//! few calls a window needs (input in, frames, pixels, sounds and errors out).

use kinetica_core::render_list::RenderList;
use kinetica_core::sound::{SoundLibrary, SoundPlay};
use kinetica_core::stage::{Demo, ListenerFailure, Player, Stage, StageInput};

/// Something a [`StageView`](crate::StageView) or [`run`](crate::run) can play.
///
/// Implemented for [`Game`] (a stage and its state, what [`run`](crate::run) takes), for
/// core's [`Player`], and, in the sandbox, for the book's demos. Implement it for your own
/// type when the stage lives inside a larger game struct.
pub trait Playable {
    /// The stage's size in pixels (width, height).
    fn stage_size(&self) -> (f64, f64);
    /// The frame rate the host steps at (the stage's `frameRate`, which may change).
    fn frame_rate(&self) -> f64;
    /// Frames advanced so far.
    fn frame(&self) -> u64;
    /// Moves the program's clock (`getTimer()`, timers) on by `ms` milliseconds without a
    /// frame: the time of the frames a real-time host dropped.
    fn skip_time(&mut self, ms: f64);
    /// The visible tree in paint order, for the renderer.
    fn render_list(&self) -> RenderList<'_>;
    /// Queues one input (in stage pixels) for the next frame.
    fn queue_input(&mut self, input: StageInput);
    /// Advances one frame, calling `on_update` with each redraw a listener asked for within
    /// it (`updateAfterEvent`), so the host can show them before the frame's own picture.
    fn advance_frame_with(&mut self, on_update: &mut dyn FnMut(RenderList<'_>));
    /// The errors listeners returned since the last call, as `frame N: message`.
    fn take_listener_errors(&mut self) -> Vec<String>;
    /// The lines `trace` wrote since the last call.
    fn take_trace(&mut self) -> Vec<String>;
    /// The sounds started since the last call.
    fn take_sound_plays(&mut self) -> Vec<SoundPlay>;
    /// The sounds the plays refer to.
    fn sounds(&self) -> &SoundLibrary;
}

/// A stage and the state its listeners borrow: the shape of a game written as in the book,
/// with listeners on a `Stage<S>` and the game's variables in `S`.
#[derive(Debug)]
pub struct Game<S> {
    /// The stage.
    pub stage: Stage<S>,
    /// The program state passed to every listener.
    pub state: S,
}

impl<S> Game<S> {
    /// Pairs a stage with the state its listeners expect.
    pub fn new(stage: Stage<S>, state: S) -> Self {
        Game { stage, state }
    }
}

/// The text of a listener error as hosts show it.
pub(crate) fn describe(e: &ListenerFailure) -> String {
    format!("frame {}: {:?} listener: {}", e.frame, e.event, e.message)
}

/// The [`Playable`] calls for anything that owns a stage and its state.
macro_rules! playable_stage {
    ($stage:ident, $state:ident) => {
        fn stage_size(&self) -> (f64, f64) {
            (self.$stage.stage_width(), self.$stage.stage_height())
        }
        fn frame_rate(&self) -> f64 {
            self.$stage.frame_rate()
        }
        fn frame(&self) -> u64 {
            self.$stage.frame()
        }
        fn skip_time(&mut self, ms: f64) {
            self.$stage.skip_time(ms);
        }
        fn render_list(&self) -> RenderList<'_> {
            self.$stage.render_list()
        }
        fn queue_input(&mut self, input: StageInput) {
            self.$stage.queue_input(input);
        }
        fn advance_frame_with(&mut self, on_update: &mut dyn FnMut(RenderList<'_>)) {
            self.$stage.advance_frame_with(&mut self.$state, &mut |s| on_update(s.render_list()));
        }
        fn take_listener_errors(&mut self) -> Vec<String> {
            self.$stage.take_listener_errors().iter().map(describe).collect()
        }
        fn take_trace(&mut self) -> Vec<String> {
            self.$stage.take_trace()
        }
        fn take_sound_plays(&mut self) -> Vec<SoundPlay> {
            self.$stage.sounds_mut().take_plays()
        }
        fn sounds(&self) -> &SoundLibrary {
            self.$stage.sounds()
        }
    };
}

impl<S> Playable for Game<S> {
    playable_stage!(stage, state);
}

impl<D: Demo> Playable for Player<D> {
    playable_stage!(stage, demo);
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::events::EventType;

    #[test]
    fn a_game_advances_reports_errors_and_traces() {
        let mut stage: Stage<u32> = Stage::new(200.0, 100.0);
        let root = stage.root();
        stage.add_event_listener(root, EventType::EnterFrame, |n: &mut u32, s, _| {
            *n += 1;
            s.trace(format!("frame {n}"));
            if *n == 2 { Err("two is too many".into()) } else { Ok(()) }
        });
        let mut game = Game::new(stage, 0);
        let mut redraws = 0;
        game.advance_frame_with(&mut |_| redraws += 1);
        game.advance_frame_with(&mut |_| redraws += 1);
        assert_eq!((game.frame(), game.state, redraws), (2, 2, 0));
        assert_eq!(game.stage_size(), (200.0, 100.0));
        assert_eq!(game.take_trace(), ["frame 1", "frame 2"]);
        let errors = game.take_listener_errors();
        assert_eq!(errors.len(), 1);
        assert!(errors[0].starts_with("frame 2: EnterFrame") && errors[0].contains("too many"));
        assert!(game.take_listener_errors().is_empty(), "taken once");
    }
}
