//! Trigonometry for animation (chapter 3): angle conversion, pointing, waves, circles, distance.
//!
//! Flash's screen has y pointing down, so a positive angle turns **clockwise** on screen and
//! `atan2(dy, dx)` of a point below its origin is +90°. Nothing here flips the axis: the book
//! deliberately keeps screen coordinates, and so do we. Math helpers take radians; only
//! [`rotation_to`] and [`normalize_degrees`] speak degrees, like a display object's `rotation`.

use crate::geom::Point;
use std::f64::consts::PI;

/// Degrees to radians, the book's `degrees * Math.PI / 180`.
///
/// ```
/// use kinetica_core::motion::trig::deg_to_rad;
/// assert_eq!(deg_to_rad(180.0), std::f64::consts::PI);
/// ```
pub fn deg_to_rad(degrees: f64) -> f64 {
    degrees * PI / 180.0
}

/// Radians to degrees, the book's `radians * 180 / Math.PI`.
///
/// ```
/// use kinetica_core::motion::trig::rad_to_deg;
/// assert!((rad_to_deg(1.0) - 57.29578).abs() < 1e-5);
/// ```
pub fn rad_to_deg(radians: f64) -> f64 {
    radians * 180.0 / PI
}

/// The angle in radians from `from` to `to`: `atan2(dy, dx)`, in (−π, π], clockwise-positive.
///
/// Coincident points give 0 (`atan2(0, 0)`), never NaN.
///
/// ```
/// use kinetica_core::{geom::Point, motion::trig::angle_to};
/// // straight below is +90° because y points down
/// let a = angle_to(Point::new(0.0, 0.0), Point::new(0.0, 10.0));
/// assert_eq!(a, std::f64::consts::FRAC_PI_2);
/// ```
pub fn angle_to(from: Point, to: Point) -> f64 {
    (to.y - from.y).atan2(to.x - from.x)
}

/// The `rotation` in degrees that points something at `from` toward `to` (RotateToMouse):
/// `atan2(dy, dx) * 180 / π`, in (−180, 180].
///
/// ```
/// use kinetica_core::{geom::Point, motion::trig::rotation_to};
/// let r = rotation_to(Point::new(275.0, 200.0), Point::new(175.0, 200.0));
/// assert_eq!(r, 180.0); // mouse to the left: point left, not away
/// ```
pub fn rotation_to(from: Point, to: Point) -> f64 {
    rad_to_deg(angle_to(from, to))
}

/// An angle in degrees brought into (−180, 180], as Flash reads back `rotation`.
///
/// Non-finite input is returned unchanged (Flash stores NaN as is).
///
/// ```
/// use kinetica_core::motion::trig::normalize_degrees;
/// assert_eq!(normalize_degrees(185.0), -175.0);
/// assert_eq!(normalize_degrees(-180.0), 180.0);
/// ```
pub fn normalize_degrees(degrees: f64) -> f64 {
    if !degrees.is_finite() {
        return degrees;
    }
    let mut d = degrees % 360.0;
    if d > 180.0 {
        d -= 360.0;
    } else if d <= -180.0 {
        d += 360.0;
    }
    d
}

/// Distance between two points, the book's `sqrt(dx*dx + dy*dy)`.
///
/// Written out rather than with `hypot` so the last bit matches the book's results.
/// It is the same either way round and never negative.
///
/// ```
/// use kinetica_core::{geom::Point, motion::trig::distance};
/// assert_eq!(distance(Point::new(50.0, 0.0), Point::new(58.0, 6.0)), 10.0);
/// ```
pub fn distance(a: Point, b: Point) -> f64 {
    distance_squared(a, b).sqrt()
}

/// Squared distance `dx*dx + dy*dy`, for comparisons that can skip the square root.
pub fn distance_squared(a: Point, b: Point) -> f64 {
    let dx = b.x - a.x;
    let dy = b.y - a.y;
    dx * dx + dy * dy
}

/// The point at `angle` radians on a circle: `(cx + cos·r, cy + sin·r)`.
///
/// Increasing the angle moves clockwise on screen (the book's summary form, cosine for x).
///
/// ```
/// use kinetica_core::{geom::Point, motion::trig::circle_point};
/// let p = circle_point(Point::new(200.0, 200.0), 50.0, 0.0);
/// assert_eq!(p, Point::new(250.0, 200.0));
/// ```
pub fn circle_point(center: Point, radius: f64, angle: f64) -> Point {
    oval_point(center, radius, radius, angle)
}

/// The point at `angle` radians on an axis-aligned oval with radii `radius_x`, `radius_y`.
pub fn oval_point(center: Point, radius_x: f64, radius_y: f64, angle: f64) -> Point {
    Point::new(center.x + angle.cos() * radius_x, center.y + angle.sin() * radius_y)
}

