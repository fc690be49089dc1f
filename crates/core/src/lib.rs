//! Kinetica's pure core: the Flash animation model without a GPU or a window.
//!
//! - [`geom`]: points, rectangles, affine matrices, colour transforms and colour helpers.
//!
//! Numbers are `f64`, like ActionScript's `Number`; angles in the Flash API are degrees,
//! clockwise-positive because y points down, while the math helpers take radians.

pub mod geom;

pub use geom::{ColorTransform, Matrix, MatrixError, Point, Rectangle};
