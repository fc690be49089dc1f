//! The demo registry: what a demo declares ([`BookDemo`], [`Variant`], [`DemoInfo`]), the
//! catalog ([`catalog`], [`find`], [`closest_ids`]) and a running demo behind one object-safe
//! trait ([`RunningDemo`]), so the sandbox and the CLI drive any demo the same way whatever
//! its state type.
//!
//! # Writing a demo
//!
//! A demo is one type and one impl: its catalog entry, its parameter struct (declared with
//! [`params!`](crate::params!), `()` for none), a constructor that builds the scene on the
//! stage and returns the finished state, and the per-frame and input hooks of the book's
//! document class:
//!
//! ```
//! use kinetica_demos::{BookDemo, DemoInfo, DemoResult, helpers::Ball};
//! use kinetica_demos::core::{Stage, stage::ListenerResult};
//!
//! kinetica_demos::params! {
//!     /// The listing's constants.
//!     pub struct SlideParams {
//!         /// Pixels per frame.
//!         pub vx: f64 = 5.0 => live("Velocity x", -20.0, 20.0, 0.5);
//!     }
//! }
//!
//! /// A ball sliding right.
//! pub struct Slide { ball: Ball, p: SlideParams }
//!
//! impl BookDemo for Slide {
//!     const INFO: &'static DemoInfo = &DemoInfo::new("ch05-slide", "Slide", 5, "A ball slides");
//!     type Params = SlideParams;
//!     fn new(stage: &mut Stage<Self>, p: SlideParams) -> DemoResult<Self> {
//!         Ok(Slide { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 50.0, 100.0)?, p })
//!     }
//!     fn params_mut(&mut self) -> Option<&mut SlideParams> {
//!         Some(&mut self.p)
//!     }
//!     fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
//!         let b = stage.get_mut(self.ball.id)?;
//!         b.set_x(b.x() + self.p.vx);
//!         Ok(())
//!     }
//! }
//!
//! let mut run = kinetica_demos::start::<Slide>(1).unwrap();
//! run.run_frames(2);
//! assert_eq!(run.stage.get(run.demo.ball.id).unwrap().x(), 60.0);
//! ```
//!
//! A [`Variant`] is the same code with other parameter values under its own id.
//!
//! # The contract
//!
//! - [`catalog`] lists every demo in book order; [`find`] looks one up by its id (the chapter
//!   and the book's class name, `ch05-ship-sim`); [`closest_ids`] suggests ids for a typo.
//! - [`DemoEntry::create`] starts a demo with a seed: the stage is built with the demo's size,
//!   background and frame rate, its RNG seeded, the virtual mouse at the stage centre (see
//!   below), and the demo constructed with its parameter values. Positions are exact
//!   (`PixelSnap::Exact`), not twips, so the book's f64 numbers hold exactly. Nothing has
//!   advanced yet: `frame() == 0` is the initial state.
//! - **The starting mouse.** Every demo starts with the virtual mouse at the stage centre,
//!   as if the reader's pointer rested over the middle of the stage. Flash reports (0, 0)
//!   until the pointer first moves, which makes mouse-driven demos lurch at start (a 3D
//!   model spinning at full speed, a line tilted 27°); from the centre they start at rest.
//!   Input scripts that move the mouse on frame 1 see no difference.
//! - Input is queued in stage pixels and dispatched at the start of the next
//!   [`advance_frame`](RunningDemo::advance_frame), exactly like the stage's own raw input
//!   API and the input-script format ([`InputScript`]).
//! - Parameters are validated against their [`ParamSpec`]: unknown names, NaN/infinite
//!   values, values outside `[min, max]` and fractions for whole-number fields are an `Err`
//!   and change nothing. A parameter marked [`restarts`](ParamSpec::restarts) (a count, a
//!   start position) restarts the demo with the same seed; the others apply live from the
//!   next frame. An on-stage [`SimpleSlider`](crate::slider::SimpleSlider) writes the same
//!   field, so [`param`](RunningDemo::param) reads what the reader dragged.
//! - [`reset`](RunningDemo::reset) rebuilds the demo from scratch with a seed, keeping the
//!   current parameter values. Same seed, same parameters, same input: same pixels.
//! - [`take_trace`](RunningDemo::take_trace) drains the lines the demo `trace`d (Flash's
//!   number formatting, see [`kinetica_core::trace`](mod@kinetica_core::trace)), and
//!   [`take_errors`](RunningDemo::take_errors) the errors its listeners returned (at most
//!   [`MAX_STORED_LISTENER_ERRORS`](kinetica_core::stage::MAX_STORED_LISTENER_ERRORS),
//!   oldest dropped); a host that wants each one as it happens installs
//!   [`on_listener_error`](RunningDemo::on_listener_error), which survives a reset.
//! - [`overlays`](RunningDemo::overlays) gives optional debug shapes the demo knows about
//!   (velocity vectors, the line a ball bounces on); bounds boxes the sandbox computes itself
//!   from the render list.
//!
//! ```
//! let entry = kinetica_demos::find("ch05-velocity1").unwrap();
//! let mut demo = entry.create(7).unwrap();
//! demo.advance_frame();
//! assert_eq!(demo.frame(), 1);
//! assert!(demo.set_param("vx", 1e9).is_err());
//! let list = demo.render_list();
//! assert!(!list.items.is_empty());
//! ```

