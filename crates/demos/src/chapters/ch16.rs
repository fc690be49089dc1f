//! Chapter 16, 3D lines and fills.
//!
//! Every demo spins its points by the mouse each frame, `rotateX((mouseY − vpY)·0.001)` then
//! `rotateY((mouseX − vpX)·0.001)`, cumulatively, about the model's own origin; the vanishing
//! point is the stage centre. Flash's mouse sits at (0, 0) until it first moves, which would
//! spin everything at once; the registry starts every demo's mouse at the stage centre, the
//! vanishing point, so nothing turns until the mouse moves.

use crate::Overlay;
use crate::helpers::{Ball3D, draw_faces};
use crate::registry::{BookDemo, DemoInfo, DemoResult, InputKind, Variant};
use kinetica_core::Stage;
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::models::{self, CylinderWinding, ExtrudedAPalette, MODEL_CENTER_Z};
use kinetica_core::three::{
    Light, Mesh, Point3D, RenderOptions, Vec3, rotate_x, rotate_y, spin_from_mouse,
};

/// The stage centre: every demo's vanishing point.
fn vanishing_point<S>(stage: &Stage<S>) -> Point {
    Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0)
}

/// This frame's `(angleX, angleY)` from the mouse.
fn mouse_spin<S>(stage: &Stage<S>) -> (f64, f64) {
    spin_from_mouse(stage.mouse_position(), vanishing_point(stage))
}

/// Every 3D demo's overlay: the line from the vanishing point to the mouse, whose offset is
/// the spin per frame (1 px = 0.001 rad), and the vanishing point itself.
pub(crate) fn spin_overlays<S>(stage: &Stage<S>) -> Vec<Overlay> {
    let vp = vanishing_point(stage);
    vec![Overlay::Segment { from: vp, to: stage.mouse_position() }, Overlay::Marker { at: vp }]
}

/// Rotates `points` by the mouse: rotateX, then rotateY.
fn spin_points<S>(stage: &Stage<S>, points: &mut [Point3D]) {
    let (angle_x, angle_y) = mouse_spin(stage);
    for p in points {
        p.rotate_x(angle_x);
        p.rotate_y(angle_y);
    }
}

/// Redraws the document: a black hairline through the points' `screenX/screenY`, back to the
/// first when `close`, inside `beginFill(fill)` … `endFill()` when there is a fill. The book's
/// projection has no guard: a point behind the eye lands mirrored; one exactly on the eye
/// plane projects to infinity, which the drawing API drops.
fn draw_outline<S>(
    stage: &mut Stage<S>,
    points: &[Point3D],
    close: bool,
    fill: Option<u32>,
) -> ListenerResult {
    let root = stage.root();
    let g = stage.graphics(root)?;
    g.clear();
    g.line_style(0.0, 0x000000, 1.0);
    if let Some(color) = fill {
        g.begin_fill(color, 1.0);
    }
    let first = points.first().map(|p| (p.screen_x(), p.screen_y()));
    g.move_to(first.map_or(0.0, |p| p.0), first.map_or(0.0, |p| p.1));
    for p in points.iter().skip(1).chain(points.first().filter(|_| close)) {
        g.line_to(p.screen_x(), p.screen_y());
    }
    if fill.is_some() {
        g.end_fill();
    }
    Ok(())
}

/// One frame of the chapter's solids (and chapter 17's): spin `mesh` by the mouse, build its
/// draw list with `light` and `options`, and refill the document's graphics with it at fill
/// `alpha`, each triangle stroked with a black hairline when `outline`.
pub(crate) fn spin_and_draw<S>(
    stage: &mut Stage<S>,
    mesh: &mut Mesh,
    light: Option<&Light>,
    options: RenderOptions,
    alpha: f64,
    outline: bool,
) -> ListenerResult {
    let (angle_x, angle_y) = mouse_spin(stage);
    mesh.rotate_x(angle_x);
    mesh.rotate_y(angle_y);
    let faces = mesh.render(light, options);
    let root = stage.root();
    let g = stage.graphics(root)?;
    g.clear();
    if outline {
        g.line_style(0.0, 0x000000, 1.0);
    }
    draw_faces(g, &faces, alpha);
    Ok(())
}

