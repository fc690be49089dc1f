//! Chapters 9 and 10's demos against the book's numbers,
//! through their concrete state. Frame n is the n-th ENTER_FRAME, read after the handler;
//! frame 0 is the state the constructor left. Every demo starts with the mouse at the stage
//! centre (275, 200).

use kinetica_core::geom::Point;
use kinetica_core::stage::StageInput;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::{ch09, ch10};
use kinetica_demos::{BookDemo, Run, RunningDemo, Variant, start, start_variant};

fn demo<D: BookDemo>(seed: u64) -> Run<D> {
    start::<D>(seed).expect("demo starts")
}

fn variant<V: Variant>(seed: u64) -> Run<V::Base> {
    start_variant::<V>(seed).expect("variant starts")
}

fn pointer<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(StageInput::PointerMove { x, y });
}

fn pos<S>(stage: &Stage<S>, id: ObjectId) -> Point {
    let o = stage.get(id).unwrap();
    o.position()
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Moves the mouse to (x, y), runs one frame and returns what it traced.
fn hits_at<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) -> Vec<String> {
    pointer(p, x, y);
    p.advance_frame();
    p.stage.take_trace()
}

// ---- chapter 9 --------------------------------------------------------------------------

#[test]
fn object_hit_test_boxes_hit_before_the_circles_touch() {
    // r40 at (275,200) and r40 at (335,260): the boxes overlap, 84.85 > 80 apart.
    let mut p = demo::<ch09::ObjectHitTest>(1);
    assert_eq!(pos(&p.stage, p.demo.ball1.id), Point::new(275.0, 200.0));
    // startDrag(true) puts ball2 on the mouse at once: the stage centre, on ball1.
    assert_eq!(pos(&p.stage, p.demo.ball2.id), Point::new(275.0, 200.0));
    assert_eq!(hits_at(&mut p, 335.0, 260.0), ["hit"]);
    assert_eq!(pos(&p.stage, p.demo.ball2.id), Point::new(335.0, 260.0));
    // Boxes that only touch still hit (inclusive), one pixel further do not.
    assert_eq!(hits_at(&mut p, 355.0, 200.0), ["hit"]);
    assert!(hits_at(&mut p, 356.0, 200.0).is_empty());
    assert!(hits_at(&mut p, 356.0, 280.0).is_empty());

    // Distance: the same places with `dist < 80`.
    let mut d = demo::<ch09::Distance>(1);
    assert_eq!(d.demo.p.min_dist, 80.0);
    assert!(hits_at(&mut d, 335.0, 260.0).is_empty(), "84.85 apart: no hit");
    assert!(hits_at(&mut d, 355.0, 200.0).is_empty(), "exactly 80 apart: 80 < 80 is false");
    assert_eq!(hits_at(&mut d, 354.9, 200.0), ["hit"]);
    assert_eq!(hits_at(&mut d, 325.0, 250.0), ["hit"], "70.7 apart");
}

#[test]
fn distance2_compares_with_the_sum_of_the_radii() {
    // Catalog row: both radii random in [0, 100), ball1's drawn first.
    for seed in 1..20 {
        let p = demo::<ch09::Distance2>(seed);
        let (r1, r2) = (p.demo.ball1.radius, p.demo.ball2.radius);
        assert!((0.0..100.0).contains(&r1) && (0.0..100.0).contains(&r2));
        let b = p.stage.get_bounds(p.demo.ball1.id, p.stage.root()).unwrap();
        assert!(near(b.width, 2.0 * r1, 1e-9), "the sprite is drawn with the radius");
    }
    // r 30 and r 20 touch at 50: 49.999 is a hit, 50 is not.
    let mut p = demo::<ch09::Distance2>(1);
    p.demo.ball1.radius = 30.0;
    p.demo.ball2.radius = 20.0;
    assert_eq!(hits_at(&mut p, 275.0 + 49.999, 200.0), ["hit"]);
    assert!(hits_at(&mut p, 275.0 + 50.0, 200.0).is_empty());
    assert!(hits_at(&mut p, 275.0, 250.0).is_empty());
}

