//! Compiling a frame graph into a plan: validation, culling, skipping
//! up-to-date persistent work, lifetimes, pooling and usages.

use crate::graph::FrameGraph;
use crate::{Access, BufferDesc, GraphError, Residency, ResourceDesc, ResourceId, TextureDesc};
use std::collections::HashMap;
use std::fmt;
use wgpu_types::{BufferUsages, TextureUsages};

/// What persistent resources hold: the key each was last drawn with.
/// Kept by the caller from frame to frame and updated by [`Plan::commit`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct History {
    drawn: HashMap<String, u64>,
}

impl History {
    /// The key `name` was last drawn with.
    pub fn key(&self, name: &str) -> Option<u64> {
        self.drawn.get(name).copied()
    }

    /// Records that each named persistent resource now holds its key.
    pub(crate) fn record(&mut self, drawn: impl IntoIterator<Item = (String, u64)>) {
        self.drawn.extend(drawn);
    }

    /// Forgets everything (after the textures were lost, say).
    pub fn clear(&mut self) {
        self.drawn.clear();
    }

    /// Forgets what `names` hold (their textures were recreated).
    pub fn forget(&mut self, names: &[String]) {
        for n in names {
            self.drawn.remove(n);
        }
    }
}

/// What happens to a pass this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassStatus {
    /// It runs.
    Run,
    /// Nothing that reaches an output needs it.
    Culled,
    /// It only writes persistent resources whose inputs did not change.
    UpToDate,
}

/// A pass in the plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlannedPass {
    /// Its name.
    pub name: String,
    /// Whether it runs.
    pub status: PassStatus,
}

/// A resource in the plan.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedResource {
    /// Its name.
    pub name: String,
    /// Its descriptor.
    pub desc: ResourceDesc,
    /// How long it lives.
    pub residency: Residency,
    /// First and last running pass that uses it, if any.
    pub span: Option<(usize, usize)>,
    /// The physical texture ([`Plan::physical`]) or buffer
    /// ([`Plan::buffers`]) it lives in, if it is used at all.
    pub physical: Option<usize>,
    /// Whether a running pass writes it this frame.
    pub drawn: bool,
}

/// A texture the executor creates (or reuses from its pool).
#[derive(Clone, Debug, PartialEq)]
pub struct PhysicalTexture {
    /// The descriptor shared by its residents.
    pub desc: TextureDesc,
    /// The union of its residents' accesses.
    pub usage: TextureUsages,
    /// The resources it holds, at disjoint times.
    pub residents: Vec<ResourceId>,
    /// Persistent and output textures keep their own memory across frames,
    /// under their resource's name.
    pub kept_as: Option<String>,
}

/// A buffer the executor creates (or reuses from its pool).
#[derive(Clone, Debug, PartialEq)]
pub struct PhysicalBuffer {
    /// The descriptor shared by its residents.
    pub desc: BufferDesc,
    /// The union of its residents' accesses.
    pub usage: BufferUsages,
    /// The resources it holds, at disjoint times.
    pub residents: Vec<ResourceId>,
    /// Persistent and output buffers keep their own memory across frames,
    /// under their resource's name.
    pub kept_as: Option<String>,
}

/// A compiled frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Every declared pass, in submission order.
    pub passes: Vec<PlannedPass>,
    /// Every declared resource.
    pub resources: Vec<PlannedResource>,
    /// The physical textures.
    pub physical: Vec<PhysicalTexture>,
    /// The physical buffers.
    pub buffers: Vec<PhysicalBuffer>,
}

