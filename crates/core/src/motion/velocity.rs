//! Velocity and acceleration (chapter 5): vectors from an angle, steering, thrust, gravity.
//!
//! One call is one frame of the book's semi-implicit Euler step: forces change the velocity
//! first, then the velocity moves the position (`vx += ax; x += vx`).

use super::trig::{angle_to, deg_to_rad, normalize_degrees};
use crate::geom::Point;

/// The components of a vector of length `magnitude` at `angle` radians:
/// `(cos(angle)·magnitude, sin(angle)·magnitude)`.
///
/// Works for a velocity (speed) or an acceleration (force). The angle is in **radians**;
/// passing degrees is the book's VelocityAngle slip (45 rad points at 58.31°).
///
/// ```
/// use kinetica_core::motion::velocity::vector;
/// let v = vector(std::f64::consts::FRAC_PI_4, 3.0);
/// assert!((v.x - 2.1213203).abs() < 1e-7 && (v.y - 2.1213203).abs() < 1e-7);
/// ```
pub fn vector(angle: f64, magnitude: f64) -> Point {
    Point::new(angle.cos() * magnitude, angle.sin() * magnitude)
}

/// One frame of accelerated motion: `v += a`, then `pos += v`.
///
/// Several forces (thrust, gravity, wind) are summed into `accel` by the caller; adding them to
/// the velocity one by one in that order gives the same result up to rounding.
///
/// ```
/// use kinetica_core::{geom::Point, motion::velocity::accelerate};
/// let (mut pos, mut vel) = (Point::new(50.0, 100.0), Point::ZERO);
/// accelerate(&mut pos, &mut vel, Point::new(0.2, 0.0));
/// assert_eq!((pos.x, vel.x), (50.2, 0.2));
/// ```
pub fn accelerate(pos: &mut Point, vel: &mut Point, accel: Point) {
    vel.x += accel.x;
    vel.y += accel.y;
    pos.x += vel.x;
    pos.y += vel.y;
}

/// One frame of FollowMouse: move `speed` pixels straight toward `target`.
///
/// Returns the heading in radians (for the arrow's rotation). Within `speed` of the target it
/// overshoots and jitters, as the book's version does; at the target the heading is 0.
///
/// ```
/// use kinetica_core::{geom::Point, motion::velocity::follow};
/// let mut pos = Point::ZERO;
/// follow(&mut pos, Point::new(300.0, 400.0), 5.0);
/// assert!((pos.x - 3.0).abs() < 1e-12 && (pos.y - 4.0).abs() < 1e-12);
/// ```
pub fn follow(pos: &mut Point, target: Point, speed: f64) -> f64 {
    let angle = angle_to(*pos, target);
    let v = vector(angle, speed);
    pos.x += v.x;
    pos.y += v.y;
    angle
}

/// One frame of FollowMouse2: accelerate by `force` toward `target`, then move.
///
/// Returns the heading in radians. Without friction this orbits and overshoots for ever.
pub fn accelerate_toward(pos: &mut Point, vel: &mut Point, target: Point, force: f64) -> f64 {
    let angle = angle_to(*pos, target);
    accelerate(pos, vel, vector(angle, force));
    angle
}

/// The book's spaceship: turns by `vr` degrees a frame, thrusts along its nose, drifts.
///
/// Set `vr` and `thrust` from the keys (the book: LEFT `-TURN_SPEED`, RIGHT `+TURN_SPEED`,
/// UP `THRUST`, any key-up clears both), then call [`Ship::step`] once a frame. Keep
/// `friction` at 1 for ShipSim, 0.97 for ShipSimFriction. Edges are the caller's choice of
/// [`Bounds`](super::bounds::Bounds) policy (the book wraps).
///
/// ```
/// use kinetica_core::{geom::Point, motion::velocity::Ship};
/// let mut ship = Ship::new(Point::new(275.0, 200.0));
/// ship.thrust = Ship::THRUST;
/// for _ in 0..10 { ship.step(); }
/// assert!((ship.vel.x - 2.0).abs() < 1e-12 && (ship.pos.x - 286.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ship {
    /// Position.
    pub pos: Point,
    /// Velocity in pixels per frame.
    pub vel: Point,
    /// Heading in degrees, clockwise from +x, kept in (−180, 180] as Flash reads it back.
    pub rotation: f64,
    /// Turn rate in degrees per frame.
    pub vr: f64,
    /// Thrust along the heading, in pixels per frame².
    pub thrust: f64,
    /// Velocity multiplier applied every frame after thrust (1 = none).
    pub friction: f64,
}

