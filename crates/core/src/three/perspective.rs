//! Perspective projection (chapter 15): `scale = fl / (fl + z)` about a vanishing point, with
//! anything at or behind the viewer hidden.

use super::Vec3;
use crate::geom::Point;

/// The book's focal length.
pub const BOOK_FOCAL_LENGTH: f64 = 250.0;

/// The book's raw perspective scale `fl / (fl + z)`, without a guard: `+∞` at `z = −fl` and
/// negative (mirrored) behind the viewer, as in `Perspective1`.
pub fn perspective_scale(focal_length: f64, z: f64) -> f64 {
    focal_length / (focal_length + z)
}

/// Where a 3D point lands on screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// Screen position: `vanishing point + (x, y) · scale`.
    pub screen: Point,
    /// Size factor for the object (`scaleX = scaleY`), always > 0.
    pub scale: f64,
}

impl Projection {
    /// The book's atmospheric fade (`alpha = scale` in `Trees`), clamped to [0, 1] because a
    /// point in front of the picture plane has a scale above 1.
    pub fn alpha(&self) -> f64 {
        self.scale.clamp(0.0, 1.0)
    }
}

/// A viewer: focal length and vanishing point. The eye sits at `z = −focal_length`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Perspective {
    /// Distance from the eye to the picture plane (z = 0). 200–300 is usual; larger is more
    /// telephoto.
    pub focal_length: f64,
    /// Screen point where z = ∞ converges (the stage centre in every demo).
    pub vanishing_point: Point,
}

impl Default for Perspective {
    /// Focal length 250, vanishing point (0, 0).
    fn default() -> Self {
        Perspective { focal_length: BOOK_FOCAL_LENGTH, vanishing_point: Point::ZERO }
    }
}

impl Perspective {
    /// A viewer with the given focal length and vanishing point.
    pub const fn new(focal_length: f64, vanishing_point: Point) -> Perspective {
        Perspective { focal_length, vanishing_point }
    }

    /// Whether a point at depth `z` is in front of the eye: `z > −fl` (the book's guard from
    /// `Perspective2` on). False for NaN, and for a focal length that is not finite and > 0.
    pub fn is_visible(&self, z: f64) -> bool {
        let fl = self.focal_length;
        fl.is_finite() && fl > 0.0 && z.is_finite() && fl + z > 0.0
    }

    /// The scale at depth `z`, or `None` when the point is hidden (see
    /// [`is_visible`](Self::is_visible)).
    pub fn scale(&self, z: f64) -> Option<f64> {
        self.is_visible(z).then(|| perspective_scale(self.focal_length, z))
    }

    /// Projects `p`, or `None` when it is at or behind the viewer. A non-finite x or y also
    /// gives `None`.
    pub fn project(&self, p: Vec3) -> Option<Projection> {
        let scale = self.scale(p.z)?;
        let screen =
            Point::new(self.vanishing_point.x + p.x * scale, self.vanishing_point.y + p.y * scale);
        screen.is_finite().then_some(Projection { screen, scale })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn book_scales() {
        let p = Perspective::default();
        let cases = [
            (0.0, 1.0),
            (250.0, 0.5),
            (9750.0, 0.025),
            (100.0, 0.7142857142857143),
            (200.0, 0.5555555555555556),
            (300.0, 0.45454545454545453),
        ];
        for (z, s) in cases {
            assert!((p.scale(z).unwrap() - s).abs() < 1e-12, "{z}");
        }
    }

    #[test]
    fn projects_about_the_vanishing_point() {
        // (200, 300) at z = 250 → vp + (100, 150).
        let p = Perspective::new(250.0, Point::new(275.0, 200.0));
        let r = p.project(Vec3::new(200.0, 300.0, 250.0)).unwrap();
        assert_eq!(r.screen, Point::new(375.0, 350.0));
        assert_eq!(r.scale, 0.5);
        assert_eq!(r.alpha(), 0.5);
        assert_eq!(p.project(Vec3::new(0.0, 0.0, -200.0)).unwrap().alpha(), 1.0);
    }

    #[test]
    fn behind_the_viewer() {
        assert_eq!(perspective_scale(250.0, -250.0), f64::INFINITY);
        assert_eq!(perspective_scale(250.0, -500.0), -1.0);
        let p = Perspective::default();
        assert_eq!(p.scale(-249.0), Some(250.0));
        assert!(p.is_visible(-249.999));
        assert!(!p.is_visible(-250.0));
        assert_eq!(p.scale(-250.0), None);
        assert_eq!(p.project(Vec3::new(1.0, 1.0, -500.0)), None);
        // Bad input: NaN depth, bad focal lengths, huge coordinates.
        assert_eq!(p.scale(f64::NAN), None);
        assert_eq!(p.scale(f64::INFINITY), None);
        for fl in [0.0, -250.0, f64::NAN, f64::INFINITY] {
            assert_eq!(Perspective::new(fl, Point::ZERO).scale(10.0), None, "{fl}");
        }
        assert_eq!(p.project(Vec3::new(f64::NAN, 0.0, 0.0)), None);
    }
}
