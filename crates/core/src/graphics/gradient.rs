//! Where a point falls in a gradient and what colour it gets there: Flash's gradient
//! square mapped by the gradient matrix, spread, and colour interpolation. A reference for
//! renderers and the way the gradient facts are tested without pixels.

use super::style::{Gradient, GradientType, InterpolationMethod, SpreadMethod};
use crate::geom::Point;

/// Half the side of Flash's gradient square, −819.2..819.2.
const GRADIENT_HALF_SIZE: f64 = 819.2;

impl Gradient {
    /// The gradient position of local point `p` as a fraction 0..=1 after the spread
    /// method, or `None` when the matrix cannot be inverted (a collapsed gradient) or `p` is
    /// not finite.
    ///
    /// Linear: `(gx + 819.2) / 1638.4` of the point mapped back into the gradient square.
    /// Radial: its distance from the centre over 819.2, measured from the focal point
    /// (at `focal_point_ratio · 819.2` on the x axis) out to the edge circle.
    pub fn position_at(&self, p: Point) -> Option<f64> {
        if !p.is_finite() {
            return None;
        }
        Some(self.position_in_square(self.matrix.inverse()?.transform_point(p)))
    }

    /// The gradient position, 0..=1 after the spread method, of a point `g` already in
    /// gradient-square coordinates (−819.2..819.2 before the matrix). Renderers that map
    /// whole pixel rows invert the matrix once and call this per pixel.
    pub fn position_in_square(&self, g: Point) -> f64 {
        let r = GRADIENT_HALF_SIZE;
        let raw = match self.kind {
            GradientType::Linear => (g.x + r) / (2.0 * r),
            GradientType::Radial => {
                let f = Point::new(self.focal_point_ratio * r, 0.0);
                let d = g - f;
                let dd = d.dot(d);
                if dd == 0.0 {
                    0.0
                } else {
                    // Solve |f + s·d| = r for s > 0: the edge along the ray from the focus.
                    let fd = f.dot(d);
                    let disc = fd * fd - dd * (f.dot(f) - r * r);
                    let s = (-fd + disc.max(0.0).sqrt()) / dd;
                    if s > 0.0 { 1.0 / s } else { 1.0 }
                }
            }
        };
        match self.spread {
            _ if raw.is_nan() => 0.0,
            SpreadMethod::Pad => raw.clamp(0.0, 1.0),
            SpreadMethod::Repeat => raw.rem_euclid(1.0),
            SpreadMethod::Reflect => {
                let m = raw.rem_euclid(2.0);
                if m > 1.0 { 2.0 - m } else { m }
            }
        }
    }

    /// The straight (non-premultiplied) `0xAARRGGBB` colour at local point `p`, or `None`
    /// as for [`position_at`](Self::position_at), by the rule of
    /// [`color_at_position`](Self::color_at_position).
    pub fn color_at(&self, p: Point) -> Option<u32> {
        Some(self.color_at_position(self.position_at(p)?))
    }

    /// Flash's 256-entry lookup table: entry `i` is the straight `0xAARRGGBB` colour at
    /// position `i / 255`. Both renderers colour every gradient pixel with the entry at its
    /// position rounded to the nearest `1/255`, with no blending between entries, as Flash
    /// does.
    pub fn ramp(&self) -> [u32; 256] {
        std::array::from_fn(|i| self.color_at_position(i as f64 / 255.0))
    }

