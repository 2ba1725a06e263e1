//! Running a plan on wgpu: physical textures from a pool, views, and the
//! passes' recordings in order.

use crate::graph::FrameGraph;
use crate::{BufferDesc, BufferId, GraphError, History, Plan, ResourceId, Sub, TextureDesc, TextureId};
use std::collections::HashMap;
use wgpu_types::{BufferUsages, TextureUsages};

/// What a pass sees while it records.
pub struct PassContext<'a> {
    /// The device, for pipelines and bind groups.
    pub device: &'a wgpu::Device,
    /// The queue, for uniform writes.
    pub queue: &'a wgpu::Queue,
    /// Where to record.
    pub encoder: &'a mut wgpu::CommandEncoder,
    views: &'a Views,
    textures: &'a HashMap<ResourceId, wgpu::Texture>,
    buffers: &'a HashMap<ResourceId, wgpu::Buffer>,
}

#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum ViewKind {
    /// One layer (or all, for a 2D texture) as a 2D view, for attachments
    /// and sampling of 2D textures.
    Plain,
    /// All six layers as a cube, for sampling a cube map.
    Cube,
}

type Views = HashMap<(ResourceId, Sub, ViewKind), wgpu::TextureView>;

impl PassContext<'_> {
    /// The view of `sub` of `texture`: a 2D view of one face or level, or
    /// of the whole texture if it is 2D.
    pub fn view(&self, texture: TextureId, sub: Sub) -> Result<&wgpu::TextureView, GraphError> {
        self.views.get(&(texture.0, sub, ViewKind::Plain)).ok_or_else(|| undeclared(texture.0, sub))
    }

    /// The texture behind `texture` (not for external outputs), to build a
    /// sampled binding of it.
    pub fn texture(&self, texture: TextureId) -> Result<&wgpu::Texture, GraphError> {
        self.textures.get(&texture.0).ok_or_else(|| undeclared(texture.0, Sub::All))
    }

    /// The buffer behind `buffer`, to bind or copy.
    pub fn buffer(&self, buffer: BufferId) -> Result<&wgpu::Buffer, GraphError> {
        self.buffers.get(&buffer.0).ok_or_else(|| undeclared(buffer.0, Sub::All))
    }

    /// A cube view of a cube-map resource, for sampling.
    pub fn cube_view(&self, texture: TextureId) -> Result<&wgpu::TextureView, GraphError> {
        self.views.get(&(texture.0, Sub::All, ViewKind::Cube)).ok_or_else(|| undeclared(texture.0, Sub::All))
    }
}

fn undeclared(resource: ResourceId, sub: Sub) -> GraphError {
    GraphError::Undeclared { resource: resource.index(), sub: sub.to_string() }
}

struct Kept {
    desc: TextureDesc,
    usage: TextureUsages,
    texture: wgpu::Texture,
    /// Runs in a row the pool held it unused.
    idle: u32,
}

struct KeptBuffer {
    desc: BufferDesc,
    usage: BufferUsages,
    buffer: wgpu::Buffer,
    /// Runs in a row the pool held it unused.
    idle: u32,
}

/// Runs in a row a pooled transient may go unused before the pool drops
/// it, so that a resized window, or a method that no longer draws an
/// image, does not keep the old textures and buffers for the executor's
/// life, while one that alternates between two frames keeps both sets.
pub const POOL_IDLE_RUNS: u32 = 8;

/// What the pool keeps after a run: what it used, then what it held unused
/// for at most [`POOL_IDLE_RUNS`] runs.
fn retire<T: Pooled>(used: Vec<T>, free: Vec<T>) -> Vec<T> {
    let mut pool = used;
    pool.extend(free.into_iter().filter_map(|mut k| {
        *k.idle() += 1;
        (*k.idle() <= POOL_IDLE_RUNS).then_some(k)
    }));
    pool
}

/// A pooled texture or buffer.
trait Pooled {
    fn idle(&mut self) -> &mut u32;
}

