//! Chapter 17, backface culling and 3D lighting.

use crate::helpers::draw_faces;
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::Stage;
use kinetica_core::geom::Point;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::models::{self, ExtrudedAPalette};
use kinetica_core::three::{Light, Mesh, RenderOptions, spin_from_mouse};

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
/// triangle has the same colour; as the spec recommends (P18) all are 0xcccccc. The mouse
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
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let (angle_x, angle_y) = spin_from_mouse(stage.mouse_position(), vp);
        self.model.rotate_x(angle_x);
        self.model.rotate_y(angle_y);
        self.light.set_brightness(self.p.brightness);
        let faces = self.model.render(Some(&self.light), RenderOptions::default());
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        draw_faces(g, &faces, 1.0);
        Ok(())
    }
}
