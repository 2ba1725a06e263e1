//! The wgpu backend of lucent: a context (headless or windowed), render
//! targets with readback, mesh upload, the forward-lit pass (many views in
//! one submission), full-screen passes, timers and bind-group helpers; the
//! multipass techniques (shadow mapping, reflection, AO, depth of field)
//! are lucent-multipass's, built on this crate. Operation counting, bare
//! twins and the compute probes are the `measure` feature's ([`measure`]),
//! off by default: a renderer does not compile them.
//!
//! The adapter follows the usual wgpu environment variables, so the same
//! binary runs on a real GPU or on Mesa's software drivers:
//! `WGPU_BACKEND=vulkan|gl` picks the API and `WGPU_ADAPTER_NAME=llvmpipe`
//! (a case-insensitive substring) picks the device.
//!
//! ```no_run
//! use lucent_gpu::{AdapterRequest, GpuContext, RenderTarget, ForwardRenderer};
//! # fn scene() -> lucent_scene::Scene { unimplemented!() }
//! let ctx = GpuContext::headless(&AdapterRequest::from_env()?)?;
//! let target = RenderTarget::new(&ctx, 256, 256)?;
//! let mut renderer = ForwardRenderer::new(&ctx, target.format());
//! let image = renderer.render_to_image(&ctx, &scene(), &target)?;
//! # Ok::<(), lucent_gpu::GpuError>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

pub mod bind;
mod context;
mod depth_readback;
mod error;
mod forward;
mod fullscreen;
mod gl_seamless;
mod hook;
pub mod live;
#[cfg(feature = "measure")]
pub mod measure;
mod mesh;
pub mod shader;
mod target;
mod texture;
mod timer;

pub(crate) use context::Made;
pub use context::{AdapterRequest, GpuContext, MadeCounts, available_adapters, parse_backends};
pub use depth_readback::DEPTH_READBACK_WGSL;
pub use error::GpuError;
pub use forward::{ForwardRenderer, ObjectUniforms, PreparedView};
pub use fullscreen::{begin_pass, fullscreen_pipeline, module as shader_module};
pub use mesh::{GpuLods, GpuMesh, VERTEX_LAYOUT, check_fits, fingerprint, geometry_key};
pub use target::{
    COLOR_FORMAT, DEPTH_FORMAT, FrameTarget, RenderTarget, depth_texture, read_buffer, read_depth, read_texture,
    read_texture_layer, read_texture_rgba8, resolve_pass,
};

pub use texture::{GpuTexture, MOMENTS_FORMAT, TextureSlot, comparison_sampler, moments_sampler};
pub use timer::{PassTimer, RECORDING, TimedFrame};

pub use wgpu;

#[cfg(feature = "measure")]
pub use measure::{
    ALU_COUNTER, BARE_ALU_BASE, BARE_ALU_PER_FETCH, BARE_ALU_PER_ITERATION, BARE_WGSL, BareFrame, FETCH_COUNTER,
    FrameOps, GpuSurface, ModelSample, OpCount, WgslProbe, bare_work, counted_entry_points, counted_wgsl,
    evaluate_model, instrument_wgsl, model_cost,
};

/// What a technique outside this crate builds its passes with (lucent-multipass's
/// depth of field does), so that they are what lucent-gpu's own passes are: counted
/// on a context that counts operations (`GpuContext::count_operations`, with the
/// `measure` feature; a plain module and no extra group on any other), tallied by
/// [`GpuContext::made`], and recorded by a live-shader context.
pub mod low_level {
    pub use crate::context::Made;
    pub use crate::hook::{
        CounterGroup, bind_compute, bind_compute_implied, bind_render, bind_render_implied, counted_layouts,
        group as counter_group, module as counted_module,
    };
}
