//! The exact raster cache: anti-aliased coverage of solid fills, rasterised once and
//! composited with tiny-skia's own pixel arithmetic, as Flash's `cacheAsBitmap` reuses a
//! shape while its drawing and scale stay the same.
//!
//! # Why a cached coverage is exact
//!
//! The CPU backend fills a path by mapping its points to device space (`f64`, then `f32`)
//! and handing them to tiny-skia with an identity transform. For a path that lies inside the
//! frame (so tiny-skia does not clip it), made of lines and y-monotonic quadratic curves
//! (so tiny-skia does not chop a curve at a y extremum, the one place it computes new points
//! in `f32`), tiny-skia's anti-aliased fill uses the `f32` points only through:
//!
//! - their bounds, floored and ceiled to whole pixels (the region it walks);
//! - `(v · 256) as i32`, the 24.8 fixed-point value of each coordinate at 4× supersampling
//!   (`edge.rs`: `LineEdge::new`, `QuadraticEdge::new`); everything after that is integer
//!   arithmetic (forward differencing, `>> 10`, rounding by `+ 32 >> 6`) that commutes with
//!   adding a multiple of 256, i.e. with moving the path by whole pixels;
//! - differences of coordinates (the "nearly zero" size check, the monotonicity test), which
//!   are the same wherever the path is, because moving an `f32` by a whole pixel `o` with
//!   `0 ≤ o ≤ v` is exact.
//!
//! So the coverage is a function of the fixed-point points relative to the floored bounds,
//! the verbs, the fill rule and the size of the walked region: that tuple is the cache key,
//! compared in full (the hash only finds the bucket). Two objects whose keys are equal get
//! the same coverage, shifted by whole pixels, whatever their `f32` bits; it is captured by
//! filling the path moved to the origin into a [`Mask`], which runs the same rasteriser and
//! stores the very alpha values the colour pipeline would receive.
//!
//! Compositing ([`composite`]) repeats tiny-skia's `lowp` pipeline for a solid colour:
//! coverage 255 is a plain store of the colour (opaque) or `SourceOverRgba`; other coverage
//! is `lerp_1_float` (opaque colours, which tiny-skia strength-reduces to `Source`) or
//! `scale_1_float` then `source_over`, all with `div255(v) = (v + 255) >> 8`. The unit tests
//! compare it with tiny-skia filling the same paths over varied backdrops for every alpha,
//! and `tests/cpu_bands.rs` compares whole frames with the cache on and off.
//!
//! Everything else (strokes, gradient and bitmap fills, cubic curves, curves tiny-skia would
//! chop, paths touching the frame's edge, items in filtered groups, `StageQuality::Low`) is
//! drawn as before.

use super::aa::{MAX_FRAME_SIDE, NEARLY_ZERO, Spans};
use super::edges::dot6;
use kinetica_core::graphics::{Contour, FillPath, FillRule, PathSegment};
use kinetica_core::{Matrix, Point};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::Arc;
use tiny_skia::{Color, Mask, PathBuilder, Pixmap, PremultipliedColorU8, Transform};

/// Largest coverage side in pixels: bigger fills are drawn straight onto the frame (they are
/// few, and their coverage would crowd out the sprites the cache is for).
pub(crate) const MAX_SIDE: u32 = 256;

/// Most points in one cached fill, which bounds the cost of building and comparing its key.
const MAX_POINTS: usize = 512;

/// Bytes of coverage the cache keeps. Past it, new coverage is used for the frame that made
/// it but not kept, so a frame of many different shapes cannot grow the cache without bound.
const BUDGET_BYTES: usize = 32 << 20;

/// Frames an entry may go unused before it is dropped.
const MAX_IDLE_FRAMES: u64 = 120;

/// A fill's anti-aliased coverage: one byte per pixel, tiny-skia's alpha for that pixel.
#[derive(Debug)]
pub(crate) struct Coverage {
    width: u32,
    height: u32,
    data: Box<[u8]>,
    /// Per row, the columns `lo..hi` holding every non-zero byte (`lo == hi` when none).
    spans: Box<[(u32, u32)]>,
    /// Per row, the first run of full coverage (`a..b`, empty when none): an opaque colour
    /// is stored there as a plain fill, as tiny-skia memsets it.
    full: Box<[(u32, u32)]>,
}

impl Coverage {
    fn from_mask(mask: Mask) -> Coverage {
        let (width, height) = (mask.width(), mask.height());
        let data = mask.take().into_boxed_slice();
        let rows = || data.chunks_exact(width as usize);
        let spans = rows()
            .map(|row| {
                let lo = row.iter().position(|&c| c != 0).unwrap_or(row.len());
                let hi = row.iter().rposition(|&c| c != 0).map_or(lo, |i| i + 1);
                (lo as u32, hi as u32)
            })
            .collect();
        let full = rows()
            .map(|row| {
                let a = row.iter().position(|&c| c == 255).unwrap_or(0);
                let b = a + row[a..].iter().take_while(|&&c| c == 255).count();
                (a as u32, b as u32)
            })
            .collect();
        Coverage { width, height, data, spans, full }
    }

