//! One frame's draws: every path of every render item as a mesh (from the tessellation
//! cache) plus a record of its matrix, colour transform and paint, grouped into batches.

use super::blur::GpuFilter;
use super::cache::{Known, LocalBox, MeshSpace, ShareKey, TessellationCache};
use super::filter_key::FilterKey;
use super::pipelines::PaintKind;
use super::tessellate::{self, DEVICE_TOLERANCE, Mesh, MeshRef, MeshSource, Pen};
use crate::CpuRenderer;
use crate::limits::{self, MAX_FILTERS};
use crate::raster::{self, LayerOf};
use crate::stroke;
use kinetica_core::bitmap::{BitmapData, BitmapId, BitmapLibrary};
use kinetica_core::filters::BitmapFilter;
use kinetica_core::geom::color;
use kinetica_core::graphics::{Fill, Gradient, GradientType, PathItem, SpreadMethod};
use kinetica_core::render_list::{GraphicsKey, RenderContent, RenderList};
use kinetica_core::{ColorTransform, Matrix, Point};
use std::collections::HashMap;
use std::hash::{Hash, Hasher};

/// Floats per record: six RGBA32F texels (see `shaders/common.wgsl`).
pub(crate) const RECORD_FLOATS: usize = 24;

/// What a draw's paint texture is.
#[derive(Debug, Clone, Copy)]
pub(crate) enum PaintSource {
    /// No texture.
    Solid,
    /// The gradient at this index of the frame's [`Elements::gradients`].
    Gradient(u32),
    /// The bitmap with this library key.
    Bitmap(BitmapId),
    /// A texture the frame made on the CPU (text, a filtered layer), by key.
    Layer(u64),
}

/// Straight RGBA pixels of a texture the frame made on the CPU, for the renderer to upload.
pub(crate) struct LayerTexels {
    pub key: u64,
    pub width: u32,
    pub height: u32,
    /// Straight RGBA, or premultiplied when `gpu` has filter passes to run.
    pub rgba: Vec<u8>,
    /// Filter passes still to run on the GPU.
    pub gpu: Option<super::blur::GpuFilter>,
}

/// A gradient element's paint: path `index` of drawing `key` is painted by `gradient`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GradientPaint<'a> {
    pub key: GraphicsKey,
    pub index: usize,
    pub gradient: &'a Gradient,
}

impl PaintSource {
    pub(crate) fn kind(&self) -> PaintKind {
        match self {
            PaintSource::Solid => PaintKind::Solid,
            PaintSource::Gradient(_) => PaintKind::Gradient,
            PaintSource::Bitmap(_) | PaintSource::Layer(_) => PaintKind::Bitmap,
        }
    }
}

/// One mesh drawn with one record (kept beside it in [`Elements::records`]).
#[derive(Clone, Copy)]
pub(crate) struct Element {
    pub mesh: MeshRef,
    pub paint: PaintSource,
}

/// One record's floats (see [`record`]).
pub(crate) type Record = [f32; RECORD_FLOATS];

/// What the frame builder makes of one drawn thing, before it is filed.
pub(crate) struct Drawn {
    pub mesh: MeshRef,
    pub record: Record,
    pub paint: PaintSource,
}

/// A frame's elements and their records, in drawing order, side by side: batching reads
/// only the elements (48 bytes each) and the upload only the records (96 bytes each), each
/// one contiguous pass instead of two strided ones over wider elements. What the few
/// gradient elements paint with lies beside them, so that an element stays small.
#[derive(Default)]
pub(crate) struct Elements<'a> {
    pub items: Vec<Element>,
    pub records: Vec<Record>,
    pub gradients: Vec<GradientPaint<'a>>,
}

impl<'a> Elements<'a> {
    pub(crate) fn push(&mut self, d: Drawn) {
        self.items.push(Element { mesh: d.mesh, paint: d.paint });
        self.records.push(d.record);
    }

    /// The paint of a gradient element about to be pushed, as that element's paint.
    fn gradient(&mut self, paint: GradientPaint<'a>) -> PaintSource {
        self.gradients.push(paint);
        PaintSource::Gradient(u32::try_from(self.gradients.len() - 1).unwrap_or(u32::MAX))
    }

    fn truncate(&mut self, len: usize) {
        self.items.truncate(len);
        self.records.truncate(len);
    }
}

/// Where one share of a shared build writes: its own stretch of the frame's lists, as many
/// places as it has items (most items make one element).
struct Share<'s> {
    items: &'s mut [Element],
    records: &'s mut [Record],
    len: usize,
}

impl Share<'_> {
    /// The next place, for the caller to fill and then [`keep`](Self::keep); `None` when
    /// the stretch is full. Records are computed straight into their place: built apart
    /// and moved in, each 96-byte record was copied twice more.
    #[inline]
    fn place(&mut self) -> Option<(&mut Element, &mut Record)> {
        Some((self.items.get_mut(self.len)?, self.records.get_mut(self.len)?))
    }

    /// Keeps what the caller wrote into [`place`](Self::place).
    #[inline]
    fn keep(&mut self) {
        self.len += 1;
    }
}

/// What a place of a frame's lists holds before a share writes it.
const NO_ELEMENT: Element = Element {
    mesh: MeshRef {
        id: 0,
        vertices: 0,
        indices: 0,
        source: MeshSource::Quad { width: 0, height: 0 },
    },
    paint: PaintSource::Solid,
};

/// The fewest items one thread of a shared build takes: below it, handing a part of the
/// frame to another thread costs more than it saves.
const MIN_ITEMS_PER_THREAD: usize = 2048;

