//! Bouncing off angled surfaces (chapter 10).
//!
//! Rotate the ball's position and velocity into the line's frame, where the line is flat and
//! the bounce is the chapter 6 floor bounce, then rotate back. Two fixes from the book are
//! built in: the **edge check** (a segment only bounces balls whose centre is within its
//! x-range, so balls fall off its ends instead of rolling along an infinite line), and the
//! **under-the-line** check (bounce only if the ball was above the line last frame,
//! `y2 < vy1`, so a ball just below it is not teleported on top).

use super::rotation::Rotation;
use crate::geom::Point;
use crate::motion::trig::deg_to_rad;

/// A line a ball can bounce off: a pivot, a rotation, and optionally an x-range.
///
/// ```
/// use kinetica_core::{geom::Point, collision::angle_bounce::AngledLine};
/// // the book's AngleBounce line: (0,0)→(300,0) drawn with lineStyle(1), at (50,200), 30°
/// let line = AngledLine::segment(Point::new(50.0, 200.0), 30.0, 0.0, 300.0, 1.0);
/// let (l, r) = line.x_range.unwrap();
/// assert!((l - 49.316987).abs() < 1e-6 && (r - 310.490634).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngledLine {
    /// The line's registration point (`line.x`, `line.y`).
    pub origin: Point,
    /// Rotation in degrees, clockwise (`line.rotation`).
    pub rotation: f64,
    /// `(left, right)`: the ball's centre x must be strictly inside to bounce; `None` makes
    /// the line infinite.
    pub x_range: Option<(f64, f64)>,
}

impl AngledLine {
    /// An infinite line through `origin` at `rotation` degrees.
    pub const fn infinite(origin: Point, rotation: f64) -> Self {
        AngledLine { origin, rotation, x_range: None }
    }

    /// A segment drawn from local `(from, 0)` to `(to, 0)` with a stroke `stroke_width` wide.
    ///
    /// The x-range is what Flash's `line.getBounds(parent)` gives: the local box (the segment
    /// widened by half the stroke on every side) rotated, then boxed again. A NaN input gives
    /// a NaN range, which no ball is ever inside.
    pub fn segment(origin: Point, rotation: f64, from: f64, to: f64, stroke_width: f64) -> Self {
        let s = stroke_width.max(0.0) / 2.0;
        let (x0, x1) = (from.min(to) - s, from.max(to) + s);
        let r = Rotation::new(deg_to_rad(rotation));
        let corners =
            [Point::new(x0, -s), Point::new(x1, -s), Point::new(x1, s), Point::new(x0, s)];
        let mut left = f64::INFINITY;
        let mut right = f64::NEG_INFINITY;
        for c in corners {
            let x = origin.x + r.forward(c).x;
            left = left.min(x);
            right = right.max(x);
        }
        if !(left.is_finite() && right.is_finite()) {
            left = f64::NAN;
            right = f64::NAN;
        }
        AngledLine { origin, rotation, x_range: Some((left, right)) }
    }

