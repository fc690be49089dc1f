//! Contours of the drawing model as tiny-skia paths.

use kinetica_core::Point;
use kinetica_core::graphics::{Contour, PathSegment};
use tiny_skia::{Path, PathBuilder};

/// Builds one path from `contours`, mapping every point through `map`.
///
/// `close_all` closes every contour (fills); otherwise only contours that return exactly to
/// their start are closed, so strokes join there and cap elsewhere. Contours without
/// segments draw nothing and are left out. `None` when nothing remains or a mapped point is
/// not finite.
pub(crate) fn build(
    contours: &[Contour],
    close_all: bool,
    map: impl Fn(Point) -> Point,
) -> Option<Path> {
    let mut pb = PathBuilder::new();
    let f = |p: Point| {
        let q = map(p);
        (q.x as f32, q.y as f32)
    };
    for c in contours.iter().filter(|c| !c.segments.is_empty()) {
        let (x, y) = f(c.start);
        pb.move_to(x, y);
        for s in &c.segments {
            match *s {
                PathSegment::Line { to } => {
                    let (x, y) = f(to);
                    pb.line_to(x, y);
                }
                PathSegment::Quad { ctrl, to } => {
                    let ((cx, cy), (x, y)) = (f(ctrl), f(to));
                    pb.quad_to(cx, cy, x, y);
                }
                PathSegment::Cubic { ctrl1, ctrl2, to } => {
                    let ((ax, ay), (bx, by), (x, y)) = (f(ctrl1), f(ctrl2), f(to));
                    pb.cubic_to(ax, ay, bx, by, x, y);
                }
            }
        }
        if close_all || c.is_closed() {
            pb.close();
        }
    }
    pb.finish()
}
