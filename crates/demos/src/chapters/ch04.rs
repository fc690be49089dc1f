//! Chapter 4, rendering techniques: the drawing API, gradients, colour transforms, filters,
//! bitmaps and loaded or embedded pictures.

use crate::helpers::{PICTURE_PATH, picture, sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::bitmap::{BitmapData, BitmapId};
use kinetica_core::events::{Event, EventType};
use kinetica_core::filters::{BitmapFilter, BlurFilter, DropShadowFilter};
use kinetica_core::geom::{ColorTransform, Matrix, Point};
use kinetica_core::graphics::{GradientOptions, GradientType, control_point_through};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{DisplayError, ObjectId, Stage};
use kinetica_render::assets::{IO_ERROR, Loader};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

crate::params! {
    /// DrawingCurves' flag for CurveThroughPoint.
    pub struct DrawingCurvesParams {
        /// Aim the curve through the mouse: control = 2 · mouse − (p0 + p2) / 2.
        pub through: bool = false;
    }
}

/// The fixed ends of DrawingCurves' curve, `x0, y0` and `x2, y2`.
const CURVE_ENDS: [Point; 2] = [Point::new(100.0, 200.0), Point::new(300.0, 200.0)];

/// DrawingCurves: on every mouse move the curve from (100, 200) to (300, 200) is redrawn
/// with the mouse as its control point; it gets about halfway there.
///
/// Book bug: the listing registers `MouseEvent.CLICK` for its `onMouseMove` handler; the
/// text says to move the mouse, so this port listens for MOUSE_MOVE.
#[derive(Debug)]
pub struct DrawingCurves {
    /// The document's own graphics (a full-stage sprite here).
    pub canvas: ObjectId,
    /// The control point of the last curve drawn (none before the first mouse move).
    pub control: Option<Point>,
    /// The flag.
    pub p: DrawingCurvesParams,
}

impl BookDemo for DrawingCurves {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-drawing-curves",
        "DrawingCurves",
        4,
        "curveTo with the mouse as the control point",
    )
    .mouse("move the mouse: it is the curve's control point");
    type Params = DrawingCurvesParams;

    fn new(stage: &mut Stage<Self>, p: DrawingCurvesParams) -> DemoResult<Self> {
        Ok(DrawingCurves { canvas: sprite(stage, |_| {})?, control: None, p })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseMove {
            let [p0, p2] = CURVE_ENDS;
            let m = stage.mouse_position();
            let c = if self.p.through { control_point_through(p0, m, p2) } else { m };
            self.control = Some(c);
            let g = stage.graphics(self.canvas)?;
            g.clear();
            g.line_style(1.0, 0, 1.0);
            g.move_to(p0.x, p0.y);
            g.curve_to(c.x, c.y, p2.x, p2.y);
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        let [p0, p2] = CURVE_ENDS;
        let Some(c) = self.control else { return Vec::new() };
        vec![
            Overlay::Segment { from: p0, to: c },
            Overlay::Segment { from: c, to: p2 },
            Overlay::Marker { at: c },
        ]
    }
}

crate::params! {
    /// DrawingApp's constant.
    pub struct DrawingAppParams {
        /// Line width, set again at each press (the book's suggested width control).
        pub thickness: f64 = 1.0 => live("Line width", 0.0, 20.0, 1.0);
    }
}

/// DrawingApp: freehand drawing on the document's graphics with a 1 px black line. Pressing
/// the mouse anywhere on the stage moves the pen there and starts listening for mouse
/// moves; each move draws a line to the mouse; releasing stops. Nothing is cleared, so the
/// lines accumulate. The `thickness` slider is the port's take on the book's suggested
/// width control.
///
/// Book bug: the listing registers every handler for `MouseEvent.CLICK` and garbles the
/// `removeEventListener` call; the text says press, move and release, so this port uses
/// MOUSE_DOWN, MOUSE_MOVE and MOUSE_UP on the stage.
#[derive(Debug)]
pub struct DrawingApp {
    /// The document's own graphics (a full-stage sprite here).
    pub canvas: ObjectId,
    /// Whether the mouse-move listener is on (between a press and a release).
    pub drawing: bool,
    /// The constants.
    pub p: DrawingAppParams,
}

impl BookDemo for DrawingApp {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch04-drawing-app", "DrawingApp", 4, "Freehand drawing; lines accumulate")
            .mouse("press, drag and release to draw");
    type Params = DrawingAppParams;

    fn new(stage: &mut Stage<Self>, p: DrawingAppParams) -> DemoResult<Self> {
        let canvas = sprite(stage, |g| g.line_style(p.thickness, 0, 1.0))?;
        Ok(DrawingApp { canvas, drawing: false, p })
    }

    fn params_mut(&mut self) -> Option<&mut DrawingAppParams> {
        Some(&mut self.p)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let m = stage.mouse_position();
        let g = stage.graphics(self.canvas)?;
        match event.kind() {
            EventType::MouseDown => {
                g.line_style(self.p.thickness, 0, 1.0);
                g.move_to(m.x, m.y);
                self.drawing = true;
            }
            EventType::MouseMove if self.drawing => g.line_to(m.x, m.y),
            EventType::MouseUp => self.drawing = false,
            _ => {}
        }
        Ok(())
    }
}

/// CurveThroughPoint: DrawingCurves with the control point moved to
/// `2 · mouse − (p0 + p2) / 2`, so the curve from (100, 200) to (300, 200) passes exactly
/// through the mouse (at its middle, t = ½) instead of only halfway toward it.
pub struct CurveThroughPoint;

impl Variant for CurveThroughPoint {
    type Base = DrawingCurves;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-curve-through-point",
        "CurveThroughPoint",
        4,
        "Adjusted control point makes the curve pass through the mouse",
    )
    .mouse("move the mouse: the curve passes through it");
    const PARAMS: DrawingCurvesParams = DrawingCurvesParams { through: true };
}

