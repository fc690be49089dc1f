//! The desktop app: the catalog on the left, the stage in the centre, parameters, time
//! controls, trace and overlays on the right, the frame-time graph at the bottom.
//!
//! The stage is drawn by the GPU backend on eframe's wgpu device into its own offscreen
//! texture (its own MSAA, the size of the stage on screen) that egui shows as a native
//! texture ([`gpu_stage`]). Without a wgpu render state, in a build without the `gpu`
//! feature, or once the GPU backend reports an error, the CPU backend draws it instead and
//! the image is uploaded as an egui texture; the status bar says which. The demo advances
//! on a fixed step (its frame rate times the speed), not once per UI refresh.

#[cfg(feature = "gpu")]
pub mod gpu_stage;
mod graph;
pub mod keys;
pub mod overlay;
pub mod speakers;
pub mod view;

use crate::clock::{FixedStep, SPEED_RANGE};
use crate::error::CliError;
use eframe::egui::{
    self, Color32, ColorImage, Event, EventFilter, Id, Key, Modifiers, PointerButton, Rect, Sense,
    Stroke, StrokeKind, TextureHandle, TextureId, TextureOptions, ViewportCommand, pos2, vec2,
};
use eframe::egui_wgpu::RenderState;
use graph::{FrameTimes, Sample};
use kinetica_core::stage::RawInput;
use kinetica_demos::{self as demos, DemoEntry, Overlay, RunningDemo};
use kinetica_render::CpuRenderer;
use std::collections::VecDeque;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use view::StageView;

/// Trace lines kept in the console.
const TRACE_LINES: usize = 500;

/// How the app starts.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AppOptions {
    /// The demo shown first (the catalog's first when `None`).
    pub demo: Option<String>,
    /// The seed demos start with.
    pub seed: u64,
    /// Close the window after this many demo frames.
    pub quit_after_frames: Option<u64>,
    /// A file that gets the stage's window rectangle and input counts, rewritten as they
    /// change, for scripted tests of the real window.
    pub smoke_log: Option<PathBuf>,
}

/// The message printed when there is no display to open a window on.
pub const NO_DISPLAY: &str = "no display found (DISPLAY and WAYLAND_DISPLAY are unset); render \
     headlessly instead: kinetica-sandbox render ID --frames N --out FILE.png";

