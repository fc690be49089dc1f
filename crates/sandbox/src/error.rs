//! The sandbox's one error type: a one-line message and the process exit code it maps to.

use std::fmt;

/// Exit code for a bad command line (unknown option, bad value, unknown demo id).
pub const EXIT_USAGE: u8 = 2;
/// Exit code for a failure while running (unreadable script, unwritable file, no display).
pub const EXIT_FAILURE: u8 = 1;

/// A failure reported to the user as one line on stderr.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    /// What went wrong, on one line.
    pub message: String,
    /// The process exit code: [`EXIT_USAGE`] or [`EXIT_FAILURE`].
    pub code: u8,
}

impl CliError {
    /// A command-line mistake.
    pub fn usage(message: impl Into<String>) -> Self {
        CliError { message: one_line(message.into()), code: EXIT_USAGE }
    }

    /// A failure while running.
    pub fn failure(message: impl Into<String>) -> Self {
        CliError { message: one_line(message.into()), code: EXIT_FAILURE }
    }

    /// A window that could not open (a winit or eframe error), without the source paths
    /// such errors carry (`os error at ~/.cargo/registry/…/winit-…/x11/mod.rs:123: …`),
    /// which say nothing to the user and leak the build machine's home directory.
    pub fn window(e: impl fmt::Display) -> Self {
        CliError::failure(format!(
            "cannot open the window: {}; render headlessly instead: kinetica-sandbox render ID \
             --frames N --out FILE.png",
            strip_source_paths(&e.to_string())
        ))
    }
}

/// Most characters of one quoted value (`'…'`) a message keeps; the rest becomes `…`.
pub const MAX_QUOTED_CHARS: usize = 40;

/// Most characters of a whole message; a longer one is cut with `…`, so no input can make
/// a message larger than a line of a log.
pub const MAX_MESSAGE_CHARS: usize = 600;

/// `s`, or its first `max` characters and `…`.
fn prefix(s: &str, max: usize) -> String {
    match s.char_indices().nth(max) {
        Some((cut, _)) => format!("{}…", &s[..cut]),
        None => s.to_string(),
    }
}

/// Cuts every single-quoted value to [`MAX_QUOTED_CHARS`] and the whole message to
/// [`MAX_MESSAGE_CHARS`]: clap and the parsers quote the bad value in full, and a 100 MB
/// number must not become a 100 MB message.
fn shorten(s: String) -> String {
    let mut out = String::new();
    let mut parts = s.split('\'');
    if let Some(first) = parts.next() {
        out.push_str(first);
    }
    // Odd parts lie inside quotes; an unmatched last quote is cut as if it were closed.
    for (i, part) in parts.enumerate() {
        out.push('\'');
        if i % 2 == 0 { out.push_str(&prefix(part, MAX_QUOTED_CHARS)) } else { out.push_str(part) }
    }
    prefix(&out, MAX_MESSAGE_CHARS)
}

/// Drops the words of `s` that are source locations (`…/src/x.rs:12:` or anything under a
/// `.cargo` or `rustc` directory), and an `at` left dangling before one.
fn strip_source_paths(s: &str) -> String {
    let is_source = |w: &str| {
        w.contains(".rs:")
            || w.ends_with(".rs")
            || w.contains("/.cargo/")
            || w.contains("\\.cargo\\")
            || w.contains("/rustc/")
    };
    let words: Vec<&str> = s.split_whitespace().collect();
    let mut kept: Vec<&str> = Vec::new();
    for (i, w) in words.iter().enumerate() {
        if is_source(w) {
            continue;
        }
        if *w == "at" && words.get(i + 1).is_some_and(|n| is_source(n)) {
            continue;
        }
        kept.push(w);
    }
    kept.join(" ")
}

/// Joins a multi-line message into one line, so every error reads the same way in a log.
fn one_line(s: String) -> String {
    let s = shorten(s);
    if !s.contains('\n') {
        return s;
    }
    s.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_one_line() {
        let e = CliError::failure("first\n\n  second \n");
        assert_eq!(e.message, "first; second");
        assert_eq!(e.code, EXIT_FAILURE);
        assert_eq!(CliError::usage("x").code, EXIT_USAGE);
    }

    #[test]
    fn quoted_values_and_whole_messages_are_cut_short() {
        let huge = "1".repeat(1_000_000);
        let e = CliError::usage(format!("invalid value '{huge}' for '--frames <N>'"));
        assert_eq!(e.message, format!("invalid value '{}…' for '--frames <N>'", &huge[..40]));
        let e = CliError::failure(format!("cannot write {huge}"));
        assert!(e.message.chars().count() <= MAX_MESSAGE_CHARS + 1 && e.message.ends_with('…'));
        let e = CliError::usage(format!("unclosed '{huge}"));
        assert!(e.message.len() < 100, "{}", e.message.len());
        assert_eq!(CliError::usage("it's 'short'").message, "it's 'short'");
    }

    #[test]
    fn window_errors_lose_their_source_paths() {
        let raw = "os error at /home/u/.cargo/registry/src/index.crates.io-6f17d22bba15001f/winit-0.30.12/src/platform_impl/linux/mod.rs:765: neither WAYLAND_DISPLAY nor DISPLAY is set";
        let e = CliError::window(raw);
        assert_eq!(e.code, EXIT_FAILURE);
        assert!(
            e.message.starts_with(
                "cannot open the window: os error neither WAYLAND_DISPLAY nor DISPLAY is set; "
            ),
            "{}",
            e.message
        );
        assert!(!e.message.contains(".cargo") && !e.message.contains(".rs"), "{}", e.message);
    }
}
