//! Multipass techniques on lucent-gpu, one folder each, so that one
//! technique lives in one place: its passes, its WGSL next to them, and the
//! whole frame a renderer records with it.
//!
//! - [`ao`]: ambient occlusion after lucent-ao: a geometry pass into a
//!   small G-buffer, Bunnell's disc elements (their tree's passes in
//!   compute, the per-pixel gather) or GTAO with its denoise, and the
//!   present pass; the whole frame brings the disc tree up to date only
//!   when the geometry moved, and then only for the objects that moved.
//! - [`dof`]: depth of field after the scene pass, by the original's blur
//!   and mix, a depth-aware gather (full or half resolution) or the
//!   accumulation of pinhole frames through the aperture.
//! - [`shadow`]: shadow mapping: every caster's depth from the light
//!   (VSM's moments and their blur), the map kept while nothing moved, the
//!   eye pass that compares against it, and the map's grey debug view.
//! - [`reflection`]: a cube map captured live from a point and the frame
//!   that redraws it by its update policy (every frame, every Nth, on a
//!   change of what the faces see) before the pass that reflects it.
//!
//! ```no_run
//! use lucent_gpu::{AdapterRequest, GpuContext, PassTimer, RenderTarget};
//! use lucent_multipass::dof::{DofFrame, DofMethod, DofUniforms, DofView};
//! # fn scene() -> lucent_scene::Scene { unimplemented!() }
//! let ctx = GpuContext::headless(&AdapterRequest::from_env()?)?;
//! let (target, mut scene) = (RenderTarget::new(&ctx, 256, 256)?, scene());
//! let mut frame = DofFrame::new(&ctx, target.format())?;
//! let (camera, lens) = (scene.camera, lucent_scene::ThinLens::new(50.0, 3.0, 2.8)?);
//! let uniforms = DofUniforms::for_lens(&lens, &camera, 256, (8.0, 48), DofView::Image);
//! let method = DofMethod::Gather { half: true };
//! PassTimer::new(&ctx, 16).time_frame(&ctx, |encoder, timer| {
//!     frame.encode(&ctx, encoder, &mut scene, camera, &method, &uniforms, (&target.color_view, target.size()), timer)
//! })?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A technique builds its pipelines through `lucent_gpu::low_level`, so
//! operation counting, the made-per-frame tally and live shaders see its
//! passes as they see lucent-gpu's own; a live-shader context knows its
//! files when made with `GpuContext::live_shaders_with(&wgsl_files())`.

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

pub mod ao;
pub mod cpu;
pub mod dof;
mod error;
pub mod msaa;
pub mod reflection;
pub mod shadow;

pub use error::MultipassError;

/// Every WGSL file the techniques' pipelines are assembled from (this
/// crate's and lucent-ao's), with the path it was compiled from: what a
/// live-shader context takes edits of.
pub fn wgsl_files() -> Vec<(&'static str, &'static str)> {
    let mut files = vec![
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/ao/ao.wgsl"), ao::AO_WGSL),
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/ao/gbuffer.wgsl"), ao::GBUFFER_WGSL),
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/dof/dof.wgsl"), dof::DOF_WGSL),
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/dof/dof_accumulate.wgsl"), dof::DOF_ACCUMULATE_WGSL),
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/reflection/capture.wgsl"), reflection::CUBE_FACE_WGSL),
        (concat!(env!("CARGO_MANIFEST_DIR"), "/src/shadow/shadow.wgsl"), shadow::SHADOW_WGSL),
    ];
    files.extend(lucent_ao::WGSL_FILES);
    files
}