/// How MultiCurves chains quadratic curves through its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveChain {
    /// MultiCurves1: through p1 to p2, through p3 to p4, …; kinks where they meet.
    Naive,
    /// MultiCurves2: each inner point a control point, the curves meeting at the midpoints.
    Smooth,
    /// MultiCurves3: the smooth chain closed through the last point back to its start.
    Closed,
}

crate::params! {
    /// The constants of MultiCurves1 to 3.
    pub struct MultiCurvesParams {
        /// `numPoints`.
        pub count: usize = 9 => restart("Points", 3.0, 25.0, 1.0);
        /// Which chain the listing draws.
        pub chain: CurveChain = CurveChain::Naive;
        /// `beginFill` colour before the first curve (and `endFill` after the last); none
        /// in the listings.
        pub fill: Option<u32> = None;
    }
}

/// MultiCurves1, the wrong way: `count` = 9 random points (x and y both
/// `random · stageHeight`, as the listing has it), then a 1 px black line from p0 through
/// p1 to p2, through p3 to p4, and so on: four curves meeting at p2, p4, p6 with visible
/// spikes. It needs an odd count; with an even one the last point is left out.
#[derive(Debug)]
pub struct MultiCurves1 {
    /// The document's own graphics (a full-stage sprite here).
    pub canvas: ObjectId,
    /// The random points, in order.
    pub points: Vec<Point>,
    /// The constants.
    pub p: MultiCurvesParams,
}

impl BookDemo for MultiCurves1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-multi-curves1",
        "MultiCurves1",
        4,
        "Four curves through 9 random points; spiky joins",
    );
    type Params = MultiCurvesParams;

    fn new(stage: &mut Stage<Self>, p: MultiCurvesParams) -> DemoResult<Self> {
        let h = stage.stage_height();
        let mut points = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let x = stage.random() * h;
            points.push(Point::new(x, stage.random() * h));
        }
        let canvas = sprite(stage, |g| {
            g.line_style(1.0, 0, 1.0);
            if let Some(color) = p.fill {
                g.begin_fill(color, 1.0);
            }
            match p.chain {
                CurveChain::Naive => g.multi_curve_naive(&points),
                CurveChain::Smooth => g.multi_curve_smooth(&points),
                CurveChain::Closed => g.multi_curve_closed(&points),
            }
            if p.fill.is_some() {
                g.end_fill();
            }
        })?;
        Ok(MultiCurves1 { canvas, points, p })
    }

    fn params_mut(&mut self) -> Option<&mut MultiCurvesParams> {
        Some(&mut self.p)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        self.points.iter().map(|&at| Overlay::Marker { at }).collect()
    }
}

