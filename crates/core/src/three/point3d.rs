//! `Point3D` (chapter 16): a vertex that rotates about its own origin and projects itself
//! through its focal length, vanishing point and centre offset.

use super::rotation::{rotate_x_sc, rotate_y_sc, rotate_z_sc};
use super::{BOOK_FOCAL_LENGTH, Vec3};
use crate::geom::Point;

/// A model vertex, as the book's `Point3D`.
///
/// Rotations turn `(x, y, z)` about the model's own origin; `center` is added only when
/// projecting, so a model moved with [`set_center`](Self::set_center) keeps spinning in place.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point3D {
    /// Model-space x.
    pub x: f64,
    /// Model-space y (down).
    pub y: f64,
    /// Model-space z (into the screen).
    pub z: f64,
    /// Focal length, 250 by default.
    pub fl: f64,
    /// Screen point where depth converges; (0, 0) until set.
    pub vanishing_point: Point,
    /// Offset of the model's origin in the world, applied after rotation.
    pub center: Vec3,
}

impl Default for Point3D {
    fn default() -> Self {
        Point3D::new(0.0, 0.0, 0.0)
    }
}

impl Point3D {
    /// A vertex at (x, y, z) with focal length 250, vanishing point (0, 0) and no centre offset.
    pub const fn new(x: f64, y: f64, z: f64) -> Point3D {
        Point3D { x, y, z, fl: BOOK_FOCAL_LENGTH, vanishing_point: Point::ZERO, center: Vec3::ZERO }
    }

    /// The model-space position.
    pub fn position(&self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }

    /// Sets the vanishing point (`setVanishingPoint`).
    pub fn set_vanishing_point(&mut self, vp_x: f64, vp_y: f64) {
        self.vanishing_point = Point::new(vp_x, vp_y);
    }

    /// Sets the centre offset (`setCenter`).
    pub fn set_center(&mut self, cx: f64, cy: f64, cz: f64) {
        self.center = Vec3::new(cx, cy, cz);
    }

    /// World depth, `z + center.z`.
    pub fn world_z(&self) -> f64 {
        self.z + self.center.z
    }

    /// The book's scale `fl / (fl + z + cz)`, unguarded (infinite or negative at or behind the
    /// eye).
    pub fn scale(&self) -> f64 {
        self.fl / (self.fl + self.world_z())
    }

    /// The book's `screenX`: `vp.x + (cx + x) · scale`, unguarded.
    pub fn screen_x(&self) -> f64 {
        self.vanishing_point.x + (self.center.x + self.x) * self.scale()
    }

    /// The book's `screenY`: `vp.y + (cy + y) · scale`, unguarded.
    pub fn screen_y(&self) -> f64 {
        self.vanishing_point.y + (self.center.y + self.y) * self.scale()
    }

    /// Whether the vertex is in front of the eye: `fl + z + cz > 0` with a finite, positive
    /// focal length. The book never checks this (only the letter E without a centre crosses it).
    pub fn is_visible(&self) -> bool {
        self.fl.is_finite() && self.fl > 0.0 && (self.fl + self.world_z()) > 0.0
    }

    /// The guarded screen position: `None` at or behind the eye or when anything is not finite.
    pub fn screen(&self) -> Option<Point> {
        if !self.is_visible() {
            return None;
        }
        let p = Point::new(self.screen_x(), self.screen_y());
        p.is_finite().then_some(p)
    }

    /// Rotates about the model's x axis by `angle` radians, in place.
    pub fn rotate_x(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.set_position(rotate_x_sc(self.position(), s, c));
    }

    /// Rotates about the model's y axis by `angle` radians, in place.
    pub fn rotate_y(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.set_position(rotate_y_sc(self.position(), s, c));
    }

    /// Rotates about the model's z axis by `angle` radians, in place.
    pub fn rotate_z(&mut self, angle: f64) {
        let (s, c) = angle.sin_cos();
        self.set_position(rotate_z_sc(self.position(), s, c));
    }

    pub(crate) fn set_position(&mut self, p: Vec3) {
        self.x = p.x;
        self.y = p.y;
        self.z = p.z;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn screen_with_centre_and_vp() {
        let mut p = Point3D::new(100.0, 0.0, 0.0);
        p.set_vanishing_point(275.0, 200.0);
        p.set_center(0.0, 0.0, 200.0);
        assert!((p.screen_x() - (275.0 + 100.0 * 250.0 / 450.0)).abs() < 1e-12);
        assert!((p.screen_x() - 330.5555555555556).abs() < 1e-9);
        assert_eq!(p.screen_y(), 200.0);
        assert_eq!(p.screen(), Some(Point::new(p.screen_x(), p.screen_y())));
    }

    #[test]
    fn defaults() {
        let p = Point3D::default();
        assert_eq!((p.fl, p.vanishing_point, p.center), (250.0, Point::ZERO, Vec3::ZERO));
        assert_eq!(p.screen_x(), 0.0);
    }

    #[test]
    fn rotation_ignores_the_centre() {
        let mut p = Point3D::new(100.0, 0.0, 0.0);
        p.set_center(50.0, 50.0, 200.0);
        p.rotate_y(FRAC_PI_2);
        assert!(p.x.abs() < 1e-12 && (p.z - 100.0).abs() < 1e-12);
        p.rotate_x(FRAC_PI_2);
        assert!((p.y + 100.0).abs() < 1e-12 && p.z.abs() < 1e-12);
        p.rotate_z(FRAC_PI_2);
        assert!((p.x - 100.0).abs() < 1e-12 && p.y.abs() < 1e-12);
        assert_eq!(p.center, Vec3::new(50.0, 50.0, 200.0));
    }

    #[test]
    fn behind_the_eye_is_hidden() {
        // The letter E's corner swung to z = −300 without a centre: the book's Point3D has no behind-the-eye guard.
        let mut p = Point3D::new(10.0, 10.0, -250.0);
        assert_eq!(p.scale(), f64::INFINITY);
        assert_eq!(p.screen(), None);
        p.z = -300.0;
        assert!(p.scale() < 0.0 && p.screen().is_none());
        p.z = -249.0;
        assert_eq!(p.screen(), Some(Point::new(2500.0, 2500.0)));
        p.fl = f64::NAN;
        assert_eq!(p.screen(), None);
        let mut q = Point3D::new(f64::NAN, 0.0, 0.0);
        assert_eq!(q.screen(), None);
        q.x = 1e308;
        q.z = -249.999_999;
        assert_eq!(q.screen(), None, "overflow to infinity is hidden too");
    }
}
