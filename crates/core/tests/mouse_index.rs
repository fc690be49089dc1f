//! The pointer's spatial index against the linear walk: random trees (nested containers,
//! rotations, zero and mirrored scales, mouse flags, hidden objects, hit areas, overlaps) with
//! random changes between pointer moves must give the same target and the same
//! MOUSE_OVER/OUT and ROLL_OVER/OUT sequence with the index as without it.

use kinetica_core::display::{BitmapId, BitmapRef, ObjectId, PixelSnap};
use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::stage::Stage;
use proptest::prelude::*;

/// One object of a generated tree.
#[derive(Debug, Clone)]
struct Node {
    /// Index of the parent among the earlier nodes (wrapped), or the stage when it wraps to
    /// the list's length.
    parent: usize,
    kind: u8,
    pos: (f64, f64),
    rotation: f64,
    scale: (f64, f64),
    visible: bool,
    mouse_enabled: bool,
    mouse_children: bool,
    shape: u8,
    hit_area: Option<usize>,
}

/// A change between pointer moves, or a move.
#[derive(Debug, Clone)]
enum Op {
    Move(f64, f64),
    /// A move onto an object's registration point (plus an offset): lands on content often.
    PointAt(usize, f64, f64),
    /// Puts an object under the last pointer position, where a stale index would miss it.
    BringToPointer(usize),
    SetPosition(usize, f64, f64),
    SetRotation(usize, f64),
    ToggleVisible(usize),
    ToggleMouseEnabled(usize),
    ToggleMouseChildren(usize),
    Reparent(usize, usize),
    Remove(usize),
    Redraw(usize, u8),
    SetHitArea(usize, Option<usize>),
    Dispose(usize),
    SetChildIndexBottom(usize),
}

/// Coordinates on a coarse grid hit edges exactly; the fractional ones land between.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![(0i32..=20).prop_map(|v| f64::from(v) * 10.0), -20.0..220.0f64]
}

fn node() -> impl Strategy<Value = Node> {
    (
        (any::<usize>(), 0u8..5, (coord(), coord())),
        prop_oneof![Just(0.0), Just(0.0), Just(90.0), Just(-30.0), -180.0..180.0f64],
        (
            prop_oneof![Just(1.0), Just(1.0), Just(2.0), Just(0.5), Just(-1.0), Just(0.0)],
            prop_oneof![Just(1.0), Just(1.0), Just(1.5), Just(-2.0), Just(0.0)],
        ),
        (prop::bool::weighted(0.85), prop::bool::weighted(0.8), prop::bool::weighted(0.8)),
        0u8..6,
        prop::option::weighted(0.12, any::<usize>()),
    )
        .prop_map(|((parent, kind, pos), rotation, scale, flags, shape, hit_area)| Node {
            parent,
            kind,
            pos,
            rotation,
            scale,
            visible: flags.0,
            mouse_enabled: flags.1,
            mouse_children: flags.2,
            shape,
            hit_area,
        })
}

fn op() -> impl Strategy<Value = Op> {
    let i = any::<usize>();
    prop_oneof![
        4 => (coord(), coord()).prop_map(|(x, y)| Op::Move(x, y)),
        3 => (i, -6.0..6.0f64, -6.0..6.0f64).prop_map(|(n, x, y)| Op::PointAt(n, x, y)),
        2 => i.prop_map(Op::BringToPointer),
        2 => (i, coord(), coord()).prop_map(|(n, x, y)| Op::SetPosition(n, x, y)),
        1 => (i, -180.0..180.0f64).prop_map(|(n, r)| Op::SetRotation(n, r)),
        1 => i.prop_map(Op::ToggleVisible),
        1 => i.prop_map(Op::ToggleMouseEnabled),
        1 => i.prop_map(Op::ToggleMouseChildren),
        1 => (i, i).prop_map(|(a, b)| Op::Reparent(a, b)),
        1 => i.prop_map(Op::Remove),
        1 => (i, 0u8..6).prop_map(|(n, s)| Op::Redraw(n, s)),
        1 => (i, prop::option::of(i)).prop_map(|(a, b)| Op::SetHitArea(a, b)),
        1 => i.prop_map(Op::Dispose),
        1 => i.prop_map(Op::SetChildIndexBottom),
    ]
}

/// What the listeners saw: (event, target, current target), in order.
type Log = Vec<(EventType, Option<ObjectId>, Option<ObjectId>)>;

