//! The fixed-point edges of an anti-aliased fill, stepped exactly as tiny-skia steps them.
//!
//! tiny-skia (after Skia) turns every path segment into an edge in 26.6 fixed point at 4×
//! supersampling, then walks it one supersampled row at a time as a straight piece in 16.16
//! (`x`, `dx`); curves are cut into `2^k` straight pieces by forward differencing, each
//! piece snapped to rows by rounding. To give the same alpha for every pixel this module
//! repeats that integer arithmetic step for step: the `f32 → i32` conversion
//! (`(v · 256) as i32`), the rounding of row ends (`(y + 32) >> 6`), the slope division,
//! the choice of the piece count from a cheap distance, the halved polynomial coefficients
//! of quadratics and the up/down shifts of cubics. All of it is wrapping `i32` arithmetic,
//! as in tiny-skia's release builds. Curves that turn in y are first cut at their extrema
//! in `f32` with tiny-skia-path's own chopping functions, so the pieces are the same floats.
//!
//! `tests` in `aa.rs` pin the result against `tiny_skia::Mask::fill_path`.

use tiny_skia::{Path, Point};
use tiny_skia_path::PathVerb;
use tiny_skia_path::path_geometry::{
    chop_cubic_at2, chop_quad_at, find_unit_quad_roots, new_t_values, valid_unit_divide,
};

/// Most forward-differencing pieces per curve, as a power of two (the count is kept in a
/// signed byte by tiny-skia).
const MAX_PIECE_SHIFT: i32 = 6;

/// What an edge is made of, which decides how it moves on when its straight piece ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub(super) enum Kind {
    #[default]
    Line,
    Quad,
    Cubic,
}

/// One edge: the straight piece being walked (16.16 `x` and `dx`, supersampled rows
/// `first_y..=last_y`) and, for curves, the forward-difference state of what is left.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Edge {
    pub x: i32,
    pub dx: i32,
    pub first_y: i32,
    pub last_y: i32,
    pub winding: i32,
    pub kind: Kind,
    /// Pieces left: counts down to 0 for quadratics, up to 0 from below for cubics (the
    /// sign is tiny-skia's; only "more to come" matters here).
    count: i32,
    /// Shift applied to the first differences (quadratics: `shift - 1`; cubics: `shift`).
    shift: u32,
    /// Cubics: the extra down-shift of their first differences.
    dshift: u32,
    px: i32,
    py: i32,
    d1x: i32,
    d1y: i32,
    d2x: i32,
    d2y: i32,
    d3x: i32,
    d3y: i32,
    end_x: i32,
    end_y: i32,
}

#[inline]
fn shl(v: i32, s: i32) -> i32 {
    ((v as u32).wrapping_shl(s as u32)) as i32
}

/// 26.6 → nearest whole (supersampled) row.
#[inline]
fn round6(v: i32) -> i32 {
    v.wrapping_add(32) >> 6
}

/// 26.6 ÷ 26.6 → 16.16, as tiny-skia divides a slope.
#[inline]
fn div6(a: i32, b: i32) -> i32 {
    if i16::try_from(a).is_ok() {
        shl(a, 16).wrapping_div(b)
    } else {
        let v = ((a as i64 as u64) << 16) as i64 / i64::from(b);
        v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
    }
}

/// 16.16 product.
#[inline]
fn mul16(a: i32, b: i32) -> i32 {
    ((i64::from(a) * i64::from(b)) >> 16) as i32
}

/// The 26.6 supersampled value of a device coordinate.
#[inline]
pub(super) fn dot6(v: f32) -> i32 {
    (v * 256.0) as i32
}

impl Edge {
    /// A list end: the head sorts before every edge, the tail's row is never reached.
    pub(super) fn sentinel(x: i32, first_y: i32) -> Edge {
        Edge { x, first_y, ..Edge::default() }
    }

