//! Chapter 16, 3D lines and fills.

use crate::helpers::draw_faces;
use crate::registry::{BookDemo, DemoInfo, DemoResult, InputKind};
use kinetica_core::Stage;
use kinetica_core::events::{Event, EventType, Keyboard};
use kinetica_core::geom::Point;
use kinetica_core::stage::ListenerResult;
use kinetica_core::three::models::{self, MODEL_CENTER_Z};
use kinetica_core::three::{Mesh, RenderOptions, spin_from_mouse};

/// CubeMoveCenter (the book's second keyboard version of Cube): the six-colour cube of
/// half-transparent triangles (Triangle v2, no culling) spins with the mouse,
/// `angleX = (mouseY − vpY)·0.001`, `angleY = (mouseX − vpX)·0.001` per frame; the arrow
/// keys move its centre 5 px per press (`setCenter(offsetX, offsetY, 200)`), so it
/// translates while spinning about its own centre.
///
/// Flash's mouse sits at (0, 0) until it first moves, which would spin the cube at once; the
/// registry starts every demo's mouse at the stage centre, the vanishing point: no spin.
#[derive(Debug)]
pub struct CubeMoveCenter {
    /// The cube.
    pub cube: Mesh,
    /// The centre's offset from the vanishing point.
    pub offset: Point,
}

impl BookDemo for CubeMoveCenter {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch16-cube-move-center",
        "CubeMoveCenter",
        16,
        "Arrow keys move setCenter: the cube translates and spins in place",
    )
    .input(InputKind::Both, "mouse spins the cube, arrow keys move it");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let mut cube = models::cube();
        cube.set_vanishing_point(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        Ok(CubeMoveCenter { cube, offset: Point::ZERO })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let cube = &mut self.cube;
        let vp = Point::new(stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let (angle_x, angle_y) = spin_from_mouse(stage.mouse_position(), vp);
        cube.rotate_x(angle_x);
        cube.rotate_y(angle_y);
        let faces = cube.render(None, RenderOptions { cull_back_faces: false, depth_sort: false });
        let root = stage.root();
        let g = stage.graphics(root)?;
        g.clear();
        draw_faces(g, &faces, 0.5);
        Ok(())
    }

    fn on_event(&mut self, _stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        let Some(key) = event.key_data().filter(|_| event.kind() == EventType::KeyDown) else {
            return Ok(());
        };
        match key.key_code {
            Keyboard::LEFT => self.offset.x -= 5.0,
            Keyboard::RIGHT => self.offset.x += 5.0,
            Keyboard::UP => self.offset.y -= 5.0,
            Keyboard::DOWN => self.offset.y += 5.0,
            _ => return Ok(()),
        }
        self.cube.set_center(self.offset.x, self.offset.y, MODEL_CENTER_Z);
        Ok(())
    }
}