/// MultiCurves2: MultiCurves1's random points joined smoothly. From p0, every inner point is
/// a control point and each curve ends at the midpoint between it and the next, so the
/// joins are tangent-continuous; the last curve runs through p[n−2] to p[n−1]: n − 2 curves.
pub struct MultiCurves2;

impl Variant for MultiCurves2 {
    type Base = MultiCurves1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-multi-curves2",
        "MultiCurves2",
        4,
        "Smooth open curve through midpoints of random points",
    );
    const PARAMS: MultiCurvesParams =
        MultiCurvesParams { chain: CurveChain::Smooth, ..MultiCurvesParams::BOOK };
}

/// MultiCurves3: the smooth chain closed. It starts at the midpoint of the first and last
/// points, curves through every point to the next midpoint, and through the last point back
/// to the start: n curves.
///
/// Book bug: the listing declares the first midpoint as `xc, yc` but uses `xc1, yc1`; this
/// port uses the one midpoint throughout, as intended.
pub struct MultiCurves3;

impl Variant for MultiCurves3 {
    type Base = MultiCurves1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-multi-curves3",
        "MultiCurves3",
        4,
        "Smooth closed curve through random points",
    );
    const PARAMS: MultiCurvesParams =
        MultiCurvesParams { chain: CurveChain::Closed, ..MultiCurvesParams::BOOK };
}

/// MultiCurves3 with the book's suggested `beginFill(0xff00ff)` before the first curve and
/// `endFill()` after the last: a bright purple shape whose fill disappears (even-odd) where
/// the curve crosses itself.
pub struct MultiCurves3Fill;

impl Variant for MultiCurves3Fill {
    type Base = MultiCurves1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-multi-curves3-fill",
        "MultiCurves3Fill",
        4,
        "Closed curve filled 0xff00ff; even-odd holes where it self-overlaps",
    );
    const PARAMS: MultiCurvesParams = MultiCurvesParams {
        chain: CurveChain::Closed,
        fill: Some(0xFF00FF),
        ..MultiCurvesParams::BOOK
    };
}

/// The colour stops of the linear gradient squares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GradientStops {
    /// `[0xffffffff, 0xff0000]`, alphas `[1, 1]`: white to red (the colour keeps its low 24
    /// bits, so 0xffffffff is white).
    WhiteRed,
    /// `[0xffffffff, 0x0000ff, 0xff0000]`, alphas `[1, 1, 1]`: white, blue, red.
    WhiteBlueRed,
    /// `[0x000000, 0x000000]`, alphas `[1, 0]`: black fading out.
    BlackFade,
}

crate::params! {
    /// The constants of GradientFill and the book's variations on it.
    pub struct GradientFillParams {
        /// `drawRect`'s x and y: where the 100 × 100 square is drawn.
        pub square_at: f64 = 0.0;
        /// `createGradientBox(100, 100, rotation, x, y)`'s x and y.
        pub box_at: f64 = 0.0 => restart("Gradient box x, y", 0.0, 200.0, 10.0);
        /// `createGradientBox`'s rotation, in radians.
        pub rotation: f64 = 0.0 => restart("Rotation (radians)", -PI, PI, FRAC_PI_4);
        /// The second colour's ratio: the end of a two-colour ramp, the middle of three.
        pub ratio: f64 = 255.0 => restart("Second colour's ratio", 0.0, 255.0, 1.0);
        /// The colours and alphas.
        pub stops: GradientStops = GradientStops::WhiteRed;
        /// `GradientType.RADIAL` instead of `LINEAR` (GradientFillRadial).
        pub radial: bool = false;
    }
}

