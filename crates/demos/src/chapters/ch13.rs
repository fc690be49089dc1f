//! Chapter 13, forward kinematics: making things walk.

use crate::helpers::{place_segment, place_segments, segment_sprite, segment_sprites};
use crate::params::Param;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay, Variant};
use crate::slider::SimpleSlider;
use kinetica_core::geom::Point;
use kinetica_core::kinematics::{
    GRAVITY, JointMode, Leg, ParamRange, Segment, WALK_PHASE, WalkParams, Walker, pose_chain,
};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{DisplayError, ObjectId, Stage};
use std::f64::consts::{FRAC_PI_2, TAU};

const SPEED: ParamRange = WalkParams::SPEED;
const THIGH_RANGE: ParamRange = WalkParams::THIGH_RANGE;
const THIGH_BASE: ParamRange = WalkParams::THIGH_BASE;
const CALF_RANGE: ParamRange = WalkParams::CALF_RANGE;
const CALF_OFFSET: ParamRange = WalkParams::CALF_OFFSET;

/// On-stage sliders for `params`, the first at (x, y), each 20 px right of the one before.
fn sliders<D: BookDemo>(
    stage: &mut Stage<D>,
    params: &[Param<D::Params>],
    p: &D::Params,
    x: f64,
    y: f64,
) -> Result<Vec<SimpleSlider>, DisplayError> {
    let at = |i: usize| x + 20.0 * i as f64;
    params
        .iter()
        .enumerate()
        .map(|(i, &param)| SimpleSlider::new(stage, param, p, at(i), y))
        .collect()
}

/// A marker on each segment's end pin.
fn pin_markers(segs: &[Segment]) -> Vec<Overlay> {
    segs.iter().map(|s| Overlay::Marker { at: s.pin() }).collect()
}

crate::params! {
    /// SingleSegment's slider, and SegmentSizes' flag.
    pub struct SingleSegmentParams {
        /// The segment's rotation, degrees: the book's `SimpleSlider(−90, 90, 0)`.
        pub rotation: f64 = 0.0 => live("Rotation", -90.0, 90.0, 1.0);
        /// Figure 13-1's three segment sizes, without a slider.
        pub sizes: bool = false;
    }
}

/// SingleSegment: a `Segment(100, 20)` with its left pin at (100, 100) and a
/// `SimpleSlider(−90, 90, 0)` at (300, 20); dragging the slider sets the segment's rotation,
/// which pivots on that pin.
///
/// Here and in the other slider demos of this chapter the pose is set from the slider values
/// every frame rather than only in the slider's CHANGE handler, so the sandbox's panel moves
/// it too; until a slider moves, both give the pose the listing's `init()` builds.
#[derive(Debug)]
pub struct SingleSegment {
    /// The segments (one; three for SegmentSizes).
    pub segs: Vec<Segment>,
    /// Their sprites.
    pub ids: Vec<ObjectId>,
    /// The slider (none for SegmentSizes).
    pub sliders: Vec<SimpleSlider>,
    /// The slider value.
    pub p: SingleSegmentParams,
}

impl BookDemo for SingleSegment {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-single-segment",
        "SingleSegment",
        13,
        "A slider sets one segment's rotation",
    )
    .mouse("drag the slider's handle: the segment turns about its left pin");
    type Params = SingleSegmentParams;

    fn new(stage: &mut Stage<Self>, p: SingleSegmentParams) -> DemoResult<Self> {
        let segs = if p.sizes {
            let sizes = [(100.0, 20.0, 50.0), (200.0, 10.0, 80.0), (80.0, 40.0, 120.0)];
            sizes.map(|(w, h, y)| Segment::new(w, h).at(100.0, y)).to_vec()
        } else {
            vec![Segment::new(100.0, 20.0).at(100.0, 100.0)]
        };
        let ids = segment_sprites(stage, &segs)?;
        let sliders = if p.sizes {
            Vec::new()
        } else {
            sliders(stage, &[SingleSegmentParams::rotation()], &p, 300.0, 20.0)?
        };
        Ok(SingleSegment { segs, ids, sliders, p })
    }

    fn params_mut(&mut self) -> Option<&mut SingleSegmentParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        for seg in &mut self.segs {
            seg.set_rotation(self.p.rotation);
        }
        Ok(place_segments(stage, &self.ids, &self.segs)?)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.segs)
    }
}

