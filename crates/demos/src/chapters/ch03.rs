//! Chapter 3, trigonometry for animation.

use crate::helpers::{Ball, arrow, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Point;
use kinetica_core::motion::trig::{distance, oval_point, rotation_to};
use kinetica_core::stage::ListenerResult;
use kinetica_core::trace::format_number;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// RotateToMouse's flag for its variant.
    pub struct RotateToMouseParams {
        /// Use `Math.atan(dy / dx)` instead of `Math.atan2(dy, dx)`.
        pub atan: bool = false;
    }
}

/// RotateToMouse: the Arrow at the stage centre turns every frame to point at the mouse,
/// `rotation = atan2(dy, dx) · 180 / π`.
#[derive(Debug)]
pub struct RotateToMouse {
    /// The arrow.
    pub arrow: ObjectId,
    /// The constants.
    pub p: RotateToMouseParams,
}

impl BookDemo for RotateToMouse {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-rotate-to-mouse",
        "RotateToMouse",
        3,
        "Arrow at the centre turns to point at the mouse (atan2)",
    )
    .mouse("move the mouse");
    type Params = RotateToMouseParams;

    fn new(stage: &mut Stage<Self>, p: RotateToMouseParams) -> DemoResult<Self> {
        let arrow = arrow(stage)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(arrow)?.set_position(w / 2.0, h / 2.0);
        Ok(RotateToMouse { arrow, p })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let a = stage.get_mut(self.arrow)?;
        let (dx, dy) = (mouse.x - a.x(), mouse.y - a.y());
        let rotation = if self.p.atan {
            (dy / dx).atan().to_degrees()
        } else {
            rotation_to(a.position(), mouse)
        };
        a.set_rotation(rotation);
        Ok(())
    }
}

/// RotateToMouse with `Math.atan(dy / dx)` (the book's warning): the ratio forgets which
/// side the mouse is on, so with the mouse left of the arrow it points directly away.
pub struct RotateToMouseAtan;

impl Variant for RotateToMouseAtan {
    type Base = RotateToMouse;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-rotate-to-mouse-atan",
        "RotateToMouseAtan",
        3,
        "Math.atan(dy/dx) version: points away when the mouse is left",
    )
    .mouse("move the mouse to the left of the arrow");
    const PARAMS: RotateToMouseParams = RotateToMouseParams { atan: true };
}

crate::params! {
    /// Bobbing's constants: the listing's literals, which its parametrised form names.
    /// (Named so, not `BobbingParams`: that is the book's name for the variant.)
    pub struct BobbingConstants {
        /// Pixels above and below the centre (the listing's 50).
        pub range: f64 = 50.0 => live("Range", 0.0, 200.0, 1.0);
        /// Radians added to the angle per frame (the listing's 0.1).
        pub speed: f64 = 0.1 => live("Speed", 0.0, 0.5, 0.01);
        /// The parametrised form's `centerY`.
        pub center_y: f64 = 200.0;
        /// Use `center_y` instead of `stage.stageHeight / 2` (the parametrised form).
        pub named: bool = false;
    }
}

/// Bobbing: a red ball (r = 40) at x = stageWidth / 2 bobs up and down: each frame
/// `y = stageHeight / 2 + sin(angle) · range`, then `angle += speed` (50 and 0.1), so on the
/// 400-pixel stage y swings smoothly between 150 and 250. The ball starts at y = 0 until the
/// first frame places it.
#[derive(Debug)]
pub struct Bobbing {
    /// The ball.
    pub ball: Ball,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: BobbingConstants,
}

impl BookDemo for Bobbing {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch03-bobbing", "Bobbing", 3, "Ball bobs up and down on a sine wave");
    type Params = BobbingConstants;

