//! The analytic two-segment solver of chapter 14 (`Cosines.as`): the law of cosines gives both
//! joint angles at once, for either elbow direction.

use super::Segment;
use crate::geom::Point;
use std::f64::consts::PI;
use std::fmt;

/// Which way the elbow bends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Elbow {
    /// The base segment turns clockwise (on a y-down screen) from the line to the target:
    /// `rotation = D + B`, the book's `Cosines.as`.
    #[default]
    Clockwise,
    /// The mirror image: `rotation = D − B`, the book's "other bend".
    CounterClockwise,
}

/// Why the two-segment solver refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum IkError {
    /// A segment length was zero, negative or not finite.
    BadLength,
    /// The base or the target had a NaN or infinite coordinate.
    NonFinite,
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::BadLength => write!(f, "segment lengths must be finite and greater than 0"),
            IkError::NonFinite => write!(f, "base and target must have finite coordinates"),
        }
    }
}

impl std::error::Error for IkError {}

/// The angle (radians) between sides `adjacent1` and `adjacent2` of a triangle whose third side
/// is `opposite`: `acos((a² + b² − c²) / 2ab)`.
///
/// The cosine is clamped to [−1, 1], so sides that cannot close a triangle give 0 (too short an
/// opposite side) or π (too long) instead of NaN. `None` when an adjacent side is zero,
/// negative or not finite, or `opposite` is negative or not finite.
pub fn triangle_angle(adjacent1: f64, adjacent2: f64, opposite: f64) -> Option<f64> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if !ok(adjacent1) || !ok(adjacent2) || !opposite.is_finite() || opposite < 0.0 {
        return None;
    }
    let cos = (adjacent1 * adjacent1 + adjacent2 * adjacent2 - opposite * opposite)
        / (2.0 * adjacent1 * adjacent2);
    Some(cos.clamp(-1.0, 1.0).acos())
}

/// A solved two-segment pose. Angles are kept raw (not normalised) so they match the book's
/// numbers; [`apply`](Self::apply) normalises them through [`Segment::set_rotation`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosinesPose {
    /// The triangle side from base to tip actually used: the target distance, limited to the
    /// arm's reach.
    pub reach: f64,
    /// B: the angle at the base between the base segment and the line to the target, radians.
    pub base_angle: f64,
    /// C: the angle at the elbow between the two segments, radians.
    pub elbow_angle: f64,
    /// D: the direction from the base to the target, radians.
    pub direction: f64,
    /// The base segment's rotation, degrees (`D ± B`).
    pub base_rotation: f64,
    /// The end segment's rotation, degrees (E: `D + B + π + C` or `D − B + π − C`); may lie
    /// outside (−180, 180], e.g. 405.
    pub end_rotation: f64,
    /// The elbow: the base segment's end pin.
    pub elbow: Point,
    /// The end segment's pin.
    pub tip: Point,
}

impl CosinesPose {
    /// Puts `base_segment` and `end_segment` in this pose: the base keeps its pivot, the end
    /// segment is pinned to the elbow. NaN angles (book mode on a bad target) leave the
    /// rotations unchanged, as Flash ignores a NaN rotation.
    pub fn apply(&self, base_segment: &mut Segment, end_segment: &mut Segment) {
        base_segment.set_rotation(self.base_rotation);
        end_segment.set_position(base_segment.pin());
        end_segment.set_rotation(self.end_rotation);
    }
}

/// Builds the pose from the triangle `(c, B, C)`.
fn pose(
    base: Point,
    a: f64,
    b: f64,
    target: Point,
    elbow: Elbow,
    triangle: (f64, f64, f64),
) -> CosinesPose {
    let (c, big_b, big_c) = triangle;
    let d = (target.y - base.y).atan2(target.x - base.x);
    let (base_rad, e) = match elbow {
        Elbow::Clockwise => (d + big_b, d + big_b + PI + big_c),
        Elbow::CounterClockwise => (d - big_b, d - big_b + PI - big_c),
    };
    let elbow_pt = base + Point::polar(a, base_rad);
    CosinesPose {
        reach: c,
        base_angle: big_b,
        elbow_angle: big_c,
        direction: d,
        base_rotation: base_rad.to_degrees(),
        end_rotation: e.to_degrees(),
        elbow: elbow_pt,
        tip: elbow_pt + Point::polar(b, e),
    }
}

