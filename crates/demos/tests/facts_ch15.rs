//! Chapter 15's 3D demos against the book's numbers,
//! through their concrete state. Frame n is the n-th ENTER_FRAME, read after the handler;
//! input queued before `advance_frame` is dispatched at the start of that frame.

use kinetica_core::events::Keyboard;
use kinetica_core::geom::{ColorTransform, Point};
use kinetica_core::stage::StageInput;
use kinetica_core::three::{Vec3, rotate_x, rotate_y};
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::ch15;
use kinetica_demos::{BookDemo, Overlay, Run, RunningDemo, Variant, start, start_variant};
use kinetica_render::CpuRenderer;

const TOL: f64 = 1e-9;

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL
}

fn near3(a: Vec3, b: Vec3) -> bool {
    near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z)
}

fn demo<D: BookDemo>() -> Run<D> {
    start::<D>(1).expect("demo starts")
}

fn variant<V: Variant>() -> Run<V::Base> {
    start_variant::<V>(1).expect("variant starts")
}

fn key<D: BookDemo>(p: &mut Run<D>, key_code: u32) {
    p.stage.queue_input(StageInput::KeyDown { key_code, char_code: 0 });
}

/// Presses `key_code` `n` times in one frame (auto-repeat), then runs that frame.
fn presses<D: BookDemo>(p: &mut Run<D>, key_code: u32, n: usize) {
    for _ in 0..n {
        key(p, key_code);
    }
    p.advance_frame();
}

fn mouse<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
}

/// (x, y, scaleX, scaleY, visible) of a sprite.
fn sprite<S>(stage: &Stage<S>, id: ObjectId) -> (f64, f64, f64, f64, bool) {
    let o = stage.get(id).unwrap();
    (o.x(), o.y(), o.scale_x(), o.scale_y(), o.visible())
}

fn children<S>(stage: &Stage<S>) -> Vec<ObjectId> {
    stage.get(stage.root()).unwrap().children().to_vec()
}

fn pixel<D: BookDemo>(p: &Run<D>, x: u32, y: u32) -> [u8; 4] {
    CpuRenderer::new().render(&p.stage.render_list()).unwrap().get_pixel(x, y).0
}

#[test]
fn perspective_scales_the_ball_toward_the_vanishing_point() {
    // scale = fl / (fl + z) for z = 0, 100, 200, 250, 300, 9750.
    for mut p in [demo::<ch15::Perspective1>(), variant::<ch15::Perspective2>()] {
        let ball = p.demo.ball.id;
        mouse(&mut p, 375.0, 350.0);
        p.advance_frame();
        assert_eq!(sprite(&p.stage, ball), (375.0, 350.0, 1.0, 1.0, true), "z = 0: no change");
        for (presses_up, scale) in [
            (20, 0.7142857142857143),
            (20, 0.5555555555555556),
            (10, 0.5),
            (10, 0.45454545454545453),
        ] {
            self::presses(&mut p, Keyboard::UP, presses_up);
            let (x, y, sx, sy, visible) = sprite(&p.stage, ball);
            assert!(near(sx, scale) && sx == sy && visible, "{sx}");
            // vp + (xpos, ypos) · scale with (xpos, ypos) = mouse − vp = (100, 150).
            assert!(near(x, 275.0 + 100.0 * scale) && near(y, 200.0 + 150.0 * scale));
        }
        assert_eq!(p.demo.ball.pos.z, 300.0, "5 per key press");
        p.demo.ball.pos.z = 9750.0;
        p.advance_frame();
        assert!(near(sprite(&p.stage, ball).2, 0.025));
        // (200, 300) at z = 250 lands at vp + (100, 150). The virtual mouse may lie
        // off the stage.
        p.demo.ball.pos.z = 250.0;
        p.stage.display_mut().set_mouse_position(Point::new(475.0, 500.0));
        p.advance_frame();
        assert_eq!(sprite(&p.stage, ball), (375.0, 350.0, 0.5, 0.5, true));
    }
}

