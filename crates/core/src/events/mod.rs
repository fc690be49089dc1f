//! Flash's event model as data: event types with their exact strings, the event object with
//! its phase and propagation flags, mouse and keyboard details, and `Keyboard` key codes.
//!
//! Dispatch itself (capture → target → bubble, priorities, listener snapshots) is done by the
//! [`Stage`](crate::stage::Stage), which owns the listeners; see the `stage` module docs.

mod keyboard;

pub use keyboard::Keyboard;

use crate::display::ObjectId;
use crate::stage::TimerId;

/// An event type. `as_str()` gives Flash's string, which demos trace as `event.type`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EventType {
    /// `Event.ENTER_FRAME`, "enterFrame": broadcast once per frame; does not bubble.
    EnterFrame,
    /// `Event.ADDED`, "added": an object was added to a container; bubbles.
    Added,
    /// `Event.ADDED_TO_STAGE`, "addedToStage": the object joined the stage's tree.
    AddedToStage,
    /// `Event.REMOVED`, "removed": an object is leaving a container; bubbles.
    Removed,
    /// `Event.REMOVED_FROM_STAGE`, "removedFromStage".
    RemovedFromStage,
    /// `Event.RESIZE`, "resize": the stage size changed (sent to the stage).
    Resize,
    /// `Event.COMPLETE`, "complete".
    Complete,
    /// `Event.SOUND_COMPLETE`, "soundComplete": a sound channel finished playing (sent to
    /// the channel; not after `stop()`).
    SoundComplete,
    /// `Event.CHANGE`, "change": a control's value changed (the book's `SimpleSlider`
    /// sends it while dragged); bubbles, as Flash's does.
    Change,
    /// `MouseEvent.CLICK`, "click": down and up on the same object.
    Click,
    /// `MouseEvent.DOUBLE_CLICK`, "doubleClick": only with `double_click_enabled`.
    DoubleClick,
    /// `MouseEvent.MOUSE_DOWN`, "mouseDown".
    MouseDown,
    /// `MouseEvent.MOUSE_MOVE`, "mouseMove".
    MouseMove,
    /// `MouseEvent.MOUSE_OUT`, "mouseOut": bubbles, fires on child-to-child moves too.
    MouseOut,
    /// `MouseEvent.MOUSE_OVER`, "mouseOver": bubbles.
    MouseOver,
    /// `MouseEvent.MOUSE_UP`, "mouseUp".
    MouseUp,
    /// `MouseEvent.MOUSE_WHEEL`, "mouseWheel".
    MouseWheel,
    /// `MouseEvent.ROLL_OUT`, "rollOut": does not bubble, ignores moves between children.
    RollOut,
    /// `MouseEvent.ROLL_OVER`, "rollOver": does not bubble.
    RollOver,
    /// `KeyboardEvent.KEY_DOWN`, "keyDown" (repeats while a key is held).
    KeyDown,
    /// `KeyboardEvent.KEY_UP`, "keyUp".
    KeyUp,
    /// `TimerEvent.TIMER`, "timer".
    Timer,
    /// `TimerEvent.TIMER_COMPLETE`, "timerComplete".
    TimerComplete,
    /// Any other type string, for events a program dispatches itself.
    Custom(&'static str),
}

