//! Procedural fills: Flash's `noise` and `perlinNoise`, deterministic for a given seed.

use super::BitmapData;
use crate::filters::channel;
use crate::geom::Point;

/// SplitMix64: small, fast and well mixed, so neighbouring seeds give unrelated images.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
}

/// Options of [`BitmapData::perlin_noise`], with Flash's defaults where it has them.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PerlinOptions {
    /// Feature width in pixels (the period of the first octave).
    pub base_x: f64,
    /// Feature height in pixels.
    pub base_y: f64,
    /// Octaves summed, each twice the frequency and half the amplitude of the last
    /// (at most 16 are used).
    pub num_octaves: u32,
    /// Seed; the same seed gives the same image.
    pub random_seed: i64,
    /// Make the image tile seamlessly at its edges.
    pub stitch: bool,
    /// Fractal noise (smooth clouds) when true, turbulence (|noise| ridges) when false.
    pub fractal_noise: bool,
    /// Channels written ([`channel`] bits); default red, green and blue.
    pub channel_options: u32,
    /// One value for red, green and blue.
    pub gray_scale: bool,
    /// Scroll offset of each octave in pixels (missing octaves use (0,0)).
    pub offsets: Vec<Point>,
}

impl Default for PerlinOptions {
    fn default() -> Self {
        PerlinOptions {
            base_x: 100.0,
            base_y: 100.0,
            num_octaves: 1,
            random_seed: 0,
            stitch: false,
            fractal_noise: true,
            channel_options: channel::RED | channel::GREEN | channel::BLUE,
            gray_scale: false,
            offsets: Vec::new(),
        }
    }
}

impl PerlinOptions {
    /// Flash's three leading arguments, `perlinNoise(baseX, baseY, numOctaves, …)`, with the
    /// defaults for the rest (seed 0, no stitching, fractal noise, red green and blue in
    /// colour, no offsets); the `with_*` methods set those.
    pub fn new(base_x: f64, base_y: f64, num_octaves: u32) -> Self {
        PerlinOptions { base_x, base_y, num_octaves, ..PerlinOptions::default() }
    }
    /// These options with `random_seed`.
    #[must_use]
    pub fn with_seed(mut self, random_seed: i64) -> Self {
        self.random_seed = random_seed;
        self
    }
    /// These options with seamless tiling on or off.
    #[must_use]
    pub fn with_stitch(mut self, stitch: bool) -> Self {
        self.stitch = stitch;
        self
    }
    /// These options with fractal noise (`true`) or turbulence (`false`).
    #[must_use]
    pub fn with_fractal_noise(mut self, fractal_noise: bool) -> Self {
        self.fractal_noise = fractal_noise;
        self
    }
    /// These options writing the [`channel`] bits in `channels`.
    #[must_use]
    pub fn with_channels(mut self, channels: u32) -> Self {
        self.channel_options = channels;
        self
    }
    /// These options with one value for red, green and blue (`true`) or one each.
    #[must_use]
    pub fn with_gray_scale(mut self, gray_scale: bool) -> Self {
        self.gray_scale = gray_scale;
        self
    }
    /// These options with each octave's scroll offset in pixels.
    #[must_use]
    pub fn with_offsets(mut self, offsets: Vec<Point>) -> Self {
        self.offsets = offsets;
        self
    }
}

/// Gradient noise on a lattice of unit cells, with an optional wrap period per axis.
struct Perlin {
    perm: [u8; 512],
}

impl Perlin {
    fn new(seed: u64) -> Perlin {
        let mut rng = SplitMix(seed);
        let mut p: Vec<u8> = (0..=255).collect();
        for i in (1..256).rev() {
            let j = (rng.next() % (i as u64 + 1)) as usize;
            p.swap(i, j);
        }
        let mut perm = [0u8; 512];
        for i in 0..512 {
            perm[i] = p[i & 255];
        }
        Perlin { perm }
    }

    fn grad(&self, ix: i64, iy: i64, dx: f64, dy: f64) -> f64 {
        let h = self.perm[(self.perm[(ix & 255) as usize] as usize + (iy & 255) as usize) & 511];
        match h & 7 {
            0 => dx + dy,
            1 => dx - dy,
            2 => -dx + dy,
            3 => -dx - dy,
            4 => dx,
            5 => -dx,
            6 => dy,
            _ => -dy,
        }
    }