    fn bytes(&self) -> usize {
        self.data.len() + self.spans.len() * 16 + 64
    }
}

/// One cached fill placed on a frame: its coverage, the target pixel of the coverage's
/// top-left corner and the premultiplied solid colour.
#[derive(Debug, Clone)]
pub(crate) struct Placed {
    coverage: Arc<Coverage>,
    at: (u32, u32),
    color: PremultipliedColorU8,
}

/// A fast hasher for key words (FxHash's multiply-rotate): keys are compared in full, so the
/// hash only has to spread them.
#[derive(Default, Clone, Copy)]
struct WordHasher(u64);

impl Hasher for WordHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    // `[u32]` hashes its words as one byte slice: take them four bytes at a time.
    fn write(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(4);
        for w in &mut words {
            self.write_u32(u32::from_le_bytes([w[0], w[1], w[2], w[3]]));
        }
        for &b in words.remainder() {
            self.write_u32(u32::from(b));
        }
    }

    fn write_u32(&mut self, v: u32) {
        self.0 = (self.0.rotate_left(5) ^ u64::from(v)).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn write_usize(&mut self, v: usize) {
        self.write_u32(v as u32);
        self.write_u32((v as u64 >> 32) as u32);
    }
}

struct Entry {
    coverage: Arc<Coverage>,
    last_frame: u64,
}

/// Coverage kept between frames, by exact key.
#[derive(Default)]
pub(crate) struct CoverageCache {
    entries: HashMap<Box<[u32]>, Entry, BuildHasherDefault<WordHasher>>,
    bytes: usize,
    frame: u64,
    /// Scratch: the key being built and the fill's device points.
    key: Vec<u32>,
    points: Vec<(f32, f32)>,
}

impl std::fmt::Debug for CoverageCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoverageCache")
            .field("entries", &self.entries.len())
            .field("bytes", &self.bytes)
            .finish()
    }
}

/// Verb codes in a key.
const MOVE: u32 = 0;
const LINE: u32 = 1;
const QUAD: u32 = 2;

impl CoverageCache {
    /// Starts a frame: entries idle for [`MAX_IDLE_FRAMES`] are dropped (checked every few
    /// frames, so the sweep costs nothing per frame).
    pub(crate) fn begin_frame(&mut self) {
        self.frame += 1;
        if self.frame.is_multiple_of(16) {
            let frame = self.frame;
            self.entries.retain(|_, e| e.last_frame + MAX_IDLE_FRAMES >= frame);
            self.bytes = self.entries.values().map(|e| e.coverage.bytes()).sum();
        }
    }