impl Plan {
    /// Indices of the passes that run.
    pub fn executed(&self) -> impl Iterator<Item = usize> + '_ {
        self.passes.iter().enumerate().filter(|(_, p)| p.status == PassStatus::Run).map(|(i, _)| i)
    }

    /// How many passes have `status`.
    pub fn count(&self, status: PassStatus) -> usize {
        self.passes.iter().filter(|p| p.status == status).count()
    }

    /// Records that the persistent resources drawn this frame now hold
    /// their current keys; call once the frame was submitted.
    pub fn commit(&self, history: &mut History) {
        history.record(self.drawn_keys());
    }

    /// The persistent resources drawn this frame, with the keys they were
    /// drawn with: what [`Self::commit`] records.
    pub(crate) fn drawn_keys(&self) -> Vec<(String, u64)> {
        self.resources
            .iter()
            .filter_map(|r| match (r.residency, r.drawn) {
                (Residency::Persistent { key }, true) => Some((r.name.clone(), key)),
                _ => None,
            })
            .collect()
    }
}

fn usage_names(u: TextureUsages) -> String {
    let names = [
        (TextureUsages::RENDER_ATTACHMENT, "attachment"),
        (TextureUsages::TEXTURE_BINDING, "sampled"),
        (TextureUsages::STORAGE_BINDING, "storage"),
        (TextureUsages::COPY_SRC, "copy-src"),
        (TextureUsages::COPY_DST, "copy-dst"),
    ];
    names.iter().filter(|(f, _)| u.contains(*f)).map(|(_, n)| *n).collect::<Vec<_>>().join("+")
}

fn buffer_usage_names(u: BufferUsages) -> String {
    let names = [
        (BufferUsages::STORAGE, "storage"),
        (BufferUsages::UNIFORM, "uniform"),
        (BufferUsages::VERTEX, "vertex"),
        (BufferUsages::INDEX, "index"),
        (BufferUsages::INDIRECT, "indirect"),
        (BufferUsages::COPY_SRC, "copy-src"),
        (BufferUsages::COPY_DST, "copy-dst"),
    ];
    names.iter().filter(|(f, _)| u.contains(*f)).map(|(_, n)| *n).collect::<Vec<_>>().join("+")
}

impl fmt::Display for Plan {
    /// A readable plan: passes with their status, resources with their
    /// lifetime and physical texture, and the physical textures.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "passes:")?;
        for (i, p) in self.passes.iter().enumerate() {
            let status = match p.status {
                PassStatus::Run => "run",
                PassStatus::Culled => "culled (nothing reaches an output)",
                PassStatus::UpToDate => "skipped (inputs unchanged)",
            };
            writeln!(f, "  {i:>2} {:<24} {status}", p.name)?;
        }
        writeln!(f, "resources:")?;
        for r in &self.resources {
            let kind = match r.residency {
                Residency::Transient => "transient".to_string(),
                Residency::Persistent { key } => format!("persistent key {key:#x}"),
                Residency::Output => "output".to_string(),
            };
            let span = r.span.map_or("unused".to_string(), |(a, b)| format!("passes {a}..={b}"));
            // Buffers are numbered apart from textures: b#0 is the first buffer.
            let prefix = if r.desc.buffer().is_some() { "b#" } else { "#" };
            let physical = r.physical.map_or("-".to_string(), |p| format!("{prefix}{p}"));
            writeln!(f, "  {:<16} {:<24} {span:<16} {physical}", r.name, kind)?;
        }
        writeln!(f, "physical textures:")?;
        for (i, p) in self.physical.iter().enumerate() {
            let d = p.desc;
            let names: Vec<&str> = p.residents.iter().map(|r| self.resources[r.index()].name.as_str()).collect();
            // The sample count is shown only where there are several, so
            // plans without multisampling read as they always did.
            let samples = if d.samples > 1 { format!(" x{} samples", d.samples) } else { String::new() };
            writeln!(
                f,
                "  #{i} {}x{}x{} {:?}{samples} mips {} [{}] holds {}",
                d.width,
                d.height,
                d.layers,
                d.format,
                d.mip_levels,
                usage_names(p.usage),
                names.join(", ")
            )?;
        }
        if !self.buffers.is_empty() {
            writeln!(f, "physical buffers:")?;
        }
        for (i, b) in self.buffers.iter().enumerate() {
            let names: Vec<&str> = b.residents.iter().map(|r| self.resources[r.index()].name.as_str()).collect();
            writeln!(f, "  b#{i} {} bytes [{}] holds {}", b.desc.size, buffer_usage_names(b.usage), names.join(", "))?;
        }
        Ok(())
    }
}

