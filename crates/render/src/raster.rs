//! What both backends (and `BitmapData.draw`) compute the same way: output size checks, the
//! view of a scaled render, bitmap pixel snapping, text raster placement, filter lengths at
//! the view's scale, and the conversions between Flash's straight `0xAARRGGBB` and
//! premultiplied pixels.
//!
//! Keeping one copy of each is what makes the CPU and GPU backends agree pixel for pixel
//! where they share arithmetic.

use crate::error::{MAX_DIMENSION, RenderError};
use image::RgbaImage;
use kinetica_core::Matrix;
use kinetica_core::display::PixelSnapping;
use kinetica_core::filters::BitmapFilter;
use kinetica_core::geom::{color, rounding};
use kinetica_core::render_list::RenderList;
use kinetica_core::text::TextField;
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// What the CPU backend's filtered-layer drawing is asked for (the GPU backend draws
/// filters it cannot run itself through it).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub(crate) enum LayerOf {
    /// The filtered item at this index of `list.items`.
    Item(usize),
    /// The filter group at this index of `list.groups`.
    Group(usize),
}

/// A `w`×`h` output size in whole pixels, or [`RenderError::InvalidSize`] when a side is not
/// finite or outside `1..=MAX_DIMENSION`.
pub(crate) fn check_size(w: f64, h: f64) -> Result<(u32, u32), RenderError> {
    let ok = |v: f64| v.is_finite() && v >= 1.0 && v <= f64::from(MAX_DIMENSION);
    if ok(w) && ok(h) {
        Ok((w as u32, h as u32))
    } else {
        Err(RenderError::InvalidSize { width: w, height: h })
    }
}

/// The pixel size and stage-to-pixel view of `list` rendered with every length times
/// `scale`: the stage size times `scale`, rounded up.
///
/// # Errors
/// [`RenderError::InvalidScale`] for a scale that is not positive and finite, and
/// [`RenderError::InvalidSize`] for a size [`check_size`] refuses.
pub(crate) fn scaled_view(
    list: &RenderList<'_>,
    scale: f64,
) -> Result<((u32, u32), Matrix), RenderError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(RenderError::InvalidScale(scale));
    }
    let size = check_size((list.width * scale).ceil(), (list.height * scale).ceil())?;
    Ok((size, Matrix::scaling(scale, scale)))
}

/// The view that stretches the stage of `list` over a `width`×`height` target; `None` for a
/// stage without a positive finite size.
pub(crate) fn fill_view(list: &RenderList<'_>, (width, height): (u32, u32)) -> Option<Matrix> {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    (ok(list.width) && ok(list.height))
        .then(|| Matrix::scaling(f64::from(width) / list.width, f64::from(height) / list.height))
}

/// The view's uniform scale (the geometric mean of its axis scales): what filter lengths
/// and hairline widths are multiplied by, so a 2× screenshot looks the same, only sharper.
pub(crate) fn view_scale(view: &Matrix) -> f64 {
    (view.a.hypot(view.b) * view.c.hypot(view.d)).sqrt()
}

/// The filter with its lengths multiplied by `s` (the view's scale; never the object's, as
/// in Flash, where filters ignore the object's own scale).
pub fn scaled_filter(f: &BitmapFilter, s: f64) -> BitmapFilter {
    let mut f = f.clone();
    if s == 1.0 {
        return f;
    }
    match &mut f {
        BitmapFilter::Blur(b) => (b.blur_x, b.blur_y) = (b.blur_x * s, b.blur_y * s),
        BitmapFilter::DropShadow(d) => {
            (d.blur_x, d.blur_y, d.distance) = (d.blur_x * s, d.blur_y * s, d.distance * s)
        }
        BitmapFilter::Glow(g) => (g.blur_x, g.blur_y) = (g.blur_x * s, g.blur_y * s),
        BitmapFilter::Bevel(b) => {
            (b.blur_x, b.blur_y, b.distance) = (b.blur_x * s, b.blur_y * s, b.distance * s)
        }
        BitmapFilter::GradientGlow(g) => {
            (g.blur_x, g.blur_y, g.distance) = (g.blur_x * s, g.blur_y * s, g.distance * s)
        }
        BitmapFilter::GradientBevel(b) => {
            (b.blur_x, b.blur_y, b.distance) = (b.blur_x * s, b.blur_y * s, b.distance * s)
        }
        BitmapFilter::ColorMatrix(_)
        | BitmapFilter::Convolution(_)
        | BitmapFilter::DisplacementMap(_) => {}
    }
    f
}

