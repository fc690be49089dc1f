//! A plain-text input script: one raw input per line, tagged with the frame that receives it,
//! so any interaction can be replayed exactly by tests and the CLI.
//!
//! ```text
//! # frame  event    arguments
//! 1        move     120 100        # pointer to (120, 100)
//! 1        down     120 100
//! 4        up       220 150
//! 5        wheel    100 100 -3     # x y delta
//! 6        keydown  65 97          # key code, optional char code
//! 7        keyup    65
//! ```
//!
//! Frames count from 1: a line for frame `n` is queued just before the stage's `n`-th
//! [`advance_frame`](super::Stage::advance_frame). Lines must be in frame order; `#` starts a
//! comment; blank lines are ignored. A UTF-8 byte-order mark at the start is skipped (some
//! editors write one). A bad word is quoted in the error by its first
//! [`MAX_QUOTED_CHARS`] characters only, so a huge token cannot make a huge message.

use super::{Stage, StageInput};
use std::fmt;

/// Most characters of a bad word that an error message quotes; the rest becomes `…`.
pub const MAX_QUOTED_CHARS: usize = 40;

/// `s`, or its first [`MAX_QUOTED_CHARS`] characters and `…`.
fn short(s: &str) -> String {
    match s.char_indices().nth(MAX_QUOTED_CHARS) {
        Some((cut, _)) => format!("{}…", &s[..cut]),
        None => s.to_string(),
    }
}

/// One parsed line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScriptLine {
    /// The frame (1-based) whose input queue gets this event.
    pub frame: u64,
    /// The event.
    pub input: StageInput,
}

/// A parse error, with the 1-based line number.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct ScriptError {
    /// Line number in the script text (1-based).
    pub line: usize,
    /// What is wrong with it.
    pub message: String,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "input script line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ScriptError {}

/// A parsed input script.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct InputScript {
    lines: Vec<ScriptLine>,
}