/// Opens the window and runs until it closes.
///
/// # Errors
/// [`NO_DISPLAY`] when there is no display, or the windowing error when the window or its
/// graphics context cannot be created.
pub fn open(options: AppOptions) -> Result<(), CliError> {
    let has = |v: &str| std::env::var_os(v).is_some_and(|s| !s.is_empty());
    if cfg!(target_os = "linux") && !has("DISPLAY") && !has("WAYLAND_DISPLAY") {
        return Err(CliError::failure(NO_DISPLAY));
    }
    let entry = match options.demo.as_deref() {
        Some(id) => crate::headless::find_demo(id)?,
        None => {
            demos::catalog().first().ok_or_else(|| CliError::failure("the catalog is empty"))?
        }
    };
    let demo = crate::headless::start_demo(entry, options.seed)?;
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Kinetica sandbox")
            .with_inner_size([1280.0, 760.0])
            .with_min_inner_size([800.0, 500.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "Kinetica sandbox",
        native,
        Box::new(move |cc| {
            let (adapter, software) = match &cc.wgpu_render_state {
                Some(rs) => describe_adapter(&rs.adapter.get_info()),
                None => ("no wgpu adapter".to_string(), true),
            };
            Ok(Box::new(SandboxApp::new(entry, demo, options, adapter, software)))
        }),
    )
    .map_err(|e| {
        CliError::failure(format!(
            "cannot open the window: {e}; render headlessly instead: kinetica-sandbox render ID \
             --frames N --out FILE.png"
        ))
    })
}

/// Counters and geometry for [`AppOptions::smoke_log`].
#[derive(Debug, Default, PartialEq)]
struct SmokeState {
    /// Stage rectangle in physical window pixels: x, y, width, height.
    stage_px: [i64; 4],
    pointer_inputs: u64,
    key_inputs: u64,
    /// The last pointer position sent to the stage, in stage pixels.
    pointer_last: (f64, f64),
    frames: u64,
    demo: String,
}

/// Which backend draws the stage, and why the CPU one when it is.
#[derive(Debug, Clone, PartialEq, Eq)]
enum StageBackend {
    /// Not decided yet: the first UI frame looks for eframe's wgpu render state.
    Undecided,
    /// The GPU backend into an offscreen texture, at this many MSAA samples.
    #[cfg(feature = "gpu")]
    Gpu { samples: u32 },
    /// The CPU backend, uploaded as an egui texture, for this reason.
    Cpu(String),
}

/// The running app.
struct SandboxApp {
    entry: &'static DemoEntry,
    demo: Box<dyn RunningDemo>,
    seed: u64,
    clock: FixedStep,
    renderer: CpuRenderer,
    /// The CPU backend's image as an egui texture (the fallback path).
    texture: Option<TextureHandle>,
    /// The GPU stage: renderer on eframe's device and its offscreen texture.
    #[cfg(feature = "gpu")]
    gpu: Option<gpu_stage::GpuStage>,
    /// The egui id of the GPU stage's texture, once drawn.
    #[cfg(feature = "gpu")]
    gpu_texture: Option<TextureId>,
    /// The physical size the GPU texture was last drawn at.
    #[cfg(feature = "gpu")]
    gpu_size: (u32, u32),
    backend: StageBackend,
    /// The demo frame the texture shows, `None` when it must be redrawn.
    texture_frame: Option<u64>,
    /// Redraws a listener asked for during the last frame (`update_after_event`), each
    /// with the moment it goes on screen: they are spread over the frame's interval.
    redraws: VecDeque<(Instant, image::RgbaImage)>,
    /// The audio device the demos' sounds play on.
    speakers: speakers::Speakers,
    /// Whether the missing audio device was mentioned for this demo.
    sound_said: bool,
    search: String,
    trace: VecDeque<String>,
    show_bounds: bool,
    show_velocity: bool,
    times: FrameTimes,
    last_tick: Option<Instant>,
    /// What draws the UI, from the adapter, and whether that is a software fallback.
    adapter: String,
    software: bool,
    message: String,
    stage_id: Id,
    pointer_pressed: bool,
    modifiers: Modifiers,
    /// Keys the stage saw go down and not up, released for it when it loses focus so a demo
    /// never keeps a key held that the user let go of elsewhere.
    held_keys: std::collections::BTreeSet<u32>,
    frames_run: u64,
    quit_after_frames: Option<u64>,
    smoke_log: Option<PathBuf>,
    smoke: SmokeState,
    smoke_written: Option<String>,
    /// Where the screenshot button saves (the current directory).
    screenshot_dir: PathBuf,
}

impl SandboxApp {
    fn new(
        entry: &'static DemoEntry,
        demo: Box<dyn RunningDemo>,
        options: AppOptions,
        adapter: String,
        software: bool,
    ) -> Self {
        let clock = FixedStep::new(demo.frame_rate(), true);
        SandboxApp {
            entry,
            demo,
            seed: options.seed,
            clock,
            renderer: CpuRenderer::new(),
            texture: None,
            #[cfg(feature = "gpu")]
            gpu: None,
            #[cfg(feature = "gpu")]
            gpu_texture: None,
            #[cfg(feature = "gpu")]
            gpu_size: (0, 0),
            backend: StageBackend::Undecided,
            texture_frame: None,
            search: String::new(),
            trace: VecDeque::new(),
            show_bounds: false,
            show_velocity: true,
            times: FrameTimes::new(),
            last_tick: None,
            adapter,
            software,
            message: String::new(),
            redraws: VecDeque::new(),
            speakers: speakers::Speakers::open(),
            sound_said: false,
            stage_id: Id::unique("kinetica-stage"),
            pointer_pressed: false,
            modifiers: Modifiers::NONE,
            held_keys: Default::default(),
            frames_run: 0,
            quit_after_frames: options.quit_after_frames,
            smoke_log: options.smoke_log,
            smoke: SmokeState::default(),
            smoke_written: None,
            screenshot_dir: PathBuf::from("."),
        }
    }

    /// Starts `entry` (or restarts the current demo) with the current seed.
    fn switch_to(&mut self, entry: &'static DemoEntry) {
        let demo = match entry.create(self.seed) {
            Ok(d) => d,
            Err(e) => {
                self.message = e.to_string();
                return;
            }
        };
        self.entry = entry;
        self.demo = demo;
        self.clock.set_fps(self.demo.frame_rate());
        self.clock.restart();
        self.trace.clear();
        self.texture_frame = None;
        self.pointer_pressed = false;
        self.held_keys.clear();
        self.message = format!("opened {}", entry.info.id);
        self.sound_said = false;
    }

    fn reset(&mut self) {
        self.clock.restart();
        self.trace.clear();
        self.texture_frame = None;
        self.held_keys.clear();
        self.message = match self.demo.reset(self.seed) {
            Ok(()) => format!("reset with seed {}", self.seed),
            Err(e) => e.to_string(),
        };
    }

    fn step_frames(&mut self, n: u32) {
        for i in 0..n {
            if i + 1 < n {
                self.demo.advance_frame();
            } else {
                // Only the frame that goes on screen shows its redraws. A redraw that fails
                // to render is skipped: the frame's own render reports the error.
                let (renderer, mut images) = (&mut self.renderer, Vec::new());
                self.demo.advance_frame_with(&mut |list| images.extend(renderer.render(&list)));
                let step = Duration::from_secs_f64(1.0 / self.demo.frame_rate().max(1e-3))
                    / (images.len() as u32 + 1);
                let now = Instant::now();
                self.redraws =
                    (1u32..).zip(images).map(|(k, img)| (now + step * (k - 1), img)).collect();
                if !self.redraws.is_empty() {
                    self.texture_frame = None;
                }
            }
            self.frames_run += 1;
        }
        let plays = self.demo.take_sound_plays();
        self.speakers.update(&plays, self.demo.sounds());
        if !plays.is_empty() && !self.speakers.is_open() && !self.sound_said {
            // Said once per demo: the device is missing, not the sound.
            self.message = self.speakers.status.clone();
            self.sound_said = true;
        }
        let errors: Vec<String> = self.demo.take_errors();
        if let Some(last) = errors.last() {
            self.message = format!("listener error at frame {}: {last}", self.demo.frame());
        }
        let errors = errors.into_iter().map(|e| format!("error: {e}"));
        for line in self.demo.take_trace().into_iter().chain(errors) {
            if self.trace.len() == TRACE_LINES {
                self.trace.pop_front();
            }
            self.trace.push_back(line);
        }
    }

    /// The next redraw of the frame in progress, once its moment has come: shown on the CPU
    /// texture, then the frame's own picture follows. `Some(None)` keeps the current one.
    fn next_redraw(&mut self, ctx: &egui::Context) -> Option<Option<TextureId>> {
        let (due, _) = self.redraws.front()?;
        let now = Instant::now();
        if *due > now {
            ctx.request_repaint_after(*due - now);
            return Some(self.texture.as_ref().map(TextureHandle::id));
        }
        let (_, img) = self.redraws.pop_front()?;
        let size = [img.width() as usize, img.height() as usize];
        let color = ColorImage::from_rgba_unmultiplied(size, img.as_raw());
        match &mut self.texture {
            Some(t) => t.set(color, TextureOptions::LINEAR),
            None => self.texture = Some(ctx.load_texture("stage", color, TextureOptions::LINEAR)),
        }
        self.texture_frame = None;
        ctx.request_repaint();
        Some(self.texture.as_ref().map(TextureHandle::id))
    }

    fn queue(&mut self, input: RawInput) {
        match input {
            RawInput::KeyDown { key_code, .. } => {
                self.smoke.key_inputs += 1;
                self.held_keys.insert(key_code);
            }
            RawInput::KeyUp { key_code, .. } => {
                self.smoke.key_inputs += 1;
                self.held_keys.remove(&key_code);
            }
            RawInput::PointerMove { x, y }
            | RawInput::PointerDown { x, y }
            | RawInput::PointerUp { x, y }
            | RawInput::Wheel { x, y, .. } => {
                self.smoke.pointer_inputs += 1;
                self.smoke.pointer_last = (x, y);
            }
        }
        self.demo.queue_input(input);
    }

    /// Picks the stage's backend on the first frame: the GPU one on eframe's device when
    /// there is a wgpu render state and the renderer builds on it, else the CPU one.
    fn choose_backend(&mut self, render_state: Option<&RenderState>) {
        if self.backend != StageBackend::Undecided {
            return;
        }
        #[cfg(feature = "gpu")]
        {
            self.backend = match render_state.map(gpu_stage::GpuStage::new) {
                Some(Ok(g)) => {
                    let samples = g.samples(self.demo.render_list().quality);
                    self.gpu = Some(g);
                    StageBackend::Gpu { samples }
                }
                Some(Err(e)) => StageBackend::Cpu(format!("the GPU renderer failed: {e}")),
                None => StageBackend::Cpu("eframe has no wgpu render state".to_string()),
            };
        }
        #[cfg(not(feature = "gpu"))]
        {
            let _ = render_state;
            self.backend = StageBackend::Cpu("built without the `gpu` feature".to_string());
        }
    }

    /// Redraws the stage if the demo changed since the last draw (or, on the GPU, the size
    /// on screen did), and returns the milliseconds spent and the texture to show. A GPU
    /// error switches to the CPU backend for good and says why in the status bar.
    fn refresh_texture(
        &mut self,
        ctx: &egui::Context,
        size: (u32, u32),
    ) -> (f64, Option<TextureId>) {
        if let Some(shown) = self.next_redraw(ctx) {
            return (0.0, shown);
        }
        let frame = self.demo.frame();
        #[cfg(feature = "gpu")]
        if let Some(g) = &mut self.gpu {
            if self.gpu_texture.is_some()
                && self.texture_frame == Some(frame)
                && (self.gpu_size == size || size.0 == 0 || size.1 == 0)
            {
                return (0.0, self.gpu_texture);
            }
            let t0 = Instant::now();
            match g.draw(&self.demo.render_list(), size) {
                Ok(id) => {
                    self.gpu_texture = id;
                    self.gpu_size = size;
                    self.texture_frame = Some(frame);
                    return (t0.elapsed().as_secs_f64() * 1000.0, id);
                }
                Err(e) => {
                    self.gpu = None;
                    self.gpu_texture = None;
                    self.texture_frame = None;
                    self.backend = StageBackend::Cpu(format!("the GPU stage failed: {e}"));
                    self.message = format!("GPU stage failed, switched to the CPU backend: {e}");
                }
            }
        }
        let _ = size;
        let id = |t: &Option<TextureHandle>| t.as_ref().map(TextureHandle::id);
        if self.texture.is_some() && self.texture_frame == Some(frame) {
            return (0.0, id(&self.texture));
        }
        let t0 = Instant::now();
        match self.renderer.render(&self.demo.render_list()) {
            Ok(img) => {
                let size = [img.width() as usize, img.height() as usize];
                let color = ColorImage::from_rgba_unmultiplied(size, img.as_raw());
                match &mut self.texture {
                    Some(t) => t.set(color, TextureOptions::LINEAR),
                    None => {
                        self.texture =
                            Some(ctx.load_texture("stage", color, TextureOptions::LINEAR))
                    }
                }
            }
            Err(e) => self.message = format!("render failed: {e}"),
        }
        self.texture_frame = Some(frame);
        (t0.elapsed().as_secs_f64() * 1000.0, id(&self.texture))
    }

    /// The stage at its own size, from the backend that draws it on screen.
    fn render_stage_image(&mut self) -> Result<image::RgbaImage, String> {
        let list = self.demo.render_list();
        #[cfg(feature = "gpu")]
        if let Some(g) = &mut self.gpu {
            return g.renderer().render(&list).map_err(|e| e.to_string());
        }
        self.renderer.render(&list).map_err(|e| e.to_string())
    }

    fn screenshot(&mut self) {
        let name = format!("kinetica-{}-frame{}.png", self.entry.info.id, self.demo.frame());
        let path = self.screenshot_dir.join(name);
        self.message = match self.render_stage_image() {
            Ok(img) => match img.save(&path) {
                Ok(()) => format!("saved {}", path.display()),
                Err(e) => format!("cannot save {}: {e}", path.display()),
            },
            Err(e) => format!("cannot render: {e}"),
        };
    }

    fn catalog_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Demos");
        ui.add(egui::TextEdit::singleline(&mut self.search).hint_text("search"));
        ui.separator();
        let needle = self.search.to_lowercase();
        let mut chosen = None;
        egui::ScrollArea::vertical().show(ui, |ui| {
            let mut chapter = None;
            for entry in demos::catalog() {
                let i = &entry.info;
                let hay = format!("{} {} {}", i.id, i.name, i.description).to_lowercase();
                if !needle.is_empty() && !hay.contains(&needle) {
                    continue;
                }
                if chapter != Some(i.chapter) {
                    chapter = Some(i.chapter);
                    ui.add_space(4.0);
                    ui.strong(format!("Chapter {}", i.chapter));
                }
                let selected = std::ptr::eq(entry, self.entry);
                if ui.selectable_label(selected, i.name).on_hover_text(i.description).clicked() {
                    chosen = Some(entry);
                }
            }
        });
        if let Some(entry) = chosen {
            self.switch_to(entry);
        }
    }

    fn controls_panel(&mut self, ui: &mut egui::Ui) {
        let info = self.demo.info();
        ui.heading(info.name);
        ui.label(info.description);
        if !info.input_hint.is_empty() {
            ui.label(egui::RichText::new(info.input_hint).italics());
        }
        ui.separator();

        ui.strong("Time");
        ui.horizontal(|ui| {
            let playing = self.clock.playing();
            if ui.button(if playing { "Pause" } else { "Play" }).clicked() {
                self.clock.set_playing(!playing);
            }
            if ui.add_enabled(!playing, egui::Button::new("Step")).clicked() {
                self.step_frames(1);
            }
        });
        let mut speed = self.clock.speed();
        let slider = egui::Slider::new(&mut speed, SPEED_RANGE).logarithmic(true).text("speed ×");
        if ui.add(slider).changed() {
            self.clock.set_speed(speed);
        }
        ui.horizontal(|ui| {
            ui.label("seed");
            ui.add(egui::DragValue::new(&mut self.seed));
            if ui.button("Reset").clicked() {
                self.reset();
            }
        });
        ui.label(format!("frame {} at {} fps", self.demo.frame(), self.clock.fps()));
        ui.separator();

        ui.strong("Parameters");
        let params = self.demo.params();
        if params.is_empty() {
            ui.label("none");
        }
        for spec in params {
            let Some(mut v) = self.demo.param(spec.name) else { continue };
            // The label goes above the slider so long labels wrap instead of widening the panel.
            ui.add(egui::Label::new(spec.label).wrap());
            let mut slider = egui::Slider::new(&mut v, spec.min..=spec.max);
            if spec.step > 0.0 {
                slider = slider.step_by(spec.step).fixed_decimals(decimals(spec.step));
            }
            if ui.add(slider).changed() {
                // A restarting parameter rebuilds the stage, maybe at the same frame number.
                self.texture_frame = None;
                if let Err(e) = self.demo.set_param(spec.name, v) {
                    self.message = e.to_string();
                }
            }
        }
        ui.separator();

        ui.strong("Overlays");
        ui.checkbox(&mut self.show_bounds, "bounds boxes");
        ui.checkbox(&mut self.show_velocity, "velocity vectors and guides");
        if ui.button("Screenshot").clicked() {
            self.screenshot();
        }
        ui.separator();

        ui.horizontal(|ui| {
            ui.strong("Trace");
            if ui.small_button("clear").clicked() {
                self.trace.clear();
            }
        });
        egui::ScrollArea::vertical().stick_to_bottom(true).auto_shrink([false, false]).show(
            ui,
            |ui| {
                for line in &self.trace {
                    ui.monospace(line);
                }
            },
        );
    }

    fn graph_panel(&self, ui: &mut egui::Ui) {
        let mean = self.times.mean();
        ui.horizontal(|ui| {
            ui.label(format!(
                "frame {:.1} ms   demo step {:.2} ms   stage render {:.2} ms",
                mean.frame_ms, mean.step_ms, mean.render_ms
            ));
        });
        let (rect, _) = ui.allocate_exact_size(vec2(ui.available_width(), 48.0), Sense::hover());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 2.0, ui.visuals().extreme_bg_color);
        let top = self.times.ceiling_ms();
        let n = self.times.samples().len().max(2) as f32;
        let point = |i: usize, ms: f64| {
            let x = rect.left() + rect.width() * (i as f32 / (n - 1.0));
            pos2(x, rect.bottom() - rect.height() * (ms / top) as f32)
        };
        // A guide at the demo's frame interval.
        let budget = 1000.0 / (self.clock.fps() * self.clock.speed());
        if budget < top {
            let y = point(0, budget).y;
            painter.hline(rect.x_range(), y, Stroke::new(1.0, Color32::from_gray(90)));
        }
        let frame: Vec<_> =
            self.times.samples().enumerate().map(|(i, s)| point(i, s.frame_ms)).collect();
        let work: Vec<_> = self
            .times
            .samples()
            .enumerate()
            .map(|(i, s)| point(i, s.step_ms + s.render_ms))
            .collect();
        painter.line(frame, Stroke::new(1.0, Color32::LIGHT_BLUE));
        painter.line(work, Stroke::new(1.0, Color32::from_rgb(255, 160, 60)));
    }

    fn status_bar(&self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let ui_on = if self.software {
                format!("UI on {} (software rasteriser, no hardware GPU)", self.adapter)
            } else {
                format!("UI on {}", self.adapter)
            };
            ui.label(format!("{ui_on}; {}", self.backend_line()));
            ui.separator();
            ui.label(format!("{} · frame {}", self.entry.info.id, self.demo.frame()));
            if ui.memory(|m| m.has_focus(self.stage_id)) {
                ui.separator();
                ui.label("keys go to the stage (Esc returns them)");
            }
            if !self.message.is_empty() {
                ui.separator();
                ui.label(&self.message);
            }
        });
    }

    /// What draws the stage, for the status bar.
    fn backend_line(&self) -> String {
        match &self.backend {
            StageBackend::Undecided => "stage backend not chosen yet".to_string(),
            #[cfg(feature = "gpu")]
            StageBackend::Gpu { samples } => {
                format!("stage on the GPU backend ({samples}× MSAA, offscreen texture)")
            }
            StageBackend::Cpu(why) => format!("stage on the CPU backend ({why})"),
        }
    }

    /// While the stage has focus, Tab and the arrows are the demo's keys (Esc still hands
    /// focus back to egui). Runs before any widget: egui moves focus as the widgets of the
    /// frame register, and installs a lock filter only from the frame after focus arrived.
    fn keep_keys_on_stage(&self, ui: &egui::Ui) {
        let id = self.stage_id;
        ui.memory_mut(|m| {
            if m.has_focus(id) {
                let filter = EventFilter {
                    tab: true,
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    escape: false,
                };
                m.set_focus_lock_filter(id, filter);
                m.move_focus(egui::FocusDirection::None);
            }
        });
    }

    /// Lays out the stage, feeds it this frame's input, advances the clock and paints.
    fn stage_panel(&mut self, ui: &mut egui::Ui, dt: f64) -> (f64, f64) {
        let (w, h) = self.demo.stage_size();
        let view = StageView::fit(ui.available_rect_before_wrap(), vec2(w as f32, h as f32));
        let response = ui.interact(view.rect, self.stage_id, Sense::click_and_drag());
        if response.clicked() || response.drag_started() {
            response.request_focus();
        }
        let focused = response.has_focus();
        self.feed_input(ui, &view, focused);

        let t0 = Instant::now();
        // A demo may change its own frame rate (a parameter of TimeBased does).
        self.clock.set_fps(self.demo.frame_rate());
        let n = self.clock.tick(dt);
        self.step_frames(n);
        let step_ms = t0.elapsed().as_secs_f64() * 1000.0;
        let ppp = ui.ctx().pixels_per_point();
        #[cfg(feature = "gpu")]
        let size = gpu_stage::physical_size((view.rect.width(), view.rect.height()), ppp);
        #[cfg(not(feature = "gpu"))]
        let size = (0, 0);
        let (render_ms, texture) = self.refresh_texture(ui.ctx(), size);

        let painter = ui.painter_at(view.rect.expand(2.0));
        if let Some(t) = texture {
            let uv = Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0));
            painter.image(t, view.rect, uv, Color32::WHITE);
        }
        let outline =
            if focused { ui.visuals().selection.stroke } else { Stroke::new(1.0, Color32::GRAY) };
        painter.rect_stroke(view.rect, 0.0, outline, StrokeKind::Outside);
        self.paint_overlays(&ui.painter_at(view.rect), &view);

        let r = view.rect;
        self.smoke.stage_px = [
            (r.min.x * ppp).round() as i64,
            (r.min.y * ppp).round() as i64,
            (r.width() * ppp).round() as i64,
            (r.height() * ppp).round() as i64,
        ];
        (step_ms, render_ms)
    }

    fn feed_input(&mut self, ui: &egui::Ui, view: &StageView, focused: bool) {
        let (events, modifiers) = ui.input(|i| (i.events.clone(), i.modifiers));
        for event in events {
            match event {
                Event::PointerMoved(p) if view.contains(p) || self.pointer_pressed => {
                    let (x, y) = view.to_stage(p);
                    self.queue(RawInput::PointerMove { x, y });
                }
                Event::PointerButton { pos, button: PointerButton::Primary, pressed, .. } => {
                    let (x, y) = view.to_stage(pos);
                    if pressed && view.contains(pos) {
                        self.pointer_pressed = true;
                        self.queue(RawInput::PointerDown { x, y });
                    } else if !pressed && self.pointer_pressed {
                        self.pointer_pressed = false;
                        self.queue(RawInput::PointerUp { x, y });
                    }
                }
                Event::MouseWheel { delta, .. } if delta.y != 0.0 => {
                    if let Some(p) = ui.input(|i| i.pointer.hover_pos())
                        && view.contains(p)
                    {
                        let (x, y) = view.to_stage(p);
                        // Flash counts wheel lines, positive away from the user.
                        let delta =
                            delta.y.signum() as i32 * (delta.y.abs().ceil() as i32).clamp(1, 3);
                        self.queue(RawInput::Wheel { x, y, delta });
                    }
                }
                Event::Key { key, pressed, modifiers, .. } if focused => {
                    if key == Key::Escape && pressed {
                        continue;
                    }
                    if let Some(key_code) = keys::key_code(key) {
                        let char_code = keys::char_code(key, modifiers);
                        self.queue(if pressed {
                            RawInput::KeyDown { key_code, char_code }
                        } else {
                            RawInput::KeyUp { key_code, char_code }
                        });
                    }
                }
                _ => {}
            }
        }
        if focused {
            for (key_code, down) in keys::modifier_changes(self.modifiers, modifiers) {
                self.queue(if down {
                    RawInput::KeyDown { key_code, char_code: 0 }
                } else {
                    RawInput::KeyUp { key_code, char_code: 0 }
                });
            }
        } else {
            for key_code in std::mem::take(&mut self.held_keys) {
                self.queue(RawInput::KeyUp { key_code, char_code: 0 });
            }
        }
        self.modifiers = modifiers;
    }

    fn paint_overlays(&self, painter: &egui::Painter, view: &StageView) {
        if self.show_bounds {
            let stroke = Stroke::new(1.0, Color32::from_rgb(0, 160, 255));
            for r in overlay::item_bounds(&self.demo.render_list()) {
                let rect = Rect::from_min_max(
                    view.to_screen(r.x, r.y),
                    view.to_screen(r.x + r.width, r.y + r.height),
                );
                painter.rect_stroke(rect, 0.0, stroke, StrokeKind::Middle);
            }
        }
        if self.show_velocity {
            let stroke = Stroke::new(1.5, Color32::from_rgb(230, 0, 120));
            let guide = Stroke::new(1.0, Color32::from_rgb(0, 170, 90));
            for o in self.demo.overlays() {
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

    fn write_smoke_log(&mut self) {
        let Some(path) = &self.smoke_log else { return };
        self.smoke.frames = self.frames_run;
        self.smoke.demo = self.entry.info.id.to_string();
        let s = &self.smoke;
        let (w, h) = self.demo.stage_size();
        let [x, y, pw, ph] = s.stage_px;
        let (px, py) = s.pointer_last;
        let text = format!(
            "demo {}\nstage {x} {y} {pw} {ph}\nstage_size {w} {h}\npointer_inputs {}\n\
             pointer_last {px:.1} {py:.1}\nkey_inputs {}\nframes {}\nadapter {}{}\n\
             stage_backend {}\n",
            s.demo,
            s.pointer_inputs,
            s.key_inputs,
            s.frames,
            self.adapter,
            if self.software { " (software)" } else { "" },
            self.backend_line()
        );
        if self.smoke_written.as_deref() != Some(text.as_str()) {
            // Written whole to a temporary file and renamed, so a reader never sees half.
            let tmp = path.with_extension("tmp");
            if std::fs::write(&tmp, &text).and_then(|()| std::fs::rename(&tmp, path)).is_ok() {
                self.smoke_written = Some(text);
            }
        }
    }
}

impl eframe::App for SandboxApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let now = Instant::now();
        let dt = self.last_tick.map_or(0.0, |t| (now - t).as_secs_f64());
        self.last_tick = Some(now);
        self.choose_backend(frame.wgpu_render_state());
        self.show(ui, dt);
    }
}

