//! The runtime: the stage with its display list, listeners and event dispatch, input, drag,
//! focus, the fixed-step frame loop, the virtual clock, timers and the seeded RNG.
//!
//! # User state without `Rc<RefCell<…>>`
//!
//! A [`Stage<S>`] is generic over the program's own state `S`. Listeners are closures of type
//! `FnMut(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult`, and every call that can run
//! listeners ([`advance_frame`](Stage::advance_frame), [`dispatch_event`](Stage::dispatch_event),
//! …) takes the state as `&mut S`. So a listener sees the program's state *and* the whole
//! stage (display list, other listeners, timers, drag) as two plain mutable borrows — no shared
//! ownership in user code:
//!
//! ```
//! use kinetica_core::stage::Stage;
//! use kinetica_core::events::EventType;
//!
//! struct Game { vx: f64, frames: u32 }
//! let mut game = Game { vx: 5.0, frames: 0 };
//! let mut stage: Stage<Game> = Stage::new(550.0, 400.0);
//! stage.set_pixel_snap(kinetica_core::display::PixelSnap::Exact);
//! let ball = stage.create_sprite();
//! stage.add_child(stage.root(), ball).unwrap();
//! stage.add_event_listener(ball, EventType::EnterFrame, move |game: &mut Game, stage, _event| {
//!     let b = stage.get_mut(ball)?;
//!     b.set_x(b.x() + game.vx);
//!     game.frames += 1;
//!     Ok(())
//! });
//! stage.advance_frame(&mut game);
//! stage.advance_frame(&mut game);
//! assert_eq!(stage.get(ball).unwrap().x(), 10.0);
//! assert_eq!(game.frames, 2);
//! ```
//!
//! Programs whose state lives in one struct implement [`Demo`] instead and run in a
//! [`Player`]; its hooks are ordinary listeners underneath, so both styles mix freely.
//!
//! # Listener identity
//!
//! Rust closures have no identity, so a listener is named by a [`ListenerId`]. Create one with
//! [`Stage::listener`] and register it on as many targets and types as needed, exactly like
//! passing the same function to several `addEventListener` calls; registering the same
//! (target, type, listener, use_capture) twice is a no-op, and
//! [`remove_event_listener`](Stage::remove_event_listener) takes the id.
//! [`add_event_listener`](Stage::add_event_listener) is the one-shot shorthand: it creates the
//! listener, registers it, and frees it when its last registration is removed.
//!
//! # Dispatch rules
//!
//! - Path fixed at dispatch start: capture from the stage down to the target's parent
//!   (`use_capture` listeners only), the target, then bubbling back up (bubbling events only).
//! - On each object: priority (higher first), then registration order. The object's list is
//!   copied when the event reaches it: listeners added meanwhile wait for the next event,
//!   listeners removed meanwhile still run this once (Flash's documented rule).
//! - Removing a child, or the target itself, during dispatch is safe: the path is a list of
//!   ids; a disposed object on it is skipped.
//! - A listener is never re-entered: if it dispatches an event that would call itself, that
//!   inner call skips it.
//! - ADDED / REMOVED / ADDED_TO_STAGE / REMOVED_FROM_STAGE and RESIZE are delivered right after
//!   the listener that caused them returns (or at the next dispatch or frame when the change
//!   was made outside any listener), in the order the changes happened.
//! - An `Err` returned by a listener does not stop the player, as Flash's uncaught errors do
//!   not: it is stored for [`take_listener_errors`](Stage::take_listener_errors) and handed to
//!   the host's [`on_listener_error`](Stage::on_listener_error) hook as it happens.

mod demo;
mod fast_hash;
mod input;
mod rng;
mod script;
mod timer;

pub use demo::{Demo, EventHook, FrameHook, Player, attach};
pub use input::StageInput;
pub use rng::Pcg32;
pub use script::{InputScript, ScriptError, ScriptLine};
pub use timer::{MAX_TIMER_DELAY_MS, MAX_TIMER_TICK_CAP, Timer, TimerId};

use crate::bitmap::{BitmapData, BitmapLibrary};
use crate::display::{
    BitmapRef, DisplayError, DisplayList, DisplayObject, ObjectId, ObjectKind, PixelSnap,
};
use crate::events::{Dispatcher, Event, EventPhase, EventType};
use crate::geom::{Matrix, Point, Rectangle};
use fast_hash::FastMap;
use input::InputState;
use slotmap::SlotMap;
use std::collections::VecDeque;
use std::fmt;
use std::ops::RangeBounds;

