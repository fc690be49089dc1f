//! Raw input in stage pixels, turned into Flash's mouse and keyboard events; dragging.

use super::Stage;
use crate::display::ObjectId;
use crate::events::{Event, EventType, Keyboard, KeyboardData, MouseData};
use crate::geom::{Point, Rectangle};
use std::collections::BTreeSet;

/// One raw input event, in stage pixels, as a window or a script delivers it. (Named so it
/// does not collide with `egui::RawInput`, which a host converts into these.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StageInput {
    /// The pointer moved to (x, y).
    PointerMove {
        /// Stage x.
        x: f64,
        /// Stage y.
        y: f64,
    },
    /// The primary button went down at (x, y).
    PointerDown {
        /// Stage x.
        x: f64,
        /// Stage y.
        y: f64,
    },
    /// The primary button went up at (x, y).
    PointerUp {
        /// Stage x.
        x: f64,
        /// Stage y.
        y: f64,
    },
    /// The wheel turned by `delta` lines (positive away from the user) at (x, y).
    Wheel {
        /// Stage x.
        x: f64,
        /// Stage y.
        y: f64,
        /// Lines scrolled.
        delta: i32,
    },
    /// A key went down (or auto-repeated while held).
    KeyDown {
        /// Flash key code ([`Keyboard`]).
        key_code: u32,
        /// Character code, 0 if none.
        char_code: u32,
    },
    /// A key went up.
    KeyUp {
        /// Flash key code.
        key_code: u32,
        /// Character code, 0 if none.
        char_code: u32,
    },
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Drag {
    target: ObjectId,
    offset: Point,
    bounds: Option<Rectangle>,
}

/// Pointer, button, hover and drag state between events.
#[derive(Debug, Default)]
pub(super) struct InputState {
    button_down: bool,
    hover: Option<ObjectId>,
    press: Option<ObjectId>,
    last_click: Option<(ObjectId, u64)>,
    keys: BTreeSet<u32>,
    pub(super) drag: Option<Drag>,
    drop_target: Option<(ObjectId, Option<ObjectId>)>,
}

impl InputState {
    pub(super) fn forget(&mut self, o: ObjectId) {
        if self.hover == Some(o) {
            self.hover = None;
        }
        if self.press == Some(o) {
            self.press = None;
        }
        if self.drag.is_some_and(|d| d.target == o) {
            self.drag = None;
        }
    }
}

/// Two clicks closer than this (virtual ms) make a double click.
const DOUBLE_CLICK_MS: u64 = 500;