    /// Makes `(x0, y0)–(x1, y1)` (26.6, `y0 ≤ y1`) the straight piece being walked; false
    /// when it covers no row centre.
    fn set_piece(&mut self, x0: i32, y0: i32, x1: i32, y1: i32) -> bool {
        let top = round6(y0);
        let bottom = round6(y1);
        if top == bottom {
            return false;
        }
        let slope = div6(x1.wrapping_sub(x0), y1.wrapping_sub(y0));
        // From the piece's start to the centre of its first row; a start exactly half-way
        // belongs to the lower row.
        let to_centre = shl(top, 6).wrapping_add(32).wrapping_sub(y0);
        self.x = shl(x0.wrapping_add(mul16(slope, to_centre)), 10);
        self.dx = slope;
        self.first_y = top;
        self.last_y = bottom - 1;
        true
    }

    fn line(p0: Point, p1: Point) -> Option<Edge> {
        let (mut x0, mut y0, mut x1, mut y1) = (dot6(p0.x), dot6(p0.y), dot6(p1.x), dot6(p1.y));
        let mut winding = 1;
        if y0 > y1 {
            (x0, x1, y0, y1) = (x1, x0, y1, y0);
            winding = -1;
        }
        let mut e = Edge { winding, ..Edge::default() };
        e.set_piece(x0, y0, x1, y1).then_some(e)
    }

    /// A y-monotonic quadratic curve.
    fn quad(p: &[Point]) -> Option<Edge> {
        let (mut x0, mut y0) = (dot6(p[0].x), dot6(p[0].y));
        let (x1, y1) = (dot6(p[1].x), dot6(p[1].y));
        let (mut x2, mut y2) = (dot6(p[2].x), dot6(p[2].y));
        let mut winding = 1;
        if y0 > y2 {
            (x0, x2, y0, y2) = (x2, x0, y2, y0);
            winding = -1;
        }
        if round6(y0) == round6(y2) {
            return None;
        }
        let dx = shl(x1, 1).wrapping_sub(x0).wrapping_sub(x2) >> 2;
        let dy = shl(y1, 1).wrapping_sub(y0).wrapping_sub(y2) >> 2;
        let shift = pieces_shift(dx, dy, 2).clamp(1, MAX_PIECE_SHIFT);
        // The polynomial's coefficients are kept at half their value (tiny-skia's guard
        // against overflow), hence `shift - 1` when they are applied.
        let half = |v: i32| shl(v, 16 - 6 - 1);
        let ax = half(x0.wrapping_sub(x1).wrapping_sub(x1).wrapping_add(x2));
        let bx = shl(x1.wrapping_sub(x0), 10);
        let ay = half(y0.wrapping_sub(y1).wrapping_sub(y1).wrapping_add(y2));
        let by = shl(y1.wrapping_sub(y0), 10);
        let mut e = Edge {
            winding,
            kind: Kind::Quad,
            count: 1 << shift,
            shift: (shift - 1) as u32,
            px: shl(x0, 10),
            py: shl(y0, 10),
            d1x: bx.wrapping_add(ax >> shift),
            d1y: by.wrapping_add(ay >> shift),
            d2x: ax >> (shift - 1),
            d2y: ay >> (shift - 1),
            end_x: shl(x2, 10),
            end_y: shl(y2, 10),
            ..Edge::default()
        };
        e.next_quad_piece().then_some(e)
    }

