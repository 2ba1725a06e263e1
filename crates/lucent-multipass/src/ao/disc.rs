//! Bunnell's method on the GPU: every vertex a disc element, the elements
//! in lucent-ao's tree uploaded whenever the geometry moves, the element
//! passes that weight each occluder by its own AO (lucent-ao's
//! `disc_passes.wgsl`, compute).

use super::common::{AoImages, GBufferViews, read_buffer, view};
use super::screen::{ScreenAo, draw};
use crate::MultipassError;
use lucent_ao::{DISC_PASSES_WGSL, DISC_WGSL, DiscNode, DiscParams, DiscTree, Element};
use lucent_gpu::low_level::{Made, bind_compute, counted_layouts, counted_module};
use lucent_gpu::{GpuContext, GpuError, bind, wgpu};
use lucent_scene::{Scene, SceneError};

/// The whole module of the element passes.
pub fn ao_element_wgsl() -> String {
    [DISC_WGSL, DISC_PASSES_WGSL].join("\n")
}

/// The disc elements of every object of `scene`, in object order, each
/// mesh's vertices placed by its object's transform.
pub fn scene_elements(scene: &Scene) -> Result<Vec<Element>, MultipassError> {
    let mut out = Vec::new();
    for (i, object) in scene.objects.iter().enumerate() {
        let mesh = scene.mesh(object.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) })?;
        let positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.position).collect();
        let normals: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.normal).collect();
        let elements = lucent_ao::elements_from_triangles(&positions, &normals, &mesh.indices, object.transform)
            .map_err(|source| MultipassError::AoMesh { object: i, mesh: mesh.name.clone(), source })?;
        out.extend(elements);
    }
    Ok(out)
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

/// WGSL `DiscPass`: one element or node dispatch.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DiscPassUniforms {
    walk: DiscUniforms,
    node_offset: u32,
    pad: [u32; 3],
}

/// How the tree's buffers are laid out for one element count: what a
/// frame graph declares them with, and what [`DiscAo::upload`] makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DiscLayout {
    /// The elements (the tree's leaves): one per mesh vertex.
    pub elements: usize,
    /// Where the node weights start in each AO buffer, in floats: the leaf
    /// count rounded up so that the node part can be bound on its own.
    pub node_offset: u32,
}

impl DiscLayout {
    /// The layout for `elements` elements on `ctx`'s device, or an error
    /// naming the count where the tree needs more than one storage binding.
    pub fn new(ctx: &GpuContext, elements: usize) -> Result<Self, MultipassError> {
        if elements == 0 {
            return Err(lucent_ao::AoError::Empty.into());
        }
        let layout = Self { elements, node_offset: 0 };
        let (node_bytes, limit) = (layout.nodes_bytes(), ctx.device.limits().max_storage_buffer_binding_size);
        if node_bytes > limit {
            return Err(MultipassError::TreeTooLarge { elements, bytes: node_bytes, limit });
        }
        let align = ctx.device.limits().min_storage_buffer_offset_alignment as usize / 4;
        Ok(Self { node_offset: (elements.div_ceil(align) * align) as u32, ..layout })
    }

    /// The tree's nodes: every subtree of a binary tree of the elements.
    pub fn node_count(&self) -> u32 {
        (2 * self.elements - 1) as u32
    }

    /// Bytes of the nodes buffer.
    pub fn nodes_bytes(&self) -> u64 {
        (u64::from(self.node_count()) * std::mem::size_of::<DiscNode>() as u64).max(4)
    }

    /// Bytes of the leaves buffer.
    pub fn leaves_bytes(&self) -> u64 {
        (self.elements * std::mem::size_of::<DiscNode>()).max(4) as u64
    }

    /// Bytes of each element pass's output: leaves, then node weights.
    pub fn ao_bytes(&self) -> u64 {
        ((self.node_offset as usize + self.node_count() as usize) * 4) as u64
    }

    /// Bytes of the order buffer and of the vertices' AO: one `u32` or
    /// `f32` per element.
    pub fn per_element_bytes(&self) -> u64 {
        (self.elements * 4).max(4) as u64
    }
}

