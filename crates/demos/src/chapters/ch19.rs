//! Chapter 19, tips and tricks: Brownian motion, random distributions, timers, time-based
//! animation and same-mass collisions.

use crate::helpers::{Ball, ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::bitmap::{BitmapData, BitmapId};
use kinetica_core::collision::billiard::{Exchange, Response, collide_all};
use kinetica_core::events::EventType;
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::time::FrameClock;
use kinetica_core::sound::SoundId;
use kinetica_core::stage::{ListenerResult, TimerId};
use kinetica_core::{ObjectId, Stage};
use kinetica_render::audio::decode_sound;
use kinetica_render::draw_into;
use std::f64::consts::PI;

crate::params! {
    /// TimeBased's constants.
    pub struct TimeBasedParams {
        /// The frame rate to run at.
        pub fps: f64 = 10.0 => restart("Frame rate", 1.0, 120.0, 1.0);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
        /// Gravity in px/s², applied as `vy += gravity · elapsed / 1000` (TimeBasedGravity).
        pub gravity: f64 = 0.0 => live("Gravity (px/s²)", 0.0, 2000.0, 10.0);
    }
}

/// TimeBased: a red ball (r = 40) from the centre with a velocity of (300, −300) px per
/// **second**, moved each frame by `v · elapsed`, the `getTimer()` time since the last
/// frame, and bouncing off the walls with `bounce` −0.7. The stage runs at 10 fps (the
/// book's `stage.frameRate = 10`); restart it at another `fps` and the ball keeps the same
/// speed.
#[derive(Debug)]
pub struct TimeBased {
    /// The ball; `vel` is in px per second.
    pub ball: Ball,
    /// The `getTimer()` reading of the last frame.
    pub clock: FrameClock,
    /// The constants.
    pub p: TimeBasedParams,
}

impl BookDemo for TimeBased {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-time-based",
        "TimeBased",
        19,
        "Runs at 10 fps (adjustable): bouncing ball with velocity in px/s",
    )
    .real_time()
    .frame_rate(10.0);
    type Params = TimeBasedParams;

    fn new(stage: &mut Stage<Self>, p: TimeBasedParams) -> DemoResult<Self> {
        stage.set_frame_rate(p.fps)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(300.0, -300.0);
        Ok(TimeBased { ball, clock: FrameClock::new(stage.get_timer()), p })
    }

    fn params_mut(&mut self) -> Option<&mut TimeBasedParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let dt = self.clock.elapsed_seconds(stage.get_timer());
        self.ball.vel.y += self.p.gravity * dt;
        let mut pos = self.ball.pos(stage)? + self.ball.vel * dt;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        // Shown per frame, like every other demo's overlay: px/s times the frame time.
        let per_frame = self.ball.vel * (1.0 / stage.frame_rate());
        self.ball
            .pos(stage)
            .map(|at| vec![Overlay::Velocity { at, velocity: per_frame }])
            .unwrap_or_default()
    }
}

crate::params! {
    /// Timer2's constants.
    pub struct Timer2Params {
        /// The stage's frame rate; the book sets 1, then suggests 5 and 10.
        pub fps: f64 = 1.0 => restart("Frame rate", 1.0, 60.0, 1.0);
        /// The timer's delay in ms.
        pub delay: f64 = 20.0 => restart("Timer delay (ms)", 1.0, 1000.0, 1.0);
        /// Call `updateAfterEvent()` in the tick handler (the variant).
        pub update_after_event: bool = false;
    }
}

/// Timer2: at `stage.frameRate = 1` a `Timer(20)` moves a red ball (r = 40, from x = 0,
/// y = H/2) `vx` = 5 px per tick. Flash delivers at most 10 ticks a frame, so the ball
/// jumps about 50 px once a second: the screen is only redrawn at the frame.
#[derive(Debug)]
pub struct Timer2 {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: Timer2Params,
}

impl BookDemo for Timer2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer2",
        "Timer2",
        19,
        "At 1 fps, a 20 ms timer moves the ball in jumps",
    )
    .real_time()
    .frame_rate(1.0);
    type Params = Timer2Params;

    fn new(stage: &mut Stage<Self>, p: Timer2Params) -> DemoResult<Self> {
        stage.set_frame_rate(p.fps)?;
        let h = stage.stage_height();
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, 0.0, h / 2.0)?;
        ball.vel.x = 5.0;
        let timer = stage.create_timer(p.delay, 0)?;
        stage.add_event_listener(timer, EventType::Timer, |me: &mut Self, stage, _| {
            let b = stage.get_mut(me.ball.id)?;
            b.set_x(b.x() + me.ball.vel.x);
            if me.p.update_after_event {
                stage.update_after_event();
            }
            Ok(())
        });
        stage.start_timer(timer)?;
        Ok(Timer2 { ball, p })
    }
}

