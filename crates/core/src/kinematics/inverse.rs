//! Inverse kinematics by following (chapter 14): pointing, dragging and reaching with one or
//! many segments, and reaching for a moving ball.

use super::Segment;
use crate::geom::Point;

/// Turns `seg` about its pivot to point at `target` (the book's `OneSegment`).
///
/// A non-finite target is ignored. A target on the pivot gives rotation 0 (`atan2(0, 0)`).
pub fn point_at(seg: &mut Segment, target: Point) {
    if !target.is_finite() {
        return;
    }
    seg.set_rotation((target.y - seg.y).atan2(target.x - seg.x).to_degrees());
}

/// Points `seg` at `target`, then moves it so that its end pin lands on `target`: the segment
/// is dragged by its end.
///
/// A non-finite target leaves the segment unchanged.
pub fn drag(seg: &mut Segment, target: Point) {
    if !target.is_finite() {
        return;
    }
    let origin = reach(seg, target);
    seg.set_position(origin);
}

/// Points `seg` at `target` and returns where its pivot would have to be for its pin to touch
/// `target`, without moving it: the next segment of a reaching chain reaches for that point.
///
/// A non-finite target leaves the segment unchanged and returns its current pivot.
pub fn reach(seg: &mut Segment, target: Point) -> Point {
    if !target.is_finite() {
        return seg.position();
    }
    point_at(seg, target);
    target - (seg.pin() - seg.position())
}

/// Moves `seg`'s pivot onto `base`'s end pin (the book's `position(segA, segB)`).
pub fn position(seg: &mut Segment, base: &Segment) {
    seg.set_position(base.pin());
}

/// Drags a chain by its head: `segments[0]`'s pin goes to `target` and every later segment's
/// pin follows the pivot of the one before it. The whole chain moves; there is no base.
///
/// An empty chain or a non-finite target is a no-op.
pub fn drag_chain(segments: &mut [Segment], target: Point) {
    if !target.is_finite() {
        return;
    }
    let mut t = target;
    for seg in segments.iter_mut() {
        drag(seg, t);
        t = seg.position();
    }
}

/// One frame of reaching: `segments[0]` is the free end and the **last** segment the fixed
/// base, as in the book's `MultiSegmentReach`. Each segment reaches for the spot the previous
/// one needs, then the chain is re-assembled outward from the base, which never moves.
///
/// Repeated every frame, the tip converges on a reachable target (slowly when it is exactly at
/// full extension) and the chain straightens toward one beyond reach. An empty chain or a
/// non-finite target is a no-op.
pub fn reach_chain(segments: &mut [Segment], target: Point) {
    if !target.is_finite() {
        return;
    }
    let mut t = target;
    for seg in segments.iter_mut() {
        t = reach(seg, t);
    }
    for i in (1..segments.len()).rev() {
        let pin = segments[i].pin();
        segments[i - 1].set_position(pin);
    }
}

/// Whether the pin `tip` is inside `ball` (strictly closer than its radius), as `PlayBall`'s
/// `checkHit` tests.
pub fn touches(tip: Point, ball: &BouncingBall) -> bool {
    Point::distance(tip, ball.position()) < ball.radius
}

/// The ball a reaching arm plays with in `PlayBall`: gravity and lossy bounces off the stage
/// edges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BouncingBall {
    /// Centre x.
    pub x: f64,
    /// Centre y.
    pub y: f64,
    /// Velocity x, px per frame.
    pub vx: f64,
    /// Velocity y, px per frame.
    pub vy: f64,
    /// Radius.
    pub radius: f64,
}

impl BouncingBall {
    /// `PlayBall`'s ball: at (0, 0), `vx = 10`, radius 40.
    pub fn play_ball() -> BouncingBall {
        BouncingBall { x: 0.0, y: 0.0, vx: 10.0, vy: 0.0, radius: 40.0 }
    }

    /// The centre.
    pub fn position(&self) -> Point {
        Point::new(self.x, self.y)
    }

    /// One frame: `vy += gravity`, move, then clamp inside `width × height` and multiply the
    /// velocity on a hit axis by `bounce` (−0.9 in the book).
    pub fn step(&mut self, gravity: f64, bounce: f64, width: f64, height: f64) {
        self.vy += gravity;
        self.x += self.vx;
        self.y += self.vy;
        let r = self.radius;
        if self.x + r > width {
            self.x = width - r;
            self.vx *= bounce;
        } else if self.x - r < 0.0 {
            self.x = r;
            self.vx *= bounce;
        }
        if self.y + r > height {
            self.y = height - r;
            self.vy *= bounce;
        } else if self.y - r < 0.0 {
            self.y = r;
            self.vy *= bounce;
        }
    }

