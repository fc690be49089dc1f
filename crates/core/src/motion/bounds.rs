//! Boundaries (chapter 6): what happens when something reaches the edge of its area.
//!
//! The four policies the book teaches are [`EdgePolicy`]'s variants. All tests use the
//! object's *extent*: half its width and height (a ball's radius for both), measured from a
//! centred registration point. The x and y axes are checked separately, and within one axis the
//! right/bottom edge is tested before the left/top one (`if … else if`), exactly as the book
//! does, so an object out on both axes is handled on both in the same frame.
//!
//! NaN coordinates compare false with every edge, so they are never "out" and never corrected:
//! the same silent no-op Flash's own comparisons give.
//!
//! Book listing bugs this module does not copy (the spec's recommendation is the intent):
//! ShipSimFriction's wrap moves the ship to just outside the edge it left, so it stays pinned
//! there ([`Bounds::wrap`] moves it to the far side, as ShipSim2 does); Bubbles' right wall
//! multiplies by `-bounce` and so never reflects ([`Bounds::bounce`] multiplies every wall by
//! `bounce`); Removal's `i > 0` loop never handles item 0 ([`Bounds::remove_outside`] handles all).

use crate::geom::{Point, Rectangle};

/// Which walls a [`Bounds::bounce`] touched this frame (the book plays a sound for each).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Hits {
    /// The left or right wall was hit.
    pub x: bool,
    /// The top or bottom wall was hit.
    pub y: bool,
}

impl Hits {
    /// Whether any wall was hit.
    pub fn any(self) -> bool {
        self.x || self.y
    }

    /// How many walls were hit: 2 in a corner.
    pub fn count(self) -> u32 {
        self.x as u32 + self.y as u32
    }
}

/// What to do at the edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgePolicy {
    /// Take the object away once it is completely outside.
    Remove,
    /// Reset it (as if new) once it is completely outside.
    Regenerate,
    /// Move it to the opposite side once completely outside, keeping its velocity.
    Wrap,
    /// Place it back on the edge and multiply that velocity component by the factor
    /// (−1 perfectly elastic, −0.7 loses energy).
    Bounce(f64),
}

/// The result of [`Bounds::apply`] for one object and one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edge {
    /// Nothing happened.
    Inside,
    /// Completely outside under `Remove` or `Regenerate`: the caller removes or resets it.
    Out,
    /// Moved to the opposite side.
    Wrapped,
    /// Put back on the edge and bounced.
    Bounced(Hits),
}

/// The area things move in: `left ≤ x ≤ right`, `top ≤ y ≤ bottom` (y down).
///
/// ```
/// use kinetica_core::{geom::Point, motion::bounds::Bounds};
/// let stage = Bounds::stage(550.0, 400.0);
/// let (mut pos, mut vel) = (Point::new(525.0, 200.0), Point::new(5.0, 0.0));
/// let hits = stage.bounce(&mut pos, &mut vel, Point::new(40.0, 40.0), -0.7);
/// assert!(hits.x);
/// assert_eq!((pos.x, vel.x), (510.0, -3.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Right edge.
    pub right: f64,
    /// Bottom edge.
    pub bottom: f64,
}

impl Bounds {
    /// Bounds from four edges.
    pub const fn new(left: f64, top: f64, right: f64, bottom: f64) -> Self {
        Bounds { left, top, right, bottom }
    }

    /// The whole stage: `0..width` by `0..height`.
    pub const fn stage(width: f64, height: f64) -> Self {
        Bounds::new(0.0, 0.0, width, height)
    }

    /// The edges of a rectangle.
    pub fn from_rect(r: &Rectangle) -> Self {
        Bounds::new(r.left(), r.top(), r.right(), r.bottom())
    }

    /// Whether an object centred at `pos` with half-size `half` is **completely** outside.
    ///
    /// Using the extent (not the centre) stops objects from popping out of sight while still
    /// half visible. The comparisons are strict: exactly touching the edge is still inside.
    pub fn is_outside(&self, pos: Point, half: Point) -> bool {
        pos.x - half.x > self.right
            || pos.x + half.x < self.left
            || pos.y - half.y > self.bottom
            || pos.y + half.y < self.top
    }

    /// Wraps a completely-off object to just beyond the opposite edge; the velocity is kept.
    ///
    /// Returns whether it moved. With `half = (0, 0)` this is the centre-based wrap of the
    /// node garden and Brownian motion (`x > W → 0`, `x < 0 → W`).
    pub fn wrap(&self, pos: &mut Point, half: Point) -> bool {
        let mut moved = false;
        if pos.x - half.x > self.right {
            pos.x = self.left - half.x;
            moved = true;
        } else if pos.x + half.x < self.left {
            pos.x = self.right + half.x;
            moved = true;
        }
        if pos.y - half.y > self.bottom {
            pos.y = self.top - half.y;
            moved = true;
        } else if pos.y + half.y < self.top {
            pos.y = self.bottom + half.y;
            moved = true;
        }
        moved
    }

