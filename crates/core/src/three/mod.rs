//! The book's 3D engine (chapters 15–17) on plain data: perspective projection, rotation about
//! each axis, 3D motion and collisions, depth sorting, `Point3D` vertices, triangle meshes with
//! backface culling and flat lighting, and the book's models.
//!
//! The frame is the book's: x right, y **down**, z **into** the screen; the eye sits at
//! `z = −focal_length`. Angles are radians. Everything that cannot be drawn (at or behind the
//! eye) is reported as `None` rather than projected to infinity.
//!
//! ```
//! use kinetica_core::three::{Light, RenderOptions, models};
//!
//! // One frame of the lit cube: spin, then fill the faces in the order given.
//! let mut cube = models::cube();
//! cube.set_vanishing_point(275.0, 200.0);
//! cube.rotate_x(0.6);
//! cube.rotate_y(0.6);
//! let faces = cube.render(Some(&Light::default()), RenderOptions::default());
//! assert_eq!(faces.len(), 6); // three faces of two triangles turned toward the viewer
//! for face in &faces {
//!     let _fill = (face.points, face.color);
//! }
//! ```

mod light;
mod mesh;
pub mod models;
mod motion;
mod perspective;
mod point3d;
mod rotation;
mod vec3;
mod zsort;

pub use light::{Light, adjust_color};
pub use mesh::{
    Face, FaceList, Mesh, MeshError, RenderOptions, Triangle, face_normal, is_back_face,
    triangle_depth,
};
pub use motion::{Body3D, Box3, collision_pairs, wrap_depth};
pub use perspective::{BOOK_FOCAL_LENGTH, Perspective, Projection, perspective_scale};
pub use point3d::Point3D;
pub use rotation::{rotate_x, rotate_y, rotate_z, spin_from_mouse};
pub use vec3::Vec3;
pub use zsort::{depth_order, sort_by_depth};
