//! The limits both backends draw under, so no render list can crash a rasteriser, exhaust
//! memory or run for minutes (issue #22). Each is in Flash's spirit: Flash too stops drawing
//! what passes its coordinate range or its bitmap limits, silently.
//!
//! The rule at the boundary to tiny-skia and lyon: a fill, stroke, bitmap or text field
//! whose device-space extent (stroke width and miters included) reaches past
//! [`MAX_DEVICE_COORD`] draws nothing, as does a part holding NaN or infinity. What is
//! within the range draws exactly as before.

use kinetica_core::Rectangle;
use kinetica_core::filters::{BitmapFilter, sanitize_quality};
use kinetica_core::graphics::{Graphics, PathItem};

/// Largest distance from the target's origin, in device pixels, any drawn geometry may
/// reach: Flash's coordinate range (2^31 twips, about ±107 million px). Past it tiny-skia's
/// fixed-point rasteriser overflows (from about ±5.4e8 px) and lyon's work grows without
/// bound, so a part reaching further draws nothing, as an object beyond Flash's range does.
pub const MAX_DEVICE_COORD: f64 = 107_374_182.0;

/// Most path segments (lines and curves, over all its fills and strokes) one drawing may
/// hold and still be drawn; past it the item draws nothing. Rendering cost grows with the
/// segment count (the GPU tessellates every one, the CPU rasterises every one each frame:
/// 100,000 stage-wide zigzag segments filled and stroked take about 5 s in a debug build,
/// and a million took over 10 minutes), and a drawing past this is a runaway `line_to` loop
/// rather than a picture.
pub const MAX_PATH_SEGMENTS: usize = 100_000;

/// Deepest nesting of filtered containers that each get their own filtered layer. Each
/// level is an off-screen layer drawn and filtered inside its parent's, so the depth is
/// both stack and work; filtered containers nested deeper draw unfiltered (their content
/// still draws), as Flash drops filters it cannot hold.
pub const MAX_FILTER_DEPTH: usize = 32;

/// Most filters one object's or container's list may hold and still be run; a longer list
/// draws the object unfiltered. Each filter is at least one pass over the layer, so this
/// bounds a frame's filter work with [`MAX_FILTER_PIXELS`](crate::cpu::MAX_FILTER_PIXELS).
pub const MAX_FILTERS: usize = 64;

/// Past this device extent (width or height in pixels) a path's flattening tolerance grows
/// in proportion, so the number of pieces a curve is cut into stays bounded however large it
/// is drawn: at most a few thousand per curve. Up to it curves are flattened to
/// the GPU backend's usual 0.1 px, as before.
pub const EXACT_FLATTEN_EXTENT: f64 = 65_536.0;

/// Most filter work one off-screen layer may take, in pixel-passes (the layer's pixels
/// times [`filter_cost`] of its filters): 2^28, a full-size 16-megapixel layer through a
/// quality-3 glow and then some. A layer past it draws its content unfiltered, as Flash
/// drops filters past its limits, so no filter list can take minutes a frame.
pub const MAX_FILTER_WORK: u64 = 1 << 28;

/// The passes over a layer that `filters` take: two box passes per blur quality step, plus
/// the shifts and compositing of shadows, glows and bevels, one for a colour matrix or
/// displacement map, and the kernel size for a convolution.
pub fn filter_cost(filters: &[BitmapFilter]) -> u64 {
    let blur = |q: u32| 2 * u64::from(sanitize_quality(q));
    filters
        .iter()
        .map(|f| {
            match f {
                BitmapFilter::Blur(b) => blur(b.quality),
                BitmapFilter::DropShadow(d) => blur(d.quality) + 2,
                BitmapFilter::Glow(g) => blur(g.quality) + 2,
                BitmapFilter::GradientGlow(g) => blur(g.quality) + 2,
                BitmapFilter::Bevel(b) => blur(b.quality) + 3,
                BitmapFilter::GradientBevel(b) => blur(b.quality) + 3,
                BitmapFilter::ColorMatrix(_) | BitmapFilter::DisplacementMap(_) => 1,
                BitmapFilter::Convolution(c) => u64::from(c.matrix_x) * u64::from(c.matrix_y),
            }
            .max(1)
        })
        .fold(0u64, u64::saturating_add)
}