    /// `PlayBall`'s reaction when the arm's tip touches the ball: a random sideways nudge
    /// `random01 · 2 − 1` (pass a number in [0, 1)) and an upward kick of 1. Returns whether it
    /// touched.
    pub fn kick_if_touched(&mut self, tip: Point, random01: f64) -> bool {
        if !touches(tip, self) {
            return false;
        }
        self.vx += random01 * 2.0 - 1.0;
        self.vy -= 1.0;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn near(p: Point, x: f64, y: f64, tol: f64) -> bool {
        (p.x - x).abs() < tol && (p.y - y).abs() < tol
    }

    #[test]
    fn one_segment_drag() {
        let mut s = Segment::new(100.0, 20.0);
        drag(&mut s, Point::new(300.0, 400.0));
        assert!((s.rotation() - 53.1301024).abs() < 1e-7);
        assert!(near(s.position(), 240.0, 320.0, 1e-9));
        assert!(near(s.pin(), 300.0, 400.0, 1e-12));
    }

    #[test]
    fn multi_segment_drag() {
        // 6 × Segment(50,10) at the origin, mouse (300, 200).
        let mut chain = vec![Segment::new(50.0, 10.0); 6];
        let mouse = Point::new(300.0, 200.0);
        drag_chain(&mut chain, mouse);
        let expected = [
            (258.3975, 172.2650),
            (216.7950, 144.5300),
            (175.1925, 116.7950),
            (133.5899, 89.0600),
            (91.9874, 61.3250),
            (50.3849, 33.5899),
        ];
        for (s, (x, y)) in chain.iter().zip(expected) {
            assert!((s.rotation() - 33.6900676).abs() < 1e-7);
            assert!(near(s.position(), x, y, 1e-4));
        }
        assert!(near(chain[0].pin(), mouse.x, mouse.y, 1e-9));
        for i in 1..chain.len() {
            let p = chain[i - 1].position();
            assert!(near(chain[i].pin(), p.x, p.y, 1e-9));
        }
    }

    fn reach_arm() -> [Segment; 2] {
        [Segment::new(100.0, 20.0), Segment::new(100.0, 20.0).at(275.0, 200.0)]
    }

    fn run_reach(target: Point, frames: usize) -> [Segment; 2] {
        let mut arm = reach_arm();
        for _ in 0..frames {
            reach_chain(&mut arm, target);
            let pin = arm[1].pin();
            assert!(near(arm[0].position(), pin.x, pin.y, 1e-12));
            assert_eq!(arm[1].position(), Point::new(275.0, 200.0), "the base never moves");
        }
        arm
    }

    #[test]
    fn two_segment_reach() {
        let arm = run_reach(Point::new(375.0, 250.0), 10);
        assert!(near(arm[0].pin(), 375.0, 250.0, 1e-4));
        assert!((arm[1].rotation() + 29.4471).abs() < 1e-4);
        assert!((arm[0].rotation() - 82.5772).abs() < 1e-4);

        let arm = run_reach(Point::new(575.0, 200.0), 10);
        assert!(arm[0].rotation().abs() < 1e-4 && arm[1].rotation().abs() < 1e-4);
        assert!(near(arm[0].pin(), 475.0, 200.0, 1e-4));

        let arm = run_reach(Point::new(475.0, 200.0), 1);
        assert!((arm[1].rotation() + 19.7916).abs() < 1e-4);
        assert!((arm[0].rotation() - 22.8337).abs() < 1e-4);
        let arm = run_reach(Point::new(475.0, 200.0), 200);
        assert!((arm[1].rotation() + 2.0187).abs() < 1e-4);
        assert!((arm[0].rotation() - 2.0212).abs() < 1e-4);
        assert!(near(arm[0].pin(), 474.8757, 200.0044, 1e-4));

        // The target on the base folds the arm in one frame.
        let arm = run_reach(Point::new(275.0, 200.0), 1);
        assert!(near(arm[0].pin(), 275.0, 200.0, 1e-9));
        assert!((arm[1].rotation() + 143.9726).abs() < 1e-4);
        assert!((arm[0].rotation() - 36.0274).abs() < 1e-4);
    }

    #[test]
    fn bad_targets_are_ignored() {
        let mut arm = reach_arm();
        reach_chain(&mut arm, Point::new(300.0, 260.0));
        let before = arm;
        reach_chain(&mut arm, Point::new(f64::NAN, 0.0));
        drag_chain(&mut arm, Point::new(0.0, f64::INFINITY));
        point_at(&mut arm[0], Point::new(f64::NAN, 1.0));
        assert_eq!(arm, before);
        let p = reach(&mut arm[0], Point::new(f64::NAN, 0.0));
        assert_eq!(p, arm[0].position());
        reach_chain(&mut [], Point::new(1.0, 1.0));
        drag_chain(&mut [], Point::new(1.0, 1.0));
        // Pointing at the pivot itself: atan2(0, 0) = 0.
        let mut s = Segment::new(10.0, 2.0).at(5.0, 5.0);
        s.set_rotation(40.0);
        point_at(&mut s, Point::new(5.0, 5.0));
        assert_eq!(s.rotation(), 0.0);
        // A zero-length segment dragged lands its pivot (= pin) on the target.
        let mut z = Segment::new(0.0, 0.0);
        drag(&mut z, Point::new(3.0, 4.0));
        assert_eq!(z.position(), Point::new(3.0, 4.0));
    }

    #[test]
    fn play_ball_frames() {
        // PlayBall: g 0.5, bounce −0.9, r 40, 550×400.
        let mut b = BouncingBall::play_ball();
        let expected = [
            (40.0, 40.0, -9.0, -0.45),
            (40.0, 40.05, 8.1, 0.05),
            (48.1, 40.6, 8.1, 0.55),
            (56.2, 41.65, 8.1, 1.05),
        ];
        for (x, y, vx, vy) in expected {
            b.step(0.5, -0.9, 550.0, 400.0);
            assert!(near(b.position(), x, y, 1e-9), "{b:?}");
            assert!((b.vx - vx).abs() < 1e-9 && (b.vy - vy).abs() < 1e-9, "{b:?}");
        }
        let before = b;
        assert!(!b.kick_if_touched(Point::new(1000.0, 1000.0), 0.5));
        assert_eq!(b, before);
        assert!(b.kick_if_touched(b.position(), 0.75));
        assert!(
            (b.vx - (before.vx + 0.5)).abs() < 1e-12 && (b.vy - (before.vy - 1.0)).abs() < 1e-12
        );
        // Exactly one radius away is not a touch (strict <).
        assert!(!touches(Point::new(b.x + 40.0, b.y), &b));
    }

    #[test]
    fn arm_reaches_for_the_ball() {
        // PlayBall: 6 × Segment(50,10), base at the bottom centre; the arm follows the ball and
        // the tip touches it at some point.
        let mut arm = vec![Segment::new(50.0, 10.0); 6];
        arm[5].set_position(Point::new(275.0, 400.0));
        let mut ball = BouncingBall::play_ball();
        let mut hits = 0;
        for frame in 0..600 {
            ball.step(0.5, -0.9, 550.0, 400.0);
            reach_chain(&mut arm, ball.position());
            if ball.kick_if_touched(arm[0].pin(), (frame % 10) as f64 / 10.0) {
                hits += 1;
            }
            assert_eq!(arm[5].position(), Point::new(275.0, 400.0));
        }
        assert!(hits > 0);
    }

    proptest! {
        #[test]
        fn drag_puts_the_pin_on_the_target(x in -1e4..1e4f64, y in -1e4..1e4f64, len in 0.0..500.0f64) {
            let mut s = Segment::new(len, 10.0).at(17.0, -3.0);
            drag(&mut s, Point::new(x, y));
            let p = s.pin();
            prop_assert!((p.x - x).abs() < 1e-6 && (p.y - y).abs() < 1e-6);
        }

        #[test]
        fn reach_points_a_chain_at_targets_beyond_reach(angle in -3.1..3.1f64, dist in 400.0..5000.0f64) {
            // Three segments of 100: total reach 300, base at the origin.
            let mut arm = vec![Segment::new(100.0, 10.0); 3];
            let target = Point::polar(dist, angle);
            for _ in 0..200 {
                reach_chain(&mut arm, target);
            }
            let tip = arm[0].pin();
            prop_assert!((tip.length() - 300.0).abs() < 1e-6);
            let off = tip.x * target.y - tip.y * target.x;
            prop_assert!((off / (tip.length() * target.length())).abs() < 1e-6);
        }
    }
}
