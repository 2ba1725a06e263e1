//! The one way lucent-gpu builds a full-screen pass: a vertex-less
//! triangle (`vs_fullscreen` of the pass's own module) and one fragment
//! entry point drawing into one colour target, no depth.

use crate::{GpuContext, GpuError};

/// A pipeline of `module`'s `vs_fullscreen` and fragment `entry` into
/// `format` with `blend`, under `layout` or (`None`) the layout its
/// bindings imply. Errors name `what`.
pub fn fullscreen_pipeline(
    ctx: &GpuContext,
    what: &str,
    module: &wgpu::ShaderModule,
    layout: Option<&wgpu::PipelineLayout>,
    entry: &str,
    format: wgpu::TextureFormat,
    blend: Option<wgpu::BlendState>,
) -> Result<wgpu::RenderPipeline, GpuError> {
    ctx.checked(what, |device| {
        ctx.tally(crate::Made::RenderPipeline, device).create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(what),
            layout,
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_fullscreen"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState { format, blend, write_mask: wgpu::ColorWrites::ALL })],
            }),
            multiview_mask: None,
            cache: None,
        })
    })
}

/// Compiles `source` as a shader module named `what` (inside an error
/// scope: a WGSL error is a [`GpuError`], not a panic).
pub fn module(ctx: &GpuContext, what: &str, source: &str) -> Result<wgpu::ShaderModule, GpuError> {
    match ctx.live() {
        Some(live) => raw_module(ctx, what, &live.compose(what, source)),
        None => raw_module(ctx, what, source),
    }
}

/// [`module`] without live shaders: `source` exactly.
pub(crate) fn raw_module(ctx: &GpuContext, what: &str, source: &str) -> Result<wgpu::ShaderModule, GpuError> {
    ctx.checked(what, |device| {
        ctx.tally(crate::Made::ShaderModule, device).create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(what),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        })
    })
}

/// A pass drawing into `view` alone (no depth), loading it as `load`, for
/// a full-screen triangle, timed by `timestamps`.
pub fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load, store: wgpu::StoreOp::Store },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: timestamps,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}