use crate::params::{ParamSpec, Params};
use kinetica_core::display::PixelSnap;
use kinetica_core::events::Event;
use kinetica_core::geom::Point;
use kinetica_core::sound::{SoundLibrary, SoundPlay};
use kinetica_core::stage::{
    InputScript, ListenerErrorHook, ListenerFailure, ListenerResult, StageInput, attach,
};
use kinetica_core::{RenderList, Stage};
use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;

/// A host's listener-error hook, shared so a reset's new stage calls the same one.
#[derive(Clone)]
struct SharedErrorHook(Rc<RefCell<ListenerErrorHook>>);

impl fmt::Debug for SharedErrorHook {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("SharedErrorHook")
    }
}

/// Which input devices a demo reads, for the sandbox's hints and focus handling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InputKind {
    /// Runs by itself.
    None,
    /// Pointer position, clicks or drags.
    Mouse,
    /// Keys.
    Keyboard,
    /// Both pointer and keys.
    Both,
}

impl InputKind {
    /// A short lowercase name: `none`, `mouse`, `keyboard`, `both`.
    pub fn as_str(self) -> &'static str {
        match self {
            InputKind::None => "none",
            InputKind::Mouse => "mouse",
            InputKind::Keyboard => "keyboard",
            InputKind::Both => "both",
        }
    }
}

impl fmt::Display for InputKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What the catalog says about a demo: everything the sandbox shows before running it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct DemoInfo {
    /// The demo's id: chapter and book class name, e.g. `ch05-ship-sim`.
    pub id: &'static str,
    /// The book's class name, e.g. `ShipSim`.
    pub name: &'static str,
    /// Book chapter.
    pub chapter: u8,
    /// One line on what it shows.
    pub description: &'static str,
    /// How to interact, e.g. "arrow keys move the ball"; empty for none.
    pub input_hint: &'static str,
    /// Which devices it reads.
    pub input: InputKind,
    /// Stage width in pixels.
    pub width: f64,
    /// Stage height in pixels.
    pub height: f64,
    /// Background colour, 0xRRGGBB.
    pub background: u32,
    /// Frames per second.
    pub frame_rate: f64,
    /// Whether the demo is about wall-clock time (time-based motion, timers), so a player
    /// should run it in real time, dropping frames as Flash does when it falls behind,
    /// rather than stepping every frame.
    pub real_time: bool,
}

