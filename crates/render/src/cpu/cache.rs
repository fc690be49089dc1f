//! The raster cache: small vector items drawn once into premultiplied layers and then
//! blitted, as Flash's `cacheAsBitmap` reuses a shape's pixels while its drawing and its
//! scale and rotation stay the same.
//!
//! A layer is keyed by what decides its pixels: the drawing's content (a hash of its paths,
//! so identical drawings on many objects share one layer), the linear part of the device
//! matrix, the sub-pixel part of its translation, the colour transform and the quality. The
//! layer holds the item drawn over transparent pixels at that sub-pixel offset, so moving
//! the item by whole pixels moves the layer by whole pixels. Every eligible item is drawn
//! through its layer whether the layer was cached or made this frame, so the pixels of a
//! frame never depend on what earlier frames left in the cache.
//!
//! Exactness: a layer composited source-over differs from drawing the item straight onto
//! the frame by the rounding of the layer's own 8-bit pixels (within 2 levels per channel),
//! and, because tiny-skia's anti-aliasing samples `f32` geometry on sub-scanlines, a layer
//! reused at another position now and then covers an edge pixel by one sub-sample more or
//! less (up to [`MAX_LAYER_ERROR`] levels, on at most [`MAX_LAYER_OUTLIERS`] of the pixels).
//! So the cache is opt-in (`CpuRenderer::set_raster_cache`); the default draw is exact.

use kinetica_core::graphics::{Fill, Graphics, PathItem};
use kinetica_core::render_list::{GraphicsKey, RenderContent, RenderItem};
use kinetica_core::{ColorTransform, Matrix};
use std::collections::HashMap;
use std::hash::{Hash, Hasher};
use std::sync::Arc;
use tiny_skia::Pixmap;

/// The most a pixel drawn through a cached layer may differ from the item drawn straight
/// onto the frame, in levels per channel (an edge pixel covered by one sub-scanline more or
/// less); the tests check the golden scenes and demos against it.
pub const MAX_LAYER_ERROR: u8 = 32;

/// The largest fraction of a frame's pixels that may differ by more than 2 levels when
/// drawn through cached layers.
pub const MAX_LAYER_OUTLIERS: f64 = 0.002;

/// Largest layer side, in pixels: larger items are drawn straight onto the frame (they are
/// rarely many, and their layers would crowd out the small sprites the cache is for).
pub(crate) const MAX_LAYER_SIDE: u32 = 128;

/// Most path segments in a drawing the cache takes, which bounds the cost of hashing it.
const MAX_SEGMENTS: usize = 256;

/// Bytes of layers kept between frames before layers unused in the last frame are dropped.
const BUDGET_BYTES: usize = 64 << 20;

/// Everything that decides a layer's pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct LayerKey {
    content: u64,
    /// `a, b, c, d`, the sub-pixel `tx, ty`, as bits.
    matrix: [u64; 6],
    /// The colour transform's eight numbers, as bits.
    color: [u64; 8],
    anti_alias: bool,
    view_scale: u64,
}

/// A layer and where it lands for one item: the target pixel of its top-left corner.
#[derive(Debug, Clone)]
pub(crate) struct Placed {
    /// The premultiplied layer.
    pub pixmap: Arc<Pixmap>,
    /// Target pixel of its top-left corner.
    pub at: (i32, i32),
}

/// How an eligible item's layer is made: its key, the device matrix the layer is drawn
/// through (the item's, moved to the layer's origin) and the layer's size and position.
pub(crate) struct Plan {
    pub key: LayerKey,
    pub local: Matrix,
    pub size: (u32, u32),
    pub at: (i32, i32),
}

struct Entry {
    pixmap: Arc<Pixmap>,
    last_frame: u64,
}

/// Layers and content hashes kept between frames.
#[derive(Default)]
pub(crate) struct RasterCache {
    layers: HashMap<LayerKey, Entry>,
    /// Content hash per drawing version (`None`: not cacheable) and the last frame it was
    /// seen, so each version is hashed once.
    contents: HashMap<GraphicsKey, (Option<u64>, u64)>,
    bytes: usize,
    frame: u64,
}

impl std::fmt::Debug for RasterCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RasterCache")
            .field("layers", &self.layers.len())
            .field("bytes", &self.bytes)
            .finish()
    }
}

/// Streams `Debug` text into a hasher, so hashing a drawing allocates nothing.
struct HashWriter<'h, H: Hasher>(&'h mut H);

impl<H: Hasher> std::fmt::Write for HashWriter<'_, H> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        self.0.write(s.as_bytes());
        Ok(())
    }
}