    /// Noise in about −1..1 at (x, y); `period` wraps the lattice so the result tiles.
    /// A point too far out to place on the lattice (a base size near zero) gives 0; lattice
    /// indices wrap, since only their low bits pick a gradient.
    fn at(&self, x: f64, y: f64, period: Option<(i64, i64)>) -> f64 {
        if !(x.is_finite() && y.is_finite()) {
            return 0.0;
        }
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        // `as` saturates past ±2^63; the cell beyond then wraps instead of overflowing.
        let (mut ix, mut iy) = (x0 as i64, y0 as i64);
        let (mut ix1, mut iy1) = (ix.wrapping_add(1), iy.wrapping_add(1));
        if let Some((px, py)) = period {
            ix = ix.rem_euclid(px);
            iy = iy.rem_euclid(py);
            ix1 = ix1.rem_euclid(px);
            iy1 = iy1.rem_euclid(py);
        }
        let fade = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
        let (u, v) = (fade(fx), fade(fy));
        let n00 = self.grad(ix, iy, fx, fy);
        let n10 = self.grad(ix1, iy, fx - 1.0, fy);
        let n01 = self.grad(ix, iy1, fx, fy - 1.0);
        let n11 = self.grad(ix1, iy1, fx - 1.0, fy - 1.0);
        let a = n00 + u * (n10 - n00);
        let b = n01 + u * (n11 - n01);
        a + v * (b - a)
    }
}

impl BitmapData {
    /// Fills the bitmap with random values in `low..=high` (Flash `noise`). Channels not in
    /// `channel_options` are 0, except alpha, which is 255 unless the alpha bit is set and the
    /// bitmap is transparent. `gray_scale` uses one value for red, green and blue. `low` above
    /// `high` is swapped.
    pub fn noise(
        &mut self,
        random_seed: i64,
        low: u8,
        high: u8,
        channel_options: u32,
        gray_scale: bool,
    ) {
        let (lo, hi) = (u64::from(low.min(high)), u64::from(low.max(high)));
        let mut rng = SplitMix(random_seed as u64);
        let mut pick = || (lo + rng.next() % (hi - lo + 1)) as u32;
        let alpha = self.transparent && channel_options & channel::ALPHA != 0;
        for px in self.pixels.iter_mut() {
            let (r, g, b) = if gray_scale {
                let v = pick();
                (v, v, v)
            } else {
                let mut c = |bit: u32| if channel_options & bit != 0 { pick() } else { 0 };
                (c(channel::RED), c(channel::GREEN), c(channel::BLUE))
            };
            let a = if alpha { pick() } else { 255 };
            *px = (a << 24) | (r << 16) | (g << 8) | b;
        }
        self.touch();
    }