/// SegmentSizes (Figure 13-1): `Segment(100, 20)`, `Segment(200, 10)` and `Segment(80, 40)`,
/// all at x = 100 (y = 50, 80, 120). Their left pins line up; their left edges do not, as each
/// body reaches half its height beyond the pin. The book's snippet has no slider; the port's
/// panel `rotation` turns all three about those pins.
pub struct SegmentSizes;

impl Variant for SegmentSizes {
    type Base = SingleSegment;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-segment-sizes",
        "SegmentSizes",
        13,
        "Fig 13-1: three segment sizes; pins line up, left edges don't",
    );
    const PARAMS: SingleSegmentParams =
        SingleSegmentParams { sizes: true, ..SingleSegmentParams::BOOK };
}

/// Two `Segment(100, 20)`s, the second on the first's end pin, with their sprites: the arm of
/// TwoSegments and TwoSegments2 (pivot at (100, 100)) and the leg of Walking1–3 (at
/// (200, 200)).
#[derive(Debug)]
pub struct Arm {
    /// `segment0`, `segment1`.
    pub segs: [Segment; 2],
    /// Their sprites.
    pub ids: Vec<ObjectId>,
}

impl Arm {
    fn new<S>(stage: &mut Stage<S>, x: f64, y: f64) -> Result<Arm, DisplayError> {
        let mut segs = [Segment::new(100.0, 20.0).at(x, y), Segment::new(100.0, 20.0)];
        segs[1].set_position(segs[0].pin());
        Ok(Arm { ids: segment_sprites(stage, &segs)?, segs })
    }

    /// Sets both rotations (the second's added to the first's when `mode` is relative), pins
    /// segment 1 to segment 0 and moves the sprites.
    fn pose<S>(
        &mut self,
        stage: &mut Stage<S>,
        angles: [f64; 2],
        mode: JointMode,
    ) -> ListenerResult {
        pose_chain(&mut self.segs, &angles, mode)?;
        Ok(place_segments(stage, &self.ids, &self.segs)?)
    }
}

crate::params! {
    /// TwoSegments' sliders.
    pub struct TwoSegmentsParams {
        /// `segment0.rotation`, degrees: `slider0 = SimpleSlider(−90, 90, 0)`.
        pub angle0: f64 = 0.0 => live("Segment 0 rotation", -90.0, 90.0, 1.0);
        /// `segment1.rotation`, degrees, on its own: `slider1 = SimpleSlider(−90, 90, 0)`.
        pub angle1: f64 = 0.0 => live("Segment 1 rotation", -90.0, 90.0, 1.0);
    }
}

/// TwoSegments: `segment0` at (100, 100) and `segment1` on its end pin, both `Segment(100, 20)`;
/// `slider0` at (320, 20) and `slider1` at (340, 20), both (−90, 90, 0), set their rotations
/// **absolutely**, then segment 1 is re-pinned. Segment 1 follows segment 0's end but keeps
/// its own angle, as if gyro-stabilised.
#[derive(Debug)]
pub struct TwoSegments {
    /// The segments.
    pub arm: Arm,
    /// `slider0`, `slider1`.
    pub sliders: Vec<SimpleSlider>,
    /// The slider values.
    pub p: TwoSegmentsParams,
}

impl BookDemo for TwoSegments {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-two-segments",
        "TwoSegments",
        13,
        "Two segments with absolute rotations (\"gyro-stabilised\" look)",
    )
    .mouse("drag the two sliders: each sets one segment's own rotation");
    type Params = TwoSegmentsParams;

    fn new(stage: &mut Stage<Self>, p: TwoSegmentsParams) -> DemoResult<Self> {
        let arm = Arm::new(stage, 100.0, 100.0)?;
        let params = [TwoSegmentsParams::angle0(), TwoSegmentsParams::angle1()];
        Ok(TwoSegments { arm, sliders: sliders(stage, &params, &p, 320.0, 20.0)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut TwoSegmentsParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.arm.pose(stage, [self.p.angle0, self.p.angle1], JointMode::Absolute)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.arm.segs)
    }
}

