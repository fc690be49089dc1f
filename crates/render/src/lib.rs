//! Kinetica's renderers: they draw a [`RenderList`](kinetica_core::RenderList) into pixels.
//!
//! Start with [`Renderer`]: [`Renderer::cpu`], [`Renderer::gpu`] or [`Renderer::gpu_or_cpu`],
//! then [`render`](Renderer::render) (an image), [`render_scaled`](Renderer::render_scaled),
//! [`render_into`](Renderer::render_into) (a reused pixmap) or, on a host's wgpu device,
//! `render_to_view`. [`backend`](Renderer::backend) and [`adapter`](Renderer::adapter) say
//! what it got. Every call returns [`RenderError`].
//!
//! - [`cpu`]: the CPU backend on tiny-skia, headless, to an `image::RgbaImage` or PNG.
//! - [`assets`]: PNG/JPEG decoding into BitmapData under limits, and Flash's `Loader`.
//! - [`draw`]: `BitmapData.draw`, any display object rendered into a BitmapData.
//! - [`limits`]: what both backends refuse to draw, so no render list can crash or hang them.
//! - `gpu` (cargo feature `gpu`): the wgpu backend with lyon tessellation and MSAA.

pub mod assets;
pub mod audio;
pub mod cpu;
pub mod draw;
mod error;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod limits;
mod raster;
mod renderer;
mod stats;
mod stroke;

pub use cpu::CpuRenderer;
pub use cpu::filters::apply_filter;
pub use draw::{draw_into, draw_object};
pub use error::{MAX_DIMENSION, RenderError};
#[cfg(feature = "gpu")]
pub use gpu::{GpuError, GpuRenderer};
pub use kinetica_core as core;
pub use renderer::{Backend, Renderer, UnknownBackend};
pub use stats::FrameStats;
/// The tiny-skia the CPU backend draws with, for [`Renderer::render_into`]'s pixmap.
pub use tiny_skia;
