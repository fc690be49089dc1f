//! The book's `SimpleSlider` (chapter 13 on): a narrow vertical slider drawn in the display
//! list and dragged with the mouse, bound to one demo parameter so the on-stage control and
//! the sandbox's panel slider always show the same value.

use crate::params::Param;
use crate::registry::BookDemo;
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Rectangle;
use kinetica_core::{DisplayError, ObjectId, Stage};

/// The slider's width in pixels.
pub const WIDTH: f64 = 16.0;
/// The slider's height in pixels.
pub const HEIGHT: f64 = 100.0;
/// The handle's height in pixels.
pub const HANDLE_HEIGHT: f64 = 6.0;
/// How far the handle travels: `HEIGHT − HANDLE_HEIGHT` = 94 px. The top is `max`.
pub const HANDLE_RANGE: f64 = HEIGHT - HANDLE_HEIGHT;

/// `new SimpleSlider(min, max, value)` placed at (x, y), bound to a parameter: its `min` and
/// `max` are the parameter's range and its `value` is the parameter's field in the demo.
///
/// - The look follows the public `SimpleSlider.as`: a 4 px track (0xcccccc, 0x999999
///   hairline, corner 2) centred in 16 × 100, and a 16 × 6 handle (0xeeeeee, 0xcccccc
///   hairline, corner 2).
/// - `handle.y = 94 − (value − min)/(max − min) · 94`, so the top is `max`.
/// - Pressing the handle drags it (`startDrag` locked to the track). Every stage MOUSE_MOVE
///   while dragging sets `value = (94 − handle.y)/94 · (max − min) + min`, writes it to
///   the demo's field and dispatches CHANGE on the slider, even when the value is
///   unchanged, as the book's does. MOUSE_UP anywhere ends the drag.
/// - A value set from code (the sandbox's panel) moves the handle at the next frame and
///   dispatches no CHANGE, like setting `slider.value`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimpleSlider {
    /// The slider sprite (listen on it for [`EventType::Change`]).
    pub id: ObjectId,
    /// The handle sprite, a child of `id`.
    pub handle: ObjectId,
    /// The bottom value.
    pub min: f64,
    /// The top value.
    pub max: f64,
}

impl SimpleSlider {
    /// Adds the slider to the stage root at (x, y), bound to `param` of demo `D`, showing the
    /// value it has in `params` (the values the demo is being built with).
    ///
    /// # Errors
    /// None in practice; the display calls are fallible in general.
    pub fn new<D: BookDemo>(
        stage: &mut Stage<D>,
        param: Param<D::Params>,
        params: &D::Params,
        x: f64,
        y: f64,
    ) -> Result<SimpleSlider, DisplayError> {
        let (min, max) = (param.spec.min, param.spec.max);
        let id = stage.create_sprite();
        let g = stage.graphics(id)?;
        g.line_style(0.0, 0x999999, 1.0);
        g.begin_fill(0xCCCCCC, 1.0);
        g.draw_round_rect((WIDTH - 4.0) / 2.0, 0.0, 4.0, HEIGHT, 2.0, None);
        g.end_fill();
        let handle = stage.create_sprite();
        let g = stage.graphics(handle)?;
        g.line_style(0.0, 0xCCCCCC, 1.0);
        g.begin_fill(0xEEEEEE, 1.0);
        g.draw_round_rect(0.0, 0.0, WIDTH, HANDLE_HEIGHT, 2.0, None);
        g.end_fill();
        stage.add_child(id, handle)?;
        let root = stage.root();
        stage.add_child(root, id)?;
        stage.get_mut(id)?.set_position(x, y);
        let slider = SimpleSlider { id, handle, min, max };
        slider.show(stage, (param.get)(params))?;

        let track = Rectangle::new(0.0, 0.0, 0.0, HANDLE_RANGE);
        stage.add_event_listener(handle, EventType::MouseDown, move |_: &mut D, stage, _| {
            Ok(stage.start_drag(handle, false, Some(track))?)
        });
        stage.add_event_listener(root, EventType::MouseMove, move |me: &mut D, stage, _| {
            if stage.dragged() != Some(handle) {
                return Ok(());
            }
            let value = slider.value_at(stage.get(handle)?.y());
            if let Some(p) = me.params_mut() {
                (param.set)(p, value);
            }
            stage.dispatch_event(me, id, Event::of(EventType::Change));
            Ok(())
        });
        stage.add_event_listener(root, EventType::MouseUp, move |_: &mut D, stage, _| {
            if stage.dragged() == Some(handle) {
                stage.stop_drag();
            }
            Ok(())
        });
        // Registered before the demo's own ENTER_FRAME hook, so the demo sees the handle
        // where the panel put the value.
        stage.add_event_listener(id, EventType::EnterFrame, move |me: &mut D, stage, _| {
            if stage.dragged() != Some(handle)
                && let Some(p) = me.params_mut()
            {
                slider.show(stage, (param.get)(p))?;
            }
            Ok(())
        });
        Ok(slider)
    }

    /// The handle's y for `value` (clamped into [min, max], as the book's setter does).
    pub fn handle_y(&self, value: f64) -> f64 {
        let span = self.max - self.min;
        if span == 0.0 || !value.is_finite() {
            return HANDLE_RANGE;
        }
        let v = value.clamp(self.min.min(self.max), self.max.max(self.min));
        HANDLE_RANGE - (v - self.min) / span * HANDLE_RANGE
    }

    /// The value a handle at `y` stands for.
    pub fn value_at(&self, y: f64) -> f64 {
        (HANDLE_RANGE - y) / HANDLE_RANGE * (self.max - self.min) + self.min
    }

    /// Moves the handle to show `value` (no CHANGE).
    ///
    /// # Errors
    /// `StaleId` if the handle was disposed.
    pub fn show<S>(&self, stage: &mut Stage<S>, value: f64) -> Result<(), DisplayError> {
        let y = self.handle_y(value);
        let h = stage.get_mut(self.handle)?;
        if h.y() != y {
            h.set_y(y);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slider(min: f64, max: f64) -> SimpleSlider {
        let id = ObjectId::default();
        SimpleSlider { id, handle: id, min, max }
    }

    #[test]
    // The book's calf-offset slider really is ±3.14, not ±π.
    #[allow(clippy::approx_constant)]
    fn handle_positions_match_the_book_slider() {
        let cases = [
            (-90.0, 90.0, 0.0, 47.0),
            (-160.0, 0.0, 0.0, 0.0),
            (0.0, 0.3, 0.12, 56.4),
            (0.0, 90.0, 45.0, 47.0),
            (0.0, 180.0, 90.0, 47.0),
            (-3.14, 3.14, -1.57, 70.5),
            (0.0, 1.0, 0.2, 75.2),
        ];
        for (min, max, value, y) in cases {
            let s = slider(min, max);
            assert!((s.handle_y(value) - y).abs() < 1e-9, "({min}, {max}, {value})");
            assert!((s.value_at(s.handle_y(value)) - value).abs() < 1e-9);
        }
        let s = slider(0.0, 1.0);
        assert_eq!(s.value_at(0.0), 1.0, "top is max");
        assert_eq!(s.value_at(94.0), 0.0, "bottom is min");
        assert_eq!(s.handle_y(5.0), 0.0, "clamped like the constructor: (0, 1, 5) -> 1");
        assert_eq!(s.handle_y(f64::NAN), 94.0);
    }
}
