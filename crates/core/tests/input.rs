//! Raw input → Flash's mouse and key events; dragging; timers; clock; RNG; scripts.
//! The book's numbers for chapters 2, 7 and 8 where it gives them.

use kinetica_core::display::{ObjectId, PixelSnap};
use kinetica_core::events::{EventType, Keyboard, MouseEvent};
use kinetica_core::geom::Rectangle;
use kinetica_core::stage::{InputScript, Stage, StageError};

type Trace = Vec<String>;

fn stage<S>() -> Stage<S> {
    let mut s = Stage::new(550.0, 400.0);
    s.set_pixel_snap(PixelSnap::Exact);
    s
}

fn ball<S>(s: &mut Stage<S>, parent: ObjectId, r: f64, x: f64, y: f64) -> ObjectId {
    let b = s.create_sprite();
    let o = s.get_mut(b).unwrap();
    o.graphics_mut().begin_fill(0xFF0000, 1.0);
    o.graphics_mut().draw_circle(0.0, 0.0, r);
    o.graphics_mut().end_fill();
    o.set_position(x, y);
    s.add_child(parent, b).unwrap();
    b
}

/// Adds a listener that traces `"<type> - <who>"`, the book's MouseEvents format.
fn trace_on(s: &mut Stage<Trace>, target: ObjectId, kind: EventType, who: &'static str) {
    s.add_event_listener(target, kind, move |t: &mut Trace, _s, e| {
        t.push(format!("{} - {who}", e.kind()));
        Ok(())
    });
}

#[test]
fn mouse_events_demo_ball_then_stage() {
    // MouseEvents: ball at (100,100), r = 40.
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 100.0, 100.0);
    for kind in [MouseEvent::MOUSE_DOWN, MouseEvent::MOUSE_UP, MouseEvent::MOUSE_MOVE] {
        trace_on(&mut s, b, kind, "ball");
        trace_on(&mut s, root, kind, "stage");
    }
    let mut t = Trace::new();
    s.pointer_down(130.0, 100.0);
    s.advance_frame(&mut t);
    assert_eq!(t, ["mouseDown - ball", "mouseDown - stage"]);
    t.clear();
    s.pointer_up(130.0, 130.0); // inside the box, 42.4 from the centre
    s.pointer_down(130.0, 130.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseUp - stage", "mouseDown - stage"]);
    t.clear();
    s.pointer_move(400.0, 300.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseMove - stage"]);
}

#[test]
fn t41_hits_follow_the_shape_not_the_box() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 50.0, 200.0, 200.0);
    trace_on(&mut s, b, MouseEvent::MOUSE_DOWN, "ball");
    trace_on(&mut s, root, MouseEvent::MOUSE_DOWN, "stage");
    let mut t = Trace::new();
    s.pointer_down(200.0, 240.0);
    s.pointer_down(245.0, 245.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseDown - ball", "mouseDown - stage", "mouseDown - stage"]);
}

#[test]
fn click_needs_down_and_up_on_the_same_object() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let a = ball(&mut s, root, 20.0, 100.0, 100.0);
    let b = ball(&mut s, root, 20.0, 300.0, 100.0);
    for (o, n) in [(a, "a"), (b, "b"), (root, "stage")] {
        trace_on(&mut s, o, MouseEvent::CLICK, n);
        trace_on(&mut s, o, MouseEvent::MOUSE_UP, n);
    }
    let mut t = Trace::new();
    s.pointer_down(100.0, 100.0);
    s.pointer_up(300.0, 100.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseUp - b", "mouseUp - stage"], "no click: down on a, up on b");
    t.clear();
    s.pointer_down(300.0, 100.0);
    s.pointer_up(305.0, 100.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseUp - b", "mouseUp - stage", "click - b", "click - stage"]);
    t.clear();
    s.pointer_down(500.0, 300.0);
    s.pointer_up(500.0, 300.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseUp - stage", "click - stage"], "the empty stage clicks too");
}

#[test]
fn double_click_only_when_enabled() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let a = ball(&mut s, root, 20.0, 100.0, 100.0);
    trace_on(&mut s, a, MouseEvent::CLICK, "a");
    trace_on(&mut s, a, MouseEvent::DOUBLE_CLICK, "a");
    let mut t = Trace::new();
    let twice = |s: &mut Stage<Trace>, t: &mut Trace| {
        for _ in 0..2 {
            s.pointer_down(100.0, 100.0);
            s.pointer_up(100.0, 100.0);
        }
        s.advance_frame(t);
    };
    twice(&mut s, &mut t);
    assert_eq!(t, ["click - a", "click - a"], "doubleClickEnabled is false by default");
    for _ in 0..30 {
        s.advance_frame(&mut t); // let the 500 ms window pass
    }
    t.clear();
    s.get_mut(a).unwrap().set_double_click_enabled(true);
    twice(&mut s, &mut t);
    assert_eq!(t, ["click - a", "doubleClick - a"]);
    // Clicks further apart than 500 virtual ms stay single.
    t.clear();
    s.pointer_down(100.0, 100.0);
    s.pointer_up(100.0, 100.0);
    for _ in 0..20 {
        s.advance_frame(&mut t);
    }
    s.pointer_down(100.0, 100.0);
    s.pointer_up(100.0, 100.0);
    s.advance_frame(&mut t);
    assert_eq!(t, ["click - a", "click - a"]);
}

#[test]
fn roll_versus_mouse_over_and_out() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let p = s.create_sprite();
    s.add_child(root, p).unwrap();
    let c1 = ball(&mut s, p, 20.0, 100.0, 100.0);
    let c2 = ball(&mut s, p, 20.0, 200.0, 100.0);
    for kind in [EventType::MouseOver, EventType::MouseOut, EventType::RollOver, EventType::RollOut]
    {
        s.add_event_listener(p, kind, move |t: &mut Trace, _s, e| {
            let who = match e.target_object() {
                Some(o) if o == c1 => "c1",
                Some(o) if o == c2 => "c2",
                Some(o) if o == p => "p",
                _ => "?",
            };
            t.push(format!("{}({who})", e.kind()));
            Ok(())
        });
    }
    let mut t = Trace::new();
    s.pointer_move(100.0, 100.0); // empty → c1
    s.process_input(&mut t);
    assert_eq!(t, ["rollOver(p)", "mouseOver(c1)"]);
    t.clear();
    s.pointer_move(200.0, 100.0); // c1 → c2: child to child
    s.process_input(&mut t);
    assert_eq!(t, ["mouseOut(c1)", "mouseOver(c2)"], "no roll events between children");
    t.clear();
    s.pointer_move(200.0, 300.0); // c2 → empty
    s.process_input(&mut t);
    assert_eq!(t, ["mouseOut(c2)", "rollOut(p)"]);
}