    /// A y-monotonic cubic curve.
    fn cubic(p: &[Point]) -> Option<Edge> {
        let mut v = [0i32; 8];
        for (i, q) in p[..4].iter().enumerate() {
            v[2 * i] = dot6(q.x);
            v[2 * i + 1] = dot6(q.y);
        }
        let [mut x0, mut y0, mut x1, mut y1, mut x2, mut y2, mut x3, mut y3] = v;
        let mut winding = 1;
        if y0 > y3 {
            (x0, x3, x1, x2) = (x3, x0, x2, x1);
            (y0, y3, y1, y2) = (y3, y0, y2, y1);
            winding = -1;
        }
        if round6(y0) == round6(y3) {
            return None;
        }
        let dx = cubic_bulge(x0, x1, x2, x3);
        let dy = cubic_bulge(y0, y1, y2, y3);
        let shift = (pieces_shift(dx, dy, 2) + 1).min(MAX_PIECE_SHIFT);
        // The coefficients are scaled up as far as is safe, and the first difference
        // scaled back down by what exceeds the 16.16 budget.
        let mut up = 6;
        let mut down = shift + up - 10;
        if down < 0 {
            down = 0;
            up = 10 - shift;
        }
        let coeffs = |a: i32, b: i32, c: i32, d: i32| {
            let b1 = shl(b.wrapping_sub(a).wrapping_mul(3), up);
            let c1 = shl(a.wrapping_sub(b).wrapping_sub(b).wrapping_add(c).wrapping_mul(3), up);
            let d1 = shl(d.wrapping_add(b.wrapping_sub(c).wrapping_mul(3)).wrapping_sub(a), up);
            let first = b1.wrapping_add(c1 >> shift).wrapping_add(d1 >> (2 * shift));
            let second = c1.wrapping_mul(2).wrapping_add(d1.wrapping_mul(3) >> (shift - 1));
            let third = d1.wrapping_mul(3) >> (shift - 1);
            (first, second, third)
        };
        let (d1x, d2x, d3x) = coeffs(x0, x1, x2, x3);
        let (d1y, d2y, d3y) = coeffs(y0, y1, y2, y3);
        let mut e = Edge {
            winding,
            kind: Kind::Cubic,
            count: shl(-1, shift),
            shift: shift as u32,
            dshift: down as u32,
            px: shl(x0, 10),
            py: shl(y0, 10),
            d1x,
            d1y,
            d2x,
            d2y,
            d3x,
            d3y,
            end_x: shl(x3, 10),
            end_y: shl(y3, 10),
            ..Edge::default()
        };
        e.next_cubic_piece().then_some(e)
    }

    /// Sets the straight piece from 16.16 `(x0, y0)` to `(x1, y1)`.
    fn set_piece16(&mut self, x0: i32, y0: i32, x1: i32, y1: i32) -> bool {
        self.set_piece(x0 >> 10, y0 >> 10, x1 >> 10, y1 >> 10)
    }

    fn next_quad_piece(&mut self) -> bool {
        let (mut x, mut y) = (self.px, self.py);
        let (mut dx, mut dy) = (self.d1x, self.d1y);
        let mut count = self.count;
        let (mut nx, mut ny);
        let ok = loop {
            count -= 1;
            if count > 0 {
                nx = x.wrapping_add(dx >> self.shift);
                dx = dx.wrapping_add(self.d2x);
                ny = y.wrapping_add(dy >> self.shift);
                dy = dy.wrapping_add(self.d2y);
            } else {
                (nx, ny) = (self.end_x, self.end_y);
            }
            let ok = self.set_piece16(x, y, nx, ny);
            (x, y) = (nx, ny);
            if count == 0 || ok {
                break ok;
            }
        };
        (self.px, self.py, self.d1x, self.d1y, self.count) = (nx, ny, dx, dy, count);
        ok
    }

    fn next_cubic_piece(&mut self) -> bool {
        let (mut x, mut y) = (self.px, self.py);
        let mut count = self.count;
        let (mut nx, mut ny);
        let ok = loop {
            count += 1;
            if count < 0 {
                nx = x.wrapping_add(self.d1x >> self.dshift);
                self.d1x = self.d1x.wrapping_add(self.d2x >> self.shift);
                self.d2x = self.d2x.wrapping_add(self.d3x);
                ny = y.wrapping_add(self.d1y >> self.dshift);
                self.d1y = self.d1y.wrapping_add(self.d2y >> self.shift);
                self.d2y = self.d2y.wrapping_add(self.d3y);
            } else {
                (nx, ny) = (self.end_x, self.end_y);
            }
            // Forward differencing may step back a hair in y; the walk needs it monotonic.
            ny = ny.max(y);
            let ok = self.set_piece16(x, y, nx, ny);
            (x, y) = (nx, ny);
            if count == 0 || ok {
                break ok;
            }
        };
        (self.px, self.py, self.count) = (nx, ny, count);
        ok
    }