/// Builds frames; owns what persists between them on the CPU side.
#[derive(Default)]
pub(crate) struct FrameBuilder {
    pub cache: TessellationCache,
    quads: HashMap<(u32, u32), Mesh>,
    /// The quad `quad` gave last.
    last_quad: Option<MeshRef>,
    /// Where each kept filtered layer lies (left, top, width, height), by key, and the frame
    /// it was last drawn in.
    layer_places: HashMap<u64, (LayerPlace, u64)>,
    /// How many threads may build one frame (0 and 1: the calling thread alone).
    pub threads: usize,
    /// Items the last frame built on several threads (0 when it was built in order alone).
    pub shared_last_frame: usize,
}

/// A layer's left, top, width and height in target pixels.
type LayerPlace = (i32, i32, u32, u32);

/// A key that changes whenever a filtered item's or group's pixels may: every item's
/// object, content version, device matrix and colour transform, and the filters. `None`
/// (never kept) when a filter holds a displacement map, whose pixels are not hashed.
fn layer_key(cx: &FrameContext<'_, '_>, of: LayerOf) -> Option<u64> {
    let (list, view) = (cx.list, &cx.view);
    let (range, filters) = match of {
        LayerOf::Item(i) => (i..i + 1, list.items[i].filters),
        LayerOf::Group(g) => (list.groups[g].start..list.groups[g].end, list.groups[g].filters),
    };
    let mut h = std::collections::hash_map::DefaultHasher::new();
    ("filter layer", cx.target).hash(&mut h);
    FilterKey::of(filters)?.hash(&mut h);
    for item in &list.items[range] {
        let m = item.matrix.then(view);
        let ct = &item.color_transform;
        let version = match item.content {
            RenderContent::Graphics { key, .. } => key.version,
            RenderContent::Bitmap(b) => {
                let d = list.bitmaps.get(b.id);
                d.map_or(0, |d| d.instance_id()).hash(&mut h);
                d.map_or(0, |d| d.version())
            }
            RenderContent::Text(t) => t.version(),
        };
        (item.object, version).hash(&mut h);
        for v in [m.a, m.b, m.c, m.d, m.tx, m.ty] {
            v.to_bits().hash(&mut h);
        }
        for v in ct.fields() {
            v.to_bits().hash(&mut h);
        }
        FilterKey::of(item.filters)?.hash(&mut h);
    }
    Some(h.finish())
}

/// tiny-skia's rule for strokes drawn as hairlines: width 0 always (full coverage); with
/// anti-aliasing, any stroke whose pen, through the path's linear transform, is at most
/// 1 px on both axes (by its fast length estimate), with coverage the pen's average size.
fn hairline_coverage(width: f64, linear: &Matrix, anti_alias: bool) -> Option<f64> {
    if width == 0.0 {
        return Some(1.0);
    }
    if !anti_alias {
        return None;
    }
    let fast_len = |p: Point| {
        let (x, y) = (p.x.abs() as f32, p.y.abs() as f32);
        let (big, small) = if x < y { (y, x) } else { (x, y) };
        big + small * 0.5
    };
    let len0 = fast_len(linear.transform_point(Point::new(width, 0.0)));
    let len1 = fast_len(linear.transform_point(Point::new(0.0, width)));
    (len0 <= 1.0 && len1 <= 1.0).then(|| f64::from((len0 + len1) * 0.5))
}

/// The larger axis scale of a matrix: what decides how finely curves must be flattened.
fn scale_of(m: &Matrix) -> f64 {
    // `hypot(x, ±0)` is `|x|` exactly, so an axis-aligned matrix skips the two hypots.
    if m.b == 0.0 && m.c == 0.0 {
        return m.a.abs().max(m.d.abs());
    }
    m.a.hypot(m.b).max(m.c.hypot(m.d))
}

/// A record's floats from its parts (non-finite values as 0).
#[inline]
fn record(
    mesh_to_device: &Matrix,
    ct: &ColorTransform,
    t4: [f64; 4],
    paint_t: [f64; 2],
    params: [f64; 4],
) -> [f32; RECORD_FLOATS] {
    let m = mesh_to_device;
    let values = [
        m.a,
        m.b,
        m.c,
        m.d,
        m.tx,
        m.ty,
        params[0],
        params[1],
        ct.red_multiplier,
        ct.green_multiplier,
        ct.blue_multiplier,
        ct.alpha_multiplier,
        ct.red_offset,
        ct.green_offset,
        ct.blue_offset,
        ct.alpha_offset,
        t4[0],
        t4[1],
        t4[2],
        t4[3],
        paint_t[0],
        paint_t[1],
        params[2],
        params[3],
    ];
    // A plain loop: `array::map` with this closure was left as 24 calls through a function
    // pointer, a tenth of a 100,000-sprite frame.
    let mut floats = [0.0; RECORD_FLOATS];
    for (f, v) in floats.iter_mut().zip(values) {
        *f = if v.is_finite() { v as f32 } else { 0.0 };
    }
    floats
}

/// One frame's build: what every part of it reads (the list, the view from stage to target
/// pixels, the target's size, the frame number, which layer textures the renderer holds)
/// and the two lists it appends to.
pub(crate) struct FrameContext<'f, 'a> {
    /// The render list drawn.
    pub list: &'f RenderList<'a>,
    /// Stage to target pixels.
    pub view: Matrix,
    /// The target's width and height in pixels.
    pub target: (u32, u32),
    /// The frame number, for what layers and caches keep.
    pub frame: u64,
    /// The frame's elements and records, in drawing order. It may come holding an earlier
    /// frame's (for their memory): the build replaces them.
    pub out: &'f mut Elements<'a>,
    /// Pixels of layers made this frame, for the renderer to upload.
    pub layers: &'f mut Vec<LayerTexels>,
    /// Whether the renderer already holds the texture of a layer key.
    pub has_layer: &'f dyn Fn(u64) -> bool,
    /// Whether blurs, drop shadows and glows may run as GPU passes; when not (a device
    /// without float render targets), every filter runs on the CPU.
    pub gpu_filters: bool,
}

