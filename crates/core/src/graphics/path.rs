//! The retained path model renderers read: fill paths and stroke paths made of contours of
//! line, quadratic and cubic segments, plus curve evaluation and flattening.

use super::bounds::Extent;
use super::style::{Fill, FillRule, LineStyle};
use crate::geom::{Point, Rectangle};

/// Flattening tolerance used when the one asked for is not a positive finite number.
pub const DEFAULT_TOLERANCE: f64 = 0.25;

/// Most line pieces one segment is flattened into, whatever the tolerance, so a tiny
/// tolerance cannot exhaust memory.
pub const MAX_FLATTEN_STEPS: usize = 4096;

/// One piece of a contour, starting where the previous one ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathSegment {
    /// A straight line (`line_to`).
    Line {
        /// End point.
        to: Point,
    },
    /// A quadratic Bézier (`curve_to`); it does not pass through `ctrl`.
    Quad {
        /// Control point.
        ctrl: Point,
        /// End point.
        to: Point,
    },
    /// A cubic Bézier (`cubic_curve_to`).
    Cubic {
        /// First control point.
        ctrl1: Point,
        /// Second control point.
        ctrl2: Point,
        /// End point.
        to: Point,
    },
}

impl PathSegment {
    /// Where the segment ends.
    pub fn end(&self) -> Point {
        match *self {
            PathSegment::Line { to }
            | PathSegment::Quad { to, .. }
            | PathSegment::Cubic { to, .. } => to,
        }
    }

    /// Whether every coordinate is finite.
    pub fn is_finite(&self) -> bool {
        match *self {
            PathSegment::Line { to } => to.is_finite(),
            PathSegment::Quad { ctrl, to } => ctrl.is_finite() && to.is_finite(),
            PathSegment::Cubic { ctrl1, ctrl2, to } => {
                ctrl1.is_finite() && ctrl2.is_finite() && to.is_finite()
            }
        }
    }

    /// The point at parameter `t` (0 = `from`, 1 = the end).
    pub fn point_at(&self, from: Point, t: f64) -> Point {
        match *self {
            PathSegment::Line { to } => from + (to - from) * t,
            PathSegment::Quad { ctrl, to } => quad_at(from, ctrl, to, t),
            PathSegment::Cubic { ctrl1, ctrl2, to } => cubic_at(from, ctrl1, ctrl2, to, t),
        }
    }

    /// The tight bounding box of the drawn curve, extrema included, control points excluded.
    pub fn bounds(&self, from: Point) -> Rectangle {
        let mut e = Extent::EMPTY;
        e.add_point(from);
        e.add_segment(from, self);
        e.to_rect().unwrap_or_default()
    }

    /// Appends points along the segment (not `from`, always the exact end) such that the
    /// polyline stays within `tolerance` of the curve.
    ///
    /// A tolerance that is not a positive finite number is replaced by
    /// [`DEFAULT_TOLERANCE`]; at most [`MAX_FLATTEN_STEPS`] pieces are produced.
    pub fn flatten_into(&self, from: Point, tolerance: f64, out: &mut Vec<Point>) {
        let tol = sanitize_tolerance(tolerance);
        let steps = match *self {
            PathSegment::Line { to } => {
                out.push(to);
                return;
            }
            // The chord of a piece of parameter length h strays at most |B''|·h²/8 from it.
            PathSegment::Quad { ctrl, to } => {
                let dd = (from - ctrl * 2.0 + to).length() * 2.0;
                steps_for(dd, tol)
            }
            PathSegment::Cubic { ctrl1, ctrl2, to } => {
                let d1 = (from - ctrl1 * 2.0 + ctrl2).length();
                let d2 = (ctrl1 - ctrl2 * 2.0 + to).length();
                steps_for(6.0 * d1.max(d2), tol)
            }
        };
        for i in 1..steps {
            out.push(self.point_at(from, i as f64 / steps as f64));
        }
        out.push(self.end());
    }
}

/// Pieces needed so that a curve whose second derivative is at most `dd` stays within `tol`.
fn steps_for(dd: f64, tol: f64) -> usize {
    let n = (dd / (8.0 * tol)).sqrt().ceil();
    if n.is_finite() { (n as usize).clamp(1, MAX_FLATTEN_STEPS) } else { 1 }
}

fn sanitize_tolerance(tolerance: f64) -> f64 {
    if tolerance > 0.0 && tolerance.is_finite() { tolerance } else { DEFAULT_TOLERANCE }
}

