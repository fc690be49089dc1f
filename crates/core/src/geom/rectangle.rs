//! `Rectangle`: an axis-aligned box, as Flash's `flash.geom.Rectangle`.

use super::Point;

/// An axis-aligned rectangle given by its top-left corner and its size.
///
/// Follows `flash.geom.Rectangle`: `contains` is half-open (the right and bottom edges are
/// outside), and a rectangle whose width or height is not positive is empty. NaN sizes count
/// as empty too, so bad input never produces a box that claims to hold points.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rectangle {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width; not positive means empty.
    pub width: f64,
    /// Height; not positive means empty.
    pub height: f64,
}

impl Rectangle {
    /// A rectangle with top-left (x, y) and the given size.
    pub const fn new(x: f64, y: f64, width: f64, height: f64) -> Self {
        Rectangle { x, y, width, height }
    }

    /// The rectangle spanning `left..right` and `top..bottom`.
    #[inline]
    pub fn from_edges(left: f64, top: f64, right: f64, bottom: f64) -> Self {
        Rectangle::new(left, top, right - left, bottom - top)
    }

    /// The smallest rectangle holding every point, or `None` for no points.
    ///
    /// Non-finite points are skipped, so one NaN cannot poison a bounding box.
    pub fn from_points<I: IntoIterator<Item = Point>>(points: I) -> Option<Self> {
        let mut it = points.into_iter().filter(|p| p.is_finite());
        let first = it.next()?;
        let (mut l, mut t, mut r, mut b) = (first.x, first.y, first.x, first.y);
        for p in it {
            l = l.min(p.x);
            t = t.min(p.y);
            r = r.max(p.x);
            b = b.max(p.y);
        }
        Some(Rectangle::from_edges(l, t, r, b))
    }

    /// Left edge (same as `x`).
    pub fn left(&self) -> f64 {
        self.x
    }
    /// Top edge (same as `y`).
    pub fn top(&self) -> f64 {
        self.y
    }
    /// Right edge, `x + width`.
    pub fn right(&self) -> f64 {
        self.x + self.width
    }
    /// Bottom edge, `y + height`.
    pub fn bottom(&self) -> f64 {
        self.y + self.height
    }
    /// Top-left corner.
    pub fn top_left(&self) -> Point {
        Point::new(self.x, self.y)
    }
    /// Bottom-right corner.
    pub fn bottom_right(&self) -> Point {
        Point::new(self.right(), self.bottom())
    }
    /// Width and height as a point.
    pub fn size(&self) -> Point {
        Point::new(self.width, self.height)
    }
    /// Centre of the rectangle.
    pub fn center(&self) -> Point {
        Point::new(self.x + self.width / 2.0, self.y + self.height / 2.0)
    }

    /// Whether the rectangle has no area (width or height not positive, or NaN).
    pub fn is_empty(&self) -> bool {
        !(self.width > 0.0 && self.height > 0.0)
    }

    /// Sets every field to 0 (Flash `setEmpty`).
    pub fn set_empty(&mut self) {
        *self = Rectangle::default();
    }

