//! The lecture's demos as binaries: one command line, a headless or
//! windowed runner and the orbit camera's keys, around lucent-lecture's
//! demos (re-exported here, so a binary is one line: `main_for::<Diffuse>()`).

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

#[cfg(feature = "measure")]
mod bare;
#[cfg(not(feature = "measure"))]
#[path = "bare_absent.rs"]
mod bare;
mod cli;
#[cfg(feature = "window")]
pub mod gui;
mod output;
#[cfg(feature = "window")]
pub mod overlay;
mod replay;
mod run;
#[cfg(feature = "window")]
mod window;

pub use cli::{Options, usage};
pub use lucent_lecture::*;
pub use output::write_atomically;
pub use replay::Replay;
pub use run::{adapter_request, main_for, run_headless};
#[cfg(feature = "window")]
pub use window::{COMPOSITE_WGSL, run_window};

/// The demo catalog: `name<TAB>lecture alias<TAB>one-line description`.
/// `cargo xtask list` prints it and a test checks it against the binaries.
pub const CATALOG: &str = include_str!("../catalog.tsv");
