//! The `hwshadowmap` demo (9.ogl.hwshadowmap): a spot light that casts
//! shadows through a depth map drawn from it, and may also project a slide
//! through the same projector matrix.
//!
//! Two passes, planned by lucent-graph: the depth-only pass from the light
//! into a persistent map keyed by what it shows (redrawn only when the
//! light, a caster, the bias or the size changed), then the eye pass, whose
//! `Shadowed` model compares depths through a comparison sampler. Views
//! that need no map (the unshadowed camera, the light's own view) do not
//! declare it, so the depth pass does not run for them.

use crate::{Demo, DemoError, FrameTarget, KnobSpec, Knobs, Orbit, ProjectorDemo, QualitySpace};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{
    DEPTH_FORMAT, DepthBias, DepthMapView, ForwardRenderer, GpuContext, GpuTexture, PassTimer, ShadowMaps, ShadowPass,
    TextureSlot, wgpu,
};
use lucent_graph::{Access, Executor, FrameGraph, PassStatus, Plan, Sub, TextureDesc};
use lucent_light::{
    Material, Model, SHADOW_BIAS_ADAPTIVE, SHADOW_BIAS_CONSTANT, SHADOW_BIAS_NORMAL_OFFSET, SHADOW_BIAS_SLOPE,
    SHADOW_FILTER_HARDWARE, SHADOW_FILTER_NONE, SHADOW_FILTER_PCF, SHADOW_FILTER_PCSS, SHADOW_FILTER_VSM,
    SHADOWED_VISIBILITY,
};
use lucent_projector::{Lens, Projector};
use lucent_scene::{Camera, Mesh, Object, Scene, ShadowLight, Slide, Surface, WorldLight};
use lucent_texture::SamplerPreset;
use std::cell::RefCell;

/// Where the spot light aims.
pub const SHADOW_TARGET: Vec3 = Vec3::new(0.0, 0.3, 0.0);
/// The light's azimuth about the vertical, radians (its elevation and
/// distance are knobs).
const LIGHT_AZIMUTH: f32 = 2.5;
/// The original's fixed frustum depths.
pub const FIXED_NEAR: f32 = 0.5;
/// See [`FIXED_NEAR`].
pub const FIXED_FAR: f32 = 5.0;

/// The spot-lit scene, its depth pass and its views.
pub struct HwShadowMap {
    renderer: ForwardRenderer,
    scene: Scene,
    shadow: ShadowPass,
    depth_view: DepthMapView,
    executor: Executor,
    /// The map and moments as the eye pass reads them, bound once.
    maps: ShadowMaps,
    knobs: Knobs,
    /// The slide uploaded for the `slide` knob, re-uploaded when it changes.
    slide: Option<(GpuTexture, &'static str)>,
    /// How many frames drew the depth pass.
    pub shadow_draws: u64,
    frames: u64,
    /// The plan of the last frame (what ran, what was skipped or culled).
    pub last_plan: Option<Plan>,
}

/// The filter knob's choices and their `(filter, kernel)`.
pub const FILTERS: [(&str, u32, u32); 7] = [
    ("none", SHADOW_FILTER_NONE, 1),
    ("hardware", SHADOW_FILTER_HARDWARE, 1),
    ("pcf3", SHADOW_FILTER_PCF, 3),
    ("pcf5", SHADOW_FILTER_PCF, 5),
    ("pcf7", SHADOW_FILTER_PCF, 7),
    ("pcss", SHADOW_FILTER_PCSS, 7),
    ("vsm", SHADOW_FILTER_VSM, 1),
];

/// The bias knob's choices and their schemes.
pub const BIASES: [(&str, u32); 4] = [
    ("constant", SHADOW_BIAS_CONSTANT),
    ("slope", SHADOW_BIAS_SLOPE),
    ("normal_offset", SHADOW_BIAS_NORMAL_OFFSET),
    ("adaptive", SHADOW_BIAS_ADAPTIVE),
];

impl HwShadowMap {
    /// The light's position for the `elevation` (degrees) and `distance` knobs.
    pub fn light_position(knobs: &Knobs) -> Vec3 {
        let elevation = (knobs.float("elevation") as f32).to_radians();
        let distance = knobs.float("distance") as f32;
        let horizontal = Vec3::new(LIGHT_AZIMUTH.cos(), 0.0, LIGHT_AZIMUTH.sin());
        SHADOW_TARGET + (horizontal * elevation.cos() + Vec3::Y * elevation.sin()) * distance
    }

