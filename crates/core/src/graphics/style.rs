//! Paint and line styles: what `line_style`, `begin_fill` and their gradient and bitmap
//! variants record, already normalised the way Flash normalises its arguments.

use crate::bitmap::BitmapId;
use crate::geom::Matrix;

/// Widest stroke Flash accepts; thicker requests are clamped to it.
pub const MAX_THICKNESS: f64 = 255.0;

/// How close to the edge circle a radial gradient's focal point may come: Flash clamps
/// `focalPointRatio` to ±0.98, which is why 0.985, 0.99 and 0.995 draw identically while 0.9
/// does not (the clamp lies in 0.9..=0.985; 0.98 is the value Flash players' open
/// reimplementations use). It keeps the focus off the circle, where positions blow up.
pub const MAX_FOCAL_POINT_RATIO: f64 = 0.98;

/// How the ends of open strokes look (Flash `CapsStyle`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum CapsStyle {
    /// Ends stop flat at the end point.
    None,
    /// Half-disc ends (Flash's default).
    #[default]
    Round,
    /// Flat ends extended by half the thickness.
    Square,
}

/// How stroke segments meet at corners (Flash `JointStyle`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum JointStyle {
    /// Rounded corners (Flash's default).
    #[default]
    Round,
    /// Corners cut straight across.
    Bevel,
    /// Sharp corners, bevelled past the miter limit.
    Miter,
}

/// Which transforms scale a stroke's thickness (Flash `LineScaleMode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum LineScaleMode {
    /// Thickness scales with the object (Flash's default).
    #[default]
    Normal,
    /// Thickness never scales.
    None,
    /// Thickness scales only with vertical scaling.
    Vertical,
    /// Thickness scales only with horizontal scaling.
    Horizontal,
}

/// Which points a set of closed contours fills (Flash `GraphicsPathWinding`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum FillRule {
    /// Inside where a ray crosses the outline an odd number of times; the drawing API's rule,
    /// which is why a self-crossing outline leaves a hole.
    #[default]
    EvenOdd,
    /// Inside where the signed crossing count is not zero; only `draw_path` asks for it.
    NonZero,
}

/// The shape of a gradient (Flash `GradientType`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum GradientType {
    /// Colours along a line, left to right in the gradient square before the matrix.
    #[default]
    Linear,
    /// Colours in rings from the centre (first colour) to the edge (last colour).
    Radial,
}

/// What a gradient does past its ends (Flash `SpreadMethod`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum SpreadMethod {
    /// Keep the end colours (Flash's default).
    #[default]
    Pad,
    /// Mirror the gradient back and forth.
    Reflect,
    /// Start the gradient over.
    Repeat,
}

/// Colour space in which a gradient blends (Flash `InterpolationMethod`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum InterpolationMethod {
    /// Blend sRGB values directly (Flash's default).
    #[default]
    Rgb,
    /// Blend in linear light.
    LinearRgb,
}

/// Clamps an alpha to 0..=1; NaN counts as the argument left out, so it becomes 1.
pub(crate) fn clamp_alpha(alpha: f64) -> f64 {
    if alpha.is_nan() { 1.0 } else { alpha.clamp(0.0, 1.0) }
}

/// A stroke's geometry and solid colour, the arguments of Flash `lineStyle`.
///
/// Build it with [`LineStyle::new`], which applies Flash's rules, then adjust the optional
/// tail with the `with_*` methods; [`Default`] is `lineStyle(0)`: a black opaque hairline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineStyle {
    /// 0 to 255 in whole twips (1/20 unit); only 0 is a hairline, 1 px wide at any scale.
    pub thickness: f64,
    /// 24-bit RGB colour.
    pub color: u32,
    /// Opacity, 0 (clear) to 1 (opaque).
    pub alpha: f64,
    /// Whether renderers should snap the stroke to whole pixels.
    pub pixel_hinting: bool,
    /// Which transforms scale the thickness.
    pub scale_mode: LineScaleMode,
    /// End caps of open contours.
    pub caps: CapsStyle,
    /// Corner joins.
    pub joints: JointStyle,
    /// Miter length limit, in thicknesses, 1 to 255 (Flash's default 3).
    pub miter_limit: f64,
}

