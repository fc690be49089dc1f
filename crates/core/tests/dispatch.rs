//! Event dispatch: phase order, priorities, stopping, listener identity, mutation during
//! dispatch, ENTER_FRAME broadcast and tree events.

use kinetica_core::display::ObjectId;
use kinetica_core::events::{Dispatcher, Event, EventPhase, EventType};
use kinetica_core::stage::{ListenerId, Stage};

type Trace = Vec<String>;

/// A listener that appends `name:phase` to the trace.
fn tracer(stage: &mut Stage<Trace>, name: &'static str) -> ListenerId {
    stage.listener(move |t: &mut Trace, _s, e| {
        let phase = match e.phase() {
            EventPhase::Capturing => "capture",
            EventPhase::AtTarget => "target",
            EventPhase::Bubbling => "bubble",
        };
        t.push(format!("{name}:{phase}"));
        Ok(())
    })
}

/// stage → a → b → c, with a capture and a bubble tracer on every level.
fn three_levels(kind: EventType) -> (Stage<Trace>, [ObjectId; 4]) {
    let mut s: Stage<Trace> = Stage::new(550.0, 400.0);
    let root = s.root();
    let a = s.create_sprite();
    let b = s.create_sprite();
    let c = s.create_sprite();
    s.add_child(root, a).unwrap();
    s.add_child(a, b).unwrap();
    s.add_child(b, c).unwrap();
    for (o, name) in [(root, "stage"), (a, "a"), (b, "b"), (c, "c")] {
        let cap = tracer(&mut s, name);
        s.add_listener_with(o, kind, cap, true, 0).unwrap();
        let bub = tracer(&mut s, name);
        s.add_listener_with(o, kind, bub, false, 0).unwrap();
    }
    (s, [root, a, b, c])
}

#[test]
fn order_table_bubbling_event() {
    let (mut s, [_, _, _, c]) = three_levels(EventType::MouseDown);
    let mut t = Trace::new();
    let e = s.dispatch_event(&mut t, c, Event::of(EventType::MouseDown));
    assert_eq!(
        t,
        [
            "stage:capture",
            "a:capture",
            "b:capture", // capture: stage down to the parent
            "c:target",  // capture listeners do not run at target
            "b:bubble",
            "a:bubble",
            "stage:bubble", // bubble back up
        ]
    );
    assert_eq!(e.target(), Some(Dispatcher::Object(c)));
}

#[test]
fn order_table_non_bubbling_event() {
    let kind = EventType::Custom("ping");
    let (mut s, [_, _, _, c]) = three_levels(kind);
    let mut t = Trace::new();
    s.dispatch_event(&mut t, c, Event::new(kind, false));
    assert_eq!(t, ["stage:capture", "a:capture", "b:capture", "c:target"]);
}

#[test]
fn order_table_target_in_the_middle() {
    let (mut s, [_, _, b, _]) = three_levels(EventType::MouseUp);
    let mut t = Trace::new();
    s.dispatch_event(&mut t, b, Event::of(EventType::MouseUp));
    assert_eq!(t, ["stage:capture", "a:capture", "b:target", "a:bubble", "stage:bubble"]);
}

#[test]
fn stop_propagation_finishes_the_current_object() {
    let (mut s, [_, a, _, c]) = three_levels(EventType::Click);
    let stopper = s.listener(|t: &mut Trace, _s, e| {
        t.push("a:stopper".into());
        e.stop_propagation();
        Ok(())
    });
    // Priority 1 runs before a's capture tracer, which must still run.
    s.add_listener_with(a, EventType::Click, stopper, true, 1).unwrap();
    let mut t = Trace::new();
    s.dispatch_event(&mut t, c, Event::of(EventType::Click));
    assert_eq!(t, ["stage:capture", "a:stopper", "a:capture"]);
}

