//! Chapter 8, easing and springing.

use crate::helpers::{Ball, arrow, drop_on_release};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Point;
use kinetica_core::motion::easing::{Easing, ease};
use kinetica_core::motion::spring::Spring;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{DisplayError, Graphics, ObjectId, Stage};

/// The stage centre, which the book's field initialisers capture once at construction.
fn centre<S>(stage: &Stage<S>) -> Point {
    Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0)
}

/// Springs `ball` one frame toward `target` and moves its sprite.
fn spring_ball<S>(
    stage: &mut Stage<S>,
    ball: &mut Ball,
    spring: Spring,
    target: Point,
) -> Result<Point, DisplayError> {
    let mut pos = ball.pos(stage)?;
    spring.step(&mut pos, &mut ball.vel, target);
    ball.set_pos(stage, pos)?;
    Ok(pos)
}

/// The document's own graphics, cleared for this frame's lines, with the book's
/// `lineStyle(1)` (1 px black); they draw beneath every ball.
fn lines<S>(stage: &mut Stage<S>) -> Result<&mut Graphics, DisplayError> {
    let root = stage.root();
    let g = stage.graphics(root)?;
    g.clear();
    g.line_style(1.0, 0, 1.0);
    Ok(g)
}

/// A target marker and the ball's velocity.
fn toward<S>(stage: &Stage<S>, ball: &Ball, target: Point) -> Vec<Overlay> {
    let mut v = vec![Overlay::Marker { at: target }];
    v.extend(ball.overlays(stage));
    v
}

crate::params! {
    /// Easing1's constant and the flags of its "easing other properties" variants.
    pub struct Easing1Params {
        /// Fraction of the remaining distance covered per frame.
        pub easing: f64 = 0.2 => live("Easing", 0.01, 1.0, 0.01);
        /// Ease the ball's alpha from 0 to 1 (EaseAlpha).
        pub alpha: bool = false;
        /// Ease an Arrow's rotation from 90 to 270 (EaseRotation).
        pub rotation: bool = false;
        /// Ease the ball's colour from red to blue, channel by channel (EaseColor).
        pub color: bool = false;
    }
}

/// EaseColor's start colour (red) as (red, green, blue).
pub const COLOR_FROM: [f64; 3] = [255.0, 0.0, 0.0];
/// EaseColor's target colour (blue).
pub const COLOR_TO: [f64; 3] = [0.0, 0.0, 255.0];

/// Easing1: a red ball (r = 40) from (0, 0) eases to the stage centre (taken once, at the
/// start): each frame `v = (target − pos) · easing` and `pos += v`, with `easing` = 0.2, so
/// it covers a fifth of what is left, (55, 40), (99, 72), (134.2, 97.6) …, slowing as it
/// nears the centre and never quite arriving.
///
/// The flags run the book's "easing isn't just for motion" snippets on a sprite resting at
/// the centre: `alpha` 0 → 1, an Arrow's `rotation` 90 → 270, or the colour red → blue.
#[derive(Debug)]
pub struct Easing1 {
    /// The ball, or the arrow for the rotation variant.
    pub sprite: ObjectId,
    /// The target point.
    pub target: Point,
    /// The last frame's step, `(target − pos) · easing`.
    pub vel: Point,
    /// EaseColor's channels, eased as fractions.
    pub rgb: [f64; 3],
    /// The constants.
    pub p: Easing1Params,
}

impl Easing1 {
    /// The fill colour, `red << 16 | green << 8 | blue`: the shifts truncate each eased
    /// channel to a whole number (163.2 → 163), so red reaches 0 through the truncation.
    pub fn color(&self) -> u32 {
        let [r, g, b] = self.rgb.map(|c| c as u32);
        r << 16 | g << 8 | b
    }
}