    fn new(stage: &mut Stage<Self>, p: BobbingConstants) -> DemoResult<Self> {
        let x = stage.stage_width() / 2.0;
        Ok(Bobbing { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, x, 0.0)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut BobbingConstants> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let center = self.center(stage);
        stage.get_mut(self.ball.id)?.set_y(center + self.angle.sin() * self.p.range);
        self.angle += self.p.speed;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        swing(stage.stage_width() / 2.0, self.center(stage), self.p.range)
    }
}

impl Bobbing {
    fn center(&self, stage: &Stage<Self>) -> f64 {
        if self.p.named { self.p.center_y } else { stage.stage_height() / 2.0 }
    }
}

/// The vertical span `center ± range` at `x` that a sine-driven y sweeps.
fn swing(x: f64, center: f64, range: f64) -> Vec<Overlay> {
    let from = Point::new(x, center - range);
    vec![Overlay::Segment { from, to: Point::new(x, center + range) }]
}

/// Bobbing with its numbers moved into variables, as the book advises: `centerY` = 200,
/// `range` = 50, `speed` = 0.1 and `y = centerY + sin(angle) · range`. On the 400-pixel stage
/// it moves exactly as Bobbing does; only a resized stage tells them apart (this centre
/// stays at 200).
pub struct BobbingParams;

impl Variant for BobbingParams {
    type Base = Bobbing;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-bobbing-params",
        "BobbingParams",
        3,
        "Bobbing with named centerY=200, range=50, speed=0.1",
    );
    const PARAMS: BobbingConstants = BobbingConstants { named: true, ..BobbingConstants::BOOK };
}

crate::params! {
    /// Wave1's constants.
    pub struct Wave1Params {
        /// Pixels moved right per frame.
        pub xspeed: f64 = 1.0 => live("X speed", 0.0, 10.0, 0.1);
        /// Radians added to the angle per frame.
        pub yspeed: f64 = 0.05 => live("Y speed (angle)", 0.0, 0.5, 0.01);
        /// The y the wave swings around.
        pub center_y: f64 = 200.0 => live("Centre y", 0.0, 400.0, 1.0);
        /// Pixels above and below the centre.
        pub range: f64 = 50.0 => live("Range", 0.0, 200.0, 1.0);
    }
}

/// Wave1: a red ball (r = 40) from x = 0 travels right along a sine path: each frame
/// `x += xspeed` (1), `y = centerY + sin(angle) · range` (200, 50), then `angle += yspeed`
/// (0.05). It leaves the stage on the right after about 590 frames and never returns.
#[derive(Debug)]
pub struct Wave1 {
    /// The ball.
    pub ball: Ball,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: Wave1Params,
}

impl BookDemo for Wave1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-wave1",
        "Wave1",
        3,
        "Ball travels right along a sine path and leaves the stage",
    );
    type Params = Wave1Params;

    fn new(stage: &mut Stage<Self>, p: Wave1Params) -> DemoResult<Self> {
        Ok(Wave1 { ball: Ball::new(stage, 40.0, 0xFF0000)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Wave1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = stage.get_mut(self.ball.id)?;
        ball.set_x(ball.x() + self.p.xspeed);
        ball.set_y(self.p.center_y + self.angle.sin() * self.p.range);
        self.angle += self.p.yspeed;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let x = stage.get(self.ball.id).map_or(0.0, |b| b.x());
        swing(x, self.p.center_y, self.p.range)
    }
}

crate::params! {
    /// Pulse's constants.
    pub struct PulseParams {
        /// The value the wave swings around (the listing's `centerScale`, 100 %).
        pub center: f64 = 1.0 => live("Centre", 0.0, 2.0, 0.05);
        /// How far above and below the centre it swings.
        pub range: f64 = 0.5 => live("Range", 0.0, 1.0, 0.05);
        /// Radians added to the angle per frame.
        pub speed: f64 = 0.1 => live("Speed", 0.0, 0.5, 0.01);
        /// Drive `alpha` instead of `scaleX`/`scaleY` (the other-properties variant).
        pub alpha: bool = false;
    }
}

/// Pulse: a red ball (r = 40) at the stage centre pulsates: each frame
/// `scaleX = scaleY = centerScale + sin(angle) · range` (1, 0.5), then `angle += speed`
/// (0.1), so it grows and shrinks between half and one and a half times its size.
#[derive(Debug)]
pub struct Pulse {
    /// The ball.
    pub ball: Ball,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: PulseParams,
}

impl BookDemo for Pulse {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-pulse",
        "Pulse",
        3,
        "Centred ball's scale pulses between 0.5x and 1.5x",
    );
    type Params = PulseParams;

    fn new(stage: &mut Stage<Self>, p: PulseParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(Pulse {
            ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?,
            angle: 0.0,
            p,
        })
    }

    fn params_mut(&mut self) -> Option<&mut PulseParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let value = self.p.center + self.angle.sin() * self.p.range;
        let ball = stage.get_mut(self.ball.id)?;
        if self.p.alpha {
            ball.set_alpha(value);
        } else {
            ball.set_scale_x(value);
            ball.set_scale_y(value);
        }
        self.angle += self.p.speed;
        Ok(())
    }
}