    /// How many coverages the cache holds.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.entries.len()
    }

    /// The cached drawing of fill `f` through finite `device` on a `frame`-sized target, in
    /// `color` (the fill's solid colour after the colour transform, `None` when it has
    /// none): `Some(Some(_))` to composite, `Some(None)` when tiny-skia would draw nothing (a
    /// fully transparent colour), `None` when the fill is drawn straight onto the frame.
    pub(crate) fn fill(
        &mut self,
        f: &FillPath,
        color: Option<Color>,
        device: &Matrix,
        frame: (u32, u32),
    ) -> Option<Option<Placed>> {
        let color = color?;
        if color.alpha() == 0.0 {
            return Some(None);
        }
        if frame.0 > MAX_FRAME_SIDE || frame.1 > MAX_FRAME_SIDE {
            return None;
        }
        let (at, size) = self.build_key(&f.contours, f.rule, device, frame)?;
        let frame_no = self.frame;
        let coverage = match self.entries.get_mut(&self.key[..]) {
            Some(e) => {
                e.last_frame = frame_no;
                Arc::clone(&e.coverage)
            }
            None => {
                let c = self.rasterise(at, size, f)?;
                let c = Arc::new(c);
                if self.bytes + c.bytes() <= BUDGET_BYTES {
                    self.bytes += c.bytes();
                    let entry = Entry { coverage: Arc::clone(&c), last_frame: frame_no };
                    self.entries.insert(self.key.clone().into_boxed_slice(), entry);
                }
                c
            }
        };
        Some(Some(Placed { coverage, at, color: color.premultiply().to_color_u8() }))
    }

    /// Maps the fill's points to device `f32` exactly as `path::build` does and writes its
    /// key; returns the floored bounds' corner and the walked region's size, or `None` when
    /// the fill is not one the cache can reproduce exactly.
    fn build_key(
        &mut self,
        contours: &[Contour],
        rule: FillRule,
        device: &Matrix,
        (fw, fh): (u32, u32),
    ) -> Option<((u32, u32), (u32, u32))> {
        self.key.clear();
        self.points.clear();
        // The verb count leads, so keys of different verb lists never read alike.
        self.key.push(0);
        let map = |p: Point| {
            let q = device.transform_point(p);
            (q.x as f32, q.y as f32)
        };
        let mut quads = 0usize;
        for c in contours.iter().filter(|c| !c.segments.is_empty()) {
            self.key.push(MOVE);
            self.points.push(map(c.start));
            for s in &c.segments {
                match *s {
                    PathSegment::Line { to } => {
                        self.key.push(LINE);
                        self.points.push(map(to));
                    }
                    PathSegment::Quad { ctrl, to } => {
                        self.key.push(QUAD);
                        self.points.push(map(ctrl));
                        self.points.push(map(to));
                        quads += 1;
                    }
                    // The cubic edge walker is not checked for exactness here.
                    PathSegment::Cubic { .. } => return None,
                }
            }
            if self.points.len() > MAX_POINTS {
                return None;
            }
        }
        let (first, rest) = self.points.split_first()?;
        let (mut l, mut t, mut r, mut b) = (first.0, first.1, first.0, first.1);
        for &(x, y) in rest {
            if !(x.is_finite() && y.is_finite()) {
                return None;
            }
            (l, t, r, b) = (l.min(x), t.min(y), r.max(x), b.max(y));
        }
        if !(first.0.is_finite() && first.1.is_finite()) {
            return None;
        }
        // tiny-skia fills nothing this thin; the direct draw says so itself.
        if (r - l).abs() <= NEARLY_ZERO || (b - t).abs() <= NEARLY_ZERO {
            return None;
        }
        // The walked region, as tiny-skia rounds it out; it must lie inside the frame, or
        // tiny-skia clips the edges.
        let (il, it, ir, ib) = (l.floor(), t.floor(), r.ceil(), b.ceil());
        if !(il >= 0.0 && it >= 0.0 && ir <= fw as f32 && ib <= fh as f32) {
            return None;
        }
        let (w, h) = ((ir - il) as u32, (ib - it) as u32);
        if w > MAX_SIDE || h > MAX_SIDE {
            return None;
        }
        let verbs = self.key.len() - 1;
        self.key[0] = verbs as u32;
        if quads > 0 {
            // Walk the verbs again to find each quad's three points.
            let mut i = 0;
            for &verb in &self.key[1..] {
                match verb {
                    MOVE | LINE => i += 1,
                    _ => {
                        let (a, b, c) =
                            (self.points[i - 1].1, self.points[i].1, self.points[i + 1].1);
                        // tiny-skia chops a curve that turns in y, computing the new points
                        // in `f32` at the device position; a curve starting with a flat
                        // tangent (`a == b`) passes that test too, but is kept as it is.
                        if super::edges::turns(a, b, c) && a - b != 0.0 {
                            return None;
                        }
                        i += 2;
                    }
                }
            }
        }
        let (ox, oy) = (il as i32 * 256, it as i32 * 256);
        let rule = match rule {
            FillRule::EvenOdd => 0,
            FillRule::NonZero => 1,
        };
        self.key.extend([rule, w, h]);
        for &(x, y) in &self.points {
            self.key.push((dot6(x) - ox) as u32);
            self.key.push((dot6(y) - oy) as u32);
        }
        Some(((il as u32, it as u32), (w, h)))
    }

    /// The coverage of the fill whose points are in `self.points`, moved by `-at` (exact),
    /// filled by tiny-skia into a mask of the walked region's `size`.
    fn rasterise(&self, at: (u32, u32), size: (u32, u32), f: &FillPath) -> Option<Coverage> {
        let (dx, dy) = (at.0 as f32, at.1 as f32);
        let mut pb = PathBuilder::new();
        let mut pts = self.points.iter().map(|&(x, y)| (x - dx, y - dy));
        // The key's verbs follow its verb count; the contours say where they end.
        let mut verbs = self.key[1..].iter();
        for c in f.contours.iter().filter(|c| !c.segments.is_empty()) {
            let _ = verbs.next();
            let (x, y) = pts.next()?;
            pb.move_to(x, y);
            for _ in &c.segments {
                match verbs.next()? {
                    &LINE => {
                        let (x, y) = pts.next()?;
                        pb.line_to(x, y);
                    }
                    _ => {
                        let ((cx, cy), (x, y)) = (pts.next()?, pts.next()?);
                        pb.quad_to(cx, cy, x, y);
                    }
                }
            }
            pb.close();
        }
        let path = pb.finish()?;
        let mut mask = Mask::new(size.0, size.1)?;
        mask.fill_path(&path, super::tiny_rule(f.rule), true, Transform::identity());
        Some(Coverage::from_mask(mask))
    }
}

/// tiny-skia's 8-bit coverage after its round trip through `f32`
/// (`current_coverage = c / 255`, then `lowp::from_float`).
#[inline(always)]
fn pipeline_coverage(c: u8) -> u32 {
    u32::from(PIPELINE_COVERAGE[usize::from(c)])
}

/// [`pipeline_coverage`] for every byte, computed once at compile time with the same `f32`
/// arithmetic.
static PIPELINE_COVERAGE: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut c = 0;
    while c < 256 {
        t[c] = (((c as f32) * (1.0 / 255.0)) * 255.0 + 0.5) as u32 as u8;
        c += 1;
    }
    t
};