/// Timer2 with `event.updateAfterEvent()` in the tick handler: the screen is redrawn after
/// every tick, so the ball glides 5 px at a time instead of jumping, though it is still
/// slow because Flash caps the ticks per frame (about 10 at 1 fps).
pub struct Timer2UpdateAfterEvent;

impl Variant for Timer2UpdateAfterEvent {
    type Base = Timer2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer2-update-after-event",
        "Timer2UpdateAfterEvent",
        19,
        "Timer2 with updateAfterEvent: smoother, but still slow",
    )
    .real_time()
    .frame_rate(1.0);
    const PARAMS: Timer2Params = Timer2Params { update_after_event: true, ..Timer2Params::BOOK };
}

/// TimeBasedGravity: TimeBased with gravity made time-based too, `vy += gravity · elapsed /
/// 1000` with `gravity` = 450 px/s² (0.5 px/frame² · 30 · 30): "just about equal" to the
/// frame-based movie with gravity 0.5.
pub struct TimeBasedGravity;

impl Variant for TimeBasedGravity {
    type Base = TimeBased;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-time-based-gravity",
        "TimeBasedGravity",
        19,
        "TimeBased plus gravity 450 px/s², applied per elapsed time",
    )
    .real_time()
    .frame_rate(10.0);
    const PARAMS: TimeBasedParams = TimeBasedParams { gravity: 450.0, ..TimeBasedParams::BOOK };
}

crate::params! {
    /// Brownian1's constants.
    pub struct BrownianParams {
        /// Number of dots.
        pub count: usize = 50 => restart("Dots", 1.0, 500.0, 1.0);
        /// Velocity kept per frame; without it the velocity random-walks upward.
        pub friction: f64 = 0.95 => live("Friction", 0.5, 1.0, 0.01);
        /// Largest random kick per frame on each axis.
        pub kick: f64 = 0.1 => live("Kick", 0.0, 1.0, 0.01);
        /// Leave trails (Brownian2).
        pub trails: bool = false;
    }
}

/// Brownian1: `count` = 50 black dots (r = 1) at random positions, at rest. Every frame each
/// gets a random kick in [−0.1, 0.1) on both axes, moves, loses velocity to `friction`
/// 0.95, and wraps by its centre (`x > W → 0`, `x < 0 → W`, the same for y).
#[derive(Debug)]
pub struct Brownian {
    /// The dots; `vel` is each one's velocity.
    pub dots: Vec<Ball>,
    /// Brownian2's trails: a stage-sized transparent bitmap every step is drawn into.
    pub canvas: Option<BitmapId>,
    /// A sprite off the list holding this frame's steps, drawn into the canvas.
    pub ink: ObjectId,
    /// The constants.
    pub p: BrownianParams,
}

impl BookDemo for Brownian {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-brownian1",
        "Brownian1",
        19,
        "50 dots drift by random kicks with friction, wrapping at the edges",
    );
    type Params = BrownianParams;

    fn new(stage: &mut Stage<Self>, p: BrownianParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let canvas = if p.trails {
            let bmp = stage.create_bitmap_from(BitmapData::new(w as u32, h as u32, true, 0)?);
            let root = stage.root();
            stage.add_child(root, bmp)?;
            Some(stage.get(bmp)?.bitmap().ok_or("a Bitmap has its data")?.id)
        } else {
            None
        };
        let mut dots = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let (x, y) = (stage.random() * w, stage.random() * h);
            dots.push(Ball::new(stage, 1.0, 0)?.at(stage, x, y)?);
        }
        let ink = stage.create_sprite();
        Ok(Brownian { dots, canvas, ink, p })
    }

    fn params_mut(&mut self) -> Option<&mut BrownianParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let edges = Bounds::stage(stage.stage_width(), stage.stage_height());
        let mut steps = Vec::with_capacity(self.dots.len());
        for dot in &mut self.dots {
            let old = dot.pos(stage)?;
            let k = self.p.kick;
            dot.vel.x += stage.random() * 2.0 * k - k;
            dot.vel.y += stage.random() * 2.0 * k - k;
            let mut pos = old + dot.vel;
            steps.push((old, pos));
            dot.vel = dot.vel * self.p.friction;
            edges.wrap(&mut pos, Point::ZERO);
            dot.set_pos(stage, pos)?;
        }
        let Some(canvas) = self.canvas else { return Ok(()) };
        // Brownian2 never clears its lines; drawn into a bitmap, they cost the same on the
        // thousandth frame as on the first (the book's own point about bitmaps).
        let ink = stage.graphics(self.ink)?;
        ink.clear();
        ink.line_style(0.0, 0, 0.5);
        for (from, to) in steps {
            ink.move_to(from.x, from.y);
            ink.line_to(to.x, to.y);
        }
        Ok(draw_into(stage, canvas, self.ink, None, None)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.dots.iter().flat_map(|d| d.overlays(stage)).collect()
    }
}

