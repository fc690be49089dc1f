//! Colour arithmetic on 24-bit RGB and 32-bit ARGB `u32` values, as the book's chapter 4.

use std::fmt;

/// Packs 0..255 channels into `0xRRGGBB`; each channel is masked to 8 bits.
pub const fn combine24(red: u32, green: u32, blue: u32) -> u32 {
    (red & 0xFF) << 16 | (green & 0xFF) << 8 | (blue & 0xFF)
}

/// Packs 0..255 channels into `0xAARRGGBB`; each channel is masked to 8 bits.
pub const fn combine32(alpha: u32, red: u32, green: u32, blue: u32) -> u32 {
    (alpha & 0xFF) << 24 | combine24(red, green, blue)
}

/// Splits `0xRRGGBB` into (red, green, blue); any alpha byte is ignored.
pub const fn extract24(rgb: u32) -> (u32, u32, u32) {
    (rgb >> 16 & 0xFF, rgb >> 8 & 0xFF, rgb & 0xFF)
}

/// Splits `0xAARRGGBB` into (alpha, red, green, blue).
///
/// Unsigned, so the alpha of `0xFFFF55F3` is 255 — what the book means; AS3's signed `>>`
/// would give −1.
#[inline]
pub const fn extract32(argb: u32) -> (u32, u32, u32, u32) {
    let (r, g, b) = extract24(argb);
    (argb >> 24, r, g, b)
}

/// Lower-case hexadecimal without prefix or padding, as Flash's `toString(16)`:
/// `to_hex_string(11273634) == "ac05a2"`.
pub fn to_hex_string(value: u32) -> String {
    format!("{value:x}")
}

/// Why a colour string did not parse.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseColorError {
    input: String,
}

impl fmt::Display for ParseColorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:?} is not a colour: expected 1 to 8 hex digits, optionally after 0x or #",
            self.input
        )
    }
}

impl std::error::Error for ParseColorError {}

/// Parses a hexadecimal colour: `"ac05a2"`, `"0xAC05A2"`, `"#ff00ff"` or `"0x80FFFFFF"`.
/// Case does not matter, as in ActionScript hex literals.
///
/// # Errors
/// [`ParseColorError`] for an empty string, a non-hex digit, or more than 8 digits.
pub fn parse_hex(s: &str) -> Result<u32, ParseColorError> {
    let t = s.trim();
    let digits = t
        .strip_prefix("0x")
        .or_else(|| t.strip_prefix("0X"))
        .or_else(|| t.strip_prefix('#'))
        .unwrap_or(t);
    let ok =
        !digits.is_empty() && digits.len() <= 8 && digits.bytes().all(|b| b.is_ascii_hexdigit());
    if !ok {
        return Err(ParseColorError { input: s.to_owned() });
    }
    u32::from_str_radix(digits, 16).map_err(|_| ParseColorError { input: s.to_owned() })
}

/// Straight-alpha ARGB from a 24-bit colour and a Flash alpha (0..1, clamped; NaN is 0).
pub fn argb(rgb: u32, alpha: f64) -> u32 {
    let a = if alpha.is_nan() { 0.0 } else { alpha.clamp(0.0, 1.0) };
    ((a * 255.0).round() as u32) << 24 | (rgb & 0xFF_FFFF)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn book_numbers() {
        // Chapter 4: colour counts and hex notation.
        assert_eq!(256u32.pow(3), 16_777_216);
        assert_eq!(0xFFFFFF, 16_777_215);
        assert_eq!((0xA, 0xF, 0x10, 0x2B3), (10, 15, 16, 691));
        assert_eq!(to_hex_string(11_273_634), "ac05a2");
        assert_eq!(extract24(0xAC05A2), (0xAC, 0x05, 0xA2));
    }

    #[test]
    fn combine_and_extract() {
        // Chapter 4: combining and extracting colour channels.
        assert_eq!(combine24(0xFF, 0x55, 0xF3), 0xFF55F3);
        assert_eq!(combine24(255, 85, 243), 16_733_683);
        assert_eq!(extract24(0xFF55F3), (255, 85, 243));
        assert_eq!(0xFF55F3 >> 8, 0xFF55);
        assert_eq!(extract32(0xFFFF55F3), (255, 255, 85, 243));
        assert_eq!(combine32(0xFF, 0xFF, 0x55, 0xF3), 4_294_923_763);
        assert_eq!(0xFFFF_FFFFu32 as i32, -1);
        assert_eq!(combine24(0x1FF, 0, 0), 0xFF0000);
        // Chapter 4: the alpha byte of a 32-bit colour.
        assert_eq!(extract32(0x80FFFFFF).0, 128);
        assert_eq!(extract32(0x00FFFFFF).0, 0);
        // Chapter 4: the drawing API keeps the low 24 bits.
        assert_eq!(argb(0xFFFFFFFF, 1.0), 0xFFFFFFFF);
        assert_eq!(argb(0x12345678, 0.0), 0x00345678);
        assert_eq!(argb(0xFF, f64::NAN), 0xFF);
        assert_eq!(argb(0xFF, 7.0), 0xFF0000FF);
    }

    #[test]
    fn parse() {
        assert_eq!(parse_hex("ac05a2"), Ok(11_273_634));
        assert_eq!(parse_hex("0xAC05A2"), Ok(0xAC05A2));
        assert_eq!(parse_hex("#FF00ff"), Ok(0xFF00FF));
        assert_eq!(parse_hex(" 0x80FFFFFF "), Ok(0x80FFFFFF));
        for bad in ["", "0x", "#", "xyz", "123456789", "-1", "0x-1"] {
            let e = parse_hex(bad).unwrap_err();
            assert!(e.to_string().contains("not a colour"), "{bad}");
        }
        assert_eq!(parse_hex(&to_hex_string(0xDEADBEEF)), Ok(0xDEADBEEF));
    }
}