crate::params! {
    /// TwoSegments2's sliders and its elbow-limit flag.
    pub struct TwoSegments2Params {
        /// `segment0.rotation`, degrees: `slider0 = SimpleSlider(−90, 90, 0)`.
        pub shoulder: f64 = 0.0 => live("Shoulder", -90.0, 90.0, 1.0);
        /// The elbow, degrees, added to segment 0's rotation. The on-stage `slider1` spans
        /// (−90, 90), or (−160, 0) with `elbow_limit`; the panel spans both.
        pub elbow: f64 = 0.0 => live("Elbow", -160.0, 90.0, 1.0);
        /// `slider1 = SimpleSlider(−160, 0, 0)`: the elbow bends one way only.
        pub elbow_limit: bool = false;
    }
}

/// TwoSegments2: TwoSegments' arm and sliders, but `segment1.rotation = segment0.rotation +
/// slider1.value`: the second segment turns **with** the first, like a forearm on an upper
/// arm, and its slider is the elbow.
#[derive(Debug)]
pub struct TwoSegments2 {
    /// The segments.
    pub arm: Arm,
    /// `slider0`, `slider1`.
    pub sliders: Vec<SimpleSlider>,
    /// The slider values.
    pub p: TwoSegments2Params,
}

impl BookDemo for TwoSegments2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-two-segments2",
        "TwoSegments2",
        13,
        "Second segment's rotation relative to the first (arm-like)",
    )
    .mouse("drag the sliders: shoulder (left) and elbow (right)");
    type Params = TwoSegments2Params;

    fn new(stage: &mut Stage<Self>, p: TwoSegments2Params) -> DemoResult<Self> {
        let arm = Arm::new(stage, 100.0, 100.0)?;
        let mut elbow = TwoSegments2Params::elbow();
        (elbow.spec.min, elbow.spec.max) =
            if p.elbow_limit { (-160.0, 0.0) } else { (-90.0, 90.0) };
        let params = [TwoSegments2Params::shoulder(), elbow];
        Ok(TwoSegments2 { arm, sliders: sliders(stage, &params, &p, 320.0, 20.0)?, p })
    }

    fn params_mut(&mut self) -> Option<&mut TwoSegments2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.arm.pose(stage, [self.p.shoulder, self.p.elbow], JointMode::Relative)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.arm.segs)
    }
}

/// TwoSegments2 with the book's elbow limit, `slider1 = SimpleSlider(−160, 0, 0)`: the
/// handle starts at the top (0) and the elbow only bends one way, like a real one.
pub struct TwoSegments2ElbowLimit;

impl Variant for TwoSegments2ElbowLimit {
    type Base = TwoSegments2;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-two-segments2-elbow-limit",
        "TwoSegments2ElbowLimit",
        13,
        "TwoSegments2 with the elbow slider limited to -160..0",
    )
    .mouse("drag the sliders: shoulder (left) and elbow, −160 to 0 (right)");
    const PARAMS: TwoSegments2Params =
        TwoSegments2Params { elbow_limit: true, ..TwoSegments2Params::BOOK };
}

crate::params! {
    /// Walking1's constants.
    pub struct Walking1Params {
        /// Added to `cycle` each frame, radians.
        pub speed: f64 = 0.05 => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// Swing of both joints, degrees.
        pub range: f64 = 90.0 => live("Range", 0.0, 180.0, 1.0);
    }
}

/// Walking1: TwoSegments2's arm (two `Segment(100, 20)`s) pivoting at (200, 200), driven by a
/// sine instead of sliders. Each frame `cycle += speed` (0.05) **first**, then
/// `angle = sin(cycle)·range` (90) is both segment 0's rotation and the joint angle added to
/// it for segment 1.
#[derive(Debug)]
pub struct Walking1 {
    /// The segments.
    pub arm: Arm,
    /// `cycle`, radians.
    pub cycle: f64,
    /// The constants.
    pub p: Walking1Params,
}

impl BookDemo for Walking1 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-walking1",
        "Walking1",
        13,
        "A sine drives both joints with the same angle",
    );
    type Params = Walking1Params;

    fn new(stage: &mut Stage<Self>, p: Walking1Params) -> DemoResult<Self> {
        Ok(Walking1 { arm: Arm::new(stage, 200.0, 200.0)?, cycle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Walking1Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.cycle += self.p.speed;
        let angle = self.cycle.sin() * self.p.range;
        self.arm.pose(stage, [angle, angle], JointMode::Relative)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.arm.segs)
    }
}

