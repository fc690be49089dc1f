//! Chapters 2 and 4 demos against the book's numbers,
//! through their concrete state; the console demos on their exact trace lines.

use kinetica_core::events::{EventType, Keyboard};
use kinetica_core::geom::{Point, Rectangle};
use kinetica_core::graphics::{Contour, Fill, FillRule, PathItem, PathSegment};
use kinetica_core::stage::StageInput;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::*;
use kinetica_demos::{BookDemo, Run, RunningDemo, Variant, start, start_variant};
use kinetica_render::CpuRenderer;

fn player<D: BookDemo>(seed: u64) -> Run<D> {
    start::<D>(seed).expect("demo starts")
}

fn variant<V: Variant>(seed: u64) -> Run<V::Base> {
    start_variant::<V>(seed).expect("variant starts")
}

fn pos<D: BookDemo>(p: &Run<D>, id: ObjectId) -> Point {
    let o = p.stage.get(id).unwrap();
    o.position()
}

fn near(a: Point, b: Point, tol: f64) -> bool {
    (a.x - b.x).abs() <= tol && (a.y - b.y).abs() <= tol
}

fn input<D: BookDemo>(p: &mut Run<D>, inputs: &[StageInput]) {
    for &i in inputs {
        p.stage.queue_input(i);
    }
}

fn mv(x: f64, y: f64) -> StageInput {
    StageInput::PointerMove { x, y }
}
fn down(x: f64, y: f64) -> StageInput {
    StageInput::PointerDown { x, y }
}
fn up(x: f64, y: f64) -> StageInput {
    StageInput::PointerUp { x, y }
}

/// The whole stage rendered by the CPU backend, as `[r, g, b, a]` per pixel.
struct Pixels(image::RgbaImage);

impl Pixels {
    fn of<D: BookDemo>(p: &Run<D>) -> Pixels {
        Pixels(CpuRenderer::new().render(&p.stage.render_list()).unwrap())
    }
    fn at(&self, x: u32, y: u32) -> [u8; 4] {
        self.0.get_pixel(x, y).0
    }
    /// Whether (x, y) is `rgb` within `tol` per channel.
    fn is(&self, x: u32, y: u32, rgb: u32, tol: u8) -> bool {
        let px = self.at(x, y);
        let want = [(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8];
        (0..3).all(|i| px[i].abs_diff(want[i]) <= tol)
    }
}

fn paths<S>(stage: &Stage<S>, id: ObjectId) -> &[PathItem] {
    stage.get(id).unwrap().graphics().paths()
}

/// The only stroke's contours.
fn stroke_contours<S>(stage: &Stage<S>, id: ObjectId) -> &[Contour] {
    let strokes: Vec<&PathItem> =
        paths(stage, id).iter().filter(|i| matches!(i, PathItem::Stroke(_))).collect();
    assert_eq!(strokes.len(), 1, "one stroke");
    strokes[0].contours()
}

/// (control, end) of each quadratic segment.
fn quads(c: &Contour) -> Vec<(Point, Point)> {
    c.segments
        .iter()
        .map(|s| match *s {
            PathSegment::Quad { ctrl, to } => (ctrl, to),
            other => panic!("a curveTo expected, found {other:?}"),
        })
        .collect()
}

fn mid(a: Point, b: Point) -> Point {
    Point::interpolate(a, b, 0.5)
}

// ---- chapter 2 --------------------------------------------------------------------------

#[test]
fn test_draws_a_circle_with_draw_ellipse() {
    // Chapter 4: drawEllipse(100, 100, 100, 100) is a circle of r = 50 around (150, 150).
    let p = player::<ch02::Test>(0);
    let g = p.stage.get(p.demo.canvas).unwrap().graphics();
    assert_eq!(g.rect(), Some(Rectangle::new(100.0, 100.0, 100.0, 100.0)));
    let px = Pixels::of(&p);
    assert!(px.is(150, 150, 0xFF0000, 0), "centre red");
    assert!(px.is(105, 105, 0xFFFFFF, 0), "corner of the box, outside the circle");
    assert!(px.is(100, 150, 0xFF0000, 40), "the left edge is on the circle");
    assert!(px.is(99, 150, 0xFFFFFF, 0) && px.is(201, 150, 0xFFFFFF, 0));
}

#[test]
fn rules_preview_springs_with_gravity_and_draws_the_line() {
    // The rules of chapter 2's preview: spring, gravity, friction, then the line ball → mouse.
    let mut p = player::<ch02::RulesPreview>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p, ball), Point::ZERO);
    input(&mut p, &[mv(100.0, 100.0)]);
    p.advance_frame();
    // vx = 100·0.1 = 10, vy = 10 + 5 = 15, both × 0.95.
    assert!(near(p.demo.ball.vel, Point::new(9.5, 14.25), 1e-12));
    assert!(near(pos(&p, ball), Point::new(9.5, 14.25), 1e-12));
    let root = p.stage.root();
    let line = stroke_contours(&p.stage, root);
    assert_eq!(line.len(), 1);
    assert_eq!(line[0].start, pos(&p, ball));
    assert_eq!(line[0].segments, [PathSegment::Line { to: Point::new(100.0, 100.0) }]);
    // With the mouse still it settles gravity / spring = 50 px below it.
    p.run_frames(400);
    assert!(near(pos(&p, ball), Point::new(100.0, 150.0), 1e-2), "{:?}", pos(&p, ball));
    assert_eq!(stroke_contours(&p.stage, root).len(), 1, "cleared every frame");
}