/// Draws `p` onto `target`, touching only rows in `rows` (all when `None`): byte for byte
/// what tiny-skia's fill of the same path in the same colour gives there.
pub(crate) fn composite(target: &mut Pixmap, p: &Placed, rows: Option<(u32, u32)>) {
    let (width, height) = (target.width(), target.height());
    let cov = &*p.coverage;
    let (x0, y0) = p.at;
    let (lo_row, hi_row) = rows.map_or((0, height), |(a, b)| (a, b.min(height)));
    let first = y0.max(lo_row);
    let last = (y0 + cov.height).min(hi_row);
    let opaque = p.color.alpha() == 255;
    // Coverage never reaches past the frame (the fill lies inside it); `min` guards.
    let max_x = width.saturating_sub(x0);
    for ty in first..last {
        let cy = (ty - y0) as usize;
        let (lo, hi) = cov.spans[cy];
        let hi = hi.min(max_x);
        if lo >= hi {
            continue;
        }
        let row = &cov.data[cy * cov.width as usize..][..hi as usize];
        let base = ty as usize * width as usize + x0 as usize;
        let (a, b) = cov.full[cy];
        let (a, b) = (a.clamp(lo, hi), b.clamp(lo, hi));
        if opaque && a < b {
            blend(target.data_mut(), base + lo as usize, &row[lo as usize..a as usize], p.color);
            let px = &mut target.pixels_mut()[base + a as usize..base + b as usize];
            px.fill(p.color);
            blend(target.data_mut(), base + b as usize, &row[b as usize..hi as usize], p.color);
        } else {
            blend(target.data_mut(), base + lo as usize, &row[lo as usize..hi as usize], p.color);
        }
    }
}

/// Blends coverage `cov` in colour `color` onto the pixels of RGBA8 `data` starting at
/// pixel `at`, pixel by pixel as tiny-skia's pipeline does. Every coverage path (cached
/// fills, per-frame strokes and fills) composites through this one function.
///
/// The four channels are computed at once in 16-bit lanes of a `u64`: every intermediate
/// (`d · (255 − c) + s · c ≤ 255²`, plus 255 for `div255`) fits a lane, so each lane holds
/// exactly the per-channel `u32` result, and the final `as u8` keeps each lane's low byte.
#[inline(always)]
pub(crate) fn blend(data: &mut [u8], at: usize, cov: &[u8], color: PremultipliedColorU8) {
    if cov.is_empty() {
        return;
    }
    let s = [color.red(), color.green(), color.blue(), color.alpha()];
    let sl = lanes(s);
    let start = at * 4;
    let drow = &mut data[start..start + cov.len() * 4];
    if s[3] == 255 {
        for (d, &c) in drow.chunks_exact_mut(4).zip(cov) {
            match c {
                0 => {}
                // tiny-skia memsets opaque runs of a solid colour in `Source` mode.
                255 => d.copy_from_slice(&s),
                // `lerp_1_float`.
                c => {
                    let c = u64::from(pipeline_coverage(c));
                    let dl = lanes([d[0], d[1], d[2], d[3]]);
                    d.copy_from_slice(&unlanes(div255_lanes(dl * (255 - c) + sl * c)));
                }
            }
        }
    } else {
        let inv = 255 - u64::from(s[3]);
        for (d, &c) in drow.chunks_exact_mut(4).zip(cov) {
            match c {
                0 => {}
                // `SourceOverRgba`.
                255 => {
                    let dl = lanes([d[0], d[1], d[2], d[3]]);
                    d.copy_from_slice(&unlanes(sl + div255_lanes(dl * inv)));
                }
                // `scale_1_float`, then `source_over`.
                c => {
                    let c = u64::from(pipeline_coverage(c));
                    let sc = div255_lanes(sl * c);
                    let inv = 255 - (sc >> 48);
                    let dl = lanes([d[0], d[1], d[2], d[3]]);
                    d.copy_from_slice(&unlanes(sc + div255_lanes(dl * inv)));
                }
            }
        }
    }
}

/// RGBA bytes in the 16-bit lanes of a `u64`, red lowest.
#[inline(always)]
fn lanes(p: [u8; 4]) -> u64 {
    u64::from(p[0]) | u64::from(p[1]) << 16 | u64::from(p[2]) << 32 | u64::from(p[3]) << 48
}

/// Each lane's low byte, as RGBA bytes.
#[inline(always)]
fn unlanes(v: u64) -> [u8; 4] {
    [v as u8, (v >> 16) as u8, (v >> 32) as u8, (v >> 48) as u8]
}

/// tiny-skia's `lowp::div255` (`(v + 255) >> 8`) in every lane.
#[inline(always)]
fn div255_lanes(v: u64) -> u64 {
    ((v + 0x00FF_00FF_00FF_00FF) >> 8) & 0x00FF_00FF_00FF_00FF
}

/// Draws per-frame coverage `spans` in `color` onto `target`, touching only rows in `rows`
/// (all when `None`): byte for byte what tiny-skia's fill of the same path gives there.
pub(crate) fn composite_spans(
    target: &mut Pixmap,
    spans: &Spans,
    color: PremultipliedColorU8,
    rows: Option<(u32, u32)>,
) {
    let width = target.width() as usize;
    let runs = match rows {
        Some((a, b)) => spans.rows(a, b),
        None => &spans.runs[..],
    };
    let data = target.data_mut();
    for r in runs {
        let cov = &spans.data[r.start as usize..][..r.len as usize];
        blend(data, r.y as usize * width + r.x as usize, cov, color);
    }
}