crate::params! {
    /// Walking2's constants.
    pub struct Walking2Params {
        /// Added to `cycle` each frame, radians.
        pub speed: f64 = 0.05 => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// Thigh swing, degrees.
        pub thigh_range: f64 = 45.0
            => live("Thigh range", THIGH_RANGE.min, THIGH_RANGE.max, 1.0);
        /// Thigh centre angle, degrees (90 hangs straight down).
        pub thigh_base: f64 = 90.0 => live("Thigh base", THIGH_BASE.min, THIGH_BASE.max, 1.0);
        /// Half the knee's bend, degrees: the knee bends 0 to twice this.
        pub calf_range: f64 = 45.0 => live("Calf range", CALF_RANGE.min, CALF_RANGE.max, 1.0);
    }
}

/// Walking2: Walking1's leg turned into a leg. Each frame `cycle += speed` (0.05) first,
/// then the thigh is at `sin(cycle)·thigh_range + thigh_base` (45, 90: hanging down, swinging
/// ±45°) and the knee at `sin(cycle)·calf_range + calf_range` (45: 0 to 90°, one way only),
/// both joints in step.
#[derive(Debug)]
pub struct Walking2 {
    /// Thigh and calf.
    pub arm: Arm,
    /// `cycle`, radians.
    pub cycle: f64,
    /// The constants.
    pub p: Walking2Params,
}

impl BookDemo for Walking2 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-walking2",
        "Walking2",
        13,
        "Leg-like: the thigh hangs down and the knee bends one way",
    );
    type Params = Walking2Params;

    fn new(stage: &mut Stage<Self>, p: Walking2Params) -> DemoResult<Self> {
        Ok(Walking2 { arm: Arm::new(stage, 200.0, 200.0)?, cycle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Walking2Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        let gait = WalkParams {
            speed: p.speed,
            thigh_range: p.thigh_range,
            thigh_base: p.thigh_base,
            calf_range: p.calf_range,
            calf_offset: 0.0,
        };
        self.cycle += p.speed;
        let c = self.cycle;
        self.arm.pose(stage, [gait.thigh_angle(c), gait.calf_angle(c)], JointMode::Relative)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.arm.segs)
    }
}

crate::params! {
    /// Walking3's constants.
    pub struct Walking3Params {
        /// Added to `cycle` each frame, radians.
        pub speed: f64 = 0.05 => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// Thigh swing, degrees.
        pub thigh_range: f64 = 45.0
            => live("Thigh range", THIGH_RANGE.min, THIGH_RANGE.max, 1.0);
        /// Thigh centre angle, degrees.
        pub thigh_base: f64 = 90.0 => live("Thigh base", THIGH_BASE.min, THIGH_BASE.max, 1.0);
        /// Half the knee's bend, degrees.
        pub calf_range: f64 = 45.0 => live("Calf range", CALF_RANGE.min, CALF_RANGE.max, 1.0);
        /// The knee's phase relative to the thigh, radians (the book's `offset`).
        pub offset: f64 = -FRAC_PI_2
            => live("Calf offset", CALF_OFFSET.min, CALF_OFFSET.max, 0.01);
    }
}

/// Walking3: Walking2 with the knee a quarter cycle behind the thigh,
/// `sin(cycle + offset)·calf_range + calf_range` with `offset = −π/2` (the book suggests
/// trying −1.7 or −1.3, and keeping it within ±π). `cycle += speed` (0.05) still comes first.
#[derive(Debug)]
pub struct Walking3 {
    /// Thigh and calf.
    pub arm: Arm,
    /// `cycle`, radians.
    pub cycle: f64,
    /// The constants.
    pub p: Walking3Params,
}

impl BookDemo for Walking3 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-walking3",
        "Walking3",
        13,
        "Calf phase-shifted from the thigh by -π/2",
    );
    type Params = Walking3Params;

    fn new(stage: &mut Stage<Self>, p: Walking3Params) -> DemoResult<Self> {
        Ok(Walking3 { arm: Arm::new(stage, 200.0, 200.0)?, cycle: 0.0, p })
    }

    fn params_mut(&mut self) -> Option<&mut Walking3Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        let gait = WalkParams {
            speed: p.speed,
            thigh_range: p.thigh_range,
            thigh_base: p.thigh_base,
            calf_range: p.calf_range,
            calf_offset: p.offset,
        };
        self.cycle += p.speed;
        let c = self.cycle;
        self.arm.pose(stage, [gait.thigh_angle(c), gait.calf_angle(c)], JointMode::Relative)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        pin_markers(&self.arm.segs)
    }
}