/// A model from `kinetica_core::three::models` with its vanishing point at the stage centre.
fn on_stage<S>(mut mesh: Mesh, stage: &Stage<S>) -> Mesh {
    let vp = vanishing_point(stage);
    mesh.set_vanishing_point(vp.x, vp.y);
    mesh
}

crate::params! {
    /// Lines3D1's constants.
    pub struct Lines3D1Params {
        /// How many balls the line runs through.
        pub count: usize = 50 => restart("Balls", 2.0, 200.0, 1.0);
        /// The balls' radius at scale 1 (0 in the dotless version: lines only).
        pub radius: f64 = 5.0 => restart("Ball radius", 0.0, 20.0, 1.0);
        /// Focal length of the perspective.
        pub fl: f64 = 250.0 => live("Focal length", 50.0, 1000.0, 10.0);
    }
}

/// Lines3D1: `count` = 50 black `Ball3D`s of radius 5 at random positions in
/// [−100, 100)³ (x, y, z drawn per ball), spun by the mouse; each frame every ball is
/// rotated and projected (`scale = fl/(fl + z)`, fl 250; hidden at or behind the eye, its
/// screen position then left stale), and the document's graphics draws a black hairline from
/// the first ball's screen position through all the others, under the balls.
#[derive(Debug)]
pub struct Lines3D1 {
    /// The balls, in line order.
    pub balls: Vec<Ball3D>,
    /// The constants.
    pub p: Lines3D1Params,
}

impl BookDemo for Lines3D1 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-lines-3d1", "Lines3D1", 16, "Polyline through 50 rotating 3D dots")
            .mouse("move the mouse away from the centre to spin the dots");
    type Params = Lines3D1Params;

    fn new(stage: &mut Stage<Self>, p: Lines3D1Params) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let mut ball = Ball3D::new(stage, p.radius, 0x000000, false)?;
            let mut r = || stage.random() * 200.0 - 100.0;
            ball.pos = Vec3::new(r(), r(), r());
            balls.push(ball);
        }
        Ok(Lines3D1 { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut Lines3D1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (angle_x, angle_y) = mouse_spin(stage);
        let vp = vanishing_point(stage);
        let mut at = Vec::with_capacity(self.balls.len());
        for ball in &mut self.balls {
            ball.pos = rotate_y(rotate_x(ball.pos, angle_x), angle_y);
            ball.project(stage, self.p.fl, vp)?;
            let o = stage.get(ball.id)?;
            at.push(o.position());
        }
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        g.line_style(0.0, 0x000000, 1.0);
        g.move_to(at[0].x, at[0].y);
        at[1..].iter().for_each(|q| g.line_to(q.x, q.y));
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// Lines3D1 with `new Ball3D(0)`: the balls have radius 0 and draw nothing, so only the
/// rotating line shows.
pub struct Lines3D1NoDots;

impl Variant for Lines3D1NoDots {
    type Base = Lines3D1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-lines-3d1-no-dots",
        "Lines3D1NoDots",
        16,
        "Lines3D1 with radius-0 balls: lines only",
    )
    .mouse("move the mouse away from the centre to spin the line");
    const PARAMS: Lines3D1Params = Lines3D1Params { radius: 0.0, ..Lines3D1Params::BOOK };
}

crate::params! {
    /// Lines3D2's constant.
    pub struct Lines3D2Params {
        /// How many points the line runs through.
        pub count: usize = 50 => restart("Points", 2.0, 200.0, 1.0);
    }
}

/// Lines3D2: Lines3D1 rebuilt on `Point3D`: `count` = 50 points at random positions in
/// [−100, 100)³ with the vanishing point at the stage centre and no centre offset, spun by
/// the mouse, and a black hairline polyline through their `screenX/screenY`. No sprites.
#[derive(Debug)]
pub struct Lines3D2 {
    /// The points, in line order.
    pub points: Vec<Point3D>,
    /// The constants.
    pub p: Lines3D2Params,
}

impl BookDemo for Lines3D2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-lines-3d2",
        "Lines3D2",
        16,
        "Polyline through 50 Point3Ds (no sprites)",
    )
    .mouse("move the mouse away from the centre to spin the line");
    type Params = Lines3D2Params;

    fn new(stage: &mut Stage<Self>, p: Lines3D2Params) -> DemoResult<Self> {
        let vp = vanishing_point(stage);
        let mut points = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let mut r = || stage.random() * 200.0 - 100.0;
            let mut point = Point3D::new(r(), r(), r());
            point.set_vanishing_point(vp.x, vp.y);
            points.push(point);
        }
        Ok(Lines3D2 { points, p })
    }

    fn params_mut(&mut self) -> Option<&mut Lines3D2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        spin_points(stage, &mut self.points);
        draw_outline(stage, &self.points, false, None)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// Square3D: the corners (±100, ±100) of a square at z = 100, no centre offset, spun by the
