//! The CPU backend: draws a render list with tiny-skia, headlessly.

mod aa;
mod blit;
mod coverage;
mod edges;
pub mod filters;
mod paint;
mod path;
mod scan;
#[cfg(test)]
mod testing;

use crate::error::RenderError;
use crate::limits::{self, MAX_FILTER_DEPTH, MAX_FILTERS};
use crate::raster::{self, LayerOf, snap};
use crate::stroke;
use image::RgbaImage;
use kinetica_core::bitmap::{BitmapId, BitmapLibrary};
use kinetica_core::filters::BitmapFilter;
use kinetica_core::graphics::{Fill, FillRule, PathItem};
use kinetica_core::render_list::{RenderContent, RenderItem, RenderList};
use kinetica_core::stage::StageQuality;
use kinetica_core::{ColorTransform, Matrix, Point};
use paint::Source;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::Path as FsPath;
use std::rc::Rc;
use tiny_skia::{Color, FilterQuality, Paint, Pixmap, PixmapPaint, Rect, Transform};

/// Draws render lists into pixels on the CPU.
///
/// It holds no GPU state, and nothing it keeps between frames (band frames, the raster
/// cache) makes a frame depend on earlier ones, so the same list always gives the same
/// pixels, however many threads draw it and whatever the cache holds. Every fast path is
/// byte-exact with tiny-skia's general draw (docs/cpu-backend.md).
///
/// # Threads
///
/// With more than one thread ([`with_threads`](Self::with_threads)) a frame is split into
/// that many horizontal bands of rows, drawn at the same time on rayon's thread pool; each
/// band draws only the items whose device bounds (grown by stroke widths, anti-aliasing and
/// filter reach) touch its rows. Every band draws into a frame of the target's full size, in
/// unchanged device coordinates, and keeps only its own rows: tiny-skia clips paths to the
/// frame and samples shaders at device positions, so an item gives the same bytes in a band
/// as in one whole-frame draw (a band-sized frame with a row offset would round gradients,
/// patterns and clipped edges differently). One thread is the plain single-pass draw.
#[derive(Debug)]
pub struct CpuRenderer {
    threads: usize,
    /// Full-size frames for the bands after the first (which draws into the target itself),
    /// kept between frames so a banded draw allocates nothing once warm.
    scratch: Vec<Pixmap>,
    /// Coverage of solid fills ([`set_raster_cache`](Self::set_raster_cache)); `None` draws
    /// every item straight onto the frame.
    cache: Option<coverage::CoverageCache>,
    /// Buffers of the coverage rasterised per frame, reused between frames.
    spans: Vec<aa::Spans>,
}

/// Most bytes of coverage one frame rasterises ahead of its bands; past it, items are drawn
/// directly (the same pixels), so a frame of many large strokes stays bounded.
const FRAME_BUDGET_BYTES: usize = 64 << 20;

/// Most bytes of coverage buffers kept between frames.
const FRAME_KEEP_BYTES: usize = 16 << 20;

/// Bytes of coverage a thread keeps between fills drawn straight onto the frame.
const DIRECT_KEEP_BYTES: usize = 4 << 20;

/// A solid path to rasterise before the bands draw.
enum Job {
    /// A device-space path filled by `rule`.
    Fill { path: tiny_skia::Path, rule: tiny_skia::FillRule },
    /// A path stroked through `ts`, as tiny-skia's `stroke_path` strokes it.
    Stroke { path: tiny_skia::Path, stroke: tiny_skia::Stroke, ts: Transform },
}

impl Job {
    /// Rasterises the job into `out`; false when it is drawn directly instead (refused by
    /// the scan converter, or past the frame's budget, which `used` counts).
    fn run(
        &self,
        frame: (u32, u32),
        out: &mut aa::Spans,
        used: &std::sync::atomic::AtomicUsize,
    ) -> bool {
        let ok = match self {
            Job::Fill { path, rule } => aa::fill(path, *rule, frame, out),
            Job::Stroke { path, stroke, ts } => match outline(path, stroke, *ts) {
                Some(o) => aa::fill(&o, tiny_skia::FillRule::Winding, frame, out),
                None => {
                    out.clear();
                    true
                }
            },
        };
        let bytes = out.bytes();
        let total = used.fetch_add(bytes, std::sync::atomic::Ordering::Relaxed) + bytes;
        if !ok || total > FRAME_BUDGET_BYTES {
            out.clear();
            return false;
        }
        true
    }
}

impl Default for CpuRenderer {
    fn default() -> Self {
        CpuRenderer::with_threads(default_threads())
    }
}

/// The default thread count: the machine's parallelism, at most 8 (beyond that the rows a
/// band redraws for items crossing its edges outweigh the gain at common stage sizes).
pub(crate) fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get().min(8))
}

/// The largest band count [`CpuRenderer::with_threads`] accepts; more is clamped to it.
pub const MAX_THREADS: usize = 64;

impl CpuRenderer {
    /// A renderer drawing on as many threads as the machine has cores (at most 8).
    #[must_use]
    pub fn new() -> Self {
        CpuRenderer::default()
    }

    /// A renderer drawing each frame in `threads` bands at once (see [Threads](#threads)).
    /// 0 counts as 1, which draws on the calling thread alone; more than [`MAX_THREADS`] is
    /// clamped. The pixels are the same for every count.
    #[must_use]
    pub fn with_threads(threads: usize) -> Self {
        CpuRenderer {
            threads: threads.clamp(1, MAX_THREADS),
            scratch: Vec::new(),
            cache: Some(coverage::CoverageCache::default()),
            spans: Vec::new(),
        }
    }