    /// The light's projector: a square spot of the `fov` knob aimed at the
    /// scene, its near and far fitted to the scene's vertices, the
    /// original's fixed 0.5 and 5, or (`fit=ratio`) the fitted far with the
    /// near plane pulled in to far / `far_over_near`, which spends the depth
    /// buffer's precision near the light where nothing is.
    pub fn projector(knobs: &Knobs, scene: &Scene) -> Result<Projector, DemoError> {
        let position = Self::light_position(knobs);
        // Straight down, the up vector must not be the view direction.
        let up = if knobs.float("elevation") > 89.0 { Vec3::Z } else { Vec3::Y };
        let fov = (knobs.float("fov") as f32).to_radians();
        let fail = |e: lucent_projector::ProjectorError| {
            DemoError::Usage(format!("{e} (knobs elevation, distance, fov, fit)"))
        };
        let spot =
            Projector::perspective(position, SHADOW_TARGET, up, fov, 1.0, FIXED_NEAR, FIXED_FAR).map_err(fail)?;
        if knobs.choice("fit") == "fixed" {
            return Ok(spot);
        }
        let fitted = spot.with_fitted_depth(&scene.world_vertices()).map_err(fail)?;
        if knobs.choice("fit") == "ratio" {
            let (_, far) = fitted.lens().depth_range();
            let near = far / knobs.float("far_over_near") as f32;
            return Projector::perspective(position, SHADOW_TARGET, up, fov, 1.0, near, far).map_err(fail);
        }
        Ok(fitted)
    }

    /// The [`ShadowLight`] the knobs describe for `scene`.
    pub fn shadow_light(knobs: &Knobs, scene: &Scene) -> Result<ShadowLight, DemoError> {
        let (_, filter, kernel) = FILTERS.iter().find(|f| f.0 == knobs.choice("filter")).copied().expect("a choice");
        let (_, scheme) = BIASES.iter().find(|b| b.0 == knobs.choice("bias")).copied().expect("a choice");
        let bias = match scheme {
            SHADOW_BIAS_CONSTANT => knobs.float("constant_bias"),
            SHADOW_BIAS_NORMAL_OFFSET => knobs.float("normal_offset"),
            SHADOW_BIAS_ADAPTIVE => knobs.float("adaptive_epsilon"),
            _ => 0.0,
        };
        Ok(ShadowLight {
            projector: Self::projector(knobs, scene)?,
            size: knobs.int("map_size") as u32,
            filter,
            kernel,
            scheme,
            bias,
            light_radius: knobs.float("light_radius"),
            depth_test: knobs.choice("view") != "camera",
            bleed_reduction: knobs.float("vsm_bleed"),
        })
    }

    /// The hardware bias the map is drawn with: the `slope` scheme's
    /// polygon offset, none for the others (they bias in the lookup).
    pub fn depth_bias(knobs: &Knobs) -> DepthBias {
        if knobs.choice("bias") == "slope" {
            DepthBias { constant: knobs.int("slope_units") as i32, slope_scale: knobs.float("slope_scale") as f32 }
        } else {
            DepthBias::NONE
        }
    }