/// Every resource's descriptor, and that no two share a name.
fn check_resources(graph: &FrameGraph<'_>) -> Result<(), GraphError> {
    for (k, r) in graph.resources.iter().enumerate() {
        if graph.resources[..k].iter().any(|o| o.name == r.name) {
            return Err(GraphError::DuplicateName { resource: r.name.clone() });
        }
        let d = match r.desc {
            ResourceDesc::Texture(d) => d,
            ResourceDesc::Buffer(b) => {
                if b.size < 4 || b.size % 4 != 0 {
                    let reason = "a buffer must be at least 4 bytes and a multiple of 4 (round the size up)".into();
                    return Err(GraphError::BadBuffer { resource: r.name.clone(), size: b.size, reason });
                }
                continue;
            }
        };
        let bad = |reason: String| GraphError::BadDescriptor {
            resource: r.name.clone(),
            width: d.width,
            height: d.height,
            layers: d.layers,
            mip_levels: d.mip_levels,
            reason,
        };
        if d.width == 0 || d.height == 0 || d.layers == 0 {
            return Err(bad("every side and the layer count must be at least 1".into()));
        }
        // A full chain halves the larger side down to one texel.
        let full_chain = 32 - d.width.max(d.height).leading_zeros();
        if d.mip_levels == 0 || d.mip_levels > full_chain {
            return Err(bad(format!("the mip levels must be 1 to {full_chain} (the full chain of this size)")));
        }
        if ![1, 2, 4, 8, 16].contains(&d.samples) {
            return Err(bad(format!("{} samples a texel: it must be 1, 2, 4, 8 or 16", d.samples)));
        }
        if d.samples > 1 && (d.layers > 1 || d.mip_levels > 1) {
            return Err(bad(format!(
                "a texture of {} samples must have one layer and one level (draw each face into one \
                 multisampled 2D texture and resolve it into the face)",
                d.samples
            )));
        }
    }
    Ok(())
}

/// Every use of every pass: a resource of this graph, a part the texture
/// has, an access its format allows.
fn check_uses(graph: &FrameGraph<'_>) -> Result<(), GraphError> {
    let res = &graph.resources;
    for p in &graph.passes {
        for u in p.reads.iter().chain(&p.writes) {
            let Some(r) = res.get(u.resource.index()) else {
                return Err(GraphError::ForeignResource { pass: p.name.clone(), resource: u.resource.index() });
            };
            let wrong_kind = |kind, fix| GraphError::WrongKind {
                pass: p.name.clone(),
                resource: r.name.clone(),
                kind,
                access: format!("{:?}", u.access),
                fix,
            };
            let d = match (r.desc, u.access) {
                (ResourceDesc::Texture(d), a) if !matches!(a, Access::Buffer(_)) => d,
                (ResourceDesc::Buffer(_), Access::Buffer(_)) => continue,
                (ResourceDesc::Texture(_), _) => {
                    return Err(wrong_kind(
                        "texture",
                        "declare buffers with the *_buffer methods and use them as such",
                    ));
                }
                (ResourceDesc::Buffer(_), _) => {
                    return Err(wrong_kind("buffer", "use read_buffer / write_buffer with a BufferAccess"));
                }
            };
            let (layer, level) = match u.sub {
                crate::Sub::All => (None, None),
                crate::Sub::Face(f) => (Some(f), None),
                crate::Sub::Mip(m) => (None, Some(m)),
                crate::Sub::FaceMip(f, m) => (Some(f), Some(m)),
            };
            if layer.is_some_and(|f| f >= d.layers) || level.is_some_and(|m| m >= d.mip_levels) {
                return Err(GraphError::OutOfRange {
                    pass: p.name.clone(),
                    resource: r.name.clone(),
                    sub: u.sub.to_string(),
                    layers: d.layers,
                    mip_levels: d.mip_levels,
                    max_layer: d.layers - 1,
                    max_level: d.mip_levels - 1,
                });
            }
            let depth = d.format.is_depth_stencil_format();
            let fix = match u.access {
                crate::Access::Depth if !depth => Some("give a depth attachment a depth format (Depth32Float)"),
                crate::Access::Color if depth => Some("draw colour into a colour format, depth as Access::Depth"),
                crate::Access::Storage if depth => Some("use a colour format (R32Float) for a storage texture"),
                crate::Access::Color | crate::Access::Depth => None,
                _ if d.samples > 1 => Some(
                    "a multisampled texture is only an attachment: resolve it into a single-sample texture \
                     (a colour pass with a resolve target) and read that",
                ),
                _ => None,
            };
            if let Some(fix) = fix {
                return Err(GraphError::WrongFormat {
                    pass: p.name.clone(),
                    resource: r.name.clone(),
                    format: if d.samples > 1 {
                        format!("{:?} of {} samples", d.format, d.samples)
                    } else {
                        format!("{:?}", d.format)
                    },
                    access: format!("{:?}", u.access),
                    fix,
                });
            }
        }
    }
    Ok(())
}

