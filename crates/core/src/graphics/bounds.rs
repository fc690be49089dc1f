//! Tight bounding boxes of segments, curves measured by their true extrema rather than
//! their control points.

use super::path::PathSegment;
use crate::geom::{Point, Rectangle};

/// A running min/max box that, unlike [`Rectangle::union`], keeps zero-area boxes: a
/// horizontal line still has bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Extent {
    pub min_x: f64,
    pub min_y: f64,
    pub max_x: f64,
    pub max_y: f64,
}

impl Default for Extent {
    fn default() -> Self {
        Extent::EMPTY
    }
}

impl Extent {
    pub const EMPTY: Extent = Extent {
        min_x: f64::INFINITY,
        min_y: f64::INFINITY,
        max_x: f64::NEG_INFINITY,
        max_y: f64::NEG_INFINITY,
    };

    pub fn is_empty(&self) -> bool {
        !(self.min_x <= self.max_x && self.min_y <= self.max_y)
    }

    pub fn add_point(&mut self, p: Point) {
        self.min_x = self.min_x.min(p.x);
        self.min_y = self.min_y.min(p.y);
        self.max_x = self.max_x.max(p.x);
        self.max_y = self.max_y.max(p.y);
    }

    pub fn union(&mut self, o: &Extent) {
        if o.is_empty() {
            return;
        }
        self.min_x = self.min_x.min(o.min_x);
        self.min_y = self.min_y.min(o.min_y);
        self.max_x = self.max_x.max(o.max_x);
        self.max_y = self.max_y.max(o.max_y);
    }

    pub fn inflated(&self, d: f64) -> Extent {
        if self.is_empty() {
            return *self;
        }
        Extent {
            min_x: self.min_x - d,
            min_y: self.min_y - d,
            max_x: self.max_x + d,
            max_y: self.max_y + d,
        }
    }

    /// Whether `p` is inside or on the edge.
    pub fn contains(&self, p: Point) -> bool {
        p.x >= self.min_x && p.x <= self.max_x && p.y >= self.min_y && p.y <= self.max_y
    }

    pub fn to_rect(self) -> Option<Rectangle> {
        if self.is_empty() {
            None
        } else {
            Some(Rectangle::from_edges(self.min_x, self.min_y, self.max_x, self.max_y))
        }
    }

    /// Adds the drawn extent of `seg` (from `from`), without `from` itself.
    pub fn add_segment(&mut self, from: Point, seg: &PathSegment) {
        self.add_point(seg.end());
        match *seg {
            PathSegment::Line { .. } => {}
            PathSegment::Quad { ctrl, to } => {
                for t in quad_extrema(from, ctrl, to).into_iter().flatten() {
                    self.add_point(seg.point_at(from, t));
                }
            }
            PathSegment::Cubic { ctrl1, ctrl2, to } => {
                for t in cubic_extrema(from, ctrl1, ctrl2, to).into_iter().flatten() {
                    self.add_point(seg.point_at(from, t));
                }
            }
        }
    }

    /// The box of the control polygon: cheap and always holds the curve.
    pub fn of_hull(from: Point, seg: &PathSegment) -> Extent {
        let mut e = Extent::EMPTY;
        e.add_point(from);
        match *seg {
            PathSegment::Line { to } => e.add_point(to),
            PathSegment::Quad { ctrl, to } => {
                e.add_point(ctrl);
                e.add_point(to);
            }
            PathSegment::Cubic { ctrl1, ctrl2, to } => {
                e.add_point(ctrl1);
                e.add_point(ctrl2);
                e.add_point(to);
            }
        }
        e
    }
}

/// Parameters in (0, 1) where a quadratic's x or y derivative vanishes.
fn quad_extrema(p0: Point, p1: Point, p2: Point) -> [Option<f64>; 2] {
    let axis = |a: f64, b: f64, c: f64| {
        let den = a - 2.0 * b + c;
        if den == 0.0 {
            return None;
        }
        let t = (a - b) / den;
        (t > 0.0 && t < 1.0).then_some(t)
    };
    [axis(p0.x, p1.x, p2.x), axis(p0.y, p1.y, p2.y)]
}

/// Parameters in (0, 1) where a cubic's x or y derivative vanishes (up to two per axis).
pub(crate) fn cubic_extrema(p0: Point, p1: Point, p2: Point, p3: Point) -> [Option<f64>; 4] {
    let [a, b] = cubic_axis_extrema(p0.x, p1.x, p2.x, p3.x);
    let [c, d] = cubic_axis_extrema(p0.y, p1.y, p2.y, p3.y);
    [a, b, c, d]
}