    /// Fills the bitmap with Perlin noise (Flash `perlinNoise`). A base size that is not
    /// positive and finite leaves the bitmap unchanged.
    pub fn perlin_noise(&mut self, o: &PerlinOptions) {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !(ok(o.base_x) && ok(o.base_y)) {
            return;
        }
        let octaves = o.num_octaves.clamp(1, 16);
        let channels: Vec<u32> = [channel::RED, channel::GREEN, channel::BLUE, channel::ALPHA]
            .into_iter()
            .filter(|&c| o.channel_options & c != 0)
            .filter(|&c| c != channel::ALPHA || self.transparent)
            .collect();
        let count = if o.gray_scale { 1 } else { channels.len() };
        let noises: Vec<Perlin> = (0..count.max(1))
            .map(|k| Perlin::new((o.random_seed as u64).wrapping_add(k as u64 * 7919)))
            .collect();
        let (w, h) = (self.width as usize, self.height as usize);
        for y in 0..h {
            for x in 0..w {
                let mut values = [0u32; 4];
                for (k, n) in noises.iter().enumerate() {
                    let (mut sum, mut amp, mut freq, mut norm) = (0.0, 1.0, 1.0, 0.0);
                    for oct in 0..octaves as usize {
                        let off = o.offsets.get(oct).copied().unwrap_or_default();
                        let fx = (x as f64 + off.x) / o.base_x * freq;
                        let fy = (y as f64 + off.y) / o.base_y * freq;
                        let period = o.stitch.then(|| {
                            let p = |size: usize, base: f64| {
                                ((size as f64 / base * freq).round() as i64).max(1)
                            };
                            (p(w, o.base_x), p(h, o.base_y))
                        });
                        let v = n.at(fx, fy, period);
                        sum += amp * if o.fractal_noise { v } else { v.abs() };
                        norm += amp;
                        amp *= 0.5;
                        freq *= 2.0;
                    }
                    let t = if o.fractal_noise { (sum / norm + 1.0) / 2.0 } else { sum / norm };
                    values[k] = (t * 255.0).round().clamp(0.0, 255.0) as u32;
                }
                let mut a = 255;
                let (mut r, mut g, mut b) = (0, 0, 0);
                if o.gray_scale {
                    let v = values[0];
                    for &c in &channels {
                        match c {
                            channel::RED => r = v,
                            channel::GREEN => g = v,
                            channel::BLUE => b = v,
                            _ => a = v,
                        }
                    }
                } else {
                    for (k, &c) in channels.iter().enumerate() {
                        match c {
                            channel::RED => r = values[k],
                            channel::GREEN => g = values[k],
                            channel::BLUE => b = values[k],
                            _ => a = values[k],
                        }
                    }
                }
                self.pixels[y * w + x] = (a << 24) | (r << 16) | (g << 8) | b;
            }
        }
        self.touch();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_is_seeded_and_in_range() {
        let mut a = BitmapData::new(16, 16, true, 0).unwrap();
        let mut b = a.clone();
        a.noise(42, 10, 20, channel::RED | channel::BLUE, false);
        b.noise(42, 10, 20, channel::RED | channel::BLUE, false);
        assert_eq!(a, b);
        for &p in a.pixels() {
            let (al, r, g, bl) = (p >> 24, (p >> 16) & 255, (p >> 8) & 255, p & 255);
            assert_eq!((al, g), (255, 0));
            assert!((10..=20).contains(&r) && (10..=20).contains(&bl));
        }
        b.noise(43, 10, 20, 7, true);
        assert_ne!(a.pixels(), b.pixels());
        assert!(b.pixels().iter().all(|p| (p >> 16) & 255 == p & 255), "grey: r == b");
    }

    #[test]
    fn perlin_is_smooth_seeded_and_tiles_when_stitched() {
        let mut a = BitmapData::new(64, 64, false, 0).unwrap();
        let opts = PerlinOptions {
            base_x: 32.0,
            base_y: 32.0,
            num_octaves: 2,
            random_seed: 7,
            gray_scale: true,
            ..PerlinOptions::default()
        };
        a.perlin_noise(&opts);
        let mut b = BitmapData::new(64, 64, false, 0).unwrap();
        b.perlin_noise(&opts);
        assert_eq!(a, b);
        // Smooth: neighbours differ by little, while the image as a whole varies.
        let px = |bm: &BitmapData, x: usize, y: usize| (bm.pixels()[y * 64 + x] & 255) as i32;
        let max_step = (0..63).map(|x| (px(&a, x, 10) - px(&a, x + 1, 10)).abs()).max().unwrap();
        let (lo, hi) =
            a.pixels().iter().fold((255, 0), |(l, h), p| (l.min(p & 255), h.max(p & 255)));
        assert!(max_step <= 16, "step {max_step}");
        assert!(hi - lo > 40, "range {lo}..{hi}");
        // Stitched: the left column continues the right one.
        let mut s = BitmapData::new(64, 64, false, 0).unwrap();
        s.perlin_noise(&PerlinOptions { stitch: true, ..opts.clone() });
        let seam = (0..64).map(|y| (px(&s, 63, y) - px(&s, 0, y)).abs()).max().unwrap();
        assert!(seam <= 16, "seam {seam}");
        let before = s.clone();
        s.perlin_noise(&PerlinOptions { base_x: f64::NAN, ..opts.clone() });
        assert_eq!(s, before, "invalid base leaves the bitmap alone");
        // A base near zero puts the lattice past i64: no overflow, a finite fill.
        for (base, stitch) in [(1e-300, false), (1e-300, true), (5e-324, true)] {
            s.perlin_noise(&PerlinOptions { base_x: base, base_y: base, stitch, ..opts.clone() });
        }
    }
}
