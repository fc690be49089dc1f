//! Chapter 17, backface culling and 3D lighting: chapter 16's ExtrudedA with the `Triangle`
//! class grown in three steps (culling, depth sorting, flat lighting).

use super::ch16::{ExtrudedA, SolidParams, spin_and_draw, spin_overlays};
use crate::Overlay;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Variant};
use kinetica_core::Stage;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::models::{self, ExtrudedAPalette};
use kinetica_core::three::{Light, Mesh, RenderOptions};

/// ExtrudedA with backface culling (the third `Triangle`): a triangle whose screen corners
/// run counter-clockwise (`cax·bcy > cay·bcx`) is skipped, the rest filled opaque in the
/// chapter 16 colours, still in array order, so while the A turns some far faces (a leg's
/// inner side, the hole's walls) paint over near ones.
pub struct ExtrudedACulling;

impl Variant for ExtrudedACulling {
    type Base = ExtrudedA;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch17-extruded-a-culling",
        "ExtrudedACulling",
        17,
        "Backface culling; array order still lets far faces cover near ones",
    )
    .mouse("move the mouse away from the centre to spin the A");
    const PARAMS: SolidParams = SolidParams { alpha: 1.0, cull: true, ..SolidParams::BOOK };
}

/// ExtrudedA with culling and a depth sort (the fourth `Triangle`): each frame, after
/// rotating, the triangles are sorted by depth, the minimum z of their corners, largest
/// first (a stable sort, so ties keep array order), then the front faces are filled opaque
/// in that order: a solid A.
pub struct ExtrudedADepthSort;

impl Variant for ExtrudedADepthSort {
    type Base = ExtrudedA;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch17-extruded-a-depth-sort",
        "ExtrudedADepthSort",
        17,
        "Culling plus a depth sort each frame: a solid render",
    )
    .mouse("move the mouse away from the centre to spin the A");
    const PARAMS: SolidParams =
        SolidParams { alpha: 1.0, cull: true, depth_sort: true, ..SolidParams::BOOK };
}

crate::params! {
    /// ExtrudedALighting's constant.
    pub struct LightingParams {
        /// The light's brightness, 0 to 1.
        pub brightness: f64 = 1.0 => live("Light brightness", 0.0, 1.0, 0.05);
    }
}

/// ExtrudedA, the chapter's final version (Triangle v5): the extruded letter A spins with
/// the mouse; back faces are culled, the rest sorted farthest first by their minimum z and
/// filled opaque in their colour scaled by a flat light factor from `Light(−100, −100,
/// −100)` at `brightness` 1.
///
/// Book bug: the printed listing colours triangles 31–43 0xc00000 while the prose says every
/// triangle has the same colour; the port follows the prose: all are 0xcccccc. The mouse
/// starts at the stage centre, the vanishing point, so nothing spins until it moves.
#[derive(Debug)]
pub struct ExtrudedALighting {
    /// The model.
    pub model: Mesh,
    /// The light.
    pub light: Light,
    /// The constants.
    pub p: LightingParams,
}

impl BookDemo for ExtrudedALighting {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch17-extruded-a-lighting",
        "ExtrudedALighting",
        17,
        "Culling, depth sort and flat shading from a Light",
    )
    .mouse("move the mouse away from the centre to spin the A");
    type Params = LightingParams;

    fn new(stage: &mut Stage<Self>, p: LightingParams) -> DemoResult<Self> {
        let mut model = models::extruded_a(ExtrudedAPalette::Uniform);
        model.set_vanishing_point(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        Ok(ExtrudedALighting { model, light: Light::default(), p })
    }

    fn params_mut(&mut self) -> Option<&mut LightingParams> {
        Some(&mut self.p)
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        self.light.set_brightness(self.p.brightness);
        let light = Some(&self.light);
        spin_and_draw(stage, &mut self.model, light, RenderOptions::default(), 1.0, false)
    }

    fn overlays(&self, stage: &Stage<Self>) -> Vec<Overlay> {
        spin_overlays(stage)
    }
}
