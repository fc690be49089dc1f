//! The chapter 7 and 8 demos against the book's numbers,
//! through their concrete state. Input is queued the way a window or a script delivers it,
//! then frames advance.

use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::stage::StageInput;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::{ch07, ch08};
use kinetica_demos::{BookDemo, Run, Variant, start, start_variant};
use kinetica_render::CpuRenderer;

fn player<D: BookDemo>(seed: u64) -> Run<D> {
    start::<D>(seed).expect("demo starts")
}

fn variant<V: Variant>(seed: u64) -> Run<V::Base> {
    start_variant::<V>(seed).expect("variant starts")
}

fn mouse_move<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
}

fn press<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
    p.stage.queue_input(StageInput::PointerDown { x, y });
}

fn release<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerUp { x, y });
}

fn pos<S>(stage: &Stage<S>, id: ObjectId) -> Point {
    let o = stage.get(id).unwrap();
    o.position()
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn near_pt(a: Point, b: Point, tol: f64) -> bool {
    near(a.x, b.x, tol) && near(a.y, b.y, tol)
}

/// The line segments drawn on the document's graphics this frame.
fn lines_drawn<S>(stage: &Stage<S>) -> usize {
    let g = stage.get(stage.root()).unwrap().graphics();
    g.paths().iter().map(|p| p.contours().len()).sum()
}

// ---- chapter 7 -------------------------------------------------------------------------------

#[test]
fn mouse_events_traces_ball_then_stage() {
    // MouseEvents: ball at (100,100), r = 40.
    let mut p = player::<ch07::MouseEvents>(0);
    assert_eq!(pos(&p.stage, p.demo.ball.id), Point::new(100.0, 100.0));
    p.run_frames(2);
    assert!(p.stage.take_trace().is_empty(), "nothing without input");
    // Over the ball (30 px from the centre): every event twice, the ball's first.
    press(&mut p, 130.0, 100.0);
    p.advance_frame();
    assert_eq!(
        p.stage.take_trace(),
        ["mouse move - ball", "mouse move - stage", "mouse down - ball", "mouse down - stage"]
    );
    release(&mut p, 130.0, 100.0);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouse up - ball", "mouse up - stage"]);
    // (130,130) is inside the bounding box but 42.4 px from the centre: the stage only.
    press(&mut p, 130.0, 130.0);
    release(&mut p, 130.0, 130.0);
    p.advance_frame();
    assert_eq!(
        p.stage.take_trace(),
        ["mouse move - stage", "mouse down - stage", "mouse up - stage"]
    );
    // Moving over the empty stage.
    mouse_move(&mut p, 400.0, 300.0);
    mouse_move(&mut p, 410.0, 300.0);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["mouse move - stage", "mouse move - stage"]);
}

#[test]
fn mouse_move_drag_snaps_the_centre_and_stops_on_release() {
    // MouseMoveDrag: press at (120,100), move to (300,300) → ball at (300,300).
    let mut p = player::<ch07::MouseMoveDrag>(0);
    let (ball, root) = (p.demo.ball.id, p.stage.root());
    // The stage's move/up handlers are registered only between down and up: removing one
    // reports whether it was there (the root always carries the registry's own hooks, so
    // hasEventListener cannot tell).
    let registered = |p: &mut Run<ch07::MouseMoveDrag>, kind, id| {
        let was = p.stage.remove_event_listener(root, kind, id, false);
        if was {
            p.stage.add_listener(root, kind, id).unwrap();
        }
        was
    };
    let (on_move, on_up) = (p.demo.on_move, p.demo.on_up);
    assert!(!registered(&mut p, EventType::MouseMove, on_move));
    press(&mut p, 120.0, 100.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(100.0, 100.0), "no move yet");
    assert!(registered(&mut p, EventType::MouseMove, on_move));
    assert!(registered(&mut p, EventType::MouseUp, on_up));
    mouse_move(&mut p, 300.0, 300.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(300.0, 300.0), "the centre snaps to the mouse");
    release(&mut p, 300.0, 300.0);
    p.advance_frame();
    assert!(!registered(&mut p, EventType::MouseMove, on_move));
    assert!(!registered(&mut p, EventType::MouseUp, on_up));
    mouse_move(&mut p, 200.0, 250.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(300.0, 300.0), "released: moves do nothing");
}

