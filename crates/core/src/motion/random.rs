//! Randomness (chapter 19): Brownian motion and the book's random distributions.
//!
//! Every function takes the random source as `&mut impl FnMut() -> f64` returning uniform
//! numbers in `[0, 1)`, like `Math.random()`, so a stage's seeded RNG (or a test's fixed
//! sequence) drives it and runs are reproducible. The calls happen in the book's order.

use crate::geom::Point;
use std::f64::consts::PI;

/// One frame of Brownian motion: a random kick in `[−0.1, 0.1)` per axis, move, then friction.
///
/// The friction (0.95 in the book) is what keeps the velocity from random-walking ever
/// higher. Wrap or bounce at the edges separately.
///
/// ```
/// use kinetica_core::{geom::Point, motion::random::brownian};
/// let (mut p, mut v) = (Point::ZERO, Point::ZERO);
/// let mut rng = || 1.0; // the largest kick
/// brownian(&mut p, &mut v, 0.95, &mut rng);
/// assert!((p.x - 0.1).abs() < 1e-15 && (v.x - 0.095).abs() < 1e-15);
/// ```
pub fn brownian(pos: &mut Point, vel: &mut Point, friction: f64, random: &mut impl FnMut() -> f64) {
    vel.x += random() * 0.2 - 0.1;
    vel.y += random() * 0.2 - 0.1;
    pos.x += vel.x;
    pos.y += vel.y;
    vel.x *= friction;
    vel.y *= friction;
}

/// A point uniformly in the square `center ± half_size` (x drawn first, then y).
pub fn in_square(center: Point, half_size: f64, random: &mut impl FnMut() -> f64) -> Point {
    let x = center.x + random() * half_size * 2.0 - half_size;
    let y = center.y + random() * half_size * 2.0 - half_size;
    Point::new(x, y)
}

/// A point in a circle with a uniformly random **radius** (radius drawn first, then angle).
///
/// This clumps toward the centre: half the points fall within half the radius. Use
/// [`in_circle_uniform`] for an even spread.
pub fn in_circle(center: Point, max_radius: f64, random: &mut impl FnMut() -> f64) -> Point {
    let radius = random() * max_radius;
    let angle = random() * (PI * 2.0);
    Point::new(center.x + angle.cos() * radius, center.y + angle.sin() * radius)
}

/// A point spread evenly over the circle's area: the radius is `sqrt(random) · max_radius`.
///
/// ```
/// use kinetica_core::{geom::Point, motion::random::in_circle_uniform};
/// let mut seq = [0.25, 0.0].into_iter();
/// let p = in_circle_uniform(Point::ZERO, 50.0, &mut || seq.next().unwrap());
/// assert_eq!(p, Point::new(25.0, 0.0)); // sqrt(0.25)·50 at angle 0
/// ```
pub fn in_circle_uniform(
    center: Point,
    max_radius: f64,
    random: &mut impl FnMut() -> f64,
) -> Point {
    let radius = random().sqrt() * max_radius;
    let angle = random() * (PI * 2.0);
    Point::new(center.x + angle.cos() * radius, center.y + angle.sin() * radius)
}

/// A number in `[0, range)` biased toward the middle: the mean of `iterations` uniform draws
/// (2 in Random5, 6 in Random6/7). More iterations narrow the bell and cost more draws.
///
/// `iterations = 0` returns `range / 2`, the limit of the bell, rather than 0/0.
pub fn biased(range: f64, iterations: u32, random: &mut impl FnMut() -> f64) -> f64 {
    if iterations == 0 {
        return range / 2.0;
    }
    let mut sum = 0.0;
    for _ in 0..iterations {
        sum += random() * range;
    }
    sum / iterations as f64
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::motion::bounds::Bounds;

    /// A small deterministic source of uniforms in [0, 1) (xorshift64*), for tests only.
    pub(crate) fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed.max(1);
        move || {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn stats(xs: &[f64]) -> (f64, f64) {
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        (mean, var.sqrt())
    }

    #[test]
    fn brownian_kicks_and_stationary_spread() {
        // 5.11 Brownian: kicks in [−0.1, 0.1); per-frame displacement std ≈ 0.1849, velocity std ≈ 0.1757
        let mut r = rng(7);
        let stage = Bounds::stage(550.0, 400.0);
        let mut disp = Vec::new();
        let mut vels = Vec::new();
        for dot in 0..50 {
            let (mut p, mut v) = (Point::new(10.0 * dot as f64, 200.0), Point::ZERO);
            for frame in 0..2000 {
                let before = p;
                let v_before = v;
                brownian(&mut p, &mut v, 0.95, &mut r);
                let kick = (v.x / 0.95) - v_before.x;
                assert!((-0.1 - 1e-12..0.1 + 1e-12).contains(&kick));
                if frame > 200 {
                    disp.push(p.x - before.x);
                    vels.push(v.x);
                }
                stage.wrap(&mut p, Point::ZERO);
            }
        }
        let (_, sd) = stats(&disp);
        assert!((sd - 0.1849).abs() < 0.1849 * 0.1, "{sd}");
        let (_, sv) = stats(&vels);
        assert!((sv - 0.1757).abs() < 0.1757 * 0.1, "{sv}");
    }

    #[test]
    fn square_and_circle_distributions() {
        let mut r = rng(11);
        let c = Point::new(275.0, 200.0);
        let n = 20_000;
        for _ in 0..n {
            let p = in_square(c, 100.0, &mut r); // Random1
            assert!((p.x - c.x).abs() <= 100.0 && (p.y - c.y).abs() <= 100.0);
        }
        // Random3: fraction with r < 25 ≈ 0.5; Random4: ≈ 0.25
        let near = |f: &mut dyn FnMut() -> Point| {
            (0..n).filter(|_| (f() - c).length() < 25.0).count() as f64 / n as f64
        };
        let f3 = near(&mut || in_circle(c, 50.0, &mut r));
        let f4 = near(&mut || in_circle_uniform(c, 50.0, &mut r));
        assert!((f3 - 0.5).abs() < 0.02, "{f3}");
        assert!((f4 - 0.25).abs() < 0.02, "{f4}");
    }

    #[test]
    fn biased_distribution_narrows_with_iterations() {
        // 5.11 Random5 std ≈ 0.2041·W, Random6/7 ≈ 0.1179·W, single uniform 0.2887·W
        let mut r = rng(3);
        let w = 550.0;
        for (iters, expect) in [(1, 0.2887), (2, 0.2041), (6, 0.1179)] {
            let xs: Vec<f64> = (0..20_000).map(|_| biased(w, iters, &mut r)).collect();
            assert!(xs.iter().all(|&x| (0.0..w).contains(&x)));
            let (mean, sd) = stats(&xs);
            assert!((mean - w / 2.0).abs() < w * 0.01);
            assert!((sd / w - expect).abs() < expect * 0.05, "{iters}: {}", sd / w);
        }
        assert_eq!(biased(w, 0, &mut r), w / 2.0);
    }
}
