//! Flash drawing semantics, checked against chapter 4's examples and bad input.

use super::*;
use crate::geom::{Matrix, Point, Rectangle};

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y)
}

fn fills(g: &Graphics) -> Vec<&FillPath> {
    g.paths()
        .iter()
        .filter_map(|i| if let PathItem::Fill(f) = i { Some(f) } else { None })
        .collect()
}

fn strokes(g: &Graphics) -> Vec<&StrokePath> {
    g.paths()
        .iter()
        .filter_map(|i| if let PathItem::Stroke(s) = i { Some(s) } else { None })
        .collect()
}

fn near(a: Rectangle, b: Rectangle) -> bool {
    [(a.x, b.x), (a.y, b.y), (a.width, b.width), (a.height, b.height)]
        .iter()
        .all(|(u, v)| (u - v).abs() < 1e-9)
}

/// Area enclosed by a polyline (shoelace), positive when clockwise on screen.
fn area(points: &[Point]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum::<f64>()
        / 2.0
}

#[test]
fn new_is_empty_with_pen_at_origin() {
    let g = Graphics::new();
    assert!(g.is_empty());
    assert_eq!(g.pen(), Point::ZERO);
    assert_eq!(g.bounds(), None);
    assert_eq!(g.rect(), None);
    assert!(!g.hit_test(Point::ZERO));
    assert!(g.current_line_style().is_none());
    assert!(g.current_fill().is_none());
}

#[test]
fn clear_resets_everything() {
    // Chapter 4: clear() forgets the commands and the line style and puts the pen at (0, 0).
    let mut g = Graphics::new();
    g.line_style(2.0, 0xFF0000, 1.0);
    g.begin_fill(0x00FF00, 1.0);
    g.move_to(10.0, 10.0);
    g.line_to(50.0, 50.0);
    assert!(!g.is_empty());
    g.clear();
    assert!(g.paths().is_empty());
    assert!(g.current_line_style().is_none());
    assert!(g.current_fill().is_none());
    assert_eq!(g.pen(), Point::ZERO);
    assert_eq!(g.bounds(), None);
    g.line_to(100.0, 100.0);
    assert!(g.is_empty(), "no line style after clear: nothing visible");
    assert_eq!(g.pen(), p(100.0, 100.0));
    assert!(!g.hit_test(p(50.0, 50.0)));
}

#[test]
fn first_line_starts_at_origin() {
    // Chapter 4: a first lineTo draws from (0, 0).
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.line_to(100.0, 100.0);
    let s = strokes(&g);
    assert_eq!(s.len(), 1);
    assert_eq!(s[0].contours.len(), 1);
    assert_eq!(s[0].contours[0].start, Point::ZERO);
    assert_eq!(s[0].contours[0].segments, vec![PathSegment::Line { to: p(100.0, 100.0) }]);
    assert_eq!(g.rect(), Some(Rectangle::new(0.0, 0.0, 100.0, 100.0)));
    assert!(g.hit_test(p(50.0, 50.0)));
    assert!(!g.hit_test(p(50.0, 52.0)));
}

#[test]
fn line_style_one_is_black_opaque_one_pixel() {
    // Chapter 4: lineStyle(1) is 1 px, black, opaque.
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    let s = g.current_line_style().unwrap();
    assert_eq!((s.thickness, s.color, s.alpha), (1.0, 0x000000, 1.0));
    assert_eq!(*s, LineStyle::new(1.0, 0, 1.0));
}

#[test]
fn zero_or_negative_thickness_is_a_hairline() {
    // Chapter 4: the stroke is recorded as a hairline (thickness 0), which renderers keep at 1 px
    // under any scale; locally it counts 1 unit wide.
    for t in [0.0, -3.0] {
        let mut g = Graphics::new();
        g.line_style(t, 0, 1.0);
        g.line_to(100.0, 0.0);
        let s = strokes(&g);
        assert!(s[0].style.is_hairline());
        assert_eq!(g.bounds(), Some(Rectangle::new(-0.5, -0.5, 101.0, 1.0)));
        assert!(g.hit_test(p(50.0, 0.5)));
        assert!(!g.hit_test(p(50.0, 0.6)));
    }
}

#[test]
fn thickness_is_rounded_and_clamped() {
    let mut g = Graphics::new();
    // Flash keeps whole twips: 2.63 is 2.65 px.
    g.line_style(2.63, 0, 1.0);
    assert_eq!(g.current_line_style().unwrap().thickness, 2.65);
    g.line_style(1000.0, 0, 1.0);
    assert_eq!(g.current_line_style().unwrap().thickness, 255.0);
    g.line_style(f64::INFINITY, 0, 1.0);
    assert_eq!(g.current_line_style().unwrap().thickness, 255.0);
    g.line_to(0.0, 100.0);
    assert_eq!(g.bounds(), Some(Rectangle::new(-127.5, -127.5, 255.0, 355.0)));
    assert_eq!(g.rect(), Some(Rectangle::new(0.0, 0.0, 0.0, 100.0)));
}

#[test]
fn no_line_style_means_invisible_lines() {
    // Chapter 4: lineStyle() without a width makes later lines invisible.
    let mut g = Graphics::new();
    g.line_to(100.0, 0.0);
    assert!(g.is_empty());
    g.line_style(1.0, 0, 1.0);
    g.clear_line_style();
    g.line_to(100.0, 100.0);
    assert!(g.is_empty());
    g.line_style(f64::NAN, 0, 1.0);
    assert!(g.current_line_style().is_none(), "NaN thickness = lineStyle() with no width");
    g.line_to(0.0, 0.0);
    assert!(g.is_empty());
    assert_eq!(g.pen(), Point::ZERO);
}

#[test]
fn begin_fill_alpha_rules() {
    // Chapter 4: Flash's default alpha is 1; NaN (an argument left out) gives 1 as well.
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, f64::NAN);
    assert_eq!(g.current_fill(), Some(&Fill::Solid { color: 0xFF0000, alpha: 1.0 }));
    g.begin_fill(0xFFFF_0000, 5.0);
    assert_eq!(g.current_fill(), Some(&Fill::Solid { color: 0xFF0000, alpha: 1.0 }));
    g.begin_fill(0x123456, -0.5);
    assert_eq!(g.current_fill(), Some(&Fill::Solid { color: 0x123456, alpha: 0.0 }));
}

#[test]
fn end_fill_closes_with_current_line_style() {
    // Chapter 4: endFill closes the fill and strokes the closing edge.
    let mut g = Graphics::new();
    g.line_style(1.0, 0x000000, 1.0);
    g.begin_fill(0xFF0000, 1.0);
    g.move_to(0.0, 0.0);
    g.line_to(100.0, 0.0);
    g.line_to(100.0, 100.0);
    g.line_style(5.0, 0x0000FF, 1.0);
    g.end_fill();
    let f = fills(&g);
    assert_eq!(f.len(), 1);
    assert_eq!(f[0].contours[0].segments.last(), Some(&PathSegment::Line { to: p(0.0, 0.0) }));
    assert!(f[0].contours[0].is_closed());
    let s = strokes(&g);
    assert_eq!(s.len(), 2);
    assert_eq!(s[0].style.thickness, 1.0);
    assert_eq!(s[0].contours[0].segments.len(), 2);
    assert_eq!(s[1].style.color, 0x0000FF);
    assert_eq!(s[1].contours[0].start, p(100.0, 100.0));
    assert_eq!(s[1].contours[0].segments, vec![PathSegment::Line { to: p(0.0, 0.0) }]);
    assert_eq!(g.pen(), Point::ZERO);
    // The triangle is filled: below the diagonal y = x, and not above it.
    assert!(g.hit_test(p(80.0, 20.0)));
    assert!(!g.hit_test(p(20.0, 60.0)));
    assert!(g.current_fill().is_none());
}

#[test]
fn closed_shape_gets_no_extra_closing_line() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_fill(0xFF0000, 1.0);
    g.draw_rect(0.0, 0.0, 10.0, 10.0);
    g.end_fill();
    assert_eq!(fills(&g)[0].contours[0].segments.len(), 4);
    assert_eq!(strokes(&g)[0].contours[0].segments.len(), 4);
}

