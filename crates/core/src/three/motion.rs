//! Motion in 3D (chapter 15): velocity and friction, bouncing inside a box, gravity with a
//! floor, depth wrapping, easing, springing and sphere collisions.

use super::{Perspective, Projection, Vec3};

/// An axis-aligned box for [`Body3D::bounce_inside`], named as the book names its walls:
/// `top` is the smallest y, `bottom` the largest, `back` the smallest z and `front` the
/// **largest** z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Box3 {
    /// Smallest x.
    pub left: f64,
    /// Largest x.
    pub right: f64,
    /// Smallest y.
    pub top: f64,
    /// Largest y.
    pub bottom: f64,
    /// Smallest z.
    pub back: f64,
    /// Largest z.
    pub front: f64,
}

impl Box3 {
    /// A cube `−half..half` on every axis (±100 in `Bounce3D`, ±200 in `Collision3D`).
    pub const fn cube(half: f64) -> Box3 {
        Box3 { left: -half, right: half, top: -half, bottom: half, back: -half, front: half }
    }
}

/// A moving sphere: the book's `Ball3D` without its sprite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body3D {
    /// Centre (`xpos, ypos, zpos`).
    pub position: Vec3,
    /// Velocity per frame (`vx, vy, vz`).
    pub velocity: Vec3,
    /// Radius (40 by default, 15 in most demos).
    pub radius: f64,
    /// Mass (1 by default).
    pub mass: f64,
}

impl Default for Body3D {
    fn default() -> Self {
        Body3D::new(40.0)
    }
}

impl Body3D {
    /// A body of `radius` at rest at the origin, mass 1.
    pub const fn new(radius: f64) -> Body3D {
        Body3D { position: Vec3::ZERO, velocity: Vec3::ZERO, radius, mass: 1.0 }
    }

    /// Adds the velocity to the position.
    pub fn step(&mut self) {
        self.position += self.velocity;
    }

    /// Adds `acceleration` to the velocity.
    pub fn accelerate(&mut self, acceleration: Vec3) {
        self.velocity += acceleration;
    }

    /// Multiplies the velocity by `friction` (0.98 in `Velocity3D`).
    pub fn apply_friction(&mut self, friction: f64) {
        self.velocity = self.velocity * friction;
    }

    /// `Velocity3D`'s frame: move, then apply friction.
    pub fn step_with_friction(&mut self, friction: f64) {
        self.step();
        self.apply_friction(friction);
    }

    /// Keeps the sphere inside `walls`: on each axis, a sphere poking through a wall is put back
    /// against it and its velocity on that axis reversed (`Bounce3D`).
    pub fn bounce_inside(&mut self, walls: &Box3) {
        let r = self.radius;
        let axis = |pos: &mut f64, vel: &mut f64, lo: f64, hi: f64| {
            if *pos + r > hi {
                *pos = hi - r;
                *vel = -*vel;
            } else if *pos - r < lo {
                *pos = lo + r;
                *vel = -*vel;
            }
        };
        axis(&mut self.position.x, &mut self.velocity.x, walls.left, walls.right);
        axis(&mut self.position.y, &mut self.velocity.y, walls.top, walls.bottom);
        axis(&mut self.position.z, &mut self.velocity.z, walls.back, walls.front);
    }

    /// `Fireworks`' frame: `vy += gravity`, move, and below `floor` snap to it and multiply `vy`
    /// by `bounce` (−0.6).
    pub fn fall(&mut self, gravity: f64, floor: f64, bounce: f64) {
        self.velocity.y += gravity;
        self.step();
        if self.position.y > floor {
            self.position.y = floor;
            self.velocity.y *= bounce;
        }
    }

    /// `Easing3D`'s frame: move `easing` of the way to `target`. Returns the distance *before*
    /// the move, which the demo compares with 1 to pick a new target.
    pub fn ease_toward(&mut self, target: Vec3, easing: f64) -> f64 {
        let d = target - self.position;
        self.position += d * easing;
        d.length()
    }

    /// `Spring3D`'s frame: `v += (target − pos)·spring`, move, then `v *= friction`.
    pub fn spring_toward(&mut self, target: Vec3, spring: f64, friction: f64) {
        let d = target - self.position;
        self.velocity += d * spring;
        self.step_with_friction(friction);
    }

    /// Whether two spheres overlap: centre distance strictly less than the sum of the radii.
    pub fn collides(&self, other: &Body3D) -> bool {
        Vec3::distance(self.position, other.position) < self.radius + other.radius
    }

    /// Projects the centre; `None` when it is at or behind the viewer.
    pub fn project(&self, perspective: &Perspective) -> Option<Projection> {
        perspective.project(self.position)
    }
}

/// Every overlapping pair `(i, j)` with `i < j`, each pair tested once (`Collision3D`).
pub fn collision_pairs(bodies: &[Body3D]) -> Vec<(usize, usize)> {
    let mut pairs = Vec::new();
    for i in 0..bodies.len() {
        for j in i + 1..bodies.len() {
            if bodies[i].collides(&bodies[j]) {
                pairs.push((i, j));
            }
        }
    }
    pairs
}

