//! The smoke-test probe: a file that tells a script driving the real window where the stage
//! is, what input reached it and what draws it (`--smoke-log`).

use kinetica_core::stage::StageInput;
use std::path::PathBuf;

/// Counters and geometry written to the smoke log.
#[derive(Debug, Default, PartialEq)]
pub struct SmokeProbe {
    /// Where the log goes; `None` keeps the counters without writing.
    path: Option<PathBuf>,
    /// Stage rectangle in physical window pixels: x, y, width, height.
    pub stage_px: [i64; 4],
    /// Pointer inputs the stage received.
    pub pointer_inputs: u64,
    /// Key inputs the stage received.
    pub key_inputs: u64,
    /// The last pointer position sent to the stage, in stage pixels.
    pub pointer_last: (f64, f64),
    written: Option<String>,
}

/// What the log reports besides the counters.
#[derive(Debug)]
pub struct ProbeFrame<'a> {
    /// The demo's id.
    pub demo: &'a str,
    /// Its stage size.
    pub stage_size: (f64, f64),
    /// Demo frames run since the app started.
    pub frames: u64,
    /// What draws the UI.
    pub adapter: &'a str,
    /// What draws the stage.
    pub backend: &'a str,
    /// The app's state a script can check: `playing 1 presentation 0 tab controls …`.
    pub state: &'a str,
}

impl SmokeProbe {
    /// A probe writing to `path` (or only counting, for `None`).
    pub fn new(path: Option<PathBuf>) -> Self {
        SmokeProbe { path, ..Default::default() }
    }

    /// Whether a log is written (so the caller can skip building what it reports).
    pub fn is_on(&self) -> bool {
        self.path.is_some()
    }

    /// Counts the inputs the stage received this frame.
    pub fn count(&mut self, inputs: &[StageInput]) {
        for input in inputs {
            match *input {
                StageInput::KeyDown { .. } | StageInput::KeyUp { .. } => self.key_inputs += 1,
                StageInput::PointerMove { x, y }
                | StageInput::PointerDown { x, y }
                | StageInput::PointerUp { x, y }
                | StageInput::Wheel { x, y, .. } => {
                    self.pointer_inputs += 1;
                    self.pointer_last = (x, y);
                }
            }
        }
    }

    /// Rewrites the log when anything in it changed: whole, to a temporary file that is
    /// then renamed, so a reader never sees half of it.
    pub fn write(&mut self, f: &ProbeFrame<'_>) {
        let Some(path) = &self.path else { return };
        let [x, y, pw, ph] = self.stage_px;
        let (px, py) = self.pointer_last;
        let (w, h) = f.stage_size;
        let text = format!(
            "demo {}\nstage {x} {y} {pw} {ph}\nstage_size {w} {h}\npointer_inputs {}\n\
             pointer_last {px:.1} {py:.1}\nkey_inputs {}\nframes {}\nadapter {}\n\
             stage_backend {}\nstate {}\n",
            f.demo, self.pointer_inputs, self.key_inputs, f.frames, f.adapter, f.backend, f.state
        );
        if self.written.as_deref() != Some(text.as_str()) {
            let tmp = path.with_extension("tmp");
            if std::fs::write(&tmp, &text).and_then(|()| std::fs::rename(&tmp, path)).is_ok() {
                self.written = Some(text);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_inputs_and_writes_the_log_once_per_change() {
        let path = std::env::temp_dir().join(format!("kinetica-probe-{}.log", std::process::id()));
        let mut p = SmokeProbe::new(Some(path.clone()));
        p.count(&[
            StageInput::PointerMove { x: 1.0, y: 2.0 },
            StageInput::KeyDown { key_code: 37, char_code: 0 },
            StageInput::PointerDown { x: 3.0, y: 4.0 },
        ]);
        assert_eq!((p.pointer_inputs, p.key_inputs, p.pointer_last), (2, 1, (3.0, 4.0)));
        let frame = ProbeFrame {
            demo: "d",
            stage_size: (550.0, 400.0),
            frames: 7,
            adapter: "a",
            backend: "b",
            state: "playing 1",
        };
        p.write(&frame);
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains("pointer_inputs 2\n") && text.contains("frames 7\n"), "{text}");
        assert!(text.ends_with("state playing 1\n"), "{text}");
        std::fs::remove_file(&path).unwrap();
        p.write(&frame);
        assert!(!path.exists(), "unchanged: not rewritten");
    }
}
