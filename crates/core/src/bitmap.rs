//! Bitmap pixels: `BitmapData` (Flash's `flash.display.BitmapData`) and the library that
//! owns them, which `Bitmap` display objects and bitmap fills refer to by [`BitmapId`].

mod noise;
mod ops;

pub use noise::{MAX_OCTAVES, PerlinOptions};
pub use ops::{PixelRect, ThresholdOp, blend_over};

use crate::geom::Rectangle;
use std::collections::HashMap;
use std::fmt;

/// Names one BitmapData in a [`BitmapLibrary`]: the handle a `Bitmap` object
/// ([`BitmapRef::id`](crate::display::BitmapRef::id)), a bitmap fill
/// ([`BitmapFill::bitmap`](crate::graphics::BitmapFill::bitmap)) and a renderer's texture cache
/// all use. [`BitmapLibrary::insert`] hands them out, unique across every library in the
/// process, so a renderer drawing several stages can cache by id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BitmapId(pub u64);

impl fmt::Display for BitmapId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "bitmap #{}", self.0)
    }
}

/// Largest width or height Flash Player 10 accepts for a BitmapData.
pub const MAX_SIDE: u32 = 8191;
/// Largest pixel count Flash Player 10 accepts for a BitmapData.
pub const MAX_PIXELS: u64 = 16_777_215;

/// Why a BitmapData could not be made.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum BitmapError {
    /// A side is 0, or past [`MAX_SIDE`], or the area past [`MAX_PIXELS`].
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The pixel buffer does not hold `width × height` values.
    BufferSize {
        /// Values expected.
        expected: usize,
        /// Values given.
        actual: usize,
    },
}

impl fmt::Display for BitmapError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BitmapError::InvalidSize { width, height } => write!(
                f,
                "invalid BitmapData size {width}×{height}: each side must be 1..={MAX_SIDE} and the area at most {MAX_PIXELS} pixels"
            ),
            BitmapError::BufferSize { expected, actual } => {
                write!(f, "pixel buffer holds {actual} values, expected {expected}")
            }
        }
    }
}

impl std::error::Error for BitmapError {}

/// A rectangle of pixels stored as straight (non-premultiplied) `0xAARRGGBB` values.
///
/// `clone()` is Flash's `BitmapData.clone()`: an independent copy.
/// An opaque BitmapData (`transparent == false`) keeps every alpha at 0xFF, as Flash does.
/// Reads and writes outside the bitmap are ignored; fractional coordinates truncate.
#[derive(Debug)]
pub struct BitmapData {
    /// Unique to this BitmapData in the process (a clone gets its own), so renderers can
    /// tell a replaced BitmapData from the one it replaced under the same [`BitmapId`].
    id: u64,
    width: u32,
    height: u32,
    transparent: bool,
    pixels: Vec<u32>,
    version: u64,
    /// Change tracking in two epochs, current first: where each epoch started (a version)
    /// and the box of what changed in it. See [`BitmapData::changed_since`].
    epochs: [(u64, Option<PixelRect>); 2],
}

fn next_id() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl Clone for BitmapData {
    fn clone(&self) -> Self {
        BitmapData {
            id: next_id(),
            width: self.width,
            height: self.height,
            transparent: self.transparent,
            pixels: self.pixels.clone(),
            version: self.version,
            epochs: self.epochs,
        }
    }
}

/// Equal when the size, transparency and pixels are (identity and history do not count).
impl PartialEq for BitmapData {
    fn eq(&self, o: &Self) -> bool {
        (self.width, self.height, self.transparent) == (o.width, o.height, o.transparent)
            && self.pixels == o.pixels
    }
}

/// What changed in a bitmap since a version a renderer last uploaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Changes {
    /// Nothing.
    None,
    /// At most the pixels in this rectangle.
    Region(PixelRect),
    /// Anything: upload the whole bitmap.
    All,
}