/// Generates the stage's one-line forwards to its display list: each keeps its own doc line
/// and links the `DisplayList` method, whose doc has the details and errors.
macro_rules! forward_to_display {
    () => {};
    ($(#[doc = $doc:expr])* fn $name:ident(&self $(, $arg:ident: $ty:ty)* $(,)?) -> $ret:ty; $($rest:tt)*) => {
        $(#[doc = $doc])*
        #[doc = ""]
        #[doc = concat!("Forwards to [`DisplayList::", stringify!($name), "`], which has the details and errors.")]
        pub fn $name(&self $(, $arg: $ty)*) -> $ret {
            self.display.$name($($arg),*)
        }
        forward_to_display!($($rest)*);
    };
    ($(#[doc = $doc:expr])* fn $name:ident(&mut self $(, $arg:ident: $ty:ty)* $(,)?) -> $ret:ty; $($rest:tt)*) => {
        $(#[doc = $doc])*
        #[doc = ""]
        #[doc = concat!("Forwards to [`DisplayList::", stringify!($name), "`], which has the details and errors.")]
        pub fn $name(&mut self $(, $arg: $ty)*) -> $ret {
            self.display.$name($($arg),*)
        }
        forward_to_display!($($rest)*);
    };
}

/// What a listener returns: `Ok(())`, or any error, which is recorded and does not stop the
/// player.
pub type ListenerResult = Result<(), Box<dyn std::error::Error>>;

type Callback<S> = Box<dyn FnMut(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult>;

slotmap::new_key_type! {
    /// Names a listener function; see the module docs on listener identity.
    pub struct ListenerId;
}

/// Why a stage operation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum StageError {
    /// A display-list error (stale id, not a child, …).
    Display(DisplayError),
    /// The listener id was released.
    StaleListener,
    /// The timer id was disposed.
    StaleTimer,
    /// A timer delay that is negative or not finite (Flash throws a RangeError).
    BadDelay,
    /// A stage size or frame rate that is not positive and finite.
    BadSetting,
    /// Only sprites and the stage can take keyboard focus (Flash's `InteractiveObject`).
    NotInteractive,
    /// The sound channel id names no channel of this stage.
    UnknownChannel,
}

impl fmt::Display for StageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StageError::Display(e) => e.fmt(f),
            StageError::StaleListener => write!(f, "listener id is stale: it was released"),
            StageError::StaleTimer => write!(f, "timer id is stale: the timer was disposed"),
            StageError::BadDelay => {
                write!(f, "timer delay must be a finite number of ms, 0 or more")
            }
            StageError::BadSetting => {
                write!(f, "stage sizes and the frame rate must be positive, finite numbers")
            }
            StageError::NotInteractive => {
                write!(f, "only sprites and the stage can take keyboard focus")
            }
            StageError::UnknownChannel => write!(f, "no such sound channel on this stage"),
        }
    }
}

impl std::error::Error for StageError {}

impl From<DisplayError> for StageError {
    fn from(e: DisplayError) -> Self {
        StageError::Display(e)
    }
}

/// Flash's `StageQuality`; renderers map it to anti-aliasing (MSAA samples on the GPU).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StageQuality {
    /// No anti-aliasing.
    Low,
    /// 2× anti-aliasing.
    Medium,
    /// 4× anti-aliasing (Flash's default).
    #[default]
    High,
    /// The best the backend offers.
    Best,
}

/// How many listener errors a stage keeps for [`Stage::take_listener_errors`]; past it the
/// oldest are dropped, so a listener that fails every frame cannot grow memory without end.
pub const MAX_STORED_LISTENER_ERRORS: usize = 100;

/// A listener's `Err`, as recorded by the stage. `Display` writes
/// `frame 12, enterFrame: <message>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ListenerFailure {
    /// Frame number when it happened (0 before the first frame).
    pub frame: u64,
    /// The event being dispatched.
    pub event: EventType,
    /// The error's message.
    pub message: String,
}

impl fmt::Display for ListenerFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "frame {}, {}: {}", self.frame, self.event.as_str(), self.message)
    }
}

/// A host's hook for listener errors, boxed; see [`Stage::on_listener_error`].
pub type ListenerErrorHook = Box<dyn FnMut(&ListenerFailure)>;

struct CallbackSlot<S> {
    f: Option<Callback<S>>,
    auto: bool,
    registrations: usize,
}

#[derive(Debug, Clone, Copy)]
struct Registration {
    listener: ListenerId,
    use_capture: bool,
    priority: i32,
}

/// The stage: display list root, listeners, input, time and randomness for one program.
///
/// The display list's tree, property and coordinate methods are forwarded as the stage's own
/// (`stage.add_child(stage.root(), ball)`, `stage.get_mut(ball)?`, `stage.local_to_global(…)`);
/// the rest of [`DisplayList`] is reached through [`display`](Self::display) and
/// [`display_mut`](Self::display_mut).
pub struct Stage<S = ()> {
    display: DisplayList,
    width: f64,
    height: f64,
    frame_rate: f64,
    background: u32,
    quality: StageQuality,
    focus: Option<ObjectId>,
    callbacks: SlotMap<ListenerId, CallbackSlot<S>>,
    registry: FastMap<(Dispatcher, EventType), Vec<Registration>>,
    type_counts: FastMap<EventType, usize>,
    enter_frame_targets: Vec<Dispatcher>,
    pool: Vec<Vec<ListenerId>>,
    errors: Vec<ListenerFailure>,
    error_hook: Option<ListenerErrorHook>,
    pending_stage: Vec<Event>,
    flushing: bool,
    current: Option<ListenerId>,
    queue: VecDeque<StageInput>,
    input: InputState,
    frame: u64,
    clock_base_ms: f64,
    frames_at_rate: u64,
    timers: SlotMap<TimerId, Timer>,
    timer_order: Vec<TimerId>,
    timer_cap: u32,
    update_requested: bool,
    rng: Pcg32,
    bitmaps: BitmapLibrary,
    sounds: crate::sound::SoundLibrary,
    trace: Vec<String>,
}

impl<S> fmt::Debug for Stage<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Stage")
            .field("size", &(self.width, self.height))
            .field("frame_rate", &self.frame_rate)
            .field("frame", &self.frame)
            .field("objects", &self.display.len())
            .field("listeners", &self.callbacks.len())
            .finish_non_exhaustive()
    }
}

impl<S> Default for Stage<S> {
    /// 550×400 (the Flash IDE default), 30 fps, white, twips on, seed 0.
    fn default() -> Self {
        Stage::new(550.0, 400.0)
    }
}

impl<S> Stage<S> {
    /// A stage of `width × height` pixels at 30 fps, white background, twip snapping on, RNG
    /// seed 0. Non-positive or non-finite sizes fall back to 550×400.
    ///
    /// # Twips
    /// Positions snap to twips (1/20 px, truncating) as in Flash: `set_x(10.03)` stores
    /// `10.0`. That is the default because the book's listings and traced numbers depend on it
    /// (chapter 8's easing stalls at 99.95 instead of reaching 100) and so do the demos'
    /// golden images. A game that wants exact sub-twip positions turns it off:
    ///
    /// ```
    /// use kinetica_core::Stage;
    /// let mut stage: Stage = Stage::new(800.0, 600.0).with_twips(false);
    /// let ball = stage.create_sprite();
    /// stage.get_mut(ball).unwrap().set_x(10.03);
    /// assert_eq!(stage.get(ball).unwrap().x(), 10.03);
    /// ```
    ///
    /// [`set_pixel_snap`](Self::set_pixel_snap) switches it later.
    pub fn new(width: f64, height: f64) -> Self {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        let (width, height) =
            if ok(width) && ok(height) { (width, height) } else { (550.0, 400.0) };
        Stage {
            display: DisplayList::new(),
            width,
            height,
            frame_rate: 30.0,
            background: 0xFFFFFF,
            quality: StageQuality::High,
            focus: None,
            callbacks: SlotMap::with_key(),
            registry: FastMap::default(),
            type_counts: FastMap::default(),
            enter_frame_targets: Vec::new(),
            pool: Vec::new(),
            errors: Vec::new(),
            error_hook: None,
            pending_stage: Vec::new(),
            flushing: false,
            current: None,
            queue: VecDeque::new(),
            input: InputState::default(),
            frame: 0,
            clock_base_ms: 0.0,
            frames_at_rate: 0,
            timers: SlotMap::with_key(),
            timer_order: Vec::new(),
            timer_cap: 10,
            update_requested: false,
            rng: Pcg32::new(0),
            bitmaps: BitmapLibrary::new(),
            sounds: crate::sound::SoundLibrary::default(),
            trace: Vec::new(),
        }
    }