/// Draws the book's gradient square into a new sprite: `lineStyle(1)`, a linear (or radial)
/// gradient
/// fill in `createGradientBox(100, 100, rotation, box_at, box_at)`, `drawRect(square_at,
/// square_at, 100, 100)`, `endFill()`.
fn gradient_square<S>(
    stage: &mut Stage<S>,
    p: &GradientFillParams,
) -> Result<ObjectId, DisplayError> {
    let r = p.ratio;
    let (colors, alphas, ratios): (&[u32], &[f64], &[f64]) = match p.stops {
        GradientStops::WhiteRed => (&[0xFFFF_FFFF, 0xFF0000], &[1.0, 1.0], &[0.0, r]),
        GradientStops::WhiteBlueRed => {
            (&[0xFFFF_FFFF, 0x0000FF, 0xFF0000], &[1.0; 3], &[0.0, r, 255.0])
        }
        GradientStops::BlackFade => (&[0, 0], &[1.0, 0.0], &[0.0, r]),
    };
    let matrix = Matrix::gradient_box(100.0, 100.0, p.rotation, p.box_at, p.box_at);
    sprite(stage, |g| {
        g.line_style(1.0, 0, 1.0);
        let options = GradientOptions::with_matrix(matrix);
        let kind = if p.radial { GradientType::Radial } else { GradientType::Linear };
        g.begin_gradient_fill(kind, colors, alphas, ratios, &options);
        g.draw_rect(p.square_at, p.square_at, 100.0, 100.0);
        g.end_fill();
    })
}

/// The gradient's axis, from where its first colour ends to where its last begins (the
/// gradient square's −819.2 and 819.2 on x, through the matrix).
fn gradient_axis(p: &GradientFillParams) -> Vec<Overlay> {
    let m = Matrix::gradient_box(100.0, 100.0, p.rotation, p.box_at, p.box_at);
    let end = |x: f64| m.transform_point(Point::new(x, 0.0));
    vec![Overlay::Segment { from: end(-819.2), to: end(819.2) }]
}

/// GradientFill: `lineStyle(1)` and a linear white-to-red gradient (ratios `[0, 255]`) in
/// `createGradientBox(100, 100, 0, 0, 0)`, filling `drawRect(0, 0, 100, 100)`: a square at
/// the top left, white at its left edge, red at its right, outlined in black.
#[derive(Debug)]
pub struct GradientFill {
    /// The square.
    pub square: ObjectId,
    /// The constants.
    pub p: GradientFillParams,
}

impl BookDemo for GradientFill {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill",
        "GradientFill",
        4,
        "Linear white-to-red gradient square at (0,0)",
    );
    type Params = GradientFillParams;

    fn new(stage: &mut Stage<Self>, p: GradientFillParams) -> DemoResult<Self> {
        Ok(GradientFill { square: gradient_square(stage, &p)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut GradientFillParams> {
        Some(&mut self.p)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        gradient_axis(&self.p)
    }
}

crate::params! {
    /// GradientFill2's constant.
    pub struct GradientFill2Params {
        /// `createGradientBox`'s x and y: 0 in the listing, 100 in the book's fix.
        pub box_at: f64 = 0.0 => restart("Gradient box x, y", 0.0, 200.0, 10.0);
    }
}

/// GradientFill2: GradientFill's square drawn at (100, 100) with the gradient box left at
/// (0, 0). The 100 px ramp has reached full red before the square begins, so the square is
/// all red; move the box to (100, 100), the book's fix, and the white-to-red ramp is back.
#[derive(Debug)]
pub struct GradientFill2 {
    /// The square.
    pub square: ObjectId,
    /// The constant.
    pub p: GradientFill2Params,
}

impl GradientFill2 {
    /// The square this demo draws: at (100, 100), its gradient box at `box_at`.
    fn fill_params(p: &GradientFill2Params) -> GradientFillParams {
        GradientFillParams { square_at: 100.0, box_at: p.box_at, ..GradientFillParams::BOOK }
    }
}

impl BookDemo for GradientFill2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill2",
        "GradientFill2",
        4,
        "Square at (100,100) shows all red until the gradient box moves",
    );
    type Params = GradientFill2Params;

    fn new(stage: &mut Stage<Self>, p: GradientFill2Params) -> DemoResult<Self> {
        Ok(GradientFill2 { square: gradient_square(stage, &Self::fill_params(&p))?, p })
    }

    fn params_mut(&mut self) -> Option<&mut GradientFill2Params> {
        Some(&mut self.p)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        gradient_axis(&Self::fill_params(&self.p))
    }
}

