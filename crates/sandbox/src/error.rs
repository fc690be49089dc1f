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
}

/// Joins a multi-line message into one line, so every error reads the same way in a log.
fn one_line(s: String) -> String {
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
}
