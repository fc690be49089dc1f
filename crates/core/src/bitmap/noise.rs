//! Procedural fills: Flash's `noise` and `perlinNoise`, deterministic for a given seed.

use super::BitmapData;
use crate::filters::channel;
use crate::geom::Point;

/// Modulus of the Park–Miller minimal-standard generator, 2³¹ − 1.
const RAND_M: i64 = 2_147_483_647;
/// Its multiplier, 7⁵.
const RAND_A: i64 = 16_807;

/// The Park–Miller minimal-standard generator (x ← 16807·x mod 2³¹ − 1), which both of
/// Flash's noise functions draw from: `noise` straight from its seed, `perlinNoise`
/// through the SVG 1.1 `feTurbulence` setup.
#[derive(Debug, Clone)]
pub(crate) struct ParkMiller(i64);

impl ParkMiller {
    /// The generator `noise` uses for `seed` (a Flash `int`): seeds of 0 and below become
    /// 1 − seed, as Flash Player does, so 0 and 1 give the same image.
    pub(crate) fn for_noise(seed: i64) -> Self {
        let seed = i64::from(seed as i32);
        ParkMiller(if seed <= 0 { 1 - seed } else { seed })
    }

    /// The generator `perlinNoise` uses: the SVG reference `setup_seed`, which moves a seed
    /// of 0 and below into 1..2³¹ − 2 and caps larger ones at 2³¹ − 2.
    fn for_turbulence(seed: i64) -> Self {
        let mut seed = seed;
        if seed <= 0 {
            seed = -(seed % (RAND_M - 1)) + 1;
        }
        ParkMiller(seed.min(RAND_M - 1))
    }

