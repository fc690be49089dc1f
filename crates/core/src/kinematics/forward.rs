//! Forward kinematics (chapter 13): posing chains from joint angles, the walk cycle and the
//! self-propelled `Walker` with gravity, floor contact and screen wrap.

use super::{KinematicsError, Segment};
use crate::geom::Point;
use std::f64::consts::PI;

/// How a chain's joint angles are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointMode {
    /// Each angle is the segment's own rotation, ignoring its parent's: the book's first
    /// `TwoSegments`, which looks "gyro-stabilised".
    Absolute,
    /// Each angle is added to the parent's rotation (`TwoSegments2` onward): an arm.
    Relative,
}

/// Moves `child`'s pivot onto `parent`'s end pin.
pub fn pin_to(child: &mut Segment, parent: &Segment) {
    child.set_position(parent.pin());
}

/// Poses a chain from joint angles in degrees: `segments[0]` keeps its pivot and each later
/// segment is pinned to the end of the one before it.
///
/// Relative angles add to the parent's rotation *as read back* (normalised), as the book's
/// `seg1.rotation = seg0.rotation + angle` does.
///
/// # Errors
/// [`KinematicsError::LengthMismatch`] when there is not exactly one angle per segment; the
/// chain is then left untouched.
pub fn pose_chain(
    segments: &mut [Segment],
    angles: &[f64],
    mode: JointMode,
) -> Result<(), KinematicsError> {
    if segments.len() != angles.len() {
        return Err(KinematicsError::LengthMismatch {
            segments: segments.len(),
            values: angles.len(),
        });
    }
    for i in 0..segments.len() {
        let base = match (mode, i) {
            (JointMode::Relative, i) if i > 0 => segments[i - 1].rotation(),
            _ => 0.0,
        };
        segments[i].set_rotation(base + angles[i]);
        if i > 0 {
            let pin = segments[i - 1].pin();
            segments[i].set_position(pin);
        }
    }
    Ok(())
}

/// The end pin of the last segment of a chain, or `None` for an empty chain.
pub fn chain_tip(segments: &[Segment]) -> Option<Point> {
    segments.last().map(Segment::pin)
}

/// A tweakable parameter: the book's `SimpleSlider(min, max, value)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamRange {
    /// Lowest value (the slider's bottom).
    pub min: f64,
    /// Highest value (the slider's top).
    pub max: f64,
    /// Starting value.
    pub default: f64,
}

impl ParamRange {
    /// `value` clamped into `[min, max]`, as the slider's constructor and setter do.
    /// NaN gives `min`.
    pub fn clamp(&self, value: f64) -> f64 {
        if value.is_nan() { self.min } else { value.clamp(self.min, self.max) }
    }

    /// Where the book's vertical slider draws its handle for `value`, `travel` pixels of handle
    /// movement (94 for the 100-px SimpleSlider): the top is `max` and the bottom `min`.
    /// A range with `min == max` puts the handle at the top.
    pub fn handle_y(&self, value: f64, travel: f64) -> f64 {
        let span = self.max - self.min;
        if span == 0.0 {
            return 0.0;
        }
        travel - (self.clamp(value) - self.min) / span * travel
    }

    /// The value the slider reports with its handle at `handle_y` (clamped to the track).
    /// A zero `travel` gives `max`.
    pub fn value_at(&self, handle_y: f64, travel: f64) -> f64 {
        if travel == 0.0 || handle_y.is_nan() {
            return self.max;
        }
        let y = handle_y.clamp(0.0, travel);
        (travel - y) / travel * (self.max - self.min) + self.min
    }
}

/// The walk cycle's parameters (Table 13-1). Angles in degrees, `calf_offset` in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkParams {
    /// Cycle advance per frame, radians.
    pub speed: f64,
    /// Thigh swing either side of `thigh_base`, degrees.
    pub thigh_range: f64,
    /// Thigh angle at the middle of the swing, degrees (90 points straight down).
    pub thigh_base: f64,
    /// Half the knee's bend range, degrees; the knee bends from 0 to twice this, one way only.
    pub calf_range: f64,
    /// Phase of the knee relative to the thigh, radians (keep within ±π).
    pub calf_offset: f64,
}

