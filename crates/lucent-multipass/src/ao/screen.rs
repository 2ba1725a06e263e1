//! The full-screen AO passes (`ao.wgsl` after lucent-ao's `DISC_WGSL` and
//! `HORIZON_WGSL`): the disc gather per pixel, the vertices' AO, GTAO's
//! horizon search, its 4x4 edge-aware denoise and the present pass.

use super::common::{AO_FORMAT, AoImages, GBufferViews, view};
use super::disc::DiscUniforms;
use crate::MultipassError;
use lucent_ao::{DISC_WGSL, DiscParams, HORIZON_WGSL};
use lucent_gpu::low_level::{bind_render, counted_layouts, counted_module};
use lucent_gpu::{GpuContext, GpuError, bind, wgpu};
use lucent_scene::Scene;

/// The WGSL of the full-screen passes; it is appended to lucent-ao's
/// `DISC_WGSL` and `HORIZON_WGSL` ([`ao_screen_wgsl`]).
pub const AO_WGSL: &str = include_str!("ao.wgsl");

/// The whole module of the full-screen passes.
pub fn ao_screen_wgsl() -> String {
    [DISC_WGSL, HORIZON_WGSL, AO_WGSL].join("\n")
}

/// WGSL `AoScreen`: the parameters of every full-screen AO pass.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct AoScreen {
    /// Never read by a shader, and first, as `lucent_light::GpuLights::reserved`
    /// (else lavapipe 22.3 compiles `fs_disc_pixel` anew every frame).
    pub reserved: [u32; 4],
    /// View -> world (the disc gather works in world space).
    pub world_from_view: [[f32; 4]; 4],
    /// Clip -> view: positions from the depth buffer.
    pub view_from_clip: [[f32; 4]; 4],
    /// Pixels per unit of view-space length at distance 1, width, height, maximum distance.
    pub lens: [f32; 4],
    /// GTAO's slices, steps per side, largest search radius in pixels; the view (0 image, 1 AO only).
    pub gtao: [f32; 4],
    /// The per-pixel gather's walk and weights.
    pub disc: DiscUniforms,
    /// Background colour; w unused.
    pub sky: [f32; 4],
}

impl AoScreen {
    /// The parameters for `scene.camera` at `size`; `disc` and `weighted`
    /// describe the gather, `gtao` is `[slices, steps, largest radius]`.
    pub fn new(
        scene: &Scene,
        size: (u32, u32),
        disc: &DiscParams,
        weighted: bool,
        gtao: [f32; 3],
        ao_only: bool,
        sky: [f32; 3],
    ) -> Result<Self, MultipassError> {
        let projection = scene.camera.projection().map_err(GpuError::Camera)?;
        let fov = scene.camera.lens.fov_y;
        let scale = size.1 as f32 / (2.0 * (fov * 0.5).tan());
        Ok(Self {
            reserved: [0; 4],
            world_from_view: scene.camera.view().inverse().to_cols_array_2d(),
            view_from_clip: projection.inverse().to_cols_array_2d(),
            lens: [scale, size.0 as f32, size.1 as f32, disc.max_distance.min(f32::MAX)],
            gtao: [gtao[0], gtao[1], gtao[2], if ao_only { 1.0 } else { 0.0 }],
            disc: DiscUniforms::new(disc, weighted, 0),
            sky: [sky[0], sky[1], sky[2], 0.0],
        })
    }
}

/// A full-screen AO pass, by its fragment entry point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ScreenPass {
    /// GTAO into the raw image.
    Gtao,
    /// The raw image denoised into the AO image.
    Denoise,
    /// The AO interpolated from the vertices (the geometry pass's normal w) into the AO image.
    VertexAo,
    /// An AO image to the screen, as the image or the AO alone.
    Present,
}

/// The full-screen passes and their shared bindings.
pub struct ScreenAo {
    screen_layout: wgpu::BindGroupLayout,
    pub(super) disc_layout: wgpu::BindGroupLayout,
    empty: wgpu::BindGroup,
    gtao: wgpu::RenderPipeline,
    denoise: wgpu::RenderPipeline,
    vertex_ao: wgpu::RenderPipeline,
    present: wgpu::RenderPipeline,
    pub(super) disc_pixel: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
}

