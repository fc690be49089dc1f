//! Direct source-over copies of premultiplied pixmaps at whole-pixel offsets: Flash's
//! fast path for untransformed bitmaps, byte for byte what tiny-skia's pattern pipeline
//! gives for the same draw.
//!
//! A pixmap drawn through a transform that only moves it by whole pixels samples each
//! source pixel exactly once (tiny-skia itself drops bilinear filtering there), so the
//! draw is a per-pixel blend. tiny-skia runs it in its `f32` pipeline: each channel is
//! loaded as `v as f32 * (1 / 255)`, blended as `d · (1 − sa) + s` and stored as
//! `round(clamp(x, 0, 1) · 255)` with ties to even (the SSE conversion). [`blend`] does
//! the same operations in the same order, so the result is identical — the tests compare
//! it with `draw_pixmap` over every source alpha and colour.

use tiny_skia::{PixmapMut, PixmapRef, PremultipliedColorU8, Transform};

/// tiny-skia's `u8 → f32` factor (`1.0 / 255.0` rounded to `f32`).
const FACTOR: f32 = 1.0 / 255.0;

/// The whole-pixel offset of `ts` when it is a pure translation by integers that fit in
/// an `i32`; `None` for anything else (scale, skew, rotation, fractions).
pub(crate) fn whole_pixel_offset(ts: &Transform) -> Option<(i32, i32)> {
    let whole = |v: f32| v == v.trunc() && v.abs() < 1.0e9;
    (ts.sx == 1.0 && ts.sy == 1.0 && ts.kx == 0.0 && ts.ky == 0.0 && whole(ts.tx) && whole(ts.ty))
        .then_some((ts.tx as i32, ts.ty as i32))
}

