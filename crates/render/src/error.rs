//! What can go wrong when rendering.

use kinetica_core::bitmap::BitmapId;
use std::fmt;

/// Largest width or height, in pixels, a renderer draws into; larger requests are an `Err`
/// rather than a multi-gigabyte allocation.
pub const MAX_DIMENSION: u32 = 8192;

/// Why a frame could not be rendered: the one error type of [`Renderer`](crate::Renderer),
/// the CPU backend and `BitmapData.draw`.
///
/// The GPU backend's own calls (`GpuRenderer`, cargo feature `gpu`) return its `GpuError`,
/// whose `Render` variant wraps this type for a bad size or scale. Through
/// [`Renderer`](crate::Renderer) a `GpuError` arrives unwrapped: a bad size or scale is the
/// same variant here on either backend, and every GPU-only failure is `RenderError::Gpu`,
/// which displays as the `GpuError` itself and passes its
/// [`source`](std::error::Error::source) through.
#[derive(Debug)]
#[non_exhaustive]
pub enum RenderError {
    /// The requested size is zero, not finite, or larger than [`MAX_DIMENSION`].
    InvalidSize {
        /// Requested width in pixels (after scaling).
        width: f64,
        /// Requested height in pixels (after scaling).
        height: f64,
    },
    /// The scale factor is not a positive finite number.
    InvalidScale(f64),
    /// Writing an image file failed.
    Image(image::ImageError),
    /// The object to draw is not in the display list (disposed, or from another stage).
    StaleObject,
    /// No bitmap has this id in the library.
    MissingBitmap(BitmapId),
    /// Writing the drawn pixels back into the target bitmap failed.
    Bitmap(kinetica_core::bitmap::BitmapError),
    /// The GPU backend was asked for, and this build lacks it (the crate was built without
    /// its `gpu` feature).
    GpuNotBuilt,
    /// The call draws into a GPU texture, and the renderer is the CPU backend.
    NeedsGpu(&'static str),
    /// The GPU backend failed: no adapter, device refused or lost, a wgpu error, too many
    /// paths, or a failed readback.
    #[cfg(feature = "gpu")]
    Gpu(Box<crate::GpuError>),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::InvalidSize { width, height } => write!(
                f,
                "cannot render a {width}×{height} image: each side must be 1..={MAX_DIMENSION} pixels"
            ),
            RenderError::InvalidScale(s) => {
                write!(f, "render scale {s} is not a positive finite number")
            }
            RenderError::Image(e) => write!(f, "image output failed: {e}"),
            RenderError::StaleObject => write!(f, "the object to draw is not in the display list"),
            RenderError::MissingBitmap(k) => write!(f, "no BitmapData with id {}", k.0),
            RenderError::Bitmap(e) => write!(f, "writing the target bitmap failed: {e}"),
            RenderError::GpuNotBuilt => {
                write!(f, "this build has no GPU backend (built without the `gpu` feature)")
            }
            RenderError::NeedsGpu(what) => {
                write!(f, "{what} needs the GPU backend; this renderer is the CPU one")
            }
            #[cfg(feature = "gpu")]
            RenderError::Gpu(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RenderError::Image(e) => Some(e),
            RenderError::Bitmap(e) => Some(e),
            // Transparent: the message is the GpuError's own, so its cause comes next.
            #[cfg(feature = "gpu")]
            RenderError::Gpu(e) => e.source(),
            _ => None,
        }
    }
}

impl From<image::ImageError> for RenderError {
    fn from(e: image::ImageError) -> Self {
        RenderError::Image(e)
    }
}

#[cfg(feature = "gpu")]
impl From<crate::GpuError> for RenderError {
    /// A size or scale error stays that variant; every other GPU failure is
    /// [`RenderError::Gpu`].
    fn from(e: crate::GpuError) -> Self {
        match e {
            crate::GpuError::Render(e) => e,
            e => RenderError::Gpu(Box::new(e)),
        }
    }
}
