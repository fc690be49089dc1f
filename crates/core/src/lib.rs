//! Kinetica's pure core: the Flash animation model without a GPU or a window.
//!
//! - [`geom`]: points, rectangles, affine matrices, colour transforms and colour helpers.
//! - [`kinematics`]: segments, forward and inverse kinematics, walking (chapters 13–14).
//! - [`three`]: the book's 3D engine: perspective, rotation, culling, lighting, models (15–17).
//! - [`matrices`]: matrix arithmetic and matrices as transforms (chapter 18).
//!
//! Numbers are `f64`, like ActionScript's `Number`; angles in the Flash API are degrees,
//! clockwise-positive because y points down, while the math helpers take radians.

pub mod geom;
pub mod kinematics;
pub mod matrices;
pub mod three;

pub use geom::{ColorTransform, Matrix, MatrixError, Point, Rectangle};