fn draw(stage: &mut Stage<Log>, id: ObjectId, shape: u8) {
    let Ok(o) = stage.get_mut(id) else { return };
    let g = o.graphics_mut();
    g.clear();
    match shape {
        0 => {}
        1 => {
            g.begin_fill(0x3366FF, 1.0);
            g.draw_circle(0.0, 0.0, 25.0);
            g.end_fill();
        }
        2 => {
            g.begin_fill(0xFF0000, 0.5);
            g.draw_rect(-10.0, -10.0, 40.0, 20.0);
            g.end_fill();
        }
        3 => {
            // A ring: the hole is inside the box but not the shape.
            g.begin_fill(0x00FF00, 1.0);
            g.draw_circle(0.0, 0.0, 30.0);
            g.draw_circle(0.0, 0.0, 20.0);
            g.end_fill();
        }
        4 => {
            g.line_style(6.0, 0, 1.0);
            g.move_to(-20.0, 0.0);
            g.line_to(30.0, 10.0);
        }
        _ => {
            g.begin_fill(0, 0.0);
            g.draw_rect(0.0, 0.0, 10.0, 60.0);
            g.end_fill();
        }
    }
}

/// Builds the tree in `stage`; the same calls in the same order give both stages the same ids.
fn build(stage: &mut Stage<Log>, nodes: &[Node]) -> Vec<ObjectId> {
    stage.set_pixel_snap(PixelSnap::Exact);
    let root = stage.root();
    let mut ids: Vec<ObjectId> = Vec::new();
    for n in nodes {
        let id = match n.kind {
            0 | 1 => stage.create_sprite(),
            2 => stage.create_shape(),
            3 => {
                let t = stage.create_text_field();
                if let Some(tf) = stage.get_mut(t).unwrap().text_field_mut() {
                    tf.set_text("hit");
                }
                t
            }
            _ => stage.create_bitmap(BitmapRef::new(BitmapId(1), 16, 12)),
        };
        draw(stage, id, n.shape);
        let o = stage.get_mut(id).unwrap();
        o.set_position(n.pos.0, n.pos.1);
        o.set_rotation(n.rotation);
        o.set_scale_x(n.scale.0);
        o.set_scale_y(n.scale.1);
        o.set_visible(n.visible);
        o.set_mouse_enabled(n.mouse_enabled);
        o.set_mouse_children(n.mouse_children);
        let k = n.parent % (ids.len() + 1);
        let parent = if k == ids.len() { root } else { ids[k] };
        // A non-container parent refuses; the object then stays detached in both stages.
        let _ = stage.add_child(parent, id);
        ids.push(id);
    }
    for (n, &id) in nodes.iter().zip(&ids) {
        if let Some(a) = n.hit_area {
            let area = ids[a % ids.len()];
            stage.get_mut(id).unwrap().set_hit_area(Some(area));
        }
    }
    for kind in [EventType::MouseOver, EventType::MouseOut, EventType::MouseMove] {
        stage.add_event_listener(root, kind, move |log: &mut Log, st, e| {
            log.push((e.kind(), e.target_object(), None));
            // An over listener that moves its target makes the stage look again.
            if kind == EventType::MouseOver
                && let Some(t) = e.target_object().filter(|&t| t != st.root())
                && let Ok(o) = st.get_mut(t)
                && o.x() > 100.0
            {
                o.set_x(o.x() - 7.0);
            }
            Ok(())
        });
    }
    for &id in &ids {
        for kind in [EventType::RollOver, EventType::RollOut] {
            stage.add_event_listener(id, kind, move |log: &mut Log, _st, e| {
                log.push((e.kind(), e.target_object(), Some(id)));
                Ok(())
            });
        }
    }
    ids
}

fn apply(stage: &mut Stage<Log>, ids: &[ObjectId], op: &Op) {
    let pick = |i: usize| ids[i % ids.len()];
    let root = stage.root();
    match *op {
        Op::Move(..) | Op::PointAt(..) => {}
        Op::BringToPointer(n) => {
            let c = pick(n);
            let p = stage.display().mouse_position();
            let at = match stage.parent(c) {
                Ok(Some(parent)) => stage.global_to_local(parent, p),
                _ => Ok(p),
            };
            if let Ok(at) = at {
                let _ = stage.set_position(c, at);
            }
        }
        Op::SetPosition(n, x, y) => {
            let _ = stage.set_position(pick(n), Point::new(x, y));
        }
        Op::SetRotation(n, r) => {
            if let Ok(o) = stage.get_mut(pick(n)) {
                o.set_rotation(r);
            }
        }
        Op::ToggleVisible(n) => {
            if let Ok(o) = stage.get_mut(pick(n)) {
                o.set_visible(!o.visible());
            }
        }
        Op::ToggleMouseEnabled(n) => {
            if let Ok(o) = stage.get_mut(pick(n)) {
                o.set_mouse_enabled(!o.mouse_enabled());
            }
        }
        Op::ToggleMouseChildren(n) => {
            if let Ok(o) = stage.get_mut(pick(n)) {
                o.set_mouse_children(!o.mouse_children());
            }
        }
        Op::Reparent(a, b) => {
            let to = if b % (ids.len() + 1) == ids.len() { root } else { pick(b) };
            let _ = stage.add_child(to, pick(a));
        }
        Op::Remove(n) => {
            let c = pick(n);
            if let Ok(Some(p)) = stage.parent(c) {
                let _ = stage.remove_child(p, c);
            }
        }
        Op::Redraw(n, s) => draw(stage, pick(n), s),
        Op::SetHitArea(a, b) => {
            let area = b.map(pick);
            if let Ok(o) = stage.get_mut(pick(a)) {
                o.set_hit_area(area);
            }
        }
        Op::Dispose(n) => {
            let _ = stage.dispose(pick(n));
        }
        Op::SetChildIndexBottom(n) => {
            let c = pick(n);
            if let Ok(Some(p)) = stage.parent(c) {
                let _ = stage.set_child_index(p, c, 0);
            }
        }
    }
}

