//! Kinetica's own anti-aliased path fill: for every pixel, exactly the alpha that
//! tiny-skia's `fill_path` (`scan::path_aa`) computes, written as runs of coverage per pixel
//! row so that a compositor can blend just the touched pixels, and so that the coverage can
//! be computed once per frame while the bands blend their own rows of it.
//!
//! # What is reproduced
//!
//! tiny-skia fills a path inside the frame in four steps, each repeated here:
//!
//! 1. the rounded-out bounds (`floor`/`ceil` of the `f32` bounds) give the rows walked and
//!    the width of the row accumulator; paths too thin (`SCALAR_NEARLY_ZERO`) or too big for
//!    its math draw nothing;
//! 2. edges are built in 26.6 fixed point at 4× supersampling and sorted by first row,
//!    then x, with a stable sort ([`edges`](super::edges));
//! 3. the edges are walked one supersampled row at a time in a doubly linked list kept
//!    sorted by x, with the same insertion and re-sorting moves (the order of edges with
//!    equal x decides whether two touching spans are one span or two, which changes the
//!    last sub-row's alpha by one), emitting spans between winding changes by the fill rule;
//! 4. each span adds partial coverage to a pixel-row accumulator: sixteenths for the
//!    partly covered end pixels, 64 (63 on the fourth sub-row) for the pixels in between,
//!    clamping 256 to 255 on the first two and adding plainly on the last, as `AlphaRuns`
//!    does.
//!
//! The result is flushed per pixel row. The unit tests compare it byte for byte with
//! `tiny_skia::Mask::fill_path` on random lines, quadratic and cubic curves, self-crossing,
//! tiny, thin and near-horizontal shapes and stroke outlines, under both fill rules.
//!
//! # What is refused
//!
//! [`fill`] returns false, and the caller draws with tiny-skia, for paths whose rounded-out
//! bounds leave the frame (tiny-skia clips their edges), frames wider or taller than 8191
//! (tiny-skia draws those in tiles) and any walk that would step outside the bounds (which
//! tiny-skia's own walk does not survive either).

use super::edges::{self, Edge};
use std::cell::RefCell;
use tiny_skia::{FillRule, Path};

/// The largest frame side tiny-skia fills in one piece (past it, it draws in tiles, moving
/// the path by tile offsets in `f32`).
pub(super) const MAX_FRAME_SIDE: u32 = 8191;

/// tiny-skia's `SCALAR_NEARLY_ZERO`: paths this thin or thinner are not filled at all.
pub(super) const NEARLY_ZERO: f32 = 1.0 / 4096.0;

/// Runs of zero coverage at least this long split a row's coverage into two runs, so that a
/// curve crossing a row twice does not store (or blend) the gap between.
const SPLIT_GAP: usize = 16;

/// Where a list link points when there is nothing there.
const NONE: u32 = u32::MAX;

/// One run of coverage: `len` bytes at `data[start..]` for pixels `x..x + len` of row `y`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Run {
    pub y: u32,
    pub x: u32,
    pub start: u32,
    pub len: u32,
}

/// A fill's coverage in frame pixels: runs in row order, left to right, their bytes in one
/// buffer. Cleared and refilled frame after frame, it keeps its memory.
#[derive(Debug, Default)]
pub(crate) struct Spans {
    pub runs: Vec<Run>,
    pub data: Vec<u8>,
    /// The first walked row.
    top: u32,
    /// Per walked row, the index of its first run, then the run count: a band finds its
    /// rows' runs without searching.
    row_first: Vec<u32>,
}

impl Spans {
    pub(crate) fn clear(&mut self) {
        self.runs.clear();
        self.data.clear();
        self.row_first.clear();
    }

    /// Bytes of coverage held now.
    pub(crate) fn bytes(&self) -> usize {
        self.data.len() + self.runs.len() * std::mem::size_of::<Run>() + self.row_first.len() * 4
    }

    /// Bytes of memory reserved.
    pub(crate) fn held_bytes(&self) -> usize {
        self.data.capacity()
            + self.runs.capacity() * std::mem::size_of::<Run>()
            + self.row_first.capacity() * 4
    }

    /// The runs on rows `top..bottom`.
    pub(crate) fn rows(&self, top: u32, bottom: u32) -> &[Run] {
        let n = self.row_first.len().saturating_sub(1);
        let at = |y: u32| (y.saturating_sub(self.top) as usize).min(n);
        let (a, b) = (at(top), at(bottom));
        if a >= b {
            return &[];
        }
        &self.runs[self.row_first[a] as usize..self.row_first[b] as usize]
    }
}

