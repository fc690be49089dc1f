//! Easing (chapter 8): proportional motion, where the velocity is a fraction of the distance.
//!
//! Easing never quite arrives (each frame covers only a fraction of what is left), so
//! [`Easing::step`] stops "close enough" and snaps to the target, as the book's EasingOff does.
//! The same one-liner eases any number: alpha, rotation, a colour channel.

use crate::geom::Point;

/// One easing step of a number: `value + (target − value) · easing`.
///
/// An easing closer to 1 is faster; 1 jumps straight there; 0 never moves.
///
/// ```
/// use kinetica_core::motion::easing::ease;
/// let mut x = 0.0;
/// let xs: Vec<f64> = (0..4).map(|_| { x = ease(x, 100.0, 0.2); x }).collect();
/// assert_eq!(xs[..3], [20.0, 36.0, 48.8]);
/// assert!((xs[3] - 59.04).abs() < 1e-12);
/// ```
pub fn ease(value: f64, target: f64, easing: f64) -> f64 {
    let v = (target - value) * easing;
    value + v
}

/// One easing step of a point toward `target`, both axes with the same factor.
pub fn ease_point(pos: &mut Point, target: Point, easing: f64) {
    pos.x = ease(pos.x, target.x, easing);
    pos.y = ease(pos.y, target.y, easing);
}

/// Easing with a stop: once within `stop_distance` it snaps to the target and reports arrival.
///
/// ```
/// use kinetica_core::{geom::Point, motion::easing::Easing};
/// let e = Easing::new(0.2);
/// let mut pos = Point::ZERO;
/// let mut frames = 0;
/// while !e.step(&mut pos, Point::new(275.0, 0.0)) { frames += 1; }
/// assert_eq!(pos.x, 275.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Easing {
    /// Fraction of the remaining distance covered per frame.
    pub easing: f64,
    /// The "close enough" distance: strictly closer than this snaps (the book uses 1 px).
    pub stop_distance: f64,
}

impl Easing {
    /// Easing with the book's 1-pixel stop distance.
    pub const fn new(easing: f64) -> Self {
        Easing { easing, stop_distance: 1.0 }
    }

    /// One frame in the book's order: measure, and either snap (returning `true`) or ease.
    ///
    /// The distance is the straight-line one (`sqrt(dx² + dy²)`); a NaN distance is never
    /// "close enough", so NaN input eases (to NaN) and never reports arrival.
    pub fn step(&self, pos: &mut Point, target: Point) -> bool {
        let dx = target.x - pos.x;
        let dy = target.y - pos.y;
        if (dx * dx + dy * dy).sqrt() < self.stop_distance {
            *pos = target;
            return true;
        }
        pos.x += dx * self.easing;
        pos.y += dy * self.easing;
        false
    }

