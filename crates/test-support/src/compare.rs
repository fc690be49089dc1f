//! Image comparison for golden-image and CPU/GPU parity tests: a per-channel tolerance and a
//! budget of pixels allowed to exceed it.

use image::{Rgba, RgbaImage};
use std::fmt;

/// How closely two images must agree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tolerance {
    /// Largest per-channel difference (0..255) that still counts as equal.
    pub channel: u8,
    /// How many pixels may exceed `channel` before the images differ.
    pub outliers: usize,
}

impl Tolerance {
    /// Bit-exact: no difference allowed anywhere.
    pub const EXACT: Tolerance = Tolerance { channel: 0, outliers: 0 };

    /// A tolerance of `channel` per channel and `outliers` pixels beyond it.
    #[must_use]
    pub const fn new(channel: u8, outliers: usize) -> Self {
        Tolerance { channel, outliers }
    }
}

/// What a comparison found.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Pixels whose largest channel difference exceeds the tolerance.
    pub outliers: usize,
    /// Largest channel difference seen anywhere.
    pub max_difference: u8,
    /// Up to ten outlier pixels: (x, y, expected, actual).
    pub first_outliers: Vec<(u32, u32, [u8; 4], [u8; 4])>,
    /// An image of the differences: outliers in red, tolerated differences in yellow, equal
    /// pixels as a faded copy of the expected image. `None` when the sizes differ.
    pub diff: Option<RgbaImage>,
    /// Whether the sizes matched and the outliers fit the budget.
    pub passed: bool,
    size_mismatch: Option<((u32, u32), (u32, u32))>,
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((e, a)) = self.size_mismatch {
            return write!(f, "size differs: expected {}×{}, got {}×{}", e.0, e.1, a.0, a.1);
        }
        write!(
            f,
            "{} outlier pixel(s), largest channel difference {}",
            self.outliers, self.max_difference
        )?;
        for (x, y, e, a) in &self.first_outliers {
            write!(f, "\n  at ({x}, {y}): expected {e:?}, got {a:?}")?;
        }
        Ok(())
    }
}

/// Compares `actual` against `expected` under `tolerance`.
pub fn compare(expected: &RgbaImage, actual: &RgbaImage, tolerance: Tolerance) -> Comparison {
    if expected.dimensions() != actual.dimensions() {
        return Comparison {
            outliers: usize::MAX,
            max_difference: 255,
            first_outliers: Vec::new(),
            diff: None,
            passed: false,
            size_mismatch: Some((expected.dimensions(), actual.dimensions())),
        };
    }
    let mut diff = RgbaImage::new(expected.width(), expected.height());
    let (mut outliers, mut max_difference, mut first_outliers) = (0usize, 0u8, Vec::new());
    for (x, y, e) in expected.enumerate_pixels() {
        let a = actual.get_pixel(x, y);
        let d = (0..4).map(|i| e.0[i].abs_diff(a.0[i])).max().unwrap_or(0);
        max_difference = max_difference.max(d);
        let px = if d > tolerance.channel {
            outliers += 1;
            if first_outliers.len() < 10 {
                first_outliers.push((x, y, e.0, a.0));
            }
            Rgba([255, 0, 0, 255])
        } else if d > 0 {
            Rgba([255, 200, 0, 255])
        } else {
            let fade = |c: u8| 191 + c / 4;
            Rgba([fade(e.0[0]), fade(e.0[1]), fade(e.0[2]), 255])
        };
        diff.put_pixel(x, y, px);
    }
    Comparison {
        outliers,
        max_difference,
        first_outliers,
        diff: Some(diff),
        passed: outliers <= tolerance.outliers,
        size_mismatch: None,
    }
}

/// Largest channel difference the interior check of [`parity`] allows: both backends compute
/// colours with the same arithmetic, so only rounding may differ away from edges.
pub const PARITY_INTERIOR_CHANNEL: u8 = 3;