impl WalkParams {
    /// Speed slider: 0 to 0.3, default 0.12.
    pub const SPEED: ParamRange = ParamRange { min: 0.0, max: 0.3, default: 0.12 };
    /// Thigh range slider: 0 to 90, default 45.
    pub const THIGH_RANGE: ParamRange = ParamRange { min: 0.0, max: 90.0, default: 45.0 };
    /// Thigh base slider: 0 to 180, default 90.
    pub const THIGH_BASE: ParamRange = ParamRange { min: 0.0, max: 180.0, default: 90.0 };
    /// Calf range slider: 0 to 90, default 45.
    pub const CALF_RANGE: ParamRange = ParamRange { min: 0.0, max: 90.0, default: 45.0 };
    /// Calf offset slider: −3.14 to 3.14, default −1.57 (not exactly −π/2).
    // The book's slider uses these rounded numbers, and the golden values depend on them.
    #[allow(clippy::approx_constant)]
    pub const CALF_OFFSET: ParamRange = ParamRange { min: -3.14, max: 3.14, default: -1.57 };

    /// Thigh rotation at `cycle`: `sin(cycle)·thigh_range + thigh_base`, degrees.
    pub fn thigh_angle(&self, cycle: f64) -> f64 {
        cycle.sin() * self.thigh_range + self.thigh_base
    }

    /// Knee bend at `cycle`, relative to the thigh:
    /// `sin(cycle + calf_offset)·calf_range + calf_range`, degrees.
    pub fn calf_angle(&self, cycle: f64) -> f64 {
        (cycle + self.calf_offset).sin() * self.calf_range + self.calf_range
    }
}

impl Default for WalkParams {
    /// The book's slider defaults.
    fn default() -> Self {
        WalkParams {
            speed: Self::SPEED.default,
            thigh_range: Self::THIGH_RANGE.default,
            thigh_base: Self::THIGH_BASE.default,
            calf_range: Self::CALF_RANGE.default,
            calf_offset: Self::CALF_OFFSET.default,
        }
    }
}

/// The gravity slider of `RealWalk`: 0 to 1, default 0.2.
pub const GRAVITY: ParamRange = ParamRange { min: 0.0, max: 1.0, default: 0.2 };

/// Phase between the two legs of a walk or run.
pub const WALK_PHASE: f64 = PI;
/// Phase between the two legs of a gallop.
pub const GALLOP_PHASE: f64 = PI / 2.0;

/// A thigh with a calf hanging off its end pin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leg {
    /// The upper segment; its pivot is the hip.
    pub thigh: Segment,
    /// The lower segment; its end pin is the foot.
    pub calf: Segment,
}

impl Leg {
    /// A leg with its hip at `hip`, both segments at rotation 0 and the calf on the thigh's pin.
    pub fn new(thigh: Segment, calf: Segment, hip: Point) -> Leg {
        let mut leg = Leg { thigh, calf };
        leg.thigh.set_position(hip);
        pin_to(&mut leg.calf, &leg.thigh);
        leg
    }

    /// The foot: the calf's end pin.
    pub fn foot(&self) -> Point {
        self.calf.pin()
    }

    /// Poses the leg for `cycle` (the book's `walk(segA, segB, cyc)`) and stores the foot's
    /// displacement since the previous pose in `calf.vx`/`calf.vy`.
    pub fn walk(&mut self, cycle: f64, params: &WalkParams) {
        let foot = self.calf.pin();
        self.thigh.set_rotation(params.thigh_angle(cycle));
        self.calf.set_rotation(self.thigh.rotation() + params.calf_angle(cycle));
        pin_to(&mut self.calf, &self.thigh);
        let moved = self.calf.pin() - foot;
        self.calf.vx = moved.x;
        self.calf.vy = moved.y;
    }
}

/// Which box the walker's floor test measures around each calf.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FloorRule {
    /// Flash's `getBounds`: the box around the rotated local box (the book's behaviour).
    #[default]
    FlashBounds,
    /// The tight box around the rotated capsule.
    Tight,
}