/// How one of an item's paths is drawn from coverage.
#[derive(Debug, Clone)]
pub(crate) enum Op {
    /// A cached fill.
    Cached(Placed),
    /// Coverage rasterised for this frame: [`FramePlan::spans`]`[index]` in `color`.
    Frame { index: u32, color: PremultipliedColorU8 },
}

/// What an item's path needs before the plan is final.
#[derive(Debug, Clone)]
pub(crate) enum Pending {
    /// Drawn from the cache (or nothing to draw).
    Ready(Option<Placed>),
    /// Job `index` of the frame's rasterisation pass, in `color`.
    Job { index: u32, color: PremultipliedColorU8 },
}

/// How each of one frame's top-level items is drawn: from coverage (cached, or rasterised
/// once for the frame before the bands draw) or directly.
#[derive(Debug, Default)]
pub(crate) struct FramePlan {
    /// Per item, the range of [`ops`](Self::ops) it draws (`None`: drawn directly).
    items: Vec<Option<(u32, u32)>>,
    ops: Vec<Op>,
    /// The frame's rasterised coverage, by job; kept by the renderer between frames so its
    /// memory is reused.
    pub(crate) spans: Vec<Spans>,
}

/// The plan of a frame drawn without the cache, and of off-screen layers.
pub(crate) static NO_PLAN: FramePlan =
    FramePlan { items: Vec::new(), ops: Vec::new(), spans: Vec::new() };

impl FramePlan {
    /// A plan with room for `n` items, its coverage in `spans`' buffers.
    pub(crate) fn with_capacity(n: usize, spans: Vec<Spans>) -> FramePlan {
        FramePlan { items: Vec::with_capacity(n), ops: Vec::with_capacity(n), spans }
    }

    /// How item `i` is drawn, when it is drawn from coverage.
    pub(crate) fn item(&self, i: usize) -> Option<&[Op]> {
        let (a, b) = (*self.items.get(i)?)?;
        self.ops.get(a as usize..b as usize)
    }

    /// Records the next item, drawn through `paths` (each ready, or waiting for job `j`,
    /// which `done(j)` says whether it succeeded): all or nothing, a refused job draws the
    /// whole item directly.
    pub(crate) fn push(&mut self, paths: &[Pending], done: impl Fn(u32) -> bool) {
        if paths.iter().any(|p| matches!(*p, Pending::Job { index, .. } if !done(index))) {
            self.items.push(None);
            return;
        }
        let start = self.ops.len();
        for p in paths {
            match p {
                Pending::Ready(Some(placed)) => self.ops.push(Op::Cached(placed.clone())),
                Pending::Ready(None) => {}
                &Pending::Job { index, color } => self.ops.push(Op::Frame { index, color }),
            }
        }
        self.items.push(Some((start as u32, self.ops.len() as u32)));
    }

    /// Records the next item as drawn directly.
    pub(crate) fn push_direct(&mut self) {
        self.items.push(None);
    }

    /// Draws `op` onto `target`, rows `rows` only.
    pub(crate) fn draw(&self, target: &mut Pixmap, op: &Op, rows: Option<(u32, u32)>) {
        match op {
            Op::Cached(p) => composite(target, p, rows),
            &Op::Frame { index, color } => {
                if let Some(s) = self.spans.get(index as usize) {
                    composite_spans(target, s, color, rows);
                }
            }
        }
    }

