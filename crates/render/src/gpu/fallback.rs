//! Either backend behind one type: the GPU one when an adapter exists, else the CPU one.

use super::GpuRenderer;
use super::error::GpuError;
use crate::cpu::CpuRenderer;
use image::RgbaImage;
use kinetica_core::render_list::RenderList;

/// Either backend: the GPU one when an adapter exists, else the CPU one — the fallback the
/// sandbox and the `render` command use.
#[derive(Debug)]
pub enum Renderer {
    /// wgpu.
    Gpu(Box<GpuRenderer>),
    /// tiny-skia.
    Cpu(CpuRenderer),
}

impl Renderer {
    /// The GPU backend if [`GpuRenderer::new_headless`] succeeds, else the CPU backend.
    pub fn gpu_or_cpu() -> Renderer {
        match GpuRenderer::new_headless() {
            Ok(g) => Renderer::Gpu(Box::new(g)),
            Err(_) => Renderer::Cpu(CpuRenderer::new()),
        }
    }

    /// Whether this is the GPU backend.
    pub fn is_gpu(&self) -> bool {
        matches!(self, Renderer::Gpu(_))
    }

    /// Renders `list` at the stage's size with whichever backend this is.
    ///
    /// # Errors
    /// As [`GpuRenderer::render`] or [`CpuRenderer::render`].
    pub fn render(&mut self, list: &RenderList<'_>) -> Result<RgbaImage, GpuError> {
        match self {
            Renderer::Gpu(g) => g.render(list),
            Renderer::Cpu(c) => Ok(c.render(list)?),
        }
    }
}