impl BitmapData {
    /// A bitmap filled with `fill_color` (`0xAARRGGBB`; alpha forced to 0xFF when opaque).
    ///
    /// # Errors
    /// [`BitmapError::InvalidSize`] for a zero side or one past Flash's limits.
    pub fn new(
        width: u32,
        height: u32,
        transparent: bool,
        fill_color: u32,
    ) -> Result<Self, BitmapError> {
        check_size(width, height)?;
        let fill = if transparent { fill_color } else { fill_color | 0xFF00_0000 };
        Ok(BitmapData {
            id: next_id(),
            width,
            height,
            transparent,
            pixels: vec![fill; (width * height) as usize],
            version: 0,
            epochs: [(0, None), (0, None)],
        })
    }

    /// A bitmap over existing straight ARGB pixels, row by row.
    ///
    /// # Errors
    /// [`BitmapError::InvalidSize`] as for [`new`](Self::new), or
    /// [`BitmapError::BufferSize`] when `pixels` is not `width × height` long.
    pub fn from_argb(
        width: u32,
        height: u32,
        transparent: bool,
        mut pixels: Vec<u32>,
    ) -> Result<Self, BitmapError> {
        check_size(width, height)?;
        let expected = (width * height) as usize;
        if pixels.len() != expected {
            return Err(BitmapError::BufferSize { expected, actual: pixels.len() });
        }
        if !transparent {
            pixels.iter_mut().for_each(|p| *p |= 0xFF00_0000);
        }
        Ok(BitmapData {
            id: next_id(),
            width,
            height,
            transparent,
            pixels,
            version: 0,
            epochs: [(0, None); 2],
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// Whether pixels carry their own alpha.
    pub fn transparent(&self) -> bool {
        self.transparent
    }
    /// The whole bitmap as a rectangle at the origin.
    pub fn rect(&self) -> Rectangle {
        Rectangle::new(0.0, 0.0, self.width as f64, self.height as f64)
    }
    /// This BitmapData's process-unique identity (new for every bitmap and every clone):
    /// a renderer's cached texture is this bitmap's only if they match. Not the
    /// [`BitmapId`] a library stores it under: replacing the data behind one `BitmapId`
    /// (`*library.get_mut(id)? = other`) changes the instance id, not the `BitmapId`.
    pub fn instance_id(&self) -> u64 {
        self.id
    }
    /// Bumped by every change, so renderers can cache uploads.
    pub fn version(&self) -> u64 {
        self.version
    }
    /// The pixels, row by row, as straight `0xAARRGGBB`.
    pub fn pixels(&self) -> &[u32] {
        &self.pixels
    }

    /// Records a change of the whole bitmap: bumps the version renderers key their caches on.
    pub(crate) fn touch(&mut self) {
        let all = PixelRect { x: 0, y: 0, width: self.width, height: self.height };
        self.touch_rect(all);
    }

    /// Records a change inside `r`.
    pub(crate) fn touch_rect(&mut self, r: PixelRect) {
        self.version += 1;
        let cur = &mut self.epochs[0].1;
        *cur = Some(cur.map_or(r, |c| c.union(r)));
    }

    /// Where the pixels may differ from those at `version` (an earlier
    /// [`version`](Self::version)), so a GPU backend re-uploads only that: [`Changes::None`]
    /// when nothing changed, a region covering every change when `version` lies in the
    /// current or previous epoch, and [`Changes::All`] for anything older.
    ///
    /// Epochs turn over with [`start_epoch`](Self::start_epoch), which the stage calls for
    /// every bitmap once a frame, so a renderer that uploads every frame always gets a
    /// region: the union of this frame's and last frame's changes.
    pub fn changed_since(&self, version: u64) -> Changes {
        if version >= self.version {
            return Changes::None;
        }
        let [(cur_start, cur), (prev_start, prev)] = self.epochs;
        let region = if version >= cur_start {
            cur
        } else if version >= prev_start {
            match (cur, prev) {
                (Some(a), Some(b)) => Some(a.union(b)),
                (a, b) => a.or(b),
            }
        } else {
            return Changes::All;
        };
        region.map_or(Changes::All, Changes::Region)
    }

    /// Starts a new change-tracking epoch (the current one becomes the previous one).
    pub fn start_epoch(&mut self) {
        self.epochs = [(self.version, None), self.epochs[0]];
    }

    fn index(&self, x: f64, y: f64) -> Option<usize> {
        let (x, y) = (x.trunc(), y.trunc());
        let inside = x >= 0.0 && y >= 0.0 && x < self.width as f64 && y < self.height as f64;
        inside.then(|| y as usize * self.width as usize + x as usize)
    }

    /// The `0xAARRGGBB` pixel at (x, y), or 0 outside the bitmap (Flash `getPixel32`).
    pub fn get_pixel32(&self, x: f64, y: f64) -> u32 {
        self.index(x, y).map_or(0, |i| self.pixels[i])
    }

    /// The `0xRRGGBB` pixel at (x, y), alpha dropped, or 0 outside (Flash `getPixel`).
    pub fn get_pixel(&self, x: f64, y: f64) -> u32 {
        self.get_pixel32(x, y) & 0xFF_FFFF
    }

    /// Sets the pixel at (x, y) to `0xAARRGGBB`; ignored outside the bitmap.
    pub fn set_pixel32(&mut self, x: f64, y: f64, argb: u32) {
        if let Some(i) = self.index(x, y) {
            self.pixels[i] = if self.transparent { argb } else { argb | 0xFF00_0000 };
            self.touch_pixel(i);
        }
    }

    fn touch_pixel(&mut self, i: usize) {
        let w = self.width as usize;
        self.touch_rect(PixelRect { x: (i % w) as u32, y: (i / w) as u32, width: 1, height: 1 });
    }

    /// Sets the colour at (x, y), keeping its alpha; ignored outside the bitmap.
    pub fn set_pixel(&mut self, x: f64, y: f64, rgb: u32) {
        if let Some(i) = self.index(x, y) {
            self.pixels[i] = (self.pixels[i] & 0xFF00_0000) | (rgb & 0xFF_FFFF);
            self.touch_pixel(i);
        }
    }

    /// Fills the part of `rect` inside the bitmap with `argb` (Flash `fillRect`); a
    /// non-finite or empty rectangle changes nothing.
    pub fn fill_rect(&mut self, rect: Rectangle, argb: u32) {
        let finite = [rect.x, rect.y, rect.width, rect.height].iter().all(|v| v.is_finite());
        let r = rect.intersection(&self.rect());
        if !finite || r.is_empty() {
            return;
        }
        let color = if self.transparent { argb } else { argb | 0xFF00_0000 };
        let (x0, y0) = (r.x.floor() as usize, r.y.floor() as usize);
        let (x1, y1) = (r.right().ceil() as usize, r.bottom().ceil() as usize);
        for y in y0..y1.min(self.height as usize) {
            let row = y * self.width as usize;
            self.pixels[row + x0..row + x1.min(self.width as usize)].fill(color);
        }
        let (x1, y1) = (x1.min(self.width as usize), y1.min(self.height as usize));
        self.touch_rect(PixelRect {
            x: x0 as u32,
            y: y0 as u32,
            width: (x1 - x0) as u32,
            height: (y1 - y0) as u32,
        });
    }
}

fn check_size(width: u32, height: u32) -> Result<(), BitmapError> {
    let ok = width >= 1
        && height >= 1
        && width <= MAX_SIDE
        && height <= MAX_SIDE
        && u64::from(width) * u64::from(height) <= MAX_PIXELS;
    if ok { Ok(()) } else { Err(BitmapError::InvalidSize { width, height }) }
}

/// Owns every BitmapData of a stage under a [`BitmapId`], the id that `Bitmap` objects
/// ([`BitmapRef::id`](crate::display::BitmapRef::id)) and bitmap fills
/// ([`BitmapFill::bitmap`](crate::graphics::BitmapFill::bitmap)) carry.
#[derive(Debug, Clone, Default)]
pub struct BitmapLibrary {
    bitmaps: HashMap<BitmapId, BitmapData>,
}

impl BitmapLibrary {
    /// An empty library.
    pub fn new() -> Self {
        Self::default()
    }

    /// Stores `data` and returns its id. Ids are unique across every library in the
    /// process, so a renderer drawing several stages can cache textures by id.
    pub fn insert(&mut self, data: BitmapData) -> BitmapId {
        static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let id = BitmapId(NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed));
        self.bitmaps.insert(id, data);
        id
    }

    /// The bitmap under `id`, if any.
    pub fn get(&self, id: BitmapId) -> Option<&BitmapData> {
        self.bitmaps.get(&id)
    }

    /// The bitmap under `id` for changing, if any.
    pub fn get_mut(&mut self, id: BitmapId) -> Option<&mut BitmapData> {
        self.bitmaps.get_mut(&id)
    }

    /// Starts a new change-tracking epoch in every bitmap
    /// ([`BitmapData::start_epoch`]); the stage calls it once a frame.
    pub fn start_epoch(&mut self) {
        self.bitmaps.values_mut().for_each(BitmapData::start_epoch);
    }

    /// Every id and bitmap, in no particular order.
    pub fn iter(&self) -> impl Iterator<Item = (BitmapId, &BitmapData)> {
        self.bitmaps.iter().map(|(&k, v)| (k, v))
    }

    /// Removes and returns the bitmap under `id` (Flash `dispose`).
    pub fn remove(&mut self, id: BitmapId) -> Option<BitmapData> {
        self.bitmaps.remove(&id)
    }

    /// How many bitmaps are stored.
    pub fn len(&self) -> usize {
        self.bitmaps.len()
    }

    /// Whether no bitmap is stored.
    pub fn is_empty(&self) -> bool {
        self.bitmaps.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opaque_and_transparent_pixels() {
        // Chapter 4: an opaque red BitmapData reads 0xFF0000 (0xFFFF0000 with alpha) everywhere.
        let red = BitmapData::new(100, 100, false, 0xFF0000).unwrap();
        assert_eq!(red.get_pixel(0.0, 0.0), 0xFF0000);
        assert_eq!(red.get_pixel32(99.0, 99.0), 0xFFFF0000);
        // Chapter 4: a transparent BitmapData starts at 0 and keeps what setPixel32 writes.
        let mut clear = BitmapData::new(20, 20, true, 0).unwrap();
        assert_eq!(clear.get_pixel32(3.0, 3.0), 0);
        clear.set_pixel32(10.0, 10.0, 0xFF336699);
        assert_eq!(clear.get_pixel32(10.0, 10.0), 0xFF336699);
        assert_eq!(clear.get_pixel(10.9, 10.2), 0x336699);
        assert_eq!(clear.version(), 1);
    }

    #[test]
    fn out_of_range_is_ignored() {
        // Chapter 4: reads and writes outside the bitmap are ignored.
        let mut b = BitmapData::new(4, 4, true, 0).unwrap();
        for (x, y) in [(-1.0, 0.0), (4.0, 0.0), (0.0, 4.0), (f64::NAN, 1.0), (f64::INFINITY, 1.0)] {
            b.set_pixel32(x, y, 0xFFFFFFFF);
            assert_eq!(b.get_pixel32(x, y), 0);
        }
        assert!(b.pixels().iter().all(|&p| p == 0));
        assert_eq!(b.version(), 0);
        b.set_pixel32(-0.5, 0.0, 0xFF000001);
        assert_eq!(b.get_pixel32(0.0, 0.0), 0xFF000001, "-0.5 truncates to 0");
    }

    #[test]
    fn sizes_and_buffers() {
        assert!(BitmapData::new(0, 5, true, 0).is_err());
        assert!(BitmapData::new(8192, 1, true, 0).is_err());
        assert!(BitmapData::new(8191, 2049, true, 0).is_err());
        let e = BitmapData::new(16384, 16384, true, 0).unwrap_err();
        assert!(e.to_string().contains("16384×16384"));
        let e = BitmapData::from_argb(2, 2, true, vec![0; 3]).unwrap_err();
        assert_eq!(e, BitmapError::BufferSize { expected: 4, actual: 3 });
        let b = BitmapData::from_argb(1, 1, false, vec![0x00123456]).unwrap();
        assert_eq!(b.get_pixel32(0.0, 0.0), 0xFF123456);
    }

    #[test]
    fn fill_rect_clips() {
        let mut b = BitmapData::new(4, 3, false, 0).unwrap();
        b.fill_rect(Rectangle::new(2.0, 1.0, 10.0, 10.0), 0x00FF00);
        assert_eq!(b.get_pixel32(3.0, 2.0), 0xFF00FF00);
        assert_eq!(b.get_pixel32(1.0, 2.0), 0xFF000000);
        b.fill_rect(Rectangle::new(f64::NAN, 0.0, 1.0, 1.0), 0xFFFFFF);
        b.fill_rect(Rectangle::new(0.0, 0.0, -1.0, 1.0), 0xFFFFFF);
        assert_eq!(b.get_pixel32(0.0, 0.0), 0xFF000000);
    }

    #[test]
    fn changes_are_tracked_per_epoch() {
        let mut b = BitmapData::new(100, 100, true, 0).unwrap();
        assert_eq!(b.changed_since(0), Changes::None);
        b.set_pixel32(10.0, 20.0, 1);
        b.set_pixel32(12.0, 25.0, 1);
        let r = PixelRect { x: 10, y: 20, width: 3, height: 6 };
        assert_eq!(b.changed_since(0), Changes::Region(r));
        let seen = b.version();
        assert_eq!(b.changed_since(seen), Changes::None);
        b.start_epoch();
        b.fill_rect(Rectangle::new(50.0, 50.0, 10.0, 5.0), 2);
        let fill = PixelRect { x: 50, y: 50, width: 10, height: 5 };
        assert_eq!(b.changed_since(seen), Changes::Region(fill));
        assert_eq!(b.changed_since(0), Changes::Region(r.union(fill)), "previous epoch too");
        b.start_epoch();
        b.start_epoch();
        b.set_pixel32(0.0, 0.0, 3);
        assert_eq!(b.changed_since(0), Changes::All, "older than both epochs");
        b.set_pixel32(500.0, 0.0, 3);
        b.noise(1, 0, 255, 7, false);
        assert_eq!(
            b.changed_since(b.version() - 1),
            Changes::Region(PixelRect { x: 0, y: 0, width: 100, height: 100 })
        );
    }

    #[test]
    fn ids_are_unique_and_clones_equal() {
        let a = BitmapData::new(2, 2, true, 5).unwrap();
        let b = BitmapData::new(2, 2, true, 5).unwrap();
        let c = a.clone();
        assert_ne!(a.instance_id(), b.instance_id());
        assert_ne!(a.instance_id(), c.instance_id(), "a clone is a new bitmap");
        assert_eq!(a, b, "equality is by pixels");
        assert_eq!(a, c);
        assert_eq!(c.version(), a.version());
    }

    #[test]
    fn library_keys() {
        let mut lib = BitmapLibrary::new();
        let a = lib.insert(BitmapData::new(1, 1, true, 1).unwrap());
        let b = lib.insert(BitmapData::new(1, 1, true, 2).unwrap());
        assert_ne!(a, b);
        assert_eq!(lib.get(b).unwrap().get_pixel32(0.0, 0.0), 2);
        lib.get_mut(a).unwrap().set_pixel32(0.0, 0.0, 7);
        assert_eq!(lib.remove(a).unwrap().get_pixel32(0.0, 0.0), 7);
        assert!(lib.get(a).is_none());
        assert_eq!(lib.len(), 1);
    }
}
