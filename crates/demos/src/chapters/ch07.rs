//! Chapter 7, user interaction: pressing, dragging and throwing.

use crate::helpers::{Ball, drop_on_release};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::Stage;
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::{Point, Rectangle};
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::throw::VelocityTracker;
use kinetica_core::stage::{ListenerId, ListenerResult};

/// MouseEvents (console only): a red ball (r = 40) at (100, 100) and the stage each listen
/// for MOUSE_DOWN, MOUSE_UP and MOUSE_MOVE and trace `"mouse down - ball"`,
/// `"mouse up - stage"` and so on. The ball hears only what happens over its circle; the stage
/// hears everything, so over the ball each event is traced twice, ball first (the event
/// bubbles from the ball up to the stage).
///
/// The printed listing registers every handler for `MouseEvent.CLICK` (a text-extraction
/// error); the handler names and the prose give the intended down/up/move pairs.
#[derive(Debug)]
pub struct MouseEvents {
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for MouseEvents {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-mouse-events",
        "MouseEvents",
        7,
        "Console only: traces mouse down/up/move on the ball and the stage",
    )
    .mouse("press, release and move on and off the ball; watch the trace console");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        let root = stage.root();
        for (target, who) in [(ball.id, "ball"), (root, "stage")] {
            for (kind, what) in [
                (EventType::MouseDown, "mouse down"),
                (EventType::MouseUp, "mouse up"),
                (EventType::MouseMove, "mouse move"),
            ] {
                stage.add_event_listener(target, kind, move |_: &mut Self, stage, _| {
                    stage.trace(format!("{what} - {who}"));
                    Ok(())
                });
            }
        }
        Ok(MouseEvents { ball })
    }
}

/// MouseMoveDrag: dragging by hand. Pressing the red ball (r = 40, at (100, 100)) adds
/// MOUSE_MOVE and MOUSE_UP listeners to the stage; each move sets the ball's centre to the
/// mouse (so it jumps to centre itself under the pointer), and the release removes both
/// listeners again.
///
/// The printed listing names every handler `onMouseClick` for `MouseEvent.CLICK` (a
/// text-extraction error); the prose gives the intended MOUSE_DOWN on the ball and
/// MOUSE_MOVE/MOUSE_UP on the stage.
#[derive(Debug)]
pub struct MouseMoveDrag {
    /// The ball.
    pub ball: Ball,
    /// The stage's MOUSE_MOVE handler, registered only while dragging.
    pub on_move: ListenerId,
    /// The stage's MOUSE_UP handler, registered only while dragging.
    pub on_up: ListenerId,
}

impl BookDemo for MouseMoveDrag {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-mouse-move-drag",
        "MouseMoveDrag",
        7,
        "Drag by setting the ball centre to the mouse on each MOUSE_MOVE",
    )
    .mouse("drag the ball: its centre snaps to the pointer");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        let on_move = stage.listener(|me: &mut Self, stage, _| {
            let mouse = stage.mouse_position();
            Ok(me.ball.set_pos(stage, mouse)?)
        });
        let on_up = stage.listener(|me: &mut Self, stage, _| {
            let root = stage.root();
            stage.remove_event_listener(root, EventType::MouseUp, me.on_up, false);
            stage.remove_event_listener(root, EventType::MouseMove, me.on_move, false);
            Ok(())
        });
        stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            let root = stage.root();
            stage.add_listener(root, EventType::MouseUp, me.on_up)?;
            Ok(stage.add_listener(root, EventType::MouseMove, me.on_move)?)
        });
        Ok(MouseMoveDrag { ball, on_move, on_up })
    }
}

crate::params! {
    /// Drag's flags for its variants.
    pub struct DragParams {
        /// `startDrag(true)`: the ball's centre locks to the pointer.
        pub lock_center: bool = false;
        /// Confine the drag to [`DRAG_BOUNDS`].
        pub bounded: bool = false;
    }
}