/// Whether a `w`×`h` layer may run `filters` ([`MAX_FILTER_WORK`]).
pub(crate) fn filter_work_ok(w: u64, h: u64, filters: &[BitmapFilter]) -> bool {
    w.saturating_mul(h).saturating_mul(filter_cost(filters)) <= MAX_FILTER_WORK
}

/// Whether the device rectangle `r` lies within ±[`MAX_DEVICE_COORD`] and is finite.
pub(crate) fn in_range(r: &Rectangle) -> bool {
    let ok = |v: f64| v.is_finite() && v.abs() <= MAX_DEVICE_COORD;
    ok(r.x) && ok(r.y) && ok(r.x + r.width) && ok(r.y + r.height)
}

/// Whether the tiny-skia rectangle `r` lies within ±[`MAX_DEVICE_COORD`].
pub(crate) fn rect_in_range(r: &tiny_skia::Rect) -> bool {
    let ok = |v: f32| v.is_finite() && f64::from(v).abs() <= MAX_DEVICE_COORD;
    ok(r.left()) && ok(r.top()) && ok(r.right()) && ok(r.bottom())
}

/// The number of path segments in `g`, counted by contour (no walk over the segments).
pub(crate) fn segment_count(g: &Graphics) -> usize {
    g.paths()
        .iter()
        .map(|p| {
            let contours = match p {
                PathItem::Fill(f) => &f.contours,
                PathItem::Stroke(s) => &s.contours,
            };
            contours.iter().map(|c| c.segments.len()).sum::<usize>()
        })
        .sum()
}

/// Whether a drawing is small enough to draw ([`MAX_PATH_SEGMENTS`]).
pub(crate) fn drawable(g: &Graphics) -> bool {
    segment_count(g) <= MAX_PATH_SEGMENTS
}

/// The factor a flattening tolerance is multiplied by for geometry `extent` device pixels
/// across: 1 up to [`EXACT_FLATTEN_EXTENT`], then in proportion.
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub(crate) fn tolerance_factor(extent: f64) -> f64 {
    if extent.is_finite() { (extent / EXACT_FLATTEN_EXTENT).max(1.0) } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_range_is_flash_s() {
        assert_eq!(MAX_DEVICE_COORD, (f64::from(i32::MAX) / 20.0).floor());
        assert!(in_range(&Rectangle::new(-MAX_DEVICE_COORD, 0.0, 2.0 * MAX_DEVICE_COORD, 1.0)));
        assert!(!in_range(&Rectangle::new(0.0, 0.0, MAX_DEVICE_COORD + 1.0, 1.0)));
        assert!(!in_range(&Rectangle::new(f64::NAN, 0.0, 1.0, 1.0)));
        assert_eq!(tolerance_factor(10.0), 1.0);
        assert_eq!(tolerance_factor(EXACT_FLATTEN_EXTENT * 4.0), 4.0);
    }

    #[test]
    fn filter_work_is_pixels_times_passes() {
        use kinetica_core::filters::{BevelFilter, BlurFilter, ColorMatrixFilter};
        let blur3: BitmapFilter = BlurFilter::new(4.0, 4.0, 3).into();
        assert_eq!(filter_cost(std::slice::from_ref(&blur3)), 6);
        assert_eq!(filter_cost(&[ColorMatrixFilter::default().into()]), 1);
        let bevel = BevelFilter { quality: 99, ..Default::default() };
        assert_eq!(filter_cost(&[bevel.into()]), 2 * 15 + 3, "quality is Flash's 0..=15");
        assert!(filter_work_ok(4096, 4096, std::slice::from_ref(&blur3)));
        // 64 quality-15 bevels on a 4096² layer: past the limit, drawn unfiltered.
        let bevels =
            vec![BitmapFilter::Bevel(BevelFilter { quality: 15, ..Default::default() }); 64];
        assert!(!filter_work_ok(4096, 4096, &bevels));
        assert!(!filter_work_ok(u64::MAX, 2, &[blur3]), "no overflow");
    }
}
