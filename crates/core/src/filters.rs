//! Bitmap filters as plain data, with Flash's parameters and defaults; the pixel work lives in
//! the renderers.
//!
//! A display object's `filters` list is assign-only, as in Flash: changing a filter value you
//! read back does nothing until the list is assigned again with
//! [`DisplayObject::set_filters`](crate::display::DisplayObject::set_filters).
//!
//! Lengths (blur, distance) are in stage pixels and do not grow with the object's scale, as in
//! Flash. Values are sanitised where they are used, never rejected: a blur is clamped to
//! 0..=[`MAX_BLUR`], quality to 0..=[`MAX_QUALITY`], and a NaN length counts as 0.

use crate::bitmap::BitmapData;
use crate::geom::{Point, Rectangle};
use std::sync::Arc;

/// Largest blur Flash applies on one axis, in pixels.
pub const MAX_BLUR: f64 = 255.0;
/// Largest number of blur passes Flash runs.
pub const MAX_QUALITY: u32 = 15;
/// Largest shadow or bevel distance, in pixels, a filter draws at (see [`offset`]): the
/// side of the largest image a renderer makes, so a shadow past it is off any image its
/// object is on, while the off-screen layers and shifts stay bounded (a distance of −1e6
/// otherwise made a 131,000-px-wide layer).
pub const MAX_FILTER_OFFSET: f64 = 8192.0;

/// One filter in a display object's filter list, in Flash's `flash.filters` terms.
#[derive(Debug, Clone, PartialEq)]
pub enum BitmapFilter {
    /// `BlurFilter`.
    Blur(BlurFilter),
    /// `DropShadowFilter`.
    DropShadow(DropShadowFilter),
    /// `GlowFilter`.
    Glow(GlowFilter),
    /// `BevelFilter`.
    Bevel(BevelFilter),
    /// `GradientGlowFilter`.
    GradientGlow(GradientGlowFilter),
    /// `GradientBevelFilter`.
    GradientBevel(GradientBevelFilter),
    /// `ColorMatrixFilter`.
    ColorMatrix(ColorMatrixFilter),
    /// `ConvolutionFilter`.
    Convolution(ConvolutionFilter),
    /// `DisplacementMapFilter`.
    DisplacementMap(DisplacementMapFilter),
}

/// The identity colour matrix, `ColorMatrixFilter`'s default.
pub const IDENTITY_COLOR_MATRIX: [f64; 20] = [
    1.0, 0.0, 0.0, 0.0, 0.0, //
    0.0, 1.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 1.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 1.0, 0.0,
];

/// Flash's `ColorMatrixFilter(matrix = identity)`: a 4×5 matrix, row-major, applied to
/// straight (not premultiplied) RGBA in 0..255; the fifth column is an offset in those units.
/// Row `i` gives channel `i` (red, green, blue, alpha) of the result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColorMatrixFilter {
    /// The 20 coefficients, row-major.
    pub matrix: [f64; 20],
}

impl ColorMatrixFilter {
    /// `new ColorMatrixFilter(matrix)`.
    pub fn new(matrix: [f64; 20]) -> Self {
        ColorMatrixFilter { matrix }
    }
}

impl Default for ColorMatrixFilter {
    /// The identity, Flash's default: pixels pass unchanged.
    fn default() -> Self {
        ColorMatrixFilter { matrix: IDENTITY_COLOR_MATRIX }
    }
}

/// `filter.into()` wraps each filter type in its [`BitmapFilter`] variant, so a filter list
/// reads `vec![BlurFilter::new(5.0, 5.0, 3).into()]`.
macro_rules! into_bitmap_filter {
    ($($ty:ident => $variant:ident),* $(,)?) => {
        $(
            impl From<$ty> for BitmapFilter {
                fn from(f: $ty) -> Self {
                    BitmapFilter::$variant(f)
                }
            }
        )*
    };
}

