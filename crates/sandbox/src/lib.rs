//! The Kinetica sandbox: a desktop app for browsing and playing the book's demos, and a
//! command line that renders any of them headlessly.
//!
//! - [`cli`]: argument parsing and the `list` and `render` commands, as [`cli::run`].
//! - [`headless`]: running a demo without a window into PNG and GIF files.
//! - [`app`]: the eframe app.
//! - [`error`]: the one-line error type and exit codes.

pub mod app;
pub mod cli;
pub mod error;
pub mod headless;

pub use cli::{Action, run};
pub use error::CliError;