impl Pooled for Kept {
    fn idle(&mut self) -> &mut u32 {
        &mut self.idle
    }
}

impl Pooled for KeptBuffer {
    fn idle(&mut self) -> &mut u32 {
        &mut self.idle
    }
}

/// Runs frame graphs: keeps persistent textures and the history of what
/// they hold, and a pool of transient textures reused from frame to frame.
#[derive(Default)]
pub struct Executor {
    kept: HashMap<String, Kept>,
    pool: Vec<Kept>,
    kept_buffers: HashMap<String, KeptBuffer>,
    buffer_pool: Vec<KeptBuffer>,
    history: History,
    /// What the last run drew into persistent textures (name, key), to
    /// commit to the history once its frame is submitted
    /// ([`Executor::submitted`]).
    pending: Vec<(String, u64)>,
    /// The texture each resource of the last run lived in, by name
    /// ([`Executor::last_texture`]).
    last: HashMap<String, wgpu::Texture>,
}

fn create(device: &wgpu::Device, label: &str, desc: TextureDesc, usage: TextureUsages) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: desc.width, height: desc.height, depth_or_array_layers: desc.layers },
        mip_level_count: desc.mip_levels,
        sample_count: desc.samples,
        dimension: wgpu::TextureDimension::D2,
        format: desc.format,
        usage,
        view_formats: &[],
    })
}

fn create_buffer(device: &wgpu::Device, label: &str, desc: BufferDesc, usage: BufferUsages) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: desc.size,
        usage,
        mapped_at_creation: false,
    })
}

impl Executor {
    /// An executor with nothing kept.
    pub fn new() -> Self {
        Self::default()
    }

    /// What persistent textures hold.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The plan [`Self::run`] would carry out for `graph` now.
    pub fn plan(&self, graph: &FrameGraph<'_>) -> Result<Plan, GraphError> {
        graph.compile(&self.history)
    }

    /// How many transient textures the pool holds (reused across frames).
    pub fn pooled(&self) -> usize {
        self.pool.len()
    }

    /// How many transient buffers the pool holds (reused across frames).
    pub fn pooled_buffers(&self) -> usize {
        self.buffer_pool.len()
    }

    /// A persistent or output texture by name (to read an output back).
    pub fn texture(&self, name: &str) -> Option<&wgpu::Texture> {
        self.kept.get(name).map(|k| &k.texture)
    }

    /// The texture the resource `name` lived in during the last
    /// [`Self::run`], transient ones included: how a caller reads back an
    /// intermediate image once its frame was submitted (a test, a ground
    /// truth's comparison). A transient's texture goes back to the pool
    /// for the next run, and other transients of the same run may have
    /// shared it after `name`'s last pass: read only what a pass at the
    /// frame's end reads (a side-effect pass that reads it as
    /// [`crate::Access::CopySrc`] also gives it the usage a copy needs).
    /// `None` for a name the last run did not place (culled, unused, or an
    /// external output).
    pub fn last_texture(&self, name: &str) -> Option<&wgpu::Texture> {
        self.last.get(name)
    }

    /// A persistent or output buffer by name (to copy results out).
    pub fn buffer(&self, name: &str) -> Option<&wgpu::Buffer> {
        self.kept_buffers.get(name).map(|k| &k.buffer)
    }

    /// Records that the frame of the last [`Self::run`] was submitted: the
    /// persistent textures it drew now hold their current keys, and later
    /// frames skip their passes until a key changes. Until it is called (a
    /// frame whose encoder was dropped, say) the history does not claim
    /// content that was never submitted, and the next frame draws it again.
    pub fn submitted(&mut self) {
        self.history.record(std::mem::take(&mut self.pending));
    }