impl BookDemo for Easing1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-easing1",
        "Easing1",
        8,
        "Ball eases from (0,0) to the stage centre, easing 0.2",
    );
    type Params = Easing1Params;

    fn new(stage: &mut Stage<Self>, p: Easing1Params) -> DemoResult<Self> {
        let target = centre(stage);
        let sprite = if p.rotation { arrow(stage)? } else { Ball::new(stage, 40.0, 0xFF0000)?.id };
        let o = stage.get_mut(sprite)?;
        if p.alpha || p.rotation || p.color {
            o.set_position(target.x, target.y);
        }
        if p.alpha {
            o.set_alpha(0.0);
        }
        if p.rotation {
            o.set_rotation(90.0);
        }
        Ok(Easing1 { sprite, target, vel: Point::ZERO, rgb: COLOR_FROM, p })
    }

    fn params_mut(&mut self) -> Option<&mut Easing1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let e = self.p.easing;
        let o = stage.get_mut(self.sprite)?;
        self.vel = (self.target - o.position()) * e;
        o.set_position(o.x() + self.vel.x, o.y() + self.vel.y);
        if self.p.alpha {
            o.set_alpha(ease(o.alpha(), 1.0, e));
        }
        if self.p.rotation {
            o.set_rotation(ease(o.rotation(), 270.0, e));
        }
        if self.p.color {
            for (c, to) in self.rgb.iter_mut().zip(COLOR_TO) {
                *c = ease(*c, to, e);
            }
            let g = stage.graphics(self.sprite)?;
            g.clear();
            g.begin_fill(self.color(), 1.0);
            g.draw_circle(0.0, 0.0, 40.0);
            g.end_fill();
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let Ok(o) = stage.get(self.sprite) else { return Vec::new() };
        let at = o.position();
        vec![Overlay::Marker { at: self.target }, Overlay::Velocity { at, velocity: self.vel }]
    }
}

crate::params! {
    /// The easing constant of Easing2 and EasingOff.
    pub struct EasingParams {
        /// Fraction of the remaining distance covered per frame.
        pub easing: f64 = 0.2 => live("Easing", 0.01, 1.0, 0.01);
    }
}

/// Easing2: Easing1's ball (r = 40, from (0, 0), `easing` 0.2 toward the centre) made
/// draggable. Pressing it starts a `startDrag()` and pauses the easing; the stage's MOUSE_UP
/// drops it and the easing resumes from where it was dropped, back to the centre.
///
/// The book removes and re-adds its ENTER_FRAME handler; here the easing is skipped while
/// the stage reports a drag, in the same frames. The printed listing's
/// `MouseEvent.CLICK` is a text-extraction error for MOUSE_DOWN.
#[derive(Debug)]
pub struct Easing2 {
    /// The ball; `vel` is the last step.
    pub ball: Ball,
    /// The centre.
    pub target: Point,
    /// The constant.
    pub p: EasingParams,
}