#[test]
fn stop_immediate_propagation_stops_at_once() {
    let (mut s, [_, a, _, c]) = three_levels(EventType::Click);
    let stopper = s.listener(|t: &mut Trace, _s, e| {
        t.push("a:stopper".into());
        e.stop_immediate_propagation();
        Ok(())
    });
    s.add_listener_with(a, EventType::Click, stopper, true, 1).unwrap();
    let mut t = Trace::new();
    let e = s.dispatch_event(&mut t, c, Event::of(EventType::Click));
    assert_eq!(t, ["stage:capture", "a:stopper"]);
    assert!(e.is_propagation_stopped());
}

#[test]
fn priority_then_registration_order() {
    let mut s: Stage<Trace> = Stage::default();
    let o = s.create_sprite();
    let kind = EventType::Custom("go");
    for (name, prio) in [("p0", 0), ("p5a", 5), ("m1", -1), ("p5b", 5), ("p0b", 0)] {
        let l = tracer(&mut s, name);
        s.add_listener_with(o, kind, l, false, prio).unwrap();
    }
    let mut t = Trace::new();
    s.dispatch_event(&mut t, o, Event::new(kind, false));
    assert_eq!(t, ["p5a:target", "p5b:target", "p0:target", "p0b:target", "m1:target"]);
}

#[test]
fn t44_same_listener_twice_is_a_no_op() {
    let mut s: Stage<Trace> = Stage::default();
    let o = s.create_sprite();
    let l = tracer(&mut s, "h");
    s.add_listener(o, EventType::MouseDown, l).unwrap();
    s.add_listener(o, EventType::MouseDown, l).unwrap();
    s.add_listener_with(o, EventType::MouseDown, l, false, 9).unwrap();
    let mut t = Trace::new();
    s.dispatch_event(&mut t, o, Event::of(EventType::MouseDown));
    assert_eq!(t, ["h:target"]);
    // The same function on another type or target is a separate registration (MultiSpring
    // uses one onPress on three handles).
    let o2 = s.create_sprite();
    s.add_listener(o2, EventType::MouseDown, l).unwrap();
    s.add_listener(o, EventType::MouseUp, l).unwrap();
    t.clear();
    s.dispatch_event(&mut t, o2, Event::of(EventType::MouseDown));
    s.dispatch_event(&mut t, o, Event::of(EventType::MouseUp));
    assert_eq!(t, ["h:target", "h:target"]);
}

#[test]
fn t42_removed_listener_is_not_called_others_are() {
    let mut s: Stage<Trace> = Stage::default();
    let o = s.create_sprite();
    let h1 = tracer(&mut s, "h1");
    let h2 = tracer(&mut s, "h2");
    s.add_listener(o, EventType::MouseUp, h1).unwrap();
    s.add_listener(o, EventType::MouseUp, h2).unwrap();
    assert!(s.remove_event_listener(o, EventType::MouseUp, h1, false));
    assert!(
        !s.remove_event_listener(o, EventType::MouseUp, h1, false),
        "second removal is a no-op"
    );
    assert!(!s.remove_event_listener(o, EventType::MouseUp, h2, true), "wrong phase is a no-op");
    let mut t = Trace::new();
    s.dispatch_event(&mut t, o, Event::of(EventType::MouseUp));
    assert_eq!(t, ["h2:target"]);
}

#[test]
fn listeners_added_or_removed_during_dispatch_wait_for_the_next_one() {
    let mut s: Stage<Trace> = Stage::default();
    let o = s.create_sprite();
    let kind = EventType::Custom("x");
    let late = tracer(&mut s, "late");
    let victim = tracer(&mut s, "victim");
    let editor = s.listener(move |t: &mut Trace, st, _e| {
        t.push("editor".into());
        st.remove_event_listener(o, kind, victim, false);
        st.add_listener(o, kind, late)?;
        Ok(())
    });
    s.add_listener(o, kind, editor).unwrap();
    s.add_listener(o, kind, victim).unwrap();
    let mut t = Trace::new();
    s.dispatch_event(&mut t, o, Event::new(kind, false));
    // The list was copied when the event reached `o`: victim still runs once, late does not.
    assert_eq!(t, ["editor", "victim:target"]);
    t.clear();
    s.dispatch_event(&mut t, o, Event::new(kind, false));
    assert_eq!(t, ["editor", "late:target"]);
}