#[test]
fn boxes_fall_as_the_closed_form_and_land_on_the_floor() {
    // y = 0.1·n(n+1) from y = 0; a box lands on the first frame with y + h/2 > 400
    // (h > 43.6: frame 61, as the book's 50-px box; h in (18.8, 43.6]: frame 62, as 25 px;
    // smaller: frame 63, as 10 px) and is put at 400 − h/2, and a new box spawns.
    let mut seen = [false; 3];
    for seed in 1..40 {
        let mut p = demo::<ch09::Boxes>(seed);
        let first = p.demo.boxes[0];
        assert!((10.0..50.0).contains(&first.width) && (10.0..50.0).contains(&first.height));
        let x = pos(&p.stage, first.id).x;
        assert!((0.0..550.0).contains(&x) && pos(&p.stage, first.id).y == 0.0);
        let h = first.height;
        let land = if h > 43.6 {
            61
        } else if h > 18.8 {
            62
        } else {
            63
        };
        seen[(land - 61) as usize] = true;
        for n in 1..land {
            p.advance_frame();
            let y = pos(&p.stage, first.id).y;
            assert!(near(y, 0.1 * (n * (n + 1)) as f64, 1e-9), "seed {seed} frame {n}: {y}");
            assert_eq!(p.demo.boxes.len(), 1);
        }
        p.advance_frame();
        assert_eq!(pos(&p.stage, first.id), Point::new(x, 400.0 - h / 2.0), "seed {seed}");
        assert_eq!(p.demo.boxes.len(), 2, "a new box spawns");
        assert_eq!(pos(&p.stage, p.demo.boxes[1].id).y, 0.0);
    }
    assert_eq!(seen, [true; 3], "all three landing frames occur");
}

#[test]
fn boxes_stack_without_sinking_through_each_other() {
    // a box that hits a placed box is put exactly on it
    // (`other.y − other.h/2 − h/2`); it never falls more than 12.6 px a frame, less than
    // the 20 px of two boxes, so none passes through another. The book lands on the first
    // box in spawn order, so a box may overlap a neighbour by less than one frame's fall.
    let mut p = demo::<ch09::Boxes>(1);
    let root = p.stage.root();
    let mut rest: Vec<Point> = Vec::new();
    let mut on_boxes = 0;
    for frame in 1..=3000 {
        let before = p.demo.boxes.len();
        p.advance_frame();
        let boxes = &p.demo.boxes;
        for (k, b) in boxes[..boxes.len() - 1].iter().enumerate() {
            let at = pos(&p.stage, b.id);
            if k < rest.len() {
                assert_eq!(at, rest[k], "frame {frame}: a landed box never moves");
                continue;
            }
            assert!(k >= before - 1, "only the falling box lands");
            rest.push(at);
            let bottom = at.y + b.height / 2.0;
            // On a box: overlapping it on x, its bottom on that box's top (within rounding:
            // `y = top − h/2` read back as `y + h/2`).
            let on_box = boxes[..k].iter().any(|o| {
                let c = pos(&p.stage, o.id);
                let top = c.y - o.height / 2.0;
                (at.x - c.x).abs() <= (b.width + o.width) / 2.0 && near(bottom, top, 1e-9)
            });
            assert!(bottom == 400.0 || on_box, "frame {frame}: box {k} rests on nothing");
            on_boxes += usize::from(on_box);
        }
        let landed = &boxes[..boxes.len() - 1];
        for (i, a) in landed.iter().enumerate() {
            let ra = p.stage.get_bounds(a.id, root).unwrap();
            for b in &landed[i + 1..] {
                let rb = p.stage.get_bounds(b.id, root).unwrap();
                let ox = ra.right().min(rb.right()) - ra.left().max(rb.left());
                let oy = ra.bottom().min(rb.bottom()) - ra.top().max(rb.top());
                assert!(ox <= 0.0 || oy < 12.6, "frame {frame}: a box sank {oy} px into another");
            }
        }
    }
    assert_eq!(rest.len(), p.demo.boxes.len() - 1);
    assert!(rest.len() > 50 && on_boxes > 20, "{} boxes, {on_boxes} on boxes", rest.len());
}