impl FrameContext<'_, '_> {
    /// The view's uniform scale (filter lengths, hairline widths).
    fn view_scale(&self) -> f64 {
        raster::view_scale(&self.view)
    }

    /// Whether the list's quality anti-aliases.
    fn anti_alias(&self) -> bool {
        self.list.quality != kinetica_core::stage::StageQuality::Low
    }
}

impl FrameBuilder {
    /// A builder that may use `threads` threads per frame.
    pub(crate) fn with_threads(threads: usize) -> FrameBuilder {
        FrameBuilder { threads, ..FrameBuilder::default() }
    }

    /// Appends the draws of `cx.list`, seen through `cx.view` onto a `cx.target`-sized
    /// image, to `cx.out`. Filtered items and groups are drawn and filtered by the CPU
    /// backend into layers, and text by the shared glyph rasteriser; their pixels go to
    /// `cx.layers` unless `cx.has_layer` says the renderer already holds that key's texture.
    pub(crate) fn build(&mut self, cx: &mut FrameContext<'_, '_>) {
        let list = cx.list;
        let view = cx.view;
        self.cache.begin_frame();
        let mut last_bitmap = LastBitmap::default();
        let bits = |m: &Matrix| [m.a, m.b, m.c, m.d, m.tx, m.ty].map(f64::to_bits);
        let identity_view = bits(&view) == bits(&Matrix::IDENTITY);
        // A list without filtered groups may start on several threads; the items they could
        // not build from the cache alone, and everything after, are built here in order.
        let start = if list.groups.is_empty() {
            self.build_shared(cx, identity_view)
        } else {
            cx.out.truncate(0);
            0
        };
        self.shared_last_frame = start;
        let (mut i, mut next_group) = (start, 0);
        while i < list.items.len() {
            if let Some(g) = list.groups.get(next_group).filter(|g| g.start == i) {
                let this = next_group;
                next_group += 1;
                // A group with too many filters draws its items (and inner groups) unfiltered
                // at this level, as the CPU backend does.
                if g.end > g.start && g.filters.len() <= MAX_FILTERS {
                    while list.groups.get(next_group).is_some_and(|n| n.start < g.end) {
                        next_group += 1;
                    }
                    if self.layer(cx, LayerOf::Group(this)) {
                        i = g.end;
                    } else {
                        // Past the layer limits the branch draws unfiltered, as on the CPU
                        // backend: its items one by one, its inner groups as their own layers.
                        next_group = this + 1;
                    }
                }
                continue;
            }
            let item = &list.items[i];
            let index = i;
            i += 1;
            // Through the identity the product is the item's matrix itself (a render list's
            // matrices are already products, so even signed zeros agree): skip the multiply.
            let device = if identity_view { item.matrix } else { item.matrix.then(&view) };
            if !device.is_finite() {
                continue;
            }
            if let RenderContent::Graphics { graphics, key } = item.content
                && !self.cache.drawable(key, graphics)
            {
                continue;
            }
            // An item whose layer is past the limits draws unfiltered, as on the CPU backend.
            if !item.filters.is_empty()
                && item.filters.len() <= MAX_FILTERS
                && self.layer(cx, LayerOf::Item(index))
            {
                continue;
            }
            let ct = &item.color_transform;
            match item.content {
                RenderContent::Graphics { graphics, key } => {
                    for (index, path) in graphics.paths().iter().enumerate() {
                        self.path(cx, key, index, path, &device, ct);
                    }
                }
                RenderContent::Bitmap(b) => {
                    let Some(data) = last_bitmap.get(list.bitmaps, b.id) else { continue };
                    let (w, h) = (data.width(), data.height());
                    let mut record = [0.0; RECORD_FLOATS];
                    if !bitmap_record(&device, &b, w, h, ct, &mut record) {
                        continue;
                    }
                    let mesh = self.quad(w, h);
                    cx.out.push(Drawn { mesh, record, paint: PaintSource::Bitmap(b.id) });
                }
                RenderContent::Text(t) => {
                    self.text(cx, item.object, t, &device, ct);
                }
            }
        }
        self.cache.end_frame();
        // Forget places of layers not drawn this frame (the renderer drops their textures).
        let frame = cx.frame;
        self.layer_places.retain(|_, (_, f)| *f == frame);
    }

