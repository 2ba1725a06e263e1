//! A whole ambient-occlusion frame, planned by lucent-graph: the geometry
//! pass, one of the AO methods, and the present pass that lights the image
//! by it.
//!
//! The G-buffer and the AO images are transients from the graph's pool. The
//! disc tree's buffers (nodes, leaves, order) are persistent graph buffers
//! keyed by the scene's geometry, so the pass that brings the tree up to
//! date on the CPU and uploads it runs only in a frame whose geometry
//! changed (an object moved, or a mesh was cut again): a still scene pays
//! for its tree once. Even then it redoes only what moved ([`TreeCache`]:
//! each mesh's tree built once, each moved object's placed, the changed
//! ranges written). What the element passes leave for a later pass (the
//! last element pass's AO, which the gather per pixel weights occluders
//! by, or the vertices' AO) is persistent too, keyed by the geometry and
//! the walk's settings: a still scene runs its element passes, most of a
//! disc frame's GPU time, once. Their other AO buffer is a transient.
//! At several samples a pixel the present pass draws the objects again
//! into multisampled transients, resolved into the screen by a pass of its
//! own (`present.rs` says why only that pass is multisampled).

use super::{
    AO_FORMAT, AoDetail, AoGeometry, AoScreen, DiscAo, DiscBuffers, DiscLayout, GBUFFER_FORMATS, GBufferViews,
    MsaaPresent, ScreenAo, ScreenPass, TreeCache, clear_ao_view, read_ao,
};
use crate::MultipassError;
use crate::cpu::{Apart, run_graph};
use crate::msaa::{Multisampled, RESOLVE_PASS};
use lucent_ao::DiscParams;
use lucent_gpu::{DEPTH_FORMAT, FrameTarget, GpuContext, GpuError, PassTimer, wgpu};
use lucent_graph::{
    Access, BufferAccess, BufferDesc, BufferId, Executor, FrameGraph, GraphError, PassContext, PassStatus, Plan,
    PlannedPass, Sub, TextureDesc, TextureId,
};
use lucent_scene::{Mesh, Scene};
use std::cell::{Cell, RefCell};

/// How a frame's AO is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AoMethod {
    /// No occlusion (AO 1 everywhere): the baseline.
    None,
    /// Bunnell's method (GPU Gems 2, chapter 14): every vertex is a disc
    /// element, the elements in lucent-ao's tree (each object's part built
    /// once for its mesh and moved with the object). Each element pass computes every element's AO from the
    /// others (the tree takes distant groups as one disc; an opening of 0
    /// walks them all), the next weighting each occluder by its own AO to
    /// undo the first pass's double shadowing; a last gather per pixel makes
    /// the image, or the vertices' AO is interpolated over the triangles
    /// (`per_vertex`, the chapter's cheap final step).
    Disc {
        /// Evaluations: 1 plain, 2 weighted by the first, 3 (the last is
        /// the per-pixel gather unless `per_vertex`).
        passes: u32,
        /// The last evaluation per vertex, interpolated over the triangles,
        /// instead of a gather per pixel.
        per_vertex: bool,
    },
    /// What engines ship instead: horizon-based screen-space AO in the style
    /// of XeGTAO (slices and steps per side, a 4x4 denoise). It sees only
    /// what is on screen.
    Gtao {
        /// Screen directions per pixel.
        slices: u32,
        /// Depth samples per direction and side.
        steps: u32,
        /// Average the 4x4 noise pattern (edge-aware).
        denoise: bool,
    },
}

/// What a frame shows and how far occluders reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AoSettings {
    /// The method.
    pub method: AoMethod,
    /// The disc walk's opening and every method's occluder distance.
    pub params: DiscParams,
    /// The AO alone instead of the ambient-lit image.
    pub ao_only: bool,
    /// The background colour, linear.
    pub background: [f32; 3],
    /// The levels of detail each object is drawn and made disc elements
    /// at. With the AO interpolated from the vertices, the elements are
    /// taken at the detail drawn.
    pub detail: AoDetail,
}