#[test]
fn bubbles_spring_out_of_the_centre_ball() {
    let mut p = demo::<ch09::Bubbles>(1);
    // Catalog row: a grey r100 ball at the centre and 10 balls, r in [5, 45), v in [−3, 3).
    assert_eq!((p.demo.center.radius, p.demo.center.color), (100.0, 0xCCCCCC));
    assert_eq!(pos(&p.stage, p.demo.center.id), Point::new(275.0, 200.0));
    assert_eq!(p.demo.balls.len(), 10);
    for b in &p.demo.balls {
        assert!((5.0..45.0).contains(&b.radius));
        assert!((-3.0..3.0).contains(&b.vel.x) && (-3.0..3.0).contains(&b.vel.y));
    }
    // a r30 ball at rest at (395, 200) is 120 < 130 from the centre; its target is
    // (405, 200), so it gains (405 − 395)·0.2 = 2 on x.
    p.demo.balls[0].pos = Point::new(395.0, 200.0);
    p.demo.balls[0].vel = Point::ZERO;
    p.demo.balls[0].radius = 30.0;
    p.advance_frame();
    let v = p.demo.balls[0].vel;
    assert!(near(v.x, 2.0, 1e-12) && near(v.y, 0.0, 1e-12), "{v:?}");
    assert_eq!(pos(&p.stage, p.demo.ids[0]), Point::new(395.0, 200.0));
}

#[test]
fn bubbles_right_wall_reflects_unless_the_typo_is_on() {
    // the listing's `vx *= -bounce` keeps vx = 2 at x = W − r for ever.
    for typo in [false, true] {
        let mut p = demo::<ch09::Bubbles>(1);
        p.demo.p.book_right_wall = typo;
        p.demo.balls[0] = kinetica_core::motion::Body::new(519.0, 200.0, 30.0);
        p.demo.balls[0].vel = Point::new(2.0, 0.0);
        for _ in 0..20 {
            p.advance_frame();
        }
        let b = p.demo.balls[0];
        if typo {
            assert_eq!((b.pos.x, b.vel.x), (520.0, 2.0), "stuck on the right wall");
        } else {
            assert_eq!(b.vel.x, -2.0);
            assert_eq!(b.pos.x, 520.0 - 19.0 * 2.0, "reflected at frame 1, then 19 frames left");
        }
    }
}

#[test]
fn bubbles2_pairs_spring_apart_equally_then_fall() {
    let p = demo::<ch09::Bubbles2>(1);
    // Catalog row: 30 balls, r in [20, 50).
    assert_eq!(p.demo.balls.len(), 30);
    assert!(p.demo.balls.iter().all(|b| (20.0..50.0).contains(&b.radius)));
    // b0 (100,100) r30 and b1 (130,140) r30 are 50 < 60 apart; target (136, 148),
    // a = (0.3, 0.4): b0.v −= a, b1.v += a; then gravity 0.1 and the move.
    let mut p = demo::<ch09::Bubbles2>(1);
    RunningDemo::set_param(&mut p, "count", 2.0).unwrap();
    assert_eq!(p.demo.balls.len(), 2);
    p.demo.balls[0] = kinetica_core::motion::Body::new(100.0, 100.0, 30.0);
    p.demo.balls[1] = kinetica_core::motion::Body::new(130.0, 140.0, 30.0);
    p.advance_frame();
    let (v0, v1) = (p.demo.balls[0].vel, p.demo.balls[1].vel);
    assert!(near(v0.x, -0.3, 1e-12) && near(v0.y, -0.4 + 0.1, 1e-12), "{v0:?}");
    assert!(near(v1.x, 0.3, 1e-12) && near(v1.y, 0.4 + 0.1, 1e-12), "{v1:?}");
    assert_eq!(p.demo.balls[0].pos, Point::new(100.0, 100.0) + v0);
    assert_eq!(pos(&p.stage, p.demo.ids[1]), Point::new(130.0, 140.0) + v1);
}

// ---- chapter 10 -------------------------------------------------------------------------

#[test]
fn rotate1_places_the_ball_from_the_angle_then_advances_it() {
    // after n frames the ball is at (W/2 + 150 cos((n−1)·0.05), H/2 + 150 sin(…)).
    let mut p = demo::<ch10::Rotate1>(1);
    assert_eq!(pos(&p.stage, p.demo.ball.id), Point::ZERO, "not placed before frame 1");
    for n in 1..=300 {
        p.advance_frame();
        let a = (n - 1) as f64 * 0.05;
        let at = pos(&p.stage, p.demo.ball.id);
        assert!(near(at.x, 275.0 + 150.0 * a.cos(), 1e-9), "frame {n}: {at:?}");
        assert!(near(at.y, 200.0 + 150.0 * a.sin(), 1e-9), "frame {n}: {at:?}");
    }
}

