//! The forward-lit pass: every object shaded by its lighting model.

use crate::shader::{FORWARD, compose};
use crate::texture::{MaterialTextures, TextureSlot};
use crate::{
    DEPTH_FORMAT, GpuContext, GpuError, GpuLods, GpuMesh, GpuTexture, RenderTarget, VERTEX_LAYOUT, bind,
    read_texture_rgba8,
};
use bytemuck::{Pod, Zeroable};
use lucent_light::{GpuLights, GpuMaterial, Model};
use lucent_math::ObjectToEye;
use lucent_scene::{Scene, SceneError};
use std::collections::HashMap;

/// WGSL `Object` of `forward.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct ObjectUniforms {
    /// Object -> eye.
    pub model_view: [[f32; 4]; 4],
    /// Normal matrix; WGSL pads each `mat3x3` column to 16 bytes.
    pub normal: [[f32; 4]; 3],
    /// The object's material.
    pub material: GpuMaterial,
}

impl ObjectUniforms {
    fn new(chain: &ObjectToEye, material: GpuMaterial) -> Self {
        let n = chain.normal;
        Self {
            model_view: chain.model_view.to_cols_array_2d(),
            normal: [n.x_axis.extend(0.0).to_array(), n.y_axis.extend(0.0).to_array(), n.z_axis.extend(0.0).to_array()],
            material,
        }
    }
}

/// What an object keeps across views: its textures and their bind group.
struct ObjectSlot {
    textures: MaterialTextures,
    texture_group: wgpu::BindGroup,
}

/// One object to draw in a prepared view.
struct Draw {
    pipeline: PipelineKey,
    mesh: usize,
    /// The level of detail drawn ([`GpuLods::within`]; 0 is full detail).
    level: usize,
    object: usize,
}

/// The uniforms and draw list of one view (a camera's pass): each view has
/// its own, so several views can be recorded into one submission.
struct ViewSlot {
    camera: wgpu::Buffer,
    lights: wgpu::Buffer,
    frame_group: wgpu::BindGroup,
    /// Every object's [`ObjectUniforms`], `stride` bytes apart (bound with
    /// a dynamic offset).
    objects: wgpu::Buffer,
    object_group: wgpu::BindGroup,
    capacity: usize,
    draws: Vec<Draw>,
    /// Bumped by each prepare, so a handle of an earlier one is refused.
    generation: u64,
}

/// A view that [`ForwardRenderer::prepare_view`] made ready: the scene's
/// objects as its camera saw them when it was prepared. It is a handle,
/// not the data: it belongs to one renderer, and preparing the same view
/// index again makes it stale; [`ForwardRenderer::encode`] refuses both.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreparedView {
    renderer: u64,
    index: usize,
    generation: u64,
}

impl PreparedView {
    /// The view index it was prepared under.
    pub fn index(&self) -> usize {
        self.index
    }
}