#[test]
fn first_animation_moves_one_pixel_a_frame() {
    // Chapter 2: x = 20 + n, y = stageHeight / 2; the ENTER_FRAME listener is on the ball.
    let mut p = player::<ch02::FirstAnimation>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p, ball), Point::new(20.0, 200.0));
    assert!(p.stage.has_event_listener(ball, EventType::EnterFrame));
    for n in 1..=10 {
        p.advance_frame();
        assert_eq!(pos(&p, ball), Point::new(20.0 + f64::from(n), 200.0));
    }
}

#[test]
fn broken_for_loop_shows_only_the_final_position() {
    // Chapter 2: the loop runs within one frame; the only x ever rendered is 499.
    let mut p = variant::<ch02::BrokenForLoop>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p, ball), Point::new(499.0, 200.0));
    let first = p.stage.render_list().items[0].matrix;
    assert_eq!((first.tx, first.ty), (499.0, 200.0));
    p.run_frames(5);
    assert_eq!(pos(&p, ball), Point::new(499.0, 200.0));
}

#[test]
fn clip_event_motion_starts_at_100_100_and_adds_five() {
    // The AS2 listing: onClipEvent(load) puts it at (100, 100); enterFrame adds 5 to x.
    let mut p = variant::<ch02::ClipEventMotion>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p, ball), Point::new(100.0, 100.0));
    p.run_frames(4);
    assert_eq!(pos(&p, ball), Point::new(120.0, 100.0));
}