/// Thigh 0, calf 0, thigh 1, calf 1: the listings' `segment0` to `segment3`.
fn leg_segments(legs: &[Leg; 2]) -> [Segment; 4] {
    [legs[0].thigh, legs[0].calf, legs[1].thigh, legs[1].calf]
}

/// Two legs hanging from one hip at (200, 100), with their sprites and the walk cycle:
/// Walking4, Walking5 and RealWalk's first stage.
#[derive(Debug)]
pub struct Legs {
    /// Front and back leg.
    pub legs: [Leg; 2],
    /// Sprites of `segment0` to `segment3`.
    pub ids: Vec<ObjectId>,
    /// `cycle`, radians.
    pub cycle: f64,
}

impl Legs {
    fn new<S>(stage: &mut Stage<S>, thigh: Segment, calf: Segment) -> Result<Legs, DisplayError> {
        let leg = Leg::new(thigh, calf, Point::new(200.0, 100.0));
        let legs = [leg, leg];
        Ok(Legs { ids: segment_sprites(stage, &leg_segments(&legs))?, legs, cycle: 0.0 })
    }

    /// `walk(segment0, segment1, cycle)`, `walk(segment2, segment3, cycle + phase)`, then
    /// `cycle += speed`: the pose uses the cycle from **before** the advance.
    fn step<S>(&mut self, stage: &mut Stage<S>, gait: &WalkParams, phase: f64) -> ListenerResult {
        self.legs[0].walk(self.cycle, gait);
        self.legs[1].walk(self.cycle + phase, gait);
        self.cycle += gait.speed;
        Ok(place_segments(stage, &self.ids, &leg_segments(&self.legs))?)
    }

    /// Each foot and how far it moved in the last frame.
    fn overlays(&self) -> Vec<Overlay> {
        let foot = |l: &Leg| Overlay::Velocity {
            at: l.foot(),
            velocity: Point::new(l.calf.vx, l.calf.vy),
        };
        self.legs.iter().map(foot).collect()
    }
}

crate::params! {
    /// Walking4's constants (Walking4Gallop's phase).
    pub struct Walking4Params {
        /// Added to `cycle` each frame, radians.
        pub speed: f64 = 0.05 => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// The knee's phase relative to the thigh, radians.
        pub offset: f64 = -FRAC_PI_2
            => live("Calf offset", CALF_OFFSET.min, CALF_OFFSET.max, 0.01);
        /// The second leg's phase relative to the first, radians: π walks, π/2 gallops.
        pub leg_phase: f64 = WALK_PHASE => live("Second leg phase", 0.0, TAU, 0.01);
    }
}

/// Walking4: two of Walking3's legs from one hip, the second `leg_phase` = π (half a cycle)
/// behind the first, so one swings forward while the other swings back: a walk cycle.
/// `walk(segA, segB, cyc)` poses a leg with Walking3's angles (thigh `sin(cyc)·45 + 90`, knee
/// `sin(cyc + offset)·45 + 45`, `offset` −π/2); each frame both legs are posed, **then**
/// `cycle += speed` (0.05).
///
/// The book gives neither the sizes nor the hip of this listing, only that the thighs are a
/// bit larger than the calves; the port uses Walking5's: thighs `Segment(100, 30)`, calves
/// `Segment(100, 20)`, hips at (200, 100).
#[derive(Debug)]
pub struct Walking4 {
    /// The legs and the cycle.
    pub legs: Legs,
    /// The constants.
    pub p: Walking4Params,
}

impl BookDemo for Walking4 {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-walking4",
        "Walking4",
        13,
        "Two legs half a cycle apart: a walk cycle",
    );
    type Params = Walking4Params;

    fn new(stage: &mut Stage<Self>, p: Walking4Params) -> DemoResult<Self> {
        let legs = Legs::new(stage, Segment::new(100.0, 30.0), Segment::new(100.0, 20.0))?;
        Ok(Walking4 { legs, p })
    }

    fn params_mut(&mut self) -> Option<&mut Walking4Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let p = self.p;
        let gait = WalkParams {
            speed: p.speed,
            calf_offset: p.offset,
            thigh_range: 45.0,
            thigh_base: 90.0,
            calf_range: 45.0,
        };
        self.legs.step(stage, &gait, p.leg_phase)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        self.legs.overlays()
    }
}