/// The book's fixed square: drawn at (100, 100) in a gradient box at (100, 100).
const FIXED: GradientFillParams =
    GradientFillParams { square_at: 100.0, box_at: 100.0, ..GradientFillParams::BOOK };

/// GradientFillThreeColors: the fixed square (at (100, 100), box at (100, 100)) with three
/// colours, white, blue and red, alphas `[1, 1, 1]` and ratios `[0, 128, 255]`: blue in the
/// middle. The book says to move the middle ratio to 64 or 220 and watch the blue slide.
pub struct GradientFillThreeColors;

impl Variant for GradientFillThreeColors {
    type Base = GradientFill;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-three-colors",
        "GradientFillThreeColors",
        4,
        "White/blue/red gradient; middle ratio moved to 64 or 220",
    );
    const PARAMS: GradientFillParams =
        GradientFillParams { stops: GradientStops::WhiteBlueRed, ratio: 128.0, ..FIXED };
}

/// GradientFillAlpha: the fixed square with both colours black and alphas `[1, 0]`: opaque
/// black at the left edge fading to fully transparent (the white stage) at the right.
pub struct GradientFillAlpha;

impl Variant for GradientFillAlpha {
    type Base = GradientFill;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-alpha",
        "GradientFillAlpha",
        4,
        "Black fading to transparent (alphas [1,0])",
    );
    const PARAMS: GradientFillParams =
        GradientFillParams { stops: GradientStops::BlackFade, ..FIXED };
}

/// GradientFillRotate45: the fixed white-to-red square with the gradient box rotated by
/// π/4: the ramp runs diagonally, white at the top-left corner, red at the bottom-right.
pub struct GradientFillRotate45;

impl Variant for GradientFillRotate45 {
    type Base = GradientFill;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-rotate45",
        "GradientFillRotate45",
        4,
        "Gradient box rotated by PI/4 (45°)",
    );
    const PARAMS: GradientFillParams = GradientFillParams { rotation: FRAC_PI_4, ..FIXED };
}

/// GradientFillRotateAxes: the fixed white-to-red square with the gradient box rotated by
/// π/2, so the ramp runs vertically, white at the top, red at the bottom. The book's other
/// two rotations are on the slider: −π/2 runs upward, π right to left.
pub struct GradientFillRotateAxes;

impl Variant for GradientFillRotateAxes {
    type Base = GradientFill;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-rotate-axes",
        "GradientFillRotateAxes",
        4,
        "Rotations PI/2, -PI/2, PI: vertical, upward, right-to-left",
    );
    const PARAMS: GradientFillParams = GradientFillParams { rotation: FRAC_PI_2, ..FIXED };
}

/// GradientFillRadial: GradientFill's 100×100 square at (0, 0) with a 1 px black outline,
/// filled with a radial white-to-red gradient in `createGradientBox(100, 100, 0, 0, 0)`:
/// white at the box centre, red from 50 px out. The same box, ratio and rotation sliders
/// as the linear fills.
pub struct GradientFillRadial;

impl Variant for GradientFillRadial {
    type Base = GradientFill;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-radial",
        "GradientFillRadial",
        4,
        "GradientType.RADIAL: white centre to red edge in a 100x100 square",
    );
    const PARAMS: GradientFillParams =
        GradientFillParams { radial: true, ..GradientFillParams::BOOK };
}

// ---- Colour transforms, filters, bitmaps and assets -----------------------------------------

crate::params! {
    /// TransformColor's colour transform, the same for red, green and blue.
    pub struct TransformColorParams {
        /// Red, green and blue multiplier.
        pub multiplier: f64 = -1.0 => live("Multiplier", -1.0, 1.0, 0.05);
        /// Red, green and blue offset.
        pub offset: f64 = 255.0 => live("Offset", -255.0, 255.0, 1.0);
    }
}