#[test]
fn perspective1_mirrors_behind_the_eye_and_perspective2_hides_it() {
    // z = −249 gives scale 250; z = −500 gives −1, mirrored through the vanishing
    // point; z = −250 divides by zero.
    let mut p = demo::<ch15::Perspective1>();
    let ball = p.demo.ball.id;
    mouse(&mut p, 375.0, 250.0);
    p.demo.ball.pos.z = -249.0;
    p.advance_frame();
    assert_eq!(
        sprite(&p.stage, ball),
        (275.0 + 100.0 * 250.0, 200.0 + 50.0 * 250.0, 250.0, 250.0, true)
    );
    p.demo.ball.pos.z = -250.0;
    p.advance_frame();
    // Infinite scale and position: the port keeps the last finite ones.
    assert_eq!(sprite(&p.stage, ball).2, 250.0);
    for _ in 0..50 {
        presses(&mut p, Keyboard::DOWN, 1);
    }
    assert_eq!(p.demo.ball.pos.z, -500.0);
    assert_eq!(sprite(&p.stage, ball), (175.0, 150.0, -1.0, -1.0, true), "opposite the mouse");

    // with the guard, visible iff z > −fl.
    let mut p = variant::<ch15::Perspective2>();
    let ball = p.demo.ball.id;
    for (z, visible) in [(-250.0, false), (-249.999, true), (-500.0, false), (0.0, true)] {
        p.demo.ball.pos.z = z;
        p.advance_frame();
        assert_eq!(sprite(&p.stage, ball).4, visible, "z = {z}");
    }
    p.demo.ball.pos.z = -249.999;
    p.advance_frame();
    assert!((sprite(&p.stage, ball).2 - 250_000.0).abs() < 1e-3);
}

#[test]
fn velocity3d_moves_then_applies_friction() {
    // v = (1, 0, 0) from rest: x = 1, vx = 0.98; then x = 1.98, vx = 0.9604.
    let mut p = demo::<ch15::Velocity3D>();
    presses(&mut p, Keyboard::RIGHT, 1);
    assert_eq!((p.demo.ball.pos.x, p.demo.ball.vel.x), (1.0, 0.98));
    assert_eq!(sprite(&p.stage, p.demo.ball.id).0, 276.0);
    p.advance_frame();
    assert!(near(p.demo.ball.pos.x, 1.98) && near(p.demo.ball.vel.x, 0.9604));
    // The other five keys: UP/DOWN on y, LEFT on x, SHIFT away, CONTROL nearer.
    let mut p = demo::<ch15::Velocity3D>();
    for k in [Keyboard::UP, Keyboard::UP, Keyboard::DOWN, Keyboard::LEFT, Keyboard::SHIFT] {
        key(&mut p, k);
    }
    key(&mut p, Keyboard::CONTROL);
    key(&mut p, Keyboard::SHIFT);
    p.advance_frame();
    assert_eq!(p.demo.ball.pos, Vec3::new(-1.0, -1.0, 1.0));
    // Far away the ball shrinks toward the centre.
    for _ in 0..30 {
        presses(&mut p, Keyboard::SHIFT, 1);
    }
    let (x, y, s, _, visible) = sprite(&p.stage, p.demo.ball.id);
    assert!(visible && s < 0.5 && (x - 275.0).abs() < 30.0 && (y - 200.0).abs() < 30.0);
}

