//! The book's motion techniques (chapters 3, 5–8, 12 and 19) as math on plain data.
//!
//! Everything here works on [`Point`](crate::geom::Point)s and `f64`s, or on the small
//! [`Body`] record, so a game can call it on its own structs without a display list. Each
//! function reproduces the book's per-frame order of operations exactly, because the book's
//! numbers (and the feel of its demos) depend on that order: one call is one frame.
//!
//! - [`trig`]: angles, rotate-to-point, waves, circles and ovals, distance (chapter 3).
//! - [`velocity`]: vectors from angle and speed, acceleration, gravity, a ship (chapter 5).
//! - [`bounds`]: remove, regenerate, wrap and bounce at the edges (chapter 6).
//! - [`friction`]: the correct (subtractive) and the easy (multiplicative) way (chapter 6).
//! - [`throw`]: dragging offsets and velocity from successive positions (chapter 7).
//! - [`easing`]: proportional motion with a stop threshold (chapter 8).
//! - [`spring`]: springs, chains, several targets, offset and double springs (chapter 8).
//! - [`attraction`]: gravity between particles, orbits, the node garden (chapter 12).
//! - [`random`]: Brownian motion and random distributions (chapter 19).
//! - [`time`]: time-based and timer-based motion (chapter 19).

pub mod attraction;
mod body;
pub mod bounds;
pub mod easing;
pub mod friction;
pub mod random;
pub mod spring;
pub mod throw;
pub mod time;
pub mod trig;
pub mod velocity;

pub use body::Body;