    /// A floor, a box standing on it, a sphere and a floating torus, all
    /// `Shadowed`, lit by the spot light (the first light) and a dim ambient.
    /// Without the `slide` knob's `none`, the spot projects that slide.
    pub fn scene(knobs: &Knobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(4.5, 4.0, 5.5), Vec3::new(0.0, 0.4, 0.0), 1.0));
        let floor = scene.add_mesh(Mesh::plane(8.0, 8.0, 1));
        let cube = scene.add_mesh(Mesh::cube(1.0));
        let sphere = scene.add_mesh(Mesh::sphere(0.5, 40, 20));
        let torus = scene.add_mesh(Mesh::torus(0.45, 0.12, 48, 16));
        let view_only = if knobs.choice("view") == "visibility" { SHADOWED_VISIBILITY } else { 0 };
        let objects = [
            (floor, Mat4::IDENTITY, DVec3::splat(0.85)),
            (cube, Mat4::from_translation(Vec3::new(-0.3, 0.5, 0.4)), DVec3::new(0.85, 0.6, 0.45)),
            (sphere, Mat4::from_translation(Vec3::new(1.1, 0.5, -0.6)), DVec3::new(0.5, 0.7, 0.9)),
            (
                torus,
                Mat4::from_translation(Vec3::new(0.2, 1.6, -0.9)) * Mat4::from_rotation_x(1.2),
                DVec3::new(0.6, 0.85, 0.5),
            ),
        ];
        // Every mesh is added whatever `casters` says, so a renderer that saw
        // one scene keeps the same mesh indices for the other.
        let kept = if knobs.choice("casters") == "none" { 1 } else { objects.len() };
        for (mesh, transform, color) in objects.into_iter().take(kept) {
            let material = Material::matte(color).with_options([view_only, 0, 0, 0]);
            scene.objects.push(Object { mesh, transform, model: Model::Shadowed, material, surface: Surface::Lit });
        }
        scene.lights.push(WorldLight::point(Self::light_position(knobs), Vec3::splat(1.0)));
        scene.ambient = Vec3::splat(0.12);
        scene.shadow = Some(Self::shadow_light(knobs, &scene)?);
        scene.slide = (knobs.choice("slide") != "none")
            .then(|| scene.shadow.map(|s| Slide { projector: s.projector, reject_behind: true }))
            .flatten();
        Ok(scene)
    }
}

impl Demo for HwShadowMap {
    const NAME: &'static str = "hwshadowmap";

    fn knob_specs() -> Vec<KnobSpec> {
        const FILTER_NAMES: [&str; FILTERS.len()] = {
            let mut names = [""; FILTERS.len()];
            let mut i = 0;
            while i < FILTERS.len() {
                names[i] = FILTERS[i].0;
                i += 1;
            }
            names
        };
        const BIAS_NAMES: [&str; BIASES.len()] = {
            let mut names = [""; BIASES.len()];
            let mut i = 0;
            while i < BIASES.len() {
                names[i] = BIASES[i].0;
                i += 1;
            }
            names
        };
        crate::knob_table! {
            int map_size(64, 4096, 1024) "shadow map texels per side";
            choice filter(&FILTER_NAMES, 2) "none (one texel), hardware 2x2 compare, NxN PCF, PCSS sized by the light's radius, or VSM (prefiltered moments)";
            choice bias(&BIAS_NAMES, 1) "constant (world units), slope (the hardware's polygon offset), normal_offset (texels), adaptive (receiver plane)";
            float constant_bias(0.0, 1.0, 0.005, 0.05) "the constant scheme's offset towards the light, world units";
            float slope_scale(0.0, 20.0, 0.5, 2.5) "the slope scheme's factor on the depth slope per texel";
            int slope_units(0, 100_000, 10) "the slope scheme's constant, in the depth format's smallest steps";
            float normal_offset(0.0, 8.0, 0.25, 1.5) "the normal_offset scheme's offset along the normal, texels";
            float adaptive_epsilon(0.0, 0.2, 0.001, 0.01) "the adaptive scheme's margin, world units";
            int vsm_blur(0, 8, 2) "VSM: the moments' box blur radius in texels (0: only the bilinear fetch)";
            float vsm_bleed(0.0, 0.9, 0.05, 0.2) "VSM: the part of Chebyshev's bound cut away as light bleeding (0 none; more darkens penumbrae)";
            float light_radius(0.0, 1.0, 0.05, 0.15) "PCSS: the spot light's radius, world units (the area light it stands for)";
            float elevation(2.0, 90.0, 1.0, 55.0) "the light's elevation above the floor, degrees";
            float distance(2.0, 12.0, 0.25, 5.0) "the light's distance from the scene's centre";
            float fov(10.0, 120.0, 5.0, 70.0) "the spot light's field of view, degrees";
            choice fit(&["fitted", "fixed", "ratio"], 0) "near and far fitted to the scene, the original's fixed 0.5 and 5, or the fitted far over far_over_near";
            float far_over_near(2.0, 1e6, 10.0, 1000.0) "fit=ratio: far / near of the light's frustum";
            choice view(&["shadowed", "camera", "light", "depth", "visibility"], 0) "camera (no shadows), shadowed, the light's view, the depth map, or the visibility alone";
            choice slide(&["none", "checker", "grid"], 0) "a slide the spot light projects, or none";
            choice casters(&["objects", "none"], 0) "the cube, sphere and torus over the floor, or the floor alone (nothing to cast a shadow: no shadow pass)";
        }
    }

