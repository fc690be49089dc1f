//! Chapters 9 and 10's demos against the spec's testable facts (ch09-12 §5, sections cited),
//! through their concrete state. Frame n is the n-th ENTER_FRAME, read after the handler;
//! frame 0 is the state the constructor left. Every demo starts with the mouse at the stage
//! centre (275, 200).

use kinetica_core::geom::Point;
use kinetica_core::stage::RawInput;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::ch09;
use kinetica_demos::{BookDemo, Run, RunningDemo, start};

fn demo<D: BookDemo>(seed: u64) -> Run<D> {
    start::<D>(seed).expect("demo starts")
}

fn pointer<D: BookDemo>(p: &mut Run<D>, x: f64, y: f64) {
    p.stage.queue_input(RawInput::PointerMove { x, y });
}

fn pos<S>(stage: &Stage<S>, id: ObjectId) -> Point {
    let o = stage.get(id).unwrap();
    Point::new(o.x(), o.y())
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
    // §5.6: r40 at (275,200) and r40 at (335,260): the boxes overlap, 84.85 > 80 apart.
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
    // §5.6: r 30 and r 20 touch at 50: 49.999 is a hit, 50 is not.
    let mut p = demo::<ch09::Distance2>(1);
    p.demo.ball1.radius = 30.0;
    p.demo.ball2.radius = 20.0;
    assert_eq!(hits_at(&mut p, 275.0 + 49.999, 200.0), ["hit"]);
    assert!(hits_at(&mut p, 275.0 + 50.0, 200.0).is_empty());
    assert!(hits_at(&mut p, 275.0, 250.0).is_empty());
}

#[test]
fn boxes_fall_as_the_closed_form_and_land_on_the_floor() {
    // §5.10: y = 0.1·n(n+1) from y = 0; a box lands on the first frame with y + h/2 > 400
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
    // §5.10 and §4.17: a box that hits a placed box is put exactly on it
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
    // §5.8: a r30 ball at rest at (395, 200) is 120 < 130 from the centre; its target is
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
    // §4.10 / §5.8: the listing's `vx *= -bounce` keeps vx = 2 at x = W − r for ever.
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
    // §5.8: b0 (100,100) r30 and b1 (130,140) r30 are 50 < 60 apart; target (136, 148),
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