impl Default for LineStyle {
    fn default() -> Self {
        LineStyle::new(0.0, 0, 1.0)
    }
}

impl LineStyle {
    /// A style with Flash's rules applied and Flash's defaults for the rest.
    ///
    /// - `thickness` is rounded to the nearest twip (1/20 unit, as Flash stores it) and
    ///   clamped to 0..=255, so `0.1` stays 2 twips wide; only what rounds to 0 (0, under
    ///   1/40, negatives, NaN, −∞) gives a hairline (`thickness == 0`), while +∞ gives 255.
    /// - `color` keeps only its low 24 bits, so `0xFFFFFFFF` is white.
    /// - `alpha` is clamped to 0..=1; NaN gives 1.
    pub fn new(thickness: f64, color: u32, alpha: f64) -> Self {
        let thickness = if thickness.is_nan() {
            0.0
        } else {
            (thickness * 20.0).round().clamp(0.0, MAX_THICKNESS * 20.0) / 20.0
        };
        LineStyle {
            thickness,
            color: color & 0xFF_FFFF,
            alpha: clamp_alpha(alpha),
            pixel_hinting: false,
            scale_mode: LineScaleMode::Normal,
            caps: CapsStyle::Round,
            joints: JointStyle::Round,
            miter_limit: 3.0,
        }
    }

    /// With pixel hinting on or off.
    #[must_use]
    pub fn with_pixel_hinting(mut self, pixel_hinting: bool) -> Self {
        self.pixel_hinting = pixel_hinting;
        self
    }

    /// With another scale mode.
    #[must_use]
    pub fn with_scale_mode(mut self, scale_mode: LineScaleMode) -> Self {
        self.scale_mode = scale_mode;
        self
    }

    /// With other end caps.
    #[must_use]
    pub fn with_caps(mut self, caps: CapsStyle) -> Self {
        self.caps = caps;
        self
    }

    /// With other joins.
    #[must_use]
    pub fn with_joints(mut self, joints: JointStyle) -> Self {
        self.joints = joints;
        self
    }

    /// With another miter limit, clamped to 1..=255; NaN keeps Flash's default of 3.
    #[must_use]
    pub fn with_miter_limit(mut self, miter_limit: f64) -> Self {
        self.miter_limit = if miter_limit.is_nan() { 3.0 } else { miter_limit.clamp(1.0, 255.0) };
        self
    }

    /// Whether this is a hairline: 1 px wide whatever the scale.
    pub fn is_hairline(&self) -> bool {
        self.thickness == 0.0
    }

    /// Half the width used for bounds and hit tests, in local units; a hairline counts as
    /// 1 unit wide.
    pub fn half_width(&self) -> f64 {
        self.thickness.max(1.0) / 2.0
    }

    /// This style as normalised by [`LineStyle::new`], so a struct built by hand obeys the
    /// same rules.
    pub(crate) fn normalized(self) -> Self {
        let base = LineStyle::new(self.thickness, self.color, self.alpha);
        LineStyle {
            pixel_hinting: self.pixel_hinting,
            scale_mode: self.scale_mode,
            caps: self.caps,
            joints: self.joints,
            ..base
        }
        .with_miter_limit(self.miter_limit)
    }
}

/// One colour of a gradient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GradientStop {
    /// Position along the gradient, 0 (start) to 255 (end).
    pub ratio: u8,
    /// 24-bit RGB colour.
    pub color: u32,
    /// Opacity, 0 to 1.
    pub alpha: f64,
}

/// The optional tail of `begin_gradient_fill` and `line_gradient_style`, with Flash's
/// defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct GradientOptions {
    /// Maps Flash's gradient square (−819.2..819.2 on both axes) into local space; build one
    /// with [`Matrix::gradient_box`]. Defaults to the identity.
    pub matrix: Matrix,
    /// What happens past the ends.
    pub spread: SpreadMethod,
    /// Colour space of the blend.
    pub interpolation: InterpolationMethod,
    /// Radial only: where the focal point sits on the horizontal axis, −1 to 1 (clamped to
    /// ±[`MAX_FOCAL_POINT_RATIO`] when the gradient is built).
    pub focal_point_ratio: f64,
}