#[test]
fn new_fill_ends_the_previous_one() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_fill(0xFF0000, 1.0);
    g.line_to(100.0, 0.0);
    g.line_to(100.0, 100.0);
    g.begin_fill(0x00FF00, 1.0);
    g.line_to(200.0, 0.0);
    g.end_fill();
    let f = fills(&g);
    assert_eq!(f.len(), 2);
    assert_eq!(f[0].fill, Fill::Solid { color: 0xFF0000, alpha: 1.0 });
    assert_eq!(f[0].contours[0].segments.last(), Some(&PathSegment::Line { to: p(0.0, 0.0) }));
    // The second fill starts where the pen was after the first closed: (0, 0).
    assert_eq!(f[1].contours[0].start, p(0.0, 0.0));
    assert_eq!(f[1].contours[0].segments.len(), 2);
    // Paint order: fill 1, its stroke, fill 2, its stroke.
    let kinds: Vec<bool> = g.paths().iter().map(|i| matches!(i, PathItem::Fill(_))).collect();
    assert_eq!(kinds, vec![true, false, true, false]);
}

#[test]
fn strokes_begun_before_a_fill_paint_above_it() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.line_to(10.0, 0.0);
    g.begin_fill(0xFF0000, 1.0);
    g.line_to(10.0, 10.0);
    g.end_fill();
    let kinds: Vec<bool> = g.paths().iter().map(|i| matches!(i, PathItem::Fill(_))).collect();
    assert_eq!(kinds, vec![false, true, false]);
}

#[test]
fn move_to_inside_a_fill_starts_a_new_contour() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_fill(0xFF0000, 1.0);
    g.line_to(10.0, 0.0);
    g.line_to(10.0, 10.0);
    g.move_to(20.0, 20.0);
    g.line_to(30.0, 20.0);
    g.line_to(30.0, 30.0);
    g.end_fill();
    let f = fills(&g);
    assert_eq!(f[0].contours.len(), 2);
    // Only the last contour gets the stroked closing line from end_fill.
    let s = strokes(&g);
    assert_eq!(s[0].contours[0].segments.len(), 2);
    assert_eq!(s[0].contours[1].segments.len(), 3);
    // Both triangles fill.
    assert!(g.hit_test(p(8.0, 2.0)));
    assert!(g.hit_test(p(28.0, 22.0)));
    assert!(!g.hit_test(p(15.0, 15.0)));
}

#[test]
fn unended_fill_counts_as_closed() {
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, 1.0);
    g.line_to(100.0, 0.0);
    g.line_to(100.0, 100.0);
    assert!(g.hit_test(p(80.0, 20.0)));
    assert!(!g.hit_test(p(20.0, 80.0)));
}

#[test]
fn pentagram_leaves_its_centre_unfilled() {
    // Chapter 4: even-odd filling leaves a pentagram's centre empty.
    let pts: Vec<Point> = (0..5)
        .map(|i| {
            let a = -std::f64::consts::FRAC_PI_2 + i as f64 * 4.0 * std::f64::consts::PI / 5.0;
            p(100.0 * a.cos(), 100.0 * a.sin())
        })
        .collect();
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, 1.0);
    g.move_to(pts[0].x, pts[0].y);
    for q in &pts[1..] {
        g.line_to(q.x, q.y);
    }
    g.end_fill();
    assert!(!g.hit_test(p(0.0, 0.0)));
    assert!(g.hit_test(p(0.0, -70.0)));
    // The same star through draw_path with non-zero winding fills its centre.
    let mut h = Graphics::new();
    h.begin_fill(0xFF0000, 1.0);
    let cmds: Vec<GraphicsPathCommand> = std::iter::once(GraphicsPathCommand::MoveTo)
        .chain(std::iter::repeat_n(GraphicsPathCommand::LineTo, 4))
        .collect();
    let data: Vec<f64> = pts.iter().flat_map(|q| [q.x, q.y]).collect();
    h.draw_path(&cmds, &data, FillRule::NonZero);
    assert_eq!(fills(&h)[0].rule, FillRule::NonZero);
    assert!(h.hit_test(p(0.0, 0.0)));
    h.draw_path(&[], &[], FillRule::EvenOdd);
    assert!(!h.hit_test(p(0.0, 0.0)), "the last winding given applies to the whole fill");
}

#[test]
fn curve_to_is_a_quadratic_that_misses_its_control() {
    // Chapter 4: curveTo does not pass through its control point; B(½) gets halfway to it.
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.move_to(100.0, 200.0);
    g.curve_to(200.0, 0.0, 300.0, 200.0);
    let c = &strokes(&g)[0].contours[0];
    assert_eq!(c.start, p(100.0, 200.0));
    let seg = c.segments[0];
    assert_eq!(seg, PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) });
    assert_eq!(seg.point_at(c.start, 0.5), p(200.0, 100.0));
    assert!(g.hit_test(p(200.0, 100.0)));
    assert!(!g.hit_test(p(200.0, 0.0)));
    // True extrema: the top is y = 100, not the control point's 0.
    assert_eq!(g.rect(), Some(Rectangle::new(100.0, 100.0, 200.0, 100.0)));
    assert_eq!(g.bounds(), Some(Rectangle::new(99.5, 99.5, 201.0, 101.0)));
}

#[test]
fn curve_through_a_point() {
    // Chapter 4: the control point 2·t − (p0 + p2)/2 puts the curve through t.
    let c = control_point_through(p(100.0, 200.0), p(200.0, 100.0), p(300.0, 200.0));
    assert_eq!(c, p(200.0, 0.0));
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.move_to(100.0, 200.0);
    g.curve_through(200.0, 100.0, 300.0, 200.0);
    let contour = &strokes(&g)[0].contours[0];
    assert_eq!(contour.segments[0], PathSegment::Quad { ctrl: p(200.0, 0.0), to: p(300.0, 200.0) });
    assert_eq!(contour.segments[0].point_at(contour.start, 0.5), p(200.0, 100.0));
    // Any target: B(½) is the target.
    let (p0, t, p2) = (p(-3.0, 7.5), p(12.25, -40.0), p(9.0, 1.0));
    let c = control_point_through(p0, t, p2);
    assert_eq!(PathSegment::Quad { ctrl: c, to: p2 }.point_at(p0, 0.5), t);
    g.curve_through(f64::NAN, 0.0, 1.0, 1.0);
    assert_eq!(g.pen(), p(300.0, 200.0));
}

fn nine_points() -> Vec<Point> {
    [
        (10, 300),
        (60, 120),
        (120, 250),
        (170, 40),
        (230, 200),
        (280, 90),
        (330, 310),
        (380, 60),
        (420, 220),
    ]
    .iter()
    .map(|&(x, y)| p(f64::from(x), f64::from(y)))
    .collect()
}

#[test]
fn multi_curve_naive_joins_at_even_points() {
    // Chapter 4: MultiCurves1 with 9 points: one moveTo and 4 curveTo's.
    let pts = nine_points();
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.multi_curve_naive(&pts);
    let s = strokes(&g);
    assert_eq!(s[0].contours.len(), 1);
    let c = &s[0].contours[0];
    assert_eq!(c.start, pts[0]);
    assert_eq!(c.segments.len(), 4);
    for (k, seg) in c.segments.iter().enumerate() {
        assert_eq!(*seg, PathSegment::Quad { ctrl: pts[2 * k + 1], to: pts[2 * k + 2] });
    }
    // An even count drops the unpaired last point; fewer than 3 draws nothing.
    let mut h = Graphics::new();
    h.line_style(1.0, 0, 1.0);
    h.multi_curve_naive(&pts[..8]);
    assert_eq!(strokes(&h)[0].contours[0].segments.len(), 3);
    let v = h.version();
    h.multi_curve_naive(&pts[..2]);
    assert_eq!(h.version(), v);
}