    /// Plans `graph`, creates or reuses its textures and records every pass
    /// that runs into `encoder`. Returns the plan it carried out; call
    /// [`Self::submitted`] after submitting `encoder` so that unchanged
    /// persistent work is skipped from then on.
    pub fn run(
        &mut self,
        mut graph: FrameGraph<'_>,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<Plan, GraphError> {
        let mut plan = graph.compile(&self.history)?;
        // A kept texture that must be (re)created holds nothing, whatever
        // the history says: forget it and plan again, so its passes run.
        let externals: Vec<String> =
            graph.externals.iter().map(|(id, _)| graph.resources[id.index()].name.clone()).collect();
        let stale: Vec<String> = plan
            .physical
            .iter()
            .filter_map(|p| p.kept_as.as_ref().map(|name| (name, p)))
            .filter(|(name, _)| !externals.contains(name))
            .filter(|(name, p)| self.kept.get(*name).is_none_or(|k| k.desc != p.desc || !k.usage.contains(p.usage)))
            .map(|(name, _)| name.clone())
            .chain(
                plan.buffers
                    .iter()
                    .filter_map(|b| b.kept_as.as_ref().map(|name| (name, b)))
                    .filter(|(name, b)| {
                        self.kept_buffers.get(*name).is_none_or(|k| k.desc != b.desc || !k.usage.contains(b.usage))
                    })
                    .map(|(name, _)| name.clone()),
            )
            .collect();
        if !stale.is_empty() {
            self.history.forget(&stale);
            plan = graph.compile(&self.history)?;
        }

        // Physical textures: kept ones by name, transients from the pool.
        let mut free: Vec<Kept> = std::mem::take(&mut self.pool);
        let external = |id: ResourceId| graph.externals.iter().find(|(e, _)| *e == id).map(|(_, v)| v.clone());
        let mut textures: Vec<Option<wgpu::Texture>> = Vec::with_capacity(plan.physical.len());
        let mut used: Vec<Kept> = Vec::new();
        for p in &plan.physical {
            if p.residents.iter().any(|r| external(*r).is_some()) {
                textures.push(None);
                continue;
            }
            let texture = match &p.kept_as {
                Some(name) => {
                    let fits = self.kept.get(name).is_some_and(|k| k.desc == p.desc && k.usage.contains(p.usage));
                    if !fits {
                        let usage = p.usage | self.kept.get(name).map_or(TextureUsages::empty(), |k| k.usage);
                        let texture = create(device, name, p.desc, usage);
                        self.kept.insert(name.clone(), Kept { desc: p.desc, usage, texture, idle: 0 });
                    }
                    self.kept[name].texture.clone()
                }
                None => {
                    let found = free.iter().position(|k| k.desc == p.desc && k.usage.contains(p.usage));
                    let k = match found {
                        Some(i) => Kept { idle: 0, ..free.swap_remove(i) },
                        None => Kept {
                            desc: p.desc,
                            usage: p.usage,
                            texture: create(device, "lucent transient", p.desc, p.usage),
                            idle: 0,
                        },
                    };
                    let texture = k.texture.clone();
                    used.push(k);
                    texture
                }
            };
            textures.push(Some(texture));
        }
        self.pool = retire(used, free);
        self.last = plan
            .resources
            .iter()
            .filter(|r| r.desc.texture().is_some())
            .filter_map(|r| Some((r.name.clone(), textures.get(r.physical?)?.clone()?)))
            .collect();
        let buffers = self.buffers(&plan, device);

        // Views for every declared use of the passes that run.
        let mut views: Views = HashMap::new();
        let mut by_resource: HashMap<ResourceId, wgpu::Texture> = HashMap::new();
        let mut buffer_of: HashMap<ResourceId, wgpu::Buffer> = HashMap::new();
        for i in plan.executed() {
            let pass = &graph.passes[i];
            for u in pass.reads.iter().chain(&pass.writes) {
                if let Some(view) = external(u.resource) {
                    views.insert((u.resource, u.sub, ViewKind::Plain), view);
                    continue;
                }
                let r = &plan.resources[u.resource.index()];
                let Some(desc) = r.desc.texture() else {
                    if let Some(p) = r.physical {
                        buffer_of.entry(u.resource).or_insert_with(|| buffers[p].clone());
                    }
                    continue;
                };
                let Some(Some(texture)) = r.physical.map(|p| &textures[p]) else { continue };
                by_resource.entry(u.resource).or_insert_with(|| texture.clone());
                views.entry((u.resource, u.sub, ViewKind::Plain)).or_insert_with(|| plain_view(texture, desc, u.sub));
                if desc.is_cube() && u.sub == Sub::All && u.access == crate::Access::Sampled {
                    views.entry((u.resource, Sub::All, ViewKind::Cube)).or_insert_with(|| {
                        texture.create_view(&wgpu::TextureViewDescriptor {
                            dimension: Some(wgpu::TextureViewDimension::Cube),
                            ..Default::default()
                        })
                    });
                }
            }
        }

        // A frame that was run but never submitted leaves nothing to commit.
        self.pending.clear();
        for i in plan.executed().collect::<Vec<_>>() {
            if let Some(record) = graph.passes[i].record.take() {
                let mut ctx =
                    PassContext { device, queue, encoder, views: &views, textures: &by_resource, buffers: &buffer_of };
                record(&mut ctx).map_err(|source| GraphError::Pass { pass: graph.passes[i].name.clone(), source })?;
            }
        }
        self.pending = plan.drawn_keys();
        Ok(plan)
    }
}

