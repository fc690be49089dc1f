//! Chapter 15, 3D basics.

use crate::helpers::{Ball3D, tree, z_sort};
use crate::registry::{BookDemo, DemoInfo, DemoResult, InputKind, Overlay, Variant};
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::{ColorTransform, Point};
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::{
    BOOK_FOCAL_LENGTH, Body3D, Box3, Perspective, Vec3, collision_pairs, perspective_scale,
    rotate_x, rotate_y, wrap_depth,
};
use kinetica_core::{DisplayError, ObjectId, Stage};

/// The vanishing point of every demo: the stage centre.
fn vanishing_point<S>(stage: &Stage<S>) -> Point {
    Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0)
}

/// A ball as the core's moving sphere.
fn body(ball: &Ball3D) -> Body3D {
    Body3D { position: ball.pos, velocity: ball.vel, radius: ball.radius, mass: ball.mass }
}

/// Runs one of the core's `Body3D` motions on a ball's position and velocity.
fn with_body<R>(ball: &mut Ball3D, motion: impl FnOnce(&mut Body3D) -> R) -> R {
    let mut b = body(ball);
    let result = motion(&mut b);
    (ball.pos, ball.vel) = (b.position, b.velocity);
    result
}

/// The book's `sortZ`: restacks the balls (the stage's only children) farthest first.
fn sort_z<S>(stage: &mut Stage<S>, balls: &[Ball3D]) -> Result<(), DisplayError> {
    let ids: Vec<ObjectId> = balls.iter().map(|b| b.id).collect();
    let depths: Vec<f64> = balls.iter().map(|b| b.pos.z).collect();
    let root = stage.root();
    z_sort(stage, root, &ids, &depths)
}

/// Each visible ball's velocity on screen: its x/y velocity times its perspective scale.
fn ball_overlays<S>(stage: &Stage<S>, balls: &[Ball3D]) -> Vec<Overlay> {
    let on_screen = |b: &Ball3D| {
        let o = stage.get(b.id).ok().filter(|o| o.visible())?;
        let velocity = Point::new(b.vel.x, b.vel.y) * o.scale_x();
        Some(Overlay::Velocity { at: o.position(), velocity })
    };
    balls.iter().filter_map(on_screen).collect()
}

/// A marker where a 3D point projects, if it is in front of the eye.
fn marker(view: &Perspective, p: Vec3) -> Option<Overlay> {
    view.project(p).map(|q| Overlay::Marker { at: q.screen })
}

/// A random target as Easing3D and Spring3D pick one: x, y in [−250, 250), z in [0, 500).
fn random_target<S>(stage: &mut Stage<S>) -> Vec3 {
    let x = stage.random() * 500.0 - 250.0;
    let y = stage.random() * 500.0 - 250.0;
    Vec3::new(x, y, stage.random() * 500.0)
}

crate::params! {
    /// Perspective1's and Perspective2's constants.
    pub struct PerspectiveParams {
        /// Focal length: how far the eye sits in front of the picture plane.
        pub fl: f64 = 250.0 => live("Focal length", 50.0, 1000.0, 10.0);
        /// z change per UP/DOWN key press (each auto-repeat counts).
        pub step: f64 = 5.0 => live("z per key press", 1.0, 50.0, 1.0);
        /// Hide the ball once it reaches the eye (Perspective2).
        pub guard: bool = false;
    }
}

/// Perspective1: the red ball (r = 40) follows the mouse in x and y, measured from the
/// vanishing point at the stage centre (`xpos = mouseX − vpX`); UP pushes it 5 px farther
/// in z per key press (auto-repeat counts), DOWN pulls it 5 px nearer. Every frame
/// `scale = fl / (fl + zpos)` (fl = 250) sets the ball's size and its screen position
/// `vp + (xpos, ypos)·scale`. There is no guard: past `zpos = −fl` the scale turns negative
/// and the ball comes back mirrored, "what you would see if your eyes could look behind
/// you". At exactly `−fl` the scale is infinite; Flash accepts that, the port keeps the
/// last finite size and position for that frame.
#[derive(Debug)]
pub struct Perspective1 {
    /// The ball and its 3D position.
    pub ball: Ball3D,
    /// The constants.
    pub p: PerspectiveParams,
}