#[test]
fn bounce3d_puts_the_ball_back_against_the_wall() {
    // xpos 90, vx 5, r 15, right 100 → 85, −5; −95, −5 → −85, 5. The front wall is
    // the larger z.
    let mut p = demo::<ch15::Bounce3D>();
    assert_eq!(p.demo.balls.len(), 1);
    let b = &mut p.demo.balls[0];
    assert_eq!((b.radius, b.pos), (15.0, Vec3::ZERO));
    for v in [b.vel.x, b.vel.y, b.vel.z] {
        assert!((-5.0..5.0).contains(&v));
    }
    (b.pos, b.vel) = (Vec3::new(90.0, 0.0, 90.0), Vec3::new(5.0, 0.0, 5.0));
    p.advance_frame();
    assert_eq!(
        (p.demo.balls[0].pos, p.demo.balls[0].vel),
        (Vec3::new(85.0, 0.0, 85.0), Vec3::new(-5.0, 0.0, -5.0))
    );
    let b = &mut p.demo.balls[0];
    (b.pos, b.vel) = (Vec3::new(-95.0, -95.0, 0.0), Vec3::new(-5.0, -5.0, 0.0));
    p.advance_frame();
    let b = p.demo.balls[0];
    assert_eq!((b.pos, b.vel), (Vec3::new(-85.0, -85.0, 0.0), Vec3::new(5.0, 5.0, 0.0)));
    // Projected: z = 0, so scale 1 about the centre.
    assert_eq!(sprite(&p.stage, b.id), (190.0, 115.0, 1.0, 1.0, true));
    // Overlays: the invisible box's twelve edges and the ball's velocity. The near top-left
    // corner (−100, −100, −100) projects at scale 250/150.
    let overlays = p.overlays();
    let edges: Vec<(Point, Point)> = overlays
        .iter()
        .filter_map(|o| match *o {
            Overlay::Segment { from, to } => Some((from, to)),
            _ => None,
        })
        .collect();
    assert_eq!((edges.len(), overlays.len()), (12, 13));
    let k = 250.0 / 150.0;
    let corner = Point::new(275.0 - 100.0 * k, 200.0 - 100.0 * k);
    assert_eq!(edges.iter().filter(|(from, _)| Point::distance(*from, corner) < TOL).count(), 3);
}

#[test]
fn multi_bounce_keeps_50_balls_in_the_box_in_creation_order() {
    for mut p in [variant::<ch15::MultiBounce3D>(), variant::<ch15::MultiBounce3DOutlined>()] {
        let ids: Vec<ObjectId> = p.demo.balls.iter().map(|b| b.id).collect();
        assert_eq!(ids.len(), 50);
        assert!(p.demo.balls.iter().all(|b| b.pos == Vec3::ZERO && b.radius == 15.0));
        p.run_frames(300);
        for b in &p.demo.balls {
            assert!([b.pos.x, b.pos.y, b.pos.z].iter().all(|c| c.abs() <= 85.0), "{:?}", b.pos);
        }
        assert_eq!(children(&p.stage), ids, "no z-sort: the display order is the creation order");
    }
    // The same seed gives the same motion with or without the outline.
    let (mut a, mut b) =
        (variant::<ch15::MultiBounce3D>(), variant::<ch15::MultiBounce3DOutlined>());
    a.run_frames(20);
    b.run_frames(20);
    assert!(a.demo.balls.iter().zip(&b.demo.balls).all(|(x, y)| x.pos == y.pos));
}

#[test]
fn zsort_stacks_the_farthest_ball_at_the_bottom() {
    // zpos {a: 10, b: −50, c: 30, d: 0} sort to [c, a, d, b]: c at index 0.
    let mut p = variant::<ch15::Zsort>();
    p.set_param("count", 4.0).unwrap();
    assert_eq!(p.demo.balls.len(), 4);
    for (b, z) in p.demo.balls.iter_mut().zip([10.0, -50.0, 30.0, 0.0]) {
        (b.pos, b.vel) = (Vec3::new(0.0, 0.0, z), Vec3::ZERO);
    }
    p.advance_frame();
    let id = |i: usize| p.demo.balls[i].id;
    assert_eq!(children(&p.stage), vec![id(2), id(0), id(3), id(1)]);
    // Over a long run the nearest ball is always on top.
    let mut p = variant::<ch15::Zsort>();
    for _ in 0..100 {
        p.advance_frame();
        let order = children(&p.stage);
        let z = |id: ObjectId| p.demo.balls.iter().find(|b| b.id == id).unwrap().pos.z;
        assert!(order.windows(2).all(|w| z(w[0]) >= z(w[1])));
    }
}

