//! The registry's contract: ids, parameters, errors, reproducibility.

use kinetica_core::stage::InputScript;
use kinetica_demos::{DemoError, InputKind, RunningDemo, catalog, closest_ids, find, lookup};
use kinetica_render::CpuRenderer;
use std::collections::HashSet;

// The golden cases' seeds and input scripts drive the parameter check; their tolerances are
// for the golden test.
#[allow(dead_code)]
#[path = "golden/table.rs"]
mod table;
use table::GOLDENS;

#[test]
fn every_id_is_in_the_spec_index_and_unique() {
    let spec: HashSet<&str> = include_str!("spec_ids.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .collect();
    let mut seen = HashSet::new();
    for e in catalog() {
        let info = e.info;
        assert!(spec.contains(info.id), "{} is not in spec/demos.md", info.id);
        assert!(seen.insert(info.id), "{} registered twice", info.id);
        assert!(info.id.starts_with(&format!("ch{:02}-", info.chapter)), "{}", info.id);
        assert!(!info.name.is_empty() && !info.description.is_empty());
        assert!(info.width > 0.0 && info.height > 0.0 && info.frame_rate > 0.0);
        assert_eq!(info.input == InputKind::None, info.input_hint.is_empty(), "{}", info.id);
        assert!(std::ptr::eq(find(info.id).unwrap().info, info));
    }
}

#[test]
fn catalog_is_in_book_order() {
    let chapters: Vec<u8> = catalog().iter().map(|e| e.info.chapter).collect();
    assert!(chapters.windows(2).all(|w| w[0] <= w[1]), "{chapters:?}");
}

#[test]
fn parameter_defaults_lie_inside_their_ranges() {
    for e in catalog() {
        let demo = e.create(1).unwrap();
        let mut names = HashSet::new();
        for p in demo.params() {
            assert!(names.insert(p.name), "{}: duplicate parameter {}", e.info.id, p.name);
            let default = demo.param_default(p.name).unwrap();
            assert!(p.min <= default && default <= p.max, "{}: {}", e.info.id, p.name);
            assert!(p.step > 0.0 && p.step <= p.max - p.min, "{}: {}", e.info.id, p.name);
            assert!(p.check(default).is_ok());
            assert_eq!(demo.param(p.name), Some(default), "{}: {}", e.info.id, p.name);
        }
        assert_eq!(demo.param("no-such-parameter"), None);
        assert_eq!(demo.param_default("no-such-parameter"), None);
    }
}

#[test]
fn set_param_rejects_bad_input_and_changes_nothing() {
    for e in catalog() {
        let mut demo = e.create(3).unwrap();
        let err = demo.set_param("no-such-parameter", 1.0).unwrap_err();
        assert!(matches!(err, DemoError::UnknownParam { .. }));
        assert!(err.to_string().contains("no-such-parameter"), "{err}");
        for p in demo.params() {
            let default = demo.param_default(p.name);
            for bad in [f64::NAN, f64::INFINITY, p.max + 1.0, p.min - 1.0] {
                assert!(demo.set_param(p.name, bad).is_err(), "{}: {} = {bad}", e.info.id, p.name);
                assert_eq!(demo.param(p.name), default);
            }
            if p.whole {
                assert!(matches!(
                    demo.set_param(p.name, p.min + 0.5),
                    Err(DemoError::NotWhole { .. })
                ));
            }
            demo.set_param(p.name, p.max).unwrap();
            assert_eq!(demo.param(p.name), Some(p.max));
        }
    }
    let mut demo = find("ch05-velocity1").unwrap().create(0).unwrap();
    let msg = demo.set_param("vx", 99.0).unwrap_err().to_string();
    assert_eq!(msg, "parameter vx = 99 is outside its range [-20, 20]");
    let msg = demo.set_param("vx", f64::NAN).unwrap_err().to_string();
    assert_eq!(msg, "parameter vx must be a finite number, got NaN");
    let mut demo = find("ch06-fountain").unwrap().create(0).unwrap();
    let msg = demo.set_param("count", 2.5).unwrap_err().to_string();
    assert_eq!(msg, "parameter count takes whole numbers, got 2.5");
}

/// What a reader sees of a demo, or would once it is back on stage: every object's world
/// matrix, colour transform, filters and drawing (off-stage ones too), the pixels and the
/// trace. Graphics and bitmap versions are left out: they are unique per process.
fn seen(demo: &mut dyn RunningDemo) -> (String, Vec<u8>, Vec<String>) {
    use kinetica_core::render_list::RenderContent;
    use std::fmt::Write;
    let mut items = String::new();
    for item in &demo.render_list().items {
        let _ = write!(items, "{:?} {:?} {:?} ", item.matrix, item.color_transform, item.filters);
        let _ = match item.content {
            RenderContent::Graphics { graphics, .. } => writeln!(items, "{:?}", graphics.paths()),
            RenderContent::Bitmap(_) => writeln!(items, "bitmap"),
            RenderContent::Text(text) => writeln!(items, "{:?}", text.text()),
        };
    }
    // A quarter-size render: bitmap contents (spray paint, trails) show, at a sixteenth of
    // the cost of a full one.
    let small = CpuRenderer::new().render_scaled(&demo.render_list(), 0.25).unwrap().into_raw();
    (items, small, demo.take_trace())
}

/// Runs `id`'s golden case (seed and input script, at least 150 frames) with parameter
/// `set` changed before the first frame.
fn run_golden_case(id: &str, set: Option<(&str, f64)>) -> (String, Vec<u8>, Vec<String>) {
    let g = GOLDENS.iter().find(|g| g.id == id).expect("every demo has a golden case");
    let mut demo = find(id).unwrap().create(g.seed).unwrap();
    if let Some((name, value)) = set {
        demo.set_param(name, value).unwrap();
    }
    let script = InputScript::parse(g.script).unwrap();
    demo.run_script(&script, g.frames.max(150));
    assert!(demo.take_errors().is_empty(), "{id}: listener errors");
    seen(demo.as_mut())
}

/// The typed-parameter contract: every parameter of every demo, set to its minimum or its
/// maximum, changes what the demo shows over its golden case; a restarting one restarts.
/// A parameter whose binding is wired to nothing (or whose field the demo never reads)
/// fails here.
#[test]
fn every_parameter_changes_what_the_demo_does() {
    for e in catalog() {
        let id = e.info.id;
        let probe = e.create(1).unwrap();
        let base = run_golden_case(id, None);
        assert!(run_golden_case(id, None) == base, "{id}: the same run must look the same");
        for p in probe.params() {
            let default = probe.param_default(p.name).unwrap();
            let changed = [p.min, p.max]
                .into_iter()
                .filter(|&v| v != default)
                .any(|v| run_golden_case(id, Some((p.name, v))) != base);
            assert!(changed, "{id}: parameter {} at its min or max changes nothing", p.name);
            if p.restarts {
                let mut demo = e.create(1).unwrap();
                demo.advance_frame();
                demo.set_param(p.name, if p.max != default { p.max } else { p.min }).unwrap();
                assert_eq!(demo.frame(), 0, "{id}: {} restarts the demo", p.name);
            }
        }
    }
}

#[test]
fn unknown_ids_get_suggestions() {
    let err = lookup("ch05-velocty1").unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.starts_with("unknown demo id 'ch05-velocty1'; did you mean ch05-velocity1"),
        "{msg}"
    );
    assert_eq!(
        closest_ids("bouncing", 3),
        ["ch06-bouncing", "ch06-bouncing2", "ch06-bouncing-damped"]
    );
    assert!(closest_ids("zzzzzzzzzzzzzzzzzzzzzzzzzzzz", 3).is_empty());
    assert!(find("").is_none());
}

