//! Chapter 10, coordinate rotation and bouncing off angles.

use crate::helpers::{Ball, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::collision::angle_bounce::AngledLine;
use kinetica_core::collision::rotation::{Rotation, rotate_about};
use kinetica_core::geom::Point;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::trig::deg_to_rad;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// The stage centre, the pivot of the rotation demos.
fn centre<S>(stage: &Stage<S>) -> Point {
    Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0)
}

crate::params! {
    /// Rotate1's constants.
    pub struct Rotate1Params {
        /// Distance from the centre.
        pub radius: f64 = 150.0 => live("Radius", 0.0, 300.0, 5.0);
        /// Radians added to the angle every frame.
        pub vr: f64 = 0.05 => live("Rotation speed (rad/frame)", -0.5, 0.5, 0.01);
    }
}

/// Rotate1: a red ball (r = 40) circles the stage centre at `radius` = 150, placed from its
/// angle every frame (`x = W/2 + cos(angle)·radius`, `y = H/2 + sin(angle)·radius`, then
/// `angle += vr`, 0.05 rad). It sits at (0, 0) until the first frame.
#[derive(Debug)]
pub struct Rotate1 {
    /// The ball.
    pub ball: Ball,
    /// The angle the next frame places it at, radians.
    pub angle: f64,
    /// The constants.
    pub p: Rotate1Params,
}

impl BookDemo for Rotate1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-rotate1",
        "Rotate1",
        10,
        "Ball orbits the centre at radius 150 via cos/sin",
    );
    type Params = Rotate1Params;

    fn new(stage: &mut Stage<Self>, p: Rotate1Params) -> DemoResult<Self> {
        Ok(Rotate1 { ball: Ball::new(stage, 40.0, 0xFF0000)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Rotate1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let c = centre(stage);
        let at = Point::new(
            c.x + self.angle.cos() * self.p.radius,
            c.y + self.angle.sin() * self.p.radius,
        );
        self.ball.set_pos(stage, at)?;
        self.angle += self.p.vr;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let to = self.ball.pos(stage).unwrap_or_default();
        vec![Overlay::Segment { from: centre(stage), to }]
    }
}

crate::params! {
    /// Rotate2's constant.
    pub struct Rotate2Params {
        /// Radians the ball turns about the centre every frame.
        pub vr: f64 = 0.05 => live("Rotation speed (rad/frame)", -0.5, 0.5, 0.01);
    }
}

/// Rotate2: a red ball at a random position turns `vr` = 0.05 rad per frame about the stage
/// centre by the coordinate-rotation formula (`x2 = cos·x1 − sin·y1`, `y2 = cos·y1 + sin·x1`
/// on its offset from the centre), without storing an angle or a radius.
#[derive(Debug)]
pub struct Rotate2 {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: Rotate2Params,
}

impl BookDemo for Rotate2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-rotate2",
        "Rotate2",
        10,
        "Coordinate-rotation formula turns the ball about the centre",
    );
    type Params = Rotate2Params;

    fn new(stage: &mut Stage<Self>, p: Rotate2Params) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?;
        let x = stage.random() * stage.stage_width();
        let y = stage.random() * stage.stage_height();
        Ok(Rotate2 { ball: ball.at(stage, x, y)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut Rotate2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let at = rotate_about(self.ball.pos(stage)?, centre(stage), self.p.vr);
        Ok(self.ball.set_pos(stage, at)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let to = self.ball.pos(stage).unwrap_or_default();
        vec![Overlay::Segment { from: centre(stage), to }]
    }
}

crate::params! {
    /// Rotate3's constants.
    pub struct Rotate3Params {
        /// Number of balls.
        pub count: usize = 10 => restart("Balls", 1.0, 100.0, 1.0);
        /// Radians per frame for each pixel the mouse is right of the centre.
        pub speed: f64 = 0.001 => live("Spin per pixel", 0.0, 0.01, 0.0001);
    }
}

/// Rotate3: `count` = 10 red balls at random positions all turn about the stage centre by
/// `(mouseX − W/2) · speed` radians per frame (`speed` 0.001): clockwise with the mouse
/// right of the centre, counter-clockwise left of it, still at the centre (where the mouse
/// starts). The sine and cosine are computed once per frame for all the balls.
#[derive(Debug)]
pub struct Rotate3 {
    /// The balls.
    pub balls: Vec<Ball>,
    /// The constants.
    pub p: Rotate3Params,
}

impl BookDemo for Rotate3 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-rotate3",
        "Rotate3",
        10,
        "10 balls rotate about the centre; mouse x sets speed and direction",
    )
    .mouse("move the mouse left or right of the centre to spin the balls");
    type Params = Rotate3Params;

    fn new(stage: &mut Stage<Self>, p: Rotate3Params) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let ball = Ball::new(stage, 40.0, 0xFF0000)?;
            let x = stage.random() * stage.stage_width();
            let y = stage.random() * stage.stage_height();
            balls.push(ball.at(stage, x, y)?);
        }
        Ok(Rotate3 { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut Rotate3Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let c = centre(stage);
        let turn = Rotation::new((stage.mouse_position().x - c.x) * self.p.speed);
        for ball in &self.balls {
            let at = c + turn.forward(ball.pos(stage)? - c);
            ball.set_pos(stage, at)?;
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: centre(stage) }]
    }
}