/// The stages of [`FrameGraph::compile`](crate::FrameGraph::compile), in
/// order: validation, what is up to date, the dependency edges, culling,
/// lifetimes and usages, pooling.
pub(crate) fn compile(graph: &FrameGraph<'_>, history: &History) -> Result<Plan, GraphError> {
    check_resources(graph)?;
    check_uses(graph)?;
    check_self_dependencies(graph)?;
    let up_to_date = up_to_date(graph, history);
    let deps = dependencies(graph, history)?;
    let live = cull(graph, &deps, &up_to_date);
    let passes: Vec<PlannedPass> = graph
        .passes
        .iter()
        .enumerate()
        .map(|(i, p)| PlannedPass {
            name: p.name.clone(),
            status: if up_to_date[i] {
                PassStatus::UpToDate
            } else if live[i] {
                PassStatus::Run
            } else {
                PassStatus::Culled
            },
        })
        .collect();

    let (spans, usage, drawn) = lifetimes(graph, &live);
    let (physical, buffers, assigned) = pool(graph, &spans, &usage);
    let res = &graph.resources;
    let resources = res
        .iter()
        .enumerate()
        .map(|(k, r)| PlannedResource {
            name: r.name.clone(),
            desc: r.desc,
            residency: r.residency,
            span: spans[k],
            physical: assigned[k],
            drawn: drawn[k],
        })
        .collect();
    Ok(Plan { passes, resources, physical, buffers })
}

/// A pass writing one part twice, or reading what it writes itself.
fn check_self_dependencies(graph: &FrameGraph<'_>) -> Result<(), GraphError> {
    let res = &graph.resources;
    let name = |id: ResourceId| res.get(id.index()).map(|r| r.name.clone());
    for p in &graph.passes {
        for (a, w) in p.writes.iter().enumerate() {
            if let Some(v) = p.writes[a + 1..].iter().find(|v| v.resource == w.resource && v.sub.overlaps(w.sub)) {
                return Err(GraphError::DoubleWrite {
                    pass: p.name.clone(),
                    resource: name(w.resource).unwrap_or_default(),
                    first: w.sub.to_string(),
                    second: v.sub.to_string(),
                });
            }
            if let Some(r) = p.reads.iter().find(|r| r.resource == w.resource && r.sub.overlaps(w.sub)) {
                let n = name(r.resource).unwrap_or_default();
                return Err(GraphError::Cycle { passes: vec![format!("{} ({n} {})", p.name, r.sub), p.name.clone()] });
            }
        }
    }
    Ok(())
}

