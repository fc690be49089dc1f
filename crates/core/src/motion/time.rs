//! Time-based and timer-based motion (chapter 19): moving by the clock, not by the frame.
//!
//! Frame rates are inaccurate; with velocities in pixels **per second** and the elapsed time
//! measured each frame, an object moves at the same speed at any frame rate. Conversions:
//! `v_px/s = v_px/frame · fps` and `a_px/s² = a_px/frame² · fps²` (0.5 at 30 fps is 450).

use crate::geom::Point;

/// Converts a per-frame velocity to per-second: `v · fps` (10 px/frame at 30 fps = 300 px/s).
pub fn per_second(per_frame: f64, fps: f64) -> f64 {
    per_frame * fps
}

/// Converts a per-frame² acceleration to per-second²: `a · fps²` (0.5 at 30 fps = 450).
pub fn per_second_squared(per_frame2: f64, fps: f64) -> f64 {
    per_frame2 * fps * fps
}

/// The book's frame clock: remembers the last `getTimer()` reading and reports the seconds
/// since then.
///
/// ```
/// use kinetica_core::motion::time::FrameClock;
/// let mut clock = FrameClock::new(0);
/// assert_eq!(clock.elapsed_seconds(100), 0.1);
/// assert_eq!(clock.elapsed_seconds(250), 0.15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrameClock {
    /// The last reading, in milliseconds.
    pub last_ms: u64,
    /// Optional cap on one frame's elapsed time in ms. The book has none, so a stall (hidden
    /// window, debugger) gives one huge step that can tunnel through walls; a cap avoids it.
    pub max_elapsed_ms: Option<u64>,
}

impl FrameClock {
    /// Starts the clock at `now_ms` (the book reads `getTimer()` in `init`).
    pub const fn new(now_ms: u64) -> Self {
        FrameClock { last_ms: now_ms, max_elapsed_ms: None }
    }

    /// `elapsed = now − last; last = now`, in seconds (`elapsed / 1000`).
    ///
    /// A clock that goes backwards gives 0, not a negative step.
    pub fn elapsed_seconds(&mut self, now_ms: u64) -> f64 {
        let mut ms = now_ms.saturating_sub(self.last_ms);
        self.last_ms = now_ms;
        if let Some(cap) = self.max_elapsed_ms {
            ms = ms.min(cap);
        }
        ms as f64 / 1000.0
    }
}

/// One time-based step of `dt` seconds: `v += a·dt`, then `pos += v·dt`.
///
/// The same semi-implicit order as the frame-based code. With constant velocity the distance
/// is exactly `v·t` for any split of `t` into frames; with acceleration it is only "just about
/// equal" across frame rates (232.5 px after 1 s of 450 px/s² at 30 fps, 225 exactly).
///
/// ```
/// use kinetica_core::{geom::Point, motion::time::step_seconds};
/// let (mut p, mut v) = (Point::ZERO, Point::new(300.0, 0.0));
/// step_seconds(&mut p, &mut v, Point::ZERO, 0.5);
/// assert_eq!(p.x, 150.0);
/// ```
pub fn step_seconds(pos: &mut Point, vel: &mut Point, accel: Point, dt: f64) {
    vel.x += accel.x * dt;
    vel.y += accel.y * dt;
    pos.x += vel.x * dt;
    pos.y += vel.y * dt;
}

/// The tick arithmetic of a repeating timer on a virtual clock (timer-based motion).
///
/// Ticks fall every `delay_ms` after [`Ticker::start`]; [`Ticker::advance`] says how many fell
/// due up to a time. A display-list `Timer` can wrap this; on its own it drives "move 5 px per
/// tick" independently of the frame rate.
///
/// ```
/// use kinetica_core::motion::time::Ticker;
/// let mut t = Ticker::new(1000, 5);
/// t.start(0);
/// assert_eq!(t.advance(2500, None), 2);
/// assert_eq!(t.advance(10_000, None), 3);
/// assert!(!t.running); // stopped after its 5 ticks
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ticker {
    /// Milliseconds between ticks; 0 is treated as 1 so a tick never repeats forever in one call.
    pub delay_ms: u64,
    /// How many ticks before stopping; 0 means never stop.
    pub repeat_count: u32,
    /// Ticks delivered so far.
    pub current_count: u32,
    /// Whether ticks are being counted.
    pub running: bool,
    /// When the next tick falls due, in ms.
    pub next_due_ms: u64,
}

impl Ticker {
    /// A stopped ticker.
    pub const fn new(delay_ms: u64, repeat_count: u32) -> Self {
        Ticker { delay_ms, repeat_count, current_count: 0, running: false, next_due_ms: 0 }
    }

    /// Starts (or resumes) counting at `now_ms`; the first tick falls one delay later.
    pub fn start(&mut self, now_ms: u64) {
        self.running = true;
        self.next_due_ms = now_ms.saturating_add(self.delay_ms.max(1));
    }

    /// Stops counting; `current_count` is kept.
    pub fn stop(&mut self) {
        self.running = false;
    }

