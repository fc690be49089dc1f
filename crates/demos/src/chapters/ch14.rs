//! Chapter 14, inverse kinematics: dragging and reaching.
//!
//! Every demo reads the mouse position each frame (the book uses no `startDrag`); the arms
//! are chains of book `Segment`s whose sprites are re-placed after the math.

use crate::helpers::{Ball, place_segments, segment_sprites};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use kinetica_core::geom::Point;
use kinetica_core::kinematics::{
    BouncingBall, Elbow, Segment, drag, drag_chain, point_at, reach, reach_chain,
    solve_two_segment, touches,
};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// A chain of segments and their sprites, added to the stage in chain order (so a later
/// segment draws over an earlier one, as the book's `addChild` loops do).
#[derive(Debug, Clone)]
pub struct Arm {
    /// The segments; `segments[0]` is the one the mouse (or ball) acts on.
    pub segments: Vec<Segment>,
    /// Their sprites, in the same order.
    pub ids: Vec<ObjectId>,
}

impl Arm {
    /// Adds a sprite for each segment.
    ///
    /// # Errors
    /// Display errors of the stage (a bug).
    pub fn new<S>(stage: &mut Stage<S>, segments: Vec<Segment>) -> DemoResult<Arm> {
        let ids = segment_sprites(stage, &segments)?;
        Ok(Arm { segments, ids })
    }

    /// Copies every segment's position and rotation to its sprite.
    ///
    /// # Errors
    /// `StaleId` if a sprite was removed (a bug).
    pub fn show<S>(&self, stage: &mut Stage<S>) -> ListenerResult {
        Ok(place_segments(stage, &self.ids, &self.segments)?)
    }

    /// The free end: the first segment's end pin.
    pub fn tip(&self) -> Point {
        self.segments.first().map_or(Point::ZERO, Segment::pin)
    }
}

crate::params! {
    /// The segment of OneSegment and OneSegmentDrag (the book's `Segment(100, 20)`).
    pub struct SegmentParams {
        /// Pin-to-pin length; a new length rebuilds the demo.
        pub length: f64 = 100.0 => restart("Segment length", 10.0, 200.0, 1.0);
        /// Drawn thickness; rebuilds.
        pub thickness: f64 = 20.0 => restart("Segment thickness", 2.0, 60.0, 1.0);
    }
}

/// One `Segment(length, thickness)` with its pivot at the stage centre.
fn centred_segment<S>(stage: &Stage<S>, p: &SegmentParams) -> Segment {
    Segment::new(p.length, p.thickness).at(stage.stage_width() / 2.0, stage.stage_height() / 2.0)
}

/// OneSegment: a `Segment(100, 20)` pivoting at the stage centre turns every frame to point
/// at the mouse (`rotation = atan2(dy, dx)` in degrees). Out of reach it still seems to reach.
#[derive(Debug)]
pub struct OneSegment {
    /// The segment.
    pub arm: Arm,
    /// The constants.
    pub p: SegmentParams,
}

impl BookDemo for OneSegment {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-one-segment",
        "OneSegment",
        14,
        "One segment rotates to point at the mouse",
    )
    .mouse("move the mouse: the segment turns toward it");
    type Params = SegmentParams;

    fn new(stage: &mut Stage<Self>, p: SegmentParams) -> DemoResult<Self> {
        Ok(OneSegment { arm: Arm::new(stage, vec![centred_segment(stage, &p)])?, p })
    }

    fn params_mut(&mut self) -> Option<&mut SegmentParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        point_at(&mut self.arm.segments[0], stage.mouse_position());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

/// OneSegmentDrag: OneSegment's segment, starting at the centre, turns to the mouse and then
/// moves so that its end pin sits exactly on it (`x = mouseX − w`, `y = mouseY − h`, with
/// `w, h` the pin's offset from the pivot): the segment hangs from the mouse and trails
/// behind it, and can be pushed backwards.
#[derive(Debug)]
pub struct OneSegmentDrag {
    /// The segment.
    pub arm: Arm,
    /// The constants.
    pub p: SegmentParams,
}