impl AoMethod {
    /// The passes a frame records with this method, in order.
    pub fn passes(&self) -> Vec<&'static str> {
        match *self {
            Self::Gtao { denoise: true, .. } => vec!["geometry", "gtao", "denoise", "present"],
            Self::Gtao { .. } => vec!["geometry", "gtao", "present"],
            Self::None => vec!["geometry", "present"],
            Self::Disc { per_vertex: true, .. } => vec!["elements", "geometry", "vertex ao", "present"],
            Self::Disc { passes, .. } if passes > 1 => vec!["geometry", "elements", "disc pixels", "present"],
            Self::Disc { .. } => vec!["geometry", "disc pixels", "present"],
        }
    }
}

/// The pass that builds the disc tree on the CPU and uploads it: first in
/// [`AoFrameRecorder::pass_states`] of the disc method.
pub const TREE_PASS: &str = "disc tree (CPU)";
/// The timer's CPU work ([`lucent_gpu::PassTimer::cpu`]) of [`TREE_PASS`]
/// when it runs: the tree brought up to date ([`TreeCache::update`]: trees
/// built only for meshes not seen before and for poses that are not
/// similarities, the moved objects' placed) and what changed written to
/// the upload. A frame that keeps the tree (the geometry did not move)
/// does none of it.
pub const TREE_BUILD: &str = "disc tree build and upload (CPU)";

/// The graph's names of the images a caller may read after a frame
/// ([`AoFrameRecorder::read_ao`], [`AoFrameRecorder::read_depth`]).
const DEPTH: &str = "ao depth";
const AO: &str = "ao";
const RAW: &str = "ao raw";

/// The AO passes and what they keep between frames.
pub struct AoFrameRecorder {
    geometry: AoGeometry,
    screen: ScreenAo,
    disc: DiscAo,
    /// The multisampled present pass, made in the first frame of several
    /// samples a pixel.
    present: Option<MsaaPresent>,
    format: wgpu::TextureFormat,
    executor: Executor,
    /// The trees kept between frames, object by object.
    trees: RefCell<TreeCache>,
    /// How many times the tree was brought up to date and uploaded.
    pub rebuilds: u64,
    /// The number of disc elements of the last tree built.
    pub elements: usize,
    /// Whether the last frame brought the tree up to date and uploaded it
    /// (its geometry moved) rather than keeping the one uploaded before.
    pub rebuilt_last: bool,
    /// How many trees were built from elements, O(n log n) each: one a
    /// mesh, plus one a pose of an object that is not a similarity.
    pub tree_builds: u64,
    /// How many objects the last frame placed anew (those that moved).
    pub placed_last: usize,
    /// Bytes of the tree the last frame wrote to the GPU: everything, or
    /// only the ranges of what moved.
    pub tree_bytes_last: u64,
    /// The plan of the last frame (what ran, what was kept, what was pooled).
    pub last_plan: Option<Plan>,
}

/// Each object's mesh of `scene` at the level `geometry` makes its disc
/// elements from: they are its vertices.
fn element_meshes<'a>(geometry: &'a AoGeometry, scene: &'a Scene) -> Result<Vec<&'a Mesh>, MultipassError> {
    (0..scene.objects.len()).map(|i| geometry.element_mesh(scene, i)).collect()
}

/// The key of what the element passes leave for later passes: the
/// geometry's `key` and every setting their output depends on.
fn element_key(key: u64, params: &DiscParams, passes: u32, per_vertex: bool) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (key, params.opening.to_bits(), params.max_distance.to_bits(), passes, per_vertex).hash(&mut h);
    h.finish()
}

/// The G-buffer's textures in one frame graph.
#[derive(Clone, Copy)]
struct GBuffer {
    normal: TextureId,
    albedo: TextureId,
    depth: TextureId,
}

impl GBuffer {
    fn views(&self, pc: &PassContext<'_>) -> Result<GBufferViews, GraphError> {
        let view = |id| pc.view(id, Sub::All).cloned();
        Ok(GBufferViews { depth: view(self.depth)?, normal: view(self.normal)?, albedo: view(self.albedo)? })
    }