#[test]
fn over_and_out_carry_the_related_object() {
    let mut s: Stage<Vec<Option<ObjectId>>> = stage();
    let root = s.root();
    let a = ball(&mut s, root, 20.0, 100.0, 100.0);
    let b = ball(&mut s, root, 20.0, 140.0, 100.0);
    s.add_event_listener(a, EventType::MouseOut, |v: &mut Vec<Option<ObjectId>>, _s, e| {
        v.push(e.mouse_data().and_then(|m| m.related_object));
        Ok(())
    });
    let mut v = Vec::new();
    s.pointer_move(100.0, 100.0);
    s.pointer_move(140.0, 100.0);
    s.process_input(&mut v);
    assert_eq!(v, [Some(b)]);
}

/// (delta, local_x, stage_x, stage_y, shift) per wheel event.
type WheelLog = Vec<(i32, f64, f64, f64, bool)>;

#[test]
fn wheel_and_mouse_event_fields() {
    let mut s: Stage<WheelLog> = stage();
    let root = s.root();
    let a = ball(&mut s, root, 30.0, 100.0, 100.0);
    s.add_event_listener(root, EventType::MouseWheel, |v: &mut WheelLog, _s, e| {
        let m = e.mouse_data().expect("mouse data");
        v.push((m.delta, m.local_x, m.stage_x, m.stage_y, m.shift_key));
        Ok(())
    });
    let mut v = Vec::new();
    s.key_down(Keyboard::SHIFT, 0);
    s.wheel(110.0, 95.0, -3);
    s.process_input(&mut v);
    assert_eq!(v, [(-3, 10.0, 110.0, 95.0, true)]);
    let _ = a;
}

#[test]
fn t33_key_codes_move_the_ball() {
    struct KeyCodes {
        ball: Option<ObjectId>,
    }
    let mut s: Stage<KeyCodes> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 275.0, 200.0);
    s.add_event_listener(root, EventType::KeyDown, |st: &mut KeyCodes, stage, e| {
        let Some(ball) = st.ball else { return Ok(()) };
        let o = stage.get_mut(ball)?;
        match e.key_data().map(|k| k.key_code) {
            Some(Keyboard::UP) => o.set_y(o.y() - 10.0),
            Some(Keyboard::DOWN) => o.set_y(o.y() + 10.0),
            Some(Keyboard::LEFT) => o.set_x(o.x() - 10.0),
            Some(Keyboard::RIGHT) => o.set_x(o.x() + 10.0),
            _ => {}
        }
        Ok(())
    });
    let mut st = KeyCodes { ball: Some(b) };
    s.key_down(Keyboard::UP, 0);
    s.advance_frame(&mut st);
    assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (275.0, 190.0));
    s.key_down(Keyboard::LEFT, 0);
    s.key_down(Keyboard::A, 97);
    s.advance_frame(&mut st);
    assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (265.0, 190.0));
}

#[test]
fn t34_shift_then_a_and_auto_repeat() {
    let mut s: Stage<Vec<(u32, u32, bool, bool)>> = stage();
    let root = s.root();
    s.add_event_listener(root, EventType::KeyDown, |v: &mut Vec<(u32, u32, bool, bool)>, _s, e| {
        let k = e.key_data().expect("key data");
        v.push((k.key_code, k.char_code, k.shift_key, k.repeat));
        Ok(())
    });
    let mut v = Vec::new();
    s.key_down(Keyboard::SHIFT, 0);
    s.key_down(65, 65);
    s.key_down(65, 65); // held: the OS repeats
    s.key_up(65, 65);
    s.key_up(Keyboard::SHIFT, 0);
    s.key_down(65, 97);
    s.process_input(&mut v);
    assert_eq!(
        v,
        [(16, 0, true, false), (65, 65, true, false), (65, 65, true, true), (65, 97, false, false)]
    );
}