/// mouse and drawn as a closed black hairline outline (the extra `lineTo` back to corner 0).
#[derive(Debug)]
pub struct Square3D {
    /// The four corners.
    pub points: Vec<Point3D>,
}

impl BookDemo for Square3D {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-square-3d", "Square3D", 16, "Rotating closed square outline at z=100")
            .mouse("move the mouse away from the centre to spin the square");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let vp = vanishing_point(stage);
        let mut points = models::square();
        points.iter_mut().for_each(|p| p.set_vanishing_point(vp.x, vp.y));
        Ok(Square3D { points })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        spin_points(stage, &mut self.points);
        draw_outline(stage, &self.points, true, None)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

crate::params! {
    /// SpinningE's and FilledE's constant.
    pub struct LetterEParams {
        /// `setCenter(0, 0, center_z)` on every point; 0 is the listing before the book's fix,
        /// whose corners swing behind the eye and invert.
        pub center_z: f64 = 200.0 => live("Centre z (0: before the fix)", 0.0, 500.0, 10.0);
    }
}

/// SpinningE: the 12-corner outline of a letter E at z = 100, spun by the mouse and drawn as
/// a closed black hairline. Its corners reach ≈ 308 from the origin, so spun bare they pass
/// the eye (z < −250) and invert; the book's fix, `setCenter(0, 0, 200)` on every point,
/// pushes the whole rotating system out (`center_z`; 0 shows the problem).
#[derive(Debug)]
pub struct SpinningE {
    /// The twelve corners.
    pub points: Vec<Point3D>,
    /// The constant.
    pub p: LetterEParams,
}

/// The letter E on the stage, for SpinningE and FilledE.
fn letter_e<S>(stage: &Stage<S>) -> Vec<Point3D> {
    let vp = vanishing_point(stage);
    let mut points = models::letter_e();
    points.iter_mut().for_each(|p| p.set_vanishing_point(vp.x, vp.y));
    points
}

/// One frame of the letter E: centre, spin, and the closed outline, filled when `fill`.
fn draw_e<S>(
    stage: &mut Stage<S>,
    points: &mut [Point3D],
    p: &LetterEParams,
    fill: Option<u32>,
) -> ListenerResult {
    points.iter_mut().for_each(|q| q.set_center(0.0, 0.0, p.center_z));
    spin_points(stage, points);
    draw_outline(stage, points, true, fill)
}

impl BookDemo for SpinningE {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-spinning-e",
        "SpinningE",
        16,
        "Rotating letter E outline; fixed with setCenter(0,0,200)",
    )
    .mouse("move the mouse away from the centre to spin the E");
    type Params = LetterEParams;