/// The port's take on the book's suggestion after Pulse ("apply some sine waves to alpha,
/// rotation, or any other interesting property"; the book gives no code): the same wave
/// drives the ball's `alpha` around a centre of 0.5 with a range of 0.5, so the full-size
/// ball fades out to nothing and back in to opaque every 63 frames. (Rotation is left
/// out: a turning circle looks the same at every angle.)
pub struct PulseOtherProps;

impl Variant for PulseOtherProps {
    type Base = Pulse;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-pulse-other-props",
        "PulseOtherProps",
        3,
        "Pulse sine applied to alpha, rotation or other properties",
    );
    const PARAMS: PulseParams =
        PulseParams { center: 0.5, range: 0.5, alpha: true, ..PulseParams::BOOK };
}

crate::params! {
    /// Random's constants.
    pub struct RandomParams {
        /// Centre of the x wave.
        pub center_x: f64 = 200.0 => live("Centre x", 0.0, 550.0, 1.0);
        /// Centre of the y wave.
        pub center_y: f64 = 200.0 => live("Centre y", 0.0, 400.0, 1.0);
        /// Pixels either side of each centre.
        pub range: f64 = 50.0 => live("Range", 0.0, 200.0, 1.0);
        /// Radians per frame for the x angle.
        pub xspeed: f64 = 0.07 => live("X speed", 0.0, 0.5, 0.01);
        /// Radians per frame for the y angle (the scale angle in the variant).
        pub yspeed: f64 = 0.11 => live("Y speed", 0.0, 0.5, 0.01);
        /// The second wave drives the scale, `scale_center + sin(angleY) · scale_range`,
        /// and y stays at `center_y` (the other-properties variant).
        pub scale: bool = false;
        /// The scale wave's centre (the variant's).
        pub scale_center: f64 = 1.0;
        /// The scale wave's range (the variant's).
        pub scale_range: f64 = 0.5;
    }
}

/// Random: two waves on two independent angles, like a bug flying around a room. Each
/// frame a red ball (r = 40) is placed at `x = centerX + sin(angleX) · range`,
/// `y = centerY + sin(angleY) · range` (centre (200, 200), range 50), then
/// `angleX += xspeed` (0.07) and `angleY += yspeed` (0.11): a Lissajous path inside
/// [150, 250]². The listing's `ball.x = 0` is overwritten on the first frame.
#[derive(Debug)]
pub struct Random {
    /// The ball.
    pub ball: Ball,
    /// The x angle in radians, from 0.
    pub angle_x: f64,
    /// The y angle in radians, from 0.
    pub angle_y: f64,
    /// The constants.
    pub p: RandomParams,
}

impl BookDemo for Random {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-random",
        "Random",
        3,
        "Two independent sine angles: a bug flying around a room",
    );
    type Params = RandomParams;

    fn new(stage: &mut Stage<Self>, p: RandomParams) -> DemoResult<Self> {
        Ok(Random { ball: Ball::new(stage, 40.0, 0xFF0000)?, angle_x: 0.0, angle_y: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut RandomParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        let ball = stage.get_mut(self.ball.id)?;
        ball.set_x(p.center_x + self.angle_x.sin() * p.range);
        if p.scale {
            let scale = p.scale_center + self.angle_y.sin() * p.scale_range;
            ball.set_y(p.center_y);
            ball.set_scale_x(scale);
            ball.set_scale_y(scale);
        } else {
            ball.set_y(p.center_y + self.angle_y.sin() * p.range);
        }
        self.angle_x += p.xspeed;
        self.angle_y += p.yspeed;
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: Point::new(self.p.center_x, self.p.center_y) }]
    }
}