#[test]
fn keys_go_to_the_focus_and_bubble_to_the_stage() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let a = ball(&mut s, root, 10.0, 50.0, 50.0);
    trace_on(&mut s, a, EventType::KeyUp, "a");
    trace_on(&mut s, root, EventType::KeyUp, "stage");
    let mut t = Trace::new();
    s.key_up(32, 32);
    s.process_input(&mut t);
    assert_eq!(t, ["keyUp - stage"]);
    s.set_focus(Some(a)).unwrap();
    t.clear();
    s.key_up(32, 32);
    s.process_input(&mut t);
    assert_eq!(t, ["keyUp - a", "keyUp - stage"]);
    s.dispose(a).unwrap();
    assert_eq!(s.focus(), None);
    let gone = s.create_sprite();
    s.dispose(gone).unwrap();
    assert!(s.set_focus(Some(gone)).is_err());
}

#[test]
fn drag_keeps_the_offset_or_locks_the_centre() {
    // Drag.
    // The program state here is just the lockCenter flag.
    let mut s: Stage<bool> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 100.0, 100.0);
    s.add_event_listener(b, EventType::MouseDown, |lock: &mut bool, st, e| {
        st.start_drag(e.target_object().expect("a sprite"), *lock, None)?;
        Ok(())
    });
    s.add_event_listener(root, EventType::MouseUp, |_: &mut bool, st, _e| {
        st.stop_drag();
        Ok(())
    });
    let mut lock = false;
    let pos = |s: &Stage<bool>| (s.get(b).unwrap().x(), s.get(b).unwrap().y());
    s.pointer_down(120.0, 100.0);
    s.pointer_move(220.0, 150.0);
    s.advance_frame(&mut lock);
    assert_eq!(pos(&s), (200.0, 150.0));
    s.pointer_up(220.0, 150.0);
    s.pointer_move(300.0, 300.0);
    s.advance_frame(&mut lock);
    assert_eq!(pos(&s), (200.0, 150.0), "stopped");
    // startDrag(true)
    s.get_mut(b).unwrap().set_position(100.0, 100.0);
    lock = true;
    s.pointer_down(120.0, 100.0);
    s.process_input(&mut lock);
    assert_eq!(pos(&s), (120.0, 100.0));
    s.pointer_move(220.0, 150.0);
    s.process_input(&mut lock);
    assert_eq!(pos(&s), (220.0, 150.0));
}

#[test]
fn drag_with_bounds_clamps_the_registration_point() {
    let mut s: Stage<()> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 10.0, 200.0, 200.0);
    s.pointer_move(200.0, 200.0);
    s.process_input(&mut ());
    s.start_drag(b, true, Some(Rectangle::new(100.0, 100.0, 300.0, 300.0))).unwrap();
    let mut at = |x, y| {
        s.pointer_move(x, y);
        s.process_input(&mut ());
        (s.get(b).unwrap().x(), s.get(b).unwrap().y())
    };
    assert_eq!(at(0.0, 0.0), (100.0, 100.0));
    assert_eq!(at(500.0, 250.0), (400.0, 250.0));
    assert_eq!(at(250.0, 600.0), (250.0, 400.0));
    // A second start_drag ends the first; NaN bounds are ignored.
    let other = ball(&mut s, root, 10.0, 50.0, 50.0);
    s.start_drag(other, true, Some(Rectangle::new(f64::NAN, 0.0, 1.0, 1.0))).unwrap();
    assert_eq!(s.dragged(), Some(other));
    assert_eq!((s.get(other).unwrap().x(), s.get(other).unwrap().y()), (250.0, 600.0));
}

#[test]
fn drag_in_a_moved_parent_uses_parent_coordinates() {
    let mut s: Stage<()> = stage();
    let root = s.root();
    let p = s.create_sprite();
    s.add_child(root, p).unwrap();
    s.get_mut(p).unwrap().set_position(100.0, 50.0);
    let b = ball(&mut s, p, 10.0, 0.0, 0.0);
    s.start_drag(b, true, None).unwrap();
    s.pointer_move(150.0, 80.0);
    s.process_input(&mut ());
    assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (50.0, 30.0));
}

#[test]
fn the_drag_wins_over_motion_code_each_frame() {
    // the drag is applied at the start of each frame, before ENTER_FRAME, so
    // DragAndMove1's motion shifts the ball off the cursor by one step per frame ("slipping").
    let mut s: Stage<()> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 10.0, 100.0, 100.0);
    s.add_event_listener(b, EventType::EnterFrame, move |_: &mut (), st, _e| {
        let o = st.get_mut(b)?;
        o.set_x(o.x() + 5.0);
        Ok(())
    });
    s.pointer_move(100.0, 100.0);
    s.process_input(&mut ());
    s.start_drag(b, false, None).unwrap();
    for _ in 0..3 {
        s.advance_frame(&mut ());
        assert_eq!(s.get(b).unwrap().x(), 105.0);
    }
}