#[test]
fn multi_curve_smooth_is_tangent_continuous() {
    // Chapter 4: MultiCurves2 with 9 points: one moveTo and 7 curveTo's through the midpoints.
    let pts = nine_points();
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.multi_curve_smooth(&pts);
    let c = &strokes(&g)[0].contours[0];
    assert_eq!(strokes(&g)[0].contours.len(), 1);
    assert_eq!(c.start, pts[0]);
    assert_eq!(c.segments.len(), 7);
    let ctrl =
        |s: &PathSegment| if let PathSegment::Quad { ctrl, .. } = s { *ctrl } else { panic!() };
    for k in 0..6 {
        let mid = Point::interpolate(pts[k + 1], pts[k + 2], 0.5);
        assert_eq!(c.segments[k].end(), mid);
        // The join lies on the line between the two neighbouring control points.
        let (a, b) = (ctrl(&c.segments[k]), ctrl(&c.segments[k + 1]));
        let cross = (b.x - a.x) * (mid.y - a.y) - (b.y - a.y) * (mid.x - a.x);
        assert!(cross.abs() < 1e-9);
    }
    assert_eq!(c.segments[6].end(), pts[8]);
    let mut h = Graphics::new();
    h.line_style(1.0, 0, 1.0);
    h.multi_curve_smooth(&pts[..3]);
    assert_eq!(strokes(&h)[0].contours[0].segments.len(), 1);
    h.multi_curve_smooth(&[]);
}

#[test]
fn multi_curve_closed_returns_to_its_start() {
    // Chapter 4: MultiCurves3 with 9 points: 9 curveTo's, closed at mid(p0, p8).
    let pts = nine_points();
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.multi_curve_closed(&pts);
    let c = &strokes(&g)[0].contours[0];
    let start = Point::interpolate(pts[0], pts[8], 0.5);
    assert_eq!(c.start, start);
    assert_eq!(c.segments.len(), 9);
    assert_eq!(c.segments[8].end(), start);
    assert!(c.is_closed());
}

#[test]
fn draw_ellipse_uses_the_top_left_box() {
    // Chapter 4: drawEllipse(100, 100, 100, 100) fills the circle of radius 50 around (150, 150).
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, 1.0);
    g.draw_ellipse(100.0, 100.0, 100.0, 100.0);
    g.end_fill();
    assert!(g.hit_test(p(150.0, 150.0)));
    assert!(!g.hit_test(p(105.0, 105.0)));
    assert!(g.hit_test(p(100.5, 150.0)));
    assert!(!g.hit_test(p(99.5, 150.0)));
    assert!(near(g.rect().unwrap(), Rectangle::new(100.0, 100.0, 100.0, 100.0)));
    assert!(near(g.bounds().unwrap(), Rectangle::new(100.0, 100.0, 100.0, 100.0)));
    let f = fills(&g);
    assert_eq!(f[0].contours.len(), 1);
    assert_eq!(f[0].contours[0].segments.len(), 8);
    assert!(f[0].contours[0].is_closed());
    assert_eq!(g.pen(), p(200.0, 150.0));
}

#[test]
fn circle_is_eight_quads_close_to_round() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_circle(0.0, 0.0, 50.0);
    let c = &fills(&g)[0].contours[0];
    assert_eq!(c.segments.len(), 8);
    assert!(c.segments.iter().all(|s| matches!(s, PathSegment::Quad { .. })));
    assert_eq!(c.start, p(50.0, 0.0));
    // A 45° quadratic bulges at most r·((cos 22.5° + 1/cos 22.5°)/2 − 1) ≈ 0.16 outwards.
    for q in c.flatten(0.001) {
        let d = q.length() - 50.0;
        assert!((-1e-9..0.16).contains(&d), "{q:?}");
    }
    assert!(near(g.rect().unwrap(), Rectangle::new(-50.0, -50.0, 100.0, 100.0)));
    let mut h = Graphics::new();
    h.begin_fill(0, 1.0);
    h.draw_circle(0.0, 0.0, -50.0);
    assert_eq!(h.rect(), g.rect(), "a negative radius draws the same circle");
}

#[test]
fn draw_rect_outline_only() {
    // Chapter 4: an outline at (−50, −50) 100×100, no fill: the centre is not part of the shape.
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.draw_rect(-50.0, -50.0, 100.0, 100.0);
    assert_eq!(g.rect(), Some(Rectangle::new(-50.0, -50.0, 100.0, 100.0)));
    assert_eq!(g.bounds(), Some(Rectangle::new(-50.5, -50.5, 101.0, 101.0)));
    let mut world = g.rect().unwrap();
    world.offset(60.0, 60.0);
    assert_eq!((world.left(), world.right()), (10.0, 110.0));
    assert!(!g.hit_test(p(0.0, 0.0)));
    assert!(g.hit_test(p(-50.0, 0.0)));
    assert!(g.hit_test(p(50.4, 20.0)));
    assert!(!g.hit_test(p(50.6, 20.0)));
    assert_eq!(g.pen(), p(-50.0, -50.0));
}

#[test]
fn draw_rect_negative_size_mirrors() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_rect(10.0, 10.0, -20.0, -30.0);
    assert_eq!(g.rect(), Some(Rectangle::new(-10.0, -20.0, 20.0, 30.0)));
    assert!(g.hit_test(p(0.0, 0.0)));
}

#[test]
fn arrow_polygon_area_and_bounds() {
    // Chapter 4: the arrow: area 5000 px², bounds [−50, 50]², tip on +x.
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_fill(0xFFFF00, 1.0);
    g.move_to(-50.0, -25.0);
    for (x, y) in [
        (0.0, -25.0),
        (0.0, -50.0),
        (50.0, 0.0),
        (0.0, 50.0),
        (0.0, 25.0),
        (-50.0, 25.0),
        (-50.0, -25.0),
    ] {
        g.line_to(x, y);
    }
    g.end_fill();
    let poly = fills(&g)[0].contours[0].flatten(0.1);
    assert_eq!(area(&poly[..poly.len() - 1]).abs(), 5000.0);
    assert_eq!(g.rect(), Some(Rectangle::new(-50.0, -50.0, 100.0, 100.0)));
    assert!(g.hit_test(p(49.0, 0.0)), "tip points to +x");
    assert!(!g.hit_test(p(-49.0, 40.0)));
}

#[test]
fn round_rect_corners() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_round_rect(0.0, 0.0, 100.0, 60.0, 20.0, None);
    let c = &fills(&g)[0].contours[0];
    assert_eq!(c.segments.len(), 12);
    assert!(c.is_closed());
    assert_eq!(c.start, p(10.0, 0.0));
    assert!(near(g.rect().unwrap(), Rectangle::new(0.0, 0.0, 100.0, 60.0)));
    assert!(!g.hit_test(p(0.5, 0.5)), "the corner is cut");
    assert!(g.hit_test(p(50.0, 0.5)));
    assert!(g.hit_test(p(5.0, 5.0)));
    // NaN height means "same as the width"; oversize corners clamp to the rectangle.
    let mut h = Graphics::new();
    h.begin_fill(0, 1.0);
    h.draw_round_rect(0.0, 0.0, 100.0, 60.0, 20.0, Some(f64::NAN));
    assert_eq!(h.paths(), g.paths());
    let mut e = Graphics::new();
    e.begin_fill(0, 1.0);
    e.draw_round_rect(0.0, 0.0, 100.0, 100.0, 500.0, Some(500.0));
    let mut circle = Graphics::new();
    circle.begin_fill(0, 1.0);
    circle.draw_ellipse(0.0, 0.0, 100.0, 100.0);
    assert!(near(e.rect().unwrap(), circle.rect().unwrap()));
    assert!(!e.hit_test(p(10.0, 10.0)));
    // Zero corners are a plain rectangle.
    let mut r = Graphics::new();
    r.begin_fill(0, 1.0);
    r.draw_round_rect(0.0, 0.0, 10.0, 10.0, 0.0, None);
    let mut plain = Graphics::new();
    plain.begin_fill(0, 1.0);
    plain.draw_rect(0.0, 0.0, 10.0, 10.0);
    assert_eq!(r.paths(), plain.paths());
}

#[test]
fn cubic_curve_to_records_and_bounds() {
    let mut g = Graphics::new();
    g.line_style(2.0, 0, 1.0);
    g.cubic_curve_to(100.0, 100.0, -100.0, 100.0, 0.0, 0.0);
    let c = &strokes(&g)[0].contours[0];
    assert_eq!(c.segments.len(), 1);
    let r = g.rect().unwrap();
    assert!((r.height - 75.0).abs() < 1e-9 && r.y == 0.0);
    assert!(g.hit_test(p(0.0, 75.5)));
    assert!(!g.hit_test(p(0.0, 76.5)));
}