    /// Turns the raster cache on (the default) or off.
    ///
    /// The cache keeps the anti-aliased coverage of solid fills (lines and quadratic curves,
    /// at most 256 px a side, inside the frame) between frames, keyed by the exact
    /// fixed-point geometry tiny-skia rasterises, relative to whole pixels: a shape that did
    /// not change, drawn under the same linear transform, or many objects with the same
    /// drawing at the same sub-pixel phase, reuse one coverage, as Flash's `cacheAsBitmap`
    /// reuses a shape's pixels. Compositing it repeats tiny-skia's pixel arithmetic, so the
    /// frame is byte-identical to drawing every item straight onto it (docs/cpu-backend.md
    /// says why); off, every item is. Coverage unused for a while is dropped, and the cache
    /// stays under a fixed budget of bytes.
    ///
    /// With it on, solid anti-aliased strokes and the solid fills the cache does not keep are
    /// rasterised once per frame by Kinetica's exact scan converter, in parallel over items,
    /// and each band composites its rows of them; off, they too are drawn by tiny-skia.
    pub fn set_raster_cache(&mut self, on: bool) {
        match (on, self.cache.is_some()) {
            (true, false) => self.cache = Some(coverage::CoverageCache::default()),
            (false, true) => self.cache = None,
            _ => {}
        }
    }

    /// Whether the raster cache is on.
    #[must_use]
    pub fn raster_cache(&self) -> bool {
        self.cache.is_some()
    }

    /// Which top-level items are drawn through cached coverage, made now where the cache has
    /// none (empty with the cache off or without anti-aliasing).
    fn plan(
        &mut self,
        list: &RenderList<'_>,
        view: &Matrix,
        frame: (u32, u32),
    ) -> coverage::FramePlan {
        let spans = std::mem::take(&mut self.spans);
        let Some(cache) = self.cache.as_mut() else {
            return coverage::FramePlan::with_capacity(0, spans);
        };
        if list.quality == StageQuality::Low {
            return coverage::FramePlan::with_capacity(0, spans);
        }
        let n = list.items.len();
        cache.begin_frame();
        // Items inside filtered groups are drawn off-screen with their group.
        let mut depth = vec![0i32; n + 1];
        for g in &list.groups {
            depth[g.start.min(n)] += 1;
            depth[g.end.min(n)] -= 1;
        }
        let memo = BitmapMemo::default();
        let ctx = Context::new(list, view, frame, &memo);
        // Per item, its paths' range of `pending` (`None`: drawn directly).
        let mut items: Vec<Option<(usize, usize)>> = Vec::with_capacity(n);
        let mut pending: Vec<coverage::Pending> = Vec::new();
        let mut jobs: Vec<Job> = Vec::new();
        let mut open = 0;
        for (i, item) in list.items.iter().enumerate() {
            open += depth[i];
            let RenderContent::Graphics { graphics, .. } = item.content else {
                items.push(None);
                continue;
            };
            let device = item.matrix.then(view);
            if open > 0
                || !item.filters.is_empty()
                || !device.is_finite()
                || !limits::drawable(graphics)
            {
                items.push(None);
                continue;
            }
            let ct = &item.color_transform;
            let start = pending.len();
            let mut all = true;
            for p in graphics.paths() {
                let ready = match p {
                    PathItem::Fill(f) => {
                        cache.fill(f, paint::solid_color(&f.fill, ct), &device, frame)
                    }
                    PathItem::Stroke(_) => None,
                };
                if let Some(r) = ready {
                    pending.push(coverage::Pending::Ready(r));
                    continue;
                }
                let job = match p {
                    PathItem::Fill(f) => ctx.fill_job(f, &device, ct),
                    PathItem::Stroke(s) => ctx.stroke_job(s, &device, ct),
                };
                match job {
                    Some(Some((job, color))) => {
                        let index = jobs.len() as u32;
                        jobs.push(job);
                        let color = color.premultiply().to_color_u8();
                        pending.push(coverage::Pending::Job { index, color });
                    }
                    Some(None) => pending.push(coverage::Pending::Ready(None)),
                    None => {
                        all = false;
                        break;
                    }
                }
            }
            if all {
                items.push(Some((start, pending.len())));
            } else {
                pending.truncate(start);
                items.push(None);
            }
        }
        // Every job's coverage, once for the frame, on the renderer's threads.
        let mut spans = spans;
        if spans.len() < jobs.len() {
            spans.resize_with(jobs.len(), aa::Spans::default);
        }
        let budget = std::sync::atomic::AtomicUsize::new(0);
        let done: Vec<bool> = if self.threads > 1 && jobs.len() > 1 {
            use rayon::prelude::*;
            spans[..jobs.len()]
                .par_iter_mut()
                .zip(&jobs)
                .map(|(sp, job)| job.run(frame, sp, &budget))
                .collect()
        } else {
            spans.iter_mut().zip(&jobs).map(|(sp, job)| job.run(frame, sp, &budget)).collect()
        };
        let mut plan = coverage::FramePlan::with_capacity(n, spans);
        for item in items {
            match item {
                Some((a, b)) => plan.push(&pending[a..b], |j| done[j as usize]),
                None => plan.push_direct(),
            }
        }
        plan
    }

    /// Takes the frame's coverage buffers back for the next frame, keeping at most
    /// [`FRAME_KEEP_BYTES`] of them.
    fn keep_spans(&mut self, plan: coverage::FramePlan) {
        let mut spans = plan.spans;
        // Past the budget, buffers are let go one by one, so a large scene still reuses most.
        let mut kept = 0;
        for s in &mut spans {
            let bytes = s.held_bytes();
            if kept + bytes > FRAME_KEEP_BYTES {
                *s = aa::Spans::default();
            } else {
                kept += bytes;
            }
        }
        self.spans = spans;
    }