impl DemoInfo {
    /// A demo on the default stage (550×400, white, 30 fps) that reads no input.
    pub const fn new(
        id: &'static str,
        name: &'static str,
        chapter: u8,
        description: &'static str,
    ) -> Self {
        DemoInfo {
            id,
            name,
            chapter,
            description,
            input_hint: "",
            input: InputKind::None,
            width: 550.0,
            height: 400.0,
            background: 0xFFFFFF,
            frame_rate: 30.0,
            real_time: false,
        }
    }
    /// Marks a demo about wall-clock time (see [`DemoInfo::real_time`]).
    #[must_use]
    pub const fn real_time(mut self) -> Self {
        self.real_time = true;
        self
    }
    /// With the input it reads and a hint.
    #[must_use]
    pub const fn input(mut self, input: InputKind, hint: &'static str) -> Self {
        self.input = input;
        self.input_hint = hint;
        self
    }
    /// Reads the pointer: [`input`](Self::input) with [`InputKind::Mouse`].
    #[must_use]
    pub const fn mouse(self, hint: &'static str) -> Self {
        self.input(InputKind::Mouse, hint)
    }
    /// Reads keys: [`input`](Self::input) with [`InputKind::Keyboard`].
    #[must_use]
    pub const fn keys(self, hint: &'static str) -> Self {
        self.input(InputKind::Keyboard, hint)
    }
    /// With a background colour.
    #[must_use]
    pub const fn background(mut self, rgb: u32) -> Self {
        self.background = rgb;
        self
    }
    /// With a stage size.
    #[must_use]
    pub const fn size(mut self, width: f64, height: f64) -> Self {
        self.width = width;
        self.height = height;
        self
    }
    /// With a frame rate.
    #[must_use]
    pub const fn frame_rate(mut self, fps: f64) -> Self {
        self.frame_rate = fps;
        self
    }
}

/// Why a registry call failed.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum DemoError {
    /// No demo has this id.
    UnknownDemo {
        /// The id asked for.
        id: String,
        /// Ids close to it.
        suggestions: Vec<&'static str>,
    },
    /// The demo has no parameter of this name.
    UnknownParam {
        /// The demo.
        demo: &'static str,
        /// The name asked for.
        name: String,
        /// The names it does have.
        known: Vec<&'static str>,
    },
    /// NaN or infinite value.
    NotFinite {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// Outside the parameter's range.
    OutOfRange {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Its minimum.
        min: f64,
        /// Its maximum.
        max: f64,
    },
    /// A fraction for a count or a flag.
    NotWhole {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The demo's constructor failed (a bug in the demo).
    Init {
        /// The demo.
        demo: &'static str,
        /// The error's message.
        message: String,
    },
}

impl fmt::Display for DemoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DemoError::UnknownDemo { id, suggestions } if suggestions.is_empty() => {
                write!(f, "unknown demo id '{id}'")
            }
            DemoError::UnknownDemo { id, suggestions } => {
                write!(f, "unknown demo id '{id}'; did you mean {}?", suggestions.join(", "))
            }
            DemoError::UnknownParam { demo, name, known } if known.is_empty() => {
                write!(f, "demo {demo} has no parameters (asked for '{name}')")
            }
            DemoError::UnknownParam { demo, name, known } => write!(
                f,
                "demo {demo} has no parameter '{name}'; its parameters are {}",
                known.join(", ")
            ),
            DemoError::NotFinite { name, value } => {
                write!(f, "parameter {name} must be a finite number, got {value}")
            }
            DemoError::OutOfRange { name, value, min, max } => {
                write!(f, "parameter {name} = {value} is outside its range [{min}, {max}]")
            }
            DemoError::NotWhole { name, value } => {
                write!(f, "parameter {name} takes whole numbers, got {value}")
            }
            DemoError::Init { demo, message } => {
                write!(f, "demo {demo} failed to start: {message}")
            }
        }
    }
}

impl std::error::Error for DemoError {}