into_bitmap_filter! {
    BlurFilter => Blur,
    DropShadowFilter => DropShadow,
    GlowFilter => Glow,
    BevelFilter => Bevel,
    GradientGlowFilter => GradientGlow,
    GradientBevelFilter => GradientBevel,
    ColorMatrixFilter => ColorMatrix,
    ConvolutionFilter => Convolution,
    DisplacementMapFilter => DisplacementMap,
}

/// A blur length made safe: NaN and negatives become 0, large values [`MAX_BLUR`].
pub fn sanitize_blur(v: f64) -> f64 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, MAX_BLUR) }
}

/// A quality made safe: at most [`MAX_QUALITY`] passes.
pub fn sanitize_quality(q: u32) -> u32 {
    q.min(MAX_QUALITY)
}

/// How far one box-blur pass of width `blur` reaches beyond a pixel, in whole pixels.
///
/// A pass averages a box `blur` pixels wide centred on each pixel (fractional ends weighted),
/// so it reaches `ceil((blur − 1) / 2)` pixels each way; `blur ≤ 1` is no blur.
pub fn blur_pass_reach(blur: f64) -> u32 {
    let b = sanitize_blur(blur);
    if b <= 1.0 { 0 } else { ((b - 1.0) / 2.0).ceil() as u32 }
}

/// Total reach of `quality` passes of a `blur`-wide box.
pub fn blur_reach(blur: f64, quality: u32) -> u32 {
    blur_pass_reach(blur) * sanitize_quality(quality)
}

/// The offset `distance · (cos angle, sin angle)` of a shadow or bevel, y down: a negative distance points the other way (chapter 4).
///
/// The distance counts up to ±[`MAX_FILTER_OFFSET`]: a shadow further away is drawn at that
/// distance, so no filter's work or reach grows with an unbounded distance.
pub fn offset(distance: f64, angle_degrees: f64) -> Point {
    if !(distance.is_finite() && angle_degrees.is_finite()) {
        return Point::new(0.0, 0.0);
    }
    let distance = distance.clamp(-MAX_FILTER_OFFSET, MAX_FILTER_OFFSET);
    let a = angle_degrees.to_radians();
    Point::new(distance * a.cos(), distance * a.sin())
}

/// Where a bevel or gradient filter draws relative to the object (Flash `BitmapFilterType`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BitmapFilterType {
    /// Inside the object's shape (the default of the bevel filters).
    #[default]
    Inner,
    /// Outside it.
    Outer,
    /// Both.
    Full,
}

/// How a displacement map treats samples that land outside the object
/// (Flash `DisplacementMapFilterMode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DisplacementMapMode {
    /// Wrap around to the other side (the default).
    #[default]
    Wrap,
    /// Use the nearest edge pixel.
    Clamp,
    /// Keep the undisplaced pixel.
    Ignore,
    /// Use the filter's colour and alpha.
    Color,
}

/// Flash's `BlurFilter(blurX = 4, blurY = 4, quality = 1)`: a box blur run `quality` times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlurFilter {
    /// Horizontal blur in pixels.
    pub blur_x: f64,
    /// Vertical blur in pixels.
    pub blur_y: f64,
    /// Number of box-blur passes (1 low, 2 medium, 3 high; 0 draws no blur).
    pub quality: u32,
}

impl BlurFilter {
    /// `new BlurFilter(blurX, blurY, quality)`.
    pub fn new(blur_x: f64, blur_y: f64, quality: u32) -> Self {
        BlurFilter { blur_x, blur_y, quality }
    }
}

impl Default for BlurFilter {
    fn default() -> Self {
        BlurFilter { blur_x: 4.0, blur_y: 4.0, quality: 1 }
    }
}

