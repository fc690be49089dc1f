//! Point-in-shape: fills by their fill rule with exact crossings of quadratic and cubic
//! curves, strokes by distance to the centre line.

use super::bounds::{Extent, cubic_axis_extrema};
use super::path::{Contour, PathSegment, cubic_at, quad_at};
use super::style::FillRule;
use crate::geom::Point;

/// Segments per chunk of an [`ItemIndex`].
const CHUNK: usize = 32;

/// A spatial summary of one path item, kept up to date as segments arrive: the item's
/// extent and, for each run of up to [`CHUNK`] consecutive segments of one contour, their
/// joint extent, so a query skips whole runs that cannot matter and stays fast on long
/// paths.
#[derive(Debug, Clone, Default)]
pub(crate) struct ItemIndex {
    pub extent: Extent,
    chunks: Vec<Chunk>,
}

#[derive(Debug, Clone, Copy)]
struct Chunk {
    contour: usize,
    first: usize,
    len: usize,
    extent: Extent,
}

impl ItemIndex {
    /// Records segment `seg` of contour `contour`, whose drawn extent is `ext`.
    pub fn push(&mut self, contour: usize, seg: usize, ext: &Extent) {
        self.extent.union(ext);
        if let Some(last) = self.chunks.last_mut()
            && last.contour == contour
            && last.first + last.len == seg
            && last.len < CHUNK
        {
            last.len += 1;
            last.extent.union(ext);
            return;
        }
        self.chunks.push(Chunk { contour, first: seg, len: 1, extent: *ext });
    }

    /// Each chunk that passes `keep`, as (start point, segments).
    fn runs<'a>(
        &'a self,
        contours: &'a [Contour],
        keep: impl Fn(&Extent) -> bool + 'a,
    ) -> impl Iterator<Item = (Point, &'a [PathSegment])> + 'a {
        self.chunks.iter().filter(move |c| keep(&c.extent)).filter_map(move |c| {
            let contour = contours.get(c.contour)?;
            let segs = contour.segments.get(c.first..c.first + c.len)?;
            let from =
                if c.first == 0 { contour.start } else { contour.segments[c.first - 1].end() };
            Some((from, segs))
        })
    }

    /// [`fill_contains`] using the index.
    pub fn fill_contains(&self, contours: &[Contour], rule: FillRule, p: Point) -> bool {
        if !self.extent.contains(p) {
            return false;
        }
        let mut w = 0;
        // A run can only cross the ray if it spans the point's y and reaches right of it.
        let keep = |e: &Extent| p.y >= e.min_y && p.y <= e.max_y && e.max_x > p.x;
        for (mut from, segs) in self.runs(contours, keep) {
            for seg in segs {
                w += segment_winding(from, seg, p);
                from = seg.end();
            }
        }
        for c in contours {
            let end = c.end();
            if end != c.start {
                w += line_winding(end, c.start, p);
            }
        }
        match rule {
            FillRule::EvenOdd => w % 2 != 0,
            FillRule::NonZero => w != 0,
        }
    }

    /// [`stroke_contains`] using the index.
    pub fn stroke_contains(&self, contours: &[Contour], half_width: f64, p: Point) -> bool {
        if !self.extent.inflated(half_width).contains(p) {
            return false;
        }
        let keep = |e: &Extent| e.inflated(half_width).contains(p);
        self.runs(contours, keep).any(|(mut from, segs)| {
            segs.iter().any(|seg| {
                let hit = segment_within(from, seg, p, half_width);
                from = seg.end();
                hit
            })
        })
    }
}

/// Whether `p` is inside the closed contours under `rule`; each contour is closed by a
/// straight line from its end back to its start.
#[cfg(test)]
pub(crate) fn fill_contains(contours: &[Contour], rule: FillRule, p: Point) -> bool {
    let mut winding = 0i64;
    for c in contours {
        winding += contour_winding(c, p);
    }
    match rule {
        FillRule::EvenOdd => winding % 2 != 0,
        FillRule::NonZero => winding != 0,
    }
}