impl BookDemo for Easing2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-easing2",
        "Easing2",
        8,
        "Drag the ball; on release it eases back to the centre",
    )
    .mouse("drag the ball away and let go");
    type Params = EasingParams;

    fn new(stage: &mut Stage<Self>, p: EasingParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?;
        stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, _| {
            me.ball.vel = Point::ZERO;
            Ok(stage.start_drag(me.ball.id, false, None)?)
        });
        Ok(Easing2 { ball, target: centre(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut EasingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if stage.dragged().is_some() {
            return Ok(());
        }
        self.ball.vel = (self.target - self.ball.pos(stage)?) * self.p.easing;
        self.ball.advance(stage)?;
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        drop_on_release(stage, event);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        toward(stage, &self.ball, self.target)
    }
}

/// EasingOff: a red ball (r = 40) from (0, H/2) eases along x toward `targetX` = W/2 with
/// `easing` 0.2. Once `|dx| < 1` it snaps onto the target, removes its own ENTER_FRAME
/// listener and traces `"done"`: on frame 27 on the 550 px stage.
///
/// The printed listing's else branch is garbled (`ball.x = targetX - dx * easing`); the
/// prose's `ball.x += dx * easing` is used. The listener sits on the ball rather than the
/// document, whose stage root also carries the registry's frame hook, so
/// `hasEventListener(ENTER_FRAME)` on the ball shows it gone.
#[derive(Debug)]
pub struct EasingOff {
    /// The ball.
    pub ball: Ball,
    /// W/2, taken at the start.
    pub target_x: f64,
    /// The constant.
    pub p: EasingParams,
}

impl BookDemo for EasingOff {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-easing-off",
        "EasingOff",
        8,
        "Ease on x, then snap to the target and remove the listener",
    );
    type Params = EasingParams;

    fn new(stage: &mut Stage<Self>, p: EasingParams) -> DemoResult<Self> {
        let h = stage.stage_height();
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 0.0, h / 2.0)?;
        stage.add_event_listener(ball.id, EventType::EnterFrame, |me: &mut Self, stage, _| {
            let b = stage.get_mut(me.ball.id)?;
            let mut x = b.x();
            let done = Easing::new(me.p.easing).step_1d(&mut x, me.target_x);
            b.set_x(x);
            if done {
                let this = stage.current_listener().ok_or("EasingOff runs as a listener")?;
                stage.remove_event_listener(me.ball.id, EventType::EnterFrame, this, false);
                stage.trace("done");
            }
            Ok(())
        });
        Ok(EasingOff { ball, target_x: stage.stage_width() / 2.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut EasingParams> {
        Some(&mut self.p)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let y = self.ball.pos(stage).map_or(0.0, |p| p.y);
        vec![Overlay::Marker { at: Point::new(self.target_x, y) }]
    }
}

crate::params! {
    /// EaseToMouse's constants; more than one ball makes MouseTrailer.
    pub struct EaseToMouseParams {
        /// Fraction of the remaining distance covered per frame.
        pub easing: f64 = 0.2 => live("Easing", 0.01, 1.0, 0.01);
        /// Number of balls; each after the first eases toward the one before it.
        pub count: usize = 1 => restart("Balls", 1.0, 30.0, 1.0);
        /// Ball radius.
        pub radius: f64 = 40.0;
    }
}

/// EaseToMouse: a red ball (r = 40) from (0, 0) eases toward the mouse, `v = (mouse − pos) ·
/// easing` with `easing` 0.2, so it moves faster the farther away the mouse is. With
/// `count` balls each later one eases toward the one before it (the MouseTrailer variant).
#[derive(Debug)]
pub struct EaseToMouse {
    /// The balls, the one easing to the mouse first; `vel` is the last step.
    pub balls: Vec<Ball>,
    /// The constants.
    pub p: EaseToMouseParams,
}

impl BookDemo for EaseToMouse {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-ease-to-mouse", "EaseToMouse", 8, "Ball eases toward the mouse")
            .mouse("move the mouse");
    type Params = EaseToMouseParams;

    fn new(stage: &mut Stage<Self>, p: EaseToMouseParams) -> DemoResult<Self> {
        let balls = (0..p.count).map(|_| Ball::new(stage, p.radius, 0xFF0000));
        Ok(EaseToMouse { balls: balls.collect::<Result<_, _>>()?, p })
    }

    fn params_mut(&mut self) -> Option<&mut EaseToMouseParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mut target = stage.mouse_position();
        for ball in &mut self.balls {
            ball.vel = (target - ball.pos(stage)?) * self.p.easing;
            target = ball.advance(stage)?;
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        v.extend(self.balls.iter().flat_map(|b| b.overlays(stage)));
        v
    }
}

/// The book's suggested mouse trailer (no listing; this one is the port's): ten red balls
/// (r = 10) from (0, 0); the first eases toward the mouse, each of the others toward the
/// one before it (already moved this frame), with `easing` 0.2.
pub struct MouseTrailer;

impl Variant for MouseTrailer {
    type Base = EaseToMouse;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-mouse-trailer",
        "MouseTrailer",
        8,
        "Chain of clips, each easing toward the one before it",
    )
    .mouse("move the mouse: the balls trail behind it");
    const PARAMS: EaseToMouseParams =
        EaseToMouseParams { count: 10, radius: 10.0, ..EaseToMouseParams::BOOK };
}

/// Easing1 easing the ball's `alpha` (the book's snippet): the ball rests at the centre,
/// starts invisible (alpha 0) and fades in, `alpha += (1 − alpha) · easing`: 0.2, 0.36,
/// 0.488 …  (Swapping 0 and 1 fades it out.)
pub struct EaseAlpha;

impl Variant for EaseAlpha {
    type Base = Easing1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-ease-alpha",
        "EaseAlpha",
        8,
        "Ease alpha from 0 to 1 (or reversed, to fade out)",
    );
    const PARAMS: Easing1Params = Easing1Params { alpha: true, ..Easing1Params::BOOK };
}