#[test]
fn fireworks_fall_and_bounce_on_the_floor() {
    let mut p = demo::<ch15::Fireworks>();
    assert_eq!(p.stage.background_color(), 0x000000);
    assert_eq!(p.demo.balls.len(), 100);
    for b in &p.demo.balls {
        assert_eq!((b.radius, b.pos), (3.0, Vec3::new(0.0, -100.0, 0.0)));
        assert!((-3.0..3.0).contains(&b.vel.x) && (-3.0..3.0).contains(&b.vel.z));
        assert!((-6.0..0.0).contains(&b.vel.y));
    }
    // ypos 199, vy 5 → vy 5.2, ypos 204.2 below the floor → 200, vy −3.12.
    let b = &mut p.demo.balls[0];
    (b.pos, b.vel) = (Vec3::new(0.0, 199.0, 0.0), Vec3::new(0.0, 5.0, 0.0));
    let vy1 = p.demo.balls[1].vel.y;
    p.advance_frame();
    let b = p.demo.balls[0];
    assert_eq!(b.pos.y, 200.0);
    assert!(near(b.vel.y, -3.12));
    assert!(near(p.demo.balls[1].vel.y, vy1 + 0.2), "gravity 0.2 per frame");
    // Nothing ever falls through the floor, and the stack is z-sorted.
    for _ in 0..200 {
        p.advance_frame();
        assert!(p.demo.balls.iter().all(|b| b.pos.y <= 200.0));
    }
    // No walls: some have passed the eye, and those are hidden.
    let behind: Vec<_> = p.demo.balls.iter().filter(|b| b.pos.z <= -250.0).collect();
    assert!(!behind.is_empty());
    assert!(behind.iter().all(|b| !sprite(&p.stage, b.id).4));
    let z = |id: ObjectId| p.demo.balls.iter().find(|b| b.id == id).unwrap().pos.z;
    assert!(children(&p.stage).windows(2).all(|w| z(w[0]) >= z(w[1])));
}

#[test]
fn trees_wrap_in_depth_and_fade_with_distance() {
    let mut p = variant::<ch15::Trees>();
    assert_eq!(p.stage.background_color(), 0x000000);
    assert_eq!(p.demo.trees.len(), 100);
    assert!(p.demo.trees.iter().all(|t| t.y == 50.0 && t.z >= 0.0 && t.z < 10000.0));
    assert!(p.demo.trees.iter().all(|t| (-1000.0..1000.0).contains(&t.x)));
    // −251 → 9749, 9751 → −249, −250 stays.
    for (t, z) in p.demo.trees.iter_mut().zip([-251.0, 9751.0, -250.0, 250.0]) {
        t.z = z;
    }
    p.advance_frame();
    let z: Vec<f64> = p.demo.trees[..4].iter().map(|t| t.z).collect();
    assert_eq!(z, [9749.0, -249.0, -250.0, 250.0]);
    // alpha = scale: z = 250 → 0.5.
    let o = p.stage.get(p.demo.ids[3]).unwrap();
    assert_eq!((o.scale_x(), o.alpha()), (0.5, 0.5));
    assert_eq!((o.x(), o.y()), (275.0 + p.demo.trees[3].x * 0.5, 200.0 + 25.0));
    // Each UP press is an impulse of −1, damped by 0.98 after the move; SPACE and the
    // sideways keys do nothing, and nothing falls.
    let before: Vec<Vec3> = p.demo.trees.clone();
    for k in [Keyboard::UP, Keyboard::UP, Keyboard::SPACE, Keyboard::LEFT] {
        key(&mut p, k);
    }
    p.advance_frame();
    assert_eq!(p.demo.vel, Vec3::new(0.0, 0.0, -2.0 * 0.98));
    for (t, b) in p.demo.trees.iter().zip(&before) {
        assert_eq!((t.x, t.y), (b.x, b.y));
    }
    assert_eq!(p.demo.trees[3].z, 248.0);
    p.run_frames(10);
    assert_eq!(p.demo.acc, Vec3::ZERO, "held keys do not accelerate");
    presses(&mut p, Keyboard::DOWN, 1);
    assert!(p.demo.vel.z > -2.0 * 0.98f64.powi(12));
}

