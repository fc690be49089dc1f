//! What can go wrong on the GPU backend.

use crate::RenderError;
use std::fmt;

/// Why the GPU backend could not start or render.
#[derive(Debug)]
#[non_exhaustive]
pub enum GpuError {
    /// No adapter (GPU or software rasteriser) was found for the enabled backends. Install a
    /// driver (Mesa's `mesa-vulkan-drivers` gives lavapipe, `libgl1-mesa-dri` llvmpipe) or
    /// fall back to [`CpuRenderer`](crate::CpuRenderer), as
    /// [`Renderer::gpu_or_cpu`](crate::Renderer::gpu_or_cpu) does.
    NoAdapter(String),
    /// The adapter refused to create a device.
    RequestDevice(String),
    /// The device was lost (driver reset, `Device::destroy`). A headless renderer makes a new
    /// device on its next frame; one given the host's device needs a new device from the host.
    DeviceLost,
    /// wgpu reported a validation or out-of-memory error during the frame.
    Wgpu(String),
    /// Reading the frame back failed.
    Readback(String),
    /// The size or scale was invalid, as for the CPU backend.
    Render(RenderError),
}

impl fmt::Display for GpuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GpuError::NoAdapter(why) => write!(
                f,
                "no GPU adapter: {why} (install a Vulkan or GL driver such as Mesa's \
                 lavapipe/llvmpipe, or use the CPU backend)"
            ),
            GpuError::RequestDevice(why) => write!(f, "the GPU adapter refused a device: {why}"),
            GpuError::DeviceLost => write!(f, "the GPU device was lost"),
            GpuError::Wgpu(why) => write!(f, "wgpu error: {why}"),
            GpuError::Readback(why) => write!(f, "reading the frame back failed: {why}"),
            GpuError::Render(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for GpuError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            GpuError::Render(e) => Some(e),
            _ => None,
        }
    }
}

impl From<RenderError> for GpuError {
    fn from(e: RenderError) -> Self {
        GpuError::Render(e)
    }
}
