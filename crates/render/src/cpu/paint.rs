//! Paints for fills and strokes: solid colours, Flash gradients and bitmap patterns, each
//! with the item's colour transform applied.

use crate::raster::{coverage_alpha, premultiply};
use kinetica_core::bitmap::BitmapData;
use kinetica_core::geom::color;
use kinetica_core::graphics::{
    BitmapFill, Fill, Gradient, GradientType, InterpolationMethod, SpreadMethod,
};
use kinetica_core::{ColorTransform, Matrix, Point};
use std::rc::Rc;
use tiny_skia::{
    Color, FilterQuality, GradientStop, LinearGradient, Pattern, Pixmap, RadialGradient, Rect,
    Shader, SpreadMode, Transform,
};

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

/// A fill's paint source.
///
/// Gradients blended in sRGB go to tiny-skia's own gradient shaders, which interpolate
/// straight colours and premultiply afterwards exactly as Flash does; they differ from
/// Flash's 256-entry ramp only by that ramp's quantisation (under one level per channel).
/// Linear-RGB gradients, and colour transforms that would clamp a stop, are rendered per
/// device pixel through [`Gradient::ramp`] instead, which is exact for every case.
pub(crate) enum Source {
    /// One colour.
    Solid(Color),
    /// A gradient tiny-skia draws itself: stops (colour transform applied) and the
    /// gradient-square-to-device matrix.
    Gradient(GradientSpec),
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
            Fill::Solid { color, alpha } => {
                let (a, r, g, b) = color::extract32(ct.apply(color::argb(*color, *alpha)));
                (a > 0)
                    .then(|| Source::Solid(Color::from_rgba8(r as u8, g as u8, b as u8, a as u8)))
            }
            Fill::Gradient(gradient) => match GradientSpec::new(gradient, device, ct) {
                Some(spec) => Some(Source::Gradient(spec)),
                None => gradient_pixels(gradient, device, ct, area),
            },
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
            Source::Gradient(spec) => spec.shader(&spec.to_device.then(&undo))?,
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

/// A gradient in the form tiny-skia's shaders take.
pub(crate) struct GradientSpec {
    kind: GradientType,
    focal: f64,
    spread: SpreadMode,
    stops: Vec<GradientStop>,
    to_device: Matrix,
}

impl GradientSpec {
    /// `None` where tiny-skia cannot match Flash exactly: linear-RGB blending, or a colour
    /// transform that clamps some stop (clamping does not commute with interpolation).
    fn new(g: &Gradient, device: &Matrix, ct: &ColorTransform) -> Option<GradientSpec> {
        let to_device = g.matrix.then(device);
        // A collapsed matrix is left to the per-pixel path, which draws nothing for it.
        if g.interpolation != InterpolationMethod::Rgb
            || g.stops.is_empty()
            || to_device.inverse().is_none()
        {
            return None;
        }
        let in_range = |v: f64, m: f64, o: f64| (0.0..=255.0).contains(&(v * m + o));
        let mut stops = Vec::with_capacity(g.stops.len());
        for s in &g.stops {
            let (r, gr, b) = color::extract24(s.color);
            let a = s.alpha * 255.0;
            let exact = in_range(f64::from(r), ct.red_multiplier, ct.red_offset)
                && in_range(f64::from(gr), ct.green_multiplier, ct.green_offset)
                && in_range(f64::from(b), ct.blue_multiplier, ct.blue_offset)
                && in_range(a, ct.alpha_multiplier, ct.alpha_offset);
            if !exact {
                return None;
            }
            let ch = |v: f64, m: f64, o: f64| ((v * m + o) / 255.0) as f32;
            let c = Color::from_rgba(
                ch(f64::from(r), ct.red_multiplier, ct.red_offset),
                ch(f64::from(gr), ct.green_multiplier, ct.green_offset),
                ch(f64::from(b), ct.blue_multiplier, ct.blue_offset),
                ch(a, ct.alpha_multiplier, ct.alpha_offset),
            )?;
            stops.push(GradientStop::new(f32::from(s.ratio) / 255.0, c));
        }
        let spread = match g.spread {
            SpreadMethod::Pad => SpreadMode::Pad,
            SpreadMethod::Reflect => SpreadMode::Reflect,
            SpreadMethod::Repeat => SpreadMode::Repeat,
        };
        Some(GradientSpec { kind: g.kind, focal: g.focal_point_ratio, spread, stops, to_device })
    }

    /// The shader with gradient-square coordinates mapped by `square_to_path`.
    fn shader(&self, square_to_path: &Matrix) -> Option<Shader<'static>> {
        const R: f32 = 819.2;
        let ts = transform(square_to_path);
        let stops = self.stops.clone();
        match self.kind {
            GradientType::Linear => LinearGradient::new(
                tiny_skia::Point::from_xy(-R, 0.0),
                tiny_skia::Point::from_xy(R, 0.0),
                stops,
                self.spread,
                ts,
            ),
            GradientType::Radial => {
                let focus = tiny_skia::Point::from_xy(self.focal as f32 * R, 0.0);
                RadialGradient::new(
                    focus,
                    0.0,
                    tiny_skia::Point::from_xy(0.0, 0.0),
                    R,
                    stops,
                    self.spread,
                    ts,
                )
            }
        }
    }
}

fn gradient_pixels(
    g: &Gradient,
    device: &Matrix,
    ct: &ColorTransform,
    area: Rect,
) -> Option<Source> {
    let to_square = g.matrix.then(device).inverse()?;
    let ramp = g.ramp().map(|c| premultiply(ct.apply(c)));
    let (x0, y0) = (area.left().floor().max(0.0), area.top().floor().max(0.0));
    let (w, h) =
        ((area.right().ceil() - x0).max(1.0) as u32, (area.bottom().ceil() - y0).max(1.0) as u32);
    let mut pm = Pixmap::new(w, h)?;
    let width = w as usize;
    for (i, px) in pm.pixels_mut().iter_mut().enumerate() {
        let centre =
            Point::new(x0 as f64 + (i % width) as f64 + 0.5, y0 as f64 + (i / width) as f64 + 0.5);
        let t = g.position_in_square(to_square.transform_point(centre));
        *px = ramp[(t * 255.0).round().clamp(0.0, 255.0) as usize];
    }
    Some(Source::Pixels(pm, Point::new(x0 as f64, y0 as f64)))
}
