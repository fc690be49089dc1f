//! Where the stage sits on screen: the fit-to-area scale, the mapping between screen points
//! and stage pixels, and the texture size that shows it sharply.

use eframe::egui::{Pos2, Rect, Vec2, vec2};

/// The stage's placement inside an area of the window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// The stage's rectangle in screen points.
    pub rect: Rect,
    /// Screen points per stage pixel.
    pub scale: f32,
}

impl Fit {
    /// Fits a `stage` size (pixels) into `area`, keeping its aspect ratio and centring it.
    /// A degenerate stage or area gives scale 1 at the area's corner, so the mapping stays
    /// finite.
    pub fn new(area: Rect, stage: Vec2) -> Fit {
        let ok = |v: f32| v.is_finite() && v > 0.0;
        if !(ok(stage.x) && ok(stage.y) && ok(area.width()) && ok(area.height())) {
            return Fit { rect: Rect::from_min_size(area.min, stage.max(Vec2::ZERO)), scale: 1.0 };
        }
        let scale = (area.width() / stage.x).min(area.height() / stage.y);
        let size = stage * scale;
        let min = area.center() - size / 2.0;
        Fit { rect: Rect::from_min_size(min, size), scale }
    }

    /// The stage at `scale` screen points per stage pixel, centred in `area` (it may overflow
    /// the area). A scale that is not positive and finite fits instead.
    pub fn at_scale(area: Rect, stage: Vec2, scale: f32) -> Fit {
        let ok = |v: f32| v.is_finite() && v > 0.0;
        if !(ok(scale) && ok(stage.x) && ok(stage.y)) {
            return Fit::new(area, stage);
        }
        let size = stage * scale;
        Fit { rect: Rect::from_min_size(area.center() - size / 2.0, size), scale }
    }

    /// The stage pixel under a screen point (may lie outside the stage).
    pub fn to_stage(&self, screen: Pos2) -> (f64, f64) {
        let local = (screen - self.rect.min) / self.scale;
        (local.x as f64, local.y as f64)
    }

    /// The screen point of a stage pixel.
    pub fn to_screen(&self, x: f64, y: f64) -> Pos2 {
        self.rect.min + vec2(x as f32, y as f32) * self.scale
    }

    /// Whether a screen point is over the stage.
    pub fn contains(&self, screen: Pos2) -> bool {
        self.rect.contains(screen)
    }
}

/// The texture size in physical pixels for a stage shown `points` wide and high at
/// `pixels_per_point`: rounded, at least 0, and non-finite sizes as 0.
pub fn physical_size(points: (f32, f32), pixels_per_point: f32) -> (u32, u32) {
    let px = |v: f32| {
        let p = (v * pixels_per_point).round();
        if p.is_finite() && p > 0.0 { p.min(u32::MAX as f32) as u32 } else { 0 }
    };
    (px(points.0), px(points.1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui::pos2;

    #[test]
    fn fits_wide_area_by_height() {
        let area = Rect::from_min_size(pos2(100.0, 50.0), vec2(1100.0, 400.0));
        let v = Fit::new(area, vec2(550.0, 400.0));
        assert_eq!(v.scale, 1.0);
        assert_eq!(v.rect.min, pos2(375.0, 50.0));
        assert_eq!(v.to_stage(pos2(375.0, 50.0)), (0.0, 0.0));
        assert_eq!(v.to_stage(pos2(925.0, 450.0)), (550.0, 400.0));
    }

    #[test]
    fn scaled_mapping_round_trips() {
        let area = Rect::from_min_size(pos2(10.0, 20.0), vec2(275.0, 400.0));
        let v = Fit::new(area, vec2(550.0, 400.0));
        assert_eq!(v.scale, 0.5);
        // Screen (10 + 137.5, 20 + 100 + 50) is stage (275, 100): the area is centred
        // vertically with 100 points above the 200-point-high stage.
        assert_eq!(v.rect.min, pos2(10.0, 120.0));
        assert_eq!(v.to_stage(pos2(147.5, 170.0)), (275.0, 100.0));
        let p = v.to_screen(275.0, 100.0);
        assert_eq!(p, pos2(147.5, 170.0));
        assert!(v.contains(p));
        assert!(!v.contains(pos2(-1.0e6, -1.0e6)));
    }

    #[test]
    fn degenerate_sizes_stay_finite() {
        let area = Rect::from_min_size(pos2(5.0, 5.0), vec2(0.0, 300.0));
        let v = Fit::new(area, vec2(550.0, 400.0));
        assert_eq!(v.scale, 1.0);
        let (x, y) = v.to_stage(pos2(50.0, 50.0));
        assert!(x.is_finite() && y.is_finite());
        let v =
            Fit::new(Rect::from_min_size(pos2(0.0, 0.0), vec2(100.0, 100.0)), vec2(f32::NAN, 1.0));
        assert_eq!(v.scale, 1.0);
    }

    #[test]
    fn a_fixed_scale_centres_the_stage() {
        let area = Rect::from_min_size(pos2(0.0, 0.0), vec2(1000.0, 800.0));
        let v = Fit::at_scale(area, vec2(550.0, 400.0), 1.0);
        assert_eq!((v.rect.min, v.scale), (pos2(225.0, 200.0), 1.0));
        let v = Fit::at_scale(area, vec2(550.0, 400.0), 2.0);
        assert_eq!((v.rect.min, v.rect.width()), (pos2(-50.0, 0.0), 1100.0), "may overflow");
        assert_eq!(
            Fit::at_scale(area, vec2(550.0, 400.0), f32::NAN),
            Fit::new(area, vec2(550.0, 400.0))
        );
    }

    #[test]
    fn physical_sizes_round_and_stay_finite() {
        assert_eq!(physical_size((550.0, 400.0), 1.0), (550, 400));
        assert_eq!(physical_size((412.4, 299.9), 2.0), (825, 600));
        assert_eq!(physical_size((0.0, 400.0), 1.0), (0, 400));
        assert_eq!(physical_size((f32::NAN, -3.0), 1.0), (0, 0));
        assert_eq!(physical_size((f32::INFINITY, 1.0), 1.0), (0, 1));
    }
}