/// Walking4 with the second leg a quarter cycle behind instead of half, `cycle + π/2`: the
/// book's "looks a lot more like a gallop than a walk or run".
pub struct Walking4Gallop;

impl Variant for Walking4Gallop {
    type Base = Walking4;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-walking4-gallop",
        "Walking4Gallop",
        13,
        "Second leg offset by π/2 instead of π: a gallop",
    );
    const PARAMS: Walking4Params = Walking4Params { leg_phase: FRAC_PI_2, ..Walking4Params::BOOK };
}

crate::params! {
    /// Walking5's five sliders (Table 13-1), and RealWalkStageA's size flag.
    pub struct Walking5Params {
        /// Cycle advance per frame.
        pub speed: f64 = SPEED.default => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// Thigh swing, degrees.
        pub thigh_range: f64 = THIGH_RANGE.default
            => live("Thigh range", THIGH_RANGE.min, THIGH_RANGE.max, 1.0);
        /// Thigh centre angle, degrees.
        pub thigh_base: f64 = THIGH_BASE.default
            => live("Thigh base", THIGH_BASE.min, THIGH_BASE.max, 1.0);
        /// Calf swing, degrees.
        pub calf_range: f64 = CALF_RANGE.default
            => live("Calf range", CALF_RANGE.min, CALF_RANGE.max, 1.0);
        /// Calf phase lag, radians.
        pub calf_offset: f64 = CALF_OFFSET.default
            => live("Calf offset", CALF_OFFSET.min, CALF_OFFSET.max, 0.01);
        /// RealWalk's half-size segments: thighs `Segment(50, 15)`, calves `Segment(50, 10)`.
        pub half: bool = false;
    }
}

impl Walking5Params {
    /// The gait the sliders describe.
    pub fn gait(&self) -> WalkParams {
        WalkParams {
            speed: self.speed,
            thigh_range: self.thigh_range,
            thigh_base: self.thigh_base,
            calf_range: self.calf_range,
            calf_offset: self.calf_offset,
        }
    }
}

/// Walking5: Walking4's legs (thighs `Segment(100, 30)`, calves `Segment(100, 20)`, hips at
/// (200, 100), the second leg half a cycle behind) with the walk tuned by Table 13-1's five
/// on-stage `SimpleSlider`s at x = 10, 30, 50, 70, 90, y = 10: speed (0 to 0.3, 0.12), thigh
/// range (0 to 90, 45), thigh base (0 to 180, 90), calf range (0 to 90, 45) and calf offset
/// (−3.14 to 3.14, −1.57). Thigh `sin(cyc)·thigh range + thigh base`, knee
/// `sin(cyc + calf offset)·calf range + calf range`; both legs posed, then
/// `cycle += speed`.
#[derive(Debug)]
pub struct Walking5 {
    /// The legs and the cycle.
    pub legs: Legs,
    /// The sliders, in parameter order.
    pub sliders: Vec<SimpleSlider>,
    /// The slider values.
    pub p: Walking5Params,
}

impl BookDemo for Walking5 {
    const INFO: &'static DemoInfo =
        &DemoInfo::new("ch13-walking5", "Walking5", 13, "Walk cycle tuned by five sliders")
            .mouse("drag the sliders: speed, thigh range, thigh base, calf range, calf offset");
    type Params = Walking5Params;

    fn new(stage: &mut Stage<Self>, p: Walking5Params) -> DemoResult<Self> {
        let (thigh, calf) = if p.half {
            (Segment::new(50.0, 15.0), Segment::new(50.0, 10.0))
        } else {
            (Segment::new(100.0, 30.0), Segment::new(100.0, 20.0))
        };
        let legs = Legs::new(stage, thigh, calf)?;
        let sliders = sliders(stage, <Walking5Params as crate::Params>::LIST, &p, 10.0, 10.0)?;
        Ok(Walking5 { legs, sliders, p })
    }