/// Draws a [`Scene`] with one pipeline per lighting model it uses.
///
/// Work is split by how often it changes: meshes are uploaded the first
/// time a scene shows them and never again, pipelines are built only for
/// the models (and target formats) the scene is drawn with, and each frame
/// writes nothing but the small camera, light and object uniforms.
///
/// One renderer draws any number of views in one submission (six cube
/// faces and the screen): each view index has its own uniforms and draw
/// list, so preparing view 1 does not change what view 0 draws. Meshes are
/// shared by all views, so every scene a renderer draws must agree on the
/// meshes it shares (the room and the room with a mirror added do).
pub struct ForwardRenderer {
    /// Tells this renderer's [`PreparedView`]s from another's.
    id: u64,
    format: wgpu::TextureFormat,
    object_layout: wgpu::BindGroupLayout,
    texture_layout: wgpu::BindGroupLayout,
    /// What a new object starts with (the scene's environment included).
    default_textures: MaterialTextures,
    pipeline_layout: wgpu::PipelineLayout,
    frame_layout: wgpu::BindGroupLayout,
    /// Keyed by model, by whether the camera is mirrored (which reverses
    /// the winding of every triangle on screen), for the `Shadowed` model
    /// by the shadow configuration its pipeline is specialised to
    /// (`lucent_light::shadow::shadow_pipeline_constants`), and by target format.
    pipelines: HashMap<PipelineKey, wgpu::RenderPipeline>,
    /// The live-shader generation each pipeline was built at ([`crate::live`]).
    built_at: HashMap<PipelineKey, u64>,
    /// Samples a pixel of the views prepared from now on ([`Self::set_samples`]).
    samples: u32,
    views: Vec<ViewSlot>,
    /// Bytes between two objects' uniforms (the device's offset alignment).
    stride: u64,
    meshes: Vec<GpuLods>,
    /// What each uploaded mesh was ([`crate::mesh::fingerprint`]), to refuse
    /// a scene whose mesh at that index is another.
    mesh_keys: Vec<u64>,
    objects: Vec<ObjectSlot>,
    /// Clear colour (linear RGB).
    pub background: wgpu::Color,
    /// Whether [`Self::encode`] keeps the depth buffer for later passes
    /// (depth of field reads it); by default it is discarded.
    pub keep_depth: bool,
    /// The operation totals, bound after the three groups on a counting
    /// context (`GpuContext::count_operations`).
    counter: Option<crate::hook::CounterGroup>,
}

/// A forward pipeline's key: model, mirrored, shadow constants, target
/// format and samples a pixel.
type PipelineKey = (Model, bool, [u32; 4], wgpu::TextureFormat, u32);

/// Renderer ids, so a handle of one renderer is refused by another.
static NEXT_RENDERER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

