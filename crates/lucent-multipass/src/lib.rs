//! Multipass techniques on lucent-gpu, one folder each, so that one
//! technique lives in one place: its passes, its WGSL next to them, and the
//! whole frame a renderer records with it.
//!
//! - [`dof`]: depth of field after the scene pass, by the original's blur
//!   and mix, a depth-aware gather (full or half resolution) or the
//!   accumulation of pinhole frames through the aperture.
//!
//! ```no_run
//! use lucent_gpu::{AdapterRequest, GpuContext, RenderTarget};
//! use lucent_multipass::dof::DofFrame;
//! let ctx = GpuContext::headless(&AdapterRequest::from_env()?)?;
//! let target = RenderTarget::new(&ctx, 256, 256)?;
//! let frame = DofFrame::new(&ctx, target.format())?;
//! # Ok::<(), lucent_gpu::GpuError>(())
//! ```
//!
//! A technique builds its pipelines through `lucent_gpu::low_level`, so
//! operation counting, the made-per-frame tally and live shaders see its
//! passes as they see lucent-gpu's own; a live-shader context knows its
//! files when made with `GpuContext::live_shaders_with(&WGSL_FILES)`.

pub mod dof;

/// Every WGSL file of this crate with the path it was compiled from (what a
/// live-shader context takes edits of).
pub const WGSL_FILES: [(&str, &str); 2] = [
    (concat!(env!("CARGO_MANIFEST_DIR"), "/src/dof/dof.wgsl"), dof::DOF_WGSL),
    (concat!(env!("CARGO_MANIFEST_DIR"), "/src/dof/dof_accumulate.wgsl"), dof::DOF_ACCUMULATE_WGSL),
];