    fn params_mut(&mut self) -> Option<&mut Walking5Params> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.legs.step(stage, &self.p.gait(), WALK_PHASE)
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        self.legs.overlays()
    }
}

/// RealWalk's first stage: Walking5 with every segment half size (thighs `Segment(50, 15)`,
/// calves `Segment(50, 10)`, hips still at (200, 100)) to leave room to walk about. The body's
/// `vx` and `vy` are declared but nothing uses them yet: "a miniature, working version of the
/// previous file".
pub struct RealWalkStageA;

impl Variant for RealWalkStageA {
    type Base = Walking5;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk-stage-a",
        "RealWalkStageA",
        13,
        "Half-size legs plus body vx/vy: a miniature working version",
    )
    .mouse("drag the sliders: speed, thigh range, thigh base, calf range, calf offset");
    const PARAMS: Walking5Params = Walking5Params { half: true, ..Walking5Params::BOOK };
}

crate::params! {
    /// The six sliders of RealWalk (Table 13-1 plus gravity), with the book's ranges.
    pub struct RealWalkParams {
        /// Cycle advance per frame.
        pub speed: f64 = SPEED.default => live("Speed", SPEED.min, SPEED.max, 0.01);
        /// Thigh swing, degrees.
        pub thigh_range: f64 = THIGH_RANGE.default
            => live("Thigh range", THIGH_RANGE.min, THIGH_RANGE.max, 1.0);
        /// Thigh centre angle, degrees.
        pub thigh_base: f64 = THIGH_BASE.default
            => live("Thigh base", THIGH_BASE.min, THIGH_BASE.max, 1.0);
        /// Calf swing, degrees.
        pub calf_range: f64 = CALF_RANGE.default
            => live("Calf range", CALF_RANGE.min, CALF_RANGE.max, 1.0);
        /// Calf phase lag, radians.
        pub calf_offset: f64 = CALF_OFFSET.default
            => live("Calf offset", CALF_OFFSET.min, CALF_OFFSET.max, 0.01);
        /// Added to vy each frame.
        pub gravity: f64 = GRAVITY.default => live("Gravity", GRAVITY.min, GRAVITY.max, 0.01);
        /// `checkFloor`: a calf below the floor lifts the body back onto it (stage C on).
        pub floor: bool = true;
        /// The foot's velocity pushes the body on a floor contact (stage D on).
        pub thrust: bool = true;
        /// `checkWalls`: wrap 100 px beyond the side edges (the final RealWalk only).
        pub wrap: bool = true;
    }
}

/// RealWalk: two half-size legs (thighs `Segment(50, 15)`, calves `Segment(50, 10)`, hips at
/// (200, 100)) that fall under gravity, push off the floor (the stage bottom) with their
/// feet and wrap 100 px beyond the side edges: they really walk. Frame order: gravity and
/// body motion, both legs posed (the second half a cycle behind), `cycle += speed`, each
/// calf's `getBounds` bottom checked against the floor, then the wrap.
///
/// The book's six on-stage `SimpleSlider`s sit across the top at x = 10, 30 … 110, y = 10
/// (speed, thigh range, thigh base, calf range, calf offset, gravity), bound to the
/// parameters.
#[derive(Debug)]
pub struct RealWalk {
    /// The physics and gait.
    pub walker: Walker,
    /// Sprites: thigh 0, calf 0, thigh 1, calf 1.
    pub ids: [ObjectId; 4],
    /// The sliders, in parameter order.
    pub sliders: Vec<SimpleSlider>,
    /// The slider values.
    pub p: RealWalkParams,
}

