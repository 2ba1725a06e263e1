//! The standard streams, written without a panic: Rust's `print!` panics
//! when standard output is a closed pipe (`demo --knobs | head -1`) or a
//! full device, and `eprint!` when standard error is.

use crate::FileError;
use std::io::Write;

/// Writes `text` to standard output and flushes it. A reader that has gone
/// away is [`FileError::Stdout`] with [`FileError::is_closed_pipe`] true:
/// the caller ends quietly, as `rg` and `git` do; any other error is worth
/// a message and a failing exit status.
pub fn print(text: &str) -> Result<(), FileError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).and_then(|()| out.flush()).map_err(|source| FileError::Stdout { source })
}

/// Writes `text` and a newline to standard error, ignoring failure: when
/// standard error cannot be written there is nowhere left to say so.
pub fn note(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{text}").and_then(|()| err.flush());
}

impl FileError {
    /// Whether this is standard output's reader having gone away.
    pub fn is_closed_pipe(&self) -> bool {
        matches!(self, FileError::Stdout { source } if source.kind() == std::io::ErrorKind::BrokenPipe)
    }
}
