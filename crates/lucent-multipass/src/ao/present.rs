//! The multisampled present pass (`present.wgsl`): how an AO frame is
//! anti-aliased.
//!
//! The AO passes read the G-buffer's depth and normal per pixel (GTAO's
//! horizon search, the disc gather at the pixel's position, the denoise's
//! edge test), so a multisampled G-buffer is not what they want: each
//! would have to resolve or pick a sample, and none can be sampled as a
//! texture. The G-buffer and the AO images stay single-sample; only the
//! last pass, which lights the image by the AO, draws the scene's objects
//! again into multisampled attachments (coverage and depth per sample,
//! shading once a pixel, reading the AO image at the pixel), resolved into
//! the screen by a graph pass ([`crate::msaa::Multisampled`]). The edges
//! are then as smooth as a forward pass's; the AO itself is computed once
//! a pixel, and a silhouette pixel takes the AO of the nearest texel of
//! its own surface. This costs one more draw of the geometry, against
//! running every AO pass per sample.

use super::gbuffer::object_pipeline;
use super::{AoGeometry, GBUFFER_WGSL};
use crate::MultipassError;
use lucent_gpu::low_level::{CounterGroup, counted_module, counter_group};
use lucent_gpu::{GpuContext, GpuError, bind, wgpu};
use lucent_scene::Scene;

/// The WGSL of the multisampled present pass; it is appended to
/// [`GBUFFER_WGSL`] ([`ao_present_wgsl`]).
pub const AO_PRESENT_WGSL: &str = include_str!("present.wgsl");

/// The whole module of the multisampled present pass.
pub fn ao_present_wgsl() -> String {
    [GBUFFER_WGSL, AO_PRESENT_WGSL].join("\n")
}

/// WGSL `AoPresent`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct AoPresent {
    /// The background colour, linear; w 1 to show the AO alone.
    pub sky: [f32; 4],
}

/// The multisampled present pass: a pipeline per sample count.
pub struct MsaaPresent {
    module: wgpu::ShaderModule,
    layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    pipelines: Vec<(u32, wgpu::RenderPipeline)>,
    uniforms: wgpu::Buffer,
    /// The operation totals on a counting context.
    counter: Option<CounterGroup>,
}

impl MsaaPresent {
    /// The pass for a screen of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let texture = bind::texture(false, wgpu::TextureViewDimension::D2);
        let layout = bind::layout(&ctx.device, "ao present", wgpu::ShaderStages::FRAGMENT, &[bind::UNIFORM, texture]);
        let module = counted_module(ctx, "the multisampled AO present pass", &ao_present_wgsl(), 2)?;
        let uniforms = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ao present"),
            size: std::mem::size_of::<AoPresent>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(Self { module, layout, format, pipelines: Vec::new(), uniforms, counter: counter_group(ctx) })
    }

    /// Builds the pipeline for `samples` (once) and writes the background
    /// and the view for the next frame.
    pub fn prepare(
        &mut self,
        ctx: &GpuContext,
        geometry: &AoGeometry,
        samples: u32,
        (sky, ao_only): ([f32; 3], bool),
    ) -> Result<(), MultipassError> {
        if !self.pipelines.iter().any(|(s, _)| *s == samples) {
            let what = format!("the AO present pass at {samples} samples");
            let targets = [Some(self.format.into())];
            let layouts = [geometry.object_layout(), &self.layout];
            let pipeline = object_pipeline(ctx, &what, &self.module, &layouts, ("fs_present_msaa", &targets), samples)?;
            self.pipelines.push((samples, pipeline));
        }
        let present = AoPresent { sky: [sky[0], sky[1], sky[2], if ao_only { 1.0 } else { 0.0 }] };
        ctx.queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&present));
        Ok(())
    }

    /// Draws `scene`'s objects (as `geometry` prepared them) at `samples`
    /// into `color` and `depth`, lit by the AO image `ao`, over the
    /// background (white when the AO alone is shown, as fs_present's).
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        (geometry, scene): (&AoGeometry, &Scene),
        samples: u32,
        ao: &wgpu::TextureView,
        (color, depth): (&wgpu::TextureView, &wgpu::TextureView),
        (sky, ao_only): ([f32; 3], bool),
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        let pipeline =
            self.pipelines.iter().find(|(s, _)| *s == samples).map(|(_, p)| p).ok_or_else(|| GpuError::Misuse {
                call: "the AO present pass",
                rule: format!("prepare it for {samples} samples first (MsaaPresent::prepare)"),
            })?;
        let group = bind::group(
            &ctx.device,
            "ao present",
            &self.layout,
            &[self.uniforms.as_entire_binding(), wgpu::BindingResource::TextureView(ao)],
        );
        let background = if ao_only { [1.0; 3] } else { sky };
        let clear = wgpu::Color { r: background[0].into(), g: background[1].into(), b: background[2].into(), a: 1.0 };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ao present"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(1, &group, &[]);
        if let Some(counter) = &self.counter {
            counter.bind(&mut pass, 2);
        }
        geometry.draw_objects(scene, &mut pass, None);
        Ok(())
    }
}