/// Flash's `DropShadowFilter` with its defaults (distance 4, angle 45°, black, alpha 1,
/// blur 4×4, strength 1, quality 1, not inner, no knockout, object shown).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropShadowFilter {
    /// Offset of the shadow in pixels.
    pub distance: f64,
    /// Direction of the offset in degrees.
    pub angle: f64,
    /// Shadow colour, 24-bit RGB.
    pub color: u32,
    /// Shadow alpha, 0..1.
    pub alpha: f64,
    /// Horizontal blur.
    pub blur_x: f64,
    /// Vertical blur.
    pub blur_y: f64,
    /// Imprint strength: the blurred alpha is multiplied by it, then clamped to 1.
    pub strength: f64,
    /// Blur passes.
    pub quality: u32,
    /// Shadow inside the object instead of behind it.
    pub inner: bool,
    /// Knock out the object, leaving only the shadow's outline effect.
    pub knockout: bool,
    /// Draw only the shadow.
    pub hide_object: bool,
}

impl Default for DropShadowFilter {
    fn default() -> Self {
        DropShadowFilter {
            distance: 4.0,
            angle: 45.0,
            color: 0,
            alpha: 1.0,
            blur_x: 4.0,
            blur_y: 4.0,
            strength: 1.0,
            quality: 1,
            inner: false,
            knockout: false,
            hide_object: false,
        }
    }
}

/// Flash's `GlowFilter` with its defaults (red 0xFF0000, alpha 1, blur 6×6, strength 2,
/// quality 1, outer, no knockout).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlowFilter {
    /// Glow colour, 24-bit RGB.
    pub color: u32,
    /// Glow alpha, 0..1.
    pub alpha: f64,
    /// Horizontal blur.
    pub blur_x: f64,
    /// Vertical blur.
    pub blur_y: f64,
    /// Imprint strength.
    pub strength: f64,
    /// Blur passes.
    pub quality: u32,
    /// Glow inside the object's edges.
    pub inner: bool,
    /// Knock out the object.
    pub knockout: bool,
}

impl Default for GlowFilter {
    fn default() -> Self {
        GlowFilter {
            color: 0xFF0000,
            alpha: 1.0,
            blur_x: 6.0,
            blur_y: 6.0,
            strength: 2.0,
            quality: 1,
            inner: false,
            knockout: false,
        }
    }
}

/// Flash's `BevelFilter` with its defaults (distance 4, angle 45°, white highlight and black
/// shadow at alpha 1, blur 4×4, strength 1, quality 1, inner, no knockout).
///
/// The highlight lies on the edges facing the light, which comes from `angle + 180°`: with
/// 45° the top-left edges are lit and the bottom-right ones shaded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BevelFilter {
    /// Offset of the highlight and shadow in pixels.
    pub distance: f64,
    /// Direction of the shadow's offset in degrees.
    pub angle: f64,
    /// Highlight colour, 24-bit RGB.
    pub highlight_color: u32,
    /// Highlight alpha.
    pub highlight_alpha: f64,
    /// Shadow colour, 24-bit RGB.
    pub shadow_color: u32,
    /// Shadow alpha.
    pub shadow_alpha: f64,
    /// Horizontal blur.
    pub blur_x: f64,
    /// Vertical blur.
    pub blur_y: f64,
    /// Imprint strength.
    pub strength: f64,
    /// Blur passes.
    pub quality: u32,
    /// Inner, outer or full bevel.
    pub kind: BitmapFilterType,
    /// Knock out the object.
    pub knockout: bool,
}

impl Default for BevelFilter {
    fn default() -> Self {
        BevelFilter {
            distance: 4.0,
            angle: 45.0,
            highlight_color: 0xFFFFFF,
            highlight_alpha: 1.0,
            shadow_color: 0x000000,
            shadow_alpha: 1.0,
            blur_x: 4.0,
            blur_y: 4.0,
            strength: 1.0,
            quality: 1,
            kind: BitmapFilterType::Inner,
            knockout: false,
        }
    }
}

/// One colour stop of a gradient filter: `0xRRGGBB`, alpha 0..1 and ratio 0..255.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterStop {
    /// 24-bit colour.
    pub color: u32,
    /// Alpha, 0..1.
    pub alpha: f64,
    /// Position on the ramp, 0..255.
    pub ratio: f64,
}

