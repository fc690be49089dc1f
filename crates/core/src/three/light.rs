//! The book's flat shading (chapter 17): a directional `Light`, a light factor that is linear
//! in the angle between light and face normal, and colour scaling by that factor.

use super::Vec3;
use std::f64::consts::PI;

/// A light source used only for its direction from the origin; there is no falloff, so
/// (−1, −1, −1) and (−1e6, −1e6, −1e6) light alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Position x (direction only).
    pub x: f64,
    /// Position y (direction only).
    pub y: f64,
    /// Position z (direction only); negative is toward the viewer.
    pub z: f64,
    brightness: f64,
}

impl Default for Light {
    /// The book's default: (−100, −100, −100), up-left and in front of the model, brightness 1.
    fn default() -> Self {
        Light::new(-100.0, -100.0, -100.0, 1.0)
    }
}

impl Light {
    /// A light at (x, y, z); `brightness` is clamped to [0, 1] as by
    /// [`set_brightness`](Self::set_brightness).
    pub fn new(x: f64, y: f64, z: f64, brightness: f64) -> Light {
        let mut l = Light { x, y, z, brightness: 1.0 };
        l.set_brightness(brightness);
        l
    }

    /// Brightness in [0, 1].
    pub fn brightness(&self) -> f64 {
        self.brightness
    }

    /// Sets the brightness, clamped to [0, 1]; NaN counts as 0, which renders black exactly as
    /// Flash's NaN colour does.
    pub fn set_brightness(&mut self, b: f64) {
        self.brightness = if b.is_nan() { 0.0 } else { b.clamp(0.0, 1.0) };
    }

    /// The light's position as a vector.
    pub fn position(&self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The book's light factor for a face with normal `normal`:
    /// `acos(n·L / (|n||L|)) / π · brightness`, in [0, brightness].
    ///
    /// With the book's winding the normal points into the solid, so a face turned straight at
    /// the light (normal opposite to the light vector) gets the full brightness, one edge-on
    /// gets half, one turned away gets 0. The cosine is clamped to [−1, 1] so rounding never
    /// yields NaN; a zero normal (degenerate triangle), a light at the origin or non-finite
    /// input gives 0 — black, which is what Flash shows for its NaN.
    pub fn factor(&self, normal: Vec3) -> f64 {
        let l = self.position();
        let mags = normal.length() * l.length();
        let cos = normal.dot(l) / mags;
        if !cos.is_finite() || mags == 0.0 {
            return 0.0;
        }
        cos.clamp(-1.0, 1.0).acos() / PI * self.brightness
    }
}

/// Scales each channel of the 24-bit `color` by `factor`, truncating toward zero as AS3's
/// bit operators do (0xFF · 0.5 = 127.5 → 0x7F).
///
/// Any alpha byte is dropped. Channels are clamped to 0..255 (a factor above 1 would otherwise
/// spill into the next channel), and a NaN factor gives black.
pub fn adjust_color(color: u32, factor: f64) -> u32 {
    let f = if factor.is_nan() { 0.0 } else { factor };
    let ch = |shift: u32| -> u32 {
        let v = ((color >> shift) & 0xFF) as f64 * f;
        v.clamp(0.0, 255.0) as u32
    };
    ch(16) << 16 | ch(8) << 8 | ch(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn adjust_color_truncates() {
        assert_eq!(adjust_color(0xFF0000, 0.5), 0x7F0000);
        assert_eq!(adjust_color(0xFFFFFF, 0.5), 0x7F7F7F);
        assert_eq!(adjust_color(0xCCCCCC, 0.5), 0x666666);
        assert_eq!(adjust_color(0xCCCCCC, 0.6959132760153036), 0x8d8d8d);
        assert_eq!(adjust_color(0xCCCCCC, 0.3040867239846964), 0x3e3e3e);
        assert_eq!(adjust_color(0xC00000, 0.6959132760153036), 0x850000);
        assert_eq!(adjust_color(0x123456, 0.0), 0x000000);
        assert_eq!(adjust_color(0x123456, 1.0), 0x123456);
        // Bad input.
        assert_eq!(adjust_color(0x123456, f64::NAN), 0);
        assert_eq!(adjust_color(0x808080, 3.0), 0xFFFFFF);
        assert_eq!(adjust_color(0x808080, -1.0), 0);
        assert_eq!(adjust_color(0xFF123456, 1.0), 0x123456);
    }

    #[test]
    fn brightness_clamp() {
        assert_eq!(Light::new(0.0, 0.0, 0.0, 2.0).brightness(), 1.0);
        let mut l = Light::default();
        assert_eq!((l.x, l.y, l.z, l.brightness()), (-100.0, -100.0, -100.0, 1.0));
        l.set_brightness(-1.0);
        assert_eq!(l.brightness(), 0.0);
        l.set_brightness(0.3);
        assert_eq!(l.brightness(), 0.3);
        l.set_brightness(f64::NAN);
        assert_eq!(l.brightness(), 0.0);
    }

    #[test]
    fn factor_by_angle() {
        // parallel 0, antiparallel full, perpendicular half.
        let n = Vec3::new(0.0, 0.0, 1.0);
        assert_eq!(Light::new(0.0, 0.0, 100.0, 1.0).factor(n), 0.0);
        assert_eq!(Light::new(0.0, 0.0, -100.0, 1.0).factor(n), 1.0);
        assert_eq!(Light::new(100.0, 0.0, 0.0, 1.0).factor(n), 0.5);
        assert_eq!(Light::new(100.0, 0.0, 0.0, 0.4).factor(n), 0.2);
        // distance does not matter.
        let n = Vec3::new(3.0, -1.0, 2.0);
        let near = Light::new(-1.0, -1.0, -1.0, 1.0).factor(n);
        let far = Light::new(-1e6, -1e6, -1e6, 1.0).factor(n);
        assert!((near - far).abs() < 1e-15);
        // degenerate normal or a light at the origin → 0 (black).
        assert_eq!(Light::default().factor(Vec3::ZERO), 0.0);
        assert_eq!(Light::new(0.0, 0.0, 0.0, 1.0).factor(n), 0.0);
        assert_eq!(Light::default().factor(Vec3::new(f64::NAN, 0.0, 0.0)), 0.0);
        // Rounding just past ±1 is clamped, not NaN.
        let tiny = Vec3::new(1e-300, 1e-300, 1e-300);
        assert!(Light::new(1e-300, 1e-300, 1e-300, 1.0).factor(tiny).is_finite());
    }
}
