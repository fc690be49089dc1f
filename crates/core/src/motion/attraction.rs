//! Attraction (chapter 12): gravity between particles, orbits, and the node garden's springs.
//!
//! The book's gravity is Newton's with G = 1: `force = m_a·m_b / d²`, applied to both bodies
//! in opposite directions (so momentum is conserved), velocities only. The book's demos move
//! everything first and then run the pair forces; [`gravitate_all`] is the pair loop.

use super::Body;
use super::bounds::Bounds;
use crate::geom::Point;

/// Gravity between two bodies (the book's `gravitate`): each velocity changes by
/// `force / own mass` toward the other, `force = m_a·m_b / d²`.
///
/// Returns whether anything changed. Bad input is a documented no-op (`false`):
/// coincident centres (`d = 0`, where the force is infinite), non-finite positions or
/// masses. A zero mass makes that body a test particle: it is pulled by the other
/// (`Δv = m_other·d̂ / d²`) and pulls nothing, instead of the book's 0/0. Negative masses
/// repel, as the book suggests trying.
///
/// ```
/// use kinetica_core::motion::{Body, attraction::gravitate};
/// let mut a = Body::new(0.0, 0.0, 1.0).with_mass(2.0);
/// let mut b = Body::new(30.0, 40.0, 1.0).with_mass(5.0);
/// gravitate(&mut a, &mut b); // force 10/2500 = 0.004
/// assert!((a.vel.x - 0.0012).abs() < 1e-15 && (b.vel.y + 0.00064).abs() < 1e-15);
/// ```
pub fn gravitate(a: &mut Body, b: &mut Body) -> bool {
    let dx = b.pos.x - a.pos.x;
    let dy = b.pos.y - a.pos.y;
    let dist_sq = dx * dx + dy * dy;
    if !(dist_sq > 0.0 && dist_sq.is_finite() && a.mass.is_finite() && b.mass.is_finite()) {
        return false;
    }
    let dist = dist_sq.sqrt();
    if a.mass != 0.0 && b.mass != 0.0 {
        let force = a.mass * b.mass / dist_sq;
        let ax = force * dx / dist;
        let ay = force * dy / dist;
        a.vel.x += ax / a.mass;
        a.vel.y += ay / a.mass;
        b.vel.x -= ax / b.mass;
        b.vel.y -= ay / b.mass;
    } else {
        let k = 1.0 / (dist_sq * dist);
        a.vel.x += b.mass * dx * k;
        a.vel.y += b.mass * dy * k;
        b.vel.x -= a.mass * dx * k;
        b.vel.y -= a.mass * dy * k;
    }
    true
}

/// Mutual gravity for every pair, in the book's `j = i + 1` order. Returns the pairs applied.
///
/// Only velocities change, and each force depends only on positions, so the result does not
/// depend on the order apart from floating-point summation.
pub fn gravitate_all(bodies: &mut [Body]) -> usize {
    let mut n = 0;
    for i in 0..bodies.len() {
        let (head, tail) = bodies.split_at_mut(i + 1);
        let a = &mut head[i];
        for b in tail.iter_mut() {
            n += gravitate(a, b) as usize;
        }
    }
    n
}

/// The node garden's spring: nodes closer than `min_dist` pull on each other with
/// `a = d·spring` (no rest length, so nodes clump "like flies").
///
/// ```
/// use kinetica_core::motion::{Body, attraction::NodeSpring};
/// let s = NodeSpring { min_dist: 100.0, spring: 0.001, use_mass: false };
/// let (mut a, mut b) = (Body::new(100.0, 100.0, 3.0), Body::new(150.0, 100.0, 3.0));
/// let alpha = s.interact(&mut a, &mut b);
/// assert_eq!(alpha, Some(0.5)); // line alpha fades with distance
/// assert!((a.vel.x - 0.05).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeSpring {
    /// The interaction range: farther pairs ignore each other (the book's `minDist`).
    pub min_dist: f64,
    /// Acceleration per pixel of distance (0.001 in NodeGarden, 0.0025 in NodesMass).
    pub spring: f64,
    /// Divide each acceleration by the node's mass (NodesMass).
    pub use_mass: bool,
}

impl Default for NodeSpring {
    /// NodeGarden's constants: range 100, spring 0.001, no mass.
    fn default() -> Self {
        NodeSpring { min_dist: 100.0, spring: 0.001, use_mass: false }
    }
}