/// A debug shape a demo can expose, in stage pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Overlay {
    /// A velocity (pixels per frame) of something at `at`; draw it as an arrow to
    /// `at + velocity · k` for a scale `k` of the viewer's choosing.
    Velocity {
        /// Where the moving thing is.
        at: Point,
        /// Its velocity in pixels per frame.
        velocity: Point,
    },
    /// A line segment the physics uses (a surface bounced on, a spring).
    Segment {
        /// One end.
        from: Point,
        /// The other end.
        to: Point,
    },
    /// A point the physics uses (a target, a pivot).
    Marker {
        /// Where.
        at: Point,
    },
}

/// A demo running on its own stage, state type erased. Created by [`DemoEntry::create`].
pub trait RunningDemo {
    /// The catalog entry.
    fn info(&self) -> &'static DemoInfo;
    /// One frame: queued input, then the demo's ENTER_FRAME work, then timers.
    fn advance_frame(&mut self);
    /// [`advance_frame`](Self::advance_frame), calling `on_update` with the stage's render
    /// list each time a listener asked for an early redraw
    /// ([`Stage::update_after_event`], Flash's `updateAfterEvent()`), in the state of that
    /// moment. A host draws those lists too: an extra GIF frame, a screen refresh.
    fn advance_frame_with(&mut self, on_update: &mut dyn FnMut(RenderList<'_>));
    /// Frames advanced since the start or the last reset (0 = the initial state).
    fn frame(&self) -> u64;
    /// Moves the stage's virtual clock on by `ms` without a frame ([`Stage::skip_time`]):
    /// a real-time host's dropped frames.
    fn skip_time(&mut self, ms: f64);
    /// The visible tree in paint order, for a renderer.
    fn render_list(&self) -> RenderList<'_>;
    /// The stage's current size (width, height) in pixels.
    fn stage_size(&self) -> (f64, f64);
    /// The stage's background colour, 0xRRGGBB.
    fn background(&self) -> u32;
    /// The stage's current frame rate (a demo may change it, e.g. TimeBased's `fps`); a
    /// player should step at this rate.
    fn frame_rate(&self) -> f64;
    /// Queues one raw input (stage pixels) for the next frame.
    fn queue_input(&mut self, input: StageInput);
    /// Replays `script` up to and including frame `last_frame` (see
    /// [`Stage::run_script`]); frames count from the start of the demo.
    fn run_script(&mut self, script: &InputScript, last_frame: u64);
    /// The demo's parameters, in slider order.
    fn params(&self) -> Vec<ParamSpec>;
    /// Sets a parameter; see the module docs for validation and restarts.
    ///
    /// # Errors
    /// [`DemoError::UnknownParam`], [`DemoError::NotFinite`], [`DemoError::OutOfRange`],
    /// [`DemoError::NotWhole`]; for a restarting parameter also [`DemoError::Init`].
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), DemoError>;
    /// The current value of a parameter (as the demo sees it, after an on-stage slider's
    /// drag too), `None` for an unknown name.
    fn param(&self, name: &str) -> Option<f64>;
    /// The value a parameter starts with in this demo (a variant's own, or the book's),
    /// `None` for an unknown name.
    fn param_default(&self, name: &str) -> Option<f64>;
    /// Rebuilds the demo from scratch with `seed`, keeping parameter values.
    ///
    /// # Errors
    /// [`DemoError::Init`] if the demo's constructor fails (a bug).
    fn reset(&mut self, seed: u64) -> Result<(), DemoError>;
    /// The seed of the current run.
    fn seed(&self) -> u64;
    /// Takes the lines traced since the last call.
    fn take_trace(&mut self) -> Vec<String>;
    /// Messages of listener errors since the last call (a demo bug, shown in the console).
    fn take_errors(&mut self) -> Vec<String>;
    /// Installs `hook`, called with each listener error (frame, event, message) the moment
    /// a listener returns it; it replaces an earlier hook and survives
    /// [`reset`](Self::reset). The errors are still stored for
    /// [`take_errors`](Self::take_errors). See [`Stage::on_listener_error`].
    fn on_listener_error(&mut self, hook: ListenerErrorHook);
    /// Debug shapes for the current frame (may be empty).
    fn overlays(&self) -> Vec<Overlay>;
    /// Takes the sounds played since the last call (`Sound.play()`), with their times.
    fn take_sound_plays(&mut self) -> Vec<SoundPlay>;
    /// The demo's sounds, to play or mix the plays.
    fn sounds(&self) -> &SoundLibrary;

    /// Queues a pointer move.
    fn pointer_move(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerMove { x, y });
    }
    /// Queues a button press.
    fn pointer_down(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerDown { x, y });
    }
    /// Queues a button release.
    fn pointer_up(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerUp { x, y });
    }
    /// Queues a wheel turn of `delta` lines.
    fn wheel(&mut self, x: f64, y: f64, delta: i32) {
        self.queue_input(StageInput::Wheel { x, y, delta });
    }
    /// Queues a key press (Flash key code, char code or 0).
    fn key_down(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(StageInput::KeyDown { key_code, char_code });
    }
    /// Queues a key release.
    fn key_up(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(StageInput::KeyUp { key_code, char_code });
    }
}