    /// How many bands a frame is drawn in at once.
    #[must_use]
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Sets the band count, as [`with_threads`](Self::with_threads).
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.clamp(1, MAX_THREADS);
        self.scratch.truncate(self.threads - 1);
    }

    /// Renders `list` at the stage's size on its background colour.
    ///
    /// # Errors
    /// [`RenderError::InvalidSize`] when the stage is empty or larger than
    /// [`MAX_DIMENSION`](crate::MAX_DIMENSION) on a side.
    pub fn render(&mut self, list: &RenderList<'_>) -> Result<RgbaImage, RenderError> {
        self.render_scaled(list, 1.0)
    }

    /// Renders `list` with every length multiplied by `scale` (2 gives a crisp 2× screenshot).
    ///
    /// # Errors
    /// [`RenderError::InvalidScale`] for a scale that is not positive and finite, and
    /// [`RenderError::InvalidSize`] as for [`render`](Self::render), after scaling.
    pub fn render_scaled(
        &mut self,
        list: &RenderList<'_>,
        scale: f64,
    ) -> Result<RgbaImage, RenderError> {
        let ((w, h), view) = raster::scaled_view(list, scale)?;
        let mut pixmap = Pixmap::new(w, h)
            .ok_or(RenderError::InvalidSize { width: w.into(), height: h.into() })?;
        self.draw(list, &mut pixmap, &view);
        Ok(raster::to_image(pixmap))
    }

    /// Renders `list` and writes it as a PNG file.
    ///
    /// # Errors
    /// As [`render`](Self::render), or [`RenderError::Image`] if the file cannot be written.
    pub fn render_png(
        &mut self,
        list: &RenderList<'_>,
        path: impl AsRef<FsPath>,
    ) -> Result<(), RenderError> {
        self.render(list)?.save(path)?;
        Ok(())
    }

    /// Fills `target` with the background and draws every item, mapping stage coordinates
    /// through `view`. Items whose matrix collapses or holds non-finite numbers are skipped.
    pub fn draw(&mut self, list: &RenderList<'_>, target: &mut Pixmap, view: &Matrix) {
        let (r, g, b) = kinetica_core::geom::color::extract24(list.background);
        target.fill(Color::from_rgba8(r as u8, g as u8, b as u8, 255));
        self.draw_over(list, target, view);
    }

    /// Draws every item over what `target` already holds (no background), mapping stage
    /// coordinates through `view`.
    pub fn draw_over(&mut self, list: &RenderList<'_>, target: &mut Pixmap, view: &Matrix) {
        let (w, h) = (target.width(), target.height());
        // Bands thinner than this redraw too much of the items crossing their edges.
        const MIN_BAND_ROWS: u32 = 16;
        let bands = (self.threads as u32).min(h / MIN_BAND_ROWS).max(1);
        let plan_owned = self.plan(list, view, (w, h));
        let plan = &plan_owned;
        let exact = self.cache.is_some();
        if bands == 1 || list.items.is_empty() {
            draw_band(list, target, view, None, plan, exact);
            self.keep_spans(plan_owned);
            return;
        }
        let edges: Vec<u32> = (0..=bands).map(|k| k * h / bands).collect();
        self.scratch.retain(|p| p.width() == w && p.height() == h);
        while self.scratch.len() < bands as usize - 1 {
            match Pixmap::new(w, h) {
                Some(p) => self.scratch.push(p),
                // No memory for another frame: fewer bands still give the same pixels.
                None => break,
            }
        }
        let bands = self.scratch.len() + 1;
        let edges: Vec<u32> = if bands == edges.len() - 1 {
            edges
        } else {
            (0..=bands as u32).map(|k| k * h / bands as u32).collect()
        };
        let row_bytes = w as usize * 4;
        // Each scratch frame starts with its band's rows of the target (what the items are
        // drawn over); the rest of it is never read back, so it is left as it is.
        for (k, pm) in self.scratch.iter_mut().enumerate() {
            let (a, b) = (edges[k + 1] as usize * row_bytes, edges[k + 2] as usize * row_bytes);
            pm.data_mut()[a..b].copy_from_slice(&target.data()[a..b]);
        }
        {
            let mut jobs: Vec<(&mut Pixmap, (u32, u32))> = Vec::with_capacity(bands);
            jobs.push((&mut *target, (edges[0], edges[1])));
            for (k, pm) in self.scratch.iter_mut().enumerate() {
                jobs.push((pm, (edges[k + 1], edges[k + 2])));
            }
            use rayon::prelude::*;
            jobs.into_par_iter()
                .for_each(|(pm, rows)| draw_band(list, pm, view, Some(rows), plan, exact));
        }
        for (k, pm) in self.scratch.iter().enumerate() {
            let (a, b) = (edges[k + 1] as usize * row_bytes, edges[k + 2] as usize * row_bytes);
            target.data_mut()[a..b].copy_from_slice(&pm.data()[a..b]);
        }
        self.keep_spans(plan_owned);
    }

    /// The CPU-filtered pixels of one filtered item or group, as a premultiplied pixmap and
    /// the target pixel of its top-left corner, for a `(width, height)` target seen through
    /// `view`. `None` when nothing would be drawn, or the region passes
    /// [`MAX_FILTER_PIXELS`]. The GPU backend draws the filters it cannot run itself with
    /// this, so both backends' filters are the same pixels.
    ///
    /// With `run_filters` false the layer is the same region unfiltered (filters of items
    /// and groups nested inside a group still run), for a backend that runs the outer
    /// filters itself.
    #[cfg_attr(not(feature = "gpu"), allow(dead_code))]
    pub(crate) fn filtered_layer(
        &self,
        list: &RenderList<'_>,
        view: &Matrix,
        target: (u32, u32),
        of: LayerOf,
        run_filters: bool,
    ) -> Option<(i32, i32, Pixmap)> {
        let memo = BitmapMemo::default();
        // With the raster cache off, every fill is tiny-skia's here too.
        let ctx =
            Context { exact: self.cache.is_some(), ..Context::new(list, view, target, &memo) };
        let (x0, y0, pm) = match of {
            LayerOf::Item(i) => {
                let item = list.items.get(i)?;
                let device = item.matrix.then(view);
                ctx.filtered_layer(target, item, &device, run_filters)?
            }
            LayerOf::Group(g) => {
                let group = list.groups.get(g)?;
                let mut next = g + 1;
                ctx.group_layer(target, list, group, &mut next, view, run_filters).ok()?
            }
        };
        Some((x0 as i32, y0 as i32, pm))
    }
}

