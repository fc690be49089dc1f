//! Chapter 18, matrix math: transforms as matrices.

use crate::helpers::sprite;
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::geom::Matrix;
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// SkewXY: a red 100×100 box centred on its registration point; every frame its
/// `transform.matrix` becomes `Matrix(1, skewY, skewX, 1, W/2, H/2)` with
/// `skewX = (mouseX − W/2)·0.01` and `skewY = (mouseY − H/2)·0.01`, a pseudo-3D skew.
#[derive(Debug)]
pub struct SkewXY {
    /// The box.
    pub boxed: ObjectId,
}

impl BookDemo for SkewXY {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch18-skew-xy",
        "SkewXY",
        18,
        "Mouse skews the box on both axes (pseudo-3D look)",
    )
    .mouse("move the mouse away from the centre to skew the box");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let boxed = sprite(stage, |g| {
            g.begin_fill(0xFF0000, 1.0);
            g.draw_rect(-50.0, -50.0, 100.0, 100.0);
            g.end_fill();
        })?;
        Ok(SkewXY { boxed })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let (cx, cy) = (stage.stage_width() / 2.0, stage.stage_height() / 2.0);
        let m = stage.mouse_position();
        let (skew_x, skew_y) = ((m.x - cx) * 0.01, (m.y - cy) * 0.01);
        stage.get_mut(self.boxed)?.set_matrix(Matrix::new(1.0, skew_y, skew_x, 1.0, cx, cy));
        Ok(())
    }
}