/// Builds stops from Flash's three parallel arrays. Mismatched lengths use the shortest, as
/// Flash does; ratios are clamped to 0..255 and alphas to 0..1 (NaN counts as 0).
pub fn stops_from_arrays(colors: &[u32], alphas: &[f64], ratios: &[f64]) -> Vec<FilterStop> {
    let clean = |v: f64, hi: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, hi) };
    colors
        .iter()
        .zip(alphas)
        .zip(ratios)
        .map(|((&c, &a), &r)| FilterStop {
            color: c & 0xFF_FFFF,
            alpha: clean(a, 1.0),
            ratio: clean(r, 255.0),
        })
        .collect()
}

/// A 256-entry straight `0xAARRGGBB` ramp through `stops` (sorted by ratio; before the first
/// and after the last the end colours hold). No stops give a transparent ramp.
pub fn filter_ramp(stops: &[FilterStop]) -> [u32; 256] {
    let mut out = [0u32; 256];
    if stops.is_empty() {
        return out;
    }
    let mut s: Vec<FilterStop> = stops.to_vec();
    s.sort_by(|a, b| a.ratio.total_cmp(&b.ratio));
    let channel = |c: u32, shift: u32| f64::from((c >> shift) & 0xFF);
    for (i, px) in out.iter_mut().enumerate() {
        let t = i as f64;
        let j = s.iter().position(|st| st.ratio >= t).unwrap_or(s.len());
        let (a, b) = if j == 0 {
            (s[0], s[0])
        } else if j == s.len() {
            (s[j - 1], s[j - 1])
        } else {
            (s[j - 1], s[j])
        };
        let span = b.ratio - a.ratio;
        let f = if span > 0.0 { (t - a.ratio) / span } else { 1.0 };
        let mix = |x: f64, y: f64| (x + (y - x) * f).round().clamp(0.0, 255.0) as u32;
        let alpha = mix(a.alpha * 255.0, b.alpha * 255.0);
        let r = mix(channel(a.color, 16), channel(b.color, 16));
        let g = mix(channel(a.color, 8), channel(b.color, 8));
        let bl = mix(channel(a.color, 0), channel(b.color, 0));
        *px = (alpha << 24) | (r << 16) | (g << 8) | bl;
    }
    out
}

/// Flash's `GradientGlowFilter` (distance 4, angle 45°, blur 4×4, strength 1, quality 1,
/// inner, no knockout). The glow's strength-scaled alpha picks its colour from the ramp, so
/// ratio 0 is the glow's faint outer edge and 255 its solid core.
#[derive(Debug, Clone, PartialEq)]
pub struct GradientGlowFilter {
    /// Offset of the glow in pixels.
    pub distance: f64,
    /// Direction of the offset in degrees.
    pub angle: f64,
    /// The ramp's stops.
    pub stops: Vec<FilterStop>,
    /// Horizontal blur.
    pub blur_x: f64,
    /// Vertical blur.
    pub blur_y: f64,
    /// Imprint strength.
    pub strength: f64,
    /// Blur passes.
    pub quality: u32,
    /// Inner, outer or full glow.
    pub kind: BitmapFilterType,
    /// Knock out the object.
    pub knockout: bool,
}

impl Default for GradientGlowFilter {
    fn default() -> Self {
        GradientGlowFilter {
            distance: 4.0,
            angle: 45.0,
            stops: Vec::new(),
            blur_x: 4.0,
            blur_y: 4.0,
            strength: 1.0,
            quality: 1,
            kind: BitmapFilterType::Inner,
            knockout: false,
        }
    }
}