pub(crate) fn quad_at(p0: Point, p1: Point, p2: Point, t: f64) -> Point {
    let mt = 1.0 - t;
    p0 * (mt * mt) + p1 * (2.0 * mt * t) + p2 * (t * t)
}

pub(crate) fn cubic_at(p0: Point, p1: Point, p2: Point, p3: Point, t: f64) -> Point {
    let mt = 1.0 - t;
    p0 * (mt * mt * mt) + p1 * (3.0 * mt * mt * t) + p2 * (3.0 * mt * t * t) + p3 * (t * t * t)
}

/// A run of connected segments from one pen-down point (a `move_to`) to the next.
#[derive(Debug, Clone, PartialEq)]
pub struct Contour {
    /// Where the pen went down.
    pub start: Point,
    /// The segments in drawing order.
    pub segments: Vec<PathSegment>,
}

impl Contour {
    /// A contour with no segments yet.
    pub fn new(start: Point) -> Self {
        Contour { start, segments: Vec::new() }
    }

    /// Where the last segment ends (the start when there is none).
    pub fn end(&self) -> Point {
        self.segments.last().map_or(self.start, PathSegment::end)
    }

    /// Whether the contour ends exactly where it starts.
    pub fn is_closed(&self) -> bool {
        self.end() == self.start
    }

    /// Each segment with the point it starts from.
    pub fn segments_from(&self) -> impl Iterator<Item = (Point, &PathSegment)> + '_ {
        let mut from = self.start;
        self.segments.iter().map(move |s| {
            let f = from;
            from = s.end();
            (f, s)
        })
    }

    /// Tight bounds of the drawn contour (curves by their true extrema), computed afresh.
    pub fn bounds(&self) -> Rectangle {
        let mut e = Extent::EMPTY;
        e.add_point(self.start);
        for (from, s) in self.segments_from() {
            e.add_segment(from, s);
        }
        e.to_rect().unwrap_or_default()
    }

    /// The contour as a polyline within `tolerance` of it, starting at `start`; see
    /// [`PathSegment::flatten_into`].
    pub fn flatten(&self, tolerance: f64) -> Vec<Point> {
        let mut out = Vec::with_capacity(self.segments.len() + 1);
        out.push(self.start);
        for (from, s) in self.segments_from() {
            s.flatten_into(from, tolerance, &mut out);
        }
        out
    }
}

/// A filled area: closed contours and how to paint them.
///
/// Every contour counts as closed for filling, whether or not it returns to its start.
#[derive(Debug, Clone, PartialEq)]
pub struct FillPath {
    /// The paint.
    pub fill: Fill,
    /// Which points are inside.
    pub rule: FillRule,
    /// The outlines.
    pub contours: Vec<Contour>,
}

/// Stroked lines: contours drawn with one line style.
#[derive(Debug, Clone, PartialEq)]
pub struct StrokePath {
    /// Thickness, caps, joins and the solid colour given to `line_style`.
    pub style: LineStyle,
    /// The paint: the style's solid colour, or the gradient of `line_gradient_style`.
    pub paint: Fill,
    /// The lines; a contour is joined end to start only where it returns exactly to its
    /// start.
    pub contours: Vec<Contour>,
}

/// One entry of a drawing, in paint order (later entries on top).
#[derive(Debug, Clone, PartialEq)]
pub enum PathItem {
    /// A filled area.
    Fill(FillPath),
    /// Stroked lines.
    Stroke(StrokePath),
}

impl PathItem {
    /// The item's contours.
    pub fn contours(&self) -> &[Contour] {
        match self {
            PathItem::Fill(f) => &f.contours,
            PathItem::Stroke(s) => &s.contours,
        }
    }

    /// Tight bounds of the item's geometry without stroke width (curves by their true
    /// extrema), computed afresh from the contours; `None` when there are none.
    pub fn geometry_bounds(&self) -> Option<Rectangle> {
        let mut e = Extent::EMPTY;
        for c in self.contours() {
            e.add_point(c.start);
            for (from, s) in c.segments_from() {
                e.add_segment(from, s);
            }
        }
        e.to_rect()
    }

    /// Every contour flattened to a polyline within `tolerance`; see
    /// [`Contour::flatten`].
    pub fn flatten(&self, tolerance: f64) -> Vec<Vec<Point>> {
        self.contours().iter().map(|c| c.flatten(tolerance)).collect()
    }