    /// The straight `0xAARRGGBB` colour at gradient position `t` (0..=1); transparent black
    /// when the gradient has no stops.
    ///
    /// Flash's rule, with ratio `r = t · 255` and the stops' ratios as given (never sorted
    /// or collapsed): the colour comes from the *first* consecutive pair of stops `(j, j+1)`
    /// whose range covers it, `ratio[j] ≤ r ≤ ratio[j+1]`, blended at
    /// `(r − ratio[j]) / (ratio[j+1] − ratio[j])` (stop `j`'s colour when the two ratios are
    /// equal). Before the first ratio the first colour holds; where no pair covers `r`
    /// the last colour holds. So repeated ratios make hard bands, a decreasing pair covers
    /// nothing (the next pair starts from the lower ratio, one step on), and with ratios
    /// `[0, 0, 255, 255]` the end of the table is the third colour — the first stop at 255,
    /// reached by the pair that ends there — not the fourth. Channels blend in sRGB (`Rgb`)
    /// or in linear light (`LinearRgb`); alpha blends linearly.
    pub fn color_at_position(&self, t: f64) -> u32 {
        let t = t * 255.0;
        let stops = &self.stops;
        let (Some(first), Some(last)) = (stops.first(), stops.last()) else { return 0 };
        let covering = stops.windows(2).find(|w| {
            let (lo, hi) = (f64::from(w[0].ratio), f64::from(w[1].ratio));
            lo <= t && t <= hi
        });
        let (a, b, f) = match covering {
            _ if t < f64::from(first.ratio) => (first, first, 0.0),
            Some([a, b]) => {
                let span = f64::from(b.ratio) - f64::from(a.ratio);
                (a, b, if span > 0.0 { (t - f64::from(a.ratio)) / span } else { 0.0 })
            }
            _ => (last, last, 0.0),
        };
        let channel = |shift: u32| {
            let (ca, cb) = (f64::from(a.color >> shift & 0xFF), f64::from(b.color >> shift & 0xFF));
            let v = match self.interpolation {
                InterpolationMethod::Rgb => ca + (cb - ca) * f,
                InterpolationMethod::LinearRgb => {
                    let (la, lb) = (to_linear(ca / 255.0), to_linear(cb / 255.0));
                    to_srgb(la + (lb - la) * f) * 255.0
                }
            };
            v.round().clamp(0.0, 255.0) as u32
        };
        let alpha = ((a.alpha + (b.alpha - a.alpha) * f) * 255.0).round().clamp(0.0, 255.0) as u32;
        alpha << 24 | channel(16) << 16 | channel(8) << 8 | channel(0)
    }
}

