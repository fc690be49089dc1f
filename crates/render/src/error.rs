//! What can go wrong when rendering.

use kinetica_core::bitmap::BitmapId;
use std::fmt;

/// Largest width or height, in pixels, a renderer draws into; larger requests are an `Err`
/// rather than a multi-gigabyte allocation.
pub const MAX_DIMENSION: u32 = 8192;

/// Why a frame could not be rendered.
#[derive(Debug)]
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
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RenderError::Image(e) => Some(e),
            _ => None,
        }
    }
}

impl From<image::ImageError> for RenderError {
    fn from(e: image::ImageError) -> Self {
        RenderError::Image(e)
    }
}