    /// Moves a curve on to its next straight piece once the current one is walked; false
    /// when nothing is left (lines always end).
    #[inline]
    pub(super) fn advance(&mut self) -> bool {
        match self.kind {
            Kind::Line => false,
            Kind::Quad => self.count > 0 && self.next_quad_piece(),
            Kind::Cubic => self.count < 0 && self.next_cubic_piece(),
        }
    }
}

/// How many times (as a power of two) a curve is halved for its pieces to stray under
/// about an eighth of a (supersampled) pixel, from the distance `(dx, dy)` of its bulge.
fn pieces_shift(dx: i32, dy: i32, aa_shift: i32) -> i32 {
    let (ax, ay) = (dx.wrapping_abs(), dy.wrapping_abs());
    let dist = if ax > ay { ax.wrapping_add(ay >> 1) } else { ay.wrapping_add(ax >> 1) };
    let dist = dist.wrapping_add(1 << (2 + aa_shift)) >> (3 + aa_shift);
    (32 - dist.leading_zeros() as i32) >> 1
}

/// How far a cubic's control points stray from its chord (the larger of its values at ⅓
/// and ⅔ less the chord's, with 19/512 standing in for 1/27).
fn cubic_bulge(a: i32, b: i32, c: i32, d: i32) -> i32 {
    let one = a
        .wrapping_mul(8)
        .wrapping_sub(b.wrapping_mul(15))
        .wrapping_add(c.wrapping_mul(6))
        .wrapping_add(d)
        .wrapping_mul(19)
        >> 9;
    let two = a
        .wrapping_add(b.wrapping_mul(6))
        .wrapping_sub(c.wrapping_mul(15))
        .wrapping_add(d.wrapping_mul(8))
        .wrapping_mul(19)
        >> 9;
    one.wrapping_abs().max(two.wrapping_abs())
}

/// Builds the edges of `path` (every contour closed) into `out`, in tiny-skia's order
/// before sorting; vertical lines continuing the previous vertical line are merged as
/// tiny-skia merges them.
pub(super) fn build(path: &Path, out: &mut Vec<Edge>) {
    out.clear();
    let pts = path.points();
    let mut i = 0;
    let mut start = Point::zero();
    let mut open = false;
    let mut last = Point::zero();
    for &verb in path.verbs() {
        match verb {
            PathVerb::Move => {
                if open {
                    push_line(out, last, start);
                    open = false;
                }
                start = pts[i];
                last = start;
                i += 1;
            }
            PathVerb::Close => {
                if open {
                    push_line(out, last, start);
                    open = false;
                }
            }
            PathVerb::Line => {
                push_line(out, last, pts[i]);
                last = pts[i];
                i += 1;
                open = true;
            }
            PathVerb::Quad => {
                push_quad(out, [last, pts[i], pts[i + 1]]);
                last = pts[i + 1];
                i += 2;
                open = true;
            }
            PathVerb::Cubic => {
                push_cubic(out, [last, pts[i], pts[i + 1], pts[i + 2]]);
                last = pts[i + 2];
                i += 3;
                open = true;
            }
        }
    }
    if open {
        push_line(out, last, start);
    }
}

fn push_line(out: &mut Vec<Edge>, a: Point, b: Point) {
    let Some(e) = Edge::line(a, b) else { return };
    if e.dx == 0
        && let Some(prev) = out.last_mut()
        && prev.kind == Kind::Line
    {
        match merge_vertical(&e, prev) {
            Merge::Into => return,
            Merge::Cancel => {
                out.pop();
                return;
            }
            Merge::No => {}
        }
    }
    out.push(e);
}

enum Merge {
    /// The previous edge absorbed the new one.
    Into,
    /// The two cancel out exactly.
    Cancel,
    No,
}