#[test]
fn drag_keeps_the_offset_and_lock_center_snaps() {
    // Drag: ball (100,100), press (120,100), move (220,150) → (200,150).
    let mut p = player::<ch07::Drag>(0);
    let ball = p.demo.ball.id;
    press(&mut p, 120.0, 100.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(100.0, 100.0), "no snap");
    mouse_move(&mut p, 220.0, 150.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(200.0, 150.0));
    release(&mut p, 220.0, 150.0);
    mouse_move(&mut p, 400.0, 350.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(200.0, 150.0), "dropped");
    assert_eq!(p.stage.dragged(), None);

    // startDrag(true): press (120,100) → (120,100); move (220,150) → (220,150).
    let mut p = variant::<ch07::DragLockCenter>(0);
    press(&mut p, 120.0, 100.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(120.0, 100.0));
    mouse_move(&mut p, 220.0, 150.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(220.0, 150.0));
}

#[test]
fn drag_bounds_clamps_to_the_rectangle() {
    // Bounded drag, Rectangle(100,100,300,300): x, y ∈ [100, 400].
    let mut p = variant::<ch07::DragBounds>(0);
    let ball = p.demo.ball.id;
    press(&mut p, 100.0, 100.0); // at the centre: offset 0
    p.advance_frame();
    for (to, at) in [
        ((0.0, 0.0), (100.0, 100.0)),
        ((500.0, 250.0), (400.0, 250.0)),
        ((250.0, 600.0), (250.0, 400.0)),
    ] {
        mouse_move(&mut p, to.0, to.1);
        p.advance_frame();
        assert_eq!(pos(&p.stage, ball), Point::new(at.0, at.1), "pointer at {to:?}");
    }
    assert_eq!(p.demo.overlays(&p.stage).len(), 4, "the rectangle's four sides");
    assert_eq!(ch07::DRAG_BOUNDS.right(), 400.0);
}

#[test]
fn drag_and_move1_keeps_moving_while_dragged() {
    // The motion runs during the drag: every frame the ball ends one velocity step off the
    // pointer's hold ("slipping out of your hand").
    let mut p = player::<ch07::DragAndMove1>(3);
    let ball = p.demo.ball.id;
    press(&mut p, 275.0, 200.0);
    p.advance_frame();
    let v = p.demo.ball.vel;
    assert!(v != Point::ZERO, "velocity kept through the press");
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0) + v, "moved off the pointer");
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0) + p.demo.ball.vel);
    release(&mut p, 275.0, 200.0);
    // at rest on the floor y ends every frame at H − r = 360, vy → −0.2058824.
    p.run_frames(1500);
    assert_eq!(pos(&p.stage, ball).y, 360.0);
    assert!(near(p.demo.ball.vel.y, -0.7 * 0.5 / 1.7, 1e-6), "{}", p.demo.ball.vel.y);
}

#[test]
fn drag_and_move2_pauses_and_drops_from_rest() {
    // DragAndMove2: MOUSE_DOWN zeroes v and pauses; after MOUSE_UP the first frame
    // gives vy = 0.5, vx = 0.
    let mut p = player::<ch07::DragAndMove2>(3);
    let ball = p.demo.ball.id;
    p.advance_frame();
    let at = pos(&p.stage, ball);
    press(&mut p, at.x + 10.0, at.y);
    p.advance_frame();
    assert_eq!(p.demo.ball.vel, Point::ZERO);
    assert_eq!(pos(&p.stage, ball), at, "paused while the pointer is still");
    p.run_frames(5);
    assert_eq!(pos(&p.stage, ball), at);
    mouse_move(&mut p, 210.0, 150.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(200.0, 150.0));
    release(&mut p, 210.0, 150.0);
    p.advance_frame();
    assert_eq!(p.demo.ball.vel, Point::new(0.0, 0.5));
    assert_eq!(pos(&p.stage, ball), Point::new(200.0, 150.5), "falls straight down");
}

// ---- chapter 8: easing ---------------------------------------------------------------------

