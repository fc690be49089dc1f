//! Flash's `trace()` text: how numbers print in the console, and the `trace!` macro.
//!
//! Flash prints a `Number` with 15 significant digits and no trailing zeros (C's `%.15g`
//! trimmed): `Math.sin(30 * Math.PI / 180)` prints `0.5`, `Math.atan2(1, 2) * 180 / Math.PI`
//! prints `26.565051177078`. Integers print without a decimal point. Where `%.15g` would
//! switch to an exponent for large integers (1e15 and up), Flash keeps positional digits up
//! to 1e21, as ECMAScript's `Number.toString` does; [`format_number`] follows Flash there.

/// Formats `v` as Flash's `trace` prints a `Number`.
///
/// 15 significant digits, trailing zeros and a bare trailing point removed; positional for
/// 1e-6 ≤ |v| < 1e21, else `1.5e+21` / `1e-7` style; `NaN`, `Infinity`, `-Infinity`; `-0`
/// prints `0`.
///
/// ```
/// use kinetica_core::trace::format_number;
/// assert_eq!(format_number(0.1 + 0.2), "0.3");
/// assert_eq!(format_number((-30f64).to_radians().tan()), "-0.577350269189626");
/// assert_eq!(format_number(f64::from(0xAC05A2)), "11273634");
/// ```
pub fn format_number(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "Infinity".into() } else { "-Infinity".into() };
    }
    if v == 0.0 {
        return "0".into();
    }
    // Round to 15 significant digits once, then lay the digits out.
    let sci = format!("{:.14e}", v.abs());
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let digits = digits.trim_end_matches('0');
    let digits = if digits.is_empty() { "0" } else { digits };
    let sign = if v < 0.0 { "-" } else { "" };
    let body = if (-6..21).contains(&exp) {
        if exp < 0 {
            format!("0.{}{}", "0".repeat((-exp - 1) as usize), digits)
        } else {
            let int_len = exp as usize + 1;
            if digits.len() <= int_len {
                format!("{}{}", digits, "0".repeat(int_len - digits.len()))
            } else {
                format!("{}.{}", &digits[..int_len], &digits[int_len..])
            }
        }
    } else {
        let frac = if digits.len() > 1 { format!(".{}", &digits[1..]) } else { String::new() };
        let esign = if exp < 0 { "-" } else { "+" };
        format!("{}{}e{}{}", &digits[..1], frac, esign, exp.abs())
    };
    format!("{sign}{body}")
}

/// A value `trace!` can print: numbers in Flash's format, text as it is.
pub trait TraceValue {
    /// The text `trace` prints for this value.
    fn trace_text(&self) -> String;
}

impl TraceValue for f64 {
    fn trace_text(&self) -> String {
        format_number(*self)
    }
}
impl TraceValue for f32 {
    fn trace_text(&self) -> String {
        format_number(f64::from(*self))
    }
}
macro_rules! int_trace {
    ($($t:ty),*) => {$(
        impl TraceValue for $t {
            fn trace_text(&self) -> String {
                self.to_string()
            }
        }
    )*};
}
int_trace!(i32, i64, u32, u64, usize, u8, bool);
impl TraceValue for str {
    fn trace_text(&self) -> String {
        self.to_string()
    }
}
impl TraceValue for String {
    fn trace_text(&self) -> String {
        self.clone()
    }
}
impl<T: TraceValue + ?Sized> TraceValue for &T {
    fn trace_text(&self) -> String {
        (**self).trace_text()
    }
}

/// Flash `trace(a, b, …)` on a stage: the arguments' [`TraceValue`] texts joined by single
/// spaces, appended as one line to [`Stage::trace_log`](crate::Stage::trace_log).
///
/// ```
/// let mut stage: kinetica_core::Stage = kinetica_core::Stage::default();
/// kinetica_core::trace!(stage, "angle:", 26.565051177078, 3);
/// assert_eq!(stage.trace_log(), ["angle: 26.565051177078 3"]);
/// ```
#[macro_export]
macro_rules! trace {
    ($stage:expr $(, $arg:expr)* $(,)?) => {
        $stage.trace(<[String]>::join(&[$($crate::trace::TraceValue::trace_text(&$arg)),*], " "))
    };
}

#[cfg(test)]
mod tests {
    use super::format_number as f;

    #[test]
    fn book_prints_match() {
        // Chapter 2: the book's printed values.
        let deg = |r: f64| r * 180.0 / std::f64::consts::PI;
        assert_eq!(f((30f64).to_radians().sin()), "0.5");
        assert_eq!(f(deg(1f64.atan2(2.0))), "26.565051177078");
        assert_eq!(f(deg((-1f64).atan2(-2.0))), "-153.434948822922");
        assert_eq!(f((30f64).to_radians().cos()), "0.866025403784439");
        assert_eq!(f(-(30f64).to_radians().tan()), "-0.577350269189626");
        // Chapter 2: integers print without a point.
        assert_eq!(f(f64::from(0xAC05A2)), "11273634");
        assert_eq!(f(-3.0), "-3");
    }

    #[test]
    fn edges() {
        assert_eq!(f(f64::NAN), "NaN");
        assert_eq!(f(f64::INFINITY), "Infinity");
        assert_eq!(f(f64::NEG_INFINITY), "-Infinity");
        assert_eq!(f(-0.0), "0");
        assert_eq!(f(96.85000000000001), "96.85");
        assert_eq!(f(0.000123), "0.000123");
        assert_eq!(f(1e-7), "1e-7");
        assert_eq!(f(1.5e21), "1.5e+21");
        assert_eq!(f(1e15), "1000000000000000");
        assert_eq!(f(123456789012345678.0), "123456789012346000");
        assert_eq!(f(0.1), "0.1");
        assert_eq!(f(99.99980926513672), "99.9998092651367");
    }

    #[test]
    fn macro_joins_with_spaces() {
        let mut stage: crate::Stage = crate::Stage::default();
        crate::trace!(stage, "a", 1.5, 2u32, String::from("z"));
        crate::trace!(stage);
        assert_eq!(stage.take_trace(), ["a 1.5 2 z", ""]);
        assert!(stage.trace_log().is_empty());
    }
}