impl<S> Stage<S> {
    /// Queues raw input for the next frame (or [`process_input`](Self::process_input)).
    pub fn queue_input(&mut self, input: StageInput) {
        self.queue.push_back(input);
    }
    /// Queues a pointer move.
    pub fn pointer_move(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerMove { x, y });
    }
    /// Queues a button press.
    pub fn pointer_down(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerDown { x, y });
    }
    /// Queues a button release.
    pub fn pointer_up(&mut self, x: f64, y: f64) {
        self.queue_input(StageInput::PointerUp { x, y });
    }
    /// Queues a wheel turn.
    pub fn wheel(&mut self, x: f64, y: f64, delta: i32) {
        self.queue_input(StageInput::Wheel { x, y, delta });
    }
    /// Queues a key press.
    pub fn key_down(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(StageInput::KeyDown { key_code, char_code });
    }
    /// Queues a key release.
    pub fn key_up(&mut self, key_code: u32, char_code: u32) {
        self.queue_input(StageInput::KeyUp { key_code, char_code });
    }
    /// Number of inputs waiting.
    pub fn queued_input(&self) -> usize {
        self.queue.len()
    }

    /// Dispatches all queued input now, in arrival order (the frame loop does this first).
    pub fn process_input(&mut self, state: &mut S) {
        while let Some(input) = self.queue.pop_front() {
            self.handle_input(state, input);
        }
    }

    pub(super) fn handle_input(&mut self, state: &mut S, input: StageInput) {
        match input {
            StageInput::PointerMove { x, y } => {
                if let Some(t) = self.move_pointer(state, x, y) {
                    self.mouse_event(state, t, EventType::MouseMove, 0);
                }
            }
            StageInput::PointerDown { x, y } => {
                if let Some(t) = self.move_pointer(state, x, y) {
                    self.input.button_down = true;
                    let t = self.mouse_event(state, t, EventType::MouseDown, 0);
                    self.input.press = Some(t);
                }
            }
            StageInput::PointerUp { x, y } => {
                if let Some(t) = self.move_pointer(state, x, y) {
                    self.input.button_down = false;
                    let t = self.mouse_event(state, t, EventType::MouseUp, 0);
                    if self.input.press.take() == Some(t) {
                        self.click(state, t);
                    }
                }
            }
            StageInput::Wheel { x, y, delta } => {
                if let Some(t) = self.move_pointer(state, x, y) {
                    self.mouse_event(state, t, EventType::MouseWheel, delta);
                }
            }
            StageInput::KeyDown { key_code, char_code } => {
                let repeat = !self.input.keys.insert(key_code);
                self.key_event(state, EventType::KeyDown, key_code, char_code, repeat);
            }
            StageInput::KeyUp { key_code, char_code } => {
                self.input.keys.remove(&key_code);
                self.key_event(state, EventType::KeyUp, key_code, char_code, false);
            }
        }
    }

    fn click(&mut self, state: &mut S, t: ObjectId) {
        let now = self.get_timer();
        let double = self.display.get(t).is_ok_and(|o| o.double_click_enabled())
            && self
                .input
                .last_click
                .is_some_and(|(o, at)| o == t && now.saturating_sub(at) <= DOUBLE_CLICK_MS);
        if double {
            self.input.last_click = None;
            self.mouse_event_to(state, t, EventType::DoubleClick, 0, None);
        } else {
            self.input.last_click = Some((t, now));
            self.mouse_event_to(state, t, EventType::Click, 0, None);
        }
    }

    /// Updates the pointer, the drag and hover (OVER/OUT, ROLL_OVER/OUT) and returns the
    /// object under the pointer. Non-finite coordinates are dropped (`None`).
    fn move_pointer(&mut self, state: &mut S, x: f64, y: f64) -> Option<ObjectId> {
        let p = Point::new(x, y);
        if !p.is_finite() {
            return None;
        }
        self.display.set_mouse_position(p);
        self.apply_drag();
        self.display.update_mouse_index();
        let target = self.display.mouse_target(p);
        let root = self.display.root();
        let new = (target != root).then_some(target);
        let old = self.input.hover.filter(|&o| self.display.is_alive(o));
        if new != old {
            self.input.hover = new;
            self.hover_change(state, old, new);
            // Over/out listeners may have moved things: look again.
            self.display.update_mouse_index();
            return Some(self.display.mouse_target(p));
        }
        Some(target)
    }

    /// Re-checks what lies under a pointer that did not move (objects moved or appeared under
    /// it) and sends the over/out events. Skipped when nobody listens for them.
    pub(super) fn refresh_hover(&mut self, state: &mut S) {
        let kinds =
            [EventType::MouseOver, EventType::MouseOut, EventType::RollOver, EventType::RollOut];
        if !kinds.iter().any(|k| self.type_counts.get(k).is_some_and(|&c| c > 0)) {
            return;
        }
        let root = self.display.root();
        self.display.update_mouse_index();
        let target = self.display.mouse_target(self.display.mouse_position());
        let new = (target != root).then_some(target);
        let old = self.input.hover.filter(|&o| self.display.is_alive(o));
        if new != old {
            self.input.hover = new;
            self.hover_change(state, old, new);
        }
    }

    fn chain(&self, o: Option<ObjectId>) -> Vec<ObjectId> {
        let Some(o) = o else { return Vec::new() };
        let mut v = vec![o];
        v.extend(self.display.ancestors(o).unwrap_or_default());
        v.retain(|&a| a != self.display.root());
        v
    }

    /// Whether any listener for `kind` is registered anywhere.
    fn listened(&self, kind: EventType) -> bool {
        self.type_counts.get(&kind).is_some_and(|&c| c > 0)
    }

    /// Sends OUT/OVER to the old and new targets and ROLL_OUT/ROLL_OVER to the ancestors
    /// the pointer left or entered. Linear in the depth of the two chains: membership is
    /// a set lookup, and the roll events, one per ancestor, are skipped outright when
    /// nobody listens for them (each dispatch walks the object's whole ancestry, so a
    /// 100,000-deep chain would otherwise cost 10^10 steps for nothing).
    fn hover_change(&mut self, state: &mut S, old: Option<ObjectId>, new: Option<ObjectId>) {
        let rolls = self.listened(EventType::RollOut) || self.listened(EventType::RollOver);
        let (old_chain, new_chain) =
            if rolls { (self.chain(old), self.chain(new)) } else { (Vec::new(), Vec::new()) };
        let old_set: std::collections::HashSet<ObjectId> = old_chain.iter().copied().collect();
        let new_set: std::collections::HashSet<ObjectId> = new_chain.iter().copied().collect();
        if let Some(o) = old {
            self.mouse_event_to(state, o, EventType::MouseOut, 0, new);
        }
        for &o in old_chain.iter().filter(|o| !new_set.contains(o)) {
            self.mouse_event_to(state, o, EventType::RollOut, 0, new);
        }
        for &o in new_chain.iter().rev().filter(|o| !old_set.contains(o)) {
            self.mouse_event_to(state, o, EventType::RollOver, 0, old);
        }
        if let Some(n) = new {
            self.mouse_event_to(state, n, EventType::MouseOver, 0, old);
        }
    }

    /// Sends a mouse event to the object under the pointer, `t`, if it still exists
    /// (otherwise to the stage); returns the object that got it.
    fn mouse_event(&mut self, state: &mut S, t: ObjectId, kind: EventType, delta: i32) -> ObjectId {
        let t = if self.display.is_alive(t) { t } else { self.display.root() };
        self.mouse_event_to(state, t, kind, delta, None);
        t
    }

    fn mouse_event_to(
        &mut self,
        state: &mut S,
        t: ObjectId,
        kind: EventType,
        delta: i32,
        related: Option<ObjectId>,
    ) {
        let p = self.display.mouse_position();
        let local = self.display.global_to_local(t, p).unwrap_or(Point::new(f64::NAN, f64::NAN));
        let keys = &self.input.keys;
        let data = MouseData {
            local_x: local.x,
            local_y: local.y,
            stage_x: p.x,
            stage_y: p.y,
            button_down: self.input.button_down,
            ctrl_key: keys.contains(&Keyboard::CONTROL),
            alt_key: keys.contains(&Keyboard::ALTERNATE),
            shift_key: keys.contains(&Keyboard::SHIFT),
            delta,
            related_object: related,
        };
        self.dispatch_event(state, t, Event::mouse(kind, data));
    }

    fn key_event(
        &mut self,
        state: &mut S,
        kind: EventType,
        key_code: u32,
        char_code: u32,
        repeat: bool,
    ) {
        let root = self.display.root();
        let t =
            self.focus().filter(|&f| self.display.is_on_stage(f).unwrap_or(false)).unwrap_or(root);
        let keys = &self.input.keys;
        let data = KeyboardData {
            key_code,
            char_code,
            ctrl_key: keys.contains(&Keyboard::CONTROL),
            alt_key: keys.contains(&Keyboard::ALTERNATE),
            shift_key: keys.contains(&Keyboard::SHIFT),
            repeat,
        };
        self.dispatch_event(state, t, Event::keyboard(kind, data));
    }

    /// Whether a key is held (between its KEY_DOWN and KEY_UP).
    pub fn is_key_down(&self, key_code: u32) -> bool {
        self.input.keys.contains(&key_code)
    }
    /// Whether the primary button is held.
    pub fn is_button_down(&self) -> bool {
        self.input.button_down
    }

    // ---- drag --------------------------------------------------------------------------------

    /// Flash `startDrag(lockCenter, bounds)`. With `lock_center` the registration point jumps
    /// to the pointer; otherwise the current pointer-to-object offset is kept. `bounds`, in the
    /// parent's space, clamps the object's x/y to `[x, x+width] × [y, y+height]` (a
    /// `Rectangle(100, 100, 300, 300)` allows 100..400). Only one object drags at a time:
    /// starting a drag ends any other. The position is applied at once, on every pointer move
    /// and at the start of each frame, before ENTER_FRAME.
    ///
    /// # Errors
    /// `StaleId`, or `NotInvertible` when the parent has a zero scale.
    pub fn start_drag(
        &mut self,
        id: ObjectId,
        lock_center: bool,
        bounds: Option<Rectangle>,
    ) -> Result<(), super::StageError> {
        let pointer = self.pointer_in_parent(id)?;
        let o = self.display.get(id)?;
        let offset = if lock_center {
            Point::ZERO
        } else {
            Point::new(o.x() - pointer.x, o.y() - pointer.y)
        };
        self.input.drag = Some(Drag { target: id, offset, bounds });
        self.apply_drag();
        Ok(())
    }

    /// Flash `stopDrag()`: ends whatever drag is active (in Flash, calling it on any sprite
    /// stops the drag — MultiSpring relies on that) and records the drop target.
    pub fn stop_drag(&mut self) {
        if let Some(d) = self.input.drag.take() {
            let drop = self.find_drop_target(d.target);
            self.input.drop_target = Some((d.target, drop));
        }
    }

    /// The object being dragged, if any.
    pub fn dragged(&self) -> Option<ObjectId> {
        self.input.drag.map(|d| d.target)
    }

    /// Flash `dropTarget`: the topmost visible object under the pointer beneath `id` (outside
    /// its own branch), while `id` is dragged or after it was dropped; `None` otherwise.
    pub fn drop_target(&self, id: ObjectId) -> Option<ObjectId> {
        if self.input.drag.is_some_and(|d| d.target == id) {
            return self.find_drop_target(id);
        }
        match self.input.drop_target {
            Some((o, t)) if o == id => t.filter(|&t| self.display.is_alive(t)),
            _ => None,
        }
    }

    fn find_drop_target(&self, dragged: ObjectId) -> Option<ObjectId> {
        let root = self.display.root();
        let under =
            self.display.get_objects_under_point(root, self.display.mouse_position()).ok()?;
        under
            .into_iter()
            .rev()
            .find(|&o| o != dragged && !self.display.contains(dragged, o).unwrap_or(false))
    }

    fn pointer_in_parent(&self, id: ObjectId) -> Result<Point, crate::display::DisplayError> {
        let p = self.display.mouse_position();
        match self.display.get(id)?.parent() {
            Some(parent) => self.display.global_to_local(parent, p),
            None => Ok(p),
        }
    }

    pub(super) fn apply_drag(&mut self) {
        let Some(d) = self.input.drag else { return };
        let Ok(p) = self.pointer_in_parent(d.target) else { return };
        let mut x = p.x + d.offset.x;
        let mut y = p.y + d.offset.y;
        // A bounds rectangle holding NaN or infinities is ignored rather than poisoning x/y.
        if let Some(b) =
            d.bounds.filter(|b| [b.x, b.y, b.width, b.height].iter().all(|v| v.is_finite()))
        {
            let (l, r) = (b.left().min(b.right()), b.left().max(b.right()));
            let (t, bt) = (b.top().min(b.bottom()), b.top().max(b.bottom()));
            x = x.clamp(l, r);
            y = y.clamp(t, bt);
        }
        if let Ok(o) = self.display.get_mut(d.target) {
            o.set_position(x, y);
        }
    }
}