#[test]
fn mismatched_gradient_gives_no_fill() {
    // Chapter 4: three colours and two alphas: no fill, no error, stroke untouched.
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFFFFFF, 0x0000FF, 0xFF0000],
        &[1.0, 1.0],
        &[0.0, 128.0, 255.0],
        &GradientOptions::default(),
    );
    assert!(g.current_fill().is_none());
    g.draw_rect(0.0, 0.0, 100.0, 100.0);
    g.end_fill();
    assert!(fills(&g).is_empty());
    assert_eq!(strokes(&g).len(), 1);
    assert!(!g.hit_test(p(50.0, 50.0)));
    // It also ends a fill in progress.
    let mut h = Graphics::new();
    h.begin_fill(0, 1.0);
    h.line_to(10.0, 0.0);
    h.line_to(10.0, 10.0);
    h.begin_gradient_fill(GradientType::Radial, &[1], &[], &[], &GradientOptions::default());
    assert_eq!(fills(&h)[0].contours[0].segments.len(), 3);
    h.line_to(50.0, 50.0);
    assert_eq!(fills(&h).len(), 1);
}

#[test]
fn gradient_fill_is_recorded() {
    // Chapter 4: the matrix of createGradientBox(100,100,0,100,100) is kept as given.
    let m = Matrix::gradient_box(100.0, 100.0, 0.0, 100.0, 100.0);
    let mut g = Graphics::new();
    g.begin_gradient_fill(
        GradientType::Linear,
        &[0xFFFFFFFF, 0xFF0000],
        &[1.0, 1.0],
        &[0.0, 255.0],
        &GradientOptions::with_matrix(m),
    );
    g.draw_rect(100.0, 100.0, 100.0, 100.0);
    let Fill::Gradient(gr) = &fills(&g)[0].fill else { panic!("not a gradient") };
    assert_eq!(gr.matrix, m);
    assert_eq!(gr.matrix.a, 0.06103515625);
    assert_eq!(gr.stops[0].color, 0xFFFFFF);
    assert_eq!(gr.stops[1], GradientStop { ratio: 255, color: 0xFF0000, alpha: 1.0 });
}

#[test]
fn bitmap_fill_is_recorded() {
    let mut g = Graphics::new();
    g.begin_bitmap_fill(BitmapId(7), None, true, false);
    assert_eq!(
        g.current_fill(),
        Some(&Fill::Bitmap(BitmapFill {
            bitmap: BitmapId(7),
            matrix: Matrix::IDENTITY,
            repeat: true,
            smooth: false,
            uv: false
        }))
    );
    g.draw_rect(0.0, 0.0, 10.0, 10.0);
    assert!(g.hit_test(p(5.0, 5.0)));
    let bad = Matrix::new(f64::INFINITY, 0.0, 0.0, 1.0, 0.0, 0.0);
    g.begin_bitmap_fill(BitmapId(8), Some(bad), false, true);
    assert!(g.current_fill().is_none());
}

#[test]
fn line_gradient_style_paints_strokes() {
    let mut g = Graphics::new();
    let o = GradientOptions::default();
    g.line_gradient_style(GradientType::Linear, &[0, 0xFF], &[1.0, 1.0], &[0.0, 255.0], &o);
    assert!(g.current_line_style().is_none(), "ignored without a line style");
    g.line_style(4.0, 0x00FF00, 1.0);
    g.line_to(10.0, 0.0);
    g.line_gradient_style(GradientType::Linear, &[0, 0xFF], &[1.0, 1.0], &[0.0, 255.0], &o);
    g.line_to(20.0, 0.0);
    g.line_gradient_style(GradientType::Linear, &[0, 0xFF], &[1.0], &[0.0, 255.0], &o);
    g.line_to(30.0, 0.0);
    let s = strokes(&g);
    assert_eq!(s.len(), 2, "a mismatched gradient changes nothing");
    assert_eq!(s[0].paint, Fill::Solid { color: 0x00FF00, alpha: 1.0 });
    assert!(matches!(s[1].paint, Fill::Gradient(_)));
    assert_eq!(s[1].style.thickness, 4.0);
    assert_eq!(s[1].contours[0].segments.len(), 2);
}

#[test]
fn line_style_with_keeps_the_tail() {
    let mut g = Graphics::new();
    let style = LineStyle::new(3.0, 0xFF, 0.5)
        .with_caps(CapsStyle::Square)
        .with_joints(JointStyle::Miter)
        .with_miter_limit(10.0)
        .with_pixel_hinting(true)
        .with_scale_mode(LineScaleMode::None);
    g.line_style_with(style);
    g.line_to(1.0, 1.0);
    assert_eq!(strokes(&g)[0].style, style);
    let raw = LineStyle { thickness: -1.0, alpha: f64::NAN, ..style };
    g.line_style_with(raw);
    assert!(g.current_line_style().unwrap().is_hairline());
    assert_eq!(g.current_line_style().unwrap().alpha, 1.0);
}

#[test]
fn draw_path_commands_and_short_data() {
    use GraphicsPathCommand::*;
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.draw_path(
        &[MoveTo, LineTo, NoOp, CurveTo, WideLineTo, WideMoveTo, CubicCurveTo, LineTo],
        &[
            1.0, 1.0, // move
            5.0, 1.0, // line
            9.0, 1.0, 9.0, 5.0, // curve
            99.0, 99.0, 9.0, 9.0, // wide line
            99.0, 99.0, 20.0, 20.0, // wide move
            21.0, 20.0, 22.0, 21.0, 22.0, 22.0, // cubic
            30.0, // line: data runs out
        ],
        FillRule::EvenOdd,
    );
    let s = strokes(&g);
    assert_eq!(s[0].contours.len(), 2);
    assert_eq!(s[0].contours[0].start, p(1.0, 1.0));
    assert_eq!(
        s[0].contours[0].segments,
        vec![
            PathSegment::Line { to: p(5.0, 1.0) },
            PathSegment::Quad { ctrl: p(9.0, 1.0), to: p(9.0, 5.0) },
            PathSegment::Line { to: p(9.0, 9.0) },
        ]
    );
    assert_eq!(s[0].contours[1].start, p(20.0, 20.0));
    assert_eq!(s[0].contours[1].segments.len(), 1);
    assert_eq!(g.pen(), p(22.0, 22.0));
    // A non-finite command is dropped but its data consumed.
    g.draw_path(&[LineTo, LineTo], &[f64::NAN, 0.0, 40.0, 40.0], FillRule::EvenOdd);
    assert_eq!(g.pen(), p(40.0, 40.0));
    assert_eq!(GraphicsPathCommand::from_code(6), Some(CubicCurveTo));
    assert_eq!(GraphicsPathCommand::from_code(7), None);
    assert_eq!(GraphicsPathCommand::from_code(-1), None);
}

#[test]
fn draw_triangles_with_indices_and_culling() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    // A unit square of two triangles, one clockwise on screen and one anticlockwise.
    let v = [0.0, 0.0, 10.0, 0.0, 10.0, 10.0, 0.0, 10.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 3]), None, TriangleCulling::None).unwrap();
    assert_eq!(fills(&g)[0].contours.len(), 2);
    assert!(g.hit_test(p(8.0, 2.0)) && g.hit_test(p(2.0, 8.0)));
    let mut c = Graphics::new();
    c.begin_fill(0, 1.0);
    c.draw_triangles(&v, Some(&[0, 1, 2, 0, 3, 2]), None, TriangleCulling::Positive).unwrap();
    assert_eq!(fills(&c)[0].contours.len(), 1);
    assert!(!c.hit_test(p(8.0, 2.0)), "clockwise (0,1,2) culled");
    assert!(c.hit_test(p(2.0, 8.0)));
    let mut n = Graphics::new();
    n.begin_fill(0, 1.0);
    n.draw_triangles(&v, Some(&[0, 1, 2, 0, 3, 2]), None, TriangleCulling::Negative).unwrap();
    assert!(n.hit_test(p(8.0, 2.0)) && !n.hit_test(p(2.0, 8.0)));
    // Without indices, vertices go three at a time.
    let mut w = Graphics::new();
    w.begin_fill(0, 1.0);
    w.draw_triangles(&v[..6], None, None, TriangleCulling::None).unwrap();
    assert_eq!(fills(&w)[0].contours.len(), 1);
}