/// The book's `RealWalk`: two legs that fall under gravity, push off the floor with their feet
/// and wrap around the stage edges.
#[derive(Debug, Clone, PartialEq)]
pub struct Walker {
    /// Front and back leg; the second one runs half a cycle behind.
    pub legs: [Leg; 2],
    /// Body velocity x, px per frame.
    pub vx: f64,
    /// Body velocity y, px per frame.
    pub vy: f64,
    /// Current phase of the walk cycle, radians.
    pub cycle: f64,
    /// Gait parameters.
    pub params: WalkParams,
    /// Added to `vy` each frame.
    pub gravity: f64,
    /// The floor's y (the stage height).
    pub floor: f64,
    /// The stage width; the walker wraps 100 px beyond either edge.
    pub stage_width: f64,
    /// How the floor contact is measured.
    pub floor_rule: FloorRule,
}

/// What one [`Walker::step`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WalkStep {
    /// How many feet were pushed up out of the floor this frame (0, 1 or 2).
    pub contacts: u8,
    /// Whether the walker wrapped to the other side of the stage.
    pub wrapped: bool,
}

impl Walker {
    /// Margin beyond the stage edges before the walker wraps.
    pub const WRAP_MARGIN: f64 = 100.0;

    /// `RealWalk`'s setup on a `stage_width × stage_height` stage: thighs `Segment(50, 15)` and
    /// calves `Segment(50, 10)`, both hips at (200, 100), at rest, default sliders.
    pub fn new(stage_width: f64, stage_height: f64) -> Walker {
        let hip = Point::new(200.0, 100.0);
        let leg = Leg::new(Segment::new(50.0, 15.0), Segment::new(50.0, 10.0), hip);
        Walker {
            legs: [leg, leg],
            vx: 0.0,
            vy: 0.0,
            cycle: 0.0,
            params: WalkParams::default(),
            gravity: GRAVITY.default,
            floor: stage_height,
            stage_width,
            floor_rule: FloorRule::FlashBounds,
        }
    }

    /// One frame, in the book's order: gravity and body motion, both legs posed, the cycle
    /// advanced, each foot checked against the floor, then the wrap.
    ///
    /// A foot below the floor lifts the whole body by the overlap and sets the body velocity
    /// against the foot's own motion, so the foot "sticks" and the body is pushed along. When
    /// both feet touch in one frame the second correction re-injects the body's old velocity,
    /// exactly as the book's code does.
    pub fn step(&mut self) -> WalkStep {
        self.vy += self.gravity;
        for leg in &mut self.legs {
            leg.thigh.x += self.vx;
            leg.thigh.y += self.vy;
        }
        self.legs[0].walk(self.cycle, &self.params);
        self.legs[1].walk(self.cycle + WALK_PHASE, &self.params);
        self.cycle += self.params.speed;
        let mut report = WalkStep::default();
        for i in 0..2 {
            if self.check_floor(i) {
                report.contacts += 1;
            }
        }
        report.wrapped = self.check_walls();
        report
    }

    fn calf_bottom(&self, i: usize) -> f64 {
        let calf = &self.legs[i].calf;
        match self.floor_rule {
            FloorRule::FlashBounds => calf.bounds_in_parent().bottom(),
            FloorRule::Tight => calf.tight_bounds_in_parent().bottom(),
        }
    }

    fn check_floor(&mut self, i: usize) -> bool {
        let bottom = self.calf_bottom(i);
        // `>` is false for NaN, so a NaN pose never moves the body.
        if bottom.is_nan() || bottom <= self.floor {
            return false;
        }
        let dy = bottom - self.floor;
        for leg in &mut self.legs {
            leg.thigh.y -= dy;
            leg.calf.y -= dy;
        }
        let calf = self.legs[i].calf;
        self.vx -= calf.vx;
        self.vy -= calf.vy;
        true
    }

