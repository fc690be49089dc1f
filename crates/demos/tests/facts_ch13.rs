//! Chapter 13's forward-kinematics demos against the book's numbers,
//! through their concrete state. Frame n is the n-th ENTER_FRAME, read
//! after the handler; frame 0 is the state the constructor left.

use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::kinematics::Segment;
use kinetica_core::stage::InputScript;
use kinetica_core::{ObjectId, Stage};
use kinetica_demos::chapters::ch13;
use kinetica_demos::slider::SimpleSlider;
use kinetica_demos::{BookDemo, Run, Variant, start, start_variant};

fn demo<D: BookDemo>() -> Run<D> {
    start::<D>(1).expect("demo starts")
}

fn variant<V: Variant>() -> Run<V::Base> {
    start_variant::<V>(1).expect("variant starts")
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn near_pt(a: Point, x: f64, y: f64, tol: f64) -> bool {
    near(a.x, x, tol) && near(a.y, y, tol)
}

/// A sprite's (x, y, rotation).
fn placed<S>(stage: &Stage<S>, id: ObjectId) -> (f64, f64, f64) {
    let o = stage.get(id).unwrap();
    (o.x(), o.y(), o.rotation())
}

/// The sprite shows the segment's pose.
fn shows<S>(stage: &Stage<S>, id: ObjectId, seg: &Segment) -> bool {
    let (x, y, r) = placed(stage, id);
    (x, y) == (seg.x, seg.y) && near(r, seg.rotation(), 1e-9)
}

/// Where a slider sits on the stage and where its handle is on its track.
fn slider_at<S>(stage: &Stage<S>, s: &SimpleSlider) -> (f64, f64, f64) {
    let (x, y, _) = placed(stage, s.id);
    (x, y, stage.get(s.handle).unwrap().y())
}

fn drag<D: BookDemo>(p: &mut Run<D>, script: &str, last_frame: u64) {
    p.run_script(&InputScript::parse(script).unwrap(), last_frame);
}

#[test]
fn segment_sizes_line_up_their_left_pins() {
    // Fig 13-1: Segment(100,20) at (100,50), (200,10) at (100,80), (80,40) at (100,120).
    let mut p = variant::<ch13::SegmentSizes>();
    p.advance_frame();
    let segs = &p.demo.segs;
    assert_eq!(segs.len(), 3);
    assert!(p.demo.sliders.is_empty(), "the snippet has no slider");
    let expect = [(100.0, 20.0, 50.0), (200.0, 10.0, 80.0), (80.0, 40.0, 120.0)];
    for ((seg, &id), (w, h, y)) in segs.iter().zip(&p.demo.ids).zip(expect) {
        assert_eq!(
            (seg.length, seg.thickness, seg.x, seg.y, seg.rotation()),
            (w, h, 100.0, y, 0.0)
        );
        assert!(shows(&p.stage, id, seg));
        // The left pin is at x = 100 for all; the left edge half the height further left.
        let b = seg.local_bounds();
        assert_eq!((b.x, b.y, b.width, b.height), (-h / 2.0, -h / 2.0, w + h, h));
        assert_eq!(seg.pin(), Point::new(100.0 + w, y));
    }
    // Segment(100,20) spans 120 × 20.
    assert_eq!(segs[0].local_bounds().width, 120.0);
}

#[test]
fn single_segment_pin_follows_the_rotation() {
    // Segment(100,20) at (100,100): 0 → pin (200,100), 90 → (100,200),
    // 45 → (170.7106781, 170.7106781), −90 → (100,0).
    let mut p = demo::<ch13::SingleSegment>();
    let seg = |p: &Run<ch13::SingleSegment>| p.demo.segs[0];
    assert_eq!(seg(&p).position(), Point::new(100.0, 100.0));
    assert!(near_pt(seg(&p).pin(), 200.0, 100.0, 1e-12), "the initial pose is init()'s");
    for (deg, x, y) in [(90.0, 100.0, 200.0), (45.0, 170.7106781, 170.7106781), (-90.0, 100.0, 0.0)]
    {
        p.demo.p.rotation = deg;
        p.advance_frame();
        assert_eq!(seg(&p).rotation(), deg);
        assert!(near_pt(seg(&p).pin(), x, y, 1e-7), "{deg}: {:?}", seg(&p).pin());
        assert!(shows(&p.stage, p.demo.ids[0], &seg(&p)));
    }
}

#[test]
fn single_segment_slider_drives_the_rotation() {
    // SimpleSlider(−90, 90, 0) at (300, 20) puts its handle at 47.
    let mut p = demo::<ch13::SingleSegment>();
    let slider = p.demo.sliders[0];
    assert_eq!(slider_at(&p.stage, &slider), (300.0, 20.0, 47.0));
    assert_eq!((slider.min, slider.max), (-90.0, 90.0));
    let changes = std::rc::Rc::new(std::cell::Cell::new(0));
    let seen = changes.clone();
    p.stage.add_event_listener(
        slider.id,
        EventType::Change,
        move |_: &mut ch13::SingleSegment, _, _| {
            seen.set(seen.get() + 1);
            Ok(())
        },
    );
    // The golden drag: handle down 23.5 px → 23.5/94 · 180 − 90 = −45, in the same frame.
    drag(
        &mut p,
        "2 move 308 70\n2 down 308 70\n3 move 308 82\n4 move 308 93.5\n5 up 308 93.5\n",
        4,
    );
    assert_eq!(changes.get(), 2, "one CHANGE per move while dragging");
    assert!(near(p.demo.p.rotation, -45.0, 1e-9));
    assert!(near(p.demo.segs[0].rotation(), -45.0, 1e-9));
    assert!(near_pt(p.demo.segs[0].pin(), 170.7106781, 29.2893219, 1e-7));
    // Released: further moves change nothing.
    drag(&mut p, "5 up 308 93.5\n6 move 308 20\n", 6);
    assert_eq!(changes.get(), 2);
    assert!(near(p.demo.segs[0].rotation(), -45.0, 1e-9));
}

#[test]
fn two_segments_start_straight_and_pinned() {
    // Pitfall 2: until a slider is dragged the pose is init()'s: segment1 on segment0's pin.
    let p = demo::<ch13::TwoSegments>();
    let [s0, s1] = p.demo.arm.segs;
    assert_eq!((s0.position(), s0.rotation()), (Point::new(100.0, 100.0), 0.0));
    assert_eq!((s1.position(), s1.rotation()), (Point::new(200.0, 100.0), 0.0));
    // both sliders (−90, 90, 0) at (320, 20) and (340, 20), handles at 47.
    let s = &p.demo.sliders;
    assert_eq!(slider_at(&p.stage, &s[0]), (320.0, 20.0, 47.0));
    assert_eq!(slider_at(&p.stage, &s[1]), (340.0, 20.0, 47.0));
}

#[test]
fn two_segments_absolute_vs_relative() {
    // sliders 30 and −60. Relative: elbow (186.6025404, 150), seg1.rotation −30,
    // tip (273.2050808, 100). Absolute: tip (236.6025404, 63.3974596).
    let mut rel = demo::<ch13::TwoSegments2>();
    (rel.demo.p.shoulder, rel.demo.p.elbow) = (30.0, -60.0);
    rel.advance_frame();
    let [s0, s1] = rel.demo.arm.segs;
    assert!(near_pt(s1.position(), 186.6025404, 150.0, 1e-7));
    assert!(near(s1.rotation(), -30.0, 1e-12));
    assert!(near_pt(s1.pin(), 273.2050808, 100.0, 1e-7));
    assert!(shows(&rel.stage, rel.demo.arm.ids[0], &s0));
    assert!(shows(&rel.stage, rel.demo.arm.ids[1], &s1));
    let mut abs = demo::<ch13::TwoSegments>();
    (abs.demo.p.angle0, abs.demo.p.angle1) = (30.0, -60.0);
    abs.advance_frame();
    let [_, s1] = abs.demo.arm.segs;
    assert!(near_pt(s1.position(), 186.6025404, 150.0, 1e-7));
    assert_eq!(s1.rotation(), -60.0);
    assert!(near_pt(s1.pin(), 236.6025404, 63.3974596, 1e-7));
}

#[test]
fn two_segments_sliders_reach_the_pose_by_dragging() {
    // The golden drags: slider0 up 15.67 px (30), slider1 down 31.33 px (−60).
    let script = "2 move 328 70\n2 down 328 70\n4 move 328 54.3333333\n5 up 328 54.3333333\n\
        6 move 348 70\n6 down 348 70\n8 move 348 101.3333333\n9 up 348 101.3333333\n";
    let mut p = demo::<ch13::TwoSegments2>();
    drag(&mut p, script, 10);
    assert!(near(p.demo.p.shoulder, 30.0, 1e-5) && near(p.demo.p.elbow, -60.0, 1e-5));
    assert!(near_pt(p.demo.arm.segs[1].pin(), 273.2050808, 100.0, 1e-4));
    let mut p = demo::<ch13::TwoSegments>();
    drag(&mut p, script, 10);
    assert!(near_pt(p.demo.arm.segs[1].pin(), 236.6025404, 63.3974596, 1e-4));
}

#[test]
fn elbow_limit_slider_runs_from_minus_160_to_0() {
    // SimpleSlider(−160, 0, 0) puts its handle at the top, 0; slider0 stays at 47.
    let mut p = variant::<ch13::TwoSegments2ElbowLimit>();
    let s = p.demo.sliders.clone();
    assert_eq!((s[1].min, s[1].max), (-160.0, 0.0));
    assert_eq!(slider_at(&p.stage, &s[0]), (320.0, 20.0, 47.0));
    assert_eq!(slider_at(&p.stage, &s[1]), (340.0, 20.0, 0.0));
    // Dragging the handle to the bottom gives −160: the elbow folds one way only.
    drag(&mut p, "2 move 348 23\n2 down 348 23\n3 move 348 500\n4 up 348 500\n", 4);
    assert_eq!(p.stage.get(s[1].handle).unwrap().y(), 94.0);
    assert!(near(p.demo.p.elbow, -160.0, 1e-9));
    assert!(near(p.demo.arm.segs[1].rotation(), -160.0, 1e-9));
    // The unlimited TwoSegments2's slider1 is (−90, 90).
    let p = demo::<ch13::TwoSegments2>();
    assert_eq!((p.demo.sliders[1].min, p.demo.sliders[1].max), (-90.0, 90.0));
}

#[test]
fn walking1_first_frame() {
    // frame 1 uses cycle 0.05 (incremented first): angle 4.4981252°,
    // seg1.rotation 8.9962505°, elbow (299.6919900, 207.8426476), tip (398.4618476, 223.4796304).
    let mut p = demo::<ch13::Walking1>();
    assert_eq!(p.demo.arm.segs[0].position(), Point::new(200.0, 200.0));
    assert_eq!(p.demo.arm.segs[1].position(), Point::new(300.0, 200.0));
    p.advance_frame();
    assert_eq!(p.demo.cycle, 0.05);
    let [s0, s1] = p.demo.arm.segs;
    assert!(near(s0.rotation(), 4.4981252, 1e-7));
    assert!(near(s1.rotation(), 8.9962505, 1e-7));
    assert!(near_pt(s1.position(), 299.6919900, 207.8426476, 1e-7));
    assert!(near_pt(s1.pin(), 398.4618476, 223.4796304, 1e-7));
    assert!(shows(&p.stage, p.demo.arm.ids[1], &s1));
    // The angle swings between −90 and 90.
    let mut hi = 0.0f64;
    for _ in 0..200 {
        p.advance_frame();
        hi = hi.max(p.demo.arm.segs[0].rotation().abs());
    }
    assert!(hi <= 90.0 && hi > 89.99, "{hi}");
}

#[test]
fn walking2_first_frame() {
    // angle0 = 92.2490626°, angle1 = 47.2490626°, seg1.rotation = 139.4981252°.
    let mut p = demo::<ch13::Walking2>();
    p.advance_frame();
    let [s0, s1] = p.demo.arm.segs;
    assert!(near(s0.rotation(), 92.2490626, 1e-7));
    assert!(near(s1.rotation() - s0.rotation(), 47.2490626, 1e-7));
    assert!(near(s1.rotation(), 139.4981252, 1e-7));
    // The knee bends one way only: 0 to 90 degrees relative to the thigh (rotations read
    // back in (−180, 180], so the difference is taken mod 360).
    for _ in 0..300 {
        p.advance_frame();
        let [s0, s1] = p.demo.arm.segs;
        let knee = (s1.rotation() - s0.rotation() + 1.0).rem_euclid(360.0) - 1.0;
        assert!((-1e-9..=90.0 + 1e-9).contains(&knee), "{knee}");
        assert!((45.0 - 1e-9..=135.0 + 1e-9).contains(&s0.rotation()));
    }
}

#[test]
fn walking3_first_frame() {
    // angle1 = sin(0.05 − π/2)·45 + 45 = 0.0562383°.
    let mut p = demo::<ch13::Walking3>();
    p.advance_frame();
    let [s0, s1] = p.demo.arm.segs;
    assert!(near(s0.rotation(), 92.2490626, 1e-7));
    assert!(near(s1.rotation() - s0.rotation(), 0.0562383, 1e-7));
}

#[test]
fn walking4_legs_are_half_a_cycle_apart() {
    // Pitfall 3: walk() before `cycle += .05`, so frame 1 poses cycle 0. Leg 1: thigh 90,
    // knee sin(−π/2)·45 + 45 = 0; leg 2 at cycle π: thigh 90, knee 90 (calf at 180).
    let mut p = demo::<ch13::Walking4>();
    p.advance_frame();
    assert_eq!(p.demo.legs.cycle, 0.05);
    let [a, b] = p.demo.legs.legs;
    assert!(near(a.thigh.rotation(), 90.0, 1e-12) && near(a.calf.rotation(), 90.0, 1e-12));
    assert!(near(b.thigh.rotation(), 90.0, 1e-12) && near(b.calf.rotation(), 180.0, 1e-12));
    assert!(near_pt(a.foot(), 200.0, 300.0, 1e-9) && near_pt(b.foot(), 100.0, 200.0, 1e-9));
    assert_eq!((a.thigh.length, a.thigh.thickness, a.calf.thickness), (100.0, 30.0, 20.0));
    for (seg, &id) in [a.thigh, a.calf, b.thigh, b.calf].iter().zip(&p.demo.legs.ids) {
        assert!(shows(&p.stage, id, seg));
    }
    // The gallop: the second leg a quarter cycle on, thigh sin(π/2)·45 + 90 = 135,
    // knee sin(0)·45 + 45 = 45 (calf at 180).
    let mut g = variant::<ch13::Walking4Gallop>();
    g.advance_frame();
    let [a, b] = g.demo.legs.legs;
    assert!(near(a.thigh.rotation(), 90.0, 1e-12));
    assert!(near(b.thigh.rotation(), 135.0, 1e-12) && near(b.calf.rotation(), 180.0, 1e-12));
}

#[test]
fn walking5_first_frame_and_sliders() {
    // cycle 0, default sliders. Leg 1: thigh 90°, calf 90.0000143°, knee (200, 200),
    // foot (199.9999751, 300). Leg 2 (cycle + π): thigh 90°, calf 179.9999857°,
    // foot (100, 200.0000249).
    let mut p = demo::<ch13::Walking5>();
    p.advance_frame();
    let [a, b] = p.demo.legs.legs;
    assert!(near(a.thigh.rotation(), 90.0, 1e-12) && near(a.calf.rotation(), 90.0000143, 1e-7));
    assert!(near_pt(a.calf.position(), 200.0, 200.0, 1e-9));
    assert!(near_pt(a.foot(), 199.9999751, 300.0, 1e-7));
    assert!(near(b.thigh.rotation(), 90.0, 1e-12) && near(b.calf.rotation(), 179.9999857, 1e-7));
    assert!(near_pt(b.foot(), 100.0, 200.0000249, 1e-7));
    assert!(near(p.demo.legs.cycle, 0.12, 1e-15));
    // Table 13-1: five sliders at x = 10 … 90, y = 10, handles at 56.4, 47, 47, 47, 70.5.
    let expect = [(0.0, 0.3, 56.4), (0.0, 90.0, 47.0), (0.0, 180.0, 47.0), (0.0, 90.0, 47.0)];
    let sliders = &p.demo.sliders;
    assert_eq!(sliders.len(), 5);
    #[allow(clippy::approx_constant)] // the book's slider really is ±3.14
    let last = (-3.14, 3.14, 70.5);
    for (i, (s, (min, max, y))) in sliders.iter().zip(expect.into_iter().chain([last])).enumerate()
    {
        assert_eq!((s.min, s.max), (min, max));
        let (sx, sy, hy) = slider_at(&p.stage, s);
        assert_eq!((sx, sy), (10.0 + 20.0 * i as f64, 10.0));
        assert!(near(hy, y, 1e-9), "slider {i}: {hy}");
    }
}

#[test]
fn real_walk_stage_a_is_walking5_at_half_size() {
    // Half-size segments, hips still at (200, 100); nothing moves the body yet.
    let mut p = variant::<ch13::RealWalkStageA>();
    p.advance_frame();
    let [a, b] = p.demo.legs.legs;
    assert_eq!(
        (a.thigh.length, a.thigh.thickness, a.calf.length, a.calf.thickness),
        (50.0, 15.0, 50.0, 10.0)
    );
    assert!(near_pt(a.calf.position(), 200.0, 150.0, 1e-9));
    assert!(near_pt(a.foot(), 199.99998755, 200.0, 1e-7));
    assert!(near_pt(b.foot(), 150.0, 150.0000125, 1e-7));
    assert_eq!(p.demo.sliders.len(), 5, "no gravity slider yet");
    p.run_frames(300);
    for leg in p.demo.legs.legs {
        assert_eq!(leg.thigh.position(), Point::new(200.0, 100.0));
    }
}

#[test]
fn real_walk_sliders_sit_across_the_top() {
    // six sliders at x = 10, 30 … 110, y = 10; gravity (0, 1, 0.2) → handle 75.2.
    for p in [demo::<ch13::RealWalk>(), variant::<ch13::RealWalkStageB>()] {
        let s = &p.demo.sliders;
        assert_eq!(s.len(), 6);
        for (i, sl) in s.iter().enumerate() {
            let (x, y, _) = slider_at(&p.stage, sl);
            assert_eq!((x, y), (10.0 + 20.0 * i as f64, 10.0));
        }
        assert_eq!((s[5].min, s[5].max), (0.0, 1.0));
        assert!(near(slider_at(&p.stage, &s[5]).2, 75.2, 1e-9));
    }
}

#[test]
fn real_walk_stage_b_falls_through_the_floor() {
    // doVelocity only: vy grows by 0.2 a frame and the body falls 0.2·n(n+1)/2 in n frames.
    let mut p = variant::<ch13::RealWalkStageB>();
    for n in 1..=120u32 {
        p.advance_frame();
        let w = &p.demo.walker;
        assert!(near(w.vy, 0.2 * f64::from(n), 1e-9));
        assert_eq!(w.vx, 0.0);
        let fall = 0.2 * f64::from(n * (n + 1)) / 2.0;
        assert!(near(w.legs[0].thigh.y, 100.0 + fall, 1e-9), "frame {n}");
        assert_eq!(w.legs[0].thigh.x, 200.0);
    }
    // Frame 120: the hip at y = 1552, far below the 400 px floor.
    let calf = p.demo.walker.legs[0].calf;
    assert!(calf.bounds_in_parent().top() > 400.0);
    assert!(shows(&p.stage, p.demo.ids[1], &calf));
}

#[test]
fn real_walk_stage_c_lands_but_does_not_walk() {
    // checkFloor without the reaction: first contact on frame 45 (as RealWalk's), then the
    // lower calf's getBounds bottom sits exactly on the floor; vx stays 0, vy keeps growing.
    let mut p = variant::<ch13::RealWalkStageC>();
    let bottom = |p: &Run<ch13::RealWalk>| {
        let l = &p.demo.walker.legs;
        l[0].calf.bounds_in_parent().bottom().max(l[1].calf.bounds_in_parent().bottom())
    };
    p.run_frames(44);
    assert!(bottom(&p) < 400.0, "still falling");
    for n in 45..=300u32 {
        p.advance_frame();
        let w = &p.demo.walker;
        assert!(near(bottom(&p), 400.0, 1e-9), "frame {n}: {}", bottom(&p));
        assert_eq!((w.vx, w.legs[0].thigh.x), (0.0, 200.0));
        assert!(near(w.vy, 0.2 * f64::from(n), 1e-9));
    }
}

#[test]
fn real_walk_stage_d_walks_off_the_screen() {
    // The reaction without checkWalls: the same walk as RealWalk's, never wrapped.
    let (mut d, mut full) = (variant::<ch13::RealWalkStageD>(), demo::<ch13::RealWalk>());
    d.run_frames(50);
    let w = &d.demo.walker;
    // frame 50: vx = 5.9940, vy = −2.0018, seg0.x ≈ 212.2, seg0.y 297.79.
    assert!(near(w.vx, 5.9940, 1e-3) && near(w.vy, -2.0018, 1e-3), "{} {}", w.vx, w.vy);
    assert!(near(w.legs[0].thigh.x, 212.2, 0.1) && near(w.legs[0].thigh.y, 297.79, 0.01));
    full.run_frames(50);
    let mut last = d.demo.walker.legs[0].thigh.x;
    let mut wraps = 0;
    for _ in 50..400 {
        d.advance_frame();
        full.advance_frame();
        let (x, xf) = (d.demo.walker.legs[0].thigh.x, full.demo.walker.legs[0].thigh.x);
        assert!((x - last).abs() < 20.0, "no jumps: {last} -> {x}");
        last = x;
        // RealWalk's legs are the same, moved back by whole W + 200 = 750 px jumps.
        let k = ((x - xf) / 750.0).round();
        assert!(near(x - xf, 750.0 * k, 1e-6), "{x} vs {xf}");
        wraps = wraps.max(k as i32);
        let (a, b) = (d.demo.walker.legs[0], full.demo.walker.legs[0]);
        assert!(near(a.thigh.y, b.thigh.y, 1e-6) && near(a.calf.x - b.calf.x, 750.0 * k, 1e-6));
    }
    assert!(last > 650.0 + 750.0, "two screens off the right edge: {last}");
    assert!(wraps >= 2, "RealWalk wrapped {wraps} times");
    assert!(shows(&d.stage, d.demo.ids[0], &d.demo.walker.legs[0].thigh));
}

#[test]
fn real_walk_long_run_stays_on_its_feet() {
    // Flash getBounds rule, frames 60–400: seg0.y in [288.7, 306.2], mean vx ≈ 5.2.
    let mut p = demo::<ch13::RealWalk>();
    p.run_frames(59);
    let (mut sum, mut lo, mut hi) = (0.0, f64::INFINITY, f64::NEG_INFINITY);
    for _ in 60..=400 {
        p.advance_frame();
        let w = &p.demo.walker;
        let y = w.legs[0].thigh.y;
        (lo, hi, sum) = (lo.min(y), hi.max(y), sum + w.vx);
        let x = w.legs[0].thigh.x;
        assert!((-100.0..=650.0).contains(&x), "wrapped into [−100, 650]: {x}");
    }
    assert!(lo >= 288.7 && hi <= 306.2, "[{lo}, {hi}]");
    let mean = sum / 341.0;
    assert!(near(mean, 5.2, 0.15), "mean vx {mean}");
}

#[test]
fn panel_values_move_the_on_stage_handles() {
    // A value set from code (the sandbox's panel) moves the handle without a drag.
    let mut run = kinetica_demos::find("ch13-two-segments2").unwrap().create(1).unwrap();
    let at_top = |demo: &dyn kinetica_demos::RunningDemo| {
        let list = demo.render_list();
        list.items.iter().filter(|i| (i.matrix.tx, i.matrix.ty) == (340.0, 20.0)).count()
    };
    assert_eq!(at_top(run.as_ref()), 1, "only slider1's track is at (340, 20)");
    run.set_param("elbow", 90.0).unwrap();
    run.advance_frame();
    assert_eq!(at_top(run.as_ref()), 2, "elbow 90 puts slider1's handle at the top");
    // And the panel's value beyond the on-stage range still poses the arm.
    let mut p = demo::<ch13::TwoSegments2>();
    p.demo.p.elbow = -160.0;
    p.advance_frame();
    assert!(near(p.demo.arm.segs[1].rotation(), -160.0, 1e-12));
    assert_eq!(p.stage.get(p.demo.sliders[1].handle).unwrap().y(), 94.0, "clamped to min");
}