/// Brownian2: 20 Brownian dots that leave their path as half-transparent hairlines: each
/// dot's step is drawn from where it was to where it moved, before the wrap, so no line
/// crosses the stage. The book draws them on the document's graphics and never clears it;
/// the port draws them into a stage-sized bitmap, the same picture at a constant cost.
pub struct Brownian2;

impl Variant for Brownian2 {
    type Base = Brownian;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-brownian2",
        "Brownian2",
        19,
        "20 Brownian dots that leave line trails",
    );
    const PARAMS: BrownianParams =
        BrownianParams { count: 20, trails: true, ..BrownianParams::BOOK };
}

/// How the square-and-disc distributions place a dot around the stage centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spread {
    /// `centre + random · 2s − s` on each axis: a square.
    Square,
    /// `r = random · s`, `θ = random · 2π`: a disc that clumps at the centre.
    Disc,
    /// `r = sqrt(random) · s`: an area-uniform disc.
    SqrtDisc,
}

crate::params! {
    /// Random1's constants (and those of Random2–4).
    pub struct RandomSpreadParams {
        /// Number of dots.
        pub count: usize = 50 => restart("Dots", 1.0, 3000.0, 1.0);
        /// Half the square's side, or the disc's radius.
        pub size: f64 = 100.0 => restart("Size", 1.0, 200.0, 1.0);
        /// The distribution.
        pub spread: Spread = Spread::Square;
    }
}

/// Random1: `count` = 50 black dots (r = 1), each at the stage centre plus a random offset in
/// [−100, 100) on each axis: a uniform square. Nothing moves.
#[derive(Debug)]
pub struct Random1 {
    /// The dots.
    pub dots: Vec<Ball>,
}

impl BookDemo for Random1 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch19-random1", "Random1", 19, "50 dots uniform in a 200x200 square");
    type Params = RandomSpreadParams;

    fn new(stage: &mut Stage<Self>, p: RandomSpreadParams) -> DemoResult<Self> {
        let c = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let mut dots = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let dot = Ball::new(stage, 1.0, 0)?;
            let s = p.size;
            let at = match p.spread {
                Spread::Square => {
                    let x = stage.random() * 2.0 * s - s;
                    c + Point::new(x, stage.random() * 2.0 * s - s)
                }
                Spread::Disc | Spread::SqrtDisc => {
                    let r = stage.random();
                    let r = if p.spread == Spread::Disc { r } else { r.sqrt() } * s;
                    c + Point::polar(r, stage.random() * PI * 2.0)
                }
            };
            dots.push(dot.at(stage, at.x, at.y)?);
        }
        Ok(Random1 { dots })
    }
}

/// Random2: 300 dots in a 100 × 100 square: dense enough to show the square's shape.
pub struct Random2;

impl Variant for Random2 {
    type Base = Random1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random2",
        "Random2",
        19,
        "300 dots in 100x100 reveal the square shape",
    );
    const PARAMS: RandomSpreadParams =
        RandomSpreadParams { count: 300, size: 50.0, spread: Spread::Square };
}

/// Random3: 300 dots in a disc of radius 50 from a uniform radius and angle: they clump at
/// the centre.
pub struct Random3;

impl Variant for Random3 {
    type Base = Random1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random3",
        "Random3",
        19,
        "Disc with a uniform radius: dots clump at the centre",
    );
    const PARAMS: RandomSpreadParams =
        RandomSpreadParams { count: 300, size: 50.0, spread: Spread::Disc };
}

