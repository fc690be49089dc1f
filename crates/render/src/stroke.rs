//! Flash line styles as tiny-skia strokes: thickness by scale mode, caps, joints, miter
//! limit, hairlines and pixel hinting.

use kinetica_core::graphics::{CapsStyle, JointStyle, LineScaleMode, LineStyle};
use kinetica_core::{Matrix, Point};
use tiny_skia::{LineCap, LineJoin, Stroke};

/// How one stroke is drawn: its tiny-skia stroke, and whether its geometry is mapped to
/// device pixels before stroking (`device_space`) or stroked in local space and transformed
/// with the object (a `Normal` stroke under a rotation and uniform scale, where the two are
/// the same and the local mesh can be reused as the object turns).
pub(crate) struct StrokePlan {
    pub stroke: Stroke,
    pub device_space: bool,
}

impl StrokePlan {
    /// The widest the planned pen can be in device pixels under `device` (at least 1 px for
    /// hairlines): what both backends pad an item's bounds by before culling it.
    pub fn device_width(&self, device: &Matrix) -> f64 {
        let w = f64::from(self.stroke.width);
        if self.device_space {
            w.max(1.0)
        } else {
            w * device.a.hypot(device.b).max(device.c.hypot(device.d))
        }
    }
}

/// Flash's device width of a `Normal` stroke of thickness 1 under `device`: the quadratic
/// mean of the matrix's two axis scales, `√((|a,b|² + |c,d|²) / 2)`. The pen stays round and
/// of one width in device pixels however the object is stretched or skewed; the mean is not
/// `√|det|`, so a skew (which keeps the area) still widens the line: `[1 0; 1 1]` gives
/// √1.5 ≈ 1.22, not 1. Rotations and uniform scales give their scale.
pub(crate) fn device_scale(device: &Matrix) -> f64 {
    let (sx, sy) = (device.a.hypot(device.b), device.c.hypot(device.d));
    ((sx * sx + sy * sy) / 2.0).sqrt()
}

/// Whether `m`'s linear part is a rotation with a uniform scale (a similarity, perhaps
/// mirrored): the case where stroking in local space draws Flash's round device pen.
fn is_similarity(m: &Matrix) -> bool {
    let (sx, sy) = (m.a.hypot(m.b), m.c.hypot(m.d));
    let eps = 1e-9 * sx.max(sy);
    (sx - sy).abs() <= eps && (m.a * m.c + m.b * m.d).abs() <= eps * sx.max(sy)
}