    /// Builds the frame's first items on up to [`threads`](Self::threads) threads at once,
    /// each taking an equal share of the list in order and reading the cache without changing
    /// it (see [`build_run`](Self::build_run)). The first share goes straight to `cx.out`;
    /// the others follow it for as long as each share before them was built whole. Returns
    /// the first item left to build in order, on this thread: the frame's draws are the
    /// same as one thread's, element for element.
    fn build_shared(&mut self, cx: &mut FrameContext<'_, '_>, identity_view: bool) -> usize {
        let (list, view) = (cx.list, cx.view);
        let out = &mut *cx.out;
        let n = list.items.len();
        let parts = self.threads.min(n / MIN_ITEMS_PER_THREAD);
        if parts < 2 {
            out.truncate(0);
            return 0;
        }
        let start = |k: usize| k * n / parts;
        // Share k writes where its elements land when every item before it made exactly
        // one, so in the common frame nothing moves afterwards. The lists come with the
        // last frame's elements still in them: only places past those are filled first.
        out.items.resize(n, NO_ELEMENT);
        out.records.resize(n, [0.0; RECORD_FLOATS]);
        let (mut items, mut records) = (&mut out.items[..n], &mut out.records[..n]);
        let mut shares = Vec::with_capacity(parts);
        for k in 0..parts {
            let size = start(k + 1) - start(k);
            let (i, rest_i) = std::mem::take(&mut items).split_at_mut(size);
            let (r, rest_r) = std::mem::take(&mut records).split_at_mut(size);
            (items, records) = (rest_i, rest_r);
            shares.push(Share { items: i, records: r, len: 0 });
        }
        let this = &*self;
        let done: Vec<(usize, usize)> = {
            use rayon::prelude::*;
            shares
                .par_iter_mut()
                .enumerate()
                .map(|(k, share)| {
                    this.build_run(list, &view, identity_view, start(k)..start(k + 1), share)
                })
                .collect()
        };
        let lens: Vec<usize> = shares.into_iter().map(|s| s.len).collect();
        // Every share's marks count, kept or not: its entries were marked.
        self.cache.add_stamped(done.iter().map(|&(_, marked)| marked).sum());
        // The shares are kept in order for as long as each one before was built whole; a
        // share after one that made fewer elements than items moves down to follow it
        // (never past its own start: a share makes at most one element per item).
        let (mut filled, mut reached) = (0, 0);
        for (k, (&(stop, _), &len)) in done.iter().zip(&lens).enumerate() {
            if reached < start(k) {
                break;
            }
            if filled != start(k) {
                out.items.copy_within(start(k)..start(k) + len, filled);
                out.records.copy_within(start(k)..start(k) + len, filled);
            }
            filled += len;
            reached = stop;
        }
        out.truncate(filled);
        reached
    }