#[test]
fn removing_or_disposing_the_target_mid_dispatch_is_safe() {
    let (mut s, [root, a, b, c]) = three_levels(EventType::MouseDown);
    // b's capture listener takes c off the list: the path was fixed at dispatch start, so c
    // still gets the target phase and the event bubbles along the old path.
    let remover = s.listener(move |_t: &mut Trace, st, _e| {
        st.remove_child(b, c)?;
        Ok(())
    });
    s.add_listener_with(b, EventType::MouseDown, remover, true, 5).unwrap();
    let mut t = Trace::new();
    s.dispatch_event(&mut t, c, Event::of(EventType::MouseDown));
    assert_eq!(
        t,
        [
            "stage:capture",
            "a:capture",
            "b:capture",
            "c:target",
            "b:bubble",
            "a:bubble",
            "stage:bubble"
        ]
    );
    assert_eq!(s.parent(c).unwrap(), None);

    // Disposing b during capture at a: b's listeners are skipped, the rest of the path runs.
    s.add_child(root, a).unwrap();
    let disposer = s.listener(move |_t: &mut Trace, st, _e| {
        st.dispose(b)?;
        Ok(())
    });
    s.add_listener_with(a, EventType::MouseDown, disposer, true, 5).unwrap();
    let d = s.create_sprite();
    s.add_child(b, d).unwrap();
    t.clear();
    s.dispatch_event(&mut t, d, Event::of(EventType::MouseDown));
    assert_eq!(t, ["stage:capture", "a:capture", "a:bubble", "stage:bubble"]);
    assert!(!s.is_alive(d));
}

#[test]
fn has_event_listener_and_will_trigger() {
    let (mut s, [root, a, b, c]) = three_levels(EventType::MouseMove);
    assert!(s.has_event_listener(c, EventType::MouseMove));
    assert!(!s.has_event_listener(c, EventType::MouseUp));
    let lone = s.create_sprite();
    s.add_child(c, lone).unwrap();
    assert!(!s.has_event_listener(lone, EventType::MouseMove));
    assert!(s.will_trigger(lone, EventType::MouseMove));
    assert!(!s.will_trigger(lone, EventType::KeyUp));
    let k = tracer(&mut s, "k");
    s.add_listener(root, EventType::KeyUp, k).unwrap();
    assert!(s.will_trigger(lone, EventType::KeyUp));
    let _ = (a, b);
}

#[test]
fn one_shot_listeners_free_themselves() {
    let mut s: Stage<Trace> = Stage::default();
    let o = s.create_sprite();
    let id = s.add_event_listener(o, EventType::Complete, |t: &mut Trace, _s, _e| {
        t.push("done".into());
        Ok(())
    });
    assert!(s.has_event_listener(o, EventType::Complete));
    assert!(s.remove_event_listener(o, EventType::Complete, id, false));
    // The id is gone now, so it cannot be registered again.
    assert!(s.add_listener(o, EventType::Complete, id).is_err());
    // A named listener outlives its registrations until released.
    let named = tracer(&mut s, "n");
    s.add_listener(o, EventType::Complete, named).unwrap();
    s.remove_event_listener(o, EventType::Complete, named, false);
    s.add_listener(o, EventType::Complete, named).unwrap();
    s.release_listener(named);
    assert!(!s.has_event_listener(o, EventType::Complete));
    // Stale targets are errors.
    let gone = s.create_sprite();
    s.dispose(gone).unwrap();
    let l = tracer(&mut s, "z");
    assert!(s.add_listener(gone, EventType::Click, l).is_err());
}

