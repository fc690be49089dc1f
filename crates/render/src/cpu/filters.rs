//! The CPU filter engine: Flash's nine filters on a premultiplied `f32` RGBA layer.
//!
//! Every blur is a box blur of `blur` pixels (fractional ends weighted) run `quality` times on
//! each axis, from running sums, so its cost does not depend on the blur size. Shadow, glow
//! and bevel filters work on the alpha channel only and tint it afterwards.

use kinetica_core::bitmap::BitmapData;
use kinetica_core::filters::{
    BevelFilter, BitmapFilter, BitmapFilterType, ConvolutionFilter, DisplacementMapFilter,
    DisplacementMapMode, DropShadowFilter, GlowFilter, GradientBevelFilter, GradientGlowFilter,
    channel, filter_ramp, offset, sanitize_blur, sanitize_quality,
};
use kinetica_core::geom::color;
use kinetica_core::{Point, Rectangle};
use tiny_skia::{Pixmap, PremultipliedColorU8};

/// Premultiplied RGBA pixels in 0..1, row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Premultiplied (r, g, b, a) per pixel.
    pub pixels: Vec<[f32; 4]>,
}

impl Layer {
    /// A transparent layer.
    pub fn new(width: usize, height: usize) -> Layer {
        Layer { width, height, pixels: vec![[0.0; 4]; width * height] }
    }

    /// From a tiny-skia pixmap (premultiplied bytes).
    pub fn from_pixmap(pm: &Pixmap) -> Layer {
        let pixels = pm
            .pixels()
            .iter()
            .map(|p| {
                let f = |v: u8| f32::from(v) / 255.0;
                [f(p.red()), f(p.green()), f(p.blue()), f(p.alpha())]
            })
            .collect();
        Layer { width: pm.width() as usize, height: pm.height() as usize, pixels }
    }

