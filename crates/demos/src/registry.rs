//! The demo registry: static descriptions of every demo ([`DemoInfo`]) and a running demo
//! behind one object-safe trait ([`RunningDemo`]), so the sandbox and the CLI drive any demo
//! the same way whatever its state type.
//!
//! # The contract
//!
//! - [`catalog`] lists every demo in book order; [`find`] looks one up by its id (exactly the
//!   id in `spec/demos.md`); [`closest_ids`] suggests ids for a typo.
//! - [`DemoEntry::create`] starts a demo with a seed: the stage is built with the demo's size,
//!   background and frame rate, its RNG seeded, parameters at their defaults, and the demo's
//!   `init` run. Positions are exact (`PixelSnap::Exact`), not twips, so the spec's
//!   numbers hold exactly. Nothing has advanced yet: `frame() == 0` is the initial state.
//! - Input is queued in stage pixels and dispatched at the start of the next
//!   [`advance_frame`](RunningDemo::advance_frame), exactly like the stage's own raw input
//!   API and the input-script format ([`InputScript`]).
//! - Parameters are validated against their [`ParamSpec`]: unknown names, NaN/infinite values
//!   and values outside `[min, max]` are an `Err` and change nothing. A parameter marked
//!   [`restarts`](ParamSpec::restarts) (a count, a start position) restarts the demo with the
//!   same seed; the others apply live from the next frame.
//! - [`reset`](RunningDemo::reset) rebuilds the demo from scratch with a seed, keeping the
//!   current parameter values. Same seed, same parameters, same input: same pixels.
//! - [`take_trace`](RunningDemo::take_trace) drains the lines the demo `trace`d (Flash's
//!   number formatting, see [`kinetica_core::trace`](mod@kinetica_core::trace)).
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

use kinetica_core::display::PixelSnap;
use kinetica_core::geom::Point;
use kinetica_core::stage::{InputScript, RawInput};
use kinetica_core::{Demo, Player, RenderList, Stage};
use std::fmt;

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

/// One tweakable number of a demo (a spring constant, a count …), shown as a slider.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// Identifier used by `set_param` and the CLI's `--set NAME=VALUE`.
    pub name: &'static str,
    /// Human label for the slider.
    pub label: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// The book's value.
    pub default: f64,
    /// Slider step (1 for counts).
    pub step: f64,
    /// Whether changing it restarts the demo (counts, start positions) instead of applying
    /// live.
    pub restarts: bool,
}

impl ParamSpec {
    /// A live parameter.
    pub const fn new(
        name: &'static str,
        label: &'static str,
        min: f64,
        max: f64,
        default: f64,
        step: f64,
    ) -> Self {
        ParamSpec { name, label, min, max, default, step, restarts: false }
    }

    /// The same parameter, marked as needing a restart to take effect.
    pub const fn restarting(mut self) -> Self {
        self.restarts = true;
        self
    }

    /// Checks `value` against this spec.
    ///
    /// # Errors
    /// [`DemoError::NotFinite`] or [`DemoError::OutOfRange`].
    pub fn check(&self, value: f64) -> Result<(), DemoError> {
        if !value.is_finite() {
            return Err(DemoError::NotFinite { name: self.name, value });
        }
        if value < self.min || value > self.max {
            return Err(DemoError::OutOfRange {
                name: self.name,
                value,
                min: self.min,
                max: self.max,
            });
        }
        Ok(())
    }
}

/// What the catalog says about a demo: everything the sandbox shows before running it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DemoInfo {
    /// The id from `spec/demos.md`, e.g. `ch05-ship-sim`.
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
    /// Tweakable parameters.
    pub params: &'static [ParamSpec],
}

impl DemoInfo {
    /// A demo on the default stage (550×400, white, 30 fps), no input, no parameters.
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
            params: &[],
        }
    }
    /// With the input it reads and a hint.
    pub const fn input(mut self, input: InputKind, hint: &'static str) -> Self {
        self.input = input;
        self.input_hint = hint;
        self
    }
    /// With a background colour.
    pub const fn background(mut self, rgb: u32) -> Self {
        self.background = rgb;
        self
    }
    /// With a stage size.
    pub const fn size(mut self, width: f64, height: f64) -> Self {
        self.width = width;
        self.height = height;
        self
    }
    /// With a frame rate.
    pub const fn frame_rate(mut self, fps: f64) -> Self {
        self.frame_rate = fps;
        self
    }
    /// With parameters.
    pub const fn params(mut self, params: &'static [ParamSpec]) -> Self {
        self.params = params;
        self
    }
    /// The spec of parameter `name`.
    pub fn param(&self, name: &str) -> Option<&'static ParamSpec> {
        self.params.iter().find(|p| p.name == name)
    }
}