#[test]
fn easing1_covers_a_fifth_of_the_distance() {
    // Easing1: (275,200) from (0,0) → (55,40), (99,72), (134.2,97.6).
    let mut p = player::<ch08::Easing1>(0);
    let ball = p.demo.sprite;
    for at in [(55.0, 40.0), (99.0, 72.0), (134.2, 97.6)] {
        p.advance_frame();
        assert!(near_pt(pos(&p.stage, ball), at.into(), 1e-9), "{:?}", pos(&p.stage, ball));
    }
    // Easing 0.2, 0 → 100.
    let mut p = player::<ch08::Easing1>(0);
    p.demo.target = Point::new(100.0, 0.0);
    let book =
        [20.0, 36.0, 48.8, 59.04, 67.232, 73.7856, 79.02848, 83.222784, 86.578227, 89.262582];
    let mut xs = Vec::new();
    for _ in 0..21 {
        p.advance_frame();
        xs.push(pos(&p.stage, ball).x);
    }
    for (x, b) in xs.iter().zip(book) {
        assert!(near(*x, b, 1e-6), "{x} vs {b}");
    }
    assert!(100.0 - xs[19] >= 1.0 && near(xs[20], 99.0777, 1e-4), "within 1 px after frame 21");
    // Easing 0.5 (the book's trace).
    let mut p = player::<ch08::Easing1>(0);
    p.demo.target = Point::new(100.0, 0.0);
    p.demo.p.easing = 0.5;
    let xs: Vec<f64> = (0..20)
        .map(|_| {
            p.advance_frame();
            pos(&p.stage, ball).x
        })
        .collect();
    assert_eq!(xs[..6], [50.0, 75.0, 87.5, 93.75, 96.875, 98.4375]);
    assert_eq!(xs[18], 99.99980926513672);
    assert_eq!(xs[19], 99.99990463256836);
}

#[test]
fn easing2_pauses_while_dragged_and_resumes_from_the_drop() {
    // Easing2.
    let mut p = player::<ch08::Easing2>(0);
    let ball = p.demo.ball.id;
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(55.0, 40.0));
    press(&mut p, 60.0, 40.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, ball), Point::new(55.0, 40.0), "no easing while held");
    mouse_move(&mut p, 300.0, 300.0);
    p.run_frames(3);
    assert_eq!(pos(&p.stage, ball), Point::new(295.0, 300.0), "pointer + offset");
    release(&mut p, 300.0, 300.0);
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new(291.0, 280.0), 1e-9), "eases from the drop");
}

#[test]
fn easing_off_stops_on_frame_27_and_removes_its_listener() {
    // EasingOff: W = 550 → "done" and the removal on frame 27, x == 275 exactly.
    let mut p = player::<ch08::EasingOff>(0);
    let ball = p.demo.ball.id;
    assert!(p.stage.has_event_listener(ball, EventType::EnterFrame));
    p.run_frames(26);
    assert!(p.stage.take_trace().is_empty());
    assert!(p.stage.has_event_listener(ball, EventType::EnterFrame));
    assert!(pos(&p.stage, ball).x < 275.0);
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["done"]);
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0));
    assert!(!p.stage.has_event_listener(ball, EventType::EnterFrame), "the listener is gone");
    p.run_frames(5);
    assert!(p.stage.take_trace().is_empty(), "traced once");
    assert!(p.stage.take_listener_errors().is_empty());
    // W = 500 (targetX 250) → frame 26.
    let mut p = player::<ch08::EasingOff>(0);
    p.demo.target_x = 250.0;
    p.run_frames(25);
    assert!(p.stage.take_trace().is_empty());
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["done"]);
    assert_eq!(pos(&p.stage, ball).x, 250.0);
}

#[test]
fn ease_to_mouse_and_the_trailer() {
    // EaseToMouse: mouse (100,100), ball from (0,0) → (20,20), (36,36).
    let mut p = player::<ch08::EaseToMouse>(0);
    assert_eq!(p.demo.balls.len(), 1);
    mouse_move(&mut p, 100.0, 100.0);
    p.advance_frame();
    assert_eq!(pos(&p.stage, p.demo.balls[0].id), Point::new(20.0, 20.0));
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, p.demo.balls[0].id), Point::new(36.0, 36.0), 1e-12));
    // MouseTrailer: each ball eases toward the one before it, already moved this frame.
    let mut p = variant::<ch08::MouseTrailer>(0);
    assert_eq!(p.demo.balls.len(), 10);
    assert!(p.demo.balls.iter().all(|b| b.radius == 10.0));
    mouse_move(&mut p, 100.0, 100.0);
    p.advance_frame();
    let xs: Vec<f64> = p.demo.balls.iter().map(|b| pos(&p.stage, b.id).x).collect();
    assert_eq!(xs[..3], [20.0, 4.0, 0.8]);
    p.run_frames(400);
    assert!(p.demo.balls.iter().all(|b| near_pt(
        pos(&p.stage, b.id),
        Point::new(100.0, 100.0),
        1e-6
    )));
}

