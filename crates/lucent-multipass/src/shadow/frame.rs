//! A whole shadow-mapped frame: the depth pass from the scene's shadow
//! light into a map kept between frames, then the eye pass that reads it
//! (or a view of the map itself), planned by lucent-graph.
//!
//! The map is a persistent graph resource keyed by what it shows (the
//! light, every object's pose and mesh, the bias, the size, the VSM
//! variant), so a frame whose light and casters did not move draws no
//! depth pass; a view that needs no map (an unshadowed one, or a scene
//! with nothing that can cast a shadow) declares none, so none is made.

use super::{DepthBias, DepthMapView, ShadowMaps, ShadowPass};
use crate::MultipassError;
use crate::cpu::{Apart, run_graph};
use crate::msaa::{Multisampled, RESOLVE_PASS};
use lucent_gpu::{
    DEPTH_FORMAT, ForwardRenderer, FrameTarget, GpuContext, GpuError, MOMENTS_FORMAT, PassTimer, PreparedView, wgpu,
};
use lucent_graph::{Access, Executor, FrameGraph, GraphError, PassStatus, Plan, Sub, TextureDesc};
use lucent_projector::Lens;
use lucent_scene::{Scene, ShadowBias, ShadowFilter, ShadowLight};
use std::cell::RefCell;

/// What the eye pass shows of a scene with a shadow light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadowView {
    /// The scene lit through the map (its `Shadowed` objects read it).
    Shadowed,
    /// The scene without the map: no depth pass runs.
    Unshadowed,
    /// The map itself, as grey levels of linear depth (no eye pass).
    DepthMap,
}

/// How the depth pass draws the map for `light`: the slope scheme's
/// polygon offset (no offset for the schemes that bias in the lookup) and
/// VSM's blur radius. Both come from the light, so the map and its lookup
/// cannot disagree about the bias.
fn map_settings(light: &ShadowLight) -> (DepthBias, Option<u32>) {
    let bias = match light.bias {
        ShadowBias::Slope { units, slope_scale } => DepthBias { constant: units, slope_scale },
        _ => DepthBias::NONE,
    };
    let blur = if let ShadowFilter::Vsm { blur, .. } = light.filter { Some(blur) } else { None };
    (bias, blur)
}

/// The depth pass, the eye pass and what they keep between frames.
pub struct ShadowFrame {
    shadow: ShadowPass,
    depth_view: DepthMapView,
    maps: ShadowMaps,
    executor: Executor,
    /// How many frames drew the depth pass.
    pub map_draws: u64,
    /// How many frames were recorded.
    pub frames: u64,
    /// The plan of the last frame (what ran, what was skipped or culled).
    pub last_plan: Option<Plan>,
}

impl ShadowView {
    /// Whether this view of `scene` reads the map: the depth view shows it
    /// whatever it holds; the shadowed view only if something can cast a
    /// shadow (not a floor on its own).
    pub fn needs_map(self, scene: &Scene) -> bool {
        match self {
            Self::DepthMap => true,
            Self::Shadowed => scene.may_cast_shadows(),
            Self::Unshadowed => false,
        }
    }

    /// The passes this view of `scene` records, in order.
    pub fn passes(self, scene: &Scene) -> Vec<&'static str> {
        match (self, self.needs_map(scene)) {
            (Self::DepthMap, _) => vec!["shadow map", "depth view"],
            (_, true) => vec!["shadow map", "eye"],
            (_, false) => vec!["eye"],
        }
    }
}

