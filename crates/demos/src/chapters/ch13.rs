//! Chapter 13, forward kinematics: making things walk.

use crate::helpers::{place_segment, segment_sprite};
use crate::registry::{BookDemo, DemoInfo, DemoResult, Overlay};
use crate::slider::SimpleSlider;
use kinetica_core::geom::Point;
use kinetica_core::kinematics::{GRAVITY, ParamRange, WalkParams, Walker};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

const SPEED: ParamRange = WalkParams::SPEED;
const THIGH_RANGE: ParamRange = WalkParams::THIGH_RANGE;
const THIGH_BASE: ParamRange = WalkParams::THIGH_BASE;
const CALF_RANGE: ParamRange = WalkParams::CALF_RANGE;
const CALF_OFFSET: ParamRange = WalkParams::CALF_OFFSET;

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
        (w.floor, w.stage_width) = (stage.stage_height(), stage.stage_width());
        w.step();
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
