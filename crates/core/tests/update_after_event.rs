//! `update_after_event`: a listener asks for the stage to be drawn before the next frame,
//! and `advance_frame_with` hands the host the stage at exactly those moments.

use kinetica_core::Stage;
use kinetica_core::events::EventType;
use kinetica_core::stage::StageInput;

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
    stage.queue_input(StageInput::PointerMove { x: 7.0, y: 1.0 });
    stage.queue_input(StageInput::PointerMove { x: 9.0, y: 1.0 });
    let mut seen = Vec::new();
    stage.advance_frame_with(&mut log, &mut |s| {
        let o = s.get(ball).unwrap();
        seen.push((o.x(), o.y()));
    });
    // Two moves, then the frame (no redraw), then the three ticks due by 33 ms.
    assert_eq!(log, ["move", "move", "frame", "tick", "tick", "tick"]);
    assert_eq!(seen, [(7.0, 0.0), (9.0, 0.0), (9.0, 1.0), (9.0, 2.0), (9.0, 3.0)]);
    // Plain advance_frame ignores the requests.
    stage.queue_input(StageInput::PointerMove { x: 3.0, y: 1.0 });
    stage.advance_frame(&mut log);
    let mut again = 0;
    stage.advance_frame_with(&mut log, &mut |_| again += 1);
    assert_eq!(again, 0, "no input, the timer is done, the frame needs none");
}

#[test]
fn sound_channels_complete_unless_stopped() {
    use kinetica_core::sound::{Sound, SoundTransform};
    let mut stage: Stage<Vec<String>> = Stage::new(100.0, 100.0);
    // 100 ms of sound at 1 kHz.
    let id = stage.sounds_mut().insert(Sound::new(vec![0.5; 100], 1000).unwrap());
    let done = stage.play_sound(id).unwrap();
    let twice = stage.play_sound_with(id, 50.0, 2, SoundTransform::new(0.5, 1.0)).unwrap();
    let stopped = stage.play_sound(id).unwrap();
    for (ch, name) in [(done, "done"), (twice, "twice"), (stopped, "stopped")] {
        stage.add_event_listener(
            ch,
            EventType::SoundComplete,
            move |log: &mut Vec<String>, s, _| {
                log.push(format!("{name} at {}", s.get_timer()));
                Ok(())
            },
        );
    }
    let mut log = Vec::new();
    stage.advance_frame(&mut log);
    stage.stop_channel(stopped).unwrap();
    for _ in 0..5 {
        stage.advance_frame(&mut log);
    }
    // 30 fps: 100 ms of sound ends by frame 3 (100 ms); (100 − 50) · 2 = 100 ms too.
    assert_eq!(log, ["done at 100", "twice at 100"], "the stopped one sends none");
    let c = stage.sounds().channel(twice).unwrap();
    assert_eq!((c.duration_ms, c.play.loops, c.play.start_ms), (100.0, 2, 50.0));
    assert_eq!(stage.sounds().channel(stopped).unwrap().stopped_at_ms, Some(1000.0 / 30.0));
    // A channel id from another stage that this one never opened is an Err, not a panic.
    let mut other: Stage<()> = Stage::new(10.0, 10.0);
    let sid = other.sounds_mut().insert(Sound::new(vec![0.0; 10], 1000).unwrap());
    let foreign = (0..5).map(|_| other.play_sound(sid).unwrap()).last().unwrap();
    assert!(stage.stop_channel(foreign).is_err());
    assert!(stage.set_channel_transform(foreign, SoundTransform::default()).is_err());
}