    /// Writes the layer back into a pixmap of the same size.
    pub fn write_pixmap(&self, pm: &mut Pixmap) {
        for (dst, p) in pm.pixels_mut().iter_mut().zip(&self.pixels) {
            // `+ 0.5` then truncation rounds (the values are non-negative), without a libm call.
            let a = (p[3].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            let c = |v: f32| ((v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8).min(a);
            *dst = PremultipliedColorU8::from_rgba(c(p[0]), c(p[1]), c(p[2]), a)
                .unwrap_or(PremultipliedColorU8::TRANSPARENT);
        }
    }

    /// From straight `0xAARRGGBB` pixels.
    pub fn from_argb(width: usize, height: usize, argb: &[u32]) -> Layer {
        let pixels = argb.iter().map(|&c| premultiplied(c)).collect();
        Layer { width, height, pixels }
    }

    /// As straight `0xAARRGGBB` pixels.
    pub fn to_argb(&self) -> Vec<u32> {
        self.pixels.iter().map(|p| straight(*p)).collect()
    }

    fn alpha(&self) -> Vec<f32> {
        self.pixels.iter().map(|p| p[3]).collect()
    }
}

fn premultiplied(argb: u32) -> [f32; 4] {
    let (a, r, g, b) = color::extract32(argb);
    let a = a as f32 / 255.0;
    [r as f32 / 255.0 * a, g as f32 / 255.0 * a, b as f32 / 255.0 * a, a]
}

fn straight(p: [f32; 4]) -> u32 {
    let a = p[3].clamp(0.0, 1.0);
    if a <= 0.0 {
        return 0;
    }
    let c = |v: f32| ((v / a).clamp(0.0, 1.0) * 255.0).round() as u32;
    color::combine32((a * 255.0).round() as u32, c(p[0]), c(p[1]), c(p[2]))
}

/// The box of one pass: `r` whole pixels each side, the next pixel each side weighted `frac`,
/// and `1 / blur` to normalise (so the weights add up to exactly one).
#[derive(Clone, Copy)]
struct BoxKernel {
    r: usize,
    frac: f32,
    inv: f32,
}

impl BoxKernel {
    fn new(blur: f64) -> BoxKernel {
        let half = (blur - 1.0) / 2.0;
        let r = half.floor() as usize;
        BoxKernel { r, frac: (half - r as f64) as f32, inv: (1.0 / blur) as f32 }
    }
}

/// One horizontal pass over a row, from a sliding sum. `padded` is scratch: the row with
/// `r + 1` transparent pixels on each side, so the loop has no edge tests.
fn box_row<const N: usize>(row: &mut [[f32; N]], k: BoxKernel, padded: &mut Vec<[f32; N]>) {
    let (n, r) = (row.len(), k.r);
    padded.clear();
    padded.resize(r + 1, [0.0; N]);
    padded.extend_from_slice(row);
    padded.resize(n + 2 * (r + 1), [0.0; N]);
    let mut acc = [0.0f32; N];
    for v in &padded[1..=2 * r + 1] {
        for c in 0..N {
            acc[c] += v[c];
        }
    }
    for (i, out) in row.iter_mut().enumerate() {
        let p = i + r + 1;
        let (before, after) = (padded[p - r - 1], padded[p + r + 1]);
        let leaving = padded[p - r];
        for c in 0..N {
            out[c] = (acc[c] + k.frac * (before[c] + after[c])) * k.inv;
            acc[c] += after[c] - leaving[c];
        }
    }
}

/// One vertical pass, sliding a whole row of sums down the image so memory is read in
/// order.
fn box_columns<const N: usize>(data: &mut [[f32; N]], w: usize, h: usize, k: BoxKernel) {
    let src = data.to_vec();
    let zero = vec![[0.0f32; N]; w];
    let row = |y: isize| {
        if y >= 0 && (y as usize) < h {
            &src[y as usize * w..(y as usize + 1) * w]
        } else {
            &zero[..]
        }
    };
    let r = k.r as isize;
    let mut acc = vec![[0.0f32; N]; w];
    for y in -r..=r {
        for (a, v) in acc.iter_mut().zip(row(y)) {
            for c in 0..N {
                a[c] += v[c];
            }
        }
    }
    for y in 0..h as isize {
        let (before, after, leaving) = (row(y - r - 1), row(y + r + 1), row(y - r));
        let out = &mut data[y as usize * w..(y as usize + 1) * w];
        let lanes = out.iter_mut().zip(acc.iter_mut()).zip(before.iter().zip(after).zip(leaving));
        for ((o, a), ((b, f), l)) in lanes {
            for c in 0..N {
                o[c] = (a[c] + k.frac * (b[c] + f[c])) * k.inv;
                a[c] += f[c] - l[c];
            }
        }
    }
}

/// Blurs `data` (`w × h` values of N channels) by `quality` box passes per axis.
pub(crate) fn blur<const N: usize>(
    data: &mut [[f32; N]],
    w: usize,
    h: usize,
    bx: f64,
    by: f64,
    quality: u32,
) {
    if w == 0 || h == 0 || data.len() != w * h {
        return;
    }
    let (bx, by, q) = (sanitize_blur(bx), sanitize_blur(by), sanitize_quality(quality));
    let mut scratch = Vec::with_capacity(w);
    for _ in 0..q {
        if bx > 1.0 {
            let k = BoxKernel::new(bx);
            for row in data.chunks_mut(w) {
                box_row(row, k, &mut scratch);
            }
        }
        if by > 1.0 {
            box_columns(data, w, h, BoxKernel::new(by));
        }
    }
    // Sliding sums leave float dust where the image is empty; clear it so transparent stays
    // exactly transparent.
    for v in data.iter_mut() {
        for c in v.iter_mut() {
            if *c < 1e-6 {
                *c = 0.0;
            }
        }
    }
}

/// `plane` moved by (dx, dy) whole pixels; uncovered pixels take `fill`.
fn shifted(plane: &[f32], w: usize, h: usize, d: Point, fill: f32) -> Vec<f32> {
    // A shift past the plane's size moves everything out; clamping there keeps the
    // arithmetic below in range for any distance (1e19 included).
    let bound = |v: f64, n: usize| {
        let n = n as f64 + 1.0;
        if v.is_finite() { v.round().clamp(-n, n) as i64 } else { 0 }
    };
    let (dx, dy) = (bound(d.x, w), bound(d.y, h));
    if dx == 0 && dy == 0 {
        return plane.to_vec();
    }
    let mut out = vec![fill; w * h];
    for y in 0..h as i64 {
        let sy = y - dy;
        if sy < 0 || sy >= h as i64 {
            continue;
        }
        for x in 0..w as i64 {
            let sx = x - dx;
            if sx >= 0 && sx < w as i64 {
                out[(y as usize) * w + x as usize] = plane[sy as usize * w + sx as usize];
            }
        }
    }
    out
}

fn blurred_alpha(a: &[f32], w: usize, h: usize, bx: f64, by: f64, q: u32) -> Vec<f32> {
    let mut plane: Vec<[f32; 1]> = a.iter().map(|&v| [v]).collect();
    blur(&mut plane, w, h, bx, by, q);
    plane.into_iter().map(|[v]| v).collect()
}

fn strength_of(s: f64) -> f32 {
    if s.is_nan() { 0.0 } else { s.clamp(0.0, 255.0) as f32 }
}

fn unit(v: f64) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) as f32 }
}