    /// Bounces off the walls: when any part is past an edge, place it exactly on that edge
    /// and multiply that velocity component by `bounce`.
    ///
    /// The placement is required: without it the object can still be past the wall next frame,
    /// reverse again and vibrate in the wall. As in the book the velocity is multiplied whatever
    /// its direction, so an object that starts outside may jitter for a frame.
    pub fn bounce(&self, pos: &mut Point, vel: &mut Point, half: Point, bounce: f64) -> Hits {
        let mut hits = Hits::default();
        if pos.x + half.x > self.right {
            pos.x = self.right - half.x;
            vel.x *= bounce;
            hits.x = true;
        } else if pos.x - half.x < self.left {
            pos.x = self.left + half.x;
            vel.x *= bounce;
            hits.x = true;
        }
        if pos.y + half.y > self.bottom {
            pos.y = self.bottom - half.y;
            vel.y *= bounce;
            hits.y = true;
        } else if pos.y - half.y < self.top {
            pos.y = self.top + half.y;
            vel.y *= bounce;
            hits.y = true;
        }
        hits
    }

    /// Applies one policy to one object, after it has moved this frame.
    pub fn apply(&self, policy: EdgePolicy, pos: &mut Point, vel: &mut Point, half: Point) -> Edge {
        match policy {
            EdgePolicy::Remove | EdgePolicy::Regenerate => {
                if self.is_outside(*pos, half) {
                    Edge::Out
                } else {
                    Edge::Inside
                }
            }
            EdgePolicy::Wrap => {
                if self.wrap(pos, half) {
                    Edge::Wrapped
                } else {
                    Edge::Inside
                }
            }
            EdgePolicy::Bounce(b) => {
                let hits = self.bounce(pos, vel, half, b);
                if hits.any() { Edge::Bounced(hits) } else { Edge::Inside }
            }
        }
    }

    /// Removes every item that is completely outside, keeping the others in order.
    ///
    /// `extent` gives an item's centre and half-size. Returns how many were removed. (The
    /// book loops backward over its array to splice safely; its printed `i > 0` also skips
    /// item 0, a bug this does not copy.)
    pub fn remove_outside<T>(
        &self,
        items: &mut Vec<T>,
        extent: impl Fn(&T) -> (Point, Point),
    ) -> usize {
        let before = items.len();
        items.retain(|it| {
            let (p, h) = extent(it);
            !self.is_outside(p, h)
        });
        before - items.len()
    }

