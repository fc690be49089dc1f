//! Friction (chapter 6): slowing a velocity down without ever reversing it.

use crate::geom::Point;

/// Friction the correct way: subtract `friction` from the **speed**, keep the direction.
///
/// `speed = |v|; angle = atan2(vy, vx); speed = max(speed − friction, 0)`, then the velocity is
/// rebuilt from angle and speed. Subtracting from vx and vy separately would stop one axis
/// first and make the object slide along the other; this does not. Once the speed is at or
/// below `friction` the velocity becomes exactly zero. A NaN `friction` also stops it (the
/// book's `speed > friction` test fails); a negative one speeds it up, as the formula says.
///
/// ```
/// use kinetica_core::{geom::Point, motion::friction::subtract_friction};
/// let mut v = Point::new(3.0, 4.0);
/// subtract_friction(&mut v, 1.0);
/// assert!((v.x - 2.4).abs() < 1e-12 && (v.y - 3.2).abs() < 1e-12);
/// ```
pub fn subtract_friction(vel: &mut Point, friction: f64) {
    let mut speed = (vel.x * vel.x + vel.y * vel.y).sqrt();
    let angle = vel.y.atan2(vel.x);
    if speed > friction {
        speed -= friction;
    } else {
        speed = 0.0;
    }
    vel.x = angle.cos() * speed;
    vel.y = angle.sin() * speed;
}

/// Friction the easy way (the book's recommendation): `v *= factor`, e.g. 0.9 or 0.97.
///
/// With `0 ≤ factor < 1` the velocity decays geometrically toward zero on both axes at the
/// same rate and never changes sign. Works on any velocity, rotation included (`vr *= f`).
///
/// ```
/// use kinetica_core::{geom::Point, motion::friction::damp};
/// let mut v = Point::new(5.0, 0.0);
/// damp(&mut v, 0.9);
/// assert_eq!(v.x, 4.5);
/// ```
pub fn damp(vel: &mut Point, factor: f64) {
    vel.x *= factor;
    vel.y *= factor;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subtractive_friction_follows_friction1() {
        // 5.4 Friction1 (0.1), v0 = (3, 4)
        let (mut p, mut v) = (Point::ZERO, Point::new(3.0, 4.0));
        subtract_friction(&mut v, 0.1);
        p += v;
        assert!((v.x - 2.94).abs() < 1e-12 && (v.y - 3.92).abs() < 1e-12);
        let mut stopped_at = None;
        for frame in 2..=200 {
            subtract_friction(&mut v, 0.1);
            p += v;
            assert!(v.x >= 0.0 && v.y >= 0.0, "never reverses");
            if v == Point::ZERO && stopped_at.is_none() {
                stopped_at = Some(frame);
            }
        }
        assert_eq!(stopped_at, Some(51));
        assert!((p.x - 73.5).abs() < 1e-9 && (p.y - 98.0).abs() < 1e-9);
        // the direction never changes
        let mut v = Point::new(3.0, 4.0);
        for _ in 0..30 {
            subtract_friction(&mut v, 0.1);
            assert!((v.y / v.x - 4.0 / 3.0).abs() < 1e-12);
        }
    }

    #[test]
    fn appendix_spot_checks() {
        // 5.12: friction 6 on (3, 4) stops dead
        let mut v = Point::new(3.0, 4.0);
        subtract_friction(&mut v, 6.0);
        assert_eq!(v, Point::ZERO);
        let mut v = Point::new(3.0, 4.0);
        subtract_friction(&mut v, f64::NAN);
        assert_eq!(v, Point::ZERO);
    }

    #[test]
    fn multiplicative_friction_follows_friction2() {
        // 5.4 Friction2 (0.9), vx0 = 5: displacement 45·(1 − 0.9^n), limit 45
        let (mut x, mut v) = (0.0, Point::new(5.0, 0.0));
        for n in 1..=200 {
            damp(&mut v, 0.9);
            x += v.x;
            assert!(v.x > 0.0);
            assert!((x - 45.0 * (1.0 - 0.9f64.powi(n))).abs() < 1e-9);
        }
        assert!((x - 45.0).abs() < 1e-6);
    }
}