#[test]
fn draw_triangles_bad_input_is_an_error() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    let v0 = g.version();
    assert_eq!(
        g.draw_triangles(&[0.0, 0.0, 1.0], None, None, TriangleCulling::None),
        Err(GraphicsError::OddVertexData { len: 3 })
    );
    assert_eq!(
        g.draw_triangles(&[0.0; 8], None, None, TriangleCulling::None),
        Err(GraphicsError::IncompleteTriangle { count: 4 })
    );
    assert_eq!(
        g.draw_triangles(&[0.0; 6], Some(&[0, 1]), None, TriangleCulling::None),
        Err(GraphicsError::IncompleteTriangle { count: 2 })
    );
    let e = g.draw_triangles(&[0.0; 6], None, Some(&[0.0; 5]), TriangleCulling::None);
    assert_eq!(e, Err(GraphicsError::UvtLength { len: 5, vertices: 3 }));
    assert!(e.unwrap_err().to_string().contains("2 (u, v) or 3 (u, v, t)"));
    assert_eq!(g.version(), v0);
    assert!(g.is_empty());
    // Empty input is fine and draws nothing; a triangle with NaN is skipped.
    g.draw_triangles(&[], None, None, TriangleCulling::None).unwrap();
    g.draw_triangles(&[0.0, 0.0, f64::NAN, 0.0, 1.0, 1.0], None, None, TriangleCulling::None)
        .unwrap();
    assert!(g.is_empty());
}

#[test]
fn overlapping_triangles_do_not_cut_holes() {
    // Two triangles over the same square, wound opposite ways: each is filled solid, so
    // the overlap stays filled (even-odd would leave it empty, non-zero as drawn would too).
    let mut g = Graphics::new();
    g.begin_fill(0xFF0000, 1.0);
    let v = [0.0, 0.0, 10.0, 0.0, 10.0, 10.0, 0.0, 10.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 1]), None, TriangleCulling::None).unwrap();
    assert!(g.hit_test(p(8.0, 2.0)), "the doubly covered corner is inside");
    let f = fills(&g);
    assert_eq!(f.len(), 1);
    assert_eq!(f[0].rule, FillRule::NonZero);
    assert_eq!(f[0].contours.len(), 2);
    assert_eq!(g.rect(), Some(Rectangle::new(0.0, 0.0, 10.0, 10.0)));
    assert_eq!(g.pen(), p(0.0, 0.0));
}

#[test]
fn draw_triangles_stops_at_a_bad_index() {
    // Flash draws the triangles before the first index past the vertex list, then stops.
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.line_style(2.0, 0x0000FF, 1.0);
    let v = [0.0, 0.0, 10.0, 0.0, 10.0, 10.0, 0.0, 10.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 9, 3, 0, 2, 3]), None, TriangleCulling::None).unwrap();
    assert_eq!(fills(&g)[0].contours.len(), 1);
    assert!(g.hit_test(p(8.0, 2.0)));
    assert!(!g.hit_test(p(2.0, 8.0)), "nothing from the bad triangle on");
    let s = strokes(&g);
    assert_eq!(s.len(), 1, "the edges, above the fill");
    assert_eq!(s[0].contours.len(), 1);
    assert!(matches!(g.paths()[0], PathItem::Fill(_)));
    // Bounds know the triangle and its outline.
    assert_eq!(g.bounds(), Some(Rectangle::new(-1.0, -1.0, 12.0, 12.0)));
}

#[test]
fn uv_triangles_map_their_uv_corners() {
    let mut g = Graphics::new();
    g.begin_bitmap_fill(BitmapId(3), Some(Matrix::scaling(5.0, 5.0)), false, true);
    // The whole bitmap (uv 0..1) onto the square 20..60 by two triangles.
    let v = [20.0, 20.0, 60.0, 20.0, 60.0, 60.0, 20.0, 60.0];
    let uv = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
    g.draw_triangles(&v, Some(&[0, 1, 2, 0, 2, 3]), Some(&uv), TriangleCulling::None).unwrap();
    let f = fills(&g);
    assert_eq!(f.len(), 2, "one affine map per triangle");
    for fp in &f {
        let Fill::Bitmap(b) = &fp.fill else { panic!("a bitmap fill") };
        assert!(b.uv && !b.repeat && b.smooth);
        assert_eq!(b.matrix, Matrix::new(40.0, 0.0, 0.0, 40.0, 20.0, 20.0));
        // A 4×4 bitmap: its pixel (2, 2) is the square's centre.
        let m = b.pixel_matrix(4, 4).unwrap();
        assert_eq!(m.transform_point(p(2.0, 2.0)), p(40.0, 40.0));
        assert_eq!(b.pixel_matrix(0, 4), None);
    }
    // A rotated uv triangle: uv (1,0) at (0,0), (1,1) at (10,0), (0,0) at (0,10).
    let mut r = Graphics::new();
    r.begin_bitmap_fill(BitmapId(3), None, true, false);
    let uv = [1.0, 0.0, 1.0, 1.0, 0.0, 0.0];
    r.draw_triangles(&v[..6], None, None, TriangleCulling::None).unwrap();
    r.draw_triangles(&[0.0, 0.0, 10.0, 0.0, 0.0, 10.0], None, Some(&uv), TriangleCulling::None)
        .unwrap();
    let Fill::Bitmap(b) = &fills(&r)[1].fill else { panic!() };
    for (uv, xy) in [((1.0, 0.0), (0.0, 0.0)), ((1.0, 1.0), (10.0, 0.0)), ((0.0, 0.0), (0.0, 10.0))]
    {
        assert_eq!(b.matrix.transform_point(p(uv.0, uv.1)), p(xy.0, xy.1));
    }
    // Collinear uv corners have no map: no fill, but the call succeeds.
    let mut c = Graphics::new();
    c.begin_bitmap_fill(BitmapId(3), None, true, false);
    c.draw_triangles(&v[..6], None, Some(&[0.0, 0.0, 0.5, 0.5, 1.0, 1.0]), TriangleCulling::None)
        .unwrap();
    assert!(c.is_empty());
    // A solid fill ignores uv data.
    let mut s = Graphics::new();
    s.begin_fill(0, 1.0);
    s.draw_triangles(&v[..6], None, Some(&[0.0; 9]), TriangleCulling::None).unwrap();
    assert_eq!(fills(&s)[0].fill, Fill::solid(0, 1.0));
}

#[test]
fn uvt_triangles_are_perspective_correct() {
    // t = 1/z: the far corner (t = 0.25) is four times as far. Along the edge from the
    // near corner (uv 0, t 1) to the far one (uv 1, t 0.25), the screen midpoint shows
    // u = (0.5·0 + 0.5·0.25·1) / (0.5·1 + 0.5·0.25) = 0.2, not the affine 0.5.
    let mut g = Graphics::new();
    g.begin_bitmap_fill(BitmapId(1), None, false, false);
    let v = [0.0, 0.0, 80.0, 0.0, 0.0, 80.0];
    let uvt = [0.0, 0.0, 1.0, 1.0, 0.0, 0.25, 0.0, 1.0, 1.0];
    g.draw_triangles(&v, None, Some(&uvt), TriangleCulling::None).unwrap();
    let f = fills(&g);
    assert_eq!(f.len(), PERSPECTIVE_SPLITS * PERSPECTIVE_SPLITS);
    let probe = p(40.0, 0.0);
    let piece = f
        .iter()
        .find(|fp| {
            fp.contours[0].start == probe || fp.contours[0].segments_from().any(|(q, _)| q == probe)
        })
        .expect("a piece has a corner at the edge midpoint");
    let Fill::Bitmap(b) = &piece.fill else { panic!() };
    let uv = b.matrix.inverse().unwrap().transform_point(probe);
    assert!((uv.x - 0.2).abs() < 1e-12 && uv.y.abs() < 1e-12, "{uv:?}");
    assert!(g.hit_test(p(10.0, 10.0)) && !g.hit_test(p(60.0, 60.0)));
    // A corner at or behind the eye (t ≤ 0) is not filled.
    let mut b = Graphics::new();
    b.begin_bitmap_fill(BitmapId(1), None, false, false);
    let uvt = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0];
    b.draw_triangles(&v, None, Some(&uvt), TriangleCulling::None).unwrap();
    assert!(b.is_empty());
}

