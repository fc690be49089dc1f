//! Forward and inverse kinematics (chapters 13 and 14): segments, chains, walking, reaching,
//! dragging and the two-segment law-of-cosines solver, as math on plain data.
//!
//! A [`Segment`] is a limb with a pivot, a length and a rotation in degrees; chains are plain
//! slices of segments. Nothing here draws: [`Segment::drawing`] and [`Segment::outline`] describe
//! the shape for whichever drawing API replays them.
//!
//! ```
//! use kinetica_core::geom::Point;
//! use kinetica_core::kinematics::{Elbow, Segment, solve_two_segment};
//!
//! // Cosines.as: the upper arm's pivot at the stage centre, the hand at the mouse.
//! let base = Point::new(275.0, 200.0);
//! let mouse = Point::new(395.0, 250.0);
//! let pose = solve_two_segment(base, 100.0, 100.0, mouse, Elbow::Clockwise)?;
//! let mut upper = Segment::new(100.0, 20.0).at(base.x, base.y);
//! let mut lower = Segment::new(100.0, 20.0);
//! pose.apply(&mut upper, &mut lower);
//! assert!(Point::distance(lower.pin(), mouse) < 1e-9);
//! # Ok::<(), kinetica_core::kinematics::IkError>(())
//! ```

mod cosines;
mod forward;
mod inverse;
mod segment;

pub use cosines::{
    CosinesPose, Elbow, IkError, solve_two_segment, solve_two_segment_book, triangle_angle,
};
pub use forward::{
    FloorRule, GALLOP_PHASE, GRAVITY, JointMode, Leg, ParamRange, WALK_PHASE, WalkParams, WalkStep,
    Walker, chain_tip, pin_to, pose_chain,
};
pub use inverse::{
    BouncingBall, drag, drag_chain, point_at, position, reach, reach_chain, touches,
};
pub use segment::{
    Circle, DEFAULT_SEGMENT_COLOR, PIN_RADIUS, RoundRect, Segment, SegmentDrawing,
    normalize_degrees,
};

use std::fmt;

/// Why a chain operation was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum KinematicsError {
    /// A per-segment array did not have one entry per segment.
    LengthMismatch {
        /// Number of segments in the chain.
        segments: usize,
        /// Number of values given.
        values: usize,
    },
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KinematicsError::LengthMismatch { segments, values } => {
                write!(f, "chain has {segments} segments but {values} values were given")
            }
        }
    }
}

impl std::error::Error for KinematicsError {}