    /// Bounces a ball (centre `pos`, half-height `half_height`, usually the radius) off this
    /// line, in the book's final `checkLine` form. Returns whether it bounced.
    ///
    /// Order: edge check; rotate position and velocity into the line's frame; if the ball
    /// overlaps the line (`y2 > −half_height`) and was above it last frame (`y2 < vy1`), put
    /// it on the line, multiply the perpendicular velocity by `bounce`, and rotate back. The
    /// line has no thickness, and nothing stops a fast ball tunnelling through it, as in the
    /// book.
    pub fn bounce(&self, pos: &mut Point, vel: &mut Point, half_height: f64, bounce: f64) -> bool {
        if let Some((left, right)) = self.x_range
            && !(pos.x > left && pos.x < right)
        {
            return false;
        }
        let angle = deg_to_rad(self.rotation);
        let cos = angle.cos();
        let sin = angle.sin();
        let x1 = pos.x - self.origin.x;
        let y1 = pos.y - self.origin.y;
        let mut y2 = cos * y1 - sin * x1;
        let mut vy1 = cos * vel.y - sin * vel.x;
        if !(y2 > -half_height && y2 < vy1) {
            return false;
        }
        let x2 = cos * x1 + sin * y1;
        let vx1 = cos * vel.x + sin * vel.y;
        y2 = -half_height;
        vy1 *= bounce;
        let x1 = cos * x2 - sin * y2;
        let y1 = cos * y2 + sin * x2;
        vel.x = cos * vx1 - sin * vy1;
        vel.y = cos * vy1 + sin * vx1;
        pos.x = self.origin.x + x1;
        pos.y = self.origin.y + y1;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::bounds::Bounds;

    fn close(a: f64, b: f64, eps: f64) -> bool {
        (a - b).abs() < eps
    }

    /// AngleBounce: ball r40 at (100,100), gravity 0.3, bounce −0.6; returns contact frames.
    fn run(
        line: &AngledLine,
        frames: usize,
        mut check: impl FnMut(usize, Point, Point),
    ) -> Vec<usize> {
        let (mut p, mut v) = (Point::new(100.0, 100.0), Point::ZERO);
        let mut contacts = Vec::new();
        for frame in 1..=frames {
            v.y += 0.3;
            p += v;
            if line.bounce(&mut p, &mut v, 40.0, -0.6) {
                contacts.push(frame);
            }
            check(frame, p, v);
        }
        contacts
    }

    #[test]
    fn angle_bounce_on_an_infinite_line() {
        // 5.3 AngleBounce (infinite line at (50,200), 30°)
        let line = AngledLine::infinite(Point::new(50.0, 200.0), 30.0);
        let contacts = run(&line, 200, |frame, p, v| match frame {
            22 => assert!(close(p.y, 175.9, 1e-9)),
            23 => {
                assert!(close(p.x, 100.0521815275, 1e-9) && close(p.y, 182.7096189432, 1e-9));
                assert!(close(v.x, 4.7804602289, 1e-9) && close(v.y, -1.38, 1e-9));
                let s = 30f64.to_radians().sin();
                let c = 30f64.to_radians().cos();
                assert!(close(v.x, 6.9 * 1.6 * s * c, 1e-12));
                assert!(close(v.y, 6.9 * (s * s - 0.6 * c * c), 1e-12));
            }
            50 => {
                assert!(close(p.x, 229.8260882846, 1e-8) && close(p.y, 257.6346189432, 1e-8));
                assert!(close(v.x, 7.5240287081, 1e-8) && close(v.y, 1.968, 1e-8));
            }
            65 => assert!(close(p.x, 342.8424034784, 1e-8) && close(p.y, 322.8846189432, 1e-8)),
            200 => assert!(close(p.x, 2675.27, 0.01)), // rolled off the visible end
            _ => {}
        });
        assert_eq!(contacts[..10], [23, 50, 65, 73, 77, 79, 80, 81, 82, 83]);
        assert!(contacts.contains(&200)); // rolling: touches every frame
    }

    #[test]
    fn edge_check_lets_the_ball_fall_off() {
        // 5.3 AngleBounceBounds at 30°: contacts at 23 and 50 only; stroke or not
        for stroke in [1.0, 0.0] {
            let line = AngledLine::segment(Point::new(50.0, 200.0), 30.0, 0.0, 300.0, stroke);
            assert_eq!(run(&line, 300, |_, _, _| {}), vec![23, 50]);
        }
        let (l, r) =
            AngledLine::segment(Point::new(50.0, 200.0), 30.0, 0.0, 300.0, 0.0).x_range.unwrap();
        assert!(close(l, 50.0, 1e-12) && close(r, 309.807621, 1e-6));
        let bad = AngledLine::segment(Point::new(f64::NAN, 0.0), 0.0, 0.0, 100.0, 1.0);
        let (mut p, mut v) = (Point::new(50.0, 0.0), Point::new(0.0, 5.0));
        assert!(!bad.bounce(&mut p, &mut v, 10.0, -1.0));
    }

    #[test]
    fn under_the_line() {
        // 5.4: line at (0,0), rotation 0, r 10
        let line = AngledLine::infinite(Point::ZERO, 0.0);
        let case = |y2: f64, vy1: f64| {
            let (mut p, mut v) = (Point::new(0.0, y2), Point::new(0.0, vy1));
            let hit = line.bounce(&mut p, &mut v, 10.0, -0.6);
            (hit, p.y, v.y)
        };
        assert!(!case(50.0, 2.0).0);
        let (hit, y, vy) = case(-9.0, 2.0);
        assert!(hit && y == -10.0 && close(vy, -1.2, 1e-12));
        assert!(case(-9.0, 0.5).0);
        assert!(!case(5.0, 2.0).0);
        assert!(!case(0.0, 0.0).0); // previous offset exactly 0: no bounce
    }

    #[test]
    fn multi_angle_bounce() {
        // 5.7 MultiAngleBounce: r20 at (100,100), stage 550×400, gravity 0.3, bounce −0.6
        let spec = [
            (100.0, 100.0, 30.0),
            (100.0, 230.0, 45.0),
            (250.0, 180.0, -30.0),
            (150.0, 330.0, 10.0),
            (230.0, 250.0, -30.0),
        ];
        let lines: Vec<AngledLine> = spec
            .iter()
            .map(|&(x, y, r)| AngledLine::segment(Point::new(x, y), r, -50.0, 50.0, 1.0))
            .collect();
        let ranges = [
            (56.0157, 143.9843),
            (63.9376, 136.0624),
            (206.0157, 293.9843),
            (100.1804, 199.8196),
            (186.0157, 273.9843),
        ];
        for (l, (a, b)) in lines.iter().zip(ranges) {
            let (left, right) = l.x_range.unwrap();
            assert!(close(left, a, 1e-4) && close(right, b, 1e-4));
        }
        let stage = Bounds::stage(550.0, 400.0);
        let (mut p, mut v) = (Point::new(100.0, 100.0), Point::ZERO);
        let mut first = [None; 5];
        for frame in 1..=200 {
            v.y += 0.3;
            p += v;
            stage.bounce(&mut p, &mut v, Point::new(20.0, 20.0), -0.6);
            for (i, l) in lines.iter().enumerate() {
                if l.bounce(&mut p, &mut v, 20.0, -0.6) && first[i].is_none() {
                    first[i] = Some(frame);
                }
            }
            if frame == 1 {
                assert!(close(p.x, 110.129904, 1e-6) && close(p.y, 82.754492, 1e-6));
                assert!(close(v.x, 0.207846, 1e-6) && close(v.y, -0.06, 1e-9));
            }
        }
        assert_eq!(first[0], Some(1));
        assert_eq!(first[2], Some(44));
        assert_eq!(first[1], Some(70));
        assert_eq!(first[3], Some(107));
    }
}