    /// Builds `items[range]` into `out` from what the cache already holds, changing nothing
    /// but the cache's marks of what this frame drew: bitmaps, and drawings whose paths are
    /// all solid fills with their meshes and boxes cached ([`known_solid_fill`]). Stops at
    /// the first item that needs more (a first look at a drawing, a tessellation, a filter,
    /// text, a gradient, a stroke, a new quad size), leaving nothing of it in `out`, and
    /// returns its index (`range.end` when every item was built), with how many cache
    /// entries it marked as drawn. What it builds is what [`build`](Self::build) builds for
    /// the same items.
    fn build_run<'a>(
        &self,
        list: &RenderList<'a>,
        view: &Matrix,
        identity_view: bool,
        range: std::ops::Range<usize>,
        out: &mut Share<'_>,
    ) -> (usize, usize) {
        let mut stamped = 0;
        let mut last_bitmap = LastBitmap::default();
        let mut last_quad: Option<MeshRef> = None;
        for index in range.clone() {
            let item = &list.items[index];
            let device = if identity_view { item.matrix } else { item.matrix.then(view) };
            if !device.is_finite() {
                continue;
            }
            let ct = &item.color_transform;
            match item.content {
                RenderContent::Graphics { key, .. } => {
                    let Some(known) = self.cache.known(key) else { return (index, stamped) };
                    let Some(measured) = known.measured() else { return (index, stamped) };
                    stamped += usize::from(known.stamp());
                    if !measured.drawable {
                        continue;
                    }
                    if !item.filters.is_empty() {
                        return (index, stamped);
                    }
                    let mark = out.len;
                    for path in 0..measured.paths as usize {
                        let (Some(found), Some((element, record))) =
                            (known_solid_fill(known, path, &device), out.place())
                        else {
                            out.len = mark;
                            return (index, stamped);
                        };
                        if let Some((mesh, argb)) = found {
                            *element = Element { mesh, paint: PaintSource::Solid };
                            *record = solid_record(&device, ct, argb);
                            out.keep();
                        }
                    }
                }
                RenderContent::Bitmap(b) => {
                    if !item.filters.is_empty() {
                        return (index, stamped);
                    }
                    let Some(data) = last_bitmap.get(list.bitmaps, b.id) else { continue };
                    let (w, h) = (data.width(), data.height());
                    let Some((element, record)) = out.place() else { return (index, stamped) };
                    if !bitmap_record(&device, &b, w, h, ct, record) {
                        continue;
                    }
                    let source = MeshSource::Quad { width: w, height: h };
                    let mesh = match last_quad {
                        Some(r) if r.source == source => r,
                        _ => {
                            let Some(mesh) = self.quads.get(&(w, h)) else {
                                return (index, stamped);
                            };
                            *last_quad.insert(mesh.handle(source))
                        }
                    };
                    *element = Element { mesh, paint: PaintSource::Bitmap(b.id) };
                    out.keep();
                }
                RenderContent::Text(_) => return (index, stamped),
            }
        }
        (range.end, stamped)
    }

    fn quad(&mut self, w: u32, h: u32) -> MeshRef {
        let source = MeshSource::Quad { width: w, height: h };
        if let Some(r) = self.last_quad
            && r.source == source
        {
            return r;
        }
        let mesh = self.quads.entry((w, h)).or_insert_with(|| Mesh::rect(w as f32, h as f32));
        let r = mesh.handle(source);
        self.last_quad = Some(r);
        r
    }

    /// The mesh an element of this frame names, for building its batch.
    pub(crate) fn mesh_of(&self, r: &MeshRef) -> Option<&Mesh> {
        let mesh = match r.source {
            MeshSource::Path { object, index } => self.cache.peek(object, index as usize),
            MeshSource::Quad { width, height } => self.quads.get(&(width, height)),
        };
        mesh.filter(|m| m.id == r.id)
    }

    /// A filtered item or group: its CPU-filtered pixels as a layer at a whole pixel. False
    /// when there is no layer to draw (nothing visible, or past the layer limits).
    fn layer(&mut self, cx: &mut FrameContext<'_, '_>, of: LayerOf) -> bool {
        let (list, view, target, frame) = (cx.list, &cx.view, cx.target, cx.frame);
        // An unchanged filtered layer the renderer still holds is drawn again as it is.
        let kept = layer_key(cx, of);
        if let Some(key) = kept
            && (cx.has_layer)(key)
            && let Some(entry) = self.layer_places.get_mut(&key)
        {
            entry.1 = frame;
            let (x0, y0, w, h) = entry.0;
            self.push_layer(cx.out, key, x0, y0, w, h);
            return true;
        }
        // Blur lists and a lone drop shadow or glow run as GPU passes; every other filter
        // list on the CPU backend.
        let filters = match of {
            LayerOf::Item(i) => list.items[i].filters,
            LayerOf::Group(g) => list.groups[g].filters,
        };
        let view_scale = cx.view_scale();
        let scaled: Vec<_> = filters.iter().map(|f| raster::scaled_filter(f, view_scale)).collect();
        let gpu = if !cx.gpu_filters {
            None
        } else {
            match scaled.as_slice() {
                [BitmapFilter::DropShadow(d)] => {
                    Some(GpuFilter::Shadow(super::blur::ShadowPlan::drop_shadow(d)))
                }
                [BitmapFilter::Glow(g)] => {
                    Some(GpuFilter::Shadow(super::blur::ShadowPlan::glow(g)))
                }
                list => list
                    .iter()
                    .map(|f| match f {
                        BitmapFilter::Blur(b) => {
                            Some(super::blur::passes(b.blur_x, b.blur_y, b.quality))
                        }
                        _ => None,
                    })
                    .collect::<Option<Vec<_>>>()
                    .map(|v| GpuFilter::Blur(v.concat())),
            }
        };
        let on_gpu = gpu.is_some();
        let Some((x0, y0, pm)) = CpuRenderer::new().filtered_layer(list, view, target, of, !on_gpu)
        else {
            return false;
        };
        let (w, h) = (pm.width(), pm.height());
        let key = kept.unwrap_or_else(|| {
            let mut hasher = std::collections::hash_map::DefaultHasher::new();
            ("one-frame filter layer", frame, cx.layers.len()).hash(&mut hasher);
            hasher.finish()
        });
        if kept.is_some() {
            self.layer_places.insert(key, ((x0, y0, w, h), frame));
        }
        let rgba = if on_gpu { pm.data().to_vec() } else { raster::straight_rgba(&pm) };
        cx.layers.push(LayerTexels { key, width: w, height: h, rgba, gpu });
        self.push_layer(cx.out, key, x0, y0, w, h);
        true
    }

    fn push_layer(&mut self, out: &mut Elements<'_>, key: u64, x0: i32, y0: i32, w: u32, h: u32) {
        let at = Matrix::translation(f64::from(x0), f64::from(y0));
        let params = [f64::from(w), f64::from(h), 0.0, 0.0];
        out.push(Drawn {
            mesh: self.quad(w, h),
            record: record(
                &at,
                &ColorTransform::IDENTITY,
                [1.0, 0.0, 0.0, 1.0],
                [0.0, 0.0],
                params,
            ),
            paint: PaintSource::Layer(key),
        });
    }

    /// A TextField: its glyph mask (the CPU backend's, at the device scale), tinted with the
    /// colour transform applied, drawn smoothed through the rest of the device matrix. The
    /// texture is kept while the text, scale and colour stay the same.
    fn text(
        &mut self,
        cx: &mut FrameContext<'_, '_>,
        object: kinetica_core::ObjectId,
        t: &kinetica_core::text::TextField,
        device: &Matrix,
        ct: &ColorTransform,
    ) {
        let scale = raster::text_raster_scale(device);
        let tint = ct.apply(0xFF00_0000 | t.text_color());
        let mut hasher = std::collections::hash_map::DefaultHasher::new();
        ("text", object, t.version(), scale.to_bits(), tint).hash(&mut hasher);
        let key = hasher.finish();
        let (w, h) = ((t.width() * scale).ceil() as u32, (t.height() * scale).ceil() as u32);
        if !(cx.has_layer)(key) {
            let Some(mask) = t.rasterize(scale) else { return };
            let (a, r, g, b) = color::extract32(tint);
            let rgba = mask
                .coverage
                .iter()
                .flat_map(|&c| [r as u8, g as u8, b as u8, raster::coverage_alpha(c, a) as u8])
                .collect();
            cx.layers.push(LayerTexels {
                key,
                width: mask.width,
                height: mask.height,
                rgba,
                gpu: None,
            });
        }
        let placed = raster::text_placement(t, scale, device);
        if !device_extent(&[(0.0, 0.0), (f64::from(w), f64::from(h))], &placed, 0.0)
            .is_some_and(|r| limits::in_range(&r))
        {
            return;
        }
        let params = [f64::from(w), f64::from(h), 0.0, 1.0];
        cx.out.push(Drawn {
            mesh: self.quad(w, h),
            record: record(
                &placed,
                &ColorTransform::IDENTITY,
                [1.0, 0.0, 0.0, 1.0],
                [0.0, 0.0],
                params,
            ),
            paint: PaintSource::Layer(key),
        });
    }

    fn path<'a>(
        &mut self,
        cx: &mut FrameContext<'_, 'a>,
        key: GraphicsKey,
        index: usize,
        path: &'a PathItem,
        device: &Matrix,
        ct: &ColorTransform,
    ) {
        if let Some(known) = self.cache.known(key)
            && let Some(found) = known_solid_fill(known, index, device)
        {
            if let Some((mesh, argb)) = found {
                let record = solid_record(device, ct, argb);
                cx.out.push(Drawn { mesh, record, paint: PaintSource::Solid });
            }
            return;
        }
        let (list, anti_alias) = (cx.list, cx.anti_alias());
        // Only strokes need it (two hypots and a root): fills skip it.
        let view_scale = || cx.view_scale();
        let scale = scale_of(device);
        // Thin strokes are drawn as hairlines with their alpha scaled by this, as tiny-skia
        // does: the colour transform's alpha terms carry it into every paint's shader.
        let mut coverage = 1.0;
        // The same rule as the CPU backend's: geometry reaching past the coordinate range
        // draws nothing, and huge geometry is flattened coarser so lyon's work is bounded.
        let pad = match path {
            PathItem::Fill(_) => 0.0,
            PathItem::Stroke(s) => {
                let reach = stroke::plan(&s.style, device, view_scale()).device_width(device);
                let miter = if s.style.joints == kinetica_core::graphics::JointStyle::Miter {
                    s.style.miter_limit
                } else {
                    1.0
                };
                (reach / 2.0 + 1.0) * miter
            }
        };
        let contours = match path {
            PathItem::Fill(f) => &f.contours,
            PathItem::Stroke(s) => &s.contours,
        };
        let extent = if device.b == 0.0 && device.c == 0.0 {
            let local = self.cache.local_box(key, index, contours);
            local.and_then(|b| box_extent(&b, device, pad))
        } else {
            contour_extent(contours, device, pad)
        };
        let Some(extent) = extent else { return };
        if !limits::in_range(&extent) {
            return;
        }
        let coarse = limits::tolerance_factor(extent.width.max(extent.height));
        let (mesh, mesh_to_device, paint) = match path {
            PathItem::Fill(f) => {
                if !(scale > 0.0 && scale.is_finite()) {
                    return;
                }
                let tolerance = DEVICE_TOLERANCE * coarse / scale;
                let rule = match f.rule {
                    kinetica_core::graphics::FillRule::EvenOdd => 0,
                    kinetica_core::graphics::FillRule::NonZero => 1,
                };
                let share = ShareKey {
                    contours: &f.contours,
                    params: [1, rule, tolerance.to_bits(), 0, 0, 0],
                };
                let space = MeshSpace::Local { scale };
                let mesh = self.cache.mesh(key, index, space, Some(share), || {
                    tessellate::fill(&f.contours, f.rule, tolerance, &|p| p)
                });
                (mesh, *device, &f.fill)
            }
            PathItem::Stroke(s) => {
                let plan = stroke::plan(&s.style, device, view_scale());
                let width = f64::from(plan.stroke.width);
                let contours = &s.contours;
                let hinted = plan.device_space && s.style.pixel_hinting;
                // Where the mesh is built in device pixels: the linear part only (so moving
                // the object reuses it) or, when hinted, the whole matrix.
                let space = MeshSpace::Device {
                    linear: [device.a, device.b, device.c, device.d],
                    translation: hinted.then_some([device.tx, device.ty]),
                };
                let linear = Matrix::new(device.a, device.b, device.c, device.d, 0.0, 0.0);
                let to_device = if hinted {
                    Matrix::IDENTITY
                } else {
                    Matrix::translation(device.tx, device.ty)
                };
                let map = |p: Point| {
                    if hinted {
                        stroke::hint(device.transform_point(p), width)
                    } else {
                        linear.transform_point(p)
                    }
                };
                let pen = Pen {
                    width,
                    caps: s.style.caps,
                    joints: s.style.joints,
                    miter_limit: s.style.miter_limit,
                };
                // Everything the stroke tessellators read besides the contours and the
                // space (which holds the linear part and, when hinted, the translation).
                let share = |kind: u64, tolerance: f64| ShareKey {
                    contours,
                    params: [
                        kind,
                        width.to_bits(),
                        s.style.caps as u64,
                        s.style.joints as u64,
                        s.style.miter_limit.to_bits(),
                        tolerance.to_bits(),
                    ],
                };
                let path_linear = if plan.device_space { Matrix::IDENTITY } else { linear };
                if let Some(cov) = hairline_coverage(width, &path_linear, anti_alias) {
                    coverage = cov;
                    let mesh = self.cache.mesh(key, index, space, Some(share(2, 0.0)), || {
                        tessellate::hairline(contours, s.style.caps, &map)
                    });
                    (mesh, to_device, &s.paint)
                } else if !plan.device_space {
                    if !(scale > 0.0 && scale.is_finite()) {
                        return;
                    }
                    let tolerance = DEVICE_TOLERANCE * coarse / scale;
                    let space = MeshSpace::Local { scale };
                    let mesh =
                        self.cache.mesh(key, index, space, Some(share(3, tolerance)), || {
                            tessellate::stroke(contours, &pen, tolerance, &|p| p)
                        });
                    (mesh, *device, &s.paint)
                } else {
                    let tolerance = DEVICE_TOLERANCE * coarse;
                    let mesh =
                        self.cache.mesh(key, index, space, Some(share(4, tolerance)), || {
                            tessellate::stroke(contours, &pen, tolerance, &map)
                        });
                    (mesh, to_device, &s.paint)
                }
            }
        };
        let Some(mesh) = mesh else { return };
        let faded;
        let ct = if coverage < 1.0 {
            faded = ColorTransform {
                alpha_multiplier: ct.alpha_multiplier * coverage,
                alpha_offset: ct.alpha_offset * coverage,
                ..*ct
            };
            &faded
        } else {
            ct
        };
        let element = match paint {
            Fill::Solid { color, alpha } => {
                let argb = color::argb(*color, *alpha);
                if matches!(path, PathItem::Fill(_)) {
                    self.cache.note_solid_fill(key, index, argb);
                }
                Drawn {
                    mesh,
                    record: solid_record(&mesh_to_device, ct, argb),
                    paint: PaintSource::Solid,
                }
            }
            Fill::Gradient(gradient) => {
                let Some(to_square) = gradient.matrix.then(device).inverse() else { return };
                let m = mesh_to_device.then(&to_square);
                let kind = if gradient.kind == GradientType::Radial { 1.0 } else { 0.0 };
                let spread = match gradient.spread {
                    SpreadMethod::Pad => 0.0,
                    SpreadMethod::Reflect => 1.0,
                    SpreadMethod::Repeat => 2.0,
                };
                // p1, the ramp's atlas row, is filled in once rows are assigned.
                let params = [gradient.focal_point_ratio, 0.0, kind, spread];
                Drawn {
                    mesh,
                    record: record(&mesh_to_device, ct, [m.a, m.b, m.c, m.d], [m.tx, m.ty], params),
                    paint: cx.out.gradient(GradientPaint { key, index, gradient }),
                }
            }
            Fill::Bitmap(b) => {
                let Some(data) = list.bitmaps.get(b.bitmap) else { return };
                let Some(to_local) = b.pixel_matrix(data.width(), data.height()) else { return };
                let Some(to_bitmap) = to_local.then(device).inverse() else { return };
                let m = mesh_to_device.then(&to_bitmap);
                let params = [
                    f64::from(data.width()),
                    f64::from(data.height()),
                    if b.repeat { 1.0 } else { 0.0 },
                    if b.smooth { 1.0 } else { 0.0 },
                ];
                Drawn {
                    mesh,
                    record: record(&mesh_to_device, ct, [m.a, m.b, m.c, m.d], [m.tx, m.ty], params),
                    paint: PaintSource::Bitmap(b.bitmap),
                }
            }
        };
        cx.out.push(element);
    }
}