/// The port's take on the book's "waves with two angles" idea ("apply one sine wave to one
/// property and the other sine wave to another property, such as position and scale"; the
/// book's only code for it is Random): Random's x wave still swings the ball between
/// x = 150 and 250, while the second angle (0.11 per frame) now drives its scale,
/// 1 ± 0.5, and y stays at the centre, 200.
pub struct RandomOtherProps;

impl Variant for RandomOtherProps {
    type Base = Random;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-random-other-props",
        "RandomOtherProps",
        3,
        "Two-angle waves driving position plus scale",
    );
    const PARAMS: RandomParams = RandomParams { scale: true, ..RandomParams::BOOK };
}

crate::params! {
    /// Wave2's constants.
    pub struct Wave2Params {
        /// Pixels the pen moves right per frame.
        pub xspeed: f64 = 1.0 => live("X speed", 0.1, 10.0, 0.1);
        /// Radians added to the angle per frame.
        pub yspeed: f64 = 0.05 => live("Y speed (angle)", 0.0, 0.5, 0.01);
        /// The y the wave swings around; the pen starts at (0, centerY).
        pub center_y: f64 = 200.0 => restart("Centre y", 0.0, 400.0, 1.0);
        /// Pixels above and below the centre.
        pub range: f64 = 50.0 => live("Range", 0.0, 200.0, 1.0);
    }
}

/// Wave2: no ball; the document's drawing API plots the wave. It sets `lineStyle(1, 0, 1)`
/// and `moveTo(0, centerY)`, then each frame `xpos += xspeed` (1), `angle += yspeed`
/// (0.05, before the sine this time) and `lineTo(xpos, centerY + sin(angle) · range)`
/// (200, 50). Nothing is ever cleared, so the black curve grows by one segment a frame and
/// comes out "upside down": y points down, so positive sines dip below the centre.
#[derive(Debug)]
pub struct Wave2 {
    /// The pen's x.
    pub xpos: f64,
    /// The pen's y.
    pub ypos: f64,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: Wave2Params,
}

impl BookDemo for Wave2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-wave2",
        "Wave2",
        3,
        "Drawing API plots a growing sine curve that is never cleared",
    );
    type Params = Wave2Params;

    fn new(stage: &mut Stage<Self>, p: Wave2Params) -> DemoResult<Self> {
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.line_style(1.0, 0, 1.0);
        g.move_to(0.0, p.center_y);
        Ok(Wave2 { xpos: 0.0, ypos: p.center_y, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Wave2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.xpos += self.p.xspeed;
        self.angle += self.p.yspeed;
        self.ypos = self.p.center_y + self.angle.sin() * self.p.range;
        let root = stage.root();
        stage.graphics(root)?.line_to(self.xpos, self.ypos);
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: Point::new(self.xpos, self.ypos) }]
    }
}

/// The point at `angle` on an oval around `center`: the book's summary form (cos for x,
/// sin for y; clockwise on screen from the right) or, with `summary` false, the Circle and
/// Oval listings' swapped form (sin for x, cos for y; counter-clockwise from the bottom).
fn orbit(center: Point, radius_x: f64, radius_y: f64, angle: f64, summary: bool) -> Point {
    if summary {
        oval_point(center, radius_x, radius_y, angle)
    } else {
        Point::new(center.x + angle.sin() * radius_x, center.y + angle.cos() * radius_y)
    }
}

crate::params! {
    /// Circle's constants.
    pub struct CircleParams {
        /// Centre x.
        pub center_x: f64 = 200.0 => live("Centre x", 0.0, 550.0, 1.0);
        /// Centre y.
        pub center_y: f64 = 200.0 => live("Centre y", 0.0, 400.0, 1.0);
        /// Radius in pixels.
        pub radius: f64 = 50.0 => live("Radius", 0.0, 200.0, 1.0);
        /// Radians added to the angle per frame.
        pub speed: f64 = 0.1 => live("Speed", -0.5, 0.5, 0.01);
        /// The summary's form, cos for x and sin for y (the variant).
        pub summary: bool = false;
    }
}