#[test]
fn rotate2_turns_the_offset_and_keeps_the_radius() {
    let mut p = demo::<ch10::Rotate2>(1);
    let start = pos(&p.stage, p.demo.ball.id);
    assert!((0.0..550.0).contains(&start.x) && (0.0..400.0).contains(&start.y));
    // one step of (100, 0) about the centre → (99.87502603949663, 4.997916927067833).
    p.stage.get_mut(p.demo.ball.id).unwrap().set_position(375.0, 200.0);
    p.advance_frame();
    let at = pos(&p.stage, p.demo.ball.id) - Point::new(275.0, 200.0);
    assert!(near(at.x, 99.87502603949663, 1e-12) && near(at.y, 4.997916927067833, 1e-12));
    // After 10,000 steps: radius 100 (±1e-10), angle remainder(500, 2π) = −2.6548245744.
    p.run_frames(9_999);
    let at = pos(&p.stage, p.demo.ball.id) - Point::new(275.0, 200.0);
    assert!(near((at.x * at.x + at.y * at.y).sqrt(), 100.0, 1e-10), "{at:?}");
    assert!(near(at.y.atan2(at.x), -2.6548245744, 1e-9), "{at:?}");
}

#[test]
fn rotate3_spins_by_the_mouse_offset() {
    // angle per frame = (mouseX − W/2)·0.001; the starting mouse (the centre) is a
    // fixed point, mouseX = 0 turns every ball by −0.275 rad a frame.
    let mut p = demo::<ch10::Rotate3>(1);
    assert_eq!(p.demo.balls.len(), 10);
    let c = Point::new(275.0, 200.0);
    let start: Vec<Point> = p.demo.balls.iter().map(|b| pos(&p.stage, b.id)).collect();
    assert!(start.iter().all(|q| (0.0..550.0).contains(&q.x) && (0.0..400.0).contains(&q.y)));
    p.run_frames(50);
    for (b, q) in p.demo.balls.iter().zip(&start) {
        // `W/2 + (x − W/2)` may round in the last bit, as in the listing.
        let at = pos(&p.stage, b.id);
        assert!((at - *q).length() < 1e-9, "no rotation with the mouse at the centre");
    }
    pointer(&mut p, 0.0, 200.0);
    p.advance_frame();
    for (b, q) in p.demo.balls.iter().zip(&start) {
        let (before, after) = (*q - c, pos(&p.stage, b.id) - c);
        let turn = after.y.atan2(after.x) - before.y.atan2(before.x);
        let turn =
            (turn + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        assert!(near(turn, -0.275, 1e-9), "{turn}");
        assert!(near(after.length(), before.length(), 1e-9));
    }
}

/// Runs `frames` frames and returns the frames on which the ball bounced (its velocity
/// changed by more than gravity), with the mouse at `mouse_x`.
fn contacts(p: &mut Run<ch10::AngleBounceFinal>, mouse_x: f64, frames: u64) -> Vec<u64> {
    pointer(p, mouse_x, 200.0);
    let mut hits = Vec::new();
    for n in 1..=frames {
        let free = p.demo.ball.vel + Point::new(0.0, 0.3);
        p.advance_frame();
        if (p.demo.ball.vel - free).length() > 1e-9 {
            hits.push(n);
        }
    }
    hits
}

#[test]
fn angle_bounce_and_opt_bounce_on_the_infinite_line() {
    // ball r40 at (100,100), line at (50,200) rotated 30°, gravity 0.3, bounce −0.6.
    let mut full = variant::<ch10::AngleBounce>(1);
    let mut opt = variant::<ch10::AngleBounceOpt>(1);
    for p in [&mut full, &mut opt] {
        assert_eq!(p.stage.get(p.demo.line).unwrap().rotation(), 30.0);
        p.run_frames(22);
        assert!(near(pos(&p.stage, p.demo.ball.id).y, 175.9, 1e-9), "frame 22: free fall");
        assert!(near(pos(&p.stage, p.demo.ball.id).x, 100.0, 1e-9));
        p.advance_frame();
        let (at, v) = (pos(&p.stage, p.demo.ball.id), p.demo.ball.vel);
        assert!(near(at.x, 100.0521815275, 1e-9) && near(at.y, 182.7096189432, 1e-9), "{at:?}");
        assert!(near(v.x, 4.7804602289, 1e-9) && near(v.y, -1.38, 1e-9), "{v:?}");
        let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
        assert!(
            near(v.x, 6.9 * 1.6 * s * c, 1e-12) && near(v.y, 6.9 * (s * s - 0.6 * c * c), 1e-12)
        );
    }
    for p in [&mut full, &mut opt] {
        let rest = contacts(p, 275.0, 177);
        assert_eq!(rest[..9], [50, 65, 73, 77, 79, 80, 81, 82, 83].map(|f| f - 23));
    }
    let (mut full, mut opt) = (variant::<ch10::AngleBounce>(1), variant::<ch10::AngleBounceOpt>(1));
    let hits = contacts(&mut full, 275.0, 200);
    assert_eq!(hits[..10], [23, 50, 65, 73, 77, 79, 80, 81, 82, 83]);
    assert!(hits.ends_with(&[198, 199, 200]), "rolling: it touches every frame");
    assert_eq!(contacts(&mut opt, 275.0, 200), hits);
    // Frame 50 and 65, then far past the drawn end (x ≈ 310.49) at frame 200.
    let mut p = variant::<ch10::AngleBounceOpt>(1);
    p.run_frames(50);
    let (at, v) = (pos(&p.stage, p.demo.ball.id), p.demo.ball.vel);
    assert!(near(at.x, 229.8260882846, 1e-8) && near(at.y, 257.6346189432, 1e-8), "{at:?}");
    assert!(near(v.x, 7.5240287081, 1e-8) && near(v.y, 1.968, 1e-8), "{v:?}");
    p.run_frames(15);
    let at = pos(&p.stage, p.demo.ball.id);
    assert!(near(at.x, 342.8424034784, 1e-8) && near(at.y, 322.8846189432, 1e-8), "{at:?}");
    // AngleBounce rotates back every frame, AngleBounceOpt only on a hit: equal within
    // 1e-9 after 200 frames, but not bit for bit.
    let a = pos(&full.stage, full.demo.ball.id);
    let b = pos(&opt.stage, opt.demo.ball.id);
    assert!(near(a.x, 2675.27, 0.01) && near(b.x, 2675.27, 0.01), "{a:?} {b:?}");
    assert!((a - b).length() < 1e-9 && (full.demo.ball.vel - opt.demo.ball.vel).length() < 1e-9);
    assert_ne!((a, full.demo.ball.vel), (b, opt.demo.ball.vel));
}

#[test]
fn angle_bounce_rotate_tilts_the_line_by_the_mouse() {
    // row 14: rotation = (W/2 − mouseX)·0.1: flat at the starting mouse,
    // ±27.5° at the stage's edges; at 30° it is AngleBounceOpt.
    let mut p = variant::<ch10::AngleBounceRotate>(1);
    p.advance_frame();
    assert_eq!(p.stage.get(p.demo.line).unwrap().rotation(), 0.0);
    for (x, r) in [(0.0, 27.5), (550.0, -27.5), (175.0, 10.0)] {
        pointer(&mut p, x, 200.0);
        p.advance_frame();
        assert!(near(p.stage.get(p.demo.line).unwrap().rotation(), r, 1e-12));
    }
    let mut rot = variant::<ch10::AngleBounceRotate>(1);
    let mut opt = variant::<ch10::AngleBounceOpt>(1);
    assert_eq!(contacts(&mut rot, -25.0, 200), contacts(&mut opt, -25.0, 200));
    assert_eq!(pos(&rot.stage, rot.demo.ball.id), pos(&opt.stage, opt.demo.ball.id));
}

#[test]
fn angle_bounce_bounds_and_hit_test_let_the_ball_fall_off() {
    // the line's stroke-inclusive getBounds at 30°: left 49.316987, right 310.490634,
    // top 199.316987, bottom 350.683013; with the rotation held at 30° (mouse x = −25) the
    // bounds version bounces at frames 23 and 50 only, then falls off the right end.
    let mut p = variant::<ch10::AngleBounceBounds>(1);
    let hits = contacts(&mut p, -25.0, 300);
    let b = p.stage.get_bounds(p.demo.line, p.stage.root()).unwrap();
    assert!(near(b.left(), 49.316987, 1e-6) && near(b.right(), 310.490634, 1e-6), "{b:?}");
    assert!(near(b.top(), 199.316987, 1e-6) && near(b.bottom(), 350.683013, 1e-6), "{b:?}");
    assert_eq!(hits, [23, 50]);
    assert!(pos(&p.stage, p.demo.ball.id).y > 1000.0, "fell off the stage: no walls yet");
    // hitTestObject is rougher: at frame 65 the centre (342.8) is past the right bound,
    // but the ball's box (from 302.8) still overlaps the line's, so it bounces once more.
    let mut p = variant::<ch10::AngleBounceHitTest>(1);
    let hits = contacts(&mut p, -25.0, 300);
    assert_eq!(hits, [23, 50, 65]);
    assert!(pos(&p.stage, p.demo.ball.id).y > 1000.0);
}

#[test]
fn angle_bounce_final_does_not_lift_a_ball_from_under_the_line() {
    // with the book's ball (r 40, so −h/2 = −40) under the flat line (the mouse at
    // the centre) at (50, 200): (y2, vy1) after the move. Without the fix (the bounds
    // version) any y2 > −40 is put on top; the final version also needs y2 < vy1, i.e.
    // the ball was above the line last frame.
    let cases =
        [((50.0, 2.0), false), ((-39.0, 2.0), true), ((-39.0, 0.5), true), ((5.0, 2.0), false)];
    for ((y2, vy1), bounces) in cases {
        let mut fixed = demo::<ch10::AngleBounceFinal>(1);
        let mut early = variant::<ch10::AngleBounceBounds>(1);
        for (p, expect) in [(&mut fixed, bounces), (&mut early, true)] {
            p.demo.ball.vel = Point::new(0.0, vy1 - 0.3);
            let start = Point::new(150.0, 200.0 + y2 - vy1);
            p.demo.ball.set_pos(&mut p.stage, start).unwrap();
            p.advance_frame();
            let (at, v) = (pos(&p.stage, p.demo.ball.id), p.demo.ball.vel);
            if expect {
                assert!(near(at.y, 160.0, 1e-9) && near(v.y, vy1 * -0.6, 1e-9), "{y2}, {vy1}");
            } else {
                assert!(near(at.y, 200.0 + y2, 1e-9) && near(v.y, vy1, 1e-9), "{y2}, {vy1}");
            }
        }
    }
}

#[test]
fn multi_angle_bounce_rolls_from_line_to_line() {
    // (550×400): the ball r20 starts at (100,100), the centre of line 0.
    let mut p = demo::<ch10::MultiAngleBounce>(1);
    let root = p.stage.root();
    let ranges = [
        (56.0157, 143.9843),
        (63.9376, 136.0624),
        (206.0157, 293.9843),
        (100.1804, 199.8196),
        (186.0157, 273.9843),
    ];
    for (&line, (l, r)) in p.demo.lines.iter().zip(ranges) {
        let b = p.stage.get_bounds(line, root).unwrap();
        assert!(near(b.left(), l, 1e-4) && near(b.right(), r, 1e-4), "{b:?}");
    }
    // Frame 1 lifts it onto line 0: y1 = (100 + 0.3) − 100 = 0.29999999999999716 < vy = 0.3.
    p.advance_frame();
    let (at, v) = (pos(&p.stage, p.demo.ball.id), p.demo.ball.vel);
    assert!(near(at.x, 110.129904, 1e-6) && near(at.y, 82.754492, 1e-6), "{at:?}");
    assert!(near(v.x, 0.207846, 1e-6) && near(v.y, -0.06, 1e-9), "{v:?}");
    // Just bounced on line i: exactly 20 px above it in its own frame (the bounce may move
    // the centre back out of the line's x-range).
    let on = |p: &Run<ch10::MultiAngleBounce>, i: usize| {
        let l = p.stage.get(p.demo.lines[i]).unwrap();
        let (s, c) = l.rotation().to_radians().sin_cos();
        let d = pos(&p.stage, p.demo.ball.id) - l.position();
        near(c * d.y - s * d.x, -20.0, 1e-9)
    };
    let mut first = [None; 5];
    let mut on_line0 = vec![1];
    for n in 2..=200 {
        p.advance_frame();
        for (i, f) in first.iter_mut().enumerate() {
            if on(&p, i) {
                f.get_or_insert(n);
                if i == 0 {
                    on_line0.push(n);
                }
            }
        }
    }
    assert_eq!(on_line0, (1..=22).collect::<Vec<_>>(), "rolls on line 0 for frames 1–22");
    assert_eq!((first[2], first[1], first[3]), (Some(44), Some(70), Some(107)));
    // The floor puts the ball at H − its radius (the listing's undeclared `radius` typo).
    p.run_frames(100);
    assert_eq!(pos(&p.stage, p.demo.ball.id).y, 380.0);
}