/// The pointer positions of a move op: the point, then a step beside it with no change in
/// between, so the indexed stage also answers from a freshly built index.
fn moves(x: f64, y: f64) -> [(f64, f64); 2] {
    [(x, y), (x + 0.5, y - 0.25)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn indexed_pointer_equals_linear_walk(
        nodes in prop::collection::vec(node(), 1..24),
        ops in prop::collection::vec(op(), 1..30),
    ) {
        let mut fast: Stage<Log> = Stage::new(200.0, 200.0);
        let mut slow: Stage<Log> = Stage::new(200.0, 200.0);
        slow.display_mut().set_mouse_index_enabled(false);
        let ids = build(&mut fast, &nodes);
        prop_assert_eq!(&build(&mut slow, &nodes), &ids);
        let (mut fast_log, mut slow_log) = (Log::new(), Log::new());
        for op in &ops {
            apply(&mut fast, &ids, op);
            apply(&mut slow, &ids, op);
            let (x, y) = match *op {
                Op::Move(x, y) => (x, y),
                Op::PointAt(n, dx, dy) => {
                    let at = fast.local_to_global(ids[n % ids.len()], Point::ZERO);
                    let Ok(at) = at.map(|q| Point::new(q.x + dx, q.y + dy)) else { continue };
                    (at.x, at.y)
                }
                _ => continue,
            };
            for (x, y) in moves(x, y) {
                fast.pointer_move(x, y);
                slow.pointer_move(x, y);
                fast.advance_frame(&mut fast_log);
                slow.advance_frame(&mut slow_log);
                // The index forced current must agree too, at this point and at an offset.
                fast.display_mut().rebuild_mouse_index();
                prop_assert!(fast.display().mouse_index_is_current());
                for p in [Point::new(x, y), Point::new(y, x), Point::new(x + 13.0, y + 7.0)] {
                    prop_assert_eq!(
                        fast.display().mouse_target(p),
                        slow.display().mouse_target(p),
                        "target at {:?}", p
                    );
                }
            }
            prop_assert!(!slow.display().mouse_index_is_current());
        }
        prop_assert_eq!(fast_log, slow_log);
    }
}

/// The policy: a change makes the index stale at once; the first query after it walks, the
/// second rebuilds; queries on an unchanged tree keep using it.
#[test]
fn index_is_rebuilt_only_after_changes() {
    let mut stage: Stage<()> = Stage::new(200.0, 200.0);
    let root = stage.root();
    let s = stage.create_sprite();
    let g = stage.get_mut(s).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(0.0, 0.0, 50.0, 50.0);
    g.end_fill();
    stage.add_child(root, s).unwrap();
    let ask = |stage: &mut Stage<()>, x: f64| {
        stage.display_mut().update_mouse_index();
        stage.display().mouse_target(Point::new(x, 10.0))
    };
    assert_eq!(ask(&mut stage, 10.0), s);
    assert!(!stage.display().mouse_index_is_current(), "one query after a change walks");
    assert_eq!(ask(&mut stage, 10.0), s);
    assert!(stage.display().mouse_index_is_current(), "the second one builds");
    assert_eq!(ask(&mut stage, 60.0), root);
    assert_eq!(ask(&mut stage, 10.0), s);
    assert!(stage.display().mouse_index_is_current(), "queries alone change nothing");
    // Moving the sprite must be seen, though nothing told the index directly.
    stage.get_mut(s).unwrap().set_x(100.0);
    assert!(!stage.display().mouse_index_is_current());
    assert_eq!(ask(&mut stage, 120.0), s);
    assert_eq!(ask(&mut stage, 10.0), root);
    assert!(stage.display().mouse_index_is_current());
    assert_eq!(ask(&mut stage, 10.0), root);
    // A new child on top, through a container method, is seen as well.
    let top = stage.create_sprite();
    let g = stage.get_mut(top).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(100.0, 0.0, 50.0, 50.0);
    g.end_fill();
    // The last build answered one query before `get_mut(top)`, so it did not pay: this tree
    // needs 4 queries to be indexed, and the 2 after that make the build pay off.
    for _ in 0..6 {
        assert_eq!(ask(&mut stage, 120.0), s);
    }
    assert!(stage.display().mouse_index_is_current());
    stage.add_child(root, top).unwrap();
    assert!(!stage.display().mouse_index_is_current());
    assert_eq!(ask(&mut stage, 120.0), top);
    assert_eq!(ask(&mut stage, 120.0), top);
    assert!(stage.display().mouse_index_is_current());
    stage.display_mut().set_mouse_index_enabled(false);
    assert_eq!(ask(&mut stage, 120.0), top);
    assert_eq!(ask(&mut stage, 120.0), top);
    assert!(!stage.display().mouse_index_is_current(), "disabled: always the walk");
}

/// A scene that changes between every two queries (a pointer move and the frame's hover
/// check, say) wastes one build, then backs off and walks instead; once it holds still, it is
/// indexed again.
#[test]
fn index_backs_off_when_builds_do_not_pay() {
    let mut stage: Stage<()> = Stage::new(200.0, 200.0);
    let root = stage.root();
    let s = stage.create_sprite();
    let g = stage.get_mut(s).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(0.0, 0.0, 50.0, 50.0);
    g.end_fill();
    stage.add_child(root, s).unwrap();
    let mut built = Vec::new();
    for frame in 0..8 {
        stage.get_mut(s).unwrap().set_x(f64::from(frame));
        for _ in 0..2 {
            stage.display_mut().update_mouse_index();
            assert_eq!(stage.display().mouse_target(Point::new(40.0, 10.0)), s);
        }
        built.push(stage.display().mouse_index_is_current());
    }
    assert_eq!(built, [true, false, false, false, false, false, false, false]);
    // Holding still: with the last frame's two queries, two more reach the backed-off count
    // of 4 and build it; later ones use it.
    let mut current = Vec::new();
    for _ in 0..6 {
        stage.display_mut().update_mouse_index();
        assert_eq!(stage.display().mouse_target(Point::new(40.0, 10.0)), s);
        current.push(stage.display().mouse_index_is_current());
    }
    assert_eq!(current, [false, true, true, true, true, true]);
}

/// A huge backdrop under many small sprites goes to the always-tested list and still loses
/// to the sprites on top of it, and wins where none is.
#[test]
fn backdrop_and_far_objects() {
    let mut stage: Stage<()> = Stage::new(400.0, 400.0);
    let root = stage.root();
    let back = stage.create_sprite();
    let g = stage.get_mut(back).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(-5000.0, -5000.0, 10000.0, 10000.0);
    g.end_fill();
    stage.add_child(root, back).unwrap();
    let mut small = Vec::new();
    for i in 0..400 {
        let s = stage.create_sprite();
        let o = stage.get_mut(s).unwrap();
        o.graphics_mut().begin_fill(0, 1.0);
        o.graphics_mut().draw_circle(0.0, 0.0, 4.0);
        o.graphics_mut().end_fill();
        o.set_position(f64::from(i % 20) * 10.0 + 5.0, f64::from(i / 20) * 10.0 + 5.0);
        stage.add_child(root, s).unwrap();
        small.push(s);
    }
    // One object very far away stretches the grid; answers must not change.
    let far = stage.create_sprite();
    let o = stage.get_mut(far).unwrap();
    o.graphics_mut().begin_fill(0, 1.0);
    o.graphics_mut().draw_rect(0.0, 0.0, 10.0, 10.0);
    o.graphics_mut().end_fill();
    o.set_position(1.0e7, 1.0e7);
    stage.add_child(root, far).unwrap();
    stage.display_mut().rebuild_mouse_index();
    let d = stage.display();
    assert_eq!(d.mouse_target(Point::new(5.0, 5.0)), small[0]);
    assert_eq!(d.mouse_target(Point::new(10.0, 10.0)), back, "between circles");
    assert_eq!(d.mouse_target(Point::new(-4000.0, 0.0)), back);
    assert_eq!(d.mouse_target(Point::new(1.0e7 + 5.0, 1.0e7 + 5.0)), far);
    assert_eq!(d.mouse_target(Point::new(6000.0, 0.0)), root);
    assert_eq!(d.mouse_target(Point::new(f64::NAN, 0.0)), root);
}