#[test]
fn drop_target_is_what_lies_beneath() {
    let mut s: Stage<()> = stage();
    let root = s.root();
    let target = ball(&mut s, root, 50.0, 300.0, 200.0);
    let b = ball(&mut s, root, 10.0, 100.0, 100.0);
    s.pointer_move(100.0, 100.0);
    s.process_input(&mut ());
    s.start_drag(b, true, None).unwrap();
    assert_eq!(s.drop_target(b), None);
    s.pointer_move(300.0, 210.0);
    s.process_input(&mut ());
    assert_eq!(s.drop_target(b), Some(target));
    s.stop_drag();
    assert_eq!(s.drop_target(b), Some(target));
    assert_eq!(s.drop_target(target), None);
}

#[test]
fn mouse_move_drag_listens_on_the_stage_only_while_pressed() {
    // MouseMoveDrag: the centre snaps to the pointer; after MOUSE_UP more moves
    // do nothing; the stage listeners exist only between down and up.
    struct Mmd {
        ball: ObjectId,
        on_move: Option<kinetica_core::stage::ListenerId>,
        on_up: Option<kinetica_core::stage::ListenerId>,
    }
    let mut s: Stage<Mmd> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 100.0, 100.0);
    let on_move = s.listener(|st: &mut Mmd, stage, _e| {
        let root = stage.root();
        let (mx, my) = (stage.mouse_x(root)?, stage.mouse_y(root)?);
        stage.get_mut(st.ball)?.set_position(mx, my);
        Ok(())
    });
    let on_up = s.listener(|st: &mut Mmd, stage, _e| {
        let root = stage.root();
        if let Some(m) = st.on_move {
            stage.remove_event_listener(root, EventType::MouseMove, m, false);
        }
        if let Some(u) = st.on_up {
            stage.remove_event_listener(root, EventType::MouseUp, u, false);
        }
        Ok(())
    });
    s.add_event_listener(b, EventType::MouseDown, |st: &mut Mmd, stage, _e| {
        let root = stage.root();
        stage.add_listener(root, EventType::MouseMove, st.on_move.expect("set"))?;
        stage.add_listener(root, EventType::MouseUp, st.on_up.expect("set"))?;
        Ok(())
    });
    let mut st = Mmd { ball: b, on_move: Some(on_move), on_up: Some(on_up) };
    assert!(!s.has_event_listener(root, EventType::MouseMove));
    s.pointer_down(120.0, 100.0);
    s.process_input(&mut st);
    assert!(s.has_event_listener(root, EventType::MouseMove));
    s.pointer_move(300.0, 300.0);
    s.process_input(&mut st);
    assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (300.0, 300.0));
    s.pointer_up(300.0, 300.0);
    s.pointer_move(10.0, 10.0);
    s.process_input(&mut st);
    assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (300.0, 300.0));
    assert!(!s.has_event_listener(root, EventType::MouseMove));
    assert!(!s.has_event_listener(root, EventType::MouseUp));
}

#[test]
fn multi_spring_release_reaches_the_document_by_bubbling() {
    // MultiSpring registers onRelease on the document sprite, not on the
    // stage; it fires only because the MOUSE_UP over the dragged handle bubbles up.
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let doc = s.create_sprite();
    s.add_child(root, doc).unwrap();
    let handles: Vec<ObjectId> = [(100.0, 100.0), (300.0, 100.0), (200.0, 300.0)]
        .iter()
        .map(|&(x, y)| ball(&mut s, doc, 10.0, x, y))
        .collect();
    let on_press = s.listener(|t: &mut Trace, st, e| {
        t.push("press".into());
        st.start_drag(e.target_object().expect("a handle"), false, None)?;
        Ok(())
    });
    for &h in &handles {
        s.add_listener(h, EventType::MouseDown, on_press).unwrap();
    }
    s.add_event_listener(doc, EventType::MouseUp, |t: &mut Trace, st, _e| {
        t.push("release".into());
        st.stop_drag();
        Ok(())
    });
    let mut t = Trace::new();
    s.pointer_down(300.0, 100.0);
    s.pointer_move(350.0, 150.0);
    s.pointer_up(350.0, 150.0);
    s.pointer_move(10.0, 10.0);
    s.advance_frame(&mut t);
    assert_eq!(t, ["press", "release"]);
    assert_eq!(s.dragged(), None);
    assert_eq!((s.get(handles[1]).unwrap().x(), s.get(handles[1]).unwrap().y()), (350.0, 150.0));
    // If the handle cannot follow (a bounded drag), a release over empty stage targets the
    // stage: the MOUSE_UP never reaches the document and the drag goes on — why the book
    // listens on the stage instead.
    t.clear();
    s.pointer_down(200.0, 300.0);
    s.process_input(&mut t);
    s.start_drag(handles[2], false, Some(Rectangle::new(200.0, 300.0, 0.0, 0.0))).unwrap();
    s.pointer_move(500.0, 50.0);
    s.pointer_up(500.0, 50.0);
    s.process_input(&mut t);
    assert_eq!(t, ["press"]);
    assert_eq!(s.dragged(), Some(handles[2]));
}

/// Throwing (chapter 7) as the book writes it: swap ENTER_FRAME handlers on press and
/// release, track the velocity while dragging.
#[derive(Default)]
struct Throwing {
    ball: Option<ObjectId>,
    old_x: f64,
    old_y: f64,
    vx: f64,
    vy: f64,
    track: Option<kinetica_core::stage::ListenerId>,
    motion: Option<kinetica_core::stage::ListenerId>,
    release: Option<kinetica_core::stage::ListenerId>,
}

