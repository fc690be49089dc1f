//! The trace console: what the demo traced and its listener errors, each stamped with the
//! frame it came from, with copy and save.

use std::collections::VecDeque;
use std::path::Path;

/// Lines kept.
pub const LINES: usize = 500;

/// The console's lines, oldest first.
#[derive(Debug, Default)]
pub struct Console {
    lines: VecDeque<(u64, String)>,
}

impl Console {
    /// Adds a line traced during `frame`, dropping the oldest past [`LINES`].
    pub fn push(&mut self, frame: u64, line: String) {
        if self.lines.len() == LINES {
            self.lines.pop_front();
        }
        self.lines.push_back((frame, line));
    }

    /// Forgets every line.
    pub fn clear(&mut self) {
        self.lines.clear();
    }

    /// The lines as shown: `[frame N] text`.
    pub fn stamped(&self) -> impl Iterator<Item = String> + '_ {
        self.lines.iter().map(|(f, l)| format!("[frame {f}] {l}"))
    }

    /// Whether there is nothing to show.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// The whole console as text, one stamped line each.
    pub fn text(&self) -> String {
        self.stamped().map(|l| l + "\n").collect()
    }

    /// Writes [`text`](Self::text) to `path`.
    ///
    /// # Errors
    /// The file system's error.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        std::fs::write(path, self.text())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_carry_their_frame_and_the_oldest_go() {
        let mut c = Console::default();
        for i in 0..(LINES as u64 + 2) {
            c.push(i, format!("line {i}"));
        }
        assert_eq!(c.stamped().next().unwrap(), "[frame 2] line 2");
        assert!(c.text().ends_with(&format!("[frame {0}] line {0}\n", LINES + 1)));
        let path =
            std::env::temp_dir().join(format!("kinetica-console-{}.txt", std::process::id()));
        c.save(&path).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), c.text());
        std::fs::remove_file(&path).unwrap();
        c.clear();
        assert!(c.is_empty());
    }
}
