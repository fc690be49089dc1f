//! A small seeded PRNG (PCG32, O'Neill's XSH-RR variant) standing in for `Math.random()`.

/// PCG32: 64-bit state, 32-bit output. Deterministic across platforms, so the same seed and
/// input script always give the same run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pcg32 {
    state: u64,
    inc: u64,
}

const MULTIPLIER: u64 = 6364136223846793005;

impl Pcg32 {
    /// A generator seeded with `seed` on the default stream.
    pub fn new(seed: u64) -> Self {
        Pcg32::with_stream(seed, 0xda3e_39cb_94b9_5bdb)
    }

    /// A generator on a chosen stream (any value; it is made odd internally).
    pub fn with_stream(seed: u64, stream: u64) -> Self {
        let mut rng = Pcg32 { state: 0, inc: (stream << 1) | 1 };
        rng.next_u32();
        rng.state = rng.state.wrapping_add(seed);
        rng.next_u32();
        rng
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// A uniform number in [0, 1) with 53 random bits, like `Math.random()`.
    pub fn next_f64(&mut self) -> f64 {
        let hi = u64::from(self.next_u32());
        let lo = u64::from(self.next_u32());
        let bits = ((hi << 32) | lo) >> 11;
        bits as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_sequence() {
        // O'Neill's pcg32-demo: seed 42, stream 54 starts 0xa15c02b7, 0x7b47f409, 0xba1d3330.
        let mut r = Pcg32::with_stream(42, 54);
        assert_eq!(
            [r.next_u32(), r.next_u32(), r.next_u32()],
            [0xa15c02b7, 0x7b47f409, 0xba1d3330]
        );
    }

    #[test]
    fn unit_interval_and_determinism() {
        let mut a = Pcg32::new(7);
        let mut b = Pcg32::new(7);
        let mut sum = 0.0;
        for _ in 0..10_000 {
            let v = a.next_f64();
            assert!((0.0..1.0).contains(&v));
            assert_eq!(v, b.next_f64());
            sum += v;
        }
        let mean = sum / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02, "mean {mean}");
        assert_ne!(Pcg32::new(1).next_u32(), Pcg32::new(2).next_u32());
    }
}