/// Per-thread working memory of the rasteriser, kept between fills.
#[derive(Default)]
struct Scratch {
    edges: Vec<Edge>,
    prev: Vec<u32>,
    next: Vec<u32>,
    acc: Vec<u8>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// Fills device-space `path` by `rule` on a `frame`-sized target into `out` (cleared
/// first): true when `out` now holds exactly tiny-skia's anti-aliased coverage (possibly
/// none), false when the path is one tiny-skia must draw itself (see [What is
/// refused](self#what-is-refused)).
pub(crate) fn fill(path: &Path, rule: FillRule, frame: (u32, u32), out: &mut Spans) -> bool {
    out.clear();
    if frame.0 > MAX_FRAME_SIDE || frame.1 > MAX_FRAME_SIDE {
        return false;
    }
    let b = path.bounds();
    if (b.right() - b.left()).abs() <= NEARLY_ZERO || (b.bottom() - b.top()).abs() <= NEARLY_ZERO {
        return true;
    }
    let (l, t, r, bt) = (b.left().floor(), b.top().floor(), b.right().ceil(), b.bottom().ceil());
    if !(l >= 0.0 && t >= 0.0 && r <= frame.0 as f32 && bt <= frame.1 as f32) {
        return false;
    }
    let bounds = Bounds { left: l as u32, top: t as u32, width: (r - l) as u32, bottom: bt as u32 };
    SCRATCH.with(|s| {
        let mut s = s.borrow_mut();
        let ok = walk(&mut s, path, rule, bounds, frame.0, out);
        if !ok {
            out.clear();
            // A walk cut short leaves coverage behind.
            s.acc.fill(0);
        }
        ok
    })
}

/// The walked region in pixels.
#[derive(Clone, Copy)]
struct Bounds {
    left: u32,
    top: u32,
    width: u32,
    bottom: u32,
}

/// The pixel-row accumulator, fed supersampled spans.
struct Rows<'a> {
    acc: &'a mut [u8],
    out: &'a mut Spans,
    bounds: Bounds,
    /// The pixel row being accumulated (`top - 1` before the first).
    row: i64,
    /// Accumulator columns touched on this row.
    lo: usize,
    hi: usize,
}

impl Rows<'_> {
    /// Writes the finished row's coverage out as runs and clears the accumulator.
    fn flush(&mut self) {
        if self.lo >= self.hi {
            return;
        }
        let (lo, hi) = (self.lo, self.hi);
        let y = self.row as u32;
        let acc = &mut self.acc[..];
        if hi - lo <= 2 * SPLIT_GAP {
            // Narrow rows (most of a thin stroke's) are one run: a gap inside costs less to
            // skip when blending than to find here.
            self.out.runs.push(Run {
                y,
                x: self.bounds.left + lo as u32,
                start: self.out.data.len() as u32,
                len: (hi - lo) as u32,
            });
            self.out.data.extend_from_slice(&acc[lo..hi]);
            acc[lo..hi].fill(0);
            self.lo = usize::MAX;
            self.hi = 0;
            return;
        }
        let mut i = lo;
        while i < hi {
            // Zeros are skipped eight at a time where they run long.
            while i + 8 <= hi && acc[i..i + 8] == [0u8; 8] {
                i += 8;
            }
            if i >= hi {
                break;
            }
            if acc[i] == 0 {
                i += 1;
                continue;
            }
            let start = i;
            // The run ends before the first stretch of `SPLIT_GAP` zeros (or the row's end).
            let end = loop {
                while i < hi && acc[i] != 0 {
                    i += 1;
                }
                if i >= hi || acc[i..(i + SPLIT_GAP).min(hi)].iter().all(|&b| b == 0) {
                    break i;
                }
                i += 1;
            };
            self.out.runs.push(Run {
                y,
                x: self.bounds.left + start as u32,
                start: self.out.data.len() as u32,
                len: (end - start) as u32,
            });
            self.out.data.extend_from_slice(&acc[start..end]);
            i = end;
        }
        acc[lo..hi].fill(0);
        self.lo = usize::MAX;
        self.hi = 0;
    }

    /// Adds the span `x..x + width` of supersampled row `y` (both in supersampled frame
    /// units) to the accumulator; false when it reaches outside the bounds. The caller
    /// flushes each pixel row when its fourth sub-row is done.
    #[inline(always)]
    fn span(&mut self, x: u32, y: u32, width: u32) -> bool {
        let super_left = self.bounds.left << 2;
        // tiny-skia's own tolerance for curves that stray left of their bounds: the span is
        // clamped at the left edge by keeping its right end's absolute value as its width.
        let (x, width) =
            if x >= super_left { (x - super_left, width) } else { (0, x.wrapping_add(width)) };
        let Some(stop) = x.checked_add(width) else { return false };
        let (p0, p1) = ((x >> 2) as usize, (stop >> 2) as usize);
        let (fb, fe) = (x & 3, stop & 3);
        let w = self.bounds.width as usize;
        let acc = &mut self.acc[..w];
        // Sixteenths of partial coverage add with tiny-skia's clamp of 256 to 255; the
        // stop pixel adds plainly (it never meets that clamp in a valid walk).
        let add = |a: &mut u8, v: u32| {
            let t = u32::from(*a) + v;
            *a = (t - (t >> 8)) as u8;
        };
        if p0 == p1 {
            // Within one pixel the span's end lies right of its start (its width is not 0).
            let Some(a) = acc.get_mut(p0).filter(|_| fe > fb) else { return false };
            add(a, (fe - fb) << 4);
            self.lo = self.lo.min(p0);
            self.hi = self.hi.max(p0 + 1);
            return true;
        }
        if p1 > w || (fe != 0 && p1 >= w) {
            return false;
        }
        let mut p = p0;
        if fb != 0 {
            add(&mut acc[p], (4 - fb) << 4);
            p += 1;
        }
        // Whole pixels: 64 sixteenths, 63 on the fourth sub-row (so four sum to 255).
        let full = 64 - (((y & 3) + 1) >> 2) as u16;
        for a in &mut acc[p..p1] {
            let t = u16::from(*a) + full;
            *a = (t - (t >> 8)) as u8;
        }
        let mut end = p1;
        if fe != 0 {
            acc[p1] = acc[p1].wrapping_add((fe << 4) as u8);
            end += 1;
        }
        self.lo = self.lo.min(p0);
        self.hi = self.hi.max(end);
        true
    }
}