#[test]
fn ease_alpha_fades_in() {
    // Alpha 0 → 1, easing 0.2: 0.2, 0.36, 0.488 (exact, no 1/256 steps).
    let mut p = variant::<ch08::EaseAlpha>(0);
    let ball = p.demo.sprite;
    assert_eq!(p.stage.get(ball).unwrap().alpha(), 0.0);
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0));
    for a in [0.2, 0.36, 0.488] {
        p.advance_frame();
        assert!(near(p.stage.get(ball).unwrap().alpha(), a, 1e-12));
    }
    p.run_frames(300);
    assert!(near(p.stage.get(ball).unwrap().alpha(), 1.0, 1e-12));
    assert_eq!(pos(&p.stage, ball), Point::new(275.0, 200.0), "it rests at the centre");
}

#[test]
fn ease_rotation_never_settles() {
    // Rotation 90 → 270 with Flash's (−180, 180] read-back: it cycles.
    let mut p = variant::<ch08::EaseRotation>(0);
    let arrow = p.demo.sprite;
    assert_eq!(p.stage.get(arrow).unwrap().rotation(), 90.0);
    let book = [
        126.0, 154.8, 177.84, -163.73, -76.98, -7.59, 47.93, 92.35, 127.88, 156.3, 179.04, -162.77,
    ];
    for r in book {
        p.advance_frame();
        let got = p.stage.get(arrow).unwrap().rotation();
        assert!(near(got, r, 0.01), "{got} vs {r}");
    }
    let area = p.stage.get(arrow).unwrap().graphics().rect().unwrap();
    assert_eq!((area.width, area.height), (100.0, 100.0), "the book's Arrow");
}

#[test]
fn ease_color_recombines_truncated_channels() {
    // Colour, easing 0.2: red 255 → 204, 163.2, 130.56, 104.448, 83.5584;
    // `red << 16` = 0xCC0000, 0xA30000, 0x820000, 0x680000, 0x530000. Blue rises
    // 51, 91.8, 124.44, 150.552, 171.4416 at the same time.
    let mut p = variant::<ch08::EaseColor>(0);
    assert_eq!(p.demo.color(), 0xFF0000);
    let reds = [204.0, 163.2, 130.56, 104.448, 83.5584];
    let colors = [0xCC0033, 0xA3005B, 0x82007C, 0x680096, 0x5300AB];
    let mut cpu = CpuRenderer::new();
    for (red, color) in reds.into_iter().zip(colors) {
        p.advance_frame();
        assert!(near(p.demo.rgb[0], red, 1e-9), "{:?}", p.demo.rgb);
        assert_eq!(p.demo.color() & 0xFF0000, color & 0xFF0000);
        assert_eq!(p.demo.color(), color, "{:06X}", p.demo.color());
        let px = cpu.render(&p.stage.render_list()).unwrap().get_pixel(275, 200).0;
        let shown = u32::from(px[0]) << 16 | u32::from(px[1]) << 8 | u32::from(px[2]);
        assert_eq!(shown, color, "the ball is filled with it: {shown:06X}");
    }
    // Red reaches 0 only through the truncation (frame 25: 0.963 → 0). Blue stalls one
    // ulp short of 255 (a fifth of the last ulp rounds away), so the colour ends 0x0000FE.
    p.run_frames(20);
    assert_eq!(p.demo.color() >> 16, 0);
    assert!(p.demo.rgb[0] > 0.0);
    p.run_frames(300);
    assert_eq!(p.demo.rgb[2], 254.99999999999994);
    assert_eq!(p.demo.color(), 0x0000FE);
}

// ---- chapter 8: springs --------------------------------------------------------------------