/// A bitmap's device matrix with its translation on whole pixels where its snapping asks:
/// `Always`, or `Auto` when the bitmap is drawn unrotated at 100% (Flash's rule).
pub(crate) fn snap(device: &Matrix, mode: PixelSnapping) -> Matrix {
    let axis_aligned_unit = (device.a - 1.0).abs() < 1e-9
        && (device.d - 1.0).abs() < 1e-9
        && device.b.abs() < 1e-9
        && device.c.abs() < 1e-9;
    let snapped = match mode {
        PixelSnapping::Never => false,
        PixelSnapping::Always => true,
        PixelSnapping::Auto => axis_aligned_unit,
    };
    if snapped {
        Matrix { tx: rounding::round(device.tx), ty: rounding::round(device.ty), ..*device }
    } else {
        *device
    }
}

/// The scale a TextField's glyphs are rasterised at for an item drawn through `device`: the
/// device's area scale, within 0.05..=16, so text stays crisp when scaled up.
pub(crate) fn text_raster_scale(device: &Matrix) -> f64 {
    let det = (device.a * device.d - device.b * device.c).abs();
    det.sqrt().clamp(0.05, 16.0)
}

/// Where a glyph mask rasterised at `scale` is drawn: back to the field's own units, shifted
/// by its alignment offset, then through `device`.
pub(crate) fn text_placement(t: &TextField, scale: f64, device: &Matrix) -> Matrix {
    Matrix::scaling(1.0 / scale, 1.0 / scale)
        .then(&Matrix::translation(t.x_shift(), 0.0))
        .then(device)
}

/// `alpha` (0..=255) scaled by an 8-bit coverage, rounded to nearest.
pub(crate) fn coverage_alpha(coverage: u8, alpha: u32) -> u32 {
    (u32::from(coverage) * alpha + 127) / 255
}

/// A straight `0xAARRGGBB` colour as premultiplied bytes, each channel rounded to nearest.
pub(crate) fn premultiply(argb: u32) -> PremultipliedColorU8 {
    let (a, r, g, b) = color::extract32(argb);
    let pm = |c: u32| ((c * a + 127) / 255) as u8;
    PremultipliedColorU8::from_rgba(pm(r), pm(g), pm(b), a as u8)
        .unwrap_or(PremultipliedColorU8::TRANSPARENT)
}

/// A premultiplied pixel as straight `0xAARRGGBB` (tiny-skia's demultiplication).
pub(crate) fn demultiply(p: PremultipliedColorU8) -> u32 {
    let c = p.demultiply();
    color::combine32(
        u32::from(c.alpha()),
        u32::from(c.red()),
        u32::from(c.green()),
        u32::from(c.blue()),
    )
}

/// A straight `0xAARRGGBB` colour as straight RGBA bytes, the order textures and images use.
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub(crate) fn argb_to_rgba(argb: u32) -> [u8; 4] {
    let [a, r, g, b] = argb.to_be_bytes();
    [r, g, b, a]
}

/// Premultiplied RGBA bytes read from a GPU texture as straight RGBA, rounding to nearest.
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub(crate) fn demultiply_rgba([r, g, b, a]: [u8; 4]) -> [u8; 4] {
    if a == 0 || a == 255 {
        return if a == 0 { [0, 0, 0, 0] } else { [r, g, b, a] };
    }
    let f = |c: u8| ((u32::from(c) * 255 + u32::from(a) / 2) / u32::from(a)).min(255) as u8;
    [f(r), f(g), f(b), a]
}

/// A premultiplied pixmap's pixels as straight RGBA bytes (tiny-skia's demultiplication).
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub(crate) fn straight_rgba(pm: &Pixmap) -> Vec<u8> {
    pm.pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect()
}

