//! The desktop app: the catalog on the left, the stage in the centre, the demo's controls
//! (or its code) on the right, the frame-time graph and the status bar at the bottom.
//!
//! The stage is kinetica-host's [`StageView`] widget (input mapping, the fixed-step clock,
//! the GPU backend on eframe's device with the CPU fallback); this module adds the app's own
//! state (catalog, console, overlays, graph, recording) and the smoke-test probe
//! ([`probe`]). Buttons and shortcuts queue an action that runs once the frame is laid
//! out, so every readout of a frame shows the same state.

mod catalog;
mod code;
mod console;
mod controls;
mod graph;
mod help;
pub mod overlay;
pub mod probe;
mod record;
pub mod settings;

use crate::error::CliError;
use eframe::egui::{self, Color32, Rect, RichText, Stroke, StrokeKind, ViewportCommand, vec2};
use graph::{FrameTimes, Sample};
use help::Command;
use kinetica_core::render_list::RenderList;
use kinetica_core::sound::{SoundLibrary, SoundPlay};
use kinetica_core::stage::StageInput;
use kinetica_demos::{self as demos, DemoEntry, Overlay, RunningDemo};
use kinetica_host::{Fit, FrameOutput, Playable, StageView, Timing};
use probe::{ProbeFrame, SmokeProbe};
use std::path::PathBuf;
use std::time::Instant;

/// How the app starts.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AppOptions {
    /// The demo shown first (the one last used, or the catalog's first, when `None`).
    pub demo: Option<String>,
    /// The seed demos start with.
    pub seed: u64,
    /// Close the window after this many demo frames, and print the measured rates.
    pub quit_after_frames: Option<u64>,
    /// A file that gets the stage's window rectangle and input counts, rewritten as they
    /// change, for scripted tests of the real window.
    pub smoke_log: Option<PathBuf>,
    /// Where the demo last used is remembered ([`settings::default_path`]); `None` forgets.
    pub settings: Option<PathBuf>,
    /// What draws the stage.
    pub stage: StageChoice,
    /// Start in presentation mode.
    pub presentation: bool,
}

/// What draws the stage in the app (`--stage`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StageChoice {
    /// The GPU backend on a hardware GPU; the CPU backend on a software rasteriser, where
    /// it measured faster (`scripts/measure-sandbox-fps`, in the README).
    #[default]
    Auto,
    /// The GPU backend on eframe's device whatever the adapter.
    Gpu,
    /// The CPU backend, its image uploaded as a texture.
    Cpu,
}

/// The message printed when there is no display to open a window on.
pub const NO_DISPLAY: &str = "no display found (DISPLAY and WAYLAND_DISPLAY are unset); render \
     headlessly instead: kinetica-sandbox render ID --frames N --out FILE.png";

/// Most demo frames the app runs in one window refresh: enough for 4× speed at 30 fps on a
/// display refreshing 4 times a second; the stage's time budget stops it earlier.
const MAX_STEPS: u32 = 32;

/// Opens the window and runs until it closes.
///
/// # Errors
/// [`NO_DISPLAY`] when there is no display, or the windowing error when the window or its
/// graphics context cannot be created.
pub fn open(options: AppOptions) -> Result<(), CliError> {
    kinetica_host::check_display().map_err(|_| CliError::failure(NO_DISPLAY))?;
    let remembered = options.settings.as_deref().and_then(settings::last_demo);
    let entry = match options.demo.as_deref() {
        Some(id) => crate::headless::find_demo(id)?,
        None => remembered.and_then(|id| demos::find(&id)).map_or_else(
            || demos::catalog().first().ok_or_else(|| CliError::failure("the catalog is empty")),
            Ok,
        )?,
    };
    let mut demo = Some(crate::headless::start_demo(entry, options.seed)?);
    let viewport = egui::ViewportBuilder::default()
        .with_title("Kinetica sandbox")
        .with_inner_size([1280.0, 760.0])
        .with_min_inner_size([800.0, 500.0]);
    kinetica_host::open_window("Kinetica sandbox", viewport, |cc, choice| {
        let rs = cc.wgpu_render_state.as_ref();
        let (adapter, software) = match rs {
            Some(rs) => describe_adapter(&rs.adapter.get_info()),
            None => {
                (format!("OpenGL (adapter {}; {})", choice.adapter, choice.why), choice.software)
            }
        };
        let cpu = match options.stage {
            StageChoice::Cpu => Some("--stage cpu".to_string()),
            _ if rs.is_none() => Some("the window is drawn with OpenGL".to_string()),
            StageChoice::Auto if software => {
                Some("the UI's adapter is a software rasteriser, where it is faster".to_string())
            }
            _ => None,
        };
        let mut view = StageView::new(if cpu.is_some() { None } else { rs });
        if let Some(why) = &cpu {
            view.use_cpu(why);
        }
        // A second try (another renderer) starts the demo again.
        let demo = match demo.take() {
            Some(d) => d,
            None => entry.create(options.seed).map_err(|e| e.to_string())?,
        };
        Ok(Box::new(SandboxApp::new(entry, demo, view, options.clone(), adapter, software)))
    })
    .map_err(CliError::window)
}

/// A running demo as the stage widget plays it.
struct DemoPlay(Box<dyn RunningDemo>);

