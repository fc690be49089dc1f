//! Stand-in for `crate::graphics::Graphics` until the graphics branch is merged: the same
//! signatures, with only circles, ellipses and rectangles hit-testable.

use crate::geom::{Point, Rectangle};

#[derive(Debug, Clone, Copy)]
enum Prim {
    Ellipse { cx: f64, cy: f64, rx: f64, ry: f64 },
    Rect(Rectangle),
}

/// Minimal drawing surface with the contract of the real `Graphics`.
#[derive(Debug, Clone, Default)]
pub struct Graphics {
    version: u64,
    fills: Vec<Prim>,
    points: Vec<(Point, f64)>,
    pen: Point,
    thickness: Option<f64>,
    filling: bool,
}

impl Graphics {
    /// Empty graphics.
    pub fn new() -> Self {
        Graphics::default()
    }
    /// Bumped on every change.
    pub fn version(&self) -> u64 {
        self.version
    }
    /// Nothing drawn.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
    /// Bounds with strokes.
    pub fn bounds(&self) -> Option<Rectangle> {
        let mut out: Option<Rectangle> = None;
        for &(p, t) in &self.points {
            let r = Rectangle::new(p.x - t / 2.0, p.y - t / 2.0, t, t);
            out = Some(match out {
                None => r,
                Some(o) => Rectangle::from_edges(
                    o.left().min(r.left()),
                    o.top().min(r.top()),
                    o.right().max(r.right()),
                    o.bottom().max(r.bottom()),
                ),
            });
        }
        out
    }
    /// Bounds without strokes.
    pub fn rect(&self) -> Option<Rectangle> {
        Rectangle::from_points(self.points.iter().map(|p| p.0))
    }
    /// Exact hit on fills.
    pub fn hit_test(&self, p: Point) -> bool {
        self.fills.iter().any(|f| match *f {
            Prim::Ellipse { cx, cy, rx, ry } => {
                let (dx, dy) = ((p.x - cx) / rx, (p.y - cy) / ry);
                dx * dx + dy * dy <= 1.0
            }
            Prim::Rect(r) => r.contains_point(p),
        })
    }
    fn touch(&mut self, p: Point) {
        self.version += 1;
        let t = self.thickness.unwrap_or(0.0);
        self.points.push((p, t));
    }
    /// Clears everything.
    pub fn clear(&mut self) {
        *self = Graphics { version: self.version + 1, ..Graphics::default() };
    }
    /// Sets the line style.
    pub fn line_style(&mut self, thickness: f64, _color: u32, _alpha: f64) {
        self.thickness = Some(thickness.max(0.0));
    }
    /// Starts a fill.
    pub fn begin_fill(&mut self, _color: u32, _alpha: f64) {
        self.filling = true;
    }
    /// Ends a fill.
    pub fn end_fill(&mut self) {
        self.filling = false;
    }
    /// Moves the pen.
    pub fn move_to(&mut self, x: f64, y: f64) {
        self.pen = Point::new(x, y);
    }
    /// Line to.
    pub fn line_to(&mut self, x: f64, y: f64) {
        let pen = self.pen;
        self.touch(pen);
        self.pen = Point::new(x, y);
        self.touch(self.pen);
    }
    /// Curve to.
    pub fn curve_to(&mut self, cx: f64, cy: f64, x: f64, y: f64) {
        self.touch(Point::new(cx, cy));
        self.line_to(x, y);
    }
    /// Rectangle.
    pub fn draw_rect(&mut self, x: f64, y: f64, w: f64, h: f64) {
        if self.filling {
            self.fills.push(Prim::Rect(Rectangle::new(x, y, w, h)));
        }
        self.touch(Point::new(x, y));
        self.touch(Point::new(x + w, y + h));
    }
    /// Circle.
    pub fn draw_circle(&mut self, x: f64, y: f64, r: f64) {
        self.draw_ellipse(x - r, y - r, 2.0 * r, 2.0 * r);
    }
    /// Ellipse by its bounding box.
    pub fn draw_ellipse(&mut self, x: f64, y: f64, w: f64, h: f64) {
        if self.filling {
            let (rx, ry) = (w / 2.0, h / 2.0);
            self.fills.push(Prim::Ellipse { cx: x + rx, cy: y + ry, rx, ry });
        }
        self.touch(Point::new(x, y));
        self.touch(Point::new(x + w, y + h));
    }
}
