//! Bitmap filters as plain data, with Flash's defaults; the pixel work lives in the renderers.
//!
//! A display object's `filters` list is assign-only, as in Flash: changing a filter value you
//! read back does nothing until the list is assigned again with
//! [`DisplayObject::set_filters`](crate::display::DisplayObject::set_filters).

/// One filter in a display object's filter list, in Flash's `flash.filters` terms.
#[derive(Debug, Clone, PartialEq)]
pub enum BitmapFilter {
    /// `BlurFilter`.
    Blur(BlurFilter),
    /// `DropShadowFilter`.
    DropShadow(DropShadowFilter),
    /// `GlowFilter`.
    Glow(GlowFilter),
    /// `ColorMatrixFilter`: a 4×5 matrix, row-major, applied to straight RGBA.
    ColorMatrix([f64; 20]),
}

/// Flash's `BlurFilter(blurX = 4, blurY = 4, quality = 1)`: a box blur run `quality` times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlurFilter {
    /// Horizontal blur in pixels.
    pub blur_x: f64,
    /// Vertical blur in pixels.
    pub blur_y: f64,
    /// Number of box-blur passes (1 low, 2 medium, 3 high).
    pub quality: u32,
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
    /// Imprint strength.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flash_defaults() {
        let b = BlurFilter::default();
        assert_eq!((b.blur_x, b.blur_y, b.quality), (4.0, 4.0, 1));
        let d = DropShadowFilter::default();
        assert_eq!((d.distance, d.angle, d.color, d.alpha), (4.0, 45.0, 0, 1.0));
        let g = GlowFilter::default();
        assert_eq!((g.color, g.blur_x, g.strength), (0xFF0000, 6.0, 2.0));
    }
}
