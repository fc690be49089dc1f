//! Billiard-ball physics (chapter 11): conservation of momentum in one and two dimensions.
//!
//! In 2-D the book rotates both balls into the frame where the line between their centres is
//! the x axis, exchanges the x velocities with the 1-D formula (the y velocities are
//! untouched), separates the balls, and rotates back. [`Response`] chooses the book's variants
//! and the fix it lacks:
//!
//! - [`Separation::Velocity`] (Billiard3/4): each ball moves by its new rotated x velocity.
//!   Balls that started overlapping can stay overlapped, get "re-collided" next frame, and stick.
//! - [`Separation::Overlap`] (MultiBilliard2): each ball moves out by a share of the overlap
//!   proportional to its speed, so they end up touching when they move apart.
//! - `approach_only` (not in the book): skip pairs whose rotated velocities already separate
//!   them, the usual cure for sticking. Momentum and energy are conserved either way.
//!
//! Every exchange here is elastic: momentum and kinetic energy are both conserved.

use super::rotation::Rotation;
use crate::geom::Point;
use crate::motion::Body;

/// The 1-D elastic collision, full form:
/// `v0' = ((m0 − m1)·v0 + 2·m1·v1) / (m0 + m1)`, `v1' = ((m1 − m0)·v1 + 2·m0·v0) / (m0 + m1)`.
///
/// Both results are computed from the old velocities (the book warns to use temporaries).
/// If `m0 + m1` is zero or not finite the velocities are returned unchanged.
///
/// ```
/// use kinetica_core::collision::billiard::momentum_1d;
/// let (v0, v1) = momentum_1d(2.0, 3.0, 1.0, -1.0);
/// assert!((v0 - 1.0 / 3.0).abs() < 1e-15 && (v1 - 13.0 / 3.0).abs() < 1e-15);
/// ```
pub fn momentum_1d(m0: f64, v0: f64, m1: f64, v1: f64) -> (f64, f64) {
    let sum = m0 + m1;
    if sum == 0.0 || !sum.is_finite() {
        return (v0, v1);
    }
    (((m0 - m1) * v0 + 2.0 * m1 * v1) / sum, ((m1 - m0) * v1 + 2.0 * m0 * v0) / sum)
}

/// The book's shortcut: `v0'` as above, then `v1' = (v0 − v1) + v0'` (relative speed kept).
///
/// One division instead of two; the same results up to rounding. Same zero-mass rule as
/// [`momentum_1d`].
pub fn momentum_1d_shortcut(m0: f64, v0: f64, m1: f64, v1: f64) -> (f64, f64) {
    let sum = m0 + m1;
    if sum == 0.0 || !sum.is_finite() {
        return (v0, v1);
    }
    let total = v0 - v1;
    let v0f = ((m0 - m1) * v0 + 2.0 * m1 * v1) / sum;
    (v0f, total + v0f)
}

/// How the rotated x velocities are exchanged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Exchange {
    /// Conservation of momentum with the masses (the shortcut form).
    #[default]
    Momentum,
    /// Chapter 19's same-mass shortcut: swap the velocities. Conserves momentum and energy
    /// only when the masses are equal (it ignores them).
    Swap,
}

/// How overlapping balls are moved apart after the exchange.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Separation {
    /// Move each ball by its new rotated x velocity (Billiard3/4).
    Velocity,
    /// Move each ball out of the overlap by its share of `|vel0.x| + |vel1.x|`
    /// (MultiBilliard2). When both rotated x velocities are zero the book divides 0 by 0;
    /// here each ball moves out by half the overlap instead.
    #[default]
    Overlap,
}

/// The options of [`collide`]. The default is the book's final form (momentum, overlap
/// separation) plus the approach-only fix.
///
/// ```
/// use kinetica_core::collision::billiard::Response;
/// let book = Response::BOOK;           // MultiBilliard2 exactly
/// let fixed = Response::default();     // … and only pairs that approach
/// assert!(!book.approach_only && fixed.approach_only);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Response {
    /// Velocity exchange rule.
    pub exchange: Exchange,
    /// Separation rule.
    pub separation: Separation,
    /// Only resolve pairs whose rotated velocities bring them closer (`vel0.x > vel1.x`).
    pub approach_only: bool,
    /// Build the rotation from `dx / dist`, `dy / dist` instead of `atan2`, `sin` and `cos`
    /// (as [`Rotation::from_offset`]), and with `approach_only` test the approach as
    /// `(v0 − v1)·d > 0` before rotating anything: the same physics within rounding, several
    /// times cheaper.
    pub trig_free: bool,
}