impl BookDemo for OneSegmentDrag {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-one-segment-drag",
        "OneSegmentDrag",
        14,
        "The segment's end pin is glued to the mouse; the body trails",
    )
    .mouse("move the mouse: it drags the segment by its end pin");
    type Params = SegmentParams;

    fn new(stage: &mut Stage<Self>, p: SegmentParams) -> DemoResult<Self> {
        Ok(OneSegmentDrag { arm: Arm::new(stage, vec![centred_segment(stage, &p)])?, p })
    }

    fn params_mut(&mut self) -> Option<&mut SegmentParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        drag(&mut self.arm.segments[0], stage.mouse_position());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

crate::params! {
    /// The two `Segment(100, 20)`s of TwoSegmentDrag and TwoSegmentReach.
    pub struct TwoSegmentParams {
        /// Pin-to-pin length of both; rebuilds.
        pub length: f64 = 100.0 => restart("Segment length", 10.0, 200.0, 1.0);
        /// Drawn thickness of both; rebuilds.
        pub thickness: f64 = 20.0 => restart("Segment thickness", 2.0, 60.0, 1.0);
        /// The inline listings' start: they build on OneSegment, so segment0 starts at the
        /// stage centre and the added segment1 at (0, 0).
        pub inline: bool = false;
    }
}

/// segment0 and segment1 as the demo starts them: the refactored listings put segment0 at
/// (0, 0) and segment1 at `other` (the origin when dragging, the centre when reaching); the
/// inline ones keep OneSegment's centred segment0 and add segment1 at (0, 0).
fn two_segments<S>(stage: &Stage<S>, p: &TwoSegmentParams, other: Point) -> Vec<Segment> {
    let seg = Segment::new(p.length, p.thickness);
    let centre = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
    let (p0, p1) = if p.inline { (centre, Point::ZERO) } else { (Point::ZERO, other) };
    vec![seg.at(p0.x, p0.y), seg.at(p1.x, p1.y)]
}

/// TwoSegmentDrag: two `Segment(100, 20)`s, both from (0, 0): every frame `drag(segment0,
/// mouse)` then `drag(segment1, segment0.x, segment0.y)`, so segment1's end pin follows
/// segment0's pivot and the pair trails the mouse like a limp arm.
#[derive(Debug)]
pub struct TwoSegmentDrag {
    /// segment0 (on the mouse), segment1.
    pub arm: Arm,
    /// The constants.
    pub p: TwoSegmentParams,
}

impl BookDemo for TwoSegmentDrag {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-two-segment-drag",
        "TwoSegmentDrag",
        14,
        "Two segments dragged by the mouse via drag()",
    )
    .mouse("move the mouse: the two segments trail behind it");
    type Params = TwoSegmentParams;

    fn new(stage: &mut Stage<Self>, p: TwoSegmentParams) -> DemoResult<Self> {
        Ok(TwoSegmentDrag { arm: Arm::new(stage, two_segments(stage, &p, Point::ZERO))?, p })
    }

    fn params_mut(&mut self) -> Option<&mut TwoSegmentParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        drag_chain(&mut self.arm.segments, stage.mouse_position());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

/// TwoSegmentDragInline: the copy-and-paste version before `drag()`: OneSegmentDrag's
/// centred segment0 plus a segment1 at (0, 0), the drag code written out twice. The book's
/// first ("bold") block turns segment1 toward the mouse instead of toward segment0 and never
/// moves it; the listing that follows is the working code, which is ported here: it computes
/// exactly what `drag()` does, so only the start differs from TwoSegmentDrag.
pub struct TwoSegmentDragInline;

impl Variant for TwoSegmentDragInline {
    type Base = TwoSegmentDrag;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-two-segment-drag-inline",
        "TwoSegmentDragInline",
        14,
        "Inline two-segment drag, before the drag() refactor",
    )
    .mouse("move the mouse: the two segments trail behind it");
    const PARAMS: TwoSegmentParams = TwoSegmentParams { inline: true, ..TwoSegmentParams::BOOK };
}

crate::params! {
    /// The chains of MultiSegmentDrag and MultiSegmentReach (`numSegments` = 6 of
    /// `Segment(50, 10)`).
    pub struct ChainParams {
        /// Number of segments; rebuilds.
        pub count: usize = 6 => restart("Segments", 1.0, 100.0, 1.0);
        /// Pin-to-pin length of each; rebuilds.
        pub length: f64 = 50.0 => restart("Segment length", 5.0, 150.0, 1.0);
        /// Drawn thickness of each; rebuilds.
        pub thickness: f64 = 10.0 => restart("Segment thickness", 2.0, 40.0, 1.0);
    }
}