/// Draws every item of `list` that can touch target rows `rows` (all items when `None`)
/// over `target`, items that `plan` holds through their cached coverage.
fn draw_band(
    list: &RenderList<'_>,
    target: &mut Pixmap,
    view: &Matrix,
    rows: Option<(u32, u32)>,
    plan: &coverage::FramePlan,
    exact: bool,
) {
    let memo = BitmapMemo::default();
    let ctx = Context {
        rows,
        plan,
        exact,
        ..Context::new(list, view, (target.width(), target.height()), &memo)
    };
    let mut next_group = 0;
    ctx.range(target, list, 0..list.items.len(), &mut next_group, view);
}

/// Premultiplied copies of the BitmapData one draw call shows without a colour transform,
/// converted once per bitmap however many objects and fills show it. It lives for one draw,
/// so a changed bitmap can never be drawn stale.
#[derive(Default)]
struct BitmapMemo(RefCell<HashMap<BitmapId, Rc<Pixmap>>>);

#[derive(Clone, Copy)]
struct Context<'a> {
    anti_alias: bool,
    bitmaps: &'a BitmapLibrary,
    memo: &'a BitmapMemo,
    view_scale: f64,
    clip: Option<Rect>,
    /// How many filtered groups enclose what is being drawn ([`MAX_FILTER_DEPTH`]).
    depth: usize,
    /// The band of target rows (top, one past the bottom) this context keeps: items that
    /// cannot touch it are skipped. `None` draws everything (whole frames, off-screen
    /// layers).
    rows: Option<(u32, u32)>,
    /// The top-level items drawn through cached coverage ([`coverage::NO_PLAN`] off-screen
    /// and with the cache off).
    plan: &'a coverage::FramePlan,
    /// Whether solid anti-aliased fills and strokes are rasterised by Kinetica's exact
    /// scan converter ([`aa`]) and composited per touched pixel, rather than by tiny-skia
    /// (same bytes; off with the raster cache, so the two can be compared).
    exact: bool,
}

thread_local! {
    /// Coverage of the solid fill or stroke being drawn directly, kept between draws.
    static DIRECT_SPANS: RefCell<aa::Spans> = RefCell::new(aa::Spans::default());
}

