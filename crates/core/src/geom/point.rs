//! `Point`: a 2D position or vector, as Flash's `flash.geom.Point`.

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A position or displacement in a 2D space where y points down.
///
/// Mirrors `flash.geom.Point`; arithmetic operators stand in for `add`/`subtract`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    /// Horizontal coordinate.
    pub x: f64,
    /// Vertical coordinate (down is positive).
    pub y: f64,
}

impl Point {
    /// The origin, (0, 0).
    pub const ZERO: Point = Point { x: 0.0, y: 0.0 };

    /// A point at (x, y).
    pub const fn new(x: f64, y: f64) -> Self {
        Point { x, y }
    }

    /// Distance from the origin (Flash `Point.length`).
    pub fn length(self) -> f64 {
        self.x.hypot(self.y)
    }

    /// Euclidean distance between two points (Flash `Point.distance`).
    pub fn distance(a: Point, b: Point) -> f64 {
        (b - a).length()
    }

    /// The point `f` of the way from `b` to `a`, as Flash's `Point.interpolate(a, b, f)`:
    /// `f = 1` gives `a` and `f = 0` gives `b` (note the order).
    pub fn interpolate(a: Point, b: Point, f: f64) -> Point {
        Point::new(b.x + (a.x - b.x) * f, b.y + (a.y - b.y) * f)
    }

    /// The point at `len` from the origin at `angle` radians (Flash `Point.polar`).
    pub fn polar(len: f64, angle: f64) -> Point {
        Point::new(len * angle.cos(), len * angle.sin())
    }

    /// This vector scaled to length `thickness`, as Flash's `normalize(thickness)`.
    ///
    /// The zero vector, or a non-finite one, stays unchanged: Flash leaves it as it is.
    #[must_use]
    pub fn normalize(self, thickness: f64) -> Point {
        let len = self.length();
        if len == 0.0 || !len.is_finite() {
            return self;
        }
        self * (thickness / len)
    }

    /// Adds `(dx, dy)` (Flash `Point.offset`).
    pub fn offset(&mut self, dx: f64, dy: f64) {
        self.x += dx;
        self.y += dy;
    }

    /// Dot product.
    pub fn dot(self, other: Point) -> f64 {
        self.x * other.x + self.y * other.y
    }

    /// Whether both coordinates are finite numbers.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Add for Point {
    type Output = Point;
    fn add(self, o: Point) -> Point {
        Point::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Point {
    type Output = Point;
    fn sub(self, o: Point) -> Point {
        Point::new(self.x - o.x, self.y - o.y)
    }
}

impl AddAssign for Point {
    fn add_assign(&mut self, o: Point) {
        *self = *self + o;
    }
}

impl SubAssign for Point {
    fn sub_assign(&mut self, o: Point) {
        *self = *self - o;
    }
}

impl Mul<f64> for Point {
    type Output = Point;
    fn mul(self, k: f64) -> Point {
        Point::new(self.x * k, self.y * k)
    }
}

impl Neg for Point {
    type Output = Point;
    fn neg(self) -> Point {
        Point::new(-self.x, -self.y)
    }
}

impl From<glam::DVec2> for Point {
    fn from(v: glam::DVec2) -> Self {
        Point::new(v.x, v.y)
    }
}

impl From<Point> for glam::DVec2 {
    fn from(p: Point) -> Self {
        glam::DVec2::new(p.x, p.y)
    }
}

impl From<(f64, f64)> for Point {
    fn from((x, y): (f64, f64)) -> Self {
        Point::new(x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_and_length() {
        assert_eq!(Point::new(3.0, 4.0).length(), 5.0);
        assert_eq!(Point::distance(Point::new(1.0, 1.0), Point::new(4.0, 5.0)), 5.0);
    }

    #[test]
    fn interpolate_follows_flash_argument_order() {
        let a = Point::new(10.0, 0.0);
        let b = Point::new(0.0, 20.0);
        assert_eq!(Point::interpolate(a, b, 1.0), a);
        assert_eq!(Point::interpolate(a, b, 0.0), b);
        assert_eq!(Point::interpolate(a, b, 0.5), Point::new(5.0, 10.0));
    }

    #[test]
    fn polar_is_clockwise_with_y_down() {
        let p = Point::polar(2.0, std::f64::consts::FRAC_PI_2);
        assert!(p.x.abs() < 1e-12 && (p.y - 2.0).abs() < 1e-12);
    }

    #[test]
    fn normalize_scales_and_leaves_zero_alone() {
        let n = Point::new(3.0, 4.0).normalize(10.0);
        assert!((n.x - 6.0).abs() < 1e-12 && (n.y - 8.0).abs() < 1e-12);
        assert_eq!(Point::ZERO.normalize(1.0), Point::ZERO);
        let nan = Point::new(f64::NAN, 1.0).normalize(1.0);
        assert!(nan.x.is_nan() && nan.y == 1.0);
    }

    #[test]
    fn arithmetic_and_glam() {
        let mut p = Point::new(1.0, 2.0) + Point::new(3.0, 4.0) - Point::new(1.0, 1.0);
        assert_eq!(p, Point::new(3.0, 5.0));
        p.offset(1.0, -1.0);
        assert_eq!(p * 2.0, Point::new(8.0, 8.0));
        assert_eq!(-p, Point::new(-4.0, -4.0));
        let v: glam::DVec2 = p.into();
        assert_eq!(Point::from(v), p);
    }
}