/// Why a registry call failed.
#[derive(Debug, Clone, PartialEq)]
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
    /// The demo's `init` failed (a bug in the demo).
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
    /// Frames advanced since the start or the last reset (0 = the initial state).
    fn frame(&self) -> u64;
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
    fn queue_input(&mut self, input: RawInput);
    /// Replays `script` up to and including frame `last_frame` (see
    /// [`Stage::run_script`]); frames count from the start of the demo.
    fn run_script(&mut self, script: &InputScript, last_frame: u64);
    /// Sets a parameter; see the module docs for validation and restarts.
    ///
    /// # Errors
    /// [`DemoError::UnknownParam`], [`DemoError::NotFinite`], [`DemoError::OutOfRange`]; for
    /// a restarting parameter also [`DemoError::Init`].
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), DemoError>;
    /// The current value of a parameter, `None` for an unknown name.
    fn param(&self, name: &str) -> Option<f64>;
    /// Rebuilds the demo from scratch with `seed`, keeping parameter values.
    ///
    /// # Errors
    /// [`DemoError::Init`] if the demo's init fails (a bug).
    fn reset(&mut self, seed: u64) -> Result<(), DemoError>;
    /// The seed of the current run.
    fn seed(&self) -> u64;
    /// Takes the lines traced since the last call.
    fn take_trace(&mut self) -> Vec<String>;
    /// Messages of listener errors since the last call (a demo bug, shown in the console).
    fn take_errors(&mut self) -> Vec<String>;
    /// Debug shapes for the current frame (may be empty).
    fn overlays(&self) -> Vec<Overlay>;

    /// Queues a pointer move.
    fn pointer_move(&mut self, x: f64, y: f64) {
        self.queue_input(RawInput::PointerMove { x, y });
    }
    /// Queues a button press.
    fn pointer_down(&mut self, x: f64, y: f64) {
        self.queue_input(RawInput::PointerDown { x, y });
    }
    /// Queues a button release.
    fn pointer_up(&mut self, x: f64, y: f64) {
        self.queue_input(RawInput::PointerUp { x, y });
    }
    /// Queues a wheel turn of `delta` lines.
    fn wheel(&mut self, x: f64, y: f64, delta: i32) {
        self.queue_input(RawInput::Wheel { x, y, delta });
    }
    /// Queues a key press (Flash key code, char code or 0).
    fn key_down(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(RawInput::KeyDown { key_code, char_code });
    }
    /// Queues a key release.
    fn key_up(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(RawInput::KeyUp { key_code, char_code });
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

/// What a demo type implements to join the catalog: a [`Demo`] plus its description, its
/// parameters and optional overlays.
pub trait BookDemo: Demo + Default {
    /// The catalog entry.
    const INFO: &'static DemoInfo;

    /// Applies parameter `name` (already validated against its spec). Called for every
    /// parameter before `init`, and again for live changes. The default ignores it.
    fn set_param(&mut self, _name: &str, _value: f64) {}

    /// Debug shapes for the current frame.
    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        Vec::new()
    }
}

/// Runs a [`BookDemo`] behind [`RunningDemo`].
struct Runner<D: BookDemo> {
    player: Player<D>,
    values: Vec<f64>,
    seed: u64,
}

/// Starts demo type `D` as the registry does (stage size, background, frame rate, exact
/// positions, `seed`, every parameter at its default, `init` run) but keeps its concrete
/// type, so tests and games can read the demo's own state.
///
/// # Errors
/// [`DemoError::Init`] if the demo's init fails (a bug).
pub fn start<D: BookDemo>(seed: u64) -> Result<Player<D>, DemoError> {
    start_with(seed, &D::INFO.params.iter().map(|p| p.default).collect::<Vec<_>>())
}

fn start_with<D: BookDemo>(seed: u64, values: &[f64]) -> Result<Player<D>, DemoError> {
    let info = D::INFO;
    let mut stage = Stage::new(info.width, info.height);
    stage.set_pixel_snap(PixelSnap::Exact);
    stage.set_background_color(info.background);
    // Frame rates come from static catalog entries; a bad one keeps 30 fps.
    let _ = stage.set_frame_rate(info.frame_rate);
    stage.set_seed(seed);
    let mut demo = D::default();
    for (spec, &v) in info.params.iter().zip(values) {
        demo.set_param(spec.name, v);
    }
    Player::new(demo, stage).map_err(|e| DemoError::Init { demo: info.id, message: e.to_string() })
}