#[test]
fn spring1_oscillates_forever() {
    // Spring1, from 0 to 100 (targetX moved to 100 for the book's walkthrough).
    let mut p = player::<ch08::Spring1>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p.stage, ball), Point::new(0.0, 200.0));
    assert_eq!(p.demo.target_x, 275.0);
    p.demo.target_x = 100.0;
    let book = [
        (10.0, 10.0),
        (19.0, 29.0),
        (26.1, 55.1),
        (30.59, 85.69),
        (32.021, 117.711),
        (30.2499, 147.9609),
    ];
    for (vx, x) in book {
        p.advance_frame();
        assert!(near(p.demo.ball.vel.x, vx, 1e-9) && near(pos(&p.stage, ball).x, x, 1e-9));
    }
    let mut p = player::<ch08::Spring1>(0);
    p.demo.target_x = 100.0;
    let (mut lo, mut hi, mut crossings) = (f64::MAX, f64::MIN, Vec::new());
    for frame in 1..=3000 {
        let before = pos(&p.stage, ball).x;
        p.advance_frame();
        let x = pos(&p.stage, ball).x;
        (lo, hi) = (lo.min(x), hi.max(x));
        if before < 100.0 && x >= 100.0 && crossings.len() < 6 {
            crossings.push(frame);
        }
        assert_eq!(pos(&p.stage, ball).y, 200.0);
    }
    assert_eq!(crossings, [5, 25, 45, 64, 84, 104]);
    assert!(near(lo, -1.274, 0.005) && near(hi, 201.270, 0.005), "{lo} {hi}");
}

#[test]
fn spring2_settles() {
    // Spring2 (friction 0.95), 0 → 100.
    let mut p = player::<ch08::Spring2>(0);
    let ball = p.demo.ball.id;
    p.demo.target_x = 100.0;
    let book = [
        (9.5, 9.5),
        (17.6225, 27.1225),
        (23.664737, 50.787237),
        (27.156713, 77.943951),
        (27.894202, 105.838153),
    ];
    for (vx, x) in book {
        p.advance_frame();
        assert!(near(p.demo.ball.vel.x, vx, 1e-6) && near(pos(&p.stage, ball).x, x, 1e-6));
    }
    let mut p = player::<ch08::Spring2>(0);
    p.demo.target_x = 100.0;
    let (mut max, mut last_far) = (0.0_f64, 0);
    for frame in 1..=1000 {
        p.advance_frame();
        let x = pos(&p.stage, ball).x;
        max = max.max(x);
        if (x - 100.0).abs() >= 1.0 || p.demo.ball.vel.x.abs() >= 1.0 {
            last_far = frame;
        }
    }
    assert!(near(max, 177.4678, 1e-4), "{max}");
    assert_eq!(last_far + 1, 173, "from frame 173 on, |d| < 1 and |v| < 1");
}

#[test]
fn spring3_goes_straight_and_its_variant_curves() {
    // Spring3: from (0,0) to (275,200) along y = (200/275)·x.
    let mut p = player::<ch08::Spring3>(0);
    let ball = p.demo.ball.id;
    for _ in 0..500 {
        p.advance_frame();
        let at = pos(&p.stage, ball);
        assert!(near(at.y, 200.0 / 275.0 * at.x, 1e-9), "{at:?}");
    }
    assert!(near_pt(pos(&p.stage, ball), Point::new(275.0, 200.0), 0.05));
    // vx = 50 at the start bends the path off the line.
    let mut p = variant::<ch08::Spring3InitialVx>(0);
    assert_eq!(p.demo.ball.vel.x, 50.0);
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new((50.0 + 27.5) * 0.95, 20.0 * 0.95), 1e-9));
    let off_line = (0..100).any(|_| {
        p.advance_frame();
        let at = pos(&p.stage, ball);
        (at.y - 200.0 / 275.0 * at.x).abs() > 20.0
    });
    assert!(off_line);
}

#[test]
fn spring4_follows_the_mouse() {
    let mut p = player::<ch08::Spring4>(0);
    let ball = p.demo.ball.id;
    mouse_move(&mut p, 100.0, 0.0);
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new(9.5, 0.0), 1e-12), "Spring2's first step");
    mouse_move(&mut p, 400.0, 300.0);
    p.run_frames(1500);
    assert!(near_pt(pos(&p.stage, ball), Point::new(400.0, 300.0), 1e-6));
}

#[test]
fn spring5_hangs_fifty_pixels_below() {
    // Spring5: mouse fixed at (100,100) → (100, 150).
    let mut p = player::<ch08::Spring5>(0);
    let ball = p.demo.ball.id;
    mouse_move(&mut p, 100.0, 100.0);
    p.run_frames(2000);
    assert!(near_pt(pos(&p.stage, ball), Point::new(100.0, 150.0), 1e-6));
    assert_eq!(lines_drawn(&p.stage), 1, "one line");
}