/// Flash's `GradientBevelFilter` (distance 4, angle 45°, blur 4×4, strength 1, quality 1,
/// inner, no knockout). Ratio 128 of the ramp is the flat face, lower ratios the shadow side
/// and higher ones the highlight side.
#[derive(Debug, Clone, PartialEq)]
pub struct GradientBevelFilter {
    /// Offset of highlight and shadow in pixels.
    pub distance: f64,
    /// Direction of the shadow's offset in degrees.
    pub angle: f64,
    /// The ramp's stops.
    pub stops: Vec<FilterStop>,
    /// Horizontal blur.
    pub blur_x: f64,
    /// Vertical blur.
    pub blur_y: f64,
    /// Imprint strength.
    pub strength: f64,
    /// Blur passes.
    pub quality: u32,
    /// Inner, outer or full bevel.
    pub kind: BitmapFilterType,
    /// Knock out the object.
    pub knockout: bool,
}

impl Default for GradientBevelFilter {
    fn default() -> Self {
        GradientBevelFilter {
            distance: 4.0,
            angle: 45.0,
            stops: Vec::new(),
            blur_x: 4.0,
            blur_y: 4.0,
            strength: 1.0,
            quality: 1,
            kind: BitmapFilterType::Inner,
            knockout: false,
        }
    }
}

/// Flash's `ConvolutionFilter(matrixX = 0, matrixY = 0, matrix = [], divisor = 1, bias = 0,
/// preserveAlpha = true, clamp = true, color = 0, alpha = 0)`.
///
/// Each output channel is `Σ kernel · neighbour / divisor + bias` over straight 0..255
/// values. A matrix whose length is not `matrix_x × matrix_y`, or a zero-sized one, makes the
/// filter a no-op; a divisor of 0 (or NaN) counts as 1.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvolutionFilter {
    /// Kernel columns.
    pub matrix_x: u32,
    /// Kernel rows.
    pub matrix_y: u32,
    /// Kernel weights, row by row.
    pub matrix: Vec<f64>,
    /// The weighted sum is divided by this.
    pub divisor: f64,
    /// Added after dividing, in 0..255 units.
    pub bias: f64,
    /// Keep each pixel's own alpha instead of convolving it.
    pub preserve_alpha: bool,
    /// Neighbours outside the image repeat the edge pixel; otherwise they are `color`/`alpha`.
    pub clamp: bool,
    /// Colour of outside neighbours when `clamp` is false.
    pub color: u32,
    /// Alpha of outside neighbours when `clamp` is false.
    pub alpha: f64,
}

impl Default for ConvolutionFilter {
    fn default() -> Self {
        ConvolutionFilter {
            matrix_x: 0,
            matrix_y: 0,
            matrix: Vec::new(),
            divisor: 1.0,
            bias: 0.0,
            preserve_alpha: true,
            clamp: true,
            color: 0,
            alpha: 0.0,
        }
    }
}

impl ConvolutionFilter {
    /// A filter with `matrix_x × matrix_y` weights and the other defaults.
    pub fn new(matrix_x: u32, matrix_y: u32, matrix: Vec<f64>) -> Self {
        ConvolutionFilter { matrix_x, matrix_y, matrix, ..ConvolutionFilter::default() }
    }

    /// Whether the kernel is usable: non-empty and `matrix_x × matrix_y` long.
    pub fn is_valid(&self) -> bool {
        let n = u64::from(self.matrix_x) * u64::from(self.matrix_y);
        n > 0 && n == self.matrix.len() as u64
    }
}

/// Colour channel selectors for displacement maps and noise (Flash `BitmapDataChannel`).
pub mod channel {
    /// Red.
    pub const RED: u32 = 1;
    /// Green.
    pub const GREEN: u32 = 2;
    /// Blue.
    pub const BLUE: u32 = 4;
    /// Alpha.
    pub const ALPHA: u32 = 8;
}

