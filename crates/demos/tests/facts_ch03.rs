//! Chapter 3's wave, circle and distance demos against the book's numbers,
//! through their concrete state. Frame n is the n-th ENTER_FRAME,
//! n ≥ 1, read after the handler; frame 0 is the state the constructor left.

use kinetica_core::geom::Point;
use kinetica_core::graphics::{Fill, PathItem, PathSegment};
use kinetica_core::stage::StageInput;
use kinetica_core::trace::format_number;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::ch03;
use kinetica_demos::{BookDemo, Run, Variant, start, start_variant};

/// Angles accumulate by repeated `+=`, so they drift from `speed · (n − 1)` in the last bits.
const TOL: f64 = 1e-9;

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL
}

fn pos<S>(stage: &Stage<S>, id: ObjectId) -> Point {
    let o = stage.get(id).unwrap();
    o.position()
}

fn near_pt(a: Point, b: Point) -> bool {
    near(a.x, b.x) && near(a.y, b.y)
}

fn demo<D: BookDemo>() -> Run<D> {
    start::<D>(1).expect("demo starts")
}

fn variant<V: Variant>() -> Run<V::Base> {
    start_variant::<V>(1).expect("variant starts")
}

/// y of frame n of `center + sin(speed · (n − 1)) · range`.
fn wave(center: f64, range: f64, speed: f64, n: u64) -> f64 {
    center + (speed * (n - 1) as f64).sin() * range
}

#[test]
fn bobbing_swings_between_150_and_250() {
    // Chapter 3: y_n = 200 + 50 sin(0.1 (n − 1)), x = W/2; the ball sits at y = 0 before frame 1.
    for mut p in [demo::<ch03::Bobbing>(), variant::<ch03::BobbingParams>()] {
        let ball = p.demo.ball.id;
        assert_eq!(pos(&p.stage, ball), Point::new(275.0, 0.0));
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for n in 1..=200 {
            p.advance_frame();
            let at = pos(&p.stage, ball);
            assert_eq!(at.x, 275.0);
            assert!(near(at.y, wave(200.0, 50.0, 0.1, n)), "frame {n}: {}", at.y);
            (lo, hi) = (lo.min(at.y), hi.max(at.y));
        }
        // The angle is read, then advanced: after 200 frames it is 200 × 0.1.
        assert!(near(p.demo.angle, 20.0));
        assert!(lo >= 150.0 && hi <= 250.0, "[{lo}, {hi}]");
        assert!(lo < 150.1 && hi > 249.9, "it reaches both ends: [{lo}, {hi}]");
    }
}

#[test]
fn bobbing_centres_on_the_live_stage_the_named_form_on_200() {
    // The listing reads stage.stageHeight / 2 every frame; its parametrised form has
    // centerY = 200. They part only on a resized stage.
    let mut listing = demo::<ch03::Bobbing>();
    let mut named = variant::<ch03::BobbingParams>();
    assert_eq!(named.demo.p.center_y, 200.0);
    assert_eq!((named.demo.p.range, named.demo.p.speed), (50.0, 0.1));
    listing.stage.set_stage_size(550.0, 600.0).unwrap();
    named.stage.set_stage_size(550.0, 600.0).unwrap();
    listing.advance_frame();
    named.advance_frame();
    assert_eq!(pos(&listing.stage, listing.demo.ball.id).y, 300.0);
    assert_eq!(pos(&named.stage, named.demo.ball.id).y, 200.0);
}

#[test]
fn wave1_moves_one_pixel_right_along_the_sine() {
    // Chapter 3: x_n = n, y_n = 200 + 50 sin(0.05 (n − 1)); the ball starts at (0, 0).
    let mut p = demo::<ch03::Wave1>();
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p.stage, ball), Point::ZERO);
    for n in 1..=300 {
        p.advance_frame();
        let at = pos(&p.stage, ball);
        assert_eq!(at.x, n as f64);
        assert!(near(at.y, wave(200.0, 50.0, 0.05, n)), "frame {n}");
    }
    // It never comes back: off the stage (x − r > 550) after frame 590.
    p.run_frames(291);
    assert!(pos(&p.stage, ball).x - 40.0 > 550.0);
}

