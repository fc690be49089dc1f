//! BitmapData's whole-region operations: copy, scroll, threshold, colour transform and
//! pixel vectors. Rectangles are clipped to both bitmaps; fractions truncate, as Flash.

use super::BitmapData;
use crate::geom::color;
use crate::geom::{ColorTransform, Point, Rectangle};

/// An integer pixel rectangle, already clipped to a bitmap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    /// Left column.
    pub x: u32,
    /// Top row.
    pub y: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// The comparison of [`BitmapData::threshold`] (Flash passes it as a string: `"<"`, `"<="`,
/// `">"`, `">="`, `"=="`, `"!="`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThresholdOp {
    /// `<`
    Less,
    /// `<=`
    LessOrEqual,
    /// `>`
    Greater,
    /// `>=`
    GreaterOrEqual,
    /// `==`
    Equal,
    /// `!=`
    NotEqual,
}

impl PixelRect {
    /// The smallest rectangle holding both.
    #[must_use]
    pub fn union(self, o: PixelRect) -> PixelRect {
        let x0 = self.x.min(o.x);
        let y0 = self.y.min(o.y);
        let x1 = (self.x + self.width).max(o.x + o.width);
        let y1 = (self.y + self.height).max(o.y + o.height);
        PixelRect { x: x0, y: y0, width: x1 - x0, height: y1 - y0 }
    }
}

impl ThresholdOp {
    /// Parses Flash's operation string; `None` for anything else (Flash throws there).
    pub fn parse(s: &str) -> Option<ThresholdOp> {
        Some(match s {
            "<" => ThresholdOp::Less,
            "<=" => ThresholdOp::LessOrEqual,
            ">" => ThresholdOp::Greater,
            ">=" => ThresholdOp::GreaterOrEqual,
            "==" => ThresholdOp::Equal,
            "!=" => ThresholdOp::NotEqual,
            _ => return None,
        })
    }

    fn test(self, a: u32, b: u32) -> bool {
        match self {
            ThresholdOp::Less => a < b,
            ThresholdOp::LessOrEqual => a <= b,
            ThresholdOp::Greater => a > b,
            ThresholdOp::GreaterOrEqual => a >= b,
            ThresholdOp::Equal => a == b,
            ThresholdOp::NotEqual => a != b,
        }
    }
}

/// Source-over of two straight ARGB colours, giving straight ARGB.
pub fn blend_over(src: u32, dst: u32) -> u32 {
    let (sa, sr, sg, sb) = color::extract32(src);
    if sa == 255 {
        return src;
    }
    if sa == 0 {
        return dst;
    }
    let (da, dr, dg, db) = color::extract32(dst);
    let (sa, da) = (f64::from(sa) / 255.0, f64::from(da) / 255.0);
    let oa = sa + da * (1.0 - sa);
    let ch = |s: u32, d: u32| {
        ((f64::from(s) * sa + f64::from(d) * da * (1.0 - sa)) / oa).round().clamp(0.0, 255.0) as u32
    };
    color::combine32((oa * 255.0).round() as u32, ch(sr, dr), ch(sg, dg), ch(sb, db))
}

impl BitmapData {
    /// `rect` truncated to whole pixels and clipped to this bitmap; `None` when it is not
    /// finite or nothing is left.
    pub fn clip_rect(&self, rect: Rectangle) -> Option<PixelRect> {
        if ![rect.x, rect.y, rect.width, rect.height].iter().all(|v| v.is_finite()) {
            return None;
        }
        let x0 = rect.x.trunc().max(0.0);
        let y0 = rect.y.trunc().max(0.0);
        let x1 = (rect.x + rect.width).trunc().min(f64::from(self.width));
        let y1 = (rect.y + rect.height).trunc().min(f64::from(self.height));
        (x1 > x0 && y1 > y0).then_some(PixelRect {
            x: x0 as u32,
            y: y0 as u32,
            width: (x1 - x0) as u32,
            height: (y1 - y0) as u32,
        })
    }

    fn stored(&self, argb: u32) -> u32 {
        if self.transparent { argb } else { argb | 0xFF00_0000 }
    }

