//! Depth of field after the scene pass (`dof.wgsl`): the circle of
//! confusion from the depth buffer next to the colour, the original's
//! blur-and-mix, a depth-aware gather at full or half resolution, the
//! accumulation of pinhole frames, and the debug views.
//!
//! Every pass is a full-screen triangle with the same bindings (the
//! parameters, a source, the depth buffer, the sharp image and a linear
//! sampler), so one layout serves them all; each pass kind has its own
//! uniform buffer, so passes recorded into one encoder keep their own
//! parameters.

use crate::MultipassError;
use lucent_gpu::low_level::{Made, bind_compute_implied, bind_render, counted_layouts, counted_module};
use lucent_gpu::{GpuContext, bind, wgpu};
use std::collections::HashMap;

/// The WGSL of the passes.
pub const DOF_WGSL: &str = include_str!("dof.wgsl");

/// Format of the intermediate images (colour and signed circle of confusion).
pub const DOF_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// WGSL `Dof`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct DofUniforms {
    /// coc scale, focus distance, largest radius (pixels), camera near.
    pub lens: [f32; 4],
    /// camera far, gather samples, accumulation weight 1 / N, view (0 image, 1 distance, 2 blurriness).
    pub options: [f32; 4],
    /// blur axis xy; source texels per output pixel zw.
    pub axis: [f32; 4],
}

/// What a depth-of-field frame shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DofView {
    /// The blurred image.
    Image,
    /// The eye distance, as grey levels.
    Distance,
    /// The blurriness: the circle of confusion over the largest radius.
    Blurriness,
}

impl DofUniforms {
    /// The uniforms of a frame through `lens` seen by `camera` (its near
    /// and far planes) at a viewport `height` pixels tall: circles up to
    /// `max_radius` pixels, `samples` gather taps.
    pub fn for_lens(
        lens: &lucent_scene::ThinLens,
        camera: &lucent_scene::Camera,
        height: u32,
        (max_radius, samples): (f32, u32),
        view: DofView,
    ) -> Self {
        let view = match view {
            DofView::Image => 0.0,
            DofView::Distance => 1.0,
            DofView::Blurriness => 2.0,
        };
        Self {
            lens: [lens.coc_scale(height) as f32, lens.focus_distance as f32, max_radius, camera.lens.near],
            options: [camera.lens.far, samples as f32, 1.0, view],
            axis: [0.0, 0.0, 1.0, 1.0],
        }
    }
}

/// A pass of [`DepthOfField`], by its fragment entry point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DofPass {
    /// Colour plus signed circle of confusion (`DOF_FORMAT`).
    Coc,
    /// The original's box blur along x.
    BlurX,
    /// The same along y.
    BlurY,
    /// The original's mix of sharp and blurred by blurriness.
    Composite,
    /// The depth-aware gather.
    Gather,
    /// Half resolution to full, bilinearly.
    Upsample,
    /// One pinhole frame added with weight 1 / N (additive blending).
    Accumulate,
    /// To the screen, or a debug view.
    Present,
}

impl DofPass {
    fn entry(self) -> &'static str {
        match self {
            DofPass::Coc => "fs_coc",
            DofPass::BlurX | DofPass::BlurY => "fs_blur",
            DofPass::Composite => "fs_composite",
            DofPass::Gather => "fs_gather",
            DofPass::Upsample => "fs_upsample",
            DofPass::Accumulate => "fs_accumulate",
            DofPass::Present => "fs_present",
        }
    }
}

/// The inputs of one pass.
pub struct DofInputs<'a> {
    /// What the pass filters.
    pub source: &'a wgpu::TextureView,
    /// The scene's depth buffer (`Depth32Float`, bound as floats).
    pub depth: &'a wgpu::TextureView,
    /// The colour-and-coc image (the composite mixes towards it, the views read it).
    pub sharp: &'a wgpu::TextureView,
}

/// The depth-of-field passes' pipelines, for one screen format.
pub struct DepthOfField {
    layout: wgpu::BindGroupLayout,
    pipelines: HashMap<DofPass, wgpu::RenderPipeline>,
    buffers: HashMap<DofPass, wgpu::Buffer>,
    sampler: wgpu::Sampler,
}