/// Whether each pass is up to date: what it writes is persistent and
/// already holds the current key, apart from scratch targets (a depth
/// buffer no other pass reads); it then needs none of its inputs.
fn up_to_date(graph: &FrameGraph<'_>, history: &History) -> Vec<bool> {
    let res = &graph.resources;
    let read_elsewhere = |i: usize, w: &crate::Use| {
        graph
            .passes
            .iter()
            .enumerate()
            .any(|(j, q)| j != i && q.reads.iter().any(|r| r.resource == w.resource && r.sub.overlaps(w.sub)))
    };
    graph
        .passes
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut kept = false;
            let all = p.writes.iter().all(|w| {
                let r = &res[w.resource.index()];
                match r.residency {
                    Residency::Persistent { key } => {
                        kept = true;
                        history.key(&r.name) == Some(key)
                    }
                    Residency::Transient => !read_elsewhere(i, w),
                    Residency::Output => false,
                }
            });
            !p.side_effect && kept && all
        })
        .collect()
}

/// Each pass's dependencies: for every read, the earlier passes that write
/// an overlapping part. A read of what nobody wrote and nothing kept is an
/// error, and so is a read of what only a later pass writes.
fn dependencies(graph: &FrameGraph<'_>, history: &History) -> Result<Vec<Vec<usize>>, GraphError> {
    let res = &graph.resources;
    let mut deps: Vec<Vec<usize>> = vec![Vec::new(); graph.passes.len()];
    for (i, p) in graph.passes.iter().enumerate() {
        for r in &p.reads {
            let writers: Vec<usize> = (0..i)
                .filter(|&j| graph.passes[j].writes.iter().any(|w| w.resource == r.resource && w.sub.overlaps(r.sub)))
                .collect();
            let info = &res[r.resource.index()];
            let kept = matches!(info.residency, Residency::Persistent { .. }) && history.key(&info.name).is_some();
            if writers.is_empty() && !kept {
                let later = (i + 1..graph.passes.len()).find(|&j| {
                    graph.passes[j].writes.iter().any(|w| w.resource == r.resource && w.sub.overlaps(r.sub))
                });
                return Err(match later {
                    Some(j) => GraphError::Cycle {
                        passes: vec![
                            format!("{} (reads {} {})", p.name, info.name, r.sub),
                            format!("{} (writes it later)", graph.passes[j].name),
                        ],
                    },
                    None => GraphError::UnwrittenRead { pass: p.name.clone(), resource: info.name.clone() },
                });
            }
            deps[i].extend(writers);
        }
    }
    Ok(deps)
}

/// Which passes run: marked backwards from the passes that write outputs
/// or have side effects, through their dependencies, stopping at passes
/// that are up to date.
fn cull(graph: &FrameGraph<'_>, deps: &[Vec<usize>], up_to_date: &[bool]) -> Vec<bool> {
    let res = &graph.resources;
    let mut live = vec![false; graph.passes.len()];
    let mut stack: Vec<usize> = graph
        .passes
        .iter()
        .enumerate()
        .filter(|(_, p)| {
            p.side_effect || p.writes.iter().any(|w| res[w.resource.index()].residency == Residency::Output)
        })
        .map(|(i, _)| i)
        .collect();
    while let Some(i) = stack.pop() {
        if live[i] || up_to_date[i] {
            continue;
        }
        live[i] = true;
        stack.extend(deps[i].iter().copied());
    }
    live
}

/// The usages a resource needs: a texture's or a buffer's.
#[derive(Clone, Copy)]
struct Usages {
    texture: TextureUsages,
    buffer: BufferUsages,
}

impl Usages {
    const NONE: Usages = Usages { texture: TextureUsages::empty(), buffer: BufferUsages::empty() };

    fn add(&mut self, access: Access) {
        match access {
            Access::Buffer(b) => self.buffer |= b.usage(),
            a => self.texture |= a.usage(),
        }
    }
}

/// Per resource: the span of running passes that use it, the usages it
/// needs, and whether a running pass writes it.
type Lifetimes = (Vec<Option<(usize, usize)>>, Vec<Usages>, Vec<bool>);