/// The shadow/glow coverage: the (inverted, when inner) object alpha moved by `d`, blurred,
/// scaled by strength and, when inner, kept inside the object.
#[allow(clippy::too_many_arguments)]
fn imprint(
    a: &[f32],
    w: usize,
    h: usize,
    d: Point,
    bx: f64,
    by: f64,
    q: u32,
    strength: f64,
    inner: bool,
) -> Vec<f32> {
    let src: Vec<f32> = if inner { a.iter().map(|v| 1.0 - v).collect() } else { a.to_vec() };
    let moved = shifted(&src, w, h, d, if inner { 1.0 } else { 0.0 });
    let mut out = blurred_alpha(&moved, w, h, bx, by, q);
    let k = strength_of(strength);
    for (o, &m) in out.iter_mut().zip(a) {
        *o = (*o * k).min(1.0);
        if inner {
            *o *= m;
        }
    }
    out
}

fn over(top: [f32; 4], under: [f32; 4]) -> [f32; 4] {
    let k = 1.0 - top[3];
    [top[0] + under[0] * k, top[1] + under[1] * k, top[2] + under[2] * k, top[3] + under[3] * k]
}

fn scale_px(p: [f32; 4], k: f32) -> [f32; 4] {
    [p[0] * k, p[1] * k, p[2] * k, p[3] * k]
}

fn tint(rgb: u32, alpha: f32) -> [f32; 4] {
    let (r, g, b) = color::extract24(rgb);
    [r as f32 / 255.0 * alpha, g as f32 / 255.0 * alpha, b as f32 / 255.0 * alpha, alpha]
}

/// Puts an effect layer with the object: behind it (outer), on it (inner, full) or alone
/// (knockout: outer effects are then cut out where the object was).
fn compose(layer: &mut Layer, effect: &[[f32; 4]], inner: bool, knockout: bool, hide_object: bool) {
    for (p, &e) in layer.pixels.iter_mut().zip(effect) {
        let src = *p;
        *p = if knockout {
            if inner { e } else { scale_px(e, 1.0 - src[3]) }
        } else if hide_object {
            e
        } else if inner {
            over(e, src)
        } else {
            over(src, e)
        };
    }
}

fn drop_shadow(layer: &mut Layer, f: &DropShadowFilter) {
    let (w, h) = (layer.width, layer.height);
    let a = layer.alpha();
    let cov = imprint(
        &a,
        w,
        h,
        offset(f.distance, f.angle),
        f.blur_x,
        f.blur_y,
        f.quality,
        f.strength,
        f.inner,
    );
    let color = tint(f.color, 1.0);
    let k = unit(f.alpha);
    let effect: Vec<_> = cov.iter().map(|&c| scale_px(color, c * k)).collect();
    compose(layer, &effect, f.inner, f.knockout, f.hide_object);
}

fn glow(layer: &mut Layer, f: &GlowFilter) {
    let shadow = DropShadowFilter {
        distance: 0.0,
        angle: 0.0,
        color: f.color,
        alpha: f.alpha,
        blur_x: f.blur_x,
        blur_y: f.blur_y,
        strength: f.strength,
        quality: f.quality,
        inner: f.inner,
        knockout: f.knockout,
        hide_object: false,
    };
    drop_shadow(layer, &shadow);
}

fn mask_for(kind: BitmapFilterType, a: f32) -> f32 {
    match kind {
        BitmapFilterType::Inner => a,
        BitmapFilterType::Outer => 1.0 - a,
        BitmapFilterType::Full => 1.0,
    }
}

/// `B(x + d) − B(x − d)` of the blurred alpha: positive on edges facing away from `d`'s
/// direction (the lit side), negative on those facing it.
#[allow(clippy::too_many_arguments)]
fn relief(
    a: &[f32],
    w: usize,
    h: usize,
    d: Point,
    bx: f64,
    by: f64,
    q: u32,
    strength: f64,
) -> Vec<f32> {
    let b = blurred_alpha(a, w, h, bx, by, q);
    let ahead = shifted(&b, w, h, Point::new(-d.x, -d.y), 0.0);
    let behind = shifted(&b, w, h, d, 0.0);
    let k = strength_of(strength);
    ahead.iter().zip(&behind).map(|(x, y)| ((x - y) * k).clamp(-1.0, 1.0)).collect()
}

fn compose_bevel(layer: &mut Layer, effect: &[[f32; 4]], kind: BitmapFilterType, knockout: bool) {
    for (p, &e) in layer.pixels.iter_mut().zip(effect) {
        let src = *p;
        *p = if knockout {
            e
        } else if kind == BitmapFilterType::Outer {
            over(src, e)
        } else {
            over(e, src)
        };
    }
}