/// Easing1 easing an Arrow's `rotation` from 90 toward 270 (the book's snippet), at the
/// centre: `rotation += (270 − rotation) · easing`. The rotation reads back in (−180, 180]
/// as Flash's does, so after 126, 154.8 and 177.84 the arrow reads −163.73 and is eased the
/// other way round: it never settles, cycling round about every eight frames.
pub struct EaseRotation;

impl Variant for EaseRotation {
    type Base = Easing1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-ease-rotation",
        "EaseRotation",
        8,
        "Ease an Arrow's rotation from 90 to 270",
    );
    const PARAMS: Easing1Params = Easing1Params { rotation: true, ..Easing1Params::BOOK };
}

/// Easing1 easing a colour (the book's snippet): the ball at the centre starts red, and
/// each frame red, green and blue are eased separately toward blue (0, 0, 255), recombined
/// as `red << 16 | green << 8 | blue` (whole numbers) and used as the ball's fill:
/// 0xCC0033, 0xA3005B, 0x82007C … Red reaches 0 through the truncation; blue stalls a hair
/// below 255 (254.99999999999994, where a fifth of the gap rounds away), so the ball ends
/// 0x0000FE.
pub struct EaseColor;

impl Variant for EaseColor {
    type Base = Easing1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-ease-color",
        "EaseColor",
        8,
        "Ease colour red to blue per channel, then recombine",
    );
    const PARAMS: Easing1Params = Easing1Params { color: true, ..Easing1Params::BOOK };
}

crate::params! {
    /// Spring1's constant.
    pub struct Spring1Params {
        /// Fraction of the distance added to the velocity each frame.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
    }
}

/// Spring1: a red ball (r = 40) from (0, H/2) springs along x to `targetX` = W/2:
/// `vx += (targetX − x) · spring`, `x += vx`, with `spring` 0.1 and no friction, so it swings
/// through the target and back forever, each swing as fast as the last (10, 29, 55.1, 85.69,
/// 117.711 … on a 100 px pull).
#[derive(Debug)]
pub struct Spring1 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// W/2, taken at the start.
    pub target_x: f64,
    /// The constant.
    pub p: Spring1Params,
}

impl BookDemo for Spring1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-spring1",
        "Spring1",
        8,
        "1-D spring to the centre with no friction: oscillates forever",
    );
    type Params = Spring1Params;

    fn new(stage: &mut Stage<Self>, p: Spring1Params) -> DemoResult<Self> {
        let h = stage.stage_height();
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 0.0, h / 2.0)?;
        Ok(Spring1 { ball, target_x: stage.stage_width() / 2.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Spring1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let target = Point::new(self.target_x, self.ball.pos(stage)?.y);
        spring_ball(stage, &mut self.ball, Spring::new(self.p.spring, 1.0), target)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let y = self.ball.pos(stage).map_or(0.0, |p| p.y);
        toward(stage, &self.ball, Point::new(self.target_x, y))
    }
}

crate::params! {
    /// A spring's constants: Spring2's and Spring4's.
    pub struct SpringParams {
        /// Fraction of the distance added to the velocity each frame.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
    }
}

/// Spring2: Spring1 with `friction` 0.95 applied after the spring's pull and before the
/// move, so the ball swings less each time and settles at the centre (within 1 px and
/// 1 px/frame from frame 173).
#[derive(Debug)]
pub struct Spring2 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// W/2, taken at the start.
    pub target_x: f64,
    /// The constants.
    pub p: SpringParams,
}

impl BookDemo for Spring2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-spring2",
        "Spring2",
        8,
        "Spring1 with friction 0.95: settles at the centre",
    );
    type Params = SpringParams;

    fn new(stage: &mut Stage<Self>, p: SpringParams) -> DemoResult<Self> {
        let h = stage.stage_height();
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 0.0, h / 2.0)?;
        Ok(Spring2 { ball, target_x: stage.stage_width() / 2.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut SpringParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let target = Point::new(self.target_x, self.ball.pos(stage)?.y);
        let spring = Spring::new(self.p.spring, self.p.friction);
        spring_ball(stage, &mut self.ball, spring, target)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let y = self.ball.pos(stage).map_or(0.0, |p| p.y);
        toward(stage, &self.ball, Point::new(self.target_x, y))
    }
}

