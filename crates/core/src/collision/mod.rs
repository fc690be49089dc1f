//! Collision detection and response (chapters 9–11, plus chapter 19's same-mass shortcut).
//!
//! - [`hit`]: bounding-box, point and distance tests, and collision-based springing.
//! - [`pairs`]: the book's all-pairs loop (`j = i + 1`) and a uniform-grid broad phase that
//!   finds exactly the same overlapping pairs, reusing its buffers between frames.
//! - [`rotation`]: coordinate rotation, forward and reverse.
//! - [`angle_bounce`]: bouncing off angled lines, with the book's edge and under-the-line fixes.
//! - [`billiard`]: conservation of momentum in 1D and 2D, the separation fix, and an
//!   approach-only fix against sticking that the book lacks.
//!
//! Like [`motion`](crate::motion), this is math on [`Body`](crate::motion::Body)s and
//! [`Point`](crate::geom::Point)s; it never touches a display list.

pub mod angle_bounce;
pub mod billiard;
pub mod hit;
pub mod pairs;
pub mod rotation;
