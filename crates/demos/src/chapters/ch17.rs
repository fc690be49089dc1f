//! Chapter 17, backface culling and 3D lighting.

use crate::helpers::draw_faces;
use crate::registry::{BookDemo, DemoInfo, InputKind, ParamSpec};
use kinetica_core::geom::Point;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::models::{self, ExtrudedAPalette};
use kinetica_core::three::{Light, Mesh, RenderOptions, spin_from_mouse};
use kinetica_core::{Demo, Stage};

/// ExtrudedA, the chapter's final version (Triangle v5): the extruded letter A spins with
/// the mouse; back faces are culled, the rest sorted farthest first by their minimum z and
/// filled opaque in their colour scaled by a flat light factor from `Light(−100, −100,
/// −100)` at `brightness` 1.
///
/// Book bug: the printed listing colours triangles 31–43 0xc00000 while the prose says every
/// triangle has the same colour; as the spec recommends (P18) all are 0xcccccc. The mouse
/// starts at the vanishing point (spec P29), so nothing spins until it moves.
#[derive(Debug, Default)]
pub struct ExtrudedALighting {
    /// The model.
    pub model: Option<Mesh>,
    /// The light.
    pub light: Light,
}

impl Demo for ExtrudedALighting {
    fn init(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        stage.set_mouse_position(vp);
        let mut model = models::extruded_a(ExtrudedAPalette::Uniform);
        model.set_vanishing_point(vp.x, vp.y);
        self.model = Some(model);
        Ok(())
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let model = self.model.as_mut().ok_or("not started")?;
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let (angle_x, angle_y) = spin_from_mouse(stage.mouse_position(), vp);
        model.rotate_x(angle_x);
        model.rotate_y(angle_y);
        let faces = model.render(Some(&self.light), RenderOptions::default());
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        draw_faces(g, &faces, 1.0);
        Ok(())
    }
}

impl BookDemo for ExtrudedALighting {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch17-extruded-a-lighting",
        "ExtrudedALighting",
        17,
        "Culling, depth sort and flat shading from a Light",
    )
    .input(InputKind::Mouse, "move the mouse away from the centre to spin the A")
    .params(&[ParamSpec::new("brightness", "Light brightness", 0.0, 1.0, 1.0, 0.05)]);

    fn set_param(&mut self, name: &str, value: f64) {
        if name == "brightness" {
            self.light.set_brightness(value);
        }
    }
}