fn pixels(demo: &dyn RunningDemo) -> Vec<u8> {
    CpuRenderer::new().render(&demo.render_list()).unwrap().into_raw()
}

#[test]
fn same_seed_same_pixels_after_reset() {
    for e in catalog() {
        let mut demo = e.create(42).unwrap();
        // Some input, so interactive demos do something.
        demo.pointer_move(300.0, 150.0);
        demo.key_down(38, 0);
        for _ in 0..20 {
            demo.advance_frame();
        }
        let first = pixels(demo.as_ref());
        demo.reset(42).unwrap();
        assert_eq!(demo.frame(), 0);
        assert_eq!(demo.seed(), 42);
        demo.pointer_move(300.0, 150.0);
        demo.key_down(38, 0);
        for _ in 0..20 {
            demo.advance_frame();
        }
        assert!(pixels(demo.as_ref()) == first, "{}: reset(42) differs", e.info.id);
        assert!(demo.take_errors().is_empty(), "{}", e.info.id);
    }
}

#[test]
fn a_restarting_or_live_parameter_survives_reset() {
    let mut demo = find("ch06-bouncing").unwrap().create(5).unwrap();
    demo.set_param("bounce", -0.5).unwrap();
    demo.reset(6).unwrap();
    assert_eq!(demo.param("bounce"), Some(-0.5));
}