/// `count` segments at (0, 0).
fn chain(p: &ChainParams) -> Vec<Segment> {
    vec![Segment::new(p.length, p.thickness); p.count]
}

/// MultiSegmentDrag: `numSegments` = 6 `Segment(50, 10)`s, all from (0, 0): every frame
/// segment0 is dragged to the mouse and each later segment to the pivot of the one before,
/// so the whole chain snakes after the mouse (there is no base).
#[derive(Debug)]
pub struct MultiSegmentDrag {
    /// The chain, `segments[0]` on the mouse.
    pub arm: Arm,
    /// The constants.
    pub p: ChainParams,
}

impl BookDemo for MultiSegmentDrag {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-multi-segment-drag",
        "MultiSegmentDrag",
        14,
        "Chain of six dragged segments",
    )
    .mouse("move the mouse: the chain snakes after it");
    type Params = ChainParams;

    fn new(stage: &mut Stage<Self>, p: ChainParams) -> DemoResult<Self> {
        Ok(MultiSegmentDrag { arm: Arm::new(stage, chain(&p))?, p })
    }

    fn params_mut(&mut self) -> Option<&mut ChainParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        drag_chain(&mut self.arm.segments, stage.mouse_position());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        vec![Overlay::Marker { at: stage.mouse_position() }]
    }
}

/// MultiSegmentDrag50: MultiSegmentDrag with `numSegments` = 50 (Figure 14-3), a long rope
/// of `Segment(50, 10)`s.
pub struct MultiSegmentDrag50;

impl Variant for MultiSegmentDrag50 {
    type Base = MultiSegmentDrag;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-multi-segment-drag50",
        "MultiSegmentDrag50",
        14,
        "MultiSegmentDrag with 50 segments (Fig 14-3)",
    )
    .mouse("move the mouse: fifty segments snake after it");
    const PARAMS: ChainParams = ChainParams { count: 50, ..ChainParams::BOOK };
}

/// A reaching arm's overlays: the target, the fixed base and the gap from the tip to the
/// target (zero when it is reached).
fn reach_overlays(arm: &Arm, target: Point) -> Vec<Overlay> {
    let base = arm.segments.last().map_or(Point::ZERO, Segment::position);
    vec![
        Overlay::Marker { at: target },
        Overlay::Marker { at: base },
        Overlay::Segment { from: arm.tip(), to: target },
    ]
}

/// TwoSegmentReach: segment0 (the free end, from (0, 0)) and segment1 (the base, pivoting at
/// the stage centre), both `Segment(100, 20)`. Every frame segment0 reaches for the mouse,
/// `reach` returning where its pivot would have to be; segment1 reaches for that point; then
/// `position` puts segment0 on segment1's end pin. The base never moves.
#[derive(Debug)]
pub struct TwoSegmentReach {
    /// segment0 (free end), segment1 (base).
    pub arm: Arm,
    /// The constants.
    pub p: TwoSegmentParams,
}

impl BookDemo for TwoSegmentReach {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-two-segment-reach",
        "TwoSegmentReach",
        14,
        "Two-segment reach toward the mouse from a fixed base",
    )
    .mouse("move the mouse: the arm reaches for it");
    type Params = TwoSegmentParams;

    fn new(stage: &mut Stage<Self>, p: TwoSegmentParams) -> DemoResult<Self> {
        let centre = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        Ok(TwoSegmentReach { arm: Arm::new(stage, two_segments(stage, &p, centre))?, p })
    }

    fn params_mut(&mut self) -> Option<&mut TwoSegmentParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let [seg0, seg1] = &mut self.arm.segments[..] else { return Ok(()) };
        let target = reach(seg0, stage.mouse_position());
        reach(seg1, target);
        seg0.set_position(seg1.pin());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        reach_overlays(&self.arm, stage.mouse_position())
    }
}

/// TwoSegmentReachInline: the written-out reach before `reach()` and `position()`. It adds
/// segment1 to OneSegment without positioning it, so segment0 starts at the stage centre and
/// the base (segment1) pivots at (0, 0), the top-left corner; the refactored TwoSegmentReach
/// moves the base to the centre. The per-frame math is the same.
pub struct TwoSegmentReachInline;