impl BookDemo for Perspective1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-perspective1",
        "Perspective1",
        15,
        "Mouse moves the ball in x/y, keys move it in z; no guard",
    )
    .input(InputKind::Both, "move the mouse; UP/DOWN push the ball away or bring it closer");
    type Params = PerspectiveParams;

    fn new(stage: &mut Stage<Self>, p: PerspectiveParams) -> DemoResult<Self> {
        Ok(Perspective1 { ball: Ball3D::new(stage, 40.0, 0xFF0000, false)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut PerspectiveParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (vp, mouse, ball) = (vanishing_point(stage), stage.mouse_position(), &mut self.ball);
        (ball.pos.x, ball.pos.y) = (mouse.x - vp.x, mouse.y - vp.y);
        if self.p.guard {
            ball.project(stage, self.p.fl, vp)?;
            return Ok(());
        }
        let scale = perspective_scale(self.p.fl, ball.pos.z);
        let o = stage.get_mut(ball.id)?;
        o.set_scale_x(scale);
        o.set_scale_y(scale);
        o.set_position(vp.x + ball.pos.x * scale, vp.y + ball.pos.y * scale);
        Ok(())
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        match event.key_data().filter(|_| event.kind() == EventType::KeyDown) {
            Some(k) if k.key_code == Keyboard::UP => self.ball.pos.z += self.p.step,
            Some(k) if k.key_code == Keyboard::DOWN => self.ball.pos.z -= self.p.step,
            _ => {}
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: vanishing_point(stage) }]
    }
}

/// Perspective2: Perspective1 with the guard `if (zpos > −fl)`: the ball is hidden once it
/// reaches the eye and shown again when it comes back in front.
pub struct Perspective2;

impl Variant for Perspective2 {
    type Base = Perspective1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-perspective2",
        "Perspective2",
        15,
        "Perspective1 plus hiding the ball once it passes the viewer",
    )
    .input(InputKind::Both, "move the mouse; UP/DOWN push the ball away or bring it closer");
    const PARAMS: PerspectiveParams = PerspectiveParams { guard: true, ..PerspectiveParams::BOOK };
}

crate::params! {
    /// Velocity3D's constants.
    pub struct Velocity3DParams {
        /// Velocity kept per frame.
        pub friction: f64 = 0.98 => live("Friction", 0.8, 1.0, 0.01);
        /// Velocity change per key press.
        pub thrust: f64 = 1.0 => live("Thrust per key press", 0.1, 5.0, 0.1);
    }
}

/// Velocity3D, "Asteroids in 3D": the red ball (r = 40) starts at rest at the origin; each
/// key press (auto-repeat counts) adds 1 to a velocity: UP `vy −= 1`, DOWN `vy += 1`, LEFT
/// `vx −= 1`, RIGHT `vx += 1`, SHIFT `vz += 1` (away), CONTROL `vz −= 1` (nearer). Every
/// frame `pos += v; v *= friction` (0.98), then the guarded perspective (fl = 250, hidden at
/// or behind the eye).
#[derive(Debug)]
pub struct Velocity3D {
    /// The ball, its position and velocity.
    pub ball: Ball3D,
    /// The constants.
    pub p: Velocity3DParams,
}