    /// The ticks due up to `now_ms`, at most `cap` of them (a per-frame limit such as the
    /// player's; ticks beyond the cap are dropped, not delivered later). Stops itself when
    /// `repeat_count` is reached.
    pub fn advance(&mut self, now_ms: u64, cap: Option<u32>) -> u32 {
        if !self.running || now_ms < self.next_due_ms {
            return 0;
        }
        let delay = self.delay_ms.max(1);
        let due = (now_ms - self.next_due_ms) / delay + 1;
        self.next_due_ms = self.next_due_ms.saturating_add(due.saturating_mul(delay));
        let mut n = u32::try_from(due).unwrap_or(u32::MAX);
        if let Some(c) = cap {
            n = n.min(c);
        }
        if self.repeat_count > 0 {
            n = n.min(self.repeat_count.saturating_sub(self.current_count));
        }
        self.current_count = self.current_count.saturating_add(n);
        if self.repeat_count > 0 && self.current_count >= self.repeat_count {
            self.running = false;
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_time_based(fps: u64, accel: f64, v0: f64) -> (f64, f64) {
        let mut clock = FrameClock::new(0);
        let (mut p, mut v) = (Point::ZERO, Point::new(v0, 0.0));
        let mut frame = 1u64;
        loop {
            let now = (frame * 1000).div_ceil(fps).min(1000); // integer-ms getTimer readings
            let dt = clock.elapsed_seconds(now);
            step_seconds(&mut p, &mut v, Point::new(accel, 0.0), dt);
            if now >= 1000 {
                return (p.x, v.x);
            }
            frame += 1;
        }
    }

    #[test]
    fn constant_velocity_is_frame_rate_independent() {
        // 5.9: 300 px/s over 1 s at 7, 10, 30 and 60 fps
        for fps in [7, 10, 30, 60] {
            assert!((run_time_based(fps, 0.0, 300.0).0 - 300.0).abs() < 1e-9, "{fps}");
        }
    }

    #[test]
    fn gravity_is_only_about_equal() {
        // 5.9 table, semi-implicit: 247.5 / 232.5 / 228.75
        for (fps, expect) in [(10, 247.5), (30, 232.5), (60, 228.75)] {
            let dt = 1.0 / fps as f64;
            let (mut p, mut v) = (Point::ZERO, Point::ZERO);
            for _ in 0..fps {
                step_seconds(&mut p, &mut v, Point::new(0.0, 450.0), dt);
            }
            assert!((p.y - expect).abs() < 1e-9, "{fps}: {}", p.y);
        }
        // the frame-based equivalent: g = 0.5 for 30 frames → 232.5 px, vy = 15
        let (mut p, mut v) = (Point::ZERO, Point::ZERO);
        for _ in 0..30 {
            crate::motion::velocity::accelerate(&mut p, &mut v, Point::new(0.0, 0.5));
        }
        assert!((p.y - 232.5).abs() < 1e-9 && (v.y - 15.0).abs() < 1e-12);
        assert_eq!(per_second(10.0, 30.0), 300.0);
        assert_eq!(per_second_squared(0.5, 30.0), 450.0);
    }

    #[test]
    fn clock_edge_cases() {
        let mut c = FrameClock::new(500);
        assert_eq!(c.elapsed_seconds(400), 0.0); // backwards
        c.max_elapsed_ms = Some(100);
        assert_eq!(c.elapsed_seconds(10_400), 0.1);
    }

    #[test]
    fn ticker_follows_timer_semantics() {
        // 5.10: Timer(1000, 5) ticks at 1000..5000 then stops
        let mut t = Ticker::new(1000, 5);
        t.start(0);
        let mut at = Vec::new();
        for ms in (0..=8000).step_by(100) {
            if t.advance(ms, None) == 1 {
                at.push(ms);
            }
        }
        assert_eq!(at, vec![1000, 2000, 3000, 4000, 5000]);
        assert_eq!((t.current_count, t.running), (5, false));
        // Timer(30) ≈ 33.3 ticks a second; repeat 0 runs for ever
        let mut t = Ticker::new(30, 0);
        t.start(0);
        let total: u32 = (1..=1000).map(|ms| t.advance(ms, None)).sum();
        assert_eq!(total, 33);
        // stop then start resumes
        t.stop();
        assert_eq!(t.advance(5000, None), 0);
        t.start(5000);
        assert_eq!(t.advance(5030, None), 1);
        // 1 fps with a per-frame cap of 10: Timer(20) gives at most 10 per frame
        let mut t = Ticker::new(20, 0);
        t.start(0);
        assert_eq!(t.advance(1000, Some(10)), 10);
        assert_eq!(t.advance(2000, Some(10)), 10);
        // fields edited by hand: a count already past the repeat count just stops
        let mut t = Ticker::new(10, 5);
        t.start(0);
        t.current_count = 9;
        assert_eq!(t.advance(100, None), 0);
        assert!(!t.running);
        // delay 0 behaves as 1 ms
        let mut t = Ticker::new(0, 0);
        t.start(0);
        assert_eq!(t.advance(10, None), 10);
    }
}