impl fmt::Debug for dyn RunningDemo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("RunningDemo")
            .field("id", &self.info().id)
            .field("frame", &self.frame())
            .finish_non_exhaustive()
    }
}

/// What a demo's constructor returns: the finished state, or why the scene could not be built
/// (any error; `?` works on every display and stage call).
pub type DemoResult<T> = Result<T, Box<dyn std::error::Error>>;

/// A book demo: the port of one document class. See the [module docs](self) for an example.
pub trait BookDemo: Sized + 'static {
    /// The catalog entry.
    const INFO: &'static DemoInfo;
    /// The tweakable constants, declared with [`params!`](crate::params!); `()` for none.
    type Params: Params;

    /// The document class's constructor: builds the scene on `stage` (listeners may be
    /// registered here; they get `&mut Self` once it exists) and returns the state, with
    /// the parameter values it runs with.
    ///
    /// # Errors
    /// Any error of the stage calls; the registry reports it as [`DemoError::Init`].
    fn new(stage: &mut Stage<Self>, params: Self::Params) -> DemoResult<Self>;

    /// The demo's own copy of its parameters, so live changes (the sandbox's panel, the
    /// CLI's `--set`) reach it. Demos with parameters return `Some(&mut self.p)`; the
    /// catalog test fails for a parameter that changes nothing.
    fn params_mut(&mut self) -> Option<&mut Self::Params> {
        None
    }

    /// The ENTER_FRAME handler, run every frame after the listeners registered in
    /// [`new`](Self::new).
    fn enter_frame(&mut self, _stage: &mut Stage<Self>) -> ListenerResult {
        Ok(())
    }

    /// Every mouse event that reaches the stage (they bubble there), key events and RESIZE,
    /// in the bubble phase of the stage root.
    fn on_event(&mut self, _stage: &mut Stage<Self>, _event: &mut Event) -> ListenerResult {
        Ok(())
    }

    /// Debug shapes for the current frame.
    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        Vec::new()
    }
}

/// A variant: a base demo's code with other parameter values (or flags) under its own id,
/// name and description — the book's "change this constant and see" suggestions.
///
/// ```
/// use kinetica_demos::{DemoInfo, Variant, chapters::ch06::{Bouncing, BouncingParams}};
/// /// Bouncing with a lossy wall.
/// pub struct Bouncing07;
/// impl Variant for Bouncing07 {
///     type Base = Bouncing;
///     const INFO: &'static DemoInfo = &DemoInfo::new("ch06-bouncing07", "Bouncing07", 6, "Lossy");
///     const PARAMS: BouncingParams = BouncingParams { bounce: -0.7, ..BouncingParams::BOOK };
/// }
/// let run = kinetica_demos::start_variant::<Bouncing07>(1).unwrap();
/// assert_eq!(run.demo.p.bounce, -0.7);
/// ```
pub trait Variant: 'static {
    /// The demo whose code it runs.
    type Base: BookDemo;
    /// Its own catalog entry.
    const INFO: &'static DemoInfo;
    /// The parameter values it starts with.
    const PARAMS: <Self::Base as BookDemo>::Params;
}

