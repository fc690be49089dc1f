//! The display list against the book's facts (chapters 2 and 9) and Flash's
//! container errors.

use kinetica_core::display::{
    BitmapId, DisplayError, DisplayList, ObjectId, ObjectKind, PixelSnap,
};
use kinetica_core::geom::{Matrix, Point, Rectangle};

fn list() -> DisplayList {
    let mut l = DisplayList::new();
    l.set_pixel_snap(PixelSnap::Exact);
    l
}

/// The book's Ball: a filled circle of radius `r` centred on the registration point.
fn ball(l: &mut DisplayList, r: f64, x: f64, y: f64) -> ObjectId {
    let b = l.create_sprite();
    let o = l.get_mut(b).unwrap();
    o.graphics_mut().begin_fill(0xFF0000, 1.0);
    o.graphics_mut().draw_circle(0.0, 0.0, r);
    o.graphics_mut().end_fill();
    o.set_position(x, y);
    b
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn t35_new_sprite_is_detached_at_origin() {
    let mut l = list();
    let s = l.create_sprite();
    let o = l.get(s).unwrap();
    assert_eq!(o.parent(), None);
    assert_eq!((o.x(), o.y()), (0.0, 0.0));
    assert!(!l.is_on_stage(s).unwrap());
    assert_eq!(o.kind(), ObjectKind::Sprite);
}

#[test]
fn t36_reparenting_jumps_by_the_parents_offset() {
    let mut l = list();
    let root = l.root();
    let (p1, p2) = (l.create_sprite(), l.create_sprite());
    l.get_mut(p1).unwrap().set_position(60.0, 60.0);
    l.get_mut(p2).unwrap().set_position(170.0, 60.0);
    l.add_child(root, p1).unwrap();
    l.add_child(root, p2).unwrap();
    let b = ball(&mut l, 40.0, 0.0, 0.0);
    l.add_child(p1, b).unwrap();
    let version = l.get(b).unwrap().graphics().version();
    assert_eq!(l.local_to_global(b, Point::ZERO).unwrap(), Point::new(60.0, 60.0));
    l.add_child(p2, b).unwrap();
    assert_eq!(l.local_to_global(b, Point::ZERO).unwrap(), Point::new(170.0, 60.0));
    assert_eq!(l.num_children(p1).unwrap(), 0);
    assert_eq!(l.num_children(p2).unwrap(), 1);
    assert_eq!(l.parent(b).unwrap(), Some(p2));
    assert_eq!(l.get(b).unwrap().graphics().version(), version);
    assert_eq!((l.get(b).unwrap().x(), l.get(b).unwrap().y()), (0.0, 0.0));
}

#[test]
fn t37_remove_then_add_keeps_state() {
    let mut l = list();
    let root = l.root();
    let b = ball(&mut l, 10.0, 33.0, 44.0);
    l.get_mut(b).unwrap().set_alpha(0.25);
    l.add_child(root, b).unwrap();
    let before = l.get(b).unwrap().graphics().version();
    l.remove_child(root, b).unwrap();
    assert!(!l.is_on_stage(b).unwrap());
    l.add_child(root, b).unwrap();
    let o = l.get(b).unwrap();
    assert_eq!((o.x(), o.y(), o.alpha()), (33.0, 44.0, 0.25));
    assert_eq!(o.graphics().version(), before);
    assert!(!o.graphics().is_empty());
}

#[test]
fn t38_mouse_x_in_a_child() {
    let mut l = list();
    let root = l.root();
    let s = l.create_sprite();
    l.get_mut(s).unwrap().set_position(100.0, 100.0);
    l.add_child(root, s).unwrap();
    l.set_mouse_position(Point::new(150.0, 250.0));
    assert_eq!((l.mouse_x(root).unwrap(), l.mouse_y(root).unwrap()), (150.0, 250.0));
    assert_eq!((l.mouse_x(s).unwrap(), l.mouse_y(s).unwrap()), (50.0, 150.0));
    // Full inverse transform: rotated and scaled, the local axes turn with the sprite.
    l.get_mut(s).unwrap().set_rotation(90.0);
    l.get_mut(s).unwrap().set_scale_x(2.0);
    let (mx, my) = (l.mouse_x(s).unwrap(), l.mouse_y(s).unwrap());
    assert!(close(mx, 75.0) && close(my, -50.0), "{mx} {my}");
    l.get_mut(s).unwrap().set_scale_x(0.0);
    assert_eq!(l.mouse_x(s), Err(DisplayError::NotInvertible));
}

#[test]
fn local_global_round_trip_through_nested_transforms() {
    let mut l = list();
    let root = l.root();
    let a = l.create_sprite();
    let b = l.create_sprite();
    l.add_child(root, a).unwrap();
    l.add_child(a, b).unwrap();
    let ao = l.get_mut(a).unwrap();
    ao.set_position(50.0, 20.0);
    ao.set_rotation(30.0);
    ao.set_scale_y(1.5);
    l.get_mut(b).unwrap().set_position(10.0, -5.0);
    l.get_mut(b).unwrap().set_rotation(-45.0);
    let p = Point::new(3.0, 7.0);
    let g = l.local_to_global(b, p).unwrap();
    let back = l.global_to_local(b, g).unwrap();
    assert!(close(back.x, p.x) && close(back.y, p.y));
    let m = l.concatenated_matrix(b).unwrap();
    let expect = l.matrix(b).unwrap().then(&l.matrix(a).unwrap());
    assert_eq!(m, expect);
}

#[test]
fn ch10_book_rotation_equals_local_to_global() {
    // the book's forward coordinate rotation plus the line's (x, y) is
    // localToGlobal for an unscaled line under an identity parent.
    let mut l = list();
    let root = l.root();
    let line = l.create_sprite();
    l.add_child(root, line).unwrap();
    l.get_mut(line).unwrap().set_position(50.0, 200.0);
    l.get_mut(line).unwrap().set_rotation(30.0);
    let (x1, y1) = (40.0, -10.0);
    let a = 30f64.to_radians();
    let book = Point::new(x1 * a.cos() - y1 * a.sin() + 50.0, y1 * a.cos() + x1 * a.sin() + 200.0);
    let g = l.local_to_global(line, Point::new(x1, y1)).unwrap();
    assert!(close(g.x, book.x) && close(g.y, book.y));
}

#[test]
fn ch09_bounds_and_hit_tests() {
    let mut l = list();
    let root = l.root();
    let b1 = ball(&mut l, 40.0, 275.0, 200.0);
    let b2 = ball(&mut l, 40.0, 335.0, 260.0);
    l.add_child(root, b1).unwrap();
    l.add_child(root, b2).unwrap();
    // The diagonal false positive: AABBs overlap, circles do not.
    assert!(l.hit_test_object(b1, b2).unwrap());
    // Touching AABBs count (inclusive).
    l.get_mut(b2).unwrap().set_position(355.0, 200.0);
    assert!(l.hit_test_object(b1, b2).unwrap());
    l.get_mut(b2).unwrap().set_position(355.5, 200.0);
    assert!(!l.hit_test_object(b1, b2).unwrap());
    // hitTestPoint with and without shapeFlag.
    assert!(l.hit_test_point(b1, 305.0, 230.0, false).unwrap());
    assert!(!l.hit_test_point(b1, 305.0, 230.0, true).unwrap());
    assert!(l.hit_test_point(b1, 280.0, 205.0, false).unwrap());
    assert!(l.hit_test_point(b1, 280.0, 205.0, true).unwrap());
    assert!(!l.hit_test_point(b1, 320.0, 200.0, false).unwrap());
    assert!(!l.hit_test_point(b1, 320.0, 200.0, true).unwrap());
    // getBounds(self) and height.
    let r = l.get_bounds(b1, b1).unwrap();
    // (The drawn circle's extremes carry 1 ulp of trig noise, hence the tolerance.)
    for (got, want) in [(r.left(), -40.0), (r.right(), 40.0), (r.top(), -40.0), (r.bottom(), 40.0)]
    {
        assert!(close(got, want), "{r:?}");
    }
    assert!(close(l.height(b1).unwrap(), 80.0));
    let w = l.get_bounds(b1, root).unwrap();
    assert!(
        close(w.x, 235.0) && close(w.y, 160.0) && close(w.width, 80.0) && close(w.height, 80.0)
    );
    // Invisible objects still hit in hitTestPoint; detached ones never do with shapeFlag.
    l.get_mut(b1).unwrap().set_visible(false);
    assert!(l.hit_test_point(b1, 280.0, 205.0, true).unwrap());
    l.remove_child(root, b1).unwrap();
    assert!(!l.hit_test_point(b1, 280.0, 205.0, true).unwrap());
    // An empty object hits nothing.
    let empty = l.create_sprite();
    l.add_child(root, empty).unwrap();
    assert!(!l.hit_test_object(empty, b2).unwrap());
    assert_eq!(l.get_bounds(empty, root).unwrap(), Rectangle::default());
}

#[test]
fn bounds_of_containers_and_rotation() {
    let mut l = list();
    let root = l.root();
    let c = l.create_sprite();
    l.add_child(root, c).unwrap();
    let a = l.create_shape();
    let g = l.get_mut(a).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(0.0, 0.0, 20.0, 10.0);
    g.end_fill();
    l.add_child(c, a).unwrap();
    let b = ball(&mut l, 5.0, 100.0, 0.0);
    l.add_child(c, b).unwrap();
    assert_eq!(l.get_bounds(c, c).unwrap(), Rectangle::new(0.0, -5.0, 105.0, 15.0));
    assert_eq!(l.width(c).unwrap(), 105.0);
    // Rotation: the loose box around the rotated local box.
    l.get_mut(a).unwrap().set_rotation(90.0);
    let r = l.get_bounds(a, c).unwrap();
    assert!(close(r.x, -10.0) && close(r.width, 10.0) && close(r.height, 20.0), "{r:?}");
    // get_rect excludes strokes, get_bounds includes them.
    let s = l.create_shape();
    let g = l.get_mut(s).unwrap().graphics_mut();
    g.line_style(4.0, 0, 1.0);
    g.move_to(0.0, 0.0);
    g.line_to(100.0, 0.0);
    l.add_child(root, s).unwrap();
    let with = l.get_bounds(s, s).unwrap();
    let without = l.get_rect(s, s).unwrap();
    assert!(with.width > without.width && with.height > without.height);
    assert_eq!(without.height, 0.0);
}

#[test]
fn width_and_height_setters_rescale() {
    let mut l = list();
    let b = ball(&mut l, 40.0, 0.0, 0.0);
    l.set_width(b, 160.0).unwrap();
    assert_eq!(l.get(b).unwrap().scale_x(), 2.0);
    assert_eq!(l.get(b).unwrap().scale_y(), 1.0);
    assert_eq!(l.width(b).unwrap(), 160.0);
    l.set_height(b, 40.0).unwrap();
    assert_eq!(l.get(b).unwrap().scale_y(), 0.5);
    // Mirrored objects keep their sign.
    l.get_mut(b).unwrap().set_scale_x(-1.0);
    l.set_width(b, 240.0).unwrap();
    assert_eq!(l.get(b).unwrap().scale_x(), -3.0);
    // Rotated 90°: width comes from the local height, so scale_y changes.
    l.get_mut(b).unwrap().set_rotation(90.0);
    l.set_width(b, 80.0).unwrap();
    assert!(close(l.width(b).unwrap(), 80.0), "{}", l.width(b).unwrap());
    // Bad values and empty objects are no-ops.
    let before = l.get(b).unwrap().scale_y();
    l.set_width(b, f64::NAN).unwrap();
    l.set_width(b, -5.0).unwrap();
    assert_eq!(l.get(b).unwrap().scale_y(), before);
    let e = l.create_sprite();
    l.set_width(e, 50.0).unwrap();
    assert_eq!(l.get(e).unwrap().scale_x(), 1.0);
}

#[test]
fn transform_matrix_assignment() {
    // after transform.matrix = (cos a, sin a, −sin a, cos a, 275, 200).
    let mut l = list();
    let s = l.create_sprite();
    let a = 200f64.to_radians();
    l.set_matrix(s, Matrix::new(a.cos(), a.sin(), -a.sin(), a.cos(), 275.0, 200.0)).unwrap();
    let o = l.get(s).unwrap();
    assert_eq!((o.x(), o.y()), (275.0, 200.0));
    assert!(close(o.rotation(), -160.0));
    assert!(close(o.scale_x(), 1.0) && close(o.scale_y(), 1.0));
}

#[test]
fn twips_are_per_stage_and_switchable() {
    // twips mode: easing 0.5 toward 100 stalls at 99.95 from the 11th step.
    let mut l = DisplayList::new();
    let s = l.create_sprite();
    let mut trace = Vec::new();
    for _ in 0..20 {
        let x = l.get(s).unwrap().x();
        l.get_mut(s).unwrap().set_x(x + (100.0 - x) * 0.5);
        trace.push(l.get(s).unwrap().x());
    }
    assert_eq!(&trace[..5], &[50.0, 75.0, 87.5, 93.75, 96.85000000000001]);
    assert_eq!(trace[10], 99.95);
    assert_eq!(trace[19], 99.95);
    l.set_pixel_snap(PixelSnap::Exact);
    l.get_mut(s).unwrap().set_x(99.975);
    assert_eq!(l.get(s).unwrap().x(), 99.975);
    // Objects created later follow the stage's mode too.
    let t = l.create_sprite();
    assert_eq!(l.get(t).unwrap().pixel_snap(), PixelSnap::Exact);
}

#[test]
fn container_method_errors() {
    let mut l = list();
    let root = l.root();
    let p = l.create_sprite();
    let c = l.create_sprite();
    let other = l.create_sprite();
    let shape = l.create_shape();
    l.add_child(root, p).unwrap();
    l.add_child(p, c).unwrap();

    // add_child / add_child_at
    assert_eq!(l.add_child(p, p), Err(DisplayError::AddToSelf));
    assert_eq!(l.add_child(c, p), Err(DisplayError::AddAncestor));
    assert_eq!(l.add_child(c, root), Err(DisplayError::AddStage));
    assert_eq!(l.add_child(shape, other), Err(DisplayError::NotAContainer));
    assert_eq!(
        l.add_child_at(p, other, 2),
        Err(DisplayError::IndexOutOfRange { index: 2, len: 2 })
    );
    assert_eq!(l.add_child_at(p, c, 1), Err(DisplayError::IndexOutOfRange { index: 1, len: 1 }));
    l.add_child_at(p, other, 0).unwrap();
    assert_eq!(l.get(p).unwrap().children(), &[other, c]);
    assert_eq!(l.create(ObjectKind::Stage), Err(DisplayError::AddStage));

    // remove_child / remove_child_at / remove_children
    assert_eq!(l.remove_child(root, c), Err(DisplayError::NotAChild));
    assert_eq!(l.remove_child(shape, c), Err(DisplayError::NotAContainer));
    assert_eq!(l.remove_child_at(p, 5), Err(DisplayError::IndexOutOfRange { index: 5, len: 2 }));
    assert_eq!(l.remove_children(p, 0..3), Err(DisplayError::IndexOutOfRange { index: 2, len: 2 }));
    #[allow(clippy::reversed_empty_ranges)]
    let reversed = l.remove_children(p, 2..1);
    assert!(reversed.is_err());
    assert_eq!(l.remove_children(p, 1..1).unwrap(), vec![]);

    // get_child_at / by name / index
    assert_eq!(l.get_child_at(p, 2), Err(DisplayError::IndexOutOfRange { index: 2, len: 2 }));
    assert_eq!(l.get_child_at(shape, 0), Err(DisplayError::NotAContainer));
    l.get_mut(c).unwrap().set_name("ball");
    assert_eq!(l.get_child_by_name(p, "ball").unwrap(), Some(c));
    assert_eq!(l.get_child_by_name(p, "nope").unwrap(), None);
    assert_eq!(l.get_child_by_name(shape, "ball"), Err(DisplayError::NotAContainer));
    assert_eq!(l.get_objects_under_point(shape, Point::ZERO), Err(DisplayError::NotAContainer));
    l.get_mut(p).unwrap().set_scale_x(0.0);
    assert_eq!(l.get_objects_under_point(p, Point::ZERO), Err(DisplayError::NotInvertible));
    l.get_mut(p).unwrap().set_scale_x(1.0);
    assert_eq!(l.get_child_index(root, c), Err(DisplayError::NotAChild));

    // set_child_index / swaps
    assert_eq!(l.set_child_index(p, c, 2), Err(DisplayError::IndexOutOfRange { index: 2, len: 2 }));
    assert_eq!(l.set_child_index(p, shape, 0), Err(DisplayError::NotAChild));
    assert_eq!(l.swap_children(p, c, shape), Err(DisplayError::NotAChild));
    assert_eq!(
        l.swap_children_at(p, 0, 9),
        Err(DisplayError::IndexOutOfRange { index: 9, len: 2 })
    );
    l.swap_children_at(p, 0, 1).unwrap();
    assert_eq!(l.get(p).unwrap().children(), &[c, other]);
    l.swap_children(p, c, other).unwrap();
    assert_eq!(l.get(p).unwrap().children(), &[other, c]);

    // contains
    assert!(l.contains(root, c).unwrap());
    assert!(l.contains(p, p).unwrap());
    assert!(!l.contains(c, p).unwrap());
    assert_eq!(l.contains(shape, c), Err(DisplayError::NotAContainer));

    // stale ids everywhere
    let gone = l.create_sprite();
    l.dispose(gone).unwrap();
    assert_eq!(l.get(gone).map(|_| ()), Err(DisplayError::StaleId));
    assert_eq!(l.add_child(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.add_child(gone, c), Err(DisplayError::StaleId));
    assert_eq!(l.remove_child(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.num_children(gone), Err(DisplayError::StaleId));
    assert_eq!(l.get_child_index(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.contains(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.mouse_x(gone), Err(DisplayError::StaleId));
    assert_eq!(l.get_bounds(gone, root), Err(DisplayError::StaleId));
    assert_eq!(l.get_bounds(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.get_child_by_name(gone, "x"), Err(DisplayError::StaleId));
    assert_eq!(l.get_objects_under_point(gone, Point::ZERO), Err(DisplayError::StaleId));
    assert_eq!(l.remove_children(gone, ..), Err(DisplayError::StaleId));
    assert_eq!(l.set_child_index(p, gone, 0), Err(DisplayError::StaleId));
    assert_eq!(l.swap_children_at(gone, 0, 0), Err(DisplayError::StaleId));
    assert_eq!(l.hit_test_object(p, gone), Err(DisplayError::StaleId));
    assert_eq!(l.hit_test_point(gone, 0.0, 0.0, true), Err(DisplayError::StaleId));
    assert_eq!(l.set_width(gone, 1.0), Err(DisplayError::StaleId));
    assert_eq!(l.dispose(gone), Err(DisplayError::StaleId));
    assert_eq!(l.dispose(root), Err(DisplayError::DisposeStage));
    // every error has a message that names the problem
    for e in [DisplayError::AddAncestor, DisplayError::StaleId, DisplayError::NotAChild] {
        assert!(e.to_string().len() > 20);
    }
    assert!(DisplayError::IndexOutOfRange { index: 3, len: 2 }.to_string().contains('3'));
}

#[test]
fn add_child_moves_and_readding_goes_on_top() {
    let mut l = list();
    let root = l.root();
    let ids: Vec<ObjectId> = (0..3).map(|_| l.create_sprite()).collect();
    for &i in &ids {
        l.add_child(root, i).unwrap();
    }
    l.add_child(root, ids[0]).unwrap();
    assert_eq!(l.get(root).unwrap().children(), &[ids[1], ids[2], ids[0]]);
    let removed = l.remove_children(root, ..).unwrap();
    assert_eq!(removed.len(), 3);
    assert_eq!(l.num_children(root).unwrap(), 0);
    assert!(ids.iter().all(|&i| l.parent(i).unwrap().is_none()));
}

#[test]
fn set_child_index_z_sort_like_chapter_15() {
    let mut l = list();
    let root = l.root();
    let ids: Vec<ObjectId> = (0..50).map(|_| l.create_sprite()).collect();
    for &i in &ids {
        l.add_child(root, i).unwrap();
    }
    // A scrambled depth per object; sort farthest first and set indices in order.
    let depth = |k: usize| ((k * 37) % 50) as f64;
    let mut sorted: Vec<(usize, ObjectId)> = ids.iter().copied().enumerate().collect();
    sorted.sort_by(|a, b| depth(b.0).total_cmp(&depth(a.0)));
    for (i, &(_, id)) in sorted.iter().enumerate() {
        l.set_child_index(root, id, i).unwrap();
    }
    let order: Vec<ObjectId> = sorted.iter().map(|s| s.1).collect();
    assert_eq!(l.get(root).unwrap().children(), order.as_slice());
}

#[test]
fn dispose_takes_the_branch() {
    let mut l = list();
    let root = l.root();
    let p = l.create_sprite();
    let c = l.create_sprite();
    l.add_child(root, p).unwrap();
    l.add_child(p, c).unwrap();
    let gone = l.dispose(p).unwrap();
    assert_eq!(gone, vec![p, c]);
    assert!(!l.is_alive(c));
    assert_eq!(l.num_children(root).unwrap(), 0);
}

#[test]
fn objects_under_point_in_render_order() {
    let mut l = list();
    let root = l.root();
    let a = ball(&mut l, 20.0, 100.0, 100.0);
    let b = ball(&mut l, 20.0, 110.0, 100.0);
    let far = ball(&mut l, 5.0, 300.0, 300.0);
    l.add_child(root, a).unwrap();
    l.add_child(root, b).unwrap();
    l.add_child(root, far).unwrap();
    assert_eq!(l.get_objects_under_point(root, Point::new(105.0, 100.0)).unwrap(), vec![a, b]);
    l.get_mut(a).unwrap().set_visible(false);
    assert_eq!(l.get_objects_under_point(root, Point::new(105.0, 100.0)).unwrap(), vec![b]);
}

#[test]
fn mouse_target_rules() {
    let mut l = list();
    let root = l.root();
    let parent = l.create_sprite();
    l.add_child(root, parent).unwrap();
    let child = ball(&mut l, 20.0, 100.0, 100.0);
    l.add_child(parent, child).unwrap();
    let p = Point::new(100.0, 100.0);
    assert_eq!(l.mouse_target(p), child);
    assert_eq!(l.mouse_target(Point::new(400.0, 10.0)), root);
    l.get_mut(parent).unwrap().set_mouse_children(false);
    assert_eq!(l.mouse_target(p), parent);
    l.get_mut(parent).unwrap().set_mouse_children(true);
    l.get_mut(child).unwrap().set_mouse_enabled(false);
    assert_eq!(l.mouse_target(p), root, "a disabled sprite lets the pointer through");
    l.get_mut(child).unwrap().set_mouse_enabled(true);
    l.get_mut(child).unwrap().set_visible(false);
    assert_eq!(l.mouse_target(p), root);
    l.get_mut(child).unwrap().set_visible(true);
    // A Shape is part of its container's content.
    let shape = l.create_shape();
    let g = l.get_mut(shape).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(200.0, 200.0, 10.0, 10.0);
    g.end_fill();
    l.add_child(parent, shape).unwrap();
    assert_eq!(l.mouse_target(Point::new(205.0, 205.0)), parent);
    // hit_area replaces the sprite's own shape.
    let area = ball(&mut l, 10.0, 400.0, 300.0);
    l.add_child(root, area).unwrap();
    l.get_mut(area).unwrap().set_mouse_enabled(false);
    l.get_mut(child).unwrap().set_hit_area(Some(area));
    assert_eq!(l.mouse_target(Point::new(400.0, 300.0)), child);
    assert_eq!(l.mouse_target(p), root);
}

#[test]
fn a_tree_100000_deep() {
    let mut l = list();
    let mut parent = l.root();
    let mut last = parent;
    for _ in 0..100_000 {
        let s = l.create_sprite();
        l.get_mut(s).unwrap().set_x(1.0);
        l.add_child(parent, s).unwrap();
        parent = s;
        last = s;
    }
    let g = l.get_mut(last).unwrap().graphics_mut();
    g.begin_fill(0, 1.0);
    g.draw_rect(0.0, 0.0, 10.0, 10.0);
    g.end_fill();
    let root = l.root();
    assert!(l.is_on_stage(last).unwrap());
    assert_eq!(l.local_to_global(last, Point::ZERO).unwrap(), Point::new(100_000.0, 0.0));
    let top = l.get_child_at(root, 0).unwrap();
    assert_eq!(l.get_bounds(top, root).unwrap(), Rectangle::new(100_000.0, 0.0, 10.0, 10.0));
    assert!(l.hit_test_point(top, 100_005.0, 5.0, true).unwrap());
    assert_eq!(l.mouse_target(Point::new(100_005.0, 5.0)), last);
    assert_eq!(l.subtree(top).unwrap().len(), 100_000);
    assert!(l.contains(top, last).unwrap());
    assert_eq!(l.add_child(last, top), Err(DisplayError::AddAncestor));
    let gone = l.dispose(top).unwrap();
    assert_eq!(gone.len(), 100_000);
    assert_eq!(l.len(), 1);
}

#[test]
fn one_hundred_thousand_siblings() {
    let mut l = list();
    let root = l.root();
    let c = l.create_sprite();
    l.add_child(root, c).unwrap();
    let mut ids = Vec::with_capacity(100_000);
    for i in 0..100_000 {
        let s = l.create_shape();
        let g = l.get_mut(s).unwrap().graphics_mut();
        g.begin_fill(0, 1.0);
        g.draw_rect(0.0, 0.0, 1.0, 1.0);
        g.end_fill();
        l.get_mut(s).unwrap().set_x(i as f64);
        l.add_child(c, s).unwrap();
        ids.push(s);
    }
    assert_eq!(l.num_children(c).unwrap(), 100_000);
    assert_eq!(l.get_bounds(c, root).unwrap(), Rectangle::new(0.0, 0.0, 100_000.0, 1.0));
    assert_eq!(l.get_child_index(c, ids[99_999]).unwrap(), 99_999);
    l.set_child_index(c, ids[0], 99_999).unwrap();
    assert_eq!(l.get_child_at(c, 99_999).unwrap(), ids[0]);
    assert_eq!(l.mouse_target(Point::new(50_000.5, 0.5)), c);
    assert_eq!(l.remove_children(c, ..).unwrap().len(), 100_000);
}

#[test]
fn bitmaps_are_boxes_and_not_containers() {
    use kinetica_core::display::BitmapRef;
    let mut l = list();
    let root = l.root();
    let bm = l.create_bitmap(BitmapRef::new(BitmapId(7), 40, 30));
    l.add_child(root, bm).unwrap();
    l.get_mut(bm).unwrap().set_position(10.0, 20.0);
    assert_eq!(l.get_bounds(bm, root).unwrap(), Rectangle::new(10.0, 20.0, 40.0, 30.0));
    assert!(l.hit_test_point(bm, 49.0, 49.0, true).unwrap());
    assert!(!l.hit_test_point(bm, 51.0, 49.0, true).unwrap());
    let s = l.create_sprite();
    assert_eq!(l.add_child(bm, s), Err(DisplayError::NotAContainer));
    // Not interactive: a click on it goes to its container (here the stage).
    assert_eq!(l.mouse_target(Point::new(20.0, 30.0)), root);
    assert_eq!(l.get(bm).unwrap().bitmap().map(|b| b.id), Some(BitmapId(7)));
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    #[derive(Debug, Clone)]
    enum Op {
        Add(usize, usize),
        AddAt(usize, usize, usize),
        Remove(usize, usize),
        SetIndex(usize, usize, usize),
        Swap(usize, usize, usize),
    }

    fn op() -> impl Strategy<Value = Op> {
        prop_oneof![
            (0..9usize, 0..9usize).prop_map(|(a, b)| Op::Add(a, b)),
            (0..9usize, 0..9usize, 0..6usize).prop_map(|(a, b, i)| Op::AddAt(a, b, i)),
            (0..9usize, 0..9usize).prop_map(|(a, b)| Op::Remove(a, b)),
            (0..9usize, 0..9usize, 0..6usize).prop_map(|(a, b, i)| Op::SetIndex(a, b, i)),
            (0..9usize, 0..9usize, 0..9usize).prop_map(|(a, b, c)| Op::Swap(a, b, c)),
        ]
    }

    proptest! {
        /// Whatever sequence of container calls runs (errors included), the tree stays a
        /// tree: parent links match child lists, nobody appears twice, no cycles.
        #[test]
        fn container_calls_keep_a_tree(ops in proptest::collection::vec(op(), 1..60)) {
            let mut l = list();
            let mut ids = vec![l.root()];
            for _ in 0..8 {
                ids.push(l.create_sprite());
            }
            for o in ops {
                let _ = match o {
                    Op::Add(a, b) => l.add_child(ids[a], ids[b]),
                    Op::AddAt(a, b, i) => l.add_child_at(ids[a], ids[b], i),
                    Op::Remove(a, b) => l.remove_child(ids[a], ids[b]),
                    Op::SetIndex(a, b, i) => l.set_child_index(ids[a], ids[b], i),
                    Op::Swap(a, b, c) => l.swap_children(ids[a], ids[b], ids[c]),
                };
            }
            let mut seen = std::collections::HashSet::new();
            for &p in &ids {
                for &c in l.get(p).unwrap().children() {
                    prop_assert_eq!(l.parent(c).unwrap(), Some(p));
                    prop_assert!(seen.insert(c), "child listed twice");
                }
            }
            for &c in &ids[1..] {
                if let Some(p) = l.parent(c).unwrap() {
                    prop_assert!(l.get(p).unwrap().children().contains(&c));
                }
                prop_assert!(!l.ancestors(c).unwrap().contains(&c), "cycle");
            }
        }

        /// global_to_local undoes local_to_global through any invertible nesting.
        #[test]
        fn local_global_round_trip(
            xs in proptest::collection::vec((-500.0..500.0f64, -500.0..500.0f64, -720.0..720.0f64, 0.1..4.0f64, 0.1..4.0f64), 1..6),
            px in -100.0..100.0f64, py in -100.0..100.0f64,
        ) {
            let mut l = list();
            let mut parent = l.root();
            for (x, y, r, sx, sy) in xs {
                let s = l.create_sprite();
                let o = l.get_mut(s).unwrap();
                o.set_position(x, y);
                o.set_rotation(r);
                o.set_scale_x(sx);
                o.set_scale_y(sy);
                l.add_child(parent, s).unwrap();
                parent = s;
            }
            let g = l.local_to_global(parent, Point::new(px, py)).unwrap();
            let back = l.global_to_local(parent, g).unwrap();
            prop_assert!((back.x - px).abs() < 1e-6 && (back.y - py).abs() < 1e-6);
            prop_assert!(l.get(parent).unwrap().rotation() > -180.0 && l.get(parent).unwrap().rotation() <= 180.0);
        }
    }
}

/// Every number a reader of `id` can get: position, scales, size and bounds.
fn readings(l: &DisplayList, id: ObjectId) -> Vec<f64> {
    let o = l.get(id).unwrap();
    let b = l.get_bounds(id, l.root()).unwrap();
    vec![
        o.x(),
        o.y(),
        o.scale_x(),
        o.scale_y(),
        l.width(id).unwrap(),
        l.height(id).unwrap(),
        b.x,
        b.y,
        b.width,
        b.height,
    ]
}

#[test]
fn extreme_setters_clamp_so_no_reading_is_nan_or_infinite() {
    use kinetica_core::display::{MAX_COORDINATE, MAX_SCALE};
    for snap in [PixelSnap::Exact, PixelSnap::Twips] {
        let mut l = DisplayList::new();
        l.set_pixel_snap(snap);
        let root = l.root();
        let b = ball(&mut l, 10.0, 0.0, 0.0);
        l.add_child(root, b).unwrap();
        let o = l.get_mut(b).unwrap();
        o.set_x(1e307);
        o.set_y(-f64::MAX);
        // Twips read back as `twips × 0.05`, a hair off the limit.
        assert!((o.x() - MAX_COORDINATE).abs() < 1e-6, "{}", o.x());
        assert!((o.y() + MAX_COORDINATE).abs() < 1e-6, "{}", o.y());
        o.set_scale_x(f64::MAX);
        o.set_scale_y(-f64::MAX);
        assert_eq!((o.scale_x(), o.scale_y()), (MAX_SCALE, -MAX_SCALE));
        assert!(readings(&l, b).iter().all(|v| v.is_finite()), "{snap:?}: {:?}", readings(&l, b));
        let o = l.get_mut(b).unwrap();
        o.set_matrix(Matrix::new(f64::MAX, f64::MAX, -f64::MAX, f64::MAX, f64::MAX, 1.0));
        assert!(readings(&l, b).iter().all(|v| v.is_finite()), "{snap:?}: {:?}", readings(&l, b));
        // A hairline-thin shape stretched to 1e308 px would need an infinite scale.
        let thin = l.create_sprite();
        l.add_child(root, thin).unwrap();
        let g = l.get_mut(thin).unwrap().graphics_mut();
        g.begin_fill(0, 1.0);
        g.draw_rect(0.0, 0.0, 1e-300, 1e-300);
        g.end_fill();
        l.set_width(thin, 1e308).unwrap();
        l.set_height(thin, f64::MAX).unwrap();
        assert_eq!(l.get(thin).unwrap().scale_x(), MAX_SCALE);
        assert!(readings(&l, thin).iter().all(|v| v.is_finite()), "{:?}", readings(&l, thin));
    }
}

#[test]
fn a_colour_transform_with_nan_is_ignored() {
    use kinetica_core::geom::ColorTransform;
    let mut l = list();
    let b = ball(&mut l, 10.0, 0.0, 0.0);
    let o = l.get_mut(b).unwrap();
    let before = o.color_transform();
    let bad = ColorTransform { red_offset: f64::NAN, ..ColorTransform::default() };
    o.set_color_transform(bad);
    assert_eq!(o.color_transform(), before);
    let inf = ColorTransform { alpha_multiplier: f64::INFINITY, ..ColorTransform::default() };
    o.set_color_transform(inf);
    assert_eq!(o.alpha(), before.alpha_multiplier);
}