fn walk(
    s: &mut Scratch,
    path: &Path,
    rule: FillRule,
    b: Bounds,
    frame_w: u32,
    out: &mut Spans,
) -> bool {
    let Scratch { edges, prev, next, acc } = s;
    edges::build(path, edges);
    if edges.len() < 2 {
        return true;
    }
    // Stable, as tiny-skia's: edges with equal keys keep their path order.
    edges.sort_by_key(|e| (e.first_y, e.x));
    edges.insert(0, Edge::sentinel(i32::MIN, i32::MIN));
    edges.push(Edge::sentinel(0, i32::MAX));
    let n = edges.len();
    prev.clear();
    next.clear();
    prev.extend((0..n as u32).map(|i| i.wrapping_sub(1)));
    next.extend((1..=n as u32).map(|i| if i as usize == n { NONE } else { i }));
    prev[0] = NONE;
    if acc.len() < b.width as usize + 1 {
        acc.resize(b.width as usize + 1, 0);
    }
    out.top = b.top;
    let mut rows = Rows {
        acc: &mut acc[..],
        out,
        bounds: b,
        row: i64::from(b.top) - 1,
        lo: usize::MAX,
        hi: 0,
    };
    let mut list = List { e: edges, prev, next };
    let winding_mask = if rule == FillRule::EvenOdd { 1 } else { -1 };
    let (start_y, stop_y) = (b.top << 2, b.bottom << 2);
    let right = frame_w << 2;
    let mut y = start_y;
    loop {
        let yi = y as i32;
        let mut w = 0i32;
        let mut left = 0u32;
        let mut prev_x = list.e[0].x;
        let mut cur = list.next[0] as usize;
        while list.e[cur].first_y <= yi {
            let x = (list.e[cur].x.wrapping_add(1 << 15) >> 16) as u32;
            if w & winding_mask == 0 {
                left = x;
            }
            w += list.e[cur].winding;
            if w & winding_mask == 0 {
                let width = x.wrapping_sub(left);
                if width != 0 && !rows.span(left, y, width) {
                    return false;
                }
            }
            let after = list.next[cur] as usize;
            let e = &mut list.e[cur];
            let moved = if e.last_y == yi {
                if e.advance() { Some(e.x) } else { None }
            } else {
                e.x = e.x.wrapping_add(e.dx);
                Some(e.x)
            };
            match moved {
                Some(nx) if nx < prev_x => list.sink(cur),
                Some(nx) => prev_x = nx,
                None => list.unlink(cur),
            }
            cur = after;
        }
        if w & winding_mask != 0 {
            let width = right.wrapping_sub(left);
            if width != 0 && !rows.span(left, y, width) {
                return false;
            }
        }
        if y & 3 == 3 {
            rows.row = i64::from(y >> 2);
            let first = rows.out.runs.len() as u32;
            rows.out.row_first.push(first);
            rows.flush();
        }
        y += 1;
        if y >= stop_y {
            break;
        }
        list.insert_starting(cur, y as i32);
    }
    let count = rows.out.runs.len() as u32;
    rows.out.row_first.push(count);
    true
}

