//! Kinetica's host: plays a stage in a window with one call, or inside an egui app.
//!
//! - [`run`]: a game's whole `main`: opens a window the size of the stage and plays it.
//! - [`StageView`]: the same stage as an egui widget, for an app of your own: it maps the
//!   pointer and keys (with Flash key codes), scales the stage to fit, takes the keyboard
//!   when clicked, steps the program on a fixed clock and draws it with the GPU backend on
//!   the app's own wgpu device (the CPU backend when there is none).
//! - [`Playable`]: what both play: a [`Game`] (a stage and its state), core's `Player`, or a
//!   type of yours.
//!
//! ```no_run
//! // An egui app that embeds a stage.
//! use kinetica_host::{Game, StageView, eframe::egui};
//! struct App { view: StageView, game: Game<()> }
//! impl eframe::App for App {
//!     fn ui(&mut self, ui: &mut egui::Ui, _: &mut eframe::Frame) {
//!         egui::Panel::left("side").show(ui, |ui| ui.label("my controls"));
//!         egui::CentralPanel::default().show(ui, |ui| self.view.show(ui, &mut self.game));
//!     }
//! }
//! let game = Game::new(kinetica_core::Stage::new(550.0, 400.0), ());
//! eframe::run_native("app", Default::default(), Box::new(|cc| {
//!     let view = StageView::new(cc.wgpu_render_state.as_ref());
//!     Ok(Box::new(App { view, game }))
//! })).unwrap();
//! ```

pub mod clock;
pub mod fit;
#[cfg(feature = "gpu")]
pub mod gpu_stage;
pub mod keys;
mod playable;
mod run;
pub mod speakers;
mod stage_view;
pub mod window;

pub use clock::Timing;
pub use eframe;
pub use fit::Fit;
pub use playable::{Game, Playable};
pub use run::{HostError, RunOptions, STATUS_HEIGHT, check_display, play, run};
pub use stage_view::{FrameOutput, Rates, STEP_BUDGET_MS, StageResponse, StageView};
pub use window::{WindowRenderer, choose_window_renderer, open_window};