impl<'a> Context<'a> {
    fn new<'l: 'a>(
        list: &RenderList<'l>,
        view: &Matrix,
        (w, h): (u32, u32),
        memo: &'a BitmapMemo,
    ) -> Context<'a> {
        Context {
            anti_alias: list.quality != StageQuality::Low,
            bitmaps: list.bitmaps,
            memo,
            view_scale: raster::view_scale(view),
            clip: Rect::from_xywh(0.0, 0.0, w as f32, h as f32),
            depth: 0,
            rows: None,
            plan: &coverage::NO_PLAN,
            exact: true,
        }
    }

    /// Draws device-space `path` in solid `color` through the exact scan converter; false
    /// when it refuses the path (it is then drawn by tiny-skia).
    fn exact_fill(
        &self,
        target: &mut Pixmap,
        path: &tiny_skia::Path,
        rule: tiny_skia::FillRule,
        color: Color,
    ) -> bool {
        if !self.exact || !self.anti_alias {
            return false;
        }
        let frame = (target.width(), target.height());
        DIRECT_SPANS.with(|spans| {
            let mut spans = spans.borrow_mut();
            if !aa::fill(path, rule, frame, &mut spans) {
                return false;
            }
            let color = color.premultiply().to_color_u8();
            coverage::composite_spans(target, &spans, color, self.rows);
            // One huge fill must not pin its coverage on this thread for good.
            if spans.held_bytes() > DIRECT_KEEP_BYTES {
                *spans = aa::Spans::default();
            }
            true
        })
    }

    /// The bitmap under `key` as premultiplied pixels through `ct`; shared within this draw
    /// when `ct` is the identity.
    fn bitmap(&self, key: BitmapId, ct: &ColorTransform) -> Option<Rc<Pixmap>> {
        let data = self.bitmaps.get(key)?;
        if !ct.is_identity() {
            return paint::bitmap_pixmap(data, ct).map(Rc::new);
        }
        if let Some(pm) = self.memo.0.borrow().get(&key) {
            return Some(Rc::clone(pm));
        }
        let pm = Rc::new(paint::bitmap_pixmap(data, ct)?);
        self.memo.0.borrow_mut().insert(key, Rc::clone(&pm));
        Some(pm)
    }

    fn item(&self, target: &mut Pixmap, item: &RenderItem<'_>, device: &Matrix) {
        if let RenderContent::Graphics { graphics, .. } = item.content
            && !limits::drawable(graphics)
        {
            return;
        }
        if item.filters.is_empty() || item.filters.len() > MAX_FILTERS {
            self.content(target, item, device);
        } else {
            self.filtered(target, item, device);
        }
    }

    /// Draws `items[range]`, each filtered container's branch in it as one off-screen group.
    /// `next_group` is the first group not yet drawn.
    fn range(
        &self,
        target: &mut Pixmap,
        list: &RenderList<'_>,
        range: std::ops::Range<usize>,
        next_group: &mut usize,
        view: &Matrix,
    ) {
        let mut i = range.start;
        while i < range.end {
            if let Some(g) = list.groups.get(*next_group).filter(|g| g.start == i) {
                *next_group += 1;
                // Past the depth limit (or the filter count limit) a group's items are drawn
                // here, unfiltered, and its inner groups are passed over the same way.
                if g.end > g.start
                    && self.depth < MAX_FILTER_DEPTH
                    && g.filters.len() <= MAX_FILTERS
                {
                    self.group(target, list, g, next_group, view);
                    i = g.end;
                }
                continue;
            }
            if let Some(ops) = self.plan.item(i) {
                for op in ops {
                    self.plan.draw(target, op, self.rows);
                }
                i += 1;
                continue;
            }
            let item = &list.items[i];
            let device = item.matrix.then(view);
            if device.is_finite() && self.touches_band(item, &device) {
                self.item(target, item, &device);
            }
            i += 1;
        }
    }

    /// Whether `item`, drawn through `device`, can touch this context's band of rows: its
    /// device bounds grown by every stroke's reach, two pixels of anti-aliasing and its
    /// filters' reach. Anything that cannot be bounded (text, whose glyphs may leave the
    /// field's box) counts as touching, so culling never drops pixels.
    fn touches_band(&self, item: &RenderItem<'_>, device: &Matrix) -> bool {
        let Some((top, bottom)) = self.rows else { return true };
        let local = match item.content {
            RenderContent::Graphics { graphics, .. } => graphics.rect(),
            RenderContent::Bitmap(_) => content_bounds(item),
            RenderContent::Text(_) => return true,
        };
        let Some(mut dev) = local.and_then(|r| device_rect(&r, device)) else { return true };
        let pad = item_pad(item, device, self.view_scale);
        dev.inflate(pad, pad);
        if !item.filters.is_empty() && item.filters.len() <= MAX_FILTERS {
            let scaled: Vec<_> =
                item.filters.iter().map(|f| raster::scaled_filter(f, self.view_scale)).collect();
            dev = BitmapFilter::list_reach(&scaled).grow(dev);
        }
        if !(dev.y.is_finite() && dev.height.is_finite()) {
            return true;
        }
        dev.bottom() >= f64::from(top) && dev.y <= f64::from(bottom)
    }

    /// Draws a filtered container's branch off-screen and runs its filters on the result.
    fn group(
        &self,
        target: &mut Pixmap,
        list: &RenderList<'_>,
        g: &kinetica_core::render_list::FilterGroup<'_>,
        next_group: &mut usize,
        view: &Matrix,
    ) {
        let size = (target.width(), target.height());
        match self.group_layer(size, list, g, next_group, view, true) {
            Ok((x0, y0, pm)) => composite(target, x0, y0, &pm, self.rows),
            // Nothing to filter, or past the size limit: the branch is drawn unfiltered
            // (still consuming its inner groups), as Flash drops filters it cannot hold.
            Err(next) => {
                *next_group = next;
                self.range(target, list, g.start..g.end, next_group, view);
            }
        }
    }

    /// The filtered pixels of a group and their top-left target pixel; `Err` (with the
    /// inner-group counter to restart from) when there is no region to filter.
    fn group_layer(
        &self,
        target: (u32, u32),
        list: &RenderList<'_>,
        g: &kinetica_core::render_list::FilterGroup<'_>,
        next_group: &mut usize,
        view: &Matrix,
        run_filters: bool,
    ) -> Result<(f64, f64, Pixmap), usize> {
        let filters: Vec<_> =
            g.filters.iter().map(|f| raster::scaled_filter(f, self.view_scale)).collect();
        // What the branch draws, grown by the filters inside it (items' and inner groups').
        let mut inner = kinetica_core::filters::Reach::default();
        let mut bounds: Option<kinetica_core::Rectangle> = None;
        for item in &list.items[g.start..g.end] {
            let device = item.matrix.then(view);
            let Some(b) = content_bounds(item).and_then(|r| device_rect(&r, &device)) else {
                continue;
            };
            let scaled: Vec<_> =
                item.filters.iter().map(|f| raster::scaled_filter(f, self.view_scale)).collect();
            let grown = BitmapFilter::list_reach(&scaled).grow(b);
            bounds = Some(bounds.map_or(grown, |u| u.union(&grown)));
        }
        // Only inner groups that will be filtered grow the region; the scan stops at the
        // depth limit so deep chains stay linear.
        let mut open_ends: Vec<usize> = Vec::new();
        for inner_group in list.groups[*next_group..].iter().take_while(|x| x.start < g.end) {
            while open_ends.last().is_some_and(|&end| inner_group.start >= end) {
                open_ends.pop();
            }
            if self.depth + 1 + open_ends.len() >= MAX_FILTER_DEPTH {
                break;
            }
            open_ends.push(inner_group.end);
            if inner_group.filters.len() > MAX_FILTERS {
                continue;
            }
            let scaled: Vec<_> = inner_group
                .filters
                .iter()
                .map(|f| raster::scaled_filter(f, self.view_scale))
                .collect();
            inner = inner.then(BitmapFilter::list_reach(&scaled));
        }
        let reach = BitmapFilter::list_reach(&filters);
        let off = bounds.and_then(|mut dev| {
            dev = inner.grow(dev);
            dev.inflate(2.0, 2.0);
            offscreen(target, dev, reach, &filters)
        });
        let Some((x0, y0, mut pm)) = off else { return Err(*next_group) };
        let sub = Context {
            clip: Rect::from_xywh(0.0, 0.0, pm.width() as f32, pm.height() as f32),
            depth: self.depth + 1,
            rows: None,
            plan: &coverage::NO_PLAN,
            ..*self
        };
        let local_view = view.then(&Matrix::translation(-x0, -y0));
        sub.range(&mut pm, list, g.start..g.end, next_group, &local_view);
        if run_filters {
            let origin = g.matrix.then(&local_view).transform_point(Point::new(0.0, 0.0));
            let mut layer = filters::Layer::from_pixmap(&pm);
            for f in &filters {
                filters::apply(&mut layer, f, origin, self.view_scale);
            }
            layer.write_pixmap(&mut pm);
        }
        Ok((x0, y0, pm))
    }

    /// Draws the item off-screen into its device bounds grown by the filters' reach, runs
    /// the filters there in list order, and composites the result.
    ///
    /// Filter lengths scale with the view (a 2× screenshot looks the same) but not with the
    /// object's own scale, as in Flash. The off-screen region is clipped to what can reach
    /// the target; when it would still exceed [`MAX_FILTER_PIXELS`], the item is drawn
    /// without filters, as Flash drops filters past its bitmap limit.
    fn filtered(&self, target: &mut Pixmap, item: &RenderItem<'_>, device: &Matrix) {
        match self.filtered_layer((target.width(), target.height()), item, device, true) {
            Some((x0, y0, pm)) => composite(target, x0, y0, &pm, self.rows),
            None => self.content(target, item, device),
        }
    }

    /// The item drawn off-screen and filtered, with its top-left target pixel.
    fn filtered_layer(
        &self,
        target: (u32, u32),
        item: &RenderItem<'_>,
        device: &Matrix,
        run_filters: bool,
    ) -> Option<(f64, f64, Pixmap)> {
        let mut dev = content_bounds(item).and_then(|r| device_rect(&r, device))?;
        dev.inflate(2.0, 2.0);
        let filters: Vec<_> =
            item.filters.iter().map(|f| raster::scaled_filter(f, self.view_scale)).collect();
        let reach = BitmapFilter::list_reach(&filters);
        let (x0, y0, mut pm) = offscreen(target, dev, reach, &filters)?;
        let sub = Context {
            clip: Rect::from_xywh(0.0, 0.0, pm.width() as f32, pm.height() as f32),
            rows: None,
            plan: &coverage::NO_PLAN,
            ..*self
        };
        let local_device = device.then(&Matrix::translation(-x0, -y0));
        sub.content(&mut pm, item, &local_device);
        if run_filters {
            let mut layer = filters::Layer::from_pixmap(&pm);
            let origin = local_device.transform_point(Point::new(0.0, 0.0));
            for f in &filters {
                filters::apply(&mut layer, f, origin, self.view_scale);
            }
            layer.write_pixmap(&mut pm);
        }
        Some((x0, y0, pm))
    }

    fn content(&self, target: &mut Pixmap, item: &RenderItem<'_>, device: &Matrix) {
        let ct = &item.color_transform;
        match item.content {
            RenderContent::Graphics { graphics, .. } => {
                for p in graphics.paths() {
                    match p {
                        PathItem::Fill(f) => self.fill(target, f, device, ct),
                        PathItem::Stroke(s) => self.stroke(target, s, device, ct),
                    }
                }
            }
            RenderContent::Bitmap(b) => {
                let Some(pm) = self.bitmap(b.id, ct) else { return };
                let quality =
                    if b.smoothing { FilterQuality::Bilinear } else { FilterQuality::Nearest };
                let paint = PixmapPaint { quality, ..PixmapPaint::default() };
                let placed = snap(device, b.pixel_snapping);
                let rect = kinetica_core::Rectangle::new(
                    0.0,
                    0.0,
                    f64::from(pm.width()),
                    f64::from(pm.height()),
                );
                if !device_rect(&rect, &placed).is_some_and(|r| limits::in_range(&r)) {
                    return;
                }
                self.draw_pixmap(target, &pm, &paint, &placed);
            }
            RenderContent::Text(t) => self.text(target, t, device, ct),
        }
    }

    /// Rasterises the field's glyphs at the device scale, so text stays crisp when scaled,
    /// and draws the tinted mask through the rest of the device transform.
    fn text(
        &self,
        target: &mut Pixmap,
        t: &kinetica_core::text::TextField,
        device: &Matrix,
        ct: &ColorTransform,
    ) {
        let scale = raster::text_raster_scale(device);
        let Some(mask) = t.rasterize(scale) else { return };
        let Some(pm) = paint::mask_pixmap(&mask, ct.apply(0xFF00_0000 | t.text_color())) else {
            return;
        };
        let placed = raster::text_placement(t, scale, device);
        let rect =
            kinetica_core::Rectangle::new(0.0, 0.0, f64::from(pm.width()), f64::from(pm.height()));
        if !device_rect(&rect, &placed).is_some_and(|r| limits::in_range(&r)) {
            return;
        }
        let paint = PixmapPaint { quality: FilterQuality::Bilinear, ..PixmapPaint::default() };
        self.draw_pixmap(target, &pm, &paint, &placed);
    }

    /// Draws premultiplied `pm` through `placed`: a direct blit ([`blit`]) when that only
    /// moves it by whole pixels, which is byte-exact with tiny-skia's pattern draw and
    /// skips its shader pipeline; tiny-skia's pattern draw otherwise.
    fn draw_pixmap(&self, target: &mut Pixmap, pm: &Pixmap, paint: &PixmapPaint, placed: &Matrix) {
        let ts = paint::transform(placed);
        match blit::whole_pixel_offset(&ts) {
            Some(at)
                if paint.opacity == 1.0 && paint.blend_mode == tiny_skia::BlendMode::SourceOver =>
            {
                blit::blit(&mut target.as_mut(), pm.as_ref(), at, self.rows);
            }
            _ => target.draw_pixmap(0, 0, pm.as_ref(), paint, ts, None),
        }
    }

    fn paint<'s>(&self, source: &'s Source, path_transform: &Matrix) -> Option<Paint<'s>> {
        Some(Paint {
            shader: source.shader(path_transform)?,
            anti_alias: self.anti_alias,
            ..Paint::default()
        })
    }

    fn source(
        &self,
        fill: &Fill,
        device: &Matrix,
        ct: &ColorTransform,
        area: Rect,
    ) -> Option<Source> {
        let area = self.clip.and_then(|c| c.intersect(&area))?;
        Source::new(fill, device, ct, area, |b| self.bitmap(b.bitmap, ct))
    }

    /// The device path of fill `f` and its paint source; `None` when nothing is drawn.
    fn fill_setup(
        &self,
        f: &kinetica_core::graphics::FillPath,
        device: &Matrix,
        ct: &ColorTransform,
    ) -> Option<(tiny_skia::Path, Source)> {
        let path = path::build(&f.contours, true, |p| device.transform_point(p))?;
        if !limits::rect_in_range(&path.bounds()) {
            return None;
        }
        let source = self.source(&f.fill, device, ct, path.bounds())?;
        Some((path, source))
    }

    fn fill(
        &self,
        target: &mut Pixmap,
        f: &kinetica_core::graphics::FillPath,
        device: &Matrix,
        ct: &ColorTransform,
    ) {
        let Some((path, source)) = self.fill_setup(f, device, ct) else { return };
        let Some(paint) = self.paint(&source, &Matrix::IDENTITY) else { return };
        let rule = tiny_rule(f.rule);
        if self.anti_alias {
            if let Source::Solid(c) = source
                && self.exact_fill(target, &path, rule, c)
            {
                return;
            }
            target.fill_path(&path, &paint, rule, Transform::identity(), None);
        } else {
            scan::fill(target, &path, rule, &paint);
        }
    }

    /// Fill `f` as a job for the frame's rasterisation pass, with its colour: `Some(None)`
    /// when it draws nothing, `None` when it is not a solid fill. Only anti-aliased frames
    /// are planned.
    fn fill_job(
        &self,
        f: &kinetica_core::graphics::FillPath,
        device: &Matrix,
        ct: &ColorTransform,
    ) -> Option<Option<(Job, Color)>> {
        paint::solid_color(&f.fill, ct)?;
        let Some((path, source)) = self.fill_setup(f, device, ct) else { return Some(None) };
        let Source::Solid(c) = source else { return None };
        Some(Some((Job::Fill { path, rule: tiny_rule(f.rule) }, c)))
    }

    /// What stroke `s` draws through `device`: its path, stroke, the transform from the
    /// path to device space and the paint source; `None` when nothing is drawn.
    fn stroke_setup(
        &self,
        s: &kinetica_core::graphics::StrokePath,
        device: &Matrix,
        ct: &ColorTransform,
    ) -> Option<(tiny_skia::Path, stroke::StrokePlan, Matrix, Source)> {
        let plan = stroke::plan(&s.style, device, self.view_scale);
        let width = f64::from(plan.stroke.width);
        let (built, path_transform) = if plan.device_space {
            let map = |p: Point| {
                let q = device.transform_point(p);
                if s.style.pixel_hinting { stroke::hint(q, width) } else { q }
            };
            (path::build(&s.contours, false, map), Matrix::IDENTITY)
        } else {
            (path::build(&s.contours, false, |p| p), *device)
        };
        let path = built?;
        // The paint must cover the stroke's outline in device space.
        let reach = if plan.device_space {
            width.max(1.0)
        } else {
            width * (device.a.hypot(device.b).max(device.c.hypot(device.d)))
        };
        let bounds = path.bounds().transform(paint::transform(&path_transform))?;
        let pad = (reach / 2.0 + 1.0) as f32
            * if s.style.joints == kinetica_core::graphics::JointStyle::Miter {
                s.style.miter_limit as f32
            } else {
                1.0
            };
        let area = Rect::from_ltrb(
            bounds.left() - pad,
            bounds.top() - pad,
            bounds.right() + pad,
            bounds.bottom() + pad,
        )?;
        if !limits::rect_in_range(&area) {
            return None;
        }
        let source = self.source(&s.paint, device, ct, area)?;
        Some((path, plan, path_transform, source))
    }

    fn stroke(
        &self,
        target: &mut Pixmap,
        s: &kinetica_core::graphics::StrokePath,
        device: &Matrix,
        ct: &ColorTransform,
    ) {
        let Some((path, plan, path_transform, source)) = self.stroke_setup(s, device, ct) else {
            return;
        };
        let ts = paint::transform(&path_transform);
        if !self.anti_alias && plan.stroke.width > 0.0 {
            // Without anti-aliasing a stroke is its outline filled by the same pixel-centre
            // rule as fills (hairlines keep tiny-skia's 1-px line algorithm).
            let Some(outline) = outline(&path, &plan.stroke, ts) else { return };
            let Some(paint) = self.paint(&source, &Matrix::IDENTITY) else { return };
            scan::fill(target, &outline, tiny_skia::FillRule::Winding, &paint);
            return;
        }
        if let Source::Solid(c) = source
            && self.exact
            && strokable(&plan.stroke, ts)
        {
            // tiny-skia would stroke to this outline and fill it by the winding rule, so a
            // refused outline is filled by tiny-skia as it is rather than stroked again.
            let Some(outline) = outline(&path, &plan.stroke, ts) else { return };
            if !self.exact_fill(target, &outline, tiny_skia::FillRule::Winding, c)
                && let Some(paint) = self.paint(&source, &Matrix::IDENTITY)
            {
                let rule = tiny_skia::FillRule::Winding;
                target.fill_path(&outline, &paint, rule, Transform::identity(), None);
            }
            return;
        }
        let Some(paint) = self.paint(&source, &path_transform) else { return };
        target.stroke_path(&path, &paint, &plan.stroke, ts, None);
    }

    /// Stroke `s` as a job for the frame's rasterisation pass, as [`fill_job`](Self::fill_job).
    fn stroke_job(
        &self,
        s: &kinetica_core::graphics::StrokePath,
        device: &Matrix,
        ct: &ColorTransform,
    ) -> Option<Option<(Job, Color)>> {
        paint::solid_color(&s.paint, ct)?;
        let Some((path, plan, path_transform, source)) = self.stroke_setup(s, device, ct) else {
            return Some(None);
        };
        let Source::Solid(c) = source else { return None };
        let ts = paint::transform(&path_transform);
        if !strokable(&plan.stroke, ts) {
            return None;
        }
        Some(Some((Job::Stroke { path, stroke: plan.stroke, ts }, c)))
    }
}

