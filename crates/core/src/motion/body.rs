//! `Body`: the plain record (position, velocity, radius, mass) the book's `Ball` carries.

use crate::geom::Point;

/// A round moving thing: the data the book's `Ball` class holds, without any drawing.
///
/// Games that keep their own structs can embed a `Body` or copy in and out of one; every
/// function that needs less (a position and a velocity) takes `&mut Point`s instead.
///
/// ```
/// use kinetica_core::motion::Body;
/// let b = Body::new(100.0, 50.0, 40.0).with_velocity(3.0, -1.0).with_mass(2.0);
/// assert_eq!(b.momentum().x, 6.0);
/// assert_eq!(b.kinetic_energy(), 0.5 * 2.0 * 10.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Centre position (the registration point of a centred sprite).
    pub pos: Point,
    /// Velocity in pixels per frame (or per second, for time-based motion).
    pub vel: Point,
    /// Radius in pixels; collision tests use it, nothing else does.
    pub radius: f64,
    /// Mass; independent of the radius, as in the book ("pick what looks right").
    pub mass: f64,
}

impl Default for Body {
    fn default() -> Self {
        Body { pos: Point::ZERO, vel: Point::ZERO, radius: 40.0, mass: 1.0 }
    }
}

impl Body {
    /// A body at rest at (x, y) with the given radius and mass 1 (the book's `Ball` default).
    pub const fn new(x: f64, y: f64, radius: f64) -> Self {
        Body { pos: Point::new(x, y), vel: Point::ZERO, radius, mass: 1.0 }
    }

    /// The same body with velocity (vx, vy).
    #[must_use]
    pub const fn with_velocity(mut self, vx: f64, vy: f64) -> Self {
        self.vel = Point::new(vx, vy);
        self
    }

    /// The same body with the given mass.
    #[must_use]
    pub const fn with_mass(mut self, mass: f64) -> Self {
        self.mass = mass;
        self
    }

    /// Moves by one step of velocity: `x += vx; y += vy`.
    pub fn advance(&mut self) {
        self.pos.x += self.vel.x;
        self.pos.y += self.vel.y;
    }

    /// Momentum `m·v`, a vector.
    pub fn momentum(&self) -> Point {
        Point::new(self.mass * self.vel.x, self.mass * self.vel.y)
    }

    /// Kinetic energy `½·m·|v|²`, a scalar.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.mass * (self.vel.x * self.vel.x + self.vel.y * self.vel.y)
    }
}