    /// The BitmapData this stage's `Bitmap` objects and bitmap fills refer to.
    pub fn bitmaps(&self) -> &BitmapLibrary {
        &self.bitmaps
    }

    /// The stage's sounds and the plays a host has not taken yet.
    pub fn sounds(&self) -> &crate::sound::SoundLibrary {
        &self.sounds
    }

    /// The sound library, to add sounds and take the plays.
    pub fn sounds_mut(&mut self) -> &mut crate::sound::SoundLibrary {
        &mut self.sounds
    }

    /// Flash `sound.play()`: starts `sound` now, at this frame's virtual-clock time, from its
    /// beginning, once, at volume 1, centred. The host hears it
    /// ([`SoundLibrary::take_plays`](crate::sound::SoundLibrary::take_plays)); a headless run
    /// can mix the plays into a file.
    ///
    /// # Errors
    /// [`SoundError::UnknownSound`](crate::sound::SoundError::UnknownSound).
    pub fn play_sound(
        &mut self,
        sound: crate::sound::SoundId,
    ) -> Result<crate::sound::ChannelId, crate::sound::SoundError> {
        self.play_sound_with(sound, 0.0, 1, crate::sound::SoundTransform::default())
    }

    /// Flash `sound.play(startTime, loops, sndTransform)`: starts at `start_ms` into the
    /// sound, plays `loops` times (0 and 1 mean once), with `transform`. Returns the
    /// channel, which gets SOUND_COMPLETE when the last loop ends.
    ///
    /// # Errors
    /// [`SoundError::UnknownSound`](crate::sound::SoundError::UnknownSound).
    pub fn play_sound_with(
        &mut self,
        sound: crate::sound::SoundId,
        start_ms: f64,
        loops: u32,
        transform: crate::sound::SoundTransform,
    ) -> Result<crate::sound::ChannelId, crate::sound::SoundError> {
        let (at, frame) = (self.clock_ms(), self.frame);
        self.sounds.play(sound, at, frame, start_ms, loops, transform)
    }

    /// `SoundChannel.stop()`: the channel falls silent now and sends no SOUND_COMPLETE.
    ///
    /// # Errors
    /// [`StageError::UnknownChannel`].
    pub fn stop_channel(&mut self, channel: crate::sound::ChannelId) -> Result<(), StageError> {
        let now = self.clock_ms();
        self.sounds.stop(channel, now).then_some(()).ok_or(StageError::UnknownChannel)
    }

    /// `channel.soundTransform = transform`: volume and pan from now on.
    ///
    /// # Errors
    /// [`StageError::UnknownChannel`].
    pub fn set_channel_transform(
        &mut self,
        channel: crate::sound::ChannelId,
        transform: crate::sound::SoundTransform,
    ) -> Result<(), StageError> {
        let now = self.clock_ms();
        self.sounds
            .set_transform(channel, now, transform)
            .then_some(())
            .ok_or(StageError::UnknownChannel)
    }

    fn send_sound_completes(&mut self, state: &mut S) {
        for channel in self.sounds.take_completed(self.clock_ms() + 1e-9) {
            let d = Dispatcher::Channel(channel);
            let mut e = Event::of(EventType::SoundComplete);
            e.target = Some(d);
            e.phase = EventPhase::AtTarget;
            self.dispatch_at(state, d, &mut e, false);
            self.flush(state);
        }
    }

    /// The bitmap library, for adding, changing or disposing of BitmapData.
    pub fn bitmaps_mut(&mut self) -> &mut BitmapLibrary {
        &mut self.bitmaps
    }

    /// Stores `data` and creates a `Bitmap` object showing it (Flash `new Bitmap(data)`);
    /// the object is not on the list until added.
    pub fn create_bitmap_from(&mut self, data: BitmapData) -> ObjectId {
        let (width, height) = (data.width(), data.height());
        let key = self.bitmaps.insert(data);
        self.display.create_bitmap(BitmapRef::new(key, width, height))
    }

    /// The display list, for what the stage does not forward (its length, a raw pointer
    /// position) and for code written against a bare [`DisplayList`].
    pub fn display(&self) -> &DisplayList {
        &self.display
    }
    /// The display list, mutably; see [`display`](Self::display).
    pub fn display_mut(&mut self) -> &mut DisplayList {
        &mut self.display
    }

    // ---- settings -----------------------------------------------------------------------

