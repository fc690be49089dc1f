//! `Segment`: one rigid limb of a kinematic chain, the book's `Segment` sprite as plain data.

use crate::geom::{Matrix, Point, Rectangle};

pub use crate::motion::trig::normalize_degrees;

/// A rounded rectangle as Flash's `drawRoundRect(x, y, width, height, ellipse_width,
/// ellipse_height)`: the last two are corner ellipse *diameters*.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoundRect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
    /// Horizontal diameter of the corner ellipses.
    pub ellipse_width: f64,
    /// Vertical diameter of the corner ellipses.
    pub ellipse_height: f64,
}

/// A circle as `drawCircle(x, y, radius)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre x.
    pub x: f64,
    /// Centre y.
    pub y: f64,
    /// Radius.
    pub radius: f64,
}

/// What the book's `Segment.init()` draws, as data in the segment's local space, so that any
/// drawing backend can replay it without this module depending on one.
///
/// Replay order: `line_style(line_thickness, line_color)`, `begin_fill(fill)`, the body's
/// `draw_round_rect`, `end_fill()`, then the two pins as *unfilled* circles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentDrawing {
    /// Stroke thickness; 0 is Flash's hairline (1 device pixel at any scale).
    pub line_thickness: f64,
    /// Stroke colour, `0xRRGGBB`.
    pub line_color: u32,
    /// Fill colour of the body, `0xRRGGBB` (the top byte of the segment's colour is dropped,
    /// as `beginFill` does).
    pub fill: u32,
    /// The capsule-shaped body.
    pub body: RoundRect,
    /// The pivot pin at (0, 0) and the end pin at (length, 0), radius 2.
    pub pins: [Circle; 2],
}

/// One limb: a capsule whose pivot is its registration point and whose end pin lies `length`
/// pixels along its rotation.
///
/// Mirrors the book's `Segment(segmentWidth, segmentHeight, color)`: `length` is the
/// pin-to-pin distance (not the drawn width, which is `length + thickness`) and `thickness` the
/// drawn height. Positions are kept as exact `f64` (no twip snapping), so the small per-frame
/// velocities of the walking demos are not lost as they are in Flash.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Pin-to-pin distance (the book's `segmentWidth`).
    pub length: f64,
    /// Drawn height (the book's `segmentHeight`); the ends are semicircles of radius
    /// `thickness / 2` centred on the pins.
    pub thickness: f64,
    /// Fill colour; the book's default `0xffffffff` renders white.
    pub color: u32,
    /// Pivot x in the parent space.
    pub x: f64,
    /// Pivot y in the parent space.
    pub y: f64,
    /// Velocity of the end pin during the last [`Leg::walk`](super::Leg::walk) (the book's `vx`).
    pub vx: f64,
    /// Velocity of the end pin during the last walk step (the book's `vy`).
    pub vy: f64,
    rotation: f64,
}

/// The book's default segment colour.
pub const DEFAULT_SEGMENT_COLOR: u32 = 0xffff_ffff;

/// Radius of the two pin circles the book draws.
pub const PIN_RADIUS: f64 = 2.0;

impl Segment {
    /// A segment at the origin with rotation 0 and the default (white) colour.
    ///
    /// A negative, NaN or infinite `length` or `thickness` becomes 0, so a bad size gives a
    /// point-like segment rather than NaN positions further down a chain.
    pub fn new(length: f64, thickness: f64) -> Segment {
        let clean = |v: f64| if v.is_finite() && v > 0.0 { v } else { 0.0 };
        Segment {
            length: clean(length),
            thickness: clean(thickness),
            color: DEFAULT_SEGMENT_COLOR,
            x: 0.0,
            y: 0.0,
            vx: 0.0,
            vy: 0.0,
            rotation: 0.0,
        }
    }

    /// The same segment with another fill colour.
    #[must_use]
    pub fn with_color(mut self, color: u32) -> Segment {
        self.color = color;
        self
    }

    /// The same segment with its pivot at (x, y).
    #[must_use]
    pub fn at(mut self, x: f64, y: f64) -> Segment {
        self.x = x;
        self.y = y;
        self
    }

    /// Rotation in degrees, clockwise, as read back from Flash: always in (−180, 180].
    pub fn rotation(&self) -> f64 {
        self.rotation
    }

    /// Sets the rotation in degrees, normalising it as Flash does (450 reads back as 90).
    ///
    /// NaN or infinite values are ignored, as Flash ignores them.
    pub fn set_rotation(&mut self, degrees: f64) {
        if degrees.is_finite() {
            self.rotation = normalize_degrees(degrees);
        }
    }