fn throwing_stage() -> (Stage<Throwing>, Throwing) {
    let mut s: Stage<Throwing> = Stage::new(2000.0, 2000.0);
    s.set_pixel_snap(PixelSnap::Exact);
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 150.0, 200.0);
    let mut st = Throwing { ball: Some(b), ..Default::default() };
    st.motion = Some(s.listener(|st: &mut Throwing, stage, _e| {
        st.vy += 0.5;
        let o = stage.get_mut(st.ball.expect("ball"))?;
        o.set_position(o.x() + st.vx, o.y() + st.vy);
        Ok(())
    }));
    st.track = Some(s.listener(|st: &mut Throwing, stage, _e| {
        let o = stage.get(st.ball.expect("ball"))?;
        st.vx = o.x() - st.old_x;
        st.vy = o.y() - st.old_y;
        st.old_x = o.x();
        st.old_y = o.y();
        Ok(())
    }));
    st.release = Some(s.listener(|st: &mut Throwing, stage, _e| {
        let root = stage.root();
        stage.stop_drag();
        stage.remove_event_listener(root, EventType::MouseUp, st.release.expect("set"), false);
        stage.remove_event_listener(root, EventType::EnterFrame, st.track.expect("set"), false);
        stage.add_listener(root, EventType::EnterFrame, st.motion.expect("set"))?;
        Ok(())
    }));
    s.add_event_listener(b, EventType::MouseDown, |st: &mut Throwing, stage, _e| {
        let root = stage.root();
        let ball = st.ball.expect("ball");
        let o = stage.get(ball)?;
        st.old_x = o.x();
        st.old_y = o.y();
        stage.start_drag(ball, false, None)?;
        stage.remove_event_listener(root, EventType::EnterFrame, st.motion.expect("set"), false);
        stage.add_listener(root, EventType::EnterFrame, st.track.expect("set"))?;
        stage.add_listener(root, EventType::MouseUp, st.release.expect("set"))?;
        Ok(())
    });
    let motion = st.motion.expect("set");
    s.add_listener(root, EventType::EnterFrame, motion).unwrap();
    (s, st)
}

#[test]
fn throwing_velocity_from_an_input_script() {
    let (mut s, mut st) = throwing_stage();
    let b = st.ball.expect("ball");
    // The ball falls for a frame, then is caught where it is and thrown.
    s.advance_frame(&mut st);
    let y0 = s.get(b).unwrap().y();
    assert_eq!(y0, 200.5);
    let script = InputScript::parse(&format!(
        "# catch, move right by 20 in one frame, let go\n\
         2 move 150 {y0}\n2 down 150 {y0}\n\
         3 move 170 {y0}\n\
         4 up 170 {y0}\n"
    ))
    .unwrap();
    s.run_script(&mut st, &script, 3);
    assert_eq!(s.get(b).unwrap().x(), 170.0);
    assert_eq!(st.vx, 20.0, "frame k at 150, frame k+1 at 170");
    let tracked_vy = st.vy;
    s.run_script(&mut st, &script, 4);
    assert_eq!(s.get(b).unwrap().x(), 190.0);
    assert_eq!(st.vy, tracked_vy + 0.5);
}

#[test]
fn throwing_press_and_release_in_one_frame_keeps_the_old_velocity() {
    // consequence: trackVelocity never runs.
    let (mut s, mut st) = throwing_stage();
    st.vx = 3.0;
    let b = st.ball.expect("ball");
    s.pointer_down(150.0, 200.0);
    s.pointer_up(150.0, 200.0);
    s.advance_frame(&mut st);
    assert_eq!(st.vx, 3.0);
    assert_eq!(s.get(b).unwrap().x(), 153.0);
}

#[test]
fn replaying_a_script_is_deterministic() {
    let script = InputScript::parse(
        "1 move 150 200\n1 down 150 200\n2 move 190 180\n3 move 260 150\n4 up 260 150\n",
    )
    .unwrap();
    let run = || {
        let (mut s, mut st) = throwing_stage();
        s.run_script(&mut st, &script, 40);
        let b = st.ball.expect("ball");
        (s.get(b).unwrap().x(), s.get(b).unwrap().y(), st.vx, st.vy)
    };
    let first = run();
    assert_eq!(first, run());
    assert_eq!(first.2, 70.0);
}

