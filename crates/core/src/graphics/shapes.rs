//! Flash's shape shortcuts — `drawRect`, `drawRoundRect`, `drawCircle`, `drawEllipse` — as
//! closed contours of lines and quadratic curves.

use super::Graphics;
use std::f64::consts::{FRAC_PI_4, FRAC_PI_8};

impl Graphics {
    /// A closed rectangle with top-left (x, y), as `move_to` plus four lines, so it
    /// joins the current fill and line style and leaves the pen at (x, y).
    ///
    /// A negative width or height draws the mirrored rectangle, as Flash does; any
    /// non-finite argument (or corner) drops the call.
    pub fn draw_rect(&mut self, x: f64, y: f64, w: f64, h: f64) {
        let (r, b) = (x + w, y + h);
        if ![x, y, w, h, r, b].iter().all(|v| v.is_finite()) {
            return;
        }
        self.move_to(x, y);
        self.line_to(r, y);
        self.line_to(r, b);
        self.line_to(x, b);
        self.line_to(x, y);
    }

    /// A rectangle with elliptical corners (Flash `drawRoundRect`). `ellipse_width` and
    /// `ellipse_height` are the corner ellipse's diameters; `None` (or NaN, Flash's default)
    /// for the height means the same as the width. Each is clamped to the rectangle's own
    /// size; zero (or negative) gives square corners. Corners are quarter ellipses of two
    /// quadratic curves each. The pen ends at the start, (x + rx, y).
    ///
    /// Non-finite position or size drops the call; a non-finite corner size is treated as 0.
    pub fn draw_round_rect(
        &mut self,
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        ellipse_width: f64,
        ellipse_height: Option<f64>,
    ) {
        let (r, b) = (x + w, y + h);
        if ![x, y, w, h, r, b].iter().all(|v| v.is_finite()) {
            return;
        }
        let eh = ellipse_height.filter(|v| !v.is_nan()).unwrap_or(ellipse_width);
        let radius = |e: f64, side: f64| {
            if e.is_finite() && e > 0.0 {
                (e / 2.0).min(side.abs() / 2.0) * side.signum()
            } else {
                0.0
            }
        };
        let (rx, ry) = (radius(ellipse_width, w), radius(eh, h));
        if rx == 0.0 || ry == 0.0 {
            self.draw_rect(x, y, w, h);
            return;
        }
        self.move_to(x + rx, y);
        self.line_to(r - rx, y);
        self.arc(r - rx, y + ry, rx, ry, 3);
        self.line_to(r, b - ry);
        self.arc(r - rx, b - ry, rx, ry, 0);
        self.line_to(x + rx, b);
        self.arc(x + rx, b - ry, rx, ry, 1);
        self.line_to(x, y + ry);
        self.arc(x + rx, y + ry, rx, ry, 2);
    }

    /// A rectangle whose four corners each have their own radius (Flash
    /// `drawRoundRectComplex(x, y, width, height, topLeftRadius, topRightRadius,
    /// bottomLeftRadius, bottomRightRadius)`). Unlike `draw_round_rect`, these are radii,
    /// not diameters. Each is clamped to half the shorter side so the corners fit; zero,
    /// negative or non-finite radii give square corners. Corners are quarter circles of two
    /// quadratic curves each, drawn clockwise from (x + top_left, y), where the pen ends.
    /// A negative width or height mirrors the box (the radii keep their corner names on the
    /// mirrored box); non-finite position or size drops the call.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_round_rect_complex(
        &mut self,
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        top_left: f64,
        top_right: f64,
        bottom_left: f64,
        bottom_right: f64,
    ) {
        if ![x, y, w, h, x + w, y + h].iter().all(|v| v.is_finite()) {
            return;
        }
        let (x, w) = if w < 0.0 { (x + w, -w) } else { (x, w) };
        let (y, h) = if h < 0.0 { (y + h, -h) } else { (y, h) };
        let limit = w.min(h) / 2.0;
        let fit = |r: f64| if r.is_finite() && r > 0.0 { r.min(limit) } else { 0.0 };
        let (tl, tr, bl, br) = (fit(top_left), fit(top_right), fit(bottom_left), fit(bottom_right));
        let (r, b) = (x + w, y + h);
        self.move_to(x + tl, y);
        self.line_to(r - tr, y);
        if tr > 0.0 {
            self.arc(r - tr, y + tr, tr, tr, 3);
        }
        self.line_to(r, b - br);
        if br > 0.0 {
            self.arc(r - br, b - br, br, br, 0);
        }
        self.line_to(x + bl, b);
        if bl > 0.0 {
            self.arc(x + bl, b - bl, bl, bl, 1);
        }
        self.line_to(x, y + tl);
        if tl > 0.0 {
            self.arc(x + tl, y + tl, tl, tl, 2);
        }
    }

    /// A circle of radius `r` centred at (x, y): eight quadratic curves starting and ending at
    /// (x + r, y), clockwise on screen. A negative radius draws the same circle; non-finite
    /// input drops the call.
    pub fn draw_circle(&mut self, x: f64, y: f64, r: f64) {
        let r = r.abs();
        self.draw_ellipse(x - r, y - r, 2.0 * r, 2.0 * r);
    }

    /// An ellipse inside the box with top-left (x, y) and the given size: eight
    /// quadratic curves from the right-hand end of the horizontal axis, clockwise on screen,
    /// ending there. Negative sizes mirror the box; non-finite input drops the call.
    pub fn draw_ellipse(&mut self, x: f64, y: f64, w: f64, h: f64) {
        let (rx, ry) = (w / 2.0, h / 2.0);
        let (cx, cy) = (x + rx, y + ry);
        if ![x, y, w, h, cx, cy, cx + rx, cy + ry].iter().all(|v| v.is_finite()) {
            return;
        }
        self.move_to(cx + rx, cy);
        for quarter in 0..4 {
            self.arc(cx, cy, rx, ry, quarter);
        }
    }

    /// Quarter `q` of the ellipse centred at (cx, cy), from `q`·90° to (`q`+1)·90° (y down,
    /// so clockwise on screen), as two 45° quadratic curves whose control points sit where
    /// the end tangents meet. The quarter's end is exact, so contours close exactly.
    fn arc(&mut self, cx: f64, cy: f64, rx: f64, ry: f64, q: u8) {
        const AXES: [(f64, f64); 4] = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)];
        let k = 1.0 / FRAC_PI_8.cos();
        let a0 = f64::from(q) * 2.0 * FRAC_PI_4;
        let mid = |a: f64| (cx + rx * k * a.cos(), cy + ry * k * a.sin());
        let (c1x, c1y) = mid(a0 + FRAC_PI_8);
        let diag = a0 + FRAC_PI_4;
        self.curve_to(c1x, c1y, cx + rx * diag.cos(), cy + ry * diag.sin());
        let (c2x, c2y) = mid(a0 + 3.0 * FRAC_PI_8);
        let (ex, ey) = AXES[usize::from((q + 1) % 4)];
        self.curve_to(c2x, c2y, cx + rx * ex, cy + ry * ey);
    }
}