impl NodeSpring {
    /// Springs one pair together if in range; returns the connecting line's alpha,
    /// `1 − dist / min_dist`, or `None` when out of range (no force, no line).
    ///
    /// With `use_mass`, a pair where either mass is zero or not finite is skipped (`None`).
    pub fn interact(&self, a: &mut Body, b: &mut Body) -> Option<f64> {
        let dx = b.pos.x - a.pos.x;
        let dy = b.pos.y - a.pos.y;
        let dist = (dx * dx + dy * dy).sqrt();
        let in_range = dist < self.min_dist; // false for NaN too
        if !in_range {
            return None;
        }
        let ax = dx * self.spring;
        let ay = dy * self.spring;
        if self.use_mass {
            let ok = |m: f64| m != 0.0 && m.is_finite();
            if !ok(a.mass) || !ok(b.mass) {
                return None;
            }
            a.vel.x += ax / a.mass;
            a.vel.y += ay / a.mass;
            b.vel.x -= ax / b.mass;
            b.vel.y -= ay / b.mass;
        } else {
            a.vel.x += ax;
            a.vel.y += ay;
            b.vel.x -= ax;
            b.vel.y -= ay;
        }
        Some(1.0 - dist / self.min_dist)
    }

    /// One node-garden frame in the book's order: every node moves and wraps (centre-based)
    /// in `bounds`, then every pair springs. The lines to draw, `(i, j, alpha)`, replace the
    /// contents of `lines` (reuse it between frames to avoid allocating).
    pub fn step_garden(
        &self,
        nodes: &mut [Body],
        bounds: &Bounds,
        lines: &mut Vec<(usize, usize, f64)>,
    ) {
        lines.clear();
        for n in nodes.iter_mut() {
            n.advance();
            bounds.wrap(&mut n.pos, Point::ZERO);
        }
        for i in 0..nodes.len() {
            let (head, tail) = nodes.split_at_mut(i + 1);
            for (k, b) in tail.iter_mut().enumerate() {
                if let Some(alpha) = self.interact(&mut head[i], b) {
                    lines.push((i, i + 1 + k, alpha));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::trig::distance;

    #[test]
    fn gravity_facts() {
        // 5.9: two m1 particles 100 apart → force 1e-4
        let mut a = Body::new(0.0, 0.0, 1.0);
        let mut b = Body::new(100.0, 0.0, 1.0);
        assert!(gravitate(&mut a, &mut b));
        assert!((a.vel.x - 1e-4).abs() < 1e-18 && (b.vel.x + 1e-4).abs() < 1e-18);
        // 5.9: m 2 at (0,0), m 5 at (30,40)
        let mut a = Body::new(0.0, 0.0, 1.0).with_mass(2.0);
        let mut b = Body::new(30.0, 40.0, 1.0).with_mass(5.0);
        gravitate(&mut a, &mut b);
        assert!((a.vel.x - 0.0012).abs() < 1e-15 && (a.vel.y - 0.0016).abs() < 1e-15);
        assert!((b.vel.x + 0.00048).abs() < 1e-15 && (b.vel.y + 0.00064).abs() < 1e-15);
        // 5.12: masses 1 and 1 at distance 10 → A.vx += 0.01
        let mut a = Body::new(0.0, 0.0, 1.0);
        let mut b = Body::new(10.0, 0.0, 1.0);
        gravitate(&mut a, &mut b);
        assert!((a.vel.x - 0.01).abs() < 1e-15);
        // negative masses repel
        let mut a = Body::new(0.0, 0.0, 1.0).with_mass(-1.0);
        let mut b = Body::new(10.0, 0.0, 1.0).with_mass(-1.0);
        gravitate(&mut a, &mut b);
        assert!(a.vel.x < 0.0 && b.vel.x > 0.0);
    }

    #[test]
    fn gravity_bad_input_is_a_no_op() {
        let mut a = Body::new(5.0, 5.0, 1.0);
        let mut b = Body::new(5.0, 5.0, 1.0);
        assert!(!gravitate(&mut a, &mut b)); // coincident
        assert_eq!((a.vel, b.vel), (Point::ZERO, Point::ZERO));
        let mut c = Body::new(f64::NAN, 0.0, 1.0);
        assert!(!gravitate(&mut a, &mut c));
        let mut d = Body::new(0.0, 0.0, 1.0).with_mass(f64::INFINITY);
        assert!(!gravitate(&mut a, &mut d));
        assert!(a.vel.is_finite());
        // zero mass: a test particle, pulled but not pulling
        let mut probe = Body::new(0.0, 0.0, 1.0).with_mass(0.0);
        let mut sun = Body::new(10.0, 0.0, 1.0).with_mass(100.0);
        assert!(gravitate(&mut probe, &mut sun));
        assert!((probe.vel.x - 1.0).abs() < 1e-12);
        assert_eq!(sun.vel, Point::ZERO);
    }

    #[test]
    fn orbit_stays_in_range() {
        // 5.9 Orbit: sun m 10000 at (275, 200), planet m 1 at (475, 200) with vy 7; move, then gravity
        let mut bodies = [
            Body::new(275.0, 200.0, 100.0).with_mass(10000.0),
            Body::new(475.0, 200.0, 10.0).with_velocity(0.0, 7.0),
        ];
        let step = |bodies: &mut [Body; 2]| {
            for b in bodies.iter_mut() {
                b.advance();
            }
            gravitate_all(bodies);
        };
        step(&mut bodies);
        assert!((bodies[1].vel.x + 0.2495413274).abs() < 1e-9);
        assert!((bodies[1].vel.y - 6.9912660535).abs() < 1e-9);
        assert!(
            (bodies[0].vel.x - 2.4954e-5).abs() < 1e-9
                && (bodies[0].vel.y - 8.7339e-7).abs() < 1e-10
        );
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        let mut angle_prev = 0.0f64;
        let mut turned = 0.0;
        let mut revolution = None;
        for frame in 2..=2000 {
            step(&mut bodies);
            let d = distance(bodies[0].pos, bodies[1].pos);
            lo = lo.min(d);
            hi = hi.max(d);
            let rel = bodies[1].pos - bodies[0].pos;
            let a = rel.y.atan2(rel.x);
            let mut da = a - angle_prev;
            if da < -std::f64::consts::PI {
                da += 2.0 * std::f64::consts::PI;
            }
            turned += da;
            angle_prev = a;
            if turned >= 2.0 * std::f64::consts::PI && revolution.is_none() {
                revolution = Some(frame);
            }
            let p = bodies[0].momentum() + bodies[1].momentum();
            assert!(p.x.abs() < 1e-12 && (p.y - 7.0).abs() < 1e-12);
        }
        assert!((lo - 191.00).abs() < 0.005 && (hi - 201.36).abs() < 0.005, "{lo} {hi}");
        assert_eq!(revolution, Some(173));
        assert!(
            (bodies[0].pos.x - 275.037).abs() < 1e-3 && (bodies[0].pos.y - 201.409).abs() < 1e-3
        );
    }

    #[test]
    fn node_garden_springs() {
        // 5.8 NodeGarden
        let s = NodeSpring { min_dist: 100.0, spring: 0.001, use_mass: false };
        let (mut a, mut b) = (Body::new(100.0, 100.0, 3.0), Body::new(150.0, 100.0, 3.0));
        assert_eq!(s.interact(&mut a, &mut b), Some(0.5));
        assert!((a.vel.x - 0.05).abs() < 1e-15 && (b.vel.x + 0.05).abs() < 1e-15);
        let (mut a, mut b) = (Body::new(100.0, 100.0, 3.0), Body::new(200.0, 100.0, 3.0));
        assert_eq!(s.interact(&mut a, &mut b), None);
        assert_eq!(a.vel, Point::ZERO);
        // 5.8 NodesMass: masses 2 and 4, spring 0.0025
        let s = NodeSpring { min_dist: 100.0, spring: 0.0025, use_mass: true };
        let mut a = Body::new(100.0, 100.0, 3.0).with_mass(2.0);
        let mut b = Body::new(150.0, 100.0, 3.0).with_mass(4.0);
        s.interact(&mut a, &mut b);
        assert!((a.vel.x - 0.0625).abs() < 1e-15 && (b.vel.x + 0.03125).abs() < 1e-15);
        let mut z = Body::new(120.0, 100.0, 3.0).with_mass(0.0);
        assert_eq!(s.interact(&mut a, &mut z), None);
    }

    #[test]
    fn garden_step_moves_wraps_then_springs() {
        let s = NodeSpring { min_dist: 100.0, spring: 0.001, use_mass: false };
        let mut nodes =
            [Body::new(549.5, 100.0, 3.0).with_velocity(1.0, 0.0), Body::new(40.0, 100.0, 3.0)];
        let mut lines = Vec::new();
        s.step_garden(&mut nodes, &Bounds::stage(550.0, 400.0), &mut lines);
        assert_eq!(nodes[0].pos.x, 0.0); // wrapped before the pair forces
        assert_eq!(lines.len(), 1);
        assert_eq!((lines[0].0, lines[0].1), (0, 1));
        assert!((lines[0].2 - 0.6).abs() < 1e-12);
        let p = nodes[0].momentum() + nodes[1].momentum();
        assert!((p.x - 1.0).abs() < 1e-15);
    }
}