#[test]
fn timer_1000_5_ticks_five_times_then_completes() {
    let mut s: Stage<Vec<(u64, &'static str)>> = stage();
    let t = s.create_timer(1000.0, 5).unwrap();
    s.add_event_listener(t, EventType::Timer, |v: &mut Vec<(u64, &'static str)>, st, _e| {
        v.push((st.get_timer(), "timer"));
        Ok(())
    });
    s.add_event_listener(
        t,
        EventType::TimerComplete,
        |v: &mut Vec<(u64, &'static str)>, st, _e| {
            v.push((st.get_timer(), "complete"));
            Ok(())
        },
    );
    s.start_timer(t).unwrap();
    let mut v = Vec::new();
    for _ in 0..300 {
        s.advance_frame(&mut v);
    }
    assert_eq!(
        v,
        [
            (1000, "timer"),
            (2000, "timer"),
            (3000, "timer"),
            (4000, "timer"),
            (5000, "timer"),
            (5000, "complete")
        ]
    );
    let tm = s.timer(t).unwrap();
    assert_eq!((tm.current_count(), tm.running()), (5, false));
}

#[test]
fn timer_rates_caps_costs_and_controls() {
    let count = |s: &mut Stage<u32>, delay: f64, frames: u32| -> u32 {
        let t = s.create_timer(delay, 0).unwrap();
        s.add_event_listener(t, EventType::Timer, |n: &mut u32, _s, _e| {
            *n += 1;
            Ok(())
        });
        s.start_timer(t).unwrap();
        let mut n = 0;
        for _ in 0..frames {
            s.advance_frame(&mut n);
        }
        s.dispose_timer(t).unwrap();
        n
    };
    // Timer(30) ≈ 33 ticks per second; Timer(20) ≈ 50 (30 fps, 1 s of virtual time).
    assert_eq!(count(&mut stage(), 30.0, 30), 33);
    assert_eq!(count(&mut stage(), 20.0, 30), 50);
    // At 1 fps, Timer(20) gets at most 10 ticks per frame.
    let mut slow: Stage<u32> = stage();
    slow.set_frame_rate(1.0).unwrap();
    assert_eq!(count(&mut slow, 20.0, 3), 30);
    // A 30 ms handler on a 20 ms timer gives a 50 ms period: 20 ticks per second.
    let mut s: Stage<u32> = stage();
    let t = s.create_timer(20.0, 0).unwrap();
    s.set_timer_handler_cost(t, 30.0).unwrap();
    s.add_event_listener(t, EventType::Timer, |n: &mut u32, _s, _e| {
        *n += 1;
        Ok(())
    });
    s.start_timer(t).unwrap();
    let mut n = 0;
    for _ in 0..30 {
        s.advance_frame(&mut n);
    }
    assert_eq!(n, 20);
    // stop then start resumes; reset clears the count.
    s.stop_timer(t).unwrap();
    for _ in 0..30 {
        s.advance_frame(&mut n);
    }
    assert_eq!(n, 20);
    s.start_timer(t).unwrap();
    for _ in 0..30 {
        s.advance_frame(&mut n);
    }
    assert_eq!(n, 40);
    assert_eq!(s.timer(t).unwrap().current_count(), 40);
    s.reset_timer(t).unwrap();
    assert_eq!((s.timer(t).unwrap().current_count(), s.timer(t).unwrap().running()), (0, false));
    // Errors.
    assert_eq!(s.create_timer(-1.0, 0), Err(StageError::BadDelay));
    assert_eq!(s.create_timer(f64::INFINITY, 0), Err(StageError::BadDelay));
    s.dispose_timer(t).unwrap();
    assert_eq!(s.start_timer(t), Err(StageError::StaleTimer));
    assert!(s.timer(t).is_err());
}

#[test]
fn timer2_at_one_fps_jumps_once_per_frame() {
    // the rendered x advances by k·5 px per frame, k = ticks in that frame.
    let mut s: Stage<()> = stage();
    s.set_frame_rate(1.0).unwrap();
    let root = s.root();
    let b = ball(&mut s, root, 20.0, 0.0, 200.0);
    let t = s.create_timer(20.0, 0).unwrap();
    s.add_event_listener(t, EventType::Timer, move |_: &mut (), st, _e| {
        let o = st.get_mut(b)?;
        o.set_x(o.x() + 5.0);
        Ok(())
    });
    s.start_timer(t).unwrap();
    let mut xs = Vec::new();
    for _ in 0..3 {
        s.advance_frame(&mut ());
        xs.push(s.get(b).unwrap().x());
    }
    assert_eq!(xs, [50.0, 100.0, 150.0]);
}

#[test]
fn virtual_clock_follows_the_frame_rate() {
    let mut s: Stage<()> = stage();
    assert_eq!(s.get_timer(), 0);
    for _ in 0..30 {
        s.advance_frame(&mut ());
    }
    assert_eq!(s.get_timer(), 1000);
    s.set_frame_rate(10.0).unwrap();
    for _ in 0..10 {
        s.advance_frame(&mut ());
    }
    assert_eq!(s.get_timer(), 2000);
    assert_eq!(s.frame(), 40);
    assert_eq!(s.set_frame_rate(0.0), Err(StageError::BadSetting));
    assert_eq!(s.set_frame_rate(f64::NAN), Err(StageError::BadSetting));
}

#[test]
fn skipped_time_moves_the_clock_and_timers_as_dropped_frames_do_in_flash() {
    let mut s: Stage<Vec<u64>> = stage();
    let t = s.create_timer(1000.0, 0).unwrap();
    s.add_event_listener(t, EventType::Timer, |v: &mut Vec<u64>, st, _e| {
        v.push(st.frame());
        Ok(())
    });
    s.start_timer(t).unwrap();
    let mut v = Vec::new();
    s.advance_frame(&mut v);
    // A host that fell 2 s behind runs one frame, having skipped the time of the others.
    s.skip_time(2000.0);
    assert_eq!(s.get_timer(), 2033);
    s.advance_frame(&mut v);
    assert_eq!((s.frame(), s.get_timer()), (2, 2066));
    assert!(!v.is_empty() && v.iter().all(|&f| f == 2), "the late timer fired on frame 2: {v:?}");
    for bad in [-5.0, f64::NAN, f64::INFINITY] {
        s.skip_time(bad);
    }
    assert_eq!(s.get_timer(), 2066, "bad spans are ignored");
}

#[test]
fn time_based_motion_is_frame_rate_independent() {
    // v = 300 px/s with integer-ms getTimer covers 300 px per second at any fps.
    for fps in [7.0, 10.0, 30.0, 60.0] {
        let mut s: Stage<(f64, u64)> = stage();
        s.set_frame_rate(fps).unwrap();
        let root = s.root();
        s.add_event_listener(root, EventType::EnterFrame, |st: &mut (f64, u64), stage, _e| {
            let now = stage.get_timer();
            st.0 += 300.0 * (now - st.1) as f64 / 1000.0;
            st.1 = now;
            Ok(())
        });
        let mut st: (f64, u64) = (0.0, 0);
        while s.get_timer() < 1000 {
            s.advance_frame(&mut st);
        }
        assert!((st.0 - 300.0 * s.get_timer() as f64 / 1000.0).abs() < 1e-9, "{fps}");
    }
}

#[test]
fn seeded_random_is_reproducible() {
    let mut a: Stage<()> = stage();
    let mut b: Stage<()> = stage();
    a.set_seed(42);
    b.set_seed(42);
    let xs: Vec<f64> = (0..100).map(|_| a.random()).collect();
    let ys: Vec<f64> = (0..100).map(|_| b.random()).collect();
    assert_eq!(xs, ys);
    assert!(xs.iter().all(|v| (0.0..1.0).contains(v)));
    b.set_seed(43);
    assert_ne!(b.random(), xs[0]);
}

#[test]
fn resize_event_and_settings() {
    let mut s: Stage<u32> = stage();
    let root = s.root();
    s.add_event_listener(root, EventType::Resize, |n: &mut u32, st, _e| {
        assert_eq!(st.stage_width(), 800.0);
        *n += 1;
        Ok(())
    });
    let mut n = 0;
    s.set_stage_size(800.0, 600.0).unwrap();
    s.set_stage_size(800.0, 600.0).unwrap();
    s.advance_frame(&mut n);
    assert_eq!(n, 1);
    assert_eq!((s.stage_width(), s.stage_height()), (800.0, 600.0));
    assert_eq!(s.set_stage_size(-1.0, 5.0), Err(StageError::BadSetting));
    s.set_background_color(0xFF00_0000);
    assert_eq!(s.background_color(), 0);
    s.set_quality(kinetica_core::stage::StageQuality::Low);
    assert_eq!(s.quality(), kinetica_core::stage::StageQuality::Low);
    assert!(s.listener_errors().is_empty());
}

#[test]
fn non_finite_pointer_input_is_dropped() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    trace_on(&mut s, root, MouseEvent::MOUSE_MOVE, "stage");
    let mut t = Trace::new();
    s.pointer_move(f64::NAN, 3.0);
    s.pointer_move(1.0, f64::INFINITY);
    s.process_input(&mut t);
    assert!(t.is_empty());
    assert_eq!(s.mouse_position(), kinetica_core::geom::Point::ZERO);
}