/// The tree's buffers as the passes bind them: [`DiscAo::upload`]'s own,
/// or a frame graph's (which holds only those its running passes use).
/// Handles, cheap to clone.
#[derive(Clone)]
pub struct DiscBuffers {
    /// Their layout.
    pub layout: DiscLayout,
    /// The tree's nodes ([`DiscTree::nodes`]).
    pub nodes: wgpu::Buffer,
    /// The leaves ([`DiscTree::elements`]).
    pub leaves: Option<wgpu::Buffer>,
    /// `DiscTree::order`: leaf -> input element.
    pub order: Option<wgpu::Buffer>,
    /// Each element pass's output, leaves then nodes; passes alternate
    /// (pass k writes `ao[k % 2]`).
    pub ao: [Option<wgpu::Buffer>; 2],
    /// The last element pass's AO in input order (one per mesh vertex).
    pub vertex_ao: Option<wgpu::Buffer>,
}

fn need<'a>(buffer: &'a Option<wgpu::Buffer>, what: &str) -> Result<&'a wgpu::Buffer, MultipassError> {
    buffer
        .as_ref()
        .ok_or_else(|| GpuError::Misuse { call: "the disc passes", rule: format!("give them the {what} buffer") })
        .map_err(MultipassError::from)
}

impl DiscBuffers {
    /// The node weights the evaluation after `passes` evaluations reads:
    /// after none the walk is unweighted and reads none, so the nodes
    /// stand in for the binding (no AO buffer need exist yet).
    fn weights(&self, passes: u32) -> Result<wgpu::BindingResource<'_>, MultipassError> {
        let size = wgpu::BufferSize::new(u64::from(self.layout.node_count()) * 4);
        Ok(wgpu::BindingResource::Buffer(match passes {
            0 | 1 => wgpu::BufferBinding { buffer: &self.nodes, offset: 0, size },
            _ => wgpu::BufferBinding {
                buffer: need(&self.ao[(passes as usize - 1) % 2], "element AO")?,
                offset: u64::from(self.layout.node_offset) * 4,
                size,
            },
        }))
    }
}

/// [`DiscBuffers`] of [`DiscAo`]'s own.
struct OwnedBuffers {
    layout: DiscLayout,
    nodes: wgpu::Buffer,
    leaves: wgpu::Buffer,
    ao: [wgpu::Buffer; 2],
    order: wgpu::Buffer,
    vertex_ao: wgpu::Buffer,
}

impl OwnedBuffers {
    fn borrow(&self) -> DiscBuffers {
        DiscBuffers {
            layout: self.layout,
            nodes: self.nodes.clone(),
            leaves: Some(self.leaves.clone()),
            order: Some(self.order.clone()),
            ao: [Some(self.ao[0].clone()), Some(self.ao[1].clone())],
            vertex_ao: Some(self.vertex_ao.clone()),
        }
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
    buffers: Option<OwnedBuffers>,
}

impl DiscAo {
    /// The element passes' pipelines.
    pub fn new(ctx: &GpuContext) -> Result<Self, MultipassError> {
        let compute = wgpu::ShaderStages::COMPUTE;
        let (read, write) = (bind::storage(true), bind::storage(false));
        let layout = bind::layout(&ctx.device, "disc passes", compute, &[read, read, read, write, bind::UNIFORM]);
        // The scatter is in the element passes' module: their AO and
        // parameters at bindings 3 and 4, then its own at 5 and 6.
        let scatter_layout =
            bind::layout_from(&ctx.device, "disc scatter", compute, 3, &[write, bind::UNIFORM, read, write]);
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

    /// Uploads `tree` (its size may differ from the last one's) into
    /// buffers of this pass's own, which the methods without `_into` use.
    pub fn upload(&mut self, ctx: &GpuContext, tree: &DiscTree) -> Result<(), MultipassError> {
        let layout = DiscLayout::new(ctx, tree.elements.len())?;
        if self.buffers.as_ref().is_none_or(|b| b.layout != layout) {
            let make = |label, size: u64, usage| {
                ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size,
                    usage: wgpu::BufferUsages::STORAGE | usage,
                    mapped_at_creation: false,
                })
            };
            let (dst, src) = (wgpu::BufferUsages::COPY_DST, wgpu::BufferUsages::COPY_SRC);
            self.buffers = Some(OwnedBuffers {
                layout,
                nodes: make("disc nodes", layout.nodes_bytes(), dst),
                leaves: make("disc leaves", layout.leaves_bytes(), dst),
                ao: [make("disc ao a", layout.ao_bytes(), src), make("disc ao b", layout.ao_bytes(), src)],
                order: make("disc order", layout.per_element_bytes(), dst),
                vertex_ao: make("disc vertex ao", layout.per_element_bytes(), wgpu::BufferUsages::VERTEX | src),
            });
        }
        self.write_tree(ctx, tree, &self.buffers.as_ref().expect("made above").borrow())
    }

