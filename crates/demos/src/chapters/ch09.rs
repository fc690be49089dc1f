//! Chapter 9, collision detection.

use crate::helpers::{Ball, BoxShape, ball_sprites, body_overlays, sync};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::collision::hit::{circles_hit, spring_apart, spring_off};
use kinetica_core::collision::pairs::index_pairs;
use kinetica_core::geom::Point;
use kinetica_core::motion::Body;
use kinetica_core::motion::bounds::Bounds;
use kinetica_core::motion::trig::distance;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// The two-ball scene of ObjectHitTest, Distance and Distance2: `ball1` (radius `r1`) at the
/// stage centre, `ball2` (radius `r2`, added on top) dragged by its centre
/// (`startDrag(true)`) from the start, so it sits on the mouse.
fn two_balls<S>(stage: &mut Stage<S>, r1: f64, r2: f64) -> DemoResult<(Ball, Ball)> {
    let (w, h) = (stage.stage_width(), stage.stage_height());
    let ball1 = Ball::new(stage, r1, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?;
    let ball2 = Ball::new(stage, r2, 0xFF0000)?;
    stage.start_drag(ball2.id, true, None)?;
    Ok((ball1, ball2))
}

/// The line between the two balls' centres, the distance the distance tests measure.
fn centre_line<S>(stage: &Stage<S>, a: &Ball, b: &Ball) -> Vec<Overlay> {
    match (a.pos(stage), b.pos(stage)) {
        (Ok(from), Ok(to)) => vec![Overlay::Segment { from, to }],
        _ => Vec::new(),
    }
}

/// Traces "hit" when `hit`, as the chapter's tests do every frame.
fn trace_hit<S>(stage: &mut Stage<S>, hit: bool) {
    if hit {
        stage.trace("hit");
    }
}

/// ObjectHitTest: two red balls (r = 40), `ball1` at the centre and `ball2` dragged by the
/// mouse; every frame `ball1.hitTestObject(ball2)` traces "hit". The test compares bounding
/// boxes, so it is exact from the sides but hits early on a diagonal approach.
#[derive(Debug)]
pub struct ObjectHitTest {
    /// The ball at the centre.
    pub ball1: Ball,
    /// The dragged ball.
    pub ball2: Ball,
}

impl BookDemo for ObjectHitTest {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-object-hit-test",
        "ObjectHitTest",
        9,
        "hitTestObject with a mouse-locked ball; bounding-box false hits",
    )
    .mouse("move the ball onto the other one diagonally; watch the trace console");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (ball1, ball2) = two_balls(stage, 40.0, 40.0)?;
        Ok(ObjectHitTest { ball1, ball2 })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let hit = stage.hit_test_object(self.ball1.id, self.ball2.id)?;
        trace_hit(stage, hit);
        Ok(())
    }
}

crate::params! {
    /// Boxes' constant.
    pub struct BoxesParams {
        /// Added to the falling box's vy every frame.
        pub gravity: f64 = 0.2 => live("Gravity", 0.02, 2.0, 0.02);
    }
}

/// Boxes: one red box at a time, `w, h ∈ [10, 50)`, spawns at y = 0 with a random
/// x ∈ [0, W) and falls (`gravity` 0.2, from rest). Each frame: `vy += gravity`, `y += vy`;
/// past the floor it is put on the floor and a new box spawns; then it is tested against
/// every box (`hitTestObject`), and on a hit it is put exactly on top of that box and a new
/// box spawns. The loop goes on with the new box, as the listing's does.
///
/// As in the book the falling box lands on the *first* box it overlaps in spawn order, not
/// necessarily the highest, so it may overlap a neighbour by up to a frame's fall; and once
/// the stack reaches the top every new box hits at once, so a box spawns every frame.
#[derive(Debug)]
pub struct Boxes {
    /// Every box in spawn order; the last one is falling (its `vel` is its velocity).
    pub boxes: Vec<BoxShape>,
    /// The constants.
    pub p: BoxesParams,
}

impl Boxes {
    /// The listing's `createBox`: a random size, then a random x, on top of the others.
    fn create_box(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, h) = (stage.random() * 40.0 + 10.0, stage.random() * 40.0 + 10.0);
        let b = BoxShape::new(stage, w, h, 0xFF0000)?;
        let x = stage.random() * stage.stage_width();
        stage.get_mut(b.id)?.set_x(x);
        self.boxes.push(b);
        Ok(())
    }

    /// Puts the falling box (the last) with its centre at `y`, then spawns the next one.
    fn land(&mut self, stage: &mut Stage<Self>, y: f64) -> ListenerResult {
        let falling = self.boxes[self.boxes.len() - 1];
        stage.get_mut(falling.id)?.set_y(y);
        self.create_box(stage)
    }
}

