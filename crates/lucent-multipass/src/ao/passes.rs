//! Ambient occlusion on the GPU, after lucent-ao: a geometry pass that
//! keeps what each pixel sees (`gbuffer.wgsl`), Bunnell's element passes
//! (lucent-ao's `disc_passes.wgsl`, compute) and per-pixel gather, and
//! GTAO's horizon search with its denoise (`ao.wgsl`).
//!
//! Every AO image holds the AO in red and the view depth in green
//! ([`AO_FORMAT`]), so the denoise and the present pass read any of them.

use glam::Mat3;
use lucent_ao::{DISC_PASSES_WGSL, DISC_WGSL, DiscNode, DiscParams, DiscTree, Element, HORIZON_WGSL};
use lucent_gpu::low_level::{
    CounterGroup, Made, bind_compute, bind_render, counted_layouts, counted_module, counter_group,
};
use lucent_gpu::{GpuContext, GpuError, GpuMesh, VERTEX_LAYOUT, wgpu};
use lucent_scene::{Scene, SceneError};

/// The WGSL of the geometry pass.
pub const GBUFFER_WGSL: &str = include_str!("gbuffer.wgsl");

/// The WGSL of the full-screen passes; it is appended to lucent-ao's
/// `DISC_WGSL` and `HORIZON_WGSL` ([`ao_screen_wgsl`]).
pub const AO_WGSL: &str = include_str!("ao.wgsl");

/// Format of the AO images: AO in red, view depth in green.
pub const AO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// The geometry pass's colour targets: view-space normal, albedo (and
/// depth, from which positions are reconstructed).
pub const GBUFFER_FORMATS: [wgpu::TextureFormat; 2] =
    [wgpu::TextureFormat::Rgba16Float, wgpu::TextureFormat::Rgba8Unorm];

/// The whole module of the full-screen passes.
pub fn ao_screen_wgsl() -> String {
    [DISC_WGSL, HORIZON_WGSL, AO_WGSL].join("\n")
}

/// The whole module of the element passes.
pub fn ao_element_wgsl() -> String {
    [DISC_WGSL, DISC_PASSES_WGSL].join("\n")
}

/// The disc elements of every object of `scene`, in object order, each
/// mesh's vertices placed by its object's transform.
pub fn scene_elements(scene: &Scene) -> Result<Vec<Element>, GpuError> {
    let mut out = Vec::new();
    for (i, object) in scene.objects.iter().enumerate() {
        let mesh = scene.mesh(object.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) })?;
        let positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.position).collect();
        let normals: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.normal).collect();
        let elements = lucent_ao::elements_from_triangles(&positions, &normals, &mesh.indices, object.transform)
            .map_err(|e| GpuError::Scene(format!("mesh {} of object {i}: {e}", mesh.name)))?;
        out.extend(elements);
    }
    Ok(out)
}

/// The images one AO frame draws, for one size.
pub struct AoImages {
    /// Width and height.
    pub size: (u32, u32),
    /// View-space normal facing the camera ([`GBUFFER_FORMATS`]\[0\]).
    pub normal: wgpu::Texture,
    /// Albedo.
    pub albedo: wgpu::Texture,
    /// The geometry pass's depth buffer, 1 where no surface is; the passes
    /// reconstruct view-space positions from it.
    pub depth: wgpu::Texture,
    /// The AO as computed (GTAO's is noisy).
    pub raw: wgpu::Texture,
    /// The AO after the denoise, or the disc gather's.
    pub ao: wgpu::Texture,
}

impl AoImages {
    /// Every image at `width` x `height`.
    pub fn new(ctx: &GpuContext, width: u32, height: u32) -> Self {
        let make = |label, format, extra| {
            ctx.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING | extra,
                view_formats: &[],
            })
        };
        let copy = wgpu::TextureUsages::COPY_SRC;
        Self {
            size: (width, height),
            normal: make("ao normal", GBUFFER_FORMATS[0], copy),
            albedo: make("ao albedo", GBUFFER_FORMATS[1], copy),
            depth: make("ao depth", lucent_gpu::DEPTH_FORMAT, copy),
            raw: make("ao raw", AO_FORMAT, copy),
            ao: make("ao", AO_FORMAT, copy),
        }
    }
}