impl Playable for DemoPlay {
    fn stage_size(&self) -> (f64, f64) {
        self.0.stage_size()
    }
    fn frame_rate(&self) -> f64 {
        self.0.frame_rate()
    }
    fn frame(&self) -> u64 {
        self.0.frame()
    }
    fn skip_time(&mut self, ms: f64) {
        self.0.skip_time(ms);
    }
    fn render_list(&self) -> RenderList<'_> {
        self.0.render_list()
    }
    fn queue_input(&mut self, input: StageInput) {
        self.0.queue_input(input);
    }
    fn advance_frame_with(&mut self, on_update: &mut dyn FnMut(RenderList<'_>)) {
        self.0.advance_frame_with(on_update);
    }
    fn take_listener_errors(&mut self) -> Vec<String> {
        let frame = self.0.frame();
        self.0.take_errors().into_iter().map(|e| format!("frame {frame}: {e}")).collect()
    }
    fn take_trace(&mut self) -> Vec<String> {
        self.0.take_trace()
    }
    fn take_sound_plays(&mut self) -> Vec<SoundPlay> {
        self.0.take_sound_plays()
    }
    fn sounds(&self) -> &SoundLibrary {
        self.0.sounds()
    }
}

/// What a button or a shortcut asks for; run once the frame is laid out.
#[derive(Debug, Clone, Copy)]
enum Action {
    Open(&'static DemoEntry),
    TogglePlay,
    Step,
    Reset,
    RestoreDefaults,
    SetParam(&'static str, f64),
    SetTiming(Timing),
    Screenshot,
    ToggleRecord,
    SaveTrace,
    TogglePresentation,
    Zoom(Option<f32>),
    ZoomBy(f32),
    ToggleHelp,
    ToggleCode,
    Search,
    Quit,
}

/// The right-hand panel's tabs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
enum Tab {
    #[default]
    Controls,
    Code,
}

/// The app's own state around the stage.
#[derive(Debug)]
struct UiState {
    catalog: catalog::Catalog,
    console: console::Console,
    tab: Tab,
    show_bounds: bool,
    show_velocity: bool,
    times: FrameTimes,
    message: String,
    /// Where screenshots, recordings and saved traces go (the current directory).
    out_dir: PathBuf,
    recording: Option<record::Recording>,
    presentation: bool,
    help: bool,
    /// Inputs that reached the stage while paused (they wait for the next frame).
    waiting_inputs: usize,
    /// Put the keyboard in the search box on the next frame.
    focus_search: bool,
}

impl UiState {
    fn new() -> Self {
        UiState {
            catalog: catalog::Catalog { scroll_to_open: true, ..Default::default() },
            console: console::Console::default(),
            tab: Tab::Controls,
            show_bounds: false,
            show_velocity: true,
            times: FrameTimes::new(),
            message: String::new(),
            out_dir: PathBuf::from("."),
            recording: None,
            presentation: false,
            help: false,
            waiting_inputs: 0,
            focus_search: false,
        }
    }

    /// Takes what the demo's frames said (the frame they ended on is `frame`): trace and
    /// errors into the console, the last error and the missing audio device into the
    /// status bar.
    fn take(&mut self, frame: u64, out: FrameOutput) {
        if let Some(s) = out.sound_missing {
            self.message = s;
        }
        if let Some(last) = out.errors.last() {
            self.message = format!("listener error at {last}");
        }
        let errors = out.errors.into_iter().map(|e| format!("error: {e}"));
        for line in out.trace.into_iter().chain(errors) {
            self.console.push(frame, line);
        }
    }
}

/// The running app: the demo, the stage widget playing it, the app's UI state and the
/// smoke probe.
struct SandboxApp {
    entry: &'static DemoEntry,
    demo: DemoPlay,
    seed: u64,
    view: StageView,
    ui: UiState,
    probe: SmokeProbe,
    /// Actions asked for during this frame.
    pending: Vec<Action>,
    /// What draws the UI, from the adapter, and whether that is a software fallback.
    adapter: String,
    software: bool,
    frames_run: u64,
    ui_frames: u64,
    started: Instant,
    quit_after_frames: Option<u64>,
    settings: Option<PathBuf>,
    last_tick: Option<Instant>,
    /// The stage pixel under the pointer, for the readout.
    pointer: Option<(f64, f64)>,
}

impl SandboxApp {
    fn new(
        entry: &'static DemoEntry,
        demo: Box<dyn RunningDemo>,
        mut view: StageView,
        options: AppOptions,
        adapter: String,
        software: bool,
    ) -> Self {
        view.clock_mut().set_max_steps(MAX_STEPS);
        let presentation = options.presentation;
        let mut app = SandboxApp {
            entry,
            demo: DemoPlay(demo),
            seed: options.seed,
            view,
            ui: UiState::new(),
            probe: SmokeProbe::new(options.smoke_log),
            pending: Vec::new(),
            adapter,
            software,
            frames_run: 0,
            ui_frames: 0,
            started: Instant::now(),
            quit_after_frames: options.quit_after_frames,
            settings: options.settings,
            last_tick: None,
            pointer: None,
        };
        app.ui.presentation = presentation;
        app.opened();
        app
    }

    /// What opening a demo sets: it plays, on the timing its kind wants.
    fn opened(&mut self) {
        let clock = self.view.clock_mut();
        clock.set_playing(true);
        clock.set_timing(if self.entry.info.real_time {
            Timing::RealTime
        } else {
            Timing::EveryFrame
        });
        if let Some(path) = &self.settings {
            settings::save_last_demo(path, self.entry.info.id);
        }
    }

    /// Starts `entry` (or restarts the current demo) with the current seed. A newly opened
    /// demo plays, whatever the last one was doing.
    fn switch_to(&mut self, entry: &'static DemoEntry) {
        let demo = match entry.create(self.seed) {
            Ok(d) => d,
            Err(e) => {
                self.ui.message = e.to_string();
                return;
            }
        };
        self.entry = entry;
        self.demo = DemoPlay(demo);
        self.view.restart();
        self.ui.console.clear();
        self.ui.waiting_inputs = 0;
        self.opened();
        self.ui.message = format!("opened {}", entry.info.id);
    }

    fn reset(&mut self) {
        self.view.restart();
        self.ui.console.clear();
        self.ui.waiting_inputs = 0;
        self.ui.message = match self.demo.0.reset(self.seed) {
            Ok(()) => format!("reset with seed {}, parameters kept", self.seed),
            Err(e) => e.to_string(),
        };
    }

    /// Puts every parameter back to the value the book (or the variant) gives it, then
    /// restarts.
    fn restore_defaults(&mut self) {
        for spec in self.demo.0.params() {
            if let Some(v) = self.demo.0.param_default(spec.name)
                && self.demo.0.param(spec.name) != Some(v)
                && let Err(e) = self.demo.0.set_param(spec.name, v)
            {
                self.ui.message = e.to_string();
                return;
            }
        }
        self.reset();
        self.ui.message =
            format!("restored the book's parameters and reset with seed {}", self.seed);
    }

    fn set_param(&mut self, name: &'static str, v: f64) {
        let restarts = self.demo.0.params().iter().any(|p| p.name == name && p.restarts);
        // A restarting parameter rebuilds the stage, maybe at the same frame number.
        self.view.invalidate();
        match self.demo.0.set_param(name, v) {
            Ok(()) if restarts => {
                self.view.restart();
                self.ui.message = format!("{name} = {v}: the demo restarted with it");
            }
            Ok(()) => {}
            Err(e) => self.ui.message = e.to_string(),
        }
    }

    fn screenshot(&mut self) {
        let name = format!("kinetica-{}-frame{}.png", self.entry.info.id, self.demo.frame());
        let path = self.ui.out_dir.join(name);
        self.ui.message = match self.view.render_image(&self.demo.render_list()) {
            Ok(img) => match img.save(&path) {
                Ok(()) => format!("screenshot saved to {}", path.display()),
                Err(e) => format!("cannot save {}: {e}", path.display()),
            },
            Err(e) => format!("cannot render: {e}"),
        };
    }

    fn toggle_record(&mut self) {
        match self.ui.recording.take() {
            Some(r) => {
                self.ui.message = match r.finish() {
                    Ok((path, n)) => format!("recorded {n} frames to {}", path.display()),
                    Err(e) => e,
                };
            }
            None => {
                let name =
                    format!("kinetica-{}-frame{}.gif", self.entry.info.id, self.demo.frame());
                let path = self.ui.out_dir.join(name);
                self.ui.message = format!("recording to {} (press again to stop)", path.display());
                self.ui.recording = Some(record::Recording::new(path, self.view.clock().fps()));
            }
        }
    }

    fn save_trace(&mut self) {
        let path = self.ui.out_dir.join(format!("kinetica-{}-trace.txt", self.entry.info.id));
        self.ui.message = match self.ui.console.save(&path) {
            Ok(()) => format!("trace saved to {}", path.display()),
            Err(e) => format!("cannot save {}: {e}", path.display()),
        };
    }

    fn apply(&mut self, ctx: &egui::Context, action: Action) {
        match action {
            Action::Open(entry) => self.switch_to(entry),
            Action::TogglePlay => {
                let playing = self.view.clock().playing();
                self.view.clock_mut().set_playing(!playing);
                self.ui.message = if playing { "paused".into() } else { "playing".into() };
            }
            Action::Step => {
                self.view.clock_mut().set_playing(false);
                let out = self.view.step_frames(&mut self.demo, 1);
                self.frames_run += 1;
                self.ui.waiting_inputs = 0;
                self.ui.take(self.demo.frame(), out);
            }
            Action::Reset => self.reset(),
            Action::RestoreDefaults => self.restore_defaults(),
            Action::SetParam(name, v) => self.set_param(name, v),
            Action::SetTiming(t) => {
                self.view.clock_mut().set_timing(t);
                self.ui.message = match t {
                    Timing::EveryFrame => "timing: every frame (deterministic)".into(),
                    Timing::RealTime => "timing: real time, dropping late frames as Flash".into(),
                };
            }
            Action::Screenshot => self.screenshot(),
            Action::ToggleRecord => self.toggle_record(),
            Action::SaveTrace => self.save_trace(),
            Action::TogglePresentation => {
                self.ui.presentation = !self.ui.presentation;
                if !self.ui.presentation {
                    self.view.set_zoom(None);
                }
            }
            Action::Zoom(z) => self.view.set_zoom(z),
            Action::ZoomBy(k) => {
                let now = self.view.zoom().unwrap_or(1.0);
                self.view.set_zoom(Some((now * k).clamp(0.25, 8.0)));
            }
            Action::ToggleHelp => self.ui.help = !self.ui.help,
            Action::ToggleCode => {
                self.ui.presentation = false;
                self.ui.tab = if self.ui.tab == Tab::Code { Tab::Controls } else { Tab::Code };
            }
            Action::Search => {
                self.ui.presentation = false;
                self.ui.focus_search = true;
            }
            Action::Quit => ctx.send_viewport_cmd(ViewportCommand::Close),
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        // A press on the stage earlier in this frame gives it the keys when it shows.
        let free = ctx.memory(|m| m.focused().is_none()) && !self.view.takes_keys_this_frame(ctx);
        for c in help::read(ctx, free) {
            self.pending.push(match c {
                Command::TogglePlay => Action::TogglePlay,
                Command::Step => Action::Step,
                Command::Reset => Action::Reset,
                Command::RestoreDefaults => Action::RestoreDefaults,
                Command::TogglePresentation => Action::TogglePresentation,
                Command::ZoomFit => Action::Zoom(None),
                Command::ZoomOne => Action::Zoom(Some(1.0 / ctx.pixels_per_point())),
                Command::ZoomIn => Action::ZoomBy(1.25),
                Command::ZoomOut => Action::ZoomBy(0.8),
                Command::ToggleHelp => Action::ToggleHelp,
                Command::Screenshot => Action::Screenshot,
                Command::ToggleRecord => Action::ToggleRecord,
                Command::ToggleCode => Action::ToggleCode,
                Command::Search => Action::Search,
                Command::Quit => Action::Quit,
            });
        }
    }

    fn graph_panel(&self, ui: &mut egui::Ui) {
        let mean = self.ui.times.mean();
        let rates = self.view.rates();
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "UI {:.1} fps, {:.1} ms work a frame   demo {:.1}/{:.1} fps, steps {:.2} ms   stage render {:.2} ms",
                rates.ui_fps, mean.ui_ms, rates.frames_per_s, rates.target_fps, mean.step_ms, mean.render_ms
            ));
            for (name, [r, g, b]) in graph::SERIES {
                ui.colored_label(Color32::from_rgb(r, g, b), format!("— {name}"));
            }
        });
        let (rect, _) =
            ui.allocate_exact_size(vec2(ui.available_width(), 56.0), egui::Sense::hover());
        let budget = 1000.0 / (self.view.clock().fps() * self.view.clock().speed());
        graph::paint(&self.ui.times, ui, rect, budget);
    }

    fn status_bar(&self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            let rates = self.view.rates();
            ui.label(format!("{} · frame {}", self.entry.info.id, self.demo.frame()));
            ui.separator();
            let playing = self.view.clock().playing();
            ui.label(if playing {
                format!(
                    "demo {:.1} of {:.1} fps · UI {:.1} fps",
                    rates.frames_per_s, rates.target_fps, rates.ui_fps
                )
            } else {
                format!("paused · UI {:.1} fps", rates.ui_fps)
            });
            if rates.behind() {
                ui.colored_label(Color32::from_rgb(230, 90, 60), "can't keep up")
                    .on_hover_text(controls::behind_text(&rates, self.view.clock().timing()));
            }
            ui.label(match self.view.clock().timing() {
                Timing::EveryFrame => "every frame",
                Timing::RealTime => "real time",
            });
            if let Some((x, y)) = self.pointer {
                ui.separator();
                ui.monospace(format!("x {x:7.1} y {y:7.1}"));
            }
            ui.separator();
            let ui_on = if self.software {
                format!("UI on {} (software rasteriser, no hardware GPU)", self.adapter)
            } else {
                format!("UI on {}", self.adapter)
            };
            ui.label(RichText::new(format!("{ui_on}; {}", self.view.backend_line())).weak());
            if ui.memory(|m| m.has_focus(self.view.id())) {
                ui.separator();
                ui.label("keys go to the stage (Esc returns them)");
            }
            if self.ui.waiting_inputs > 0 && !playing {
                ui.separator();
                ui.label(format!(
                    "paused: {} input(s) wait for the next frame (Step or Play)",
                    self.ui.waiting_inputs
                ));
            }
            if let Some(r) = &self.ui.recording {
                ui.separator();
                ui.colored_label(Color32::from_rgb(230, 60, 60), format!("REC {} frames", r.len()));
            }
            if !self.ui.message.is_empty() {
                ui.separator();
                ui.label(&self.ui.message);
            }
        });
    }

    /// Lays out the stage and plays it, then paints the overlays over it.
    fn stage_panel(&mut self, ui: &mut egui::Ui, dt: f64) -> (f64, f64) {
        let shown = self.view.show_dt(ui, &mut self.demo, dt);
        self.frames_run += u64::from(shown.frames);
        self.probe.count(&shown.inputs);
        if !self.view.clock().playing() {
            self.ui.waiting_inputs += shown.inputs.len();
        } else if shown.frames > 0 {
            self.ui.waiting_inputs = 0;
        }
        self.ui.take(self.demo.frame(), shown.output);
        if shown.frames > 0 && self.ui.recording.is_some() {
            let img = self.view.render_image(&self.demo.render_list());
            if let (Some(r), Ok(img)) = (&mut self.ui.recording, img) {
                r.push(img, shown.frames);
            }
        }
        self.pointer = shown.response.hover_pos().map(|p| shown.fit.to_stage(p));
        self.paint_overlays(&ui.painter_at(shown.fit.rect), &shown.fit);
        let (r, ppp) = (shown.fit.rect, ui.ctx().pixels_per_point());
        self.probe.stage_px = [
            (r.min.x * ppp).round() as i64,
            (r.min.y * ppp).round() as i64,
            (r.width() * ppp).round() as i64,
            (r.height() * ppp).round() as i64,
        ];
        (shown.step_ms, shown.render_ms)
    }

    fn paint_overlays(&self, painter: &egui::Painter, view: &Fit) {
        if self.ui.show_bounds {
            let stroke = Stroke::new(1.0, Color32::from_rgb(0, 160, 255));
            for r in overlay::item_bounds(&self.demo.render_list()) {
                let rect = Rect::from_min_max(
                    view.to_screen(r.x, r.y),
                    view.to_screen(r.x + r.width, r.y + r.height),
                );
                painter.rect_stroke(rect, 0.0, stroke, StrokeKind::Middle);
            }
        }
        if self.ui.show_velocity {
            let stroke = Stroke::new(1.5, Color32::from_rgb(230, 0, 120));
            let guide = Stroke::new(1.0, Color32::from_rgb(0, 170, 90));
            for o in self.demo.0.overlays() {
                match o {
                    Overlay::Velocity { at, velocity } => {
                        // Ten frames' worth of motion, so slow objects still show an arrow.
                        let from = view.to_screen(at.x, at.y);
                        let to = view.to_screen(at.x + velocity.x * 10.0, at.y + velocity.y * 10.0);
                        if (to - from).length() > 0.5 && (to - from).length().is_finite() {
                            painter.arrow(from, to - from, stroke);
                        }
                    }
                    Overlay::Segment { from, to } => {
                        let (a, b) = (view.to_screen(from.x, from.y), view.to_screen(to.x, to.y));
                        painter.line_segment([a, b], guide);
                    }
                    Overlay::Marker { at } => {
                        painter.circle_stroke(view.to_screen(at.x, at.y), 4.0, guide);
                    }
                }
            }
        }
    }

    fn write_probe(&mut self) {
        if !self.probe.is_on() {
            return;
        }
        let adapter = format!("{}{}", self.adapter, if self.software { " (software)" } else { "" });
        let state = format!(
            "playing {} presentation {} tab {} help {} recording {}",
            u8::from(self.view.clock().playing()),
            u8::from(self.ui.presentation),
            if self.ui.tab == Tab::Code { "code" } else { "controls" },
            u8::from(self.ui.help),
            self.ui.recording.as_ref().map_or("off".to_string(), |r| r.len().to_string()),
        );
        self.probe.write(&ProbeFrame {
            demo: self.entry.info.id,
            stage_size: self.demo.stage_size(),
            frames: self.frames_run,
            adapter: &adapter,
            backend: &self.view.backend_line(),
            state: &state,
        });
    }

    /// The line a scripted run prints when it closes the window: the measured rates.
    fn rates_line(&self) -> String {
        let secs = self.started.elapsed().as_secs_f64().max(1e-9);
        let last = self.view.rates();
        format!(
            "sandbox: {} ran {} frames in {:.1} s (demo {:.1} fps, UI {:.1} fps); last second: \
             demo {:.1} of {:.1} fps, UI {:.1} fps, {:.1} ms work a UI frame; {}",
            self.entry.info.id,
            self.frames_run,
            secs,
            self.frames_run as f64 / secs,
            self.ui_frames as f64 / secs,
            last.frames_per_s,
            last.target_fps,
            last.ui_fps,
            self.ui.times.mean().ui_ms,
            self.view.backend_line()
        )
    }
}