impl BookDemo for Boxes {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-boxes",
        "Boxes",
        9,
        "Falling boxes stack on the floor and on each other",
    );
    type Params = BoxesParams;

    fn new(stage: &mut Stage<Self>, p: BoxesParams) -> DemoResult<Self> {
        let mut demo = Boxes { boxes: Vec::new(), p };
        demo.create_box(stage)?;
        Ok(demo)
    }

    fn params_mut(&mut self) -> Option<&mut BoxesParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let last = self.boxes.len() - 1;
        let b = &mut self.boxes[last];
        b.vel.y += self.p.gravity;
        let (vy, half, floor) = (b.vel.y, b.height / 2.0, stage.stage_height());
        let o = stage.get_mut(b.id)?;
        o.set_y(o.y() + vy);
        if o.y() + half > floor {
            self.land(stage, floor - half)?;
        }
        // `boxes.length` is read every pass: the boxes a hit spawns are visited too.
        let mut i = 0;
        while i < self.boxes.len() {
            let (falling, other) = (self.boxes[self.boxes.len() - 1], self.boxes[i]);
            if falling.id != other.id && stage.hit_test_object(falling.id, other.id)? {
                let top = stage.get(other.id)?.y() - other.height / 2.0;
                self.land(stage, top - falling.height / 2.0)?;
            }
            i += 1;
        }
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let falling = self.boxes.last().and_then(|b| Some((b, stage.get(b.id).ok()?)));
        falling
            .map(|(b, o)| vec![Overlay::Velocity { at: o.position(), velocity: b.vel }])
            .unwrap_or_default()
    }
}

crate::params! {
    /// PointHitTest's flag for its variant.
    pub struct PointHitTestParams {
        /// `hitTestPoint`'s `shapeFlag`: test the shape, not the bounding box.
        pub shape_flag: bool = false;
    }
}

/// PointHitTest: a red ball (r = 40) at the centre traces "hit" every frame the mouse is
/// inside its bounding box (`ball.hitTestPoint(mouseX, mouseY)`), corners included.
#[derive(Debug)]
pub struct PointHitTest {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: PointHitTestParams,
}

impl BookDemo for PointHitTest {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-point-hit-test",
        "PointHitTest",
        9,
        "hitTestPoint against the ball's bounding box",
    )
    .mouse("move the mouse near the ball's corners; watch the trace console");
    type Params = PointHitTestParams;

    fn new(stage: &mut Stage<Self>, p: PointHitTestParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(PointHitTest { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?, p })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let m = stage.mouse_position();
        if stage.hit_test_point(self.ball.id, m.x, m.y, self.p.shape_flag)? {
            stage.trace("hit");
        }
        Ok(())
    }
}

/// PointHitTest with `shapeFlag` (the book's unnamed variant): "hit" only while the mouse
/// is over the ball's *shape*, not its bounding box's corners.
pub struct PointHitTestShape;

impl Variant for PointHitTestShape {
    type Base = PointHitTest;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-point-hit-test-shape",
        "PointHitTestShape",
        9,
        "hitTestPoint with shapeFlag=true: an exact shape test",
    )
    .mouse("move the mouse over the ball; watch the trace console");
    const PARAMS: PointHitTestParams = PointHitTestParams { shape_flag: true };
}

crate::params! {
    /// Distance's constant.
    pub struct DistanceParams {
        /// The hard-coded hit distance: the two balls' diameter, 2 × 40.
        pub min_dist: f64 = 80.0 => live("Hit distance", 0.0, 200.0, 1.0);
    }
}

/// Distance: ObjectHitTest's two balls (r = 40, one dragged) with a distance test instead:
/// "hit" is traced while the centres are less than `min_dist` = 80 apart (strictly), so
/// a diagonal approach only hits when the circles really overlap.
#[derive(Debug)]
pub struct Distance {
    /// The ball at the centre.
    pub ball1: Ball,
    /// The dragged ball.
    pub ball2: Ball,
    /// The constants.
    pub p: DistanceParams,
}

