//! The frame-time graph: a ring of recent timings and the summary shown beside it.

use std::collections::VecDeque;

/// Samples kept: four seconds at 60 Hz.
pub const CAPACITY: usize = 240;

/// One UI frame's timings, in milliseconds.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Wall time since the previous UI frame.
    pub frame_ms: f64,
    /// Time spent advancing demo frames during this UI frame.
    pub step_ms: f64,
    /// Time spent rendering the stage on the CPU and uploading it.
    pub render_ms: f64,
}

/// The most recent [`CAPACITY`] samples.
#[derive(Debug, Clone, Default)]
pub struct FrameTimes {
    samples: VecDeque<Sample>,
}

impl FrameTimes {
    /// An empty history.
    pub fn new() -> Self {
        FrameTimes::default()
    }

    /// Adds a sample, dropping the oldest when full. Non-finite or negative values are
    /// stored as 0 so the graph's scale stays meaningful.
    pub fn push(&mut self, s: Sample) {
        let clean = |v: f64| if v.is_finite() && v > 0.0 { v } else { 0.0 };
        if self.samples.len() == CAPACITY {
            self.samples.pop_front();
        }
        self.samples.push_back(Sample {
            frame_ms: clean(s.frame_ms),
            step_ms: clean(s.step_ms),
            render_ms: clean(s.render_ms),
        });
    }

    /// The samples, oldest first.
    pub fn samples(&self) -> impl ExactSizeIterator<Item = &Sample> {
        self.samples.iter()
    }

    /// The mean of each field over the history (all zero when empty).
    pub fn mean(&self) -> Sample {
        let n = self.samples.len();
        if n == 0 {
            return Sample::default();
        }
        let mut sum = Sample::default();
        for s in &self.samples {
            sum.frame_ms += s.frame_ms;
            sum.step_ms += s.step_ms;
            sum.render_ms += s.render_ms;
        }
        let n = n as f64;
        Sample {
            frame_ms: sum.frame_ms / n,
            step_ms: sum.step_ms / n,
            render_ms: sum.render_ms / n,
        }
    }

    /// The graph's vertical range: the largest frame time, at least 1/30 s so a steady
    /// 60 Hz line sits mid-height.
    pub fn ceiling_ms(&self) -> f64 {
        self.samples
            .iter()
            .map(|s| s.frame_ms.max(s.step_ms + s.render_ms))
            .fold(1000.0 / 30.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_keeps_the_latest() {
        let mut t = FrameTimes::new();
        for i in 0..(CAPACITY + 10) {
            t.push(Sample { frame_ms: i as f64, step_ms: 1.0, render_ms: 2.0 });
        }
        assert_eq!(t.samples().len(), CAPACITY);
        assert_eq!(t.samples().next().unwrap().frame_ms, 10.0);
        let m = t.mean();
        assert_eq!((m.step_ms, m.render_ms), (1.0, 2.0));
        assert_eq!(m.frame_ms, (10..CAPACITY + 10).sum::<usize>() as f64 / CAPACITY as f64);
        assert_eq!(t.ceiling_ms(), (CAPACITY + 9) as f64);
    }

    #[test]
    fn bad_values_become_zero() {
        let mut t = FrameTimes::new();
        assert_eq!(t.mean(), Sample::default());
        assert_eq!(t.ceiling_ms(), 1000.0 / 30.0);
        t.push(Sample { frame_ms: f64::NAN, step_ms: -1.0, render_ms: f64::INFINITY });
        assert_eq!(*t.samples().next().unwrap(), Sample::default());
    }
}