#[test]
fn round_rect_complex_has_four_radii() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    // Radii, not diameters: top-left 0 is square, bottom-right 40 is clamped to 25.
    g.draw_round_rect_complex(0.0, 0.0, 100.0, 50.0, 0.0, 10.0, 20.0, 40.0);
    g.end_fill();
    assert!(near(g.rect().unwrap(), Rectangle::new(0.0, 0.0, 100.0, 50.0)), "{:?}", g.rect());
    assert!(g.hit_test(p(0.5, 0.5)), "the square corner is filled to its tip");
    assert!(!g.hit_test(p(99.0, 1.0)), "the top-right corner is cut (radius 10)");
    assert!(g.hit_test(p(97.0, 8.0)));
    // Bottom-right radius 25: the corner's centre is (75, 25); (95, 45) lies outside it.
    assert!(!g.hit_test(p(95.0, 45.0)));
    assert!(g.hit_test(p(90.0, 40.0)));
    // Bottom-left radius 20, centre (20, 30): (3, 47) is outside, (8, 40) inside.
    assert!(!g.hit_test(p(3.0, 47.0)) && g.hit_test(p(8.0, 40.0)));
    let c = &fills(&g)[0].contours[0];
    assert!(c.is_closed());
    assert_eq!(c.start, p(0.0, 0.0));
    // Three round corners of two curves each, four sides.
    assert_eq!(c.segments.iter().filter(|s| matches!(s, PathSegment::Quad { .. })).count(), 6);
    assert_eq!(g.pen(), p(0.0, 0.0));
    // Bad input: non-finite size drops the call, bad radii are square corners.
    let mut h = Graphics::new();
    h.begin_fill(0, 1.0);
    h.draw_round_rect_complex(0.0, 0.0, f64::NAN, 5.0, 1.0, 1.0, 1.0, 1.0);
    assert!(h.is_empty());
    h.draw_round_rect_complex(0.0, 0.0, 10.0, 10.0, f64::NAN, -3.0, f64::INFINITY, 0.0);
    assert!(h.hit_test(p(0.1, 0.1)) && h.hit_test(p(9.9, 9.9)) && h.hit_test(p(0.1, 9.9)));
    // A negative width mirrors the box.
    let mut m = Graphics::new();
    m.begin_fill(0, 1.0);
    m.draw_round_rect_complex(10.0, 0.0, -10.0, 10.0, 2.0, 2.0, 2.0, 2.0);
    assert!(near(m.rect().unwrap(), Rectangle::new(0.0, 0.0, 10.0, 10.0)), "{:?}", m.rect());
}

#[test]
fn copy_from_copies_paths_and_state() {
    let mut src = Graphics::new();
    src.line_style(2.0, 0xFF0000, 1.0);
    src.begin_fill(0x00FF00, 1.0);
    src.move_to(0.0, 0.0);
    src.line_to(10.0, 0.0);
    src.line_to(10.0, 10.0);
    let mut dst = Graphics::new();
    dst.begin_fill(0, 1.0);
    dst.draw_rect(50.0, 50.0, 5.0, 5.0);
    let before = dst.version();
    dst.copy_from(&src);
    assert_ne!(dst.version(), before);
    assert_ne!(dst.version(), src.version(), "a version of its own");
    assert_eq!(dst.paths(), src.paths());
    assert_eq!(dst.pen(), p(10.0, 10.0));
    assert_eq!(dst.current_fill(), src.current_fill());
    assert_eq!(dst.current_line_style(), src.current_line_style());
    // Drawing goes on as in the source: end_fill closes the copied contour.
    dst.end_fill();
    src.end_fill();
    assert_eq!(dst.paths(), src.paths());
    assert!(!dst.hit_test(p(52.0, 52.0)), "the old drawing is gone");
}

#[test]
fn draw_path_codes_stop_at_an_unknown_code() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    // move, line, an unknown 9, then a line that must not run.
    g.draw_path_codes(&[1, 2, 9, 2], &[0.0, 0.0, 10.0, 0.0, 10.0, 10.0], FillRule::EvenOdd);
    let s = strokes(&g);
    assert_eq!(s[0].contours[0].segments, vec![PathSegment::Line { to: p(10.0, 0.0) }]);
    assert_eq!(g.pen(), p(10.0, 0.0));
    // Known codes work as their typed commands; 0 reads nothing; 4 and 5 skip two numbers.
    let mut a = Graphics::new();
    a.line_style(1.0, 0, 1.0);
    a.draw_path_codes(
        &[0, 4, 5, 3, 6],
        &[
            9.0, 9.0, 1.0, 1.0, 9.0, 9.0, 5.0, 1.0, 6.0, 2.0, 7.0, 1.0, 8.0, 3.0, 9.0, 4.0, 10.0,
            1.0,
        ],
        FillRule::EvenOdd,
    );
    let mut b = Graphics::new();
    b.line_style(1.0, 0, 1.0);
    b.move_to(1.0, 1.0);
    b.line_to(5.0, 1.0);
    b.curve_to(6.0, 2.0, 7.0, 1.0);
    b.cubic_curve_to(8.0, 3.0, 9.0, 4.0, 10.0, 1.0);
    assert_eq!(a.paths(), b.paths());
    // A negative code is unknown too.
    let mut n = Graphics::new();
    n.line_style(1.0, 0, 1.0);
    n.draw_path_codes(&[-1, 2], &[5.0, 5.0], FillRule::EvenOdd);
    assert!(n.is_empty());
}

#[test]
fn line_bitmap_style_paints_lines_with_a_bitmap() {
    let mut g = Graphics::new();
    // No line style: ignored.
    g.line_bitmap_style(BitmapId(2), None, true, false);
    assert!(g.current_line_style().is_none());
    g.line_style(6.0, 0xFF0000, 1.0);
    g.line_bitmap_style(BitmapId(2), Some(Matrix::scaling(3.0, 3.0)), false, true);
    g.line_bitmap_style(
        BitmapId(2),
        Some(Matrix::new(f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0)),
        true,
        true,
    );
    g.line_to(20.0, 0.0);
    let s = strokes(&g);
    assert_eq!(s[0].style.thickness, 6.0, "the line style stays");
    assert_eq!(
        s[0].paint,
        Fill::Bitmap(BitmapFill {
            bitmap: BitmapId(2),
            matrix: Matrix::scaling(3.0, 3.0),
            repeat: false,
            smooth: true,
            uv: false
        }),
        "the non-finite matrix is ignored"
    );
    assert_eq!(g.bounds(), Some(Rectangle::new(-3.0, -3.0, 26.0, 6.0)));
    assert!(g.hit_test(p(10.0, 2.5)));
}