    pub(crate) fn contours_mut(&mut self) -> &mut Vec<Contour> {
        match self {
            PathItem::Fill(f) => &mut f.contours,
            PathItem::Stroke(s) => &mut s.contours,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn quad_misses_its_control_point() {
        // Chapter 4: B(0.5) of (100,200),(200,0),(300,200) is (200,100), halfway between the
        // control point and the chord midpoint (200,200).
        let s = PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) };
        let mid = s.point_at(p(100.0, 200.0), 0.5);
        assert_eq!(mid, p(200.0, 100.0));
        assert_eq!(mid, Point::interpolate(p(200.0, 0.0), p(200.0, 200.0), 0.5));
        for i in 0..=100 {
            assert_ne!(s.point_at(p(100.0, 200.0), i as f64 / 100.0), p(200.0, 0.0));
        }
    }

    #[test]
    fn cubic_ends_at_its_ends() {
        let s =
            PathSegment::Cubic { ctrl1: p(0.0, 100.0), ctrl2: p(100.0, 100.0), to: p(100.0, 0.0) };
        assert_eq!(s.point_at(p(0.0, 0.0), 0.0), p(0.0, 0.0));
        assert_eq!(s.point_at(p(0.0, 0.0), 1.0), p(100.0, 0.0));
        assert_eq!(s.point_at(p(0.0, 0.0), 0.5), p(50.0, 75.0));
    }

    #[test]
    fn flattening_stays_within_tolerance() {
        let from = p(0.0, 0.0);
        let segs = [
            PathSegment::Quad { ctrl: p(50.0, 100.0), to: p(100.0, 0.0) },
            PathSegment::Cubic {
                ctrl1: p(0.0, 200.0),
                ctrl2: p(300.0, -100.0),
                to: p(100.0, 50.0),
            },
        ];
        for s in segs {
            for tol in [1.0, 0.1, 0.01] {
                let mut pts = vec![from];
                s.flatten_into(from, tol, &mut pts);
                assert_eq!(*pts.last().unwrap(), s.end());
                // Every curve sample lies within tol of the polyline.
                for i in 0..=500 {
                    let q = s.point_at(from, i as f64 / 500.0);
                    let d = pts
                        .windows(2)
                        .map(|w| super::super::hit::distance_to_line(q, w[0], w[1]))
                        .fold(f64::INFINITY, f64::min);
                    assert!(d <= tol * 1.0001, "{d} > {tol}");
                }
                // Finer tolerance never gives fewer points.
                let mut coarse = vec![from];
                s.flatten_into(from, tol * 10.0, &mut coarse);
                assert!(coarse.len() <= pts.len());
            }
        }
    }

    #[test]
    fn flattening_bad_tolerance_is_default_and_capped() {
        let s = PathSegment::Quad { ctrl: p(50.0, 100.0), to: p(100.0, 0.0) };
        let mut a = Vec::new();
        s.flatten_into(p(0.0, 0.0), f64::NAN, &mut a);
        let mut b = Vec::new();
        s.flatten_into(p(0.0, 0.0), DEFAULT_TOLERANCE, &mut b);
        assert_eq!(a, b);
        let mut c = Vec::new();
        s.flatten_into(p(0.0, 0.0), -1.0, &mut c);
        assert_eq!(a, c);
        let mut d = Vec::new();
        s.flatten_into(p(0.0, 0.0), 1e-300, &mut d);
        assert_eq!(d.len(), MAX_FLATTEN_STEPS);
        let mut e = Vec::new();
        PathSegment::Line { to: p(3.0, 4.0) }.flatten_into(p(0.0, 0.0), 1e-9, &mut e);
        assert_eq!(e, vec![p(3.0, 4.0)]);
    }

    #[test]
    fn contour_flatten_and_closure() {
        let mut c = Contour::new(p(0.0, 0.0));
        assert!(c.is_closed());
        c.segments.push(PathSegment::Line { to: p(10.0, 0.0) });
        c.segments.push(PathSegment::Line { to: p(10.0, 10.0) });
        assert!(!c.is_closed());
        assert_eq!(c.end(), p(10.0, 10.0));
        c.segments.push(PathSegment::Line { to: p(0.0, 0.0) });
        assert!(c.is_closed());
        assert_eq!(c.flatten(0.1), vec![p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 0.0)]);
    }
}
