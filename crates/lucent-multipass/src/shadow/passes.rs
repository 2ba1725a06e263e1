//! The shadow pass: every caster's depth from the light into a depth map,
//! which the `Shadowed` model then compares against (lucent-light's
//! `shadow.rs`), and a grey view of that map.

use crate::MultipassError;
use glam::Mat4;
use lucent_gpu::low_level::{
    CounterGroup, Made, bind_render, bind_render_implied, counted_layouts, counted_module, counter_group,
};
use lucent_gpu::{DEPTH_FORMAT, ForwardRenderer, GpuContext, GpuError, VERTEX_LAYOUT, bind, wgpu};
use lucent_scene::Scene;

/// The depth-only pass's WGSL (and the depth map's debug view).
pub const SHADOW_WGSL: &str = include_str!("shadow.wgsl");

/// The hardware's depth bias, applied while the map is drawn: `constant`
/// in units of the depth format's smallest step at the primitive's depth,
/// `slope_scale` times the primitive's largest depth slope per texel. Both
/// scale with the map's texel, so a setting keeps its meaning as the map
/// grows. The lecture's `glPolygonOffset(2.5, 10)` is `slope_scale` 2.5 and
/// `constant` 10.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthBias {
    /// Constant units.
    pub constant: i32,
    /// Factor on the depth slope.
    pub slope_scale: f32,
}

impl DepthBias {
    /// No bias.
    pub const NONE: DepthBias = DepthBias { constant: 0, slope_scale: 0.0 };
    /// The original's polygon offset, 2.5 and 10.
    pub const POLYGON_OFFSET: DepthBias = DepthBias { constant: 10, slope_scale: 2.5 };

    fn state(self) -> wgpu::DepthBiasState {
        wgpu::DepthBiasState { constant: self.constant, slope_scale: self.slope_scale, clamp: 0.0 }
    }
}

const MOMENTS_TARGET: [Option<wgpu::ColorTargetState>; 1] = [Some(wgpu::ColorTargetState {
    format: lucent_gpu::MOMENTS_FORMAT,
    blend: None,
    write_mask: wgpu::ColorWrites::ALL,
})];

struct Caster {
    buffer: wgpu::Buffer,
    group: wgpu::BindGroup,
    /// Object to the light's clip space, for the level of detail.
    to_clip: Mat4,
}

/// Draws the casters of a scene into a depth map from a light.
///
/// The pipeline is rebuilt only when the bias or the output changes (depth
/// alone, or depth and VSM moments); per frame the pass writes one matrix
/// per caster. Whether the map needs redrawing at all is
/// the caller's (a lucent-graph persistent resource keyed by
/// [`ShadowPass::content_key`]).
pub struct ShadowPass {
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    pipeline: Option<((DepthBias, bool), wgpu::RenderPipeline)>,
    casters: Vec<Caster>,
    /// The map's side when casters draw at the detail it can show.
    detail: Option<u32>,
    /// The operation totals on a counting context (`GpuContext::count_operations`).
    counter: Option<CounterGroup>,
}