/// Flash's `DisplacementMapFilter(mapBitmap = null, mapPoint = (0,0), componentX = 0,
/// componentY = 0, scaleX = 0, scaleY = 0, mode = wrap, color = 0, alpha = 0)`.
///
/// The output pixel at `p` is the input at `p + (scale · (map(p − map_point) − 128) / 256)`,
/// the map's channel `component_x` moving x and `component_y` moving y. Where the map does
/// not cover `p`, or a component is not one channel, that axis is not moved. The map is held
/// by `Arc`: the filter keeps the pixels it was given, as Flash's filter copies do.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DisplacementMapFilter {
    /// The displacement map.
    pub map_bitmap: Option<Arc<BitmapData>>,
    /// Where the map's top-left sits in the object's pixels.
    pub map_point: Point,
    /// Channel ([`channel`]) that moves x.
    pub component_x: u32,
    /// Channel that moves y.
    pub component_y: u32,
    /// Largest x displacement, in pixels, for a channel value of 0 or 255.
    pub scale_x: f64,
    /// Largest y displacement.
    pub scale_y: f64,
    /// What samples outside the image become.
    pub mode: DisplacementMapMode,
    /// Colour for [`DisplacementMapMode::Color`].
    pub color: u32,
    /// Alpha for [`DisplacementMapMode::Color`].
    pub alpha: f64,
}

/// How far a filter's output reaches past its input, in pixels on each side
/// (left, top, right, bottom).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Reach {
    /// Pixels added on the left.
    pub left: u32,
    /// Pixels added on the top.
    pub top: u32,
    /// Pixels added on the right.
    pub right: u32,
    /// Pixels added on the bottom.
    pub bottom: u32,
}

impl Reach {
    fn blur(bx: f64, by: f64, q: u32) -> Reach {
        let (x, y) = (blur_reach(bx, q), blur_reach(by, q));
        Reach { left: x, top: y, right: x, bottom: y }
    }

    fn shifted(self, d: Point) -> Reach {
        let px = |v: f64| v.abs().ceil().min(MAX_FILTER_OFFSET) as u32;
        let (dx, dy) = (px(d.x), px(d.y));
        Reach {
            left: self.left.saturating_add(if d.x < 0.0 { dx } else { 0 }),
            right: self.right.saturating_add(if d.x > 0.0 { dx } else { 0 }),
            top: self.top.saturating_add(if d.y < 0.0 { dy } else { 0 }),
            bottom: self.bottom.saturating_add(if d.y > 0.0 { dy } else { 0 }),
        }
    }

    fn both_ways(self, d: Point) -> Reach {
        self.shifted(d).max(self.shifted(Point::new(-d.x, -d.y)))
    }

    fn max(self, o: Reach) -> Reach {
        Reach {
            left: self.left.max(o.left),
            top: self.top.max(o.top),
            right: self.right.max(o.right),
            bottom: self.bottom.max(o.bottom),
        }
    }

    /// `rect` grown by this reach.
    pub fn grow(&self, rect: Rectangle) -> Rectangle {
        Rectangle::new(
            rect.x - f64::from(self.left),
            rect.y - f64::from(self.top),
            rect.width + f64::from(self.left) + f64::from(self.right),
            rect.height + f64::from(self.top) + f64::from(self.bottom),
        )
    }

    /// The sum of two reaches (one filter applied after another), saturating at `u32::MAX`
    /// (a reach that large is past any layer a renderer would make anyway).
    #[must_use]
    pub fn then(self, o: Reach) -> Reach {
        Reach {
            left: self.left.saturating_add(o.left),
            top: self.top.saturating_add(o.top),
            right: self.right.saturating_add(o.right),
            bottom: self.bottom.saturating_add(o.bottom),
        }
    }
}