/// Random4: the same disc from `r = sqrt(random) · 50` (Sean O'Shell's trick): uniform over
/// the area.
pub struct Random4;

impl Variant for Random4 {
    type Base = Random1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random4",
        "Random4",
        19,
        "Area-uniform disc from a sqrt(random) radius",
    );
    const PARAMS: RandomSpreadParams =
        RandomSpreadParams { count: 300, size: 50.0, spread: Spread::SqrtDisc };
}

crate::params! {
    /// Random5's constants (and those of Random6 and Random7).
    pub struct RandomBiasParams {
        /// Number of dots.
        pub count: usize = 300 => restart("Dots", 1.0, 3000.0, 1.0);
        /// How many uniforms are averaged per coordinate.
        pub iterations: u32 = 2 => restart("Randoms averaged", 1.0, 20.0, 1.0);
        /// Average on y too, over the full height (Random7); otherwise y is the centre ± 25.
        pub both_axes: bool = false;
    }
}

/// Random5: 300 dots whose x is the average of two uniforms across the stage width, biased
/// to the middle, with y in a 50 px band at the centre.
#[derive(Debug)]
pub struct Random5 {
    /// The dots.
    pub dots: Vec<Ball>,
}

impl BookDemo for Random5 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random5",
        "Random5",
        19,
        "x biased to the middle by averaging two randoms",
    );
    type Params = RandomBiasParams;

    fn new(stage: &mut Stage<Self>, p: RandomBiasParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let average = |stage: &mut Stage<Self>, extent: f64| {
            let sum: f64 = (0..p.iterations).map(|_| stage.random() * extent).sum();
            sum / f64::from(p.iterations)
        };
        let mut dots = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let dot = Ball::new(stage, 1.0, 0)?;
            let x = average(stage, w);
            let y = if p.both_axes {
                average(stage, h)
            } else {
                h / 2.0 + stage.random() * 50.0 - 25.0
            };
            dots.push(dot.at(stage, x, y)?);
        }
        Ok(Random5 { dots })
    }
}

/// Random6: Random5 averaging six uniforms: a stronger bias to the middle.
pub struct Random6;

impl Variant for Random6 {
    type Base = Random5;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random6",
        "Random6",
        19,
        "A stronger bias: the average of six randoms",
    );
    const PARAMS: RandomBiasParams = RandomBiasParams { iterations: 6, ..RandomBiasParams::BOOK };
}

/// Random7: six-uniform averages on both axes over the whole stage: a "star system" dense at
/// the centre.
pub struct Random7;

impl Variant for Random7 {
    type Base = Random5;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-random7",
        "Random7",
        19,
        "Six-random bias on both axes: a \"star system\"",
    );
    const PARAMS: RandomBiasParams =
        RandomBiasParams { count: 300, iterations: 6, both_axes: true };
}

crate::params! {
    /// Timer1's constants.
    pub struct Timer1Params {
        /// The timer's delay in ms.
        pub delay: f64 = 30.0 => restart("Delay (ms)", 1.0, 2000.0, 1.0);
        /// Ticks before it stops (0 = forever).
        pub repeat: u32 = 0 => restart("Repeat count (0 = forever)", 0.0, 20.0, 1.0);
    }
}

/// Timer1: `new Timer(30)` traces "timer!" on every tick, about 33 times a second, capped
/// per frame as Flash caps timers. Console only.
#[derive(Debug)]
pub struct Timer1 {
    /// The timer.
    pub timer: TimerId,
}

impl BookDemo for Timer1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer1",
        "Timer1",
        19,
        "Console only: a Timer traces \"timer!\" on each tick",
    )
    .real_time();
    type Params = Timer1Params;

    fn new(stage: &mut Stage<Self>, p: Timer1Params) -> DemoResult<Self> {
        let timer = stage.create_timer(p.delay, p.repeat)?;
        stage.add_event_listener(timer, EventType::Timer, |_: &mut Self, stage, _| {
            stage.trace("timer!");
            Ok(())
        });
        stage.start_timer(timer)?;
        Ok(Timer1 { timer })
    }
}

/// Timer1RepeatCount: `new Timer(1000, 5)`: five "timer!" lines one second apart, then the
/// timer stops.
pub struct Timer1RepeatCount;