/// The edges as a doubly linked list by index (0 the head, the last one the tail), the
/// walked ones first, in x order, then those still to come by first row.
struct List<'a> {
    e: &'a mut [Edge],
    prev: &'a mut [u32],
    next: &'a mut [u32],
}

impl List<'_> {
    fn unlink(&mut self, i: usize) {
        let (p, n) = (self.prev[i], self.next[i]);
        self.next[p as usize] = n;
        self.prev[n as usize] = p;
    }

    fn link_after(&mut self, i: usize, at: usize) {
        let n = self.next[at];
        self.prev[i] = at as u32;
        self.next[i] = n;
        self.prev[n as usize] = i as u32;
        self.next[at] = i as u32;
    }

    /// Moves edge `i`, whose x just fell below its predecessor's, back to after the last
    /// edge whose x is not greater.
    fn sink(&mut self, i: usize) {
        let x = self.e[i].x;
        let mut at = self.prev[i] as usize;
        while at != 0 && self.e[at].x > x {
            at = self.prev[at] as usize;
        }
        if self.next[at] as usize != i {
            self.unlink(i);
            self.link_after(i, at);
        }
    }

    /// Merges the edges starting on row `y` (a run beginning at `first`) into the walked
    /// ones by x.
    fn insert_starting(&mut self, mut first: usize, y: i32) {
        if self.e[first].first_y != y {
            return;
        }
        let p = self.prev[first] as usize;
        if self.e[p].x <= self.e[first].x {
            return;
        }
        let x = self.e[first].x;
        let mut at = p;
        while self.prev[at] != NONE {
            at = self.prev[at] as usize;
            if self.e[at].x <= x {
                break;
            }
        }
        loop {
            let following = self.next[first] as usize;
            let mut in_place = false;
            loop {
                let after = self.next[at] as usize;
                if after == first {
                    in_place = true;
                    break;
                }
                if self.e[after].x >= self.e[first].x {
                    break;
                }
                at = after;
            }
            if !in_place {
                self.unlink(first);
                self.link_after(first, at);
            }
            at = first;
            first = following;
            if self.e[first].first_y != y {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testing::Rng;
    use tiny_skia::{LineCap, LineJoin, Mask, PathBuilder, Stroke, Transform};

    const W: u32 = 160;
    const H: u32 = 120;

    /// Our coverage of `path` on a `w × h` frame as a frame-sized mask; `None` when refused.
    fn ours(path: &Path, rule: FillRule, (w, h): (u32, u32)) -> Option<Vec<u8>> {
        let mut spans = Spans::default();
        if !fill(path, rule, (w, h), &mut spans) {
            return None;
        }
        let mut m = vec![0u8; (w * h) as usize];
        let mut last = (0, 0);
        for r in &spans.runs {
            assert!((r.y, r.x) >= last, "runs in row order");
            last = (r.y, r.x + r.len);
            let at = (r.y * w + r.x) as usize;
            m[at..at + r.len as usize]
                .copy_from_slice(&spans.data[r.start as usize..(r.start + r.len) as usize]);
        }
        // The per-row index finds the same runs as a scan.
        for y in 0..h {
            let n = spans.runs.iter().filter(|r| r.y == y).count();
            assert_eq!(spans.rows(y, y + 1).len(), n, "row {y}");
        }
        Some(m)
    }

    fn theirs(path: &Path, rule: FillRule, (w, h): (u32, u32)) -> Vec<u8> {
        let mut mask = Mask::new(w, h).unwrap();
        mask.fill_path(path, rule, true, Transform::identity());
        mask.data().to_vec()
    }

    /// Asserts equality where we take the path, and counts how often we did.
    fn check(path: &Path, what: &str, taken: &mut usize) {
        check_in(path, what, taken, (W, H));
    }

    fn check_in(path: &Path, what: &str, taken: &mut usize, frame: (u32, u32)) {
        for rule in [FillRule::Winding, FillRule::EvenOdd] {
            if let Some(m) = ours(path, rule, frame) {
                let t = theirs(path, rule, frame);
                if m != t {
                    let i = m.iter().zip(&t).position(|(a, b)| a != b).unwrap();
                    panic!(
                        "{what} {rule:?}: pixel ({}, {}) ours {} tiny-skia {}",
                        i as u32 % frame.0,
                        i as u32 / frame.0,
                        m[i],
                        t[i]
                    );
                }
                *taken += 1;
            }
        }
    }

    fn pt(rng: &mut Rng, x0: f64, x1: f64, y0: f64, y1: f64) -> (f32, f32) {
        (rng.range(x0, x1) as f32, rng.range(y0, y1) as f32)
    }

    /// A random closed path of `n` segments of the kinds `kinds` allows (0 line, 1 quad,
    /// 2 cubic), within the box `b`.
    fn random_path(rng: &mut Rng, n: usize, kinds: u32, b: [f64; 4], contours: usize) -> Path {
        let mut pb = PathBuilder::new();
        for _ in 0..contours {
            let (x, y) = pt(rng, b[0], b[1], b[2], b[3]);
            pb.move_to(x, y);
            for _ in 0..n {
                let (x, y) = pt(rng, b[0], b[1], b[2], b[3]);
                match rng.next() % kinds {
                    0 => pb.line_to(x, y),
                    1 => {
                        let (cx, cy) = pt(rng, b[0], b[1], b[2], b[3]);
                        pb.quad_to(cx, cy, x, y);
                    }
                    _ => {
                        let (ax, ay) = pt(rng, b[0], b[1], b[2], b[3]);
                        let (cx, cy) = pt(rng, b[0], b[1], b[2], b[3]);
                        pb.cubic_to(ax, ay, cx, cy, x, y);
                    }
                }
            }
            if rng.next() & 1 == 0 {
                pb.close();
            }
        }
        pb.finish().unwrap()
    }

    #[test]
    fn random_paths_match_tiny_skia_byte_for_byte() {
        let mut rng = Rng(0xA11CE);
        let mut taken = 0;
        let full = [1.0, W as f64 - 1.0, 1.0, H as f64 - 1.0];
        for k in 0..1500 {
            let kinds = 1 + (k % 3) as u32;
            let n = 1 + (rng.next() % 8) as usize;
            let contours = 1 + (rng.next() % 3) as usize;
            let path = random_path(&mut rng, n, kinds, full, contours);
            check(&path, &format!("random {k}"), &mut taken);
        }
        // Tiny shapes, sub-pixel to a few pixels across.
        for k in 0..1500 {
            let (x, y) = pt(&mut rng, 2.0, W as f64 - 8.0, 2.0, H as f64 - 8.0);
            let s = rng.range(0.05, 5.0);
            let b = [f64::from(x), f64::from(x) + s, f64::from(y), f64::from(y) + s];
            let n = 1 + (rng.next() % 4) as usize;
            let path = random_path(&mut rng, n, 3, b, 1);
            check(&path, &format!("tiny {k}"), &mut taken);
        }
        // Thin and near-horizontal slivers.
        for k in 0..1000 {
            let (x0, y0) = pt(&mut rng, 1.0, W as f64 - 1.0, 5.0, H as f64 - 5.0);
            let (x1, _) = pt(&mut rng, 1.0, W as f64 - 1.0, 0.0, 1.0);
            let d = rng.range(0.001, 1.5) as f32;
            let tilt = rng.range(-3.0, 3.0) as f32;
            let mut pb = PathBuilder::new();
            pb.move_to(x0, y0);
            pb.line_to(x1, y0 + tilt);
            if k % 2 == 0 {
                pb.line_to(x1, y0 + tilt + d);
            } else {
                pb.quad_to((x0 + x1) / 2.0, y0 + 2.0 * d, x1, y0 + tilt + d);
            }
            pb.line_to(x0, y0 + d);
            pb.close();
            check(&pb.finish().unwrap(), &format!("sliver {k}"), &mut taken);
        }
        assert!(taken > 7000, "only {taken} fills compared");
    }

    #[test]
    fn stroke_outlines_match_tiny_skia_byte_for_byte() {
        let mut rng = Rng(0x5EED);
        let mut taken = 0;
        for k in 0..2000 {
            let mut pb = PathBuilder::new();
            let (x, y) = pt(&mut rng, 4.0, W as f64 - 4.0, 4.0, H as f64 - 4.0);
            pb.move_to(x, y);
            let (cx, cy) = pt(&mut rng, 4.0, W as f64 - 4.0, 4.0, H as f64 - 4.0);
            let (ex, ey) = pt(&mut rng, 4.0, W as f64 - 4.0, 4.0, H as f64 - 4.0);
            if k % 5 == 4 {
                let (dx, dy) = pt(&mut rng, 4.0, W as f64 - 4.0, 4.0, H as f64 - 4.0);
                pb.cubic_to(cx, cy, dx, dy, ex, ey);
            } else {
                pb.quad_to(cx, cy, ex, ey);
            }
            let curve = pb.finish().unwrap();
            let width = if k % 3 == 0 { rng.range(1.0, 6.0) as f32 } else { 2.0 };
            let stroke = Stroke {
                width,
                line_cap: if k % 4 == 3 { LineCap::Square } else { LineCap::Round },
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            let Some(outline) = curve.stroke(&stroke, 1.0) else { continue };
            let before = taken;
            check(&outline, &format!("stroke {k}"), &mut taken);
            assert!(taken > before, "stroke {k} was refused");
        }
    }

    #[test]
    fn frame_spanning_strokes_match_tiny_skia_byte_for_byte() {
        // The vector bench's curves: 2-px round-capped quadratic strokes across 800 × 600.
        let (w, h) = (800u32, 600u32);
        let mut rng = Rng(0xBE7C4);
        let mut taken = 0;
        let stroke = Stroke {
            width: 2.0,
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        for k in 0..60 {
            let mut p = || pt(&mut rng, 2.0, f64::from(w) - 2.0, 2.0, f64::from(h) - 2.0);
            let (a, b, c) = (p(), p(), p());
            let mut pb = PathBuilder::new();
            pb.move_to(a.0, a.1);
            pb.quad_to(b.0, b.1, c.0, c.1);
            let outline = pb.finish().unwrap().stroke(&stroke, 1.0).unwrap();
            check_in(&outline, &format!("frame stroke {k}"), &mut taken, (w, h));
        }
        assert_eq!(taken, 120);
        // Coordinates far past the frame are refused, never walked.
        let mut pb = PathBuilder::new();
        pb.move_to(1.0, 1.0);
        pb.line_to(3.0e30, 5.0);
        pb.line_to(2.0, 1.0e30);
        let mut spans = Spans::default();
        assert!(!fill(&pb.finish().unwrap(), FillRule::Winding, (w, h), &mut spans));
        assert!(spans.runs.is_empty());
    }

    #[test]
    fn paths_tiny_skia_would_clip_are_refused_and_empty_ones_draw_nothing() {
        let mut spans = Spans::default();
        let rect = |x: f32, y: f32, w: f32, h: f32| {
            PathBuilder::from_rect(tiny_skia::Rect::from_xywh(x, y, w, h).unwrap())
        };
        assert!(fill(&rect(10.0, 10.0, 20.0, 5.0), FillRule::Winding, (W, H), &mut spans));
        assert_eq!(spans.runs.len(), 5);
        assert!(!fill(&rect(-0.5, 10.0, 20.0, 5.0), FillRule::Winding, (W, H), &mut spans));
        assert!(!fill(&rect(150.0, 10.0, 10.5, 5.0), FillRule::Winding, (W, H), &mut spans));
        assert!(!fill(&rect(10.0, 10.0, 20.0, 5.0), FillRule::Winding, (9000, 10), &mut spans));
        // Touching the frame's edge exactly is still inside.
        assert!(fill(&rect(0.0, 0.0, W as f32, H as f32), FillRule::Winding, (W, H), &mut spans));
        assert!(fill(&rect(10.0, 10.0, 20.0, 0.0001), FillRule::Winding, (W, H), &mut spans));
        assert!(spans.runs.is_empty());
    }

    #[test]
    fn rows_select_runs_by_row() {
        let mut spans = Spans::default();
        let path = PathBuilder::from_circle(50.0, 50.0, 20.0).unwrap();
        assert!(fill(&path, FillRule::Winding, (W, H), &mut spans));
        assert!(spans.rows(0, 30).is_empty());
        assert!(!spans.rows(35, 40).is_empty());
        assert!(spans.rows(35, 40).iter().all(|r| (35..40).contains(&r.y)));
        assert_eq!(spans.rows(0, H).len(), spans.runs.len());
    }
}