impl BitmapFilter {
    /// How far this filter draws past the object's pixels (Flash's `generateFilterRect`
    /// growth). Inner-only effects, colour matrices, convolutions and displacement maps do
    /// not grow the object.
    pub fn reach(&self) -> Reach {
        match self {
            BitmapFilter::Blur(b) => Reach::blur(b.blur_x, b.blur_y, b.quality),
            BitmapFilter::DropShadow(d) if !d.inner => {
                Reach::blur(d.blur_x, d.blur_y, d.quality).shifted(offset(d.distance, d.angle))
            }
            BitmapFilter::Glow(g) if !g.inner => Reach::blur(g.blur_x, g.blur_y, g.quality),
            BitmapFilter::Bevel(b) if b.kind != BitmapFilterType::Inner => {
                Reach::blur(b.blur_x, b.blur_y, b.quality).both_ways(offset(b.distance, b.angle))
            }
            BitmapFilter::GradientGlow(g) if g.kind != BitmapFilterType::Inner => {
                Reach::blur(g.blur_x, g.blur_y, g.quality).shifted(offset(g.distance, g.angle))
            }
            BitmapFilter::GradientBevel(b) if b.kind != BitmapFilterType::Inner => {
                Reach::blur(b.blur_x, b.blur_y, b.quality).both_ways(offset(b.distance, b.angle))
            }
            _ => Reach::default(),
        }
    }