    fn initial_view() -> Orbit {
        Orbit { target: Vec3::new(0.0, 0.4, 0.0), yaw: 0.7, pitch: 0.55, distance: 8.5, ..Orbit::default() }
    }

    /// Map size, filter and bias scheme: the hard-shadow chart's settings.
    fn quality_space(_knobs: &Knobs) -> Option<QualitySpace> {
        let mut candidates = Vec::new();
        for bias in ["slope", "adaptive"] {
            for size in [256, 512, 1024, 2048] {
                for filter in ["none", "hardware", "pcf3", "pcf5", "vsm"] {
                    candidates.push(vec![
                        format!("map_size={size}"),
                        format!("filter={filter}"),
                        format!("bias={bias}"),
                    ]);
                }
            }
        }
        Some(QualitySpace { candidates, error: "the fraction of lit receivers in the wrong shadow state" })
    }

    fn quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
        crate::wrong_shadow_fractions(ctx, base, candidates)
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        Ok(Self {
            renderer: ForwardRenderer::new(ctx, format),
            scene: Self::scene(knobs)?,
            shadow: ShadowPass::new(ctx),
            depth_view: DepthMapView::new(ctx, format)?,
            executor: Executor::new(),
            maps: ShadowMaps::new(ctx)?,
            knobs: knobs.clone(),
            slide: None,
            shadow_draws: 0,
            frames: 0,
            last_plan: None,
        })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let camera = self.scene.camera;
        self.scene = Self::scene(knobs)?;
        self.scene.camera = camera;
        self.knobs = knobs.clone();
        Ok(())
    }

    fn submitted(&mut self) {
        self.executor.submitted();
    }

    fn passes(&self) -> Vec<&'static str> {
        match self.knobs.choice("view") {
            "camera" | "light" => vec!["eye"],
            "depth" => vec!["shadow map", "depth view"],
            _ if !self.scene.may_cast_shadows() => vec!["eye"],
            _ => vec!["shadow map", "eye"],
        }
    }

    fn report(&self) -> Option<String> {
        Some(format!("the depth pass ran in {} of {} frames", self.shadow_draws, self.frames))
    }

    fn render(
        &mut self,
        ctx: &GpuContext,
        camera: &Camera,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<(), DemoError> {
        let view = self.knobs.choice("view");
        let light = self.scene.shadow.expect("the scene has its shadow light");
        self.scene.camera =
            if view == "light" { Camera::at_projector(&light.projector, target.aspect()) } else { *camera };
        let eye_view = self.renderer.prepare(ctx, &self.scene)?;
        let wanted = self.knobs.choice("slide");
        if wanted != "none" && self.slide.as_ref().is_none_or(|(_, made)| *made != wanted) {
            let texture =
                GpuTexture::from_texture2d(ctx, &ProjectorDemo::slide(wanted)?, &SamplerPreset::LINEAR_CLAMP)?;
            for i in 0..self.scene.objects.len() {
                self.renderer.set_texture(ctx, i, TextureSlot::Albedo, &texture)?;
            }
            self.slide = Some((texture, wanted));
        }
        let light_vp = light.projector.view_projection();
        let bias = Self::depth_bias(&self.knobs);
        // The depth view shows the map whatever it holds; the lit views need
        // it only if something can cast a shadow (not a floor on its own).
        let needs_map = match view {
            "depth" => true,
            "shadowed" | "visibility" => self.scene.may_cast_shadows(),
            _ => false,
        };
        if !needs_map {
            self.maps.bind(ctx, &mut self.renderer, None, None)?;
        }
        let vsm = light.filter == SHADOW_FILTER_VSM && view != "depth";
        let blur = self.knobs.int("vsm_blur") as u32;
        if needs_map {
            self.shadow.prepare(ctx, &self.scene, &light.projector, bias, vsm)?;
        }
        let size = light.size;
        let max = ctx.device.limits().max_texture_dimension_2d;
        if size > max {
            return Err(DemoError::Usage(format!("knob map_size = {size} exceeds this device's {max}; lower it")));
        }
        let variant = if vsm { 1 + (u64::from(blur) << 8) } else { 0 };
        let key = ShadowPass::content_key(&self.scene, light_vp, bias, size, variant);
        let timer = &RefCell::new(timer);
        // The depth pass reads the renderer's meshes, the eye pass binds the
        // map to it; the graph runs them one after the other.
        let renderer = &RefCell::new(&mut self.renderer);
        let (scene, shadow, depth_view) = (&self.scene, &self.shadow, &self.depth_view);
        let maps = &RefCell::new(&mut self.maps);
        let (near, far) = light.projector.lens().depth_range();
        let perspective = matches!(light.projector.lens(), Lens::Perspective { .. });
        let mut g = FrameGraph::new();
        let screen =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        let map = needs_map.then(|| g.persistent("shadow map", TextureDesc::d2(size, size, DEPTH_FORMAT), key));
        let moments = (needs_map && vsm && view != "depth")
            .then(|| g.persistent("shadow moments", TextureDesc::d2(size, size, lucent_gpu::MOMENTS_FORMAT), key));
        if let Some(map) = map {
            let mut pass = g.pass("shadow map").write(map, Sub::All, Access::Depth);
            if let Some(moments) = moments {
                // The blur reads it too; the eye pass's read gives it that usage.
                pass = pass.write(moments, Sub::All, Access::Color);
            }
            pass.record(move |pc| {
                let depth = pc.view(map, Sub::All)?.clone();
                let moments = match moments {
                    Some(m) => Some((pc.texture(m)?.clone(), pc.view(m, Sub::All)?.clone())),
                    None => None,
                };
                let mut t = timer.borrow_mut();
                let writes = t.pass("shadow map");
                maps.borrow_mut().encode(
                    ctx,
                    pc.encoder,
                    shadow,
                    scene,
                    &renderer.borrow(),
                    &depth,
                    moments,
                    blur,
                    writes,
                )?;
                Ok(())
            });
        }
        if view == "depth" {
            let map = map.expect("declared for the depth view");
            g.pass("depth view").read(map, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color).record(
                move |pc| {
                    let view = pc.view(map, Sub::All)?.clone();
                    let mut t = timer.borrow_mut();
                    let side = target.size.0.min(target.size.1);
                    depth_view.encode(
                        ctx,
                        pc.encoder,
                        &view,
                        (near, far, perspective),
                        target.color,
                        side,
                        t.pass("depth view"),
                    );
                    Ok(())
                },
            );
        } else {
            let mut eye = g.pass("eye");
            if let Some(map) = map {
                eye = eye.read(map, Sub::All, Access::Sampled);
            }
            if let Some(moments) = moments {
                eye = eye.read(moments, Sub::All, Access::Sampled);
            }
            eye.write(screen, Sub::All, Access::Color).record(move |pc| {
                let mut renderer = renderer.borrow_mut();
                let sampled = |id| -> Result<_, lucent_graph::GraphError> {
                    Ok((pc.texture(id)?.clone(), pc.view(id, Sub::All)?.clone()))
                };
                let (map, moments) = (map.map(sampled).transpose()?, moments.map(sampled).transpose()?);
                maps.borrow_mut().bind(ctx, &mut renderer, map, moments)?;
                let mut t = timer.borrow_mut();
                renderer.encode(&eye_view, pc.encoder, target.color, target.depth, t.pass("eye"))?;
                Ok(())
            });
        }
        let plan = self.executor.run(g, &ctx.device, &ctx.queue, encoder)?;
        if needs_map && plan.passes[0].status == PassStatus::Run {
            self.shadow_draws += 1;
        }
        self.frames += 1;
        self.last_plan = Some(plan);
        Ok(())
    }
}
