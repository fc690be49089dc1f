//! Coordinate rotation (chapter 10): turning positions and velocities about a pivot.
//!
//! Forward rotation by +angle turns clockwise on the y-down screen (Flash's `rotation`
//! matrix); reverse rotation by the same angle undoes it (`globalToLocal` for a pure
//! rotation). Collision code rotates into a frame aligned with a line or the line between two
//! centres, does 1-D math there, and rotates back.

use crate::geom::Point;

/// A rotation by a fixed angle, with its sine and cosine computed once.
///
/// ```
/// use kinetica_core::{geom::Point, collision::rotation::Rotation};
/// let r = Rotation::new(30f64.to_radians());
/// let p = r.forward(Point::new(100.0, 0.0));
/// assert!((p.x - 86.60254037844388).abs() < 1e-12 && (p.y - 50.0).abs() < 1e-12);
/// let back = r.reverse(p);
/// assert!((back.x - 100.0).abs() < 1e-12 && back.y.abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    /// Sine of the angle.
    pub sin: f64,
    /// Cosine of the angle.
    pub cos: f64,
}

impl Rotation {
    /// The rotation by `angle` radians.
    pub fn new(angle: f64) -> Self {
        Rotation { sin: angle.sin(), cos: angle.cos() }
    }

    /// The rotation by the angle of the vector `(dx, dy)`, without trigonometry:
    /// `cos = dx / d`, `sin = dy / d` (the book's "trig-free" optimisation).
    ///
    /// Equal to `Rotation::new(dy.atan2(dx))` in exact arithmetic, within an ulp or so in
    /// `f64`, and several times faster. The zero vector (and a non-finite length) gives the
    /// identity, as `atan2(0, 0) = 0` does, instead of 0/0.
    ///
    /// ```
    /// use kinetica_core::collision::rotation::Rotation;
    /// let r = Rotation::from_offset(30.0, 40.0);
    /// assert_eq!((r.cos, r.sin), (0.6, 0.8));
    /// assert_eq!(Rotation::from_offset(0.0, 0.0), Rotation { sin: 0.0, cos: 1.0 });
    /// ```
    pub fn from_offset(dx: f64, dy: f64) -> Self {
        let d = (dx * dx + dy * dy).sqrt();
        if d > 0.0 && d.is_finite() {
            Rotation { sin: dy / d, cos: dx / d }
        } else {
            Rotation { sin: 0.0, cos: 1.0 }
        }
    }

    /// Forward (by +angle): `x' = cos·x − sin·y`, `y' = cos·y + sin·x`.
    #[inline]
    pub fn forward(&self, p: Point) -> Point {
        Point::new(self.cos * p.x - self.sin * p.y, self.cos * p.y + self.sin * p.x)
    }

    /// Reverse (by −angle): `x' = cos·x + sin·y`, `y' = cos·y − sin·x`.
    #[inline]
    pub fn reverse(&self, p: Point) -> Point {
        Point::new(self.cos * p.x + self.sin * p.y, self.cos * p.y - self.sin * p.x)
    }
}

/// Rotates `p` about `pivot` by `angle` radians (forward). One call per frame with a small
/// angle is the book's "advanced" rotation (Rotate2): the radius is kept without storing it.
///
/// ```
/// use kinetica_core::{geom::Point, collision::rotation::rotate_about};
/// let p = rotate_about(Point::new(375.0, 200.0), Point::new(275.0, 200.0), 0.05);
/// assert!((p.x - 374.87502603949663).abs() < 1e-9);
/// ```
pub fn rotate_about(p: Point, pivot: Point, angle: f64) -> Point {
    let r = Rotation::new(angle).forward(p - pivot);
    pivot + r
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn close(a: Point, x: f64, y: f64, eps: f64) -> bool {
        (a.x - x).abs() < eps && (a.y - y).abs() < eps
    }

    #[test]
    fn book_rotations() {
        // 5.2 Coordinate rotation
        let r90 = Rotation::new(FRAC_PI_2);
        assert!(close(r90.forward(Point::new(100.0, 50.0)), -50.0, 100.0, 1e-12));
        assert!(close(r90.reverse(Point::new(100.0, 50.0)), 50.0, -100.0, 1e-12));
        let r30 = Rotation::new(30f64.to_radians());
        assert!(close(r30.forward(Point::new(100.0, 0.0)), 86.60254037844388, 50.0, 1e-12));
        assert!(close(r30.reverse(Point::new(100.0, 0.0)), 86.60254037844388, -50.0, 1e-12));
        let p = Point::new(100.0, 50.0);
        assert!(close(r30.forward(p), 61.60254037844388, 93.30127018922192, 1e-12));
        assert!(close(r30.reverse(p), 111.60254037844388, -6.698729810778055, 1e-12));
        assert!(close(r30.reverse(r30.forward(p)), 100.0, 50.0, 1e-13));
        // pivot (200, 100), object (300, 150) → relative (100, 50)
        assert_eq!(Point::new(300.0, 150.0) - Point::new(200.0, 100.0), p);
    }

    #[test]
    fn rotate2_keeps_the_radius() {
        // 5.2 Rotate2 (vr = 0.05)
        let mut p = Point::new(100.0, 0.0);
        p = rotate_about(p, Point::ZERO, 0.05);
        assert!(close(p, 99.87502603949663, 4.997916927067833, 1e-12));
        for _ in 1..10_000 {
            p = rotate_about(p, Point::ZERO, 0.05);
        }
        assert!((p.length() - 100.0).abs() < 1e-10);
        let expect = (500.0f64).rem_euclid(2.0 * std::f64::consts::PI);
        let expect = if expect > std::f64::consts::PI {
            expect - 2.0 * std::f64::consts::PI
        } else {
            expect
        };
        assert!((p.y.atan2(p.x) - expect).abs() < 1e-9);
        assert!((expect + 2.6548245744).abs() < 1e-9);
    }

    proptest::proptest! {
        #[test]
        fn reverse_undoes_forward(x in -1e4..1e4f64, y in -1e4..1e4f64, angle in -10.0..10.0f64) {
            let r = Rotation::new(angle);
            let p = Point::new(x, y);
            let back = r.reverse(r.forward(p));
            let again = r.forward(r.reverse(p));
            let tol = 1e-12 * (1.0 + p.length());
            proptest::prop_assert!((back - p).length() < tol && (again - p).length() < tol);
            // rotation keeps lengths, and the trig-free form is the same rotation
            proptest::prop_assert!((r.forward(p).length() - p.length()).abs() < tol);
            let f = Rotation::from_offset(angle.cos() * 3.0, angle.sin() * 3.0);
            proptest::prop_assert!((f.sin - r.sin).abs() < 1e-12 && (f.cos - r.cos).abs() < 1e-12);
        }
    }

    #[test]
    fn matches_the_matrix_transform() {
        // forward rotation is Flash's rotation matrix; reverse is its inverse
        let angle = 0.7;
        let m = crate::geom::Matrix::rotation(angle);
        let p = Point::new(12.5, -40.0);
        let f = Rotation::new(angle).forward(p);
        let g = m.transform_point(p);
        assert!(close(f, g.x, g.y, 1e-12));
        let inv = m.inverse().unwrap().transform_point(p);
        assert!(close(Rotation::new(angle).reverse(p), inv.x, inv.y, 1e-12));
    }
}