impl Default for GradientOptions {
    fn default() -> Self {
        GradientOptions {
            matrix: Matrix::IDENTITY,
            spread: SpreadMethod::Pad,
            interpolation: InterpolationMethod::Rgb,
            focal_point_ratio: 0.0,
        }
    }
}

impl GradientOptions {
    /// Defaults with the given matrix: the common five-argument `beginGradientFill` call.
    #[must_use]
    pub fn with_matrix(matrix: Matrix) -> Self {
        GradientOptions { matrix, ..GradientOptions::default() }
    }
    /// These options with `spread` (Flash's `spreadMethod`).
    #[must_use]
    pub fn with_spread(mut self, spread: SpreadMethod) -> Self {
        self.spread = spread;
        self
    }
    /// These options with `interpolation` (Flash's `interpolationMethod`).
    #[must_use]
    pub fn with_interpolation(mut self, interpolation: InterpolationMethod) -> Self {
        self.interpolation = interpolation;
        self
    }
    /// These options with `focal_point_ratio` (radial gradients; clamped to
    /// ±[`MAX_FOCAL_POINT_RATIO`] when the gradient is built).
    #[must_use]
    pub fn with_focal_point_ratio(mut self, ratio: f64) -> Self {
        self.focal_point_ratio = ratio;
        self
    }
}

/// A linear or radial gradient, normalised and ready for a renderer.
#[derive(Debug, Clone, PartialEq)]
pub struct Gradient {
    /// Linear or radial.
    pub kind: GradientType,
    /// The colours in the order given, ratios as given (Flash keeps repeated and decreasing
    /// ratios; [`Gradient::ramp`] reads them by Flash's rule).
    pub stops: Vec<GradientStop>,
    /// Gradient square to local space.
    pub matrix: Matrix,
    /// Behaviour past the ends.
    pub spread: SpreadMethod,
    /// Colour space of the blend.
    pub interpolation: InterpolationMethod,
    /// Focal point, ±[`MAX_FOCAL_POINT_RATIO`] (radial only).
    pub focal_point_ratio: f64,
}

impl Gradient {
    /// Builds a gradient from Flash's parallel arrays, or `None` where Flash silently draws
    /// nothing: arrays of different lengths, no colours, or a non-finite matrix.
    ///
    /// Colours keep their low 24 bits; alphas clamp to 0..=1 (NaN gives 1); ratios round and
    /// clamp to 0..=255 (NaN gives 0) and stay in the order given, repeated or decreasing
    /// ones included, as Flash keeps them; the focal point clamps to
    /// ±[`MAX_FOCAL_POINT_RATIO`] (NaN gives 0), the one place both renderers take it from.
    pub fn new(
        kind: GradientType,
        colors: &[u32],
        alphas: &[f64],
        ratios: &[f64],
        options: &GradientOptions,
    ) -> Option<Gradient> {
        if colors.is_empty() || colors.len() != alphas.len() || colors.len() != ratios.len() {
            return None;
        }
        if !options.matrix.is_finite() {
            return None;
        }
        let stops = colors
            .iter()
            .zip(alphas)
            .zip(ratios)
            .map(|((&color, &alpha), &ratio)| {
                let r = if ratio.is_nan() { 0.0 } else { ratio.round().clamp(0.0, 255.0) };
                GradientStop { ratio: r as u8, color: color & 0xFF_FFFF, alpha: clamp_alpha(alpha) }
            })
            .collect();
        let focal = options.focal_point_ratio;
        Some(Gradient {
            kind,
            stops,
            matrix: options.matrix,
            spread: options.spread,
            interpolation: options.interpolation,
            focal_point_ratio: if focal.is_nan() {
                0.0
            } else {
                focal.clamp(-MAX_FOCAL_POINT_RATIO, MAX_FOCAL_POINT_RATIO)
            },
        })
    }
}

/// A bitmap fill, as `begin_bitmap_fill` records it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BitmapFill {
    /// Which bitmap.
    pub bitmap: BitmapId,
    /// Bitmap pixels to local space; the identity puts pixel (0, 0) at the origin.
    pub matrix: Matrix,
    /// Tile the bitmap (true) or stretch its edge pixels (false).
    pub repeat: bool,
    /// Smooth (bilinear) rather than nearest-neighbour sampling.
    pub smooth: bool,
    /// Whether `matrix` starts from uv space (0..1 across the whole bitmap, as
    /// `draw_triangles`' uvtData) rather than from bitmap pixels; renderers, which know the
    /// bitmap's size, get the pixel matrix from [`BitmapFill::pixel_matrix`].
    pub uv: bool,
}