fn uniform_buffer(ctx: &GpuContext, label: &str, size: usize) -> wgpu::Buffer {
    ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

impl ForwardRenderer {
    /// A renderer drawing into targets of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Self {
        let vf = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let frame_layout = bind::layout(&ctx.device, "forward frame", vf, &[bind::UNIFORM, bind::UNIFORM]);
        // One buffer for every object, each drawn at its own offset.
        let object = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: true,
            min_binding_size: None,
        };
        let object_layout = bind::layout(&ctx.device, "forward object", vf, &[object]);
        let texture_layout = bind::layout(
            &ctx.device,
            "forward texture",
            wgpu::ShaderStages::FRAGMENT,
            &MaterialTextures::BINDING_TYPES,
        );
        let pipeline_layout = ctx.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("forward"),
            bind_group_layouts: &crate::hook::counted_layouts(
                ctx,
                &[Some(&frame_layout), Some(&object_layout), Some(&texture_layout)],
            ),
            immediate_size: 0,
        });
        let align = u64::from(ctx.device.limits().min_uniform_buffer_offset_alignment);
        let stride = (std::mem::size_of::<ObjectUniforms>() as u64).div_ceil(align) * align;
        Self {
            id: NEXT_RENDERER.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            counter: crate::hook::group(ctx),
            format,
            frame_layout,
            views: Vec::new(),
            stride,

            object_layout,
            default_textures: MaterialTextures::defaults(ctx),
            texture_layout,
            pipeline_layout,
            pipelines: HashMap::new(),
            built_at: HashMap::new(),
            samples: 1,
            meshes: Vec::new(),
            mesh_keys: Vec::new(),
            objects: Vec::new(),
            background: wgpu::Color { r: 0.02, g: 0.02, b: 0.03, a: 1.0 },
            keep_depth: false,
        }
    }

    /// The models whose pipelines exist, in a stable order.
    pub fn built_models(&self) -> Vec<Model> {
        let mut models: Vec<Model> = Vec::new();
        for (m, ..) in self.pipelines.keys() {
            if !models.contains(m) {
                models.push(*m);
            }
        }
        models.sort_by_key(|m| (Model::ALL.iter().position(|b| b == m).unwrap_or(Model::ALL.len()), m.name()));
        models
    }

    /// How many meshes have been uploaded.
    pub fn uploaded_meshes(&self) -> usize {
        self.meshes.len()
    }

    /// The key of `model`'s pipeline: only `Shadowed` is specialised to
    /// the shadow configuration `shadow`.
    fn key(&self, model: Model, mirrored: bool, shadow: [u32; 4], format: wgpu::TextureFormat) -> PipelineKey {
        (model, mirrored, if model == Model::SHADOWED { shadow } else { [u32::MAX; 4] }, format, self.samples)
    }

    /// Views prepared from now on draw into attachments of `samples`
    /// samples a pixel (1, the default: no multisampling), which a resolve
    /// then averages into the image (`resolve_pass`). The count must be
    /// one of `GpuContext::sample_counts` for the target's format. Each
    /// pixel is still shaded once; only coverage and depth are sampled
    /// `samples` times, so multisampling smooths silhouettes and nothing
    /// inside them.
    pub fn set_samples(&mut self, samples: u32) {
        self.samples = samples.max(1);
    }

    /// Samples a pixel of the views prepared from now on.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    fn pipeline(&mut self, ctx: &GpuContext, key: PipelineKey) -> Result<(), GpuError> {
        let (model, mirrored, shadow, format, samples) = key;
        let what = format!("the forward pipeline for the {model:?} model");
        // A live context's edited model files: the pipelines that hold them are built again.
        if let (Some(live), Some(built)) = (ctx.live(), self.built_at.get(&key))
            && live.changed_since(&what, *built)
        {
            self.pipelines.remove(&key);
        }
        if self.pipelines.contains_key(&key) {
            return Ok(());
        }
        let generation = ctx.live().map_or(0, |l| l.generation());
        let source = compose(model, FORWARD);
        let constants: Vec<(&str, f64)> = if model == Model::SHADOWED {
            lucent_light::shadow::SHADOW_OVERRIDES.into_iter().zip(shadow.map(f64::from)).collect()
        } else {
            Vec::new()
        };
        let options = wgpu::PipelineCompilationOptions { constants: &constants, ..Default::default() };
        let module = crate::hook::module(ctx, &what, &source, 3)?;
        let pipeline = ctx.checked(&what, |device| {
            ctx.tally(crate::Made::RenderPipeline, device).create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(&what),
                layout: Some(&self.pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: options.clone(),
                    buffers: &[Some(VERTEX_LAYOUT)],
                },
                primitive: wgpu::PrimitiveState {
                    front_face: if mirrored { wgpu::FrontFace::Cw } else { wgpu::FrontFace::Ccw },
                    cull_mode: Some(wgpu::Face::Back),
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: options,
                    targets: &[Some(format.into())],
                }),
                multiview_mask: None,
                cache: None,
            })
        })?;
        self.pipelines.insert(key, pipeline);
        self.built_at.insert(key, generation);
        Ok(())
    }

    fn texture_group(&self, ctx: &GpuContext, textures: &MaterialTextures) -> wgpu::BindGroup {
        bind::group(&ctx.device, "forward textures", &self.texture_layout, &textures.resources())
    }

    /// Gives object `index` of the scene `texture` in `slot` (an albedo, a
    /// lookup table, a normal map), which the models that read it sample.
    /// Call after [`Self::prepare`] has seen the object; the binding stays
    /// until replaced, so a texture is uploaded and bound once, and binding
    /// the texture already bound there makes nothing new (a caller may bind
    /// what a frame graph hands it every frame).
    pub fn set_texture(
        &mut self,
        ctx: &GpuContext,
        index: usize,
        slot: TextureSlot,
        texture: &GpuTexture,
    ) -> Result<(), GpuError> {
        let bound = &self
            .objects
            .get(index)
            .ok_or(GpuError::NoSuch {
                call: "set_texture",
                what: "object",
                index,
                fix: "call prepare with the scene first",
            })?
            .textures;
        if bound.get(slot) == texture {
            return Ok(());
        }
        let mut textures = bound.clone();
        textures.set(slot, texture);
        let group = self.texture_group(ctx, &textures);
        let object = &mut self.objects[index];
        object.textures = textures;
        object.texture_group = group;
        Ok(())
    }

    /// The environment cube map every object sees, now and when added.
    pub fn set_environment(&mut self, ctx: &GpuContext, cube: &GpuTexture) -> Result<(), GpuError> {
        self.set_texture_for_all(ctx, TextureSlot::Environment, cube)
    }

    /// The shadow light's depth map every object sees, now and when added
    /// ([`GpuTexture::shadow_map`], drawn by lucent-multipass's `ShadowPass`).
    pub fn set_shadow_map(&mut self, ctx: &GpuContext, map: &GpuTexture) -> Result<(), GpuError> {
        self.set_texture_for_all(ctx, TextureSlot::ShadowMap, map)
    }

    /// The shadow map's VSM moments every object sees, now and when added.
    pub fn set_shadow_moments(&mut self, ctx: &GpuContext, moments: &GpuTexture) -> Result<(), GpuError> {
        self.set_texture_for_all(ctx, TextureSlot::ShadowMoments, moments)
    }

    /// `texture` in `slot` for every object, now and when added (a demo's
    /// one albedo, slide or lookup table; the environment; the shadow map).
    pub fn set_texture_for_all(
        &mut self,
        ctx: &GpuContext,
        slot: TextureSlot,
        texture: &GpuTexture,
    ) -> Result<(), GpuError> {
        self.default_textures.set(slot, texture);
        for i in 0..self.objects.len() {
            self.set_texture(ctx, i, slot, texture)?;
        }
        Ok(())
    }

    /// The uploaded mesh of the scene's mesh `index`, for other passes that
    /// draw the same scene (the shadow pass); `None` before [`Self::prepare`]
    /// has seen it.
    pub fn mesh(&self, index: usize) -> Option<&GpuMesh> {
        self.meshes.get(index).map(GpuLods::full)
    }

    /// The uploaded levels of the scene's mesh `index`, for other passes
    /// that draw it at the detail their target can show (the shadow pass).
    pub fn mesh_levels(&self, index: usize) -> Option<&GpuLods> {
        self.meshes.get(index)
    }

    /// The level of detail each object of view `view` draws (0: full), in
    /// the scene's object order: what a test or a report reads.
    pub fn drawn_levels(&self, view: &PreparedView) -> Result<Vec<usize>, GpuError> {
        let slot = self.view(view)?;
        let mut levels = vec![0; slot.draws.iter().map(|d| d.object + 1).max().unwrap_or(0)];
        for d in &slot.draws {
            levels[d.object] = d.level;
        }
        Ok(levels)
    }

    /// Uploads `mesh` again as the scene's mesh `index`, for a scene that
    /// replaced one of its meshes (re-tessellated for a new screen size):
    /// [`Self::prepare`] uploads only meshes it has not seen, by index.
    pub fn replace_mesh(&mut self, ctx: &GpuContext, index: usize, mesh: &lucent_scene::Mesh) -> Result<(), GpuError> {
        let slot = self.meshes.get_mut(index).ok_or(GpuError::NoSuch {
            call: "replace_mesh",
            what: "uploaded mesh",
            index,
            fix: "call prepare with the scene first",
        })?;
        *slot = GpuLods::upload(ctx, mesh)?;
        self.mesh_keys[index] = crate::mesh::fingerprint(mesh);
        Ok(())
    }

    /// [`Self::prepare_view`] as view 0 for targets of the renderer's
    /// format: what a renderer that draws one view a frame calls.
    pub fn prepare(&mut self, ctx: &GpuContext, scene: &Scene) -> Result<PreparedView, GpuError> {
        self.prepare_view(ctx, scene, 0, self.format)
    }

    /// [`Self::prepare`] for a target `height` pixels tall, each mesh at
    /// the detail it needs there ([`Self::prepare_view_at`]).
    pub fn prepare_at(&mut self, ctx: &GpuContext, scene: &Scene, height: u32) -> Result<PreparedView, GpuError> {
        self.prepare_view_at(ctx, scene, 0, self.format, Some(height))
    }

    /// Uploads what is new in `scene` and writes the uniforms of view
    /// `index` for targets of `format`: the camera, the lights and every
    /// object as the camera sees them now. The view keeps them, and the
    /// list of what to draw, until the same index is prepared again, so
    /// one renderer records many views in one submission. The uniforms
    /// reach the GPU at the next submission: preparing an index again
    /// before the submission that encodes it changes what that pass draws,
    /// so give each view of a submission its own index (a handle of the
    /// earlier prepare is refused by [`Self::encode`] as stale).
    pub fn prepare_view(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        index: usize,
        format: wgpu::TextureFormat,
    ) -> Result<PreparedView, GpuError> {
        self.prepare_view_at(ctx, scene, index, format, None)
    }

    /// [`Self::prepare_view`] for a target `height` pixels tall, when it is
    /// given: each object draws the coarsest level of detail of its mesh
    /// whose surface stays within half a pixel of the full mesh's there
    /// ([`lucent_scene::allowed_error`]); meshes under
    /// [`lucent_scene::LOD_MIN_TRIANGLES`] triangles have one level and are
    /// drawn as they are. `None` draws every mesh at full detail.
    pub fn prepare_view_at(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        index: usize,
        format: wgpu::TextureFormat,
        height: Option<u32>,
    ) -> Result<PreparedView, GpuError> {
        let lights = scene.eye_lights()?;
        let shadow = lucent_light::shadow::shadow_pipeline_constants(&lights);
        // Meshes are immutable once added to a scene, so only new ones move;
        // one the renderer has under the same index must be the same mesh,
        // or it would draw the other scene's.
        for (i, (mesh, key)) in scene.meshes.iter().zip(&self.mesh_keys).enumerate() {
            if crate::mesh::fingerprint(mesh) != *key {
                return Err(GpuError::ForeignMesh { index: i, name: mesh.name.clone() });
            }
        }
        let mut draws = Vec::with_capacity(scene.objects.len());
        for (i, object) in scene.objects.iter().enumerate() {
            object.material.validate().map_err(|source| GpuError::Material { object: i, source })?;
            scene.mesh(object.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) })?;
            draws.push(Draw {
                pipeline: self.key(object.model, scene.camera.mirrored, shadow, format),
                mesh: object.mesh.index(),
                level: 0,
                object: i,
            });
        }
        let projection = scene.camera.projection()?;
        for mesh in &scene.meshes[self.meshes.len().min(scene.meshes.len())..] {
            self.meshes.push(GpuLods::upload(ctx, mesh)?);
            self.mesh_keys.push(crate::mesh::fingerprint(mesh));
        }
        if let Some(height) = height {
            let tolerance = lucent_scene::ScreenTolerance::default().max_error_px;
            for draw in &mut draws {
                let transform = scene.objects[draw.object].transform;
                let to_clip = projection * ObjectToEye::new(transform, &scene.camera.frame).model_view;
                draw.level = self.meshes[draw.mesh].for_target(to_clip, height, tolerance).0;
            }
        }
        for draw in &draws {
            self.pipeline(ctx, draw.pipeline)?;
        }
        while self.objects.len() < scene.objects.len() {
            let textures = self.default_textures.clone();
            let texture_group = self.texture_group(ctx, &textures);
            self.objects.push(ObjectSlot { textures, texture_group });
        }
        while self.views.len() <= index {
            self.views.push(self.view_slot(ctx, 16));
        }
        if self.views[index].capacity < scene.objects.len() {
            let generation = self.views[index].generation;
            self.views[index] = self.view_slot(ctx, scene.objects.len().next_power_of_two());
            self.views[index].generation = generation;
        }
        let view = &mut self.views[index];
        ctx.queue.write_buffer(&view.camera, 0, bytemuck::bytes_of(&projection.to_cols_array_2d()));
        ctx.queue.write_buffer(&view.lights, 0, bytemuck::bytes_of(&GpuLights::from(&lights)));
        let mut bytes = vec![0u8; self.stride as usize * scene.objects.len()];
        for (object, chunk) in scene.objects.iter().zip(bytes.chunks_mut(self.stride as usize)) {
            let chain = ObjectToEye::new(object.transform, &scene.camera.frame);
            let uniforms = ObjectUniforms::new(&chain, GpuMaterial::from(&object.material));
            chunk[..std::mem::size_of::<ObjectUniforms>()].copy_from_slice(bytemuck::bytes_of(&uniforms));
        }
        if !bytes.is_empty() {
            ctx.queue.write_buffer(&view.objects, 0, &bytes);
        }
        view.draws = draws;
        view.generation += 1;
        Ok(PreparedView { renderer: self.id, index, generation: view.generation })
    }

    fn view_slot(&self, ctx: &GpuContext, capacity: usize) -> ViewSlot {
        let camera = uniform_buffer(ctx, "forward camera", std::mem::size_of::<[[f32; 4]; 4]>());
        let lights = uniform_buffer(ctx, "forward lights", std::mem::size_of::<GpuLights>());
        let frame_group = bind::group(
            &ctx.device,
            "forward frame",
            &self.frame_layout,
            &[camera.as_entire_binding(), lights.as_entire_binding()],
        );
        let objects = uniform_buffer(ctx, "forward objects", self.stride as usize * capacity);
        let object = wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer: &objects,
            offset: 0,
            size: wgpu::BufferSize::new(std::mem::size_of::<ObjectUniforms>() as u64),
        });
        let object_group = bind::group(&ctx.device, "forward object", &self.object_layout, &[object]);
        ViewSlot { camera, lights, frame_group, objects, object_group, capacity, draws: Vec::new(), generation: 0 }
    }

    /// Records `view` (from [`Self::prepare_view`] of this renderer, not
    /// since prepared again) into `encoder`, drawing into `color` (of the
    /// format it was prepared for) and `depth`. `timestamps` come from
    /// [`crate::PassTimer::pass`].
    pub fn encode(
        &self,
        view: &PreparedView,
        encoder: &mut wgpu::CommandEncoder,
        color: &wgpu::TextureView,
        depth: &wgpu::TextureView,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), GpuError> {
        let slot = self.view(view)?;
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("forward"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(self.background), store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: if self.keep_depth { wgpu::StoreOp::Store } else { wgpu::StoreOp::Discard },
                }),
                stencil_ops: None,
            }),
            timestamp_writes: timestamps,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &slot.frame_group, &[]);
        if let Some(counter) = &self.counter {
            counter.bind(&mut pass, 3);
        }
        for draw in &slot.draws {
            pass.set_pipeline(&self.pipelines[&draw.pipeline]);
            pass.set_bind_group(1, &slot.object_group, &[(draw.object as u64 * self.stride) as u32]);
            pass.set_bind_group(2, &self.objects[draw.object].texture_group, &[]);
            self.meshes[draw.mesh].within_level(draw.level).draw(&mut pass);
        }
        Ok(())
    }

    /// The slot of `view`, if it is this renderer's and current.
    fn view(&self, view: &PreparedView) -> Result<&ViewSlot, GpuError> {
        if view.renderer != self.id {
            return Err(GpuError::ForeignView { index: view.index });
        }
        let slot = &self.views[view.index];
        if slot.generation != view.generation {
            return Err(GpuError::StaleView { index: view.index });
        }
        Ok(slot)
    }

    /// Prepares, draws into `target` and submits one frame.
    pub fn render(&mut self, ctx: &GpuContext, scene: &Scene, target: &RenderTarget) -> Result<(), GpuError> {
        let view = self.prepare_view(ctx, scene, 0, target.format())?;
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        self.encode(&view, &mut encoder, &target.color_view, &target.depth_view, None)?;
        ctx.queue.submit([encoder.finish()]);
        Ok(())
    }

    /// [`Self::render`], then reads the colour target back.
    pub fn render_to_image(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        target: &RenderTarget,
    ) -> Result<image::RgbaImage, GpuError> {
        self.render(ctx, scene, target)?;
        read_texture_rgba8(ctx, &target.color)
    }
}