/// Roots in (0, 1) of the derivative of a 1D cubic Bézier.
pub(crate) fn cubic_axis_extrema(p0: f64, p1: f64, p2: f64, p3: f64) -> [Option<f64>; 2] {
    // B'(t)/3 = (1-t)²·a + 2t(1-t)·b + t²·c with a, b, c the control-point differences.
    let (a, b, c) = (p1 - p0, p2 - p1, p3 - p2);
    let inside = |t: f64| (t > 0.0 && t < 1.0).then_some(t);
    let qa = a - 2.0 * b + c;
    let qb = 2.0 * (b - a);
    let qc = a;
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return [None, None];
    }
    if qa.abs() <= scale * 1e-12 {
        if qb == 0.0 {
            return [None, None];
        }
        return [inside(-qc / qb), None];
    }
    let disc = qb * qb - 4.0 * qa * qc;
    if disc < 0.0 {
        return [None, None];
    }
    // The numerically stable pair of quadratic roots.
    let sq = disc.sqrt();
    let q = -0.5 * (qb + qb.signum() * sq);
    let (r1, r2) = if q == 0.0 { (0.0, 0.0) } else { (q / qa, qc / q) };
    [inside(r1), inside(r2)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    fn close(a: Rectangle, b: Rectangle) -> bool {
        (a.x - b.x).abs() < 1e-9
            && (a.y - b.y).abs() < 1e-9
            && (a.width - b.width).abs() < 1e-9
            && (a.height - b.height).abs() < 1e-9
    }

    #[test]
    fn quad_bounds_use_the_true_peak() {
        // Chapter 4's curve (100,200)–(200,0)–(300,200) peaks at y = 100, not at its control point y = 0.
        let s = PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) };
        let b = s.bounds(p(100.0, 200.0));
        assert!(close(b, Rectangle::new(100.0, 100.0, 200.0, 100.0)), "{b:?}");
    }

    #[test]
    fn cubic_bounds_use_the_true_extrema() {
        // Symmetric S: x(t) peaks at 3·100·t(1-t)² ... sampled reference below.
        let from = p(0.0, 0.0);
        let s =
            PathSegment::Cubic { ctrl1: p(100.0, 100.0), ctrl2: p(-100.0, 100.0), to: p(0.0, 0.0) };
        let b = s.bounds(from);
        let mut e = Extent::EMPTY;
        for i in 0..=100_000 {
            e.add_point(s.point_at(from, i as f64 / 100_000.0));
        }
        let sampled = e.to_rect().unwrap();
        assert!(close(b, sampled) || (b.height - sampled.height).abs() < 1e-6, "{b:?} {sampled:?}");
        assert!((b.height - 75.0).abs() < 1e-9);
        assert!(b.width > 0.0 && b.width < 200.0);
    }

    #[test]
    fn bounds_match_sampling_on_many_cubics() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 200.0 - 100.0
        };
        for _ in 0..200 {
            let from = p(rnd(), rnd());
            let s = PathSegment::Cubic {
                ctrl1: p(rnd(), rnd()),
                ctrl2: p(rnd(), rnd()),
                to: p(rnd(), rnd()),
            };
            let mut exact = Extent::EMPTY;
            exact.add_point(from);
            exact.add_segment(from, &s);
            let mut e = Extent::EMPTY;
            for i in 0..=2000 {
                e.add_point(s.point_at(from, i as f64 / 2000.0));
            }
            // Sampling can only under-estimate, and only slightly.
            assert!(exact.min_x <= e.min_x + 1e-9 && exact.max_x >= e.max_x - 1e-9);
            assert!(exact.min_y <= e.min_y + 1e-9 && exact.max_y >= e.max_y - 1e-9);
            assert!((exact.min_x - e.min_x).abs() < 0.01 && (exact.max_y - e.max_y).abs() < 0.01);
        }
    }

    #[test]
    fn zero_area_extent_still_has_a_rect() {
        let mut e = Extent::EMPTY;
        assert!(e.to_rect().is_none());
        e.add_point(p(0.0, 5.0));
        e.add_point(p(10.0, 5.0));
        assert_eq!(e.to_rect(), Some(Rectangle::new(0.0, 5.0, 10.0, 0.0)));
        assert_eq!(e.inflated(1.0).to_rect(), Some(Rectangle::new(-1.0, 4.0, 12.0, 2.0)));
    }
}
