//! Each demo against the spec's testable facts (ids cited), through its concrete state.
//! Input is queued the way a window or a script delivers it, then frames advance.

use kinetica_core::events::{EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::stage::StageInput;
use kinetica_demos::Run as Player;
use kinetica_demos::chapters::*;
use kinetica_demos::{BookDemo, start};
use kinetica_render::CpuRenderer;

fn player<D: BookDemo>(seed: u64) -> Player<D> {
    start::<D>(seed).expect("demo starts")
}

fn key_down<D: BookDemo>(p: &mut Player<D>, key_code: u32) {
    p.stage.queue_input(StageInput::KeyDown { key_code, char_code: 0 });
}

fn key_up<D: BookDemo>(p: &mut Player<D>, key_code: u32) {
    p.stage.queue_input(StageInput::KeyUp { key_code, char_code: 0 });
}

fn pointer<D: BookDemo>(p: &mut Player<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
}

fn pos<D: BookDemo>(p: &Player<D>, id: kinetica_core::ObjectId) -> Point {
    let o = p.stage.get(id).unwrap();
    o.position()
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn pixel<D: BookDemo>(p: &Player<D>, x: u32, y: u32) -> [u8; 4] {
    CpuRenderer::new().render(&p.stage.render_list()).unwrap().get_pixel(x, y).0
}

#[test]
fn key_codes_moves_ten_pixels_per_arrow() {
    // Chapter 2: the arrow keys move the ball 10 px; other keys do nothing.
    let mut p = player::<ch02::KeyCodes>(0);
    let ball = p.demo.ball.id;
    assert_eq!(pos(&p, ball), Point::new(275.0, 200.0));
    key_down(&mut p, Keyboard::UP);
    p.advance_frame();
    assert_eq!(pos(&p, ball), Point::new(275.0, 190.0));
    key_down(&mut p, Keyboard::LEFT);
    p.advance_frame();
    assert_eq!(pos(&p, ball), Point::new(265.0, 190.0));
    key_down(&mut p, Keyboard::A);
    key_up(&mut p, Keyboard::LEFT);
    p.advance_frame();
    assert_eq!(pos(&p, ball), Point::new(265.0, 190.0));
}

#[test]
fn reparenting_moves_the_ball_into_the_second_box() {
    // Chapter 2: reparenting keeps the local (0, 0), so the stage position jumps by the parents' offset.
    let mut p = player::<ch02::Reparenting>(0);
    let (ball, [box1, box2]) = (p.demo.ball.id, p.demo.parents);
    let global =
        |p: &Player<ch02::Reparenting>| p.stage.local_to_global(ball, Point::ZERO).unwrap();
    assert_eq!(global(&p), Point::new(60.0, 60.0));
    let version = p.stage.get(ball).unwrap().graphics().version();
    p.stage.queue_input(StageInput::PointerMove { x: 70.0, y: 50.0 });
    p.stage.queue_input(StageInput::PointerDown { x: 70.0, y: 50.0 });
    p.stage.queue_input(StageInput::PointerUp { x: 70.0, y: 50.0 });
    p.advance_frame();
    assert_eq!(global(&p), Point::new(170.0, 60.0));
    assert_eq!(p.stage.num_children(box1).unwrap(), 0);
    assert_eq!(p.stage.num_children(box2).unwrap(), 1);
    assert_eq!(pos(&p, ball), Point::ZERO, "local position kept");
    assert_eq!(p.stage.get(ball).unwrap().graphics().version(), version, "graphics intact");
}

#[test]
fn rotate_to_mouse_points_at_the_mouse() {
    let mut p = player::<ch03::RotateToMouse>(0);
    let arrow = p.demo.arrow;
    pointer(&mut p, 175.0, 200.0);
    p.advance_frame();
    // Chapter 3: atan2, mouse to the left → 180 (pointing at it, not away).
    assert_eq!(p.stage.get(arrow).unwrap().rotation(), 180.0);
    pointer(&mut p, 275.0, 300.0);
    p.advance_frame();
    // Chapter 3: mouse straight below → +90.
    assert_eq!(p.stage.get(arrow).unwrap().rotation(), 90.0);
    // The atan(dy/dx) variant points away from a mouse on the left: 0, not 180; and the
    // same as atan2 on the right.
    let mut p = kinetica_demos::start_variant::<ch03::RotateToMouseAtan>(0).unwrap();
    pointer(&mut p, 175.0, 200.0);
    p.advance_frame();
    assert_eq!(p.stage.get(arrow).unwrap().rotation(), 0.0);
    pointer(&mut p, 175.0, 100.0);
    p.advance_frame();
    assert!(near(p.stage.get(arrow).unwrap().rotation(), 45.0, 1e-9), "away from (−100, −100)");
    pointer(&mut p, 375.0, 300.0);
    p.advance_frame();
    assert!(near(p.stage.get(arrow).unwrap().rotation(), 45.0, 1e-9));
}

#[test]
fn drawing_curves_gets_halfway_to_the_control_point() {
    // Chapter 4: P0 (100,200), control = mouse (200,0), P2 (300,200) → B(½) = (200,100).
    let mut p = player::<ch04::DrawingCurves>(0);
    pointer(&mut p, 200.0, 0.0);
    p.advance_frame();
    let dark = |px: [u8; 4]| px[0] < 160;
    assert!(dark(pixel(&p, 200, 100)), "the curve passes (200, 100)");
    assert!(!dark(pixel(&p, 200, 50)), "it does not reach the control point");
    assert!(!dark(pixel(&p, 200, 0)));
}

#[test]
fn radial_gradient_is_white_in_the_middle_red_at_the_edge() {
    // Chapter 4: a radial gradient: the first colour at the centre, the last from w/2 out.
    let p = kinetica_demos::start_variant::<ch04::GradientFillRadial>(0).unwrap();
    let c = pixel(&p, 50, 50);
    assert!(c[0] >= 252 && c[1] >= 250 && c[2] >= 250, "{c:?}");
    let corner = pixel(&p, 5, 5);
    assert!(corner[0] >= 252 && corner[1] <= 3 && corner[2] <= 3, "{corner:?}");
}

#[test]
fn velocity1_moves_five_pixels_a_frame() {
    // x = 50 + 5n; frame 10 → 100, y stays 100.
    let mut p = player::<ch05::Velocity1>(0);
    p.run_frames(10);
    assert_eq!(pos(&p, p.demo.ball.id), Point::new(100.0, 100.0));
}

#[test]
fn ship_sim_thrust_and_turns() {
    // UP held 10 frames → vx = 2, x = W/2 + 11, flame; KEY_UP → flame gone.
    let mut p = player::<ch05::ShipSim>(0);
    assert_eq!(ch05::ShipSim::INFO.background, 0x000000);
    key_down(&mut p, Keyboard::UP);
    p.run_frames(10);
    assert!(near(p.demo.ship.vel.x, 2.0, 1e-12) && near(p.demo.ship.vel.y, 0.0, 1e-12));
    assert!(near(pos(&p, p.demo.sprite).x, 286.0, 1e-9));
    let left = |p: &Player<ch05::ShipSim>| {
        p.stage.get(p.demo.sprite).unwrap().graphics().bounds().unwrap().left()
    };
    assert!(left(&p) < -14.0, "flame drawn");
    key_up(&mut p, Keyboard::UP);
    p.advance_frame();
    assert!(left(&p) > -11.0, "flame gone");
    assert_eq!(p.demo.ship.thrust, 0.0);
    assert!(near(p.demo.ship.vel.x, 2.0, 1e-12), "velocity kept");
    // RIGHT held 18 frames → rotation 90.
    key_down(&mut p, Keyboard::RIGHT);
    p.run_frames(18);
    assert!(near(p.stage.get(p.demo.sprite).unwrap().rotation(), 90.0, 1e-9));
}

#[test]
fn fountain_particle_regenerates_on_frame_40() {
    // vy0 = −10 → apex H − 95 (frames 19–20), regenerates on frame 40.
    let mut p = player::<ch06::Fountain>(3);
    assert_eq!(p.demo.balls.len(), 100);
    p.demo.balls[0].vel = Point::new(0.0, -10.0);
    let id = p.demo.balls[0].id;
    let mut min_y = f64::INFINITY;
    for _ in 0..39 {
        p.advance_frame();
        min_y = min_y.min(pos(&p, id).y);
    }
    assert_eq!(min_y, 305.0);
    assert_eq!(p.demo.balls[0].vel.y, 9.5, "frame 39 still on stage");
    p.advance_frame();
    let v = p.demo.balls[0].vel;
    assert!(v.y > -20.0 && v.y <= -10.0 && (-1.0..1.0).contains(&v.x), "relaunched: {v:?}");
    assert_eq!(pos(&p, id), Point::new(275.0, 400.0));
    assert_eq!(p.stage.num_children(p.stage.root()).unwrap(), 100);
}

#[test]
fn bouncing_off_the_right_wall() {
    // x = 520, vx = 5 → x = 510, vx = −5 (bounce −1) or −3.5 (−0.7).
    for (bounce, vx) in [(-1.0, -5.0), (-0.7, -3.5)] {
        let mut p = player::<ch06::Bouncing>(1);
        p.demo.p.bounce = bounce;
        p.stage.get_mut(p.demo.ball.id).unwrap().set_position(520.0, 200.0);
        p.demo.ball.vel = Point::new(5.0, 0.0);
        p.advance_frame();
        assert_eq!(pos(&p, p.demo.ball.id).x, 510.0);
        assert_eq!(p.demo.ball.vel.x, vx);
    }
}

#[test]
fn throwing_releases_with_the_last_frames_motion() {
    // dragged 150 → 170 in one frame gives vx = 20; the next frame after the
    // release moves on by that velocity with gravity added.
    let mut p = player::<ch07::Throwing>(2);
    let ball = p.demo.ball.id;
    pointer(&mut p, 275.0, 200.0);
    p.stage.queue_input(StageInput::PointerDown { x: 275.0, y: 200.0 });
    p.advance_frame();
    assert!(p.demo.tracker.is_some(), "the press hit the ball");
    assert_eq!(p.demo.ball.vel, Point::ZERO, "still pointer: no throw velocity");
    pointer(&mut p, 295.0, 190.0);
    p.advance_frame();
    pointer(&mut p, 315.0, 180.0);
    p.advance_frame();
    assert_eq!(p.demo.ball.vel, Point::new(20.0, -10.0));
    p.stage.queue_input(StageInput::PointerUp { x: 315.0, y: 180.0 });
    p.advance_frame();
    assert_eq!(pos(&p, ball), Point::new(335.0, 170.5));
    assert_eq!(p.demo.ball.vel, Point::new(20.0, -9.5));
}

#[test]
fn chain_hangs_fifty_pixels_per_link() {
    // mouse at (100,100) → (100,150), (100,200), (100,250).
    let mut p = player::<ch08::Chain>(0);
    pointer(&mut p, 100.0, 100.0);
    p.run_frames(400);
    for (ball, y) in p.demo.balls.iter().zip([150.0, 200.0, 250.0]) {
        let at = pos(&p, ball.id);
        assert!(near(at.x, 100.0, 1e-6) && near(at.y, y, 1e-6), "{at:?}");
    }
}

#[test]
fn point_hit_test_uses_the_shape() {
    // (305,230) is inside the box but 42.43 from the centre → no hit;
    // (280,205) → hit.
    let mut p = kinetica_demos::start_variant::<ch09::PointHitTestShape>(0).unwrap();
    pointer(&mut p, 305.0, 230.0);
    p.run_frames(3);
    assert!(p.stage.take_trace().is_empty());
    pointer(&mut p, 280.0, 205.0);
    p.run_frames(2);
    assert_eq!(p.stage.take_trace(), ["hit", "hit"]);
    // The base demo tests the bounding box: the corner (305, 230) is a hit there.
    let mut p = player::<ch09::PointHitTest>(0);
    pointer(&mut p, 305.0, 230.0);
    p.run_frames(2);
    assert_eq!(p.stage.take_trace(), ["hit", "hit"]);
    pointer(&mut p, 316.0, 200.0);
    p.advance_frame();
    assert!(p.stage.take_trace().is_empty(), "outside the box");
}

#[test]
fn angle_bounce_final_first_bounce_on_frame_23() {
    // with the line held at 30° (mouse x = W/2 − 300): first bounce at frame 23.
    let mut p = player::<ch10::AngleBounceFinal>(0);
    pointer(&mut p, -25.0, 200.0);
    p.run_frames(22);
    assert!(near(pos(&p, p.demo.ball.id).y, 175.9, 1e-9), "frame 22: free fall");
    p.advance_frame();
    let (at, v) = (pos(&p, p.demo.ball.id), p.demo.ball.vel);
    assert_eq!(p.stage.get(p.demo.line).unwrap().rotation(), 30.0);
    assert!(near(at.x, 100.0521815275, 1e-9) && near(at.y, 182.7096189432, 1e-9), "{at:?}");
    assert!(near(v.x, 4.7804602289, 1e-9) && near(v.y, -1.38, 1e-9), "{v:?}");
}

#[test]
fn multi_billiard2_setup_and_overlap_fix() {
    let mut p = player::<ch11::MultiBilliard2>(4);
    // Catalog row: 20 balls, radius in [20, 70), mass = radius.
    assert_eq!(p.demo.balls.len(), 20);
    assert!(p.demo.balls.iter().all(|b| (20.0..70.0).contains(&b.radius) && b.mass == b.radius));
    // oblique case, moved 200 px from the walls: first hit at frame 16; with the
    // overlap fix the balls end exactly touching, velocities (−166/349, −240/349), (1030/349, 480/349).
    let a = Body::new(200.0, 200.0, 20.0).with_mass(2.0).with_velocity(2.0, 0.0);
    let b = Body::new(300.0, 210.0, 20.0).with_mass(1.0).with_velocity(-2.0, 0.0);
    p.demo.balls = vec![a, b];
    p.run_frames(16);
    let [a, b] = [p.demo.balls[0], p.demo.balls[1]];
    assert!(near(a.vel.x, -166.0 / 349.0, 1e-12) && near(a.vel.y, -240.0 / 349.0, 1e-12));
    assert!(near(b.vel.x, 1030.0 / 349.0, 1e-12) && near(b.vel.y, 480.0 / 349.0, 1e-12));
    assert!(near(Point::distance(a.pos, b.pos), 40.0, 1e-9));
    assert!(near(a.pos.x, 231.5765472691, 1e-9) && near(b.pos.y, 210.5881287929, 1e-9));
}

#[test]
fn node_garden_pair_springs_and_fades() {
    // A (100,100), B (150,100) → A.vx += 0.05, B.vx −= 0.05, line alpha 0.5.
    let mut p = player::<ch12::NodeGardenLines>(5);
    assert_eq!(p.demo.nodes.len(), 30);
    p.demo.nodes = vec![Body::new(100.0, 100.0, 5.0), Body::new(150.0, 100.0, 5.0)];
    p.advance_frame();
    assert!(near(p.demo.nodes[0].vel.x, 0.05, 1e-15) && near(p.demo.nodes[1].vel.x, -0.05, 1e-15));
    assert_eq!(p.demo.lines, [(0, 1, 0.5)]);
    let root = p.stage.root();
    assert_eq!(p.stage.get(root).unwrap().graphics().paths().len(), 1, "one line drawn");
}

#[test]
fn real_walk_falls_then_lands_on_frame_45() {
    let mut p = player::<ch13::RealWalk>(0);
    let thigh = |p: &Player<ch13::RealWalk>| p.demo.walker.legs[0].thigh;
    p.advance_frame();
    assert!(near(p.demo.walker.vy, 0.2, 1e-12));
    assert!(near(thigh(&p).y, 100.2, 1e-12) && thigh(&p).x == 200.0);
    p.advance_frame();
    assert!(near(thigh(&p).y, 100.6, 1e-12));
    assert_eq!(pos(&p, p.demo.ids[0]), Point::new(thigh(&p).x, thigh(&p).y), "sprite follows");
    p.run_frames(42);
    assert_eq!(p.demo.walker.vx, 0.0, "no contact before frame 45");
    p.advance_frame();
    assert_ne!(p.demo.walker.vx, 0.0, "first contact on frame 45");
    p.run_frames(5);
    let w = p.demo.walker;
    assert!(near(w.vx, 5.9940, 1e-3) && near(w.vy, -2.0018, 1e-3), "frame 50: {} {}", w.vx, w.vy);
}

#[test]
fn real_walk_sliders_are_parameters() {
    let mut demo = kinetica_demos::find("ch13-real-walk").unwrap().create(0).unwrap();
    let names: Vec<&str> = demo.params().iter().map(|p| p.name).collect();
    assert_eq!(
        names,
        ["speed", "thigh_range", "thigh_base", "calf_range", "calf_offset", "gravity"]
    );
    demo.set_param("gravity", 0.0).unwrap();
    for _ in 0..50 {
        demo.advance_frame();
    }
    assert_eq!(demo.param("gravity"), Some(0.0));
}

#[test]
fn simple_slider_drags_its_parameter_and_follows_the_panel() {
    use kinetica_demos::slider::HANDLE_RANGE;
    let mut p = player::<ch13::RealWalk>(0);
    let speed = p.demo.sliders[0];
    let handle_y = |p: &Player<ch13::RealWalk>| p.stage.get(speed.handle).unwrap().y();
    // (0, 0.3, 0.12) puts the handle at 56.4; the slider sits at (10, 10).
    assert!(near(handle_y(&p), 56.4, 1e-9));
    let changes = std::rc::Rc::new(std::cell::Cell::new(0));
    let seen = changes.clone();
    p.stage.add_event_listener(speed.id, EventType::Change, move |_: &mut ch13::RealWalk, _, _| {
        seen.set(seen.get() + 1);
        Ok(())
    });
    // Press the handle and drag it 29 px up: one CHANGE per mouse move while dragging.
    pointer(&mut p, 18.0, 69.0);
    p.stage.queue_input(StageInput::PointerDown { x: 18.0, y: 69.0 });
    p.advance_frame();
    pointer(&mut p, 18.0, 40.0);
    pointer(&mut p, 18.0, 40.0);
    p.advance_frame();
    assert_eq!(changes.get(), 2, "a CHANGE per move, even unchanged");
    assert!(near(handle_y(&p), 27.4, 1e-9));
    let dragged = (HANDLE_RANGE - 27.4) / HANDLE_RANGE * 0.3;
    assert!(near(p.demo.p.speed, dragged, 1e-12), "the field follows the drag");
    assert!(near(p.demo.walker.params.speed, dragged, 1e-12), "the walk uses it");
    // Dragging past the top clamps to the track: max.
    pointer(&mut p, 18.0, -500.0);
    p.stage.queue_input(StageInput::PointerUp { x: 18.0, y: -500.0 });
    p.advance_frame();
    assert_eq!(handle_y(&p), 0.0);
    assert!(near(p.demo.p.speed, 0.3, 1e-12));
    assert_eq!(changes.get(), 3);
    // Once released, moves change nothing.
    pointer(&mut p, 18.0, 90.0);
    p.advance_frame();
    assert_eq!((changes.get(), handle_y(&p)), (3, 0.0));
    // The panel's value moves the handle at the next frame, without a CHANGE.
    let mut demo = kinetica_demos::find("ch13-real-walk").unwrap().create(0).unwrap();
    demo.set_param("speed", 0.0).unwrap();
    demo.advance_frame();
    let list = demo.render_list();
    let handle = list.items.iter().find(|i| i.matrix.tx == 10.0 && i.matrix.ty == 10.0 + 94.0);
    assert!(handle.is_some(), "speed 0 puts the handle at the bottom of the track");
    // And a drag reaches the registry's view of the parameter.
    let script = kinetica_core::stage::InputScript::parse(
        "1 move 18 69\n1 down 18 69\n2 move 18 40\n3 up 18 40\n",
    )
    .unwrap();
    let mut demo = kinetica_demos::find("ch13-real-walk").unwrap().create(0).unwrap();
    demo.run_script(&script, 3);
    assert!(near(demo.param("speed").unwrap(), dragged, 1e-12));
}

#[test]
fn play_ball_ball_escapes_the_corner() {
    // PlayBall ball: f1 (40,40) v(−9,−0.45) … f4 (56.2, 41.65).
    let mut p = player::<ch14::PlayBall>(0);
    let ball = |p: &Player<ch14::PlayBall>| p.demo.ball;
    p.advance_frame();
    let b = ball(&p);
    assert_eq!((b.x, b.y, b.vx), (40.0, 40.0, -9.0));
    assert!(near(b.vy, -0.45, 1e-12));
    p.run_frames(3);
    let b = ball(&p);
    assert!(near(b.x, 56.2, 1e-9) && near(b.y, 41.65, 1e-9), "{b:?}");
    assert_eq!(pos(&p, p.demo.sprite.id), Point::new(b.x, b.y));
    // The base never moves; the chain stays joined.
    let segs = &p.demo.segments;
    assert_eq!(segs[5].position(), Point::new(275.0, 400.0));
    for i in 1..segs.len() {
        assert!(Point::distance(segs[i].pin(), segs[i - 1].position()) < 1e-9);
    }
}

#[test]
fn trees2_terminal_velocities() {
    // v = 49·(a − 0.3) vertically; vz with UP held → −49.
    let mut p = player::<ch15::Trees2>(6);
    assert_eq!(p.demo.trees.len(), 100);
    p.run_frames(1500);
    assert!(near(p.demo.vel.y, -14.7, 1e-6), "idle: {}", p.demo.vel.y);
    key_down(&mut p, Keyboard::UP);
    key_down(&mut p, Keyboard::SPACE);
    p.run_frames(1500);
    assert!(near(p.demo.vel.y, 34.3, 1e-6) && near(p.demo.vel.z, -49.0, 1e-6));
    // (wrap) and the floor: every tree stays in range.
    assert!(p.demo.trees.iter().all(|t| t.y >= 50.0 && t.z >= -250.0 && t.z <= 9750.0));
    key_up(&mut p, Keyboard::UP);
    p.advance_frame();
    assert_eq!(p.demo.acc.z, 0.0);
}

#[test]
fn cube_move_center_translates_the_cube() {
    // at rest corner 0 projects to (203.5714, 128.5714).
    let mut p = player::<ch16::CubeMoveCenter>(0);
    p.advance_frame();
    let corner = |p: &Player<ch16::CubeMoveCenter>| p.demo.cube.points[0].screen().unwrap();
    let c = corner(&p);
    assert!(near(c.x, 203.5714, 1e-4) && near(c.y, 128.5714, 1e-4), "no spin at the centre: {c:?}");
    key_down(&mut p, Keyboard::RIGHT);
    key_down(&mut p, Keyboard::RIGHT);
    key_down(&mut p, Keyboard::DOWN);
    p.advance_frame();
    // Centre (10, 5, 200): corner 0 = 275 + (−90)·250/350, 200 + (−95)·250/350.
    let c = corner(&p);
    assert!(
        near(c.x, 275.0 - 90.0 * 250.0 / 350.0, 1e-9)
            && near(c.y, 200.0 - 95.0 * 250.0 / 350.0, 1e-9)
    );
    let root = p.stage.root();
    assert_eq!(p.stage.get(root).unwrap().graphics().paths().len(), 12, "no culling: 12 triangles");
}

#[test]
fn extruded_a_lighting_draws_the_front_faces_shaded() {
    // at rest exactly 21 triangles face the viewer; all 0xcccccc (the listing's colours), lit.
    let mut p = player::<ch17::ExtrudedALighting>(0);
    p.advance_frame();
    let root = p.stage.root();
    assert_eq!(p.stage.get(root).unwrap().graphics().paths().len(), 21);
    let model = &p.demo.model;
    assert!(model.triangles.iter().all(|t| t.color == 0xcccccc));
    let faces = model.render(Some(&p.demo.light), Default::default());
    assert!(faces.iter().all(|f| f.color != 0xcccccc && f.light_factor.is_some()));
    p.demo.p.brightness = 0.0;
    p.advance_frame();
    // Brightness 0: every face black (a light factor of 0).
    assert_eq!(pixel(&p, 275, 200), [0, 0, 0, 255]);
}

#[test]
fn skew_xy_matrix_follows_the_mouse() {
    // mouse offset (+100, +50) → Matrix(1, 0.5, 1, 1, 275, 200).
    let mut p = player::<ch18::SkewXY>(0);
    pointer(&mut p, 375.0, 250.0);
    p.advance_frame();
    let m = p.stage.get(p.demo.boxed).unwrap().matrix();
    for (from, to) in [
        ((50.0, 50.0), (375.0, 275.0)),
        ((50.0, -50.0), (275.0, 175.0)),
        ((-50.0, 50.0), (275.0, 225.0)),
    ] {
        let q = m.transform_point(from.into());
        assert!(near(q.x, to.0, 1e-9) && near(q.y, to.1, 1e-9), "{from:?} → {q:?}");
    }
}

#[test]
fn time_based_speed_is_the_same_at_any_frame_rate() {
    // 300 px/s; 100 ms at 10 fps → 30 px; three frames at 30 fps too.
    let mut p = player::<ch19::TimeBased>(0);
    assert_eq!(p.stage.frame_rate(), 10.0);
    p.advance_frame();
    assert_eq!(pos(&p, p.demo.ball.id), Point::new(305.0, 170.0));
    let mut q = kinetica_demos::find("ch19-time-based").unwrap().create(0).unwrap();
    q.set_param("fps", 30.0).unwrap();
    for _ in 0..3 {
        q.advance_frame();
    }
    let Some(kinetica_demos::Overlay::Velocity { at, .. }) = q.overlays().first().copied() else {
        panic!("TimeBased shows its velocity")
    };
    assert!(near(at.x, 305.0, 1e-9) && near(at.y, 170.0, 1e-9), "{at:?}");
}

#[test]
fn timer2_moves_in_jumps_and_its_variant_redraws_every_tick() {
    // at 1 fps a Timer(20) delivers at most 10 ticks per frame, 5 px each.
    let mut p = player::<ch19::Timer2>(0);
    let ball = p.demo.ball.id;
    p.advance_frame();
    assert_eq!(pos(&p, ball).x, 50.0);
    let mut demo = kinetica_demos::find("ch19-timer2").unwrap().create(0).unwrap();
    let mut redraws = 0;
    demo.advance_frame_with(&mut |_| redraws += 1);
    assert_eq!(redraws, 0, "no updateAfterEvent: the frame's own render only");
    let mut demo =
        kinetica_demos::find("ch19-timer2-update-after-event").unwrap().create(0).unwrap();
    let mut xs = Vec::new();
    for _ in 0..2 {
        demo.advance_frame_with(&mut |list| xs.push(list.items[0].matrix.tx));
    }
    let expect: Vec<f64> = (1..=20).map(|k| f64::from(k) * 5.0).collect();
    assert_eq!(xs, expect, "a redraw after every tick, 5 px apart");
}

#[test]
fn transform_color_makes_a_negative() {
    // Chapter 4: ColorTransform(−1, −1, −1, 1, 255, 255, 255, 0): each channel 255 − old.
    let original =
        kinetica_render::assets::decode_image("p", kinetica_demos::helpers::PICTURE).unwrap();
    let p = player::<ch04::TransformColor>(0);
    for (x, y) in [(10, 10), (240, 60), (100, 220), (300, 150)] {
        let argb = original.get_pixel32(f64::from(x), f64::from(y));
        let [_, r, g, b] = argb.to_be_bytes();
        assert_eq!(pixel(&p, x, y), [255 - r, 255 - g, 255 - b, 255], "({x}, {y})");
    }
}

#[test]
fn filters_assign_one_blur() {
    use kinetica_core::filters::{BitmapFilter, BlurFilter};
    // Chapter 4: BlurFilter(5, 5, 3) stores blurX 5, blurY 5, quality 3; the array is assigned.
    let p = player::<ch04::Filters>(0);
    let filters = p.stage.get(p.demo.sprite).unwrap().filters().to_vec();
    assert_eq!(filters, [BitmapFilter::Blur(BlurFilter::new(5.0, 5.0, 3))]);
}

#[test]
fn animated_filters_shadow_falls_away_from_the_mouse() {
    use kinetica_core::filters::BitmapFilter;
    // Chapter 4: sprite (200, 200); mouse (300, 200) → distance −10, angle 0; (200, 300) → −10, 90.
    let mut p = player::<ch04::AnimatedFilters>(0);
    for (mouse, angle) in [((300.0, 200.0), 0.0), ((200.0, 300.0), 90.0)] {
        pointer(&mut p, mouse.0, mouse.1);
        p.advance_frame();
        let f = p.stage.get(p.demo.sprite).unwrap().filters().to_vec();
        let [BitmapFilter::DropShadow(d)] = &f[..] else { panic!("one drop shadow: {f:?}") };
        assert!(near(d.distance, -10.0, 1e-12) && near(d.angle, angle, 1e-12), "{d:?}");
        assert_eq!((d.blur_x, d.blur_y, d.strength, d.alpha, d.color), (20.0, 20.0, 0.3, 1.0, 0));
    }
}

#[test]
fn bitmap_red_square_is_100_px_of_red() {
    // Chapter 4: BitmapData(100, 100, false, 0xff0000).
    let p = player::<ch04::BitmapRedSquare>(0);
    assert_eq!(pixel(&p, 0, 0), [255, 0, 0, 255]);
    assert_eq!(pixel(&p, 99, 99), [255, 0, 0, 255]);
    assert_eq!(pixel(&p, 100, 100), [255, 255, 255, 255]);
}

#[test]
fn spray_paint_sets_at_most_density_opaque_pixels_near_the_mouse() {
    // Chapter 4: one frame at (275, 200): ≤ 50 pixels, each within 50 (+1) of the mouse, alpha 0xFF.
    let mut p = player::<ch04::SprayPaint>(3);
    pointer(&mut p, 275.0, 200.0);
    p.stage.queue_input(StageInput::PointerDown { x: 275.0, y: 200.0 });
    p.advance_frame();
    let canvas = p.stage.bitmaps().get(p.demo.canvas).unwrap();
    let mut set = 0;
    for y in 0..400 {
        for x in 0..550 {
            let argb = canvas.get_pixel32(f64::from(x), f64::from(y));
            if argb != 0 {
                set += 1;
                assert_eq!(argb >> 24, 0xFF, "opaque");
                assert_eq!(argb, p.demo.color);
                let d = (f64::from(x) - 275.0).hypot(f64::from(y) - 200.0);
                assert!(d <= 51.5, "({x}, {y}) is {d} away");
            }
        }
    }
    assert!(set > 0 && set <= 50, "{set} pixels");
    // Chapter 4: at the corner most of the spray falls off the canvas; nothing panics.
    pointer(&mut p, 0.0, 0.0);
    p.run_frames(3);
    p.stage.queue_input(StageInput::PointerUp { x: 0.0, y: 0.0 });
    p.advance_frame();
    assert!(!p.demo.spraying);
    assert!(p.stage.take_listener_errors().is_empty());
}

#[test]
fn load_asset_completes_next_frame_or_reports_io_error() {
    let mut demo = kinetica_demos::find("ch04-load-asset").unwrap().create(0).unwrap();
    assert_eq!(demo.render_list().items.len(), 0, "nothing before the load completes");
    demo.advance_frame();
    let bytes = kinetica_demos::helpers::PICTURE.len();
    assert_eq!(demo.take_trace(), [format!("complete: {bytes} bytes")]);
    assert_eq!(demo.render_list().items.len(), 1);
    demo.set_param("missing", 1.0).unwrap();
    demo.advance_frame();
    let trace = demo.take_trace();
    assert_eq!(trace.len(), 1);
    assert!(
        trace[0].starts_with("ioError: ") && trace[0].contains("no-such-picture.png"),
        "{trace:?}"
    );
    assert_eq!(demo.render_list().items.len(), 0);
    assert!(demo.take_errors().is_empty());
}

#[test]
fn embed_asset_shows_the_picture_at_the_origin() {
    let p = player::<ch04::EmbedAsset>(0);
    assert_eq!(
        (p.stage.width(p.demo.img).unwrap(), p.stage.height(p.demo.img).unwrap()),
        (320.0, 240.0)
    );
    let o = p.stage.get(p.demo.img).unwrap();
    assert_eq!((o.x(), o.y()), (0.0, 0.0));
}

// ---- chapters 5 and 6 ----------------------------------------------------------------------------

#[test]
fn velocity2_and_velocity_angle() {
    let mut p = kinetica_demos::start_variant::<ch05::Velocity2>(0).unwrap();
    p.run_frames(10);
    assert_eq!(pos(&p, p.demo.ball.id), Point::new(100.0, 150.0));
    // Intended conversion: vx = vy = 3·cos 45° = 2.1213203.
    let mut p = player::<ch05::VelocityAngle>(0);
    p.advance_frame();
    let at = pos(&p, p.demo.ball.id);
    assert!(near(at.x, 52.1213203, 1e-6) && near(at.y, 102.1213203, 1e-6), "{at:?}");
}

#[test]
fn follow_mouse_moves_at_speed_and_follow_mouse2_accelerates() {
    let mut p = player::<ch05::FollowMouse>(0);
    let arrow = p.demo.arrow;
    pointer(&mut p, 300.0, 400.0);
    p.advance_frame();
    assert!(near(p.stage.get(arrow).unwrap().rotation(), 53.1301024, 1e-6));
    let at = pos(&p, arrow);
    assert!(near(at.x, 3.0, 1e-9) && near(at.y, 4.0, 1e-9));
    p.advance_frame();
    let at = pos(&p, arrow);
    assert!(near(at.x, 6.0, 1e-9) && near(at.y, 8.0, 1e-9));
    let mut p = kinetica_demos::start_variant::<ch05::FollowMouse2>(0).unwrap();
    pointer(&mut p, 300.0, 400.0);
    p.advance_frame();
    assert!(near(p.demo.vel.x, 0.3, 1e-12) && near(p.demo.vel.y, 0.4, 1e-12));
    p.advance_frame();
    let at = pos(&p, arrow);
    assert!(near(p.demo.vel.x, 0.6, 1e-12) && near(at.x, 0.9, 1e-12) && near(at.y, 1.2, 1e-12));
}

#[test]
fn rotational_velocity_normalises_and_its_friction_variant_slows() {
    let mut p = player::<ch05::RotationalVelocity>(0);
    let arrow = p.demo.arrow;
    p.run_frames(36);
    assert!(near(p.stage.get(arrow).unwrap().rotation(), 180.0, 1e-9));
    p.advance_frame();
    assert!(near(p.stage.get(arrow).unwrap().rotation(), -175.0, 1e-9));
    let mut p = kinetica_demos::start_variant::<ch06::RotationalVelocityFriction>(0).unwrap();
    p.run_frames(2);
    assert!(near(p.demo.vr, 5.0 * 0.97 * 0.97, 1e-12));
}

#[test]
fn acceleration_family() {
    let mut p = player::<ch05::Acceleration1>(0);
    p.run_frames(10);
    assert!(near(p.demo.ball.vel.x, 2.0, 1e-12));
    assert!(near(pos(&p, p.demo.ball.id).x, 61.0, 1e-9));
    // Acceleration2: RIGHT held 10 frames → vx 2, x 286; released, x keeps gaining 2.
    let mut p = player::<ch05::Acceleration2>(0);
    key_down(&mut p, Keyboard::RIGHT);
    p.run_frames(10);
    assert!(near(p.demo.ball.vel.x, 2.0, 1e-12));
    assert!(near(pos(&p, p.demo.ball.id).x, 286.0, 1e-9));
    key_up(&mut p, Keyboard::RIGHT);
    p.advance_frame();
    assert!(near(pos(&p, p.demo.ball.id).x, 288.0, 1e-9));
    // LEFT then RIGHT → +0.2; RIGHT up with LEFT still held → 0 (any KEY_UP clears).
    key_down(&mut p, Keyboard::LEFT);
    key_down(&mut p, Keyboard::RIGHT);
    p.advance_frame();
    assert_eq!(p.demo.acc.x, 0.2);
    key_up(&mut p, Keyboard::RIGHT);
    p.advance_frame();
    assert_eq!(p.demo.acc.x, 0.0);
    // UP does nothing in Acceleration2, accelerates up in Acceleration3.
    key_down(&mut p, Keyboard::UP);
    p.advance_frame();
    assert_eq!(p.demo.acc.y, 0.0);
    let mut p = kinetica_demos::start_variant::<ch05::Acceleration3>(0).unwrap();
    key_down(&mut p, Keyboard::UP);
    p.advance_frame();
    assert_eq!(p.demo.acc.y, -0.2);
    // Gravity with no keys: y_n = 200 + 0.05·n(n+1); frame 10 → 205.5.
    let mut p = kinetica_demos::start_variant::<ch05::Gravity>(0).unwrap();
    p.run_frames(10);
    assert!(near(pos(&p, p.demo.ball.id).y, 205.5, 1e-9));
    // GravityLiftWind: lift beats gravity, so it rises; wind pushes right.
    let mut p = kinetica_demos::start_variant::<ch05::GravityLiftWind>(0).unwrap();
    p.run_frames(10);
    let at = pos(&p, p.demo.ball.id);
    assert!(at.y < 200.0 && at.x > 275.0, "{at:?}");
}

#[test]
fn ship_sim2_wraps_by_its_half_size_and_friction_caps_the_speed() {
    let mut p = kinetica_demos::start_variant::<ch06::ShipSim2>(0).unwrap();
    // At rest, heading right, no flame: 20 px of geometry plus the 1 px stroke → half 10.5.
    p.demo.ship.pos.x = 561.0;
    p.advance_frame();
    assert!(near(p.demo.ship.pos.x, -10.5, 1e-9), "{}", p.demo.ship.pos.x);
    assert_eq!(p.stage.get(p.demo.sprite).unwrap().x(), p.demo.ship.pos.x);
    p.demo.ship.pos.x = -11.0;
    p.advance_frame();
    assert!(near(p.demo.ship.pos.x, 560.5, 1e-9));
    // ShipSimFriction: thrust held at a fixed heading → speed 0.194 / 0.03 = 6.466667.
    let mut p = kinetica_demos::start_variant::<ch06::ShipSimFriction>(0).unwrap();
    key_down(&mut p, Keyboard::UP);
    p.run_frames(600);
    assert!(near(p.demo.ship.vel.x, 0.194 / 0.03, 1e-6), "{}", p.demo.ship.vel.x);
}

#[test]
fn removal_removes_every_ball_and_then_its_listener() {
    let mut p = player::<ch06::Removal>(0);
    let root = p.stage.root();
    // a ball at x = 540 with vx = 1 is kept at frame 20 (560) and removed at 21 (561).
    let ball = p.demo.balls[0];
    p.stage.get_mut(ball.id).unwrap().set_position(540.0, 200.0);
    p.demo.balls[0].vel = Point::new(1.0, 0.0);
    p.run_frames(20);
    assert!(p.demo.balls.iter().any(|b| b.id == ball.id));
    p.advance_frame();
    assert!(!p.demo.balls.iter().any(|b| b.id == ball.id), "removed at frame 21");
    assert!(p.stage.get(ball.id).is_err(), "disposed, not kept alive");
    assert_eq!(p.stage.num_children(root).unwrap(), p.demo.balls.len());
    // Push the rest off-stage: the array, the display list and the listener all empty.
    for b in &mut p.demo.balls {
        b.vel = Point::new(50.0, 0.0);
    }
    p.run_frames(30);
    assert!(p.demo.balls.is_empty());
    assert_eq!(p.stage.num_children(root).unwrap(), 0);
    let (kind, listener) = (kinetica_core::events::EventType::EnterFrame, p.demo.listener);
    assert!(!p.stage.remove_event_listener(root, kind, listener, false), "it removed itself");
}

#[test]
fn bouncing2_comes_to_rest_on_the_floor() {
    // at rest on the floor y ends every frame at H − r = 360.
    let mut p = kinetica_demos::start_variant::<ch06::Bouncing2>(7).unwrap();
    p.run_frames(600);
    for _ in 0..3 {
        p.advance_frame();
        assert_eq!(pos(&p, p.demo.ball.id).y, 360.0);
        assert!(near(p.demo.ball.vel.y, -0.2058824, 1e-6), "{}", p.demo.ball.vel.y);
    }
}

#[test]
fn friction1_subtracts_and_friction2_multiplies() {
    // v0 = (3, 4): frame 1 → (2.94, 3.92); stopped from frame 51; moved (73.5, 98).
    let mut p = player::<ch06::Friction1>(0);
    let start = pos(&p, p.demo.ball.id);
    p.demo.ball.vel = Point::new(3.0, 4.0);
    p.advance_frame();
    assert!(near(p.demo.ball.vel.x, 2.94, 1e-12) && near(p.demo.ball.vel.y, 3.92, 1e-12));
    p.run_frames(50);
    assert_eq!(p.demo.ball.vel, Point::ZERO);
    let moved = pos(&p, p.demo.ball.id) - start;
    assert!(near(moved.x, 73.5, 1e-9) && near(moved.y, 98.0, 1e-9), "{moved:?}");
    // Friction2 (0.9), vx0 = 5: frame 1 → 4.5; after n frames 45·(1 − 0.9ⁿ).
    let mut p = kinetica_demos::start_variant::<ch06::Friction2>(0).unwrap();
    let start = pos(&p, p.demo.ball.id);
    p.demo.ball.vel = Point::new(5.0, 0.0);
    p.advance_frame();
    assert!(near(p.demo.ball.vel.x, 4.5, 1e-12));
    p.run_frames(19);
    let moved = pos(&p, p.demo.ball.id).x - start.x;
    assert!(near(moved, 45.0 * (1.0 - 0.9f64.powi(20)), 1e-9));
}

// ---- chapters 18 and 19 -------------------------------------------------------------------

#[test]
fn matrix_demos_set_the_book_matrices() {
    use kinetica_core::geom::Matrix;
    let mut p = player::<ch18::MatrixRotate>(0);
    p.run_frames(10);
    let (s, c) = 0.5f64.sin_cos();
    let m = p.stage.get(p.demo.boxed).unwrap().matrix();
    assert!(near(m.a, c, 1e-12) && near(m.b, s, 1e-12) && near(m.c, -s, 1e-12));
    assert_eq!((m.tx, m.ty), (275.0, 200.0));
    let mut p = kinetica_demos::start_variant::<ch18::SkewX>(0).unwrap();
    pointer(&mut p, 375.0, 300.0);
    p.advance_frame();
    let m = p.stage.get(p.demo.boxed).unwrap().matrix();
    let same = |m: Matrix, e: Matrix| {
        [(m.a, e.a), (m.b, e.b), (m.c, e.c), (m.d, e.d), (m.tx, e.tx), (m.ty, e.ty)]
            .iter()
            .all(|&(x, y)| near(x, y, 1e-12))
    };
    assert!(same(m, Matrix::new(1.0, 0.0, 1.0, 1.0, 275.0, 200.0)), "skewX only: {m:?}");
    let mut p = player::<ch18::SkewXY>(0);
    pointer(&mut p, 375.0, 300.0);
    p.advance_frame();
    let m = p.stage.get(p.demo.boxed).unwrap().matrix();
    assert!(same(m, Matrix::new(1.0, 1.0, 1.0, 1.0, 275.0, 200.0)), "{m:?}");
}

#[test]
fn rotate_xy_matrix_version_keeps_each_ball_on_its_sphere() {
    let mut p = player::<ch18::RotateXY>(5);
    assert_eq!(p.demo.balls.len(), 50);
    let radii: Vec<f64> = p.demo.balls.iter().map(|b| b.pos.length()).collect();
    assert!(
        p.demo.balls.iter().all(|b| [b.pos.x, b.pos.y, b.pos.z].iter().all(|c| c.abs() <= 100.0))
    );
    // With the mouse at the vanishing point nothing turns.
    p.advance_frame();
    let still: Vec<f64> = p.demo.balls.iter().map(|b| b.pos.x).collect();
    pointer(&mut p, 500.0, 50.0);
    p.run_frames(10);
    for (b, r) in p.demo.balls.iter().zip(&radii) {
        assert!(near(b.pos.length(), *r, 1e-9), "a rotation keeps the distance");
    }
    assert!(p.demo.balls.iter().zip(&still).any(|(b, x)| b.pos.x != *x));
    // Each angle matches the spin rule: (mouse − vp) · 0.001 per frame, x first.
    let before = p.demo.balls[0].pos;
    p.advance_frame();
    let expect = kinetica_core::matrices::rotate_y(
        kinetica_core::matrices::rotate_x(before, (50.0 - 200.0) * 0.001),
        (500.0 - 275.0) * 0.001,
    );
    assert!((p.demo.balls[0].pos - expect).length() < 1e-12);
}

#[test]
fn brownian_dots_wander_within_the_stage_and_brownian2_keeps_its_trails() {
    let mut p = player::<ch19::Brownian>(2);
    assert_eq!(p.demo.dots.len(), 50);
    for _ in 0..300 {
        let before: Vec<Point> = p.demo.dots.iter().map(|d| d.vel).collect();
        p.advance_frame();
        for (d, v) in p.demo.dots.iter().zip(before) {
            // v' = (v + kick) · 0.95 with the kick in [−0.1, 0.1).
            let kick = d.vel * (1.0 / 0.95) - v;
            assert!(kick.x >= -0.1 - 1e-12 && kick.x < 0.1 + 1e-12, "{kick:?}");
            let at = pos(&p, d.id);
            assert!((0.0..=550.0).contains(&at.x) && (0.0..=400.0).contains(&at.y), "{at:?}");
        }
    }
    let mut p = kinetica_demos::start_variant::<ch19::Brownian2>(2).unwrap();
    assert_eq!(p.demo.dots.len(), 20);
    p.run_frames(60);
    let canvas = p.stage.bitmaps().get(p.demo.canvas.unwrap()).unwrap();
    let inked = (0..400)
        .flat_map(|y| (0..550).map(move |x| (x, y)))
        .filter(|&(x, y)| canvas.get_pixel32(f64::from(x), f64::from(y)) >> 24 > 0)
        .count();
    assert!(inked > 200, "trails accumulate: {inked} pixels");
}

#[test]
fn random_distributions_stay_in_their_shapes() {
    let centre = Point::new(275.0, 200.0);
    let p = player::<ch19::Random1>(3);
    assert_eq!(p.demo.dots.len(), 50);
    for d in &p.demo.dots {
        let o = pos(&p, d.id) - centre;
        assert!(o.x >= -100.0 && o.x < 100.0 && o.y >= -100.0 && o.y < 100.0);
    }
    let p = kinetica_demos::start_variant::<ch19::Random3>(3).unwrap();
    assert_eq!(p.demo.dots.len(), 300);
    let within = |limit: f64| {
        p.demo.dots.iter().filter(|d| (pos(&p, d.id) - centre).length() < limit).count()
    };
    assert_eq!(within(50.0 + 1e-9), 300);
    // A uniform radius puts about half the dots inside r = 25 (a quarter of the area).
    assert!(within(25.0) > 120, "{}", within(25.0));
    let p = kinetica_demos::start_variant::<ch19::Random4>(3).unwrap();
    let within = |limit: f64| {
        p.demo.dots.iter().filter(|d| (pos(&p, d.id) - centre).length() < limit).count()
    };
    assert!(within(25.0) < 110, "area-uniform: about a quarter, got {}", within(25.0));
    let p = kinetica_demos::start_variant::<ch19::Random6>(3).unwrap();
    for d in &p.demo.dots {
        let at = pos(&p, d.id);
        assert!((175.0..225.0).contains(&at.y) && (0.0..550.0).contains(&at.x));
    }
    let middle = p.demo.dots.iter().filter(|d| (pos(&p, d.id).x - 275.0).abs() < 137.5).count();
    assert!(middle > 250, "six randoms crowd the middle half: {middle}");
}

#[test]
fn timer1_traces_every_tick_and_the_repeat_count_stops_at_five() {
    let mut p = player::<ch19::Timer1>(0);
    p.run_frames(3);
    // Timer(30) by 100 ms: ticks at 30, 60 and 90.
    assert_eq!(p.stage.take_trace(), ["timer!"; 3]);
    let mut p = kinetica_demos::start_variant::<ch19::Timer1RepeatCount>(0).unwrap();
    p.run_frames(29);
    assert!(p.stage.take_trace().is_empty(), "nothing before 1000 ms");
    p.advance_frame();
    assert_eq!(p.stage.take_trace(), ["timer!"]);
    p.run_frames(200);
    assert_eq!(p.stage.take_trace().len(), 4, "five in all");
    assert!(!p.stage.timer(p.demo.timer).unwrap().running());
}

#[test]
fn time_based_gravity_adds_450_px_per_second_squared() {
    let mut p = kinetica_demos::start_variant::<ch19::TimeBasedGravity>(0).unwrap();
    p.run_frames(2);
    let vy = p.demo.ball.vel.y;
    p.advance_frame();
    // 10 fps: each frame is 0.1 s of getTimer time, so vy grows by 45 (no wall hit yet).
    assert!(near(p.demo.ball.vel.y - vy, 45.0, 1e-9), "{}", p.demo.ball.vel.y - vy);
}

#[test]
fn same_mass_swaps_velocities_and_keeps_the_energy() {
    let mut p = player::<ch19::SameMass>(4);
    let energy = |p: &Player<ch19::SameMass>| -> f64 {
        p.demo.balls.iter().map(|b| b.vel.x * b.vel.x + b.vel.y * b.vel.y).sum()
    };
    let e0 = energy(&p);
    p.run_frames(40);
    assert!(p.demo.balls.iter().all(|b| b.radius == 30.0 && b.mass == 30.0));
    assert!(near(energy(&p), e0, 1e-9 * e0), "{} vs {e0}", energy(&p));
}

#[test]
fn sound_events_plays_a_boing_on_every_wall_hit() {
    let mut p = player::<ch19::SoundEvents>(1);
    let (mut plays, mut flips) = (Vec::new(), 0);
    for _ in 0..120 {
        let before = p.demo.ball.vel;
        p.advance_frame();
        let after = p.demo.ball.vel;
        // A wall hit reverses (and damps) that axis: one boing per wall branch taken.
        let frame_flips =
            usize::from(before.x * after.x < 0.0) + usize::from(before.y * after.y < 0.0);
        let frame_plays = p.stage.sounds_mut().take_plays();
        assert_eq!(frame_plays.len(), frame_flips, "frame {}", p.stage.frame());
        flips += frame_flips;
        plays.extend(frame_plays);
    }
    assert!(flips >= 3, "{flips} hits in four seconds");
    // Stamped with the virtual clock of the frame they happened in.
    for play in &plays {
        assert!((play.at_ms - play.frame as f64 * 1000.0 / 30.0).abs() < 1e-6, "{play:?}");
    }
    let boing = p.stage.sounds().get(plays[0].sound).unwrap();
    assert!(boing.length_ms() > 300.0 && boing.samples().iter().any(|s| s.abs() > 0.5));
}

#[test]
fn time_based_motion_is_the_same_per_second_at_10_30_and_60_fps() {
    let at = |id: &str, fps: f64, seconds: f64| {
        let mut demo = kinetica_demos::find(id).unwrap().create(0).unwrap();
        demo.set_param("fps", fps).unwrap();
        for _ in 0..(seconds * fps).round() as u64 {
            demo.advance_frame();
        }
        let m = demo.render_list().items[0].matrix;
        Point::new(m.tx, m.ty)
    };
    // Constant velocity telescopes (up to rounding): (300, −300) px/s for 0.5 s.
    for fps in [10.0, 30.0, 60.0] {
        let p = at("ch19-time-based", fps, 0.5);
        assert!((p - Point::new(425.0, 50.0)).length() < 1e-9, "{fps} fps: {p:?}");
    }
    // With gravity Euler steps are "just about equal": within a few pixels after 0.4 s.
    let reference = at("ch19-time-based-gravity", 60.0, 0.4);
    for fps in [10.0, 30.0] {
        let d = (at("ch19-time-based-gravity", fps, 0.4) - reference).length();
        assert!(d < 10.0 && d > 0.0, "{fps} fps is {d} px from 60 fps");
    }
}