    /// Rotation in radians.
    pub fn angle(&self) -> f64 {
        self.rotation.to_radians()
    }

    /// The pivot position.
    pub fn position(&self) -> Point {
        Point::new(self.x, self.y)
    }

    /// Moves the pivot to `p`.
    pub fn set_position(&mut self, p: Point) {
        self.x = p.x;
        self.y = p.y;
    }

    /// Parent-space position of the far pin (the book's `getPin()`).
    pub fn pin(&self) -> Point {
        let (s, c) = self.angle().sin_cos();
        Point::new(self.x + c * self.length, self.y + s * self.length)
    }

    /// Local-to-parent transform: rotate about the pivot, then move to (x, y).
    pub fn matrix(&self) -> Matrix {
        let mut m = Matrix::rotation(self.angle());
        m.translate(self.x, self.y);
        m
    }

    /// Local bounds: `[−h/2, length + h/2] × [−h/2, h/2]`, with h the thickness.
    pub fn local_bounds(&self) -> Rectangle {
        let h = self.thickness;
        Rectangle::new(-h / 2.0, -h / 2.0, self.length + h, h)
    }

    /// Bounds in the parent space by Flash's `getBounds` rule: the axis-aligned box around the
    /// transformed *local box*, which is looser than the rotated capsule itself.
    pub fn bounds_in_parent(&self) -> Rectangle {
        let r = self.local_bounds();
        let m = self.matrix();
        let corners = [
            Point::new(r.left(), r.top()),
            Point::new(r.right(), r.top()),
            Point::new(r.right(), r.bottom()),
            Point::new(r.left(), r.bottom()),
        ];
        Rectangle::from_points(corners.map(|p| m.transform_point(p)))
            .unwrap_or(Rectangle::new(self.x, self.y, 0.0, 0.0))
    }

    /// The tight parent-space bounds of the rotated capsule (both pins grown by h/2).
    pub fn tight_bounds_in_parent(&self) -> Rectangle {
        let (p0, p1) = (self.position(), self.pin());
        let r = self.thickness / 2.0;
        Rectangle::from_edges(
            p0.x.min(p1.x) - r,
            p0.y.min(p1.y) - r,
            p0.x.max(p1.x) + r,
            p0.y.max(p1.y) + r,
        )
    }

    /// The book's drawing commands, in local space.
    pub fn drawing(&self) -> SegmentDrawing {
        let (w, h) = (self.length, self.thickness);
        SegmentDrawing {
            line_thickness: 0.0,
            line_color: 0x000000,
            fill: self.color & 0xFF_FFFF,
            body: RoundRect {
                x: -h / 2.0,
                y: -h / 2.0,
                width: w + h,
                height: h,
                ellipse_width: h,
                ellipse_height: h,
            },
            pins: [
                Circle { x: 0.0, y: 0.0, radius: PIN_RADIUS },
                Circle { x: w, y: 0.0, radius: PIN_RADIUS },
            ],
        }
    }