/// Fills `images.ao` with AO 1 (nothing occluded): the frame without
/// ambient occlusion, to compare the methods with.
pub fn clear_ao(encoder: &mut wgpu::CommandEncoder, images: &AoImages) {
    let target = view(&images.ao);
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("ao none"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &target,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r: 1.0, g: 0.0, b: 0.0, a: 1.0 }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}

fn view(t: &wgpu::Texture) -> wgpu::TextureView {
    t.create_view(&Default::default())
}

/// WGSL `GObject`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GObject {
    clip_from_object: [[f32; 4]; 4],
    view_from_object: [[f32; 4]; 4],
    normal_from_object: [[f32; 4]; 3],
    albedo: [f32; 4],
}

/// Uniforms of consecutive objects sit this far apart (wgpu's largest
/// required uniform offset alignment).
const OBJECT_STRIDE: u64 = 256;

/// The geometry pass: each object's view-space position, normal and
/// albedo, with no lighting at all.
pub struct AoGeometry {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    meshes: Vec<(u64, GpuMesh)>,
    uniforms: Option<(wgpu::Buffer, wgpu::BindGroup, usize)>,
    /// AO 1 for every vertex of the largest mesh: what the pass reads when
    /// the AO is not interpolated from the vertices.
    ones: Option<(wgpu::Buffer, usize)>,
    /// The operation totals on a counting context (`GpuContext::count_operations`).
    counter: Option<CounterGroup>,
}

/// The per-vertex AO the geometry pass interpolates: one `f32` per vertex
/// (location 4), the scene's meshes one object after another.
const VERTEX_AO_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: 4,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![4 => Float32],
};

