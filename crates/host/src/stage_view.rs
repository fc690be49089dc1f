//! The stage as an egui widget: it fits the stage into the space it is given, turns egui's
//! pointer and keys into Flash input, steps the program on a fixed clock and draws it.
//!
//! The stage is drawn by the GPU backend on the host's own wgpu device into an offscreen
//! texture the size of the stage on screen ([`gpu_stage`](crate::gpu_stage)), which egui shows
//! as a native texture. Without a wgpu render state, in a build without the `gpu` feature, or
//! once the GPU backend reports an error, the CPU backend draws it and the image is uploaded
//! as an egui texture; [`StageView::backend_line`] says which, and why.

use crate::clock::FixedStep;
use crate::fit::Fit;
use crate::keys;
use crate::playable::Playable;
use crate::speakers::Speakers;
use eframe::egui::{
    self, Color32, ColorImage, Event, EventFilter, Id, Key, Modifiers, PointerButton, Rect, Sense,
    Stroke, StrokeKind, TextureHandle, TextureId, TextureOptions, pos2, vec2,
};
use eframe::egui_wgpu::RenderState;
use kinetica_core::render_list::RenderList;
use kinetica_core::stage::StageInput;
use kinetica_render::Renderer;
use std::collections::{BTreeSet, VecDeque};
use std::time::{Duration, Instant};

/// What one [`StageView::show`] did, besides painting.
#[derive(Debug)]
#[non_exhaustive]
pub struct StageResponse {
    /// The stage's egui response (click-and-drag sense; it has focus while keys go to the
    /// stage).
    pub response: egui::Response,
    /// Where the stage sits on screen, to paint over it in stage pixels.
    pub fit: Fit,
    /// Program frames advanced during this UI frame.
    pub frames: u32,
    /// Program frames that were due but not run (see [`Tick::dropped`](crate::clock::Tick)).
    pub dropped: u32,
    /// Milliseconds spent advancing them.
    pub step_ms: f64,
    /// Milliseconds spent drawing the stage (0 when the picture was unchanged).
    pub render_ms: f64,
    /// The inputs sent to the stage during this UI frame, in stage pixels.
    pub inputs: Vec<StageInput>,
    /// The errors, trace and sound news of the frames advanced.
    pub output: FrameOutput,
}

/// The stage widget. Keep one per stage across frames; it holds the clock, the renderer
/// and the input state (held keys, the pressed button).
///
/// ```no_run
/// # use kinetica_host::{Game, StageView};
/// # fn ui(ui: &mut eframe::egui::Ui, view: &mut StageView, game: &mut Game<()>) {
/// let shown = view.show(ui, game);
/// for e in shown.output.errors {
///     eprintln!("{e}");
/// }
/// # }
/// ```
pub struct StageView {
    id: Id,
    clock: FixedStep,
    last_tick: Option<Instant>,
    /// The CPU backend: the fallback, and the redraws within a frame.
    cpu: Renderer,
    /// The CPU backend's target, reused frame to frame and uploaded as it is (premultiplied,
    /// as egui's textures are), so a frame costs no conversion.
    pixmap: Option<kinetica_render::tiny_skia::Pixmap>,
    /// Why the CPU backend draws the stage; `None` while the GPU one does.
    cpu_reason: Option<String>,
    texture: Option<TextureHandle>,
    #[cfg(feature = "gpu")]
    gpu: Option<crate::gpu_stage::GpuStage>,
    #[cfg(feature = "gpu")]
    gpu_texture: Option<TextureId>,
    #[cfg(feature = "gpu")]
    gpu_size: (u32, u32),
    /// The program frame the texture shows; `None` when it must be redrawn.
    texture_frame: Option<u64>,
    /// Redraws a listener asked for during the last frame, each with the moment it goes on
    /// screen: they are spread over the frame's interval.
    redraws: VecDeque<(Instant, image::RgbaImage)>,
    speakers: Option<Speakers>,
    sound_said: bool,
    pointer_pressed: bool,
    modifiers: Modifiers,
    /// Keys the stage saw go down and not up, released for it when it loses focus, so a
    /// program never keeps a key held that the user let go of elsewhere.
    held_keys: BTreeSet<u32>,
    /// Take the keyboard on the first frame (a game's own window) instead of on a click.
    autofocus: bool,
    /// Where the stage was shown last frame (its rectangle and layer), where this frame's
    /// presses are tested, as egui tests them against last frame's widgets.
    shown_at: Option<(Rect, egui::LayerId)>,
    /// Screen points per stage pixel, or `None` to fit the space given.
    zoom: Option<f32>,
    /// The last error, shown by hosts that have no console.
    last_error: Option<String>,
    /// Seconds of wall time this view was shown for (the sum of the spans it was given).
    elapsed: f64,
    /// UI frames of the last second: when (on `elapsed`), frames run, frames dropped.
    history: VecDeque<(f64, u32, u32)>,
}