/// Circle: a red ball (r = 40) circles (200, 200) at radius 50, the angle growing 0.1 per
/// frame. Book bug: the listing computes `x = centerX + sin(angle) · radius` and
/// `y = centerY + cos(angle) · radius`, though its text and the chapter summary say cosine
/// for x and sine for y. It is still a circle, so this port keeps the listing here: the
/// ball starts below the centre, at (200, 250), and goes round counter-clockwise on
/// screen. CircleSummary is the summary's form.
#[derive(Debug)]
pub struct Circle {
    /// The ball.
    pub ball: Ball,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: CircleParams,
}

impl BookDemo for Circle {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-circle",
        "Circle",
        3,
        "Ball circles (200,200) at radius 50 (listing's sin/cos form)",
    );
    type Params = CircleParams;

    fn new(stage: &mut Stage<Self>, p: CircleParams) -> DemoResult<Self> {
        Ok(Circle { ball: Ball::new(stage, 40.0, 0xFF0000)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut CircleParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (c, r) = (Point::new(self.p.center_x, self.p.center_y), self.p.radius);
        self.ball.set_pos(stage, orbit(c, r, r, self.angle, self.p.summary))?;
        self.angle += self.p.speed;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spoke(Point::new(self.p.center_x, self.p.center_y), self.ball.pos(stage).ok())
    }
}

/// A marker at the centre of a circular motion and the radius out to the ball.
fn spoke(center: Point, ball: Option<Point>) -> Vec<Overlay> {
    let mut v = vec![Overlay::Marker { at: center }];
    v.extend(ball.map(|to| Overlay::Segment { from: center, to }));
    v
}

/// Circle in the chapter summary's form, `x = centerX + cos(angle) · radius`,
/// `y = centerY + sin(angle) · radius`: the ball starts right of the centre, at (250, 200),
/// and goes round clockwise on screen (a quarter turn later it is below the centre).
pub struct CircleSummary;

impl Variant for CircleSummary {
    type Base = Circle;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-circle-summary",
        "CircleSummary",
        3,
        "Circle in the summary form (cos→x, sin→y)",
    );
    const PARAMS: CircleParams = CircleParams { summary: true, ..CircleParams::BOOK };
}

crate::params! {
    /// Oval's constants.
    pub struct OvalParams {
        /// Centre x.
        pub center_x: f64 = 200.0 => live("Centre x", 0.0, 550.0, 1.0);
        /// Centre y.
        pub center_y: f64 = 200.0 => live("Centre y", 0.0, 400.0, 1.0);
        /// Pixels either side of the centre horizontally (`radiusX`).
        pub radius_x: f64 = 200.0 => live("Radius x", 0.0, 300.0, 1.0);
        /// Pixels above and below the centre (`radiusY`).
        pub radius_y: f64 = 100.0 => live("Radius y", 0.0, 200.0, 1.0);
        /// Radians added to the angle per frame.
        pub speed: f64 = 0.1 => live("Speed", -0.5, 0.5, 0.01);
        /// The summary's form, cos for x and sin for y (the variant).
        pub summary: bool = false;
    }
}

/// Oval: a red ball (r = 40) goes round an ellipse about (200, 200) with `radiusX` = 200 and
/// `radiusY` = 100, the angle growing 0.1 per frame, so x spans 0 to 400 and y 100 to 300.
/// Book bug, as in Circle: the listing has sin for x and cos for y against the summary's
/// cos for x; this port keeps the listing (start at (200, 300), counter-clockwise) and
/// OvalSummary has the summary's form.
#[derive(Debug)]
pub struct Oval {
    /// The ball.
    pub ball: Ball,
    /// The angle in radians, from 0.
    pub angle: f64,
    /// The constants.
    pub p: OvalParams,
}