impl BookDemo for Velocity3D {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-velocity-3d",
        "Velocity3D",
        15,
        "\"Asteroids in 3D\": keys thrust on x, y and z",
    )
    .keys("arrow keys thrust in x/y, SHIFT away, CONTROL nearer");
    type Params = Velocity3DParams;

    fn new(stage: &mut Stage<Self>, p: Velocity3DParams) -> DemoResult<Self> {
        Ok(Velocity3D { ball: Ball3D::new(stage, 40.0, 0xFF0000, false)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut Velocity3DParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        with_body(&mut self.ball, |b| b.step_with_friction(self.p.friction));
        self.ball.project(stage, BOOK_FOCAL_LENGTH, vanishing_point(stage))?;
        Ok(())
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data().filter(|_| event.kind() == EventType::KeyDown) else {
            return Ok(());
        };
        let (v, t) = (&mut self.ball.vel, self.p.thrust);
        match key.key_code {
            Keyboard::UP => v.y -= t,
            Keyboard::DOWN => v.y += t,
            Keyboard::LEFT => v.x -= t,
            Keyboard::RIGHT => v.x += t,
            Keyboard::SHIFT => v.z += t,
            Keyboard::CONTROL => v.z -= t,
            _ => {}
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        ball_overlays(stage, std::slice::from_ref(&self.ball))
    }
}

crate::params! {
    /// The bouncing demos' constants (Bounce3D, MultiBounce3D, Zsort, Collision3D).
    pub struct Bounce3DParams {
        /// Number of balls; a new count rebuilds the demo.
        pub count: usize = 1 => restart("Balls", 1.0, 100.0, 1.0);
        /// The invisible box's walls at ±`half` on every axis.
        pub half: f64 = 100.0 => live("Box half-size", 20.0, 300.0, 5.0);
        /// Focal length.
        pub fl: f64 = 250.0 => live("Focal length", 50.0, 1000.0, 10.0);
        /// Start positions uniform in [−spread, spread) on each axis (0: all at the origin).
        pub spread: f64 = 0.0;
        /// A black hairline round each ball (MultiBounce3DOutlined, Zsort).
        pub outlined: bool = false;
        /// Restack the balls farthest first after moving them (Zsort, Collision3D).
        pub zsort: bool = false;
        /// Turn touching balls blue (Collision3D).
        pub collide: bool = false;
    }
}

/// Bounce3D: a red ball (r = 15) from the origin with a random velocity in [−5, 5) on each
/// axis bounces inside an invisible box, walls at ±100 on x, y and z (the book's top/bottom,
/// left/right and back/front). Every frame it moves; on each axis, if it pokes through a wall
/// by its radius it is put back against it and its velocity on that axis reversed; then the
/// guarded perspective (fl = 250). MultiBounce3D, its outlined form, Zsort and Collision3D
/// run this code with more balls and their own flags.
#[derive(Debug)]
pub struct Bounce3D {
    /// The balls, in creation order.
    pub balls: Vec<Ball3D>,
    /// The constants.
    pub p: Bounce3DParams,
}

impl BookDemo for Bounce3D {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch15-bounce-3d", "Bounce3D", 15, "Ball bounces inside an invisible 3D box");
    type Params = Bounce3DParams;

    fn new(stage: &mut Stage<Self>, p: Bounce3DParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        let random3 = |stage: &mut Stage<Self>, k: f64| {
            let x = stage.random() * 2.0 * k - k;
            let y = stage.random() * 2.0 * k - k;
            Vec3::new(x, y, stage.random() * 2.0 * k - k)
        };
        for _ in 0..p.count {
            let mut ball = Ball3D::new(stage, 15.0, 0xFF0000, p.outlined)?;
            if p.spread > 0.0 {
                ball.pos = random3(stage, p.spread);
            }
            ball.vel = random3(stage, 5.0);
            balls.push(ball);
        }
        Ok(Bounce3D { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut Bounce3DParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (walls, vp) = (Box3::cube(self.p.half), vanishing_point(stage));
        for ball in &mut self.balls {
            with_body(ball, |b| {
                b.step();
                b.bounce_inside(&walls);
            });
            ball.project(stage, self.p.fl, vp)?;
        }
        if self.p.collide {
            let bodies: Vec<Body3D> = self.balls.iter().map(body).collect();
            let blue = ColorTransform::new(0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 255.0, 0.0);
            for (i, j) in collision_pairs(&bodies) {
                stage.get_mut(self.balls[i].id)?.set_color_transform(blue);
                stage.get_mut(self.balls[j].id)?.set_color_transform(blue);
            }
        }
        if self.p.zsort {
            sort_z(stage, &self.balls)?;
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        // The box's twelve edges, which the balls only hint at, and their velocities.
        let view = Perspective::new(self.p.fl, vanishing_point(stage));
        let h = self.p.half;
        let corner = |i: usize| {
            let s = |bit: usize| if i & bit == 0 { -h } else { h };
            view.project(Vec3::new(s(1), s(2), s(4))).map(|q| q.screen)
        };
        let edges = (0..8).flat_map(|i| [1, 2, 4].map(|bit| (i, i | bit)));
        let mut out: Vec<Overlay> = edges
            .filter(|(i, j)| i != j)
            .filter_map(|(i, j)| Some(Overlay::Segment { from: corner(i)?, to: corner(j)? }))
            .collect();
        out.extend(ball_overlays(stage, &self.balls));
        out
    }
}

/// MultiBounce3D: Bounce3D with 50 balls (`Ball3D(15)`), all from the origin with their own
/// random velocities in [−5, 5)³, filling the ±100 box so its shape shows. There is no
/// z-sort: balls overlap in creation order, which the flat red fill hides.
pub struct MultiBounce3D;

impl Variant for MultiBounce3D {
    type Base = Bounce3D;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-multi-bounce-3d",
        "MultiBounce3D",
        15,
        "50 balls bounce in 3D, with no z-sort",
    );
    const PARAMS: Bounce3DParams = Bounce3DParams { count: 50, ..Bounce3DParams::BOOK };
}

/// MultiBounce3DOutlined: MultiBounce3D with the book's changed `Ball3D.init`, a black
/// hairline (`lineStyle(0)`) round each ball, which shows small far balls drawn over big
/// near ones: without a z-sort the display order is the creation order.
pub struct MultiBounce3DOutlined;

impl Variant for MultiBounce3DOutlined {
    type Base = Bounce3D;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-multi-bounce-3d-outlined",
        "MultiBounce3DOutlined",
        15,
        "Outlined balls show far balls drawn over near ones",
    );
    const PARAMS: Bounce3DParams =
        Bounce3DParams { count: 50, outlined: true, ..Bounce3DParams::BOOK };
}

/// Zsort: MultiBounce3D plus `sortZ()` at the end of every frame: the balls sorted by zpos,
/// largest first (`Array.DESCENDING | Array.NUMERIC`, which the book misprints as
/// `DECENDING`/`DESENDING`), and each put at its index in that order, so the nearest is on
/// top. "The rest of the code remains the same as the last example", the outlined run, so
/// the balls keep their hairlines and the corrected overlaps show.
pub struct Zsort;

impl Variant for Zsort {
    type Base = Bounce3D;
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch15-zsort", "Zsort", 15, "MultiBounce3D with a depth sort every frame");
    const PARAMS: Bounce3DParams =
        Bounce3DParams { count: 50, outlined: true, zsort: true, ..Bounce3DParams::BOOK };
}

crate::params! {
    /// Fireworks' constants.
    pub struct FireworksParams {
        /// Number of particles; a new count rebuilds the demo.
        pub count: usize = 100 => restart("Particles", 1.0, 300.0, 1.0);
        /// Added to vy every frame.
        pub gravity: f64 = 0.2 => live("Gravity", 0.0, 1.0, 0.05);
        /// The y a particle bounces on.
        pub floor: f64 = 200.0 => live("Floor", 0.0, 400.0, 10.0);
        /// vy factor on a floor hit.
        pub bounce: f64 = -0.6 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// Fireworks: 100 particles (`Ball3D(3)`, each a random colour: `Math.random() *
/// 0xffffffff` as a uint, of which the fill uses the low 24 bits) burst from (0, −100, 0)
/// with vx, vz in [−3, 3) and vy in [−6, 0) over a black stage. Every frame each one gets
/// `vy += gravity` (0.2), moves, and below the floor (y = 200) is put on it with
/// `vy *= bounce` (−0.6); then the guarded perspective (fl = 250) and a z-sort. No walls:
/// they spread forever.
#[derive(Debug)]
pub struct Fireworks {
    /// The particles.
    pub balls: Vec<Ball3D>,
    /// The constants.
    pub p: FireworksParams,
}

impl BookDemo for Fireworks {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-fireworks",
        "Fireworks",
        15,
        "100 coloured particles burst, fall and bounce; black background",
    )
    .background(0x000000);
    type Params = FireworksParams;

    fn new(stage: &mut Stage<Self>, p: FireworksParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let color = (stage.random() * f64::from(u32::MAX)) as u32 & 0xFFFFFF;
            let mut ball = Ball3D::new(stage, 3.0, color, false)?;
            ball.pos.y = -100.0;
            let vx = stage.random() * 6.0 - 3.0;
            let vy = stage.random() * 6.0 - 6.0;
            ball.vel = Vec3::new(vx, vy, stage.random() * 6.0 - 3.0);
            balls.push(ball);
        }
        Ok(Fireworks { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut FireworksParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (p, vp) = (self.p, vanishing_point(stage));
        for ball in &mut self.balls {
            with_body(ball, |b| b.fall(p.gravity, p.floor, p.bounce));
            ball.project(stage, BOOK_FOCAL_LENGTH, vp)?;
        }
        Ok(sort_z(stage, &self.balls)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        ball_overlays(stage, &self.balls)
    }
}

const FLOOR: f64 = 50.0;
const DEPTH: f64 = 10000.0;

crate::params! {
    /// Trees' and Trees2's constants.
    pub struct TreesParams {
        /// Velocity kept per frame.
        pub friction: f64 = 0.98 => live("Friction", 0.8, 1.0, 0.01);
        /// Taken off vy every frame, so the trees "fall up" to the viewer (Trees2).
        pub gravity: f64 = 0.3;
        /// Trees' keys: each UP/DOWN press (auto-repeat counts) changes vz by ∓1; no other
        /// keys, and nothing while a key is merely held.
        pub impulse: bool = false;
    }
}

/// Trees: the first drive through the forest, 100 white hairline trees (the book's `Tree`)
/// on the ground at y = 50 over a black stage, x ∈ [−1000, 1000), z ∈ [0, 10000). Each UP
/// press (auto-repeat counts) adds −1 to the shared vz, each DOWN press +1. Every frame each
/// tree moves by vz, wraps in z (`< −fl` → `+10000`, `> 10000 − fl` → `−10000`) and is
/// projected with `alpha = scale`, the atmospheric fade of a "dark, spooky night"; then
/// `vz *= friction` (0.98) and a z-sort. It is Trees2's code with key impulses instead of
/// held-key acceleration and no gravity, so x and y never change.
pub struct Trees;

impl Variant for Trees {
    type Base = Trees2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-trees",
        "Trees",
        15,
        "Drive through 100 wrapping trees; black background",
    )
    .keys("press or hold UP to drive forward, DOWN to slow down and reverse")
    .background(0x000000);
    const PARAMS: TreesParams = TreesParams { gravity: 0.0, impulse: true, ..TreesParams::BOOK };
}

/// Trees2: 100 trees on a ground plane (y = 50) over a black stage, x ∈ [−1000, 1000),
/// z ∈ [0, 10000). You fly through them: UP/DOWN accelerate in z, LEFT/RIGHT sideways, SPACE
/// lifts you against `gravity` 0.3; all trees share one velocity, damped by `friction` 0.98
/// after moving. Each frame: accelerate, then per tree move, clamp to the floor, wrap z
/// (`< −fl` → `+10000`, `> 10000 − fl` → `−10000`) and project (`alpha = scale`); then
/// friction and a z-sort. vy is not reset on landing, as in the book, so it settles at the
/// terminal −14.7 while you stand. Trees runs this code with key impulses and no gravity.
#[derive(Debug)]
pub struct Trees2 {
    /// The trees' 3D positions.
    pub trees: Vec<Vec3>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The shared velocity.
    pub vel: Vec3,
    /// The acceleration the held keys give.
    pub acc: Vec3,
    /// The constants.
    pub p: TreesParams,
}

impl BookDemo for Trees2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-trees2",
        "Trees2",
        15,
        "Trees plus sideways motion and flying up, then falling; black background",
    )
    .keys("UP/DOWN fly forward/back, LEFT/RIGHT sideways, SPACE up")
    .background(0x000000);
    type Params = TreesParams;

    fn new(stage: &mut Stage<Self>, p: TreesParams) -> DemoResult<Self> {
        let (mut trees, mut ids) = (Vec::new(), Vec::new());
        for _ in 0..100 {
            ids.push(tree(stage)?);
            let x = stage.random() * 2000.0 - 1000.0;
            trees.push(Vec3::new(x, FLOOR, stage.random() * DEPTH));
        }
        Ok(Trees2 { trees, ids, vel: Vec3::default(), acc: Vec3::default(), p })
    }

    fn params_mut(&mut self) -> Option<&mut TreesParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.vel += self.acc;
        self.vel.y -= self.p.gravity;
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        for (tree, &id) in self.trees.iter_mut().zip(&self.ids) {
            *tree += self.vel;
            tree.y = tree.y.max(FLOOR);
            tree.z = wrap_depth(tree.z, BOOK_FOCAL_LENGTH, DEPTH);
            let scale = perspective_scale(BOOK_FOCAL_LENGTH, tree.z);
            let o = stage.get_mut(id)?;
            o.set_position(vp.x + tree.x * scale, vp.y + tree.y * scale);
            o.set_scale_x(scale);
            o.set_scale_y(scale);
            o.set_alpha(scale);
        }
        self.vel = self.vel * self.p.friction;
        let depths: Vec<f64> = self.trees.iter().map(|t| t.z).collect();
        let root = stage.root();
        Ok(z_sort(stage, root, &self.ids, &depths)?)
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data() else { return Ok(()) };
        let down = event.kind() == EventType::KeyDown;
        if self.p.impulse {
            match key.key_code {
                Keyboard::UP if down => self.vel.z -= 1.0,
                Keyboard::DOWN if down => self.vel.z += 1.0,
                _ => {}
            }
            return Ok(());
        }
        let set = |v: f64| if down { v } else { 0.0 };
        match key.key_code {
            Keyboard::UP => self.acc.z = set(-1.0),
            Keyboard::DOWN => self.acc.z = set(1.0),
            Keyboard::LEFT => self.acc.x = set(1.0),
            Keyboard::RIGHT => self.acc.x = set(-1.0),
            Keyboard::SPACE => self.acc.y = set(1.0),
            _ => {}
        }
        Ok(())
    }
}

crate::params! {
    /// Easing3D's constant.
    pub struct Easing3DParams {
        /// Fraction of the way to the target moved per frame.
        pub easing: f64 = 0.1 => live("Easing", 0.01, 1.0, 0.01);
    }
}

/// Easing3D: the red ball (`Ball3D()`, r = 40) eases from the origin toward a random target,
/// x and y in [−250, 250), z in [0, 500): every frame it moves `easing` (0.1) of the way
/// on each axis, and when the distance measured *before* that move is under 1 it picks a new
/// target; then the guarded perspective (fl = 250).
#[derive(Debug)]
pub struct Easing3D {
    /// The ball.
    pub ball: Ball3D,
    /// Where it is heading.
    pub target: Vec3,
    /// The constants.
    pub p: Easing3DParams,
}

impl BookDemo for Easing3D {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-easing-3d",
        "Easing3D",
        15,
        "Ball eases to random 3D targets, one after another",
    );
    type Params = Easing3DParams;

    fn new(stage: &mut Stage<Self>, p: Easing3DParams) -> DemoResult<Self> {
        let ball = Ball3D::new(stage, 40.0, 0xFF0000, false)?;
        Ok(Easing3D { ball, target: random_target(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut Easing3DParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        if with_body(&mut self.ball, |b| b.ease_toward(self.target, self.p.easing)) < 1.0 {
            self.target = random_target(stage);
        }
        self.ball.project(stage, BOOK_FOCAL_LENGTH, vanishing_point(stage))?;
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let view = Perspective::new(BOOK_FOCAL_LENGTH, vanishing_point(stage));
        marker(&view, self.target).into_iter().collect()
    }
}

crate::params! {
    /// Spring3D's constants.
    pub struct Spring3DParams {
        /// Velocity change per pixel of distance to the target.
        pub spring: f64 = 0.1 => live("Spring", 0.01, 0.5, 0.01);
        /// Velocity kept per frame.
        pub friction: f64 = 0.94 => live("Friction", 0.5, 1.0, 0.01);
    }
}

/// Spring3D: the red ball (`Ball3D()`, r = 40) springs from the origin toward a random
/// target (x, y in [−250, 250), z in [0, 500)): every frame `v += (target − pos)·spring`
/// (0.1), `pos += v`, `v *= friction` (0.94), then the guarded perspective (fl = 250). A
/// click anywhere on the stage picks a new target.
#[derive(Debug)]
pub struct Spring3D {
    /// The ball and its velocity.
    pub ball: Ball3D,
    /// Where the spring pulls it.
    pub target: Vec3,
    /// The constants.
    pub p: Spring3DParams,
}

impl BookDemo for Spring3D {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-spring-3d",
        "Spring3D",
        15,
        "Ball springs to a random target; a click picks a new one",
    )
    .mouse("click anywhere for a new target");
    type Params = Spring3DParams;

    fn new(stage: &mut Stage<Self>, p: Spring3DParams) -> DemoResult<Self> {
        let ball = Ball3D::new(stage, 40.0, 0xFF0000, false)?;
        Ok(Spring3D { ball, target: random_target(stage), p })
    }

    fn params_mut(&mut self) -> Option<&mut Spring3DParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (target, p) = (self.target, self.p);
        with_body(&mut self.ball, |b| b.spring_toward(target, p.spring, p.friction));
        self.ball.project(stage, BOOK_FOCAL_LENGTH, vanishing_point(stage))?;
        Ok(())
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::Click {
            self.target = random_target(stage);
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let view = Perspective::new(BOOK_FOCAL_LENGTH, vanishing_point(stage));
        let mut out = ball_overlays(stage, std::slice::from_ref(&self.ball));
        let ball = view.project(self.ball.pos).map(|q| q.screen);
        if let (Some(from), Some(to)) = (ball, view.project(self.target).map(|q| q.screen)) {
            out.push(Overlay::Segment { from, to });
        }
        out.extend(marker(&view, self.target));
        out
    }
}

crate::params! {
    /// RotateY's, RotateX's and RotateXY's constants.
    pub struct RotateParams {
        /// Number of balls; a new count rebuilds the demo.
        pub count: usize = 50 => restart("Balls", 1.0, 200.0, 1.0);
        /// Radians per frame per pixel of mouse offset from the centre.
        pub spin: f64 = 0.001 => live("Spin per pixel", 0.0, 0.005, 0.0001);
        /// Spin about x by the mouse's y offset (RotateX, RotateXY).
        pub about_x: bool = false;
        /// Spin about y by the mouse's x offset (RotateY, RotateXY).
        pub about_y: bool = true;
    }
}

/// RotateY: 50 red balls (r = 15) at random in the cube [−100, 100)³ spin about the y axis
/// through the vanishing point: every frame each is turned by `angleY = (mouseX − vpX)·0.001`
/// radians (`x' = x·cos − z·sin`, `z' = z·cos + x·sin`, from its last position: the turns
/// add up), projected with the guard (fl = 250), and then the balls are z-sorted. The
/// mouse starts on the centre, so the cloud starts at rest; move right to spin the front
/// right. RotateX and RotateXY run this code about x, and about x then y.
#[derive(Debug)]
pub struct RotateY {
    /// The balls, in creation order.
    pub balls: Vec<Ball3D>,
    /// The constants.
    pub p: RotateParams,
}

impl BookDemo for RotateY {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-rotate-y",
        "RotateY",
        15,
        "50 balls spin about y; mouse x sets the speed",
    )
    .mouse("move the mouse left or right of centre to spin the balls");
    type Params = RotateParams;

    fn new(stage: &mut Stage<Self>, p: RotateParams) -> DemoResult<Self> {
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let mut ball = Ball3D::new(stage, 15.0, 0xFF0000, false)?;
            let x = stage.random() * 200.0 - 100.0;
            let y = stage.random() * 200.0 - 100.0;
            ball.pos = Vec3::new(x, y, stage.random() * 200.0 - 100.0);
            balls.push(ball);
        }
        Ok(RotateY { balls, p })
    }

    fn params_mut(&mut self) -> Option<&mut RotateParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (vp, mouse) = (vanishing_point(stage), stage.mouse_position());
        let (angle_x, angle_y) = ((mouse.y - vp.y) * self.p.spin, (mouse.x - vp.x) * self.p.spin);
        for ball in &mut self.balls {
            if self.p.about_x {
                ball.pos = rotate_x(ball.pos, angle_x);
            }
            if self.p.about_y {
                ball.pos = rotate_y(ball.pos, angle_y);
            }
            ball.project(stage, BOOK_FOCAL_LENGTH, vp)?;
        }
        Ok(sort_z(stage, &self.balls)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        // The mouse's offset from the centre is the spin.
        vec![Overlay::Segment { from: vanishing_point(stage), to: stage.mouse_position() }]
    }
}

/// RotateX: RotateY's cloud spinning about the x axis instead, by
/// `angleX = (mouseY − vpY)·0.001` radians per frame (`y' = y·cos − z·sin`,
/// `z' = z·cos + y·sin`).
pub struct RotateX;

impl Variant for RotateX {
    type Base = RotateY;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-rotate-x",
        "RotateX",
        15,
        "The same cloud spinning about x; mouse y sets the speed",
    )
    .mouse("move the mouse above or below centre to spin the balls");
    const PARAMS: RotateParams =
        RotateParams { about_x: true, about_y: false, ..RotateParams::BOOK };
}