impl BookDemo for Distance {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-distance",
        "Distance",
        9,
        "Distance-based hit with a hard-coded 80-px threshold",
    )
    .mouse("move the ball onto the other one from any side; watch the trace console");
    type Params = DistanceParams;

    fn new(stage: &mut Stage<Self>, p: DistanceParams) -> DemoResult<Self> {
        let (ball1, ball2) = two_balls(stage, 40.0, 40.0)?;
        Ok(Distance { ball1, ball2, p })
    }

    fn params_mut(&mut self) -> Option<&mut DistanceParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let dist = distance(self.ball1.pos(stage)?, self.ball2.pos(stage)?);
        trace_hit(stage, dist < self.p.min_dist);
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        centre_line(stage, &self.ball1, &self.ball2)
    }
}

crate::params! {
    /// Distance2's constant.
    pub struct Distance2Params {
        /// Each ball's radius is random in `[0, max_radius)`.
        pub max_radius: f64 = 100.0 => restart("Largest radius", 1.0, 200.0, 1.0);
    }
}

/// Distance2: Distance with balls of random radius `∈ [0, max_radius)` (100; `ball1`'s drawn
/// first) and the general test: "hit" while `dist < ball1.radius + ball2.radius`.
#[derive(Debug)]
pub struct Distance2 {
    /// The ball at the centre.
    pub ball1: Ball,
    /// The dragged ball.
    pub ball2: Ball,
    /// The constants.
    pub p: Distance2Params,
}

impl BookDemo for Distance2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-distance2",
        "Distance2",
        9,
        "Distance compared with the sum of radii; random-size balls",
    )
    .mouse("move the ball onto the other one; watch the trace console");
    type Params = Distance2Params;

    fn new(stage: &mut Stage<Self>, p: Distance2Params) -> DemoResult<Self> {
        let r1 = stage.random() * p.max_radius;
        let r2 = stage.random() * p.max_radius;
        let (ball1, ball2) = two_balls(stage, r1, r2)?;
        Ok(Distance2 { ball1, ball2, p })
    }

    fn params_mut(&mut self) -> Option<&mut Distance2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (p1, p2) = (self.ball1.pos(stage)?, self.ball2.pos(stage)?);
        trace_hit(stage, circles_hit(p1, self.ball1.radius, p2, self.ball2.radius));
        Ok(())
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        centre_line(stage, &self.ball1, &self.ball2)
    }
}

/// `Math.random() * 0xffffffff` as a uint colour: the low 24 bits are the RGB.
fn random_color<S>(stage: &mut Stage<S>) -> u32 {
    (stage.random() * f64::from(u32::MAX)) as u32 & 0xFF_FFFF
}

/// `count` balls of radius `r0 + random · dr` in random colours at random positions with
/// v ∈ [−3, 3)², in the listing's order of `Math.random()` calls; returns the bodies and
/// their sprites.
fn random_balls<S>(
    stage: &mut Stage<S>,
    count: usize,
    r0: f64,
    dr: f64,
) -> DemoResult<(Vec<Body>, Vec<ObjectId>)> {
    let (w, h) = (stage.stage_width(), stage.stage_height());
    let (mut balls, mut colors) = (Vec::with_capacity(count), Vec::with_capacity(count));
    for _ in 0..count {
        let radius = stage.random() * dr + r0;
        colors.push(random_color(stage));
        let (x, y) = (stage.random() * w, stage.random() * h);
        let (vx, vy) = (stage.random() * 6.0 - 3.0, stage.random() * 6.0 - 3.0);
        balls.push(Body::new(x, y, radius).with_velocity(vx, vy));
    }
    let ids = ball_sprites(stage, &balls, |i| colors[i])?;
    Ok((balls, ids))
}

crate::params! {
    /// Bubbles' constants.
    pub struct BubblesParams {
        /// Number of moving balls.
        pub count: usize = 10 => restart("Balls", 1.0, 100.0, 1.0);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -1.0 => live("Wall bounce", -1.0, 0.0, 0.05);
        /// Spring toward the point on the big ball's rim.
        pub spring: f64 = 0.2 => live("Spring", 0.0, 1.0, 0.01);
        /// The listing's right wall, `vx *= -bounce`: with bounce −1 it never reflects.
        pub book_right_wall: bool = false => live("The listing's right-wall typo", 0.0, 1.0, 1.0);
    }
}

