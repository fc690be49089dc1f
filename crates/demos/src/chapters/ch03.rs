//! Chapter 3, trigonometry for animation.

use crate::helpers::arrow;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Variant};
use kinetica_core::geom::Point;
use kinetica_core::motion::trig::rotation_to;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

crate::params! {
    /// RotateToMouse's flag for its variant.
    pub struct RotateToMouseParams {
        /// Use `Math.atan(dy / dx)` instead of `Math.atan2(dy, dx)`.
        pub atan: bool = false;
    }
}

/// RotateToMouse: the Arrow at the stage centre turns every frame to point at the mouse,
/// `rotation = atan2(dy, dx) · 180 / π`.
#[derive(Debug)]
pub struct RotateToMouse {
    /// The arrow.
    pub arrow: ObjectId,
    /// The constants.
    pub p: RotateToMouseParams,
}

impl BookDemo for RotateToMouse {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-rotate-to-mouse",
        "RotateToMouse",
        3,
        "Arrow at the centre turns to point at the mouse (atan2)",
    )
    .mouse("move the mouse");
    type Params = RotateToMouseParams;

    fn new(stage: &mut Stage<Self>, p: RotateToMouseParams) -> DemoResult<Self> {
        let arrow = arrow(stage)?;
        let (w, h) = (stage.stage_width(), stage.stage_height());
        stage.get_mut(arrow)?.set_position(w / 2.0, h / 2.0);
        Ok(RotateToMouse { arrow, p })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let mouse = stage.mouse_position();
        let a = stage.get_mut(self.arrow)?;
        let (dx, dy) = (mouse.x - a.x(), mouse.y - a.y());
        let rotation = if self.p.atan {
            (dy / dx).atan().to_degrees()
        } else {
            rotation_to(Point::new(a.x(), a.y()), mouse)
        };
        a.set_rotation(rotation);
        Ok(())
    }
}

/// RotateToMouse with `Math.atan(dy / dx)` (the book's warning): the ratio forgets which
/// side the mouse is on, so with the mouse left of the arrow it points directly away.
pub struct RotateToMouseAtan;

impl Variant for RotateToMouseAtan {
    type Base = RotateToMouse;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch03-rotate-to-mouse-atan",
        "RotateToMouseAtan",
        3,
        "Math.atan(dy/dx) version: points away when the mouse is left",
    )
    .mouse("move the mouse to the left of the arrow");
    const PARAMS: RotateToMouseParams = RotateToMouseParams { atan: true };
}