impl Variant for TwoSegmentReachInline {
    type Base = TwoSegmentReach;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-two-segment-reach-inline",
        "TwoSegmentReachInline",
        14,
        "Inline two-segment reach, before the reach()/position() refactor",
    )
    .mouse("move the mouse: the arm in the top-left corner reaches for it");
    const PARAMS: TwoSegmentParams = TwoSegmentParams { inline: true, ..TwoSegmentParams::BOOK };
}

/// MultiSegmentReach: `numSegments` = 6 `Segment(50, 10)`s; the last one is the base, its
/// pivot at the stage centre, the others start at (0, 0) and snap into place on frame 1.
/// Every frame each segment from the tip (`segments[0]`, reaching for the mouse) to the base
/// reaches for the point the previous one needs, then the chain is re-assembled outward from
/// the base.
#[derive(Debug)]
pub struct MultiSegmentReach {
    /// The chain: `segments[0]` is the free end, the last one the base.
    pub arm: Arm,
    /// The constants.
    pub p: ChainParams,
}

impl BookDemo for MultiSegmentReach {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-multi-segment-reach",
        "MultiSegmentReach",
        14,
        "Six-segment reach from a base at the centre",
    )
    .mouse("move the mouse: the arm reaches for it");
    type Params = ChainParams;

    fn new(stage: &mut Stage<Self>, p: ChainParams) -> DemoResult<Self> {
        let mut segments = chain(&p);
        if let Some(base) = segments.last_mut() {
            *base = base.at(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        }
        Ok(MultiSegmentReach { arm: Arm::new(stage, segments)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut ChainParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        reach_chain(&mut self.arm.segments, stage.mouse_position());
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        reach_overlays(&self.arm, stage.mouse_position())
    }
}

/// MultiSegmentReachBall: the first "reaching for an object" stage (Figure 14-6): the
/// six-segment arm, its base moved to the bottom centre, reaches for a ball bouncing under
/// gravity 0.5 with bounce −0.9 — PlayBall without `checkHit`, so the tip passes through the
/// ball and the ball ignores the arm.
pub struct MultiSegmentReachBall;

impl Variant for MultiSegmentReachBall {
    type Base = PlayBall;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-multi-segment-reach-ball",
        "MultiSegmentReachBall",
        14,
        "Arm reaches for a bouncing ball without hitting it (Fig 14-6)",
    );
    const PARAMS: PlayBallParams = PlayBallParams { kick: false, ..PlayBallParams::BOOK };
}

crate::params! {
    /// PlayBall's constants.
    pub struct PlayBallParams {
        /// Added to vy each frame.
        pub gravity: f64 = 0.5 => live("Gravity", 0.0, 2.0, 0.05);
        /// Velocity factor on a wall hit.
        pub bounce: f64 = -0.9 => live("Bounce", -1.0, 0.0, 0.05);
        /// `checkHit`: the tip kicks the ball it touches (off in MultiSegmentReachBall).
        pub kick: bool = true;
    }
}

/// PlayBall: an arm of six `Segment(50, 10)`s whose base (the last segment) is fixed at the
/// bottom centre reaches for a red ball (r = 40) that starts at (0, 0) with vx = 10 and
/// bounces around under `gravity` 0.5 with `bounce` −0.9. Each frame: move the ball, reach
/// for its centre, re-assemble the arm from the base, then `checkHit`: when the tip is
/// inside the ball it gets a random sideways nudge and an upward kick of 1.
#[derive(Debug)]
pub struct PlayBall {
    /// The arm; `segments[0]` is the free tip, the last one the base.
    pub segments: Vec<Segment>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The ball's physics.
    pub ball: BouncingBall,
    /// Its sprite.
    pub sprite: Ball,
    /// The constants.
    pub p: PlayBallParams,
}

impl BookDemo for PlayBall {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-play-ball",
        "PlayBall",
        14,
        "Arm reaches for a bouncing ball and kicks it on contact",
    );
    type Params = PlayBallParams;

    fn new(stage: &mut Stage<Self>, p: PlayBallParams) -> DemoResult<Self> {
        let ball = BouncingBall::play_ball();
        let sprite = Ball::new(stage, ball.radius, 0xFF0000)?.at(stage, ball.x, ball.y)?;
        let mut segments = vec![Segment::new(50.0, 10.0); 6];
        if let Some(base) = segments.last_mut() {
            *base = base.at(stage.stage_width() / 2.0, stage.stage_height());
        }
        let ids = segment_sprites(stage, &segments)?;
        Ok(PlayBall { segments, ids, ball, sprite, p })
    }

    fn params_mut(&mut self) -> Option<&mut PlayBallParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let ball = &mut self.ball;
        ball.step(self.p.gravity, self.p.bounce, stage.stage_width(), stage.stage_height());
        reach_chain(&mut self.segments, ball.position());
        let tip = self.segments[0].pin();
        if self.p.kick && touches(tip, ball) {
            let nudge = stage.random();
            ball.kick_if_touched(tip, nudge);
        }
        self.sprite.set_pos(stage, ball.position())?;
        Ok(place_segments(stage, &self.ids, &self.segments)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        let b = &self.ball;
        vec![Overlay::Velocity { at: b.position(), velocity: Point::new(b.vx, b.vy) }]
    }
}

