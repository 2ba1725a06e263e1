//! Bunnell's method on the GPU: every vertex a disc element, the elements
//! in lucent-ao's tree uploaded whenever the geometry moves, the element
//! passes that weight each occluder by its own AO (lucent-ao's
//! `disc_passes.wgsl`, compute).

use super::common::{AoImages, read_buffer, view};
use super::screen::{ScreenAo, draw};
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
        let group = bind::group_from(
            &ctx.device,
            "disc scatter",
            &self.scatter_layout,
            3,
            &[
                b.ao[passes as usize % 2].as_entire_binding(),
                buffer.as_entire_binding(),
                b.order.as_entire_binding(),
                b.vertex_ao.as_entire_binding(),
            ],
        );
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
                let group = bind::group(
                    &ctx.device,
                    "disc pass",
                    &self.layout,
                    &[
                        b.nodes.as_entire_binding(),
                        b.weights(k),
                        b.leaves.as_entire_binding(),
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
    ) -> Result<(), GpuError> {
        let b = self.uploaded("DiscAo::encode_pixels")?;
        let group = bind::group(
            &ctx.device,
            "disc pixels",
            &screen.disc_layout,
            &[b.nodes.as_entire_binding(), b.weights(passes)],
        );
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
