//! Paints for fills and strokes: solid colours, Flash gradients and bitmap patterns, each
//! with the item's colour transform applied.

use crate::raster::{coverage_alpha, premultiply};
use kinetica_core::bitmap::BitmapData;
use kinetica_core::geom::color;
use kinetica_core::graphics::{BitmapFill, Fill, Gradient, GradientType, SpreadMethod};
use kinetica_core::{ColorTransform, Matrix, Point};
use std::rc::Rc;
use tiny_skia::{Color, FilterQuality, Pattern, Pixmap, Rect, Shader, SpreadMode, Transform};

/// Converts a kinetica matrix to tiny-skia's `f32` transform.
pub(crate) fn transform(m: &Matrix) -> Transform {
    Transform::from_row(m.a as f32, m.b as f32, m.c as f32, m.d as f32, m.tx as f32, m.ty as f32)
}

/// Straight ARGB pixels with the colour transform applied, as a premultiplied pixmap.
pub(crate) fn bitmap_pixmap(data: &BitmapData, ct: &ColorTransform) -> Option<Pixmap> {
    let mut pm = Pixmap::new(data.width(), data.height())?;
    let identity = ct.is_identity();
    for (dst, &src) in pm.pixels_mut().iter_mut().zip(data.pixels()) {
        *dst = premultiply(if identity { src } else { ct.apply(src) });
    }
    Some(pm)
}

/// A glyph coverage mask tinted with straight `argb`, as a premultiplied pixmap.
pub(crate) fn mask_pixmap(mask: &kinetica_core::text::TextMask, argb: u32) -> Option<Pixmap> {
    let (a, r, g, b) = color::extract32(argb);
    if a == 0 {
        return None;
    }
    let mut pm = Pixmap::new(mask.width, mask.height)?;
    for (dst, &c) in pm.pixels_mut().iter_mut().zip(&mask.coverage) {
        *dst = premultiply(color::combine32(coverage_alpha(c, a), r, g, b));
    }
    Some(pm)
}

/// The colour of a solid fill through `ct` (`None` for other fills), the one both the
/// direct draw and the coverage cache paint with.
pub(crate) fn solid_color(fill: &Fill, ct: &ColorTransform) -> Option<Color> {
    let Fill::Solid { color, alpha } = fill else { return None };
    let (a, r, g, b) = color::extract32(ct.apply(color::argb(*color, *alpha)));
    Some(Color::from_rgba8(r as u8, g as u8, b as u8, a as u8))
}

/// A fill's paint source.
///
/// Gradients are coloured per device pixel from Flash's 256-entry table
/// ([`Gradient::ramp`]), by the pixel centre's position rounded to the nearest entry, with
/// no blending between entries: that is what Flash shows, in every mode (linear, radial,
/// focal; pad, reflect, repeat; sRGB or linear-RGB blends), and it matches the GPU
/// backend's ramp texture texel for texel. tiny-skia's own gradient shaders interpolate
/// between stops continuously, so they are not used.
pub(crate) enum Source {
    /// One colour.
    Solid(Color),
    /// Device-space pixels and where their top-left lands.
    Pixels(Pixmap, Point),
    /// A bitmap fill: pixels, bitmap-to-device matrix, tiling and smoothing.
    Bitmap(Rc<Pixmap>, Matrix, bool, bool),
}

impl Source {
    /// The paint of `fill` for an item drawn with `device` (local to device pixels), covering
    /// the device rectangle `area`. `None` when nothing is drawn (a collapsed gradient matrix,
    /// a missing bitmap, fully transparent).
    pub(crate) fn new(
        fill: &Fill,
        device: &Matrix,
        ct: &ColorTransform,
        area: Rect,
        bitmap: impl Fn(&BitmapFill) -> Option<Rc<Pixmap>>,
    ) -> Option<Source> {
        match fill {
            Fill::Solid { .. } => {
                solid_color(fill, ct).filter(|c| c.alpha() > 0.0).map(Source::Solid)
            }
            Fill::Gradient(gradient) => gradient_pixels(gradient, device, ct, area),
            Fill::Bitmap(b) => {
                let pixmap = bitmap(b)?;
                let to_local = b.pixel_matrix(pixmap.width(), pixmap.height())?;
                Some(Source::Bitmap(pixmap, to_local.then(device), b.repeat, b.smooth))
            }
        }
    }

