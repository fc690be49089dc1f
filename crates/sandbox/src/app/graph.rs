//! The frame-time graph: a ring of recent per-frame work timings, the summary beside them,
//! and the painted graph with its axis, units and legend.

use std::collections::VecDeque;

/// Samples kept: four seconds at 60 Hz.
pub const CAPACITY: usize = 240;

/// One UI frame's timings, in milliseconds.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Work of the whole UI frame (layout, demo steps, stage render, painting commands),
    /// not counting the idle wait before it.
    pub ui_ms: f64,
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
            ui_ms: clean(s.ui_ms),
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
            sum.ui_ms += s.ui_ms;
            sum.step_ms += s.step_ms;
            sum.render_ms += s.render_ms;
        }
        let n = n as f64;
        Sample { ui_ms: sum.ui_ms / n, step_ms: sum.step_ms / n, render_ms: sum.render_ms / n }
    }

    /// The graph's vertical range: the largest frame's work, at least 1/30 s so a light
    /// load stays low on the graph.
    pub fn ceiling_ms(&self) -> f64 {
        self.samples
            .iter()
            .map(|s| s.ui_ms.max(s.step_ms + s.render_ms))
            .fold(1000.0 / 30.0, f64::max)
    }
}

/// The series the graph draws, with their legend names and colours.
pub const SERIES: [(&str, [u8; 3]); 3] = [
    ("UI frame work", [120, 170, 255]),
    ("demo steps", [255, 160, 60]),
    ("stage render", [90, 200, 120]),
];

/// Paints the history into `rect`: a millisecond axis on the left, one line per series, and
/// a dashed line at `budget_ms` (the demo's frame interval).
pub fn paint(times: &FrameTimes, ui: &eframe::egui::Ui, rect: eframe::egui::Rect, budget_ms: f64) {
    use eframe::egui::{Align2, Color32, FontId, Stroke, pos2};
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, ui.visuals().extreme_bg_color);
    let axis = 34.0;
    let plot =
        eframe::egui::Rect::from_min_max(pos2(rect.left() + axis, rect.top() + 2.0), rect.max);
    let top = times.ceiling_ms();
    let text = ui.visuals().weak_text_color();
    let font = FontId::monospace(9.0);
    for v in [0.0, top / 2.0, top] {
        let y = plot.bottom() - plot.height() * (v / top) as f32;
        // The end labels sit inside the graph, not half outside it.
        let align = match v {
            v if v <= 0.0 => Align2::RIGHT_BOTTOM,
            v if v >= top => Align2::RIGHT_TOP,
            _ => Align2::RIGHT_CENTER,
        };
        painter.text(
            pos2(rect.left() + axis - 3.0, y),
            align,
            format!("{v:.0} ms"),
            font.clone(),
            text,
        );
        painter.hline(plot.x_range(), y, Stroke::new(0.5, Color32::from_gray(60)));
    }
    let n = times.samples().len().max(2) as f32;
    let point = |i: usize, ms: f64| {
        let x = plot.left() + plot.width() * (i as f32 / (n - 1.0));
        pos2(x, plot.bottom() - plot.height() * (ms.min(top) / top) as f32)
    };
    if budget_ms.is_finite() && budget_ms > 0.0 && budget_ms < top {
        let y = point(0, budget_ms).y;
        let dash = Stroke::new(1.0, Color32::from_gray(150));
        painter.add(eframe::egui::Shape::dashed_line(
            &[pos2(plot.left(), y), pos2(plot.right(), y)],
            dash,
            4.0,
            4.0,
        ));
        painter.text(
            pos2(plot.right() - 2.0, y - 1.0),
            Align2::RIGHT_BOTTOM,
            format!("frame budget {budget_ms:.0} ms"),
            font.clone(),
            text,
        );
    }
    let pick: [fn(&Sample) -> f64; 3] = [|s| s.ui_ms, |s| s.step_ms, |s| s.render_ms];
    for ((_, [r, g, b]), f) in SERIES.iter().zip(pick) {
        let line: Vec<_> = times.samples().enumerate().map(|(i, s)| point(i, f(s))).collect();
        painter.line(line, Stroke::new(1.0, Color32::from_rgb(*r, *g, *b)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_keeps_the_latest() {
        let mut t = FrameTimes::new();
        for i in 0..(CAPACITY + 10) {
            t.push(Sample { ui_ms: i as f64, step_ms: 1.0, render_ms: 2.0 });
        }
        assert_eq!(t.samples().len(), CAPACITY);
        assert_eq!(t.samples().next().unwrap().ui_ms, 10.0);
        let m = t.mean();
        assert_eq!((m.step_ms, m.render_ms), (1.0, 2.0));
        assert_eq!(m.ui_ms, (10..CAPACITY + 10).sum::<usize>() as f64 / CAPACITY as f64);
        assert_eq!(t.ceiling_ms(), (CAPACITY + 9) as f64);
    }

    #[test]
    fn bad_values_become_zero() {
        let mut t = FrameTimes::new();
        assert_eq!(t.mean(), Sample::default());
        assert_eq!(t.ceiling_ms(), 1000.0 / 30.0);
        t.push(Sample { ui_ms: f64::NAN, step_ms: -1.0, render_ms: f64::INFINITY });
        assert_eq!(*t.samples().next().unwrap(), Sample::default());
    }
}