/// tiny-skia's merging of consecutive vertical edges on one column: same direction and
/// touching extend each other; opposite directions cancel where they overlap.
fn merge_vertical(e: &Edge, prev: &mut Edge) -> Merge {
    if prev.dx != 0 || e.x != prev.x {
        return Merge::No;
    }
    if e.winding == prev.winding {
        if e.last_y + 1 == prev.first_y {
            prev.first_y = e.first_y;
            return Merge::Into;
        }
        if e.first_y == prev.last_y + 1 {
            prev.last_y = e.last_y;
            return Merge::Into;
        }
        return Merge::No;
    }
    if e.first_y == prev.first_y {
        if e.last_y == prev.last_y {
            return Merge::Cancel;
        }
        if e.last_y < prev.last_y {
            prev.first_y = e.last_y + 1;
        } else {
            prev.first_y = prev.last_y + 1;
            prev.last_y = e.last_y;
            prev.winding = e.winding;
        }
        return Merge::Into;
    }
    if e.last_y == prev.last_y {
        if e.first_y > prev.first_y {
            prev.last_y = e.first_y - 1;
        } else {
            prev.last_y = prev.first_y - 1;
            prev.first_y = e.first_y;
            prev.winding = e.winding;
        }
        return Merge::Into;
    }
    Merge::No
}

/// tiny-skia's monotonicity test (`path_geometry::is_not_monotonic`): false only when `b`
/// lies strictly between `a` and `c`. Its inputs are differences of coordinates, so its
/// answer does not depend on where the curve is (the raster cache relies on that).
pub(crate) fn turns(a: f32, b: f32, c: f32) -> bool {
    let ab = a - b;
    let mut bc = b - c;
    if ab < 0.0 {
        bc = -bc;
    }
    ab == 0.0 || bc < 0.0
}

fn push_quad(out: &mut Vec<Edge>, src: [Point; 3]) {
    let (a, mut b, c) = (src[0].y, src[1].y, src[2].y);
    if turns(a, b, c) {
        if let Some(t) = valid_unit_divide(a - b, a - b - b + c) {
            let mut dst = [Point::zero(); 5];
            chop_quad_at(&src, t, &mut dst);
            // Both halves meet at the extremum with flat tangents.
            dst[1].y = dst[2].y;
            dst[3].y = dst[2].y;
            out.extend(Edge::quad(&dst[0..3]));
            out.extend(Edge::quad(&dst[2..5]));
            return;
        }
        // No usable split (underflow): the control point is pulled onto the nearer end.
        b = if (a - b).abs() < (b - c).abs() { a } else { c };
    }
    let p = [src[0], Point::from_xy(src[1].x, b), src[2]];
    out.extend(Edge::quad(&p));
}

fn push_cubic(out: &mut Vec<Edge>, src: [Point; 4]) {
    let (a, b, c, d) = (src[0].y, src[1].y, src[2].y, src[3].y);
    // The roots of the derivative (divided by 3) in (0, 1).
    let mut roots = new_t_values();
    let n = find_unit_quad_roots(d - a + 3.0 * (b - c), 2.0 * (a - b - b + c), b - a, &mut roots);
    let mut dst = [Point::zero(); 10];
    if n == 0 {
        dst[..4].copy_from_slice(&src);
    } else {
        let mut piece = src;
        let mut t = roots[0];
        let mut at = 0;
        for k in 0..n {
            chop_cubic_at2(&piece, t, &mut dst[at..]);
            if k == n - 1 {
                break;
            }
            at += 3;
            piece.copy_from_slice(&dst[at..at + 4]);
            // The second root, re-expressed on the remaining piece.
            match valid_unit_divide(roots[k + 1].get() - roots[k].get(), 1.0 - roots[k].get()) {
                Some(u) => t = u,
                None => {
                    dst[at + 4] = piece[3];
                    dst[at + 5] = piece[3];
                    dst[at + 6] = piece[3];
                    break;
                }
            }
        }
        // Flat tangents at each extremum.
        dst[2].y = dst[3].y;
        dst[4].y = dst[3].y;
        if n == 2 {
            dst[5].y = dst[6].y;
            dst[7].y = dst[6].y;
        }
    }
    for k in 0..=n {
        out.extend(Edge::cubic(&dst[k * 3..k * 3 + 4]));
    }
}