/// Which test decides that the ball is near enough to the line to bounce on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineEdge {
    /// No test: the line is infinite, and the ball rolls on past its drawn ends.
    Infinite,
    /// `ball.hitTestObject(line)`: the two bounding boxes overlap.
    HitTest,
    /// The ball's centre x is strictly inside `line.getBounds(this)`'s left and right.
    Bounds,
}

crate::params! {
    /// The AngleBounce family's constants, and the flags for the stages the book builds it
    /// up in (the book's values are AngleBounceFinal's).
    pub struct AngleBounceParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.3 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a bounce.
        pub bounce: f64 = -0.6 => live("Bounce", -1.0, 0.0, 0.05);
        /// Rotate position and velocity back every frame, hit or not (AngleBounce); the
        /// later stages rotate back only after a bounce.
        pub always_rotate_back: bool = false;
        /// Tilt the line by the mouse first thing each frame (from AngleBounceRotate on).
        pub tilt: bool = true;
        /// Which test gates the bounce.
        pub edge: LineEdge = LineEdge::Bounds;
        /// Bounce off the walls, floor and ceiling too, before the line (AngleBounceFinal).
        pub walls: bool = true;
        /// Bounce only if the ball was above the line last frame, `y2 < vy1`
        /// (AngleBounceFinal's "under the line" fix).
        pub under_fix: bool = true;
    }
}

/// The bounce of the listings before the "under the line" fix: rotate the ball's offset from
/// the line and its velocity by −rotation, where the line is a flat floor; if the ball
/// overlaps it (`y2 > −half`), put it on the line and multiply `vy1` by `bounce`; rotate back
/// (AngleBounce does that every frame, AngleBounceOpt only after a bounce).
fn early_bounce(
    line: Point,
    rotation: f64,
    (pos, vel): (&mut Point, &mut Point),
    (half, bounce): (f64, f64),
    always_rotate_back: bool,
) {
    let r = Rotation::new(deg_to_rad(rotation));
    let (mut p2, mut v1) = (r.reverse(*pos - line), r.reverse(*vel));
    let hit = p2.y > -half;
    if hit {
        p2.y = -half;
        v1.y *= bounce;
    }
    if hit || always_rotate_back {
        *pos = line + r.forward(p2);
        *vel = r.forward(v1);
    }
}

/// AngleBounceFinal: a red ball (r = 40) from (100, 100) falls (`gravity` 0.3) onto a 300 px
/// line at (50, 200) whose rotation follows the mouse, `(W/2 − mouseX) · 0.1` degrees. Each
/// frame: tilt the line, move, bounce off the walls (`bounce` −0.6), then bounce off the line
/// only when the ball's centre is inside the line's `getBounds` x-range and it was above the
/// line last frame.
///
/// The book prints no listing for this class; as the spec recommends, the walls are
/// MultiAngleBounce's (checked before the line) with its constants. The stages before it
/// (AngleBounce, AngleBounceOpt, AngleBounceRotate, the hit-test version and
/// AngleBounceBounds) are this code with [`AngleBounceParams`]' flags turned off.
#[derive(Debug)]
pub struct AngleBounceFinal {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The line sprite.
    pub line: ObjectId,
    /// The constants.
    pub p: AngleBounceParams,
}

