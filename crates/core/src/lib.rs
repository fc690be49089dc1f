//! Kinetica's pure core: the Flash animation model without a GPU or a window.
//!
//! - [`geom`]: points, rectangles, affine matrices, colour transforms and colour helpers.
//! - [`graphics`]: Flash's drawing API recorded as a retained model of fill and stroke
//!   paths, with bounds, hit tests and flattening.
//!
//! Numbers are `f64`, like ActionScript's `Number`; angles in the Flash API are degrees,
//! clockwise-positive because y points down, while the math helpers take radians.

pub mod geom;
pub mod graphics;

pub use geom::{ColorTransform, Matrix, MatrixError, Point, Rectangle};
pub use graphics::Graphics;