    /// Resets every item that is completely outside with `respawn`; returns how many.
    ///
    /// The count of items never changes (the fountain keeps its 100 particles for ever).
    pub fn regenerate_outside<T>(
        &self,
        items: &mut [T],
        extent: impl Fn(&T) -> (Point, Point),
        mut respawn: impl FnMut(&mut T),
    ) -> usize {
        let mut n = 0;
        for it in items.iter_mut() {
            let (p, h) = extent(it);
            if self.is_outside(p, h) {
                respawn(it);
                n += 1;
            }
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::Body;

    const W: f64 = 550.0;
    const H: f64 = 400.0;

    #[test]
    fn removal_happens_when_fully_out() {
        // 5.3 Removal: r=10 at x=540, vx=1 → kept at frame 20 (560−10 = 550), removed at frame 21
        let stage = Bounds::stage(W, H);
        let mut balls = vec![
            Body::new(540.0, 200.0, 10.0).with_velocity(1.0, 0.0),
            Body::new(100.0, 100.0, 10.0),
        ];
        let mut removed_at = None;
        for frame in 1..=30 {
            for b in balls.iter_mut() {
                b.advance();
            }
            let n = stage.remove_outside(&mut balls, |b| (b.pos, Point::new(b.radius, b.radius)));
            if n > 0 && removed_at.is_none() {
                removed_at = Some(frame);
            }
        }
        assert_eq!(removed_at, Some(21));
        assert_eq!(balls.len(), 1);
        assert_eq!(balls[0].pos, Point::new(100.0, 100.0)); // order kept, ball 0 still handled
    }

    fn fountain_frame(vy0: f64) -> (usize, f64) {
        let stage = Bounds::stage(W, H);
        let mut p = [Body::new(W / 2.0, H, 2.0).with_velocity(0.0, vy0)];
        let mut apex = H;
        for frame in 1..1000 {
            p[0].vel.y += 0.5;
            p[0].advance();
            apex = apex.min(p[0].pos.y);
            let n = stage.regenerate_outside(
                &mut p,
                |b| (b.pos, Point::new(2.0, 2.0)),
                |b| {
                    b.pos = Point::new(W / 2.0, H);
                },
            );
            if n == 1 {
                return (frame, apex);
            }
        }
        unreachable!("never regenerated")
    }

    #[test]
    fn fountain_regenerates_on_the_book_frames() {
        // 5.3 Fountain
        assert_eq!(fountain_frame(-10.0), (40, H - 95.0));
        assert_eq!(fountain_frame(-15.0), (60, H - 217.5));
        assert_eq!(fountain_frame(-20.0), (80, H - 390.0));
    }

    #[test]
    fn wrap_moves_to_the_far_side_and_keeps_velocity() {
        // 5.3 Wrap (ShipSim2, w = h = 20)
        let stage = Bounds::stage(W, H);
        let half = Point::new(10.0, 10.0);
        let mut v = Point::new(3.0, -2.0);
        let cases = [
            ((561.0, 200.0), (-10.0, 200.0)),
            ((-11.0, 200.0), (560.0, 200.0)),
            ((100.0, 411.0), (100.0, -10.0)),
            ((100.0, -11.0), (100.0, 410.0)),
        ];
        for ((x, y), (ex, ey)) in cases {
            let mut p = Point::new(x, y);
            assert_eq!(stage.apply(EdgePolicy::Wrap, &mut p, &mut v, half), Edge::Wrapped);
            assert_eq!(p, Point::new(ex, ey));
        }
        assert_eq!(v, Point::new(3.0, -2.0));
        let mut p = Point::new(560.0, 200.0); // 560 − 10 = 550 is not > 550
        assert!(!stage.wrap(&mut p, half));
        // centre-based wrap (Brownian, node garden)
        let mut p = Point::new(W + 0.1, -0.1);
        stage.wrap(&mut p, Point::ZERO);
        assert_eq!(p, Point::new(0.0, H));
    }

    #[test]
    fn bounce_corrects_position_then_reverses() {
        // 5.3 Bouncing (r = 40)
        let stage = Bounds::stage(W, H);
        let r = Point::new(40.0, 40.0);
        for (bounce, expect) in [(-1.0, -5.0), (-0.7, -3.5)] {
            let (mut p, mut v) = (Point::new(520.0, 200.0), Point::new(5.0, 0.0));
            p += v;
            assert_eq!(stage.bounce(&mut p, &mut v, r, bounce), Hits { x: true, y: false });
            assert_eq!((p.x, v.x), (510.0, expect));
        }
        for (bounce, expect) in [(-1.0, 10.0), (-0.7, 7.0)] {
            let (mut p, mut v) = (Point::new(200.0, 45.0), Point::new(0.0, -10.0));
            p += v;
            stage.bounce(&mut p, &mut v, r, bounce);
            assert_eq!((p.y, v.y), (40.0, expect));
        }
        // a corner corrects both axes in one frame
        let (mut p, mut v) = (Point::new(530.0, 390.0), Point::new(5.0, 5.0));
        let h = stage.bounce(&mut p, &mut v, r, -1.0);
        assert_eq!(h.count(), 2);
        assert_eq!((p, v), (Point::new(510.0, 360.0), Point::new(-5.0, -5.0)));
    }

    #[test]
    fn resting_on_the_floor_under_gravity() {
        // 5.3 Bouncing2: y pinned to H − r = 360, vy → bounce·g/(1 − bounce) = −0.2058824
        let stage = Bounds::stage(W, H);
        let (mut p, mut v) = (Point::new(275.0, 200.0), Point::new(3.0, 0.0));
        for _ in 0..3000 {
            v.y += 0.5;
            p += v;
            stage.bounce(&mut p, &mut v, Point::new(40.0, 40.0), -0.7);
        }
        assert_eq!(p.y, 360.0);
        assert!((v.y + 0.7 * 0.5 / 1.7).abs() < 1e-7);
        assert!((40.0..=510.0).contains(&p.x)); // slides between the walls
    }

    #[test]
    fn boxes_land_on_the_floor() {
        // Boxes: gravity 0.2 from y = 0; y = 0.1·n(n+1); only the floor stops it
        let stage = Bounds::new(0.0, f64::NEG_INFINITY, W, H);
        for (h, frame, rest) in [(50.0, 61, 375.0), (25.0, 62, 387.5), (10.0, 63, 395.0)] {
            let (mut p, mut v) = (Point::new(100.0, 0.0), Point::ZERO);
            let half = Point::new(25.0, h / 2.0);
            let landed = (1..200).find(|&n| {
                v.y += 0.2;
                p += v;
                assert!((p.y - 0.1 * (n * (n + 1)) as f64).abs() < 1e-9 || n >= frame);
                stage.bounce(&mut p, &mut v, half, 0.0).y
            });
            assert_eq!(landed, Some(frame));
            assert_eq!((p.y, v.y), (rest, 0.0));
        }
    }

    #[test]
    fn nan_is_never_out() {
        let stage = Bounds::stage(W, H);
        let (mut p, mut v) = (Point::new(f64::NAN, f64::NAN), Point::new(1.0, 1.0));
        assert_eq!(
            stage.apply(EdgePolicy::Bounce(-1.0), &mut p, &mut v, Point::ZERO),
            Edge::Inside
        );
        assert_eq!(stage.apply(EdgePolicy::Remove, &mut p, &mut v, Point::ZERO), Edge::Inside);
        assert_eq!(stage.apply(EdgePolicy::Wrap, &mut p, &mut v, Point::ZERO), Edge::Inside);
        assert_eq!(v, Point::new(1.0, 1.0));
        let r = Bounds::from_rect(&Rectangle::new(10.0, 20.0, 100.0, 50.0));
        assert_eq!(r, Bounds::new(10.0, 20.0, 110.0, 70.0));
    }
}