    /// Whether (x, y) lies inside; left and top edges are inside, right and bottom outside.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x && x < self.right() && y >= self.y && y < self.bottom()
    }

    /// [`contains`](Self::contains) for a point.
    pub fn contains_point(&self, p: Point) -> bool {
        self.contains(p.x, p.y)
    }

    /// Whether `r` lies wholly inside this rectangle. An empty `r` is contained by nothing.
    pub fn contains_rect(&self, r: &Rectangle) -> bool {
        !r.is_empty()
            && r.x >= self.x
            && r.y >= self.y
            && r.right() <= self.right()
            && r.bottom() <= self.bottom()
    }

    /// Whether the two rectangles share area; empty rectangles intersect nothing, and
    /// rectangles that only touch along an edge do not intersect.
    pub fn intersects(&self, r: &Rectangle) -> bool {
        !self.intersection(r).is_empty()
    }

    /// The shared area, or an all-zero rectangle when there is none (as Flash).
    #[must_use]
    pub fn intersection(&self, r: &Rectangle) -> Rectangle {
        if self.is_empty() || r.is_empty() {
            return Rectangle::default();
        }
        let out = Rectangle::from_edges(
            self.x.max(r.x),
            self.y.max(r.y),
            self.right().min(r.right()),
            self.bottom().min(r.bottom()),
        );
        if out.is_empty() { Rectangle::default() } else { out }
    }

    /// The smallest rectangle holding both; an empty side is ignored (as Flash).
    #[must_use]
    pub fn union(&self, r: &Rectangle) -> Rectangle {
        match (self.is_empty(), r.is_empty()) {
            (true, true) => Rectangle::default(),
            (true, false) => *r,
            (false, true) => *self,
            (false, false) => Rectangle::from_edges(
                self.x.min(r.x),
                self.y.min(r.y),
                self.right().max(r.right()),
                self.bottom().max(r.bottom()),
            ),
        }
    }

    /// Grows the rectangle by `dx` on the left and right and `dy` on the top and bottom.
    pub fn inflate(&mut self, dx: f64, dy: f64) {
        self.x -= dx;
        self.width += 2.0 * dx;
        self.y -= dy;
        self.height += 2.0 * dy;
    }

    /// Moves the rectangle by (dx, dy).
    pub fn offset(&mut self, dx: f64, dy: f64) {
        self.x += dx;
        self.y += dy;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn edges_and_half_open_contains() {
        let r = Rectangle::new(10.0, 20.0, 30.0, 40.0);
        assert_eq!((r.left(), r.top(), r.right(), r.bottom()), (10.0, 20.0, 40.0, 60.0));
        assert!(r.contains(10.0, 20.0));
        assert!(!r.contains(40.0, 30.0));
        assert!(!r.contains(20.0, 60.0));
        assert!(r.contains_point(Point::new(39.9, 59.9)));
        assert_eq!(r.center(), Point::new(25.0, 40.0));
    }

    #[test]
    fn empty_rules() {
        assert!(Rectangle::new(0.0, 0.0, 0.0, 5.0).is_empty());
        assert!(Rectangle::new(0.0, 0.0, -1.0, 5.0).is_empty());
        assert!(Rectangle::new(0.0, 0.0, f64::NAN, 5.0).is_empty());
        let e = Rectangle::new(5.0, 5.0, -1.0, 1.0);
        assert!(!e.contains(5.0, 5.0));
        let r = Rectangle::new(0.0, 0.0, 10.0, 10.0);
        assert_eq!(r.union(&e), r);
        assert_eq!(e.union(&r), r);
        assert!(!r.intersects(&e));
        assert!(!r.contains_rect(&e));
    }

    #[test]
    fn intersection_union_touching() {
        let a = Rectangle::new(0.0, 0.0, 10.0, 10.0);
        let b = Rectangle::new(5.0, 5.0, 10.0, 10.0);
        assert_eq!(a.intersection(&b), Rectangle::new(5.0, 5.0, 5.0, 5.0));
        assert_eq!(a.union(&b), Rectangle::new(0.0, 0.0, 15.0, 15.0));
        let touching = Rectangle::new(10.0, 0.0, 5.0, 5.0);
        assert!(!a.intersects(&touching));
        assert_eq!(a.intersection(&touching), Rectangle::default());
        assert!(a.contains_rect(&Rectangle::new(0.0, 0.0, 10.0, 10.0)));
        assert!(!a.contains_rect(&b));
    }

    #[test]
    fn inflate_offset_from_points() {
        let mut r = Rectangle::new(10.0, 10.0, 10.0, 10.0);
        r.inflate(2.0, 3.0);
        assert_eq!(r, Rectangle::new(8.0, 7.0, 14.0, 16.0));
        r.offset(-8.0, -7.0);
        assert_eq!(r.top_left(), Point::ZERO);
        let pts = [Point::new(1.0, 5.0), Point::new(f64::NAN, 0.0), Point::new(-2.0, 3.0)];
        assert_eq!(Rectangle::from_points(pts), Some(Rectangle::from_edges(-2.0, 3.0, 1.0, 5.0)));
        assert_eq!(Rectangle::from_points([]), None);
        r.set_empty();
        assert!(r.is_empty());
    }

    fn rect() -> impl Strategy<Value = Rectangle> {
        (-100.0..100.0f64, -100.0..100.0f64, 0.1..100.0f64, 0.1..100.0f64)
            .prop_map(|(x, y, w, h)| Rectangle::new(x, y, w, h))
    }

    proptest! {
        #[test]
        fn union_contains_both_and_intersection_is_inside_both(a in rect(), b in rect()) {
            // Edges are recomputed from `x + width`, so allow a rounding ulp or two.
            let mut u = a.union(&b);
            u.inflate(1e-9, 1e-9);
            prop_assert!(u.contains_rect(&a) && u.contains_rect(&b));
            let i = a.intersection(&b);
            prop_assert_eq!(a.intersects(&b), !i.is_empty());
            if !i.is_empty() {
                let mut i = i;
                i.inflate(-1e-9, -1e-9);
                prop_assert!(a.contains_rect(&i) && b.contains_rect(&i));
            }
            prop_assert_eq!(a.intersection(&b), b.intersection(&a));
        }

        #[test]
        fn contains_point_agrees_with_intersection(a in rect(), b in rect(), px in -150.0..150.0f64, py in -150.0..150.0f64) {
            let i = a.intersection(&b);
            prop_assert_eq!(i.contains(px, py), a.contains(px, py) && b.contains(px, py));
        }
    }
}
