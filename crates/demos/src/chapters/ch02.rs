//! Chapter 2, the basics of ActionScript 3 animation: events, the display list, keys.

use crate::helpers::{Ball, parent_box, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::motion::spring::Spring;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// Test: the toolchain check. A red (0xff0000) circle drawn with
/// `drawEllipse(100, 100, 100, 100)` on the document's own graphics (a full-stage sprite
/// here): the ellipse's bounding box starts at (100, 100), so it is a circle of radius 50
/// centred on (150, 150).
#[derive(Debug)]
pub struct Test {
    /// The document's graphics.
    pub canvas: ObjectId,
}

impl BookDemo for Test {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-test",
        "Test",
        2,
        "Red circle via drawEllipse on the document; proves the toolchain",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let canvas = sprite(stage, |g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_ellipse(100.0, 100.0, 100.0, 100.0);
            g.end_fill();
        })?;
        Ok(Test { canvas })
    }
}

crate::params! {
    /// RulesPreview's constants; the book names them without values, so these are the
    /// chapter 8 Spring5 values the preview grows into.
    pub struct RulesPreviewParams {
        /// Fraction of the distance to the mouse added to the velocity each frame.
        pub spring: f64 = 0.1 => live("Spring", 0.0, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
        /// Added to vy every frame.
        pub gravity: f64 = 5.0 => live("Gravity", 0.0, 20.0, 0.5);
    }
}

/// RulesPreview: the "more advanced set of rules" chapter 2 shows before it explains any
/// of them. Every frame the red ball (r = 40, from (0, 0)) accelerates toward the mouse by
/// `spring` = 0.1 of the distance, falls by `gravity` = 5, keeps `friction` = 0.95 of its
/// velocity and moves; then the document's graphics are cleared and a 1 px black line is
/// drawn from the ball to the mouse. The book gives no values; these are Spring5's
/// (chapter 8), so with the mouse still the ball settles 50 px below it.
#[derive(Debug)]
pub struct RulesPreview {
    /// The ball; its `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: RulesPreviewParams,
}

impl BookDemo for RulesPreview {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-rules-preview",
        "RulesPreview",
        2,
        "Spring, gravity and friction toward the mouse, with a line",
    )
    .mouse("move the mouse: the ball springs after it");
    type Params = RulesPreviewParams;

    fn new(stage: &mut Stage<Self>, p: RulesPreviewParams) -> DemoResult<Self> {
        Ok(RulesPreview { ball: Ball::new(stage, 40.0, 0xFF0000)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut RulesPreviewParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let mut pos = self.ball.pos(stage)?;
        let spring = Spring::new(self.p.spring, self.p.friction).with_gravity(self.p.gravity);
        spring.step(&mut pos, &mut self.ball.vel, mouse);
        self.ball.set_pos(stage, pos)?;
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        g.line_style(1.0, 0, 1.0);
        g.move_to(pos.x, pos.y);
        g.line_to(mouse.x, mouse.y);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        v.extend(self.ball.overlays(stage));
        v
    }
}

/// BrokenForLoop, the "wrong way" to animate: FirstAnimation's ball (r = 40, centred
/// vertically) is moved by `for (i = 0; i < 500; i++) ball.x = i;` in one go at start.
/// The screen only updates at the end of a frame, so the ball never shows in between: it
/// simply appears at x = 499. There is no per-frame rule (`speed` 0).
pub struct BrokenForLoop;

impl Variant for BrokenForLoop {
    type Base = FirstAnimation;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-broken-for-loop",
        "BrokenForLoop",
        2,
        "\"Wrong way\": a for loop shows only the final state",
    );
    const PARAMS: FirstAnimationParams =
        FirstAnimationParams { speed: 0.0, for_loop: true, ..FirstAnimationParams::BOOK };
}

/// ClipEventMotion: the AS1 `onClipEvent(load)` / `onClipEvent(enterFrame)` code on a clip,
/// in AS3 terms: FirstAnimation's ball placed at (100, 100) once, then `x += 5` every frame.
pub struct ClipEventMotion;

impl Variant for ClipEventMotion {
    type Base = FirstAnimation;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-clip-event-motion",
        "ClipEventMotion",
        2,
        "AS1 clip-event style: start (100,100), x += 5 per frame",
    );
    const PARAMS: FirstAnimationParams =
        FirstAnimationParams { speed: 5.0, x: 100.0, y: Some(100.0), ..FirstAnimationParams::BOOK };
}