/// `Trees`' depth wrap: a point behind the eye (`z < −fl`) moves `depth` farther away, one
/// beyond `depth − fl` comes `depth` nearer. `z = −fl` exactly is left alone, as in the book
/// (where it would divide by zero; [`Perspective::project`] hides it).
pub fn wrap_depth(z: f64, focal_length: f64, depth: f64) -> f64 {
    let mut z = z;
    if z < -focal_length {
        z += depth;
    }
    if z > depth - focal_length {
        z -= depth;
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::ColorTransform;

    #[test]
    fn bounce() {
        let walls = Box3::cube(100.0);
        let mut b = Body3D::new(15.0);
        b.position.x = 90.0;
        b.velocity.x = 5.0;
        b.step();
        b.bounce_inside(&walls);
        assert_eq!((b.position.x, b.velocity.x), (85.0, -5.0));
        b.position.x = -95.0;
        b.velocity.x = -5.0;
        b.step();
        b.bounce_inside(&walls);
        assert_eq!((b.position.x, b.velocity.x), (-85.0, 5.0));
        // Front is the larger z.
        b.position.z = 99.0;
        b.bounce_inside(&walls);
        assert_eq!(b.position.z, 85.0);
    }

    #[test]
    fn velocity_with_friction() {
        let mut b = Body3D { velocity: Vec3::new(1.0, 0.0, 0.0), ..Body3D::default() };
        b.step_with_friction(0.98);
        assert_eq!((b.position.x, b.velocity.x), (1.0, 0.98));
        b.step_with_friction(0.98);
        assert!((b.position.x - 1.98).abs() < 1e-12 && (b.velocity.x - 0.9604).abs() < 1e-12);
    }

    #[test]
    fn fireworks_floor() {
        let mut b = Body3D::new(3.0);
        b.position.y = 199.0;
        b.velocity.y = 5.0;
        b.fall(0.2, 200.0, -0.6);
        assert_eq!(b.position.y, 200.0);
        assert!((b.velocity.y + 3.12).abs() < 1e-12);
    }

    #[test]
    fn trees_wrap() {
        assert_eq!(wrap_depth(-251.0, 250.0, 10000.0), 9749.0);
        assert_eq!(wrap_depth(9751.0, 250.0, 10000.0), -249.0);
        assert_eq!(wrap_depth(-250.0, 250.0, 10000.0), -250.0);
        assert!(wrap_depth(f64::NAN, 250.0, 10000.0).is_nan());
    }

    #[test]
    fn trees2_terminal_velocity() {
        // v = 49·(a − 0.3) with friction 0.98 and gravity 0.3.
        for (ay, az, vy, vz) in [(0.0, 0.0, -14.7, 0.0), (1.0, -1.0, 34.3, -49.0)] {
            let mut b = Body3D::default();
            for _ in 0..3000 {
                b.accelerate(Vec3::new(0.0, ay - 0.3, az));
                b.step();
                b.apply_friction(0.98);
            }
            assert!((b.velocity.y - vy).abs() < 1e-9 && (b.velocity.z - vz).abs() < 1e-9);
        }
    }

    #[test]
    fn easing_retargets_on_frame_45() {
        let mut b = Body3D::default();
        let target = Vec3::new(100.0, 0.0, 0.0);
        let before = b.ease_toward(target, 0.1);
        assert_eq!((before, b.position.x), (100.0, 10.0));
        let mut frame = 1;
        loop {
            frame += 1;
            if b.ease_toward(target, 0.1) < 1.0 {
                break;
            }
        }
        assert_eq!(frame, 45);
    }

    #[test]
    fn spring() {
        let mut b = Body3D::default();
        let t = Vec3::new(100.0, 0.0, 0.0);
        b.spring_toward(t, 0.1, 0.94);
        assert!((b.position.x - 10.0).abs() < 1e-12 && (b.velocity.x - 9.4).abs() < 1e-12);
        b.spring_toward(t, 0.1, 0.94);
        assert!((b.position.x - 28.4).abs() < 1e-12 && (b.velocity.x - 17.296).abs() < 1e-12);
    }

    #[test]
    fn sphere_collision_is_strict() {
        let mut a = Body3D::new(15.0);
        let mut b = Body3D::new(15.0);
        b.position.x = 29.999;
        assert!(a.collides(&b));
        b.position.x = 30.0;
        assert!(!a.collides(&b));
        a.position = Vec3::new(f64::NAN, 0.0, 0.0);
        assert!(!a.collides(&b), "NaN never collides");
        let bodies = [Body3D::new(15.0), b, Body3D::new(15.0)];
        assert_eq!(collision_pairs(&bodies), vec![(0, 2)]);
        assert!(collision_pairs(&[]).is_empty());
    }

    #[test]
    fn collision_turns_blue() {
        // ColorTransform(0,1,1,1,0,0,255,0).
        let t = ColorTransform::new(0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 255.0, 0.0);
        assert_eq!(t.apply(0xFFFF0000), 0xFF0000FF);
        assert_eq!(t.apply(0xFF000000), 0xFF0000FF);
    }

    #[test]
    fn project_body() {
        let mut b = Body3D::new(15.0);
        b.position = Vec3::new(200.0, 300.0, 250.0);
        let p = b.project(&Perspective::default()).unwrap();
        assert_eq!((p.screen.x, p.screen.y, p.scale), (100.0, 150.0, 0.5));
        b.position.z = -300.0;
        assert!(b.project(&Perspective::default()).is_none());
    }
}
