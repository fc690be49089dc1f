//! Kinetica: the Flash animation model and the techniques of *Making Things Move!* in Rust.
//!
//! This crate re-exports [`kinetica_core`] (geometry, the drawing API, the display list and
//! the motion math), [`kinetica_render`] (the CPU and GPU backends; to draw a stage, start
//! with [`Renderer`]: `Renderer::cpu()`, `Renderer::gpu()` or `Renderer::gpu_or_cpu()`) and,
//! with the `window` feature (on by default), `kinetica_host` (the one-call [`run`] and the
//! `StageView` egui widget).
#![doc = include_str!("../README.md")]

pub use kinetica_core as core;
pub use kinetica_core::*;
#[cfg(feature = "window")]
pub use kinetica_host as host;
#[cfg(feature = "window")]
pub use kinetica_host::{RunOptions, StageView, run};
pub use kinetica_render as render;
pub use kinetica_render::{RenderError, Renderer};