impl BookDemo for AngleBounceFinal {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-final",
        "AngleBounceFinal",
        10,
        "Bounds check plus walls and the under-the-line fix",
    )
    .mouse("move the mouse left/right to tilt the line");
    type Params = AngleBounceParams;

    fn new(stage: &mut Stage<Self>, p: AngleBounceParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        let line = sprite(stage, |g| {
            g.line_style(1.0, 0, 1.0);
            g.line_to(300.0, 0.0);
        })?;
        let l = stage.get_mut(line)?;
        l.set_position(50.0, 200.0);
        l.set_rotation(30.0);
        Ok(AngleBounceFinal { ball, line, p })
    }

    fn params_mut(&mut self) -> Option<&mut AngleBounceParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        if p.tilt {
            let rotation = (stage.stage_width() / 2.0 - stage.mouse_position().x) * 0.1;
            stage.get_mut(self.line)?.set_rotation(rotation);
        }
        self.ball.vel.y += p.gravity;
        let mut pos = self.ball.advance(stage)?;
        let (half, vel) = (self.ball.half(), &mut self.ball.vel);
        if p.walls {
            let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
            walls.bounce(&mut pos, vel, half, p.bounce);
            stage.get_mut(self.ball.id)?.set_position(pos.x, pos.y);
        }
        let near_line = match p.edge {
            LineEdge::Infinite => true,
            LineEdge::HitTest => stage.hit_test_object(self.ball.id, self.line)?,
            LineEdge::Bounds => {
                let b = stage.get_bounds(self.line, stage.root())?;
                pos.x > b.left() && pos.x < b.right()
            }
        };
        if near_line {
            let l = stage.get(self.line)?;
            let (origin, rotation) = (l.position(), l.rotation());
            if p.under_fix {
                AngledLine::infinite(origin, rotation).bounce(&mut pos, vel, half.y, p.bounce);
            } else {
                let state = (&mut pos, vel);
                early_bounce(origin, rotation, state, (half.y, p.bounce), p.always_rotate_back);
            }
        }
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut out = self.ball.overlays(stage);
        if let Ok(l) = stage.get(self.line) {
            let from = l.position();
            let to = from + Rotation::new(deg_to_rad(l.rotation())).forward(Point::new(300.0, 0.0));
            out.push(Overlay::Segment { from, to });
        }
        out
    }
}

/// AngleBounce: the ball (r = 40) from (100, 100) falls (`gravity` 0.3) onto the line at
/// (50, 200) rotated 30°. Every frame it rotates the ball's offset and velocity into the
/// line's frame, bounces (`bounce` −0.6) if `y2 > −ball.height/2`, and rotates everything
/// back, bounce or not. The line is infinite: past the drawn end at x ≈ 310 the ball rolls
/// on down the slope and off the stage.
pub struct AngleBounce;

impl Variant for AngleBounce {
    type Base = AngleBounceFinal;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce",
        "AngleBounce",
        10,
        "Ball bounces off a line rotated 30 degrees",
    );
    const PARAMS: AngleBounceParams =
        AngleBounceParams { always_rotate_back: true, ..AngleBounceOpt::PARAMS };
}

/// AngleBounceOpt: AngleBounce computing only `y2` each frame; the rest of the rotation,
/// the bounce and the rotation back happen only when the ball hits. The same motion (to
/// about 1e-12 px: rotating there and back is not exact).
pub struct AngleBounceOpt;

impl Variant for AngleBounceOpt {
    type Base = AngleBounceFinal;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-opt",
        "AngleBounceOpt",
        10,
        "AngleBounce that rotates back only on a hit",
    );
    const PARAMS: AngleBounceParams =
        AngleBounceParams { tilt: false, ..AngleBounceRotate::PARAMS };
}

/// AngleBounceRotate: AngleBounceOpt whose line tilts with the mouse first thing every
/// frame, `rotation = (W/2 − mouseX) · 0.1` degrees (±27.5° at the stage's edges, flat with
/// the mouse at the centre). The line is still infinite.
pub struct AngleBounceRotate;

impl Variant for AngleBounceRotate {
    type Base = AngleBounceFinal;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-rotate",
        "AngleBounceRotate",
        10,
        "Mouse x tilts the line the ball bounces on",
    )
    .mouse("move the mouse left/right to tilt the line");
    const PARAMS: AngleBounceParams =
        AngleBounceParams { edge: LineEdge::Infinite, ..AngleBounceBounds::PARAMS };
}

/// The book's unnamed hit-test version of AngleBounceRotate: everything after the motion
/// code runs only while `ball.hitTestObject(line)`, so the ball falls off near the line's
/// ends (its bounding box still overlaps the line's for a while; the listing's missing `)`
/// is restored).
pub struct AngleBounceHitTest;

impl Variant for AngleBounceHitTest {
    type Base = AngleBounceFinal;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-hit-test",
        "AngleBounceHitTest",
        10,
        "Bounces only while hitTestObject(line) is true",
    )
    .mouse("move the mouse left/right to tilt the line");
    const PARAMS: AngleBounceParams =
        AngleBounceParams { edge: LineEdge::HitTest, ..AngleBounceBounds::PARAMS };
}