/// A premultiplied pixmap as a straight-alpha RGBA image.
pub(crate) fn to_image(pixmap: Pixmap) -> RgbaImage {
    let (w, h) = (pixmap.width(), pixmap.height());
    let data = pixmap.take_demultiplied();
    RgbaImage::from_raw(w, h, data).unwrap_or_else(|| RgbaImage::new(w, h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_rounds_only_where_asked() {
        let m = Matrix::translation(5.4, 7.6);
        assert_eq!(
            (snap(&m, PixelSnapping::Auto).tx, snap(&m, PixelSnapping::Auto).ty),
            (5.0, 8.0)
        );
        assert_eq!(snap(&m, PixelSnapping::Never), m);
        let scaled = Matrix::scaling(2.0, 2.0).then(&m);
        assert_eq!(snap(&scaled, PixelSnapping::Auto), scaled, "auto leaves scaled bitmaps alone");
        assert_eq!(snap(&scaled, PixelSnapping::Always).tx, 5.0);
        let rotated = Matrix::rotation(0.3).then(&m);
        assert_eq!(snap(&rotated, PixelSnapping::Auto), rotated);
    }

    #[test]
    fn sizes_and_scales_are_checked() {
        assert_eq!(check_size(1.0, f64::from(MAX_DIMENSION)).unwrap(), (1, MAX_DIMENSION));
        for (w, h) in [(0.0, 5.0), (5.0, f64::NAN), (f64::from(MAX_DIMENSION) + 1.0, 5.0)] {
            assert!(matches!(check_size(w, h), Err(RenderError::InvalidSize { .. })), "{w}×{h}");
        }
        let stage: kinetica_core::stage::Stage = kinetica_core::stage::Stage::new(10.5, 4.0);
        let list = stage.render_list();
        let ((w, h), view) = scaled_view(&list, 2.0).unwrap();
        assert_eq!(((w, h), view), ((21, 8), Matrix::scaling(2.0, 2.0)));
        assert!(matches!(scaled_view(&list, 0.0), Err(RenderError::InvalidScale(_))));
        assert!(matches!(scaled_view(&list, 1e9), Err(RenderError::InvalidSize { .. })));
        assert_eq!(fill_view(&list, (21, 2)), Some(Matrix::scaling(2.0, 0.5)));
        let mut empty = stage.render_list();
        empty.width = 0.0;
        assert_eq!(fill_view(&empty, (21, 2)), None);
    }

    #[test]
    fn conversions_round_trip_and_round_to_nearest() {
        assert_eq!(premultiply(0x80FF_4000).red(), 128);
        assert_eq!(premultiply(0x80FF_4000).green(), 32);
        assert_eq!(premultiply(0x00FF_FFFF), PremultipliedColorU8::TRANSPARENT);
        for argb in [0xFF12_3456, 0xFF00_0000, 0x0000_0000, 0xFFFF_FFFF] {
            assert_eq!(demultiply(premultiply(argb)), argb);
        }
        assert_eq!(argb_to_rgba(0x8011_2233), [0x11, 0x22, 0x33, 0x80]);
        assert_eq!(coverage_alpha(128, 255), 128);
        assert_eq!(coverage_alpha(255, 77), 77);
        assert_eq!(demultiply_rgba([0, 0, 0, 0]), [0, 0, 0, 0]);
        assert_eq!(demultiply_rgba([10, 20, 30, 255]), [10, 20, 30, 255]);
        assert_eq!(demultiply_rgba([64, 0, 128, 128]), [128, 0, 255, 128]);
    }

    #[test]
    fn text_is_rasterised_at_the_device_scale_within_limits() {
        assert_eq!(text_raster_scale(&Matrix::scaling(2.0, 8.0)), 4.0);
        assert_eq!(text_raster_scale(&Matrix::scaling(100.0, 100.0)), 16.0);
        assert_eq!(text_raster_scale(&Matrix::scaling(0.0, 1.0)), 0.05);
        assert_eq!(view_scale(&Matrix::scaling(2.0, 8.0)), 4.0);
    }
}