#[test]
fn easing3d_retargets_on_frame_45() {
    // from (0, 0, 0) toward (100, 0, 0) with easing 0.1: x = 10 after frame 1, and
    // the first pre-move distance under 1 comes on frame 45.
    let mut p = demo::<ch15::Easing3D>();
    let t = p.demo.target;
    assert!((-250.0..250.0).contains(&t.x) && (-250.0..250.0).contains(&t.y));
    assert!((0.0..500.0).contains(&t.z));
    let target = Vec3::new(100.0, 0.0, 0.0);
    p.demo.target = target;
    p.advance_frame();
    assert_eq!(p.demo.ball.pos, Vec3::new(10.0, 0.0, 0.0));
    p.run_frames(43);
    assert_eq!(p.demo.target, target, "frame 44: still heading there");
    p.advance_frame();
    assert_ne!(p.demo.target, target, "frame 45: a new target");
    // Within 0.9 px of the old target, not on it.
    let d = Vec3::distance(p.demo.ball.pos, target);
    assert!(d > 0.0 && d < 0.9, "{d}");
}

#[test]
fn spring3d_accelerates_toward_the_target_and_a_click_moves_it() {
    // frame 1 x = 10, vx = 9.4; frame 2 x = 28.4, vx = 17.296.
    let mut p = demo::<ch15::Spring3D>();
    let target = Vec3::new(100.0, 0.0, 0.0);
    p.demo.target = target;
    p.advance_frame();
    let b = p.demo.ball;
    assert!(near(b.pos.x, 10.0) && near(b.vel.x, 9.4), "{b:?}");
    p.advance_frame();
    let b = p.demo.ball;
    assert!(near(b.pos.x, 28.4) && near(b.vel.x, 17.296), "{b:?}");
    // A click anywhere picks a new random target.
    for input in [
        StageInput::PointerMove { x: 10.0, y: 10.0 },
        StageInput::PointerDown { x: 10.0, y: 10.0 },
        StageInput::PointerUp { x: 10.0, y: 10.0 },
    ] {
        p.stage.queue_input(input);
    }
    p.advance_frame();
    let t = p.demo.target;
    assert_ne!(t, target);
    assert!((-250.0..250.0).contains(&t.x) && (0.0..500.0).contains(&t.z));
}