impl BookDemo for Oval {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-oval",
        "Oval",
        3,
        "Ball on an ellipse (radii 200x100) around (200,200)",
    );
    type Params = OvalParams;

    fn new(stage: &mut Stage<Self>, p: OvalParams) -> DemoResult<Self> {
        Ok(Oval { ball: Ball::new(stage, 40.0, 0xFF0000)?, angle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut OvalParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        let c = Point::new(p.center_x, p.center_y);
        self.ball.set_pos(stage, orbit(c, p.radius_x, p.radius_y, self.angle, p.summary))?;
        self.angle += p.speed;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spoke(Point::new(self.p.center_x, self.p.center_y), self.ball.pos(stage).ok())
    }
}

/// Oval in the chapter summary's form, `x = centerX + cos(angle) · radiusX`,
/// `y = centerY + sin(angle) · radiusY`: the ball starts at the right end, (400, 200), and
/// goes round clockwise on screen.
pub struct OvalSummary;

impl Variant for OvalSummary {
    type Base = Oval;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-oval-summary",
        "OvalSummary",
        3,
        "Oval in the summary form (cos→x, sin→y)",
    );
    const PARAMS: OvalParams = OvalParams { summary: true, ..OvalParams::BOOK };
}

/// A 4 × 4 square (`drawRect(−2, −2, 4, 4)`) of `color` on the stage root at (x, y).
fn dot<S>(stage: &mut Stage<S>, color: u32, x: f64, y: f64) -> DemoResult<ObjectId> {
    let id = sprite(stage, |g| {
        g.begin_fill(color, 1.0);
        g.draw_rect(-2.0, -2.0, 4.0, 4.0);
        g.end_fill();
    })?;
    stage.get_mut(id)?.set_position(x, y);
    Ok(id)
}

/// Distance: a black and a red 4 × 4 square, each at `(random · stageWidth,
/// random · stageHeight)` (black x, black y, red x, red y, in that order), and one trace
/// of the distance between them, `sqrt(dx² + dy²)` with `dx = x1 − x2`, `dy = y1 − y2`, in
/// Flash's number format. It is never negative; each seed gives other positions.
#[derive(Debug)]
pub struct Distance {
    /// The black square, then the red one.
    pub sprites: [ObjectId; 2],
    /// Their positions.
    pub at: [Point; 2],
}

impl BookDemo for Distance {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-distance",
        "Distance",
        3,
        "Two random points; traces their distance once",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let (mut sprites, mut at) = ([ObjectId::default(); 2], [Point::ZERO; 2]);
        for (i, color) in [0x000000, 0xFF0000].into_iter().enumerate() {
            at[i] = Point::new(stage.random() * w, stage.random() * h);
            sprites[i] = dot(stage, color, at[i].x, at[i].y)?;
        }
        stage.trace(format_number(distance(at[1], at[0])));
        Ok(Distance { sprites, at })
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Segment { from: self.at[0], to: self.at[1] }]
    }
}

/// MouseDistance: a black 4 × 4 square at the stage centre and an empty TextField (the
/// default 100 × 100 box, black 12-px text) at (0, 0). Each time the mouse moves, the
/// document's graphics are cleared and a 1-px black line is drawn from the square to the
/// mouse, and the field shows the distance between them (`dist.toString()`, Flash's number
/// format). Book bug: the listing registers `MouseEvent.CLICK` for its `onMouseMove`
/// handler; the text says it updates "each time the mouse moves", so this port listens for
/// MOUSE_MOVE. Until the first move nothing is drawn and the field is empty.
#[derive(Debug)]
pub struct MouseDistance {
    /// The square.
    pub sprite1: ObjectId,
    /// The text field.
    pub text_field: ObjectId,
}

impl BookDemo for MouseDistance {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-mouse-distance",
        "MouseDistance",
        3,
        "Line from the centre to the mouse; text field shows the distance",
    )
    .mouse("move the mouse: the line follows it and the field shows its length");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let sprite1 = dot(stage, 0x000000, w / 2.0, h / 2.0)?;
        let text_field = stage.create_text_field();
        let root = stage.root();
        stage.add_child(root, text_field)?;
        Ok(MouseDistance { sprite1, text_field })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() != EventType::MouseMove {
            return Ok(());
        }
        let (mouse, s) = (stage.mouse_position(), stage.get(self.sprite1)?);
        let s = s.position();
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        g.line_style(1.0, 0, 1.0);
        g.move_to(s.x, s.y);
        g.line_to(mouse.x, mouse.y);
        let text = format_number(distance(mouse, s));
        if let Some(t) = stage.get_mut(self.text_field)?.text_field_mut() {
            t.set_text(text);
        }
        Ok(())
    }
}