/// Each resource's span over the passes that run, its usages (kept
/// textures need every usage any frame may ask of them), and whether it
/// is drawn this frame.
fn lifetimes(graph: &FrameGraph<'_>, live: &[bool]) -> Lifetimes {
    let res = &graph.resources;
    let mut spans: Vec<Option<(usize, usize)>> = vec![None; res.len()];
    let mut usage = vec![Usages::NONE; res.len()];
    for (i, p) in graph.passes.iter().enumerate() {
        for u in p.reads.iter().chain(&p.writes) {
            let k = u.resource.index();
            // Kept textures need every usage any frame may ask of them.
            if live[i] || res[k].residency != Residency::Transient {
                usage[k].add(u.access);
            }
            if live[i] {
                spans[k] = Some(spans[k].map_or((i, i), |(a, b)| (a.min(i), b.max(i))));
            }
        }
    }
    // Outputs are what the caller presents or reads back.
    for (k, r) in res.iter().enumerate() {
        if r.residency == Residency::Output {
            usage[k].texture |= TextureUsages::COPY_SRC;
            usage[k].buffer |= BufferUsages::COPY_SRC;
        }
    }
    let mut drawn = vec![false; res.len()];
    for (i, p) in graph.passes.iter().enumerate() {
        if live[i] {
            for w in &p.writes {
                drawn[w.resource.index()] = true;
            }
        }
    }
    (spans, usage, drawn)
}

/// The physical textures and buffers, and which one each resource lives in
/// (an index into the list of its kind).
type Pooled = (Vec<PhysicalTexture>, Vec<PhysicalBuffer>, Vec<Option<usize>>);

/// Pools transients by descriptor, first come first served, into the first
/// physical resource of the same descriptor whose last resident ended
/// before this one starts; persistent and output resources get their own.
fn pool(graph: &FrameGraph<'_>, spans: &[Option<(usize, usize)>], usage: &[Usages]) -> Pooled {
    let res = &graph.resources;
    let mut physical: Vec<PhysicalTexture> = Vec::new();
    let mut buffers: Vec<PhysicalBuffer> = Vec::new();
    let mut assigned: Vec<Option<usize>> = vec![None; res.len()];
    // (descriptor, kept, end of the last resident) per physical resource of
    // either kind, with its index in its own list.
    let mut slots: Vec<(ResourceDesc, bool, usize, usize)> = Vec::new();
    let mut order: Vec<usize> = (0..res.len()).filter(|&k| spans[k].is_some()).collect();
    order.sort_by_key(|&k| spans[k].map(|s| s.0));
    for k in order {
        let (start, end) = spans[k].expect("filtered above");
        let r = &res[k];
        let transient = r.residency == Residency::Transient;
        let kept_as = (!transient).then(|| r.name.clone());
        let slot = if transient {
            slots.iter().position(|&(desc, kept, last, _)| !kept && desc == r.desc && last < start)
        } else {
            None
        };
        let s = match slot {
            Some(s) => s,
            None => {
                let index = match r.desc {
                    ResourceDesc::Texture(desc) => {
                        let residents = Vec::new();
                        physical.push(PhysicalTexture { desc, usage: TextureUsages::empty(), residents, kept_as });
                        physical.len() - 1
                    }
                    ResourceDesc::Buffer(desc) => {
                        let residents = Vec::new();
                        buffers.push(PhysicalBuffer { desc, usage: BufferUsages::empty(), residents, kept_as });
                        buffers.len() - 1
                    }
                };
                slots.push((r.desc, !transient, 0, index));
                slots.len() - 1
            }
        };
        let index = slots[s].3;
        slots[s].2 = end;
        match r.desc {
            ResourceDesc::Texture(_) => {
                physical[index].residents.push(ResourceId(k as u32));
                physical[index].usage |= usage[k].texture;
            }
            ResourceDesc::Buffer(_) => {
                buffers[index].residents.push(ResourceId(k as u32));
                buffers[index].usage |= usage[k].buffer;
            }
        }
        assigned[k] = Some(index);
    }
    (physical, buffers, assigned)
}