/// Signed count of crossings of the ray from `p` towards +x with the closed contour;
/// downward crossings (y increasing) count +1.
#[cfg(test)]
pub(crate) fn contour_winding(c: &Contour, p: Point) -> i64 {
    let mut w = 0;
    for (from, seg) in c.segments_from() {
        w += segment_winding(from, seg, p);
    }
    let end = c.end();
    if end != c.start {
        w += line_winding(end, c.start, p);
    }
    w
}

fn line_winding(a: Point, b: Point, p: Point) -> i64 {
    // Half-open in y so a ray through a shared vertex counts it once.
    let dir = if a.y <= p.y && p.y < b.y {
        1
    } else if b.y <= p.y && p.y < a.y {
        -1
    } else {
        return 0;
    };
    let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
    if x > p.x { dir } else { 0 }
}

fn segment_winding(from: Point, seg: &PathSegment, p: Point) -> i64 {
    let hull = Extent::of_hull(from, seg);
    if p.y < hull.min_y || p.y > hull.max_y || hull.max_x <= p.x {
        return 0;
    }
    let all_right = hull.min_x > p.x;
    match *seg {
        PathSegment::Line { to } => line_winding(from, to, p),
        PathSegment::Quad { ctrl, to } => {
            let den = from.y - 2.0 * ctrl.y + to.y;
            let split = if den != 0.0 {
                let t = (from.y - ctrl.y) / den;
                (t > 0.0 && t < 1.0).then_some(t)
            } else {
                None
            };
            let eval = |t: f64| quad_at(from, ctrl, to, t);
            let solve = |t0: f64, t1: f64| quad_root(from.y, ctrl.y, to.y, p.y, t0, t1);
            monotone_pieces_winding(all_right, &eval, &solve, [split, None], from, to, p)
        }
        PathSegment::Cubic { ctrl1, ctrl2, to } => {
            let q = [from, ctrl1, ctrl2, to];
            let eval = |t: f64| cubic_at(from, ctrl1, ctrl2, to, t);
            let solve = |t0: f64, t1: f64| cubic_root(q, p.y, t0, t1);
            let splits = cubic_axis_extrema(from.y, ctrl1.y, ctrl2.y, to.y);
            monotone_pieces_winding(all_right, &eval, &solve, splits, from, to, p)
        }
    }
}

/// Winding of a curve cut at its y-extrema into pieces monotone in y; on each piece the
/// crossing with the ray's line is unique, and `solve(t0, t1)` finds its parameter. With
/// `all_right` (the whole curve lies right of the point) no crossing needs solving.
fn monotone_pieces_winding(
    all_right: bool,
    eval: &dyn Fn(f64) -> Point,
    solve: &dyn Fn(f64, f64) -> f64,
    splits: [Option<f64>; 2],
    from: Point,
    to: Point,
    p: Point,
) -> i64 {
    let mut ts = [0.0, 1.0, 1.0, 1.0];
    let mut n = 1;
    let (lo, hi) = match splits {
        [Some(a), Some(b)] if b < a => (Some(b), Some(a)),
        [a, b] => (a, b),
    };
    for t in [lo, hi].into_iter().flatten() {
        ts[n] = t;
        n += 1;
    }
    ts[n] = 1.0;
    let mut w = 0;
    let mut t0 = 0.0;
    let mut a = from;
    for &t1 in &ts[1..=n] {
        let b = if t1 == 1.0 { to } else { eval(t1) };
        let dir = if a.y <= p.y && p.y < b.y {
            1
        } else if b.y <= p.y && p.y < a.y {
            -1
        } else {
            0
        };
        if dir != 0 && (all_right || eval(solve(t0, t1)).x > p.x) {
            w += dir;
        }
        t0 = t1;
        a = b;
    }
    w
}

