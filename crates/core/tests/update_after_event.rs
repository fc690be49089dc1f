//! `update_after_event`: a listener asks for the stage to be drawn before the next frame,
//! and `advance_frame_with` hands the host the stage at exactly those moments.

use kinetica_core::Stage;
use kinetica_core::events::EventType;
use kinetica_core::stage::RawInput;

#[test]
fn redraws_follow_the_input_and_timer_events_that_ask_for_them() {
    let mut stage: Stage<Vec<&str>> = Stage::new(100.0, 100.0);
    let ball = stage.create_sprite();
    stage.add_child(stage.root(), ball).unwrap();
    let root = stage.root();
    stage.add_event_listener(root, EventType::MouseMove, move |log: &mut Vec<&str>, s, _| {
        let x = s.mouse_position().x;
        s.get_mut(ball)?.set_x(x);
        log.push("move");
        s.update_after_event();
        Ok(())
    });
    // ENTER_FRAME is drawn by the frame itself: asking there adds no redraw.
    stage.add_event_listener(root, EventType::EnterFrame, |log: &mut Vec<&str>, s, _| {
        log.push("frame");
        s.update_after_event();
        Ok(())
    });
    let timer = stage.create_timer(10.0, 3).unwrap();
    stage.add_event_listener(timer, EventType::Timer, move |log: &mut Vec<&str>, s, _| {
        let b = s.get_mut(ball)?;
        b.set_y(b.y() + 1.0);
        log.push("tick");
        s.update_after_event();
        Ok(())
    });
    stage.start_timer(timer).unwrap();
    let mut log = Vec::new();
    // Outside a listener it does nothing.
    stage.update_after_event();
    stage.queue_input(RawInput::PointerMove { x: 7.0, y: 1.0 });
    stage.queue_input(RawInput::PointerMove { x: 9.0, y: 1.0 });
    let mut seen = Vec::new();
    stage.advance_frame_with(&mut log, &mut |s| {
        let o = s.get(ball).unwrap();
        seen.push((o.x(), o.y()));
    });
    // Two moves, then the frame (no redraw), then the three ticks due by 33 ms.
    assert_eq!(log, ["move", "move", "frame", "tick", "tick", "tick"]);
    assert_eq!(seen, [(7.0, 0.0), (9.0, 0.0), (9.0, 1.0), (9.0, 2.0), (9.0, 3.0)]);
    // Plain advance_frame ignores the requests.
    stage.queue_input(RawInput::PointerMove { x: 3.0, y: 1.0 });
    stage.advance_frame(&mut log);
    let mut again = 0;
    stage.advance_frame_with(&mut log, &mut |_| again += 1);
    assert_eq!(again, 0, "no input, the timer is done, the frame needs none");
}
