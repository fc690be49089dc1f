//! Chapter 13, forward kinematics: making things walk.

use crate::helpers::{place_segment, segment_sprite};
use crate::registry::{BookDemo, DemoInfo, Overlay, ParamSpec};
use kinetica_core::geom::Point;
use kinetica_core::kinematics::{GRAVITY, ParamRange, WalkParams, Walker};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{Demo, ObjectId, Stage};

/// RealWalk: two half-size legs (thighs `Segment(50, 15)`, calves `Segment(50, 10)`, hips at
/// (200, 100)) that fall under gravity, push off the floor (the stage bottom) with their
/// feet and wrap 100 px beyond the side edges: they really walk. Frame order: gravity and
/// body motion, both legs posed (the second half a cycle behind), `cycle += speed`, each
/// calf's `getBounds` bottom checked against the floor, then the wrap.
///
/// The book's six on-stage `SimpleSlider`s are the parameters here, with the same ranges and
/// defaults (speed, thigh range, thigh base, calf range, calf offset, gravity).
#[derive(Debug, Default)]
pub struct RealWalk {
    /// The physics and gait.
    pub walker: Option<Walker>,
    /// Sprites: thigh 0, calf 0, thigh 1, calf 1.
    pub ids: [ObjectId; 4],
    /// The five gait sliders.
    pub params: WalkParams,
    /// The gravity slider.
    pub gravity: f64,
}

impl Demo for RealWalk {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walker = Walker::new(stage.stage_width(), stage.stage_height());
        let segs = walker.legs.iter().flat_map(|l| [l.thigh, l.calf]);
        for (id, seg) in self.ids.iter_mut().zip(segs) {
            *id = segment_sprite(stage, &seg)?;
        }
        self.walker = Some(walker);
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let walker = self.walker.as_mut().ok_or("not started")?;
        (walker.params, walker.gravity) = (self.params, self.gravity);
        (walker.floor, walker.stage_width) = (stage.stage_height(), stage.stage_width());
        walker.step();
        let segs = walker.legs.iter().flat_map(|l| [l.thigh, l.calf]);
        for (&id, seg) in self.ids.iter().zip(segs) {
            place_segment(stage, id, &seg)?;
        }
        Ok(())
    }
}

/// A book slider as a parameter, with the core's range and default.
const fn slider(name: &'static str, label: &'static str, r: ParamRange, step: f64) -> ParamSpec {
    ParamSpec::new(name, label, r.min, r.max, r.default, step)
}

impl BookDemo for RealWalk {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch13-real-walk",
        "RealWalk",
        13,
        "Gravity, floor, foot thrust and wrap: the legs really walk",
    )
    .params(&[
        slider("speed", "Speed", WalkParams::SPEED, 0.01),
        slider("thigh_range", "Thigh range", WalkParams::THIGH_RANGE, 1.0),
        slider("thigh_base", "Thigh base", WalkParams::THIGH_BASE, 1.0),
        slider("calf_range", "Calf range", WalkParams::CALF_RANGE, 1.0),
        slider("calf_offset", "Calf offset", WalkParams::CALF_OFFSET, 0.01),
        slider("gravity", "Gravity", GRAVITY, 0.01),
    ]);

    fn set_param(&mut self, name: &str, value: f64) {
        let p = &mut self.params;
        match name {
            "speed" => p.speed = value,
            "thigh_range" => p.thigh_range = value,
            "thigh_base" => p.thigh_base = value,
            "calf_range" => p.calf_range = value,
            "calf_offset" => p.calf_offset = value,
            "gravity" => self.gravity = value,
            _ => {}
        }
    }

    fn overlays(&self, _stage: &Stage<Self>) -> Vec<Overlay> {
        self.walker.as_ref().map_or_else(Vec::new, |w| {
            let at = w.legs[0].thigh.position();
            vec![Overlay::Velocity { at, velocity: Point::new(w.vx, w.vy) }]
        })
    }
}
