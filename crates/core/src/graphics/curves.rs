//! The book's curve helpers: a quadratic through a chosen point, and three ways to chain
//! quadratics through a list of points (chapter 4's MultiCurves1–3).

use super::Graphics;
use crate::geom::Point;

/// The control point that makes the quadratic from `p0` to `p2` pass through `through` at
/// its middle (t = ½): `2·through − (p0 + p2)/2`. Non-finite input gives a
/// non-finite point, which `curve_to` then drops.
pub fn control_point_through(p0: Point, through: Point, p2: Point) -> Point {
    Point::new(through.x * 2.0 - (p0.x + p2.x) / 2.0, through.y * 2.0 - (p0.y + p2.y) / 2.0)
}

impl Graphics {
    /// A quadratic from the pen to (x, y) that passes through (tx, ty) halfway along,
    /// the book's "curve through a point". Dropped if any number is not finite.
    pub fn curve_through(&mut self, tx: f64, ty: f64, x: f64, y: f64) {
        let c = control_point_through(self.pen(), Point::new(tx, ty), Point::new(x, y));
        self.curve_to(c.x, c.y, x, y);
    }

    /// The naive chain (MultiCurves1): `move_to(p[0])`, then `curve_to(p[i], p[i+1])` for
    /// i = 1, 3, 5…, so the curves meet at the even points with visible kinks.
    ///
    /// Needs an odd count of at least 3; with an even count the last point has no partner
    /// and is left out, as the book's loop would read past the end. Fewer than 3 points
    /// draws nothing.
    pub fn multi_curve_naive(&mut self, points: &[Point]) {
        if points.len() < 3 {
            return;
        }
        self.move_to(points[0].x, points[0].y);
        for pair in points[1..].chunks_exact(2) {
            self.curve_to(pair[0].x, pair[0].y, pair[1].x, pair[1].y);
        }
    }

    /// The smooth open chain (MultiCurves2): from `p[0]`, each inner point is a control point
    /// and the curves meet at the midpoints between controls, so the joins are
    /// tangent-continuous; the last curve ends exactly at the last point. n − 2 curves
    /// (chapter 4). Fewer than 3 points draws nothing.
    pub fn multi_curve_smooth(&mut self, points: &[Point]) {
        let n = points.len();
        if n < 3 {
            return;
        }
        self.move_to(points[0].x, points[0].y);
        for i in 1..n - 2 {
            let m = Point::interpolate(points[i], points[i + 1], 0.5);
            self.curve_to(points[i].x, points[i].y, m.x, m.y);
        }
        let (c, e) = (points[n - 2], points[n - 1]);
        self.curve_to(c.x, c.y, e.x, e.y);
    }

    /// The smooth closed loop (MultiCurves3): starts at the midpoint of the last and first
    /// points, uses every point as a control point and returns to the start, n curves
    /// (chapter 4). Fewer than 3 points draws nothing.
    pub fn multi_curve_closed(&mut self, points: &[Point]) {
        let n = points.len();
        if n < 3 {
            return;
        }
        let start = Point::interpolate(points[0], points[n - 1], 0.5);
        self.move_to(start.x, start.y);
        for i in 0..n - 1 {
            let m = Point::interpolate(points[i], points[i + 1], 0.5);
            self.curve_to(points[i].x, points[i].y, m.x, m.y);
        }
        let c = points[n - 1];
        self.curve_to(c.x, c.y, start.x, start.y);
    }
}