/// Bubbles: a grey ball (r = 100, 0xCCCCCC) at the centre and `count` = 10 balls of radius
/// ∈ [5, 45), random colour and position, v ∈ [−3, 3)². Each frame, per ball: move, bounce
/// off the walls (`bounce` −1), then, if it overlaps the big ball (`dist < r + 100`), spring
/// (`spring` 0.2) toward the point on the big ball's rim at `r + 100` from its centre in the
/// ball's direction. Fast balls sink in further before they spring out.
///
/// Book typo: the listing's right wall multiplies `vx` by `-bounce`, +1, so a ball that
/// reaches it stays there sliding along it for ever; the port bounces off all four walls
/// with `bounce` as the text intends (`book_right_wall` restores the typo).
#[derive(Debug)]
pub struct Bubbles {
    /// The big ball in the centre.
    pub center: Ball,
    /// The moving balls' physics.
    pub balls: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: BubblesParams,
}

impl BookDemo for Bubbles {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-bubbles",
        "Bubbles",
        9,
        "Bouncing balls spring off a large central ball",
    );
    type Params = BubblesParams;

    fn new(stage: &mut Stage<Self>, p: BubblesParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let center = Ball::new(stage, 100.0, 0xCCCCCC)?.at(stage, w / 2.0, h / 2.0)?;
        let (balls, ids) = random_balls(stage, p.count, 5.0, 40.0)?;
        Ok(Bubbles { center, balls, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut BubblesParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        let centre = self.center.pos(stage)?;
        for b in &mut self.balls {
            b.advance();
            let right = b.pos.x + b.radius > walls.right;
            walls.bounce(&mut b.pos, &mut b.vel, Point::new(b.radius, b.radius), self.p.bounce);
            if right && self.p.book_right_wall {
                b.vel.x = -b.vel.x;
            }
            spring_off(b, centre, b.radius + self.center.radius, self.p.spring);
        }
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}

crate::params! {
    /// Bubbles2's constants.
    pub struct Bubbles2Params {
        /// Number of balls.
        pub count: usize = 30 => restart("Balls", 2.0, 100.0, 1.0);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.5 => live("Wall bounce", -1.0, 0.0, 0.05);
        /// Pair spring; applied to both balls, so its effect is doubled.
        pub spring: f64 = 0.05 => live("Spring", 0.0, 0.5, 0.005);
        /// Added to vy every frame.
        pub gravity: f64 = 0.1 => live("Gravity", 0.0, 1.0, 0.01);
    }
}

/// Bubbles2: `count` = 30 balls of radius ∈ [20, 50), random colour and position,
/// v ∈ [−3, 3)². Each frame every pair (`j = i + 1`, the book's order) that overlaps springs
/// apart: the acceleration toward `ball1`'s target `minDist` from `ball0` is added to
/// `ball1` and taken from `ball0` (`spring` 0.05, half Bubbles' because it acts twice).
/// Then every ball falls (`gravity` 0.1), moves and bounces off the walls (`bounce` −0.5).
///
/// The target uses the listing's `atan2` form, which stays finite when two centres
/// coincide; the trig-free `dx / dist` form the text offers next would divide by zero.
#[derive(Debug)]
pub struct Bubbles2 {
    /// The balls' physics.
    pub balls: Vec<Body>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The constants.
    pub p: Bubbles2Params,
}

impl BookDemo for Bubbles2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-bubbles2",
        "Bubbles2",
        9,
        "30 balls spring apart in pairs, under gravity",
    );
    type Params = Bubbles2Params;

    fn new(stage: &mut Stage<Self>, p: Bubbles2Params) -> DemoResult<Self> {
        let (balls, ids) = random_balls(stage, p.count, 20.0, 30.0)?;
        Ok(Bubbles2 { balls, ids, p })
    }

    fn params_mut(&mut self) -> Option<&mut Bubbles2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        for (i, j) in index_pairs(self.balls.len()) {
            let (head, tail) = self.balls.split_at_mut(j);
            spring_apart(&mut head[i], &mut tail[0], self.p.spring);
        }
        let walls = Bounds::stage(stage.stage_width(), stage.stage_height());
        for b in &mut self.balls {
            b.vel.y += self.p.gravity;
            b.advance();
            walls.bounce(&mut b.pos, &mut b.vel, Point::new(b.radius, b.radius), self.p.bounce);
        }
        Ok(sync(stage, &self.ids, &self.balls)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        body_overlays(&self.balls)
    }
}