/// TransformColor: the embedded picture (320 × 240, at (0, 0)) under
/// `ColorTransform(−1, −1, −1, 1, 255, 255, 255, 0)`: every channel becomes `255 − old`, a
/// negative image; alpha is untouched. The sliders change the three multipliers and the three
/// offsets together (the book invites playing with them).
#[derive(Debug)]
pub struct TransformColor {
    /// The Bitmap.
    pub pic: ObjectId,
    /// The constants.
    pub p: TransformColorParams,
}

impl TransformColor {
    fn transform(&self) -> ColorTransform {
        let (m, o) = (self.p.multiplier, self.p.offset);
        ColorTransform::new(m, m, m, 1.0, o, o, o, 0.0)
    }
}

impl BookDemo for TransformColor {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-transform-color",
        "TransformColor",
        4,
        "ColorTransform turns an embedded picture into its negative",
    );
    type Params = TransformColorParams;

    fn new(stage: &mut Stage<Self>, p: TransformColorParams) -> DemoResult<Self> {
        let demo = TransformColor { pic: picture(stage)?, p };
        stage.get_mut(demo.pic)?.set_color_transform(demo.transform());
        Ok(demo)
    }

    fn params_mut(&mut self) -> Option<&mut TransformColorParams> {
        Some(&mut self.p)
    }

    // The book sets the transform once; re-assigning it each frame lets the sliders act.
    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ct = self.transform();
        stage.get_mut(self.pic)?.set_color_transform(ct);
        Ok(())
    }
}

crate::params! {
    /// Filters' blur.
    pub struct FiltersParams {
        /// `blurX` and `blurY` in pixels.
        pub blur: f64 = 5.0 => live("Blur", 0.0, 50.0, 1.0);
        /// Box-blur passes (`BitmapFilterQuality` 1 low, 2 medium, 3 high).
        pub quality: u32 = 3 => live("Quality", 1.0, 3.0, 1.0);
    }
}

/// Filters: a yellow square `drawRect(100, 100, 100, 100)` with a 2 px black outline whose
/// `filters` array is assigned `[BlurFilter(5, 5, 3)]`: a blurry yellow box. (The book calls
/// quality 3 "medium"; it is `BitmapFilterQuality.HIGH`, three box passes.)
#[derive(Debug)]
pub struct Filters {
    /// The square.
    pub sprite: ObjectId,
    /// The constants.
    pub p: FiltersParams,
}

impl BookDemo for Filters {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch04-filters", "Filters", 4, "BlurFilter(5,5,3) on a yellow square");
    type Params = FiltersParams;

    fn new(stage: &mut Stage<Self>, p: FiltersParams) -> DemoResult<Self> {
        let sprite = sprite(stage, |g| {
            g.line_style(2.0, 0, 1.0);
            g.begin_fill(0xFFFF00, 1.0);
            g.draw_rect(100.0, 100.0, 100.0, 100.0);
            g.end_fill();
        })?;
        let mut demo = Filters { sprite, p };
        demo.enter_frame(stage)?;
        Ok(demo)
    }

    fn params_mut(&mut self) -> Option<&mut FiltersParams> {
        Some(&mut self.p)
    }

    // Flash does not watch a filter's properties: a changed slider is assigned anew.
    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let blur = BlurFilter::new(self.p.blur, self.p.blur, self.p.quality);
        stage.get_mut(self.sprite)?.set_filters(vec![BitmapFilter::Blur(blur)]);
        Ok(())
    }
}

/// AnimatedFilters: a yellow 100 × 100 square (2 px outline) centred at (200, 200) with
/// `DropShadowFilter(0, 0, 0, 1, 20, 20, .3)`. Every frame the shadow's `distance` becomes
/// −(distance to the mouse)/10 and its `angle` the mouse's direction in degrees, and the
/// filter is assigned again: the shadow falls away from the mouse, as if lit by it.
#[derive(Debug)]
pub struct AnimatedFilters {
    /// The square.
    pub sprite: ObjectId,
    /// The shadow, re-assigned every frame.
    pub filter: DropShadowFilter,
}

