//! Measurement, behind the `measure` feature: what the charts' cost axis
//! and the GPU-twin tests need, and no frame does.
//!
//! - `cost`: a lighting model's arithmetic and fetches, counted in naga's
//!   IR as it runs on chosen inputs ([`model_cost`], [`instrument_wgsl`]).
//! - `counter`: a whole frame counted pass by pass on a context made with
//!   [`crate::GpuContext::count_operations`] ([`FrameOps`]); the passes
//!   reach it only through [`crate::hook`], which is the plain module and
//!   no extra group without this feature.
//! - `bare`: a frame's counted work run as plainly as it can run
//!   ([`BareFrame`]), for the bench's frame-over-bare ratio.
//! - `compute` and `probe`: WGSL functions and models evaluated in a
//!   compute pass on arbitrary inputs ([`WgslProbe`], [`evaluate_model`]),
//!   which is how the GPU twins are tested against their CPU twins.

mod bare;
mod compute;
mod cost;
mod counter;
mod probe;

pub use bare::{BARE_ALU_BASE, BARE_ALU_PER_FETCH, BARE_ALU_PER_ITERATION, BARE_WGSL, BareFrame, bare_work};
pub use compute::WgslProbe;
pub use cost::{ALU_COUNTER, FETCH_COUNTER, OpCount, instrument_wgsl, model_cost};
pub(crate) use counter::{FrameCounter, Slots};
pub use counter::{FrameOps, counted_entry_points, counted_wgsl};
pub use probe::{GpuSurface, ModelSample, PROBE, evaluate_model};