crate::params! {
    /// Cosines' arm: the base segment1 (side a) and the free segment0 (side b), both
    /// `Segment(100, 20)` with a = b = 100 in the book.
    pub struct CosinesParams {
        /// Length of segment1, the base (a); rebuilds.
        pub base_length: f64 = 100.0 => restart("Base segment length (a)", 10.0, 200.0, 1.0);
        /// Length of segment0, the free end (b); rebuilds.
        pub end_length: f64 = 100.0 => restart("End segment length (b)", 10.0, 200.0, 1.0);
        /// Bend the other way: `D − B` and `E = D − B + π − C` (CosinesOtherBend).
        pub other_bend: bool = false;
    }
}

/// Cosines: segment0 and segment1 (the base, pivoting at the stage centre) form a triangle
/// with the mouse: sides a = b = 100 and `c = min(dist, a + b)`. The law of cosines gives
/// the angle B at the base and C at the elbow; with D the direction to the mouse, segment1
/// turns to `D + B`, segment0 sits on its pin at `E = D + B + π + C`, so the tip lands on
/// the mouse (or points at it, arm straight, beyond reach) and the elbow always bends the
/// same way.
///
/// The book's formulas give NaN angles with the mouse exactly on the base (c = 0, 0/0), and,
/// for unequal lengths, closer than |a − b|; the port limits c to [|a − b|, a + b] (above
/// zero) and each cosine to [−1, 1], so the arm folds toward such a target instead.
#[derive(Debug)]
pub struct Cosines {
    /// segment0 (free end), segment1 (base), added in that order.
    pub arm: Arm,
    /// The constants.
    pub p: CosinesParams,
}

impl BookDemo for Cosines {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-cosines",
        "Cosines",
        14,
        "Two-segment analytic IK by the law of cosines",
    )
    .mouse("move the mouse: the arm's tip goes to it, the elbow bending one way");
    type Params = CosinesParams;

    fn new(stage: &mut Stage<Self>, p: CosinesParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        let segments = vec![
            Segment::new(p.end_length, 20.0),
            Segment::new(p.base_length, 20.0).at(w / 2.0, h / 2.0),
        ];
        Ok(Cosines { arm: Arm::new(stage, segments)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut CosinesParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let [seg0, seg1] = &mut self.arm.segments[..] else { return Ok(()) };
        let elbow = if self.p.other_bend { Elbow::CounterClockwise } else { Elbow::Clockwise };
        let (a, b) = (self.p.base_length, self.p.end_length);
        // Lengths are validated positive and the mouse is finite, so this never fails.
        if let Ok(pose) = solve_two_segment(seg1.position(), a, b, stage.mouse_position(), elbow) {
            pose.apply(seg1, seg0);
        }
        self.arm.show(stage)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        let (base, target) = (self.arm.segments[1].position(), stage.mouse_position());
        vec![Overlay::Segment { from: base, to: target }, Overlay::Marker { at: target }]
    }
}

/// CosinesOtherBend: Cosines with every angle subtracted: segment1 at `D − B` and segment0 at
/// `E = D − B + π − C`, the mirror-image solution, so the elbow bends the other way.
pub struct CosinesOtherBend;

impl Variant for CosinesOtherBend {
    type Base = Cosines;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch14-cosines-other-bend",
        "CosinesOtherBend",
        14,
        "Cosines with the joint bending the other way",
    )
    .mouse("move the mouse: the arm's tip goes to it, the elbow bending the other way");
    const PARAMS: CosinesParams = CosinesParams { other_bend: true, ..CosinesParams::BOOK };
}