/// tiny-skia's name for a Flash fill rule.
fn tiny_rule(rule: FillRule) -> tiny_skia::FillRule {
    match rule {
        FillRule::EvenOdd => tiny_skia::FillRule::EvenOdd,
        FillRule::NonZero => tiny_skia::FillRule::Winding,
    }
}

/// Whether tiny-skia's anti-aliased `stroke_path` strokes `stroke` through `ts` by filling
/// its outline: not for hairlines and sub-pixel widths (its 1-px line algorithm, decided
/// here with a margin so no borderline stroke is taken) nor dashes.
fn strokable(stroke: &tiny_skia::Stroke, ts: Transform) -> bool {
    if stroke.dash.is_some() || !(stroke.width > 0.0 && stroke.width.is_finite()) {
        return false;
    }
    // tiny-skia treats a stroke as a hairline when both device axes of its width measure
    // at most 1 by `max + min / 2`.
    let w = f64::from(stroke.width);
    let len = |x: f64, y: f64| x.abs().max(y.abs()) + x.abs().min(y.abs()) / 2.0;
    let (sx, ky, kx, sy) = (f64::from(ts.sx), f64::from(ts.ky), f64::from(ts.kx), f64::from(ts.sy));
    let (l0, l1) = (len(w * sx, w * ky), len(w * kx, w * sy));
    l0.is_finite() && l1.is_finite() && (l0 > 1.01 || l1 > 1.01)
}