impl InputScript {
    /// Parses script text.
    ///
    /// # Errors
    /// The first bad line: an unknown event word, a wrong number of arguments, a number that
    /// does not parse or is not finite, frame 0, or a frame lower than the line before.
    pub fn parse(text: &str) -> Result<InputScript, ScriptError> {
        let mut lines = Vec::new();
        let mut last = 0u64;
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        for (i, raw) in text.lines().enumerate() {
            let n = i + 1;
            let err = |message: String| ScriptError { line: n, message };
            let body = raw.split('#').next().unwrap_or("").trim();
            if body.is_empty() {
                continue;
            }
            let words: Vec<&str> = body.split_whitespace().collect();
            let frame: u64 = words[0]
                .parse()
                .map_err(|_| err(format!("frame number expected, found '{}'", short(words[0]))))?;
            if frame == 0 {
                return Err(err("frames count from 1".into()));
            }
            if frame < last {
                return Err(err(format!(
                    "frame {frame} comes after frame {last}; lines must be in frame order"
                )));
            }
            last = frame;
            let Some(&word) = words.get(1) else {
                return Err(err("event name expected after the frame number".into()));
            };
            let args = &words[2..];
            let num = |k: usize| -> Result<f64, ScriptError> {
                let s = args[k];
                match s.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(err(format!(
                        "argument {} of '{word}' must be a finite number, found '{}'",
                        k + 1,
                        short(s)
                    ))),
                }
            };
            let int = |k: usize| -> Result<i64, ScriptError> {
                args[k].parse::<i64>().map_err(|_| {
                    err(format!(
                        "argument {} of '{word}' must be an integer, found '{}'",
                        k + 1,
                        short(args[k])
                    ))
                })
            };
            let code = |k: usize| -> Result<u32, ScriptError> {
                let v = int(k)?;
                u32::try_from(v).map_err(|_| err(format!("key code {v} is out of range")))
            };
            let arity = |lo: usize, hi: usize| -> Result<(), ScriptError> {
                if args.len() < lo || args.len() > hi {
                    let want = if lo == hi { format!("{lo}") } else { format!("{lo} or {hi}") };
                    Err(err(format!("'{word}' takes {want} arguments, found {}", args.len())))
                } else {
                    Ok(())
                }
            };
            let input = match word {
                "move" | "down" | "up" => {
                    arity(2, 2)?;
                    let (x, y) = (num(0)?, num(1)?);
                    match word {
                        "move" => StageInput::PointerMove { x, y },
                        "down" => StageInput::PointerDown { x, y },
                        _ => StageInput::PointerUp { x, y },
                    }
                }
                "wheel" => {
                    arity(3, 3)?;
                    let delta = i32::try_from(int(2)?)
                        .map_err(|_| err("wheel delta is out of range".into()))?;
                    StageInput::Wheel { x: num(0)?, y: num(1)?, delta }
                }
                "keydown" | "keyup" => {
                    arity(1, 2)?;
                    let key_code = code(0)?;
                    let char_code = if args.len() == 2 { code(1)? } else { 0 };
                    if word == "keydown" {
                        StageInput::KeyDown { key_code, char_code }
                    } else {
                        StageInput::KeyUp { key_code, char_code }
                    }
                }
                other => {
                    return Err(err(format!(
                        "unknown event '{}' (expected move, down, up, wheel, keydown or keyup)",
                        short(other)
                    )));
                }
            };
            lines.push(ScriptLine { frame, input });
        }
        Ok(InputScript { lines })
    }

    /// Appends a line; it must not go back in frame order (such a line is ignored and `false`
    /// returned), and frame 0 is refused the same way.
    pub fn push(&mut self, frame: u64, input: StageInput) -> bool {
        if frame == 0 || self.lines.last().is_some_and(|l| l.frame > frame) {
            return false;
        }
        self.lines.push(ScriptLine { frame, input });
        true
    }

    /// All lines, in order.
    pub fn lines(&self) -> &[ScriptLine] {
        &self.lines
    }

    /// The lines for one frame, found by binary search: the lines are kept in frame order
    /// (by [`parse`](Self::parse) and [`push`](Self::push)), so a replay of `F` frames costs
    /// `O(F log L + L)` rather than `O(F × L)` for `L` lines.
    pub fn lines_for(&self, frame: u64) -> &[ScriptLine] {
        let start = self.lines.partition_point(|l| l.frame < frame);
        let len = self.lines[start..].partition_point(|l| l.frame == frame);
        &self.lines[start..start + len]
    }

    /// The inputs for one frame (see [`lines_for`](Self::lines_for)).
    pub fn inputs_for(&self, frame: u64) -> impl Iterator<Item = StageInput> + '_ {
        self.lines_for(frame).iter().map(|l| l.input)
    }

    /// The last frame with input (0 for an empty script).
    pub fn last_frame(&self) -> u64 {
        self.lines.last().map_or(0, |l| l.frame)
    }
}

impl fmt::Display for InputScript {
    /// Writes the script back in the text format; parsing the output gives the same script.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for l in &self.lines {
            match l.input {
                StageInput::PointerMove { x, y } => writeln!(f, "{} move {x} {y}", l.frame)?,
                StageInput::PointerDown { x, y } => writeln!(f, "{} down {x} {y}", l.frame)?,
                StageInput::PointerUp { x, y } => writeln!(f, "{} up {x} {y}", l.frame)?,
                StageInput::Wheel { x, y, delta } => {
                    writeln!(f, "{} wheel {x} {y} {delta}", l.frame)?
                }
                StageInput::KeyDown { key_code, char_code } => {
                    writeln!(f, "{} keydown {key_code} {char_code}", l.frame)?
                }
                StageInput::KeyUp { key_code, char_code } => {
                    writeln!(f, "{} keyup {key_code} {char_code}", l.frame)?
                }
            }
        }
        Ok(())
    }
}

