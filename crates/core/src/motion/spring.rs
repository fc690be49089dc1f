//! Springing (chapter 8): acceleration proportional to distance, with friction and gravity.
//!
//! Every step here runs in the book's per-frame order, which the numbers depend on:
//! **spring acceleration(s) → add to velocity → gravity → friction → move**. Chains use each
//! link's *already updated* predecessor, and a double spring moves the first ball before the
//! second one looks at it, as the book's sequential calls do.

use super::trig::angle_to;
use crate::geom::Point;

/// A spring's constants. `stiffness` is the book's `spring` (0.1 typical), `friction` the
/// per-frame velocity multiplier (0.95; 1 means none), `gravity` an extra downward pull
/// added after the spring (5 makes Spring5 hang 50 px below its target).
///
/// ```
/// use kinetica_core::{geom::Point, motion::spring::Spring};
/// let s = Spring::new(0.1, 1.0);
/// let (mut x, mut v) = (Point::ZERO, Point::ZERO);
/// let target = Point::new(100.0, 0.0);
/// let xs: Vec<f64> = (0..5).map(|_| { s.step(&mut x, &mut v, target); x.x }).collect();
/// assert_eq!(xs[..2], [10.0, 29.0]);
/// assert!((xs[4] - 117.711).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spring {
    /// Fraction of the distance added to the velocity each frame.
    pub stiffness: f64,
    /// Velocity multiplier applied once per frame after the accelerations.
    pub friction: f64,
    /// Added to `vy` each frame after the spring acceleration, before friction.
    pub gravity: f64,
}

impl Spring {
    /// A spring without gravity.
    pub const fn new(stiffness: f64, friction: f64) -> Self {
        Spring { stiffness, friction, gravity: 0.0 }
    }

    /// The same spring with a gravity pull.
    #[must_use]
    pub const fn with_gravity(mut self, gravity: f64) -> Self {
        self.gravity = gravity;
        self
    }

    fn finish(&self, pos: &mut Point, vel: &mut Point) {
        vel.y += self.gravity;
        vel.x *= self.friction;
        vel.y *= self.friction;
        pos.x += vel.x;
        pos.y += vel.y;
    }

    fn pull(&self, pos: Point, vel: &mut Point, target: Point) {
        let ax = (target.x - pos.x) * self.stiffness;
        let ay = (target.y - pos.y) * self.stiffness;
        vel.x += ax;
        vel.y += ay;
    }

    /// One frame springing toward `target`.
    pub fn step(&self, pos: &mut Point, vel: &mut Point, target: Point) {
        self.pull(*pos, vel, target);
        self.finish(pos, vel);
    }

    /// One frame springing toward several targets at once (MultiSpring): each adds its own
    /// acceleration, then friction and movement happen once. With equal springs the rest
    /// point is the targets' centroid. No targets leaves only gravity and friction.
    pub fn step_multi(&self, pos: &mut Point, vel: &mut Point, targets: &[Point]) {
        for &t in targets {
            self.pull(*pos, vel, t);
        }
        self.finish(pos, vel);
    }

    /// One frame of an offset spring: spring toward the point `length` away from `fixed`,
    /// on the line from `fixed` through `pos` (see [`offset_target`]).
    pub fn step_offset(&self, pos: &mut Point, vel: &mut Point, fixed: Point, length: f64) {
        let t = offset_target(*pos, fixed, length);
        self.step(pos, vel, t);
    }

    /// One frame of "A springs to B" in a double spring: the target is `length` short of
    /// `other` on the line from `other` toward `pos`.
    ///
    /// Call it for A toward B, then for B toward A's *new* position, skipping a ball that is
    /// being dragged. The pair's separation settles at `length` while the pair may drift as a
    /// unit (the update is not symmetric). Without a length, two balls collapse together.
    pub fn spring_to(&self, pos: &mut Point, vel: &mut Point, other: Point, length: f64) {
        let angle = angle_to(*pos, other);
        let t = Point::new(other.x - angle.cos() * length, other.y - angle.sin() * length);
        self.step(pos, vel, t);
    }

    /// One frame of a chain: link 0 springs to `leader`, link *i* to link *i − 1*'s new position.
    ///
    /// `positions` and `velocities` are parallel slices; if their lengths differ, only the
    /// common prefix moves.
    pub fn step_chain(&self, positions: &mut [Point], velocities: &mut [Point], leader: Point) {
        let mut target = leader;
        for (p, v) in positions.iter_mut().zip(velocities.iter_mut()) {
            self.step(p, v, target);
            target = *p;
        }
    }
}

