//! One CPU/GPU parity run: each case checked under [`parity`](crate::parity()) with its
//! budgets, the images of a failing case (or of every case, with `KINETICA_PARITY_SAVE`)
//! saved for a look, and every failure reported together at the end.

use crate::compare::{PARITY_SHAPE_CHANNEL, Parity, Tolerance, compare, parity};
use image::RgbaImage;
use std::path::PathBuf;

/// The environment variable that saves every case's images, not only the failing ones.
pub const SAVE_VAR: &str = "KINETICA_PARITY_SAVE";

/// A parity run writing its images to one folder.
#[derive(Debug)]
pub struct ParityRun {
    out_dir: PathBuf,
    save_all: bool,
    failures: Vec<String>,
}

impl ParityRun {
    /// A run saving images under `out_dir` (created), e.g. the test's
    /// `CARGO_TARGET_TMPDIR` joined with the suite's name.
    pub fn new(out_dir: impl Into<PathBuf>) -> ParityRun {
        let out_dir = out_dir.into();
        std::fs::create_dir_all(&out_dir).ok();
        ParityRun { out_dir, save_all: std::env::var_os(SAVE_VAR).is_some(), failures: Vec::new() }
    }

    /// Checks case `name` (the GPU image against the CPU one) under both parity checks with
    /// `(interior_budget, shape_budget)` outlier pixels, prints the result, and saves
    /// `NAME.gpu.png`, `NAME.cpu.png` and `NAME.diff.png` when it fails or saving is on.
    pub fn check(
        &mut self,
        name: &str,
        cpu: &RgbaImage,
        gpu: &RgbaImage,
        (interior_budget, shape_budget): (usize, usize),
    ) -> Parity {
        let check = parity(cpu, gpu, interior_budget, shape_budget);
        eprintln!("{name:32} {check}");
        if !check.passed() || self.save_all {
            self.save(name, cpu, gpu);
            if let Some(d) = &check.interior.diff {
                d.save(self.out_dir.join(format!("{name}.diff.png"))).ok();
            }
        }
        if !check.passed() {
            self.failures.push(format!("{name}: {check}"));
        }
        check
    }

    /// Checks case `name` under the shape check alone (at most
    /// [`PARITY_SHAPE_CHANNEL`] levels except `shape_budget` pixels), for images whose
    /// interiors differ for a known reason (a GIF's palette, a scaled hairline).
    pub fn check_shape(
        &mut self,
        name: &str,
        cpu: &RgbaImage,
        gpu: &RgbaImage,
        shape_budget: usize,
    ) {
        let shape = compare(cpu, gpu, Tolerance::new(PARITY_SHAPE_CHANNEL, shape_budget));
        eprintln!("{name}: shape outliers {} / {shape_budget}", shape.outliers);
        if !shape.passed || self.save_all {
            self.save(name, cpu, gpu);
        }
        if !shape.passed {
            self.failures.push(format!("{name}: {shape}"));
        }
    }

    fn save(&self, name: &str, cpu: &RgbaImage, gpu: &RgbaImage) {
        gpu.save(self.out_dir.join(format!("{name}.gpu.png"))).ok();
        cpu.save(self.out_dir.join(format!("{name}.cpu.png"))).ok();
    }

    /// Ends the run.
    ///
    /// # Panics
    /// When any case failed, listing every failure and where the images are.
    pub fn finish(self) {
        assert!(
            self.failures.is_empty(),
            "GPU differs from CPU (images in {}):\n{}",
            self.out_dir.display(),
            self.failures.join("\n")
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn failures_are_collected_saved_and_reported() {
        let dir = std::env::temp_dir().join(format!("kinetica-parity-{}", std::process::id()));
        let mut run = ParityRun::new(&dir);
        let a = RgbaImage::from_pixel(4, 4, Rgba([100, 100, 100, 255]));
        let mut b = a.clone();
        assert!(run.check("same", &a, &b, (0, 0)).passed());
        b.put_pixel(0, 0, Rgba([255, 100, 100, 255]));
        assert!(!run.check("edge", &a, &b, (1, 0)).passed());
        assert!(dir.join("edge.gpu.png").exists() && dir.join("edge.cpu.png").exists());
        run.check_shape("shape", &a, &b, 1);
        assert_eq!(run.failures.len(), 1, "{:?}", run.failures);
        assert!(std::panic::catch_unwind(|| run.finish()).is_err());
        std::fs::remove_dir_all(dir).ok();
    }
}