/// The parameter in `t0..=t1` where the quadratic with y control values `y0, y1, y2`
/// reaches `y`, from the closed-form roots.
fn quad_root(y0: f64, y1: f64, y2: f64, y: f64, t0: f64, t1: f64) -> f64 {
    let a = y0 - 2.0 * y1 + y2;
    let b = 2.0 * (y1 - y0);
    let c = y0 - y;
    let scale = y0.abs().max(y1.abs()).max(y2.abs()).max(1.0);
    let t = if a.abs() <= scale * 1e-12 {
        if b == 0.0 { t0 } else { -c / b }
    } else {
        let sq = (b * b - 4.0 * a * c).max(0.0).sqrt();
        let q = -0.5 * (b + if b < 0.0 { -sq } else { sq });
        let r1 = q / a;
        let r2 = if q != 0.0 { c / q } else { r1 };
        // The root inside the piece, or the one nearest to it.
        let off = |r: f64| (t0 - r).max(r - t1).max(0.0);
        if off(r1) <= off(r2) { r1 } else { r2 }
    };
    if t.is_finite() { t.clamp(t0, t1) } else { 0.5 * (t0 + t1) }
}

/// The parameter in `t0..=t1` where the cubic (monotone in y there) reaches `y`: Newton's
/// method kept inside a shrinking bracket, bisecting whenever a step would leave it.
fn cubic_root(q: [Point; 4], y: f64, t0: f64, t1: f64) -> f64 {
    let (y0, y1, y2, y3) = (q[0].y, q[1].y, q[2].y, q[3].y);
    let at = |t: f64| {
        let mt = 1.0 - t;
        y0 * mt * mt * mt + 3.0 * y1 * mt * mt * t + 3.0 * y2 * mt * t * t + y3 * t * t * t
    };
    let slope = |t: f64| {
        let mt = 1.0 - t;
        3.0 * ((y1 - y0) * mt * mt + 2.0 * (y2 - y1) * mt * t + (y3 - y2) * t * t)
    };
    let rising = at(t1) > at(t0);
    let (mut lo, mut hi) = (t0, t1);
    let mut t = 0.5 * (lo + hi);
    for _ in 0..64 {
        let f = at(t) - y;
        if f == 0.0 {
            break;
        }
        if (f < 0.0) == rising {
            lo = t;
        } else {
            hi = t;
        }
        let d = slope(t);
        let mut next = t - f / d;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - t).abs() <= 1e-15 || hi - lo <= 1e-15 {
            t = next;
            break;
        }
        t = next;
    }
    t
}