impl BookDemo for AnimatedFilters {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-animated-filters",
        "AnimatedFilters",
        4,
        "Drop shadow falls away from the mouse, as if lit by it",
    )
    .mouse("move the mouse around the square: it is the light");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let sprite = sprite(stage, |g| {
            g.line_style(2.0, 0, 1.0);
            g.begin_fill(0xFFFF00, 1.0);
            g.draw_rect(-50.0, -50.0, 100.0, 100.0);
            g.end_fill();
        })?;
        stage.get_mut(sprite)?.set_position(200.0, 200.0);
        let filter = DropShadowFilter {
            distance: 0.0,
            angle: 0.0,
            blur_x: 20.0,
            blur_y: 20.0,
            strength: 0.3,
            ..DropShadowFilter::default()
        };
        Ok(AnimatedFilters { sprite, filter })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let m = stage.mouse_position();
        let s = stage.get_mut(self.sprite)?;
        let (dx, dy) = (m.x - s.x(), m.y - s.y());
        self.filter.distance = -(dx * dx + dy * dy).sqrt() / 10.0;
        self.filter.angle = dy.atan2(dx).to_degrees();
        s.set_filters(vec![BitmapFilter::DropShadow(self.filter)]);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let at = Point::new(200.0, 200.0);
        vec![Overlay::Segment { from: at, to: stage.mouse_position() }]
    }
}

/// BitmapRedSquare: the book's first BitmapData, `new BitmapData(100, 100, false, 0xff0000)`
/// shown through `new Bitmap(...)` at (0, 0): a red square made of pixels, not a vector. The
/// book shows it inline, not as a class of its own.
#[derive(Debug)]
pub struct BitmapRedSquare {
    /// The Bitmap.
    pub bitmap: ObjectId,
}

impl BookDemo for BitmapRedSquare {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-bitmap-red-square",
        "BitmapRedSquare",
        4,
        "100x100 red BitmapData in a Bitmap: pixels, not vectors",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let bitmap = stage.create_bitmap_from(BitmapData::new(100, 100, false, 0xFF0000)?);
        let root = stage.root();
        stage.add_child(root, bitmap)?;
        Ok(BitmapRedSquare { bitmap })
    }
}

crate::params! {
    /// SprayPaint's constants.
    pub struct SprayPaintParams {
        /// The spray's radius in pixels.
        pub size: f64 = 50.0 => live("Size", 1.0, 200.0, 1.0);
        /// Pixels set per frame.
        pub density: u32 = 50 => live("Density", 1.0, 500.0, 1.0);
        /// `bmp.filters = [new BlurFilter(2, 2, 3)]` (the variant).
        pub blur: bool = false;
    }
}

/// SprayPaint: a transparent stage-sized BitmapData (0x00000000) in a Bitmap. Pressing the
/// mouse picks a random opaque colour; every frame while it is held, `density` = 50 pixels
/// are set at the mouse plus a random angle in [0, 2π) and radius in [0, `size` = 50).
///
/// Book errata, fixed as the text intends: the listing registers both handlers for
/// `MouseEvent.CLICK`, where the text means MOUSE_DOWN and MOUSE_UP; and it computes the colour
/// as `random · 0xffffffff + 0xff000000`, which wraps to random alpha, where the text says a
/// random 24-bit colour plus 0xFF000000 (opaque): the port uses the latter.
#[derive(Debug)]
pub struct SprayPaint {
    /// The Bitmap showing the canvas.
    pub bmp: ObjectId,
    /// The canvas in the stage's bitmap library.
    pub canvas: BitmapId,
    /// The spray colour, `0xAARRGGBB`.
    pub color: u32,
    /// Whether the button is held.
    pub spraying: bool,
    /// The constants.
    pub p: SprayPaintParams,
}

