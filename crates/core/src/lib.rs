//! Kinetica's pure core: the Flash animation model without a GPU or a window.
//!
//! - [`geom`]: points, rectangles, affine matrices, colour transforms and colour helpers.
//! - [`graphics`]: Flash's drawing API recorded as a retained model of fill and stroke
//!   paths, with bounds, hit tests and flattening.
//! - [`display`]: the display list — an arena of display objects with Flash's properties,
//!   containers, coordinates, bounds and hit tests.
//! - [`events`]: event types with Flash's strings, the event object, `Keyboard` codes.
//! - [`stage`]: dispatch, input, drag, the frame loop, virtual clock, timers and the seeded RNG.
//! - [`filters`]: filter parameters as data.
//! - [`bitmap`]: BitmapData pixels and the library that owns them.
//! - [`text`]: TextField layout and glyph rasterisation from an embedded font.
//! - [`render_list`]: the visible tree flattened in paint order, what renderers read.
//! - [`motion`]: the book's motion math: trigonometry, velocity, edges, friction, easing,
//!   springs, attraction, randomness and time-based motion.
//! - [`collision`]: hit tests, pair loops and a grid broad phase, coordinate rotation, bouncing
//!   off angled lines and billiard-ball physics.
//! - [`kinematics`]: segments, forward and inverse kinematics, walking (chapters 13–14).
//! - [`three`]: the book's 3D engine: perspective, rotation, culling, lighting, models (15–17).
//! - [`matrices`]: matrix arithmetic and matrices as transforms (chapter 18).
//! - [`trace`](mod@trace): Flash's `trace` number formatting and the `trace!` macro.
//!
//! Numbers are `f64`, like ActionScript's `Number`; angles in the Flash API are degrees,
//! clockwise-positive because y points down, while the math helpers take radians.
//!
//! Positions snap to twips (1/20 px) by default, as in Flash, because the book's listings and
//! traced numbers depend on it; a game that wants exact positions builds its stage with
//! `Stage::new(w, h).with_twips(false)` (see [`Stage::new`]).

pub mod bitmap;
pub mod collision;
pub mod display;
pub mod events;
pub mod filters;
pub mod geom;
pub mod graphics;
pub mod kinematics;
pub mod matrices;
pub mod motion;
pub mod render_list;
pub mod sound;
pub mod stage;
pub mod text;
pub mod three;
pub mod trace;

pub use bitmap::BitmapId;
pub use display::{DisplayError, DisplayList, DisplayObject, ObjectId};
pub use geom::{ColorTransform, Matrix, MatrixError, Point, Rectangle};
pub use graphics::Graphics;
pub use render_list::RenderList;
pub use stage::{Demo, Player, Stage};