fn bevel(layer: &mut Layer, f: &BevelFilter) {
    let (w, h) = (layer.width, layer.height);
    let a = layer.alpha();
    let rel =
        relief(&a, w, h, offset(f.distance, f.angle), f.blur_x, f.blur_y, f.quality, f.strength);
    let (hi, lo) = (tint(f.highlight_color, 1.0), tint(f.shadow_color, 1.0));
    let (ka, kb) = (unit(f.highlight_alpha), unit(f.shadow_alpha));
    let effect: Vec<_> = rel
        .iter()
        .zip(&a)
        .map(|(&r, &m)| {
            let mask = mask_for(f.kind, m);
            if r >= 0.0 { scale_px(hi, r * ka * mask) } else { scale_px(lo, -r * kb * mask) }
        })
        .collect();
    compose_bevel(layer, &effect, f.kind, f.knockout);
}

fn ramp_px(ramp: &[u32; 256], t: f32) -> [f32; 4] {
    premultiplied(ramp[(t.clamp(0.0, 1.0) * 255.0).round() as usize])
}

fn gradient_glow(layer: &mut Layer, f: &GradientGlowFilter) {
    let (w, h) = (layer.width, layer.height);
    let a = layer.alpha();
    let inner = f.kind == BitmapFilterType::Inner;
    let cov = imprint(
        &a,
        w,
        h,
        offset(f.distance, f.angle),
        f.blur_x,
        f.blur_y,
        f.quality,
        f.strength,
        inner,
    );
    let ramp = filter_ramp(&f.stops);
    let effect: Vec<_> = cov
        .iter()
        .zip(&a)
        .map(|(&c, &m)| {
            let mask = if inner { 1.0 } else { mask_for(f.kind, m) };
            // An inner glow's coverage is already cut to the object; zero coverage is no glow.
            if c <= 0.0 { [0.0; 4] } else { scale_px(ramp_px(&ramp, c), mask) }
        })
        .collect();
    match f.kind {
        BitmapFilterType::Full => compose_bevel(layer, &effect, f.kind, f.knockout),
        _ => compose(layer, &effect, inner, f.knockout, false),
    }
}

fn gradient_bevel(layer: &mut Layer, f: &GradientBevelFilter) {
    let (w, h) = (layer.width, layer.height);
    let a = layer.alpha();
    let rel =
        relief(&a, w, h, offset(f.distance, f.angle), f.blur_x, f.blur_y, f.quality, f.strength);
    let ramp = filter_ramp(&f.stops);
    let effect: Vec<_> = rel
        .iter()
        .zip(&a)
        .map(|(&r, &m)| scale_px(ramp_px(&ramp, (r + 1.0) / 2.0), mask_for(f.kind, m)))
        .collect();
    compose_bevel(layer, &effect, f.kind, f.knockout);
}

fn color_matrix(layer: &mut Layer, m: &[f64; 20]) {
    for p in layer.pixels.iter_mut() {
        let (a, r, g, b) = color::extract32(straight(*p));
        let v = [f64::from(r), f64::from(g), f64::from(b), f64::from(a)];
        let row = |k: usize| {
            let o = m[k * 5] * v[0]
                + m[k * 5 + 1] * v[1]
                + m[k * 5 + 2] * v[2]
                + m[k * 5 + 3] * v[3]
                + m[k * 5 + 4];
            if o.is_nan() { 0 } else { o.clamp(0.0, 255.0).round() as u32 }
        };
        *p = premultiplied(color::combine32(row(3), row(0), row(1), row(2)));
    }
}

fn convolution(layer: &mut Layer, f: &ConvolutionFilter) {
    if !f.is_valid() {
        return;
    }
    let (w, h) = (layer.width as i64, layer.height as i64);
    let (mx, my) = (i64::from(f.matrix_x), i64::from(f.matrix_y));
    let divisor = if f.divisor == 0.0 || !f.divisor.is_finite() { 1.0 } else { f.divisor };
    let straight_px: Vec<[f64; 4]> = layer
        .pixels
        .iter()
        .map(|&p| {
            let (a, r, g, b) = color::extract32(straight(p));
            [f64::from(r), f64::from(g), f64::from(b), f64::from(a)]
        })
        .collect();
    let (or, og, ob) = color::extract24(f.color);
    let outside = [f64::from(or), f64::from(og), f64::from(ob), f64::from(unit(f.alpha)) * 255.0];
    let mut out = Vec::with_capacity(layer.pixels.len());
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0f64; 4];
            for ky in 0..my {
                for kx in 0..mx {
                    let weight = f.matrix[(ky * mx + kx) as usize];
                    if weight == 0.0 {
                        continue;
                    }
                    let (sx, sy) = (x + kx - mx / 2, y + ky - my / 2);
                    let inside = sx >= 0 && sy >= 0 && sx < w && sy < h;
                    let s = if inside {
                        straight_px[(sy * w + sx) as usize]
                    } else if f.clamp {
                        straight_px[(sy.clamp(0, h - 1) * w + sx.clamp(0, w - 1)) as usize]
                    } else {
                        outside
                    };
                    for c in 0..4 {
                        acc[c] += weight * s[c];
                    }
                }
            }
            let ch = |v: f64| {
                let o = v / divisor + f.bias;
                if o.is_nan() { 0 } else { o.clamp(0.0, 255.0).round() as u32 }
            };
            let own = straight_px[(y * w + x) as usize];
            let a = if f.preserve_alpha { own[3] as u32 } else { ch(acc[3]) };
            out.push(premultiplied(color::combine32(a, ch(acc[0]), ch(acc[1]), ch(acc[2]))));
        }
    }
    layer.pixels = out;
}