impl BookDemo for SprayPaint {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-spray-paint",
        "SprayPaint",
        4,
        "Random-colour pixel spray around the mouse while the button is held",
    )
    .mouse("hold the mouse button and move: it sprays");
    type Params = SprayPaintParams;

    fn new(stage: &mut Stage<Self>, p: SprayPaintParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width() as u32, stage.stage_height() as u32);
        let bmp = stage.create_bitmap_from(BitmapData::new(w, h, true, 0x0000_0000)?);
        let canvas = stage.get(bmp)?.bitmap().ok_or("a Bitmap has its data")?.id;
        if p.blur {
            let blur = BlurFilter::new(2.0, 2.0, 3);
            stage.get_mut(bmp)?.set_filters(vec![BitmapFilter::Blur(blur)]);
        }
        let root = stage.root();
        stage.add_child(root, bmp)?;
        Ok(SprayPaint { bmp, canvas, color: 0, spraying: false, p })
    }

    fn params_mut(&mut self) -> Option<&mut SprayPaintParams> {
        Some(&mut self.p)
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        match event.kind() {
            EventType::MouseDown => {
                self.color = (stage.random() * f64::from(0xFF_FFFF)) as u32 + 0xFF00_0000;
                self.spraying = true;
            }
            EventType::MouseUp => self.spraying = false,
            _ => {}
        }
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if !self.spraying {
            return Ok(());
        }
        let m = stage.mouse_position();
        for _ in 0..self.p.density {
            let angle = stage.random() * PI * 2.0;
            let radius = stage.random() * self.p.size;
            let (x, y) = (m.x + angle.cos() * radius, m.y + angle.sin() * radius);
            let canvas = stage.bitmaps_mut().get_mut(self.canvas).ok_or("canvas disposed")?;
            canvas.set_pixel32(x, y, self.color);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

/// SprayPaint with `bmp.filters = [new BlurFilter(2, 2, 3)]` on the Bitmap, which "really
/// makes it obvious that you are dealing with bitmaps, not vectors".
pub struct SprayPaintBlur;

impl Variant for SprayPaintBlur {
    type Base = SprayPaint;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-spray-paint-blur",
        "SprayPaintBlur",
        4,
        "SprayPaint with BlurFilter(2,2,3) on the bitmap",
    )
    .mouse("hold the mouse button and move: it sprays");
    const PARAMS: SprayPaintParams = SprayPaintParams { blur: true, ..SprayPaintParams::BOOK };
}

crate::params! {
    /// LoadAsset's switch for the failing case.
    pub struct LoadAssetParams {
        /// Ask for a file that does not exist, to see IO_ERROR.
        pub missing: bool = false => restart("Load a missing file", 0.0, 1.0, 1.0);
    }
}

/// LoadAsset: a `Loader` on the display list loads the picture at run time
/// (`loader.load(new URLRequest("picture.jpg"))`); it appears at (0, 0) a frame later, when
/// COMPLETE is traced. With `missing` it asks for a file that is not there: IO_ERROR is
/// traced, with the reason, and the stage stays empty (the book does not show this case).
#[derive(Debug)]
pub struct LoadAsset {
    /// The loader.
    pub loader: Loader,
}

impl BookDemo for LoadAsset {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-load-asset",
        "LoadAsset",
        4,
        "Loader fetches picture.jpg at run time, shown at (0,0)",
    );
    type Params = LoadAssetParams;

    fn new(stage: &mut Stage<Self>, p: LoadAssetParams) -> DemoResult<Self> {
        let loader = Loader::new(stage);
        let root = stage.root();
        stage.add_child(root, loader.object())?;
        stage.add_event_listener(loader.object(), EventType::Complete, |me: &mut Self, s, _| {
            s.trace(format!("complete: {} bytes", me.loader.bytes_loaded()));
            Ok(())
        });
        stage.add_event_listener(loader.object(), IO_ERROR, |me: &mut Self, s, _| {
            let why = me.loader.error().map_or_else(String::new, |e| e.to_string());
            s.trace(format!("ioError: {why}"));
            Ok(())
        });
        let path = if p.missing { MISSING_PICTURE } else { PICTURE_PATH };
        loader.load(stage, path);
        Ok(LoadAsset { loader })
    }
}

/// Where LoadAsset looks when asked for a missing file.
const MISSING_PICTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/no-such-picture.png");

/// EmbedAsset: the picture embedded at compile time (`[Embed(source="picture.jpg")]`, here
/// `include_bytes!`) and instantiated as a Bitmap at (0, 0).
#[derive(Debug)]
pub struct EmbedAsset {
    /// The Bitmap.
    pub img: ObjectId,
}

impl BookDemo for EmbedAsset {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-embed-asset",
        "EmbedAsset",
        4,
        "Embedded picture.jpg bitmap shown at (0,0)",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(EmbedAsset { img: picture(stage)? })
    }
}