/// The bounds of the bounded drag, `new Rectangle(100, 100, 300, 300)`: x, y, width and
/// height (not left, top, right, bottom as the prose says), so the ball's centre stays in
/// [100, 400] × [100, 400].
pub const DRAG_BOUNDS: Rectangle = Rectangle::new(100.0, 100.0, 300.0, 300.0);

/// Drag: pressing the red ball (r = 40, at (100, 100)) calls `startDrag()`, which keeps the
/// offset between pointer and centre, so the ball does not jump; the stage's MOUSE_UP calls
/// `stopDrag()`.
#[derive(Debug)]
pub struct Drag {
    /// The ball.
    pub ball: Ball,
    /// The flags.
    pub p: DragParams,
}

impl BookDemo for Drag {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch07-drag", "Drag", 7, "Dragging a ball with startDrag / stopDrag")
            .mouse("drag the ball");
    type Params = DragParams;

    fn new(stage: &mut Stage<Self>, p: DragParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            let bounds = me.p.bounded.then_some(DRAG_BOUNDS);
            Ok(stage.start_drag(me.ball.id, me.p.lock_center, bounds)?)
        });
        Ok(Drag { ball, p })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp && stage.dragged().is_some() {
            stage.stop_drag();
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        if !self.p.bounded {
            return Vec::new();
        }
        let (a, c) = (DRAG_BOUNDS.top_left(), DRAG_BOUNDS.bottom_right());
        let corners = [a, Point::new(c.x, a.y), c, Point::new(a.x, c.y), a];
        corners.windows(2).map(|w| Overlay::Segment { from: w[0], to: w[1] }).collect()
    }
}

/// Drag with `startDrag(true)`: the ball's centre snaps to the pointer when pressed.
pub struct DragLockCenter;

impl Variant for DragLockCenter {
    type Base = Drag;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-drag-lock-center",
        "DragLockCenter",
        7,
        "startDrag(true): the ball's centre snaps to the mouse",
    )
    .mouse("press near the ball's edge and drag: its centre jumps to the pointer");
    const PARAMS: DragParams = DragParams { lock_center: true, ..DragParams::BOOK };
}

/// Drag with `startDrag(false, new Rectangle(100, 100, 300, 300))`: the ball's centre stays
/// inside x, y ∈ [100, 400] however far the pointer goes.
pub struct DragBounds;

impl Variant for DragBounds {
    type Base = Drag;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-drag-bounds",
        "DragBounds",
        7,
        "startDrag confined to Rectangle(100,100,300,300)",
    )
    .mouse("drag the ball toward the edges: it stops at the rectangle");
    const PARAMS: DragParams = DragParams { bounded: true, ..DragParams::BOOK };
}

crate::params! {
    /// DragAndMove1's and DragAndMove2's constants (Bouncing2's).
    pub struct DragAndMoveParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// Bouncing2's frame: gravity, move, bounce off the live stage's walls.
fn fall_and_bounce<S>(
    stage: &mut Stage<S>,
    ball: &mut Ball,
    p: &DragAndMoveParams,
) -> ListenerResult {
    ball.vel.y += p.gravity;
    let mut pos = ball.advance(stage)?;
    let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
    let half = ball.half();
    walls.bounce(&mut pos, &mut ball.vel, half, p.bounce);
    Ok(ball.set_pos(stage, pos)?)
}

/// A red ball (r = 40) at the centre with vx ∈ [−5, 5), vy = −10, which `startDrag()`s
/// when pressed; the stage's MOUSE_UP drops it.
fn draggable_ball<S: 'static>(
    stage: &mut Stage<S>,
    on_press: impl FnMut(&mut S, &mut Stage<S>, &mut Event) -> ListenerResult + 'static,
) -> DemoResult<Ball> {
    let (w, h) = (stage.stage_width(), stage.stage_height());
    let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
    ball.vel = Point::new(stage.random() * 10.0 - 5.0, -10.0);
    stage.add_event_listener(ball.id, EventType::MouseDown, on_press);
    Ok(ball)
}