#[test]
fn chain_array_hangs_five_balls() {
    // ChainArray(5): mouse (100,100) → (100,150) … (100,350).
    let mut p = player::<ch08::ChainArray>(0);
    assert_eq!(p.demo.balls.len(), 5);
    assert!(p.demo.balls.iter().all(|b| b.radius == 20.0));
    // the balls in addChild order, the line on the document's graphics beneath them.
    let root = p.stage.root();
    let ids: Vec<ObjectId> = p.demo.balls.iter().map(|b| b.id).collect();
    assert_eq!(p.stage.get(root).unwrap().children(), &ids[..]);
    mouse_move(&mut p, 100.0, 100.0);
    p.run_frames(3000);
    for (i, b) in p.demo.balls.iter().enumerate() {
        let at = pos(&p.stage, b.id);
        assert!(near_pt(at, Point::new(100.0, 150.0 + 50.0 * i as f64), 1e-6), "{i}: {at:?}");
    }
    // The same numbers as Chain: both use the updated predecessor each frame.
    let mut c = player::<ch08::Chain>(0);
    let mut a = player::<ch08::ChainArray>(0);
    mouse_move(&mut c, 300.0, 60.0);
    mouse_move(&mut a, 300.0, 60.0);
    c.run_frames(40);
    a.run_frames(40);
    for (x, y) in c.demo.balls.iter().zip(&a.demo.balls) {
        assert_eq!(pos(&c.stage, x.id), pos(&a.stage, y.id));
    }
}

#[test]
fn multi_spring_settles_at_the_centroid() {
    // MultiSpring: handles (100,100), (300,100), (200,400), ball from (0,0) →
    // frame 1 v = (48, 48), pos (48, 48); converges to (200, 200).
    let mut p = player::<ch08::MultiSpring>(0);
    assert_eq!(p.demo.handles.len(), 3);
    assert!(p.demo.handles.iter().all(|h| h.radius == 10.0 && h.color == 0x0000FF));
    // ball first, handles on top.
    let root = p.stage.root();
    let order: Vec<ObjectId> = p.stage.get(root).unwrap().children().to_vec();
    let mut want = vec![p.demo.ball.id];
    want.extend(p.demo.handles.iter().map(|h| h.id));
    assert_eq!(order, want);
    for (h, at) in p.demo.handles.iter().zip([(100.0, 100.0), (300.0, 100.0), (200.0, 400.0)]) {
        p.stage.get_mut(h.id).unwrap().set_position(at.0, at.1);
    }
    let ball = p.demo.ball.id;
    p.advance_frame();
    assert!(near_pt(p.demo.ball.vel, Point::new(48.0, 48.0), 1e-12));
    assert!(near_pt(pos(&p.stage, ball), Point::new(48.0, 48.0), 1e-12));
    p.run_frames(500);
    assert!(near_pt(pos(&p.stage, ball), Point::new(200.0, 200.0), 1e-9));
    // Dragging the bottom handle to (200,100) moves the equilibrium to the new centroid.
    press(&mut p, 200.0, 395.0);
    p.advance_frame();
    assert_eq!(p.stage.dragged(), Some(p.demo.handles[2].id));
    mouse_move(&mut p, 200.0, 95.0);
    p.advance_frame();
    release(&mut p, 200.0, 95.0);
    p.advance_frame();
    assert_eq!(p.stage.dragged(), None, "the document's MOUSE_UP stops the drag");
    assert_eq!(pos(&p.stage, p.demo.handles[2].id), Point::new(200.0, 100.0));
    p.run_frames(500);
    assert!(near_pt(pos(&p.stage, ball), Point::new(200.0, 100.0), 1e-9));
    assert_eq!(lines_drawn(&p.stage), 3, "a line per handle");
}

#[test]
fn offset_spring_rests_a_spring_length_away() {
    // OffsetSpring: mouse (200,0), ball from (0,0) → frame 1 vx = 9.5, x = 9.5;
    // converges to (100, 0).
    let mut p = player::<ch08::OffsetSpring>(0);
    let ball = p.demo.ball.id;
    mouse_move(&mut p, 200.0, 0.0);
    p.advance_frame();
    assert!(near(p.demo.ball.vel.x, 9.5, 1e-12) && near(pos(&p.stage, ball).x, 9.5, 1e-12));
    p.run_frames(2000);
    assert!(near_pt(pos(&p.stage, ball), Point::new(100.0, 0.0), 1e-6));
    // Mouse (300,400): frame 1 (22.8, 30.4); it overshoots through the mouse and settles at
    // (360, 480), 100 px away on the far side.
    let mut p = player::<ch08::OffsetSpring>(0);
    mouse_move(&mut p, 300.0, 400.0);
    p.advance_frame();
    assert!(near_pt(pos(&p.stage, ball), Point::new(22.8, 30.4), 1e-9));
    p.run_frames(3000);
    let at = pos(&p.stage, ball);
    assert!(near_pt(at, Point::new(360.0, 480.0), 1e-6), "{at:?}");
    assert!(near(Point::distance(at, Point::new(300.0, 400.0)), 100.0, 1e-6));
}