impl EventType {
    /// Flash's string for the type ("enterFrame", "mouseDown", …).
    pub fn as_str(self) -> &'static str {
        match self {
            EventType::EnterFrame => "enterFrame",
            EventType::Added => "added",
            EventType::AddedToStage => "addedToStage",
            EventType::Removed => "removed",
            EventType::RemovedFromStage => "removedFromStage",
            EventType::Resize => "resize",
            EventType::Complete => "complete",
            EventType::SoundComplete => "soundComplete",
            EventType::Change => "change",
            EventType::Click => "click",
            EventType::DoubleClick => "doubleClick",
            EventType::MouseDown => "mouseDown",
            EventType::MouseMove => "mouseMove",
            EventType::MouseOut => "mouseOut",
            EventType::MouseOver => "mouseOver",
            EventType::MouseUp => "mouseUp",
            EventType::MouseWheel => "mouseWheel",
            EventType::RollOut => "rollOut",
            EventType::RollOver => "rollOver",
            EventType::KeyDown => "keyDown",
            EventType::KeyUp => "keyUp",
            EventType::Timer => "timer",
            EventType::TimerComplete => "timerComplete",
            EventType::Custom(s) => s,
        }
    }

    /// Whether Flash's built-in events of this type bubble.
    pub fn bubbles(self) -> bool {
        matches!(
            self,
            EventType::Added
                | EventType::Removed
                | EventType::Change
                | EventType::Click
                | EventType::DoubleClick
                | EventType::MouseDown
                | EventType::MouseMove
                | EventType::MouseOut
                | EventType::MouseOver
                | EventType::MouseUp
                | EventType::MouseWheel
                | EventType::KeyDown
                | EventType::KeyUp
        )
    }

    /// The built-in type with this Flash string, or `None` for an unknown string.
    pub fn from_flash_str(s: &str) -> Option<EventType> {
        ALL_BUILT_IN.iter().copied().find(|t| t.as_str() == s)
    }
}

const ALL_BUILT_IN: [EventType; 23] = [
    EventType::EnterFrame,
    EventType::Added,
    EventType::AddedToStage,
    EventType::Removed,
    EventType::RemovedFromStage,
    EventType::Resize,
    EventType::Complete,
    EventType::SoundComplete,
    EventType::Change,
    EventType::Click,
    EventType::DoubleClick,
    EventType::MouseDown,
    EventType::MouseMove,
    EventType::MouseOut,
    EventType::MouseOver,
    EventType::MouseUp,
    EventType::MouseWheel,
    EventType::RollOut,
    EventType::RollOver,
    EventType::KeyDown,
    EventType::KeyUp,
    EventType::Timer,
    EventType::TimerComplete,
];

impl std::fmt::Display for EventType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Flash's `MouseEvent` type constants, for code that reads like the book.
#[derive(Debug)]
pub struct MouseEvent;

impl MouseEvent {
    /// "click".
    pub const CLICK: EventType = EventType::Click;
    /// "doubleClick".
    pub const DOUBLE_CLICK: EventType = EventType::DoubleClick;
    /// "mouseDown".
    pub const MOUSE_DOWN: EventType = EventType::MouseDown;
    /// "mouseMove".
    pub const MOUSE_MOVE: EventType = EventType::MouseMove;
    /// "mouseOut".
    pub const MOUSE_OUT: EventType = EventType::MouseOut;
    /// "mouseOver".
    pub const MOUSE_OVER: EventType = EventType::MouseOver;
    /// "mouseUp".
    pub const MOUSE_UP: EventType = EventType::MouseUp;
    /// "mouseWheel".
    pub const MOUSE_WHEEL: EventType = EventType::MouseWheel;
    /// "rollOut".
    pub const ROLL_OUT: EventType = EventType::RollOut;
    /// "rollOver".
    pub const ROLL_OVER: EventType = EventType::RollOver;
    /// All ten mouse event types, in Flash's documentation order.
    pub const TYPES: [EventType; 10] = [
        Self::CLICK,
        Self::DOUBLE_CLICK,
        Self::MOUSE_DOWN,
        Self::MOUSE_MOVE,
        Self::MOUSE_OUT,
        Self::MOUSE_OVER,
        Self::MOUSE_UP,
        Self::MOUSE_WHEEL,
        Self::ROLL_OUT,
        Self::ROLL_OVER,
    ];
}

/// Flash's `KeyboardEvent` type constants.
#[derive(Debug)]
pub struct KeyboardEvent;

impl KeyboardEvent {
    /// "keyDown".
    pub const KEY_DOWN: EventType = EventType::KeyDown;
    /// "keyUp".
    pub const KEY_UP: EventType = EventType::KeyUp;
}

/// Flash's `TimerEvent` type constants.
#[derive(Debug)]
pub struct TimerEvent;

impl TimerEvent {
    /// "timer".
    pub const TIMER: EventType = EventType::Timer;
    /// "timerComplete".
    pub const TIMER_COMPLETE: EventType = EventType::TimerComplete;
}