    fn new(stage: &mut Stage<Self>, p: LetterEParams) -> DemoResult<Self> {
        Ok(SpinningE { points: letter_e(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut LetterEParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        draw_e(stage, &mut self.points, &self.p, None)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// FilledE: SpinningE (with its `setCenter(0, 0, 200)` fix) drawn with `lineStyle(0)` and
/// `beginFill(0xffcccc)` … `endFill()`: a pink E with a black hairline outline.
#[derive(Debug)]
pub struct FilledE {
    /// The twelve corners.
    pub points: Vec<Point3D>,
    /// The constant.
    pub p: LetterEParams,
}

impl BookDemo for FilledE {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-filled-e",
        "FilledE",
        16,
        "SpinningE filled 0xffcccc, with its outline",
    )
    .mouse("move the mouse away from the centre to spin the E");
    type Params = LetterEParams;

    fn new(stage: &mut Stage<Self>, p: LetterEParams) -> DemoResult<Self> {
        Ok(FilledE { points: letter_e(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut LetterEParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        draw_e(stage, &mut self.points, &self.p, Some(0xffcccc))
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

crate::params! {
    /// Triangles' constant.
    pub struct TrianglesParams {
        /// Fill alpha of every triangle (the first Triangle class fills opaque).
        pub alpha: f64 = 1.0 => live("Fill alpha", 0.0, 1.0, 0.05);
    }
}

/// Triangles: the flat letter A at z = 100 as 11 points and 11 triangles, pushed out with
/// `setCenter(0, 0, 200)`; each frame it spins by the mouse and every triangle is filled
/// opaque 0xffcccc with no outline, in array order (the first `Triangle` class).
#[derive(Debug)]
pub struct Triangles {
    /// The letter A.
    pub mesh: Mesh,
    /// The constant.
    pub p: TrianglesParams,
}

impl BookDemo for Triangles {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-triangles", "Triangles", 16, "Flat letter A built from 11 triangles")
            .mouse("move the mouse away from the centre to spin the A");
    type Params = TrianglesParams;

    fn new(stage: &mut Stage<Self>, p: TrianglesParams) -> DemoResult<Self> {
        Ok(Triangles { mesh: on_stage(models::letter_a(), stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut TrianglesParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        spin_and_draw(stage, &mut self.mesh, None, CHAPTER_16, self.p.alpha, false)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// Chapter 16's `Triangle`: every triangle drawn, in array order.
pub(crate) const CHAPTER_16: RenderOptions =
    RenderOptions::new().with_cull_back_faces(false).with_depth_sort(false);

crate::params! {
    /// The solids' constants and switches (Cube, Pyramid, ExtrudedA and their versions).
    pub struct SolidParams {
        /// Fill alpha: 0.5, the chapter's "coloured glass" that stands in for culling; 1 shows
        /// why it is needed.
        pub alpha: f64 = 0.5 => live("Fill alpha", 0.0, 1.0, 0.05);
        /// Stroke every triangle with a black hairline (the book's `lineStyle` suggestion).
        pub outline: bool = false => live("Outline triangles", 0.0, 1.0, 1.0);
        /// Skip triangles facing away (chapter 17's backface culling, which the book says
        /// applies to any model).
        pub cull: bool = false => live("Backface culling", 0.0, 1.0, 1.0);
        /// Draw farthest first by minimum z (chapter 17's depth sort).
        pub depth_sort: bool = false => live("Depth sort", 0.0, 1.0, 1.0);
        /// The arrow keys add ±5 to every point's x or y (CubeMovePoints; the cube only).
        pub move_points: bool = false;
    }
}

impl SolidParams {
    /// The `Triangle` version these switches select.
    fn options(&self) -> RenderOptions {
        RenderOptions::new().with_cull_back_faces(self.cull).with_depth_sort(self.depth_sort)
    }
}

/// Cube: corners ±100 (0–3 the front at z = −100), two triangles per face in six colours
/// (front 0x6666cc, top 0x66cc66, back 0xcc6666, bottom 0xcc66cc, right 0x66cccc, left
/// 0xcccc66), pushed out with `setCenter(0, 0, 200)` and spun by the mouse. With no culling
/// yet every triangle is filled in array order at alpha 0.5, so the cube looks like coloured
/// glass.
#[derive(Debug)]
pub struct Cube {
    /// The cube.
    pub mesh: Mesh,
    /// The last arrow key's offset (CubeMovePoints).
    pub offset: Point,
    /// The constants.
    pub p: SolidParams,
}

impl BookDemo for Cube {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-cube", "Cube", 16, "Semi-transparent six-colour cube of 12 triangles")
            .mouse("move the mouse away from the centre to spin the cube");
    type Params = SolidParams;

    fn new(stage: &mut Stage<Self>, p: SolidParams) -> DemoResult<Self> {
        Ok(Cube { mesh: on_stage(models::cube(), stage), offset: Point::ZERO, p })
    }

    fn params_mut(&mut self) -> Option<&mut SolidParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        spin_and_draw(stage, &mut self.mesh, None, p.options(), p.alpha, p.outline)
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if !self.p.move_points || event.kind() != EventType::KeyDown {
            return Ok(());
        }
        match event.key_data().map(|k| k.key_code) {
            Some(Keyboard::LEFT) => self.offset.x = -5.0,
            Some(Keyboard::RIGHT) => self.offset.x = 5.0,
            Some(Keyboard::UP) => self.offset.y = -5.0,
            Some(Keyboard::DOWN) => self.offset.y = 5.0,
            _ => {}
        }
        for q in &mut self.mesh.points {
            q.x += self.offset.x;
            q.y += self.offset.y;
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// CubeMovePoints (the book's first keyboard version of Cube): every KEY_DOWN adds an offset
/// straight to every point's x and y, so the cube orbits the world origin as it spins.
/// LEFT/RIGHT set `offsetX` to ∓5 and UP/DOWN `offsetY` to ∓5; they are assigned, not
/// accumulated, and the other axis keeps its last value, so after LEFT then UP each UP moves
/// the cube (−5, −5). Any other key repeats the last move, as in the listing.
pub struct CubeMovePoints;

impl Variant for CubeMovePoints {
    type Base = Cube;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-cube-move-points",
        "CubeMovePoints",
        16,
        "Arrow keys offset the points: the cube orbits the world origin",
    )
    .input(InputKind::Both, "mouse spins the cube, arrow keys move its points");
    const PARAMS: SolidParams = SolidParams { move_points: true, ..SolidParams::BOOK };
}

/// CubeMoveCenter (the book's second keyboard version of Cube): the six-colour cube of
/// half-transparent triangles (Triangle v2, no culling) spins with the mouse,
/// `angleX = (mouseY − vpY)·0.001`, `angleY = (mouseX − vpX)·0.001` per frame; the arrow
/// keys move its centre 5 px per press (`setCenter(offsetX, offsetY, 200)`), so it
/// translates while spinning about its own centre.
///
/// Flash's mouse sits at (0, 0) until it first moves, which would spin the cube at once; the
/// registry starts every demo's mouse at the stage centre, the vanishing point: no spin.
#[derive(Debug)]
pub struct CubeMoveCenter {
    /// The cube.
    pub cube: Mesh,
    /// The centre's offset from the vanishing point.
    pub offset: Point,
}

impl BookDemo for CubeMoveCenter {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-cube-move-center",
        "CubeMoveCenter",
        16,
        "Arrow keys move setCenter: the cube translates and spins in place",
    )
    .input(InputKind::Both, "mouse spins the cube, arrow keys move it");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(CubeMoveCenter { cube: on_stage(models::cube(), stage), offset: Point::ZERO })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        spin_and_draw(stage, &mut self.cube, None, CHAPTER_16, 0.5, false)
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data().filter(|_| event.kind() == EventType::KeyDown) else {
            return Ok(());
        };
        match key.key_code {
            Keyboard::LEFT => self.offset.x -= 5.0,
            Keyboard::RIGHT => self.offset.x += 5.0,
            Keyboard::UP => self.offset.y -= 5.0,
            Keyboard::DOWN => self.offset.y += 5.0,
            _ => return Ok(()),
        }
        self.cube.set_center(self.offset.x, self.offset.y, MODEL_CENTER_Z);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// Pyramid: the apex (0, −200, 0) over a 400 × 400 base at y = 200, four sides (0x6666cc,
/// 0x66cc66, 0xcc6666, 0x66cccc) and a two-triangle base (0xcc66cc), pushed out with
/// `setCenter(0, 0, 200)`, spun by the mouse and filled in array order at alpha 0.5, as the
/// Cube.
#[derive(Debug)]
pub struct Pyramid {
    /// The pyramid.
    pub mesh: Mesh,
    /// The constants.
    pub p: SolidParams,
}

impl BookDemo for Pyramid {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-pyramid", "Pyramid", 16, "Pyramid of 5 points and 6 triangles")
            .mouse("move the mouse away from the centre to spin the pyramid");
    type Params = SolidParams;

    fn new(stage: &mut Stage<Self>, p: SolidParams) -> DemoResult<Self> {
        Ok(Pyramid { mesh: on_stage(models::pyramid(), stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut SolidParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        spin_and_draw(stage, &mut self.mesh, None, p.options(), p.alpha, p.outline)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

/// ExtrudedA: the letter A extruded to z = ±50, 22 points and 44 triangles (front 0–10
/// 0x6666cc, back 11–21 0xcc6666, sides 22–43 0xcccc66), pushed out with
/// `setCenter(0, 0, 200)`, spun by the mouse and filled in array order at alpha 0.5.
/// Chapter 17's versions switch on culling and the depth sort and fill opaque.
#[derive(Debug)]
pub struct ExtrudedA {
    /// The model.
    pub mesh: Mesh,
    /// The constants.
    pub p: SolidParams,
}

impl BookDemo for ExtrudedA {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-extruded-a",
        "ExtrudedA",
        16,
        "Letter A extruded to 3D: 22 points, 44 triangles",
    )
    .mouse("move the mouse away from the centre to spin the A");
    type Params = SolidParams;

    fn new(stage: &mut Stage<Self>, p: SolidParams) -> DemoResult<Self> {
        Ok(ExtrudedA { mesh: on_stage(models::extruded_a(ExtrudedAPalette::Faces), stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut SolidParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        spin_and_draw(stage, &mut self.mesh, None, p.options(), p.alpha, p.outline)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}

crate::params! {
    /// Cylinder's constants.
    pub struct CylinderParams {
        /// `numFaces`: quads around the tube, two triangles each.
        pub faces: usize = 20 => restart("Faces", 3.0, 60.0, 1.0);
        /// Fill alpha (the chapter's 0.5 "coloured glass").
        pub alpha: f64 = 0.5 => live("Fill alpha", 0.0, 1.0, 0.05);
        /// Stroke every triangle with a black hairline, as the book suggests for the form.
        pub outline: bool = false => live("Outline triangles", 0.0, 1.0, 1.0);
    }
}

/// Cylinder: an open tube generated from `numFaces` = 20: point pairs (cos, sin)·200 at
/// z = −100 and 100 for angles 2π·i/20, two triangles per face (`i, i+3, i+1` and
/// `i, i+2, i+3`, the last face closing onto points 0 and 1), all 0x6666cc, pushed out with
/// `setCenter(0, 0, 200)`, spun by the mouse and filled at alpha 0.5 in array order. The
/// listing winds its triangles clockwise as seen from inside the tube; with no culling in
/// this chapter that does not show, so the port keeps it.
#[derive(Debug)]
pub struct Cylinder {
    /// The tube.
    pub mesh: Mesh,
    /// The constants.
    pub p: CylinderParams,
}

impl BookDemo for Cylinder {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch16-cylinder", "Cylinder", 16, "Generated open tube with 20 faces")
            .mouse("move the mouse away from the centre to spin the tube");
    type Params = CylinderParams;

    fn new(stage: &mut Stage<Self>, p: CylinderParams) -> DemoResult<Self> {
        let mesh = models::cylinder(p.faces, CylinderWinding::Printed)?;
        Ok(Cylinder { mesh: on_stage(mesh, stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut CylinderParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        spin_and_draw(stage, &mut self.mesh, None, CHAPTER_16, p.alpha, p.outline)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}