/// Largest channel difference the shape check of [`parity`] allows on an edge pixel: what 4×
/// MSAA's quarter steps of coverage can differ from analytic coverage on a full-contrast edge.
pub const PARITY_SHAPE_CHANNEL: u8 = 72;

/// The two checks a GPU image must pass against the CPU image of the same render list.
#[derive(Debug, Clone)]
pub struct Parity {
    /// At most [`PARITY_INTERIOR_CHANNEL`] levels, except a budget of anti-aliased edge pixels.
    pub interior: Comparison,
    /// At most [`PARITY_SHAPE_CHANNEL`] levels, except a small budget: a missing cap, a wrong
    /// fill rule or a lost stroke changes whole pixels by far more and fails.
    pub shape: Comparison,
    budgets: (usize, usize),
}

impl Parity {
    /// Whether both checks passed.
    pub fn passed(&self) -> bool {
        self.interior.passed && self.shape.passed
    }
}

impl fmt::Display for Parity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "interior outliers {} / {}, shape outliers {} / {}, max difference {}",
            self.interior.outliers,
            self.budgets.0,
            self.shape.outliers,
            self.budgets.1,
            self.interior.max_difference
        )?;
        match (self.interior.passed, self.shape.passed) {
            (_, false) => write!(f, "\n  shape: {}", self.shape),
            (false, true) => write!(f, "\n  interior: {}", self.interior),
            _ => Ok(()),
        }
    }
}

/// Compares a GPU render with the CPU render of the same list under the two parity checks,
/// with `interior_budget` and `shape_budget` outlier pixels allowed.
pub fn parity(
    cpu: &RgbaImage,
    gpu: &RgbaImage,
    interior_budget: usize,
    shape_budget: usize,
) -> Parity {
    Parity {
        interior: compare(cpu, gpu, Tolerance::new(PARITY_INTERIOR_CHANNEL, interior_budget)),
        shape: compare(cpu, gpu, Tolerance::new(PARITY_SHAPE_CHANNEL, shape_budget)),
        budgets: (interior_budget, shape_budget),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_outliers_against_the_budget() {
        let a = RgbaImage::from_pixel(4, 4, Rgba([10, 20, 30, 255]));
        let mut b = a.clone();
        b.put_pixel(1, 1, Rgba([12, 20, 30, 255]));
        b.put_pixel(2, 3, Rgba([10, 90, 30, 255]));
        let c = compare(&a, &b, Tolerance::new(2, 0));
        assert_eq!((c.outliers, c.max_difference, c.passed), (1, 70, false));
        assert_eq!(c.first_outliers, vec![(2, 3, [10, 20, 30, 255], [10, 90, 30, 255])]);
        let diff = c.diff.as_ref().unwrap();
        assert_eq!(diff.get_pixel(2, 3), &Rgba([255, 0, 0, 255]));
        assert_eq!(diff.get_pixel(1, 1), &Rgba([255, 200, 0, 255]));
        assert!(compare(&a, &b, Tolerance::new(2, 1)).passed);
        assert!(compare(&a, &a, Tolerance::EXACT).passed);
        assert!(c.to_string().contains("at (2, 3)"));
    }

    #[test]
    fn parity_needs_both_checks() {
        let a = RgbaImage::from_pixel(4, 4, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        b.put_pixel(0, 0, Rgba([110, 100, 100, 255]));
        assert!(parity(&a, &b, 1, 0).passed());
        assert!(!parity(&a, &b, 0, 0).passed());
        b.put_pixel(1, 1, Rgba([255, 100, 100, 255]));
        let p = parity(&a, &b, 2, 0);
        assert!(p.interior.passed && !p.shape.passed && !p.passed());
        assert!(p.to_string().contains("shape outliers 1 / 0"), "{p}");
    }

    #[test]
    fn size_mismatch_fails_with_a_message() {
        let a = RgbaImage::new(2, 2);
        let b = RgbaImage::new(3, 2);
        let c = compare(&a, &b, Tolerance::new(255, usize::MAX));
        assert!(!c.passed);
        assert_eq!(c.to_string(), "size differs: expected 2×2, got 3×2");
    }
}