#[test]
fn t43_enter_frame_reaches_every_listener_on_or_off_the_list() {
    let mut s: Stage<Trace> = Stage::default();
    let root = s.root();
    let on = s.create_sprite();
    let off = s.create_sprite();
    s.add_child(root, on).unwrap();
    let parent_listener = tracer(&mut s, "root");
    s.add_listener(root, EventType::EnterFrame, parent_listener).unwrap();
    let l_off = tracer(&mut s, "off");
    s.add_listener(off, EventType::EnterFrame, l_off).unwrap();
    let l_on = tracer(&mut s, "on");
    s.add_listener(on, EventType::EnterFrame, l_on).unwrap();
    let mut t = Trace::new();
    s.advance_frame(&mut t);
    // Once each, at target, in first-registration order; nothing bubbles to the root twice.
    assert_eq!(t, ["root:target", "off:target", "on:target"]);
    s.advance_frame(&mut t);
    assert_eq!(t.len(), 6);
}

#[test]
fn easing_off_removes_its_own_enter_frame_listener() {
    // EasingOff: after "done", hasEventListener(ENTER_FRAME) is false.
    struct Ease {
        done_frame: Option<u64>,
    }
    let mut s: Stage<Ease> = Stage::new(550.0, 400.0);
    s.set_pixel_snap(kinetica_core::display::PixelSnap::Exact);
    let root = s.root();
    let ball = s.create_sprite();
    s.add_child(root, ball).unwrap();
    let target_x = s.stage_width() / 2.0;
    let me = s.listener(move |st: &mut Ease, stage, _e| {
        let b = stage.get_mut(ball)?;
        let dx = target_x - b.x();
        if dx.abs() < 1.0 {
            b.set_x(target_x);
            st.done_frame = Some(stage.frame());
            let me = stage.current_listener().expect("inside a listener");
            stage.remove_event_listener(root, EventType::EnterFrame, me, false);
        } else {
            b.set_x(b.x() + dx * 0.2);
        }
        Ok(())
    });
    s.add_listener(root, EventType::EnterFrame, me).unwrap();
    let mut st = Ease { done_frame: None };
    for _ in 0..40 {
        s.advance_frame(&mut st);
    }
    assert_eq!(st.done_frame, Some(27));
    assert_eq!(s.get(ball).unwrap().x(), 275.0);
    assert!(!s.has_event_listener(root, EventType::EnterFrame));
}

#[test]
fn tree_events_arrive_after_the_change() {
    let mut s: Stage<Trace> = Stage::default();
    let root = s.root();
    let p = s.create_sprite();
    let c = s.create_sprite();
    let g = s.create_sprite();
    s.add_child(c, g).unwrap();
    for (o, name) in [(root, "root"), (p, "p"), (c, "c"), (g, "g")] {
        for kind in [
            EventType::Added,
            EventType::AddedToStage,
            EventType::Removed,
            EventType::RemovedFromStage,
        ] {
            let l = s.listener(move |t: &mut Trace, _s, e| {
                let tgt = if e.target_object() == Some(o) { "self" } else { "child" };
                t.push(format!("{name}:{}:{tgt}", e.kind()));
                Ok(())
            });
            s.add_listener(o, kind, l).unwrap();
        }
    }
    s.add_child(root, p).unwrap();
    s.add_child(p, c).unwrap();
    let mut t = Trace::new();
    s.flush(&mut t);
    assert_eq!(
        t,
        [
            "p:added:self",
            "root:added:child",
            "p:addedToStage:self",
            "c:added:self",
            "p:added:child",
            "root:added:child",
            "c:addedToStage:self",
            "g:addedToStage:self",
        ]
    );
    t.clear();
    s.remove_child(p, c).unwrap();
    s.flush(&mut t);
    assert_eq!(
        t,
        [
            "c:removed:self",
            "p:removed:child",
            "root:removed:child",
            "c:removedFromStage:self",
            "g:removedFromStage:self",
        ]
    );
}

#[test]
fn listener_errors_are_recorded_and_do_not_stop_the_frame() {
    let mut s: Stage<Trace> = Stage::default();
    let root = s.root();
    let gone = s.create_sprite();
    s.dispose(gone).unwrap();
    s.add_event_listener(root, EventType::EnterFrame, move |_t: &mut Trace, st, _e| {
        st.get_mut(gone)?.set_x(1.0);
        Ok(())
    });
    let after = tracer(&mut s, "after");
    s.add_listener(root, EventType::EnterFrame, after).unwrap();
    let mut t = Trace::new();
    s.advance_frame(&mut t);
    assert_eq!(t, ["after:target"]);
    let errs = s.take_listener_errors();
    assert_eq!(errs.len(), 1);
    assert_eq!(errs[0].event, EventType::EnterFrame);
    assert!(errs[0].message.contains("stale"));
}