impl eframe::App for SandboxApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let now = Instant::now();
        let dt = self.last_tick.map_or(0.0, |t| (now - t).as_secs_f64());
        self.last_tick = Some(now);
        self.show(ui, dt);
    }
}

impl SandboxApp {
    /// One UI frame, `dt` seconds of wall time after the previous one.
    fn show(&mut self, ui: &mut egui::Ui, dt: f64) {
        let t0 = Instant::now();
        self.ui_frames += 1;
        self.shortcuts(ui.ctx());
        let timings = if self.ui.presentation {
            let frame = egui::Frame::NONE.fill(Color32::from_gray(24));
            egui::CentralPanel::default().frame(frame).show(ui, |ui| self.stage_panel(ui, dt)).inner
        } else {
            egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui));
            egui::Panel::bottom("graph").resizable(false).show(ui, |ui| self.graph_panel(ui));
            egui::Panel::left("catalog").default_size(240.0).show(ui, |ui| {
                if std::mem::take(&mut self.ui.focus_search) {
                    ui.memory_mut(|m| m.request_focus(catalog::search_id()));
                }
                if let Some(e) = self.ui.catalog.show(ui, self.entry) {
                    self.pending.push(Action::Open(e));
                }
            });
            egui::Panel::right("controls").default_size(320.0).show(ui, |ui| self.side_panel(ui));
            egui::CentralPanel::default().show(ui, |ui| self.stage_panel(ui, dt)).inner
        };
        if self.ui.help && !help::show(ui.ctx()) {
            self.ui.help = false;
        }
        let actions = std::mem::take(&mut self.pending);
        if !actions.is_empty() {
            ui.ctx().request_repaint();
        }
        for a in actions {
            self.apply(ui.ctx(), a);
        }
        let (step_ms, render_ms) = timings;
        let ui_ms = t0.elapsed().as_secs_f64() * 1000.0;
        self.ui.times.push(Sample { ui_ms, step_ms, render_ms });
        self.write_probe();
        if self.quit_after_frames.is_some_and(|n| self.frames_run >= n) {
            println!("{}", self.rates_line());
            self.quit_after_frames = None;
            ui.ctx().send_viewport_cmd(ViewportCommand::Close);
        }
    }
}