#[test]
fn over_fires_when_an_object_moves_under_a_still_pointer() {
    let mut s: Stage<Trace> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 20.0, 50.0, 50.0);
    trace_on(&mut s, b, EventType::MouseOver, "ball");
    trace_on(&mut s, b, EventType::RollOut, "ball");
    let mut t = Trace::new();
    s.pointer_move(200.0, 200.0);
    s.advance_frame(&mut t);
    assert!(t.is_empty());
    s.get_mut(b).unwrap().set_position(200.0, 200.0);
    s.advance_frame(&mut t);
    assert_eq!(t, ["mouseOver - ball"]);
    s.get_mut(b).unwrap().set_visible(false);
    s.advance_frame(&mut t);
    assert_eq!(t, ["mouseOver - ball", "rollOut - ball"]);
}

#[test]
fn only_interactive_objects_take_focus() {
    let mut s: Stage<()> = stage();
    let shape = s.create_shape();
    assert_eq!(s.set_focus(Some(shape)), Err(StageError::NotInteractive));
    let sprite = s.create_sprite();
    s.set_focus(Some(sprite)).unwrap();
    assert_eq!(s.focus(), Some(sprite));
    s.set_focus(None).unwrap();
    assert_eq!(s.focus(), None);
}

#[test]
fn rotational_velocity_reads_back_normalised() {
    // RotationalVelocity: rotation = 5n; frame 36 → 180, frame 37 → −175.
    let mut s: Stage<Vec<f64>> = stage();
    let root = s.root();
    let arrow = ball(&mut s, root, 10.0, 275.0, 200.0);
    s.add_event_listener(arrow, EventType::EnterFrame, move |v: &mut Vec<f64>, st, _e| {
        let o = st.get_mut(arrow)?;
        o.set_rotation(o.rotation() + 5.0);
        v.push(o.rotation());
        Ok(())
    });
    let mut v = Vec::new();
    for _ in 0..37 {
        s.advance_frame(&mut v);
    }
    assert_eq!((v[35], v[36]), (180.0, -175.0));
}

