//! The geometry pass (`gbuffer.wgsl`): what each pixel sees, its
//! view-space normal and albedo (positions come back from the depth
//! buffer, since GL cannot render to 32-bit float colour), with the
//! per-vertex AO interpolated where that method asks.

use super::common::{AoImages, GBufferViews};
use super::levels::{AoDetail, AoMesh};
use crate::MultipassError;
use glam::Mat3;
use lucent_gpu::low_level::{CounterGroup, Made, counted_layouts, counted_module, counter_group};
use lucent_gpu::{GpuContext, GpuError, VERTEX_LAYOUT, bind, wgpu};
use lucent_scene::{Mesh, Scene, SceneError};

/// The WGSL of the geometry pass.
pub const GBUFFER_WGSL: &str = include_str!("gbuffer.wgsl");

/// The geometry pass's colour targets: view-space normal, albedo (and
/// depth, from which positions are reconstructed).
pub const GBUFFER_FORMATS: [wgpu::TextureFormat; 2] =
    [wgpu::TextureFormat::Rgba16Float, wgpu::TextureFormat::Rgba8Unorm];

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
    /// Each scene mesh at its levels of detail.
    meshes: Vec<AoMesh>,
    /// The level each object is drawn at, chosen by the last `prepare`.
    drawn: Vec<usize>,
    /// The level each object's disc elements are made from.
    modelled: Vec<usize>,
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
    pub fn new(ctx: &GpuContext) -> Result<Self, MultipassError> {
        let what = "the AO geometry pass";
        // One buffer for every object, each drawn at its own offset.
        let object = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: true,
            min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<GObject>() as u64),
        };
        let layout = bind::layout(&ctx.device, what, wgpu::ShaderStages::VERTEX_FRAGMENT, &[object]);
        let module = counted_module(ctx, what, GBUFFER_WGSL, 1)?;
        let targets = GBUFFER_FORMATS.map(|f| Some(f.into()));
        let pipeline = object_pipeline(ctx, what, &module, &[&layout], ("fs_gbuffer", &targets), 1)?;
        let counter = counter_group(ctx);
        Ok(Self {
            pipeline,
            layout,
            meshes: Vec::new(),
            drawn: Vec::new(),
            modelled: Vec::new(),
            uniforms: None,
            ones: None,
            counter,
        })
    }

    /// Uploads the meshes `scene` has that this pass has not seen (by
    /// their fingerprints, so another scene's meshes are uploaded afresh)
    /// at their levels of detail, chooses each object's levels for a target
    /// `height` pixels tall as `detail` says, and writes every object's
    /// matrices for `scene.camera`.
    pub fn prepare(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        (height, detail): (u32, AoDetail),
    ) -> Result<(), MultipassError> {
        let projection = scene.camera.projection().map_err(GpuError::Camera)?;
        let view_from_world = scene.camera.view();
        for (i, mesh) in scene.meshes.iter().enumerate() {
            let key = lucent_gpu::fingerprint(mesh);
            if self.meshes.get(i).is_none_or(|m| m.key != key) {
                self.meshes.truncate(i);
                self.meshes.push(AoMesh::upload(ctx, mesh, key)?);
            }
        }
        self.drawn.clear();
        self.modelled.clear();
        for (i, object) in scene.objects.iter().enumerate() {
            scene.mesh(object.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) })?;
            // Uploaded above for every mesh the scene has.
            let mesh = &self.meshes[object.mesh.index()];
            let to_clip = projection * view_from_world * object.transform;
            self.drawn.push(mesh.choose(to_clip, height, detail.drawn_px));
            self.modelled.push(mesh.choose(to_clip, height, detail.elements_px));
        }
        let count = scene.objects.len().max(1);
        if self.uniforms.as_ref().is_none_or(|(_, _, n)| *n < count) {
            let buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("ao objects"),
                size: OBJECT_STRIDE * count as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let object = wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer: &buffer,
                offset: 0,
                size: wgpu::BufferSize::new(std::mem::size_of::<GObject>() as u64),
            });
            let group = bind::group(&ctx.device, "ao objects", &self.layout, &[object]);
            self.uniforms = Some((buffer, group, count));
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
    /// [`DiscAo::vertex_ao`](super::DiscAo::vertex_ao) holds it) in the normal's w, or 1.
    pub fn encode(
        &self,
        scene: &Scene,
        encoder: &mut wgpu::CommandEncoder,
        images: &AoImages,
        vertex_ao: Option<&wgpu::Buffer>,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        self.encode_views(scene, encoder, &images.gbuffer(), vertex_ao, timestamps);
    }

    /// [`Self::encode`] into the views `g`.
    pub fn encode_views(
        &self,
        scene: &Scene,
        encoder: &mut wgpu::CommandEncoder,
        g: &GBufferViews,
        vertex_ao: Option<&wgpu::Buffer>,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) {
        let (views, depth) = ([&g.normal, &g.albedo], &g.depth);
        let attachments = views.map(|v| {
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
                view: depth,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        if let Some(counter) = &self.counter {
            counter.bind(&mut pass, 1);
        }
        self.draw_objects(scene, &mut pass, vertex_ao);
    }

    /// The level of detail object `object` was drawn at by the last
    /// [`Self::prepare`] (0, the full mesh, for one it did not see).
    pub fn level(&self, object: usize) -> usize {
        self.drawn.get(object).copied().unwrap_or(0)
    }

    /// The level object `object`'s disc elements are made from, as the
    /// last [`Self::prepare`] chose it.
    pub fn element_level(&self, object: usize) -> usize {
        self.modelled.get(object).copied().unwrap_or(0)
    }

    /// Object `object`'s mesh of `scene` at the level of its disc elements
    /// ([`Self::element_level`]): the elements are its vertices, and where
    /// the AO is interpolated from the vertices it is also the level drawn.
    pub fn element_mesh<'a>(&'a self, scene: &'a Scene, object: usize) -> Result<&'a Mesh, MultipassError> {
        let handle = scene.objects.get(object).map(|o| o.mesh).ok_or(GpuError::Misuse {
            call: "AoGeometry::element_mesh",
            rule: format!("ask for an object the scene has (object {object} of {})", scene.objects.len()),
        })?;
        let full = scene.mesh(handle).map_err(|e| SceneError::Object { object, source: Box::new(e) })?;
        Ok(self.meshes.get(handle.index()).map_or(full, |m| m.mesh(full, self.element_level(object))))
    }

    /// The layout of the objects' group (group 0 of `vs_gbuffer`).
    pub(super) fn object_layout(&self) -> &wgpu::BindGroupLayout {
        &self.layout
    }

    /// Draws every object of `scene` as prepared into `pass`, whose
    /// pipeline (and groups after the objects') are set: the geometry
    /// pass's draw, and the multisampled present pass's.
    pub(super) fn draw_objects(
        &self,
        scene: &Scene,
        pass: &mut wgpu::RenderPass<'_>,
        vertex_ao: Option<&wgpu::Buffer>,
    ) {
        let (Some((_, bind, _)), Some((ones, _))) = (&self.uniforms, &self.ones) else { return };
        let mut first_vertex = 0u64;
        for (i, object) in scene.objects.iter().enumerate() {
            // `prepare` checked every handle; a scene changed since draws what it can.
            let (Some(levels), Ok(source)) = (self.meshes.get(object.mesh.index()), scene.mesh(object.mesh)) else {
                continue;
            };
            let k = self.level(i);
            let (mesh, vertices) = (levels.gpu(k), levels.mesh(source, k).vertices.len() as u64);
            pass.set_bind_group(0, bind, &[(i as u64 * OBJECT_STRIDE) as u32]);
            match vertex_ao {
                Some(ao) => pass.set_vertex_buffer(1, ao.slice(first_vertex * 4..(first_vertex + vertices) * 4)),
                None => pass.set_vertex_buffer(1, ones.slice(..vertices * 4)),
            }
            mesh.draw(pass);
            first_vertex += vertices;
        }
    }
}

/// A pipeline drawing the scene's objects with `vs_gbuffer` of `module`
/// (group 0 the objects, then `layouts[1..]`) into `targets` by the
/// fragment entry point `fragment`, at `samples` samples a pixel, depth
/// tested and written, no culling (thin occluders are seen from both
/// sides; the fragment shaders turn each normal to the camera).
pub(super) fn object_pipeline(
    ctx: &GpuContext,
    what: &str,
    module: &wgpu::ShaderModule,
    layouts: &[&wgpu::BindGroupLayout],
    (fragment, targets): (&str, &[Option<wgpu::ColorTargetState>]),
    samples: u32,
) -> Result<wgpu::RenderPipeline, MultipassError> {
    ctx.checked(what, |device| {
        let layouts: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().map(|l| Some(*l)).collect();
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(what),
            bind_group_layouts: &counted_layouts(ctx, &layouts),
            immediate_size: 0,
        });
        ctx.tally(Made::RenderPipeline, device).create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(what),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_gbuffer"),
                compilation_options: Default::default(),
                buffers: &[Some(VERTEX_LAYOUT), Some(VERTEX_AO_LAYOUT)],
            },
            primitive: wgpu::PrimitiveState { cull_mode: None, ..Default::default() },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: lucent_gpu::DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(fragment),
                compilation_options: Default::default(),
                targets,
            }),
            multiview_mask: None,
            cache: None,
        })
    })
    .map_err(MultipassError::from)
}