crate::params! {
    /// Spring3's constants.
    pub struct Spring3Params {
        /// Fraction of the distance added to the velocity each frame.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
        /// The ball's starting vx (the book suggests 50).
        pub vx0: f64 = 0.0 => restart("Initial vx", -100.0, 100.0, 1.0);
    }
}

/// Spring3: a red ball (r = 40) from (0, 0) at rest springs in 2-D to the centre (taken at
/// the start) with `spring` 0.1 and `friction` 0.95. With no starting velocity the only
/// force points at the target, so it swings along the straight line y = (200/275)·x.
#[derive(Debug)]
pub struct Spring3 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The centre.
    pub target: Point,
    /// The constants.
    pub p: Spring3Params,
}

impl BookDemo for Spring3 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-spring3", "Spring3", 8, "2-D spring to the centre with friction");
    type Params = Spring3Params;

    fn new(stage: &mut Stage<Self>, p: Spring3Params) -> DemoResult<Self> {
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?;
        ball.vel.x = p.vx0;
        Ok(Spring3 { ball, target: centre(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut Spring3Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction);
        spring_ball(stage, &mut self.ball, spring, self.target)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        toward(stage, &self.ball, self.target)
    }
}

/// Spring3 starting with `vx = 50` (the book's suggestion): the sideways start bends the
/// path into loose loops around the centre before it settles.
pub struct Spring3InitialVx;

impl Variant for Spring3InitialVx {
    type Base = Spring3;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-spring3-initial-vx",
        "Spring3InitialVx",
        8,
        "Spring3 with a starting vx=50, so the path curves",
    );
    const PARAMS: Spring3Params = Spring3Params { vx0: 50.0, ..Spring3Params::BOOK };
}

/// Spring4: Spring3 (a red ball, r = 40, from (0, 0), `spring` 0.1, `friction` 0.95) with
/// the mouse as the target, recomputed every frame.
#[derive(Debug)]
pub struct Spring4 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: SpringParams,
}

impl BookDemo for Spring4 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-spring4", "Spring4", 8, "Spring3 with the mouse as the target")
            .mouse("move the mouse: the ball springs to it");
    type Params = SpringParams;

    fn new(stage: &mut Stage<Self>, p: SpringParams) -> DemoResult<Self> {
        Ok(Spring4 { ball: Ball::new(stage, 40.0, 0xFF0000)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut SpringParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction);
        let mouse = stage.mouse_position();
        spring_ball(stage, &mut self.ball, spring, mouse)?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        toward(stage, &self.ball, stage.mouse_position())
    }
}

crate::params! {
    /// Spring5's constants.
    pub struct Spring5Params {
        /// Fraction of the distance added to the velocity each frame.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
        /// Added to vy each frame after the spring's pull.
        pub gravity: f64 = 5.0 => live("Gravity", 0.0, 20.0, 0.5);
    }
}

/// Spring5: a red ball (r = 40, from (0, 0)) springs to the mouse with `spring` 0.1,
/// `friction` 0.95 and `gravity` 5 (added after the pull, before friction), hanging
/// `gravity / spring` = 50 px below a still mouse; a 1 px black line drawn on the document
/// joins the ball to the mouse.
#[derive(Debug)]
pub struct Spring5 {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: Spring5Params,
}

impl BookDemo for Spring5 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-spring5",
        "Spring5",
        8,
        "Spring to the mouse with gravity 5 and a line",
    )
    .mouse("move the mouse: the ball hangs from it");
    type Params = Spring5Params;

    fn new(stage: &mut Stage<Self>, p: Spring5Params) -> DemoResult<Self> {
        Ok(Spring5 { ball: Ball::new(stage, 40.0, 0xFF0000)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut Spring5Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction).with_gravity(self.p.gravity);
        let mouse = stage.mouse_position();
        let at = spring_ball(stage, &mut self.ball, spring, mouse)?;
        let g = lines(stage)?;
        g.move_to(at.x, at.y);
        g.line_to(mouse.x, mouse.y);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        toward(stage, &self.ball, stage.mouse_position())
    }
}

crate::params! {
    /// Chain's constants.
    pub struct ChainParams {
        /// Spring constant.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.8 => live("Friction", 0.0, 1.0, 0.01);
        /// Added to vy each frame.
        pub gravity: f64 = 5.0 => live("Gravity", 0.0, 20.0, 0.5);
    }
}