#[test]
fn rotations_follow_the_mouse_offset() {
    // the mouse on the vanishing point (the start) means no rotation.
    let mut p = demo::<ch15::RotateY>();
    assert_eq!(p.demo.balls.len(), 50);
    let start: Vec<Vec3> = p.demo.balls.iter().map(|b| b.pos).collect();
    assert!(start.iter().all(|v| [v.x, v.y, v.z].iter().all(|c| (-100.0..100.0).contains(c))));
    p.run_frames(5);
    assert!(p.demo.balls.iter().zip(&start).all(|(b, s)| b.pos == *s));
    // 100 px right of centre is 0.1 rad per frame, and rotateY(0.1) takes
    // (0, 0, −100) to (9.983341664682815, 0, −99.50041652780259).
    mouse(&mut p, 375.0, 200.0);
    p.demo.balls[0].pos = Vec3::new(0.0, 0.0, -100.0);
    let others: Vec<Vec3> = p.demo.balls.iter().map(|b| b.pos).collect();
    p.advance_frame();
    assert!(near3(p.demo.balls[0].pos, Vec3::new(9.983341664682815, 0.0, -99.50041652780259)));
    for (b, s) in p.demo.balls.iter().zip(&others).skip(1) {
        assert_eq!(b.pos, rotate_y(*s, 0.1));
    }
    // RotateX: 100 px below centre turns about x; (0, 0, −100) swings to +y.
    let mut p = variant::<ch15::RotateX>();
    mouse(&mut p, 275.0, 300.0);
    p.demo.balls[0].pos = Vec3::new(0.0, 0.0, -100.0);
    p.advance_frame();
    assert!(near3(p.demo.balls[0].pos, Vec3::new(0.0, 9.983341664682815, -99.50041652780259)));
    // RotateXY: x first, then y, every frame; rotation keeps lengths unchanged.
    let mut p = variant::<ch15::RotateXY>();
    let before: Vec<Vec3> = p.demo.balls.iter().map(|b| b.pos).collect();
    mouse(&mut p, 375.0, 250.0);
    p.advance_frame();
    for (b, s) in p.demo.balls.iter().zip(&before) {
        assert_eq!(b.pos, rotate_y(rotate_x(*s, 0.05), 0.1));
    }
    p.run_frames(200);
    for (b, s) in p.demo.balls.iter().zip(&before) {
        assert!((b.pos.length() - s.length()).abs() < 1e-9);
    }
    // Z-sorted every frame, projected with the guard.
    let z = |id: ObjectId| p.demo.balls.iter().find(|b| b.id == id).unwrap().pos.z;
    assert!(children(&p.stage).windows(2).all(|w| z(w[0]) >= z(w[1])));
    let b = p.demo.balls[7];
    let s = 250.0 / (250.0 + b.pos.z);
    let (x, y, sx, _, _) = sprite(&p.stage, b.id);
    assert!(near(x, 275.0 + b.pos.x * s) && near(y, 200.0 + b.pos.y * s) && near(sx, s));
}

/// Collision3D cut down to two still balls, the second at `at`.
fn two_balls(at: Vec3) -> Run<ch15::Bounce3D> {
    let mut p = variant::<ch15::Collision3D>();
    p.set_param("count", 2.0).unwrap();
    let [a, b] = &mut p.demo.balls[..] else { panic!("two balls") };
    (a.pos, a.vel, b.pos, b.vel) = (Vec3::ZERO, Vec3::ZERO, at, Vec3::ZERO);
    p.advance_frame();
    p
}

#[test]
fn collision3d_turns_touching_balls_blue() {
    let p = variant::<ch15::Collision3D>();
    assert_eq!(p.demo.balls.len(), 20);
    for b in &p.demo.balls {
        assert!([b.pos.x, b.pos.y, b.pos.z].iter().all(|c| (-200.0..200.0).contains(c)));
    }
    // r = 15 balls touch below a distance of 30 (strictly); (3, 4, 12) is 13 away.
    let blue = ColorTransform::new(0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 255.0, 0.0);
    let tint = |p: &Run<ch15::Bounce3D>, i: usize| {
        p.stage.get(p.demo.balls[i].id).unwrap().color_transform()
    };
    for (at, hit) in [
        (Vec3::new(29.999, 0.0, 0.0), true),
        (Vec3::new(30.0, 0.0, 0.0), false),
        (Vec3::new(3.0, 4.0, 12.0), true),
    ] {
        let p = two_balls(at);
        let want = if hit { blue } else { ColorTransform::IDENTITY };
        assert_eq!((tint(&p, 0), tint(&p, 1)), (want, want), "{at:?}");
    }
    // the transform turns the red fill 0x0000FF. The far ball (z = 0, at the
    // centre) is drawn blue.
    let p = two_balls(Vec3::new(29.999, 0.0, 0.0));
    assert_eq!(pixel(&p, 275, 200), [0, 0, 255, 255]);
    // Blue for good: moving apart keeps the colour.
    let mut p = two_balls(Vec3::new(20.0, 0.0, 0.0));
    p.demo.balls[1].pos.x = 150.0;
    p.run_frames(3);
    assert_eq!(tint(&p, 1), blue);
    // Over a long run the whole box turns blue.
    let mut p = variant::<ch15::Collision3D>();
    p.run_frames(2000);
    let blue_balls = (0..20).filter(|&i| tint(&p, i) == blue).count();
    assert!(blue_balls >= 15, "{blue_balls} of 20");
}
