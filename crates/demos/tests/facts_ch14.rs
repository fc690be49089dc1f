//! Chapter 14's dragging, reaching and law-of-cosines demos against the book's numbers and
//! the pitfalls of its listings, through their concrete state. Frame n
//! is the n-th ENTER_FRAME, read after the handler; the mouse starts at the stage centre
//! (275, 200) and a move queued before a frame is seen by that frame.

use kinetica_core::geom::Point;
use kinetica_core::kinematics::{
    BouncingBall, Elbow, Segment, solve_two_segment_book, triangle_angle,
};
use kinetica_core::stage::StageInput;
use kinetica_demos::chapters::ch14::{self, Arm};
use kinetica_demos::{BookDemo, Run, RunningDemo, Variant, start, start_variant};

const CENTRE: Point = Point::new(275.0, 200.0);

fn demo<D: BookDemo>() -> Run<D> {
    start::<D>(1).expect("demo starts")
}

fn variant<V: Variant>() -> Run<V::Base> {
    start_variant::<V>(1).expect("variant starts")
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn near_pt(a: Point, b: Point, tol: f64) -> bool {
    near(a.x, b.x, tol) && near(a.y, b.y, tol)
}

/// Moves the mouse and runs `frames` frames.
fn mouse_to<D: BookDemo>(run: &mut Run<D>, at: Point, frames: u64) {
    run.stage.queue_input(StageInput::PointerMove { x: at.x, y: at.y });
    run.run_frames(frames);
}

/// Every sprite shows its segment's position and rotation.
fn sprites_match<S>(run: &Run<S>, arm: &Arm)
where
    S: BookDemo,
{
    for (&id, seg) in arm.ids.iter().zip(&arm.segments) {
        let o = run.stage.get(id).unwrap();
        assert_eq!((o.x(), o.y()), (seg.x, seg.y));
        assert!(near(o.rotation(), seg.rotation(), 1e-9), "{} vs {}", o.rotation(), seg.rotation());
    }
}

/// A mouse path that wanders over (and beyond) the stage, with a stop on the first pivot.
fn wander(n: u64) -> Point {
    let t = n as f64 * 0.37;
    Point::new(275.0 + 330.0 * t.sin(), 200.0 + 260.0 * (1.3 * t).cos())
}

#[test]
fn one_segment_points_at_the_mouse_from_the_centre() {
    // OneSegment: Segment(100, 20) at the centre; rotation = atan2(dy, dx) in degrees.
    let mut p = demo::<ch14::OneSegment>();
    let seg = |p: &Run<ch14::OneSegment>| p.demo.arm.segments[0];
    assert_eq!(seg(&p).position(), CENTRE);
    assert_eq!((seg(&p).length, seg(&p).thickness), (100.0, 20.0));
    mouse_to(&mut p, Point::new(375.0, 300.0), 1);
    assert!(near(seg(&p).rotation(), 45.0, 1e-12));
    // Pin of a 45° segment (as in chapter 13, moved to the centre).
    assert!(near_pt(seg(&p).pin(), Point::new(345.7106781, 270.7106781), 1e-7));
    sprites_match(&p, &p.demo.arm);
    // Far out of reach it still points at the mouse; the pivot never moves.
    mouse_to(&mut p, Point::new(275.0 - 5000.0, 200.0), 1);
    assert_eq!(seg(&p).rotation(), 180.0);
    mouse_to(&mut p, Point::new(275.0, -1000.0), 1);
    assert!(near(seg(&p).rotation(), -90.0, 1e-12));
    // Pitfall 17: atan2(0, 0) = 0 with the mouse on the pivot.
    mouse_to(&mut p, CENTRE, 1);
    assert_eq!(seg(&p).rotation(), 0.0);
    assert_eq!(seg(&p).position(), CENTRE);
}

#[test]
fn one_segment_drag_glues_the_pin_to_the_mouse() {
    let mut p = demo::<ch14::OneSegmentDrag>();
    // Frame 1 with the mouse still on the pivot: rotation 0, so the segment moves 100 left.
    p.run_frames(1);
    let s = p.demo.arm.segments[0];
    assert_eq!((s.rotation(), s.position()), (0.0, Point::new(175.0, 200.0)));
    for n in 2..=120 {
        let m = wander(n);
        let before = p.demo.arm.segments[0].position();
        mouse_to(&mut p, m, 1);
        let s = p.demo.arm.segments[0];
        // It first turned toward the mouse from where it was, then moved.
        let want = (m.y - before.y).atan2(m.x - before.x).to_degrees();
        assert!(near(s.rotation(), want, 1e-9), "frame {n}");
        assert!(near_pt(s.pin(), m, 1e-9), "frame {n}: pin {:?} mouse {m:?}", s.pin());
    }
    sprites_match(&p, &p.demo.arm);
}

#[test]
fn two_segment_drag_from_the_origin() {
    // Segment(100, ·) at (0, 0) dragged to (300, 400): rotation 53.1301024°,
    // position (240, 320), pin exactly (300, 400).
    let mut p = demo::<ch14::TwoSegmentDrag>();
    let segs = &p.demo.arm.segments;
    assert_eq!((segs[0].position(), segs[1].position()), (Point::ZERO, Point::ZERO));
    mouse_to(&mut p, Point::new(300.0, 400.0), 1);
    let [s0, s1] = p.demo.arm.segments[..] else { panic!("two segments") };
    assert!(near(s0.rotation(), 53.1301024, 1e-7));
    assert!(near_pt(s0.position(), Point::new(240.0, 320.0), 1e-9));
    assert!(near_pt(s0.pin(), Point::new(300.0, 400.0), 1e-9));
    // segment1, also from the origin, is dragged to (240, 320): same direction.
    assert!(near(s1.rotation(), 53.1301024, 1e-7));
    assert!(near_pt(s1.position(), Point::new(180.0, 240.0), 1e-9));
    assert!(near_pt(s1.pin(), s0.position(), 1e-9));
}

/// invariant after any drag frame: `segments[0].pin == mouse` and
/// `segments[i].pin == segments[i − 1].(x, y)`.
fn drag_invariant(segs: &[Segment], mouse: Point) {
    assert!(near_pt(segs[0].pin(), mouse, 1e-9), "{:?} vs {mouse:?}", segs[0].pin());
    for i in 1..segs.len() {
        assert!(near_pt(segs[i].pin(), segs[i - 1].position(), 1e-9), "segment {i}");
    }
}

#[test]
fn drag_chains_keep_every_pin_on_the_pivot_before_it() {
    let mut two = demo::<ch14::TwoSegmentDrag>();
    let mut inline = variant::<ch14::TwoSegmentDragInline>();
    let mut six = demo::<ch14::MultiSegmentDrag>();
    let mut fifty = variant::<ch14::MultiSegmentDrag50>();
    assert_eq!((six.demo.arm.segments.len(), fifty.demo.arm.segments.len()), (6, 50));
    for n in 1..=150 {
        let m = wander(n);
        mouse_to(&mut two, m, 1);
        mouse_to(&mut inline, m, 1);
        mouse_to(&mut six, m, 1);
        mouse_to(&mut fifty, m, 1);
        drag_invariant(&two.demo.arm.segments, m);
        drag_invariant(&inline.demo.arm.segments, m);
        drag_invariant(&six.demo.arm.segments, m);
        drag_invariant(&fifty.demo.arm.segments, m);
    }
    sprites_match(&fifty, &fifty.demo.arm);
    // Pitfall 18: dragging has no base; the chain is wherever the mouse took it.
    let tail = six.demo.arm.segments[5].position();
    assert!(tail != Point::ZERO);
}

#[test]
fn two_segment_drag_inline_starts_from_one_segment_drag() {
    // The inline listing builds on OneSegmentDrag: segment0 at the centre, segment1 at (0, 0).
    let mut p = variant::<ch14::TwoSegmentDragInline>();
    let segs = &p.demo.arm.segments;
    assert_eq!((segs[0].position(), segs[1].position()), (CENTRE, Point::ZERO));
    assert_eq!((segs[0].length, segs[0].thickness), (100.0, 20.0));
    p.run_frames(1);
    let [s0, s1] = p.demo.arm.segments[..] else { panic!("two segments") };
    // segment0: mouse on its pivot, rotation 0, moved to (175, 200); segment1 dragged there.
    assert_eq!((s0.rotation(), s0.position()), (0.0, Point::new(175.0, 200.0)));
    assert!(near(s1.rotation(), 200f64.atan2(175.0).to_degrees(), 1e-12));
    assert!(near_pt(s1.pin(), s0.position(), 1e-9));
    // The refactored TwoSegmentDrag starts both at (0, 0), so its frame 1 differs.
    let mut q = demo::<ch14::TwoSegmentDrag>();
    q.run_frames(1);
    assert!(near(q.demo.arm.segments[0].rotation(), 200f64.atan2(275.0).to_degrees(), 1e-12));
}

#[test]
fn multi_segment_drag_one_frame_from_the_origin() {
    // 6 × Segment(50, 10) at the origin, one frame with the mouse at (300, 200).
    let mut p = demo::<ch14::MultiSegmentDrag>();
    assert!(p.demo.arm.segments.iter().all(|s| s.position() == Point::ZERO && s.length == 50.0));
    mouse_to(&mut p, Point::new(300.0, 200.0), 1);
    let want = [
        (258.3975, 172.2650),
        (216.7950, 144.5300),
        (175.1925, 116.7950),
        (133.5899, 89.0600),
        (91.9874, 61.3250),
        (50.3849, 33.5899),
    ];
    for (s, (x, y)) in p.demo.arm.segments.iter().zip(want) {
        assert!(near(s.rotation(), 33.6900676, 1e-7), "{}", s.rotation());
        assert!(near_pt(s.position(), Point::new(x, y), 1e-4), "{:?}", s.position());
    }
    sprites_match(&p, &p.demo.arm);
}

fn reach_frames(target: Point, frames: u64) -> Run<ch14::TwoSegmentReach> {
    let mut p = demo::<ch14::TwoSegmentReach>();
    p.stage.queue_input(StageInput::PointerMove { x: target.x, y: target.y });
    for _ in 0..frames {
        p.advance_frame();
        // invariant: segment0 sits on segment1's pin, the base never moves.
        let [s0, s1] = p.demo.arm.segments[..] else { panic!("two segments") };
        assert!(near_pt(s0.position(), s1.pin(), 1e-9));
        assert_eq!(s1.position(), CENTRE);
    }
    p
}

fn rotations(p: &Run<ch14::TwoSegmentReach>) -> (f64, f64) {
    let s = &p.demo.arm.segments;
    (s[1].rotation(), s[0].rotation())
}

#[test]
fn two_segment_reach_converges_inside_reach() {
    // base segment1 at (275, 200), segment0 from (0, 0).
    let p = demo::<ch14::TwoSegmentReach>();
    assert_eq!(p.demo.arm.segments[0].position(), Point::ZERO);
    assert_eq!(p.demo.arm.segments[1].position(), CENTRE);
    // Target (375, 250): converged by frame 10.
    let p = reach_frames(Point::new(375.0, 250.0), 10);
    let (r1, r0) = rotations(&p);
    assert!(near_pt(p.demo.arm.tip(), Point::new(375.0, 250.0), 1e-4));
    assert!(near(r1, -29.4471, 1e-4) && near(r0, 82.5772, 1e-4), "{r1} {r0}");
    sprites_match(&p, &p.demo.arm);
}

#[test]
fn two_segment_reach_straightens_beyond_reach() {
    // target (575, 200), beyond reach: straight by frame 10, tip (475, 200).
    let p = reach_frames(Point::new(575.0, 200.0), 10);
    let (r1, r0) = rotations(&p);
    assert!(near(r1, 0.0, 1e-4) && near(r0, 0.0, 1e-4), "{r1} {r0}");
    assert!(near_pt(p.demo.arm.tip(), Point::new(475.0, 200.0), 1e-4));
}

#[test]
fn two_segment_reach_is_slow_at_full_extension() {
    // target (475, 200), exactly 200 away.
    let p = reach_frames(Point::new(475.0, 200.0), 1);
    let (r1, r0) = rotations(&p);
    assert!(near(r1, -19.7916, 1e-4) && near(r0, 22.8337, 1e-4), "{r1} {r0}");
    let p = reach_frames(Point::new(475.0, 200.0), 200);
    let (r1, r0) = rotations(&p);
    assert!(near(r1, -2.0187, 1e-4) && near(r0, 2.0212, 1e-4), "{r1} {r0}");
    assert!(near_pt(p.demo.arm.tip(), Point::new(474.8757, 200.0044), 1e-4));
}

#[test]
fn two_segment_reach_for_its_own_base_folds_in_one_frame() {
    // the mouse starts on the base (275, 200): frame 1 folds the arm onto it.
    let mut p = demo::<ch14::TwoSegmentReach>();
    p.run_frames(1);
    let (r1, r0) = rotations(&p);
    assert!(near_pt(p.demo.arm.tip(), CENTRE, 1e-9), "{:?}", p.demo.arm.tip());
    assert!(near(r1, -143.9726, 1e-4) && near(r0, 36.0274, 1e-4), "{r1} {r0}");
}

#[test]
fn two_segment_reach_inline_has_its_base_in_the_corner() {
    // The inline listing adds segment1 to OneSegment unplaced: the base pivots at (0, 0)
    // and segment0 starts at the centre.
    let mut p = variant::<ch14::TwoSegmentReachInline>();
    let segs = &p.demo.arm.segments;
    assert_eq!((segs[0].position(), segs[1].position()), (CENTRE, Point::ZERO));
    let target = Point::new(150.0, 120.0);
    mouse_to(&mut p, target, 1);
    // Frame 1: segment0 reached from the centre, segment1 for where segment0 would sit.
    let [s0, s1] = p.demo.arm.segments[..] else { panic!("two segments") };
    let r0 = (120.0f64 - 200.0).atan2(150.0 - 275.0).to_degrees();
    assert!(near(s0.rotation(), r0, 1e-9));
    let t = target - Point::polar(100.0, r0.to_radians());
    assert!(near(s1.rotation(), t.y.atan2(t.x).to_degrees(), 1e-9));
    assert!(near_pt(s0.position(), s1.pin(), 1e-9));
    for _ in 0..100 {
        p.advance_frame();
        assert_eq!(p.demo.arm.segments[1].position(), Point::ZERO, "the base never moves");
    }
    assert!(near_pt(p.demo.arm.tip(), target, 1e-6), "{:?}", p.demo.arm.tip());
}

#[test]
fn multi_segment_reach_from_a_fixed_centre() {
    // 6 × Segment(50, 10); the listing's catch: the last is the base at the centre, the others start
    // at (0, 0) and snap into place on frame 1.
    let mut p = demo::<ch14::MultiSegmentReach>();
    let segs = &p.demo.arm.segments;
    assert_eq!(segs.len(), 6);
    assert_eq!(segs[5].position(), CENTRE);
    assert!(segs[..5].iter().all(|s| s.position() == Point::ZERO));
    let joined = |segs: &[Segment]| {
        (1..segs.len()).all(|i| near_pt(segs[i].pin(), segs[i - 1].position(), 1e-9))
    };
    assert!(!joined(segs));
    p.run_frames(1);
    assert!(joined(&p.demo.arm.segments));
    // Inside reach (about 180 px away) the tip gets there.
    let target = Point::new(420.0, 100.0);
    mouse_to(&mut p, target, 60);
    assert!(joined(&p.demo.arm.segments));
    assert_eq!(p.demo.arm.segments[5].position(), CENTRE);
    assert!(near_pt(p.demo.arm.tip(), target, 1e-6), "{:?}", p.demo.arm.tip());
    sprites_match(&p, &p.demo.arm);
    // Pitfall 13: out of reach it straightens toward the target, tip at 300 px.
    let far = Point::new(275.0 + 3000.0, 200.0 + 4000.0);
    mouse_to(&mut p, far, 200);
    let segs = &p.demo.arm.segments;
    let dir = 4000f64.atan2(3000.0).to_degrees();
    assert!(segs.iter().all(|s| near(s.rotation(), dir, 1e-3)), "{segs:?}");
    assert!(near(Point::distance(p.demo.arm.tip(), CENTRE), 300.0, 1e-3));
}

#[test]
fn multi_segment_reach_ball_leaves_the_ball_alone() {
    // MultiSegmentReachBall is PlayBall without checkHit: the ball's path is that of a lone
    // ball (its first four frames), although the tip reaches into it; the arm's base is at (W/2, H).
    let mut p = variant::<ch14::MultiSegmentReachBall>();
    assert!(!p.demo.p.kick);
    let mut free = BouncingBall::play_ball();
    let (mut touched, mut kicked_elsewhere) = (0, false);
    let mut q = demo::<ch14::PlayBall>();
    for n in 1..=300 {
        p.advance_frame();
        q.advance_frame();
        free.step(0.5, -0.9, 550.0, 400.0);
        assert_eq!(p.demo.ball, free, "frame {n}");
        if Point::distance(p.demo.segments[0].pin(), p.demo.ball.position()) < 40.0 {
            touched += 1;
        }
        kicked_elsewhere |= q.demo.ball != free;
        match n {
            1 => assert_eq!((free.x, free.y, free.vx), (40.0, 40.0, -9.0)),
            2 => assert!(near(free.y, 40.05, 1e-12) && near(free.vx, 8.1, 1e-12)),
            3 => assert!(near(free.x, 48.1, 1e-12) && near(free.y, 40.6, 1e-12)),
            4 => assert!(near(free.x, 56.2, 1e-9) && near(free.y, 41.65, 1e-9)),
            _ => {}
        }
        assert_eq!(p.demo.segments[5].position(), Point::new(275.0, 400.0));
    }
    assert!(touched > 0, "the tip reaches into the ball");
    assert!(kicked_elsewhere, "PlayBall's checkHit does kick it");
    let sprite = p.stage.get(p.demo.sprite.id).unwrap();
    assert_eq!(sprite.position(), free.position());
}

/// Runs Cosines (or its other bend) one frame with the mouse at `base + rel`.
fn cosines(other: bool, rel: Point) -> Run<ch14::Cosines> {
    let mut p = if other { variant::<ch14::CosinesOtherBend>() } else { demo::<ch14::Cosines>() };
    mouse_to(&mut p, CENTRE + rel, 1);
    p
}

/// (segment1's rotation, segment0's rotation as read back, elbow relative to the base, tip
/// relative to the base).
fn pose(p: &Run<ch14::Cosines>) -> (f64, f64, Point, Point) {
    let [s0, s1] = p.demo.arm.segments[..] else { panic!("two segments") };
    assert_eq!(s1.position(), CENTRE, "the base never moves");
    assert!(near_pt(s0.position(), s1.pin(), 1e-12));
    (s1.rotation(), s0.rotation(), s0.position() - CENTRE, s0.pin() - CENTRE)
}

#[test]
fn cosines_law_of_cosines_facts() {
    // a = b = 100, targets relative to the base at the centre. E is read back the
    // way Flash normalises it (300 → −60, 405 → 45, 333.16 → −26.84).
    let cases = [
        // target, seg1.rotation, E read back, elbow
        ((100.0, 0.0), 60.0, -60.0, (50.0, 86.6025404)),
        ((0.0, 141.4213562), 135.0, 45.0, (-70.7106781, 70.7106781)),
        ((120.0, 50.0), 72.0782631, 333.1614668 - 360.0, (30.7717612, 95.1477730)),
    ];
    for ((tx, ty), r1, e, (ex, ey)) in cases {
        let target = Point::new(tx, ty);
        let p = cosines(false, target);
        let (got1, got0, elbow, tip) = pose(&p);
        assert!(near(got1, r1, 1e-6) && near(got0, e, 1e-6), "{target:?}: {got1} {got0}");
        assert!(near_pt(elbow, Point::new(ex, ey), 1e-6), "{target:?}: {elbow:?}");
        assert!(near_pt(tip, target, 1e-6), "{target:?}: {tip:?}");
        sprites_match(&p, &p.demo.arm);
    }
}

#[test]
fn cosines_other_bend_facts() {
    // other bend: seg1 at D − B, E = D − B + π − C; the same tips.
    let cases = [
        ((100.0, 0.0), -60.0, 60.0, (50.0, -86.6025)),
        ((0.0, 141.4213562), 45.0, 135.0, (70.7107, 70.7107)),
        ((120.0, 50.0), -26.8385332, 72.0782631, (89.2282388, -45.1477730)),
    ];
    for ((tx, ty), r1, e, (ex, ey)) in cases {
        let target = Point::new(tx, ty);
        let p = cosines(true, target);
        let (got1, got0, elbow, tip) = pose(&p);
        assert!(near(got1, r1, 1e-6) && near(got0, e, 1e-6), "{target:?}: {got1} {got0}");
        assert!(near_pt(elbow, Point::new(ex, ey), 1e-4), "{target:?}: {elbow:?}");
        assert!(near_pt(tip, target, 1e-6), "{target:?}: {tip:?}");
    }
}

#[test]
fn cosines_beyond_reach_is_a_straight_arm() {
    // target (300, 0): c = 200, B = 0, C = 180°, seg1 at 0, E = 360° (reads 0).
    for other in [false, true] {
        let (r1, r0, elbow, tip) = pose(&cosines(other, Point::new(300.0, 0.0)));
        assert!(near(r1, 0.0, 1e-9) && near(r0, 0.0, 1e-9), "{r1} {r0}");
        assert!(near_pt(elbow, Point::new(100.0, 0.0), 1e-9));
        assert!(near_pt(tip, Point::new(200.0, 0.0), 1e-9));
    }
    // The mouse very far away: finite, straight, the tip 200 px along the direction.
    for other in [false, true] {
        let rel = Point::new(-3.0e5, 4.0e5);
        let (r1, r0, _, tip) = pose(&cosines(other, rel));
        assert!(r1.is_finite() && r0.is_finite());
        assert!(near_pt(tip, Point::new(-120.0, 160.0), 1e-6), "{tip:?}");
    }
}

#[test]
fn cosines_never_nan_even_on_the_base() {
    // the book's formulas give NaN with the mouse on the base (0/0) ...
    let book = solve_two_segment_book(CENTRE, 100.0, 100.0, CENTRE, Elbow::Clockwise);
    assert!(book.base_angle.is_nan() && book.base_rotation.is_nan());
    // ... the demo's guarded solver folds the arm onto it instead. The mouse starts there.
    for other in [false, true] {
        let mut p =
            if other { variant::<ch14::CosinesOtherBend>() } else { demo::<ch14::Cosines>() };
        p.run_frames(1);
        let (r1, r0, elbow, tip) = pose(&p);
        assert!(r1.is_finite() && r0.is_finite() && elbow.is_finite(), "{r1} {r0} {elbow:?}");
        assert!(tip.length() < 1e-6, "{tip:?}");
        // A wandering mouse, on and off the stage, never gives NaN either.
        for n in 1..=200 {
            mouse_to(&mut p, wander(n), 1);
            let (r1, r0, _, tip) = pose(&p);
            assert!(r1.is_finite() && r0.is_finite() && tip.is_finite(), "frame {n}");
        }
        sprites_match(&p, &p.demo.arm);
    }
}

#[test]
fn cosines_with_unequal_lengths_stays_finite_inside_their_difference() {
    // Pitfall 14(b): a ≠ b and c < |a − b| is NaN in the book; the port folds toward it.
    let mut p = demo::<ch14::Cosines>();
    p.set_param("end_length", 50.0).unwrap();
    assert_eq!(p.demo.arm.segments[0].length, 50.0);
    let rel = Point::new(10.0, 0.0);
    let book = solve_two_segment_book(CENTRE, 100.0, 50.0, CENTRE + rel, Elbow::Clockwise);
    assert!(book.base_angle.is_nan());
    mouse_to(&mut p, CENTRE + rel, 1);
    let (r1, r0, _, tip) = pose(&p);
    assert!(r1.is_finite() && r0.is_finite());
    assert!(near_pt(tip, Point::new(50.0, 0.0), 1e-9), "{tip:?}");
}

#[test]
fn cosines_reaches_every_reachable_target_in_both_bends() {
    // for |a − b| < dist ≤ a + b the tip lands on the target, either bend.
    for other in [false, true] {
        let mut p =
            if other { variant::<ch14::CosinesOtherBend>() } else { demo::<ch14::Cosines>() };
        for i in 1..=60 {
            let (d, a) = (3.3 * i as f64, 0.7 * i as f64);
            let target = CENTRE + Point::polar(d, a);
            mouse_to(&mut p, target, 1);
            assert!(near_pt(p.demo.arm.tip(), target, 1e-9), "{target:?}");
        }
    }
}

#[test]
fn law_of_cosines_three_four_five() {
    // a = 3, b = 4, c = 5: A = 36.8698976°, B = 53.1301024°, C = 90°.
    let deg = |v: Option<f64>| v.unwrap().to_degrees();
    assert!(near(deg(triangle_angle(4.0, 5.0, 3.0)), 36.8698976, 1e-7));
    assert!(near(deg(triangle_angle(3.0, 5.0, 4.0)), 53.1301024, 1e-7));
    assert!(near(deg(triangle_angle(3.0, 4.0, 5.0)), 90.0, 1e-9));
}