/// Distance from `p` to the line segment `a`–`b`.
pub(crate) fn distance_to_line(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.dot(ab);
    let t = if len2 > 0.0 { ((p - a).dot(ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
    Point::distance(p, a + ab * t)
}

/// Whether the segment passes within `r` of `p`. Curves are halved until a piece is
/// either too far by its hull or flat to within `r`·1e-6, so no nearby stretch is missed.
pub(crate) fn segment_within(from: Point, seg: &PathSegment, p: Point, r: f64) -> bool {
    match *seg {
        PathSegment::Line { to } => distance_to_line(p, from, to) <= r,
        PathSegment::Quad { ctrl, to } => {
            let c = ctrl;
            // Degree elevation keeps one subdivision routine for both curve kinds.
            let c1 = from + (c - from) * (2.0 / 3.0);
            let c2 = to + (c - to) * (2.0 / 3.0);
            cubic_within([from, c1, c2, to], p, r, 0)
        }
        PathSegment::Cubic { ctrl1, ctrl2, to } => cubic_within([from, ctrl1, ctrl2, to], p, r, 0),
    }
}

fn cubic_within(q: [Point; 4], p: Point, r: f64, depth: u32) -> bool {
    let hull = Extent::of_hull(q[0], &PathSegment::Cubic { ctrl1: q[1], ctrl2: q[2], to: q[3] });
    if !hull.inflated(r).contains(p) {
        return false;
    }
    let flat = distance_to_line(q[1], q[0], q[3]).max(distance_to_line(q[2], q[0], q[3]));
    if flat <= r * 1e-6 + 1e-12 || depth >= 48 {
        // The piece lies within `flat` of its chord.
        return distance_to_line(p, q[0], q[3]) <= r + flat;
    }
    let [a, b] = split_cubic(q);
    cubic_within(a, p, r, depth + 1) || cubic_within(b, p, r, depth + 1)
}

fn split_cubic(q: [Point; 4]) -> [[Point; 4]; 2] {
    let m = |a: Point, b: Point| (a + b) * 0.5;
    let (p01, p12, p23) = (m(q[0], q[1]), m(q[1], q[2]), m(q[2], q[3]));
    let (p012, p123) = (m(p01, p12), m(p12, p23));
    let mid = m(p012, p123);
    [[q[0], p01, p012, mid], [mid, p123, p23, q[3]]]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    fn polygon(points: &[(f64, f64)]) -> Contour {
        let mut c = Contour::new(p(points[0].0, points[0].1));
        for &(x, y) in &points[1..] {
            c.segments.push(PathSegment::Line { to: p(x, y) });
        }
        c
    }

    #[test]
    fn square_inside_and_out() {
        let c = [polygon(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)])];
        assert!(fill_contains(&c, FillRule::EvenOdd, p(5.0, 5.0)));
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(15.0, 5.0)));
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(-1.0, 5.0)));
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(5.0, -0.5)));
        // Clockwise on screen (y down) counts +1, anticlockwise −1.
        assert_eq!(contour_winding(&c[0], p(5.0, 5.0)), 1);
        let ccw = polygon(&[(0.0, 0.0), (0.0, 10.0), (10.0, 10.0), (10.0, 0.0)]);
        assert_eq!(contour_winding(&ccw, p(5.0, 5.0)), -1);
    }

    #[test]
    fn pentagram_centre_even_odd_vs_non_zero() {
        // Chapter 4: the star's centre is covered twice, so even-odd leaves it empty.
        let pts: Vec<(f64, f64)> = (0..5)
            .map(|i| {
                let a = -std::f64::consts::FRAC_PI_2 + i as f64 * 4.0 * std::f64::consts::PI / 5.0;
                (100.0 * a.cos(), 100.0 * a.sin())
            })
            .collect();
        let c = [polygon(&pts)];
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(0.0, 0.0)));
        assert!(fill_contains(&c, FillRule::NonZero, p(0.0, 0.0)));
        // A point in one of the star's arms is inside under both rules.
        assert!(fill_contains(&c, FillRule::EvenOdd, p(0.0, -70.0)));
        assert!(fill_contains(&c, FillRule::NonZero, p(0.0, -70.0)));
    }

    #[test]
    fn quad_fill_is_exact_near_the_curve() {
        // Region under chapter 4's arch (100,200)–(200,0)–(300,200) closed by its chord: the arch peaks at y = 100.
        let mut c = Contour::new(p(100.0, 200.0));
        c.segments.push(PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) });
        let c = [c];
        assert!(fill_contains(&c, FillRule::EvenOdd, p(200.0, 100.0 + 1e-6)));
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(200.0, 100.0 - 1e-6)));
        // The control point is outside the drawn shape.
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(200.0, 0.0)));
        // Exactly at x where y(t) = 150: t solves 400t² - 400t + 200 = 150 → t = 0.5 ± √2/4.
        let t = 0.5 - 2f64.sqrt() / 4.0;
        let x = 100.0 + 200.0 * t;
        assert!(fill_contains(&c, FillRule::EvenOdd, p(x + 1e-7, 150.0)));
        assert!(!fill_contains(&c, FillRule::EvenOdd, p(x - 1e-7, 150.0)));
    }

    #[test]
    fn distance_rules() {
        assert_eq!(distance_to_line(p(5.0, 3.0), p(0.0, 0.0), p(10.0, 0.0)), 3.0);
        assert_eq!(distance_to_line(p(13.0, 4.0), p(0.0, 0.0), p(10.0, 0.0)), 5.0);
        assert_eq!(distance_to_line(p(3.0, 4.0), p(0.0, 0.0), p(0.0, 0.0)), 5.0);
        let s = PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) };
        assert!(segment_within(p(100.0, 200.0), &s, p(200.0, 97.0), 3.0 + 1e-9));
        assert!(!segment_within(p(100.0, 200.0), &s, p(200.0, 96.9), 3.0));
        assert!(segment_within(p(100.0, 200.0), &s, p(200.0, 103.0), 3.0 + 1e-9));
    }
}