/// DragAndMove1: Bouncing2 (a red ball, r = 40, from the centre with vx ∈ [−5, 5), vy = −10,
/// `gravity` 0.5, `bounce` −0.7 off the walls) plus Drag's press and release. The motion
/// keeps running while the ball is dragged, so it slips out of the pointer's hold every
/// frame, and on release it flies off with whatever velocity it had.
#[derive(Debug)]
pub struct DragAndMove1 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: DragAndMoveParams,
}

impl BookDemo for DragAndMove1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-drag-and-move1",
        "DragAndMove1",
        7,
        "Bouncing2 motion keeps running during the drag; the ball slips away",
    )
    .mouse("drag the bouncing ball: it slips out of your hand");
    type Params = DragAndMoveParams;

    fn new(stage: &mut Stage<Self>, p: DragAndMoveParams) -> DemoResult<Self> {
        let ball = draggable_ball(stage, |me: &mut Self, stage, _| {
            Ok(stage.start_drag(me.ball.id, false, None)?)
        })?;
        Ok(DragAndMove1 { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut DragAndMoveParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        fall_and_bounce(stage, &mut self.ball, &self.p)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        drop_on_release(stage, event);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

/// DragAndMove2: DragAndMove1 with the motion paused during the drag. The press zeroes the
/// velocity and stops the ENTER_FRAME motion; the release restarts it, so the dropped ball
/// falls straight down from rest.
///
/// The book removes and re-adds its ENTER_FRAME handler; here the motion is skipped while
/// the stage reports a drag, in the same frames.
#[derive(Debug)]
pub struct DragAndMove2 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: DragAndMoveParams,
}

impl BookDemo for DragAndMove2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-drag-and-move2",
        "DragAndMove2",
        7,
        "Motion paused during the drag; the dropped ball falls straight down",
    )
    .mouse("drag the ball and drop it");
    type Params = DragAndMoveParams;

    fn new(stage: &mut Stage<Self>, p: DragAndMoveParams) -> DemoResult<Self> {
        let ball = draggable_ball(stage, |me: &mut Self, stage, _| {
            me.ball.vel = Point::ZERO;
            Ok(stage.start_drag(me.ball.id, false, None)?)
        })?;
        Ok(DragAndMove2 { ball, p })
    }

    fn params_mut(&mut self) -> Option<&mut DragAndMoveParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if stage.dragged().is_some() {
            return Ok(());
        }
        fall_and_bounce(stage, &mut self.ball, &self.p)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        drop_on_release(stage, event);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}

crate::params! {
    /// Throwing's constants.
    pub struct ThrowingParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// Throwing: a red ball (r = 40) from the centre with vx ∈ [−5, 5), vy = −10, falling under
/// `gravity` = 0.5 and bouncing off the walls with `bounce` = −0.7. Pressing the ball drags
/// it; while dragged the frame only tracks its velocity (`v = pos − old`), so releasing it
/// throws it with the last frame's motion.
///
/// The book swaps two ENTER_FRAME handlers in the mouse handlers; here `tracker` picks the
/// branch, which runs in the same frames.
#[derive(Debug)]
pub struct Throwing {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The drag's velocity sampler, while dragging.
    pub tracker: Option<VelocityTracker>,
    /// The constants.
    pub p: ThrowingParams,
}

impl BookDemo for Throwing {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch07-throwing",
        "Throwing",
        7,
        "Drag the ball and throw it; it falls and bounces",
    )
    .mouse("drag the ball and let go while moving");
    type Params = ThrowingParams;

    fn new(stage: &mut Stage<Self>, p: ThrowingParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(stage.random() * 10.0 - 5.0, -10.0);
        stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            me.tracker = Some(VelocityTracker::new(me.ball.pos(stage)?));
            Ok(stage.start_drag(me.ball.id, false, None)?)
        });
        Ok(Throwing { ball, tracker: None, p })
    }

    fn params_mut(&mut self) -> Option<&mut ThrowingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if let Some(tracker) = &mut self.tracker {
            self.ball.vel = tracker.track(self.ball.pos(stage)?);
            return Ok(());
        }
        self.ball.vel.y += self.p.gravity;
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp && self.tracker.take().is_some() {
            stage.stop_drag();
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}