    /// The 1-D form: `|dx| < stop_distance` snaps, otherwise `x += dx · easing`.
    ///
    /// It tests `|dx|`, not `dx`: approaching from the right, dx is negative and `dx < 1`
    /// would stop at once.
    pub fn step_1d(&self, x: &mut f64, target: f64) -> bool {
        let dx = target - *x;
        if dx.abs() < self.stop_distance {
            *x = target;
            return true;
        }
        *x += dx * self.easing;
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(easing: f64, n: usize) -> Vec<f64> {
        let mut x = 0.0;
        (0..n)
            .map(|_| {
                x = ease(x, 100.0, easing);
                x
            })
            .collect()
    }

    #[test]
    fn easing_02_sequence() {
        // 5.6 Easing 0.2
        let book =
            [20.0, 36.0, 48.8, 59.04, 67.232, 73.7856, 79.02848, 83.222784, 86.578227, 89.262582];
        let xs = run(0.2, 25);
        for (a, b) in xs.iter().zip(book) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
        // within 1 px after frame 21
        assert!(100.0 - xs[19] >= 1.0);
        assert!((xs[20] - 99.0777).abs() < 1e-4 && 100.0 - xs[20] < 1.0);
    }

    #[test]
    fn easing_05_sequence() {
        // 5.6 Easing 0.5 (the book's trace)
        let xs = run(0.5, 20);
        assert_eq!(xs[..6], [50.0, 75.0, 87.5, 93.75, 96.875, 98.4375]);
        assert_eq!(xs[18], 99.99980926513672);
        assert_eq!(xs[19], 99.99990463256836);
        // appendix: easing 0.1 gives 10, 19, 27.1
        let xs = run(0.1, 3);
        assert!(
            (xs[0] - 10.0).abs() < 1e-12
                && (xs[1] - 19.0).abs() < 1e-12
                && (xs[2] - 27.1).abs() < 1e-12
        );
    }

    #[test]
    fn easing_in_2d() {
        // 5.6 Easing1: (275, 200) from (0, 0)
        let mut p = Point::ZERO;
        let t = Point::new(275.0, 200.0);
        let expect = [(55.0, 40.0), (99.0, 72.0), (134.2, 97.6)];
        for (x, y) in expect {
            ease_point(&mut p, t, 0.2);
            assert!((p.x - x).abs() < 1e-9 && (p.y - y).abs() < 1e-9);
        }
        // EaseToMouse: mouse at (100, 100)
        let mut p = Point::ZERO;
        ease_point(&mut p, Point::new(100.0, 100.0), 0.2);
        assert_eq!(p, Point::new(20.0, 20.0));
        ease_point(&mut p, Point::new(100.0, 100.0), 0.2);
        assert!((p.x - 36.0).abs() < 1e-12);
    }

    fn frames_to_done(width: f64) -> usize {
        let e = Easing::new(0.2);
        let mut x = 0.0;
        (1..).find(|_| e.step_1d(&mut x, width / 2.0)).unwrap()
    }

    #[test]
    fn easing_off_stops_on_the_book_frame() {
        // 5.6 EasingOff
        assert_eq!(frames_to_done(550.0), 27);
        assert_eq!(frames_to_done(500.0), 26);
        // approaching from the right uses |dx|
        let e = Easing::new(0.2);
        let mut x = 300.0;
        assert!(!e.step_1d(&mut x, 100.0));
        assert_eq!(x, 260.0);
        // 2-D stop snaps exactly
        let mut p = Point::new(99.5, 100.5);
        assert!(e.step(&mut p, Point::new(100.0, 100.0)));
        assert_eq!(p, Point::new(100.0, 100.0));
        let mut p = Point::new(f64::NAN, 0.0);
        assert!(!e.step(&mut p, Point::ZERO));
    }

    #[test]
    fn easing_other_properties() {
        // 5.7 Colour: red 255 → 0, easing 0.2; `red << 16` truncates
        let mut red = 255.0;
        let book = [
            (204.0, 0xCC0000u32),
            (163.2, 0xA30000),
            (130.56, 0x820000),
            (104.448, 0x680000),
            (83.5584, 0x530000),
        ];
        for (r, packed) in book {
            red = ease(red, 0.0, 0.2);
            assert!((red - r).abs() < 1e-9);
            assert_eq!((red as u32) << 16, packed);
        }
        // 5.7 Rotation 90 → 270 without normalisation
        let mut rot = 90.0;
        for r in [126.0, 154.8, 177.84, 196.272] {
            rot = ease(rot, 270.0, 0.2);
            assert!((rot - r).abs() < 1e-9);
        }
        // 5.7 Rotation with Flash's (−180, 180] read-back never settles: it cycles
        let mut rot: f64 = 90.0;
        let book = [
            126.0, 154.8, 177.84, -163.73, -76.98, -7.59, 47.93, 92.35, 127.88, 156.3, 179.04,
            -162.77,
        ];
        for r in book {
            rot = crate::motion::trig::normalize_degrees(ease(rot, 270.0, 0.2));
            assert!((rot - r).abs() < 0.01, "{rot} vs {r}");
        }
        // 5.7 Alpha 0 → 1
        let mut a = 0.0;
        for v in [0.2, 0.36, 0.488] {
            a = ease(a, 1.0, 0.2);
            assert!((a - v).abs() < 1e-12);
        }
    }
}