/// The device-space outline tiny-skia's `stroke_path` fills for a [`strokable`] stroke, and
/// that the low-quality path fills by the pixel-centre rule (`None`: nothing is drawn).
fn outline(
    path: &tiny_skia::Path,
    stroke: &tiny_skia::Stroke,
    ts: Transform,
) -> Option<tiny_skia::Path> {
    let scale = tiny_skia::PathStroker::compute_resolution_scale(&ts);
    let outline = path.stroke(stroke, scale)?;
    if ts.is_identity() { Some(outline) } else { outline.transform(ts) }
}

/// Largest off-screen region, in pixels, a filtered item is drawn into (Flash's BitmapData
/// pixel limit).
pub const MAX_FILTER_PIXELS: u64 = kinetica_core::bitmap::MAX_PIXELS;

/// A transparent off-screen pixmap for device rectangle `dev` grown by `reach`, clipped
/// to what can reach `target`, with its top-left corner; `None` when empty, past
/// [`MAX_FILTER_PIXELS`], or past [`MAX_FILTER_WORK`](limits::MAX_FILTER_WORK) for
/// `filters`.
fn offscreen(
    (tw, th): (u32, u32),
    dev: kinetica_core::Rectangle,
    reach: kinetica_core::filters::Reach,
    filters: &[BitmapFilter],
) -> Option<(f64, f64, Pixmap)> {
    let screen = kinetica_core::Rectangle::new(0.0, 0.0, f64::from(tw), f64::from(th));
    let area = reach.grow(dev).intersection(&reach.grow(screen));
    if area.is_empty() || !area.x.is_finite() || !area.y.is_finite() {
        return None;
    }
    let (x0, y0) = (area.x.floor(), area.y.floor());
    let (w, h) = ((area.right().ceil() - x0) as u64, (area.bottom().ceil() - y0) as u64);
    if w.saturating_mul(h) > MAX_FILTER_PIXELS || !limits::filter_work_ok(w, h, filters) {
        return None;
    }
    Some((x0, y0, Pixmap::new(w as u32, h as u32)?))
}

