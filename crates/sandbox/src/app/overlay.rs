//! Overlay geometry computed from what the stage draws: the stage-space bounding box of
//! every drawn item, for the "bounds" overlay.

use kinetica_core::render_list::{RenderContent, RenderList};
use kinetica_core::{Point, Rectangle};

/// The axis-aligned box, in stage pixels, around each vector item of `list` (its
/// `Graphics` bounds through its world matrix), bottom to top. Items with no drawing or a
/// non-finite result are left out.
pub fn item_bounds(list: &RenderList<'_>) -> Vec<Rectangle> {
    let mut out = Vec::new();
    for item in &list.items {
        let RenderContent::Graphics { graphics, .. } = item.content else {
            continue;
        };
        let Some(local) = graphics.bounds() else {
            continue;
        };
        let corners = [
            Point::new(local.x, local.y),
            Point::new(local.x + local.width, local.y),
            Point::new(local.x, local.y + local.height),
            Point::new(local.x + local.width, local.y + local.height),
        ]
        .map(|p| item.matrix.transform_point(p));
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for p in corners {
            x0 = x0.min(p.x);
            y0 = y0.min(p.y);
            x1 = x1.max(p.x);
            y1 = y1.max(p.y);
        }
        let r = Rectangle::new(x0, y0, x1 - x0, y1 - y0);
        if [r.x, r.y, r.width, r.height].iter().all(|v| v.is_finite()) {
            out.push(r);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetica_core::Stage;

    #[test]
    fn boxes_follow_position_rotation_and_scale() {
        let mut stage: Stage = Stage::new(550.0, 400.0);
        let a = stage.create_sprite();
        let g = stage.get_mut(a).unwrap().graphics_mut();
        g.begin_fill(0xFF0000, 1.0);
        g.draw_rect(-10.0, -5.0, 20.0, 10.0);
        g.end_fill();
        stage.get_mut(a).unwrap().set_position(100.0, 50.0);
        stage.add_child(stage.root(), a).unwrap();
        let b = stage.create_sprite();
        let g = stage.get_mut(b).unwrap().graphics_mut();
        g.begin_fill(0x00FF00, 1.0);
        g.draw_rect(0.0, 0.0, 10.0, 20.0);
        g.end_fill();
        let ob = stage.get_mut(b).unwrap();
        ob.set_position(300.0, 200.0);
        ob.set_rotation(90.0);
        ob.set_scale_x(2.0);
        stage.add_child(stage.root(), b).unwrap();
        // An empty sprite draws nothing and gets no box.
        let c = stage.create_sprite();
        stage.add_child(stage.root(), c).unwrap();

        let boxes = item_bounds(&stage.render_list());
        assert_eq!(boxes.len(), 2);
        assert_eq!(
            (boxes[0].x, boxes[0].y, boxes[0].width, boxes[0].height),
            (90.0, 45.0, 20.0, 10.0)
        );
        // Rotated 90° clockwise after scaling x by 2: the 20×20 box lies left of the origin.
        let r = boxes[1];
        assert!((r.x - 280.0).abs() < 1e-9 && (r.y - 200.0).abs() < 1e-9, "{r:?}");
        assert!((r.width - 20.0).abs() < 1e-9 && (r.height - 20.0).abs() < 1e-9, "{r:?}");
    }
}