impl Executor {
    /// The plan's physical buffers: kept ones by name (created or grown
    /// when the plan asks for more), transients from the pool.
    fn buffers(&mut self, plan: &Plan, device: &wgpu::Device) -> Vec<wgpu::Buffer> {
        let mut free: Vec<KeptBuffer> = std::mem::take(&mut self.buffer_pool);
        let mut used: Vec<KeptBuffer> = Vec::new();
        let mut buffers = Vec::with_capacity(plan.buffers.len());
        for b in &plan.buffers {
            let buffer = match &b.kept_as {
                Some(name) => {
                    let old = self.kept_buffers.get(name);
                    if !old.is_some_and(|k| k.desc == b.desc && k.usage.contains(b.usage)) {
                        let usage = b.usage | old.map_or(BufferUsages::empty(), |k| k.usage);
                        let buffer = create_buffer(device, name, b.desc, usage);
                        self.kept_buffers.insert(name.clone(), KeptBuffer { desc: b.desc, usage, buffer, idle: 0 });
                    }
                    self.kept_buffers[name].buffer.clone()
                }
                None => {
                    let k = match free.iter().position(|k| k.desc == b.desc && k.usage.contains(b.usage)) {
                        Some(i) => KeptBuffer { idle: 0, ..free.swap_remove(i) },
                        None => KeptBuffer {
                            desc: b.desc,
                            usage: b.usage,
                            buffer: create_buffer(device, "lucent transient buffer", b.desc, b.usage),
                            idle: 0,
                        },
                    };
                    let buffer = k.buffer.clone();
                    used.push(k);
                    buffer
                }
            };
            buffers.push(buffer);
        }
        self.buffer_pool = retire(used, free);
        buffers
    }
}

fn plain_view(texture: &wgpu::Texture, desc: TextureDesc, sub: Sub) -> wgpu::TextureView {
    let (layer, level) = match sub {
        Sub::All => (None, None),
        Sub::Face(f) => (Some(f), None),
        Sub::Mip(m) => (None, Some(m)),
        Sub::FaceMip(f, m) => (Some(f), Some(m)),
    };
    let array = desc.layers > 1 && layer.is_none();
    texture.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(if array { wgpu::TextureViewDimension::D2Array } else { wgpu::TextureViewDimension::D2 }),
        base_array_layer: layer.unwrap_or(0),
        array_layer_count: Some(if array { desc.layers } else { 1 }),
        base_mip_level: level.unwrap_or(0),
        mip_level_count: Some(if level.is_some() { 1 } else { desc.mip_levels }),
        ..Default::default()
    })
}