    /// The reach of a whole filter list, applied in order.
    pub fn list_reach(filters: &[BitmapFilter]) -> Reach {
        filters.iter().fold(Reach::default(), |r, f| r.then(f.reach()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flash_defaults() {
        let b = BlurFilter::default();
        assert_eq!((b.blur_x, b.blur_y, b.quality), (4.0, 4.0, 1));
        let d = DropShadowFilter::default();
        assert_eq!((d.distance, d.angle, d.color, d.alpha), (4.0, 45.0, 0, 1.0));
        assert_eq!((d.strength, d.inner, d.knockout, d.hide_object), (1.0, false, false, false));
        let g = GlowFilter::default();
        assert_eq!((g.color, g.blur_x, g.strength), (0xFF0000, 6.0, 2.0));
        let bv = BevelFilter::default();
        assert_eq!(
            (bv.highlight_color, bv.shadow_color, bv.kind),
            (0xFFFFFF, 0, BitmapFilterType::Inner)
        );
        assert_eq!(GradientGlowFilter::default().kind, BitmapFilterType::Inner);
        assert_eq!(GradientBevelFilter::default().distance, 4.0);
        let c = ConvolutionFilter::default();
        assert_eq!((c.divisor, c.preserve_alpha, c.clamp), (1.0, true, true));
        assert!(!c.is_valid(), "an empty kernel is a no-op");
        let m = DisplacementMapFilter::default();
        assert_eq!(
            (m.mode, m.scale_x, m.map_bitmap.is_none()),
            (DisplacementMapMode::Wrap, 0.0, true)
        );
    }

    #[test]
    fn blur_filter_new_stores_parameters() {
        // Chapter 4: new BlurFilter(5, 5, 3) stores its three arguments.
        let b = BlurFilter::new(5.0, 5.0, 3);
        assert_eq!((b.blur_x, b.blur_y, b.quality), (5.0, 5.0, 3));
    }

    #[test]
    fn color_matrix_filter_is_a_filter_like_the_others() {
        assert_eq!(ColorMatrixFilter::default().matrix, IDENTITY_COLOR_MATRIX);
        let mut m = [0.0; 20];
        m[18] = 0.5;
        let f: BitmapFilter = ColorMatrixFilter::new(m).into();
        assert_eq!(f, BitmapFilter::ColorMatrix(ColorMatrixFilter { matrix: m }));
        let b: BitmapFilter = BlurFilter::new(2.0, 3.0, 1).into();
        assert_eq!(b, BitmapFilter::Blur(BlurFilter { blur_x: 2.0, blur_y: 3.0, quality: 1 }));
    }

    #[test]
    fn shadow_offset_is_opposite_the_mouse() {
        // Chapter 4: distance −10 at 0° → (−10, 0); at 90° → (0, −10).
        let p = offset(-10.0, 0.0);
        assert_eq!((p.x, p.y), (-10.0, 0.0));
        let p = offset(-10.0, 90.0);
        assert!(p.x.abs() < 1e-12 && (p.y + 10.0).abs() < 1e-12);
        let p = offset(f64::NAN, 0.0);
        assert_eq!((p.x, p.y), (0.0, 0.0));
    }

    #[test]
    fn reach_sums_saturate() {
        // 70,000 far shadows: each adds its clamped offset and its blur; sums saturate.
        let far = BitmapFilter::DropShadow(DropShadowFilter {
            distance: 1e19,
            angle: 0.0,
            ..DropShadowFilter::default()
        });
        let r = BitmapFilter::list_reach(&vec![far.clone(); 70_000]);
        assert_eq!(r.right, 70_000 * (8192 + 2), "each counts its offset up to the limit");
        let huge = Reach { left: 7, right: u32::MAX, top: 0, bottom: u32::MAX - 1 };
        let r = huge.then(far.reach());
        assert_eq!((r.right, r.bottom), (u32::MAX, u32::MAX));
        let grown = r.grow(Rectangle::new(0.0, 0.0, 1.0, 1.0));
        assert_eq!(grown.width, 1.0 + f64::from(u32::MAX) + f64::from(r.left));
        // A shadow's offset is clamped to MAX_FILTER_OFFSET along its direction.
        let p = offset(-1e6, 0.0);
        assert_eq!((p.x, p.y), (-MAX_FILTER_OFFSET, 0.0));
    }

    #[test]
    fn reach_grows_by_blur_and_offset() {
        // A 9-px box reaches 4 px per pass; three passes reach 12.
        assert_eq!(blur_reach(9.0, 3), 12);
        assert_eq!(blur_reach(1.0, 3), 0, "blur 1 is no blur");
        assert_eq!(blur_reach(f64::NAN, 3), 0);
        assert_eq!(blur_reach(1e9, 100), 127 * MAX_QUALITY, "clamped to 255 and 15 passes");
        let r = BitmapFilter::DropShadow(DropShadowFilter {
            distance: 10.0,
            angle: 0.0,
            ..DropShadowFilter::default()
        })
        .reach();
        assert_eq!((r.left, r.right, r.top, r.bottom), (2, 12, 2, 2));
        let inner = BitmapFilter::Glow(GlowFilter { inner: true, ..GlowFilter::default() });
        assert_eq!(inner.reach(), Reach::default());
        let list = vec![BitmapFilter::Blur(BlurFilter::new(5.0, 5.0, 1)); 2];
        assert_eq!(BitmapFilter::list_reach(&list).left, 4);
        let grown = Reach { left: 1, top: 2, right: 3, bottom: 4 }
            .grow(Rectangle::new(0.0, 0.0, 10.0, 10.0));
        assert_eq!((grown.x, grown.y, grown.width, grown.height), (-1.0, -2.0, 14.0, 16.0));
    }

    #[test]
    fn gradient_stops_and_ramp() {
        // Mismatched arrays use the shortest, as Flash.
        let s = stops_from_arrays(&[0xFF0000, 0x0000FF, 0x00FF00], &[0.0, 1.0], &[0.0, 255.0, 9.0]);
        assert_eq!(s.len(), 2);
        let ramp = filter_ramp(&s);
        assert_eq!(ramp[0], 0x00FF0000);
        assert_eq!(ramp[255], 0xFF0000FF);
        assert_eq!(ramp[128] >> 24, 128);
        assert_eq!(filter_ramp(&[]), [0u32; 256]);
        let s = stops_from_arrays(&[0xFFFFFF], &[f64::NAN], &[400.0]);
        assert_eq!((s[0].alpha, s[0].ratio), (0.0, 255.0));
    }

    #[test]
    fn convolution_validity() {
        assert!(ConvolutionFilter::new(3, 3, vec![1.0; 9]).is_valid());
        assert!(!ConvolutionFilter::new(3, 3, vec![1.0; 8]).is_valid());
        assert!(!ConvolutionFilter::new(0, 3, vec![]).is_valid());
    }
}