/// One channel of tiny-skia's `f32` source-over: `d · inv_sa + s`, clamped and rounded.
#[inline(always)]
fn channel(s: u8, d: u8, inv_sa: f32) -> u8 {
    let v = (f32::from(d) * FACTOR) * inv_sa + f32::from(s) * FACTOR;
    (v.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

/// `src` over `dst`, exactly as tiny-skia's pattern pipeline blends one pixel.
#[inline(always)]
pub(crate) fn blend(src: PremultipliedColorU8, dst: PremultipliedColorU8) -> PremultipliedColorU8 {
    match src.alpha() {
        // Opaque: `1 − 255 · FACTOR` is exactly 0 in `f32`, so the source is stored as is.
        255 => src,
        // Transparent (premultiplied, so all zero): `d · 1 + 0` stores `d` back.
        0 => dst,
        a => {
            let inv = 1.0 - f32::from(a) * FACTOR;
            let c = |s: u8, d: u8| channel(s, d, inv);
            let out_a = c(a, dst.alpha());
            // The pipeline's own rounding keeps each colour channel within the alpha
            // (premultiplied inputs stay premultiplied); `min` only guards the type.
            PremultipliedColorU8::from_rgba(
                c(src.red(), dst.red()).min(out_a),
                c(src.green(), dst.green()).min(out_a),
                c(src.blue(), dst.blue()).min(out_a),
                out_a,
            )
            .unwrap_or(dst)
        }
    }
}

/// Draws `src` with its top-left corner at target pixel `(x, y)`, source-over, touching
/// only target rows in `rows` (the whole target when `None`). Parts outside the target are
/// cut off, as tiny-skia clips them.
pub(crate) fn blit(
    target: &mut PixmapMut<'_>,
    src: PixmapRef<'_>,
    (x, y): (i32, i32),
    rows: Option<(u32, u32)>,
) {
    let (tw, th) = (i64::from(target.width()), i64::from(target.height()));
    let (sw, sh) = (i64::from(src.width()), i64::from(src.height()));
    let (row_lo, row_hi) = rows.map_or((0, th), |(a, b)| (i64::from(a), i64::from(b).min(th)));
    let (x, y) = (i64::from(x), i64::from(y));
    let (x0, x1) = (x.max(0), (x + sw).min(tw));
    let (y0, y1) = (y.max(row_lo), (y + sh).min(row_hi));
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let (tw, sw) = (tw as usize, sw as usize);
    let span = (x1 - x0) as usize;
    let src_px = src.pixels();
    let dst_px = target.pixels_mut();
    for ty in y0..y1 {
        let s_start = (ty - y) as usize * sw + (x0 - x) as usize;
        let d_start = ty as usize * tw + x0 as usize;
        let s_row = &src_px[s_start..s_start + span];
        let d_row = &mut dst_px[d_start..d_start + span];
        for (d, &s) in d_row.iter_mut().zip(s_row) {
            *d = blend(s, *d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu::testing::{Rng, assert_rows_only, backdrop};
    use tiny_skia::{FilterQuality, Pixmap, PixmapPaint};

    /// A pixmap whose pixel `(s, a)` is premultiplied colour `s` at alpha `a` for every
    /// `s <= a`, (transparent elsewhere), so one draw tries every source pixel value.
    fn every_source() -> Pixmap {
        let mut pm = Pixmap::new(256, 256).unwrap();
        for a in 0..256u32 {
            for s in 0..=a {
                let (a8, s8) = (a as u8, s as u8);
                let c = PremultipliedColorU8::from_rgba(s8, s8 / 2, a8 - s8 / 3, a8).unwrap();
                pm.pixels_mut()[(a * 256 + s) as usize] = c;
            }
        }
        pm
    }

    #[test]
    fn blend_matches_tiny_skia_for_every_source_pixel() {
        let src = every_source();
        for seed in 0..6 {
            let mut expected = backdrop(256, 256, &mut Rng::seeded(seed));
            let mut actual = expected.clone();
            // Bilinear too: tiny-skia drops it for whole-pixel moves, and so does the blit.
            let quality =
                if seed % 2 == 0 { FilterQuality::Nearest } else { FilterQuality::Bilinear };
            let paint = PixmapPaint { quality, ..PixmapPaint::default() };
            expected.draw_pixmap(0, 0, src.as_ref(), &paint, Transform::identity(), None);
            blit(&mut actual.as_mut(), src.as_ref(), (0, 0), None);
            assert!(expected.data() == actual.data(), "seed {seed}");
        }
    }

    #[test]
    fn offsets_and_clipping_match_tiny_skia() {
        let src = backdrop(23, 17, &mut Rng::seeded(99));
        for &(x, y) in &[(0, 0), (5, 3), (-7, -4), (30, 20), (35, 2), (-30, 0), (3, 25)] {
            let mut expected = backdrop(40, 30, &mut Rng::seeded(7));
            let mut actual = expected.clone();
            let ts = Transform::from_translate(x as f32, y as f32);
            expected.draw_pixmap(0, 0, src.as_ref(), &PixmapPaint::default(), ts, None);
            assert_eq!(whole_pixel_offset(&ts), Some((x, y)));
            blit(&mut actual.as_mut(), src.as_ref(), (x, y), None);
            assert!(expected.data() == actual.data(), "at ({x}, {y})");
        }
    }

    #[test]
    fn rows_limit_what_is_touched() {
        let src = backdrop(10, 10, &mut Rng::seeded(3));
        let before = backdrop(20, 20, &mut Rng::seeded(4));
        let mut all = before.clone();
        blit(&mut all.as_mut(), src.as_ref(), (2, 2), None);
        let mut part = before.clone();
        blit(&mut part.as_mut(), src.as_ref(), (2, 2), Some((5, 8)));
        assert_rows_only(&before, &all, &part, (5, 8));
    }

    #[test]
    fn only_whole_pixel_moves_take_the_fast_path() {
        assert_eq!(whole_pixel_offset(&Transform::identity()), Some((0, 0)));
        assert_eq!(whole_pixel_offset(&Transform::from_translate(-3.0, 8.0)), Some((-3, 8)));
        assert_eq!(whole_pixel_offset(&Transform::from_translate(0.5, 0.0)), None);
        assert_eq!(whole_pixel_offset(&Transform::from_scale(2.0, 1.0)), None);
        assert_eq!(whole_pixel_offset(&Transform::from_row(1.0, 0.1, 0.0, 1.0, 0.0, 0.0)), None);
        assert_eq!(whole_pixel_offset(&Transform::from_translate(f32::NAN, 0.0)), None);
        assert_eq!(whole_pixel_offset(&Transform::from_translate(3.0e9, 0.0)), None);
    }
}