impl Response {
    /// The book's MultiBilliard2: momentum, overlap separation, every overlapping pair.
    pub const BOOK: Response = Response {
        exchange: Exchange::Momentum,
        separation: Separation::Overlap,
        approach_only: false,
        trig_free: false,
    };
    /// The default (book + approach-only) with the trig-free rotation: the fast choice for
    /// crowds.
    pub const FAST: Response = Response { approach_only: true, trig_free: true, ..Response::BOOK };
    /// Billiard3/4: momentum, velocity separation, every overlapping pair.
    pub const BILLIARD4: Response = Response {
        exchange: Exchange::Momentum,
        separation: Separation::Velocity,
        approach_only: false,
        trig_free: false,
    };
}

impl Default for Response {
    fn default() -> Self {
        Response { approach_only: true, ..Response::BOOK }
    }
}

fn body_ok(b: &Body) -> bool {
    b.pos.is_finite() && b.vel.is_finite() && b.radius.is_finite() && b.mass.is_finite()
}

/// The book's `checkCollision` for two balls: if they overlap, exchange momentum along the
/// line between their centres and separate them. Returns whether it resolved a collision.
///
/// Steps, in the book's order: distance test (the [`circles_hit`](super::hit::circles_hit) expression); `angle = atan2(dy, dx)`;
/// reverse-rotate ball 1's offset and both velocities; exchange the x velocities; separate;
/// rotate back; set ball 1's position from ball 0's *old* position, then ball 0's; rotate the
/// velocities back.
///
/// Bad input is a documented no-op (`false`): any non-finite position, velocity, radius or
/// mass, or masses summing to zero (the exchange would divide by zero). Coincident centres are
/// treated as colliding along +x (`atan2(0, 0) = 0`), so they separate along x.
///
/// ```
/// use kinetica_core::{motion::Body, collision::billiard::{collide, Response}};
/// let mut a = Body::new(100.0, 100.0, 40.0).with_velocity(2.0, 0.0);
/// let mut b = Body::new(160.0, 100.0, 40.0);
/// assert!(collide(&mut a, &mut b, Response::BILLIARD4));
/// assert!(a.vel.x.abs() < 1e-12 && (b.vel.x - 2.0).abs() < 1e-12); // equal masses swap
/// ```
pub fn collide(b0: &mut Body, b1: &mut Body, response: Response) -> bool {
    // The same expression as `circles_hit`, kept inline to reuse `dist`.
    let dx = b1.pos.x - b0.pos.x;
    let dy = b1.pos.y - b0.pos.y;
    let dist = (dx * dx + dy * dy).sqrt();
    let touching = dist < b0.radius + b1.radius;
    if !touching {
        return false;
    }
    let m_sum = b0.mass + b1.mass;
    if !body_ok(b0) || !body_ok(b1) || (response.exchange == Exchange::Momentum && m_sum == 0.0) {
        return false;
    }
    let rot = if response.trig_free {
        if dist > 0.0 {
            // Cheap early out: the rotated relative velocity is (v0 − v1)·d / dist.
            let rel = (b0.vel.x - b1.vel.x) * dx + (b0.vel.y - b1.vel.y) * dy;
            let approaching = rel > 0.0;
            if response.approach_only && !approaching {
                return false;
            }
            // Rotation::from_offset with one division instead of two
            let inv = 1.0 / dist;
            Rotation { sin: dy * inv, cos: dx * inv }
        } else {
            Rotation { sin: 0.0, cos: 1.0 }
        }
    } else {
        Rotation::new(dy.atan2(dx))
    };
    let mut pos0 = Point::ZERO;
    let mut pos1 = rot.reverse(Point::new(dx, dy));
    let mut vel0 = rot.reverse(b0.vel);
    let mut vel1 = rot.reverse(b1.vel);
    let approaching = vel0.x > vel1.x;
    if response.approach_only && !approaching {
        return false;
    }
    match response.exchange {
        Exchange::Momentum => {
            let total = vel0.x - vel1.x;
            vel0.x = ((b0.mass - b1.mass) * vel0.x + 2.0 * b1.mass * vel1.x) / m_sum;
            vel1.x = total + vel0.x;
        }
        Exchange::Swap => std::mem::swap(&mut vel0.x, &mut vel1.x),
    }
    match response.separation {
        Separation::Velocity => {
            pos0.x += vel0.x;
            pos1.x += vel1.x;
        }
        Separation::Overlap => {
            let abs_v = vel0.x.abs() + vel1.x.abs();
            let overlap = (b0.radius + b1.radius) - (pos0.x - pos1.x).abs();
            if abs_v > 0.0 {
                pos0.x += vel0.x / abs_v * overlap;
                pos1.x += vel1.x / abs_v * overlap;
            } else {
                pos0.x -= overlap / 2.0;
                pos1.x += overlap / 2.0;
            }
        }
    }
    let pos0f = rot.forward(pos0);
    let pos1f = rot.forward(pos1);
    b1.pos.x = b0.pos.x + pos1f.x;
    b1.pos.y = b0.pos.y + pos1f.y;
    b0.pos.x += pos0f.x;
    b0.pos.y += pos0f.y;
    b0.vel = rot.forward(vel0);
    b1.vel = rot.forward(vel1);
    true
}