#[test]
fn pulse_scales_between_half_and_one_and_a_half() {
    // Chapter 3: scale_n = 1 + 0.5 sin(0.1 (n − 1)) ∈ [0.5, 1.5], scaleX == scaleY, centred.
    let mut p = demo::<ch03::Pulse>();
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0));
    for n in 1..=130 {
        p.advance_frame();
        let o = p.stage.get(ball).unwrap();
        assert_eq!(o.scale_x(), o.scale_y());
        assert!(near(o.scale_x(), wave(1.0, 0.5, 0.1, n)), "frame {n}");
        assert!((0.5..=1.5).contains(&o.scale_x()));
        assert_eq!(o.alpha(), 1.0);
    }
}

#[test]
fn pulse_other_props_fades_alpha_at_full_size() {
    // The port's variant: alpha_n = 0.5 + 0.5 sin(0.1 (n − 1)) ∈ [0, 1], scale untouched.
    let mut p = variant::<ch03::PulseOtherProps>();
    let ball = p.demo.ball.id;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for n in 1..=130 {
        p.advance_frame();
        let o = p.stage.get(ball).unwrap();
        assert!(near(o.alpha(), wave(0.5, 0.5, 0.1, n)), "frame {n}");
        assert_eq!((o.scale_x(), o.scale_y()), (1.0, 1.0));
        (lo, hi) = (lo.min(o.alpha()), hi.max(o.alpha()));
    }
    assert!((0.0..0.001).contains(&lo) && (0.999..=1.0).contains(&hi), "[{lo}, {hi}]");
}

#[test]
fn random_flies_two_independent_waves_inside_150_250() {
    // Chapter 3: x = 200 + 50 sin(0.07 (n − 1)), y = 200 + 50 sin(0.11 (n − 1)), both in [150, 250].
    let mut p = demo::<ch03::Random>();
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p.stage, ball), Point::ZERO, "the listing's ball.x = 0, until frame 1");
    for n in 1..=400 {
        p.advance_frame();
        let at = pos(&p.stage, ball);
        let expect = Point::new(wave(200.0, 50.0, 0.07, n), wave(200.0, 50.0, 0.11, n));
        assert!(near_pt(at, expect), "frame {n}: {at:?}");
        assert!((150.0..=250.0).contains(&at.x) && (150.0..=250.0).contains(&at.y));
        assert_eq!(p.stage.get(ball).unwrap().scale_x(), 1.0);
    }
}

#[test]
fn random_other_props_drives_x_and_scale() {
    // The port's variant: the x wave as in Random, the second angle on the scale (1 ± 0.5),
    // y held at the centre.
    let mut p = variant::<ch03::RandomOtherProps>();
    let ball = p.demo.ball.id;
    for n in 1..=200 {
        p.advance_frame();
        let o = p.stage.get(ball).unwrap();
        assert!(near(o.x(), wave(200.0, 50.0, 0.07, n)), "frame {n}");
        assert_eq!(o.y(), 200.0);
        assert_eq!(o.scale_x(), o.scale_y());
        assert!(near(o.scale_x(), wave(1.0, 0.5, 0.11, n)), "frame {n}");
    }
}

/// The document's drawing: its one stroke's start and vertices.
fn stroke<D>(stage: &Stage<D>) -> (Point, Vec<Point>, f64, u32) {
    let items = stage.get(stage.root()).unwrap().graphics().paths();
    let [PathItem::Stroke(s)] = items else { panic!("one stroke, got {items:?}") };
    let [c] = &s.contours[..] else { panic!("one contour") };
    let points = c
        .segments
        .iter()
        .map(|seg| match *seg {
            PathSegment::Line { to } => to,
            ref other => panic!("a straight line, got {other:?}"),
        })
        .collect();
    (c.start, points, s.style.thickness, s.style.color)
}