/// RotateXY: both rotations every frame, first about x by the mouse's y offset, then about
/// y by its x offset (each ·0.001 radians), then the perspective and the z-sort.
pub struct RotateXY;

impl Variant for RotateXY {
    type Base = RotateY;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-rotate-xy",
        "RotateXY",
        15,
        "Rotation about both x and y, set by the mouse position",
    )
    .mouse("move the mouse away from the centre to spin the balls");
    const PARAMS: RotateParams = RotateParams { about_x: true, ..RotateParams::BOOK };
}

/// Collision3D: Bounce3D's code with 20 red balls (r = 15) in a larger box, walls at ±200,
/// starting at random in [−200, 200)³ with velocities in [−5, 5)³. Every frame all move and
/// bounce, then every pair closer than the sum of their radii (strictly) turns blue for
/// good (`ColorTransform(0, 1, 1, 1, 0, 0, 255, 0)`: red becomes 0x0000FF), with no
/// collision response; then a z-sort. Before long all are blue.
pub struct Collision3D;

impl Variant for Collision3D {
    type Base = Bounce3D;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch15-collision-3d",
        "Collision3D",
        15,
        "20 balls in a 3D box turn blue on contact",
    );
    const PARAMS: Bounce3DParams = Bounce3DParams {
        count: 20,
        half: 200.0,
        spread: 200.0,
        zsort: true,
        collide: true,
        ..Bounce3DParams::BOOK
    };
}
