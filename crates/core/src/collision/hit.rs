//! Hit tests (chapter 9): bounding boxes, points, distances, and springing off a contact.
//!
//! Flash's `hitTestObject` compares bounding boxes, so round or rotated shapes "hit" before
//! they touch; the distance test is exact for circles. Bounding boxes touching edge to edge
//! count as a hit (as Flash does); circles exactly touching do not (`dist < r0 + r1`).

use crate::geom::{Point, Rectangle};
use crate::motion::Body;

/// The distance test for two circles: `sqrt(dx² + dy²) < r0 + r1`, strictly.
///
/// This one expression is the definition of "overlapping" for the whole module: the pair
/// loops and the broad phase use it, so they agree bit for bit. NaN anywhere gives `false`.
///
/// ```
/// use kinetica_core::{geom::Point, collision::hit::circles_hit};
/// assert!(circles_hit(Point::new(0.0, 0.0), 30.0, Point::new(49.999, 0.0), 20.0));
/// assert!(!circles_hit(Point::new(0.0, 0.0), 30.0, Point::new(50.0, 0.0), 20.0));
/// ```
#[inline]
pub fn circles_hit(p0: Point, r0: f64, p1: Point, r1: f64) -> bool {
    let dx = p1.x - p0.x;
    let dy = p1.y - p0.y;
    (dx * dx + dy * dy).sqrt() < r0 + r1
}

/// [`circles_hit`] for two bodies, using their radii.
pub fn bodies_hit(a: &Body, b: &Body) -> bool {
    circles_hit(a.pos, a.radius, b.pos, b.radius)
}

/// The bounding box of a circle (what `getBounds` gives for the book's `Ball`).
pub fn circle_bounds(center: Point, radius: f64) -> Rectangle {
    Rectangle::new(center.x - radius, center.y - radius, 2.0 * radius, 2.0 * radius)
}

/// `hitTestObject`: whether two bounding boxes overlap, edges included.
///
/// Empty or NaN boxes never hit.
///
/// ```
/// use kinetica_core::{geom::Point, collision::hit::{boxes_hit, circle_bounds}};
/// // the book's diagonal false positive: boxes overlap, circles 84.85 px apart do not
/// let a = circle_bounds(Point::new(275.0, 200.0), 40.0);
/// let b = circle_bounds(Point::new(335.0, 260.0), 40.0);
/// assert!(boxes_hit(&a, &b));
/// ```
pub fn boxes_hit(a: &Rectangle, b: &Rectangle) -> bool {
    !a.is_empty()
        && !b.is_empty()
        && a.left() <= b.right()
        && b.left() <= a.right()
        && a.top() <= b.bottom()
        && b.top() <= a.bottom()
}

/// `hitTestPoint(x, y, false)`: whether a point lies in a bounding box, edges included.
pub fn point_in_box(r: &Rectangle, p: Point) -> bool {
    !r.is_empty() && p.x >= r.left() && p.x <= r.right() && p.y >= r.top() && p.y <= r.bottom()
}

/// `hitTestPoint(x, y, true)` for a circle: whether the point is on the circle's shape
/// (distance from the centre at most the radius).
pub fn point_in_circle(center: Point, radius: f64, p: Point) -> bool {
    let dx = p.x - center.x;
    let dy = p.y - center.y;
    (dx * dx + dy * dy).sqrt() <= radius
}

/// Bubbles: a ball touching a fixed circle springs back out to `min_dist` from its centre.
///
/// If `dist < min_dist` (usually the sum of the radii), the target is the point at `min_dist`
/// from `center` in the ball's direction and the ball's velocity gains `(target − pos)·spring`.
/// Returns whether it touched. A ball exactly on the centre springs out to the right
/// (`atan2(0, 0) = 0`), never NaN.
///
/// ```
/// use kinetica_core::{geom::Point, motion::Body, collision::hit::spring_off};
/// let mut ball = Body::new(395.0, 200.0, 30.0);
/// assert!(spring_off(&mut ball, Point::new(275.0, 200.0), 130.0, 0.2));
/// assert!((ball.vel.x - 2.0).abs() < 1e-12);
/// ```
pub fn spring_off(ball: &mut Body, center: Point, min_dist: f64, spring: f64) -> bool {
    let dx = ball.pos.x - center.x;
    let dy = ball.pos.y - center.y;
    let dist = (dx * dx + dy * dy).sqrt();
    let touching = dist < min_dist; // false for NaN too
    if !touching {
        return false;
    }
    let angle = dy.atan2(dx);
    let tx = center.x + angle.cos() * min_dist;
    let ty = center.y + angle.sin() * min_dist;
    ball.vel.x += (tx - ball.pos.x) * spring;
    ball.vel.y += (ty - ball.pos.y) * spring;
    true
}

