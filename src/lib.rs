//! Kinetica: the Flash animation model and the techniques of *Making Things Move!* in Rust.
//!
//! This crate re-exports [`kinetica_core`] (geometry, the drawing API, the display list and
//! the motion math) and [`kinetica_render`] (the CPU and GPU backends). To draw a stage, start
//! with [`Renderer`] (`Renderer::cpu()`, `Renderer::gpu()` or `Renderer::gpu_or_cpu()`).
#![doc = include_str!("../README.md")]

pub use kinetica_core as core;
pub use kinetica_core::*;
pub use kinetica_render as render;
pub use kinetica_render::{RenderError, Renderer};
