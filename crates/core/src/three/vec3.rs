//! `Vec3`: a 3D position or direction in the book's frame (x right, y down, z into the screen).

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A 3D vector. x points right, y down and z away from the viewer, as in the book.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vec3 {
    /// Right.
    pub x: f64,
    /// Down.
    pub y: f64,
    /// Into the screen.
    pub z: f64,
}

impl Vec3 {
    /// The origin.
    pub const ZERO: Vec3 = Vec3 { x: 0.0, y: 0.0, z: 0.0 };

    /// A vector from its components.
    pub const fn new(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3 { x, y, z }
    }

    /// Dot product.
    pub fn dot(self, o: Vec3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Cross product `self × o`, written out as the book's `getLightFactor` does.
    #[must_use]
    pub fn cross(self, o: Vec3) -> Vec3 {
        Vec3::new(
            self.y * o.z - self.z * o.y,
            -(self.x * o.z - self.z * o.x),
            self.x * o.y - self.y * o.x,
        )
    }

    /// Length: `sqrt(x² + y² + z²)` (a square root, "not a cube root").
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }

    /// Distance between two points.
    pub fn distance(a: Vec3, b: Vec3) -> f64 {
        (b - a).length()
    }

    /// Whether all three components are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }
}

impl Add for Vec3 {
    type Output = Vec3;
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for Vec3 {
    type Output = Vec3;
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl AddAssign for Vec3 {
    fn add_assign(&mut self, o: Vec3) {
        *self = *self + o;
    }
}

impl SubAssign for Vec3 {
    fn sub_assign(&mut self, o: Vec3) {
        *self = *self - o;
    }
}

impl Mul<f64> for Vec3 {
    type Output = Vec3;
    fn mul(self, k: f64) -> Vec3 {
        Vec3::new(self.x * k, self.y * k, self.z * k)
    }
}

impl Neg for Vec3 {
    type Output = Vec3;
    fn neg(self) -> Vec3 {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

impl From<(f64, f64, f64)> for Vec3 {
    fn from((x, y, z): (f64, f64, f64)) -> Vec3 {
        Vec3::new(x, y, z)
    }
}

impl From<glam::DVec3> for Vec3 {
    fn from(v: glam::DVec3) -> Vec3 {
        Vec3::new(v.x, v.y, v.z)
    }
}

impl From<Vec3> for glam::DVec3 {
    fn from(v: Vec3) -> glam::DVec3 {
        glam::DVec3::new(v.x, v.y, v.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_and_products() {
        // (0,0,0)–(3,4,12) = 13.
        assert_eq!(Vec3::distance(Vec3::ZERO, Vec3::new(3.0, 4.0, 12.0)), 13.0);
        let a = Vec3::new(1.0, 2.0, 3.0);
        let b = Vec3::new(-2.0, 0.5, 4.0);
        let g = glam::DVec3::from(a).cross(b.into());
        assert_eq!(Vec3::from(g), a.cross(b));
        assert_eq!(a.dot(b), 11.0);
        assert_eq!(-a + a * 2.0 - a, Vec3::ZERO);
        let mut c = a;
        c += b;
        c -= b;
        assert_eq!(c, Vec3::from((1.0, 2.0, 3.0)));
        assert!(!Vec3::new(f64::NAN, 0.0, 0.0).is_finite());
    }
}