#[test]
fn wave2_draws_a_vertex_per_frame_and_never_clears() {
    // Chapter 3: moveTo(0, 200), then lineTo vertex k = (k, 200 + 50 sin(0.05 k)), k = 1..n; the
    // angle advances *before* the sine. A 1-px black line.
    let mut p = demo::<ch03::Wave2>();
    assert!(p.stage.get(p.stage.root()).unwrap().graphics().paths().is_empty(), "no line yet");
    p.run_frames(600);
    let (start, points, thickness, color) = stroke(&p.stage);
    assert_eq!((start, thickness, color), (Point::new(0.0, 200.0), 1.0, 0x000000));
    assert_eq!(points.len(), 600);
    for (i, v) in points.iter().enumerate() {
        let k = (i + 1) as f64;
        assert!(near_pt(*v, Point::new(k, 200.0 + (0.05 * k).sin() * 50.0)), "vertex {k}");
    }
    // "Upside down": the first half-period lies below the centre line (y grows downwards).
    assert!(points[..62].iter().all(|v| v.y > 200.0));
}

#[test]
fn circle_listing_form_starts_below_and_turns_counter_clockwise() {
    // Chapter 3: x = 200 + 50 sin(angle), y = 200 + 50 cos(angle): frame 1 at (200, 250);
    // angle π/2 → (250, 200), counter-clockwise on screen.
    let mut p = demo::<ch03::Circle>();
    let ball = p.demo.ball.id;
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(200.0, 250.0));
    check_circle(&mut p, ball);
    p.demo.angle = std::f64::consts::FRAC_PI_2;
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new(250.0, 200.0)));
    assert!(turn(&mut p, ball) < 0.0, "counter-clockwise on a y-down screen");
}

#[test]
fn circle_summary_form_starts_right_and_turns_clockwise() {
    // Chapter 3: x = 200 + 50 cos(angle), y = 200 + 50 sin(angle): frame 1 at (250, 200);
    // angle π/2 → (200, 250), below the centre: clockwise on screen.
    let mut p = variant::<ch03::CircleSummary>();
    let ball = p.demo.ball.id;
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(250.0, 200.0));
    check_circle(&mut p, ball);
    p.demo.angle = std::f64::consts::FRAC_PI_2;
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new(200.0, 250.0)));
    assert!(turn(&mut p, ball) > 0.0, "clockwise on a y-down screen");
}

/// 100 frames, every one 50 px from (200, 200), 0.1 rad apart.
fn check_circle(p: &mut Run<ch03::Circle>, ball: ObjectId) {
    let c = Point::new(200.0, 200.0);
    let mut last = pos(&p.stage, ball);
    for _ in 0..100 {
        p.advance_frame();
        let at = pos(&p.stage, ball);
        assert!(near((at - c).length(), 50.0));
        // Chord of 0.1 rad on r = 50.
        assert!(near((at - last).length(), 100.0 * 0.05f64.sin()));
        last = at;
    }
}

/// The sign of the screen-space cross product of two successive steps around the centre:
/// positive is clockwise when y points down.
fn turn<D: BookDemo>(p: &mut Run<D>, ball: ObjectId) -> f64 {
    let c = Point::new(200.0, 200.0);
    let a = pos(&p.stage, ball) - c;
    p.advance_frame();
    let b = pos(&p.stage, ball) - c;
    a.x * b.y - a.y * b.x
}

#[test]
fn oval_stays_on_its_200_by_100_ellipse() {
    // Chapter 3: for both forms: ((x − 200)/200)² + ((y − 200)/100)² = 1 every frame; the summary
    // form starts at (400, 200) and turns clockwise, the listing at (200, 300), the other way.
    let mut summary = variant::<ch03::OvalSummary>();
    let mut listing = demo::<ch03::Oval>();
    for (p, first, clockwise) in [
        (&mut summary, Point::new(400.0, 200.0), true),
        (&mut listing, Point::new(200.0, 300.0), false),
    ] {
        let ball = p.demo.ball.id;
        p.advance_frame();
        assert_eq!(pos(&p.stage, ball), first);
        let (mut min_x, mut max_x) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..126 {
            p.advance_frame();
            let at = pos(&p.stage, ball);
            let e = ((at.x - 200.0) / 200.0).powi(2) + ((at.y - 200.0) / 100.0).powi(2);
            assert!(near(e, 1.0), "{at:?}");
            (min_x, max_x) = (min_x.min(at.x), max_x.max(at.x));
        }
        assert!(min_x < 0.1 && max_x > 399.9, "x spans 0..400: [{min_x}, {max_x}]");
        assert_eq!(turn(p, ball) > 0.0, clockwise);
    }
}