/// Decimal places that show a slider step exactly (1 → 0, 0.05 → 2), at most 4.
fn decimals(step: f64) -> usize {
    (0..4)
        .find(|&d| {
            let x = step * 10f64.powi(d as i32);
            (x - x.round()).abs() < 1e-9
        })
        .unwrap_or(4)
}

/// A status line for the adapter egui draws with, and whether it is a software renderer
/// (no GPU: wgpu fell back to a CPU implementation such as llvmpipe).
fn describe_adapter(info: &eframe::wgpu::AdapterInfo) -> (String, bool) {
    let software = info.device_type == eframe::wgpu::DeviceType::Cpu;
    (format!("wgpu {:?} on {}", info.backend, info.name), software)
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui::{Event, Key, Modifiers, PointerButton, Pos2, RawInput, pos2};

    /// Drives the app through egui without a window: each call is one UI frame.
    struct Harness {
        ctx: egui::Context,
        app: SandboxApp,
        /// The textures the last frame painted meshes with.
        painted: Vec<egui::TextureId>,
        /// The texts the last frame painted.
        texts: Vec<String>,
    }

    impl Harness {
        fn new(id: &str) -> Harness {
            let entry = demos::find(id).unwrap();
            let demo = entry.create(1).unwrap();
            let view = StageView::new(None);
            let app =
                SandboxApp::new(entry, demo, view, AppOptions::default(), "test".into(), true);
            Harness { ctx: egui::Context::default(), app, painted: Vec::new(), texts: Vec::new() }
        }

        fn frame(&mut self, dt: f64, events: Vec<Event>) {
            let input = RawInput {
                screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(1280.0, 760.0))),
                events,
                focused: true,
                ..Default::default()
            };
            let app = &mut self.app;
            let mut out = self.ctx.run_ui(input, |ui| app.show(ui, dt));
            // No painter here: the texture uploads are dropped on purpose.
            out.textures_delta.clear();
            self.painted = out
                .shapes
                .iter()
                .filter_map(|c| match &c.shape {
                    egui::Shape::Mesh(m) => Some(m.texture_id),
                    _ => None,
                })
                .collect();
            self.texts = out
                .shapes
                .iter()
                .filter_map(|c| match &c.shape {
                    egui::Shape::Text(t) => Some(t.galley.text().to_string()),
                    _ => None,
                })
                .collect();
        }

        fn shows(&self, text: &str) -> bool {
            self.texts.iter().any(|t| t.contains(text))
        }

        /// The stage's rectangle on screen (points; the test context has 1 pixel per point).
        fn stage_rect(&self) -> Rect {
            let [x, y, w, h] = self.app.probe.stage_px.map(|v| v as f32);
            Rect::from_min_size(pos2(x, y), vec2(w, h))
        }

        fn focused(&self) -> bool {
            self.ctx.memory(|m| m.has_focus(self.app.view.id()))
        }
    }

    fn key(key: Key, pressed: bool) -> Event {
        Event::Key { key, physical_key: None, pressed, repeat: false, modifiers: Modifiers::NONE }
    }

    fn button(pos: Pos2, pressed: bool) -> Event {
        Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        }
    }

    #[test]
    fn clicks_map_to_stage_pixels_and_take_the_keyboard() {
        let mut h = Harness::new("ch05-ship-sim");
        h.app.view.clock_mut().set_playing(false);
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![]);
        let r = h.stage_rect();
        assert!(r.width() > 100.0 && r.height() > 100.0, "{r:?}");
        let scale = r.width() / 550.0;
        assert!((r.height() / 400.0 - scale).abs() < 0.01, "aspect ratio kept: {r:?}");

        // Before the click, keys belong to egui: none reach the stage.
        h.frame(0.0, vec![key(Key::ArrowRight, true), key(Key::ArrowRight, false)]);
        assert_eq!(h.app.probe.key_inputs, 0);
        assert!(!h.focused());

        // A click a quarter of the way in lands on stage pixel (137.5, 100).
        let p = r.min + r.size() / 4.0;
        h.frame(0.0, vec![Event::PointerMoved(p), button(p, true)]);
        h.frame(0.0, vec![button(p, false)]);
        let (x, y) = h.app.probe.pointer_last;
        assert!((x - 137.5).abs() < 1.0 && (y - 100.0).abs() < 1.0, "({x}, {y})");
        assert_eq!(h.app.probe.pointer_inputs, 3, "move, down, up");
        assert!(h.focused(), "the click gives the stage focus");

        // Now arrows and Tab go to the demo, and focus stays on the stage.
        h.frame(0.0, vec![key(Key::ArrowRight, true), key(Key::Tab, true)]);
        h.frame(0.0, vec![key(Key::ArrowRight, false), key(Key::Tab, false)]);
        assert_eq!(h.app.probe.key_inputs, 4);
        assert!(h.focused());

        // Esc hands the keyboard back to egui; a key still held is released for the demo.
        h.frame(0.0, vec![key(Key::ArrowLeft, true)]);
        assert_eq!(h.app.probe.key_inputs, 5);
        h.frame(0.0, vec![key(Key::Escape, true)]);
        h.frame(0.0, vec![key(Key::ArrowUp, true)]);
        assert!(!h.focused());
        assert_eq!(h.app.probe.key_inputs, 6, "only the release of Left");
        assert!(h.app.view.held_keys().is_empty());

        // Moves outside the stage are not the stage's business.
        h.frame(0.0, vec![Event::PointerMoved(pos2(1.0, 1.0))]);
        assert_eq!(h.app.probe.pointer_inputs, 3);
    }

    #[test]
    fn demo_frames_follow_the_clock_and_step_counts_once() {
        let mut h = Harness::new("ch05-velocity1");
        for _ in 0..120 {
            h.frame(1.0 / 120.0, vec![]);
        }
        // One second at 30 fps, whatever the 120 Hz UI does.
        let frame = h.app.demo.frame();
        assert!((29..=30).contains(&frame), "{frame}");
        assert_eq!(h.app.frames_run, frame);
        h.app.view.clock_mut().set_playing(false);
        h.frame(1.0, vec![]);
        assert_eq!(h.app.demo.frame(), frame, "paused");
        let out = h.app.view.step_frames(&mut h.app.demo, 1);
        assert!(out.errors.is_empty());
        assert_eq!(h.app.demo.frame(), frame + 1, "Step advances one frame");
    }

    #[test]
    fn listener_errors_reach_the_console_and_the_status_bar() {
        let mut h = Harness::new("ch05-velocity1");
        let mut out = FrameOutput::default();
        out.errors.push("frame 3: it broke".into());
        out.trace.push("hello".into());
        h.app.ui.take(3, out);
        assert_eq!(h.app.ui.message, "listener error at frame 3: it broke");
        let lines: Vec<_> = h.app.ui.console.stamped().collect();
        assert_eq!(lines, ["[frame 3] hello", "[frame 3] error: frame 3: it broke"]);
    }

    #[test]
    fn switching_and_resetting_restart_the_demo_and_a_new_demo_plays() {
        let mut h = Harness::new("ch05-velocity1");
        h.frame(0.5, vec![]);
        h.frame(0.5, vec![]);
        assert!(h.app.demo.frame() > 0);
        h.app.seed = 7;
        h.app.reset();
        assert_eq!((h.app.demo.frame(), h.app.demo.0.seed()), (0, 7));
        h.app.view.clock_mut().set_playing(false);
        h.app.switch_to(demos::find("ch06-bouncing").unwrap());
        assert_eq!(h.app.demo.0.info().id, "ch06-bouncing");
        assert_eq!(h.app.demo.frame(), 0);
        assert!(h.app.view.clock().playing(), "pause belonged to the demo paused");
        h.frame(0.0, vec![]);
        let id = h.app.view.cpu_texture().expect("the stage was uploaded");
        assert!(h.painted.contains(&id), "and painted");
        let why = if cfg!(feature = "gpu") {
            "the host has no wgpu render state"
        } else {
            "built without the `gpu` feature"
        };
        assert_eq!(h.app.view.backend_line(), format!("stage on the CPU backend ({why})"));
    }

    #[test]
    fn reset_keeps_parameters_and_restore_defaults_brings_back_the_books() {
        let mut h = Harness::new("ch07-throwing");
        h.app.set_param("gravity", 1.5);
        h.frame(0.5, vec![]);
        h.app.reset();
        assert_eq!(h.app.demo.0.param("gravity"), Some(1.5), "Reset keeps the slider");
        h.app.restore_defaults();
        assert_eq!(h.app.demo.0.param("gravity"), Some(0.5), "the book's gravity");
        assert_eq!(h.app.demo.frame(), 0);
        assert!(h.app.ui.message.starts_with("restored the book's parameters"));
        // A restarting parameter says so.
        let mut h = Harness::new("ch19-brownian1");
        h.app.set_param("count", 10.0);
        assert_eq!(h.app.ui.message, "count = 10: the demo restarted with it");
    }

    #[test]
    fn shortcuts_work_with_and_without_the_stage_holding_the_keys() {
        let mut h = Harness::new("ch05-ship-sim");
        h.frame(0.0, vec![]);
        assert!(h.app.view.clock().playing());
        h.frame(0.0, vec![key(Key::Space, true)]);
        assert!(!h.app.view.clock().playing(), "Space pauses while nothing has the keys");
        let before = h.app.demo.frame();
        h.frame(0.0, vec![key(Key::ArrowRight, true)]);
        assert_eq!(h.app.demo.frame(), before + 1, "→ steps");
        // Give the stage the keyboard: bare Space is the demo's now, Ctrl+Space the app's.
        let c = h.stage_rect().center();
        h.frame(0.0, vec![Event::PointerMoved(c), button(c, true)]);
        h.frame(0.0, vec![button(c, false)]);
        assert!(h.focused());
        let keys_before = h.app.probe.key_inputs;
        let ctrl = |k: Key| Event::Key {
            key: k,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Modifiers::COMMAND,
        };
        h.frame(0.0, vec![ctrl(Key::Space)]);
        assert!(h.app.view.clock().playing(), "Ctrl+Space plays");
        assert_eq!(h.app.probe.key_inputs, keys_before, "and the demo did not get it");
        h.frame(0.0, vec![key(Key::Space, true), key(Key::Space, false)]);
        assert!(h.app.view.clock().playing(), "bare Space went to the demo");
        assert_eq!(h.app.probe.key_inputs, keys_before + 2);
        // One slow frame: Esc hands the keys back, then a click on the stage takes them
        // again and Space follows; the Space is the demo's, not the app's pause.
        h.frame(0.0, vec![key(Key::Escape, true)]);
        assert!(!h.focused());
        let keys_before = h.app.probe.key_inputs;
        h.frame(0.0, vec![button(c, true), button(c, false), key(Key::Space, true)]);
        assert!(h.focused() && h.app.view.clock().playing(), "Space went to the demo");
        assert_eq!(h.app.probe.key_inputs, keys_before + 1);
        // F1 opens the help, whoever has the keys.
        h.frame(0.0, vec![key(Key::F1, true)]);
        // A new window sizes itself unseen on its first frame.
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![]);
        assert!(h.shows("Keyboard shortcuts") && h.shows("presentation mode"));
        h.frame(0.0, vec![key(Key::F1, true)]);
        h.frame(0.0, vec![]);
        assert!(!h.shows("Keyboard shortcuts"));
    }

    #[test]
    fn presentation_mode_hides_the_panels_and_zooms() {
        let mut h = Harness::new("ch06-bouncing");
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![]);
        let normal = h.stage_rect();
        assert!(h.shows("Demos"), "the catalog is there");
        h.frame(0.0, vec![key(Key::F11, true)]);
        h.frame(0.0, vec![]);
        let big = h.stage_rect();
        assert!(!h.shows("Demos") && !h.shows("Parameters"), "no panels");
        assert!(big.width() > normal.width() * 1.2, "{normal:?} -> {big:?}");
        assert_eq!(big.height(), 760.0, "the stage fills the window's height");
        let one = Event::Key {
            key: Key::Num1,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: Modifiers::COMMAND,
        };
        h.frame(0.0, vec![one]);
        h.frame(0.0, vec![]);
        assert_eq!(h.stage_rect().size(), vec2(550.0, 400.0), "1:1");
        h.frame(0.0, vec![key(Key::F11, true)]);
        h.frame(0.0, vec![]);
        assert_eq!(h.stage_rect(), normal, "back, fitted again");
    }

    #[test]
    fn search_opens_moves_and_clears_from_the_keyboard() {
        let mut h = Harness::new("ch06-bouncing");
        h.frame(0.0, vec![]);
        h.app.ui.focus_search = true;
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![Event::Text("xyzzy".into())]);
        h.frame(0.0, vec![]);
        assert!(h.shows("no matches"), "{:?}", h.texts);
        h.frame(0.0, vec![key(Key::Escape, true)]);
        assert!(h.app.ui.catalog.search.is_empty(), "Esc clears");
        h.app.ui.focus_search = true;
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![Event::Text("throwing".into())]);
        let found = catalog::matching("throwing");
        assert!(!found.is_empty());
        h.frame(0.0, vec![key(Key::Enter, true)]);
        h.frame(0.0, vec![]);
        assert_eq!(h.app.entry.info.id, found[0].info.id, "Enter opens the first match");
    }

    #[test]
    fn clicks_while_paused_wait_for_the_next_frame_and_the_app_says_so() {
        let mut h = Harness::new("ch07-throwing");
        h.frame(0.0, vec![]);
        h.app.view.clock_mut().set_playing(false);
        let c = h.stage_rect().center();
        h.frame(0.0, vec![Event::PointerMoved(c), button(c, true)]);
        h.frame(0.0, vec![]);
        assert_eq!(h.app.ui.waiting_inputs, 2);
        assert!(h.shows("paused: 2 input(s) wait for the next frame"), "{:?}", h.texts);
        let before = h.app.demo.frame();
        h.app.apply(&h.ctx.clone(), Action::Step);
        assert_eq!(h.app.demo.frame(), before + 1);
        assert_eq!(h.app.ui.waiting_inputs, 0, "the step delivered them");
        assert!(h.app.demo.0.param("gravity").is_some());
    }

    #[test]
    fn the_code_tab_shows_the_demos_rust() {
        let mut h = Harness::new("ch07-throwing");
        h.app.ui.tab = Tab::Code;
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![]);
        assert!(h.shows("Throwing — chapter 7"), "{:?}", h.texts);
        assert!(h.shows("impl BookDemo for Throwing"));
    }

    #[test]
    fn time_based_demos_open_in_real_time_and_4x_runs_4x() {
        let h = Harness::new("ch19-time-based");
        assert_eq!(h.app.view.clock().timing(), Timing::RealTime);
        let mut h = Harness::new("ch05-velocity1");
        assert_eq!(h.app.view.clock().timing(), Timing::EveryFrame);
        h.app.view.clock_mut().set_speed(4.0);
        // A slow UI: 10 refreshes a second, 12 demo frames each.
        for _ in 0..11 {
            h.frame(0.1, vec![]);
        }
        let rates = h.app.view.rates();
        assert!((rates.frames_per_s - 120.0).abs() < 1.0, "{rates:?}");
        assert!(!rates.behind(), "{rates:?}");
    }

    #[test]
    fn screenshots_and_recordings_say_where_they_went() {
        let dir = std::env::temp_dir().join(format!("kinetica-shot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut h = Harness::new("ch06-bouncing");
        h.app.ui.out_dir = dir.clone();
        h.frame(0.1, vec![]);
        h.app.screenshot();
        let path = dir.join(format!("kinetica-ch06-bouncing-frame{}.png", h.app.demo.frame()));
        assert_eq!(h.app.ui.message, format!("screenshot saved to {}", path.display()));
        assert_eq!(image::open(&path).unwrap().to_rgba8().dimensions(), (550, 400));

        h.app.toggle_record();
        let gif = dir.join(format!("kinetica-ch06-bouncing-frame{}.gif", h.app.demo.frame()));
        for _ in 0..5 {
            h.frame(1.0 / 30.0, vec![]);
        }
        h.frame(0.0, vec![]);
        assert!(h.shows("REC "));
        h.app.toggle_record();
        assert!(h.app.ui.message.starts_with("recorded"), "{}", h.app.ui.message);
        assert!(h.app.ui.message.ends_with(&gif.display().to_string()));
        let bytes = std::fs::read(&gif).unwrap();
        assert!(bytes.starts_with(b"GIF89a"));

        h.app.ui.out_dir = dir.join("missing");
        h.app.screenshot();
        assert!(h.app.ui.message.starts_with("cannot save"), "{}", h.app.ui.message);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn slider_decimals_follow_the_step() {
        assert_eq!(super::decimals(1.0), 0);
        assert_eq!(super::decimals(0.5), 1);
        assert_eq!(super::decimals(0.05), 2);
        assert_eq!(super::decimals(0.001), 3);
        assert_eq!(super::decimals(0.29), 2);
        assert_eq!(super::decimals(1.0 / 3.0), 4);
    }
}
