//! Chapter 3, trigonometry for animation.

use crate::helpers::arrow;
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::geom::Point;
use kinetica_core::motion::trig::rotation_to;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// RotateToMouse: the Arrow at the stage centre turns every frame to point at the mouse,
/// `rotation = atan2(dy, dx) · 180 / π`.
#[derive(Debug)]
pub struct RotateToMouse {
    /// The arrow.
    pub arrow: ObjectId,
}

impl BookDemo for RotateToMouse {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-rotate-to-mouse",
        "RotateToMouse",
        3,
        "Arrow at the centre turns to point at the mouse (atan2)",
    )
    .mouse("move the mouse");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let arrow = arrow(stage)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(arrow)?.set_position(w / 2.0, h / 2.0);
        Ok(RotateToMouse { arrow })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let a = stage.get_mut(self.arrow)?;
        a.set_rotation(rotation_to(Point::new(a.x(), a.y()), mouse));
        Ok(())
    }
}