impl ScreenAo {
    /// Every full-screen pass, the present pass drawing into `screen_format`.
    pub fn new(ctx: &GpuContext, screen_format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let texture = bind::texture(false, wgpu::TextureViewDimension::D2);
        let screen_layout =
            bind::layout(&ctx.device, "ao screen", fragment, &[bind::UNIFORM, texture, texture, texture, texture]);
        let disc = bind::storage(true);
        let disc_layout = bind::layout(&ctx.device, "ao discs", fragment, &[disc, disc]);
        let empty_layout = bind::layout(&ctx.device, "ao none", fragment, &[]);
        let empty = bind::group(&ctx.device, "ao none", &empty_layout, &[]);
        let module = counted_module(ctx, "the AO shader", &ao_screen_wgsl(), 2)?;
        let build = |entry: &str, first: &wgpu::BindGroupLayout, format: wgpu::TextureFormat| {
            let what = format!("the AO pass {entry}");
            let layout = ctx.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(&what),
                bind_group_layouts: &counted_layouts(ctx, &[Some(first), Some(&screen_layout)]),
                immediate_size: 0,
            });
            lucent_gpu::fullscreen_pipeline(ctx, &what, &module, Some(&layout), entry, format, None)
        };
        let gtao = build("fs_gtao", &empty_layout, AO_FORMAT)?;
        let denoise = build("fs_denoise", &empty_layout, AO_FORMAT)?;
        let vertex_ao = build("fs_vertex_ao", &empty_layout, AO_FORMAT)?;
        let present = build("fs_present", &empty_layout, screen_format)?;
        let disc_pixel = build("fs_disc_pixel", &disc_layout, AO_FORMAT)?;
        let uniforms = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ao screen"),
            size: std::mem::size_of::<AoScreen>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(Self { screen_layout, disc_layout, empty, gtao, denoise, vertex_ao, present, disc_pixel, uniforms })
    }

    /// Sets the parameters every pass recorded after it (in this
    /// submission) reads.
    pub fn write(&self, ctx: &GpuContext, screen: &AoScreen) {
        ctx.queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(screen));
    }

    pub(super) fn screen_group(
        &self,
        ctx: &GpuContext,
        g: &GBufferViews,
        input: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
        let views = [&g.depth, &g.normal, &g.albedo, input];
        let mut resources = vec![self.uniforms.as_entire_binding()];
        resources.extend(views.map(wgpu::BindingResource::TextureView));
        bind::group(&ctx.device, "ao screen", &self.screen_layout, &resources)
    }

    /// Records `pass`: GTAO writes `images.raw`, the denoise reads it and
    /// writes `images.ao`, and the present pass shows `images.ao` (or
    /// `images.raw` when `raw`) into `target`.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        pass: ScreenPass,
        images: &AoImages,
        raw: bool,
        target: &wgpu::TextureView,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let (input, output) = match pass {
            ScreenPass::Gtao => (&images.ao, Some(&images.raw)),
            ScreenPass::Denoise => (&images.raw, Some(&images.ao)),
            ScreenPass::VertexAo => (&images.raw, Some(&images.ao)),
            ScreenPass::Present => (if raw { &images.raw } else { &images.ao }, None),
        };
        let out = output.map(view);
        let input = view(input);
        self.encode_views(ctx, encoder, pass, &images.gbuffer(), &input, out.as_ref().unwrap_or(target), timestamps);
    }

    /// Records `pass` reading the G-buffer `g` and `input` (the AO image
    /// the denoise and the present pass read; the other passes bind it
    /// without reading it) into `output`.
    #[allow(clippy::too_many_arguments)]
    pub fn encode_views(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        pass: ScreenPass,
        g: &GBufferViews,
        input: &wgpu::TextureView,
        output: &wgpu::TextureView,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let pipeline = match pass {
            ScreenPass::Gtao => &self.gtao,
            ScreenPass::Denoise => &self.denoise,
            ScreenPass::VertexAo => &self.vertex_ao,
            ScreenPass::Present => &self.present,
        };
        let group = self.screen_group(ctx, g, input);
        draw(ctx, encoder, pipeline, [&self.empty, &group], output, timestamps);
    }
}

pub(super) fn draw(
    ctx: &GpuContext,
    encoder: &mut wgpu::CommandEncoder,
    pipeline: &wgpu::RenderPipeline,
    groups: [&wgpu::BindGroup; 2],
    target: &wgpu::TextureView,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) {
    let mut pass = lucent_gpu::begin_pass(encoder, "ao", target, wgpu::LoadOp::Clear(wgpu::Color::BLACK), timestamps);
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, groups[0], &[]);
    pass.set_bind_group(1, groups[1], &[]);
    bind_render(ctx, &mut pass, 2);
    pass.draw(0..3, 0..1);
}