    /// How many items are drawn from coverage rasterised for this frame.
    #[cfg(test)]
    pub(crate) fn frame_items(&self) -> usize {
        self.items
            .iter()
            .flatten()
            .filter(|&&(a, b)| {
                self.ops[a as usize..b as usize].iter().any(|o| matches!(o, Op::Frame { .. }))
            })
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testing::{Rng, assert_rows_only, backdrop};
    use kinetica_core::ColorTransform;
    use kinetica_core::graphics::Fill as KFill;
    use tiny_skia::Paint;

    /// A contour from `start` through `segments`.
    fn contour(start: (f64, f64), segments: Vec<PathSegment>) -> Contour {
        let mut c = Contour::new(Point::new(start.0, start.1));
        c.segments = segments;
        c
    }

    fn line(x: f64, y: f64) -> PathSegment {
        PathSegment::Line { to: Point::new(x, y) }
    }

    fn quad(cx: f64, cy: f64, x: f64, y: f64) -> PathSegment {
        PathSegment::Quad { ctrl: Point::new(cx, cy), to: Point::new(x, y) }
    }

    /// The drawing API's circle: eight 45° quadratic curves.
    fn circle(cx: f64, cy: f64, r: f64) -> Contour {
        let mut g = kinetica_core::graphics::Graphics::default();
        g.begin_fill(0, 1.0);
        g.draw_circle(cx, cy, r);
        g.end_fill();
        match &g.paths()[0] {
            kinetica_core::graphics::PathItem::Fill(f) => f.contours[0].clone(),
            kinetica_core::graphics::PathItem::Stroke(_) => unreachable!(),
        }
    }

    /// One of a few shape kinds, about `size` across, near the origin.
    fn shape(kind: u32, size: f64, rng: &mut Rng) -> Vec<Contour> {
        match kind % 4 {
            0 => vec![circle(size / 2.0, size / 2.0, size / 2.0)],
            1 => {
                // A star: self-crossing, so the fill rule matters.
                let pts: Vec<_> = (0..5)
                    .map(|i| {
                        let a = f64::from(i * 2) * std::f64::consts::TAU / 5.0;
                        (size / 2.0 * (1.0 + a.cos()), size / 2.0 * (1.0 + a.sin()))
                    })
                    .collect();
                vec![contour(pts[0], pts[1..].iter().map(|&(x, y)| line(x, y)).collect())]
            }
            2 => {
                // A rectangle with a hole.
                let r = |x0: f64, y0: f64, x1: f64, y1: f64| {
                    contour((x0, y0), vec![line(x1, y0), line(x1, y1), line(x0, y1)])
                };
                vec![
                    r(0.0, 0.0, size, size * 0.7),
                    r(size * 0.3, size * 0.2, size * 0.6, size * 0.5),
                ]
            }
            _ => {
                // A lens of two monotonic curves, plus a random triangle.
                let t = |rng: &mut Rng| (rng.range(0.0, size), rng.range(0.0, size));
                let (a, b, c) = (t(rng), t(rng), t(rng));
                vec![
                    contour(
                        (0.0, 0.0),
                        vec![quad(size, 0.0, size, size), quad(0.0, size, 0.0, 0.0)],
                    ),
                    contour(a, vec![line(b.0, b.1), line(c.0, c.1)]),
                ]
            }
        }
    }

    /// tiny-skia filling the same device path the way the CPU backend does.
    fn direct(target: &mut Pixmap, f: &FillPath, device: &Matrix, color: Color) {
        let path =
            crate::cpu::path::build(&f.contours, true, |p| device.transform_point(p)).unwrap();
        let paint = Paint { shader: tiny_skia::Shader::SolidColor(color), ..Paint::default() };
        target.fill_path(&path, &paint, crate::cpu::tiny_rule(f.rule), Transform::identity(), None);
    }

    fn fill_path(contours: Vec<Contour>, rule: FillRule, color: u32, alpha: f64) -> FillPath {
        FillPath { fill: KFill::Solid { color, alpha }, rule, contours }
    }

    fn color_of(f: &FillPath) -> Option<Color> {
        crate::cpu::paint::solid_color(&f.fill, &ColorTransform::default())
    }

    #[test]
    fn composite_matches_tiny_skia_for_every_alpha_and_coverage() {
        let mut rng = Rng(0x1234_5678);
        let mut cache = CoverageCache::default();
        let mut seen = [false; 256];
        // Every 8-bit alpha, each with four shapes at random sub-pixel offsets, scales and
        // rotations, over random backdrops.
        for alpha in 1..=255u32 {
            for k in 0..4 {
                let size = rng.range(3.0, 30.0);
                let rule = if rng.next() & 1 == 0 { FillRule::EvenOdd } else { FillRule::NonZero };
                let f = fill_path(
                    shape(k, size, &mut rng),
                    rule,
                    rng.next() & 0xFF_FFFF,
                    f64::from(alpha) / 255.0,
                );
                // Rotated curves turn in y, which the cache leaves to the direct draw.
                let angle = if k == 1 || k == 2 { rng.range(0.0, 6.3) } else { 0.0 };
                let s = rng.range(0.5, 1.5);
                // The shape's centre lands near the frame's centre, so it stays inside.
                let (a, b) = (s * angle.cos(), s * angle.sin());
                let (cx, cy) = (rng.range(38.0, 42.0), rng.range(38.0, 42.0));
                let h = size / 2.0;
                let device = Matrix::new(a, b, -b, a, cx - (a * h - b * h), cy - (b * h + a * h));
                let base = backdrop(80, 80, &mut rng);
                let mut want = base.clone();
                let color = color_of(&f).unwrap();
                direct(&mut want, &f, &device, color);
                let Some(Some(p)) = cache.fill(&f, Some(color), &device, (80, 80)) else {
                    panic!("alpha {alpha}, shape {k}: the cache should take this fill");
                };
                for &c in p.coverage.data.iter() {
                    seen[usize::from(c)] = true;
                }
                let mut got = base.clone();
                composite(&mut got, &p, None);
                assert!(got.data() == want.data(), "alpha {alpha}, shape {k}");
            }
        }
        // tiny-skia supersamples 4 × 4, so partial coverage comes in sixteenths, less one
        // where the last of the four sub-rows is full (`AlphaRuns`' 63): these cases meet
        // every one of those values.
        let partial: Vec<usize> = (1..255).filter(|&c| seen[c]).collect();
        let reachable: Vec<usize> =
            (1..255).filter(|&c| c % 16 == 0 || (c % 16 == 15 && c > 48)).collect();
        assert_eq!(partial, reachable, "partial coverage values met");
    }

    #[test]
    fn whole_pixel_moves_share_one_coverage_and_stay_exact() {
        let mut rng = Rng(77);
        let mut cache = CoverageCache::default();
        let f = fill_path(vec![circle(13.0, 18.5, 12.0)], FillRule::EvenOdd, 0x3366FF, 1.0);
        let color = color_of(&f).unwrap();
        // Positions across many `f32` binades (each a coarser grid), up to tiny-skia's
        // largest untiled frame.
        let moves = [(0, 0), (1, 0), (7, 3), (40, 2), (100, 30), (3, 60), (250, 7)]
            .into_iter()
            .chain([500, 1000, 1013, 2040, 4090, 8150].map(|x| (x, 11)));
        let (fw, fh) = (8191, 100);
        let base = backdrop(fw, fh, &mut rng);
        for (dx, dy) in moves {
            let device = Matrix::translation(2.35 + f64::from(dx), 4.6 + f64::from(dy));
            let mut want = base.clone();
            direct(&mut want, &f, &device, color);
            let Some(Some(p)) = cache.fill(&f, Some(color), &device, (fw, fh)) else { panic!() };
            let mut got = base.clone();
            composite(&mut got, &p, None);
            assert!(got.data() == want.data(), "moved by ({dx}, {dy})");
        }
        // Different `f32` bits, one fixed-point key: every position shares one coverage.
        assert_eq!(cache.len(), 1);
    }

    #[test]
    fn rows_limit_what_is_touched() {
        let mut rng = Rng(5);
        let mut cache = CoverageCache::default();
        let f = fill_path(vec![circle(10.0, 10.0, 9.0)], FillRule::EvenOdd, 0xFF8800, 0.6);
        let device = Matrix::translation(3.3, 2.7);
        let Some(Some(p)) = cache.fill(&f, color_of(&f), &device, (30, 30)) else { panic!() };
        let before = backdrop(30, 30, &mut rng);
        let mut all = before.clone();
        composite(&mut all, &p, None);
        let mut part = before.clone();
        composite(&mut part, &p, Some((8, 13)));
        assert_rows_only(&before, &all, &part, (8, 13));
    }

    #[test]
    fn fills_tiny_skia_would_clip_chop_or_skip_are_drawn_directly() {
        let mut cache = CoverageCache::default();
        let take = |cache: &mut CoverageCache, contours: Vec<Contour>, device: Matrix| {
            let f = fill_path(contours, FillRule::EvenOdd, 0x102030, 1.0);
            cache.fill(&f, color_of(&f), &device, (50, 50)).is_some()
        };
        let at = |x, y| Matrix::translation(x, y);
        assert!(take(&mut cache, vec![circle(5.0, 5.0, 4.0)], at(10.0, 10.0)));
        // Touching or crossing the frame's edge: tiny-skia clips.
        assert!(!take(&mut cache, vec![circle(5.0, 5.0, 4.0)], at(-2.0, 10.0)));
        assert!(!take(&mut cache, vec![circle(5.0, 5.0, 4.0)], at(41.5, 10.0)));
        assert!(!take(&mut cache, vec![circle(5.0, 5.0, 4.0)], at(10.0, 42.0)));
        // A curve with a y extremum inside: tiny-skia chops it in `f32`.
        assert!(!take(
            &mut cache,
            vec![contour((0.0, 0.0), vec![quad(5.0, 10.0, 10.0, 0.0)])],
            at(10.0, 10.0)
        ));
        // Cubic curves and lines too thin to fill.
        let cubic = PathSegment::Cubic {
            ctrl1: Point::new(3.0, 8.0),
            ctrl2: Point::new(6.0, 8.0),
            to: Point::new(9.0, 0.0),
        };
        assert!(!take(&mut cache, vec![contour((0.0, 0.0), vec![cubic])], at(10.0, 10.0)));
        assert!(!take(&mut cache, vec![contour((0.0, 0.0), vec![line(9.0, 0.0)])], at(10.0, 10.0)));
        // Larger than the cache takes.
        let big = vec![contour((0.0, 0.0), vec![line(300.0, 0.0), line(300.0, 5.0)])];
        let f = fill_path(big, FillRule::EvenOdd, 0, 1.0);
        assert!(cache.fill(&f, color_of(&f), &at(1.0, 1.0), (400, 400)).is_none());
        // A transparent colour draws nothing, and gradient fills are not taken.
        let f = fill_path(vec![circle(5.0, 5.0, 4.0)], FillRule::EvenOdd, 0, 0.0);
        assert!(matches!(cache.fill(&f, color_of(&f), &at(10.0, 10.0), (50, 50)), Some(None)));
        assert!(cache.fill(&f, None, &at(10.0, 10.0), (50, 50)).is_none());
    }

    #[test]
    fn a_sprite_scene_is_drawn_through_the_cache() {
        use kinetica_core::Stage;
        let mut stage: Stage = Stage::new(200.0, 150.0);
        let root = stage.root();
        let mut rng = Rng(9);
        for _ in 0..50 {
            let s = stage.create_sprite();
            let o = stage.get_mut(s).unwrap();
            o.set_position(rng.range(0.0, 170.0), rng.range(0.0, 110.0));
            let g = o.graphics_mut();
            g.begin_fill(0x3366FF, 1.0);
            g.draw_circle(13.0, 18.5, 12.0);
            g.end_fill();
            stage.add_child(root, s).unwrap();
        }
        let list = stage.render_list();
        let mut r = crate::cpu::CpuRenderer::with_threads(1);
        let mut pm = Pixmap::new(200, 150).unwrap();
        r.draw(&list, &mut pm, &Matrix::IDENTITY);
        let plan = r.plan(&list, &Matrix::IDENTITY, (200, 150));
        assert_eq!(plan.items.len(), 50);
        assert!(plan.items.iter().all(Option::is_some), "every circle is drawn from coverage");
        let held = r.cache.as_ref().map_or(0, CoverageCache::len);
        assert!((1..=50).contains(&held), "{held} coverages");
    }

    #[test]
    fn strokes_and_large_fills_are_drawn_from_frame_coverage() {
        use kinetica_core::Stage;
        let mut stage: Stage = Stage::new(300.0, 200.0);
        let root = stage.root();
        let mut rng = Rng(21);
        let shape = |stage: &mut Stage| {
            let s = stage.create_shape();
            stage.add_child(root, s).unwrap();
            s
        };
        // Ten 2-px curves across the frame, one too thin (a hairline), one large cubic fill
        // and one gradient fill (tiny-skia's).
        for _ in 0..10 {
            let s = shape(&mut stage);
            let g = stage.get_mut(s).unwrap().graphics_mut();
            g.line_style(2.0, 0x3366FF, 1.0);
            g.move_to(rng.range(5.0, 295.0), rng.range(5.0, 195.0));
            g.curve_to(rng.range(5.0, 295.0), rng.range(5.0, 195.0), 150.0, 100.0);
        }
        let s = shape(&mut stage);
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.line_style(0.0, 0, 1.0);
        g.move_to(10.0, 10.0);
        g.line_to(200.0, 150.0);
        let s = shape(&mut stage);
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_fill(0xFF0000, 0.5);
        g.move_to(10.0, 10.0);
        g.cubic_curve_to(290.0, 10.0, 290.0, 190.0, 10.0, 190.0);
        g.end_fill();
        let s = shape(&mut stage);
        let g = stage.get_mut(s).unwrap().graphics_mut();
        g.begin_gradient_fill(
            kinetica_core::graphics::GradientType::Linear,
            &[0, 0xFFFFFF],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &kinetica_core::graphics::GradientOptions::default(),
        );
        g.draw_rect(20.0, 20.0, 50.0, 50.0);
        g.end_fill();
        let list = stage.render_list();
        let mut r = crate::cpu::CpuRenderer::with_threads(2);
        let plan = r.plan(&list, &Matrix::IDENTITY, (300, 200));
        assert_eq!(plan.items.len(), 13);
        assert_eq!(plan.frame_items(), 11, "the ten curves and the cubic fill");
        assert!(plan.items[10].is_none(), "the hairline is tiny-skia's");
        assert!(plan.items[12].is_none(), "the gradient is tiny-skia's");
        assert!(plan.spans[..11].iter().all(|s| !s.runs.is_empty()));
        // Off, every item is drawn directly.
        r.set_raster_cache(false);
        let plan = r.plan(&list, &Matrix::IDENTITY, (300, 200));
        assert_eq!(plan.frame_items(), 0);
        assert!(plan.items.iter().all(Option::is_none));
    }

    #[test]
    fn idle_coverage_is_dropped_and_the_budget_holds() {
        let mut cache = CoverageCache::default();
        let f = |r: f64| fill_path(vec![circle(r, r, r)], FillRule::EvenOdd, 0, 1.0);
        for k in 0..50 {
            let f = f(2.0 + f64::from(k) * 0.1);
            assert!(
                cache.fill(&f, color_of(&f), &Matrix::translation(1.0, 1.0), (50, 50)).is_some()
            );
        }
        assert_eq!(cache.len(), 50);
        for _ in 0..=MAX_IDLE_FRAMES + 16 {
            cache.begin_frame();
        }
        assert_eq!(cache.len(), 0, "unused coverage is dropped");
        assert_eq!(cache.bytes, 0);
        // Big fills past the budget are drawn through coverage but not kept.
        let side = 250.0;
        let big = fill_path(
            vec![contour((0.0, 0.0), vec![line(side, 0.0), line(side, side)])],
            FillRule::EvenOdd,
            0,
            1.0,
        );
        let per = (side as usize + 1) * (side as usize + 1);
        for k in 0..(BUDGET_BYTES / per + 20) {
            let device =
                Matrix::translation(1.0 + (k % 200) as f64 / 200.0, 1.0 + (k / 200) as f64 / 200.0);
            assert!(matches!(cache.fill(&big, color_of(&big), &device, (300, 300)), Some(Some(_))));
        }
        assert!(cache.bytes <= BUDGET_BYTES);
    }
}