#[test]
fn distance_traces_the_distance_between_its_two_squares_once() {
    // Chapter 3: one trace line, sqrt(dx² + dy²) of the two random positions in Flash's
    // number format; never negative; the squares are 4×4, black then red.
    let mut p = demo::<ch03::Distance>();
    let [a, b] = p.demo.at;
    assert_eq!((pos(&p.stage, p.demo.sprites[0]), pos(&p.stage, p.demo.sprites[1])), (a, b));
    let d = ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt();
    // Seed 1's exact line.
    assert_eq!(p.stage.take_trace(), ["484.537482147443"]);
    assert_eq!(format_number(d), "484.537482147443");
    p.run_frames(30);
    assert!(p.stage.take_trace().is_empty(), "traced once, at start");
    for (id, color) in p.demo.sprites.into_iter().zip([0x000000, 0xFF0000]) {
        let g = p.stage.get(id).unwrap().graphics();
        let r = g.bounds().unwrap();
        assert_eq!((r.x, r.y, r.width, r.height), (-2.0, -2.0, 4.0, 4.0));
        let [PathItem::Fill(f)] = g.paths() else { panic!("one fill") };
        assert_eq!(f.fill, Fill::Solid { color, alpha: 1.0 });
    }
    for seed in 0..200 {
        let mut p = start::<ch03::Distance>(seed).unwrap();
        let [a, b] = p.demo.at;
        for q in [a, b] {
            assert!((0.0..550.0).contains(&q.x) && (0.0..400.0).contains(&q.y), "{q:?}");
        }
        let line = p.stage.take_trace();
        let d = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        assert_eq!(line, [format_number(d)], "seed {seed}");
        assert!(line[0].parse::<f64>().unwrap() >= 0.0);
    }
}

fn text(p: &Run<ch03::MouseDistance>) -> String {
    p.stage.get(p.demo.text_field).unwrap().text_field().unwrap().text().to_string()
}

#[test]
fn mouse_distance_shows_the_line_and_its_length() {
    let mut p = demo::<ch03::MouseDistance>();
    let square = pos(&p.stage, p.demo.sprite1);
    assert_eq!(square, Point::new(275.0, 200.0));
    assert_eq!(pos(&p.stage, p.demo.text_field), Point::ZERO);
    // Nothing until the mouse moves.
    p.run_frames(3);
    assert_eq!(text(&p), "");
    assert!(p.stage.get(p.stage.root()).unwrap().graphics().paths().is_empty());
    // Chapter 3: dx = 8, dy = 6 → 10, either way round.
    for (x, y) in [(283.0, 206.0), (267.0, 194.0)] {
        p.stage.queue_input(StageInput::PointerMove { x, y });
        p.advance_frame();
        assert_eq!(text(&p), "10");
    }
    p.stage.queue_input(StageInput::PointerMove { x: 400.0, y: 100.0 });
    p.advance_frame();
    assert_eq!(text(&p), "160.078105935821");
    // The line is redrawn, not added to: one 1-px black stroke from the square to the mouse.
    let (start, points, thickness, color) = stroke(&p.stage);
    assert_eq!((start, points, thickness, color), (square, vec![Point::new(400.0, 100.0)], 1.0, 0));
    // Mouse on the square: 0.
    p.stage.queue_input(StageInput::PointerMove { x: 275.0, y: 200.0 });
    p.advance_frame();
    assert_eq!(text(&p), "0");
}