#[test]
fn version_bumps_on_every_mutation_only() {
    let mut g = Graphics::new();
    let mut last = g.version();
    let mut check = |g: &Graphics, changed: bool| {
        if changed {
            assert!(g.version() > last);
        } else {
            assert_eq!(g.version(), last);
        }
        last = g.version();
    };
    g.line_style(1.0, 0, 1.0);
    check(&g, true);
    g.move_to(1.0, 1.0);
    check(&g, true);
    g.line_to(2.0, 2.0);
    check(&g, true);
    g.curve_to(3.0, 3.0, 4.0, 4.0);
    check(&g, true);
    g.cubic_curve_to(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    check(&g, true);
    g.begin_fill(0, 1.0);
    check(&g, true);
    g.draw_rect(0.0, 0.0, 1.0, 1.0);
    check(&g, true);
    g.end_fill();
    check(&g, true);
    g.clear();
    check(&g, true);
    // Dropped commands change nothing.
    g.move_to(f64::NAN, 0.0);
    check(&g, false);
    g.line_to(0.0, f64::INFINITY);
    check(&g, false);
    g.curve_to(0.0, 0.0, f64::NEG_INFINITY, 0.0);
    check(&g, false);
    g.cubic_curve_to(0.0, 0.0, 0.0, 0.0, 0.0, f64::NAN);
    check(&g, false);
    g.draw_rect(f64::NAN, 0.0, 1.0, 1.0);
    check(&g, false);
    g.draw_rect(0.0, 0.0, f64::INFINITY, 1.0);
    check(&g, false);
    g.draw_circle(0.0, 0.0, f64::NAN);
    check(&g, false);
    g.draw_circle(f64::INFINITY, 0.0, 1.0);
    check(&g, false);
    g.draw_ellipse(0.0, 0.0, 1.0, f64::INFINITY);
    check(&g, false);
    g.draw_round_rect(0.0, f64::NAN, 1.0, 1.0, 1.0, None);
    check(&g, false);
    g.draw_round_rect(0.0, 0.0, 1.0, 1.0, f64::NAN, Some(f64::INFINITY));
    check(&g, true);
    let c = g.clone();
    assert_eq!(c.version(), g.version());
}

#[test]
fn bad_input_never_leaks_into_the_model() {
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.begin_fill(0, 1.0);
    let huge = f64::MAX;
    g.draw_rect(huge, 0.0, huge, 1.0); // right edge overflows to +inf: dropped
    g.draw_ellipse(0.0, 0.0, -10.0, -20.0); // mirrored box
    g.move_to(f64::NAN, f64::NAN);
    g.line_to(f64::NAN, 5.0);
    g.end_fill();
    for item in g.paths() {
        for c in item.contours() {
            assert!(c.start.is_finite());
            assert!(c.segments.iter().all(PathSegment::is_finite));
        }
    }
    assert!(near(g.rect().unwrap(), Rectangle::new(-10.0, -20.0, 10.0, 20.0)));
    assert!(!g.hit_test(p(f64::NAN, 0.0)));
    assert!(!g.hit_test(p(f64::INFINITY, 0.0)));
    assert!(g.hit_test(p(-5.0, -10.0)));
}

#[test]
fn zero_size_shapes_have_bounds_but_no_area() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_rect(5.0, 5.0, 0.0, 0.0);
    assert!(!g.is_empty());
    assert_eq!(g.rect(), Some(Rectangle::new(5.0, 5.0, 0.0, 0.0)));
    assert!(!g.hit_test(p(5.0, 5.0)));
    g.draw_circle(0.0, 0.0, 0.0);
    assert!(!g.hit_test(p(0.0, 0.0)));
}

#[test]
fn flatten_model_paths() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_circle(0.0, 0.0, 100.0);
    let coarse = g.paths()[0].flatten(1.0);
    let fine = g.paths()[0].flatten(0.01);
    assert_eq!(coarse.len(), 1);
    assert!(fine[0].len() > coarse[0].len());
    assert_eq!(coarse[0].first(), coarse[0].last());
    // The flattened circle's area is πr² plus the quadratics' slight outward bulge.
    let a = area(&fine[0][..fine[0].len() - 1]);
    let circle = std::f64::consts::PI * 10_000.0;
    assert!(a > circle && a < circle * 1.004, "{a}");
}

#[test]
fn million_segments_record_bound_and_hit_in_linear_time() {
    // A zigzag of 1,000,000 lines, stroked and filled: recording, bounds and hit tests are
    // each one pass (bounds are O(1) after recording). Runs well under a second in debug.
    const N: usize = 1_000_000;
    let mut g = Graphics::new();
    g.line_style(0.0, 0, 1.0);
    g.begin_fill(0xFF, 1.0);
    for i in 0..N {
        let x = i as f64 * 0.001;
        g.line_to(x, if i % 2 == 0 { 0.0 } else { 10.0 });
    }
    g.end_fill();
    let segments: usize =
        g.paths().iter().flat_map(|i| i.contours()).map(|c| c.segments.len()).sum();
    assert_eq!(segments, 2 * (N + 1));
    let r = g.rect().unwrap();
    assert_eq!((r.x, r.y, r.height), (0.0, 0.0, 10.0));
    assert!((r.width - (N - 1) as f64 * 0.001).abs() < 1e-6);
    assert!(g.hit_test(p(500.0, 5.0)));
    assert!(!g.hit_test(p(500.0, 20.0)));
}

mod props {
    //! Point-in-shape against brute-force references built a different way: winding by
    //! summing angles around a finely flattened outline, and distance to that outline.

    use super::*;
    use proptest::prelude::*;

    /// Winding number of the closed polyline around `q`, by summing the turning angles.
    fn angle_winding(poly: &[Point], q: Point) -> i64 {
        let n = poly.len();
        let mut total = 0.0;
        for i in 0..n {
            let (a, b) = (poly[i] - q, poly[(i + 1) % n] - q);
            total += (a.x * b.y - a.y * b.x).atan2(a.dot(b));
        }
        (total / std::f64::consts::TAU).round() as i64
    }

    fn distance_to_polyline(poly: &[Point], q: Point, closed: bool) -> f64 {
        let n = poly.len();
        let edges = if closed { n } else { n - 1 };
        (0..edges)
            .map(|i| super::super::hit::distance_to_line(q, poly[i], poly[(i + 1) % n]))
            .fold(f64::INFINITY, f64::min)
    }

    fn coord() -> impl Strategy<Value = f64> {
        -100.0..100.0f64
    }