/// The book's pair loop: `for i { for j in i+1.. { collide(i, j) } }`, each pair tested with
/// the positions left by the pairs before it. Returns how many collisions were resolved.
pub fn collide_all(bodies: &mut [Body], response: Response) -> usize {
    let mut n = 0;
    for i in 0..bodies.len() {
        let (head, tail) = bodies.split_at_mut(i + 1);
        let a = &mut head[i];
        for b in tail.iter_mut() {
            n += collide(a, b, response) as usize;
        }
    }
    n
}

/// Resolves the given candidate pairs in order (each re-tested first, so a pair a previous
/// resolution has already separated is skipped). Returns how many were resolved.
///
/// Feed it the pairs from a [`BroadPhase`](super::pairs::BroadPhase): pairs from
/// [`AllPairs`](super::pairs::AllPairs) and [`Grid`](super::pairs::Grid) come in the same
/// sorted order, so the results are identical. Pairs with an index out of range or `i == j`
/// are skipped.
pub fn collide_pairs(bodies: &mut [Body], pairs: &[(usize, usize)], response: Response) -> usize {
    let mut n = 0;
    for &(i, j) in pairs {
        let (i, j) = (i.min(j), i.max(j));
        if i == j || j >= bodies.len() {
            continue;
        }
        let (head, tail) = bodies.split_at_mut(j);
        n += collide(&mut head[i], &mut tail[0], response) as usize;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::trig::distance;
    use proptest::prelude::*;

    fn close(a: f64, b: f64, eps: f64) -> bool {
        (a - b).abs() < eps
    }

    #[test]
    fn one_d_facts() {
        // 5.1: m0=2 v0=3, m1=1 v1=−1 → 1/3, 13/3; both forms give the same f64
        let full = momentum_1d(2.0, 3.0, 1.0, -1.0);
        let short = momentum_1d_shortcut(2.0, 3.0, 1.0, -1.0);
        assert_eq!(full, (0.3333333333333333, 4.333333333333333));
        assert_eq!(full, short);
        assert!(close(2.0 * full.0 + full.1, 5.0, 1e-12));
        let ke = |v0: f64, v1: f64| 0.5 * 2.0 * v0 * v0 + 0.5 * v1 * v1;
        assert!(close(ke(full.0, full.1), 9.5, 1e-12));
        // Billiard1 values: −1/3, 5/3 (the shortcut 2 + (−1/3) is 5/3 bit for bit)
        let f = momentum_1d(2.0, 1.0, 1.0, -1.0);
        assert_eq!(f, (-0.3333333333333333, 1.6666666666666667));
        assert_eq!(momentum_1d_shortcut(2.0, 1.0, 1.0, -1.0).1, 5.0 / 3.0);
        assert_eq!(momentum_1d(1.0, 2.0, 1.0, 0.0), (0.0, 2.0));
        assert_eq!(momentum_1d(1.0, 5.0, 3.0, 0.0), (-2.5, 2.5));
        let f = momentum_1d(5.0, 1.0, 1.0, -4.0);
        assert!(close(f.0, -2.0 / 3.0, 1e-15) && close(f.1, 13.0 / 3.0, 1e-15));
        // 5.11: same mass is a swap; (2, 3) with (4, −1) → (−2, 3)
        assert_eq!(momentum_1d(1.0, 3.0, 1.0, -7.0), (-7.0, 3.0));
        assert_eq!(momentum_1d_shortcut(2.0, 4.0, 3.0, -1.0), (-2.0, 3.0));
        // zero total mass: unchanged
        assert_eq!(momentum_1d(1.0, 3.0, -1.0, 2.0), (3.0, 2.0));
        assert_eq!(momentum_1d_shortcut(0.0, 3.0, 0.0, 2.0), (3.0, 2.0));
    }

    #[test]
    fn billiard1_timeline() {
        // 5.1 Billiard1 in 2-D form on one axis: first hit at frame 93
        let run = |response: Response| {
            let mut b0 = Body::new(50.0, 200.0, 40.0).with_velocity(1.0, 0.0).with_mass(2.0);
            let mut b1 = Body::new(300.0, 200.0, 25.0).with_velocity(-1.0, 0.0).with_mass(1.0);
            let mut hits = Vec::new();
            for frame in 1..=300 {
                b0.advance();
                b1.advance();
                if frame == 93 {
                    assert_eq!((b0.pos.x, b1.pos.x), (143.0, 207.0));
                }
                if collide(&mut b0, &mut b1, response) {
                    hits.push((frame, b0, b1));
                }
            }
            hits
        };
        let hits = run(Response::BILLIARD4);
        assert_eq!(hits.len(), 1);
        let (frame, b0, b1) = hits[0];
        assert_eq!(frame, 93);
        assert!(close(b0.vel.x, -1.0 / 3.0, 1e-15) && close(b1.vel.x, 5.0 / 3.0, 1e-15));
        assert!(close(b0.pos.x, 142.6667, 1e-4) && close(b1.pos.x, 208.6667, 1e-4));
        assert!(close(distance(b0.pos, b1.pos), 66.0, 1e-12));
        // with the overlap fix: exactly touching
        let (_, b0, b1) = run(Response::BOOK)[0];
        assert!(close(b0.pos.x, 142.8333, 1e-4) && close(b1.pos.x, 207.8333, 1e-4));
        assert!(close(distance(b0.pos, b1.pos), 65.0, 1e-12));
    }

    #[test]
    fn two_d_equal_masses() {
        // 5.5 head-on along x
        let mut a = Body::new(100.0, 100.0, 40.0).with_velocity(2.0, 0.0);
        let mut b = Body::new(160.0, 100.0, 40.0);
        assert!(collide(&mut a, &mut b, Response::BILLIARD4));
        assert!(
            close(a.vel.x, 0.0, 1e-12)
                && close(a.pos.x, 100.0, 1e-12)
                && close(a.pos.y, 100.0, 1e-12)
        );
        assert!(
            close(b.vel.x, 2.0, 1e-12)
                && close(b.pos.x, 162.0, 1e-12)
                && close(b.pos.y, 100.0, 1e-12)
        );
        // 5.5 at 45°
        let mut a = Body::new(0.0, 0.0, 25.0).with_velocity(1.0, 1.0);
        let mut b = Body::new(30.0, 30.0, 25.0);
        assert!(collide(&mut a, &mut b, Response::BILLIARD4));
        assert!(
            close(a.vel.x, 0.0, 1e-9) && close(a.vel.y, 0.0, 1e-9) && close(a.pos.x, 0.0, 1e-9)
        );
        assert!(close(b.vel.x, 1.0, 1e-9) && close(b.vel.y, 1.0, 1e-9));
        assert!(close(b.pos.x, 31.0, 1e-9) && close(b.pos.y, 31.0, 1e-9));
        // 5.11: the same-mass swap gives the same result
        let mut c = Body::new(0.0, 0.0, 25.0).with_velocity(1.0, 1.0);
        let mut d = Body::new(30.0, 30.0, 25.0);
        let swap = Response { exchange: Exchange::Swap, ..Response::BILLIARD4 };
        assert!(collide(&mut c, &mut d, swap));
        assert!(close(c.vel.x, a.vel.x, 1e-12) && close(d.pos.x, b.pos.x, 1e-12));
    }

    #[test]
    fn trig_free_matches_within_rounding() {
        let (a0, a1) = overlapping_pair();
        for (trig, fast) in [
            (Response::BOOK, Response { trig_free: true, ..Response::BOOK }),
            (Response::default(), Response::FAST),
        ] {
            let (mut b0, mut b1) = (a0, a1);
            let (mut c0, mut c1) = (a0, a1);
            assert!(collide(&mut b0, &mut b1, trig) && collide(&mut c0, &mut c1, fast));
            for (x, y) in [(b0.pos, c0.pos), (b1.pos, c1.pos), (b0.vel, c0.vel), (b1.vel, c1.vel)] {
                assert!((x - y).length() < 1e-12);
            }
        }
        let mut a = Body::new(50.0, 50.0, 10.0);
        let mut b = Body::new(50.0, 50.0, 10.0);
        assert!(collide(&mut a, &mut b, Response { trig_free: true, ..Response::BOOK }));
        assert!(close(distance(a.pos, b.pos), 20.0, 1e-12)); // coincident: identity rotation, no NaN
    }

    #[test]
    fn two_d_oblique_unequal() {
        // 5.5 oblique: b0 r20 m2 (0,0) v(2,0); b1 r20 m1 (100,10) v(−2,0); move then check
        let run = |response: Response| {
            let mut b0 = Body::new(0.0, 0.0, 20.0).with_velocity(2.0, 0.0).with_mass(2.0);
            let mut b1 = Body::new(100.0, 10.0, 20.0).with_velocity(-2.0, 0.0).with_mass(1.0);
            for frame in 1..=16 {
                b0.advance();
                b1.advance();
                if frame == 15 {
                    assert!(close(distance(b0.pos, b1.pos), 41.23, 0.01));
                }
                let hit = collide(&mut b0, &mut b1, response);
                assert_eq!(hit, frame == 16, "frame {frame}");
            }
            (b0, b1)
        };
        let (b0, b1) = run(Response::BILLIARD4);
        assert!(close(b0.vel.x, -166.0 / 349.0, 1e-9) && close(b0.vel.y, -240.0 / 349.0, 1e-9));
        assert!(close(b1.vel.x, 1030.0 / 349.0, 1e-9) && close(b1.vel.y, 480.0 / 349.0, 1e-9));
        assert!(close(b0.pos.x, 31.3810888252, 1e-9) && close(b0.pos.y, -0.1719197708, 1e-9));
        assert!(close(b1.pos.x, 71.0945558739, 1e-9) && close(b1.pos.y, 10.8595988539, 1e-9));
        assert!(close(distance(b0.pos, b1.pos), 41.2172, 1e-4));
        let p = b0.momentum() + b1.momentum();
        assert!(close(p.x, 2.0, 1e-12) && close(p.y, 0.0, 1e-12));
        assert!(close(b0.kinetic_energy() + b1.kinetic_energy(), 6.0, 1e-12));
        let (f0, f1) = run(Response::BOOK);
        assert!(close(f0.pos.x, 31.5765472691, 1e-9) && close(f0.pos.y, -0.1176257586, 1e-9));
        assert!(close(f1.pos.x, 70.1172636543, 1e-9) && close(f1.pos.y, 10.5881287929, 1e-9));
        assert!(close(distance(f0.pos, f1.pos), 40.0, 1e-9));
        assert!(close(f0.vel.x, b0.vel.x, 1e-12) && close(f1.vel.y, b1.vel.y, 1e-12));
    }

    fn overlapping_pair() -> (Body, Body) {
        (
            Body::new(0.0, 0.0, 30.0).with_velocity(3.0, 1.0).with_mass(2.0),
            Body::new(40.0, 30.0, 30.0).with_velocity(-1.0, 0.5).with_mass(1.0),
        )
    }

    #[test]
    fn overlap_fix_limitation_same_sign_velocities() {
        // 5.5: rotated exchange gives 2/3 and 25/6, both positive
        let (mut b0, mut b1) = overlapping_pair();
        assert!(collide(&mut b0, &mut b1, Response::BILLIARD4));
        assert!(close(b0.pos.x, 0.5333, 1e-4) && close(b0.pos.y, 0.4, 1e-12));
        assert!(close(b0.vel.x, 1.1333, 1e-4) && close(b0.vel.y, -0.4, 1e-12));
        assert!(close(b1.pos.x, 43.3333, 1e-4) && close(b1.pos.y, 32.5, 1e-12));
        assert!(close(b1.vel.x, 2.7333, 1e-4) && close(b1.vel.y, 3.3, 1e-12));
        assert!(close(distance(b0.pos, b1.pos), 53.5, 1e-12));
        let p = b0.momentum() + b1.momentum();
        assert!(close(p.x, 5.0, 1e-12) && close(p.y, 2.5, 1e-12));
        assert!(close(b0.kinetic_energy() + b1.kinetic_energy(), 10.625, 1e-12));
        let (mut b0, mut b1) = overlapping_pair();
        collide(&mut b0, &mut b1, Response::BOOK);
        assert!(close(distance(b0.pos, b1.pos), 50.0 + 210.0 / 29.0, 1e-9));
    }

    #[test]
    fn sticking_and_its_fixes() {
        // 5.5 Sticking reproduction: move, then check, for 12 frames
        let run = |response: Response| {
            let (mut b0, mut b1) = overlapping_pair();
            let mut frames = Vec::new();
            for frame in 1..=12 {
                b0.advance();
                b1.advance();
                if collide(&mut b0, &mut b1, response) {
                    frames.push(frame);
                }
            }
            (frames, distance(b0.pos, b1.pos))
        };
        let (stuck, d) = run(Response::BILLIARD4);
        assert_eq!(stuck, (1..=12).collect::<Vec<_>>());
        assert!(close(d, 49.47, 0.01));
        let (book_fix, d) = run(Response::BOOK);
        assert_eq!(book_fix, vec![1, 2, 3]);
        assert!(close(d, 91.60, 0.01));
        // approach-only: resolved once, then they separate on their own
        let (approach, d) = run(Response { approach_only: true, ..Response::BILLIARD4 });
        assert_eq!(approach, vec![1]);
        assert!(d > 60.0);
    }

    #[test]
    fn bad_input_is_a_no_op() {
        let base = Body::new(0.0, 0.0, 10.0).with_velocity(1.0, 0.0);
        let other = Body::new(5.0, 0.0, 10.0);
        for bad in [
            Body { mass: f64::NAN, ..other },
            Body { vel: Point::new(f64::INFINITY, 0.0), ..other },
            Body { pos: Point::new(f64::NAN, 0.0), ..other },
            Body { radius: f64::INFINITY, ..other },
        ] {
            let (mut a, mut b) = (base, bad);
            assert!(!collide(&mut a, &mut b, Response::BOOK));
            assert_eq!(a, base);
        }
        // masses summing to zero
        let (mut a, mut b) = (base, Body { mass: -1.0, ..other });
        assert!(!collide(&mut a, &mut b, Response::BOOK));
        // zero mass on one side is fine: it bounces off the other
        let (mut a, mut b) = (base, Body { mass: 0.0, ..other });
        assert!(collide(&mut a, &mut b, Response::BOOK));
        assert!(a.vel.is_finite() && b.vel.is_finite() && a.pos.is_finite());
    }

    #[test]
    fn coincident_balls_separate_without_nan() {
        for response in [Response::BOOK, Response::default(), Response::BILLIARD4] {
            let mut a = Body::new(50.0, 50.0, 10.0);
            let mut b = Body::new(50.0, 50.0, 10.0);
            let hit = collide(&mut a, &mut b, response);
            assert!(
                a.pos.is_finite() && b.pos.is_finite() && a.vel.is_finite() && b.vel.is_finite()
            );
            if response == Response::BOOK {
                assert!(hit);
                assert!(close(distance(a.pos, b.pos), 20.0, 1e-12)); // half the overlap each
            }
        }
    }

    #[test]
    fn pair_loops() {
        let mut bodies = vec![
            Body::new(0.0, 0.0, 10.0).with_velocity(1.0, 0.0),
            Body::new(15.0, 0.0, 10.0),
            Body::new(500.0, 0.0, 10.0),
        ];
        let mut copy = bodies.clone();
        assert_eq!(collide_all(&mut bodies, Response::BOOK), 1);
        assert_eq!(collide_pairs(&mut copy, &[(1, 0), (2, 2), (0, 9)], Response::BOOK), 1);
        assert_eq!(bodies, copy);
    }

    fn arb_body() -> impl Strategy<Value = Body> {
        (
            -100.0..100.0f64,
            -100.0..100.0f64,
            -10.0..10.0f64,
            -10.0..10.0f64,
            1.0..50.0f64,
            0.1..20.0f64,
        )
            .prop_map(|(x, y, vx, vy, r, m)| Body::new(x, y, r).with_velocity(vx, vy).with_mass(m))
    }

    fn responses() -> [Response; 7] {
        let swap = |r: Response| Response { exchange: Exchange::Swap, ..r };
        [
            Response::BOOK,
            Response::BILLIARD4,
            Response::default(),
            swap(Response::BOOK),
            swap(Response::BILLIARD4),
            swap(Response::default()),
            Response::FAST,
        ]
    }

    proptest! {
        #[test]
        fn momentum_and_energy_are_conserved(a in arb_body(), b in arb_body(), same_mass in any::<bool>()) {
            let b = if same_mass { Body { mass: a.mass, ..b } } else { b };
            for response in responses() {
                if response.exchange == Exchange::Swap && a.mass != b.mass {
                    continue;
                }
                let (mut x, mut y) = (a, b);
                let p0 = a.momentum() + b.momentum();
                let e0 = a.kinetic_energy() + b.kinetic_energy();
                collide(&mut x, &mut y, response);
                let p1 = x.momentum() + y.momentum();
                let e1 = x.kinetic_energy() + y.kinetic_energy();
                let scale = 1.0 + a.mass * a.vel.length() + b.mass * b.vel.length();
                prop_assert!((p1.x - p0.x).abs() < 1e-9 * scale && (p1.y - p0.y).abs() < 1e-9 * scale);
                prop_assert!((e1 - e0).abs() < 1e-9 * (1.0 + e0));
            }
        }

        #[test]
        fn one_d_forms_agree_and_conserve(m0 in 0.1..100.0f64, v0 in -50.0..50.0f64, m1 in 0.1..100.0f64, v1 in -50.0..50.0f64) {
            let (a, b) = momentum_1d(m0, v0, m1, v1);
            let (c, d) = momentum_1d_shortcut(m0, v0, m1, v1);
            prop_assert!((a - c).abs() < 1e-9 && (b - d).abs() < 1e-9);
            let p = m0 * v0 + m1 * v1;
            prop_assert!((m0 * a + m1 * b - p).abs() < 1e-9 * (1.0 + p.abs()));
            let e = m0 * v0 * v0 + m1 * v1 * v1;
            prop_assert!((m0 * a * a + m1 * b * b - e).abs() < 1e-9 * (1.0 + e));
        }

        #[test]
        fn overlap_fix_separates_approaching_pairs(a in arb_body(), b in arb_body()) {
            // Wherever the rotated velocities point apart after the exchange, the book's fix leaves them touching.
            let (mut x, mut y) = (a, b);
            let d0 = distance(a.pos, b.pos);
            if collide(&mut x, &mut y, Response::default()) && d0 > 1e-6 {
                let rot = Rotation::new((b.pos.y - a.pos.y).atan2(b.pos.x - a.pos.x));
                let (u0, u1) = (rot.reverse(x.vel).x, rot.reverse(y.vel).x);
                if u0 <= 0.0 && u1 >= 0.0 {
                    prop_assert!((distance(x.pos, y.pos) - (a.radius + b.radius)).abs() < 1e-6);
                }
            }
        }
    }
}