fn component(argb: u32, which: u32) -> Option<f64> {
    let (a, r, g, b) = color::extract32(argb);
    Some(f64::from(match which {
        channel::RED => r,
        channel::GREEN => g,
        channel::BLUE => b,
        channel::ALPHA => a,
        _ => return None,
    }))
}

/// `origin` is where the object's local (0, 0) lies in the layer, `scale` the view's scale.
/// Largest displacement, in pixels, the displacement map filter computes with.
const MAX_SHIFT: f64 = 1_099_511_627_776.0;

fn displacement(layer: &mut Layer, f: &DisplacementMapFilter, origin: Point, scale: f64) {
    let Some(map) = f.map_bitmap.as_deref() else { return };
    let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
    let (sx, sy) = (finite(f.scale_x) * scale, finite(f.scale_y) * scale);
    let (w, h) = (layer.width as i64, layer.height as i64);
    let src = layer.pixels.clone();
    let fill = tint(f.color, unit(f.alpha));
    for y in 0..h {
        for x in 0..w {
            let lx = (x as f64 + 0.5 - origin.x) / scale - finite(f.map_point.x);
            let ly = (y as f64 + 0.5 - origin.y) / scale - finite(f.map_point.y);
            let m = map.get_pixel32(lx.floor(), ly.floor());
            let covered = lx >= 0.0
                && ly >= 0.0
                && lx < f64::from(map.width())
                && ly < f64::from(map.height());
            let shift = |comp: u32, k: f64| {
                if !covered {
                    return 0.0;
                }
                component(m, comp).map_or(0.0, |c| k * (c - 128.0) / 256.0)
            };
            // Clamped before the cast so a scale of 1e19 cannot overflow the sum; a shift
            // of 2^40 px is as far outside (or, wrapped, as arbitrary) as any larger one.
            let px = |v: f64| v.round().clamp(-MAX_SHIFT, MAX_SHIFT) as i64;
            let tx = x + px(shift(f.component_x, sx));
            let ty = y + px(shift(f.component_y, sy));
            let inside = tx >= 0 && ty >= 0 && tx < w && ty < h;
            let px = if inside {
                src[(ty * w + tx) as usize]
            } else {
                match f.mode {
                    DisplacementMapMode::Wrap => {
                        src[(ty.rem_euclid(h) * w + tx.rem_euclid(w)) as usize]
                    }
                    DisplacementMapMode::Clamp => {
                        src[(ty.clamp(0, h - 1) * w + tx.clamp(0, w - 1)) as usize]
                    }
                    DisplacementMapMode::Ignore => src[(y * w + x) as usize],
                    DisplacementMapMode::Color => fill,
                }
            };
            layer.pixels[(y * w + x) as usize] = px;
        }
    }
}

pub use crate::raster::scaled_filter as scaled;

/// Applies one filter to `layer` in place. `origin` is the object's local origin in layer
/// pixels and `scale` the view's scale (displacement maps are in object pixels).
pub fn apply(layer: &mut Layer, filter: &BitmapFilter, origin: Point, scale: f64) {
    if layer.pixels.is_empty() {
        return;
    }
    match filter {
        BitmapFilter::Blur(b) => {
            let (w, h) = (layer.width, layer.height);
            blur(&mut layer.pixels, w, h, b.blur_x, b.blur_y, b.quality);
        }
        BitmapFilter::DropShadow(d) => drop_shadow(layer, d),
        BitmapFilter::Glow(g) => glow(layer, g),
        BitmapFilter::Bevel(b) => bevel(layer, b),
        BitmapFilter::GradientGlow(g) => gradient_glow(layer, g),
        BitmapFilter::GradientBevel(g) => gradient_bevel(layer, g),
        BitmapFilter::ColorMatrix(m) => color_matrix(layer, &m.matrix),
        BitmapFilter::Convolution(c) => convolution(layer, c),
        BitmapFilter::DisplacementMap(d) => displacement(layer, d, origin, scale),
    }
}

