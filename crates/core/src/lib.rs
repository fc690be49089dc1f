//! Kinetica's pure core: the Flash animation model without a GPU or a window.
//!
//! - [`geom`]: points, rectangles, affine matrices, colour transforms and colour helpers.
//! - [`motion`]: the book's motion math: trigonometry, velocity, edges, friction, easing,
//!   springs, attraction, randomness and time-based motion.
//! - [`collision`]: hit tests, pair loops and a grid broad phase, coordinate rotation, bouncing
//!   off angled lines and billiard-ball physics.
//!
//! Numbers are `f64`, like ActionScript's `Number`; angles in the Flash API are degrees,
//! clockwise-positive because y points down, while the math helpers take radians.

pub mod collision;
pub mod geom;
pub mod motion;

pub use geom::{ColorTransform, Matrix, MatrixError, Point, Rectangle};