#[test]
fn a_restarting_parameter_rebuilds_the_demo_with_the_same_seed() {
    let mut demo = find("ch06-fountain").unwrap().create(9).unwrap();
    demo.advance_frame();
    demo.set_param("count", 5.0).unwrap();
    assert_eq!(demo.frame(), 0, "restarted");
    assert_eq!(demo.seed(), 9);
    assert_eq!(demo.render_list().items.len(), 5, "five particles");
    let first = pixels(demo.as_ref());
    demo.reset(9).unwrap();
    assert_eq!(demo.param("count"), Some(5.0));
    assert!(pixels(demo.as_ref()) == first);
    // A live parameter does not restart.
    demo.advance_frame();
    demo.set_param("gravity", 1.0).unwrap();
    assert_eq!(demo.frame(), 1);
}

#[test]
fn traces_and_overlays_reach_the_sandbox() {
    let mut demo = find("ch09-point-hit-test-shape").unwrap().create(0).unwrap();
    demo.pointer_move(280.0, 205.0);
    demo.advance_frame();
    assert_eq!(demo.take_trace(), ["hit"]);
    assert!(demo.take_trace().is_empty());
    let mut demo = find("ch06-bouncing").unwrap().create(0).unwrap();
    let overlays = demo.overlays();
    assert!(matches!(overlays[..], [kinetica_demos::Overlay::Velocity { .. }]));
    assert_eq!(demo.stage_size(), (550.0, 400.0));
    assert_eq!(demo.background(), 0xFFFFFF);
    assert_eq!(find("ch05-ship-sim").unwrap().create(0).unwrap().background(), 0x000000);
    demo.key_down(38, 0);
    demo.wheel(1.0, 1.0, 3);
    demo.pointer_down(1.0, 1.0);
    demo.pointer_up(1.0, 1.0);
    demo.key_up(38, 0);
    demo.advance_frame();
    assert!(demo.take_errors().is_empty());
    assert!(format!("{:?}", demo).contains("ch06-bouncing"));
}

#[test]
fn input_kinds_match_the_spec_index() {
    use InputKind::*;
    let expect = [
        ("ch02-key-codes", Keyboard),
        ("ch02-reparenting", Mouse),
        ("ch05-ship-sim", Keyboard),
        ("ch06-fountain", None),
        ("ch13-real-walk", Mouse),
        ("ch16-cube-move-center", Both),
    ];
    for (id, kind) in expect {
        assert_eq!(find(id).unwrap().info.input, kind, "{id}");
    }
    let mut timed = find("ch19-time-based").unwrap().create(0).unwrap();
    assert_eq!((timed.info().frame_rate, timed.frame_rate()), (10.0, 10.0));
    timed.set_param("fps", 60.0).unwrap();
    assert_eq!(timed.frame_rate(), 60.0);
    assert_eq!(find("ch05-velocity1").unwrap().create(0).unwrap().frame_rate(), 30.0);
}

#[test]
fn listener_errors_reach_the_hook_as_they_happen_and_after_a_reset() {
    use kinetica_core::events::EventType;
    use std::cell::RefCell;
    use std::rc::Rc;
    let mut run = kinetica_demos::start::<kinetica_demos::chapters::ch05::Velocity1>(1).unwrap();
    let seen = Rc::new(RefCell::new(Vec::new()));
    let log = Rc::clone(&seen);
    RunningDemo::on_listener_error(
        &mut run,
        Box::new(move |e| log.borrow_mut().push(e.to_string())),
    );
    let fail = |run: &mut kinetica_demos::Run<_>| {
        let root = run.stage.root();
        run.stage.add_event_listener(root, EventType::EnterFrame, |_, _, _| Err("boom".into()));
    };
    fail(&mut run);
    run.advance_frame();
    assert_eq!(*seen.borrow(), ["frame 1, enterFrame: boom"]);
    RunningDemo::reset(&mut run, 1).unwrap();
    fail(&mut run);
    run.advance_frame();
    run.advance_frame();
    assert_eq!(seen.borrow().len(), 3, "the hook outlives the reset's new stage");
    assert_eq!(run.take_errors(), ["boom", "boom"], "and errors are still stored");
}
