//! The fixed-step clock: how many demo frames to advance for a span of wall time, so a demo
//! runs at its own frame rate times the chosen speed whatever the display refreshes at.

/// Slowest and fastest playback speeds the app offers.
pub const SPEED_RANGE: std::ops::RangeInclusive<f64> = 0.1..=4.0;

/// Most demo frames advanced for one UI frame by default. After a stall (a dragged window,
/// a slow frame) the clock drops the backlog instead of racing to catch up.
pub const MAX_STEPS_PER_TICK: u32 = 8;

/// How the clock treats frames the machine had no time for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Timing {
    /// Every frame runs, in order, whatever the wall clock says (up to the catch-up cap):
    /// deterministic, the same frames as `render` produces headlessly. When the machine
    /// cannot keep up, the program runs slower than real time.
    #[default]
    EveryFrame,
    /// As Flash Player plays: at most one frame per refresh, and the time of the frames
    /// dropped moves the program's clock on, so `getTimer()` and timers follow the wall
    /// clock and time-based motion keeps its real speed.
    RealTime,
}

/// What one [`FixedStep::tick`] hands out.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tick {
    /// Frames to run now.
    pub frames: u32,
    /// Frames that were due but will not run: dropped by [`Timing::RealTime`], or past the
    /// catch-up cap of [`Timing::EveryFrame`] (then the program falls behind real time).
    pub dropped: u32,
    /// Milliseconds of program time the dropped frames stand for, for the program's clock
    /// to skip under [`Timing::RealTime`] (0 otherwise).
    pub skipped_ms: f64,
}

/// Accumulates wall time and hands out whole demo frames.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedStep {
    fps: f64,
    speed: f64,
    playing: bool,
    /// Demo frames owed but not yet advanced, in frames (fractional).
    owed: f64,
    /// Most frames one tick hands out.
    max_steps: u32,
    timing: Timing,
}

impl FixedStep {
    /// A paused-or-playing clock for a demo running at `fps`. A frame rate that is not
    /// positive and finite is treated as 30, Flash's usual default.
    pub fn new(fps: f64, playing: bool) -> Self {
        let mut clock = FixedStep {
            fps: 30.0,
            speed: 1.0,
            playing,
            owed: 0.0,
            max_steps: MAX_STEPS_PER_TICK,
            timing: Timing::EveryFrame,
        };
        clock.set_fps(fps);
        clock
    }

    /// Sets the most frames one tick may hand out (at least 1). With 1 the clock behaves as
    /// Flash Player does when the machine falls behind: a late frame is not caught up, the
    /// program runs slower, and each frame sees the input that arrived since the last one.
    /// Larger values keep the frame count in step with wall time after short stalls.
    pub fn set_max_steps(&mut self, max: u32) {
        self.max_steps = max.max(1);
    }

    /// The most frames one tick hands out.
    pub fn max_steps(&self) -> u32 {
        self.max_steps
    }

    /// How late frames are treated.
    pub fn timing(&self) -> Timing {
        self.timing
    }

    /// Chooses how late frames are treated.
    pub fn set_timing(&mut self, timing: Timing) {
        self.timing = timing;
    }

    /// The demo's frame rate.
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// Changes the frame rate; invalid rates are ignored.
    pub fn set_fps(&mut self, fps: f64) {
        if fps.is_finite() && fps > 0.0 {
            self.fps = fps;
        }
    }

    /// The playback speed multiplier.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Sets the speed, clamped to [`SPEED_RANGE`]; NaN is ignored.
    pub fn set_speed(&mut self, speed: f64) {
        if !speed.is_nan() {
            self.speed = speed.clamp(*SPEED_RANGE.start(), *SPEED_RANGE.end());
        }
    }

    /// Whether time advances.
    pub fn playing(&self) -> bool {
        self.playing
    }

    /// Plays or pauses. Pausing forgets any partial frame so resuming starts clean.
    pub fn set_playing(&mut self, playing: bool) {
        self.playing = playing;
        if !playing {
            self.owed = 0.0;
        }
    }

    /// Forgets any partial frame (after a reset or a demo switch).
    pub fn restart(&mut self) {
        self.owed = 0.0;
    }

    /// Seconds of wall time until the next demo frame is due, for scheduling a repaint.
    pub fn until_next_frame(&self) -> f64 {
        ((1.0 - self.owed.fract()) / (self.fps * self.speed)).max(0.0)
    }