    /// The next number of the sequence (the first call gives 16807 for seed 1).
    pub(crate) fn next(&mut self) -> i64 {
        // Exact in i128 for every state, including the 2³¹ + 1 that the most negative seed
        // leaves.
        self.0 = (i128::from(self.0) * i128::from(RAND_A) % i128::from(RAND_M)) as i64;
        self.0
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
    /// (at most [`MAX_OCTAVES`] are used).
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

/// Lattice size of the SVG turbulence tables.
const B_SIZE: usize = 0x100;
/// Offset that keeps lattice coordinates positive (the reference's `PerlinN`).
const PERLIN_N: f64 = 4096.0;
/// Most octaves summed; each halves the last one's weight, so octaves past 32 change no
/// 8-bit value.
pub const MAX_OCTAVES: u32 = 32;

/// How lattice coordinates wrap so a stitched image tiles (the reference's `StitchInfo`).
#[derive(Debug, Clone, Copy)]
struct Stitch {
    width: i64,
    height: i64,
    wrap_x: i64,
    wrap_y: i64,
}

/// The SVG 1.1 `feTurbulence` tables for one seed: a shuffled lattice and a unit
/// gradient per lattice point for each of four channels.
struct Turbulence {
    lattice: [usize; 2 * B_SIZE + 2],
    gradient: Box<[[[f64; 2]; 2 * B_SIZE + 2]; 4]>,
}

impl Turbulence {
    /// The reference `init(seed)`: gradients from pairs of random numbers, normalised,
    /// then a Fisher–Yates shuffle of the lattice, then both tables repeated past
    /// `B_SIZE`.
    fn new(seed: i64) -> Self {
        let mut rng = ParkMiller::for_turbulence(seed);
        let mut lattice = [0usize; 2 * B_SIZE + 2];
        let mut gradient = Box::new([[[0.0f64; 2]; 2 * B_SIZE + 2]; 4]);
        let b = B_SIZE as i64;
        for channel in gradient.iter_mut() {
            for (i, g) in channel.iter_mut().take(B_SIZE).enumerate() {
                lattice[i] = i;
                for v in g.iter_mut() {
                    *v = ((rng.next() % (2 * b)) - b) as f64 / b as f64;
                }
                let len = g[0].hypot(g[1]);
                g[0] /= len;
                g[1] /= len;
            }
        }
        for i in (1..B_SIZE).rev() {
            let j = (rng.next() % b) as usize;
            lattice.swap(i, j);
        }
        for i in 0..B_SIZE + 2 {
            lattice[B_SIZE + i] = lattice[i];
            for channel in gradient.iter_mut() {
                channel[B_SIZE + i] = channel[i];
            }
        }
        Turbulence { lattice, gradient }
    }

    /// Gradient noise of `channel` at `(x, y)` in lattice units, about −1..1 (the
    /// reference's `noise2`).
    fn noise2(&self, channel: usize, x: f64, y: f64, stitch: Option<Stitch>) -> f64 {
        let s_curve = |t: f64| t * t * (3.0 - 2.0 * t);
        let lerp = |t: f64, a: f64, b: f64| a + t * (b - a);
        let split = |v: f64| {
            let t = v + PERLIN_N;
            // `as` saturates, so a point far off the lattice still lands on a cell.
            let cell = t as i64;
            (cell, cell.wrapping_add(1), t - cell as f64)
        };
        let (mut bx0, mut bx1, rx0) = split(x);
        let (mut by0, mut by1, ry0) = split(y);
        let (rx1, ry1) = (rx0 - 1.0, ry0 - 1.0);
        if let Some(s) = stitch {
            if bx0 >= s.wrap_x {
                bx0 = bx0.wrapping_sub(s.width);
            }
            if bx1 >= s.wrap_x {
                bx1 = bx1.wrapping_sub(s.width);
            }
            if by0 >= s.wrap_y {
                by0 = by0.wrapping_sub(s.height);
            }
            if by1 >= s.wrap_y {
                by1 = by1.wrapping_sub(s.height);
            }
        }
        let m = |v: i64| (v & (B_SIZE as i64 - 1)) as usize;
        let (i, j) = (self.lattice[m(bx0)], self.lattice[m(bx1)]);
        let (by0, by1) = (m(by0), m(by1));
        let g = &self.gradient[channel];
        let dot = |k: usize, rx: f64, ry: f64| rx * g[k][0] + ry * g[k][1];
        let (sx, sy) = (s_curve(rx0), s_curve(ry0));
        let a =
            lerp(sx, dot(self.lattice[i + by0], rx0, ry0), dot(self.lattice[j + by0], rx1, ry0));
        let b =
            lerp(sx, dot(self.lattice[i + by1], rx0, ry1), dot(self.lattice[j + by1], rx1, ry1));
        lerp(sy, a, b)
    }

    /// The reference's `turbulence(color_channel, point, …)`: octaves of `noise2`, each at
    /// twice the frequency and half the weight, summed as signed noise (fractal) or its
    /// absolute value (turbulence); each octave's point is moved by its offset first.
    /// Stitching first rounds the base frequencies so a whole number of cells fits the
    /// tile, then wraps the lattice at the tile's edge.
    #[allow(clippy::too_many_arguments)]
    fn turbulence(
        &self,
        channel: usize,
        point: (f64, f64),
        base_freq: (f64, f64),
        octaves: u32,
        fractal_sum: bool,
        stitch: bool,
        tile: (f64, f64),
        offsets: &[Point],
    ) -> f64 {
        let (mut fx, mut fy) = base_freq;
        let mut info = None;
        if stitch {
            let fit = |freq: f64, size: f64| {
                if freq == 0.0 {
                    return freq;
                }
                let lo = (size * freq).floor() / size;
                let hi = (size * freq).ceil() / size;
                if freq / lo < hi / freq { lo } else { hi }
            };
            fx = fit(fx, tile.0);
            fy = fit(fy, tile.1);
            let w = (tile.0 * fx + 0.5) as i64;
            let h = (tile.1 * fy + 0.5) as i64;
            info = Some(Stitch {
                width: w,
                height: h,
                wrap_x: w.saturating_add(PERLIN_N as i64),
                wrap_y: h.saturating_add(PERLIN_N as i64),
            });
        }
        let mut sum = 0.0;
        let mut ratio = 1.0;
        for octave in 0..octaves as usize {
            let off = offsets.get(octave).copied().unwrap_or_default();
            let x = (point.0 + off.x) * fx * ratio;
            let y = (point.1 + off.y) * fy * ratio;
            let n = self.noise2(channel, x, y, info);
            sum += if fractal_sum { n } else { n.abs() } / ratio;
            ratio *= 2.0;
            if let Some(s) = &mut info {
                // Doubling the frequency doubles the cells per tile; subtracting PerlinN
                // before doubling and adding it back after is subtracting it once.
                s.width = s.width.saturating_mul(2);
                s.wrap_x = s.wrap_x.saturating_mul(2).saturating_sub(PERLIN_N as i64);
                s.height = s.height.saturating_mul(2);
                s.wrap_y = s.wrap_y.saturating_mul(2).saturating_sub(PERLIN_N as i64);
            }
        }
        sum
    }
}

/// Flash's conversion of a turbulence sum to a channel byte: fractal sums (about −1..1)
/// map to 0..255 with the half added before halving, turbulence sums (0..) scale by 255;
/// both saturate.
fn to_byte(v: f64, fractal: bool) -> u32 {
    let b = if fractal { (v * 255.0 + 255.0 + 0.5) / 2.0 } else { v * 255.0 + 0.5 };
    u32::from(b as u8)
}

impl BitmapData {
    /// Fills the bitmap with random values (Flash `noise`), drawn from the Park–Miller
    /// generator exactly as Flash Player draws them, so a seed gives Flash's image.
    ///
    /// Pixels go row by row, left to right. For each, one number per channel in
    /// `channel_options`, in the order red, green, blue, alpha (with `gray_scale`: one for
    /// red, green and blue together, then alpha), each `low + n % (high − low + 1)`.
    /// `high` below `low` counts as `low`. Colour channels not chosen are 0 and alpha not
    /// chosen is 255; on a bitmap without transparency alpha is always 255, though its
    /// number is still drawn. The seed is taken as a Flash `int` (its low 32 bits); seeds
    /// of 0 and below count as 1 − seed.
    pub fn noise(
        &mut self,
        random_seed: i64,
        low: u8,
        high: u8,
        channel_options: u32,
        gray_scale: bool,
    ) {
        let (lo, hi) = (i64::from(low), i64::from(high.max(low)));
        let mut rng = ParkMiller::for_noise(random_seed);
        let mut pick = || (lo + rng.next() % (hi - lo + 1)) as u32;
        let has = |bit: u32| channel_options & bit != 0;
        for px in self.pixels.iter_mut() {
            let (r, g, b) = if gray_scale {
                let v = pick();
                (v, v, v)
            } else {
                let mut c = |bit: u32| if has(bit) { pick() } else { 0 };
                (c(channel::RED), c(channel::GREEN), c(channel::BLUE))
            };
            let a = if has(channel::ALPHA) { pick() } else { 255 };
            let a = if self.transparent { a } else { 255 };
            *px = (a << 24) | (r << 16) | (g << 8) | b;
        }
        self.touch();
    }

    /// Fills the bitmap with Perlin noise (Flash `perlinNoise`): the SVG 1.1
    /// `feTurbulence` reference algorithm, as Flash Player uses it, seeded with
    /// `random_seed` through the reference's `setup_seed`.
    ///
    /// Each pixel (x, y) samples the point (x, y) itself (plus each octave's offset) at base
    /// frequency 1/`base_x`, 1/`base_y`, over at most [`MAX_OCTAVES`] octaves, tiled
    /// over the bitmap's own size when stitched. Channels take turbulence channels as
    /// Flash does: the chosen ones, in the order red, green, blue, alpha, get reference
    /// channels 0, 1, 2, … in turn (so with green and blue only, green uses channel 0);
    /// with `gray_scale` red, green and blue share channel 0 and alpha, if chosen, uses 1.
    /// Fractal sums v give (255·v + 255 + 0.5) / 2 and turbulence sums 255·v + 0.5, both
    /// cut to a byte; colour channels not chosen are 0, alpha not chosen (or no
    /// transparency) 255.
    ///
    /// A base size that is not positive and finite leaves the bitmap unchanged.
    pub fn perlin_noise(&mut self, o: &PerlinOptions) {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !(ok(o.base_x) && ok(o.base_y)) {
            return;
        }
        let octaves = o.num_octaves.min(MAX_OCTAVES);
        let turb = Turbulence::new(o.random_seed);
        let freq = (1.0 / o.base_x, 1.0 / o.base_y);
        let tile = (f64::from(self.width), f64::from(self.height));
        let has = |bit: u32| o.channel_options & bit != 0;
        let at = |channel: usize, x: f64, y: f64| {
            turb.turbulence(
                channel,
                (x, y),
                freq,
                octaves,
                o.fractal_noise,
                o.stitch,
                tile,
                &o.offsets,
            )
        };
        let byte = |v: f64| to_byte(v, o.fractal_noise);
        let w = self.width as usize;
        for (i, px) in self.pixels.iter_mut().enumerate() {
            let (x, y) = ((i % w) as f64, (i / w) as f64);
            let (r, g, b, a) = if o.gray_scale {
                let v = byte(at(0, x, y));
                let a = if has(channel::ALPHA) { byte(at(1, x, y)) } else { 255 };
                (v, v, v, a)
            } else {
                let mut next = 0;
                let mut c = |bit: u32, absent: u32| {
                    if !has(bit) {
                        return absent;
                    }
                    let v = byte(at(next, x, y));
                    next += 1;
                    v
                };
                (
                    c(channel::RED, 0),
                    c(channel::GREEN, 0),
                    c(channel::BLUE, 0),
                    c(channel::ALPHA, 255),
                )
            };
            let a = if self.transparent { a } else { 255 };
            *px = (a << 24) | (r << 16) | (g << 8) | b;
        }
        self.touch();
    }
}

#[cfg(test)]
mod tests {
    //! Expected values come from the algorithms as published: the Park–Miller paper's
    //! check value, and pixels worked out by a separate transcription of the SVG 1.1
    //! `feTurbulence` C code with Flash's channel order and byte conversion.
    use super::*;

    fn one_row(width: u32, transparent: bool) -> BitmapData {
        BitmapData::new(width, 1, transparent, 0).unwrap()
    }

    #[test]
    fn park_miller_is_the_minimal_standard() {
        let mut r = ParkMiller::for_noise(1);
        assert_eq!([r.next(), r.next(), r.next()], [16807, 282_475_249, 1_622_650_073]);
        // Park & Miller's check: the 10 000th number from seed 1.
        let mut r = ParkMiller::for_noise(1);
        let last = (0..10_000).map(|_| r.next()).last();
        assert_eq!(last, Some(1_043_618_065));
        // Seeds of 0 and below count as 1 − seed; the seed is a Flash int.
        assert_eq!(ParkMiller::for_noise(0).next(), 16807);
        assert_eq!(ParkMiller::for_noise(-4).next(), 5 * 16807);
        assert_eq!(ParkMiller::for_noise(1 << 32 | 1).next(), 16807);
        assert!(ParkMiller::for_noise(i64::from(i32::MIN)).next() > 0);
        // The turbulence setup moves seeds into 1..2³¹ − 2.
        assert_eq!(ParkMiller::for_turbulence(0).0, 1);
        assert_eq!(ParkMiller::for_turbulence(-7).0, 8);
        assert_eq!(ParkMiller::for_turbulence(i64::MAX).0, RAND_M - 1);
    }

    #[test]
    fn noise_draws_flash_numbers_in_channel_order() {
        // 16807 % 256 = 0xA7, 282475249 % 256 = 0xF1, 1622650073 % 256 = 0xD9, …
        let mut b = one_row(2, true);
        b.noise(1, 0, 255, channel::RED | channel::GREEN | channel::BLUE, false);
        assert_eq!(b.pixels(), &[0xFFA7_F1D9, 0xFF2A_82C8]);
        // With alpha, the fourth number of each pixel is its alpha.
        b.noise(1, 0, 255, 15, false);
        assert_eq!(b.pixels(), &[0x2AA7_F1D9, 0xFE82_C8D8]);
        // An opaque bitmap still draws the alpha number but keeps 255.
        let mut o = one_row(2, false);
        o.noise(1, 0, 255, 15, false);
        assert_eq!(o.pixels(), &[0xFFA7_F1D9, 0xFF82_C8D8]);
        // Grey: one number for red, green and blue, then alpha; low + n % (high − low + 1).
        b.noise(-4, 10, 20, 15, true);
        assert_eq!(b.pixels(), &[0x0F10_1010, 0x1012_1212]);
        // Channels not chosen: colour 0, alpha 255; high below low counts as low.
        b.noise(9, 200, 100, channel::GREEN, false);
        assert_eq!(b.pixels(), &[0xFF00_C800, 0xFF00_C800]);
        // The same seed, the same image; seed 0 is seed 1.
        let mut z = one_row(2, true);
        z.noise(0, 0, 255, 7, false);
        assert_eq!(z.pixels(), &[0xFFA7_F1D9, 0xFF2A_82C8]);
    }

    fn perlin8(o: &PerlinOptions, transparent: bool) -> BitmapData {
        let mut b = BitmapData::new(8, 8, transparent, 0).unwrap();
        b.perlin_noise(o);
        b
    }

    #[test]
    fn perlin_noise_is_svg_turbulence() {
        // Lattice points give 0: fractal 0 is (0 + 255 + 0.5) / 2 → 127 on every channel.
        let fractal = PerlinOptions::new(4.0, 4.0, 1).with_seed(1);
        let a = perlin8(&fractal, false);
        let px = |b: &BitmapData, x: usize, y: usize| b.pixels()[y * 8 + x];
        assert_eq!(px(&a, 0, 0), 0xFF7F_7F7F);
        assert_eq!(px(&a, 3, 1), 0xFF90_4D8E);
        assert_eq!(px(&a, 5, 6), 0xFF7A_9A5D);
        assert_eq!(perlin8(&fractal, false), a, "deterministic");
        // Turbulence, three octaves, green and blue only: green takes channel 0.
        let turb = PerlinOptions::new(4.0, 4.0, 3)
            .with_seed(1)
            .with_fractal_noise(false)
            .with_channels(channel::GREEN | channel::BLUE);
        let t = perlin8(&turb, false);
        assert_eq!(px(&t, 3, 1), 0xFF00_2F6D);
        assert_eq!(px(&t, 5, 6), 0xFF00_1938);
        // Stitched grey with alpha, negative seed, uneven bases, two octaves.
        let grey = PerlinOptions::new(3.0, 5.0, 2)
            .with_seed(-7)
            .with_stitch(true)
            .with_gray_scale(true)
            .with_channels(15);
        let g = perlin8(&grey, true);
        assert_eq!(px(&g, 3, 1), 0xA0A0_A0A0);
        assert_eq!(px(&g, 7, 7), 0x666E_6E6E);
        assert!(perlin8(&grey, false).pixels().iter().all(|p| p >> 24 == 0xFF), "opaque");
    }

    #[test]
    fn perlin_offsets_scroll_and_stitching_tiles() {
        // Offsetting the only octave by whole pixels scrolls the image by them.
        let base = PerlinOptions::new(5.0, 7.0, 1).with_seed(3);
        let a = perlin8(&base, false);
        let moved = perlin8(&base.clone().with_offsets(vec![Point::new(2.0, 1.0)]), false);
        for y in 0..7 {
            for x in 0..6 {
                assert_eq!(moved.pixels()[y * 8 + x], a.pixels()[(y + 1) * 8 + x + 2]);
            }
        }
        // Stitched, the lattice wraps at the tile's edge, so the right column runs on
        // into the left one about as smoothly as any two neighbouring columns.
        let mut s = BitmapData::new(64, 64, false, 0).unwrap();
        let opts =
            PerlinOptions::new(16.0, 16.0, 2).with_seed(7).with_stitch(true).with_gray_scale(true);
        s.perlin_noise(&opts);
        let v = |x: usize, y: usize| (s.pixels()[y * 64 + x] & 255) as i32;
        let seam = (0..64).map(|y| (v(63, y) - v(0, y)).abs()).max().unwrap();
        let step = (0..64).map(|y| (v(31, y) - v(32, y)).abs()).max().unwrap();
        assert!(seam <= 24 && step <= 24, "seam {seam}, step {step}");
        // Bad bases leave the bitmap alone; tiny ones and many octaves are finite work.
        let before = s.clone();
        s.perlin_noise(&PerlinOptions { base_x: f64::NAN, ..opts.clone() });
        s.perlin_noise(&PerlinOptions { base_y: 0.0, ..opts.clone() });
        assert_eq!(s, before);
        for (b, stitch) in [(1e-300, false), (1e-300, true), (5e-324, true)] {
            s.perlin_noise(&PerlinOptions { base_x: b, base_y: b, stitch, ..opts.clone() });
        }
        s.perlin_noise(&PerlinOptions { num_octaves: u32::MAX, ..opts });
    }
}