/// Chain: three red balls (r = 20, from (0, 0)) hang from the mouse on springs, each
/// springing to the one before's *already updated* position (`spring` 0.1, `friction` 0.8,
/// `gravity` 5), joined by a 1 px black line drawn on the document under them. With the mouse
/// still they settle 50 px apart below it.
#[derive(Debug)]
pub struct Chain {
    /// The balls, ball0 first.
    pub balls: [Ball; 3],
    /// The constants.
    pub p: ChainParams,
}

impl BookDemo for Chain {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch08-chain", "Chain", 8, "Three balls on springs hang from the mouse")
            .mouse("move the mouse: the chain hangs from it");
    type Params = ChainParams;

    fn new(stage: &mut Stage<Self>, p: ChainParams) -> DemoResult<Self> {
        let ball = |stage: &mut Stage<Self>| Ball::new(stage, 20.0, 0xFF0000);
        Ok(Chain { balls: [ball(stage)?, ball(stage)?, ball(stage)?], p })
    }

    fn params_mut(&mut self) -> Option<&mut ChainParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction).with_gravity(self.p.gravity);
        let mouse = stage.mouse_position();
        let mut line = vec![mouse];
        for ball in &mut self.balls {
            let mut pos = ball.pos(stage)?;
            spring.step(&mut pos, &mut ball.vel, line[line.len() - 1]);
            ball.set_pos(stage, pos)?;
            line.push(pos);
        }
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        g.line_style(1.0, 0, 1.0);
        g.move_to(mouse.x, mouse.y);
        for p in &line[1..] {
            g.line_to(p.x, p.y);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        v.extend(self.balls.iter().flat_map(|b| b.overlays(stage)));
        v
    }
}

crate::params! {
    /// ChainArray's constants (Chain's, with a count).
    pub struct ChainArrayParams {
        /// Number of balls.
        pub count: usize = 5 => restart("Balls", 1.0, 20.0, 1.0);
        /// Spring constant.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.8 => live("Friction", 0.0, 1.0, 0.01);
        /// Added to vy each frame.
        pub gravity: f64 = 5.0 => live("Gravity", 0.0, 20.0, 0.5);
    }
}

/// ChainArray: Chain with its balls in an array, `count` = 5 red balls (r = 20, from
/// (0, 0)); the first springs to the mouse, each later one to the one before it, already
/// moved this frame (`spring` 0.1, `friction` 0.8, `gravity` 5). A 1 px black line runs
/// from the mouse through every ball; with the mouse still they settle 50 px apart below it.
#[derive(Debug)]
pub struct ChainArray {
    /// The balls, the one on the mouse first.
    pub balls: Vec<Ball>,
    /// The constants.
    pub p: ChainArrayParams,
}

impl BookDemo for ChainArray {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-chain-array",
        "ChainArray",
        8,
        "Chain generalised to an array of 5 balls",
    )
    .mouse("move the mouse: the chain hangs from it");
    type Params = ChainArrayParams;

    fn new(stage: &mut Stage<Self>, p: ChainArrayParams) -> DemoResult<Self> {
        let balls = (0..p.count).map(|_| Ball::new(stage, 20.0, 0xFF0000));
        Ok(ChainArray { balls: balls.collect::<Result<_, _>>()?, p })
    }

    fn params_mut(&mut self) -> Option<&mut ChainArrayParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction).with_gravity(self.p.gravity);
        let mouse = stage.mouse_position();
        let mut line = vec![mouse];
        for ball in &mut self.balls {
            let target = line[line.len() - 1];
            line.push(spring_ball(stage, ball, spring, target)?);
        }
        let g = lines(stage)?;
        g.move_to(mouse.x, mouse.y);
        for p in &line[1..] {
            g.line_to(p.x, p.y);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut v = vec![Overlay::Marker { at: stage.mouse_position() }];
        v.extend(self.balls.iter().flat_map(|b| b.overlays(stage)));
        v
    }
}

crate::params! {
    /// MultiSpring's constants.
    pub struct MultiSpringParams {
        /// Number of handles.
        pub count: usize = 3 => restart("Handles", 1.0, 10.0, 1.0);
        /// Spring constant of every handle's spring.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.8 => live("Friction", 0.0, 1.0, 0.01);
    }
}