    fn point() -> impl Strategy<Value = Point> {
        (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
    }

    #[derive(Debug, Clone)]
    enum Cmd {
        Line(Point),
        Quad(Point, Point),
        Cubic(Point, Point, Point),
    }

    fn cmd(curves: bool) -> BoxedStrategy<Cmd> {
        if curves {
            prop_oneof![
                point().prop_map(Cmd::Line),
                (point(), point()).prop_map(|(c, e)| Cmd::Quad(c, e)),
                (point(), point(), point()).prop_map(|(a, b, e)| Cmd::Cubic(a, b, e)),
            ]
            .boxed()
        } else {
            point().prop_map(Cmd::Line).boxed()
        }
    }

    fn draw(g: &mut Graphics, start: Point, cmds: &[Cmd]) {
        g.move_to(start.x, start.y);
        for c in cmds {
            match *c {
                Cmd::Line(e) => g.line_to(e.x, e.y),
                Cmd::Quad(c, e) => g.curve_to(c.x, c.y, e.x, e.y),
                Cmd::Cubic(a, b, e) => g.cubic_curve_to(a.x, a.y, b.x, b.y, e.x, e.y),
            }
        }
    }

    fn check_fill(
        start: Point,
        cmds: &[Cmd],
        rule: FillRule,
        probes: &[Point],
    ) -> Result<(), TestCaseError> {
        let mut g = Graphics::new();
        g.begin_fill(0, 1.0);
        draw(&mut g, start, cmds);
        if rule == FillRule::NonZero {
            g.draw_path(&[], &[], FillRule::NonZero);
        }
        g.end_fill();
        let poly = g.paths()[0].flatten(1e-4).remove(0);
        for &q in probes {
            // Skip probes so close to the outline that flattening could decide them.
            if distance_to_polyline(&poly, q, true) < 1e-2 {
                continue;
            }
            let w = angle_winding(&poly, q);
            let expected = match rule {
                FillRule::EvenOdd => w % 2 != 0,
                FillRule::NonZero => w != 0,
            };
            prop_assert_eq!(g.hit_test(q), expected, "probe {:?}, winding {}", q, w);
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]

        #[test]
        fn polygon_fill_matches_angle_winding(
            start in point(),
            cmds in prop::collection::vec(cmd(false), 2..12),
            probes in prop::collection::vec(point(), 32),
            non_zero in any::<bool>(),
        ) {
            let rule = if non_zero { FillRule::NonZero } else { FillRule::EvenOdd };
            check_fill(start, &cmds, rule, &probes)?;
        }

        #[test]
        fn curved_fill_matches_angle_winding(
            start in point(),
            cmds in prop::collection::vec(cmd(true), 1..6),
            probes in prop::collection::vec(point(), 32),
            non_zero in any::<bool>(),
        ) {
            let rule = if non_zero { FillRule::NonZero } else { FillRule::EvenOdd };
            check_fill(start, &cmds, rule, &probes)?;
        }

        #[test]
        fn stroke_hit_matches_distance(
            start in point(),
            cmds in prop::collection::vec(cmd(true), 1..6),
            probes in prop::collection::vec(point(), 32),
            thickness in 0.0..40.0f64,
        ) {
            let mut g = Graphics::new();
            g.line_style(thickness, 0, 1.0);
            draw(&mut g, start, &cmds);
            let hw = g.current_line_style().unwrap().half_width();
            let poly = g.paths()[0].flatten(1e-4).remove(0);
            for &q in &probes {
                let d = distance_to_polyline(&poly, q, false);
                if (d - hw).abs() < 1e-2 {
                    continue;
                }
                prop_assert_eq!(g.hit_test(q), d <= hw, "probe {:?} at {} vs {}", q, d, hw);
            }
        }

        #[test]
        fn bounds_hold_every_flattened_point(
            start in point(),
            cmds in prop::collection::vec(cmd(true), 1..6),
            thickness in 0.0..20.0f64,
        ) {
            let mut g = Graphics::new();
            g.line_style(thickness, 0, 1.0);
            draw(&mut g, start, &cmds);
            let r = g.rect().unwrap();
            let b = g.bounds().unwrap();
            let hw = g.current_line_style().unwrap().half_width();
            let pts = g.paths()[0].flatten(1e-3).remove(0);
            let tight = Rectangle::from_points(pts.iter().copied()).unwrap();
            // rect() holds the curve and is no bigger than the curve's own extent.
            prop_assert!(r.x <= tight.x + 1e-9 && r.y <= tight.y + 1e-9);
            prop_assert!(r.right() >= tight.right() - 1e-9 && r.bottom() >= tight.bottom() - 1e-9);
            prop_assert!(tight.x - r.x < 1e-2 && tight.y - r.y < 1e-2);
            prop_assert!(r.right() - tight.right() < 1e-2 && r.bottom() - tight.bottom() < 1e-2);
            prop_assert_eq!(g.paths()[0].geometry_bounds(), Some(r));
            prop_assert_eq!(g.paths()[0].contours()[0].bounds(), r);
            prop_assert!((b.x - (r.x - hw)).abs() < 1e-9 && (b.width - (r.width + 2.0 * hw)).abs() < 1e-9);
        }
    }
}

#[test]
fn chunked_index_agrees_with_a_full_scan_on_long_paths() {
    // 1,000 quadratics and cubics in one contour, plus a few shorter ones: the indexed
    // hit test must give what scanning every segment gives.
    let mut g = Graphics::new();
    g.line_style(3.0, 0, 1.0);
    g.begin_fill(0, 1.0);
    g.move_to(100.0, 0.0);
    for i in 0..1000 {
        let a0 = i as f64 / 1000.0 * std::f64::consts::TAU;
        let a1 = (i + 1) as f64 / 1000.0 * std::f64::consts::TAU;
        let r = |a: f64| 100.0 + 30.0 * (a * 12.0).sin();
        let am = (a0 + a1) / 2.0;
        if i % 2 == 0 {
            g.curve_to(
                r(am) * 1.05 * am.cos(),
                r(am) * 1.05 * am.sin(),
                r(a1) * a1.cos(),
                r(a1) * a1.sin(),
            );
        } else {
            let (b, c) = (a0 + (a1 - a0) / 3.0, a0 + 2.0 * (a1 - a0) / 3.0);
            g.cubic_curve_to(
                r(b) * b.cos(),
                r(b) * b.sin(),
                r(c) * 0.98 * c.cos(),
                r(c) * c.sin(),
                r(a1) * a1.cos(),
                r(a1) * a1.sin(),
            );
        }
    }
    g.draw_circle(0.0, 0.0, 20.0);
    g.end_fill();
    let PathItem::Fill(f) = &g.paths()[0] else { panic!() };
    let PathItem::Stroke(s) = &g.paths()[1] else { panic!() };
    let mut inside = 0;
    for i in 0..6400 {
        let q = p((i % 80) as f64 * 3.3 - 132.0, (i / 80) as f64 * 3.3 - 132.0);
        let fill = super::hit::fill_contains(&f.contours, f.rule, q);
        let stroke = s.contours.iter().any(|c| {
            c.segments_from().any(|(from, seg)| super::hit::segment_within(from, seg, q, 1.5))
        });
        assert_eq!(g.hit_test(q), fill || stroke, "{q:?}");
        inside += usize::from(fill);
    }
    // The ring between the circle and the flower is filled; the hole is not.
    assert!(inside > 1000 && inside < 5000, "{inside}");
    assert!(!g.hit_test(p(0.0, 0.0)));
    assert!(g.hit_test(p(50.0, 0.0)));
}

#[test]
fn round_rect_negative_size_mirrors() {
    let mut g = Graphics::new();
    g.begin_fill(0, 1.0);
    g.draw_round_rect(100.0, 60.0, -100.0, -60.0, 20.0, Some(10.0));
    let mut h = Graphics::new();
    h.begin_fill(0, 1.0);
    h.draw_round_rect(0.0, 0.0, 100.0, 60.0, 20.0, Some(10.0));
    assert!(near(g.rect().unwrap(), h.rect().unwrap()));
    assert!(near(g.rect().unwrap(), Rectangle::new(0.0, 0.0, 100.0, 60.0)));
    for q in [p(0.5, 0.5), p(99.5, 59.5), p(50.0, 30.0), p(5.0, 5.0), p(2.0, 1.0)] {
        assert_eq!(g.hit_test(q), h.hit_test(q), "{q:?}");
    }
    assert!(!g.hit_test(p(0.5, 0.5)) && g.hit_test(p(50.0, 30.0)));
}

#[test]
fn helpers_with_bad_points_drop_only_the_bad_curves() {
    let mut pts = nine_points();
    pts[3] = p(f64::NAN, 0.0);
    let mut g = Graphics::new();
    g.line_style(1.0, 0, 1.0);
    g.multi_curve_naive(&pts);
    // Curve 2 (control p3) is dropped; the pen stays at p2 and curves 3 and 4 go on.
    let c = &strokes(&g)[0].contours[0];
    assert_eq!(c.segments.len(), 3);
    assert!(c.segments.iter().all(PathSegment::is_finite));
    g.multi_curve_closed(&[p(0.0, 0.0), p(f64::INFINITY, 1.0), p(2.0, 2.0)]);
    for item in g.paths() {
        assert!(item.contours().iter().all(|c| c.start.is_finite()));
    }
}

#[test]
fn line_gradient_style_with_empty_arrays_is_ignored() {
    let mut g = Graphics::new();
    g.line_style(2.0, 0xFF, 1.0);
    let v = g.version();
    g.line_gradient_style(GradientType::Radial, &[], &[], &[], &GradientOptions::default());
    assert_eq!(g.version(), v);
    g.line_to(5.0, 5.0);
    assert_eq!(strokes(&g)[0].paint, Fill::Solid { color: 0xFF, alpha: 1.0 });
}

#[test]
fn graphics_can_be_shared_across_threads() {
    fn check<T: Send + Sync + Clone + std::fmt::Debug>() {}
    check::<Graphics>();
    check::<PathItem>();
    let _ = Graphics::default();
}

#[test]
fn gradient_options_builders_reach_the_gradient() {
    let o = GradientOptions::with_matrix(Matrix::scaling(2.0, 1.0))
        .with_spread(SpreadMethod::Reflect)
        .with_interpolation(InterpolationMethod::LinearRgb)
        .with_focal_point_ratio(3.0);
    let mut g = Graphics::new();
    g.begin_gradient_fill(GradientType::Radial, &[0, 0xFF], &[1.0, 1.0], &[0.0, 255.0], &o);
    g.draw_rect(0.0, 0.0, 10.0, 10.0);
    let Some(Fill::Gradient(gr)) = g.current_fill() else { panic!("a gradient fill") };
    assert_eq!(gr.matrix, Matrix::scaling(2.0, 1.0));
    assert_eq!(
        (gr.spread, gr.interpolation),
        (SpreadMethod::Reflect, InterpolationMethod::LinearRgb)
    );
    assert_eq!(gr.focal_point_ratio, 0.98, "clamped short of the edge, as Flash does");
}