impl ShadowFrame {
    /// The passes' pipelines for a screen of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        Ok(Self {
            shadow: ShadowPass::new(ctx),
            depth_view: DepthMapView::new(ctx, format)?,
            maps: ShadowMaps::new(ctx)?,
            executor: Executor::new(),
            map_draws: 0,
            frames: 0,
            last_plan: None,
        })
    }

    /// Records `view` of `scene` into `target`: the depth pass from the
    /// scene's shadow light when the map is needed and what it shows
    /// changed, then `eye` (prepared from `scene` by `renderer`) or the
    /// map's view. Call [`ShadowFrame::submitted`] once the encoder is
    /// submitted, so that the kept map counts as drawn.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        scene: &Scene,
        eye: &PreparedView,
        view: ShadowView,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<&Plan, MultipassError> {
        let prepared = std::time::Instant::now();
        let light = scene
            .shadow
            .ok_or_else(|| GpuError::Misuse { call: "ShadowFrame::encode", rule: "set Scene::shadow first".into() })?;
        let needs_map = view.needs_map(scene);
        if !needs_map {
            self.maps.bind(ctx, renderer, None, None)?;
        }
        let (bias, blur) = map_settings(&light);
        // The depth view shows the depth alone: no moments for it.
        let vsm_blur = blur.filter(|_| view != ShadowView::DepthMap);
        let vsm = vsm_blur.is_some();
        let max = ctx.device.limits().max_texture_dimension_2d;
        if light.size == 0 || light.size > max {
            return Err(MultipassError::from(GpuError::TargetSize { width: light.size, height: light.size, max }));
        }
        if needs_map {
            self.shadow.prepare(ctx, scene, &light.projector, bias, vsm, Some(light.size))?;
        }
        let variant = vsm_blur.map_or(0, |blur| 1 + (u64::from(blur) << 8));
        let key = ShadowPass::content_key(scene, light.projector.view_projection(), bias, light.size, variant);
        let mut g = FrameGraph::new();
        let screen =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        let size = light.size;
        let map = needs_map.then(|| g.persistent("shadow map", TextureDesc::d2(size, size, DEPTH_FORMAT), key));
        let moments = (needs_map && vsm)
            .then(|| g.persistent("shadow moments", TextureDesc::d2(size, size, MOMENTS_FORMAT), key));
        // The passes run one after the other; each borrows what it needs in turn.
        let timer = RefCell::new(timer);
        let shared = RefCell::new((renderer, &mut self.maps));
        let (shadow, depth_view, shared, timers) = (&self.shadow, &self.depth_view, &shared, &timer);
        if let Some(map) = map {
            let mut pass = g.pass("shadow map").write(map, Sub::All, Access::Depth);
            if let Some(moments) = moments {
                // The blur reads it too; the eye pass's read gives it that usage.
                pass = pass.write(moments, Sub::All, Access::Color);
            }
            pass.record(move |pc| {
                let depth = pc.view(map, Sub::All)?.clone();
                let moments =
                    moments.map(|m| Ok::<_, GraphError>((pc.texture(m)?.clone(), pc.view(m, Sub::All)?.clone())));
                let (renderer, maps) = &mut *shared.borrow_mut();
                let mut timer = timers.borrow_mut();
                let writes = timer.pass("shadow map");
                let blur = vsm_blur.unwrap_or(0);
                maps.encode(ctx, pc.encoder, shadow, scene, renderer, &depth, moments.transpose()?, blur, writes)?;
                Ok(())
            });
        }
        if view == ShadowView::DepthMap {
            let map = map.expect("the depth view declares the map");
            let lens = depth_lens(&light);
            g.pass("depth view").read(map, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color).record(
                move |pc| {
                    let map = pc.view(map, Sub::All)?.clone();
                    let mut timer = timers.borrow_mut();
                    let side = target.size.0.min(target.size.1);
                    depth_view.encode(ctx, pc.encoder, &map, lens, target.color, side, timer.pass("depth view"));
                    Ok(())
                },
            );
        } else {
            let msaa = Multisampled::declare(&mut g, "eye", target.size, target.format, target.samples);
            let mut pass = g.pass("eye");
            for id in map.into_iter().chain(moments) {
                pass = pass.read(id, Sub::All, Access::Sampled);
            }
            // The eye pass draws at the samples `eye` was prepared for
            // (`ForwardRenderer::set_samples`), resolved into the screen.
            let pass = match msaa {
                Some(m) => pass.write(m.color, Sub::All, Access::Color).write(m.depth, Sub::All, Access::Depth),
                None => pass.write(screen, Sub::All, Access::Color),
            };
            pass.record(move |pc| {
                let sampled =
                    |id| -> Result<_, GraphError> { Ok((pc.texture(id)?.clone(), pc.view(id, Sub::All)?.clone())) };
                let (map, moments) = (map.map(sampled).transpose()?, moments.map(sampled).transpose()?);
                let (renderer, maps) = &mut *shared.borrow_mut();
                maps.bind(ctx, renderer, map, moments)?;
                let mut writes = timers.borrow_mut();
                match msaa {
                    Some(m) => {
                        let (color, depth) = (pc.view(m.color, Sub::All)?.clone(), pc.view(m.depth, Sub::All)?.clone());
                        renderer.encode(eye, pc.encoder, &color, &depth, writes.pass("eye"))?;
                    }
                    None => renderer.encode(eye, pc.encoder, target.color, target.depth, writes.pass("eye"))?,
                }
                Ok(())
            });
            if let Some(m) = msaa {
                m.resolve(&mut g, RESOLVE_PASS, screen, Sub::All, timers);
            }
        }
        let plan = run_graph(&mut self.executor, g, ctx, encoder, (&timer, &Apart::default()), prepared)?;
        if needs_map && plan.passes[0].status == PassStatus::Run {
            self.map_draws += 1;
        }
        self.frames += 1;
        Ok(self.last_plan.insert(plan))
    }

    /// How often the depth pass ran.
    pub fn report(&self) -> String {
        format!("the depth pass ran in {} of {} frames", self.map_draws, self.frames)
    }

    /// Tells the graph that the last recorded frame was submitted: only then
    /// does the kept map count as holding what its key says.
    pub fn submitted(&mut self) {
        self.executor.submitted();
    }
}

/// The depth view's lens: near, far and whether depth is perspective.
fn depth_lens(light: &ShadowLight) -> (f32, f32, bool) {
    let (near, far) = light.projector.lens().depth_range();
    (near, far, matches!(light.projector.lens(), Lens::Perspective { .. }))
}