#[test]
fn a_listener_is_never_re_entered() {
    let mut s: Stage<u32> = Stage::default();
    let o = s.create_sprite();
    let kind = EventType::Custom("again");
    s.add_event_listener(o, kind, move |n: &mut u32, st, _e| {
        *n += 1;
        st.dispatch_event(n, o, Event::new(kind, false));
        Ok(())
    });
    let mut n = 0;
    s.dispatch_event(&mut n, o, Event::new(kind, false));
    assert_eq!(n, 1);
}

#[test]
fn disposing_a_branch_drops_its_listeners() {
    let mut s: Stage<u32> = Stage::default();
    let root = s.root();
    let layer = s.create_sprite();
    s.add_child(root, layer).unwrap();
    let mut kids = Vec::new();
    for _ in 0..20_000 {
        let k = s.create_sprite();
        s.add_child(layer, k).unwrap();
        s.add_event_listener(k, EventType::EnterFrame, |n: &mut u32, _s, _e| {
            *n += 1;
            Ok(())
        });
        kids.push(k);
    }
    let keep = s.create_sprite();
    s.add_event_listener(keep, EventType::EnterFrame, |n: &mut u32, _s, _e| {
        *n += 1;
        Ok(())
    });
    let mut n = 0;
    s.advance_frame(&mut n);
    assert_eq!(n, 20_001);
    s.dispose(layer).unwrap();
    assert!(!s.has_event_listener(kids[0], EventType::EnterFrame));
    n = 0;
    s.advance_frame(&mut n);
    assert_eq!(n, 1, "only the surviving listener runs");
}

#[test]
fn the_error_hook_sees_each_error_as_it_happens() {
    use std::cell::RefCell;
    use std::rc::Rc;
    let mut s: Stage<u32> = Stage::default();
    let root = s.root();
    let seen = Rc::new(RefCell::new(Vec::new()));
    let log = Rc::clone(&seen);
    s.on_listener_error(move |e| log.borrow_mut().push(e.to_string()));
    let probe = Rc::clone(&seen);
    s.add_event_listener(root, EventType::EnterFrame, move |n: &mut u32, _st, _e| {
        // The previous frame's error reached the hook before this frame began.
        assert_eq!(probe.borrow().len() as u32, *n);
        *n += 1;
        Err(format!("failure {n}").into())
    });
    let mut n = 0;
    s.advance_frame(&mut n);
    s.advance_frame(&mut n);
    assert_eq!(
        *seen.borrow(),
        ["frame 1, enterFrame: failure 1", "frame 2, enterFrame: failure 2"]
    );
    // They are stored too, for a host that reads them later.
    assert_eq!(s.take_listener_errors().len(), 2);
    s.clear_listener_error_hook();
    s.advance_frame(&mut n);
    assert_eq!(seen.borrow().len(), 2, "no hook, no call");
    assert_eq!(s.listener_errors()[0].frame, 3);
}

#[test]
fn stored_listener_errors_are_capped_oldest_dropped() {
    use kinetica_core::stage::MAX_STORED_LISTENER_ERRORS;
    let mut s: Stage = Stage::default();
    let root = s.root();
    s.add_event_listener(root, EventType::EnterFrame, |_: &mut (), st, _e| {
        Err(format!("at {}", st.frame()).into())
    });
    let frames = MAX_STORED_LISTENER_ERRORS as u64 + 20;
    for _ in 0..frames {
        s.advance_frame(&mut ());
    }
    let errs = s.listener_errors();
    assert_eq!(errs.len(), MAX_STORED_LISTENER_ERRORS);
    assert_eq!(errs[0].message, "at 21");
    assert_eq!(errs.last().map(|e| e.frame), Some(frames));
}