/// Something listeners can be registered on: a display object or a timer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Dispatcher {
    /// A display object (the stage root included).
    Object(ObjectId),
    /// A [`Timer`](crate::stage::Timer).
    Timer(TimerId),
    /// A sound channel ([`ChannelId`](crate::sound::ChannelId)).
    Channel(crate::sound::ChannelId),
}

impl Dispatcher {
    /// The display object, if this is one.
    pub fn object(self) -> Option<ObjectId> {
        match self {
            Dispatcher::Object(o) => Some(o),
            Dispatcher::Timer(_) | Dispatcher::Channel(_) => None,
        }
    }
}

impl From<ObjectId> for Dispatcher {
    fn from(o: ObjectId) -> Self {
        Dispatcher::Object(o)
    }
}

impl From<TimerId> for Dispatcher {
    fn from(t: TimerId) -> Self {
        Dispatcher::Timer(t)
    }
}

impl From<crate::sound::ChannelId> for Dispatcher {
    fn from(c: crate::sound::ChannelId) -> Self {
        Dispatcher::Channel(c)
    }
}

impl PartialEq<ObjectId> for Dispatcher {
    fn eq(&self, other: &ObjectId) -> bool {
        *self == Dispatcher::Object(*other)
    }
}

/// Where an event is on its path (Flash `eventPhase`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventPhase {
    /// From the stage down to the target's parent; only `use_capture` listeners run.
    Capturing,
    /// At the target itself.
    AtTarget,
    /// From the target's parent back up to the stage.
    Bubbling,
}

/// The mouse details of a `MouseEvent`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MouseData {
    /// Pointer x in the target's local space (Flash `localX`); NaN in the corner case of a
    /// target whose transform has scale 0 (it has no local space).
    pub local_x: f64,
    /// Pointer y in the target's local space.
    pub local_y: f64,
    /// Pointer x in stage pixels.
    pub stage_x: f64,
    /// Pointer y in stage pixels.
    pub stage_y: f64,
    /// Whether the primary button is down.
    pub button_down: bool,
    /// Ctrl (Command on macOS) held.
    pub ctrl_key: bool,
    /// Alt (Option) held.
    pub alt_key: bool,
    /// Shift held.
    pub shift_key: bool,
    /// Wheel lines per notch, positive away from the user (MOUSE_WHEEL only).
    pub delta: i32,
    /// For MOUSE_OVER/OUT and ROLL_OVER/OUT: the object the pointer came from or went to.
    pub related_object: Option<ObjectId>,
}

/// The key details of a `KeyboardEvent`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KeyboardData {
    /// The physical key ([`Keyboard`] constants; letters are upper-case ASCII, 'a' → 65).
    pub key_code: u32,
    /// The character typed, as a code (97 for 'a', 65 with Shift); 0 for keys without one.
    pub char_code: u32,
    /// Ctrl held.
    pub ctrl_key: bool,
    /// Alt held.
    pub alt_key: bool,
    /// Shift held.
    pub shift_key: bool,
    /// Whether this KEY_DOWN is an auto-repeat of a held key.
    pub repeat: bool,
}

/// The type-specific part of an event.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum EventData {
    /// A plain `Event`.
    #[default]
    None,
    /// A `MouseEvent`.
    Mouse(MouseData),
    /// A `KeyboardEvent`.
    Keyboard(KeyboardData),
}

/// The event object passed to listeners (Flash `Event` and its subclasses).
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    kind: EventType,
    bubbles: bool,
    pub(crate) target: Option<Dispatcher>,
    pub(crate) current_target: Option<Dispatcher>,
    pub(crate) phase: EventPhase,
    pub(crate) stop: bool,
    pub(crate) stop_now: bool,
    /// Mouse or key details, if any.
    pub data: EventData,
}

impl Event {
    /// A plain event; `bubbles` as Flash's constructor argument.
    pub fn new(kind: EventType, bubbles: bool) -> Self {
        Event {
            kind,
            bubbles,
            target: None,
            current_target: None,
            phase: EventPhase::AtTarget,
            stop: false,
            stop_now: false,
            data: EventData::None,
        }
    }

    /// A built-in event, bubbling as Flash's own events of that type do.
    pub fn of(kind: EventType) -> Self {
        Event::new(kind, kind.bubbles())
    }