impl BookDemo for RealWalk {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk",
        "RealWalk",
        13,
        "Gravity, floor, foot thrust and wrap: the legs really walk",
    )
    .mouse("drag the sliders: speed, thigh range/base, calf range/offset, gravity");
    type Params = RealWalkParams;

    fn new(stage: &mut Stage<Self>, p: RealWalkParams) -> DemoResult<Self> {
        let walker = Walker::new(stage.stage_width(), stage.stage_height());
        let mut ids = [ObjectId::default(); 4];
        let segs = walker.legs.iter().flat_map(|l| [l.thigh, l.calf]);
        for (id, seg) in ids.iter_mut().zip(segs) {
            *id = segment_sprite(stage, &seg)?;
        }
        let mut sliders = Vec::new();
        for (i, &param) in <RealWalkParams as crate::Params>::LIST.iter().enumerate() {
            sliders.push(SimpleSlider::new(stage, param, &p, 10.0 + 20.0 * i as f64, 10.0)?);
        }
        Ok(RealWalk { walker, ids, sliders, p })
    }

    fn params_mut(&mut self) -> Option<&mut RealWalkParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (w, p) = (&mut self.walker, self.p);
        w.params = WalkParams {
            speed: p.speed,
            thigh_range: p.thigh_range,
            thigh_base: p.thigh_base,
            calf_range: p.calf_range,
            calf_offset: p.calf_offset,
        };
        w.gravity = p.gravity;
        let floor = if p.floor { stage.stage_height() } else { f64::INFINITY };
        (w.floor, w.stage_width) = (floor, stage.stage_width());
        let (vx, vy, x) = (w.vx, w.vy, w.legs[0].thigh.x);
        let step = w.step();
        if !p.thrust {
            // The stages before the reaction: only gravity changes the velocity.
            (w.vx, w.vy) = (vx, vy + p.gravity);
        }
        if step.wrapped && !p.wrap {
            // Undo checkWalls: the wrap moved the body by a whole W + 200.
            let jump = w.stage_width + 2.0 * Walker::WRAP_MARGIN;
            let dx = if w.legs[0].thigh.x < x { jump } else { -jump };
            for leg in &mut w.legs {
                (leg.thigh.x, leg.calf.x) = (leg.thigh.x + dx, leg.calf.x + dx);
            }
        }
        let segs = w.legs.iter().flat_map(|l| [l.thigh, l.calf]);
        for (&id, seg) in self.ids.iter().zip(segs) {
            place_segment(stage, id, &seg)?;
        }
        Ok(())
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        let (w, at) = (&self.walker, self.walker.legs[0].thigh.position());
        vec![Overlay::Velocity { at, velocity: Point::new(w.vx, w.vy) }]
    }
}

/// RealWalk's second stage: RealWalkStageA plus the gravity slider (0 to 1, 0.2, at x = 110)
/// and `doVelocity()`, run first each frame: `vy += gravity`, then both thighs move by
/// (vx, vy). Nothing checks the floor yet, so the walking legs fall straight through it.
pub struct RealWalkStageB;

impl Variant for RealWalkStageB {
    type Base = RealWalk;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk-stage-b",
        "RealWalkStageB",
        13,
        "Adds a gravity slider and velocity; the legs fall through the floor",
    )
    .mouse("drag the sliders: speed, thigh range/base, calf range/offset, gravity");
    const PARAMS: RealWalkParams =
        RealWalkParams { floor: false, thrust: false, wrap: false, ..RealWalkParams::BOOK };
}

/// RealWalk's third stage: stage B plus `checkFloor` on both calves after the legs are posed.
/// A calf whose `getBounds` bottom is below the stage bottom lifts all four segments by the
/// overlap, so the legs land and tread on the spot; there is no reaction yet, so `vx` stays 0
/// while gravity keeps growing `vy`.
pub struct RealWalkStageC;

impl Variant for RealWalkStageC {
    type Base = RealWalk;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk-stage-c",
        "RealWalkStageC",
        13,
        "Adds checkFloor repositioning only, with no thrust",
    )
    .mouse("drag the sliders: speed, thigh range/base, calf range/offset, gravity");
    const PARAMS: RealWalkParams =
        RealWalkParams { thrust: false, wrap: false, ..RealWalkParams::BOOK };
}

/// RealWalk's fourth stage: stage C plus the reaction. `walk` records each foot's motion
/// (`segB.vx`, `segB.vy`, the calf pin's displacement) and a floor contact subtracts it from
/// the body's velocity, so the feet push the body along. Without `checkWalls` the legs walk
/// off the screen and never come back.
pub struct RealWalkStageD;

impl Variant for RealWalkStageD {
    type Base = RealWalk;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk-stage-d",
        "RealWalkStageD",
        13,
        "Adds foot-driven thrust; the legs walk off the screen",
    )
    .mouse("drag the sliders: speed, thigh range/base, calf range/offset, gravity");
    const PARAMS: RealWalkParams = RealWalkParams { wrap: false, ..RealWalkParams::BOOK };
}