impl ShadowPass {
    /// A pass with no pipeline yet.
    pub fn new(ctx: &GpuContext) -> Self {
        let layout = bind::layout(&ctx.device, "shadow caster", wgpu::ShaderStages::VERTEX, &[bind::UNIFORM]);
        let pipeline_layout = ctx.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("shadow"),
            bind_group_layouts: &counted_layouts(ctx, &[Some(&layout)]),
            immediate_size: 0,
        });
        let counter = counter_group(ctx);
        Self { layout, pipeline_layout, pipeline: None, casters: Vec::new(), detail: None, counter }
    }

    fn build(&self, ctx: &GpuContext, bias: DepthBias, moments: bool) -> Result<wgpu::RenderPipeline, MultipassError> {
        let what = if moments {
            "the shadow map's depth and moments pipeline"
        } else {
            "the shadow map's depth-only pipeline"
        };
        let module = counted_module(ctx, what, SHADOW_WGSL, 1)?;
        // A counting context counts the depth-only pass's fragments through
        // an empty fragment stage.
        let fragment = match (moments, self.counter.is_some()) {
            (true, _) => Some(("fs_moments", &MOMENTS_TARGET[..])),
            (false, true) => Some(("fs_depth_only", &[][..])),
            (false, false) => None,
        };
        ctx.checked(what, |device| {
            ctx.tally(Made::RenderPipeline, device).create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(what),
                layout: Some(&self.pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some(if moments { "vs_moments" } else { "vs_depth" }),
                    compilation_options: Default::default(),
                    buffers: &[Some(VERTEX_LAYOUT)],
                },
                // Both faces: the floor is one-sided and a light below it
                // must still see it as a caster.
                primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: bias.state(),
                }),
                // Never multisampled, whatever the frame's `msaa`: the map
                // is read by depth comparisons at one texel a lookup, and
                // its edges are softened by the filter (PCF, VSM), not by
                // coverage; samples would multiply its memory and fill for
                // nothing, and a multisampled depth cannot be sampled.
                multisample: Default::default(),
                fragment: fragment.map(|(entry, targets)| wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets,
                }),
                multiview_mask: None,
                cache: None,
            })
        })
        .map_err(MultipassError::from)
    }

    /// Writes each caster's object -> light clip matrix for `light` and
    /// makes the pipeline for `bias` (and, with `moments`, for VSM's moments
    /// as well as depth) if it is new. With `detail`, the map's side in
    /// texels, each caster draws the coarsest level of detail of its mesh
    /// within half a texel of the full mesh in the map
    /// ([`lucent_gpu::GpuLods::for_target`]): finer detail than a texel
    /// cannot change which texels a caster covers by more than the
    /// rasteriser's own rounding. `None` draws every caster at full detail.
    pub fn prepare(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        light: &lucent_projector::Projector,
        bias: DepthBias,
        moments: bool,
        detail: Option<u32>,
    ) -> Result<(), MultipassError> {
        self.detail = detail;
        if self.pipeline.as_ref().is_none_or(|(k, _)| *k != (bias, moments)) {
            self.pipeline = Some(((bias, moments), self.build(ctx, bias, moments)?));
        }
        let light_view_projection = light.view_projection();
        let (near, far) = light.lens().depth_range();
        let perspective = matches!(light.lens(), lucent_projector::Lens::Perspective { .. });
        let lens = [near, far, if perspective { 1.0 } else { 0.0 }, 0.0];
        while self.casters.len() < scene.objects.len() {
            let buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("shadow caster"),
                size: std::mem::size_of::<[[f32; 4]; 5]>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let group = bind::group(&ctx.device, "shadow caster", &self.layout, &[buffer.as_entire_binding()]);
            self.casters.push(Caster { buffer, group, to_clip: Mat4::IDENTITY });
        }
        for (object, caster) in scene.objects.iter().zip(&mut self.casters) {
            let m = light_view_projection * object.transform;
            caster.to_clip = m;
            let mut uniform = [[0.0f32; 4]; 5];
            uniform[..4].copy_from_slice(&m.to_cols_array_2d());
            uniform[4] = lens;
            ctx.queue.write_buffer(&caster.buffer, 0, bytemuck::bytes_of(&uniform));
        }
        Ok(())
    }

    /// Records the pass into `depth` (cleared to the far plane), and into
    /// `moments` (cleared to the far plane's (1, 1)) when the pass was
    /// prepared for them, drawing the meshes `meshes` uploaded for `scene`;
    /// call [`Self::prepare`] and `meshes.prepare` first.
    pub fn encode(
        &self,
        scene: &Scene,
        meshes: &ForwardRenderer,
        encoder: &mut wgpu::CommandEncoder,
        depth: &wgpu::TextureView,
        moments: Option<&wgpu::TextureView>,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        let Some(((_, with_moments), pipeline)) = &self.pipeline else {
            return Err(MultipassError::from(GpuError::Misuse {
                call: "ShadowPass::encode",
                rule: "call prepare first".into(),
            }));
        };
        if *with_moments != moments.is_some() {
            return Err(MultipassError::from(GpuError::Misuse {
                call: "ShadowPass::encode",
                rule: "give a moments target exactly when prepared with moments".into(),
            }));
        }
        let far = wgpu::Color { r: 1.0, g: 1.0, b: 0.0, a: 1.0 };
        let color: Vec<_> = moments
            .into_iter()
            .map(|view| {
                Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(far), store: wgpu::StoreOp::Store },
                })
            })
            .collect();
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("shadow map"),
            color_attachments: &color,
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(pipeline);
        for (object, caster) in scene.objects.iter().zip(&self.casters) {
            let levels = meshes.mesh_levels(object.mesh.index()).ok_or(GpuError::NoSuch {
                call: "ShadowPass::encode",
                what: "uploaded mesh",
                index: object.mesh.index(),
                fix: "prepare the renderer with the scene first",
            })?;
            let tolerance = lucent_scene::ScreenTolerance::default().max_error_px;
            let mesh = match self.detail {
                Some(size) => levels.for_target(caster.to_clip, size, tolerance).1,
                None => levels.full(),
            };
            pass.set_bind_group(0, &caster.group, &[]);
            if let Some(counter) = &self.counter {
                counter.bind(&mut pass, 1);
            }
            mesh.draw(&mut pass);
        }
        Ok(())
    }

    /// A number that changes whenever the map's content would: the light's
    /// matrix, every caster's transform and mesh, the bias, the size, and
    /// `variant`, whatever else the caller draws into the map (whether it
    /// has moments, and their blur).
    pub fn content_key(scene: &Scene, light_view_projection: Mat4, bias: DepthBias, size: u32, variant: u64) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        let bits = |m: &[f32]| m.iter().map(|v| v.to_bits()).collect::<Vec<u32>>();
        bits(&light_view_projection.to_cols_array()).hash(&mut h);
        for o in &scene.objects {
            (o.mesh.index(), bits(&o.transform.to_cols_array())).hash(&mut h);
        }
        (bias.constant, bias.slope_scale.to_bits(), size, variant).hash(&mut h);
        h.finish()
    }
}