impl BitmapFill {
    /// Bitmap pixels to local space for a bitmap of `width` × `height` pixels: `matrix`
    /// itself, or for a uv-space fill the pixel-to-uv scaling followed by it. `None` for a
    /// uv-space fill of an empty bitmap, which has no pixel to map.
    pub fn pixel_matrix(&self, width: u32, height: u32) -> Option<Matrix> {
        if !self.uv {
            return Some(self.matrix);
        }
        if width == 0 || height == 0 {
            return None;
        }
        Some(Matrix::scaling(1.0 / f64::from(width), 1.0 / f64::from(height)).then(&self.matrix))
    }
}

/// How a fill path, or a stroke, is painted.
#[derive(Debug, Clone, PartialEq)]
pub enum Fill {
    /// One colour.
    Solid {
        /// 24-bit RGB colour.
        color: u32,
        /// Opacity, 0 to 1.
        alpha: f64,
    },
    /// A linear or radial gradient.
    Gradient(Gradient),
    /// A bitmap.
    Bitmap(BitmapFill),
}

impl Fill {
    /// A solid fill by Flash's rules: the colour keeps its low 24 bits, alpha clamps to
    /// 0..=1 and NaN alpha gives 1.
    pub fn solid(color: u32, alpha: f64) -> Fill {
        Fill::Solid { color: color & 0xFF_FFFF, alpha: clamp_alpha(alpha) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_style_defaults_match_flash() {
        // Chapter 4: lineStyle(1) is 1 px, black, opaque.
        let s = LineStyle::new(1.0, 0, 1.0);
        assert_eq!((s.thickness, s.color, s.alpha), (1.0, 0, 1.0));
        assert!(!s.pixel_hinting);
        assert_eq!(s.scale_mode, LineScaleMode::Normal);
        assert_eq!(s.caps, CapsStyle::Round);
        assert_eq!(s.joints, JointStyle::Round);
        assert_eq!(s.miter_limit, 3.0);
    }

    #[test]
    fn thickness_rounds_and_clamps() {
        // Chapter 4: zero or negative is a hairline.
        assert!(LineStyle::new(0.0, 0, 1.0).is_hairline());
        assert!(LineStyle::new(-3.0, 0, 1.0).is_hairline());
        // Flash keeps twips: 0.1 is 2 twips, not a hairline; under half a twip rounds to 0.
        assert_eq!(LineStyle::new(0.1, 0, 1.0).thickness, 0.1);
        assert!(!LineStyle::new(0.4, 0, 1.0).is_hairline());
        assert!(LineStyle::new(0.02, 0, 1.0).is_hairline());
        assert_eq!(LineStyle::new(0.03, 0, 1.0).thickness, 0.05);
        assert_eq!(LineStyle::new(2.5, 0, 1.0).thickness, 2.5);
        assert_eq!(LineStyle::new(2.47, 0, 1.0).thickness, 2.45);
        assert_eq!(LineStyle::new(300.0, 0, 1.0).thickness, 255.0);
        assert_eq!(LineStyle::new(f64::INFINITY, 0, 1.0).thickness, 255.0);
        assert!(LineStyle::new(f64::NEG_INFINITY, 0, 1.0).is_hairline());
        assert!(LineStyle::new(f64::NAN, 0, 1.0).is_hairline());
        assert_eq!(LineStyle::new(0.0, 0, 1.0).half_width(), 0.5);
        assert_eq!(LineStyle::new(10.0, 0, 1.0).half_width(), 5.0);
    }

    #[test]
    fn colour_masks_and_alpha_clamps() {
        let s = LineStyle::new(1.0, 0xFFFF_0000, 7.0);
        assert_eq!(s.color, 0xFF_0000);
        assert_eq!(s.alpha, 1.0);
        assert_eq!(LineStyle::new(1.0, 0, -1.0).alpha, 0.0);
        assert_eq!(LineStyle::new(1.0, 0, f64::NAN).alpha, 1.0);
        assert_eq!(Fill::solid(0xFFFF_FFFF, 0.5), Fill::Solid { color: 0xFF_FFFF, alpha: 0.5 });
        assert_eq!(Fill::solid(1, f64::NEG_INFINITY), Fill::Solid { color: 1, alpha: 0.0 });
    }

    #[test]
    fn miter_limit_clamps() {
        let s = LineStyle::new(1.0, 0, 1.0);
        assert_eq!(s.with_miter_limit(0.0).miter_limit, 1.0);
        assert_eq!(s.with_miter_limit(1000.0).miter_limit, 255.0);
        assert_eq!(s.with_miter_limit(f64::NAN).miter_limit, 3.0);
        assert_eq!(s.with_miter_limit(7.0).miter_limit, 7.0);
    }

    #[test]
    fn hand_built_style_is_normalised() {
        let raw = LineStyle {
            thickness: -2.0,
            color: 0xAA11_2233,
            alpha: 3.0,
            miter_limit: 0.0,
            caps: CapsStyle::Square,
            ..LineStyle::default()
        };
        let n = raw.normalized();
        assert!(n.is_hairline());
        assert_eq!(n.color, 0x11_2233);
        assert_eq!(n.alpha, 1.0);
        assert_eq!(n.miter_limit, 1.0);
        assert_eq!(n.caps, CapsStyle::Square);
    }

    #[test]
    fn focal_point_clamps_near_the_edge() {
        let focal = |r: f64| {
            let o = GradientOptions::default().with_focal_point_ratio(r);
            Gradient::new(GradientType::Radial, &[0, 1], &[1.0; 2], &[0.0, 255.0], &o)
                .unwrap()
                .focal_point_ratio
        };
        // Flash draws 0.985, 0.99 and 0.995 alike; 0.9 is its own.
        assert_eq!(focal(0.985), 0.98);
        assert_eq!(focal(0.995), 0.98);
        assert_eq!(focal(-0.99), -0.98);
        assert_eq!(focal(0.9), 0.9);
        assert_eq!(focal(f64::NAN), 0.0);
    }

    #[test]
    fn gradient_mismatched_arrays_give_nothing() {
        // Chapter 4: three colours, two alphas.
        let o = GradientOptions::default();
        assert!(
            Gradient::new(GradientType::Linear, &[1, 2, 3], &[1.0, 1.0], &[0.0, 128.0, 255.0], &o)
                .is_none()
        );
        assert!(Gradient::new(GradientType::Linear, &[1, 2], &[1.0, 1.0], &[0.0], &o).is_none());
        assert!(Gradient::new(GradientType::Linear, &[], &[], &[], &o).is_none());
        let bad = GradientOptions::with_matrix(Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0));
        assert!(Gradient::new(GradientType::Linear, &[1], &[1.0], &[0.0], &bad).is_none());
    }

    #[test]
    fn gradient_ratios_and_alphas_clamp() {
        let o = GradientOptions { focal_point_ratio: 4.0, ..GradientOptions::default() };
        let g = Gradient::new(
            GradientType::Radial,
            &[0xFFFF_FFFF, 0x0000FF, 0xFF0000, 0x00FF00],
            &[2.0, -1.0, f64::NAN, 0.5],
            &[-10.0, 128.0, 100.0, 400.0],
            &o,
        )
        .unwrap();
        let ratios: Vec<u8> = g.stops.iter().map(|s| s.ratio).collect();
        // Decreasing ratios are kept as given: Flash does not collapse them.
        assert_eq!(ratios, vec![0, 128, 100, 255]);
        let alphas: Vec<f64> = g.stops.iter().map(|s| s.alpha).collect();
        assert_eq!(alphas, vec![1.0, 0.0, 1.0, 0.5]);
        assert_eq!(g.stops[0].color, 0xFF_FFFF);
        assert_eq!(g.focal_point_ratio, MAX_FOCAL_POINT_RATIO);
        assert_eq!(g.matrix, Matrix::IDENTITY);
        assert_eq!(g.spread, SpreadMethod::Pad);
        assert_eq!(g.interpolation, InterpolationMethod::Rgb);
    }
}