/// MultiSpring: a red ball (r = 20, from (0, 0)) springs to `count` = 3 blue handles
/// (r = 10, at random points of the stage) at once: each handle adds its own pull to the
/// velocity, then `friction` 0.8 applies once, so the ball settles at the handles' centroid.
/// Lines on the document join the ball to each handle. Press a handle to `startDrag()` it;
/// the MOUSE_UP that bubbles to the document calls `stopDrag()`, which ends any drag.
#[derive(Debug)]
pub struct MultiSpring {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The handles, on top of the ball.
    pub handles: Vec<Ball>,
    /// The constants.
    pub p: MultiSpringParams,
}

impl BookDemo for MultiSpring {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-multi-spring",
        "MultiSpring",
        8,
        "Ball springs toward three draggable handles",
    )
    .mouse("drag the blue handles");
    type Params = MultiSpringParams;

    fn new(stage: &mut Stage<Self>, p: MultiSpringParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 20.0, 0xFF0000)?;
        let mut handles = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let x = stage.random() * stage.stage_width();
            let y = stage.random() * stage.stage_height();
            let handle = Ball::new(stage, 10.0, 0x0000FF)?.at(stage, x, y)?;
            stage.add_event_listener(handle.id, EventType::MouseDown, |_: &mut Self, stage, e| {
                let Some(target) = e.target_object() else { return Ok(()) };
                Ok(stage.start_drag(target, false, None)?)
            });
            handles.push(handle);
        }
        Ok(MultiSpring { ball, handles, p })
    }

    fn params_mut(&mut self) -> Option<&mut MultiSpringParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let targets = self.handles.iter().map(|h| h.pos(stage)).collect::<Result<Vec<_>, _>>()?;
        let mut pos = self.ball.pos(stage)?;
        Spring::new(self.p.spring, self.p.friction).step_multi(
            &mut pos,
            &mut self.ball.vel,
            &targets,
        );
        self.ball.set_pos(stage, pos)?;
        let g = lines(stage)?;
        for t in &targets {
            g.move_to(pos.x, pos.y);
            g.line_to(t.x, t.y);
        }
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp {
            stage.stop_drag();
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let sum =
            self.handles.iter().filter_map(|h| h.pos(stage).ok()).fold(Point::ZERO, |a, b| a + b);
        toward(stage, &self.ball, sum * (1.0 / self.handles.len().max(1) as f64))
    }
}

crate::params! {
    /// OffsetSpring's constants.
    pub struct OffsetSpringParams {
        /// Spring constant.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
        /// The spring's rest length in pixels.
        pub length: f64 = 100.0 => live("Spring length", 0.0, 300.0, 5.0);
    }
}

/// OffsetSpring: a red ball (r = 20, from (0, 0)) on a spring of rest length `length` = 100
/// fixed at the mouse: its target is the point 100 px from the mouse on the line through
/// the ball (`atan2` of ball − mouse), sprung to with `spring` 0.1 and `friction` 0.95, so
/// it comes to rest 100 px from a still mouse. A line on the document joins ball and mouse.
#[derive(Debug)]
pub struct OffsetSpring {
    /// The ball; `vel` is the velocity.
    pub ball: Ball,
    /// The constants.
    pub p: OffsetSpringParams,
}