impl DepthOfField {
    /// Every pass, the last drawing into `screen_format`.
    pub fn new(ctx: &GpuContext, screen_format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let texture = |filterable| bind::texture(filterable, wgpu::TextureViewDimension::D2);
        // The source, the depth buffer (floats, which do not filter) and the sharp image.
        let layout = bind::layout(
            &ctx.device,
            "depth of field",
            wgpu::ShaderStages::FRAGMENT,
            &[bind::UNIFORM, texture(true), texture(false), texture(true), bind::FILTERING_SAMPLER],
        );
        let pipeline_layout = ctx.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("depth of field"),
            bind_group_layouts: &counted_layouts(ctx, &[Some(&layout)]),
            immediate_size: 0,
        });
        let module = counted_module(ctx, "the depth-of-field shader", DOF_WGSL, 1)?;
        let add = wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::One,
            operation: wgpu::BlendOperation::Add,
        };
        let mut pipelines = HashMap::new();
        let mut buffers = HashMap::new();
        for pass in [
            DofPass::Coc,
            DofPass::BlurX,
            DofPass::BlurY,
            DofPass::Composite,
            DofPass::Gather,
            DofPass::Upsample,
            DofPass::Accumulate,
            DofPass::Present,
        ] {
            let format = if pass == DofPass::Present { screen_format } else { DOF_FORMAT };
            let blend = (pass == DofPass::Accumulate).then_some(wgpu::BlendState { color: add, alpha: add });
            let what = format!("the depth-of-field {pass:?} pipeline");
            let pipeline = lucent_gpu::fullscreen_pipeline(
                ctx,
                &what,
                &module,
                Some(&pipeline_layout),
                pass.entry(),
                format,
                blend,
            )?;
            pipelines.insert(pass, pipeline);
            buffers.insert(
                pass,
                ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(&what),
                    size: std::mem::size_of::<DofUniforms>() as u64,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                }),
            );
        }
        let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("depth of field"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Ok(Self { layout, pipelines, buffers, sampler })
    }

    /// Records `pass` reading `inputs` into `target`, cleared first unless
    /// the pass accumulates (`clear` false keeps what is there).
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        pass: DofPass,
        uniforms: &DofUniforms,
        inputs: &DofInputs<'_>,
        target: &wgpu::TextureView,
        clear: bool,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let buffer = &self.buffers[&pass];
        ctx.queue.write_buffer(buffer, 0, bytemuck::bytes_of(uniforms));
        let group = bind::group(
            &ctx.device,
            "depth of field",
            &self.layout,
            &[
                buffer.as_entire_binding(),
                wgpu::BindingResource::TextureView(inputs.source),
                wgpu::BindingResource::TextureView(inputs.depth),
                wgpu::BindingResource::TextureView(inputs.sharp),
                wgpu::BindingResource::Sampler(&self.sampler),
            ],
        );
        let load = if clear { wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT) } else { wgpu::LoadOp::Load };
        let mut rp = lucent_gpu::begin_pass(encoder, "depth of field", target, load, timestamps);
        rp.set_pipeline(&self.pipelines[&pass]);
        rp.set_bind_group(0, &group, &[]);
        bind_render(ctx, &mut rp, 1);
        rp.draw(0..3, 0..1);
    }
}

/// The WGSL of the f32 accumulation.
pub const DOF_ACCUMULATE_WGSL: &str = include_str!("dof_accumulate.wgsl");

/// Sums pinhole frames in f32 (a storage buffer of [`Self::sum_size`]
/// bytes, which the caller owns: the frame's graph pools it) and writes the
/// result once into a [`DOF_FORMAT`] image: half-float blending would round
/// at every one of N additions.
pub struct DofAccumulator {
    add: wgpu::ComputePipeline,
    resolve: wgpu::ComputePipeline,
    /// One parameter buffer per frame added since the last resolve, so
    /// that every frame of an accumulation goes into one submission.
    uniforms: Vec<wgpu::Buffer>,
    /// Frames added since the last resolve.
    added: usize,
}

impl DofAccumulator {
    /// The two compute pipelines.
    pub fn new(ctx: &GpuContext) -> Result<Self, MultipassError> {
        let what = "the depth-of-field accumulation";
        let module = counted_module(ctx, what, DOF_ACCUMULATE_WGSL, 1)?;
        let pipeline = |entry: &str| {
            ctx.checked(what, |device| {
                ctx.tally(Made::ComputePipeline, device).create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(what),
                    layout: None,
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    cache: None,
                })
            })
        };
        Ok(Self { add: pipeline("cs_add")?, resolve: pipeline("cs_resolve")?, uniforms: Vec::new(), added: 0 })
    }

    /// Bytes of the sum of frames of `size` pixels: four f32 a pixel.
    pub fn sum_size(size: (u32, u32)) -> u64 {
        u64::from(size.0.max(1)) * u64::from(size.1.max(1)) * 16
    }

    /// Records `frame` (`size` pixels) added into `sum` (a storage buffer of
    /// [`Self::sum_size`] bytes) with `weight`, replacing what `sum` holds
    /// when `first`. Each frame added before [`Self::resolve`] keeps its
    /// own parameters, so a whole accumulation (N forward views and N
    /// additions) can be recorded into one submission.
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        (frame, sum): (&wgpu::TextureView, &wgpu::Buffer),
        size: (u32, u32),
        weight: f32,
        first: bool,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let params = [weight, if first { 1.0 } else { 0.0 }, size.0 as f32, 0.0];
        if self.uniforms.len() <= self.added {
            self.uniforms.push(ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("depth-of-field add"),
                size: 16,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        let uniform = &self.uniforms[self.added];
        self.added += 1;
        ctx.queue.write_buffer(uniform, 0, bytemuck::cast_slice(&params));
        let group = bind::group(
            &ctx.device,
            "depth-of-field add",
            &self.add.get_bind_group_layout(0),
            &[uniform.as_entire_binding(), wgpu::BindingResource::TextureView(frame), sum.as_entire_binding()],
        );
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("depth-of-field add"),
            timestamp_writes: timestamps,
        });
        pass.set_pipeline(&self.add);
        pass.set_bind_group(0, &group, &[]);
        bind_compute_implied(ctx, &mut pass, &self.add, 1);
        pass.dispatch_workgroups(size.0.div_ceil(8), size.1.div_ceil(8), 1);
    }

    /// Records `sum` (of frames of `size` pixels) written into `target` (a
    /// [`DOF_FORMAT`] storage texture of that size).
    pub fn resolve(
        &mut self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        (sum, target): (&wgpu::Buffer, &wgpu::TextureView),
        size: (u32, u32),
    ) {
        self.added = 0;
        // `cs_resolve` reads the sum at binding 2 of the module it shares with `cs_add`.
        let group = bind::group_from(
            &ctx.device,
            "depth-of-field resolve",
            &self.resolve.get_bind_group_layout(0),
            2,
            &[sum.as_entire_binding(), wgpu::BindingResource::TextureView(target)],
        );
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("depth-of-field resolve"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.resolve);
        pass.set_bind_group(0, &group, &[]);
        bind_compute_implied(ctx, &mut pass, &self.resolve, 1);
        pass.dispatch_workgroups(size.0.div_ceil(8), size.1.div_ceil(8), 1);
    }
}