/// A demo running on its stage with its concrete type, so tests and games can read the
/// demo's own state. [`start`] and [`start_variant`] make one; it is also what
/// [`DemoEntry::create`] boxes behind [`RunningDemo`].
#[derive(Debug)]
pub struct Run<D: BookDemo> {
    /// The demo's state.
    pub demo: D,
    /// Its stage.
    pub stage: Stage<D>,
    info: &'static DemoInfo,
    defaults: D::Params,
    values: D::Params,
    seed: u64,
    error_hook: Option<SharedErrorHook>,
}

/// Starts demo type `D` as the registry does (stage size, background, frame rate, exact
/// positions, the mouse at the centre, `seed`, the book's parameter values).
///
/// # Errors
/// [`DemoError::Init`] if the demo's constructor fails (a bug).
pub fn start<D: BookDemo>(seed: u64) -> Result<Run<D>, DemoError> {
    Run::build(D::INFO, <D::Params as Params>::BOOK, <D::Params as Params>::BOOK, seed)
}

/// Starts variant `V` as the registry does, with its own entry and parameter values.
///
/// # Errors
/// [`DemoError::Init`] if the demo's constructor fails (a bug).
pub fn start_variant<V: Variant>(seed: u64) -> Result<Run<V::Base>, DemoError> {
    Run::build(V::INFO, V::PARAMS, V::PARAMS, seed)
}

impl<D: BookDemo> Run<D> {
    fn build(
        info: &'static DemoInfo,
        defaults: D::Params,
        values: D::Params,
        seed: u64,
    ) -> Result<Self, DemoError> {
        let mut stage = Stage::new(info.width, info.height);
        stage.set_pixel_snap(PixelSnap::Exact);
        stage.set_background_color(info.background);
        // Frame rates come from static catalog entries; a bad one keeps 30 fps.
        let _ = stage.set_frame_rate(info.frame_rate);
        stage.set_seed(seed);
        stage.display_mut().set_mouse_position(Point::new(info.width / 2.0, info.height / 2.0));
        let demo = D::new(&mut stage, values)
            .map_err(|e| DemoError::Init { demo: info.id, message: e.to_string() })?;
        attach(&mut stage, D::enter_frame, D::on_event);
        Ok(Run { demo, stage, info, defaults, values, seed, error_hook: None })
    }

    /// Installs a listener-error hook on this run's stage; see
    /// [`RunningDemo::on_listener_error`].
    pub fn on_listener_error(&mut self, hook: impl FnMut(&ListenerFailure) + 'static) {
        self.share_error_hook(SharedErrorHook(Rc::new(RefCell::new(Box::new(hook)))));
    }

    fn share_error_hook(&mut self, hook: SharedErrorHook) {
        let called = Rc::clone(&hook.0);
        self.stage.on_listener_error(move |e| (called.borrow_mut())(e));
        self.error_hook = Some(hook);
    }

    /// One frame.
    pub fn advance_frame(&mut self) {
        self.stage.advance_frame(&mut self.demo);
        self.sync_values();
    }

    /// `n` frames.
    pub fn run_frames(&mut self, n: u64) {
        for _ in 0..n {
            self.advance_frame();
        }
    }

    /// Replays `script` up to `last_frame`; see [`Stage::run_script`].
    pub fn run_script(&mut self, script: &InputScript, last_frame: u64) {
        self.stage.run_script(&mut self.demo, script, last_frame);
        self.sync_values();
    }

    /// An on-stage slider may have moved a parameter during the frame.
    fn sync_values(&mut self) {
        if let Some(p) = self.demo.params_mut() {
            self.values = *p;
        }
    }