/// A full-screen triangle of `shadow.wgsl` drawing fragment `entry` into
/// `format`, with `layout` or (`None`) the layout its bindings imply.
fn fullscreen_pipeline(
    ctx: &GpuContext,
    what: &str,
    layout: Option<&wgpu::PipelineLayout>,
    entry: &str,
    format: wgpu::TextureFormat,
) -> Result<wgpu::RenderPipeline, MultipassError> {
    let module = counted_module(ctx, what, SHADOW_WGSL, 1)?;
    lucent_gpu::fullscreen_pipeline(ctx, what, &module, layout, entry, format, None).map_err(MultipassError::from)
}

/// The prefilter of VSM's moments: a box blur of `2 r + 1` texels, along x
/// into a scratch texture of the same size, then along y back into the
/// moments. A filtered moment is still a moment, which is the point of VSM:
/// the blur is done once per map, not once per pixel looked up.
pub struct MomentBlur {
    pipeline: wgpu::RenderPipeline,
    uniforms: [wgpu::Buffer; 2],
    scratch: Option<lucent_gpu::GpuTexture>,
}

impl MomentBlur {
    /// The blur's pipeline.
    pub fn new(ctx: &GpuContext) -> Result<Self, MultipassError> {
        let what = "the VSM moments blur";
        let pipeline = fullscreen_pipeline(ctx, what, None, "fs_blur", lucent_gpu::MOMENTS_FORMAT)?;
        let uniform = |label| {
            ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 16,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        Ok(Self { pipeline, uniforms: [uniform("blur along x"), uniform("blur along y")], scratch: None })
    }

    /// Records the blur of `moments` (`size` texels a side) by `radius`
    /// texels; nothing for radius 0.
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        moments: &lucent_gpu::GpuTexture,
        radius: u32,
    ) {
        if radius == 0 {
            return;
        }
        let size = moments.texture.width();
        if self.scratch.as_ref().is_none_or(|s| s.texture.width() != size) {
            self.scratch = Some(lucent_gpu::GpuTexture::shadow_moments(ctx, "VSM blur scratch", size));
        }
        let scratch = self.scratch.as_ref().expect("made above");
        for (i, (source, target)) in [(moments, scratch), (scratch, moments)].into_iter().enumerate() {
            let axis = if i == 0 { [1.0f32, 0.0] } else { [0.0, 1.0] };
            ctx.queue.write_buffer(&self.uniforms[i], 0, bytemuck::cast_slice(&[axis[0], axis[1], radius as f32, 0.0]));
            let group = bind::group(
                &ctx.device,
                "VSM blur",
                &self.pipeline.get_bind_group_layout(0),
                &[self.uniforms[i].as_entire_binding(), wgpu::BindingResource::TextureView(&source.view)],
            );
            let mut pass = lucent_gpu::begin_pass(encoder, "VSM blur", &target.view, wgpu::LoadOp::Load, None);
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &group, &[]);
            bind_render_implied(ctx, &mut pass, &self.pipeline, 1);
            pass.draw(0..3, 0..1);
        }
    }
}

/// Draws a depth map as grey (near black, far white, linear in distance)
/// into a square colour target: the demo's "depth map" view.
pub struct DepthMapView {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    uniform: wgpu::Buffer,
}

impl DepthMapView {
    /// A view drawing into targets of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let what = "the depth map view";
        // The map is read as plain floats, which do not filter.
        let map = bind::texture(false, wgpu::TextureViewDimension::D2);
        let layout = bind::layout(&ctx.device, what, wgpu::ShaderStages::FRAGMENT, &[bind::UNIFORM, map]);
        let pipeline_layout = ctx.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(what),
            bind_group_layouts: &counted_layouts(ctx, &[Some(&layout)]),
            immediate_size: 0,
        });
        let pipeline = fullscreen_pipeline(ctx, what, Some(&pipeline_layout), "fs_depth_view", format)?;
        let uniform = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(what),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(Self { pipeline, layout, uniform })
    }

    /// Records the view of `map` (a light lens of `near`, `far`, perspective
    /// or not) into `color`, a square target of side `side` pixels.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        map: &wgpu::TextureView,
        (near, far, perspective): (f32, f32, bool),
        color: &wgpu::TextureView,
        side: u32,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let lens = [near, far, if perspective { 1.0 } else { 0.0 }, side as f32];
        ctx.queue.write_buffer(&self.uniform, 0, bytemuck::cast_slice(&lens));
        let group = bind::group(
            &ctx.device,
            "depth map view",
            &self.layout,
            &[self.uniform.as_entire_binding(), wgpu::BindingResource::TextureView(map)],
        );
        let mut pass = lucent_gpu::begin_pass(
            encoder,
            "depth map view",
            color,
            wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            timestamps,
        );
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &group, &[]);
        bind_render(ctx, &mut pass, 1);
        pass.draw(0..3, 0..1);
    }
}