/// Flash's `BitmapData.applyFilter`: filters `source_rect` of `source` and writes the result,
/// the same size, at `dest_point` in `dest` (replacing its pixels; clipped to it). The
/// filter's reach beyond the rectangle is cut off, as in Flash. A rectangle that misses the
/// source, or a non-finite point, changes nothing.
pub fn apply_filter(
    dest: &mut BitmapData,
    source: &BitmapData,
    source_rect: Rectangle,
    dest_point: Point,
    filter: &BitmapFilter,
) {
    let Some(r) = source.clip_rect(source_rect) else { return };
    let pixels = source.get_vector(Rectangle::new(
        f64::from(r.x),
        f64::from(r.y),
        f64::from(r.width),
        f64::from(r.height),
    ));
    let mut layer = Layer::from_argb(r.width as usize, r.height as usize, &pixels);
    apply(&mut layer, filter, Point::new(-f64::from(r.x), -f64::from(r.y)), 1.0);
    let out = Layer::to_argb(&layer);
    let Ok(result) = BitmapData::from_argb(r.width, r.height, true, out) else { return };
    dest.copy_pixels(&result, result.rect(), dest_point, false);
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::filters::{BlurFilter, ColorMatrixFilter, stops_from_arrays};

    #[test]
    fn huge_distances_and_scales_move_everything_out_without_overflow() {
        use kinetica_core::filters::{BevelFilter, BitmapFilterType, DisplacementMapFilter};
        for d in [1e19, -1e19, 1e300, -1e6] {
            let mut l = square(8, 2);
            let f = DropShadowFilter { distance: d, hide_object: true, ..Default::default() };
            apply(&mut l, &f.into(), Point::new(0.0, 0.0), 1.0);
            assert!(l.pixels.iter().all(|p| p[3] == 0.0), "the shadow is shifted out: {d}");
            let mut l = square(8, 2);
            let f = BevelFilter { distance: d, kind: BitmapFilterType::Full, ..Default::default() };
            apply(&mut l, &f.into(), Point::new(0.0, 0.0), 1.0);
        }
        let map = kinetica_core::bitmap::BitmapData::new(8, 8, false, 0xFF00FF).unwrap();
        for mode in
            [DisplacementMapMode::Wrap, DisplacementMapMode::Clamp, DisplacementMapMode::Color]
        {
            let mut l = square(8, 2);
            let f = DisplacementMapFilter {
                map_bitmap: Some(std::sync::Arc::new(map.clone())),
                component_x: kinetica_core::filters::channel::RED,
                component_y: kinetica_core::filters::channel::BLUE,
                scale_x: 1e19,
                scale_y: -1e300,
                mode,
                ..Default::default()
            };
            apply(&mut l, &f.into(), Point::new(0.0, 0.0), 1.0);
        }
    }

    fn square(size: usize, inset: usize) -> Layer {
        let mut l = Layer::new(size, size);
        for y in inset..size - inset {
            for x in inset..size - inset {
                l.pixels[y * size + x] = [1.0, 0.0, 0.0, 1.0];
            }
        }
        l
    }

    #[test]
    fn box_blur_keeps_mass_and_spreads_by_its_reach() {
        let mut l = Layer::new(21, 1);
        l.pixels[10] = [0.0, 0.0, 0.0, 1.0];
        let mut data = l.pixels.clone();
        blur(&mut data, 21, 1, 5.0, 0.0, 1);
        // A 5-wide box: 1/5 on each of the five pixels around the centre.
        for (i, p) in data.iter().enumerate() {
            let expect = if (8..=12).contains(&i) { 0.2 } else { 0.0 };
            assert!((p[3] - expect).abs() < 1e-6, "pixel {i}: {}", p[3]);
        }
        // Fractional ends: blur 4 gives 1/4 to the three centre pixels and 1/8 to the next.
        let mut d4 = l.pixels.clone();
        blur(&mut d4, 21, 1, 4.0, 0.0, 1);
        assert!(
            (d4[10][3] - 0.25).abs() < 1e-6 && (d4[8][3] - 0.125).abs() < 1e-6 && d4[7][3] == 0.0
        );
        // Three passes reach three times as far and sum to one.
        let mut d3 = l.pixels.clone();
        blur(&mut d3, 21, 1, 5.0, 0.0, 3);
        let total: f32 = d3.iter().map(|p| p[3]).sum();
        assert!((total - 1.0).abs() < 1e-5);
        assert!(d3[4][3] > 0.0 && d3[3][3] == 0.0);
    }

    #[test]
    fn blur_of_nothing_and_of_bad_values_is_identity() {
        let l = square(10, 3);
        for (bx, by, q) in [(0.0, 0.0, 3), (1.0, 1.0, 3), (f64::NAN, -5.0, 2), (8.0, 8.0, 0)] {
            let mut m = l.clone();
            apply(&mut m, &BitmapFilter::Blur(BlurFilter::new(bx, by, q)), Point::default(), 1.0);
            assert_eq!(m, l);
        }
    }

    #[test]
    fn drop_shadow_offsets_and_hides() {
        let mut l = square(20, 6);
        let f = DropShadowFilter {
            distance: 4.0,
            angle: 0.0,
            blur_x: 0.0,
            blur_y: 0.0,
            ..DropShadowFilter::default()
        };
        apply(&mut l, &BitmapFilter::DropShadow(f), Point::default(), 1.0);
        // Object kept; black shadow 4 px right of its right edge.
        assert_eq!(l.pixels[10 * 20 + 10], [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(l.pixels[10 * 20 + 16], [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(l.pixels[10 * 20 + 5][3], 0.0);
        let mut k = square(20, 6);
        apply(
            &mut k,
            &BitmapFilter::DropShadow(DropShadowFilter { knockout: true, ..f }),
            Point::default(),
            1.0,
        );
        assert_eq!(k.pixels[10 * 20 + 8][3], 0.0, "knocked out over the object");
        assert_eq!(k.pixels[10 * 20 + 16][3], 1.0);
        let mut hide = square(20, 6);
        apply(
            &mut hide,
            &BitmapFilter::DropShadow(DropShadowFilter { hide_object: true, ..f }),
            Point::default(),
            1.0,
        );
        assert_eq!(hide.pixels[10 * 20 + 8], [0.0, 0.0, 0.0, 0.0], "left of the shadow: empty");
        assert_eq!(hide.pixels[10 * 20 + 12], [0.0, 0.0, 0.0, 1.0], "the shadow, not the object");
    }

    #[test]
    fn inner_shadow_stays_inside() {
        let mut l = square(20, 5);
        let f = DropShadowFilter {
            distance: 3.0,
            angle: 0.0,
            blur_x: 0.0,
            blur_y: 0.0,
            inner: true,
            ..DropShadowFilter::default()
        };
        apply(&mut l, &BitmapFilter::DropShadow(f), Point::default(), 1.0);
        assert_eq!(l.pixels[10 * 20 + 6], [0.0, 0.0, 0.0, 1.0], "shadow on the inner left edge");
        assert_eq!(l.pixels[10 * 20 + 12], [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(l.pixels[10 * 20 + 2][3], 0.0, "nothing outside");
    }

    #[test]
    fn glow_strength_saturates() {
        let mut l = square(30, 10);
        let f = GlowFilter {
            color: 0x00FF00,
            blur_x: 8.0,
            blur_y: 8.0,
            strength: 255.0,
            ..GlowFilter::default()
        };
        apply(&mut l, &BitmapFilter::Glow(f), Point::default(), 1.0);
        assert_eq!(l.pixels[15 * 30 + 8], [0.0, 1.0, 0.0, 1.0], "solid green 2 px outside");
        assert_eq!(l.pixels[15 * 30 + 15], [1.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn bevel_lights_top_left_and_shades_bottom_right() {
        let mut l = square(30, 8);
        apply(&mut l, &BitmapFilter::Bevel(BevelFilter::default()), Point::default(), 1.0);
        let tl = l.pixels[9 * 30 + 9];
        let br = l.pixels[20 * 30 + 20];
        assert!(tl[1] > 0.3 && tl[2] > 0.3, "white-ish highlight {tl:?}");
        assert!(br[0] < 0.7 && br[1] == 0.0, "darkened {br:?}");
        assert_eq!(l.pixels[3 * 30 + 3][3], 0.0, "inner bevel leaves the outside empty");
        assert_eq!(l.pixels[15 * 30 + 15], [1.0, 0.0, 0.0, 1.0], "flat middle");
    }

    #[test]
    fn gradient_filters_pick_ramp_colours() {
        let stops = stops_from_arrays(
            &[0x0000FF, 0x0000FF, 0xFFFF00],
            &[0.0, 1.0, 1.0],
            &[0.0, 128.0, 255.0],
        );
        let mut l = square(30, 10);
        let f = GradientGlowFilter {
            stops: stops.clone(),
            distance: 0.0,
            blur_x: 6.0,
            blur_y: 6.0,
            strength: 2.0,
            kind: BitmapFilterType::Outer,
            ..GradientGlowFilter::default()
        };
        apply(&mut l, &BitmapFilter::GradientGlow(f), Point::default(), 1.0);
        let near = l.pixels[15 * 30 + 9];
        assert!(near[3] > 0.9 && near[0] > 0.5, "yellow core next to the object {near:?}");
        assert_eq!(l.pixels[15 * 30 + 15], [1.0, 0.0, 0.0, 1.0]);
        let stops = stops_from_arrays(
            &[0x000000, 0x000000, 0xFFFFFF],
            &[1.0, 0.0, 1.0],
            &[0.0, 128.0, 255.0],
        );
        let mut b = square(30, 8);
        apply(
            &mut b,
            &BitmapFilter::GradientBevel(GradientBevelFilter {
                stops,
                ..GradientBevelFilter::default()
            }),
            Point::default(),
            1.0,
        );
        assert!(b.pixels[9 * 30 + 9][1] > 0.3, "highlight side white");
        assert!(b.pixels[20 * 30 + 20][0] < 0.7, "shadow side dark");
    }

    #[test]
    fn color_matrix_swaps_channels() {
        let mut l = Layer::from_argb(1, 1, &[0x80FF_0000]);
        let mut m = [0.0; 20];
        (m[5], m[18]) = (1.0, 1.0);
        apply(&mut l, &ColorMatrixFilter::new(m).into(), Point::default(), 1.0);
        assert_eq!(l.to_argb(), vec![0x8000_FF00], "red → green, alpha kept");
    }

    #[test]
    fn convolution_sharpens_and_ignores_bad_kernels() {
        let mut l = Layer::from_argb(3, 1, &[0xFF00_0000, 0xFF80_8080, 0xFF00_0000]);
        let f = ConvolutionFilter::new(3, 1, vec![-1.0, 3.0, -1.0]);
        apply(&mut l, &BitmapFilter::Convolution(f), Point::default(), 1.0);
        assert_eq!(l.to_argb()[1], 0xFFFF_FFFF, "3·128 clamps to 255");
        let before = l.clone();
        apply(
            &mut l,
            &BitmapFilter::Convolution(ConvolutionFilter::new(3, 3, vec![1.0])),
            Point::default(),
            1.0,
        );
        assert_eq!(l, before);
    }

    #[test]
    fn displacement_moves_pixels_by_the_map() {
        let mut l = Layer::from_argb(4, 1, &[0xFF00_0001, 0xFF00_0002, 0xFF00_0003, 0xFF00_0004]);
        // Red 255 moves x by 256·(255−128)/256 ≈ +1 … with scale 2: +1 (rounded 0.99).
        let map = BitmapData::new(4, 1, false, 0xFF_0000).unwrap();
        let f = DisplacementMapFilter {
            map_bitmap: Some(std::sync::Arc::new(map)),
            component_x: channel::RED,
            scale_x: 2.0,
            mode: DisplacementMapMode::Clamp,
            ..DisplacementMapFilter::default()
        };
        apply(&mut l, &BitmapFilter::DisplacementMap(f.clone()), Point::default(), 1.0);
        assert_eq!(l.to_argb(), vec![0xFF00_0002, 0xFF00_0003, 0xFF00_0004, 0xFF00_0004]);
        let mut w = Layer::from_argb(4, 1, &[0xFF00_0001, 0xFF00_0002, 0xFF00_0003, 0xFF00_0004]);
        apply(
            &mut w,
            &BitmapFilter::DisplacementMap(DisplacementMapFilter {
                mode: DisplacementMapMode::Wrap,
                ..f
            }),
            Point::default(),
            1.0,
        );
        assert_eq!(w.to_argb()[3], 0xFF00_0001, "wraps around");
        let none = DisplacementMapFilter::default();
        let before = w.clone();
        apply(&mut w, &BitmapFilter::DisplacementMap(none), Point::default(), 1.0);
        assert_eq!(w, before, "no map: no-op");
    }

    #[test]
    fn apply_filter_on_bitmap_data() {
        let mut src = BitmapData::new(9, 9, true, 0).unwrap();
        src.set_pixel32(4.0, 4.0, 0xFF00_00FF);
        let mut dest = BitmapData::new(9, 9, true, 0).unwrap();
        apply_filter(
            &mut dest,
            &src,
            src.rect(),
            Point::default(),
            &BitmapFilter::Blur(BlurFilter::new(3.0, 3.0, 1)),
        );
        // One pixel spread over a 3×3 box: alpha 255/9 ≈ 28, still blue.
        assert_eq!(dest.get_pixel32(3.0, 3.0), 0x1C00_00FF);
        assert_eq!(dest.get_pixel32(2.0, 2.0), 0);
        let v = dest.version();
        apply_filter(
            &mut dest,
            &src,
            Rectangle::new(20.0, 0.0, 5.0, 5.0),
            Point::default(),
            &BitmapFilter::Blur(BlurFilter::default()),
        );
        assert_eq!(dest.version(), v);
    }
}
