//! Kinetica's renderers: they draw a [`RenderList`](kinetica_core::RenderList) into pixels.
//!
//! - [`cpu`]: the CPU backend on tiny-skia, headless, to an `image::RgbaImage` or PNG.
//! - [`assets`]: PNG/JPEG decoding into BitmapData under limits, and Flash's `Loader`.
//! - [`draw`]: `BitmapData.draw`, any display object rendered into a BitmapData.
//! - `gpu` (cargo feature `gpu`): the wgpu backend with lyon tessellation and MSAA.
//! - [`compare`]: per-channel image comparison for golden-image and parity tests.

pub mod assets;
pub mod audio;
pub mod compare;
pub mod cpu;
pub mod draw;
mod error;
#[cfg(feature = "gpu")]
pub mod gpu;
mod raster;
mod stroke;

pub use compare::{Comparison, Parity, Tolerance, compare, parity};
pub use cpu::CpuRenderer;
pub use cpu::filters::apply_filter;
pub use draw::{draw_into, draw_object};
pub use error::{MAX_DIMENSION, RenderError};
#[cfg(feature = "gpu")]
pub use gpu::{GpuError, GpuRenderer, Renderer};
pub use kinetica_core as core;