/// A sine oscillator: each frame gives `center + sin(angle) * range`, then `angle += speed`.
///
/// Bobbing, pulsing, waves and the "random" Lissajous motion are all this with different
/// numbers; drive two of them for x and y.
///
/// ```
/// use kinetica_core::motion::trig::Wave;
/// let mut bob = Wave::new(200.0, 50.0, 0.1);
/// assert_eq!(bob.next_value(), 200.0); // frame 1 reads angle 0
/// assert!((bob.next_value() - (200.0 + 50.0 * 0.1f64.sin())).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wave {
    /// Value at the middle of the swing.
    pub center: f64,
    /// Amplitude: the value stays within `center ± range`.
    pub range: f64,
    /// Angle added per frame, in radians.
    pub speed: f64,
    /// Current angle in radians (starts at 0).
    pub angle: f64,
}

impl Wave {
    /// A wave at angle 0.
    pub const fn new(center: f64, range: f64, speed: f64) -> Self {
        Wave { center, range, speed, angle: 0.0 }
    }

    /// The value for the current angle, without advancing.
    pub fn value(&self) -> f64 {
        self.center + self.angle.sin() * self.range
    }

    /// One frame: the value for the current angle, then the angle advances by `speed`.
    pub fn next_value(&mut self) -> f64 {
        let v = self.value();
        self.angle += self.speed;
        v
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Flash's `trace` of a Number: 15 significant digits, trailing zeros trimmed (`%.15g`).
    pub(crate) fn fmt15(v: f64) -> String {
        let sci = format!("{:.14e}", v);
        let (mant, exp) = sci.split_once('e').unwrap();
        let exp: i32 = exp.parse().unwrap();
        if (-5..15).contains(&exp) {
            let decimals = (14 - exp).max(0) as usize;
            let s = format!("{:.*}", decimals, v);
            if s.contains('.') {
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                s
            }
        } else {
            let m = mant.trim_end_matches('0').trim_end_matches('.');
            format!("{m}e{}{}", if exp < 0 { "-" } else { "+" }, exp.abs())
        }
    }

    const EPS: f64 = 1e-12;

    #[test]
    fn conversions() {
        // Chapter 3: radians and degrees.
        assert!((rad_to_deg(1.0) - 57.2958).abs() < 1e-4);
        assert_eq!(format!("{:.4}", 2.0 * PI), "6.2832");
        assert_eq!(deg_to_rad(180.0), PI);
        assert_eq!(deg_to_rad(90.0), PI / 2.0);
        assert!((rad_to_deg(1.0) - 57.29578).abs() < 1e-5);
    }

    #[test]
    fn book_trig_prints() {
        assert_eq!(fmt15(30f64.sin()), "-0.988031624092862"); // 30 read as radians: the classic bug
        assert_eq!(fmt15(deg_to_rad(30.0).sin()), "0.5");
        assert!((deg_to_rad(-30.0).sin() + 0.5).abs() < EPS);
        assert_eq!(fmt15(deg_to_rad(-30.0).cos()), "0.866025403784439");
        assert_eq!(fmt15(deg_to_rad(-30.0).tan()), "-0.577350269189626");
        assert!((rad_to_deg(0.5f64.asin()) - 30.0).abs() < EPS);
        assert_eq!(fmt15(rad_to_deg(0.865f64.acos())), "30.1172947473221");
        assert!((rad_to_deg(0.577f64.atan()) - 29.984946).abs() < 1e-5);
        assert!((rad_to_deg(0.5f64.atan()) - 26.57).abs() < 0.01);
        assert_eq!(fmt15(rad_to_deg(1f64.atan2(2.0))), "26.565051177078");
        assert_eq!(fmt15(rad_to_deg((-1f64).atan2(-2.0))), "-153.434948822922");
        assert_eq!(rad_to_deg((-1f64).atan2(-1.0)), -135.0);
    }

    #[test]
    fn atan_cannot_tell_quadrants_apart_but_atan2_can() {
        // Chapter 3: A (y=-1,x=2), B (1,2), C (1,-2), D (-1,-2)
        let q = [(-1.0, 2.0), (1.0, 2.0), (1.0, -2.0), (-1.0, -2.0)];
        let ratios: Vec<f64> = q.iter().map(|&(y, x)| y / x).collect();
        assert_eq!(ratios, vec![-0.5, 0.5, -0.5, 0.5]);
        assert_eq!(ratios[1].atan(), ratios[3].atan());
        assert_ne!(
            angle_to(Point::ZERO, Point::new(2.0, 1.0)),
            angle_to(Point::ZERO, Point::new(-2.0, -1.0))
        );
    }

    #[test]
    fn rotate_to_point() {
        let arrow = Point::new(275.0, 200.0);
        // Chapter 3: mouse to the left → 180 with atan2; the atan form would give 0 (pointing away)
        assert_eq!(rotation_to(arrow, Point::new(175.0, 200.0)), 180.0);
        assert_eq!(rad_to_deg((0.0f64 / -100.0).atan()).abs(), 0.0);
        // Chapter 3: straight below → +90
        assert_eq!(rotation_to(arrow, Point::new(275.0, 300.0)), 90.0);
        // coincident points: 0, not NaN
        assert_eq!(rotation_to(arrow, arrow), 0.0);
    }

    #[test]
    fn normalisation() {
        assert_eq!(normalize_degrees(180.0), 180.0);
        assert_eq!(normalize_degrees(-180.0), 180.0);
        assert_eq!(normalize_degrees(540.0), 180.0);
        assert_eq!(normalize_degrees(-190.0), 170.0);
        assert_eq!(normalize_degrees(5.0 * 37.0), -175.0); // RotationalVelocity frame 37
        assert!(normalize_degrees(f64::NAN).is_nan());
    }

    #[test]
    fn unit_circle_values() {
        // Chapter 3: sine over a full turn.
        let s = [0.0, PI / 2.0, PI, 3.0 * PI / 2.0, 2.0 * PI];
        let sines = [0.0, 1.0, 0.0, -1.0, 0.0];
        let cosines = [1.0, 0.0, -1.0, 0.0, 1.0];
        for i in 0..5 {
            assert!((s[i].sin() - sines[i]).abs() < EPS);
            assert!((s[i].cos() - cosines[i]).abs() < EPS);
        }
    }

    #[test]
    fn sine_loop_has_63_values_and_never_hits_one() {
        // Chapter 3: a wave oscillates around its centre.
        let mut w = Wave::new(0.0, 1.0, 0.1);
        let mut values = Vec::new();
        while w.angle < std::f64::consts::TAU {
            values.push(w.next_value());
        }
        assert_eq!(values.len(), 63);
        assert_eq!(values[0], 0.0);
        let max = values.iter().cloned().fold(f64::MIN, f64::max);
        assert!((max - 0.99957).abs() < 1e-5 && max < 1.0);
    }

    #[test]
    fn distances() {
        // Chapter 3: distance by Pythagoras, the same either way round.
        assert_eq!(distance(Point::ZERO, Point::new(3.0, 4.0)), 5.0);
        let a = Point::new(50.0, 20.0);
        let b = Point::new(58.0, 26.0);
        assert_eq!(distance(a, b), 10.0);
        assert_eq!(distance(b, a), 10.0);
        assert_eq!(distance_squared(a, b), 100.0);
    }

    #[test]
    fn waves_follow_the_book_formulas() {
        // Chapter 3: bobbing, wave1, pulse, random
        let mut bob = Wave::new(200.0, 50.0, 0.1);
        let mut wave1 = Wave::new(200.0, 50.0, 0.05);
        let mut pulse = Wave::new(1.0, 0.5, 0.1);
        let (mut rx, mut ry) = (Wave::new(200.0, 50.0, 0.07), Wave::new(200.0, 50.0, 0.11));
        for n in 1..=500 {
            let k = (n - 1) as f64;
            let y = bob.next_value();
            assert!((y - (200.0 + 50.0 * (0.1 * k).sin())).abs() < 1e-9);
            assert!((150.0..=250.0).contains(&y));
            assert!((wave1.next_value() - (200.0 + 50.0 * (0.05 * k).sin())).abs() < 1e-9);
            let s = pulse.next_value();
            assert!((0.5..=1.5).contains(&s));
            let (x, y) = (rx.next_value(), ry.next_value());
            assert!((x - (200.0 + 50.0 * (0.07 * k).sin())).abs() < 1e-9);
            assert!((150.0..=250.0).contains(&x) && (150.0..=250.0).contains(&y));
        }
    }

    #[test]
    fn circles_and_ovals() {
        let c = Point::new(200.0, 200.0);
        // Chapter 3: frame 1 at (250, 200); angle π/2 is below the centre (clockwise)
        assert_eq!(circle_point(c, 50.0, 0.0), Point::new(250.0, 200.0));
        let q = circle_point(c, 50.0, PI / 2.0);
        assert!((q.x - 200.0).abs() < EPS && (q.y - 250.0).abs() < EPS);
        for k in 0..100 {
            let p = circle_point(c, 50.0, k as f64 * 0.1);
            assert!((distance(c, p) - 50.0).abs() < 1e-9);
            // Chapter 3: every oval point lies on the ellipse.
            let o = oval_point(c, 200.0, 100.0, k as f64 * 0.1);
            let e = ((o.x - 200.0) / 200.0).powi(2) + ((o.y - 200.0) / 100.0).powi(2);
            assert!((e - 1.0).abs() < 1e-12);
        }
        assert_eq!(oval_point(c, 200.0, 100.0, 0.0), Point::new(400.0, 200.0));
    }
}