    /// Copies `source_rect` of `source` to `dest_point` here (Flash `copyPixels`). With
    /// `merge_alpha` the source is composited over the existing pixels; without it pixels
    /// are replaced (and made opaque in an opaque bitmap). Parts outside either bitmap are
    /// skipped.
    pub fn copy_pixels(
        &mut self,
        source: &BitmapData,
        source_rect: Rectangle,
        dest_point: Point,
        merge_alpha: bool,
    ) {
        let mapping = self.map_region(source, source_rect, dest_point);
        let Some((s, dx, dy)) = mapping else { return };
        let mut changed: Option<PixelRect> = None;
        for row in 0..s.height {
            for col in 0..s.width {
                let (sx, sy) = (s.x + col, s.y + row);
                let (tx, ty) = (dx + i64::from(col), dy + i64::from(row));
                if tx < 0 || ty < 0 || tx >= i64::from(self.width) || ty >= i64::from(self.height) {
                    continue;
                }
                let src = source.pixels[(sy * source.width + sx) as usize];
                let i = ty as usize * self.width as usize + tx as usize;
                let px = if merge_alpha { blend_over(src, self.pixels[i]) } else { src };
                self.pixels[i] = self.stored(px);
                let here = PixelRect { x: tx as u32, y: ty as u32, width: 1, height: 1 };
                changed = Some(changed.map_or(here, |c| c.union(here)));
            }
        }
        if let Some(r) = changed {
            self.touch_rect(r);
        }
    }

    /// The clipped source rectangle and where its top-left lands here.
    fn map_region(
        &self,
        source: &BitmapData,
        source_rect: Rectangle,
        dest_point: Point,
    ) -> Option<(PixelRect, i64, i64)> {
        if !(dest_point.x.is_finite() && dest_point.y.is_finite()) {
            return None;
        }
        let s = source.clip_rect(source_rect)?;
        // Clipping the source's left/top edge moves the destination with it.
        let shift_x = f64::from(s.x) - source_rect.x.trunc();
        let shift_y = f64::from(s.y) - source_rect.y.trunc();
        let dx = (dest_point.x.trunc() + shift_x).clamp(-1e12, 1e12) as i64;
        let dy = (dest_point.y.trunc() + shift_y).clamp(-1e12, 1e12) as i64;
        Some((s, dx, dy))
    }

    /// Moves the pixels by (dx, dy) (Flash `scroll`); the uncovered strip keeps its old pixels.
    pub fn scroll(&mut self, dx: i32, dy: i32) {
        let copy = self.pixels.clone();
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        let mut changed = false;
        for y in 0..h {
            let sy = y - i64::from(dy);
            if !(0..h).contains(&sy) {
                continue;
            }
            for x in 0..w {
                let sx = x - i64::from(dx);
                if (0..w).contains(&sx) {
                    self.pixels[(y * w + x) as usize] = copy[(sy * w + sx) as usize];
                    changed = true;
                }
            }
        }
        if changed && (dx != 0 || dy != 0) {
            self.touch();
        }
    }

    /// Tests each pixel of `source_rect` in `source` and writes the result at `dest_point`
    /// here (Flash `threshold`). A pixel passes when `op(pixel & mask, threshold & mask)`;
    /// it is then set to `color`, otherwise copied from the source when `copy_source` (and
    /// left alone when not). Returns how many pixels passed.
    #[allow(clippy::too_many_arguments)]
    pub fn threshold(
        &mut self,
        source: &BitmapData,
        source_rect: Rectangle,
        dest_point: Point,
        op: ThresholdOp,
        threshold: u32,
        color: u32,
        mask: u32,
        copy_source: bool,
    ) -> u32 {
        let Some((s, dx, dy)) = self.map_region(source, source_rect, dest_point) else { return 0 };
        let mut count = 0;
        let mut out = Vec::new();
        for row in 0..s.height {
            for col in 0..s.width {
                let src = source.pixels[((s.y + row) * source.width + s.x + col) as usize];
                let pass = op.test(src & mask, threshold & mask);
                count += u32::from(pass);
                let (tx, ty) = (dx + i64::from(col), dy + i64::from(row));
                let inside =
                    tx >= 0 && ty >= 0 && tx < i64::from(self.width) && ty < i64::from(self.height);
                if inside && (pass || copy_source) {
                    out.push((
                        ty as usize * self.width as usize + tx as usize,
                        if pass { color } else { src },
                    ));
                }
            }
        }
        if !out.is_empty() {
            for (i, px) in out {
                self.pixels[i] = self.stored(px);
            }
            self.touch();
        }
        count
    }