impl Default for Ship {
    /// A ship at rest at (0, 0), heading right, with no friction.
    fn default() -> Self {
        Ship::new(Point::ZERO)
    }
}

impl Ship {
    /// The book's turn rate for LEFT/RIGHT, degrees per frame.
    pub const TURN_SPEED: f64 = 5.0;
    /// The book's thrust while UP is held.
    pub const THRUST: f64 = 0.2;

    /// A ship at rest at `pos`, heading right, with no friction.
    pub const fn new(pos: Point) -> Self {
        Ship { pos, vel: Point::ZERO, rotation: 0.0, vr: 0.0, thrust: 0.0, friction: 1.0 }
    }

    /// One frame, in the book's order: turn, thrust along the new heading, friction, move.
    pub fn step(&mut self) {
        self.rotation = normalize_degrees(self.rotation + self.vr);
        let a = vector(deg_to_rad(self.rotation), self.thrust);
        self.vel.x += a.x;
        self.vel.y += a.y;
        self.vel.x *= self.friction;
        self.vel.y *= self.friction;
        self.pos.x += self.vel.x;
        self.pos.y += self.vel.y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::trig::rad_to_deg;

    #[test]
    fn constant_velocity() {
        // 5.1 Velocity1 and Velocity2
        let (mut p1, mut p2) = (Point::new(50.0, 100.0), Point::new(50.0, 100.0));
        let (mut v1, mut v2) = (Point::new(5.0, 0.0), Point::new(5.0, 5.0));
        for _ in 0..10 {
            accelerate(&mut p1, &mut v1, Point::ZERO);
            accelerate(&mut p2, &mut v2, Point::ZERO);
        }
        assert_eq!(p1, Point::new(100.0, 100.0));
        assert_eq!(p2, Point::new(100.0, 150.0));
    }

    #[test]
    fn velocity_angle_intended_and_as_printed() {
        // 5.1 VelocityAngle
        let v = vector(deg_to_rad(45.0), 3.0);
        assert!((v.x - 2.1213203).abs() < 1e-7 && (v.y - 2.1213203).abs() < 1e-7);
        let mut p = Point::new(50.0, 100.0);
        p += v;
        assert!((p.x - 52.1213).abs() < 1e-4 && (p.y - 102.1213).abs() < 1e-4);
        let slip = vector(45.0, 3.0);
        assert!((slip.x - 1.5759660).abs() < 1e-7 && (slip.y - 2.5527106).abs() < 1e-7);
        assert!((rad_to_deg(slip.y.atan2(slip.x)) - 58.3101).abs() < 1e-4);
    }

    #[test]
    fn follow_mouse_both_ways() {
        // 5.1 FollowMouse
        let target = Point::new(300.0, 400.0);
        let mut p = Point::ZERO;
        let heading = follow(&mut p, target, 5.0);
        assert!((rad_to_deg(heading) - 53.1301).abs() < 1e-4);
        follow(&mut p, target, 5.0);
        assert!((p.x - 6.0).abs() < 1e-12 && (p.y - 8.0).abs() < 1e-12);
        // 5.1 FollowMouse2 (force 0.5)
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        accelerate_toward(&mut p, &mut v, target, 0.5);
        assert!((v.x - 0.3).abs() < 1e-12 && (v.y - 0.4).abs() < 1e-12);
        accelerate_toward(&mut p, &mut v, target, 0.5);
        assert!((v.x - 0.6).abs() < 1e-12 && (v.y - 0.8).abs() < 1e-12);
        assert!((p.x - 0.9).abs() < 1e-12 && (p.y - 1.2).abs() < 1e-12);
    }

    #[test]
    fn rotational_velocity_normalises() {
        // 5.1 RotationalVelocity: 5°/frame
        let mut ship = Ship::new(Point::ZERO);
        ship.vr = 5.0;
        for _ in 0..36 {
            ship.step();
        }
        assert_eq!(ship.rotation, 180.0);
        ship.step();
        assert_eq!(ship.rotation, -175.0);
    }

    #[test]
    fn acceleration_and_gravity() {
        // 5.2 Acceleration1: frame 10 → vx = 2.0, x = 61
        let (mut p, mut v) = (Point::new(50.0, 100.0), Point::ZERO);
        for _ in 0..10 {
            accelerate(&mut p, &mut v, Point::new(0.2, 0.0));
        }
        assert!((v.x - 2.0).abs() < 1e-12 && (p.x - 61.0).abs() < 1e-12);
        // 5.2 Gravity: frame 10 → y = 205.5
        let (mut p, mut v) = (Point::new(275.0, 200.0), Point::ZERO);
        for n in 1..=10 {
            accelerate(&mut p, &mut v, Point::new(0.0, 0.1));
            let n = n as f64;
            assert!((p.y - (200.0 + 0.05 * n * (n + 1.0))).abs() < 1e-9);
        }
        assert!((p.y - 205.5).abs() < 1e-9);
    }

    #[test]
    fn ship_turns_and_thrusts() {
        // 5.2 ShipSim: UP 10 frames at rotation 0 → vx 2, x = W/2 + 11, vy ≈ 0
        let mut ship = Ship::new(Point::new(275.0, 200.0));
        ship.thrust = Ship::THRUST;
        for _ in 0..10 {
            ship.step();
        }
        assert!((ship.vel.x - 2.0).abs() < 1e-12 && (ship.pos.x - 286.0).abs() < 1e-9);
        assert!(ship.vel.y.abs() < 1e-12);
        // RIGHT 18 frames → 90; then UP adds +0.2 to vy a frame
        let mut ship = Ship::new(Point::ZERO);
        ship.vr = Ship::TURN_SPEED;
        for _ in 0..18 {
            ship.step();
        }
        assert_eq!(ship.rotation, 90.0);
        ship.vr = 0.0;
        ship.thrust = Ship::THRUST;
        ship.step();
        assert!((ship.vel.y - 0.2).abs() < 1e-12 && ship.vel.x.abs() < 1e-15);
        // LEFT 18 frames → -90; UP adds -0.2
        let mut ship = Ship::new(Point::ZERO);
        ship.vr = -Ship::TURN_SPEED;
        for _ in 0..18 {
            ship.step();
        }
        assert_eq!(ship.rotation, -90.0);
        ship.vr = 0.0;
        ship.thrust = Ship::THRUST;
        ship.step();
        ship.step();
        assert!((ship.vel.y + 0.4).abs() < 1e-12 && ship.vel.x.abs() < 1e-15);
    }

    #[test]
    fn ship_with_friction_reaches_terminal_speed() {
        // 5.2 ShipSimFriction: speed → 0.194 / 0.03 = 6.466667
        let mut ship = Ship::new(Point::ZERO);
        ship.thrust = Ship::THRUST;
        ship.friction = 0.97;
        for _ in 0..2000 {
            ship.step();
        }
        assert!((ship.vel.x - 0.194 / 0.03).abs() < 1e-9);
    }

    #[test]
    fn nan_input_stays_contained() {
        // NaN thrust poisons only that ship's velocity; nothing panics.
        let mut ship = Ship::new(Point::ZERO);
        ship.thrust = f64::NAN;
        ship.step();
        assert!(ship.vel.x.is_nan());
        let mut p = Point::ZERO;
        assert_eq!(follow(&mut p, Point::ZERO, 5.0), 0.0);
        assert_eq!(p, Point::new(5.0, 0.0)); // at the target the heading is 0, like atan2(0, 0)
    }
}
