//! Flash line styles as tiny-skia strokes: thickness by scale mode, caps, joints, miter
//! limit, hairlines and pixel hinting.

use kinetica_core::graphics::{CapsStyle, JointStyle, LineScaleMode, LineStyle};
use kinetica_core::{Matrix, Point};
use tiny_skia::{LineCap, LineJoin, Stroke};

/// How one stroke is drawn: its tiny-skia stroke, and whether its geometry is mapped to
/// device pixels before stroking (`device_space`) or stroked in local space and transformed
/// with the object (only the `Normal` scale mode scales the pen itself, unevenly if the
/// object is).
pub(crate) struct StrokePlan {
    pub stroke: Stroke,
    pub device_space: bool,
}

/// Plans the stroke of `style` for an item drawn with `device` (local to device), where
/// `view_scale` is the extra scale of the output image (2 for a 2× screenshot).
pub(crate) fn plan(style: &LineStyle, device: &Matrix, view_scale: f64) -> StrokePlan {
    let sx = device.a.hypot(device.b);
    let sy = device.c.hypot(device.d);
    let t = style.thickness;
    let (width, device_space) = if style.is_hairline() {
        // 1 px at any object scale; 0 asks tiny-skia for its exact hairline.
        (if view_scale == 1.0 { 0.0 } else { view_scale }, true)
    } else {
        match style.scale_mode {
            LineScaleMode::Normal if !style.pixel_hinting => (t, false),
            LineScaleMode::Normal => (t * (sx * sy).sqrt(), true),
            LineScaleMode::None => (t * view_scale, true),
            LineScaleMode::Vertical => (t * sy, true),
            LineScaleMode::Horizontal => (t * sx, true),
        }
    };
    let stroke = Stroke {
        width: width as f32,
        miter_limit: style.miter_limit as f32,
        line_cap: match style.caps {
            CapsStyle::None => LineCap::Butt,
            CapsStyle::Round => LineCap::Round,
            CapsStyle::Square => LineCap::Square,
        },
        line_join: match style.joints {
            JointStyle::Round => LineJoin::Round,
            JointStyle::Bevel => LineJoin::Bevel,
            JointStyle::Miter => LineJoin::Miter,
        },
        dash: None,
    };
    StrokePlan { stroke, device_space }
}

/// Pixel hinting: moves a device-space point so a line of `width` lands on whole pixels —
/// odd widths centred on pixel centres, even widths on pixel edges.
pub(crate) fn hint(p: Point, width: f64) -> Point {
    let odd = (width.round() as i64).rem_euclid(2) == 1 || width == 0.0;
    let snap = |v: f64| if odd { v.floor() + 0.5 } else { v.round() };
    Point::new(snap(p.x), snap(p.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_modes() {
        let m = Matrix::scaling(2.0, 3.0);
        let s = LineStyle::new(4.0, 0, 1.0);
        let normal = plan(&s, &m, 1.0);
        assert!(!normal.device_space && normal.stroke.width == 4.0);
        let none = plan(&s.with_scale_mode(LineScaleMode::None), &m, 1.0);
        assert!(none.device_space && none.stroke.width == 4.0);
        assert_eq!(plan(&s.with_scale_mode(LineScaleMode::Vertical), &m, 1.0).stroke.width, 12.0);
        assert_eq!(plan(&s.with_scale_mode(LineScaleMode::Horizontal), &m, 1.0).stroke.width, 8.0);
        let hair = plan(&LineStyle::new(0.0, 0, 1.0), &Matrix::scaling(10.0, 10.0), 1.0);
        assert!(hair.device_space && hair.stroke.width == 0.0);
        assert_eq!(plan(&LineStyle::new(0.0, 0, 1.0), &m, 2.0).stroke.width, 2.0);
    }

    #[test]
    fn hinting_snaps_to_pixel_centres_or_edges() {
        assert_eq!(hint(Point::new(10.3, 4.9), 1.0), Point::new(10.5, 4.5));
        assert_eq!(hint(Point::new(10.3, 4.6), 2.0), Point::new(10.0, 5.0));
    }
}
