//! Chapter 9, collision detection.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult, Variant};
use kinetica_core::Stage;
use kinetica_core::stage::ListenerResult;

crate::params! {
    /// PointHitTest's flag for its variant.
    pub struct PointHitTestParams {
        /// `hitTestPoint`'s `shapeFlag`: test the shape, not the bounding box.
        pub shape_flag: bool = false;
    }
}

/// PointHitTest: a red ball (r = 40) at the centre traces "hit" every frame the mouse is
/// inside its bounding box (`ball.hitTestPoint(mouseX, mouseY)`), corners included.
#[derive(Debug)]
pub struct PointHitTest {
    /// The ball.
    pub ball: Ball,
    /// The constants.
    pub p: PointHitTestParams,
}

impl BookDemo for PointHitTest {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-point-hit-test",
        "PointHitTest",
        9,
        "hitTestPoint against the ball's bounding box",
    )
    .mouse("move the mouse near the ball's corners; watch the trace console");
    type Params = PointHitTestParams;

    fn new(stage: &mut Stage<Self>, p: PointHitTestParams) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(PointHitTest { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)?, p })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let m = stage.mouse_position();
        if stage.hit_test_point(self.ball.id, m.x, m.y, self.p.shape_flag)? {
            stage.trace("hit");
        }
        Ok(())
    }
}

/// PointHitTest with `shapeFlag` (the book's unnamed variant): "hit" only while the mouse
/// is over the ball's *shape*, not its bounding box's corners.
pub struct PointHitTestShape;

impl Variant for PointHitTestShape {
    type Base = PointHitTest;
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-point-hit-test-shape",
        "PointHitTestShape",
        9,
        "hitTestPoint with shapeFlag=true: an exact shape test",
    )
    .mouse("move the mouse over the ball; watch the trace console");
    const PARAMS: PointHitTestParams = PointHitTestParams { shape_flag: true };
}
