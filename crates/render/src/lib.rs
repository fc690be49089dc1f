//! Kinetica's renderers: they draw a [`RenderList`](kinetica_core::RenderList) into pixels.
//!
//! - [`cpu`]: the CPU backend on tiny-skia, headless, to an `image::RgbaImage` or PNG.
//! - [`compare`]: per-channel image comparison for golden-image and parity tests.

pub mod compare;
pub mod cpu;
mod error;

pub use compare::{Comparison, Tolerance, compare};
pub use cpu::CpuRenderer;
pub use error::{MAX_DIMENSION, RenderError};
pub use kinetica_core as core;