/// A solid fill drawn before, whose version, box and mesh the cache holds, under an
/// axis-aligned matrix: drawn from the cache alone, without reading the drawing's path (at
/// 100,000 objects that read is a cache miss per object, a third of the frame). Gives what
/// [`FrameBuilder::path`] gives for it: the same extent from the same box, the same mesh,
/// and the colour of its [`solid_record`] (`Some(None)`: nothing to draw). `None`
/// when something is not cached (the full path must run); the cache is only read.
#[inline]
fn known_solid_fill(
    known: Known<'_>,
    index: usize,
    device: &Matrix,
) -> Option<Option<(MeshRef, u32)>> {
    if device.b != 0.0 || device.c != 0.0 {
        return None;
    }
    let (local, argb) = known.solid_fill(index)?;
    let Some(extent) = box_extent(&local, device, 0.0) else { return Some(None) };
    if !limits::in_range(&extent) {
        return Some(None);
    }
    let scale = scale_of(device);
    if !(scale > 0.0 && scale.is_finite()) {
        return Some(None);
    }
    let mesh = known.cached_mesh(index, &MeshSpace::Local { scale })?;
    Some(mesh.map(|mesh| (mesh, argb)))
}

/// The record of a solid fill of colour `argb` (straight alpha).
#[inline]
fn solid_record(mesh_to_device: &Matrix, ct: &ColorTransform, argb: u32) -> Record {
    let (a, r, g, b) = color::extract32(argb);
    record(mesh_to_device, ct, [r, g, b, a].map(f64::from), [0.0; 2], [0.0; 4])
}