impl AoGeometry {
    /// The pass's pipeline.
    pub fn new(ctx: &GpuContext) -> Result<Self, GpuError> {
        let what = "the AO geometry pass";
        let layout = ctx.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(what),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<GObject>() as u64),
                },
                count: None,
            }],
        });
        let module = counted_module(ctx, what, GBUFFER_WGSL, 1)?;
        let pipeline = ctx.checked(what, |device| {
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(what),
                bind_group_layouts: &counted_layouts(ctx, &[Some(&layout)]),
                immediate_size: 0,
            });
            ctx.tally(Made::RenderPipeline, device).create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(what),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_gbuffer"),
                    compilation_options: Default::default(),
                    buffers: &[Some(VERTEX_LAYOUT), Some(VERTEX_AO_LAYOUT)],
                },
                // No culling: thin occluders are seen from both sides, and
                // the fragment shader turns each normal to the camera.
                primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: lucent_gpu::DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_gbuffer"),
                    compilation_options: Default::default(),
                    targets: &GBUFFER_FORMATS.map(|f| Some(f.into())),
                }),
                multiview_mask: None,
                cache: None,
            })
        })?;
        let counter = counter_group(ctx);
        Ok(Self { pipeline, layout, meshes: Vec::new(), uniforms: None, ones: None, counter })
    }

    /// Uploads the meshes `scene` has that this pass has not seen (by
    /// name and size, so another scene's meshes are uploaded afresh) and
    /// writes every object's matrices for `scene.camera`.
    pub fn prepare(&mut self, ctx: &GpuContext, scene: &Scene) -> Result<(), GpuError> {
        let projection = scene.camera.projection().map_err(|e| GpuError::Scene(format!("the AO camera: {e}")))?;
        let view_from_world = scene.camera.view();
        for (i, mesh) in scene.meshes.iter().enumerate() {
            let key = lucent_gpu::fingerprint(mesh);
            if self.meshes.get(i).is_none_or(|(k, _)| *k != key) {
                self.meshes.truncate(i);
                self.meshes.push((key, GpuMesh::upload(ctx, mesh)?));
            }
        }
        let count = scene.objects.len().max(1);
        if self.uniforms.as_ref().is_none_or(|(_, _, n)| *n < count) {
            let buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("ao objects"),
                size: OBJECT_STRIDE * count as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("ao objects"),
                layout: &self.layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &buffer,
                        offset: 0,
                        size: wgpu::BufferSize::new(std::mem::size_of::<GObject>() as u64),
                    }),
                }],
            });
            self.uniforms = Some((buffer, bind, count));
        }
        let largest = scene.meshes.iter().map(|m| m.vertices.len()).max().unwrap_or(0).max(1);
        if self.ones.as_ref().is_none_or(|(_, n)| *n < largest) {
            let ones =
                ctx.buffer_with("ao ones", bytemuck::cast_slice(&vec![1.0f32; largest]), wgpu::BufferUsages::VERTEX);
            self.ones = Some((ones, largest));
        }
        let (buffer, _, _) = self.uniforms.as_ref().expect("made above");
        let mut bytes = vec![0u8; OBJECT_STRIDE as usize * count];
        for (i, object) in scene.objects.iter().enumerate() {
            scene.mesh(object.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) })?;
            let view_from_object = view_from_world * object.transform;
            let n = Mat3::from_mat4(view_from_object).inverse().transpose();
            let c = object.material.color.as_vec3();
            let g = GObject {
                clip_from_object: (projection * view_from_object).to_cols_array_2d(),
                view_from_object: view_from_object.to_cols_array_2d(),
                normal_from_object: [n.x_axis, n.y_axis, n.z_axis].map(|a| a.extend(0.0).to_array()),
                albedo: [c.x, c.y, c.z, 1.0],
            };
            let at = i * OBJECT_STRIDE as usize;
            bytes[at..at + std::mem::size_of::<GObject>()].copy_from_slice(bytemuck::bytes_of(&g));
        }
        ctx.queue.write_buffer(buffer, 0, &bytes);
        Ok(())
    }

    /// Draws every object of `scene` (as prepared) into `images`, with
    /// `vertex_ao` (one value per vertex, object after object, as
    /// [`DiscAo::vertex_ao`] holds it) in the normal's w, or 1.
    pub fn encode(
        &self,
        scene: &Scene,
        encoder: &mut wgpu::CommandEncoder,
        images: &AoImages,
        vertex_ao: Option<&wgpu::Buffer>,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let views = [&images.normal, &images.albedo].map(view);
        let depth = view(&images.depth);
        let attachments = views.each_ref().map(|v| {
            Some(wgpu::RenderPassColorAttachment {
                view: v,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })
        });
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("ao geometry"),
            color_attachments: &attachments,
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let (Some((_, bind, _)), Some((ones, _))) = (&self.uniforms, &self.ones) else { return };
        pass.set_pipeline(&self.pipeline);
        if let Some(counter) = &self.counter {
            counter.bind(&mut pass, 1);
        }
        let mut first_vertex = 0u64;
        for (i, object) in scene.objects.iter().enumerate() {
            // `prepare` checked every handle; a scene changed since draws what it can.
            let (Some((_, mesh)), Ok(source)) = (self.meshes.get(object.mesh.index()), scene.mesh(object.mesh)) else {
                continue;
            };
            let vertices = source.vertices.len() as u64;
            pass.set_bind_group(0, bind, &[(i as u64 * OBJECT_STRIDE) as u32]);
            match vertex_ao {
                Some(ao) => pass.set_vertex_buffer(1, ao.slice(first_vertex * 4..(first_vertex + vertices) * 4)),
                None => pass.set_vertex_buffer(1, ones.slice(..vertices * 4)),
            }
            mesh.draw(&mut pass);
            first_vertex += vertices;
        }
    }
}

/// WGSL `DiscParams`: lucent-ao's [`DiscParams`] for one dispatch or gather.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct DiscUniforms {
    /// [`DiscParams::opening`].
    pub opening: f32,
    /// [`DiscParams::max_distance`], infinity as `f32::MAX`.
    pub max_distance: f32,
    /// 1 when occluders are weighted by the previous pass.
    pub weighted: u32,
    /// The elements or nodes a dispatch covers.
    pub count: u32,
}

