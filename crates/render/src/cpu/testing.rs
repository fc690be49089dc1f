//! Seeded inputs for the CPU backend's unit tests, so every run checks the same cases.

use tiny_skia::{Pixmap, PremultipliedColorU8};

/// A small xorshift generator.
pub(crate) struct Rng(pub(crate) u32);

impl Rng {
    /// A generator whose state is spread from a small `seed` (xorshift stalls at 0).
    pub(crate) fn seeded(seed: u32) -> Rng {
        Rng(seed.wrapping_mul(2_654_435_761).wrapping_add(1))
    }

    pub(crate) fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        self.0
    }

    /// Uniform in `[lo, hi)`.
    pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * f64::from(self.next() >> 8) / f64::from(1u32 << 24)
    }
}

/// A pixmap of varied premultiplied pixels: opaque, transparent and in between.
pub(crate) fn backdrop(w: u32, h: u32, rng: &mut Rng) -> Pixmap {
    let mut pm = Pixmap::new(w, h).unwrap();
    for p in pm.pixels_mut() {
        let v = rng.next();
        let a = match v & 3 {
            0 => 255,
            1 => 0,
            _ => (v >> 24) as u8,
        };
        let c = |k: u32| ((((v >> k) & 0xFF) * u32::from(a)) / 255) as u8;
        *p = PremultipliedColorU8::from_rgba(c(0), c(8), c(16), a).unwrap();
    }
    pm
}

/// Asserts that `part`, drawn like `all` over `before` but only on rows `rows`, equals
/// `all` on those rows and is still `before` everywhere else.
pub(crate) fn assert_rows_only(before: &Pixmap, all: &Pixmap, part: &Pixmap, rows: (u32, u32)) {
    let stride = before.width() as usize * 4;
    let row = |pm: &Pixmap, y: usize| pm.data()[y * stride..(y + 1) * stride].to_vec();
    for y in 0..before.height() as usize {
        let want = if (rows.0 as usize..rows.1 as usize).contains(&y) {
            row(all, y)
        } else {
            row(before, y)
        };
        assert_eq!(row(part, y), want, "row {y}");
    }
}
