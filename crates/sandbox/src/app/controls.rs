//! The right-hand panel: the demo's description, time controls with measured rates,
//! parameters, overlays, capture buttons and the trace console, and the Code tab.

use super::{Action, SandboxApp, Tab};
use eframe::egui::{self, Color32, RichText};
use kinetica_host::clock::SPEED_RANGE;
use kinetica_host::{Playable, Timing};

/// Height of the description area: its text scrolls inside it, so the controls below never
/// move when a description wraps.
const DESCRIPTION_HEIGHT: f32 = 64.0;

impl SandboxApp {
    /// The panel, with its two tabs.
    pub(super) fn side_panel(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.ui.tab, Tab::Controls, "Controls");
            ui.selectable_value(&mut self.ui.tab, Tab::Code, "Code");
        });
        ui.separator();
        match self.ui.tab {
            Tab::Controls => self.controls(ui),
            Tab::Code => super::code::show(ui, self.entry),
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let info = self.demo.0.info();
        ui.heading(info.name);
        egui::ScrollArea::vertical()
            .id_salt("description")
            .max_height(DESCRIPTION_HEIGHT)
            .min_scrolled_height(DESCRIPTION_HEIGHT)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                ui.label(info.description);
                if !info.input_hint.is_empty() {
                    ui.label(RichText::new(info.input_hint).italics());
                }
            });
        ui.separator();
        self.time_controls(ui);
        ui.separator();
        self.parameters(ui);
        ui.separator();

        ui.strong("Overlays and capture");
        ui.checkbox(&mut self.ui.show_bounds, "bounds boxes");
        ui.checkbox(&mut self.ui.show_velocity, "velocity vectors and guides");
        ui.horizontal(|ui| {
            if ui.button("Screenshot").on_hover_text("F12 or Ctrl+S: a PNG of the stage").clicked()
            {
                self.pending.push(Action::Screenshot);
            }
            let label = match &self.ui.recording {
                Some(r) => format!("Stop recording ({} frames)", r.len()),
                None => "Record GIF".to_string(),
            };
            if ui.button(label).on_hover_text("F9 or Ctrl+G: the stage's frames as a GIF").clicked()
            {
                self.pending.push(Action::ToggleRecord);
            }
        });
        ui.separator();

        ui.horizontal(|ui| {
            ui.strong("Trace");
            if ui.small_button("copy").clicked() {
                ui.ctx().copy_text(self.ui.console.text());
                self.ui.message = "trace copied to the clipboard".into();
            }
            if ui.small_button("save").clicked() {
                self.pending.push(Action::SaveTrace);
            }
            if ui.small_button("clear").clicked() {
                self.ui.console.clear();
            }
        });
        egui::ScrollArea::vertical()
            .id_salt("trace")
            .stick_to_bottom(true)
            .auto_shrink([false, false])
            .show(ui, |ui| {
                if self.ui.console.is_empty() {
                    ui.weak("nothing traced yet");
                }
                for line in self.ui.console.stamped() {
                    ui.monospace(line);
                }
            });
    }

    fn time_controls(&mut self, ui: &mut egui::Ui) {
        ui.strong("Time");
        ui.horizontal(|ui| {
            let playing = self.view.clock().playing();
            if ui.button(if playing { "Pause" } else { "Play" }).on_hover_text("Space").clicked() {
                self.pending.push(Action::TogglePlay);
            }
            if ui.button("Step").on_hover_text("→: one frame (pauses)").clicked() {
                self.pending.push(Action::Step);
            }
            if ui.button("Reset").on_hover_text("R: restart, keeping the parameters").clicked() {
                self.pending.push(Action::Reset);
            }
            if ui
                .button("Restore defaults")
                .on_hover_text("Ctrl+Shift+R: the book's parameters, restarted")
                .clicked()
            {
                self.pending.push(Action::RestoreDefaults);
            }
        });
        let mut speed = self.view.clock().speed();
        let slider = egui::Slider::new(&mut speed, SPEED_RANGE).logarithmic(true).text("speed ×");
        if ui.add(slider).changed() {
            self.view.clock_mut().set_speed(speed);
        }
        let mut timing = self.view.clock().timing();
        ui.horizontal(|ui| {
            ui.radio_value(&mut timing, Timing::EveryFrame, "every frame")
                .on_hover_text("Deterministic: every frame runs, as `render` does; slower than real time when the machine cannot keep up");
            ui.radio_value(&mut timing, Timing::RealTime, "real time (as Flash)")
                .on_hover_text("As Flash Player: late frames are dropped and getTimer() follows the wall clock");
        });
        if timing != self.view.clock().timing() {
            self.pending.push(Action::SetTiming(timing));
        }
        ui.horizontal(|ui| {
            ui.label("seed");
            ui.add(egui::DragValue::new(&mut self.seed));
        });
        let rates = self.view.rates();
        ui.label(format!(
            "frame {} · {:.0} fps set × {:.2} · {:.1} fps achieved",
            self.demo.frame(),
            self.view.clock().fps(),
            self.view.clock().speed(),
            rates.frames_per_s
        ));
        if rates.behind() {
            ui.colored_label(
                Color32::from_rgb(230, 90, 60),
                behind_text(&rates, self.view.clock().timing()),
            );
        }
    }

    fn parameters(&mut self, ui: &mut egui::Ui) {
        ui.strong("Parameters");
        let params = self.demo.0.params();
        if params.is_empty() {
            ui.label("none");
        }
        let any_restarts = params.iter().any(|p| p.restarts);
        for spec in params {
            let Some(mut v) = self.demo.0.param(spec.name) else { continue };
            let default = self.demo.0.param_default(spec.name).unwrap_or(v);
            let mut tip = format!("The listing's value: `{} = {}`", spec.name, number(default));
            tip += if spec.restarts {
                "\nChanging it restarts the demo."
            } else {
                "\nApplied live, from the next frame."
            };
            let flag = spec.whole && spec.min == 0.0 && spec.max == 1.0;
            let label = if spec.restarts {
                format!("{} (restarts)", spec.label)
            } else {
                spec.label.to_string()
            };
            let changed = if flag {
                let mut on = v != 0.0;
                let r = ui.checkbox(&mut on, label).on_hover_text(&tip);
                v = if on { 1.0 } else { 0.0 };
                r.changed()
            } else {
                // The label goes above the slider so long labels wrap instead of widening the panel.
                ui.add(egui::Label::new(label).wrap()).on_hover_text(&tip);
                let mut slider = egui::Slider::new(&mut v, spec.min..=spec.max);
                if spec.step > 0.0 {
                    slider = slider.step_by(spec.step).fixed_decimals(super::decimals(spec.step));
                }
                ui.add(slider).on_hover_text(&tip).changed()
            };
            if changed {
                self.pending.push(Action::SetParam(spec.name, v));
            }
        }
        if any_restarts {
            ui.weak("(restarts): changing it restarts the demo");
        }
    }
}

/// What the panel says when the demo runs slower than asked.
pub(super) fn behind_text(rates: &kinetica_host::Rates, timing: Timing) -> String {
    match timing {
        Timing::EveryFrame => format!(
            "can't keep up: {:.1} of {:.1} frames a second run, so the demo is slower than real time",
            rates.frames_per_s, rates.target_fps
        ),
        Timing::RealTime => format!(
            "can't keep up: dropping {:.0} frames a second, as Flash would (real time kept)",
            rates.dropped_per_s
        ),
    }
}

/// A number as a listing writes it: no trailing zeros.
fn number(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

#[cfg(test)]
mod tests {
    #[test]
    fn listing_numbers_drop_trailing_zeros() {
        assert_eq!(super::number(0.1), "0.1");
        assert_eq!(super::number(50.0), "50");
        assert_eq!(super::number(-0.7), "-0.7");
        assert_eq!(super::number(0.0), "0");
    }
}