/// Writes the record of bitmap `b`, `w`×`h` pixels, drawn through `device` (snapped as the
/// bitmap asks) into `out`; false, leaving `out` as it was, when its quad leaves the
/// coordinate range.
#[inline]
fn bitmap_record(
    device: &Matrix,
    b: &kinetica_core::display::BitmapRef,
    w: u32,
    h: u32,
    ct: &ColorTransform,
    out: &mut Record,
) -> bool {
    let params = [f64::from(w), f64::from(h), 0.0, if b.smoothing { 1.0 } else { 0.0 }];
    let placed = raster::snap(device, b.pixel_snapping);
    let drawn = quad_in_range(f64::from(w), f64::from(h), &placed);
    if drawn {
        *out = record(&placed, ct, [1.0, 0.0, 0.0, 1.0], [0.0, 0.0], params);
    }
    drawn
}

/// The device box of local points `pts` through `device`, grown by `pad` on each side;
/// `None` when a point is not finite.
fn device_extent(
    pts: &[(f64, f64)],
    device: &Matrix,
    pad: f64,
) -> Option<kinetica_core::Rectangle> {
    let (x0, y0) = pts[0];
    let (x1, y1) = pts[pts.len() - 1];
    let corners = [(x0, y0), (x1, y0), (x0, y1), (x1, y1)];
    let mut r = kinetica_core::Rectangle::from_points(
        corners.iter().map(|&(x, y)| device.transform_point(Point::new(x, y))),
    )?;
    r.inflate(pad, pad);
    Some(r)
}

/// Whether the `w`×`h` quad through `device` lies in the coordinate range, as
/// [`device_extent`] and [`limits::in_range`] decide. An axis-aligned matrix whose corners
/// map to finite points needs only two of them: `x'` then depends on `x` alone and `y'` on
/// `y` alone, so the four corners' extremes are those two points' coordinates.
fn quad_in_range(w: f64, h: f64, device: &Matrix) -> bool {
    if device.b == 0.0 && device.c == 0.0 {
        let p = device.transform_point(Point::new(0.0, 0.0));
        let q = device.transform_point(Point::new(w, h));
        if p.is_finite() && q.is_finite() {
            let r = kinetica_core::Rectangle::from_edges(
                p.x.min(q.x),
                p.y.min(q.y),
                p.x.max(q.x),
                p.y.max(q.y),
            );
            return limits::in_range(&r);
        }
    }
    device_extent(&[(0.0, 0.0), (w, h)], device, 0.0).is_some_and(|r| limits::in_range(&r))
}