impl Variant for Timer1RepeatCount {
    type Base = Timer1;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-timer1-repeat-count",
        "Timer1RepeatCount",
        19,
        "Console only: Timer(1000, 5), five ticks one second apart",
    )
    .real_time();
    const PARAMS: Timer1Params = Timer1Params { delay: 1000.0, repeat: 5 };
}

crate::params! {
    /// SameMass's constants.
    pub struct SameMassParams {
        /// Number of balls.
        pub count: usize = 20 => restart("Balls", 1.0, 40.0, 1.0);
        /// Every ball's radius (and mass).
        pub radius: f64 = 30.0 => restart("Radius", 5.0, 40.0, 1.0);
    }
}

/// SameMass: chapter 11's MultiBilliard2 with every radius 30, so every mass is equal, and
/// the momentum block replaced by swapping the two rotated velocities: `temp = vel0;
/// vel0 = vel1; vel1 = temp`. Positions random over the stage, v ∈ [−5, 5)², walls at −1,
/// the overlap fix as before.
#[derive(Debug)]
pub struct SameMass {
    /// The balls' physics.
    pub balls: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
}

impl BookDemo for SameMass {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-same-mass",
        "SameMass",
        19,
        "Equal masses: the collision just swaps the velocities",
    );
    type Params = SameMassParams;

    fn new(stage: &mut Stage<Self>, p: SameMassParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut balls = Vec::with_capacity(p.count);
        for _ in 0..p.count {
            let (x, y) = (stage.random() * w, stage.random() * h);
            let (vx, vy) = (stage.random() * 10.0 - 5.0, stage.random() * 10.0 - 5.0);
            balls.push(Body::new(x, y, p.radius).with_mass(p.radius).with_velocity(vx, vy));
        }
        let ids = ball_sprites(stage, &balls, |_| 0xFF0000)?;
        Ok(SameMass { balls, ids })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        for b in &mut self.balls {
            b.advance();
            let half = Point::new(b.radius, b.radius);
            walls.bounce(&mut b.pos, &mut b.vel, half, -1.0);
        }
        collide_all(&mut self.balls, Response { exchange: Exchange::Swap, ..Response::BOOK });
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}

/// The bundled "boing" (`scripts/make-boing`), embedded.
pub const BOING: &[u8] = include_bytes!("../../assets/boing.wav");

crate::params! {
    /// SoundEvents' constant.
    pub struct SoundEventsParams {
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.7 => live("Bounce", -1.0, 0.0, 0.05);
    }
}

/// SoundEvents: a red ball from the centre with vx ∈ [−5, 5) and vy = −10 bounces off the
/// four walls (`bounce` −0.7, no gravity) and plays "boing" on every wall hit, inside each
/// wall's branch. The book loads `boing.mp3` with `new Sound(new URLRequest(...))`; the port
/// embeds a WAV it synthesises itself. The plays carry their virtual-clock time:
/// `render --audio FILE.wav` writes the run's sound track.
#[derive(Debug)]
pub struct SoundEvents {
    /// The ball; `vel` is its velocity.
    pub ball: Ball,
    /// The boing.
    pub boing: SoundId,
    /// The constants.
    pub p: SoundEventsParams,
}

impl BookDemo for SoundEvents {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch19-sound-events",
        "SoundEvents",
        19,
        "Bouncing ball plays a boing on every wall hit",
    );
    type Params = SoundEventsParams;

    fn new(stage: &mut Stage<Self>, p: SoundEventsParams) -> DemoResult<Self> {
        let boing = stage.sounds_mut().insert(decode_sound("boing.wav", BOING)?);
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let mut ball = Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
        ball.vel = Point::new(stage.random() * 10.0 - 5.0, -10.0);
        Ok(SoundEvents { ball, boing, p })
    }

    fn params_mut(&mut self) -> Option<&mut SoundEventsParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mut pos = self.ball.advance(stage)?;
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let half = self.ball.half();
        let hits = walls.bounce(&mut pos, &mut self.ball.vel, half, self.p.bounce);
        // One boing per wall branch taken (a corner hit plays two, as in the listing).
        for _ in 0..u8::from(hits.x) + u8::from(hits.y) {
            stage.play_sound(self.boing)?;
        }
        Ok(self.ball.set_pos(stage, pos)?)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        self.ball.overlays(stage)
    }
}