/// Draws a premultiplied layer at a whole target pixel (a direct blit: byte-exact with
/// tiny-skia's `draw_pixmap` there), touching only target rows in `rows`.
fn composite(target: &mut Pixmap, x0: f64, y0: f64, pm: &Pixmap, rows: Option<(u32, u32)>) {
    blit::blit(&mut target.as_mut(), pm.as_ref(), (x0 as i32, y0 as i32), rows);
}

/// How far past its geometry an item can draw, in device pixels: two pixels of
/// anti-aliasing, or its widest stroke's reach plus those two.
fn item_pad(item: &RenderItem<'_>, device: &Matrix, view_scale: f64) -> f64 {
    let mut pad = 2.0;
    if let RenderContent::Graphics { graphics, .. } = item.content {
        for p in graphics.paths() {
            if let PathItem::Stroke(s) = p {
                pad = f64::max(pad, stroke_reach(s, device, view_scale) + 2.0);
            }
        }
    }
    pad
}

/// How far, in device pixels, a stroke can reach from its centre line: half its device
/// width (hairlines 1 px), one pixel of hinting, times the miter limit for miter joins
/// and √2 for square caps.
fn stroke_reach(s: &kinetica_core::graphics::StrokePath, device: &Matrix, view_scale: f64) -> f64 {
    let reach = stroke::plan(&s.style, device, view_scale).device_width(device);
    let corner = match s.style.joints {
        kinetica_core::graphics::JointStyle::Miter => s.style.miter_limit.max(1.5),
        _ => 1.5,
    };
    (reach / 2.0 + 1.0) * corner + 1.0
}

/// The device-space box of a local rectangle.
fn device_rect(r: &kinetica_core::Rectangle, device: &Matrix) -> Option<kinetica_core::Rectangle> {
    let corners =
        [r.top_left(), Point::new(r.right(), r.y), Point::new(r.x, r.bottom()), r.bottom_right()];
    kinetica_core::Rectangle::from_points(corners.map(|p| device.transform_point(p)))
}

/// The local bounds of what an item draws.
fn content_bounds(item: &RenderItem<'_>) -> Option<kinetica_core::Rectangle> {
    match item.content {
        RenderContent::Graphics { graphics, .. } => graphics.bounds(),
        RenderContent::Bitmap(b) => {
            Some(kinetica_core::Rectangle::new(0.0, 0.0, f64::from(b.width), f64::from(b.height)))
        }
        RenderContent::Text(t) => {
            Some(kinetica_core::Rectangle::new(t.x_shift(), 0.0, t.width(), t.height()))
        }
    }
}
