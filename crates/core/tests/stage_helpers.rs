//! The small conveniences the demos added: `stage.graphics(id)`, the trace log, `Default`
//! for the motion records the demos embed, and the display-list methods on the stage.

use kinetica_core::geom::Point;
use kinetica_core::motion::attraction::NodeSpring;
use kinetica_core::motion::time::FrameClock;
use kinetica_core::motion::velocity::Ship;
use kinetica_core::{DisplayError, Stage};

#[test]
fn graphics_shorthand_draws_on_the_object() {
    let mut stage: Stage = Stage::default();
    let s = stage.create_sprite();
    let g = stage.graphics(s).unwrap();
    g.begin_fill(0xFF0000, 1.0);
    g.draw_circle(0.0, 0.0, 40.0);
    g.end_fill();
    assert_eq!(stage.get(s).unwrap().graphics().paths().len(), 1);
    stage.dispose(s).unwrap();
    assert!(matches!(stage.graphics(s), Err(DisplayError::StaleId)));
}

#[test]
fn trace_log_keeps_lines_until_taken() {
    let mut stage: Stage = Stage::default();
    stage.trace("hit");
    kinetica_core::trace!(stage, "x:", 0.1 + 0.2);
    assert_eq!(stage.trace_log(), ["hit", "x: 0.3"]);
    assert_eq!(stage.take_trace().len(), 2);
    assert!(stage.take_trace().is_empty());
}

#[test]
fn defaults_are_the_books_starting_values() {
    let ship = Ship::default();
    assert_eq!(
        (ship.pos, ship.vel, ship.rotation, ship.friction),
        (Point::ZERO, Point::ZERO, 0.0, 1.0)
    );
    let garden = NodeSpring::default();
    assert_eq!((garden.min_dist, garden.spring, garden.use_mass), (100.0, 0.001, false));
    let mut clock = FrameClock::default();
    assert_eq!(clock.elapsed_seconds(250), 0.25);
}

#[test]
fn tree_methods_take_the_root_in_the_same_call() {
    // Each call borrows the stage mutably and reads `stage.root()` in its arguments: this
    // compiles only because the stage has its own methods (no `DerefMut` to the list).
    let mut stage: Stage = Stage::default();
    let (a, b, c) = (stage.create_sprite(), stage.create_sprite(), stage.create_shape());
    stage.add_child(stage.root(), a).unwrap();
    stage.add_child_at(stage.root(), b, 0).unwrap();
    stage.add_child(stage.root(), c).unwrap();
    assert_eq!(stage.num_children(stage.root()), Ok(3));
    assert_eq!(stage.get_child_at(stage.root(), 0), Ok(b));
    assert_eq!(stage.get_child_index(stage.root(), a), Ok(1));
    stage.set_child_index(stage.root(), c, 0).unwrap();
    stage.swap_children(stage.root(), a, b).unwrap();
    stage.swap_children_at(stage.root(), 0, 2).unwrap();
    assert_eq!(stage.display().get(stage.root()).unwrap().children(), [b, a, c]);
    assert_eq!(stage.contains(stage.root(), c), Ok(true));
    stage.get_mut(a).unwrap().set_name("a");
    assert_eq!(stage.get_child_by_name(stage.root(), "a"), Ok(Some(a)));
    assert_eq!(stage.remove_child_at(stage.root(), 2), Ok(c));
    stage.remove_child(stage.root(), b).unwrap();
    assert_eq!(stage.remove_children(stage.root(), ..), Ok(vec![a]));
    assert_eq!(stage.num_children(stage.root()), Ok(0));
    assert_eq!(stage.get_objects_under_point(stage.root(), Point::ZERO), Ok(vec![]));
    assert!(!stage.is_on_stage(a).unwrap());
}

#[test]
fn position_reads_and_sets_x_and_y_together() {
    let mut stage: Stage = Stage::default();
    let s = stage.create_sprite();
    stage.set_position(s, Point::new(12.5, -3.0)).unwrap();
    assert_eq!(stage.get(s).unwrap().position(), Point::new(12.5, -3.0));
    assert_eq!(stage.position(s), Ok(Point::new(12.5, -3.0)));
    assert_eq!((stage.get(s).unwrap().x(), stage.get(s).unwrap().y()), (12.5, -3.0));
    stage.dispose(s).unwrap();
    assert_eq!(stage.position(s), Err(DisplayError::StaleId));
    assert_eq!(stage.set_position(s, Point::ZERO), Err(DisplayError::StaleId));
}

#[test]
fn twips_are_on_by_default_and_off_with_with_twips_false() {
    use kinetica_core::display::PixelSnap;
    let place = |mut stage: Stage| {
        let s = stage.create_sprite();
        stage.set_position(s, Point::new(10.03, -2.5049)).unwrap();
        (stage.pixel_snap(), stage.position(s).unwrap())
    };
    // Flash truncates toward zero to a multiple of 0.05 px.
    let (snap, p) = place(Stage::new(100.0, 100.0));
    assert_eq!(snap, PixelSnap::Twips);
    assert!((p.x - 10.0).abs() < 1e-12 && (p.y + 2.5).abs() < 1e-12, "{p:?}");
    assert_eq!(place(Stage::new(100.0, 100.0).with_twips(true)).0, PixelSnap::Twips);
    // Off: stored exactly.
    let (snap, p) = place(Stage::new(100.0, 100.0).with_twips(false));
    assert_eq!((snap, p), (PixelSnap::Exact, Point::new(10.03, -2.5049)));
}