/// Plans the stroke of `style` for an item drawn with `device` (local to device), where
/// `view_scale` is the extra scale of the output image (2 for a 2× screenshot).
///
/// Thickness 0 is a hairline: 1 px (`view_scale` px) at any scale, drawn by tiny-skia's
/// exact hairline algorithm. A stroke whose device width comes out thinner than that is
/// drawn as the same solid hairline, as Flash does (a 4-px stroke scaled 1/16 is a black
/// 1-px line, not a grey one).
pub(crate) fn plan(style: &LineStyle, device: &Matrix, view_scale: f64) -> StrokePlan {
    let sx = device.a.hypot(device.b);
    let sy = device.c.hypot(device.d);
    let t = style.thickness;
    let device_width = match style.scale_mode {
        LineScaleMode::Normal => t * device_scale(device),
        LineScaleMode::None => t * view_scale,
        LineScaleMode::Vertical => t * sy,
        LineScaleMode::Horizontal => t * sx,
    };
    // NaN widths (a degenerate matrix) fall to the hairline too, which draws nothing wrong.
    let thin = device_width.is_nan() || device_width < view_scale;
    let (width, device_space) = if style.is_hairline() || thin {
        // 0 asks tiny-skia for its exact hairline.
        (if view_scale == 1.0 { 0.0 } else { view_scale }, true)
    } else if style.scale_mode == LineScaleMode::Normal
        && !style.pixel_hinting
        && is_similarity(device)
    {
        (t, false)
    } else {
        (device_width, true)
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
        assert!(normal.device_space);
        assert!((f64::from(normal.stroke.width) - 4.0 * 6.5f64.sqrt()).abs() < 1e-5);
        let uniform = plan(&s, &Matrix::scaling(2.0, 2.0), 1.0);
        assert!(!uniform.device_space && uniform.stroke.width == 4.0);
        let none = plan(&s.with_scale_mode(LineScaleMode::None), &m, 1.0);
        assert!(none.device_space && none.stroke.width == 4.0);
        assert_eq!(plan(&s.with_scale_mode(LineScaleMode::Vertical), &m, 1.0).stroke.width, 12.0);
        assert_eq!(plan(&s.with_scale_mode(LineScaleMode::Horizontal), &m, 1.0).stroke.width, 8.0);
        let hair = plan(&LineStyle::new(0.0, 0, 1.0), &Matrix::scaling(10.0, 10.0), 1.0);
        assert!(hair.device_space && hair.stroke.width == 0.0);
        assert_eq!(plan(&LineStyle::new(0.0, 0, 1.0), &m, 2.0).stroke.width, 2.0);
    }

    #[test]
    fn stretched_or_skewed_strokes_get_one_device_width() {
        let s = LineStyle::new(2.0, 0, 1.0);
        // A skew keeps the area but widens the pen by the quadratic mean, √1.5.
        let skew = plan(&s, &Matrix::new(1.0, 0.0, 1.0, 1.0, 0.0, 0.0), 1.0);
        assert!(skew.device_space);
        assert!((f64::from(skew.stroke.width) - 2.0 * 1.5f64.sqrt()).abs() < 1e-6);
        let stretched = plan(&s, &Matrix::scaling(2.0, 3.0), 1.0);
        assert!((f64::from(stretched.stroke.width) - 2.0 * 6.5f64.sqrt()).abs() < 1e-6);
        // A rotation with a uniform scale strokes in local space: the same pen.
        let turned = Matrix::scaling(3.0, 3.0).then(&Matrix::rotation(0.7));
        let local = plan(&s, &turned, 1.0);
        assert!(!local.device_space && local.stroke.width == 2.0);
    }

    #[test]
    fn strokes_thinner_than_a_pixel_are_solid_hairlines() {
        // 4 px scaled 1/16 is ¼ px: drawn as the 1-px hairline.
        let thin = plan(&LineStyle::new(4.0, 0, 1.0), &Matrix::scaling(0.0625, 0.0625), 1.0);
        assert!(thin.device_space && thin.stroke.width == 0.0);
        // 0.1 is 2 twips, not a hairline: a 0.1 pen in local space, 8 px once scaled ×80.
        let wide = plan(&LineStyle::new(0.1, 0, 1.0), &Matrix::scaling(80.0, 80.0), 1.0);
        assert!(!wide.device_space && (f64::from(wide.stroke.width) - 0.1).abs() < 1e-7);
        // At a 2× view the floor is the 2-px hairline.
        let view = plan(&LineStyle::new(1.5, 0, 1.0), &Matrix::IDENTITY, 2.0);
        assert!(view.device_space && view.stroke.width == 2.0);
    }

    #[test]
    fn hinting_snaps_to_pixel_centres_or_edges() {
        // Odd widths at whole x are centred on the pixel's centre, so they cover it exactly.
        assert_eq!(hint(Point::new(20.0, 7.0), 1.0), Point::new(20.5, 7.5));
        assert_eq!(hint(Point::new(40.0, 7.0), 3.0), Point::new(40.5, 7.5));
        assert_eq!(hint(Point::new(10.3, 4.9), 1.0), Point::new(10.5, 4.5));
        assert_eq!(hint(Point::new(10.3, 4.6), 2.0), Point::new(10.0, 5.0));
    }
}