    /// Applies `ct` to every pixel in `rect` (Flash `BitmapData.colorTransform`).
    pub fn color_transform(&mut self, rect: Rectangle, ct: &ColorTransform) {
        let Some(r) = self.clip_rect(rect) else { return };
        for y in r.y..r.y + r.height {
            let row = (y * self.width) as usize;
            for x in r.x..r.x + r.width {
                let i = row + x as usize;
                self.pixels[i] = self.stored(ct.apply(self.pixels[i]));
            }
        }
        self.touch_rect(r);
    }

    /// The pixels of `rect`, row by row (Flash `getVector`); empty when nothing is inside.
    pub fn get_vector(&self, rect: Rectangle) -> Vec<u32> {
        let Some(r) = self.clip_rect(rect) else { return Vec::new() };
        let mut out = Vec::with_capacity((r.width * r.height) as usize);
        for y in r.y..r.y + r.height {
            let row = (y * self.width) as usize;
            out.extend_from_slice(&self.pixels[row + r.x as usize..row + (r.x + r.width) as usize]);
        }
        out
    }

    /// Writes `pixels` row by row into `rect` clipped to the bitmap (Flash `setVector`).
    ///
    /// # Errors
    /// [`BitmapError::BufferSize`](super::BitmapError::BufferSize) when `pixels` does not
    /// hold exactly one value per pixel of the clipped rectangle (nothing is written).
    pub fn set_vector(
        &mut self,
        rect: Rectangle,
        pixels: &[u32],
    ) -> Result<(), super::BitmapError> {
        let Some(r) = self.clip_rect(rect) else {
            return if pixels.is_empty() {
                Ok(())
            } else {
                Err(super::BitmapError::BufferSize { expected: 0, actual: pixels.len() })
            };
        };
        let expected = (r.width * r.height) as usize;
        if pixels.len() != expected {
            return Err(super::BitmapError::BufferSize { expected, actual: pixels.len() });
        }
        for (k, chunk) in pixels.chunks(r.width as usize).enumerate() {
            let row = ((r.y + k as u32) * self.width + r.x) as usize;
            for (dst, &src) in self.pixels[row..row + chunk.len()].iter_mut().zip(chunk) {
                *dst = if self.transparent { src } else { src | 0xFF00_0000 };
            }
        }
        self.touch_rect(r);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp(w: u32, h: u32) -> BitmapData {
        BitmapData::from_argb(w, h, true, (0..w * h).map(|i| 0xFF00_0000 | i).collect()).unwrap()
    }

    #[test]
    fn clone_is_independent() {
        let a = ramp(3, 3);
        let mut b = a.clone();
        b.set_pixel32(0.0, 0.0, 0);
        assert_eq!(a.get_pixel32(0.0, 0.0), 0xFF00_0000);
        assert_eq!(b.get_pixel32(0.0, 0.0), 0);
    }

    #[test]
    fn copy_pixels_clips_and_merges() {
        let src = ramp(4, 4);
        let mut dst = BitmapData::new(4, 4, true, 0).unwrap();
        dst.copy_pixels(&src, Rectangle::new(1.0, 1.0, 2.0, 2.0), Point::new(3.0, 0.0), false);
        assert_eq!(dst.get_pixel32(3.0, 0.0), 0xFF00_0005, "src (1,1) lands at (3,0)");
        assert_eq!(dst.get_pixel32(3.0, 1.0), 0xFF00_0009);
        assert_eq!(dst.get_pixel32(2.0, 0.0), 0, "left of the destination untouched");
        // A source rect hanging off the top-left shifts the destination with the clip.
        let mut d2 = BitmapData::new(4, 4, true, 0).unwrap();
        d2.copy_pixels(&src, Rectangle::new(-1.0, -1.0, 2.0, 2.0), Point::new(0.0, 0.0), false);
        assert_eq!(d2.get_pixel32(1.0, 1.0), 0xFF00_0000);
        assert_eq!(d2.get_pixel32(0.0, 0.0), 0);
        // Merge: half-transparent white over opaque black is mid grey.
        let half = BitmapData::new(1, 1, true, 0x80FF_FFFF).unwrap();
        let mut black = BitmapData::new(1, 1, false, 0).unwrap();
        black.copy_pixels(&half, half.rect(), Point::new(0.0, 0.0), true);
        assert_eq!(black.get_pixel32(0.0, 0.0), 0xFF80_8080);
        let mut o = BitmapData::new(1, 1, false, 0).unwrap();
        o.copy_pixels(&half, half.rect(), Point::new(0.0, 0.0), false);
        assert_eq!(o.get_pixel32(0.0, 0.0), 0xFFFF_FFFF, "opaque target forces alpha");
        let v = o.version();
        o.copy_pixels(&half, half.rect(), Point::new(f64::NAN, 0.0), false);
        o.copy_pixels(&half, half.rect(), Point::new(5.0, 0.0), false);
        assert_eq!(o.version(), v, "nothing lands: no change");
    }

    #[test]
    fn scroll_moves_and_keeps_the_strip() {
        let mut b = ramp(3, 1);
        b.scroll(1, 0);
        assert_eq!(b.pixels(), &[0xFF00_0000, 0xFF00_0000, 0xFF00_0001]);
        b.scroll(-5, 0);
        assert_eq!(b.pixels(), &[0xFF00_0000, 0xFF00_0000, 0xFF00_0001], "all off: unchanged");
    }

    #[test]
    fn threshold_counts_and_writes() {
        let src = ramp(4, 1);
        let mut dst = BitmapData::new(4, 1, true, 0).unwrap();
        let n = dst.threshold(
            &src,
            src.rect(),
            Point::new(0.0, 0.0),
            ThresholdOp::GreaterOrEqual,
            0x0000_0002,
            0xFFFF_0000,
            0x0000_00FF,
            true,
        );
        assert_eq!(n, 2);
        assert_eq!(dst.pixels(), &[0xFF00_0000, 0xFF00_0001, 0xFFFF_0000, 0xFFFF_0000]);
        assert_eq!(ThresholdOp::parse("!="), Some(ThresholdOp::NotEqual));
        assert_eq!(ThresholdOp::parse("=<"), None);
    }

    #[test]
    fn color_transform_on_a_region() {
        // Chapter 4: on a bitmap: the negative of 0x336699 is 0xCC9966.
        let mut b = BitmapData::new(2, 1, false, 0x336699).unwrap();
        let neg = ColorTransform::new(-1.0, -1.0, -1.0, 1.0, 255.0, 255.0, 255.0, 0.0);
        b.color_transform(Rectangle::new(1.0, 0.0, 1.0, 1.0), &neg);
        assert_eq!(b.get_pixel(0.0, 0.0), 0x336699);
        assert_eq!(b.get_pixel(1.0, 0.0), 0xCC9966);
    }

    #[test]
    fn vectors_round_trip_and_check_lengths() {
        let mut b = BitmapData::new(3, 3, true, 0).unwrap();
        let r = Rectangle::new(1.0, 1.0, 5.0, 5.0);
        b.set_vector(r, &[1, 2, 3, 4]).unwrap();
        assert_eq!(b.get_vector(r), vec![1, 2, 3, 4]);
        assert_eq!(b.get_pixel32(2.0, 2.0), 4);
        assert!(b.set_vector(r, &[1, 2, 3]).is_err());
        assert!(b.set_vector(Rectangle::new(9.0, 9.0, 1.0, 1.0), &[]).is_ok());
        assert!(b.get_vector(Rectangle::new(f64::NAN, 0.0, 1.0, 1.0)).is_empty());
    }
}
