//! Every file lucent writes and every file a user hands it, handled so that
//! nothing is lost and nothing fails silently.
//!
//! A write goes to a temporary file in the target's folder, is flushed and
//! synced, and is renamed over the target: a full disk, a file-size limit or
//! a signal part-way leaves the old file as it was, and every error on the
//! way is returned naming the file (a buffered writer's flush error is the
//! one most programs drop). A read looks at the file's size before reading
//! and reads it once, with a bound, so a pipe or a device can be given too.
//! Standard output and error are written without the panic `print!` has
//! when a pipe closes early or a device is full.
//!
//! ```no_run
//! use std::io::Write;
//! lucent_file::write_atomically("sweep.csv".as_ref(), |out| out.write_all(b"x,y\n1,2\n"))?;
//! let text = lucent_file::read_bounded("sweep.csv".as_ref(), 1 << 20)?;
//! assert_eq!(text, b"x,y\n1,2\n");
//! # Ok::<(), lucent_file::FileError>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod error;
pub mod faults;
mod read;
mod scratch;
mod streams;
mod write;

pub use error::FileError;
pub use read::read_bounded;
pub use scratch::Scratch;
pub use streams::{note, print};
pub use write::write_atomically;