/// Bubbles2: two overlapping balls spring apart to the sum of their radii, equally and
/// oppositely (so momentum is kept and the effect is doubled; the book halves `spring`).
///
/// Uses the `atan2` form, which stays finite when the centres coincide (the trig-free
/// `dx / dist` form would give NaN there). Returns whether they touched.
pub fn spring_apart(b0: &mut Body, b1: &mut Body, spring: f64) -> bool {
    let dx = b1.pos.x - b0.pos.x;
    let dy = b1.pos.y - b0.pos.y;
    let dist = (dx * dx + dy * dy).sqrt();
    let min_dist = b0.radius + b1.radius;
    let touching = dist < min_dist; // false for NaN too
    if !touching {
        return false;
    }
    let angle = dy.atan2(dx);
    let tx = b0.pos.x + angle.cos() * min_dist;
    let ty = b0.pos.y + angle.sin() * min_dist;
    let ax = (tx - b1.pos.x) * spring;
    let ay = (ty - b1.pos.y) * spring;
    b0.vel.x -= ax;
    b0.vel.y -= ay;
    b1.vel.x += ax;
    b1.vel.y += ay;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_versus_distance() {
        // 5.6 Hit-test semantics
        let a = Point::new(275.0, 200.0);
        let ba = circle_bounds(a, 40.0);
        let b = Point::new(335.0, 260.0);
        assert!(boxes_hit(&ba, &circle_bounds(b, 40.0)));
        assert!(!circles_hit(a, 40.0, b, 40.0));
        assert!((crate::motion::trig::distance(a, b) - 84.85).abs() < 0.01);
        let c = Point::new(355.0, 200.0); // touching
        assert!(boxes_hit(&ba, &circle_bounds(c, 40.0)));
        assert!(!circles_hit(a, 40.0, c, 40.0));
        assert!(!boxes_hit(&ba, &Rectangle::new(f64::NAN, 0.0, 10.0, 10.0)));
    }

    #[test]
    fn point_tests() {
        let a = Point::new(275.0, 200.0);
        let ba = circle_bounds(a, 40.0);
        let p = Point::new(305.0, 230.0);
        assert!(point_in_box(&ba, p) && !point_in_circle(a, 40.0, p));
        let p = Point::new(280.0, 205.0);
        assert!(point_in_box(&ba, p) && point_in_circle(a, 40.0, p));
        let p = Point::new(320.0, 200.0);
        assert!(!point_in_box(&ba, p) && !point_in_circle(a, 40.0, p));
        assert_eq!((ba.left(), ba.right(), ba.width), (235.0, 315.0, 80.0));
    }

    #[test]
    fn distance_two() {
        // 5.6 Distance2: r 30 and r 20 touch at 50
        assert!(circles_hit(Point::ZERO, 30.0, Point::new(49.999, 0.0), 20.0));
        assert!(!circles_hit(Point::ZERO, 30.0, Point::new(50.0, 0.0), 20.0));
        assert!(!circles_hit(Point::new(f64::NAN, 0.0), 30.0, Point::ZERO, 20.0));
    }

    #[test]
    fn bubbles() {
        // 5.8 Bubbles
        let mut ball = Body::new(395.0, 200.0, 30.0);
        assert!(spring_off(&mut ball, Point::new(275.0, 200.0), 130.0, 0.2));
        assert!((ball.vel.x - 2.0).abs() < 1e-12 && ball.vel.y.abs() < 1e-12);
        let mut far = Body::new(500.0, 200.0, 30.0);
        assert!(!spring_off(&mut far, Point::new(275.0, 200.0), 130.0, 0.2));
        // 5.8 Bubbles2: a = (0.3, 0.4)
        let mut b0 = Body::new(100.0, 100.0, 30.0);
        let mut b1 = Body::new(130.0, 140.0, 30.0);
        assert!(spring_apart(&mut b0, &mut b1, 0.05));
        assert!((b1.vel.x - 0.3).abs() < 1e-12 && (b1.vel.y - 0.4).abs() < 1e-12);
        assert!((b0.vel.x + 0.3).abs() < 1e-12 && (b0.vel.y + 0.4).abs() < 1e-12);
        // the trig-free form gives the same target within rounding
        let (dx, dy) = (30.0f64, 40.0f64);
        let d = (dx * dx + dy * dy).sqrt();
        assert!(
            (100.0 + dx / d * 60.0 - 136.0).abs() < 1e-12
                && (100.0 + dy / d * 60.0 - 148.0).abs() < 1e-12
        );
        // coincident balls: finite push to the right
        let mut c0 = Body::new(10.0, 10.0, 5.0);
        let mut c1 = Body::new(10.0, 10.0, 5.0);
        assert!(spring_apart(&mut c0, &mut c1, 0.1));
        assert!(c0.vel.is_finite() && c1.vel.x > 0.0);
    }
}