#[test]
fn event_demo_traces_press_and_release_on_the_circle() {
    // A message on every press and every release on the r = 100 circle, once
    // each (the listing's duplicated registration would not trace twice either: Flash registers a listener once).
    let mut p = player::<ch02::EventDemo>(0);
    assert_eq!(pos(&p, p.demo.sprite), Point::new(275.0, 200.0));
    input(&mut p, &[mv(275.0, 120.0), down(275.0, 120.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouse down"]);
    input(&mut p, &[up(275.0, 120.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouse up"]);
    // Off the circle (inside its bounding box's corner): nothing.
    input(&mut p, &[mv(190.0, 110.0), down(190.0, 110.0), up(190.0, 110.0)]);
    p.advance_frame();
    assert!(p.stage.take_trace().is_empty());
}

#[test]
fn reparenting2_boxes_and_the_jump() {
    // Chapter 4: a ParentBox at (60, 60) covers [10, 110]², outline only.
    let mut p = variant::<ch02::Reparenting2>(0);
    let (ball, [box1, box2]) = (p.demo.ball.id, p.demo.parents);
    let root = p.stage.root();
    assert_eq!(p.stage.get_rect(box1, root).unwrap(), Rectangle::new(10.0, 10.0, 100.0, 100.0));
    assert!(paths(&p.stage, box1).iter().all(|i| matches!(i, PathItem::Stroke(_))), "no fill");
    // Chapter 2: clicking the ball moves it 110 px right, keeping its local (0, 0) and graphics.
    let version = p.stage.get(ball).unwrap().graphics().version();
    assert_eq!(p.stage.local_to_global(ball, Point::ZERO).unwrap(), Point::new(60.0, 60.0));
    input(&mut p, &[mv(60.0, 60.0), down(60.0, 60.0), up(60.0, 60.0)]);
    p.advance_frame();
    assert_eq!(p.stage.local_to_global(ball, Point::ZERO).unwrap(), Point::new(170.0, 60.0));
    assert_eq!(p.stage.num_children(box1).unwrap(), 0);
    assert_eq!(p.stage.num_children(box2).unwrap(), 1);
    assert_eq!(pos(&p, ball), Point::ZERO);
    assert_eq!(p.stage.get(ball).unwrap().graphics().version(), version);
}

#[test]
fn mouse_events_traces_each_type_on_the_circle() {
    use EventType::*;
    let mut p = player::<ch02::MouseEvents>(0);
    let sprite = p.demo.sprite;
    // Chapter 2: one listener per MouseEvent type, ten in all.
    for kind in [
        Click,
        DoubleClick,
        MouseDown,
        MouseMove,
        MouseOut,
        MouseOver,
        MouseUp,
        MouseWheel,
        RollOut,
        RollOver,
    ] {
        assert!(p.stage.has_event_listener(sprite, kind), "{kind:?}");
    }
    let sorted = |p: &mut Run<ch02::MouseEvents>| {
        let mut t = p.stage.take_trace();
        t.sort();
        t
    };
    input(&mut p, &[mv(275.0, 200.0)]);
    p.advance_frame();
    assert_eq!(sorted(&mut p), ["mouseMove", "mouseOver", "rollOver"]);
    input(&mut p, &[mv(280.0, 210.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseMove"]);
    input(&mut p, &[down(280.0, 210.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseDown"]);
    input(&mut p, &[up(280.0, 210.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseUp", "click"]);
    input(&mut p, &[StageInput::Wheel { x: 280.0, y: 210.0, delta: -3 }]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseWheel"]);
    // Two quick clicks: no "doubleClick", as doubleClickEnabled stays false.
    input(&mut p, &[down(280.0, 210.0), up(280.0, 210.0), down(280.0, 210.0), up(280.0, 210.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseDown", "mouseUp", "click"].repeat(2));
    input(&mut p, &[mv(500.0, 350.0)]);
    p.advance_frame();
    assert_eq!(sorted(&mut p), ["mouseOut", "rollOut"]);
    input(&mut p, &[mv(510.0, 350.0), down(510.0, 350.0), up(510.0, 350.0)]);
    p.advance_frame();
    assert!(p.stage.take_trace().is_empty(), "nothing off the circle");
}

#[test]
fn mouse_events_hit_the_shape_not_the_box() {
    // Chapter 2: r = 50 circle at (275, 200): offset (0, 40) hits, offset (45, 45) (inside the
    // bounding box, outside the circle) does not; a stage listener gets both.
    let mut p = player::<ch02::MouseEvents>(0);
    let root = p.stage.root();
    p.stage.add_event_listener(root, EventType::MouseDown, |_, stage, _| {
        stage.trace("stage mouseDown");
        Ok(())
    });
    input(&mut p, &[mv(275.0, 240.0)]);
    p.advance_frame();
    p.stage.take_trace();
    input(&mut p, &[down(275.0, 240.0), up(275.0, 240.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouseDown", "stage mouseDown", "mouseUp", "click"]);
    input(&mut p, &[mv(320.0, 245.0)]);
    p.advance_frame();
    p.stage.take_trace();
    input(&mut p, &[down(320.0, 245.0)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["stage mouseDown"]);
}

#[test]
fn keyboard_events_traces_key_down_and_up() {
    // Chapter 2: any key, from stage listeners; Shift then "a" is two KEY_DOWNs.
    let mut p = player::<ch02::KeyboardEvents>(0);
    assert!(p.stage.render_list().items.is_empty(), "draws nothing");
    let key = |down: bool, key_code: u32, char_code: u32| {
        if down {
            StageInput::KeyDown { key_code, char_code }
        } else {
            StageInput::KeyUp { key_code, char_code }
        }
    };
    input(&mut p, &[key(true, Keyboard::A, 97)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["keyDown"]);
    input(&mut p, &[key(false, Keyboard::A, 97)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["keyUp"]);
    input(&mut p, &[key(true, Keyboard::SHIFT, 0), key(true, Keyboard::A, 65)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["keyDown", "keyDown"]);
    // A held key repeats KEY_DOWN.
    input(&mut p, &[key(true, Keyboard::A, 65), key(false, Keyboard::A, 65)]);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["keyDown", "keyUp"]);
}

// ---- chapter 4 --------------------------------------------------------------------------

#[test]
fn drawing_app_draws_only_while_pressed_and_keeps_its_lines() {
    // Press → moveTo, move → lineTo while pressed, release → stop.
    let mut p = player::<ch04::DrawingApp>(0);
    let canvas = p.demo.canvas;
    input(&mut p, &[mv(50.0, 50.0), mv(60.0, 40.0)]);
    p.advance_frame();
    assert!(paths(&p.stage, canvas).is_empty(), "no drawing before a press");
    input(&mut p, &[mv(100.0, 100.0), down(100.0, 100.0), mv(200.0, 150.0), mv(300.0, 120.0)]);
    p.advance_frame();
    input(&mut p, &[up(300.0, 120.0), mv(400.0, 300.0)]);
    p.advance_frame();
    let lines = |p: &Run<ch04::DrawingApp>| -> Vec<(Point, Vec<Point>)> {
        stroke_contours(&p.stage, canvas)
            .iter()
            .map(|c| (c.start, c.segments.iter().map(PathSegment::end).collect()))
            .collect()
    };
    let first =
        (Point::new(100.0, 100.0), vec![Point::new(200.0, 150.0), Point::new(300.0, 120.0)]);
    assert_eq!(lines(&p), [first]);
    let PathItem::Stroke(s) = &paths(&p.stage, canvas)[0] else { panic!("a stroke") };
    assert_eq!((s.style.thickness, s.paint.clone()), (1.0, Fill::solid(0, 1.0)), "lineStyle(1)");
    // A second stroke adds to the first: nothing is cleared.
    input(&mut p, &[mv(20.0, 300.0), down(20.0, 300.0), mv(40.0, 320.0), up(40.0, 320.0)]);
    p.advance_frame();
    let mut all = Vec::new();
    for item in paths(&p.stage, canvas) {
        all.extend(item.contours().iter().map(|c| c.start));
    }
    assert_eq!(all, [Point::new(100.0, 100.0), Point::new(20.0, 300.0)]);
}

#[test]
fn curve_through_point_passes_through_the_mouse() {
    // Chapter 4: target (200, 100), P0 (100, 200), P2 (300, 200) → control (200, 0), B(½) = target.
    let mut p = variant::<ch04::CurveThroughPoint>(0);
    input(&mut p, &[mv(200.0, 100.0)]);
    p.advance_frame();
    let c = &stroke_contours(&p.stage, p.demo.canvas)[0];
    assert_eq!(c.start, Point::new(100.0, 200.0));
    assert_eq!(quads(c), [(Point::new(200.0, 0.0), Point::new(300.0, 200.0))]);
    assert_eq!(c.segments[0].point_at(c.start, 0.5), Point::new(200.0, 100.0));
    // Anywhere: the curve's middle is the mouse (the formula is exact).
    input(&mut p, &[mv(333.0, 57.0)]);
    p.advance_frame();
    let c = &stroke_contours(&p.stage, p.demo.canvas)[0];
    assert!(near(c.segments[0].point_at(c.start, 0.5), Point::new(333.0, 57.0), 1e-12));
    // Chapter 4: for the base: the mouse is the control point; the curve gets halfway.
    let mut p = player::<ch04::DrawingCurves>(0);
    input(&mut p, &[mv(200.0, 0.0)]);
    p.advance_frame();
    let c = &stroke_contours(&p.stage, p.demo.canvas)[0];
    assert_eq!(quads(c), [(Point::new(200.0, 0.0), Point::new(300.0, 200.0))]);
    assert_eq!(c.segments[0].point_at(c.start, 0.5), Point::new(200.0, 100.0));
}

/// The points are random in [0, stageHeight)², x first then y, as the listings draw them.
fn check_points(points: &[Point]) {
    assert_eq!(points.len(), 9);
    assert!(points.iter().all(|p| (0.0..400.0).contains(&p.x) && (0.0..400.0).contains(&p.y)));
}

#[test]
fn multi_curves1_draws_four_curves_meeting_at_the_even_points() {
    // Chapter 4: one moveTo and (n − 1) / 2 = 4 curveTo's, through p1, p3, p5, p7 to p2 … p8.
    let p = player::<ch04::MultiCurves1>(3);
    let pts = &p.demo.points;
    check_points(pts);
    let contours = stroke_contours(&p.stage, p.demo.canvas);
    assert_eq!(contours.len(), 1, "one moveTo");
    assert_eq!(contours[0].start, pts[0]);
    let expect: Vec<(Point, Point)> = (0..4).map(|k| (pts[2 * k + 1], pts[2 * k + 2])).collect();
    assert_eq!(quads(&contours[0]), expect);
}

#[test]
fn multi_curves2_is_smooth_through_the_midpoints() {
    // Chapter 4: n − 2 = 7 curves from p0; curve k ends at mid(p[k+1], p[k+2]), the last at p8;
    // each shared midpoint lies on the line between the two control points around it.
    let p = variant::<ch04::MultiCurves2>(3);
    let pts = &p.demo.points;
    check_points(pts);
    let contours = stroke_contours(&p.stage, p.demo.canvas);
    assert_eq!(contours.len(), 1);
    assert_eq!(contours[0].start, pts[0]);
    let q = quads(&contours[0]);
    assert_eq!(q.len(), 7);
    for (k, &(ctrl, end)) in q.iter().enumerate() {
        assert_eq!(ctrl, pts[k + 1]);
        assert_eq!(end, if k < 6 { mid(pts[k + 1], pts[k + 2]) } else { pts[8] });
    }
    for w in q.windows(2) {
        let (a, m, b) = (w[0].0, w[0].1, w[1].0);
        let cross = (m.x - a.x) * (b.y - a.y) - (m.y - a.y) * (b.x - a.x);
        assert!(cross.abs() < 1e-6, "tangent-continuous at {m:?}");
    }
}

#[test]
fn multi_curves3_closes_the_loop() {
    // Chapter 4: moveTo mid(p0, p8), n = 9 curves, the last back to that midpoint.
    let p = variant::<ch04::MultiCurves3>(3);
    let pts = &p.demo.points;
    check_points(pts);
    let contours = stroke_contours(&p.stage, p.demo.canvas);
    assert_eq!(contours.len(), 1);
    let start = mid(pts[0], pts[8]);
    assert_eq!(contours[0].start, start);
    let q = quads(&contours[0]);
    assert_eq!(q.len(), 9);
    for (k, &(ctrl, end)) in q.iter().enumerate() {
        assert_eq!(ctrl, pts[k]);
        assert_eq!(end, if k < 8 { mid(pts[k], pts[k + 1]) } else { start });
    }
    // The same seed gives the same points in every MultiCurves.
    assert_eq!(player::<ch04::MultiCurves1>(3).demo.points, *pts);
}

#[test]
fn multi_curves3_fill_is_purple_and_even_odd() {
    // Chapter 4: beginFill(0xff00ff) … endFill(); overlaps fill even-odd.
    let p = variant::<ch04::MultiCurves3Fill>(2);
    let items = paths(&p.stage, p.demo.canvas);
    let PathItem::Fill(f) = &items[0] else { panic!("the fill first, then its outline") };
    assert_eq!(f.fill, Fill::solid(0xFF00FF, 1.0));
    assert_eq!(f.rule, FillRule::EvenOdd);
    assert_eq!(f.contours.len(), 1);
    assert!(f.contours[0].is_closed());
    assert_eq!(quads(&f.contours[0]).len(), 9);
    let PathItem::Stroke(s) = &items[1] else { panic!("the outline") };
    assert_eq!(s.contours[0].segments, f.contours[0].segments);
    // With seed 2 the curve crosses itself: areas it winds around twice are left unfilled
    // (a non-zero fill would paint them).
    let outline = f.contours[0].flatten(0.1);
    let winding = |x: f64, y: f64| -> i32 {
        let mut w = 0;
        for s in outline.windows(2) {
            let (a, b) = (s[0], s[1]);
            if (a.y > y) != (b.y > y) && x < a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x) {
                w += if b.y > a.y { 1 } else { -1 };
            }
        }
        w
    };
    let px = Pixels::of(&p);
    let (mut holes, mut filled) = (0, 0);
    for y in (0..400).step_by(3) {
        for x in (0..550).step_by(3) {
            let w = winding(f64::from(x) + 0.5, f64::from(y) + 0.5);
            if w != 0 && w % 2 == 0 && px.is(x, y, 0xFFFFFF, 0) {
                holes += 1;
            }
            if w % 2 != 0 && px.is(x, y, 0xFF00FF, 0) {
                filled += 1;
            }
        }
    }
    assert!(holes > 0 && filled > 0, "holes {holes}, filled {filled}");
}

/// The square's gradient fill.
fn gradient<S>(stage: &Stage<S>, square: ObjectId) -> kinetica_core::graphics::Gradient {
    match &paths(stage, square)[0] {
        PathItem::Fill(f) => match &f.fill {
            Fill::Gradient(g) => g.clone(),
            other => panic!("gradient expected, found {other:?}"),
        },
        other => panic!("fill expected, found {other:?}"),
    }
}

#[test]
fn gradient_fill_is_white_to_red_across_the_square() {
    let p = player::<ch04::GradientFill>(0);
    // Chapter 4: createGradientBox(100, 100, 0, 0, 0).
    let g = gradient(&p.stage, p.demo.square);
    assert_eq!((g.matrix.a, g.matrix.d), (0.06103515625, 0.06103515625));
    assert_eq!((g.matrix.b, g.matrix.c, g.matrix.tx, g.matrix.ty), (0.0, 0.0, 50.0, 50.0));
    // Chapter 4: 0xffffffff keeps its low 24 bits: white.
    assert_eq!(g.stops[0].color, 0xFFFFFF);
    // Chapter 4: white at the left, red at the right, (255, 128, 128) ± 3 in the middle. The
    // pixels next to the outline are 1.5 px (4 levels) into the ramp.
    let px = Pixels::of(&p);
    assert!(px.is(1, 50, 0xFFFFFF, 4) && px.is(98, 50, 0xFF0000, 4));
    assert!(px.is(50, 50, 0xFF8080, 3), "{:?}", px.at(50, 50));
    assert!(px.is(0, 50, 0x000000, 0) || px.at(0, 50)[0] < 200, "lineStyle(1) outline");
}

#[test]
fn gradient_fill2_is_all_red_until_the_box_moves() {
    // Chapter 4: the box ends at x = 100, where the square begins: every pixel red.
    let mut p = player::<ch04::GradientFill2>(0);
    let px = Pixels::of(&p);
    for y in 101..199 {
        for x in 101..199 {
            assert!(px.is(x, y, 0xFF0000, 0), "({x}, {y}) {:?}", px.at(x, y));
        }
    }
    // Chapter 4: createGradientBox(100, 100, 0, 100, 100): white on the left, red on the right.
    p.set_param("box_at", 100.0).unwrap();
    let px = Pixels::of(&p);
    assert!(px.is(101, 150, 0xFFFFFF, 4) && px.is(198, 150, 0xFF0000, 4));
    assert!(px.is(150, 150, 0xFF8080, 3), "{:?}", px.at(150, 150));
}

#[test]
fn gradient_variations_on_the_fixed_square() {
    // Chapter 4: ratios [0, 128, 255] with white, blue, red: blue in the middle.
    let p = variant::<ch04::GradientFillThreeColors>(0);
    let px = Pixels::of(&p);
    assert!(px.is(150, 150, 0x0000FF, 3), "{:?}", px.at(150, 150));
    assert!(px.is(101, 150, 0xFFFFFF, 8) && px.is(198, 150, 0xFF0000, 8));
    // The book's 64: blue a quarter of the way in.
    let mut p = variant::<ch04::GradientFillThreeColors>(0);
    p.set_param("ratio", 64.0).unwrap();
    assert!(Pixels::of(&p).is(125, 150, 0x0000FF, 3));
    // Chapter 4: alphas [1, 0]: opaque black on the left, the white stage on the right.
    let p = variant::<ch04::GradientFillAlpha>(0);
    let px = Pixels::of(&p);
    assert!(px.is(101, 150, 0x000000, 4) && px.is(198, 150, 0xFFFFFF, 4));
    assert!(px.is(150, 150, 0x808080, 3), "{:?}", px.at(150, 150));
    // 45°: constant along the anti-diagonal, white top-left, red bottom-right.
    let p = variant::<ch04::GradientFillRotate45>(0);
    let px = Pixels::of(&p);
    assert!(px.is(101, 101, 0xFFFFFF, 0) && px.is(198, 198, 0xFF0000, 0));
    let (a, b) = (px.at(120, 180), px.at(180, 120));
    assert!((0..3).all(|i| a[i].abs_diff(b[i]) <= 2), "{a:?} {b:?}");
    assert!(px.is(150, 150, 0xFF8080, 3));
}

#[test]
fn gradient_rotations_turn_the_ramp() {
    // Chapter 4: π/2 runs top → bottom, −π/2 bottom → top, π right → left.
    let mut p = variant::<ch04::GradientFillRotateAxes>(0);
    let px = Pixels::of(&p);
    assert!(px.is(150, 101, 0xFFFFFF, 4) && px.is(150, 198, 0xFF0000, 4));
    assert!(px.is(101, 150, 0xFF8080, 3) && px.is(198, 150, 0xFF8080, 3), "vertical");
    p.set_param("rotation", -std::f64::consts::FRAC_PI_2).unwrap();
    let px = Pixels::of(&p);
    assert!(px.is(150, 101, 0xFF0000, 4) && px.is(150, 198, 0xFFFFFF, 4));
    p.set_param("rotation", std::f64::consts::PI).unwrap();
    let px = Pixels::of(&p);
    assert!(px.is(198, 150, 0xFFFFFF, 4) && px.is(101, 150, 0xFF0000, 4));
}