    /// The capsule's outline as a closed polygon in the parent space, each semicircular end
    /// split into `arc_steps` pieces (clamped to 1..=4096), clockwise on screen starting at the pivot's
    /// top tangent point. Useful for drawing without a round-rect primitive and for hit tests.
    pub fn outline(&self, arc_steps: usize) -> Vec<Point> {
        let steps = arc_steps.clamp(1, 4096);
        let r = self.thickness / 2.0;
        let m = self.matrix();
        let mut pts = Vec::with_capacity(2 * steps + 2);
        // End cap around the far pin: from straight up (−90°) clockwise to straight down.
        for i in 0..=steps {
            let t = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * i as f64 / steps as f64;
            pts.push(Point::new(self.length + r * t.cos(), r * t.sin()));
        }
        // Cap around the pivot: from straight down clockwise to straight up.
        for i in 0..=steps {
            let t = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * i as f64 / steps as f64;
            pts.push(Point::new(r * t.cos(), r * t.sin()));
        }
        pts.into_iter().map(|p| m.transform_point(p)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: Point, x: f64, y: f64, tol: f64) -> bool {
        (a.x - x).abs() < tol && (a.y - y).abs() < tol
    }

    #[test]
    fn pin_at_book_angles() {
        // Segment(100,20) at (100,100).
        let mut s = Segment::new(100.0, 20.0).at(100.0, 100.0);
        assert!(near(s.pin(), 200.0, 100.0, 1e-9));
        s.set_rotation(90.0);
        assert!(near(s.pin(), 100.0, 200.0, 1e-9));
        s.set_rotation(45.0);
        assert!(near(s.pin(), 170.7106781, 170.7106781, 1e-7));
        s.set_rotation(-90.0);
        assert!(near(s.pin(), 100.0, 0.0, 1e-9));
    }

    #[test]
    fn local_bounds_and_drawing() {
        // Segment(100,20) spans 120×20, Segment(50,15) 65×15.
        let b = Segment::new(100.0, 20.0).local_bounds();
        assert_eq!((b.x, b.y, b.width, b.height), (-10.0, -10.0, 120.0, 20.0));
        let b = Segment::new(50.0, 15.0).local_bounds();
        assert_eq!((b.width, b.height), (65.0, 15.0));
        let d = Segment::new(100.0, 20.0).drawing();
        assert_eq!(d.fill, 0xffffff, "default colour draws white");
        assert_eq!((d.line_thickness, d.line_color), (0.0, 0x000000));
        assert_eq!(
            d.body,
            RoundRect {
                x: -10.0,
                y: -10.0,
                width: 120.0,
                height: 20.0,
                ellipse_width: 20.0,
                ellipse_height: 20.0
            }
        );
        assert_eq!(d.pins[0], Circle { x: 0.0, y: 0.0, radius: 2.0 });
        assert_eq!(d.pins[1], Circle { x: 100.0, y: 0.0, radius: 2.0 });
        assert_eq!(Segment::new(1.0, 1.0).with_color(0x12ff0000).drawing().fill, 0xff0000);
    }

    #[test]
    fn rotation_normalises_like_flash() {
        // 450 → 90, 300 → −60, 405 → 45; the pin does not change.
        let mut s = Segment::new(100.0, 20.0).at(5.0, 7.0);
        for (set, read) in [(450.0, 90.0), (300.0, -60.0), (405.0, 45.0), (-180.0, 180.0)] {
            let raw = Point::new(
                5.0 + 100.0 * f64::to_radians(set).cos(),
                7.0 + 100.0 * f64::to_radians(set).sin(),
            );
            s.set_rotation(set);
            assert_eq!(s.rotation(), read);
            assert!(near(s.pin(), raw.x, raw.y, 1e-9));
        }
        assert_eq!(normalize_degrees(-270.0), 90.0);
        assert_eq!(normalize_degrees(180.0), 180.0);
    }

    #[test]
    fn bad_input_is_defined() {
        let mut s = Segment::new(f64::NAN, -3.0);
        assert_eq!((s.length, s.thickness), (0.0, 0.0));
        assert_eq!(s.pin(), Point::ZERO);
        s.set_rotation(30.0);
        s.set_rotation(f64::NAN);
        s.set_rotation(f64::INFINITY);
        assert_eq!(s.rotation(), 30.0);
        assert!(normalize_degrees(f64::NAN).is_nan());
        let b = s.bounds_in_parent();
        assert_eq!((b.width, b.height), (0.0, 0.0));
    }

    #[test]
    fn flash_bounds_vs_tight_bounds() {
        // bottom offset below y for Segment(50,10); tight value in the second column.
        let cases = [
            (0.0, 5.0, 5.0),
            (30.0, 31.8301, 30.0),
            (45.0, 42.4264, 40.3553),
            (90.0, 55.0, 55.0),
            (135.0, 42.4264, 40.3553),
        ];
        for (deg, flash, tight) in cases {
            let mut s = Segment::new(50.0, 10.0).at(10.0, 20.0);
            s.set_rotation(deg);
            assert!((s.bounds_in_parent().bottom() - 20.0 - flash).abs() < 1e-4, "{deg}");
            assert!((s.tight_bounds_in_parent().bottom() - 20.0 - tight).abs() < 1e-4, "{deg}");
        }
    }

    #[test]
    fn outline_hugs_the_capsule() {
        let mut s = Segment::new(100.0, 20.0).at(50.0, 50.0);
        s.set_rotation(30.0);
        let pts = s.outline(8);
        assert_eq!(pts.len(), 18);
        let (p0, p1) = (s.position(), s.pin());
        for p in &pts {
            // Every outline point is exactly thickness/2 from the pin-to-pin line segment.
            let d = p1 - p0;
            let t = ((*p - p0).dot(d) / d.dot(d)).clamp(0.0, 1.0);
            let dist = Point::distance(*p, p0 + d * t);
            assert!((dist - 10.0).abs() < 1e-9);
        }
        assert_eq!(Segment::new(1.0, 1.0).outline(0).len(), 4);
        assert_eq!(Segment::new(1.0, 1.0).outline(usize::MAX).len(), 2 * 4096 + 2);
    }
}