/// The offset spring's target: the point `length` from `fixed` toward `pos`.
///
/// `angle = atan2(pos − fixed)`, target `fixed + (cos, sin)·length`. When `pos == fixed` the
/// angle is `atan2(0, 0) = 0`, so the target lies to the right, never NaN.
///
/// ```
/// use kinetica_core::{geom::Point, motion::spring::offset_target};
/// let t = offset_target(Point::ZERO, Point::new(200.0, 0.0), 100.0);
/// assert!((t.x - 100.0).abs() < 1e-12);
/// ```
pub fn offset_target(pos: Point, fixed: Point, length: f64) -> Point {
    let angle = angle_to(fixed, pos);
    Point::new(fixed.x + angle.cos() * length, fixed.y + angle.sin() * length)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::trig::distance;

    fn close(a: Point, b: Point, eps: f64) -> bool {
        (a.x - b.x).abs() < eps && (a.y - b.y).abs() < eps
    }

    #[test]
    fn spring1_undamped() {
        // 5.8 Spring1: (vx, x) = (10, 10), (19, 29), (26.1, 55.1), (30.59, 85.69), (32.021, 117.711), (30.2499, 147.9609)
        let s = Spring::new(0.1, 1.0);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        let t = Point::new(100.0, 0.0);
        let book = [
            (10.0, 10.0),
            (19.0, 29.0),
            (26.1, 55.1),
            (30.59, 85.69),
            (32.021, 117.711),
            (30.2499, 147.9609),
        ];
        for (bv, bx) in book {
            s.step(&mut p, &mut v, t);
            assert!((v.x - bv).abs() < 1e-9 && (p.x - bx).abs() < 1e-9);
        }
        // it neither grows nor decays; upward crossings on frames 5, 25, 45, 64, 84, 104
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        let mut crossings = Vec::new();
        for frame in 1..=5000 {
            let before = p.x;
            s.step(&mut p, &mut v, t);
            lo = lo.min(p.x);
            hi = hi.max(p.x);
            if before < 100.0 && p.x >= 100.0 && crossings.len() < 6 {
                crossings.push(frame);
            }
        }
        assert_eq!(crossings, vec![5, 25, 45, 64, 84, 104]);
        assert!((lo + 1.274).abs() < 0.005 && (hi - 201.270).abs() < 0.005, "{lo} {hi}");
    }

    #[test]
    fn spring2_with_friction() {
        // 5.8 Spring2 (friction 0.95)
        let s = Spring::new(0.1, 0.95);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        let t = Point::new(100.0, 0.0);
        let book = [
            (9.5, 9.5),
            (17.6225, 27.1225),
            (23.664737, 50.787237),
            (27.156713, 77.943951),
            (27.894202, 105.838153),
        ];
        for (bv, bx) in book {
            s.step(&mut p, &mut v, t);
            assert!((v.x - bv).abs() < 1e-6 && (p.x - bx).abs() < 1e-6);
        }
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        let mut max: f64 = 0.0;
        let mut last_far = 0;
        for frame in 1..=1000 {
            s.step(&mut p, &mut v, t);
            max = max.max(p.x);
            if (p.x - 100.0).abs() >= 1.0 || v.x.abs() >= 1.0 {
                last_far = frame;
            }
        }
        assert!((max - 177.4678).abs() < 1e-4);
        assert_eq!(last_far + 1, 173); // from frame 173 on, |d| < 1 and |v| < 1
    }

    #[test]
    fn spring3_moves_in_a_straight_line() {
        let s = Spring::new(0.1, 0.95);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        for _ in 0..100 {
            s.step(&mut p, &mut v, Point::new(275.0, 200.0));
            assert!((p.y - 200.0 / 275.0 * p.x).abs() < 1e-9);
        }
    }

    #[test]
    fn gravity_hangs_below_the_target() {
        // 5.8 Spring5: converges to (100, 150)
        let s = Spring::new(0.1, 0.95).with_gravity(5.0);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        for _ in 0..2000 {
            s.step(&mut p, &mut v, Point::new(100.0, 100.0));
        }
        assert!(close(p, Point::new(100.0, 150.0), 1e-6));
    }

    #[test]
    fn chains_hang_link_by_link() {
        // 5.8 Chain (friction 0.8, gravity 5) and ChainArray(5)
        let s = Spring::new(0.1, 0.8).with_gravity(5.0);
        let mut pos = vec![Point::ZERO; 5];
        let mut vel = vec![Point::ZERO; 5];
        for _ in 0..3000 {
            s.step_chain(&mut pos, &mut vel, Point::new(100.0, 100.0));
        }
        for (i, p) in pos.iter().enumerate() {
            assert!(close(*p, Point::new(100.0, 150.0 + 50.0 * i as f64), 1e-6), "{i}: {p:?}");
        }
        // link 1 uses link 0's updated position in the same frame
        let mut pos = vec![Point::ZERO; 2];
        let mut vel = vec![Point::ZERO; 2];
        s.step_chain(&mut pos, &mut vel, Point::new(100.0, 0.0));
        assert!((pos[0].x - 8.0).abs() < 1e-12);
        assert!((pos[1].x - 0.64).abs() < 1e-12);
        // mismatched slices move only the common prefix
        let mut pos = vec![Point::ZERO; 3];
        let mut vel = vec![Point::ZERO; 1];
        s.step_chain(&mut pos, &mut vel, Point::new(100.0, 0.0));
        assert_eq!(pos[1], Point::ZERO);
    }

    #[test]
    fn multi_spring_settles_at_the_centroid() {
        // 5.8 MultiSpring (friction 0.8)
        let s = Spring::new(0.1, 0.8);
        let handles =
            [Point::new(100.0, 100.0), Point::new(300.0, 100.0), Point::new(200.0, 400.0)];
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        s.step_multi(&mut p, &mut v, &handles);
        assert!(close(v, Point::new(48.0, 48.0), 1e-12) && close(p, Point::new(48.0, 48.0), 1e-12));
        for _ in 0..500 {
            s.step_multi(&mut p, &mut v, &handles);
        }
        assert!(close(p, Point::new(200.0, 200.0), 1e-9));
        // no targets: only friction
        let mut v = Point::new(10.0, 0.0);
        s.step_multi(&mut p, &mut v, &[]);
        assert_eq!(v.x, 8.0);
    }

    #[test]
    fn offset_spring() {
        // 5.8 OffsetSpring (springLength 100, spring 0.1, friction 0.95)
        let s = Spring::new(0.1, 0.95);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        s.step_offset(&mut p, &mut v, Point::new(200.0, 0.0), 100.0);
        assert!((v.x - 9.5).abs() < 1e-12 && (p.x - 9.5).abs() < 1e-12);
        for _ in 0..2000 {
            s.step_offset(&mut p, &mut v, Point::new(200.0, 0.0), 100.0);
        }
        assert!(close(p, Point::new(100.0, 0.0), 1e-6));
        // overshoots through the fixed point and settles on the far side
        let mouse = Point::new(300.0, 400.0);
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        s.step_offset(&mut p, &mut v, mouse, 100.0);
        assert!(close(p, Point::new(22.8, 30.4), 1e-9));
        for _ in 0..3000 {
            s.step_offset(&mut p, &mut v, mouse, 100.0);
        }
        assert!(close(p, Point::new(360.0, 480.0), 1e-6));
        assert!((distance(p, mouse) - 100.0).abs() < 1e-6);
        // coincident: target to the right, no NaN
        assert_eq!(offset_target(mouse, mouse, 100.0), Point::new(400.0, 400.0));
    }

    #[test]
    fn double_spring_keeps_the_separation() {
        // 5.8 DoubleSpring (spring 0.1, friction 0.95, springLength 100)
        let s = Spring::new(0.1, 0.95);
        let (mut a, mut b) = (Point::new(100.0, 100.0), Point::new(200.0, 100.0));
        let (mut va, mut vb) = (Point::ZERO, Point::ZERO);
        for _ in 0..100 {
            s.spring_to(&mut a, &mut va, b, 100.0);
            s.spring_to(&mut b, &mut vb, a, 100.0);
        }
        assert!(
            close(a, Point::new(100.0, 100.0), 1e-9) && close(b, Point::new(200.0, 100.0), 1e-9)
        );

        let (mut a, mut b) = (Point::new(100.0, 100.0), Point::new(150.0, 100.0));
        let (mut va, mut vb) = (Point::ZERO, Point::ZERO);
        s.spring_to(&mut a, &mut va, b, 100.0);
        assert!((a.x - 95.25).abs() < 1e-12 && (va.x + 4.75).abs() < 1e-12);
        s.spring_to(&mut b, &mut vb, a, 100.0);
        assert!((b.x - 154.29875).abs() < 1e-12 && (vb.x - 4.29875).abs() < 1e-12);
        for frame in 2..=3000 {
            s.spring_to(&mut a, &mut va, b, 100.0);
            s.spring_to(&mut b, &mut vb, a, 100.0);
            if frame >= 2475 {
                assert!((distance(a, b) - 100.0).abs() < 0.001);
            }
        }
        assert!((a.y - 100.0).abs() < 1e-9);
    }
}