impl DiscUniforms {
    /// `params` for a dispatch over `count`.
    pub fn new(params: &DiscParams, weighted: bool, count: u32) -> Self {
        Self {
            opening: params.opening,
            max_distance: params.max_distance.min(f32::MAX),
            weighted: u32::from(weighted),
            count,
        }
    }
}

/// WGSL `AoScreen`: the parameters of every full-screen AO pass.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct AoScreen {
    /// Never read by a shader, and first, as [`lucent_light::GpuLights::reserved`]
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
    ) -> Result<Self, GpuError> {
        let projection = scene.camera.projection().map_err(|e| GpuError::Scene(format!("the AO camera: {e}")))?;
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
    disc_layout: wgpu::BindGroupLayout,
    empty: wgpu::BindGroup,
    gtao: wgpu::RenderPipeline,
    denoise: wgpu::RenderPipeline,
    vertex_ao: wgpu::RenderPipeline,
    present: wgpu::RenderPipeline,
    disc_pixel: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
}

fn storage(binding: u32, read_only: bool, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn uniform(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl ScreenAo {
    /// Every full-screen pass, the present pass drawing into `screen_format`.
    pub fn new(ctx: &GpuContext, screen_format: wgpu::TextureFormat) -> Result<Self, GpuError> {
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let texture = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: fragment,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: false },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        };
        let screen_layout = ctx.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ao screen"),
            entries: &[uniform(0, fragment), texture(1), texture(2), texture(3), texture(4)],
        });
        let disc_layout = ctx.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ao discs"),
            entries: &[storage(0, true, fragment), storage(1, true, fragment)],
        });
        let empty_layout = ctx
            .device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("ao none"), entries: &[] });
        let empty = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ao none"),
            layout: &empty_layout,
            entries: &[],
        });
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

    fn screen_group(&self, ctx: &GpuContext, images: &AoImages, input: &wgpu::Texture) -> wgpu::BindGroup {
        let views = [&images.depth, &images.normal, &images.albedo, input].map(view);
        let mut entries = vec![wgpu::BindGroupEntry { binding: 0, resource: self.uniforms.as_entire_binding() }];
        for (i, v) in views.iter().enumerate() {
            entries
                .push(wgpu::BindGroupEntry { binding: i as u32 + 1, resource: wgpu::BindingResource::TextureView(v) });
        }
        ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ao screen"),
            layout: &self.screen_layout,
            entries: &entries,
        })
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
        let (pipeline, input, output) = match pass {
            ScreenPass::Gtao => (&self.gtao, &images.ao, Some(&images.raw)),
            ScreenPass::Denoise => (&self.denoise, &images.raw, Some(&images.ao)),
            ScreenPass::VertexAo => (&self.vertex_ao, &images.raw, Some(&images.ao)),
            ScreenPass::Present => (&self.present, if raw { &images.raw } else { &images.ao }, None),
        };
        let out = output.map(view);
        let group = self.screen_group(ctx, images, input);
        draw(ctx, encoder, pipeline, [&self.empty, &group], out.as_ref().unwrap_or(target), timestamps);
    }
}

fn draw(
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

/// WGSL `DiscPass`: one element or node dispatch.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DiscPassUniforms {
    walk: DiscUniforms,
    node_offset: u32,
    pad: [u32; 3],
}

/// The tree's buffers on the GPU, sized for one element count.
struct DiscBuffers {
    elements: usize,
    nodes: wgpu::Buffer,
    leaves: wgpu::Buffer,
    /// Where the node weights start in each AO buffer, in floats: the leaf
    /// count rounded up so that the node part can be bound on its own.
    node_offset: u32,
    /// Each element pass's output, leaves then nodes; passes alternate.
    ao: [wgpu::Buffer; 2],
    /// `DiscTree::order`: leaf -> input element.
    order: wgpu::Buffer,
    /// The last element pass's AO in input order (one per mesh vertex).
    vertex_ao: wgpu::Buffer,
}