/// EventDemo: a red circle (r = 100) in a sprite at the stage centre that traces
/// "mouse down" when the button is pressed on it and "mouse up" when it is released on it.
///
/// Book bug: the listing registers `MouseEvent.CLICK` with `onClick` twice; the text says it
/// traces on every press and release, so this port listens for MOUSE_DOWN and MOUSE_UP.
#[derive(Debug)]
pub struct EventDemo {
    /// The circle's sprite.
    pub sprite: ObjectId,
}

impl BookDemo for EventDemo {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-event-demo",
        "EventDemo",
        2,
        "Traces \"mouse down\" / \"mouse up\" on a r=100 circle",
    )
    .mouse("press and release the mouse on the circle; watch the trace console");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let id = sprite(stage, |g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_circle(0.0, 0.0, 100.0);
            g.end_fill();
        })?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(id)?.set_position(w / 2.0, h / 2.0);
        for (kind, line) in [(EventType::MouseDown, "mouse down"), (EventType::MouseUp, "mouse up")]
        {
            stage.add_event_listener(id, kind, move |_: &mut Self, stage, _| {
                stage.trace(line);
                Ok(())
            });
        }
        Ok(EventDemo { sprite: id })
    }
}

crate::params! {
    /// FirstAnimation's constants, and the flags of the earlier listings it also runs.
    pub struct FirstAnimationParams {
        /// Pixels added to x every frame (the listing's `ball.x++`).
        pub speed: f64 = 1.0 => live("Speed (px/frame)", -10.0, 10.0, 0.5);
        /// Start x.
        pub x: f64 = 20.0;
        /// Start y; `None` is the middle of the stage (`stage.stageHeight / 2`).
        pub y: Option<f64> = None;
        /// Run `for (i = 0; i < 500; i++) ball.x = i;` once at start.
        pub for_loop: bool = false;
    }
}

/// FirstAnimation: a red ball (r = 40) starts at x = 20 in the middle of the stage's height;
/// an ENTER_FRAME listener on the ball itself adds `speed` = 1 to its x every frame, so on
/// frame n it is at x = 20 + n, leaving the stage for good on the right.
#[derive(Debug)]
pub struct FirstAnimation {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: FirstAnimationParams,
}

impl BookDemo for FirstAnimation {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-first-animation",
        "FirstAnimation",
        2,
        "Ball moves right 1 px per frame, forever",
    );
    type Params = FirstAnimationParams;

    fn new(stage: &mut Stage<Self>, p: FirstAnimationParams) -> DemoResult<Self> {
        let y = p.y.unwrap_or(stage.stage_height() / 2.0);
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, p.x, y)?;
        if p.for_loop {
            let b = stage.get_mut(ball.id)?;
            for i in 0..500 {
                b.set_x(f64::from(i));
            }
        }
        stage.add_event_listener(ball.id, EventType::EnterFrame, |me: &mut Self, stage, _| {
            let b = stage.get_mut(me.ball.id)?;
            b.set_x(b.x() + me.p.speed);
            Ok(())
        });
        Ok(FirstAnimation { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut FirstAnimationParams> {
        Some(&mut self.p)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let velocity = Point::new(self.p.speed, 0.0);
        self.ball.pos(stage).map(|at| vec![Overlay::Velocity { at, velocity }]).unwrap_or_default()
    }
}

/// Reparenting: two outline boxes at (60, 60) and (170, 60); the red ball (r = 40) starts as
/// a child of the first. Clicking the ball adds it to the second box: its local (0, 0) is
/// kept, so it jumps 110 px right with its graphics intact.
#[derive(Debug)]
pub struct Reparenting {
    /// The two boxes.
    pub parents: [ObjectId; 2],
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for Reparenting {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-reparenting",
        "Reparenting",
        2,
        "Clicking the ball moves it from one box to the other",
    )
    .mouse("click the ball");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let mut parents = [ObjectId::default(); 2];
        for (parent, x) in parents.iter_mut().zip([60.0, 170.0]) {
            *parent = parent_box(stage, x, 60.0)?;
        }
        let ball = Ball::new(stage, 40.0, 0xFF0000)?;
        stage.add_child(parents[0], ball.id)?;
        stage.add_event_listener(ball.id, EventType::Click, |me: &mut Self, stage, _| {
            Ok(stage.add_child(me.parents[1], me.ball.id)?)
        });
        Ok(Reparenting { parents, ball })
    }
}

