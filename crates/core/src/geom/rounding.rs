//! `round` and `trunc` that give exactly `f64::round` / `f64::trunc`, fast on x86-64's
//! baseline instruction set, which has no rounding instruction: there the standard
//! methods are a software routine of some fifty instructions, and positions are rounded
//! for every object every frame (twips in the setters, whole pixels for bitmaps).

/// Past this magnitude every `f64` is a whole number (and an `i64` conversion could
/// saturate), so the value is its own rounding.
const INTEGRAL: f64 = 4_503_599_627_370_496.0; // 2^52

/// `v.trunc()`, bit for bit (signed zeros, NaN and infinities included).
#[inline]
#[must_use]
pub fn trunc(v: f64) -> f64 {
    if v.abs() < INTEGRAL {
        // The conversion drops the fraction; `copysign` keeps `-0.3 → -0.0`.
        ((v as i64) as f64).copysign(v)
    } else {
        v
    }
}

/// `v.round()` (half away from zero), bit for bit (signed zeros, NaN and infinities
/// included).
#[inline]
#[must_use]
pub fn round(v: f64) -> f64 {
    if v.abs() < INTEGRAL {
        let t = ((v as i64) as f64).copysign(v);
        // `v - t` is the exact fraction: both share their integer bits. The step away from
        // zero is 1 or 0 (with `v`'s sign, so `-0.3` stays `-0.0`), computed rather than
        // branched on: positions' fractions are random, and a branch on them mispredicts
        // half the time.
        let away = f64::from(u8::from((v - t).abs() >= 0.5)).copysign(v);
        t + away
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn equal_to_std_on_edge_cases() {
        let cases = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            0.49999999999999994,
            -0.49999999999999994,
            1.5,
            2.5,
            -2.5,
            0.3,
            -0.3,
            0.7,
            -0.7,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            9_007_199_254_740_993.0,
            1e300,
            -1e300,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            96.875 * 20.0,
            -2_147_483_647.0,
        ];
        for v in cases {
            assert!(same(round(v), v.round()), "round({v:e}) = {}", round(v));
            assert!(same(trunc(v), v.trunc()), "trunc({v:e}) = {}", trunc(v));
        }
    }

    #[test]
    fn equal_to_std_on_random_bits_and_near_halves() {
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for _ in 0..200_000 {
            let bits = f64::from_bits(next());
            // Coordinates in twips: whole and half units with a few ulps either side.
            let k = (next() % 4_000_000) as f64 - 2_000_000.0;
            let half = f64::from_bits((k + 0.5).to_bits().wrapping_add(next() % 5).wrapping_sub(2));
            for v in [bits, half, k * 0.05, k / 7.0] {
                assert!(same(round(v), v.round()), "round({v:e})");
                assert!(same(trunc(v), v.trunc()), "trunc({v:e})");
            }
        }
    }
}