/// Whether the cache takes `g`: few enough segments, and fills and strokes painted with
/// colours or gradients (bitmap fills sample big sources and are left to the direct draw).
fn cacheable(g: &Graphics) -> bool {
    let mut segments = 0;
    for p in g.paths() {
        let (contours, fill) = match p {
            PathItem::Fill(f) => (&f.contours, &f.fill),
            PathItem::Stroke(s) => (&s.contours, &s.paint),
        };
        if matches!(fill, Fill::Bitmap(_)) {
            return false;
        }
        segments += contours.iter().map(|c| c.segments.len() + 1).sum::<usize>();
        if segments > MAX_SEGMENTS {
            return false;
        }
    }
    true
}

/// The content hash of `g`: its paths' `Debug` text (every number at full precision)
/// through SipHash.
fn content_hash(g: &Graphics) -> u64 {
    use std::fmt::Write;
    let mut h = std::collections::hash_map::DefaultHasher::new();
    // Writing into a hasher cannot fail.
    let _ = write!(HashWriter(&mut h), "{:?}", g.paths());
    h.finish()
}

fn color_bits(ct: &ColorTransform) -> [u64; 8] {
    ct.fields().map(f64::to_bits)
}

impl RasterCache {
    /// Starts a frame: layers unused in the last frame are dropped once the cache is over
    /// its budget, and content hashes of drawings not seen lately are forgotten.
    pub(crate) fn begin_frame(&mut self, items: usize) {
        self.frame += 1;
        let last = self.frame - 1;
        if self.bytes > BUDGET_BYTES {
            self.layers.retain(|_, e| e.last_frame >= last);
            self.bytes = self.layers.values().map(|e| e.pixmap.data().len()).sum();
        }
        if self.contents.len() > 2 * items + 1024 {
            self.contents.retain(|_, (_, seen)| *seen >= last);
        }
    }

    /// The layer plan of `item` drawn through finite `device`, where `reach` is how far its
    /// strokes and anti-aliasing reach past its geometry in device pixels; `None` when the
    /// cache does not take it.
    pub(crate) fn plan(
        &mut self,
        item: &RenderItem<'_>,
        device: &Matrix,
        reach: f64,
        anti_alias: bool,
        view_scale: f64,
    ) -> Option<Plan> {
        let RenderContent::Graphics { graphics, key } = item.content else { return None };
        if !item.filters.is_empty() {
            return None;
        }
        let frame = self.frame;
        let content = match self.contents.get_mut(&key) {
            Some((hash, seen)) => {
                *seen = frame;
                *hash
            }
            None => {
                let hash = cacheable(graphics).then(|| content_hash(graphics));
                self.contents.insert(key, (hash, frame));
                hash
            }
        }?;
        let (fx, fy) = (device.tx.floor(), device.ty.floor());
        let sub = Matrix { tx: device.tx - fx, ty: device.ty - fy, ..*device };
        let rect = graphics.rect()?;
        let corners = [
            rect.top_left(),
            kinetica_core::Point::new(rect.right(), rect.y),
            kinetica_core::Point::new(rect.x, rect.bottom()),
            rect.bottom_right(),
        ];
        let dev = kinetica_core::Rectangle::from_points(corners.map(|p| sub.transform_point(p)))?;
        let (x0, y0) = ((dev.x - reach).floor(), (dev.y - reach).floor());
        let (x1, y1) = ((dev.right() + reach).ceil(), (dev.bottom() + reach).ceil());
        let side = f64::from(MAX_LAYER_SIDE);
        if !(x0.is_finite() && y0.is_finite()) || x1 - x0 > side || y1 - y0 > side {
            return None;
        }
        let at = (fx + x0, fy + y0);
        if at.0.abs() > 1.0e9 || at.1.abs() > 1.0e9 {
            return None;
        }
        let key = LayerKey {
            content,
            matrix: [device.a, device.b, device.c, device.d, sub.tx, sub.ty].map(f64::to_bits),
            color: color_bits(&item.color_transform),
            anti_alias,
            view_scale: view_scale.to_bits(),
        };
        Some(Plan {
            key,
            local: Matrix { tx: sub.tx - x0, ty: sub.ty - y0, ..*device },
            size: ((x1 - x0) as u32, (y1 - y0) as u32),
            at: (at.0 as i32, at.1 as i32),
        })
    }

    /// The cached layer for `key`, marked as used this frame.
    pub(crate) fn get(&mut self, key: &LayerKey) -> Option<Arc<Pixmap>> {
        let frame = self.frame;
        self.layers.get_mut(key).map(|e| {
            e.last_frame = frame;
            Arc::clone(&e.pixmap)
        })
    }

    /// Keeps `pixmap` as the layer for `key`.
    pub(crate) fn insert(&mut self, key: LayerKey, pixmap: Arc<Pixmap>) {
        self.bytes += pixmap.data().len();
        let old = self.layers.insert(key, Entry { pixmap, last_frame: self.frame });
        if let Some(old) = old {
            self.bytes -= old.pixmap.data().len();
        }
    }
}
