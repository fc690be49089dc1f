//! Dragging and throwing (chapter 7): where a dragged object goes, and how fast it leaves.
//!
//! A display list's `start_drag` can be a thin adapter over [`Drag`]; [`VelocityTracker`] is
//! the book's throw: while dragging, the velocity is the distance moved since the last frame.

use crate::geom::{Point, Rectangle};

/// The state of a drag: the offset from the pointer to the object, and optional limits.
///
/// ```
/// use kinetica_core::{geom::Point, motion::throw::Drag};
/// // press 20 px right of the centre; the object keeps that offset while it follows
/// let drag = Drag::start(Point::new(100.0, 100.0), Point::new(120.0, 100.0), false, None);
/// assert_eq!(drag.position(Point::new(220.0, 150.0)), Point::new(200.0, 150.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drag {
    /// Object position minus pointer position, fixed when the drag starts.
    pub offset: Point,
    /// Where the object's position may go (Flash's `bounds` rectangle), inclusive.
    pub bounds: Option<Rectangle>,
}

impl Drag {
    /// Starts a drag of an object at `object` grabbed at `pointer`.
    ///
    /// With `lock_center` the object's centre snaps to the pointer (offset 0), as
    /// `startDrag(true)` and the manual mouse-move drag do.
    pub fn start(
        object: Point,
        pointer: Point,
        lock_center: bool,
        bounds: Option<Rectangle>,
    ) -> Self {
        let offset = if lock_center { Point::ZERO } else { object - pointer };
        Drag { offset, bounds }
    }

    /// The object's position for a pointer position, clamped to the bounds.
    ///
    /// Clamping is `min`/`max` against the edges, so a NaN pointer coordinate becomes the
    /// right (or bottom) edge when there are bounds; an empty or inverted rectangle pins to its
    /// top-left corner.
    pub fn position(&self, pointer: Point) -> Point {
        let p = pointer + self.offset;
        match self.bounds {
            None => p,
            Some(r) => {
                Point::new(p.x.min(r.right()).max(r.left()), p.y.min(r.bottom()).max(r.top()))
            }
        }
    }
}

/// The throw velocity: `v = position − previous position`, sampled once a frame while dragged.
///
/// ```
/// use kinetica_core::{geom::Point, motion::throw::VelocityTracker};
/// let mut t = VelocityTracker::new(Point::new(150.0, 100.0));
/// assert_eq!(t.track(Point::new(170.0, 100.0)), Point::new(20.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityTracker {
    /// The position at the previous sample.
    pub old: Point,
}

impl VelocityTracker {
    /// Starts tracking at `pos` (call on mouse down, so the first delta is not a jump).
    pub const fn new(pos: Point) -> Self {
        VelocityTracker { old: pos }
    }

    /// One frame: returns `pos − old` and remembers `pos`.
    ///
    /// If the pointer stopped before release the last delta is zero, so the object drops
    /// straight down, as in the book.
    pub fn track(&mut self, pos: Point) -> Point {
        let v = pos - self.old;
        self.old = pos;
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_with_and_without_lock_center() {
        // 5.5 Drag
        let ball = Point::new(100.0, 100.0);
        let press = Point::new(120.0, 100.0);
        let d = Drag::start(ball, press, false, None);
        assert_eq!(d.position(press), ball);
        assert_eq!(d.position(Point::new(220.0, 150.0)), Point::new(200.0, 150.0));
        let d = Drag::start(ball, press, true, None);
        assert_eq!(d.position(press), press);
        assert_eq!(d.position(Point::new(220.0, 150.0)), Point::new(220.0, 150.0));
    }

    #[test]
    fn bounded_drag_clamps() {
        // 5.5 Bounded drag, Rectangle(100, 100, 300, 300)
        let d = Drag::start(
            Point::ZERO,
            Point::ZERO,
            true,
            Some(Rectangle::new(100.0, 100.0, 300.0, 300.0)),
        );
        assert_eq!(d.position(Point::new(0.0, 0.0)), Point::new(100.0, 100.0));
        assert_eq!(d.position(Point::new(500.0, 250.0)), Point::new(400.0, 250.0));
        assert_eq!(d.position(Point::new(250.0, 600.0)), Point::new(250.0, 400.0));
        assert_eq!(d.position(Point::new(f64::NAN, 250.0)), Point::new(400.0, 250.0));
    }

    #[test]
    fn throwing() {
        // 5.5 Throwing: 150 → 170 gives vx = 20; after release x = 190, vy gains gravity 0.5
        let mut t = VelocityTracker::new(Point::new(150.0, 200.0));
        let mut v = t.track(Point::new(170.0, 200.0));
        assert_eq!(v, Point::new(20.0, 0.0));
        let mut p = Point::new(170.0, 200.0);
        v.y += 0.5;
        p += v;
        assert_eq!((p.x, v.y), (190.0, 0.5));
        // still pointer in the last frame → zero velocity
        assert_eq!(t.track(Point::new(170.0, 200.0)), Point::ZERO);
    }
}
