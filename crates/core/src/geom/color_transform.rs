//! `ColorTransform`: per-channel multiply-and-offset colour adjustment, as Flash's.

use super::color;

/// Flash's `flash.geom.ColorTransform`: each channel becomes `old · multiplier + offset`,
/// clamped to 0..255.
///
/// Multipliers are usually 0..1 but may be negative (the book's negative image uses −1);
/// offsets are −255..255.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColorTransform {
    /// Red multiplier.
    pub red_multiplier: f64,
    /// Green multiplier.
    pub green_multiplier: f64,
    /// Blue multiplier.
    pub blue_multiplier: f64,
    /// Alpha multiplier.
    pub alpha_multiplier: f64,
    /// Red offset.
    pub red_offset: f64,
    /// Green offset.
    pub green_offset: f64,
    /// Blue offset.
    pub blue_offset: f64,
    /// Alpha offset.
    pub alpha_offset: f64,
}

impl Default for ColorTransform {
    fn default() -> Self {
        ColorTransform::IDENTITY
    }
}

impl ColorTransform {
    /// The transform that changes nothing: multipliers 1, offsets 0.
    pub const IDENTITY: ColorTransform =
        ColorTransform::new(1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0);

    /// The eight fields in Flash's constructor order: four multipliers, then four offsets.
    #[allow(clippy::too_many_arguments)]
    pub const fn new(
        red_multiplier: f64,
        green_multiplier: f64,
        blue_multiplier: f64,
        alpha_multiplier: f64,
        red_offset: f64,
        green_offset: f64,
        blue_offset: f64,
        alpha_offset: f64,
    ) -> Self {
        ColorTransform {
            red_multiplier,
            green_multiplier,
            blue_multiplier,
            alpha_multiplier,
            red_offset,
            green_offset,
            blue_offset,
            alpha_offset,
        }
    }

    /// A transform that only scales alpha, as a display object's `alpha` does.
    pub const fn alpha(alpha: f64) -> Self {
        ColorTransform::new(1.0, 1.0, 1.0, alpha, 0.0, 0.0, 0.0, 0.0)
    }

    /// The RGB offsets as one 24-bit colour (Flash's `color` getter), each offset truncated
    /// and clamped to 0..255.
    pub fn color(&self) -> u32 {
        let ch = |v: f64| v.clamp(0.0, 255.0) as u32;
        color::combine24(ch(self.red_offset), ch(self.green_offset), ch(self.blue_offset))
    }

    /// Tints to one solid colour: RGB multipliers become 0 and the offsets the colour's
    /// channels; alpha is untouched (Flash's `color` setter).
    pub fn set_color(&mut self, rgb: u32) {
        let (r, g, b) = color::extract24(rgb);
        self.red_multiplier = 0.0;
        self.green_multiplier = 0.0;
        self.blue_multiplier = 0.0;
        self.red_offset = r as f64;
        self.green_offset = g as f64;
        self.blue_offset = b as f64;
    }

    /// Combines with `second` so that applying the result equals applying `second` first and
    /// then `self` — the rule Flash uses when a parent's transform meets its child's
    /// (`parent.concat(&child)` is what the child's pixels get).
    #[inline]
    pub fn concat(&mut self, second: &ColorTransform) {
        self.red_offset += self.red_multiplier * second.red_offset;
        self.green_offset += self.green_multiplier * second.green_offset;
        self.blue_offset += self.blue_multiplier * second.blue_offset;
        self.alpha_offset += self.alpha_multiplier * second.alpha_offset;
        self.red_multiplier *= second.red_multiplier;
        self.green_multiplier *= second.green_multiplier;
        self.blue_multiplier *= second.blue_multiplier;
        self.alpha_multiplier *= second.alpha_multiplier;
    }

    /// Transforms one straight-alpha 0..255 channel value; NaN results become 0.
    fn channel(v: u32, m: f64, o: f64) -> u32 {
        let out = v as f64 * m + o;
        if out.is_nan() { 0 } else { out.clamp(0.0, 255.0) as u32 }
    }

    /// Applies the transform to a straight (non-premultiplied) ARGB colour, clamping each
    /// channel to 0..255 and truncating fractions.
    pub fn apply(&self, argb: u32) -> u32 {
        let (a, r, g, b) = color::extract32(argb);
        color::combine32(
            Self::channel(a, self.alpha_multiplier, self.alpha_offset),
            Self::channel(r, self.red_multiplier, self.red_offset),
            Self::channel(g, self.green_multiplier, self.green_offset),
            Self::channel(b, self.blue_multiplier, self.blue_offset),
        )
    }

    /// The eight numbers in Flash's constructor order: the four multipliers (red, green,
    /// blue, alpha), then the four offsets.
    #[inline]
    pub fn fields(&self) -> [f64; 8] {
        [
            self.red_multiplier,
            self.green_multiplier,
            self.blue_multiplier,
            self.alpha_multiplier,
            self.red_offset,
            self.green_offset,
            self.blue_offset,
            self.alpha_offset,
        ]
    }

    /// Whether this transform leaves every colour unchanged.
    pub fn is_identity(&self) -> bool {
        *self == ColorTransform::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_come_in_constructor_order() {
        let ct = ColorTransform::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0);
        assert_eq!(ct.fields(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    }

    #[test]
    fn negative_image() {
        // Chapter 4: ColorTransform(−1, −1, −1, 1, 255, 255, 255, 0) makes the negative.
        let neg = ColorTransform::new(-1.0, -1.0, -1.0, 1.0, 255.0, 255.0, 255.0, 0.0);
        assert_eq!(
            neg.apply(color::combine32(77, 10, 100, 200)),
            color::combine32(77, 245, 155, 55)
        );
        assert_eq!(neg.apply(0xFF336699) & 0xFFFFFF, 0xCC9966);
    }

    #[test]
    fn clamps_per_channel() {
        // Chapter 4: the book's AS2-to-AS3 example on (100, 100, 100, 255).
        let ct = ColorTransform::new(0.5, 0.4, 0.12, 0.4, 244.0, 112.0, 90.0, 70.0);
        assert_eq!(color::extract32(ct.apply(0xFF646464)), (172, 255, 152, 102));
        let dark = ColorTransform::new(1.0, 1.0, 1.0, 1.0, -300.0, 0.0, 0.0, 0.0);
        assert_eq!(dark.apply(0xFFFFFFFF), 0xFF00FFFF);
        let nan = ColorTransform::new(f64::NAN, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0);
        assert_eq!(nan.apply(0xFFFFFFFF), 0xFF00FFFF);
    }

    #[test]
    fn color_accessor() {
        let mut ct = ColorTransform::alpha(0.5);
        ct.set_color(0xAC05A2);
        assert_eq!(ct.color(), 0xAC05A2);
        assert_eq!(ct.apply(0xFF123456), 0x7FAC05A2);
        assert_eq!(ColorTransform::IDENTITY.color(), 0);
    }

    #[test]
    fn concat_applies_second_first() {
        let mut parent = ColorTransform::new(0.5, 1.0, 1.0, 0.5, 10.0, 0.0, 0.0, 0.0);
        let child = ColorTransform::new(1.0, 1.0, 1.0, 1.0, 100.0, 0.0, 0.0, 0.0);
        let px = 0xFF402000;
        let expect = parent.apply(child.apply(px));
        parent.concat(&child);
        assert_eq!(parent.apply(px), expect);
        assert_eq!(parent.red_offset, 60.0);
        assert_eq!(parent.alpha_multiplier, 0.5);
        assert!(ColorTransform::default().is_identity());
    }
}
