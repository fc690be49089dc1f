//! Chapter 4, rendering techniques: the drawing API and gradients.

use crate::helpers::sprite;
use crate::registry::{BookDemo, DemoInfo, DemoResult};
use kinetica_core::events::{Event, EventType};
use kinetica_core::geom::Matrix;
use kinetica_core::graphics::{GradientOptions, GradientType};
use kinetica_core::stage::ListenerResult;
use kinetica_core::{ObjectId, Stage};

/// DrawingCurves: on every mouse move the curve from (100, 200) to (300, 200) is redrawn
/// with the mouse as its control point; it gets about halfway there (T64).
///
/// Book bug: the listing registers `MouseEvent.CLICK` for its `onMouseMove` handler; the
/// text says to move the mouse, so this port listens for MOUSE_MOVE (spec ch01-04 #20).
#[derive(Debug)]
pub struct DrawingCurves {
    /// The document's own graphics (a full-stage sprite here).
    pub canvas: ObjectId,
}

impl BookDemo for DrawingCurves {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-drawing-curves",
        "DrawingCurves",
        4,
        "curveTo with the mouse as the control point",
    )
    .mouse("move the mouse: it is the curve's control point");
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        Ok(DrawingCurves { canvas: sprite(stage, |_| {})? })
    }

    fn on_event(&mut self, stage: &mut Stage<Self>, event: &mut Event) -> ListenerResult {
        if event.kind() == EventType::MouseMove {
            let m = stage.mouse_position();
            let g = stage.graphics(self.canvas)?;
            g.clear();
            g.line_style(1.0, 0, 1.0);
            g.move_to(100.0, 200.0);
            g.curve_to(m.x, m.y, 300.0, 200.0);
        }
        Ok(())
    }
}

/// GradientFillRadial: GradientFill's 100×100 square at (0, 0) with a 1 px black outline,
/// filled with a radial white-to-red gradient in `createGradientBox(100, 100, 0, 0, 0)`:
/// white at the box centre, red from 50 px out (T81).
#[derive(Debug)]
pub struct GradientFillRadial {
    /// The square.
    pub square: ObjectId,
}

impl BookDemo for GradientFillRadial {
    const INFO: &'static DemoInfo = &DemoInfo::new(
        "ch04-gradient-fill-radial",
        "GradientFillRadial",
        4,
        "GradientType.RADIAL: white centre to red edge in a 100x100 square",
    );
    type Params = ();

    fn new(stage: &mut Stage<Self>, _: ()) -> DemoResult<Self> {
        let square = sprite(stage, |g| {
            g.line_style(1.0, 0, 1.0);
            let options =
                GradientOptions::with_matrix(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
            g.begin_gradient_fill(
                GradientType::Radial,
                &[0xFFFFFF, 0xFF0000],
                &[1.0, 1.0],
                &[0.0, 255.0],
                &options,
            );
            g.draw_rect(0.0, 0.0, 100.0, 100.0);
            g.end_fill();
        })?;
        Ok(GradientFillRadial { square })
    }
}