impl<S> Stage<S> {
    /// Advances frames up to and including `last_frame`, queuing each script line just
    /// before the frame it names (lines for frames already past are not replayed).
    pub fn run_script(&mut self, state: &mut S, script: &InputScript, last_frame: u64) {
        while self.frame() < last_frame {
            let next = self.frame() + 1;
            for input in script.inputs_for(next) {
                self.queue_input(input);
            }
            self.advance_frame(state);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_round_trips() {
        let text = "# demo\n1 move 120 100\n1 down 120 100 # press\n\n4 up 220.5 150\n5 wheel 1 2 -3\n6 keydown 65 97\n7 keyup 65\n";
        let s = InputScript::parse(text).unwrap();
        assert_eq!(s.lines().len(), 6);
        assert_eq!(
            s.lines()[2],
            ScriptLine { frame: 4, input: StageInput::PointerUp { x: 220.5, y: 150.0 } }
        );
        assert_eq!(s.lines()[5].input, StageInput::KeyUp { key_code: 65, char_code: 0 });
        assert_eq!(s.last_frame(), 7);
        assert_eq!(InputScript::parse(&s.to_string()).unwrap(), s);
    }

    #[test]
    fn clear_errors() {
        let cases = [
            ("x move 1 2", 1, "frame number expected"),
            ("0 move 1 2", 1, "frames count from 1"),
            ("2 move 1 2\n1 move 1 2", 2, "frame order"),
            ("1 jump 1 2", 1, "unknown event 'jump'"),
            ("1 move 1", 1, "takes 2 arguments, found 1"),
            ("1 move 1 nan", 1, "finite number"),
            ("1 keydown -4", 1, "out of range"),
            ("1 keydown 65 97 3", 1, "1 or 2 arguments"),
            ("1", 1, "event name expected"),
            ("1 wheel 0 0 1.5", 1, "must be an integer"),
        ];
        for (text, line, needle) in cases {
            let e = InputScript::parse(text).unwrap_err();
            assert_eq!(e.line, line, "{text}");
            assert!(e.to_string().contains(needle), "{text}: {e}");
        }
    }

    #[test]
    fn push_keeps_order() {
        let mut s = InputScript::default();
        assert!(s.push(2, StageInput::PointerMove { x: 0.0, y: 0.0 }));
        assert!(!s.push(1, StageInput::PointerMove { x: 0.0, y: 0.0 }));
        assert!(!s.push(0, StageInput::PointerMove { x: 0.0, y: 0.0 }));
        assert_eq!(s.lines().len(), 1);
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        let s = InputScript::parse("\u{feff}1 move 3 4\n").unwrap();
        assert_eq!(
            s.lines(),
            [ScriptLine { frame: 1, input: StageInput::PointerMove { x: 3.0, y: 4.0 } }]
        );
    }

    #[test]
    fn errors_quote_a_short_prefix_of_a_huge_word() {
        let huge = "9".repeat(100_000);
        for text in [format!("{huge} move 1 2"), format!("1 move 1 {huge}x"), format!("1 {huge}")] {
            let e = InputScript::parse(&text).unwrap_err().to_string();
            assert!(e.len() < 200 && e.contains('…'), "{} chars", e.len());
        }
    }

    #[test]
    fn lines_for_is_the_frames_slice_of_the_ordered_lines() {
        let text = "1 move 1 1\n3 move 3 3\n3 down 3 3\n3 up 3 3\n7 move 7 7\n";
        let s = InputScript::parse(text).unwrap();
        // A slice of `lines()` found by search, not a filtered scan of every line.
        assert_eq!(s.lines_for(3).as_ptr(), s.lines()[1..].as_ptr());
        assert_eq!(s.lines_for(3).len(), 3);
        assert!(s.lines_for(2).is_empty() && s.lines_for(8).is_empty());
        assert_eq!(
            s.inputs_for(7).collect::<Vec<_>>(),
            [StageInput::PointerMove { x: 7.0, y: 7.0 }]
        );
    }
}