    /// Adds `dt` seconds of wall time and says how many demo frames to advance now, and how
    /// many were due but dropped. Negative or non-finite spans count as zero.
    pub fn tick(&mut self, dt: f64) -> Tick {
        if !self.playing || !dt.is_finite() || dt <= 0.0 {
            return Tick::default();
        }
        self.owed += dt * self.fps * self.speed;
        let whole = self.owed.floor();
        self.owed -= whole;
        let cap = match self.timing {
            Timing::EveryFrame => self.max_steps,
            Timing::RealTime => 1,
        };
        let frames = whole.min(f64::from(cap));
        let dropped = whole - frames;
        if dropped > 0.0 {
            self.owed = 0.0;
        }
        let skipped_ms = match self.timing {
            Timing::RealTime => dropped * 1000.0 / self.fps,
            Timing::EveryFrame => 0.0,
        };
        Tick { frames: frames as u32, dropped: dropped.min(f64::from(u32::MAX)) as u32, skipped_ms }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thirty_fps_on_a_sixty_hz_display() {
        let mut c = FixedStep::new(30.0, true);
        let total: u32 = (0..60).map(|_| c.tick(1.0 / 60.0).frames).sum();
        // One second of 60 Hz refreshes gives 30 demo frames, give or take rounding.
        assert!((29..=30).contains(&total), "{total}");
    }

    #[test]
    fn refresh_rate_does_not_change_the_frame_count() {
        let run = |hz: f64| {
            let mut c = FixedStep::new(24.0, true);
            (0..(hz as usize * 2)).map(|_| c.tick(1.0 / hz).frames).sum::<u32>()
        };
        let (a, b, c) = (run(30.0), run(75.0), run(144.0));
        assert!((47..=48).contains(&a) && (47..=48).contains(&b) && (47..=48).contains(&c));
    }

    #[test]
    fn speed_scales_and_clamps() {
        let mut c = FixedStep::new(30.0, true);
        c.set_speed(2.0);
        let t = c.tick(1.0);
        assert_eq!((t.frames, t.dropped, t.skipped_ms), (8, 52, 0.0), "60 owed, capped per tick");
        c.set_speed(0.5);
        assert_eq!(c.tick(0.2).frames, 3);
        c.set_speed(100.0);
        assert_eq!(c.speed(), 4.0);
        c.set_speed(0.0);
        assert_eq!(c.speed(), 0.1);
        c.set_speed(f64::NAN);
        assert_eq!(c.speed(), 0.1);
    }

    #[test]
    fn real_time_runs_one_frame_and_skips_the_time_of_the_rest() {
        let mut c = FixedStep::new(30.0, true);
        c.set_timing(Timing::RealTime);
        assert_eq!(c.timing(), Timing::RealTime);
        let t = c.tick(0.5);
        assert_eq!((t.frames, t.dropped), (1, 14), "15 frames due");
        assert!((t.skipped_ms - 14.0 * 1000.0 / 30.0).abs() < 1e-9);
        let t = c.tick(1.0 / 30.0);
        assert_eq!((t.frames, t.dropped, t.skipped_ms), (1, 0, 0.0), "on time: nothing skipped");
        c.set_speed(2.0);
        let t = c.tick(0.1);
        assert_eq!((t.frames, t.dropped), (1, 5), "twice as fast: 6 frames due in 0.1 s");
    }

    #[test]
    fn one_step_a_tick_drops_late_frames_as_flash_does() {
        let mut c = FixedStep::new(30.0, true);
        c.set_max_steps(0);
        assert_eq!(c.max_steps(), 1, "at least one");
        assert_eq!(c.tick(0.5).frames, 1, "15 frames late: one is run, the rest dropped");
        assert_eq!(c.tick(1.0 / 30.0).frames, 1);
        assert_eq!(c.tick(0.01).frames, 0);
    }

    #[test]
    fn paused_and_bad_spans_advance_nothing() {
        let mut c = FixedStep::new(30.0, false);
        assert_eq!(c.tick(1.0).frames, 0);
        c.set_playing(true);
        assert_eq!(c.tick(-1.0).frames, 0);
        assert_eq!(c.tick(f64::NAN).frames, 0);
        assert_eq!(c.tick(f64::INFINITY).frames, 0);
        assert_eq!(c.tick(0.1).frames, 3);
    }

    #[test]
    fn invalid_fps_falls_back_to_thirty() {
        let mut c = FixedStep::new(f64::NAN, true);
        assert_eq!(c.fps(), 30.0);
        c.set_fps(-5.0);
        assert_eq!(c.fps(), 30.0);
        c.set_fps(60.0);
        assert_eq!(c.tick(0.05).frames, 3);
        assert!(c.until_next_frame() > 0.0 && c.until_next_frame() <= 1.0 / 60.0 + 1e-12);
    }
}