    /// Writes `tree` into `b` (its nodes, leaves and order), which must be
    /// laid out for its element count.
    pub fn write_tree(&self, ctx: &GpuContext, tree: &DiscTree, b: &DiscBuffers) -> Result<(), MultipassError> {
        if tree.elements.len() != b.layout.elements || tree.nodes.len() != b.layout.node_count() as usize {
            return Err(MultipassError::from(GpuError::Misuse {
                call: "DiscAo::write_tree",
                rule: format!(
                    "write a tree into buffers laid out for its count (a tree of {} elements and {} nodes, buffers \
                     for {} elements)",
                    tree.elements.len(),
                    tree.nodes.len(),
                    b.layout.elements
                ),
            }));
        }
        ctx.queue.write_buffer(&b.nodes, 0, bytemuck::cast_slice(&tree.nodes));
        ctx.queue.write_buffer(need(&b.leaves, "leaves")?, 0, bytemuck::cast_slice(&tree.elements));
        ctx.queue.write_buffer(need(&b.order, "order")?, 0, bytemuck::cast_slice(&tree.order));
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
    ) -> Result<(), MultipassError> {
        let b = self.uploaded("the disc passes")?.borrow();
        self.encode_elements_into(ctx, encoder, &b, (passes, false), params, timestamps)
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
    ) -> Result<(), MultipassError> {
        let b = self.uploaded("the disc passes")?.borrow();
        self.encode_elements_into(ctx, encoder, &b, (passes, true), params, timestamps)
    }

