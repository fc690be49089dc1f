//! The small conveniences the demos added: `stage.graphics(id)`, the trace log, and `Default`
//! for the motion records the demos embed.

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