/// Most milliseconds one UI frame spends running program frames: past it the rest of the
/// frames due are dropped (and counted), so a slow program cannot freeze the window.
pub const STEP_BUDGET_MS: f64 = 100.0;

/// Rates measured over the last second of wall time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct Rates {
    /// Window refreshes per second.
    pub ui_fps: f64,
    /// Program frames run per second.
    pub frames_per_s: f64,
    /// Program frames per second asked for: the frame rate times the speed (0 when paused).
    pub target_fps: f64,
    /// Program frames per second that were due and not run.
    pub dropped_per_s: f64,
}

impl Rates {
    /// Whether the program runs visibly slower than asked: frames were dropped, or fewer
    /// than 90% of the frames asked for ran. Always false while paused.
    pub fn behind(&self) -> bool {
        self.target_fps > 0.0
            && (self.dropped_per_s > 0.0 || self.frames_per_s < 0.9 * self.target_fps)
    }
}

impl std::fmt::Debug for StageView {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StageView")
            .field("clock", &self.clock)
            .field("backend", &self.backend_line())
            .finish_non_exhaustive()
    }
}

impl StageView {
    /// A view drawing with the GPU backend on `render_state`'s device (eframe's
    /// `CreationContext::wgpu_render_state`, or egui-wgpu's), or with the CPU backend when
    /// that is `None` or the GPU backend cannot be built there. Playing, at speed 1, with
    /// sound on the default audio device.
    pub fn new(render_state: Option<&RenderState>) -> StageView {
        let mut view = StageView {
            id: Id::unique(("kinetica-stage", next_view())),
            clock: FixedStep::new(30.0, true),
            last_tick: None,
            cpu: Renderer::cpu(),
            pixmap: None,
            cpu_reason: None,
            texture: None,
            #[cfg(feature = "gpu")]
            gpu: None,
            #[cfg(feature = "gpu")]
            gpu_texture: None,
            #[cfg(feature = "gpu")]
            gpu_size: (0, 0),
            texture_frame: None,
            redraws: VecDeque::new(),
            speakers: None,
            sound_said: false,
            pointer_pressed: false,
            modifiers: Modifiers::NONE,
            held_keys: BTreeSet::new(),
            autofocus: false,
            shown_at: None,
            zoom: None,
            last_error: None,
            elapsed: 0.0,
            history: VecDeque::new(),
        };
        view.use_render_state(render_state);
        view
    }

    /// Draws with the GPU backend on `render_state` (when it builds there) or the CPU one.
    pub fn use_render_state(&mut self, render_state: Option<&RenderState>) {
        #[cfg(feature = "gpu")]
        {
            self.gpu = None;
            self.gpu_texture = None;
            self.cpu_reason = match render_state.map(crate::gpu_stage::GpuStage::new) {
                Some(Ok(g)) => {
                    self.gpu = Some(g);
                    None
                }
                Some(Err(e)) => Some(format!("the GPU renderer failed: {e}")),
                None => Some("the host has no wgpu render state".to_string()),
            };
        }
        #[cfg(not(feature = "gpu"))]
        {
            let _ = render_state;
            self.cpu_reason = Some("built without the `gpu` feature".to_string());
        }
        self.texture_frame = None;
    }

    /// Draws with the CPU backend from now on, saying `why` in
    /// [`backend_line`](Self::backend_line).
    pub fn use_cpu(&mut self, why: &str) {
        #[cfg(feature = "gpu")]
        {
            self.gpu = None;
            self.gpu_texture = None;
        }
        self.cpu_reason = Some(why.to_string());
        self.texture_frame = None;
    }

    /// Takes the keyboard on the first frame, as a game's own window should; by default
    /// the stage takes it when clicked (and Esc hands it back), as an app embedding it needs.
    #[must_use]
    pub fn with_autofocus(mut self, on: bool) -> Self {
        self.autofocus = on;
        self
    }