    fn check_walls(&mut self) -> bool {
        let jump = self.stage_width + 2.0 * Self::WRAP_MARGIN;
        let x = self.legs[0].thigh.x;
        let dx = if x > self.stage_width + Self::WRAP_MARGIN {
            -jump
        } else if x < -Self::WRAP_MARGIN {
            jump
        } else {
            return false;
        };
        for leg in &mut self.legs {
            leg.thigh.x += dx;
            leg.calf.x += dx;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(p: Point, x: f64, y: f64, tol: f64) -> bool {
        (p.x - x).abs() < tol && (p.y - y).abs() < tol
    }

    fn two(x: f64, y: f64) -> [Segment; 2] {
        [Segment::new(100.0, 20.0).at(x, y), Segment::new(100.0, 20.0)]
    }

    #[test]
    fn two_segments_relative_and_absolute() {
        // TwoSegments2 with sliders 30 and −60.
        let mut arm = two(100.0, 100.0);
        pose_chain(&mut arm, &[30.0, -60.0], JointMode::Relative).unwrap();
        assert!(near(arm[1].position(), 186.6025404, 150.0, 1e-7));
        assert!((arm[1].rotation() + 30.0).abs() < 1e-12);
        assert!(near(chain_tip(&arm).unwrap(), 273.2050808, 100.0, 1e-7));
        // The absolute (gyro-stabilised) version.
        pose_chain(&mut arm, &[30.0, -60.0], JointMode::Absolute).unwrap();
        assert!(near(arm[1].pin(), 236.6025404, 63.3974596, 1e-7));
    }

    #[test]
    fn pose_chain_rejects_mismatched_angles() {
        let mut arm = two(0.0, 0.0);
        let before = arm;
        let e = pose_chain(&mut arm, &[1.0], JointMode::Relative).unwrap_err();
        assert_eq!(e, KinematicsError::LengthMismatch { segments: 2, values: 1 });
        assert!(e.to_string().contains("2 segments"));
        assert_eq!(arm, before);
        assert!(pose_chain(&mut [], &[], JointMode::Relative).is_ok());
        assert_eq!(chain_tip(&[]), None);
    }

    #[test]
    fn walking1_to_3_first_frame() {
        // Walking1: cycle 0.05, the same angle on both joints.
        let angle = 0.05f64.sin() * 90.0;
        assert!((angle - 4.4981252).abs() < 1e-7);
        let mut leg = two(200.0, 200.0);
        pose_chain(&mut leg, &[angle, angle], JointMode::Relative).unwrap();
        assert!((leg[1].rotation() - 8.9962505).abs() < 1e-7);
        assert!(near(leg[1].position(), 299.6919900, 207.8426476, 1e-7));
        assert!(near(leg[1].pin(), 398.4618476, 223.4796304, 1e-7));
        // Walking2: thigh 45 around 90, knee 0..90.
        let p2 = WalkParams {
            thigh_range: 45.0,
            thigh_base: 90.0,
            calf_range: 45.0,
            calf_offset: 0.0,
            speed: 0.05,
        };
        assert!((p2.thigh_angle(0.05) - 92.2490626).abs() < 1e-7);
        assert!((p2.calf_angle(0.05) - 47.2490626).abs() < 1e-7);
        pose_chain(&mut leg, &[p2.thigh_angle(0.05), p2.calf_angle(0.05)], JointMode::Relative)
            .unwrap();
        assert!((leg[1].rotation() - 139.4981252).abs() < 1e-7);
        // Walking3: the knee a quarter cycle behind.
        let p3 = WalkParams { calf_offset: -PI / 2.0, ..p2 };
        assert!((p3.calf_angle(0.05) - 0.0562383).abs() < 1e-7);
    }

    #[test]
    fn walking5_first_frame() {
        // Walking5 at cycle 0 with the default sliders.
        let p = WalkParams::default();
        let hip = Point::new(200.0, 100.0);
        let mut a = Leg::new(Segment::new(100.0, 30.0), Segment::new(100.0, 20.0), hip);
        let mut b = a;
        a.walk(0.0, &p);
        b.walk(WALK_PHASE, &p);
        assert!((a.thigh.rotation() - 90.0).abs() < 1e-12);
        assert!((a.calf.rotation() - 90.0000143).abs() < 1e-7);
        assert!(near(a.calf.position(), 200.0, 200.0, 1e-9));
        assert!(near(a.foot(), 199.9999751, 300.0, 1e-7));
        assert!((b.thigh.rotation() - 90.0).abs() < 1e-12);
        assert!((b.calf.rotation() - 179.9999857).abs() < 1e-7);
        assert!(near(b.foot(), 100.0, 200.0000249, 1e-7));
        // The foot velocity is the pin's displacement: from (400,100) at rest.
        assert!((a.calf.vx - (a.foot().x - 400.0)).abs() < 1e-12);
        assert!((a.calf.vy - (a.foot().y - 100.0)).abs() < 1e-12);
    }

    #[test]
    #[allow(clippy::approx_constant)]
    fn table_13_1_ranges() {
        // Table 13-1.
        let t = [
            (WalkParams::SPEED, 0.0, 0.3, 0.12),
            (WalkParams::THIGH_RANGE, 0.0, 90.0, 45.0),
            (WalkParams::THIGH_BASE, 0.0, 180.0, 90.0),
            (WalkParams::CALF_RANGE, 0.0, 90.0, 45.0),
            (WalkParams::CALF_OFFSET, -3.14, 3.14, -1.57),
            (GRAVITY, 0.0, 1.0, 0.2),
        ];
        for (r, min, max, def) in t {
            assert_eq!((r.min, r.max, r.default), (min, max, def));
        }
        let d = WalkParams::default();
        assert_eq!((d.speed, d.thigh_range, d.thigh_base), (0.12, 45.0, 90.0));
        assert_eq!((d.calf_range, d.calf_offset), (45.0, -1.57));
    }

    #[test]
    #[allow(clippy::approx_constant)]
    fn slider_mapping() {
        // handle.y with a 94-px travel.
        let cases = [
            ((-90.0, 90.0, 0.0), 47.0),
            ((-160.0, 0.0, 0.0), 0.0),
            ((0.0, 0.3, 0.12), 56.4),
            ((0.0, 90.0, 45.0), 47.0),
            ((0.0, 180.0, 90.0), 47.0),
            ((-3.14, 3.14, -1.57), 70.5),
            ((0.0, 1.0, 0.2), 75.2),
        ];
        for ((min, max, default), y) in cases {
            let r = ParamRange { min, max, default };
            assert!((r.handle_y(default, 94.0) - y).abs() < 1e-9, "{min} {max}");
        }
        let r = ParamRange { min: 0.0, max: 1.0, default: 0.2 };
        assert_eq!(r.value_at(0.0, 94.0), 1.0);
        assert_eq!(r.value_at(94.0, 94.0), 0.0);
        assert_eq!(r.value_at(500.0, 94.0), 0.0);
        assert_eq!(r.clamp(5.0), 1.0);
        assert_eq!(r.clamp(f64::NAN), 0.0);
        assert_eq!(r.value_at(f64::NAN, 94.0), 1.0);
        assert_eq!(r.value_at(3.0, 0.0), 1.0);
        let flat = ParamRange { min: 2.0, max: 2.0, default: 2.0 };
        assert_eq!(flat.handle_y(2.0, 94.0), 0.0);
    }

    #[test]
    fn real_walk_first_frames() {
        // frame 1 vy = 0.2 and seg0 (200, 100.2); frame 2 vy = 0.4, seg0.y = 100.6.
        let mut w = Walker::new(550.0, 400.0);
        w.step();
        assert!((w.vy - 0.2).abs() < 1e-12 && w.vx == 0.0);
        assert!(near(w.legs[0].thigh.position(), 200.0, 100.2, 1e-12));
        w.step();
        assert!((w.vy - 0.4).abs() < 1e-12);
        assert!((w.legs[0].thigh.y - 100.6).abs() < 1e-12);
    }

    fn first_contact(rule: FloorRule) -> (usize, Walker) {
        let mut w = Walker::new(550.0, 400.0);
        w.floor_rule = rule;
        for frame in 1..=200 {
            if w.step().contacts > 0 {
                return (frame, w);
            }
            assert_eq!(w.vx, 0.0, "vx stays 0 until the first contact");
        }
        panic!("no contact");
    }

    #[test]
    fn real_walk_first_contact_and_frame_50() {
        // first contact on frame 45 (Flash rule) or 46 (tight).
        assert_eq!(first_contact(FloorRule::FlashBounds).0, 45);
        assert_eq!(first_contact(FloorRule::Tight).0, 46);
        for (rule, y) in [(FloorRule::FlashBounds, 297.79), (FloorRule::Tight, 298.85)] {
            let mut w = Walker::new(550.0, 400.0);
            w.floor_rule = rule;
            for _ in 0..50 {
                w.step();
            }
            assert!((w.vx - 5.9940).abs() < 1e-4, "{rule:?} vx {}", w.vx);
            assert!((w.vy + 2.0018).abs() < 1e-4, "{rule:?} vy {}", w.vy);
            assert!((w.legs[0].thigh.x - 212.2).abs() < 0.05);
            assert!((w.legs[0].thigh.y - y).abs() < 0.005, "{rule:?} y {}", w.legs[0].thigh.y);
        }
    }

    /// Which feet would be below the floor after `w`'s next pose, before any correction.
    fn touching_after_pose(w: &Walker) -> [bool; 2] {
        let mut w = w.clone();
        w.vy += w.gravity;
        for leg in &mut w.legs {
            leg.thigh.x += w.vx;
            leg.thigh.y += w.vy;
        }
        w.legs[0].walk(w.cycle, &w.params);
        w.legs[1].walk(w.cycle + WALK_PHASE, &w.params);
        [w.calf_bottom(0) > w.floor, w.calf_bottom(1) > w.floor]
    }

    #[test]
    fn real_walk_single_contact_sticks_the_foot() {
        // after a one-foot contact, (vx, vy) = −(the foot's limb-only displacement).
        let mut w = Walker::new(550.0, 400.0);
        let mut checked = 0;
        for _ in 0..300 {
            let before = w.clone();
            let touching = touching_after_pose(&before);
            let r = w.step();
            if r.contacts == 1 {
                let i = if touching[0] { 0 } else { 1 };
                let mut leg = before.legs[i];
                let phase = if i == 0 { 0.0 } else { WALK_PHASE };
                let old_foot = leg.foot();
                // Pose the leg where it was, without moving the body.
                leg.walk(before.cycle + phase, &before.params);
                let limb = leg.foot() - old_foot;
                assert!((w.vx + limb.x).abs() < 1e-9 && (w.vy + limb.y).abs() < 1e-9);
                checked += 1;
            }
        }
        assert!(checked > 10);
    }

    #[test]
    fn real_walk_long_run_statistics() {
        // frames 60–400 and 60–2000: seg0.y within [288.7, 306.2], mean vx
        // ≈ 5.2 (Flash rule) vs ≈ 6.0 (tight), never both feet at once with the default sliders.
        for (rule, mean_vx, frames) in [
            (FloorRule::FlashBounds, 5.2, 400),
            (FloorRule::Tight, 6.0, 400),
            (FloorRule::FlashBounds, 5.2, 2000),
            (FloorRule::Tight, 6.0, 2000),
        ] {
            let mut w = Walker::new(550.0, 400.0);
            w.floor_rule = rule;
            let (mut sum, mut n) = (0.0, 0.0);
            for frame in 1..=frames {
                let r = w.step();
                assert!(r.contacts < 2);
                if frame >= 60 {
                    let y = w.legs[0].thigh.y;
                    assert!((288.7..=306.2).contains(&y), "{rule:?} frame {frame}: {y}");
                    sum += w.vx;
                    n += 1.0;
                }
            }
            let mean = sum / n;
            assert!((mean - mean_vx).abs() < 0.25, "{rule:?} {frames} frames: mean vx {mean}");
        }
    }

    #[test]
    fn real_walk_wraps() {
        // seg0.x = 651 → all x −= 750; −101 → all x += 750.
        for (x, dx) in [(651.0, -750.0), (-101.0, 750.0)] {
            let mut w = Walker::new(550.0, 400.0);
            w.gravity = 0.0;
            w.params.speed = 0.0;
            w.step();
            let shift = x - w.legs[0].thigh.x;
            for leg in &mut w.legs {
                leg.thigh.x += shift;
                leg.calf.x += shift;
            }
            let before = w.clone();
            let r = w.step();
            assert!(r.wrapped);
            assert!((w.legs[0].thigh.x - (x + dx)).abs() < 1e-9);
            assert!((w.legs[1].calf.x - (before.legs[1].calf.x + dx)).abs() < 1e-9);
        }
    }
}