    /// The shader, for geometry drawn with path transform `path_transform` (tiny-skia moves
    /// shaders along with the path, so device-space sources are moved back first).
    pub(crate) fn shader(&self, path_transform: &Matrix) -> Option<Shader<'_>> {
        let undo = path_transform.inverse()?;
        Some(match self {
            Source::Solid(c) => Shader::SolidColor(*c),
            Source::Pixels(pm, at) => Pattern::new(
                pm.as_ref(),
                SpreadMode::Pad,
                FilterQuality::Nearest,
                1.0,
                transform(&Matrix::translation(at.x, at.y).then(&undo)),
            ),
            Source::Bitmap(pm, m, repeat, smooth) => Pattern::new(
                Pixmap::as_ref(pm),
                if *repeat { SpreadMode::Repeat } else { SpreadMode::Pad },
                if *smooth { FilterQuality::Bilinear } else { FilterQuality::Nearest },
                1.0,
                transform(&m.then(&undo)),
            ),
        })
    }
}

/// The gradient over the device rectangle `area`, one ramp entry per pixel centre.
///
/// Positions are computed per pixel from the gradient square coordinates of the row's first
/// centre plus whole steps of the inverse matrix's first column (no accumulated drift), and
/// quantised as the GPU shader does: `floor(t · 255 + 0.5)`.
fn gradient_pixels(
    g: &Gradient,
    device: &Matrix,
    ct: &ColorTransform,
    area: Rect,
) -> Option<Source> {
    let to_square = g.matrix.then(device).inverse()?;
    // The identity leaves every entry as it is; skipping it saves 256 transforms a gradient.
    let identity = ct.is_identity();
    let ramp = g.ramp().map(|c| premultiply(if identity { c } else { ct.apply(c) }));
    let (x0, y0) = (area.left().floor().max(0.0), area.top().floor().max(0.0));
    let (w, h) =
        ((area.right().ceil() - x0).max(1.0) as u32, (area.bottom().ceil() - y0).max(1.0) as u32);
    let mut pm = Pixmap::new(w, h)?;
    let width = w as usize;
    let origin = to_square.transform_point(Point::new(f64::from(x0) + 0.5, f64::from(y0) + 0.5));
    let index = |t: f64| (t * 255.0 + 0.5) as usize;
    // The padded linear and centred radial cases (most gradients) compute a row of indices
    // in `f32` first, a loop the compiler vectorises, then look them up; `f32` is what the
    // GPU shader computes in too.
    let (a, b) = (to_square.a as f32, to_square.b as f32);
    let mut indices = vec![0u8; width];
    for (j, row) in pm.pixels_mut().chunks_exact_mut(width).enumerate() {
        let j = j as f64;
        let (rx, ry) = (origin.x + j * to_square.c, origin.y + j * to_square.d);
        let fast = match (g.kind, g.focal_point_ratio == 0.0, g.spread) {
            (GradientType::Linear, _, SpreadMethod::Pad) => {
                let (rx, scale) = ((rx + HALF_SIZE) as f32, (1.0 / (2.0 * HALF_SIZE)) as f32);
                for (i, k) in indices.iter_mut().enumerate() {
                    let t = ((rx + i as f32 * a) * scale).clamp(0.0, 1.0);
                    *k = (t * 255.0 + 0.5) as u8;
                }
                true
            }
            (GradientType::Radial, true, SpreadMethod::Pad) => {
                let (rx, ry, scale) = (rx as f32, ry as f32, (1.0 / HALF_SIZE) as f32);
                for (i, k) in indices.iter_mut().enumerate() {
                    let (gx, gy) = (rx + i as f32 * a, ry + i as f32 * b);
                    let t = ((gx * gx + gy * gy).sqrt() * scale).min(1.0);
                    *k = (t * 255.0 + 0.5) as u8;
                }
                true
            }
            _ => false,
        };
        if fast {
            for (px, &k) in row.iter_mut().zip(&indices) {
                *px = ramp[usize::from(k)];
            }
        } else {
            for (i, px) in row.iter_mut().enumerate() {
                let i = i as f64;
                let p = Point::new(rx + i * to_square.a, ry + i * to_square.b);
                *px = ramp[index(g.position_in_square(p)).min(255)];
            }
        }
    }
    Some(Source::Pixels(pm, Point::new(f64::from(x0), f64::from(y0))))
}

/// Half the side of Flash's gradient square.
const HALF_SIZE: f64 = 819.2;