    /// Shows the stage at `zoom` screen points per stage pixel (1.0 is 1:1), centred and
    /// clipped to the space given, or fitted to it for `None` (the default).
    pub fn set_zoom(&mut self, zoom: Option<f32>) {
        self.zoom = zoom.filter(|z| z.is_finite() && *z > 0.0);
    }

    /// The fixed zoom, if one is set.
    pub fn zoom(&self) -> Option<f32> {
        self.zoom
    }

    /// Whether this frame's input presses the primary button on the stage (where it was
    /// shown last frame, with no other layer over it), which gives the stage the keyboard
    /// when it shows. A host that reads bare-key shortcuts before showing the stage asks
    /// this, so that the keys following such a press in one slow frame go to the program
    /// alone, as they would had the frames been quick.
    pub fn takes_keys_this_frame(&self, ctx: &egui::Context) -> bool {
        let Some((rect, layer)) = self.shown_at else { return false };
        let presses: Vec<egui::Pos2> = ctx.input(|i| {
            i.events
                .iter()
                .filter_map(|e| match e {
                    Event::PointerButton {
                        pos,
                        button: PointerButton::Primary,
                        pressed: true,
                        ..
                    } if rect.contains(*pos) => Some(*pos),
                    _ => None,
                })
                .collect()
        });
        // Outside the input lock: the layer lookup takes egui's memory lock.
        presses.into_iter().any(|pos| ctx.layer_id_at(pos) == Some(layer))
    }

    /// The stage's egui id (focus, memory).
    pub fn id(&self) -> Id {
        self.id
    }

    /// The fixed-step clock: play, pause, speed.
    pub fn clock(&self) -> &FixedStep {
        &self.clock
    }

    /// The clock, to play, pause or change speed.
    pub fn clock_mut(&mut self) -> &mut FixedStep {
        &mut self.clock
    }

    /// The most recent listener error, if any (kept until [`restart`](Self::restart)).
    pub fn last_error(&self) -> Option<&str> {
        self.last_error.as_deref()
    }

    /// Forgets the input state, partial frames and the picture, for a program that was
    /// replaced or reset: held keys are not released into the new one.
    pub fn restart(&mut self) {
        self.clock.restart();
        self.texture_frame = None;
        self.redraws.clear();
        self.pointer_pressed = false;
        self.held_keys.clear();
        self.sound_said = false;
        self.last_error = None;
    }

    /// Marks the picture stale, so the next frame redraws it (after a change the program's
    /// frame counter does not show, such as a parameter rebuilding the stage).
    pub fn invalidate(&mut self) {
        self.texture_frame = None;
    }

    /// Keys the stage holds down (Flash key codes).
    pub fn held_keys(&self) -> &BTreeSet<u32> {
        &self.held_keys
    }

    /// What draws the stage, in words, for a status bar.
    pub fn backend_line(&self) -> String {
        match &self.cpu_reason {
            Some(why) => format!("stage on the CPU backend ({why})"),
            None => {
                #[cfg(feature = "gpu")]
                if let Some(g) = &self.gpu {
                    return format!(
                        "stage on the GPU backend ({}× MSAA, offscreen texture)",
                        g.samples(kinetica_core::stage::StageQuality::High)
                    );
                }
                "stage on the GPU backend".to_string()
            }
        }
    }

    /// Whether the GPU backend draws the stage.
    pub fn is_gpu(&self) -> bool {
        self.cpu_reason.is_none()
    }

    /// Lays the stage out in the space left in `ui`, feeds it this frame's input, advances
    /// it by the wall time since the last call and paints it.
    pub fn show(&mut self, ui: &mut egui::Ui, game: &mut dyn Playable) -> StageResponse {
        let now = Instant::now();
        let dt = self.last_tick.map_or(0.0, |t| (now - t).as_secs_f64());
        self.last_tick = Some(now);
        self.show_dt(ui, game, dt)
    }