#[test]
fn drag_and_move_2_resets_velocity_on_press() {
    // DragAndMove2: MOUSE_DOWN zeroes the velocity and unregisters the motion;
    // after MOUSE_UP the first frame gives vy = 0.5, vx = 0.
    struct Dm {
        ball: ObjectId,
        vx: f64,
        vy: f64,
        motion: Option<kinetica_core::stage::ListenerId>,
    }
    let mut s: Stage<Dm> = stage();
    let root = s.root();
    let b = ball(&mut s, root, 40.0, 100.0, 100.0);
    let motion = s.listener(|d: &mut Dm, st, _e| {
        d.vy += 0.5;
        let o = st.get_mut(d.ball)?;
        o.set_position(o.x() + d.vx, o.y() + d.vy);
        Ok(())
    });
    s.add_listener(root, EventType::EnterFrame, motion).unwrap();
    s.add_event_listener(b, EventType::MouseDown, |d: &mut Dm, st, _e| {
        d.vx = 0.0;
        d.vy = 0.0;
        st.start_drag(d.ball, false, None)?;
        let root = st.root();
        st.remove_event_listener(root, EventType::EnterFrame, d.motion.expect("set"), false);
        Ok(())
    });
    s.add_event_listener(root, EventType::MouseUp, |d: &mut Dm, st, _e| {
        st.stop_drag();
        let root = st.root();
        st.add_listener(root, EventType::EnterFrame, d.motion.expect("set"))?;
        Ok(())
    });
    let mut d = Dm { ball: b, vx: 3.0, vy: 0.0, motion: Some(motion) };
    s.advance_frame(&mut d);
    let (x, y) = (s.get(b).unwrap().x(), s.get(b).unwrap().y());
    s.pointer_down(x, y);
    for _ in 0..3 {
        s.advance_frame(&mut d);
        assert_eq!((s.get(b).unwrap().x(), s.get(b).unwrap().y()), (x, y), "still while held");
    }
    s.pointer_up(x, y);
    s.advance_frame(&mut d);
    assert_eq!((d.vx, d.vy), (0.0, 0.5));
}

/// A chain of `depth` sprites under the root with a ball at the bottom, its ancestors all
/// under the pointer; returns the ball.
fn deep_chain<S>(s: &mut Stage<S>, depth: usize) -> ObjectId {
    let mut parent = s.root();
    for _ in 0..depth {
        let c = s.create_sprite();
        s.add_child(parent, c).unwrap();
        parent = c;
    }
    ball(s, parent, 20.0, 100.0, 100.0)
}

#[test]
fn a_pointer_move_into_a_deep_tree_is_linear_in_its_depth() {
    // 100,000 levels: quadratic roll bookkeeping made this one move take far over 300 s.
    let mut s: Stage<Trace> = stage();
    let leaf = deep_chain(&mut s, 100_000);
    s.pointer_move(100.0, 100.0);
    s.process_input(&mut Vec::new());
    let mut t = Vec::new();
    trace_on(&mut s, leaf, EventType::MouseOut, "leaf");
    s.pointer_move(300.0, 300.0);
    s.process_input(&mut t);
    assert_eq!(t, ["mouseOut - leaf"]);
}

#[test]
fn roll_events_still_reach_the_ancestors_entered_and_left() {
    let mut s: Stage<Trace> = stage();
    let leaf = deep_chain(&mut s, 3);
    let top = s.get(leaf).unwrap().parent().unwrap();
    trace_on(&mut s, top, EventType::RollOver, "parent");
    trace_on(&mut s, top, EventType::RollOut, "parent");
    trace_on(&mut s, leaf, EventType::RollOver, "leaf");
    let mut t = Vec::new();
    s.pointer_move(100.0, 100.0);
    s.process_input(&mut t);
    s.pointer_move(300.0, 300.0);
    s.process_input(&mut t);
    assert_eq!(t, ["rollOver - parent", "rollOver - leaf", "rollOut - parent"]);
}

#[test]
fn huge_timer_delays_are_bounded_and_the_stage_keeps_running() {
    let mut s: Stage<u32> = stage();
    let mut n = 0u32;
    for delay in [f64::MAX, 1.7e308, 1e300, 1e-300, 5e-324, 0.0] {
        let t = s.create_timer(delay, 0).unwrap();
        s.add_event_listener(t, EventType::Timer, |n: &mut u32, _s, _e| {
            *n += 1;
            Ok(())
        });
        s.start_timer(t).unwrap();
        assert!(s.timer(t).unwrap().delay() <= kinetica_core::stage::MAX_TIMER_DELAY_MS);
    }
    for _ in 0..5 {
        s.advance_frame(&mut n);
    }
    // The three tiny delays tick at most the cap per frame; the huge ones not yet.
    assert!(n > 0 && n <= 3 * 10 * 5, "{n}");
    s.set_timer_tick_cap(u32::MAX);
    assert_eq!(s.timer_tick_cap(), kinetica_core::stage::MAX_TIMER_TICK_CAP);
}