    fn index(&self, name: &str) -> Result<usize, DemoError> {
        <D::Params as Params>::index(name).ok_or_else(|| DemoError::UnknownParam {
            demo: self.info.id,
            name: name.to_string(),
            known: <D::Params as Params>::LIST.iter().map(|p| p.spec.name).collect(),
        })
    }
}

impl<D: BookDemo> RunningDemo for Run<D> {
    fn info(&self) -> &'static DemoInfo {
        self.info
    }
    fn advance_frame(&mut self) {
        Run::advance_frame(self);
    }
    fn advance_frame_with(&mut self, on_update: &mut dyn FnMut(RenderList<'_>)) {
        self.stage.advance_frame_with(&mut self.demo, &mut |stage| on_update(stage.render_list()));
        self.sync_values();
    }
    fn frame(&self) -> u64 {
        self.stage.frame()
    }
    fn skip_time(&mut self, ms: f64) {
        self.stage.skip_time(ms);
    }
    fn render_list(&self) -> RenderList<'_> {
        self.stage.render_list()
    }
    fn stage_size(&self) -> (f64, f64) {
        (self.stage.stage_width(), self.stage.stage_height())
    }
    fn background(&self) -> u32 {
        self.stage.background_color()
    }
    fn frame_rate(&self) -> f64 {
        self.stage.frame_rate()
    }
    fn queue_input(&mut self, input: StageInput) {
        self.stage.queue_input(input);
    }
    fn run_script(&mut self, script: &InputScript, last_frame: u64) {
        Run::run_script(self, script, last_frame);
    }
    fn params(&self) -> Vec<ParamSpec> {
        <D::Params as Params>::LIST.iter().map(|p| p.spec).collect()
    }
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), DemoError> {
        let param = <D::Params as Params>::LIST[self.index(name)?];
        param.spec.check(value)?;
        (param.set)(&mut self.values, value);
        if param.spec.restarts {
            let seed = self.seed;
            self.reset(seed)
        } else {
            if let Some(p) = self.demo.params_mut() {
                (param.set)(p, value);
            }
            Ok(())
        }
    }
    fn param(&self, name: &str) -> Option<f64> {
        let i = <D::Params as Params>::index(name)?;
        Some((<D::Params as Params>::LIST[i].get)(&self.values))
    }
    fn param_default(&self, name: &str) -> Option<f64> {
        let i = <D::Params as Params>::index(name)?;
        Some((<D::Params as Params>::LIST[i].get)(&self.defaults))
    }
    fn reset(&mut self, seed: u64) -> Result<(), DemoError> {
        let hook = self.error_hook.clone();
        *self = Run::build(self.info, self.defaults, self.values, seed)?;
        if let Some(hook) = hook {
            self.share_error_hook(hook);
        }
        Ok(())
    }
    fn seed(&self) -> u64 {
        self.seed
    }
    fn take_trace(&mut self) -> Vec<String> {
        self.stage.take_trace()
    }
    fn take_errors(&mut self) -> Vec<String> {
        self.stage.take_listener_errors().into_iter().map(|e| e.message).collect()
    }
    fn on_listener_error(&mut self, hook: ListenerErrorHook) {
        self.share_error_hook(SharedErrorHook(Rc::new(RefCell::new(hook))));
    }
    fn overlays(&self) -> Vec<Overlay> {
        self.demo.overlays(&self.stage)
    }
    fn take_sound_plays(&mut self) -> Vec<SoundPlay> {
        self.stage.sounds_mut().take_plays()
    }
    fn sounds(&self) -> &SoundLibrary {
        self.stage.sounds()
    }
}

/// One catalog row: the description and a constructor.
#[derive(Clone, Copy)]
pub struct DemoEntry {
    /// The description.
    pub info: &'static DemoInfo,
    /// For a variant, the entry of the demo whose code it runs.
    pub variant_of: Option<&'static DemoInfo>,
    start: fn(u64) -> Result<Box<dyn RunningDemo>, DemoError>,
}