    /// A mouse event of `kind` with its details.
    pub fn mouse(kind: EventType, data: MouseData) -> Self {
        Event { data: EventData::Mouse(data), ..Event::of(kind) }
    }

    /// A keyboard event of `kind` with its details.
    pub fn keyboard(kind: EventType, data: KeyboardData) -> Self {
        Event { data: EventData::Keyboard(data), ..Event::of(kind) }
    }

    /// The type (Flash `type`).
    pub fn kind(&self) -> EventType {
        self.kind
    }
    /// Whether the event bubbles.
    pub fn bubbles(&self) -> bool {
        self.bubbles
    }
    /// The object the event was dispatched to (Flash `target`): the deepest object hit,
    /// the focus, the timer. `None` only before dispatch.
    pub fn target(&self) -> Option<Dispatcher> {
        self.target
    }
    /// The target as a display object, if it is one.
    pub fn target_object(&self) -> Option<ObjectId> {
        self.target.and_then(Dispatcher::object)
    }
    /// The object whose listener is running (Flash `currentTarget`).
    pub fn current_target(&self) -> Option<Dispatcher> {
        self.current_target
    }
    /// The current phase.
    pub fn phase(&self) -> EventPhase {
        self.phase
    }
    /// Stops the event after the listeners of the current object have all run.
    pub fn stop_propagation(&mut self) {
        self.stop = true;
    }
    /// Stops the event at once: no further listener runs, not even on this object.
    pub fn stop_immediate_propagation(&mut self) {
        self.stop = true;
        self.stop_now = true;
    }
    /// Whether either stop was requested.
    pub fn is_propagation_stopped(&self) -> bool {
        self.stop
    }
    /// The mouse details, for mouse events.
    pub fn mouse_data(&self) -> Option<&MouseData> {
        match &self.data {
            EventData::Mouse(m) => Some(m),
            _ => None,
        }
    }
    /// The key details, for keyboard events.
    pub fn key_data(&self) -> Option<&KeyboardData> {
        match &self.data {
            EventData::Keyboard(k) => Some(k),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flash_strings() {
        // Chapter 2: event type strings are Flash's.
        assert_eq!(EventType::EnterFrame.as_str(), "enterFrame");
        assert_eq!(MouseEvent::MOUSE_DOWN.as_str(), "mouseDown");
        assert_eq!(MouseEvent::MOUSE_UP.as_str(), "mouseUp");
        assert_eq!(MouseEvent::MOUSE_MOVE.as_str(), "mouseMove");
        assert_eq!(MouseEvent::CLICK.as_str(), "click");
        assert_eq!(KeyboardEvent::KEY_DOWN.as_str(), "keyDown");
        assert_eq!(KeyboardEvent::KEY_UP.as_str(), "keyUp");
        assert_eq!(TimerEvent::TIMER.as_str(), "timer");
        assert_eq!(EventType::Custom("entorFrame").as_str(), "entorFrame");
        for t in ALL_BUILT_IN {
            assert_eq!(EventType::from_flash_str(t.as_str()), Some(t));
        }
        assert_eq!(EventType::from_flash_str("entorFrame"), None);
    }

    #[test]
    fn exactly_ten_mouse_types() {
        // Chapter 2: MouseEvent has exactly ten event types.
        let names: Vec<&str> = MouseEvent::TYPES.iter().map(|t| t.as_str()).collect();
        assert_eq!(
            names,
            [
                "click",
                "doubleClick",
                "mouseDown",
                "mouseMove",
                "mouseOut",
                "mouseOver",
                "mouseUp",
                "mouseWheel",
                "rollOut",
                "rollOver"
            ]
        );
        assert!(
            MouseEvent::TYPES
                .iter()
                .all(|t| t.bubbles() != matches!(t, EventType::RollOut | EventType::RollOver))
        );
        assert!(!EventType::EnterFrame.bubbles());
    }

    #[test]
    fn stop_flags() {
        let mut e = Event::of(EventType::Click);
        assert!(e.bubbles() && !e.is_propagation_stopped());
        e.stop_propagation();
        assert!(e.is_propagation_stopped() && !e.stop_now);
        e.stop_immediate_propagation();
        assert!(e.stop_now);
    }
}