    /// Stage width in pixels (Flash `stageWidth`).
    pub fn stage_width(&self) -> f64 {
        self.width
    }
    /// Stage height in pixels.
    pub fn stage_height(&self) -> f64 {
        self.height
    }
    /// Resizes the stage and queues a RESIZE event to the stage root (delivered at the next
    /// dispatch point). Same size: nothing happens.
    ///
    /// # Errors
    /// `BadSetting` for sizes that are not positive and finite.
    pub fn set_stage_size(&mut self, width: f64, height: f64) -> Result<(), StageError> {
        if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0) {
            return Err(StageError::BadSetting);
        }
        if (width, height) != (self.width, self.height) {
            self.width = width;
            self.height = height;
            self.pending_stage.push(Event::of(EventType::Resize));
        }
        Ok(())
    }
    /// Frames per second of the fixed step.
    pub fn frame_rate(&self) -> f64 {
        self.frame_rate
    }
    /// Changes the frame rate; the virtual clock keeps its current time and continues at the
    /// new step.
    ///
    /// # Errors
    /// `BadSetting` unless `fps` is positive and finite.
    pub fn set_frame_rate(&mut self, fps: f64) -> Result<(), StageError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(StageError::BadSetting);
        }
        self.clock_base_ms = self.clock_ms();
        self.frames_at_rate = 0;
        self.frame_rate = fps;
        Ok(())
    }
    /// Background colour, 24-bit RGB.
    pub fn background_color(&self) -> u32 {
        self.background
    }
    /// Sets the background colour; only the low 24 bits are used, as in Flash.
    pub fn set_background_color(&mut self, rgb: u32) {
        self.background = rgb & 0xFF_FFFF;
    }
    /// Rendering quality.
    pub fn quality(&self) -> StageQuality {
        self.quality
    }
    /// Sets the rendering quality.
    pub fn set_quality(&mut self, q: StageQuality) {
        self.quality = q;
    }
    /// Switches twip snapping for every object (see [`PixelSnap`] and [`Stage::new`]):
    /// positions already stored keep their values, later sets follow the new mode.
    pub fn set_pixel_snap(&mut self, snap: PixelSnap) {
        self.display.set_pixel_snap(snap);
    }
    /// The stage with Flash's twip snapping on (`true`, the default of [`Stage::new`]) or off
    /// (`false`: positions are stored exactly, [`PixelSnap::Exact`]), for building in one
    /// expression: `Stage::new(800.0, 600.0).with_twips(false)`.
    #[must_use]
    pub fn with_twips(mut self, on: bool) -> Self {
        self.set_pixel_snap(if on { PixelSnap::Twips } else { PixelSnap::Exact });
        self
    }
    /// The object receiving key events, if any (Flash `stage.focus`).
    pub fn focus(&self) -> Option<ObjectId> {
        self.focus.filter(|&f| self.display.is_alive(f))
    }
    /// Gives keyboard focus to `obj` (`None` sends keys to the stage).
    ///
    /// # Errors
    /// `StaleId` for a disposed object, `NotInteractive` for a Shape or Bitmap.
    pub fn set_focus(&mut self, obj: Option<ObjectId>) -> Result<(), StageError> {
        if let Some(o) = obj
            && !self.display.get(o)?.kind().is_interactive()
        {
            return Err(StageError::NotInteractive);
        }
        self.focus = obj;
        Ok(())
    }

    // ---- time and randomness ---------------------------------------------------------------

    /// Number of frames advanced so far.
    pub fn frame(&self) -> u64 {
        self.frame
    }
    fn clock_ms(&self) -> f64 {
        self.clock_base_ms + self.frames_at_rate as f64 * 1000.0 / self.frame_rate
    }
    /// Virtual milliseconds since start, whole ms as Flash's `getTimer()`. Frame `n` runs at
    /// time `n · 1000 / frame_rate`.
    pub fn get_timer(&self) -> u64 {
        // Tolerate float noise so 30 frames at 30 fps read exactly 1000.
        (self.clock_ms() + 1e-9).floor() as u64
    }
    /// Moves the virtual clock on by `ms` milliseconds without running a frame: the time of
    /// frames a slow host dropped, so `get_timer()` (and timers, and sound positions) follow
    /// the wall clock as they do in Flash Player when it falls behind. Negative, NaN and
    /// infinite spans are ignored.
    pub fn skip_time(&mut self, ms: f64) {
        if ms.is_finite() && ms > 0.0 {
            self.clock_base_ms += ms;
        }
    }
    /// The next number in [0, 1) from the stage's seeded generator (`Math.random()`).
    pub fn random(&mut self) -> f64 {
        self.rng.next_f64()
    }
    /// Restarts the generator from `seed`.
    pub fn set_seed(&mut self, seed: u64) {
        self.rng = Pcg32::new(seed);
    }
    /// The generator itself, for other distributions.
    pub fn rng(&mut self) -> &mut Pcg32 {
        &mut self.rng
    }

    // ---- trace ------------------------------------------------------------------------------

    /// Flash `trace(line)`: appends one line to the stage's trace log (the sandbox console
    /// and tests read it). Format numbers with [`crate::trace::format_number`] or write
    /// `kinetica_core::trace!(stage, "x:", x)`, which joins its arguments with spaces as
    /// Flash does.
    pub fn trace(&mut self, line: impl Into<String>) {
        self.trace.push(line.into());
    }
    /// The lines traced since the last [`take_trace`](Self::take_trace).
    pub fn trace_log(&self) -> &[String] {
        &self.trace
    }
    /// Takes the traced lines, leaving the log empty.
    pub fn take_trace(&mut self) -> Vec<String> {
        std::mem::take(&mut self.trace)
    }
    /// The graphics of `id` (`sprite.graphics` in the book), the one-call form of
    /// `stage.get_mut(id)?.graphics_mut()`.
    ///
    /// # Errors
    /// `StaleId` for a disposed object.
    pub fn graphics(&mut self, id: ObjectId) -> Result<&mut crate::Graphics, DisplayError> {
        Ok(self.display.get_mut(id)?.graphics_mut())
    }

    // ---- listeners ------------------------------------------------------------------------

    /// Creates a listener that can be registered on any number of targets and types; it lives
    /// until [`release_listener`](Self::release_listener).
    pub fn listener<F>(&mut self, f: F) -> ListenerId
    where
        F: FnMut(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult + 'static,
    {
        self.callbacks.insert(CallbackSlot { f: Some(Box::new(f)), auto: false, registrations: 0 })
    }

    /// Flash's `addEventListener(type, f)` for a one-off closure: bubble/target phase,
    /// priority 0. The listener is freed when its registration is removed. A stale target
    /// registers nothing (the returned id is then already released).
    pub fn add_event_listener<F>(
        &mut self,
        target: impl Into<Dispatcher>,
        kind: EventType,
        f: F,
    ) -> ListenerId
    where
        F: FnMut(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult + 'static,
    {
        let id = self.listener(f);
        self.callbacks[id].auto = true;
        if self.add_listener_with(target, kind, id, false, 0).is_err() {
            self.callbacks.remove(id);
        }
        id
    }

    /// Registers `listener` for `kind` on `target` (bubble/target phase, priority 0).
    ///
    /// # Errors
    /// A stale target, timer or listener.
    pub fn add_listener(
        &mut self,
        target: impl Into<Dispatcher>,
        kind: EventType,
        listener: ListenerId,
    ) -> Result<(), StageError> {
        self.add_listener_with(target, kind, listener, false, 0)
    }

    /// Full `addEventListener(type, listener, useCapture, priority)`. Registering the same
    /// (target, kind, listener, use_capture) again does nothing, whatever the priority.
    ///
    /// # Errors
    /// A stale target, timer or listener.
    pub fn add_listener_with(
        &mut self,
        target: impl Into<Dispatcher>,
        kind: EventType,
        listener: ListenerId,
        use_capture: bool,
        priority: i32,
    ) -> Result<(), StageError> {
        let target = target.into();
        self.check_dispatcher(target)?;
        if !self.callbacks.contains_key(listener) {
            return Err(StageError::StaleListener);
        }
        let list = self.registry.entry((target, kind)).or_default();
        if list.iter().any(|r| r.listener == listener && r.use_capture == use_capture) {
            return Ok(());
        }
        let first = list.is_empty();
        // Stable insertion: after every registration of the same or higher priority.
        let at = list.iter().position(|r| r.priority < priority).unwrap_or(list.len());
        list.insert(at, Registration { listener, use_capture, priority });
        self.callbacks[listener].registrations += 1;
        if first && kind == EventType::EnterFrame {
            self.enter_frame_targets.push(target);
        }
        let count = self.type_counts.entry(kind).or_insert(0);
        *count += 1;
        if *count == 1 {
            self.display.set_watch(kind, true);
        }
        Ok(())
    }

    fn check_dispatcher(&self, d: Dispatcher) -> Result<(), StageError> {
        match d {
            Dispatcher::Object(o) => self.display.get(o).map(|_| ()).map_err(StageError::from),
            Dispatcher::Timer(t) => {
                if self.timers.contains_key(t) {
                    Ok(())
                } else {
                    Err(StageError::StaleTimer)
                }
            }
            Dispatcher::Channel(c) => {
                self.sounds.channel(c).map(|_| ()).ok_or(StageError::UnknownChannel)
            }
        }
    }

    /// Flash `removeEventListener`: removes that registration; returns whether there was one
    /// (removing something never registered is a silent no-op, as in Flash).
    pub fn remove_event_listener(
        &mut self,
        target: impl Into<Dispatcher>,
        kind: EventType,
        listener: ListenerId,
        use_capture: bool,
    ) -> bool {
        self.unregister(target.into(), kind, listener, use_capture, true)
    }

    /// Removes one registration. `fix_broadcast` false leaves the ENTER_FRAME target list to
    /// a caller that removes many at once and cleans it in one pass.
    fn unregister(
        &mut self,
        target: Dispatcher,
        kind: EventType,
        listener: ListenerId,
        use_capture: bool,
        fix_broadcast: bool,
    ) -> bool {
        let key = (target, kind);
        let Some(list) = self.registry.get_mut(&key) else { return false };
        let Some(i) =
            list.iter().position(|r| r.listener == listener && r.use_capture == use_capture)
        else {
            return false;
        };
        list.remove(i);
        if list.is_empty() {
            self.registry.remove(&key);
            if kind == EventType::EnterFrame && fix_broadcast {
                self.enter_frame_targets.retain(|&t| t != target);
            }
        }
        if let Some(c) = self.type_counts.get_mut(&kind) {
            *c -= 1;
            if *c == 0 {
                self.display.set_watch(kind, false);
            }
        }
        if let Some(slot) = self.callbacks.get_mut(listener) {
            slot.registrations -= 1;
            if slot.auto && slot.registrations == 0 {
                self.callbacks.remove(listener);
            }
        }
        true
    }

    /// Removes every registration of `listener` and frees it; its id goes stale.
    pub fn release_listener(&mut self, listener: ListenerId) {
        let keys: Vec<((Dispatcher, EventType), bool)> = self
            .registry
            .iter()
            .flat_map(|(k, v)| {
                v.iter().filter(|r| r.listener == listener).map(|r| (*k, r.use_capture))
            })
            .collect();
        for ((t, kind), cap) in keys {
            self.remove_event_listener(t, kind, listener, cap);
        }
        self.callbacks.remove(listener);
    }

    /// Drops every registration on the dispatchers `gone` accepts, in one pass over the
    /// tables (disposing a big branch stays linear).
    fn remove_all_for(&mut self, gone: impl Fn(Dispatcher) -> bool) {
        let keys: Vec<(Dispatcher, EventType, ListenerId, bool)> = self
            .registry
            .iter()
            .filter(|(k, _)| gone(k.0))
            .flat_map(|(k, v)| v.iter().map(|r| (k.0, k.1, r.listener, r.use_capture)))
            .collect();
        for (d, kind, l, cap) in keys {
            self.unregister(d, kind, l, cap, false);
        }
        let registry = &self.registry;
        self.enter_frame_targets.retain(|&t| registry.contains_key(&(t, EventType::EnterFrame)));
    }

    /// Flash `hasEventListener`: whether `target` itself has a listener for `kind`.
    pub fn has_event_listener(&self, target: impl Into<Dispatcher>, kind: EventType) -> bool {
        self.registry.contains_key(&(target.into(), kind))
    }

    /// Flash `willTrigger`: whether `target` or any ancestor has a listener for `kind`.
    pub fn will_trigger(&self, target: impl Into<Dispatcher>, kind: EventType) -> bool {
        let target = target.into();
        if self.has_event_listener(target, kind) {
            return true;
        }
        match target {
            Dispatcher::Object(o) => self
                .display
                .ancestors(o)
                .unwrap_or_default()
                .into_iter()
                .any(|a| self.has_event_listener(a, kind)),
            Dispatcher::Timer(_) | Dispatcher::Channel(_) => false,
        }
    }

    /// The listener now running, so a closure can remove itself (EasingOff removes its own
    /// ENTER_FRAME listener): `stage.remove_event_listener(t, kind, stage.current_listener()?, false)`.
    pub fn current_listener(&self) -> Option<ListenerId> {
        self.current
    }

    /// Errors returned by listeners since the last
    /// [`take_listener_errors`](Self::take_listener_errors), oldest first: at most
    /// [`MAX_STORED_LISTENER_ERRORS`], the oldest dropped past that.
    pub fn listener_errors(&self) -> &[ListenerFailure] {
        &self.errors
    }
    /// Takes the stored listener errors, leaving none.
    pub fn take_listener_errors(&mut self) -> Vec<ListenerFailure> {
        std::mem::take(&mut self.errors)
    }
    /// Installs `hook`, called with each listener error the moment the listener returns it
    /// (frame number, event and message), so a host can log it or show it at once; it
    /// replaces an earlier hook. Without a hook nothing is printed: errors are only stored
    /// for [`take_listener_errors`](Self::take_listener_errors) (capped, oldest dropped), and
    /// they still are with one, so a host may use either or both.
    ///
    /// ```
    /// use kinetica_core::{Stage, events::EventType};
    /// let mut stage: Stage = Stage::default();
    /// stage.on_listener_error(|e| eprintln!("listener error: {e}"));
    /// stage.add_event_listener(stage.root(), EventType::EnterFrame, |_, _, _| Err("oops".into()));
    /// stage.advance_frame(&mut ()); // prints "listener error: frame 1, enterFrame: oops"
    /// assert_eq!(stage.take_listener_errors()[0].message, "oops");
    /// ```
    pub fn on_listener_error(&mut self, hook: impl FnMut(&ListenerFailure) + 'static) {
        self.error_hook = Some(Box::new(hook));
    }
    /// Removes the hook [`on_listener_error`](Self::on_listener_error) installed.
    pub fn clear_listener_error_hook(&mut self) {
        self.error_hook = None;
    }

    // ---- dispatch ---------------------------------------------------------------------------

    /// Flash `dispatchEvent`: sends `event` to `target` through capture, target and bubble
    /// phases, and returns it (phase flags as left by the listeners).
    pub fn dispatch_event(
        &mut self,
        state: &mut S,
        target: impl Into<Dispatcher>,
        event: Event,
    ) -> Event {
        let target = target.into();
        let mut event = event;
        self.flush(state);
        let path = match target {
            Dispatcher::Object(o) => {
                if self.type_counts.get(&event.kind()).is_none_or(|&c| c == 0) {
                    event.target = Some(target);
                    return event;
                }
                self.display.ancestors(o).unwrap_or_default()
            }
            Dispatcher::Timer(_) | Dispatcher::Channel(_) => Vec::new(),
        };
        self.dispatch_along(state, target, &path, &mut event);
        self.flush(state);
        event
    }

    /// Dispatch with a given ancestor path (nearest first).
    fn dispatch_along(
        &mut self,
        state: &mut S,
        target: Dispatcher,
        path: &[ObjectId],
        event: &mut Event,
    ) {
        event.target = Some(target);
        event.stop = false;
        event.stop_now = false;
        event.phase = EventPhase::Capturing;
        for &a in path.iter().rev() {
            self.dispatch_at(state, Dispatcher::Object(a), event, true);
            if event.stop {
                return;
            }
        }
        event.phase = EventPhase::AtTarget;
        self.dispatch_at(state, target, event, false);
        if event.stop || !event.bubbles() {
            return;
        }
        event.phase = EventPhase::Bubbling;
        for &a in path {
            self.dispatch_at(state, Dispatcher::Object(a), event, false);
            if event.stop {
                return;
            }
        }
    }

    /// Runs the listeners of one object for one phase, from a copy of its list.
    fn dispatch_at(&mut self, state: &mut S, node: Dispatcher, event: &mut Event, capture: bool) {
        if let Dispatcher::Object(o) = node
            && !self.display.is_alive(o)
        {
            return;
        }
        let Some(list) = self.registry.get(&(node, event.kind())) else { return };
        let mut buf = self.pool.pop().unwrap_or_default();
        buf.extend(list.iter().filter(|r| r.use_capture == capture).map(|r| r.listener));
        event.current_target = Some(node);
        for &id in &buf {
            self.call(state, id, event);
            if event.stop_now {
                break;
            }
        }
        buf.clear();
        self.pool.push(buf);
    }

    fn call(&mut self, state: &mut S, id: ListenerId, event: &mut Event) {
        let Some(mut f) = self.callbacks.get_mut(id).and_then(|s| s.f.take()) else {
            return;
        };
        let outer = self.current.replace(id);
        let result = f(state, self, event);
        self.current = outer;
        if let Some(slot) = self.callbacks.get_mut(id) {
            slot.f = Some(f);
        }
        if let Err(e) = result {
            let failure =
                ListenerFailure { frame: self.frame, event: event.kind(), message: e.to_string() };
            if let Some(hook) = self.error_hook.as_mut() {
                hook(&failure);
            }
            if self.errors.len() == MAX_STORED_LISTENER_ERRORS {
                self.errors.remove(0);
            }
            self.errors.push(failure);
        }
        self.flush(state);
    }

    /// Delivers queued tree events (ADDED, REMOVED, …) and RESIZE now. Called by every
    /// dispatch and frame; call it yourself after changing the tree outside any listener if
    /// you need those events before the next frame.
    pub fn flush(&mut self, state: &mut S) {
        if self.flushing {
            return;
        }
        self.flushing = true;
        loop {
            if !self.pending_stage.is_empty() {
                let events = std::mem::take(&mut self.pending_stage);
                let root = self.display.root();
                for mut e in events {
                    self.dispatch_along(state, Dispatcher::Object(root), &[], &mut e);
                }
                continue;
            }
            if self.display.has_tree_events() {
                for te in self.display.take_tree_events() {
                    if !self.display.is_alive(te.target) {
                        continue;
                    }
                    let mut e = Event::of(te.kind);
                    self.dispatch_along(state, Dispatcher::Object(te.target), &te.path, &mut e);
                }
                continue;
            }
            break;
        }
        self.flushing = false;
    }

    // ---- the display list's methods, on the stage -----------------------------------------

    // Each forwards to the display list, so `stage.add_child(stage.root(), b)` reads as in
    // Flash. They are inherent methods rather than a `Deref` to the list because a method
    // found through `DerefMut` borrows the stage before its arguments are evaluated, so that
    // call would not compile.
    forward_to_display! {
        /// The stage root, which is always on the list.
        fn root(&self) -> ObjectId;
        /// Whether the id still refers to a live object.
        fn is_alive(&self, id: ObjectId) -> bool;
        /// How new position values are snapped ([`set_pixel_snap`](Self::set_pixel_snap)).
        fn pixel_snap(&self) -> PixelSnap;
        /// A new, detached object of `kind` (a second stage is refused: `AddStage`).
        fn create(&mut self, kind: ObjectKind) -> Result<ObjectId, DisplayError>;
        /// A new, detached `Sprite` at (0, 0): it exists but is not drawn until added.
        fn create_sprite(&mut self) -> ObjectId;
        /// A new, detached `Shape`.
        fn create_shape(&mut self) -> ObjectId;
        /// A new, detached `TextField`: empty, 100×100, black 12-px text.
        fn create_text_field(&mut self) -> ObjectId;
        /// A new, detached `Bitmap` showing `bitmap` (see also
        /// [`create_bitmap_from`](Self::create_bitmap_from)).
        fn create_bitmap(&mut self, bitmap: BitmapRef) -> ObjectId;
        /// Read access to an object's properties.
        fn get(&self, id: ObjectId) -> Result<&DisplayObject, DisplayError>;
        /// Write access to an object's properties.
        fn get_mut(&mut self, id: ObjectId) -> Result<&mut DisplayObject, DisplayError>;
        /// The parent of `id` (`None` when detached, and for the stage).
        fn parent(&self, id: ObjectId) -> Result<Option<ObjectId>, DisplayError>;
        /// Whether `id` is on the display list.
        fn is_on_stage(&self, id: ObjectId) -> Result<bool, DisplayError>;
        /// Ancestors of `id`, nearest first.
        fn ancestors(&self, id: ObjectId) -> Result<Vec<ObjectId>, DisplayError>;
        /// `id` and all its descendants, in render order.
        fn subtree(&self, id: ObjectId) -> Result<Vec<ObjectId>, DisplayError>;
        /// Number of children of a container (Flash `numChildren`).
        fn num_children(&self, parent: ObjectId) -> Result<usize, DisplayError>;
        /// Flash `addChild`: adds `child` on top of `parent`'s children, moving it from its
        /// old parent.
        fn add_child(&mut self, parent: ObjectId, child: ObjectId) -> Result<(), DisplayError>;
        /// Flash `addChildAt`: inserts `child` at `index` (0 = bottom).
        fn add_child_at(
            &mut self,
            parent: ObjectId,
            child: ObjectId,
            index: usize,
        ) -> Result<(), DisplayError>;
        /// Flash `removeChild`: detaches `child` without destroying it.
        fn remove_child(&mut self, parent: ObjectId, child: ObjectId) -> Result<(), DisplayError>;
        /// Flash `removeChildAt`: removes and returns the child at `index`.
        fn remove_child_at(&mut self, parent: ObjectId, index: usize) -> Result<ObjectId, DisplayError>;
        /// Flash `removeChildren`, with a Rust range of indices.
        fn remove_children(
            &mut self,
            parent: ObjectId,
            range: impl RangeBounds<usize>,
        ) -> Result<Vec<ObjectId>, DisplayError>;
        /// Flash `getChildAt`: the child at `index` (0 = bottom).
        fn get_child_at(&self, parent: ObjectId, index: usize) -> Result<ObjectId, DisplayError>;
        /// Flash `getChildByName`: the first child with that name, or `None`.
        fn get_child_by_name(
            &self,
            parent: ObjectId,
            name: &str,
        ) -> Result<Option<ObjectId>, DisplayError>;
        /// Flash `getChildIndex`: the index of `child` in `parent`.
        fn get_child_index(&self, parent: ObjectId, child: ObjectId) -> Result<usize, DisplayError>;
        /// Flash `setChildIndex`: moves `child` to `index`, shifting the others.
        fn set_child_index(
            &mut self,
            parent: ObjectId,
            child: ObjectId,
            index: usize,
        ) -> Result<(), DisplayError>;
        /// Flash `swapChildren`: swaps the positions of two children.
        fn swap_children(
            &mut self,
            parent: ObjectId,
            a: ObjectId,
            b: ObjectId,
        ) -> Result<(), DisplayError>;
        /// Flash `swapChildrenAt`: swaps the children at two indices.
        fn swap_children_at(&mut self, parent: ObjectId, i: usize, j: usize) -> Result<(), DisplayError>;
        /// Flash `contains`: whether `other` is `parent` or one of its descendants.
        fn contains(&self, parent: ObjectId, other: ObjectId) -> Result<bool, DisplayError>;
        /// `transform.matrix` of `id`.
        fn matrix(&self, id: ObjectId) -> Result<Matrix, DisplayError>;
        /// Assigns `transform.matrix` of `id`.
        fn set_matrix(&mut self, id: ObjectId, m: Matrix) -> Result<(), DisplayError>;
        /// `transform.concatenatedMatrix`: local space of `id` to stage space.
        fn concatenated_matrix(&self, id: ObjectId) -> Result<Matrix, DisplayError>;
        /// Flash `localToGlobal`: a point in `id`'s space to stage space.
        fn local_to_global(&self, id: ObjectId, p: Point) -> Result<Point, DisplayError>;
        /// Flash `globalToLocal`: a stage point to `id`'s space.
        fn global_to_local(&self, id: ObjectId, p: Point) -> Result<Point, DisplayError>;
        /// The pointer in stage space (`stage.mouseX`, `stage.mouseY`).
        fn mouse_position(&self) -> Point;
        /// The pointer's x in `id`'s local space (Flash `mouseX`).
        fn mouse_x(&self, id: ObjectId) -> Result<f64, DisplayError>;
        /// The pointer's y in `id`'s local space (Flash `mouseY`).
        fn mouse_y(&self, id: ObjectId) -> Result<f64, DisplayError>;
        /// The bounds of `id`'s own content and its descendants' in its local space.
        fn content_bounds(&self, id: ObjectId, strokes: bool) -> Result<Option<Rectangle>, DisplayError>;
        /// Flash `getBounds(space)`: `id`'s bounds, strokes included, in `space`'s coordinates.
        fn get_bounds(&self, id: ObjectId, space: ObjectId) -> Result<Rectangle, DisplayError>;
        /// Flash `getRect(space)`: as `get_bounds` without strokes.
        fn get_rect(&self, id: ObjectId, space: ObjectId) -> Result<Rectangle, DisplayError>;
        /// Width of `id`'s bounds in its parent's space (Flash `width`).
        fn width(&self, id: ObjectId) -> Result<f64, DisplayError>;
        /// Height of `id`'s bounds in its parent's space (Flash `height`).
        fn height(&self, id: ObjectId) -> Result<f64, DisplayError>;
        /// Sets Flash `width` by rescaling `id`.
        fn set_width(&mut self, id: ObjectId, w: f64) -> Result<(), DisplayError>;
        /// Sets Flash `height` by rescaling `id`.
        fn set_height(&mut self, id: ObjectId, h: f64) -> Result<(), DisplayError>;
        /// Flash `hitTestObject`: whether the stage bounds of `a` and `b` overlap.
        fn hit_test_object(&self, a: ObjectId, b: ObjectId) -> Result<bool, DisplayError>;
        /// Flash `hitTestPoint(x, y, shapeFlag)`, with a stage point.
        fn hit_test_point(&self, id: ObjectId, x: f64, y: f64, shape_flag: bool) -> Result<bool, DisplayError>;
        /// Flash `getObjectsUnderPoint`: the objects below `parent` under the stage point `p`.
        fn get_objects_under_point(&self, parent: ObjectId, p: Point) -> Result<Vec<ObjectId>, DisplayError>;
        /// The object that would receive a mouse event at the stage point `p`.
        fn mouse_target(&self, p: Point) -> ObjectId;
    }

    /// Where `id` sits in its parent's space: its `x` and `y` together.
    ///
    /// # Errors
    /// `StaleId` for a disposed object.
    pub fn position(&self, id: ObjectId) -> Result<Point, DisplayError> {
        Ok(self.display.get(id)?.position())
    }

    /// Moves `id` to `p` in its parent's space (both coordinates snapped as `set_x` does).
    ///
    /// # Errors
    /// `StaleId` for a disposed object.
    pub fn set_position(&mut self, id: ObjectId, p: Point) -> Result<(), DisplayError> {
        self.display.get_mut(id)?.set_position(p.x, p.y);
        Ok(())
    }

    // ---- lifetime ---------------------------------------------------------------------------

    /// Destroys `id` and its descendants (see [`DisplayList::dispose`]) and drops their
    /// listener registrations, focus, hover and drag state.
    ///
    /// # Errors
    /// A stale id, or the stage root.
    pub fn dispose(&mut self, id: ObjectId) -> Result<(), StageError> {
        let gone = self.display.dispose(id)?;
        let dead: std::collections::HashSet<ObjectId> = gone.iter().copied().collect();
        self.remove_all_for(|d| matches!(d, Dispatcher::Object(o) if dead.contains(&o)));
        for o in gone {
            self.input.forget(o);
            if self.focus == Some(o) {
                self.focus = None;
            }
        }
        Ok(())
    }

    // ---- the frame loop ---------------------------------------------------------------------

    /// One fixed step, in Flash's order: bitmaps start a change-tracking epoch
    /// ([`BitmapData::changed_since`]); the clock moves to this frame's time; queued input is
    /// dispatched (each pointer move applying the drag); the active drag is applied once more;
    /// if something moved under a still pointer, MOUSE_OVER/OUT and ROLL_OVER/OUT follow (only
    /// when someone listens for them); ENTER_FRAME is broadcast to every listening object, on the list or not, in the order
    /// they first registered for it; timers due by now fire.
    pub fn advance_frame(&mut self, state: &mut S) {
        self.advance_frame_with(state, &mut |_| {});
    }

    /// [`advance_frame`](Self::advance_frame), calling `on_update` with the stage right after
    /// each input or timer event whose listener called
    /// [`update_after_event`](Self::update_after_event): the moments Flash redraws between
    /// frames. A host renders the stage there (an extra GIF frame, a screen refresh).
    pub fn advance_frame_with(&mut self, state: &mut S, on_update: &mut dyn FnMut(&Stage<S>)) {
        self.frame += 1;
        self.frames_at_rate += 1;
        // A new change-tracking epoch per frame keeps bitmap uploads to what changed.
        self.bitmaps.start_epoch();
        self.flush(state);
        self.update_requested = false;
        while let Some(input) = self.queue.pop_front() {
            self.handle_input(state, input);
            self.deliver_update(on_update);
        }
        self.apply_drag();
        self.refresh_hover(state);
        self.broadcast_enter_frame(state);
        // The frame's own render follows ENTER_FRAME; a request made there needs no extra one.
        self.update_requested = false;
        self.fire_timers(state, on_update);
        self.send_sound_completes(state);
        self.flush(state);
        self.update_requested = false;
    }

    /// Flash `updateAfterEvent()` (of `MouseEvent`, `KeyboardEvent` and `TimerEvent`): asks the
    /// host to draw the stage as soon as the current input or timer listener returns, instead
    /// of at the next frame. Outside such a listener it does nothing, as in Flash.
    pub fn update_after_event(&mut self) {
        self.update_requested = true;
    }

    fn deliver_update(&mut self, on_update: &mut dyn FnMut(&Stage<S>)) {
        if std::mem::take(&mut self.update_requested) {
            on_update(self);
        }
    }

    fn broadcast_enter_frame(&mut self, state: &mut S) {
        let targets = self.enter_frame_targets.clone();
        for t in targets {
            let mut e = Event::of(EventType::EnterFrame);
            e.target = Some(t);
            e.phase = EventPhase::AtTarget;
            self.dispatch_at(state, t, &mut e, false);
        }
    }
}