    /// [`Self::encode_passes`] (`per_vertex` false) or
    /// [`Self::encode_vertex_ao`] (true) on the buffers `b`.
    pub fn encode_elements_into(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        b: &DiscBuffers,
        (passes, per_vertex): (u32, bool),
        params: &DiscParams,
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        Self::check(params, passes)?;
        let label = if per_vertex { "disc vertices" } else { "disc passes" };
        let mut pass = encoder
            .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some(label), timestamp_writes: timestamps });
        if !per_vertex {
            return self.record(ctx, &mut pass, b, passes - 1, params);
        }
        self.record(ctx, &mut pass, b, passes, params)?;
        let buffer = &self.params[6];
        let layout = b.layout;
        let p = DiscPassUniforms {
            walk: DiscUniforms::new(params, false, layout.elements as u32),
            node_offset: layout.node_offset,
            pad: [0; 3],
        };
        ctx.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&p));
        let group = bind::group_from(
            &ctx.device,
            "disc scatter",
            &self.scatter_layout,
            3,
            &[
                need(&b.ao[passes as usize % 2], "element AO")?.as_entire_binding(),
                buffer.as_entire_binding(),
                need(&b.order, "order")?.as_entire_binding(),
                need(&b.vertex_ao, "vertex AO")?.as_entire_binding(),
            ],
        );
        pass.set_pipeline(&self.scatter_pipeline);
        pass.set_bind_group(0, &group, &[]);
        bind_compute(ctx, &mut pass, 1);
        pass.dispatch_workgroups((layout.elements as u32).div_ceil(64), 1, 1);
        Ok(())
    }

    /// The AO per input element (mesh vertex) of the last
    /// [`Self::encode_vertex_ao`], once a tree is uploaded.
    pub fn vertex_ao(&self) -> Option<&wgpu::Buffer> {
        self.buffers.as_ref().map(|b| &b.vertex_ao)
    }

    fn check(params: &DiscParams, passes: u32) -> Result<(), MultipassError> {
        params.validate()?;
        if passes == 0 || passes > lucent_ao::MAX_PASSES {
            return Err(MultipassError::DiscPasses { passes, max: lucent_ao::MAX_PASSES });
        }
        Ok(())
    }

    /// The uploaded tree's buffers, or an error naming `what` was asked too early.
    fn uploaded(&self, what: &str) -> Result<&OwnedBuffers, MultipassError> {
        self.buffers
            .as_ref()
            .ok_or_else(|| GpuError::Misuse {
                call: "DiscAo",
                rule: format!("upload a tree (DiscAo::upload) before {what}"),
            })
            .map_err(MultipassError::from)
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
    ) -> Result<(), MultipassError> {
        let layout = b.layout;
        let leaves = need(&b.leaves, "leaves")?;
        for k in 1..=count {
            let out = need(&b.ao[k as usize % 2], "element AO")?;
            for (stage, n) in [(0usize, layout.elements as u32), (1, layout.node_count())] {
                let buffer = &self.params[2 * (k as usize - 1) + stage];
                let p = DiscPassUniforms {
                    walk: DiscUniforms::new(params, k > 1, n),
                    node_offset: layout.node_offset,
                    pad: [0; 3],
                };
                ctx.queue.write_buffer(buffer, 0, bytemuck::bytes_of(&p));
                let group = bind::group(
                    &ctx.device,
                    "disc pass",
                    &self.layout,
                    &[
                        b.nodes.as_entire_binding(),
                        b.weights(k)?,
                        leaves.as_entire_binding(),
                        out.as_entire_binding(),
                        buffer.as_entire_binding(),
                    ],
                );
                pass.set_pipeline(if stage == 0 { &self.elements_pipeline } else { &self.nodes_pipeline });
                pass.set_bind_group(0, &group, &[]);
                bind_compute(ctx, pass, 1);
                pass.dispatch_workgroups(n.div_ceil(64), 1, 1);
            }
        }
        Ok(())
    }

    /// Records the per-pixel gather of `passes` evaluations into
    /// `images.ao` (its parameters are `screen`'s [`AoScreen::disc`](super::AoScreen::disc)).
    pub fn encode_pixels(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        screen: &ScreenAo,
        passes: u32,
        images: &AoImages,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        let b = self.uploaded("DiscAo::encode_pixels")?.borrow();
        let (raw, ao) = (view(&images.raw), view(&images.ao));
        self.encode_pixels_into(ctx, encoder, screen, &b, passes, (&images.gbuffer(), &raw), &ao, timestamps)
    }

    /// [`Self::encode_pixels`] on the buffers `b`, reading the G-buffer
    /// `g` (and binding `input` unread, as every screen pass binds one)
    /// into `output`.
    #[allow(clippy::too_many_arguments)]
    pub fn encode_pixels_into(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        screen: &ScreenAo,
        b: &DiscBuffers,
        passes: u32,
        (g, input): (&GBufferViews, &wgpu::TextureView),
        output: &wgpu::TextureView,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        let group = bind::group(
            &ctx.device,
            "disc pixels",
            &screen.disc_layout,
            &[b.nodes.as_entire_binding(), b.weights(passes)?],
        );
        let screen_group = screen.screen_group(ctx, g, input);
        draw(ctx, encoder, &screen.disc_pixel, [&group, &screen_group], output, timestamps);
        Ok(())
    }

    /// Reads back [`Self::vertex_ao`].
    pub fn read_vertex_ao(&self, ctx: &GpuContext) -> Result<Vec<f32>, MultipassError> {
        let b = self.uploaded("DiscAo::read_vertex_ao")?;
        read_buffer(ctx, &b.vertex_ao)
    }

    /// Reads back what the element passes of a `passes`-evaluation frame
    /// left for the final gather: each element's AO from the last element
    /// pass (leaf order) and each node's weight, to compare with lucent-ao's
    /// CPU twin. Nothing to read for one pass.
    pub fn read_last_pass(&self, ctx: &GpuContext, passes: u32) -> Result<(Vec<f32>, Vec<f32>), MultipassError> {
        let b = self.uploaded("DiscAo::read_last_pass")?;
        let all = read_buffer(ctx, &b.ao[(passes.max(1) as usize - 1) % 2])?;
        let start = b.layout.node_offset as usize;
        Ok((all[..b.layout.elements].to_vec(), all[start..start + b.layout.node_count() as usize].to_vec()))
    }
}