impl BookDemo for OffsetSpring {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-offset-spring",
        "OffsetSpring",
        8,
        "Spring with a rest length of 100 to the mouse",
    )
    .mouse("move the mouse: the ball swings 100 px from it");
    type Params = OffsetSpringParams;

    fn new(stage: &mut Stage<Self>, p: OffsetSpringParams) -> DemoResult<Self> {
        Ok(OffsetSpring { ball: Ball::new(stage, 20.0, 0xFF0000)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut OffsetSpringParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let mut pos = self.ball.pos(stage)?;
        let spring = Spring::new(self.p.spring, self.p.friction);
        spring.step_offset(&mut pos, &mut self.ball.vel, mouse, self.p.length);
        self.ball.set_pos(stage, pos)?;
        let g = lines(stage)?;
        g.move_to(pos.x, pos.y);
        g.line_to(mouse.x, mouse.y);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        toward(stage, &self.ball, stage.mouse_position())
    }
}

crate::params! {
    /// DoubleSpring's constants.
    pub struct DoubleSpringParams {
        /// Number of balls, each sprung to every other one.
        pub count: usize = 2 => restart("Balls", 2.0, 6.0, 1.0);
        /// Spring constant.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per `springTo` call.
        pub friction: f64 = 0.95 => live("Friction", 0.0, 1.0, 0.01);
        /// The springs' rest length in pixels.
        pub length: f64 = 100.0 => live("Spring length", 0.0, 300.0, 5.0);
    }
}

/// DoubleSpring: `count` = 2 red balls (r = 20) at random points of the stage, each sprung
/// to the other with rest length 100 (`spring` 0.1, `friction` 0.95): `springTo(ball0,
/// ball1)` then `springTo(ball1, ball0)`, the second seeing the first's new position, so the
/// pair keeps 100 px apart while it drifts slowly as a whole. A line on the document joins
/// them. Press a ball to drag it (it stops springing while held); the stage's MOUSE_UP
/// drops it.
///
/// With more balls each free ball calls `springTo` toward every other ball in turn, and a
/// line joins every pair. The printed listing's `MouseEvent.CLICK` and `ballo` are
/// text-extraction errors for MOUSE_DOWN/MOUSE_UP and `ball0`.
#[derive(Debug)]
pub struct DoubleSpring {
    /// The balls; `vel` is each one's velocity.
    pub balls: Vec<Ball>,
    /// The book's `ball0Dragging`, `ball1Dragging` …
    pub dragging: Vec<bool>,
    /// The constants.
    pub p: DoubleSpringParams,
}

impl BookDemo for DoubleSpring {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-double-spring",
        "DoubleSpring",
        8,
        "Two draggable balls joined by a 100-px spring",
    )
    .mouse("drag either ball");
    type Params = DoubleSpringParams;

    fn new(stage: &mut Stage<Self>, p: DoubleSpringParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let x = stage.random() * stage.stage_width();
            let y = stage.random() * stage.stage_height();
            let ball = Ball::new(stage, 20.0, 0xFF0000)?.at(stage, x, y)?;
            stage.add_event_listener(ball.id, EventType::MouseDown, |me: &mut Self, stage, e| {
                let Some(target) = e.target_object() else { return Ok(()) };
                stage.start_drag(target, false, None)?;
                for (ball, dragging) in me.balls.iter().zip(&mut me.dragging) {
                    *dragging |= ball.id == target;
                }
                Ok(())
            });
            balls.push(ball);
        }
        Ok(DoubleSpring { dragging: vec![false; balls.len()], balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut DoubleSpringParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let spring = Spring::new(self.p.spring, self.p.friction);
        let n = self.balls.len();
        for i in (0..n).filter(|&i| !self.dragging[i]) {
            for j in (0..n).filter(|&j| j != i) {
                let other = self.balls[j].pos(stage)?;
                let ball = &mut self.balls[i];
                let mut pos = ball.pos(stage)?;
                spring.spring_to(&mut pos, &mut ball.vel, other, self.p.length);
                ball.set_pos(stage, pos)?;
            }
        }
        let pos = self.balls.iter().map(|b| b.pos(stage)).collect::<Result<Vec<_>, _>>()?;
        let g = lines(stage)?;
        for (i, a) in pos.iter().enumerate() {
            for b in &pos[i + 1..] {
                g.move_to(a.x, a.y);
                g.line_to(b.x, b.y);
            }
        }
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseUp {
            stage.stop_drag();
            self.dragging.fill(false);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.balls.iter().flat_map(|b| b.overlays(stage)).collect()
    }
}

/// DoubleSpring with a third ball (the book's triangle): every free ball springs toward
/// each of the other two in turn, `springTo(ball0, ball1)`, `springTo(ball0, ball2)`, … (so
/// friction applies twice per ball per frame), and they settle into a triangle with 100 px
/// sides. The book gives no drawing code for it; here a line joins every pair.
pub struct DoubleSpringTriangle;

impl Variant for DoubleSpringTriangle {
    type Base = DoubleSpring;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch08-double-spring-triangle",
        "DoubleSpringTriangle",
        8,
        "Three balls, each springing toward the other two",
    )
    .mouse("drag any ball");
    const PARAMS: DoubleSpringParams = DoubleSpringParams { count: 3, ..DoubleSpringParams::BOOK };
}