impl SandboxApp {
    /// One UI frame, `dt` seconds of wall time after the previous one.
    fn show(&mut self, ui: &mut egui::Ui, dt: f64) {
        self.keep_keys_on_stage(ui);
        let quit = ui.input(|i| i.modifiers.command && i.key_pressed(Key::Q));
        egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui));
        egui::Panel::bottom("graph").resizable(false).show(ui, |ui| self.graph_panel(ui));
        egui::Panel::left("catalog").default_size(220.0).show(ui, |ui| self.catalog_panel(ui));
        egui::Panel::right("controls").default_size(300.0).show(ui, |ui| self.controls_panel(ui));
        let (step_ms, render_ms) =
            egui::CentralPanel::default().show(ui, |ui| self.stage_panel(ui, dt)).inner;
        self.times.push(Sample { frame_ms: dt * 1000.0, step_ms, render_ms });
        self.write_smoke_log();

        let done = self.quit_after_frames.is_some_and(|n| self.frames_run >= n);
        if quit || done {
            ui.ctx().send_viewport_cmd(ViewportCommand::Close);
        } else if self.clock.playing() {
            let wait = self.clock.until_next_frame();
            ui.ctx().request_repaint_after(Duration::from_secs_f64(wait));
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
    use eframe::egui::{Event, Key, Modifiers, PointerButton, Pos2, RawInput};

    /// Drives the app through egui without a window: each call is one UI frame.
    struct Harness {
        ctx: egui::Context,
        app: SandboxApp,
        /// The textures the last frame painted meshes with.
        painted: Vec<egui::TextureId>,
    }

    impl Harness {
        fn new(id: &str) -> Harness {
            let entry = demos::find(id).unwrap();
            let demo = entry.create(1).unwrap();
            let mut app = SandboxApp::new(entry, demo, AppOptions::default(), "test".into(), true);
            app.choose_backend(None);
            Harness { ctx: egui::Context::default(), app, painted: Vec::new() }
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
        }

        /// The stage's rectangle on screen (points; the test context has 1 pixel per point).
        fn stage_rect(&self) -> Rect {
            let [x, y, w, h] = self.app.smoke.stage_px.map(|v| v as f32);
            Rect::from_min_size(pos2(x, y), vec2(w, h))
        }

        fn focused(&self) -> bool {
            self.ctx.memory(|m| m.has_focus(self.app.stage_id))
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
        h.app.clock.set_playing(false);
        h.frame(0.0, vec![]);
        h.frame(0.0, vec![]);
        let r = h.stage_rect();
        assert!(r.width() > 100.0 && r.height() > 100.0, "{r:?}");
        let scale = r.width() / 550.0;
        assert!((r.height() / 400.0 - scale).abs() < 0.01, "aspect ratio kept: {r:?}");

        // Before the click, keys belong to egui: none reach the stage.
        h.frame(0.0, vec![key(Key::ArrowRight, true), key(Key::ArrowRight, false)]);
        assert_eq!(h.app.smoke.key_inputs, 0);
        assert!(!h.focused());

        // A click a quarter of the way in lands on stage pixel (137.5, 100).
        let p = r.min + r.size() / 4.0;
        h.frame(0.0, vec![Event::PointerMoved(p), button(p, true)]);
        h.frame(0.0, vec![button(p, false)]);
        let (x, y) = h.app.smoke.pointer_last;
        assert!((x - 137.5).abs() < 1.0 && (y - 100.0).abs() < 1.0, "({x}, {y})");
        assert_eq!(h.app.smoke.pointer_inputs, 3, "move, down, up");
        assert!(h.focused(), "the click gives the stage focus");

        // Now arrows and Tab go to the demo, and focus stays on the stage.
        h.frame(0.0, vec![key(Key::ArrowRight, true), key(Key::Tab, true)]);
        h.frame(0.0, vec![key(Key::ArrowRight, false), key(Key::Tab, false)]);
        assert_eq!(h.app.smoke.key_inputs, 4);
        assert!(h.focused());

        // Esc hands the keyboard back to egui; a key still held is released for the demo.
        h.frame(0.0, vec![key(Key::ArrowLeft, true)]);
        assert_eq!(h.app.smoke.key_inputs, 5);
        h.frame(0.0, vec![key(Key::Escape, true)]);
        h.frame(0.0, vec![key(Key::ArrowUp, true)]);
        assert!(!h.focused());
        assert_eq!(h.app.smoke.key_inputs, 6, "only the release of Left");
        assert!(h.app.held_keys.is_empty());

        // Moves outside the stage are not the stage's business.
        h.frame(0.0, vec![Event::PointerMoved(pos2(1.0, 1.0))]);
        assert_eq!(h.app.smoke.pointer_inputs, 3);
    }

    #[test]
    fn demo_frames_follow_the_clock_not_the_refresh_rate() {
        let mut h = Harness::new("ch05-velocity1");
        for _ in 0..120 {
            h.frame(1.0 / 120.0, vec![]);
        }
        // One second at 30 fps, whatever the 120 Hz UI does.
        assert!((29..=30).contains(&h.app.demo.frame()), "{}", h.app.demo.frame());
        h.app.clock.set_speed(2.0);
        let before = h.app.demo.frame();
        for _ in 0..30 {
            h.frame(1.0 / 30.0, vec![]);
        }
        let n = h.app.demo.frame() - before;
        assert!((59..=60).contains(&n), "{n}");
        h.app.clock.set_playing(false);
        let before = h.app.demo.frame();
        h.frame(1.0, vec![]);
        assert_eq!(h.app.demo.frame(), before, "paused");
    }

    #[test]
    fn switching_and_resetting_restart_the_demo() {
        let mut h = Harness::new("ch05-velocity1");
        h.frame(0.5, vec![]);
        h.frame(0.5, vec![]);
        assert!(h.app.demo.frame() > 0);
        h.app.seed = 7;
        h.app.reset();
        assert_eq!((h.app.demo.frame(), h.app.demo.seed()), (0, 7));
        h.app.switch_to(demos::find("ch06-bouncing").unwrap());
        assert_eq!(h.app.demo.info().id, "ch06-bouncing");
        assert_eq!(h.app.demo.frame(), 0);
        h.frame(0.0, vec![]);
        assert!(h.app.texture.is_some(), "the stage was uploaded");
        let id = h.app.texture.as_ref().map(TextureHandle::id).unwrap();
        assert!(h.painted.contains(&id), "and painted");
        let why = if cfg!(feature = "gpu") {
            "eframe has no wgpu render state"
        } else {
            "built without the `gpu` feature"
        };
        assert_eq!(h.app.backend, StageBackend::Cpu(why.into()), "the CPU backend draws the stage");
    }

    #[test]
    fn screenshot_saves_the_stage_at_its_own_size() {
        let dir = std::env::temp_dir().join(format!("kinetica-shot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut h = Harness::new("ch06-bouncing");
        h.app.screenshot_dir = dir.clone();
        h.frame(0.1, vec![]);
        h.app.screenshot();
        let path = dir.join(format!("kinetica-ch06-bouncing-frame{}.png", h.app.demo.frame()));
        assert_eq!(h.app.message, format!("saved {}", path.display()));
        assert_eq!(image::open(&path).unwrap().to_rgba8().dimensions(), (550, 400));
        h.app.screenshot_dir = dir.join("missing");
        h.app.screenshot();
        assert!(h.app.message.starts_with("cannot save"), "{}", h.app.message);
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

    /// A wgpu render state like eframe's, on a headless device with egui-wgpu's renderer;
    /// `None` (skip) only when there is no adapter and `KINETICA_SKIP_GPU` is set.
    #[cfg(feature = "gpu")]
    fn render_state() -> Option<RenderState> {
        use eframe::{egui_wgpu, wgpu};
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
        let adapter =
            pollster::block_on(instance.request_adapter(&Default::default())).or_else(|_| {
                pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
                    force_fallback_adapter: true,
                    ..Default::default()
                }))
            });
        let adapter = match adapter {
            Ok(a) => a,
            Err(e) if std::env::var_os("KINETICA_SKIP_GPU").is_some() => {
                eprintln!("SKIPPING the GPU stage test (KINETICA_SKIP_GPU set): {e}");
                return None;
            }
            Err(e) => panic!(
                "no wgpu adapter ({e}): install mesa-vulkan-drivers or set KINETICA_SKIP_GPU=1"
            ),
        };
        let (device, queue) =
            pollster::block_on(adapter.request_device(&Default::default())).expect("device");
        let format = gpu_stage::FORMAT;
        let renderer = egui_wgpu::Renderer::new(&device, format, Default::default());
        Some(RenderState {
            adapter,
            available_adapters: Vec::new(),
            instance,
            device,
            queue,
            target_format: format,
            renderer: std::sync::Arc::new(egui::mutex::RwLock::new(renderer)),
        })
    }

    /// Copies a texture of [`gpu_stage::FORMAT`] back to an image.
    #[cfg(feature = "gpu")]
    fn read_back(rs: &RenderState, texture: &eframe::wgpu::Texture) -> image::RgbaImage {
        use eframe::wgpu;
        let (w, h) = (texture.width(), texture.height());
        let row = (w * 4).div_ceil(256) * 256;
        let buffer = rs.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: u64::from(row * h),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = rs.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(h),
                },
            },
            texture.size(),
        );
        rs.queue.submit([encoder.finish()]);
        buffer.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("maps"));
        rs.device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let data = buffer.slice(..).get_mapped_range().expect("mapped");
        let mut img = image::RgbaImage::new(w, h);
        for y in 0..h {
            let src = &data[(y * row) as usize..(y * row + w * 4) as usize];
            img.as_mut()[(y * w * 4) as usize..((y + 1) * w * 4) as usize].copy_from_slice(src);
        }
        img
    }

    #[cfg(feature = "gpu")]
    #[test]
    fn the_gpu_stage_is_an_offscreen_native_texture_matching_the_cpu() {
        use kinetica_test_support::{Tolerance, compare};
        let Some(rs) = render_state() else { return };
        let mut h = Harness::new("ch06-bouncing");
        h.app.backend = StageBackend::Undecided;
        h.app.choose_backend(Some(&rs));
        assert_eq!(h.app.backend, StageBackend::Gpu { samples: 4 }, "High quality is 4× MSAA");
        h.frame(0.0, vec![]);
        h.frame(0.5, vec![]);
        let id = h.app.gpu_texture.expect("the GPU stage drew");
        assert!(matches!(id, egui::TextureId::User(_)), "a native texture: {id:?}");
        assert!(rs.renderer.read().texture(&id).is_some(), "registered with egui-wgpu");
        assert!(h.painted.contains(&id), "and painted as the stage image");
        assert!(h.app.texture.is_none(), "nothing went through the CPU upload path");
        // The offscreen texture has the stage's size on screen (1 pixel per point here).
        let [_, _, w, hgt] = h.app.smoke.stage_px;
        let g = h.app.gpu.as_ref().unwrap();
        let t = g.texture().unwrap();
        assert_eq!((i64::from(t.width()), i64::from(t.height())), (w, hgt));
        assert!(h.app.backend_line().contains("GPU backend (4× MSAA"), "{}", h.app.backend_line());

        // At the stage's own size it is the CPU image within the parity tolerances of
        // tests/gpu_parity.rs: 3 levels but on anti-aliased edge pixels (the ball's outline;
        // measured 207 on lavapipe, 2026-12-13; budget 260), 72 levels but on 14 (measured 11).
        let list = h.app.demo.render_list();
        let g = h.app.gpu.as_mut().unwrap();
        g.draw(&list, (550, 400)).expect("draws");
        let gpu = read_back(&rs, g.texture().unwrap());
        let cpu = CpuRenderer::new().render(&list).unwrap();
        let interior = compare(&cpu, &gpu, Tolerance::new(3, 260));
        let shape = compare(&cpu, &gpu, Tolerance::new(72, 14));
        eprintln!("GPU stage: interior {} shape {}", interior.outliers, shape.outliers);
        assert!(interior.passed && shape.passed, "{interior}\n{shape}");

        // Paused, an unchanged demo is not redrawn; a new size is.
        h.app.clock.set_playing(false);
        h.frame(0.0, vec![]);
        let before = h.app.gpu_size;
        assert_eq!(h.app.refresh_texture(&h.ctx, before).0, 0.0);
        h.app.refresh_texture(&h.ctx, (300, 200));
        assert_eq!(h.app.gpu_size, (300, 200));
        assert_eq!(h.app.gpu.as_ref().unwrap().texture().unwrap().width(), 300);
        assert_eq!(h.app.gpu_texture, Some(id), "the same egui id, updated in place");
    }

    #[cfg(feature = "gpu")]
    #[test]
    fn a_failing_gpu_stage_falls_back_to_the_cpu_and_says_so() {
        let Some(rs) = render_state() else { return };
        let mut h = Harness::new("ch06-bouncing");
        h.app.backend = StageBackend::Undecided;
        h.app.choose_backend(Some(&rs));
        h.frame(0.1, vec![]);
        assert!(h.app.gpu_texture.is_some());
        // Device loss (a driver reset; here on purpose) must not freeze the stage: work on a
        // lost device is silently dropped, so the stage notices the loss and moves to the CPU.
        rs.device.destroy();
        // wgpu reports the loss once the queue has drained; eframe's frames poll, as here.
        let _ = rs.device.poll(eframe::wgpu::PollType::wait_indefinitely());
        h.frame(0.5, vec![]);
        assert!(
            matches!(&h.app.backend, StageBackend::Cpu(why) if why.starts_with("the GPU stage failed")),
            "{:?}",
            h.app.backend
        );
        assert!(h.app.gpu.is_none() && h.app.gpu_texture.is_none());
        let id = h.app.texture.as_ref().map(TextureHandle::id).expect("the CPU texture");
        assert!(h.painted.contains(&id));
        assert!(h.app.message.contains("switched to the CPU backend"), "{}", h.app.message);
    }
}