/// AngleBounceBounds: AngleBounceRotate bouncing only while the ball's centre x is strictly
/// between `line.getBounds(this)`'s left and right (stroke included), so it falls off the
/// line's ends. No walls yet, and a ball below the line would still be put on top of it.
pub struct AngleBounceBounds;

impl Variant for AngleBounceBounds {
    type Base = AngleBounceFinal;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-angle-bounce-bounds",
        "AngleBounceBounds",
        10,
        "Bounces only within the line's getBounds x-range",
    )
    .mouse("move the mouse left/right to tilt the line");
    const PARAMS: AngleBounceParams =
        AngleBounceParams { walls: false, under_fix: false, ..AngleBounceParams::BOOK };
}

/// Where MultiAngleBounce places its five lines: x, y, rotation in degrees.
const MULTI_LINES: [(f64, f64, f64); 5] = [
    (100.0, 100.0, 30.0),
    (100.0, 230.0, 45.0),
    (250.0, 180.0, -30.0),
    (150.0, 330.0, 10.0),
    (230.0, 250.0, -30.0),
];

crate::params! {
    /// MultiAngleBounce's constants.
    pub struct MultiAngleBounceParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.3 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall or line bounce.
        pub bounce: f64 = -0.6 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// MultiAngleBounce: a red ball (r = 20) from (100, 100) falls (`gravity` 0.3) among five
/// 100 px lines (drawn from −50 to 50) at (100, 100, 30°), (100, 230, 45°),
/// (250, 180, −30°), (150, 330, 10°) and (230, 250, −30°). Each frame: move, bounce off the
/// walls, floor and ceiling (`bounce` −0.6), then `checkLine` for every line in order (its
/// `getBounds` x-range, then the bounce with the under-the-line check).
///
/// Book typo: the floor puts the ball at `stageHeight − radius`, an undeclared variable; the
/// port uses the ball's radius.
#[derive(Debug)]
pub struct MultiAngleBounce {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The line sprites, in the listing's order.
    pub lines: Vec<ObjectId>,
    /// The constants.
    pub p: MultiAngleBounceParams,
}

impl MultiAngleBounce {
    /// Line `i` as the bounce sees it: its pivot, rotation and x-range (stroke included).
    fn surface(
        &self,
        stage: &Stage<Self>,
        i: usize,
    ) -> Result<AngledLine, kinetica_core::DisplayError> {
        let l = stage.get(self.lines[i])?;
        Ok(AngledLine::segment(l.position(), l.rotation(), -50.0, 50.0, 1.0))
    }
}

impl BookDemo for MultiAngleBounce {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch10-multi-angle-bounce",
        "MultiAngleBounce",
        10,
        "Ball bounces among five angled lines and the walls",
    );
    type Params = MultiAngleBounceParams;

    fn new(stage: &mut Stage<Self>, p: MultiAngleBounceParams) -> DemoResult<Self> {
        let ball = Ball::new(stage, 20.0, 0xFF0000)?.at(stage, 100.0, 100.0)?;
        let mut lines = Vec::with_capacity(MULTI_LINES.len());
        for (x, y, rotation) in MULTI_LINES {
            let line = sprite(stage, |g| {
                g.line_style(1.0, 0, 1.0);
                g.move_to(-50.0, 0.0);
                g.line_to(50.0, 0.0);
            })?;
            let l = stage.get_mut(line)?;
            l.set_position(x, y);
            l.set_rotation(rotation);
            lines.push(line);
        }
        Ok(MultiAngleBounce { ball, lines, p })
    }

    fn params_mut(&mut self) -> Option<&mut MultiAngleBounceParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.ball.vel.y += self.p.gravity;
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        for i in 0..self.lines.len() {
            let line = self.surface(stage, i)?;
            line.bounce(&mut pos, &mut self.ball.vel, self.ball.radius, self.p.bounce);
        }
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let mut out = self.ball.overlays(stage);
        for i in 0..self.lines.len() {
            if let Ok(l) = self.surface(stage, i) {
                let r = Rotation::new(deg_to_rad(l.rotation));
                let (from, to) =
                    (r.forward(Point::new(-50.0, 0.0)), r.forward(Point::new(50.0, 0.0)));
                out.push(Overlay::Segment { from: l.origin + from, to: l.origin + to });
            }
        }
        out
    }
}