/// The book's formulas verbatim: `c = min(dist, a + b)`, `B = acos((b² − a² − c²)/(−2ac))`,
/// `C = acos((c² − a² − b²)/(−2ab))`, no other guard.
///
/// `a` is the base segment's length and `b` the end segment's. Kept to reproduce the book's
/// failures: a target on the base (c = 0), or closer than `|a − b|`, gives NaN angles.
pub fn solve_two_segment_book(
    base: Point,
    a: f64,
    b: f64,
    target: Point,
    elbow: Elbow,
) -> CosinesPose {
    let c = Point::distance(base, target).min(a + b);
    let big_b = ((b * b - a * a - c * c) / (-2.0 * a * c)).acos();
    let big_c = ((c * c - a * a - b * b) / (-2.0 * a * b)).acos();
    pose(base, a, b, target, elbow, (c, big_b, big_c))
}

/// Solves the two-segment arm with its base pivot at `base` (base segment length `a`, end
/// segment length `b`) so that the tip touches `target`, bending as `elbow` says.
///
/// Guarded version of the book's solver: the distance is limited to `[|a − b|, a + b]` (and
/// kept above zero) and every cosine clamped to [−1, 1]. So a target beyond reach gives a
/// straight arm pointing at it, one too close gives the arm folded toward it, and a target on
/// the base gives a finite folded pose — never NaN.
///
/// # Errors
/// [`IkError::BadLength`] for a length that is zero, negative or not finite;
/// [`IkError::NonFinite`] for a NaN or infinite base or target.
pub fn solve_two_segment(
    base: Point,
    a: f64,
    b: f64,
    target: Point,
    elbow: Elbow,
) -> Result<CosinesPose, IkError> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if !ok(a) || !ok(b) || !(a + b).is_finite() {
        return Err(IkError::BadLength);
    }
    if !base.is_finite() || !target.is_finite() {
        return Err(IkError::NonFinite);
    }
    let dist = Point::distance(base, target);
    // A sliver above zero keeps B's denominator (2ac) non-zero when a = b.
    let lo = (a - b).abs().max((a + b) * 1e-12);
    let c = if dist.is_finite() { dist.clamp(lo, a + b) } else { a + b };
    let clamp = |v: f64| v.clamp(-1.0, 1.0);
    // The cosines are ratios of squares: scale the lengths to at most 1 first, so lengths
    // like 1e200 do not square to infinity and divide to NaN.
    let s = a.max(b);
    let (an, bn, cn) = (a / s, b / s, c / s);
    let big_b = clamp((bn * bn - an * an - cn * cn) / (-2.0 * an * cn)).acos();
    let big_c = clamp((cn * cn - an * an - bn * bn) / (-2.0 * an * bn)).acos();
    Ok(pose(base, a, b, target, elbow, (c, big_b, big_c)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::normalize_degrees;
    use proptest::prelude::*;

    const O: Point = Point::ZERO;

    #[test]
    fn huge_lengths_give_a_finite_pose() {
        for (a, b, t) in [(1e200, 1e200, 1e200), (1e200, 5e199, 3e199), (1e150, 1e-150, 1e150)] {
            let p = solve_two_segment(O, a, b, Point::new(t, t / 2.0), Elbow::Clockwise).unwrap();
            let s = format!("{p:?}");
            assert!(!s.contains("NaN"), "{a} {b}: {s}");
        }
    }

    fn near(p: Point, x: f64, y: f64, tol: f64) -> bool {
        (p.x - x).abs() < tol && (p.y - y).abs() < tol
    }

    fn deg(r: f64) -> f64 {
        r.to_degrees()
    }

    #[test]
    fn three_four_five() {
        // a = 3, b = 4, c = 5.
        let a_ang = triangle_angle(4.0, 5.0, 3.0).unwrap();
        let b_ang = triangle_angle(3.0, 5.0, 4.0).unwrap();
        let c_ang = triangle_angle(3.0, 4.0, 5.0).unwrap();
        assert!((deg(a_ang) - 36.8698976).abs() < 1e-7);
        assert!((deg(b_ang) - 53.1301024).abs() < 1e-7);
        assert!((deg(c_ang) - 90.0).abs() < 1e-9);
        // Impossible triangles clamp instead of NaN.
        assert_eq!(triangle_angle(1.0, 1.0, 5.0), Some(PI));
        assert_eq!(triangle_angle(5.0, 1.0, 0.0), Some(0.0));
        assert_eq!(triangle_angle(0.0, 1.0, 1.0), None);
        assert_eq!(triangle_angle(1.0, f64::NAN, 1.0), None);
        assert_eq!(triangle_angle(1.0, 1.0, -1.0), None);
    }

    #[test]
    fn target_100_0() {
        // B = C = 60°, D = 0.
        let p =
            solve_two_segment(O, 100.0, 100.0, Point::new(100.0, 0.0), Elbow::Clockwise).unwrap();
        assert!(
            (deg(p.base_angle) - 60.0).abs() < 1e-9 && (deg(p.elbow_angle) - 60.0).abs() < 1e-9
        );
        assert_eq!(p.direction, 0.0);
        assert!((p.base_rotation - 60.0).abs() < 1e-9);
        assert!(near(p.elbow, 50.0, 86.6025404, 1e-7));
        assert!((p.end_rotation - 300.0).abs() < 1e-9);
        assert!((normalize_degrees(p.end_rotation) + 60.0).abs() < 1e-9);
        assert!(near(p.tip, 100.0, 0.0, 1e-9));
        let q = solve_two_segment(O, 100.0, 100.0, Point::new(100.0, 0.0), Elbow::CounterClockwise)
            .unwrap();
        assert!((q.base_rotation + 60.0).abs() < 1e-9);
        assert!(near(q.elbow, 50.0, -86.6025, 1e-4));
        assert!((q.end_rotation - 60.0).abs() < 1e-9);
        assert!(near(q.tip, 100.0, 0.0, 1e-9));
    }

    #[test]
    fn target_0_141() {
        // B = 45°, C = 90°, D = 90°.
        let t = Point::new(0.0, 141.4213562);
        let p = solve_two_segment(O, 100.0, 100.0, t, Elbow::Clockwise).unwrap();
        assert!((deg(p.base_angle) - 45.0).abs() < 1e-7);
        assert!((deg(p.elbow_angle) - 90.0).abs() < 1e-7);
        assert!((deg(p.direction) - 90.0).abs() < 1e-9);
        assert!((p.base_rotation - 135.0).abs() < 1e-7);
        assert!(near(p.elbow, -70.7106781, 70.7106781, 1e-7));
        assert!((p.end_rotation - 405.0).abs() < 1e-7);
        assert!((normalize_degrees(p.end_rotation) - 45.0).abs() < 1e-7);
        assert!(near(p.tip, 0.0, 141.4213562, 1e-7));
        let q = solve_two_segment(O, 100.0, 100.0, t, Elbow::CounterClockwise).unwrap();
        assert!((q.base_rotation - 45.0).abs() < 1e-7);
        assert!(near(q.elbow, 70.7107, 70.7107, 1e-4));
        assert!((q.end_rotation - 135.0).abs() < 1e-7);
    }

    #[test]
    fn target_120_50() {
        // dist 130.
        let t = Point::new(120.0, 50.0);
        let p = solve_two_segment(O, 100.0, 100.0, t, Elbow::Clockwise).unwrap();
        assert!((p.reach - 130.0).abs() < 1e-12);
        assert!((deg(p.base_angle) - 49.4583981).abs() < 1e-7);
        assert!((deg(p.elbow_angle) - 81.0832037).abs() < 1e-7);
        assert!((deg(p.direction) - 22.6198649).abs() < 1e-7);
        assert!((p.base_rotation - 72.0782631).abs() < 1e-7);
        assert!(near(p.elbow, 30.7717612, 95.1477730, 1e-7));
        assert!((p.end_rotation - 333.1614668).abs() < 1e-7);
        assert!(near(p.tip, 120.0, 50.0, 1e-9));
        let q = solve_two_segment(O, 100.0, 100.0, t, Elbow::CounterClockwise).unwrap();
        assert!((q.base_rotation + 26.8385332).abs() < 1e-7);
        assert!((q.end_rotation - 72.0782631).abs() < 1e-7);
        assert!(near(q.elbow, 89.2282388, -45.1477730, 1e-7));
    }

    #[test]
    fn beyond_reach_is_a_straight_arm() {
        // target (300, 0).
        let p =
            solve_two_segment(O, 100.0, 100.0, Point::new(300.0, 0.0), Elbow::Clockwise).unwrap();
        assert_eq!(p.reach, 200.0);
        assert_eq!(p.base_angle, 0.0);
        assert!((deg(p.elbow_angle) - 180.0).abs() < 1e-12);
        assert_eq!(p.base_rotation, 0.0);
        assert!((p.end_rotation - 360.0).abs() < 1e-12);
        assert!(normalize_degrees(p.end_rotation).abs() < 1e-12);
        assert!(near(p.tip, 200.0, 0.0, 1e-9));
        let b = solve_two_segment_book(O, 100.0, 100.0, Point::new(300.0, 0.0), Elbow::Clockwise);
        assert!(near(b.tip, 200.0, 0.0, 1e-9));
    }

    #[test]
    fn target_on_the_base() {
        // book mode gives NaN, the guarded mode a finite folded arm.
        let book = solve_two_segment_book(O, 100.0, 100.0, O, Elbow::Clockwise);
        assert!(book.base_angle.is_nan() && book.base_rotation.is_nan() && book.tip.x.is_nan());
        for elbow in [Elbow::Clockwise, Elbow::CounterClockwise] {
            let p = solve_two_segment(O, 100.0, 100.0, O, elbow).unwrap();
            assert!(p.base_rotation.is_finite() && p.end_rotation.is_finite());
            assert!(p.tip.is_finite() && p.tip.length() < 1e-6);
        }
        // Unequal lengths closer than |a − b|: book NaN, guarded folds toward the target.
        let t = Point::new(10.0, 0.0);
        assert!(solve_two_segment_book(O, 100.0, 50.0, t, Elbow::Clockwise).base_angle.is_nan());
        let p = solve_two_segment(O, 100.0, 50.0, t, Elbow::Clockwise).unwrap();
        assert!(near(p.tip, 50.0, 0.0, 1e-9));
        // NaN book poses leave segments unchanged when applied.
        let (mut s0, mut s1) = (Segment::new(100.0, 20.0), Segment::new(100.0, 20.0));
        s0.set_rotation(12.0);
        book.apply(&mut s0, &mut s1);
        assert_eq!(s0.rotation(), 12.0);
    }

    #[test]
    fn bad_input_errors() {
        let t = Point::new(1.0, 1.0);
        for (a, b) in
            [(0.0, 1.0), (1.0, -1.0), (f64::NAN, 1.0), (1.0, f64::INFINITY), (f64::MAX, f64::MAX)]
        {
            assert_eq!(solve_two_segment(O, a, b, t, Elbow::Clockwise), Err(IkError::BadLength));
        }
        let nan = Point::new(f64::NAN, 0.0);
        assert_eq!(solve_two_segment(O, 1.0, 1.0, nan, Elbow::Clockwise), Err(IkError::NonFinite));
        assert_eq!(solve_two_segment(nan, 1.0, 1.0, t, Elbow::Clockwise), Err(IkError::NonFinite));
        assert!(IkError::BadLength.to_string().contains("greater than 0"));
        assert!(IkError::NonFinite.to_string().contains("finite"));
    }

    #[test]
    fn apply_poses_two_segments() {
        // Cosines.as: base segment at the stage centre.
        let base = Point::new(275.0, 200.0);
        let mouse = Point::new(395.0, 250.0);
        let (mut seg1, mut seg0) =
            (Segment::new(100.0, 20.0).at(275.0, 200.0), Segment::new(100.0, 20.0));
        let p = solve_two_segment(base, 100.0, 100.0, mouse, Elbow::Clockwise).unwrap();
        p.apply(&mut seg1, &mut seg0);
        assert!((seg0.rotation() - normalize_degrees(333.1614668)).abs() < 1e-7);
        assert!(near(seg0.pin(), mouse.x, mouse.y, 1e-9));
        assert!(near(seg0.position(), p.elbow.x, p.elbow.y, 1e-9));
    }

    proptest! {
        #[test]
        fn reachable_targets_are_reached(
            a in 1.0..200.0f64, b in 1.0..200.0f64, f in 0.0..1.0f64, angle in -3.2..3.2f64,
            bx in -500.0..500.0f64, by in -500.0..500.0f64,
        ) {
            // |a − b| < dist ≤ a + b.
            let lo = (a - b).abs();
            let dist = lo + (a + b - lo) * (0.001 + 0.999 * f);
            let base = Point::new(bx, by);
            let target = base + Point::polar(dist, angle);
            for elbow in [Elbow::Clockwise, Elbow::CounterClockwise] {
                let p = solve_two_segment(base, a, b, target, elbow).unwrap();
                prop_assert!(Point::distance(p.tip, target) < 1e-6, "{:?}", p);
                prop_assert!((Point::distance(base, p.elbow) - a).abs() < 1e-9);
            }
        }

        #[test]
        fn unreachable_targets_are_pointed_at(
            a in 1.0..200.0f64, b in 1.0..200.0f64, extra in 0.0..1e4f64, angle in -3.2..3.2f64,
        ) {
            let target = Point::polar(a + b + extra, angle);
            for elbow in [Elbow::Clockwise, Elbow::CounterClockwise] {
                let p = solve_two_segment(O, a, b, target, elbow).unwrap();
                let straight = Point::polar(a + b, angle);
                prop_assert!(Point::distance(p.tip, straight) < 1e-6 * (a + b));
            }
        }

        #[test]
        fn never_nan(a in 0.001..1e3f64, b in 0.001..1e3f64, x in -1e4..1e4f64, y in -1e4..1e4f64) {
            let p = solve_two_segment(O, a, b, Point::new(x, y), Elbow::Clockwise).unwrap();
            prop_assert!(p.tip.is_finite() && p.elbow.is_finite() && p.end_rotation.is_finite());
        }
    }
}
