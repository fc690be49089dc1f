//! Golden images: a render compared with its frozen PNG under a tolerance. On a mismatch the
//! actual render and a diff image are written beside the expected one (`NAME.actual.png`,
//! `NAME.diff.png`) and the first differing pixels are reported; an environment variable
//! naming ONE golden re-freezes that one on purpose. Nothing regenerates them all.

use crate::compare::{Tolerance, compare};
use image::RgbaImage;
use std::path::{Path, PathBuf};

/// What [`GoldenDir::check`] did with one image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoldenOutcome {
    /// The render matched its golden within the tolerance.
    Matched,
    /// The render was written as the new golden (its name was the one to bless).
    Blessed,
    /// No golden, or a mismatch: recorded, and reported by [`GoldenDir::finish`].
    Failed,
}

/// A folder of golden PNGs and the failures of one run against it.
#[derive(Debug)]
pub struct GoldenDir {
    dir: PathBuf,
    bless: Option<String>,
    failures: Vec<String>,
}

impl GoldenDir {
    /// The goldens in `dir`; the one named by the environment variable `bless_var` (if set)
    /// is re-frozen instead of compared.
    pub fn new(dir: impl Into<PathBuf>, bless_var: &str) -> GoldenDir {
        GoldenDir { dir: dir.into(), bless: std::env::var(bless_var).ok(), failures: Vec::new() }
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The name being blessed in this run, if any.
    pub fn blessing(&self) -> Option<&str> {
        self.bless.as_deref()
    }

    /// Whether `name` is not the one being blessed while another is (a bless run need not
    /// render the rest).
    pub fn skips(&self, name: &str) -> bool {
        self.bless.as_deref().is_some_and(|b| b != name)
    }

    /// Compares `actual` with `NAME.png` under `tolerance`, or writes it there when `name`
    /// is the one to bless. A missing golden or a mismatch writes `NAME.actual.png` (and
    /// `NAME.diff.png` when the sizes agree) and is recorded as a failure.
    pub fn check(&mut self, name: &str, actual: &RgbaImage, tolerance: Tolerance) -> GoldenOutcome {
        let path = self.dir.join(format!("{name}.png"));
        if self.bless.as_deref() == Some(name) {
            actual.save(&path).unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
            eprintln!("blessed {}", path.display());
            return GoldenOutcome::Blessed;
        }
        let actual_path = self.dir.join(format!("{name}.actual.png"));
        let Ok(expected) = image::open(&path) else {
            actual.save(&actual_path).ok();
            self.failures.push(format!("{name}: no golden at {}", path.display()));
            return GoldenOutcome::Failed;
        };
        let result = compare(&expected.to_rgba8(), actual, tolerance);
        if result.passed {
            return GoldenOutcome::Matched;
        }
        actual.save(&actual_path).ok();
        if let Some(diff) = &result.diff {
            diff.save(self.dir.join(format!("{name}.diff.png"))).ok();
        }
        self.failures.push(format!("{name} (tolerance {tolerance:?}): {result}"));
        GoldenOutcome::Failed
    }

    /// Ends the run.
    ///
    /// # Panics
    /// When any check failed (listing every failure), or when the name to bless is not one
    /// of `names` (a typo would otherwise bless nothing and pass).
    pub fn finish<'n>(self, names: impl IntoIterator<Item = &'n str>) {
        if let Some(b) = &self.bless {
            assert!(names.into_iter().any(|n| n == b), "no golden named {b}");
        }
        assert!(self.failures.is_empty(), "golden mismatches:\n{}", self.failures.join("\n"));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("kinetica-golden-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn matches_fails_and_writes_the_diff() {
        let dir = scratch("check");
        let img = RgbaImage::from_pixel(3, 2, Rgba([10, 20, 30, 255]));
        img.save(dir.join("a.png")).unwrap();
        let mut g = GoldenDir { dir: dir.clone(), bless: None, failures: Vec::new() };
        assert_eq!(g.check("a", &img, Tolerance::EXACT), GoldenOutcome::Matched);
        let mut off = img.clone();
        off.put_pixel(1, 1, Rgba([10, 99, 30, 255]));
        assert_eq!(g.check("a", &off, Tolerance::new(2, 0)), GoldenOutcome::Failed);
        assert!(dir.join("a.actual.png").exists() && dir.join("a.diff.png").exists());
        assert_eq!(g.check("missing", &img, Tolerance::EXACT), GoldenOutcome::Failed);
        assert_eq!(g.failures.len(), 2);
        assert!(g.failures[1].contains("no golden at"), "{:?}", g.failures);
        let failed = std::panic::catch_unwind(|| g.finish(["a"]));
        assert!(failed.is_err(), "a run with failures panics");
        std::fs::remove_dir_all(dir).ok();
    }

    #[test]
    fn blesses_only_the_named_golden() {
        let dir = scratch("bless");
        let img = RgbaImage::from_pixel(2, 2, Rgba([1, 2, 3, 255]));
        let mut g = GoldenDir { dir: dir.clone(), bless: Some("b".into()), failures: Vec::new() };
        assert!(g.skips("a") && !g.skips("b"));
        assert_eq!(g.check("b", &img, Tolerance::EXACT), GoldenOutcome::Blessed);
        assert_eq!(image::open(dir.join("b.png")).unwrap().to_rgba8(), img);
        let typo = GoldenDir { dir: dir.clone(), bless: Some("c".into()), failures: Vec::new() };
        assert!(std::panic::catch_unwind(|| typo.finish(["a", "b"])).is_err());
        std::fs::remove_dir_all(dir).ok();
    }
}
