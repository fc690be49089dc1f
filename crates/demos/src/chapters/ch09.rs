//! Chapter 9, collision detection.

use crate::helpers::Ball;
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::stage::ListenerResult;
use kinetica_core::Stage;

/// PointHitTest with `shapeFlag` (the book's unnamed variant): a red ball (r = 40) at the
/// centre traces "hit" every frame the mouse is over its *shape*, not just its bounding box.
#[derive(Debug)]
pub struct PointHitTestShape {
    /// The ball.
    pub ball: Ball,
}

impl BookDemo for PointHitTestShape {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch09-point-hit-test-shape",
        "PointHitTestShape",
        9,
        "hitTestPoint with shapeFlag=true: an exact shape test",
    )
    .mouse("move the mouse over the ball; watch the trace console");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let (w, h) = (stage.stage_width(), stage.stage_height());
        Ok(PointHitTestShape { ball: Ball::new(stage, 40.0, 0xFF0000)?.at(stage, w / 2.0, h / 2.0)? })
    }

    fn enter_frame(&mut self, stage: &mut Stage<Self>) -> ListenerResult {
        let m = stage.mouse_position();
        if stage.hit_test_point(self.ball.id, m.x, m.y, true)? {
            stage.trace("hit");
        }
        Ok(())
    }
}