impl fmt::Debug for DemoEntry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("DemoEntry").field("id", &self.info.id).finish_non_exhaustive()
    }
}

fn start_boxed<D: BookDemo>(seed: u64) -> Result<Box<dyn RunningDemo>, DemoError> {
    Ok(Box::new(start::<D>(seed)?))
}

fn start_variant_boxed<V: Variant>(seed: u64) -> Result<Box<dyn RunningDemo>, DemoError> {
    Ok(Box::new(start_variant::<V>(seed)?))
}

impl DemoEntry {
    /// The entry for demo type `D`.
    pub const fn of<D: BookDemo>() -> DemoEntry {
        DemoEntry { info: D::INFO, variant_of: None, start: start_boxed::<D> }
    }

    /// The entry for variant `V`.
    pub const fn variant<V: Variant>() -> DemoEntry {
        DemoEntry {
            info: V::INFO,
            variant_of: Some(<V::Base as BookDemo>::INFO),
            start: start_variant_boxed::<V>,
        }
    }

    /// Starts the demo with `seed`, parameters at their starting values, at frame 0.
    ///
    /// # Errors
    /// [`DemoError::Init`] if the demo's constructor fails (a bug).
    pub fn create(&self, seed: u64) -> Result<Box<dyn RunningDemo>, DemoError> {
        (self.start)(seed)
    }
}

/// Every demo, in book order.
pub fn catalog() -> &'static [DemoEntry] {
    crate::CATALOG
}

/// The demo with this id.
pub fn find(id: &str) -> Option<&'static DemoEntry> {
    catalog().iter().find(|e| e.info.id == id)
}

/// [`find`], or an [`DemoError::UnknownDemo`] carrying up to three suggestions.
///
/// # Errors
/// `UnknownDemo` when no id matches exactly.
pub fn lookup(id: &str) -> Result<&'static DemoEntry, DemoError> {
    find(id).ok_or_else(|| DemoError::UnknownDemo {
        id: id.to_string(),
        suggestions: closest_ids(id, 3),
    })
}

/// Up to `n` catalog ids closest to `query`, best first: ids containing the query come
/// first (shortest first), then the others by edit distance, keeping only plausible ones
/// (distance at most half the query's length, and at least 3).
pub fn closest_ids(query: &str, n: usize) -> Vec<&'static str> {
    let q = query.to_ascii_lowercase();
    let mut scored: Vec<(usize, &'static str)> = catalog()
        .iter()
        .filter_map(|e| {
            let id = e.info.id;
            if !q.is_empty() && id.contains(q.as_str()) {
                return Some((id.len() - q.len(), id));
            }
            let d = levenshtein(&q, id);
            (d <= (q.len() / 2).max(3)).then_some((1000 + d, id))
        })
        .collect();
    scored.sort();
    scored.into_iter().take(n).map(|(_, id)| id).collect()
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance() {
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(levenshtein("", "abc"), 3);
        assert_eq!(levenshtein("same", "same"), 0);
    }

    #[test]
    fn param_spec_checks() {
        let p = ParamSpec::live("g", "Gravity", 0.0, 2.0, 0.1);
        assert!(p.check(0.0).is_ok() && p.check(2.0).is_ok());
        assert!(matches!(p.check(2.5), Err(DemoError::OutOfRange { .. })));
        assert!(matches!(p.check(f64::NAN), Err(DemoError::NotFinite { .. })));
        assert!(matches!(p.check(f64::NEG_INFINITY), Err(DemoError::NotFinite { .. })));
        assert!(p.check(0.5).is_ok());
        let n = ParamSpec::restart("n", "Count", 1.0, 10.0, 1.0).whole(true);
        assert!(matches!(n.check(2.5), Err(DemoError::NotWhole { .. })) && n.check(2.0).is_ok());
    }
}