    /// `pass` reads every G-buffer image, as a screen pass binds them.
    fn read<'g, 'a>(&self, pass: lucent_graph::PassBuilder<'g, 'a>) -> lucent_graph::PassBuilder<'g, 'a> {
        [self.depth, self.normal, self.albedo].into_iter().fold(pass, |p, id| p.read(id, Sub::All, Access::Sampled))
    }
}

/// Declares the screen pass `kind`, timed as `name`, that reads the
/// G-buffer `gb` into `output`. It binds an input image as every screen
/// pass does but reads none, so it binds the normal, which it declares
/// already.
fn screen_pass<'a>(
    g: &mut FrameGraph<'a>,
    (ctx, screen_ao, timers): (&'a GpuContext, &'a ScreenAo, &'a RefCell<&mut PassTimer>),
    gb: GBuffer,
    (name, kind): (&'static str, ScreenPass),
    output: TextureId,
) {
    gb.read(g.pass(name)).write(output, Sub::All, Access::Color).record(move |pc| {
        let (views, out) = (gb.views(pc)?, pc.view(output, Sub::All)?.clone());
        let mut timer = timers.borrow_mut();
        let t = timer.pass(name);
        screen_ao.encode_views(ctx, pc.encoder, kind, &views, &views.normal, &out, t);
        Ok(())
    });
}

/// The disc tree's buffers in one frame graph.
#[derive(Clone, Copy)]
struct DiscIds {
    layout: DiscLayout,
    nodes: BufferId,
    leaves: BufferId,
    order: BufferId,
    ao: [Option<BufferId>; 2],
    vertex_ao: Option<BufferId>,
}

impl DiscIds {
    /// The buffers the last run placed (those its running passes use).
    fn buffers(&self, pc: &PassContext<'_>) -> Result<DiscBuffers, GraphError> {
        let some = |id: Option<BufferId>| id.and_then(|id| pc.buffer(id).ok().cloned());
        Ok(DiscBuffers {
            layout: self.layout,
            nodes: pc.buffer(self.nodes)?.clone(),
            leaves: pc.buffer(self.leaves).ok().cloned(),
            order: pc.buffer(self.order).ok().cloned(),
            ao: self.ao.map(some),
            vertex_ao: some(self.vertex_ao),
        })
    }
}

impl AoFrameRecorder {
    /// The passes' pipelines for a screen of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        Ok(Self {
            geometry: AoGeometry::new(ctx)?,
            screen: ScreenAo::new(ctx, format)?,
            disc: DiscAo::new(ctx)?,
            present: None,
            format,
            executor: Executor::new(),
            trees: RefCell::new(TreeCache::default()),
            rebuilds: 0,
            elements: 0,
            rebuilt_last: false,
            tree_builds: 0,
            placed_last: 0,
            tree_bytes_last: 0,
            last_plan: None,
        })
    }

    /// The levels of detail object `object` was drawn and made disc
    /// elements at in the last frame (0, the full mesh).
    pub fn levels(&self, object: usize) -> (usize, usize) {
        (self.geometry.level(object), self.geometry.element_level(object))
    }

    /// Whether a frame of `method` presents the raw AO image.
    pub fn shows_raw(method: &AoMethod) -> bool {
        matches!(method, AoMethod::Gtao { denoise: false, .. })
    }

    /// The AO image the last frame of `method` presented ([`AO_FORMAT`]'s
    /// AO channel, row by row): `ao`, or `raw` for GTAO without its
    /// denoise ([`AoFrameRecorder::shows_raw`]). Read it after the frame's
    /// submission.
    pub fn read_ao(&self, ctx: &GpuContext, method: &AoMethod) -> Result<Vec<f32>, MultipassError> {
        read_ao(ctx, self.last_texture(if Self::shows_raw(method) { RAW } else { AO })?)
    }

    /// The last frame's depth buffer (wgpu's [0, 1]; 1 where no surface is).
    pub fn read_depth(&self, ctx: &GpuContext) -> Result<Vec<f32>, MultipassError> {
        lucent_gpu::read_depth(ctx, self.last_texture(DEPTH)?).map_err(MultipassError::from)
    }

    fn last_texture(&self, name: &str) -> Result<&wgpu::Texture, MultipassError> {
        self.executor
            .last_texture(name)
            .ok_or_else(|| GpuError::Misuse {
                call: "AoFrameRecorder",
                rule: format!("record a frame before reading its {name:?} image"),
            })
            .map_err(MultipassError::from)
    }

    /// What became of each of `method`'s passes in the last frame, by the
    /// last plan: the disc tree (built on the CPU and uploaded, first in
    /// the list) is kept while the geometry stands still.
    pub fn pass_states(&self, method: &AoMethod) -> Vec<PlannedPass> {
        let disc = matches!(method, AoMethod::Disc { .. }).then_some(TREE_PASS);
        let status = |name: &str| {
            let planned = self.last_plan.as_ref().and_then(|p| p.passes.iter().find(|p| p.name == name));
            planned.map_or(PassStatus::Run, |p| p.status)
        };
        disc.into_iter()
            .chain(method.passes())
            .map(|name| PlannedPass { name: name.to_string(), status: status(name) })
            .collect()
    }

    /// How many disc elements the last tree had and how often it was built.
    pub fn report(&self) -> String {
        format!(
            "disc elements: {}, tree updated and uploaded {} times, {} trees built from elements",
            self.elements, self.rebuilds, self.tree_builds
        )
    }

    /// Records one frame of `scene`, seen by its camera, into `target`.
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        settings: &AoSettings,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<(), MultipassError> {
        let prepared = std::time::Instant::now();
        let params = &settings.params;
        let (passes, per_vertex) = match settings.method {
            AoMethod::Disc { passes, per_vertex } => (passes, per_vertex),
            _ => (1, false),
        };
        // The vertices' AO is interpolated over the triangles drawn.
        let detail = if per_vertex {
            AoDetail { elements_px: settings.detail.drawn_px, ..settings.detail }
        } else {
            settings.detail
        };
        self.geometry.prepare(ctx, scene, (target.size.1, detail))?;
        let (slices, steps) = match settings.method {
            AoMethod::Gtao { slices, steps, .. } => (slices, steps),
            _ => (4, 8),
        };
        let gtao = [slices as f32, steps as f32, 0.25 * target.size.1 as f32];
        let uniforms =
            AoScreen::new(scene, target.size, params, passes > 1, gtao, settings.ao_only, settings.background)?;
        self.screen.write(ctx, &uniforms);
        if target.samples > 1 {
            let present = match &mut self.present {
                Some(p) => p,
                None => self.present.insert(MsaaPresent::new(ctx, self.format)?),
            };
            present.prepare(ctx, &self.geometry, target.samples, (settings.background, settings.ao_only))?;
        }

        // The passes run one after the other; each borrows the timer in turn.
        let timer = RefCell::new(timer);
        let built = Cell::new(None);
        let apart = Apart::default();
        let (width, height) = target.size;
        let mut g = FrameGraph::new();
        let screen = g.external("screen", TextureDesc::d2(width, height, target.format), target.color.clone());
        let image =
            |g: &mut FrameGraph<'_>, name: &str, format| g.transient(name, TextureDesc::d2(width, height, format));
        let gb = GBuffer {
            normal: image(&mut g, "ao normal", GBUFFER_FORMATS[0]),
            albedo: image(&mut g, "ao albedo", GBUFFER_FORMATS[1]),
            depth: image(&mut g, DEPTH, DEPTH_FORMAT),
        };
        let raw = Self::uses_raw(&settings.method).then(|| image(&mut g, RAW, AO_FORMAT));
        let ao = (!Self::shows_raw(&settings.method)).then(|| image(&mut g, AO, AO_FORMAT));
        let shown = ao.or(raw).expect("a frame shows the AO or the raw image");

        let (geometry, screen_ao, disc, timers, built_ref) = (&self.geometry, &self.screen, &self.disc, &timer, &built);
        let trees = &self.trees;
        let msaa_present = &self.present;
        let ids = match settings.method {
            AoMethod::Disc { .. } => {
                let kept = (built_ref, timers, &apart);
                let model = (geometry, scene);
                Some(Self::declare_tree((disc, trees), ctx, &mut g, model, (passes, per_vertex, params), kept)?)
            }
            _ => None,
        };
        if let (Some(ids), true) = (ids, per_vertex) {
            // The vertices' AO first: the geometry pass interpolates it.
            Self::elements(&mut g, ids, (ctx, disc, timers), (passes, true), params);
        }
        let vertex_ao = ids.and_then(|ids| ids.vertex_ao);
        let mut pass = g
            .pass("geometry")
            .write(gb.normal, Sub::All, Access::Color)
            .write(gb.albedo, Sub::All, Access::Color)
            .write(gb.depth, Sub::All, Access::Depth);
        if let Some(v) = vertex_ao {
            pass = pass.read_buffer(v, BufferAccess::Vertex);
        }
        pass.record(move |pc| {
            let (vertex_ao, views) = (vertex_ao.map(|v| pc.buffer(v).cloned()).transpose()?, gb.views(pc)?);
            let mut timer = timers.borrow_mut();
            geometry.encode_views(scene, pc.encoder, &views, vertex_ao.as_ref(), timer.pass("geometry"));
            Ok(())
        });
        let ao_or = |what| {
            ao.ok_or_else(|| GpuError::Misuse {
                call: "AoFrameRecorder",
                rule: format!("declare the AO image {what} reads"),
            })
        };
        match settings.method {
            AoMethod::None => {
                let ao = ao_or("the method none")?;
                g.pass("ao none").write(ao, Sub::All, Access::Color).record(move |pc| {
                    let view = pc.view(ao, Sub::All)?.clone();
                    clear_ao_view(pc.encoder, &view);
                    Ok(())
                });
            }
            AoMethod::Disc { per_vertex: true, .. } => screen_pass(
                &mut g,
                (ctx, screen_ao, timers),
                gb,
                ("vertex ao", ScreenPass::VertexAo),
                ao_or("vertex ao")?,
            ),
            AoMethod::Disc { .. } => {
                let ids = ids.expect("declared for the disc method");
                if passes > 1 {
                    Self::elements(&mut g, ids, (ctx, disc, timers), (passes, false), params);
                }
                let out = ao_or("disc pixels")?;
                let mut pass = gb.read(g.pass("disc pixels")).read_buffer(ids.nodes, BufferAccess::Storage);
                if passes > 1 {
                    let weights = ids.ao[(passes as usize - 1) % 2].expect("the element passes write it");
                    pass = pass.read_buffer(weights, BufferAccess::Storage);
                }
                pass.write(out, Sub::All, Access::Color).record(move |pc| {
                    let (b, views, target) = (ids.buffers(pc)?, gb.views(pc)?, pc.view(out, Sub::All)?.clone());
                    let mut timer = timers.borrow_mut();
                    let t = timer.pass("disc pixels");
                    disc.encode_pixels_into(
                        ctx,
                        pc.encoder,
                        screen_ao,
                        &b,
                        passes,
                        (&views, &views.normal),
                        &target,
                        t,
                    )?;
                    Ok(())
                });
            }
            AoMethod::Gtao { denoise, .. } => {
                let raw = raw.expect("declared for GTAO");
                screen_pass(&mut g, (ctx, screen_ao, timers), gb, ("gtao", ScreenPass::Gtao), raw);
                if denoise {
                    let out = ao_or("the denoise")?;
                    gb.read(g.pass("denoise"))
                        .read(raw, Sub::All, Access::Sampled)
                        .write(out, Sub::All, Access::Color)
                        .record(move |pc| {
                            let (views, input) = (gb.views(pc)?, pc.view(raw, Sub::All)?.clone());
                            let out = pc.view(out, Sub::All)?.clone();
                            let mut timer = timers.borrow_mut();
                            let t = timer.pass("denoise");
                            screen_ao.encode_views(ctx, pc.encoder, ScreenPass::Denoise, &views, &input, &out, t);
                            Ok(())
                        });
                }
            }
        }
        let samples = target.samples;
        match Multisampled::declare(&mut g, "present", target.size, target.format, samples) {
            None => {
                let present = gb.read(g.pass("present")).read(shown, Sub::All, Access::Sampled);
                present.write(screen, Sub::All, Access::Color).record(move |pc| {
                    let (views, input) = (gb.views(pc)?, pc.view(shown, Sub::All)?.clone());
                    let out = pc.view(screen, Sub::All)?.clone();
                    let mut timer = timers.borrow_mut();
                    let t = timer.pass("present");
                    screen_ao.encode_views(ctx, pc.encoder, ScreenPass::Present, &views, &input, &out, t);
                    Ok(())
                });
            }
            Some(m) => {
                // The image drawn again at `samples` (present.rs says why),
                // resolved into the screen.
                let present = msaa_present.as_ref().expect("prepared above for several samples");
                let look = (settings.background, settings.ao_only);
                let pass = g.pass("present").read(shown, Sub::All, Access::Sampled);
                let pass = pass.write(m.color, Sub::All, Access::Color).write(m.depth, Sub::All, Access::Depth);
                pass.record(move |pc| {
                    let input = pc.view(shown, Sub::All)?.clone();
                    let (color, depth) = (pc.view(m.color, Sub::All)?.clone(), pc.view(m.depth, Sub::All)?.clone());
                    let mut timer = timers.borrow_mut();
                    let t = timer.pass("present");
                    present.encode(ctx, pc.encoder, (geometry, scene), samples, &input, (&color, &depth), look, t)?;
                    Ok(())
                });
                m.resolve(&mut g, RESOLVE_PASS, screen, Sub::All, timers);
            }
        }
        // The AO shown and the depth may be read back after the frame
        // (`read_ao`, `read_depth`): copy sources that nothing after this
        // reuses. It records nothing.
        g.pass("read back")
            .read(shown, Sub::All, Access::CopySrc)
            .read(gb.depth, Sub::All, Access::CopySrc)
            .side_effect();

        let plan = run_graph(&mut self.executor, g, ctx, encoder, (&timer, &apart), prepared)?;
        // The tree's buffers are filled by queue writes, which reach the GPU
        // with the next submission whatever becomes of this encoder: they
        // hold their key from now on.
        self.executor.submitted();
        self.rebuilt_last = built.get().is_some();
        if let Some(n) = built.get() {
            (self.elements, self.rebuilds) = (n, self.rebuilds + 1);
        }
        let trees = self.trees.borrow();
        self.tree_builds = trees.builds;
        (self.placed_last, self.tree_bytes_last) =
            if self.rebuilt_last { (trees.placed, trees.written_bytes) } else { (0, 0) };
        self.last_plan = Some(plan);
        Ok(())
    }

    /// Whether a frame of `method` draws the raw AO image (GTAO's, before its denoise).
    fn uses_raw(method: &AoMethod) -> bool {
        matches!(method, AoMethod::Gtao { .. })
    }

    /// Declares the tree's persistent buffers, keyed by `scene`'s geometry,
    /// the transient ones `passes` element passes need, and the pass that
    /// brings `trees` up to date and uploads what changed (which counts
    /// into `built` the elements of the tree, and times that work as
    /// [`TREE_BUILD`]).
    ///
    /// The key is the whole scene's (every mesh and transform): the
    /// uploaded tree is in world space, so any object that moved changes
    /// it; the finer keys of what is redone live in [`TreeCache`].
    fn declare_tree<'a>(
        (disc, trees): (&'a DiscAo, &'a RefCell<TreeCache>),
        ctx: &'a GpuContext,
        g: &mut FrameGraph<'a>,
        (geometry, scene): (&'a AoGeometry, &'a Scene),
        (passes, per_vertex, params): (u32, bool, &DiscParams),
        (built, timers, apart): (&'a Cell<Option<usize>>, &'a RefCell<&mut PassTimer>, &'a Apart),
    ) -> Result<DiscIds, MultipassError> {
        let drawn = element_meshes(geometry, scene)?;
        let layout = DiscLayout::new(ctx, drawn.iter().map(|m| m.vertices.len()).sum())?;
        let key = {
            use std::hash::{Hash, Hasher};
            let mut h = std::collections::hash_map::DefaultHasher::new();
            lucent_gpu::geometry_key(scene).hash(&mut h);
            (0..scene.objects.len()).for_each(|i| geometry.element_level(i).hash(&mut h));
            h.finish()
        };
        let kept = |g: &mut FrameGraph<'_>, name: &str, bytes| g.persistent_buffer(name, BufferDesc::bytes(bytes), key);
        let (nodes, leaves, order) = (
            kept(g, "disc nodes", layout.nodes_bytes()),
            kept(g, "disc leaves", layout.leaves_bytes()),
            kept(g, "disc order", layout.per_element_bytes()),
        );
        // The element passes before the last evaluation write these. What
        // a later pass reads (the last element pass's AO for the gather per
        // pixel, or the vertices' AO) is kept, keyed by the geometry and
        // every setting the passes depend on: a still scene's elements pass
        // is then up to date and skipped. The other is scratch.
        let count = if per_vertex { passes } else { passes - 1 };
        let out_key = element_key(key, params, passes, per_vertex);
        let ao_bytes = BufferDesc::bytes(layout.ao_bytes());
        let read_later = (!per_vertex && count >= 1).then(|| (passes as usize - 1) % 2);
        let ao_buffer = |g: &mut FrameGraph<'_>, k: usize, name: &str| {
            if read_later == Some(k) {
                g.persistent_buffer(name, ao_bytes, out_key)
            } else {
                g.transient_buffer(name, ao_bytes)
            }
        };
        let a = (count >= 2).then(|| ao_buffer(g, 0, "disc ao a"));
        let b = (count >= 1).then(|| ao_buffer(g, 1, "disc ao b"));
        let vertex_ao = per_vertex
            .then(|| g.persistent_buffer("disc vertex ao", BufferDesc::bytes(layout.per_element_bytes()), out_key));
        let ids = DiscIds { layout, nodes, leaves, order, ao: [a, b], vertex_ao };
        g.pass(TREE_PASS)
            .write_buffer(nodes, BufferAccess::CopyDst)
            .write_buffer(leaves, BufferAccess::CopyDst)
            .write_buffer(order, BufferAccess::CopyDst)
            .record(move |pc| {
                let buffers = ids.buffers(pc)?;
                let n = apart.time(timers, TREE_BUILD, || -> Result<usize, MultipassError> {
                    let mut trees = trees.borrow_mut();
                    let change = trees.update_drawn(scene, &drawn)?;
                    trees.write(ctx, disc, &change, &buffers)?;
                    Ok(layout.elements)
                })?;
                built.set(Some(n));
                Ok(())
            });
        Ok(ids)
    }

    /// The pass of the element passes: reads the tree, writes the AO
    /// buffers (and the vertices' AO, scattered in mesh order, when
    /// `per_vertex`).
    fn elements<'a>(
        g: &mut FrameGraph<'a>,
        ids: DiscIds,
        (ctx, disc, timers): (&'a GpuContext, &'a DiscAo, &'a RefCell<&mut PassTimer>),
        (passes, per_vertex): (u32, bool),
        params: &'a DiscParams,
    ) {
        let mut pass = g
            .pass("elements")
            .read_buffer(ids.nodes, BufferAccess::Storage)
            .read_buffer(ids.leaves, BufferAccess::Storage);
        for id in ids.ao.into_iter().flatten() {
            pass = pass.write_buffer(id, BufferAccess::Storage);
        }
        if per_vertex {
            pass = pass.read_buffer(ids.order, BufferAccess::Storage);
            if let Some(v) = ids.vertex_ao {
                pass = pass.write_buffer(v, BufferAccess::Storage);
            }
        }
        pass.record(move |pc| {
            let b = ids.buffers(pc)?;
            let mut timer = timers.borrow_mut();
            let t = timer.compute_pass("elements");
            disc.encode_elements_into(ctx, pc.encoder, &b, (passes, per_vertex), params, t)?;
            Ok(())
        });
    }
}