impl<D: BookDemo> Runner<D> {
    fn start(seed: u64, values: Vec<f64>) -> Result<Self, DemoError> {
        Ok(Runner { player: start_with(seed, &values)?, values, seed })
    }
}

impl<D: BookDemo> RunningDemo for Runner<D> {
    fn info(&self) -> &'static DemoInfo {
        D::INFO
    }
    fn advance_frame(&mut self) {
        self.player.advance_frame();
    }
    fn frame(&self) -> u64 {
        self.player.stage.frame()
    }
    fn render_list(&self) -> RenderList<'_> {
        self.player.stage.render_list()
    }
    fn stage_size(&self) -> (f64, f64) {
        (self.player.stage.stage_width(), self.player.stage.stage_height())
    }
    fn background(&self) -> u32 {
        self.player.stage.background_color()
    }
    fn frame_rate(&self) -> f64 {
        self.player.stage.frame_rate()
    }
    fn queue_input(&mut self, input: RawInput) {
        self.player.stage.queue_input(input);
    }
    fn run_script(&mut self, script: &InputScript, last_frame: u64) {
        self.player.run_script(script, last_frame);
    }
    fn set_param(&mut self, name: &str, value: f64) -> Result<(), DemoError> {
        let info = D::INFO;
        let Some(i) = info.params.iter().position(|p| p.name == name) else {
            return Err(DemoError::UnknownParam {
                demo: info.id,
                name: name.to_string(),
                known: info.params.iter().map(|p| p.name).collect(),
            });
        };
        let spec = &info.params[i];
        spec.check(value)?;
        self.values[i] = value;
        if spec.restarts {
            let seed = self.seed;
            self.reset(seed)
        } else {
            self.player.demo.set_param(spec.name, value);
            Ok(())
        }
    }
    fn param(&self, name: &str) -> Option<f64> {
        D::INFO.params.iter().position(|p| p.name == name).map(|i| self.values[i])
    }
    fn reset(&mut self, seed: u64) -> Result<(), DemoError> {
        *self = Runner::start(seed, self.values.clone())?;
        Ok(())
    }
    fn seed(&self) -> u64 {
        self.seed
    }
    fn take_trace(&mut self) -> Vec<String> {
        self.player.stage.take_trace()
    }
    fn take_errors(&mut self) -> Vec<String> {
        self.player.stage.take_listener_errors().into_iter().map(|e| e.message).collect()
    }
    fn overlays(&self) -> Vec<Overlay> {
        self.player.demo.overlays(&self.player.stage)
    }
}

/// One catalog row: the description and a constructor.
#[derive(Clone, Copy)]
pub struct DemoEntry {
    /// The description.
    pub info: &'static DemoInfo,
    start: fn(u64) -> Result<Box<dyn RunningDemo>, DemoError>,
}

impl fmt::Debug for DemoEntry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("DemoEntry").field("id", &self.info.id).finish_non_exhaustive()
    }
}

fn start_boxed<D: BookDemo>(seed: u64) -> Result<Box<dyn RunningDemo>, DemoError> {
    let values = D::INFO.params.iter().map(|p| p.default).collect();
    Ok(Box::new(Runner::<D>::start(seed, values)?))
}

impl DemoEntry {
    /// The entry for demo type `D`.
    pub const fn of<D: BookDemo>() -> DemoEntry {
        DemoEntry { info: D::INFO, start: start_boxed::<D> }
    }

    /// Starts the demo with `seed`, parameters at their defaults, at frame 0.
    ///
    /// # Errors
    /// [`DemoError::Init`] if the demo's init fails (a bug).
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
        let p = ParamSpec::new("g", "Gravity", 0.0, 2.0, 0.5, 0.1);
        assert!(p.check(0.0).is_ok() && p.check(2.0).is_ok());
        assert!(matches!(p.check(2.5), Err(DemoError::OutOfRange { .. })));
        assert!(matches!(p.check(f64::NAN), Err(DemoError::NotFinite { .. })));
        assert!(matches!(p.check(f64::NEG_INFINITY), Err(DemoError::NotFinite { .. })));
    }
}