    /// [`show`](Self::show) with the elapsed wall time given (`dt` seconds since the last
    /// frame), for hosts and tests that keep their own time.
    pub fn show_dt(
        &mut self,
        ui: &mut egui::Ui,
        game: &mut dyn Playable,
        dt: f64,
    ) -> StageResponse {
        let (w, h) = game.stage_size();
        let (area, stage) = (ui.available_rect_before_wrap(), vec2(w as f32, h as f32));
        let fit = match self.zoom {
            Some(z) => Fit::at_scale(area, stage, z),
            None => Fit::new(area, stage),
        };
        // Before the stage registers for focus: egui moves focus on Tab as widgets register.
        self.keep_keys(ui);
        let pressed = self.takes_keys_this_frame(ui.ctx());
        let shown = fit.rect.intersect(area);
        self.shown_at = Some((shown, ui.layer_id()));
        let response = ui.interact(shown, self.id, Sense::click_and_drag());
        if pressed || response.clicked() || response.drag_started() || self.autofocus {
            if !response.has_focus() {
                response.request_focus();
                // A slow frame can bring an arrow or Tab with the focusing click: it is the
                // program's key, and egui must not move the focus on it at the frame's end
                // (the lock filter only holds from the next frame).
                ui.memory_mut(|m| m.move_focus(egui::FocusDirection::None));
            }
            self.autofocus = false;
        }
        let focused = response.has_focus();
        let mut inputs = Vec::new();
        self.feed_input(ui, &fit, focused, &mut inputs);
        for input in &inputs {
            game.queue_input(*input);
        }

        let t0 = Instant::now();
        // A program may change its own frame rate.
        self.clock.set_fps(game.frame_rate());
        let tick = self.clock.tick(dt);
        if tick.skipped_ms > 0.0 {
            game.skip_time(tick.skipped_ms);
        }
        let (output, frames) = self.step(game, tick.frames);
        let dropped = tick.dropped + (tick.frames - frames);
        self.record(dt, frames, dropped);
        let step_ms = t0.elapsed().as_secs_f64() * 1000.0;
        let size = crate::fit::physical_size(
            (fit.rect.width(), fit.rect.height()),
            ui.ctx().pixels_per_point(),
        );
        let (render_ms, texture) = self.refresh(ui.ctx(), game, size);

        let painter = ui.painter_at(fit.rect.expand(2.0).intersect(area));
        if let Some(t) = texture {
            let uv = Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0));
            painter.image(t, fit.rect, uv, Color32::WHITE);
        }
        let outline =
            if focused { ui.visuals().selection.stroke } else { Stroke::new(1.0, Color32::GRAY) };
        painter.rect_stroke(fit.rect, 0.0, outline, StrokeKind::Outside);
        if self.clock.playing() {
            let wait = self.clock.until_next_frame();
            ui.ctx().request_repaint_after(Duration::from_secs_f64(wait));
        }
        StageResponse { response, fit, frames, dropped, step_ms, render_ms, inputs, output }
    }

    /// Advances `n` frames now, whatever the clock says (a Step button).
    pub fn step_frames(&mut self, game: &mut dyn Playable, n: u32) -> FrameOutput {
        self.step(game, n).0
    }

    /// The rates of the last second.
    pub fn rates(&self) -> Rates {
        let (Some(first), Some(last)) = (self.history.front(), self.history.back()) else {
            return Rates::default();
        };
        let span = last.0 - first.0;
        let target = if self.clock.playing() { self.clock.fps() * self.clock.speed() } else { 0.0 };
        if span <= 0.0 {
            return Rates { target_fps: target, ..Rates::default() };
        }
        // The first entry opens the window: its frames ran before it.
        let (frames, dropped) = self
            .history
            .iter()
            .skip(1)
            .fold((0u64, 0u64), |(f, d), e| (f + u64::from(e.1), d + u64::from(e.2)));
        Rates {
            ui_fps: (self.history.len() - 1) as f64 / span,
            frames_per_s: frames as f64 / span,
            target_fps: target,
            dropped_per_s: dropped as f64 / span,
        }
    }

    fn record(&mut self, dt: f64, frames: u32, dropped: u32) {
        if dt.is_finite() && dt > 0.0 {
            self.elapsed += dt;
        }
        let now = self.elapsed;
        self.history.push_back((now, frames, dropped));
        while self.history.front().is_some_and(|e| now - e.0 > 1.0) {
            self.history.pop_front();
        }
    }

    /// Runs up to `n` frames, stopping once [`STEP_BUDGET_MS`] is spent; returns what they
    /// said and how many ran.
    fn step(&mut self, game: &mut dyn Playable, n: u32) -> (FrameOutput, u32) {
        let start = Instant::now();
        let mut ran = 0;
        for i in 0..n {
            ran += 1;
            let last = i + 1 == n || start.elapsed().as_secs_f64() * 1000.0 > STEP_BUDGET_MS;
            if !last {
                game.advance_frame_with(&mut |_| {});
                continue;
            }
            // Only the frame that goes on screen shows its redraws. A redraw that fails to
            // render is skipped: the frame's own render reports the error.
            let (cpu, mut images) = (&mut self.cpu, Vec::new());
            game.advance_frame_with(&mut |list| images.extend(cpu.render(&list)));
            let step = Duration::from_secs_f64(1.0 / game.frame_rate().max(1e-3))
                / (images.len() as u32 + 1);
            let now = Instant::now();
            self.redraws =
                (1u32..).zip(images).map(|(k, img)| (now + step * (k - 1), img)).collect();
            if !self.redraws.is_empty() {
                self.texture_frame = None;
            }
            break;
        }
        let plays = game.take_sound_plays();
        let mut sound_missing = None;
        if !plays.is_empty() {
            let speakers = self.speakers.get_or_insert_with(Speakers::open);
            speakers.update(&plays, game.sounds());
            if !speakers.is_open() && !self.sound_said {
                // Said once per program: the device is missing, not the sound.
                sound_missing = Some(speakers.status.clone());
                self.sound_said = true;
            }
        } else if let Some(s) = &mut self.speakers {
            s.update(&[], game.sounds());
        }
        let errors = game.take_listener_errors();
        if let Some(last) = errors.last() {
            self.last_error = Some(last.clone());
        }
        (FrameOutput { errors, trace: game.take_trace(), sound_missing }, ran)
    }

    /// While the stage has focus, Tab and the arrows are the program's keys (Esc still hands
    /// focus back to egui): the focus lock filter keeps egui from moving focus on them.
    fn keep_keys(&self, ui: &egui::Ui) {
        let id = self.id;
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

    fn feed_input(&mut self, ui: &egui::Ui, fit: &Fit, focused: bool, out: &mut Vec<StageInput>) {
        let (events, modifiers) = ui.input(|i| (i.events.clone(), i.modifiers));
        for event in events {
            match event {
                Event::PointerMoved(p) if fit.contains(p) || self.pointer_pressed => {
                    let (x, y) = fit.to_stage(p);
                    out.push(StageInput::PointerMove { x, y });
                }
                Event::PointerButton { pos, button: PointerButton::Primary, pressed, .. } => {
                    let (x, y) = fit.to_stage(pos);
                    if pressed && fit.contains(pos) {
                        self.pointer_pressed = true;
                        out.push(StageInput::PointerDown { x, y });
                    } else if !pressed && self.pointer_pressed {
                        self.pointer_pressed = false;
                        out.push(StageInput::PointerUp { x, y });
                    }
                }
                Event::MouseWheel { delta, .. } if delta.y != 0.0 => {
                    if let Some(p) = ui.input(|i| i.pointer.hover_pos())
                        && fit.contains(p)
                    {
                        let (x, y) = fit.to_stage(p);
                        // Flash counts wheel lines, positive away from the user.
                        let delta =
                            delta.y.signum() as i32 * (delta.y.abs().ceil() as i32).clamp(1, 3);
                        out.push(StageInput::Wheel { x, y, delta });
                    }
                }
                Event::Key { key, pressed, modifiers, .. } if focused => {
                    if key == Key::Escape && pressed {
                        continue;
                    }
                    if let Some(key_code) = keys::key_code(key) {
                        let char_code = keys::char_code(key, modifiers);
                        if pressed {
                            self.held_keys.insert(key_code);
                            out.push(StageInput::KeyDown { key_code, char_code });
                        } else {
                            self.held_keys.remove(&key_code);
                            out.push(StageInput::KeyUp { key_code, char_code });
                        }
                    }
                }
                _ => {}
            }
        }
        if focused {
            for (key_code, down) in keys::modifier_changes(self.modifiers, modifiers) {
                out.push(if down {
                    StageInput::KeyDown { key_code, char_code: 0 }
                } else {
                    StageInput::KeyUp { key_code, char_code: 0 }
                });
            }
        } else {
            for key_code in std::mem::take(&mut self.held_keys) {
                out.push(StageInput::KeyUp { key_code, char_code: 0 });
            }
        }
        self.modifiers = modifiers;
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
        self.upload(ctx, &img);
        self.texture_frame = None;
        ctx.request_repaint();
        Some(self.texture.as_ref().map(TextureHandle::id))
    }

    fn upload(&mut self, ctx: &egui::Context, img: &image::RgbaImage) {
        let size = [img.width() as usize, img.height() as usize];
        self.show_image(ctx, ColorImage::from_rgba_unmultiplied(size, img.as_raw()));
    }

    /// Puts `color` on the CPU path's texture, made on first use.
    fn show_image(&mut self, ctx: &egui::Context, color: ColorImage) {
        match &mut self.texture {
            Some(t) => t.set(color, TextureOptions::LINEAR),
            None => self.texture = Some(ctx.load_texture("stage", color, TextureOptions::LINEAR)),
        }
    }

    /// Redraws the stage if the program changed since the last draw (or, on the GPU, its
    /// size on screen did), and returns the milliseconds spent and the texture to show. A
    /// GPU error switches to the CPU backend for good, and [`backend_line`](Self::backend_line)
    /// says why.
    fn refresh(
        &mut self,
        ctx: &egui::Context,
        game: &dyn Playable,
        size: (u32, u32),
    ) -> (f64, Option<TextureId>) {
        if let Some(shown) = self.next_redraw(ctx) {
            return (0.0, shown);
        }
        let frame = game.frame();
        #[cfg(feature = "gpu")]
        if let Some(g) = &mut self.gpu {
            if self.gpu_texture.is_some()
                && self.texture_frame == Some(frame)
                && (self.gpu_size == size || size.0 == 0 || size.1 == 0)
            {
                return (0.0, self.gpu_texture);
            }
            let t0 = Instant::now();
            match g.draw(&game.render_list(), size) {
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
                    self.cpu_reason = Some(format!("the GPU stage failed: {e}"));
                    self.last_error =
                        Some(format!("GPU stage failed, switched to the CPU backend: {e}"));
                }
            }
        }
        let _ = size;
        let id = |t: &Option<TextureHandle>| t.as_ref().map(TextureHandle::id);
        if self.texture.is_some() && self.texture_frame == Some(frame) {
            return (0.0, id(&self.texture));
        }
        let t0 = Instant::now();
        let list = game.render_list();
        let (w, h) = (list.width.ceil().max(1.0) as u32, list.height.ceil().max(1.0) as u32);
        if self.pixmap.as_ref().is_none_or(|p| (p.width(), p.height()) != (w, h)) {
            self.pixmap = kinetica_render::tiny_skia::Pixmap::new(w, h);
        }
        match self.pixmap.as_mut().map(|p| self.cpu.render_into(&list, p)) {
            Some(Ok(())) => {
                if let Some(p) = &self.pixmap {
                    let size = [p.width() as usize, p.height() as usize];
                    let color = ColorImage::from_rgba_premultiplied(size, p.data());
                    self.show_image(ctx, color);
                }
            }
            Some(Err(e)) => self.last_error = Some(format!("render failed: {e}")),
            None => self.last_error = Some(format!("render failed: no {w}×{h} pixmap")),
        }
        self.texture_frame = Some(frame);
        (t0.elapsed().as_secs_f64() * 1000.0, id(&self.texture))
    }

    /// The stage at its own size, drawn by the backend that draws it on screen (for a
    /// screenshot).
    ///
    /// # Errors
    /// The renderer's error, as text.
    pub fn render_image(&mut self, list: &RenderList<'_>) -> Result<image::RgbaImage, String> {
        #[cfg(feature = "gpu")]
        if let Some(g) = &mut self.gpu {
            return g.renderer().render(list).map_err(|e| e.to_string());
        }
        self.cpu.render(list).map_err(|e| e.to_string())
    }

    /// The egui texture the CPU path uploads to, once used.
    pub fn cpu_texture(&self) -> Option<TextureId> {
        self.texture.as_ref().map(TextureHandle::id)
    }

    /// The GPU path's offscreen stage, while the GPU backend draws.
    #[cfg(feature = "gpu")]
    pub fn gpu_stage(&mut self) -> Option<&mut crate::gpu_stage::GpuStage> {
        self.gpu.as_mut()
    }

    /// The egui id of the GPU path's texture, once drawn.
    #[cfg(feature = "gpu")]
    pub fn gpu_texture(&self) -> Option<TextureId> {
        self.gpu_texture
    }
}

/// What the frames a view advanced said: errors, trace lines, sound news.
#[derive(Debug, Default, Clone, PartialEq)]
#[non_exhaustive]
pub struct FrameOutput {
    /// Listener errors, as `frame N: message`.
    pub errors: Vec<String>,
    /// Traced lines.
    pub trace: Vec<String>,
    /// Set once when a sound played with no audio device.
    pub sound_missing: Option<String>,
}

/// A distinct number per view, so two stages in one app keep separate focus.
fn next_view() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(0);
    NEXT.fetch_add(1, Ordering::Relaxed)
}