/// Reparenting2: Reparenting refactored so each box is a `ParentBox` that draws its own
/// 1 px black 100 × 100 outline (this port's `parent_box`, which Reparenting already uses);
/// the same scene and the same click: the ball jumps from the box at (60, 60) into the one
/// at (170, 60).
pub struct Reparenting2;

impl Variant for Reparenting2 {
    type Base = Reparenting;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-reparenting2",
        "Reparenting2",
        2,
        "Reparenting refactored with a self-drawing ParentBox class",
    )
    .mouse("click the ball");
    const PARAMS: () = ();
}

/// MouseEvents: a red circle (r = 50) in a sprite at the stage centre with one listener
/// registered for all ten MouseEvent types, tracing each event's type ("mouseOver",
/// "mouseMove", "mouseDown", "click", "mouseWheel", …) as it happens on the circle. As in
/// Flash, "doubleClick" never shows: the sprite's `doubleClickEnabled` is left false.
#[derive(Debug)]
pub struct MouseEvents {
    /// The circle's sprite.
    pub sprite: ObjectId,
}

impl BookDemo for MouseEvents {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-mouse-events",
        "MouseEvents",
        2,
        "Traces every MouseEvent type on a circle, wheel included",
    )
    .mouse("move over the circle, press, release, turn the wheel; watch the trace console");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let id = sprite(stage, |g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_circle(0.0, 0.0, 50.0);
            g.end_fill();
        })?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(id)?.set_position(w / 2.0, h / 2.0);
        let on_mouse_event = stage.listener(|_: &mut Self, stage, event| {
            stage.trace(event.kind().as_str());
            Ok(())
        });
        use EventType::*;
        for kind in [
            Click,
            DoubleClick,
            MouseDown,
            MouseMove,
            MouseOut,
            MouseOver,
            MouseUp,
            MouseWheel,
            RollOut,
            RollOver,
        ] {
            stage.add_listener(id, kind, on_mouse_event)?;
        }
        Ok(MouseEvents { sprite: id })
    }
}

/// KeyboardEvents: draws nothing; KEY_DOWN and KEY_UP listeners on the stage trace the
/// event's type, "keyDown" or "keyUp", for any key, whatever has focus (a held key repeats
/// "keyDown").
#[derive(Debug)]
pub struct KeyboardEvents;

impl BookDemo for KeyboardEvents {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch02-keyboard-events",
        "KeyboardEvents",
        2,
        "Console only: traces keyDown / keyUp from stage listeners",
    )
    .keys("press and release any key; watch the trace console");
    type Params = ();

    fn new(_: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(KeyboardEvents)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if matches!(event.kind(), EventType::KeyDown | EventType::KeyUp) {
            stage.trace(event.kind().as_str());
        }
        Ok(())
    }
}

/// KeyCodes: a red ball (r = 40) at the centre; each arrow KEY_DOWN (auto-repeat included)
/// moves it 10 px; other keys do nothing.
#[derive(Debug)]
pub struct KeyCodes {
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for KeyCodes {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch02-key-codes", "KeyCodes", 2, "Arrow keys move the ball 10 px per press")
            .keys("arrow keys move the ball");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(KeyCodes { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)? })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data().filter(|_| event.kind() == EventType::KeyDown) else {
            return Ok(());
        };
        let ball = stage.get_mut(self.ball.id)?;
        match key.key_code {
            Keyboard::UP => ball.set_y(ball.y() - 10.0),
            Keyboard::DOWN => ball.set_y(ball.y() + 10.0),
            Keyboard::LEFT => ball.set_x(ball.x() - 10.0),
            Keyboard::RIGHT => ball.set_x(ball.x() + 10.0),
            _ => {}
        }
        Ok(())
    }
}