fn to_linear(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

fn to_srgb(c: f64) -> f64 {
    if c <= 0.003_130_8 { c * 12.92 } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}

#[cfg(test)]
mod tests {
    use super::super::style::GradientOptions;
    use super::*;
    use crate::geom::Matrix;
    use std::f64::consts::PI;

    fn gradient(
        kind: GradientType,
        colors: &[u32],
        alphas: &[f64],
        ratios: &[f64],
        m: Matrix,
    ) -> Gradient {
        Gradient::new(kind, colors, alphas, ratios, &GradientOptions::with_matrix(m)).unwrap()
    }

    fn white_red(m: Matrix) -> Gradient {
        gradient(GradientType::Linear, &[0xFFFFFFFF, 0xFF0000], &[1.0, 1.0], &[0.0, 255.0], m)
    }

    /// Channels (a, r, g, b) of the colour at the centre of pixel (x, y).
    fn px(g: &Gradient, x: f64, y: f64) -> [i32; 4] {
        let c = g.color_at(Point::new(x + 0.5, y + 0.5)).unwrap();
        [24, 16, 8, 0].map(|s| (c >> s & 0xFF) as i32)
    }

    fn close(a: [i32; 4], b: [i32; 4], tol: i32) -> bool {
        a.iter().zip(&b).all(|(u, v)| (u - v).abs() <= tol)
    }

    #[test]
    fn ramp_is_the_sampled_gradient() {
        let g = white_red(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
        let ramp = g.ramp();
        assert_eq!(ramp[0], 0xFFFFFFFF);
        assert_eq!(ramp[255], 0xFFFF0000);
        assert_eq!(ramp[128], 0xFFFF7F7F);
        assert_eq!(g.position_in_square(Point::new(-2000.0, 0.0)), 0.0);
        assert_eq!(g.position_in_square(Point::new(0.0, 0.0)), 0.5);
        assert_eq!(g.position_in_square(Point::new(f64::NAN, 0.0)), 0.0);
    }

    #[test]
    fn repeated_ratios_make_bands_and_pad_with_the_first_colour_at_255() {
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let colors = [0x112233, 0x0000FF, 0xFC4D4D, 0x00529B];
        let g = gradient(GradientType::Linear, &colors, &[1.0; 4], &[0.0, 0.0, 255.0, 255.0], m);
        let ramp = g.ramp();
        // The pair ending at 255 covers it first: the third colour, not the last.
        assert_eq!(ramp[255], 0xFFFC4D4D);
        // The zero-width first pair covers entry 0 with its first colour.
        assert_eq!(ramp[0], 0xFF112233);
        assert_eq!(ramp[1] & 0xFF, 0xFE, "{:x}", ramp[1]);
        // A repeated ratio in the middle is a hard band.
        let g = gradient(
            GradientType::Linear,
            &[0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF],
            &[1.0; 4],
            &[0.0, 128.0, 128.0, 255.0],
            m,
        );
        let ramp = g.ramp();
        assert_eq!(ramp[128], 0xFF00FF00);
        assert_eq!(ramp[129] & 0xFFFF00, 0x020200, "{:x}", ramp[129]);
    }

    #[test]
    fn decreasing_ratios_are_not_collapsed() {
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let g = gradient(
            GradientType::Linear,
            &[0x000000, 0x000000, 0x0000FF, 0xFF0000],
            &[1.0; 4],
            &[0.0, 200.0, 100.0, 255.0],
            m,
        );
        let ramp = g.ramp();
        // 0..=200 from the first pair; from 201 the pair (100 → 255) at 101/155, not
        // (200 → 255) at 1/55 as collapsed ratios would give.
        assert_eq!(ramp[200], 0xFF000000);
        assert_eq!(ramp[201], 0xFFA60059, "{:x}", ramp[201]);
        // Past every range the last colour holds.
        let colors = [0xFF, 0xFF00, 0xFF0000];
        let g = gradient(GradientType::Linear, &colors, &[1.0; 3], &[0.0, 200.0, 100.0], m);
        assert_eq!(g.ramp()[230], 0xFFFF0000);
        assert_eq!(g.ramp()[100] & 0xFFFF, 0x8080, "{:x}", g.ramp()[100]);
    }

    #[test]
    fn linear_white_to_red() {
        // Chapter 4: box 100×100 at the origin.
        let g = white_red(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
        assert!(close(px(&g, 0.0, 50.0), [255, 255, 255, 255], 3));
        assert!(close(px(&g, 99.0, 50.0), [255, 255, 0, 0], 3));
        assert!(close(px(&g, 50.0, 50.0), [255, 255, 128, 128], 3));
    }

    #[test]
    fn box_away_from_the_shape_pads_to_red() {
        // Chapter 4: every pixel of drawRect(100,100,100,100) is pure red.
        let g = white_red(Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0));
        for y in (100..200).step_by(7) {
            for x in (100..200).step_by(7) {
                assert_eq!(
                    g.color_at(Point::new(x as f64 + 0.5, y as f64 + 0.5)),
                    Some(0xFFFF0000)
                );
            }
        }
        // Chapter 4: the box moved onto the shape restores the blend.
        let g = white_red(Matrix::gradient_box(100.0, 100.0, 0.0, 100.0, 100.0));
        assert!(close(px(&g, 100.0, 150.0), [255, 255, 255, 255], 3));
        assert!(close(px(&g, 199.0, 150.0), [255, 255, 0, 0], 3));
        assert!(close(px(&g, 150.0, 150.0), [255, 255, 128, 128], 3));
    }

    #[test]
    fn three_stops_put_blue_in_the_middle() {
        // Chapter 4: ratios [0, 128, 255] of white, blue, red: blue in the middle.
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let g = gradient(
            GradientType::Linear,
            &[0xFFFFFF, 0x0000FF, 0xFF0000],
            &[1.0; 3],
            &[0.0, 128.0, 255.0],
            m,
        );
        assert!(close(px(&g, 50.0, 50.0), [255, 0, 0, 255], 3));
    }

    #[test]
    fn alpha_fades_out() {
        // Chapter 4: alphas [1, 0]: opaque on the left, transparent on the right.
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let g = gradient(GradientType::Linear, &[0, 0], &[1.0, 0.0], &[0.0, 255.0], m);
        assert!(px(&g, 0.0, 50.0)[0] >= 252);
        assert!(px(&g, 99.0, 50.0)[0] <= 3);
    }

    #[test]
    fn rotation_turns_the_gradient() {
        // Chapter 4: π/2 runs top to bottom, −π/2 bottom to top, π right to left.
        let down = white_red(Matrix::gradient_box(100.0, 100.0, PI / 2.0, 0.0, 0.0));
        assert!(close(px(&down, 50.0, 0.0), [255, 255, 255, 255], 3));
        assert!(close(px(&down, 50.0, 99.0), [255, 255, 0, 0], 3));
        let up = white_red(Matrix::gradient_box(100.0, 100.0, -PI / 2.0, 0.0, 0.0));
        assert!(close(px(&up, 50.0, 0.0), [255, 255, 0, 0], 3));
        assert!(close(px(&up, 50.0, 99.0), [255, 255, 255, 255], 3));
        let left = white_red(Matrix::gradient_box(100.0, 100.0, PI, 0.0, 0.0));
        assert!(close(px(&left, 99.0, 50.0), [255, 255, 255, 255], 3));
        assert!(close(px(&left, 0.0, 50.0), [255, 255, 0, 0], 3));
    }

    #[test]
    fn radial_centre_to_edge() {
        // Chapter 4: first colour at the centre, last from w/2 outwards.
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let g =
            gradient(GradientType::Radial, &[0xFFFFFF, 0x000000], &[1.0, 1.0], &[0.0, 255.0], m);
        assert_eq!(g.color_at(Point::new(50.0, 50.0)), Some(0xFFFFFFFF));
        for (x, y) in [(100.0, 50.0), (50.0, 0.0), (0.0, 0.0), (120.0, 90.0)] {
            assert_eq!(g.color_at(Point::new(x, y)), Some(0xFF000000), "({x}, {y})");
        }
        assert!((g.position_at(Point::new(75.0, 50.0)).unwrap() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn focal_point_shifts_the_centre_colour() {
        let o = GradientOptions {
            matrix: Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0),
            focal_point_ratio: 0.5,
            ..GradientOptions::default()
        };
        let g = Gradient::new(GradientType::Radial, &[0xFFFFFF, 0], &[1.0, 1.0], &[0.0, 255.0], &o)
            .unwrap();
        // The focus sits at (75, 50); the edge circle is unchanged.
        assert!(g.position_at(Point::new(75.0, 50.0)).unwrap().abs() < 1e-12);
        assert!((g.position_at(Point::new(100.0, 50.0)).unwrap() - 1.0).abs() < 1e-12);
        assert!((g.position_at(Point::new(0.0, 50.0)).unwrap() - 1.0).abs() < 1e-12);
        assert!((g.position_at(Point::new(87.5, 50.0)).unwrap() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn spread_methods() {
        let m = Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0);
        let mk = |spread| {
            let o = GradientOptions { matrix: m, spread, ..GradientOptions::default() };
            Gradient::new(GradientType::Linear, &[0, 0xFF], &[1.0, 1.0], &[0.0, 255.0], &o).unwrap()
        };
        let at = |g: &Gradient, x: f64| g.position_at(Point::new(x, 0.0)).unwrap();
        assert_eq!(at(&mk(SpreadMethod::Pad), 150.0), 1.0);
        assert_eq!(at(&mk(SpreadMethod::Pad), -50.0), 0.0);
        assert!((at(&mk(SpreadMethod::Repeat), 125.0) - 0.25).abs() < 1e-12);
        assert!((at(&mk(SpreadMethod::Reflect), 125.0) - 0.75).abs() < 1e-12);
        assert!((at(&mk(SpreadMethod::Reflect), -25.0) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn linear_rgb_blends_brighter_midtones() {
        let o = GradientOptions {
            matrix: Matrix::gradient_box(100.0, 100.0, 0.0, 0.0, 0.0),
            interpolation: InterpolationMethod::LinearRgb,
            ..GradientOptions::default()
        };
        let g = Gradient::new(
            GradientType::Linear,
            &[0x000000, 0xFFFFFF],
            &[1.0, 1.0],
            &[0.0, 255.0],
            &o,
        )
        .unwrap();
        // Half of linear light is sRGB ≈ 188, not 128.
        let c = g.color_at(Point::new(50.0, 0.0)).unwrap();
        assert!(((c & 0xFF) as i32 - 188).abs() <= 1, "{c:x}");
    }

    #[test]
    fn collapsed_matrix_or_bad_point_gives_none() {
        let g = white_red(Matrix::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
        assert_eq!(g.color_at(Point::new(1.0, 1.0)), None);
        let g = white_red(Matrix::IDENTITY);
        assert_eq!(g.position_at(Point::new(f64::NAN, 0.0)), None);
        // Identity: the gradient square itself, −819.2..819.2.
        assert_eq!(g.position_at(Point::new(0.0, 0.0)), Some(0.5));
    }
}
