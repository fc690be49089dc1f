//! Geometry and colour: Flash's `flash.geom` package and the book's colour arithmetic.

pub mod color;
mod color_transform;
mod matrix;
mod point;
mod rectangle;
pub mod rounding;

pub use color_transform::ColorTransform;
pub use matrix::{Matrix, MatrixError};
pub use point::Point;
pub use rectangle::Rectangle;
