//! Gradient colour ramps: the 256-entry lookup table Flash samples a gradient through,
//! shared by both backends so their gradients agree.

/// Entries in a ramp: one per ratio value 0..=255, as Flash.
pub const RAMP_SIZE: usize = 256;

/// One gradient stop in straight (non-premultiplied) form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// 24-bit colour (higher bits ignored).
    pub color: u32,
    /// Opacity 0..1.
    pub alpha: f64,
    /// Position 0..255.
    pub ratio: f64,
}

/// Colour space in which neighbouring stops are blended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Blend {
    /// Blend the sRGB-encoded values directly (Flash's default, `"rgb"`).
    #[default]
    Srgb,
    /// Blend in linear light, then re-encode (Flash's `"linearRGB"`).
    LinearRgb,
}

fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

fn linear_to_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 { c * 12.92 } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}

/// Builds the ramp of straight RGBA bytes for `stops`, which must be sorted by ratio.
///
/// Entries before the first stop take its colour, entries after the last take the last
/// colour; an empty stop list gives a transparent ramp.
pub fn build(stops: &[Stop], blend: Blend) -> [[u8; 4]; RAMP_SIZE] {
    let mut ramp = [[0u8; 4]; RAMP_SIZE];
    let Some(first) = stops.first() else { return ramp };
    let rgba = |s: &Stop| {
        let c = s.color;
        [(c >> 16 & 0xFF) as f64, (c >> 8 & 0xFF) as f64, (c & 0xFF) as f64, s.alpha * 255.0]
    };
    let mut k = 0;
    for (i, entry) in ramp.iter_mut().enumerate() {
        let t = i as f64;
        while k + 1 < stops.len() && stops[k + 1].ratio <= t {
            k += 1;
        }
        let (lo, hi) = if t <= first.ratio { (first, first) } else { (&stops[k], stops.get(k + 1).unwrap_or(&stops[k])) };
        let span = hi.ratio - lo.ratio;
        let f = if span > 0.0 { ((t - lo.ratio) / span).clamp(0.0, 1.0) } else { 0.0 };
        let (a, b) = (rgba(lo), rgba(hi));
        let mut out = [0.0; 4];
        for ch in 0..4 {
            out[ch] = match (blend, ch) {
                (Blend::LinearRgb, 0..=2) => {
                    let la = srgb_to_linear(a[ch] / 255.0);
                    let lb = srgb_to_linear(b[ch] / 255.0);
                    linear_to_srgb(la + (lb - la) * f) * 255.0
                }
                _ => a[ch] + (b[ch] - a[ch]) * f,
            };
        }
        *entry = out.map(|v| v.round().clamp(0.0, 255.0) as u8);
    }
    ramp
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stop(color: u32, alpha: f64, ratio: f64) -> Stop {
        Stop { color, alpha, ratio }
    }

    #[test]
    fn white_to_red_midpoint() {
        let r = build(&[stop(0xFFFFFF, 1.0, 0.0), stop(0xFF0000, 1.0, 255.0)], Blend::Srgb);
        assert_eq!(r[0], [255, 255, 255, 255]);
        assert_eq!(r[255], [255, 0, 0, 255]);
        assert_eq!(r[128], [255, 127, 127, 255]);
    }

    #[test]
    fn pads_outside_the_stops_and_blends_alpha_separately() {
        let r = build(&[stop(0x0000FF, 1.0, 100.0), stop(0x0000FF, 0.0, 200.0)], Blend::Srgb);
        assert_eq!(r[0], [0, 0, 255, 255]);
        assert_eq!(r[150], [0, 0, 255, 128]);
        assert_eq!(r[255], [0, 0, 255, 0]);
    }

    #[test]
    fn three_stops_hit_the_middle_colour() {
        // T78: [white, blue, red] at [0, 128, 255].
        let r = build(
            &[stop(0xFFFFFF, 1.0, 0.0), stop(0x0000FF, 1.0, 128.0), stop(0xFF0000, 1.0, 255.0)],
            Blend::Srgb,
        );
        assert_eq!(r[128], [0, 0, 255, 255]);
    }

    #[test]
    fn linear_rgb_is_brighter_in_the_middle() {
        let stops = [stop(0x000000, 1.0, 0.0), stop(0xFFFFFF, 1.0, 255.0)];
        let s = build(&stops, Blend::Srgb);
        let l = build(&stops, Blend::LinearRgb);
        assert_eq!(s[128][0], 128);
        assert!(l[128][0] > 180, "{}", l[128][0]);
        assert_eq!((l[0][0], l[255][0]), (0, 255));
    }

    #[test]
    fn empty_and_single_stop() {
        assert_eq!(build(&[], Blend::Srgb), [[0; 4]; RAMP_SIZE]);
        let one = build(&[stop(0x123456, 0.5, 77.0)], Blend::Srgb);
        assert!(one.iter().all(|e| *e == [0x12, 0x34, 0x56, 128]));
    }
}
