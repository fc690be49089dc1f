//! Rotation about the x, y and z axes, with exactly the book's formulas (chapter 15).
//!
//! Each turns one coordinate pair by `angle` radians and keeps the third. With y down and z
//! into the screen, a positive `rotate_z` is clockwise on screen and a positive `rotate_y`
//! swings the front of an object (−z) toward +x.

use super::Vec3;
use crate::geom::Point;

/// About the x axis: `y' = cos·y − sin·z`, `z' = cos·z + sin·y`.
pub fn rotate_x(p: Vec3, angle: f64) -> Vec3 {
    let (s, c) = angle.sin_cos();
    rotate_x_sc(p, s, c)
}

/// About the y axis: `x' = cos·x − sin·z`, `z' = cos·z + sin·x`.
pub fn rotate_y(p: Vec3, angle: f64) -> Vec3 {
    let (s, c) = angle.sin_cos();
    rotate_y_sc(p, s, c)
}

/// About the z axis: `x' = cos·x − sin·y`, `y' = cos·y + sin·x`.
pub fn rotate_z(p: Vec3, angle: f64) -> Vec3 {
    let (s, c) = angle.sin_cos();
    rotate_z_sc(p, s, c)
}

// Variants taking a precomputed sine and cosine, as the book computes them once per frame.
pub(crate) fn rotate_x_sc(p: Vec3, s: f64, c: f64) -> Vec3 {
    Vec3::new(p.x, p.y * c - p.z * s, p.z * c + p.y * s)
}

pub(crate) fn rotate_y_sc(p: Vec3, s: f64, c: f64) -> Vec3 {
    Vec3::new(p.x * c - p.z * s, p.y, p.z * c + p.x * s)
}

pub(crate) fn rotate_z_sc(p: Vec3, s: f64, c: f64) -> Vec3 {
    Vec3::new(p.x * c - p.y * s, p.y * c + p.x * s, p.z)
}

/// The demos' per-frame spin from the mouse: `(angle_x, angle_y) = ((mouse.y − vp.y)·0.001,
/// (mouse.x − vp.x)·0.001)` radians. The mouse on the vanishing point means no spin.
pub fn spin_from_mouse(mouse: Point, vanishing_point: Point) -> (f64, f64) {
    ((mouse.y - vanishing_point.y) * 0.001, (mouse.x - vanishing_point.x) * 0.001)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn near(a: Vec3, b: Vec3, tol: f64) -> bool {
        (a - b).length() < tol
    }

    #[test]
    fn quarter_turns() {
        assert!(near(
            rotate_y(Vec3::new(100.0, 0.0, 0.0), FRAC_PI_2),
            Vec3::new(0.0, 0.0, 100.0),
            1e-12
        ));
        assert!(near(
            rotate_y(Vec3::new(-100.0, -100.0, -100.0), FRAC_PI_2),
            Vec3::new(100.0, -100.0, -100.0),
            1e-12
        ));
        assert!(near(
            rotate_x(Vec3::new(0.0, 100.0, 0.0), FRAC_PI_2),
            Vec3::new(0.0, 0.0, 100.0),
            1e-12
        ));
        assert!(near(
            rotate_z(Vec3::new(100.0, 0.0, 0.0), FRAC_PI_2),
            Vec3::new(0.0, 100.0, 0.0),
            1e-12
        ));
    }

    #[test]
    fn small_y_turn_swings_the_front_right() {
        let p = rotate_y(Vec3::new(0.0, 0.0, -100.0), 0.1);
        assert!((p.x - 9.983341664682815).abs() < 1e-12);
        assert_eq!(p.y, 0.0);
        assert!((p.z + 99.50041652780259).abs() < 1e-12);
    }

    #[test]
    fn cube_corner_keeps_its_distance() {
        // |p| = 173.2050808 for cube corners.
        let mut p = Vec3::new(100.0, -100.0, 100.0);
        for i in 0..100 {
            p = rotate_z(rotate_y(rotate_x(p, 0.1 * i as f64), 0.37), -1.3);
            assert!((p.length() - 173.2050808).abs() < 1e-6);
        }
    }

    #[test]
    fn mouse_spin() {
        let vp = Point::new(275.0, 200.0);
        assert_eq!(spin_from_mouse(vp, vp), (0.0, 0.0));
        let (ax, ay) = spin_from_mouse(Point::new(375.0, 200.0), vp);
        assert_eq!(ax, 0.0);
        assert!((ay - 0.1).abs() < 1e-15);
    }

    #[test]
    fn nan_angle_gives_nan_not_panic() {
        let p = rotate_x(Vec3::new(1.0, 2.0, 3.0), f64::NAN);
        assert_eq!(p.x, 1.0);
        assert!(p.y.is_nan() && p.z.is_nan());
        assert!(near(rotate_z(Vec3::new(1.0, 0.0, 0.0), PI), Vec3::new(-1.0, 0.0, 0.0), 1e-15));
    }

    fn v() -> impl Strategy<Value = Vec3> {
        (-1e3..1e3f64, -1e3..1e3f64, -1e3..1e3f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    proptest! {
        #[test]
        fn rotations_preserve_length_and_undo(p in v(), a in -10.0..10.0f64) {
            let fs: [fn(Vec3, f64) -> Vec3; 3] = [rotate_x, rotate_y, rotate_z];
            for f in fs {
                let r = f(p, a);
                prop_assert!((r.length() - p.length()).abs() < 1e-9);
                prop_assert!(near(f(r, -a), p, 1e-9));
            }
        }
    }
}
