//! The one-call runner: a window the size of the stage that plays it until closed.

use crate::clock::Timing;
use crate::playable::{Game, Playable};
use crate::stage_view::StageView;
use eframe::egui::{self, Color32, RichText, ViewportCommand};
use kinetica_core::stage::Stage;
use std::collections::VecDeque;
use std::fmt;

/// Height of the runner's status line, in points, below the stage.
pub const STATUS_HEIGHT: f32 = 22.0;

/// How [`run`] opens its window.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RunOptions {
    /// The window's title.
    pub title: String,
    /// Window points per stage pixel at the start (the stage then scales to fit the window
    /// as it is resized, keeping its aspect ratio).
    pub scale: f32,
    /// Show the status line under the stage: frame, backend, and the last listener error.
    pub status_line: bool,
    /// Close the window after this many frames (for scripted runs).
    pub quit_after_frames: Option<u64>,
    /// What happens to frames the machine had no time for. [`Timing::RealTime`] by default,
    /// as Flash Player plays: a late frame is dropped, `getTimer()` and timers follow the
    /// wall clock, and every frame sees the input that arrived since the one before (a throw
    /// measured over a frame stays a throw). [`Timing::EveryFrame`] runs late frames to catch
    /// up instead, as the headless `render` does.
    pub timing: Timing,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            title: "Kinetica".to_string(),
            scale: 1.0,
            status_line: true,
            quit_after_frames: None,
            timing: Timing::RealTime,
        }
    }
}

impl RunOptions {
    /// The default options with this window title.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// Window points per stage pixel; values that are not positive and finite keep 1.
    #[must_use]
    pub fn with_scale(mut self, scale: f32) -> Self {
        if scale.is_finite() && scale > 0.0 {
            self.scale = scale;
        }
        self
    }

    /// Shows or hides the status line.
    #[must_use]
    pub fn with_status_line(mut self, on: bool) -> Self {
        self.status_line = on;
        self
    }

    /// Chooses what happens to late frames (see [`RunOptions::timing`]).
    #[must_use]
    pub fn with_timing(mut self, timing: Timing) -> Self {
        self.timing = timing;
        self
    }

    /// Closes the window after `frames` frames.
    #[must_use]
    pub fn with_quit_after_frames(mut self, frames: u64) -> Self {
        self.quit_after_frames = Some(frames);
        self
    }
}

/// Why the window could not be opened or run.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum HostError {
    /// No display to open a window on (Linux without `DISPLAY` or `WAYLAND_DISPLAY`).
    NoDisplay,
    /// The windowing system or its graphics context failed.
    Window(String),
}

impl fmt::Display for HostError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HostError::NoDisplay => {
                f.write_str("no display found (DISPLAY and WAYLAND_DISPLAY are unset)")
            }
            HostError::Window(e) => write!(f, "cannot open the window: {e}"),
        }
    }
}

impl std::error::Error for HostError {}

/// Opens a window and plays `stage` with `state` (the value every listener borrows) until
/// the window closes; the whole `main` of a game.
///
/// The stage keeps Flash's twip snapping (positions rounded to 1/20 px), so a port of a
/// book listing moves exactly as it did in Flash; a game that wants exact positions calls
/// `stage.set_pixel_snap(PixelSnap::Exact)` first. Keys go to the stage from the first frame.
/// `trace` lines are printed to standard output and listener errors to standard error, and
/// the last error stays on the status line.
///
/// ```no_run
/// use kinetica_core::{Stage, events::EventType};
/// let mut stage: Stage<u32> = Stage::new(320.0, 240.0);
/// let root = stage.root();
/// stage.add_event_listener(root, EventType::EnterFrame, |frames: &mut u32, _, _| {
///     *frames += 1;
///     Ok(())
/// });
/// kinetica_host::run(stage, 0, kinetica_host::RunOptions::default()).unwrap();
/// ```
///
/// # Errors
/// [`HostError::NoDisplay`] without a display, [`HostError::Window`] when the window or its
/// graphics context cannot be created.
pub fn run<S: 'static>(stage: Stage<S>, state: S, options: RunOptions) -> Result<(), HostError> {
    play(Game::new(stage, state), options)
}

/// [`run`] for anything [`Playable`], such as core's `Player`.
///
/// # Errors
/// As [`run`].
pub fn play(game: impl Playable + 'static, options: RunOptions) -> Result<(), HostError> {
    check_display()?;
    let (w, h) = game.stage_size();
    let status = if options.status_line { STATUS_HEIGHT } else { 0.0 };
    let size = [w as f32 * options.scale, h as f32 * options.scale + status];
    let viewport = egui::ViewportBuilder::default()
        .with_title(options.title.clone())
        .with_inner_size(size)
        .with_min_inner_size([64.0, 48.0]);
    let title = options.title.clone();
    let mut game = Some(game);
    crate::window::open_window(&title, viewport, |cc, choice| {
        let rs = cc.wgpu_render_state.as_ref();
        let mut view = StageView::new(rs).with_autofocus(true);
        if rs.is_none() {
            view.use_cpu(&choice.why);
        }
        view.clock_mut().set_timing(options.timing);
        let game = game.take().ok_or("the game was already handed to a window")?;
        Ok(Box::new(Runner { game, view, options: options.clone(), errors: VecDeque::new() }))
    })
    .map_err(HostError::Window)
}