#[test]
fn double_spring_keeps_a_hundred_pixels() {
    // DoubleSpring: balls already 100 apart stay exactly there.
    let mut p = player::<ch08::DoubleSpring>(0);
    assert_eq!(p.demo.balls.len(), 2);
    let [a, b] = [p.demo.balls[0].id, p.demo.balls[1].id];
    p.stage.get_mut(a).unwrap().set_position(100.0, 100.0);
    p.stage.get_mut(b).unwrap().set_position(200.0, 100.0);
    p.run_frames(100);
    assert!(near_pt(pos(&p.stage, a), Point::new(100.0, 100.0), 1e-9));
    assert!(near_pt(pos(&p.stage, b), Point::new(200.0, 100.0), 1e-9));
    // (100,100) and (150,100): ball0 → 95.25 (vx −4.75), then ball1 → 154.29875 (4.29875).
    let mut p = player::<ch08::DoubleSpring>(0);
    p.stage.get_mut(a).unwrap().set_position(100.0, 100.0);
    p.stage.get_mut(b).unwrap().set_position(150.0, 100.0);
    p.advance_frame();
    assert!(near(pos(&p.stage, a).x, 95.25, 1e-12) && near(p.demo.balls[0].vel.x, -4.75, 1e-12));
    assert!(near(pos(&p.stage, b).x, 154.29875, 1e-12));
    assert!(near(p.demo.balls[1].vel.x, 4.29875, 1e-12));
    for frame in 2..=3000 {
        p.advance_frame();
        if frame >= 2475 {
            let d = Point::distance(pos(&p.stage, a), pos(&p.stage, b));
            assert!(near(d, 100.0, 0.001), "frame {frame}: {d}");
        }
    }
    assert!(near(pos(&p.stage, a).y, 100.0, 1e-9), "no vertical drift");
    assert_eq!(lines_drawn(&p.stage), 1, "one line");
}

#[test]
fn double_spring_skips_the_dragged_ball() {
    // DoubleSpring dragging: the held ball follows the drag only; the other springs to
    // it. The stage's MOUSE_UP clears the flags.
    let mut p = player::<ch08::DoubleSpring>(0);
    let [a, b] = [p.demo.balls[0].id, p.demo.balls[1].id];
    p.stage.get_mut(a).unwrap().set_position(100.0, 100.0);
    p.stage.get_mut(b).unwrap().set_position(300.0, 100.0);
    press(&mut p, 105.0, 100.0);
    p.advance_frame();
    assert_eq!(p.demo.dragging, [true, false]);
    assert_eq!(pos(&p.stage, a), Point::new(100.0, 100.0), "not integrated while held");
    assert!(near(pos(&p.stage, b).x, 300.0 - 100.0 * 0.1 * 0.95, 1e-9), "ball1 springs to it");
    mouse_move(&mut p, 105.0, 300.0);
    p.run_frames(1500);
    assert_eq!(pos(&p.stage, a), Point::new(100.0, 300.0));
    assert!(near(Point::distance(pos(&p.stage, a), pos(&p.stage, b)), 100.0, 1e-6));
    release(&mut p, 105.0, 300.0);
    p.advance_frame();
    assert_eq!(p.demo.dragging, [false, false]);
    assert_eq!(p.stage.dragged(), None);
}

#[test]
fn double_spring_triangle_settles_into_a_triangle() {
    let mut p = variant::<ch08::DoubleSpringTriangle>(1);
    assert_eq!(p.demo.balls.len(), 3);
    p.run_frames(3000);
    let at: Vec<Point> = p.demo.balls.iter().map(|b| pos(&p.stage, b.id)).collect();
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let d = Point::distance(at[i], at[j]);
        assert!(near(d, 100.0, 0.01), "{i}-{j}: {d}");
    }
    assert_eq!(lines_drawn(&p.stage), 3, "a line per pair");
}