impl DiscBuffers {
    fn node_count(&self) -> u32 {
        (2 * self.elements - 1) as u32
    }

    /// The node weights the gather after `passes` evaluations reads.
    fn weights(&self, passes: u32) -> wgpu::BindingResource<'_> {
        wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer: &self.ao[(passes.max(1) as usize - 1) % 2],
            offset: u64::from(self.node_offset) * 4,
            size: wgpu::BufferSize::new(u64::from(self.node_count()) * 4),
        })
    }
}

/// Bunnell's method on the GPU: the tree uploaded whenever the geometry
/// moves, the element passes (compute) and the per-pixel gather.
pub struct DiscAo {
    elements_pipeline: wgpu::ComputePipeline,
    nodes_pipeline: wgpu::ComputePipeline,
    scatter_pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    scatter_layout: wgpu::BindGroupLayout,
    /// One uniform buffer per dispatch: elements and nodes for each of up
    /// to three element passes, then the scatter.
    params: [wgpu::Buffer; 7],
    buffers: Option<DiscBuffers>,
}

impl DiscAo {
    /// The element passes' pipelines.
    pub fn new(ctx: &GpuContext) -> Result<Self, GpuError> {
        let compute = wgpu::ShaderStages::COMPUTE;
        let layout = ctx.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("disc passes"),
            entries: &[
                storage(0, true, compute),
                storage(1, true, compute),
                storage(2, true, compute),
                storage(3, false, compute),
                uniform(4, compute),
            ],
        });
        let scatter_layout = ctx.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("disc scatter"),
            entries: &[
                storage(3, false, compute),
                uniform(4, compute),
                storage(5, true, compute),
                storage(6, false, compute),
            ],
        });
        let source = ao_element_wgsl();
        let build = |entry: &str, layout: &wgpu::BindGroupLayout| {
            let what = format!("the disc pass {entry}");
            let module = counted_module(ctx, &what, &source, 1)?;
            ctx.checked(&what, |device| {
                let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some(&what),
                    bind_group_layouts: &counted_layouts(ctx, &[Some(layout)]),
                    immediate_size: 0,
                });
                ctx.tally(Made::ComputePipeline, device).create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(&what),
                    layout: Some(&pipeline_layout),
                    module: &module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    cache: None,
                })
            })
        };
        let params = std::array::from_fn(|_| {
            ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("disc pass"),
                size: std::mem::size_of::<DiscPassUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        });
        Ok(Self {
            elements_pipeline: build("cs_elements", &layout)?,
            nodes_pipeline: build("cs_nodes", &layout)?,
            scatter_pipeline: build("cs_scatter", &scatter_layout)?,
            layout,
            scatter_layout,
            params,
            buffers: None,
        })
    }

    /// Uploads `tree` (its size may differ from the last one's).
    pub fn upload(&mut self, ctx: &GpuContext, tree: &DiscTree) -> Result<(), GpuError> {
        let n = tree.elements.len();
        let node_bytes = (tree.nodes.len() * std::mem::size_of::<DiscNode>()) as u64;
        let limit = ctx.device.limits().max_storage_buffer_binding_size;
        if node_bytes > limit {
            return Err(GpuError::Scene(format!(
                "{n} disc elements need a {node_bytes}-byte tree, more than this device's {limit}-byte storage buffers; use coarser meshes"
            )));
        }
        if self.buffers.as_ref().is_none_or(|b| b.elements != n) {
            let make = |label, size: u64, usage| {
                ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: size.max(4),
                    usage: wgpu::BufferUsages::STORAGE | usage,
                    mapped_at_creation: false,
                })
            };
            let dst = wgpu::BufferUsages::COPY_DST;
            let align = ctx.device.limits().min_storage_buffer_offset_alignment as usize / 4;
            let node_offset = n.div_ceil(align) * align;
            let ao_bytes = ((node_offset + tree.nodes.len()) * 4) as u64;
            self.buffers = Some(DiscBuffers {
                elements: n,
                nodes: make("disc nodes", node_bytes, dst),
                leaves: make("disc leaves", (n * std::mem::size_of::<DiscNode>()) as u64, dst),
                node_offset: node_offset as u32,
                ao: [
                    make("disc ao a", ao_bytes, wgpu::BufferUsages::COPY_SRC),
                    make("disc ao b", ao_bytes, wgpu::BufferUsages::COPY_SRC),
                ],
                order: make("disc order", (n * 4) as u64, dst),
                vertex_ao: make(
                    "disc vertex ao",
                    (n * 4) as u64,
                    wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_SRC,
                ),
            });
        }
        let b = self.buffers.as_ref().expect("made above");
        ctx.queue.write_buffer(&b.nodes, 0, bytemuck::cast_slice(&tree.nodes));
        ctx.queue.write_buffer(&b.leaves, 0, bytemuck::cast_slice(&tree.elements));
        ctx.queue.write_buffer(&b.order, 0, bytemuck::cast_slice(&tree.order));
        Ok(())
    }

    /// Records the `passes - 1` element passes (each elements then nodes)
    /// that the final per-pixel gather of `passes` evaluations needs;
    /// nothing for one. The timestamps span them all.
    pub fn encode_passes(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        passes: u32,
        params: &DiscParams,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let b = self.checked(params, passes)?;
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("disc passes"),
            timestamp_writes: timestamps,
        });
        self.record(ctx, &mut pass, b, passes - 1, params);
        Ok(())
    }

    /// Records `passes` element passes and puts the last one's AO in input
    /// order into [`Self::vertex_ao`], for the geometry pass to interpolate
    /// (the chapter's cheap final step: no gather per pixel).
    pub fn encode_vertex_ao(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        passes: u32,
        params: &DiscParams,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let b = self.checked(params, passes)?;
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("disc vertices"),
            timestamp_writes: timestamps,
        });
        self.record(ctx, &mut pass, b, passes, params);
        let buffer = &self.params[6];
        let p = DiscPassUniforms {
            walk: DiscUniforms::new(params, false, b.elements as u32),
            node_offset: b.node_offset,
            pad: [0; 3],
        };
        ctx.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&p));
        let group = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("disc scatter"),
            layout: &self.scatter_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 3, resource: b.ao[passes as usize % 2].as_entire_binding() },
                wgpu::BindGroupEntry { binding: 4, resource: buffer.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 5, resource: b.order.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 6, resource: b.vertex_ao.as_entire_binding() },
            ],
        });
        pass.set_pipeline(&self.scatter_pipeline);
        pass.set_bind_group(0, &group, &[]);
        bind_compute(ctx, &mut pass, 1);
        pass.dispatch_workgroups((b.elements as u32).div_ceil(64), 1, 1);
        Ok(())
    }

    /// The AO per input element (mesh vertex) of the last
    /// [`Self::encode_vertex_ao`], once a tree is uploaded.
    pub fn vertex_ao(&self) -> Option<&wgpu::Buffer> {
        self.buffers.as_ref().map(|b| &b.vertex_ao)
    }

    fn checked(&self, params: &DiscParams, passes: u32) -> Result<&DiscBuffers, GpuError> {
        params.validate().map_err(|e| GpuError::Scene(e.to_string()))?;
        if passes == 0 || passes > lucent_ao::MAX_PASSES {
            return Err(GpuError::Scene(format!("disc AO passes = {passes}; use 1, 2 or 3")));
        }
        self.uploaded("the disc passes")
    }

    /// The uploaded tree's buffers, or an error naming `what` was asked too early.
    fn uploaded(&self, what: &str) -> Result<&DiscBuffers, GpuError> {
        self.buffers
            .as_ref()
            .ok_or_else(|| GpuError::Scene(format!("{what} before upload: upload a tree first (DiscAo::upload)")))
    }

    /// Records `count` element passes into `pass`: pass k writes the buffer
    /// the evaluation after it reads.
    fn record(
        &self,
        ctx: &GpuContext,
        pass: &mut wgpu::ComputePass<'_>,
        b: &DiscBuffers,
        count: u32,
        params: &DiscParams,
    ) {
        for k in 1..=count {
            let out = &b.ao[k as usize % 2];
            for (stage, n) in [(0usize, b.elements as u32), (1, b.node_count())] {
                let buffer = &self.params[2 * (k as usize - 1) + stage];
                let p = DiscPassUniforms {
                    walk: DiscUniforms::new(params, k > 1, n),
                    node_offset: b.node_offset,
                    pad: [0; 3],
                };
                ctx.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&p));
                let group = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("disc pass"),
                    layout: &self.layout,
                    entries: &[
                        wgpu::BindGroupEntry { binding: 0, resource: b.nodes.as_entire_binding() },
                        wgpu::BindGroupEntry { binding: 1, resource: b.weights(k) },
                        wgpu::BindGroupEntry { binding: 2, resource: b.leaves.as_entire_binding() },
                        wgpu::BindGroupEntry { binding: 3, resource: out.as_entire_binding() },
                        wgpu::BindGroupEntry { binding: 4, resource: buffer.as_entire_binding() },
                    ],
                });
                pass.set_pipeline(if stage == 0 { &self.elements_pipeline } else { &self.nodes_pipeline });
                pass.set_bind_group(0, &group, &[]);
                bind_compute(ctx, pass, 1);
                pass.dispatch_workgroups(n.div_ceil(64), 1, 1);
            }
        }
    }

    /// Records the per-pixel gather of `passes` evaluations into
    /// `images.ao` (its parameters are `screen`'s [`AoScreen::disc`]).
    pub fn encode_pixels(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        screen: &ScreenAo,
        passes: u32,
        images: &AoImages,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let b = self.uploaded("DiscAo::encode_pixels")?;
        let group = ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("disc pixels"),
            layout: &screen.disc_layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: b.nodes.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: b.weights(passes) },
            ],
        });
        let screen_group = screen.screen_group(ctx, images, &images.raw);
        draw(ctx, encoder, &screen.disc_pixel, [&group, &screen_group], &view(&images.ao), timestamps);
        Ok(())
    }

    /// Reads back [`Self::vertex_ao`].
    pub fn read_vertex_ao(&self, ctx: &GpuContext) -> Result<Vec<f32>, GpuError> {
        let b = self.uploaded("DiscAo::read_vertex_ao")?;
        read_buffer(ctx, &b.vertex_ao)
    }

    /// Reads back what the element passes of a `passes`-evaluation frame
    /// left for the final gather: each element's AO from the last element
    /// pass (leaf order) and each node's weight, to compare with lucent-ao's
    /// CPU twin. Nothing to read for one pass.
    pub fn read_last_pass(&self, ctx: &GpuContext, passes: u32) -> Result<(Vec<f32>, Vec<f32>), GpuError> {
        let b = self.uploaded("DiscAo::read_last_pass")?;
        let all = read_buffer(ctx, &b.ao[(passes.max(1) as usize - 1) % 2])?;
        let start = b.node_offset as usize;
        Ok((all[..b.elements].to_vec(), all[start..start + b.node_count() as usize].to_vec()))
    }
}

fn read_buffer(ctx: &GpuContext, buffer: &wgpu::Buffer) -> Result<Vec<f32>, GpuError> {
    lucent_gpu::read_buffer(ctx, buffer).map(|bytes| bytemuck::pod_collect_to_vec(&bytes))
}

/// Reads an [`AO_FORMAT`] image's AO channel, row by row.
pub fn read_ao(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<Vec<f32>, GpuError> {
    let bytes = lucent_gpu::read_texture(ctx, texture)?;
    Ok(bytes.chunks_exact(8).map(|t| half::f16::from_le_bytes([t[0], t[1]]).to_f32()).collect())
}