/// Fails early, with a message a user can act on, where no window can open.
///
/// # Errors
/// [`HostError::NoDisplay`] on Linux without `DISPLAY` or `WAYLAND_DISPLAY`.
pub fn check_display() -> Result<(), HostError> {
    let has = |v: &str| std::env::var_os(v).is_some_and(|s| !s.is_empty());
    if cfg!(target_os = "linux") && !has("DISPLAY") && !has("WAYLAND_DISPLAY") {
        return Err(HostError::NoDisplay);
    }
    Ok(())
}

/// Listener errors kept for the status line.
const ERRORS_KEPT: usize = 20;

struct Runner<P> {
    game: P,
    view: StageView,
    options: RunOptions,
    errors: VecDeque<String>,
}

impl<P: Playable> eframe::App for Runner<P> {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }
}

impl<P: Playable> Runner<P> {
    /// One UI frame: the status line, the stage, and the program's output.
    fn show(&mut self, ui: &mut egui::Ui) {
        if self.options.status_line {
            egui::Panel::bottom("kinetica-status").exact_size(STATUS_HEIGHT).show(ui, |ui| {
                ui.horizontal_centered(|ui| {
                    ui.label(format!("frame {}", self.game.frame()));
                    if let Some(e) = self.errors.back() {
                        ui.separator();
                        ui.label(RichText::new(e).color(Color32::from_rgb(220, 60, 60)))
                            .on_hover_text(self.view.backend_line());
                    }
                });
            });
        }
        let frame = egui::Frame::NONE.fill(ui.visuals().panel_fill);
        let shown = egui::CentralPanel::default()
            .frame(frame)
            .show(ui, |ui| self.view.show(ui, &mut self.game))
            .inner;
        for line in &shown.output.trace {
            println!("{line}");
        }
        for e in shown.output.errors.iter().chain(&shown.output.sound_missing) {
            eprintln!("{e}");
            if self.errors.len() == ERRORS_KEPT {
                self.errors.pop_front();
            }
            self.errors.push_back(e.clone());
        }
        let quit = ui.input(|i| i.modifiers.command && i.key_pressed(egui::Key::Q));
        let done = self.options.quit_after_frames.is_some_and(|n| self.game.frame() >= n);
        if quit || done {
            ui.ctx().send_viewport_cmd(ViewportCommand::Close);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::events::EventType;

    #[test]
    fn the_runner_plays_and_keeps_listener_errors_on_screen() {
        let mut stage: Stage<u32> = Stage::new(100.0, 80.0);
        let root = stage.root();
        stage.add_event_listener(root, EventType::EnterFrame, |n: &mut u32, _, _| {
            *n += 1;
            if *n == 3 { Err("the third frame failed".into()) } else { Ok(()) }
        });
        let view = StageView::new(None).with_autofocus(true);
        let options = RunOptions::default();
        let mut runner =
            Runner { game: Game::new(stage, 0), view, options, errors: VecDeque::new() };
        let ctx = egui::Context::default();
        let mut texts = Vec::new();
        for _ in 0..6 {
            let input = egui::RawInput {
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(100.0, 80.0 + STATUS_HEIGHT),
                )),
                ..Default::default()
            };
            std::thread::sleep(std::time::Duration::from_millis(40));
            let mut out = ctx.run_ui(input, |ui| runner.show(ui));
            // No painter here: the texture uploads are dropped on purpose.
            out.textures_delta.clear();
            texts = out
                .shapes
                .iter()
                .filter_map(|c| match &c.shape {
                    egui::Shape::Text(t) => Some(t.galley.text().to_string()),
                    _ => None,
                })
                .collect();
        }
        assert!(runner.game.state >= 3, "frames ran: {}", runner.game.state);
        assert_eq!(runner.errors.len(), 1, "{:?}", runner.errors);
        assert!(runner.errors[0].contains("the third frame failed"), "{:?}", runner.errors);
        assert!(texts.iter().any(|t| t.contains("the third frame failed")), "shown: {texts:?}");
        assert!(ctx.memory(|m| m.has_focus(runner.view.id())), "keys go to the stage at once");
    }

    #[test]
    fn options_build_and_ignore_bad_scales() {
        let o = RunOptions::default().with_title("t").with_scale(2.0).with_quit_after_frames(5);
        assert_eq!((o.title.as_str(), o.scale, o.quit_after_frames), ("t", 2.0, Some(5)));
        assert_eq!(o.clone().with_scale(f32::NAN).scale, 2.0);
        assert_eq!(o.with_scale(-1.0).scale, 2.0);
        assert_eq!(
            HostError::NoDisplay.to_string(),
            "no display found (DISPLAY and WAYLAND_DISPLAY are unset)"
        );
    }
}