/// What [`contour_extent`] gives for an axis-aligned `device` (`b` and `c` zero), from the
/// points' local box: `a·x + c·y + tx` is then monotonic in `x` alone (rounding included),
/// so the extreme device coordinates are those of the box's extreme points, and all points
/// map to finite values exactly when the box's corners do.
#[inline]
fn box_extent(b: &LocalBox, device: &Matrix, pad: f64) -> Option<kinetica_core::Rectangle> {
    let p = device.transform_point(b.lo);
    let q = device.transform_point(b.hi);
    if !(p.is_finite() && q.is_finite()) {
        return None;
    }
    let (x0, x1) = (p.x.min(q.x), p.x.max(q.x));
    let (y0, y1) = (p.y.min(q.y), p.y.max(q.y));
    Some(kinetica_core::Rectangle::new(
        x0 - pad,
        y0 - pad,
        x1 - x0 + 2.0 * pad,
        y1 - y0 + 2.0 * pad,
    ))
}

/// The device box of every point of `contours` (curve control points included, as the CPU
/// backend's tiny-skia bounds) through `device`, grown by `pad`; `None` for no point or a
/// non-finite one.
fn contour_extent(
    contours: &[kinetica_core::graphics::Contour],
    device: &Matrix,
    pad: f64,
) -> Option<kinetica_core::Rectangle> {
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    let mut add = |p: Point| {
        let q = device.transform_point(p);
        lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
        hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
        q.is_finite()
    };
    let mut finite = true;
    for c in contours.iter().filter(|c| !c.segments.is_empty()) {
        finite &= add(c.start);
        for s in &c.segments {
            finite &= match *s {
                kinetica_core::graphics::PathSegment::Line { to } => add(to),
                kinetica_core::graphics::PathSegment::Quad { ctrl, to } => add(ctrl) & add(to),
                kinetica_core::graphics::PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    add(ctrl1) & add(ctrl2) & add(to)
                }
            };
        }
    }
    (finite && lo.x <= hi.x).then(|| {
        kinetica_core::Rectangle::new(
            lo.x - pad,
            lo.y - pad,
            hi.x - lo.x + 2.0 * pad,
            hi.y - lo.y + 2.0 * pad,
        )
    })
}

/// The BitmapData looked up last: sprites mostly show one after another, so a run of them
/// spares a hash lookup each.
#[derive(Default)]
struct LastBitmap<'l>(Option<(BitmapId, &'l BitmapData)>);

impl<'l> LastBitmap<'l> {
    #[inline]
    fn get(&mut self, library: &'l BitmapLibrary, id: BitmapId) -> Option<&'l BitmapData> {
        match self.0 {
            Some((last, data)) if last == id => Some(data),
            _ => {
                let data = library.get(id)?;
                self.0 = Some((id, data));
                Some(data)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::graphics::{Contour, PathSegment};

    /// A small deterministic generator of awkward numbers: signed zeros, huge and tiny
    /// values, ordinary ones.
    struct Lcg(u64);

    impl Lcg {
        fn unit(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }

        fn value(&mut self) -> f64 {
            let u = self.unit();
            match (self.unit() * 8.0) as u32 {
                0 => 0.0,
                1 => -0.0,
                2 => (u - 0.5) * 1e300,
                3 => (u - 0.5) * 1e-300,
                4 => (u - 0.5) * 4e9,
                _ => (u - 0.5) * 2000.0,
            }
        }
    }

    fn same(a: Option<kinetica_core::Rectangle>, b: Option<kinetica_core::Rectangle>) -> bool {
        match (a, b) {
            // Values equal (a zero's sign may differ: `a·x + (±0)`), NaN nowhere.
            (Some(a), Some(b)) => {
                [a.x, a.y, a.width, a.height] == [b.x, b.y, b.width, b.height]
                    && limits::in_range(&a) == limits::in_range(&b)
            }
            (None, None) => true,
            _ => false,
        }
    }

    /// The fast extents of axis-aligned matrices give what the point-by-point walks give,
    /// for sizes and matrices up to overflow.
    #[test]
    fn axis_aligned_extents_match_the_point_walks() {
        let mut rng = Lcg(3);
        for _ in 0..20_000 {
            let device = Matrix::new(rng.value(), 0.0, -0.0, rng.value(), rng.value(), rng.value());
            let mut c = Contour::new(Point::new(rng.value(), rng.value()));
            for _ in 0..(rng.unit() * 4.0) as usize {
                let p = Point::new(rng.value(), rng.value());
                let q = Point::new(rng.value(), rng.value());
                c.segments.push(if rng.unit() < 0.5 {
                    PathSegment::Line { to: p }
                } else {
                    PathSegment::Quad { ctrl: p, to: q }
                });
            }
            let contours = [c];
            let pad = if rng.unit() < 0.5 { 0.0 } else { rng.unit() * 10.0 };
            let slow = contour_extent(&contours, &device, pad);
            let local = super::super::cache::local_box_of(&contours);
            let fast = local.and_then(|b| box_extent(&b, &device, pad));
            assert!(same(slow, fast), "{device:?} {contours:?}: {slow:?} vs {fast:?}");
            let (w, h) = ((rng.unit() * 3000.0).floor(), (rng.unit() * 3000.0).floor());
            let walked = device_extent(&[(0.0, 0.0), (w, h)], &device, 0.0)
                .is_some_and(|r| limits::in_range(&r));
            assert_eq!(quad_in_range(w, h, &device), walked, "{device:?} {w}×{h}");
        }
    }

    #[test]
    fn the_axis_aligned_scale_is_the_hypot_scale() {
        let mut rng = Lcg(9);
        for _ in 0..10_000 {
            let m = Matrix::new(rng.value(), 0.0, 0.0, rng.value(), 0.0, 0.0);
            let hypot = m.a.hypot(m.b).max(m.c.hypot(m.d));
            assert_eq!(scale_of(&m).to_bits(), hypot.to_bits(), "{m:?}");
        }
    }
}
