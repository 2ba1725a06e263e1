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

use crate::view::KnobTexture;
use crate::{Demo, DemoError, Frame, KnobSpec, Knobs, Orbit, ProjectorDemo};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, ShadowFrame, ShadowView, TextureSlot, wgpu};
use lucent_light::{Material, Model, SHADOWED_VISIBILITY};
use lucent_projector::{Projector, ProjectorError};
use lucent_scene::{Camera, Mesh, Object, Scene, ShadowBias, ShadowFilter, ShadowLight, Slide, WorldLight};
use lucent_texture::SamplerPreset;

/// Where the spot light aims.
pub const SHADOW_TARGET: Vec3 = Vec3::new(0.0, 0.3, 0.0);
/// The light's azimuth about the vertical, radians (its elevation and
/// distance are knobs).
const LIGHT_AZIMUTH: f32 = 2.5;
/// The original's fixed frustum depths.
pub const FIXED_NEAR: f32 = 0.5;
/// See [`FIXED_NEAR`].
pub const FIXED_FAR: f32 = 5.0;

/// The spot-lit scene and its shadow-mapped frame.
pub struct HwShadowMap {
    renderer: ForwardRenderer,
    scene: Scene,
    /// The depth pass, the map it keeps and the eye pass.
    pub frame: ShadowFrame,
    knobs: Knobs,
    /// The slide for the `slide` knob, made again when it changes.
    slide: KnobTexture<&'static str>,
}

impl HwShadowMap {
    /// The `filter` knob's choices ("pcf5" is 5x5 PCF).
    pub const FILTERS: [&str; 7] = ["none", "hardware", "pcf3", "pcf5", "pcf7", "pcss", "vsm"];
    /// The `bias` knob's choices.
    pub const BIASES: [&str; 4] = ["constant", "slope", "normal_offset", "adaptive"];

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
        // Straight down, the up vector must not be the view direction.
        let up = if knobs.float("elevation") > 89.0 { Vec3::Z } else { Vec3::Y };
        let (position, fov) = (Self::light_position(knobs), (knobs.float("fov") as f32).to_radians());
        let fail = |e: ProjectorError| DemoError::Usage(format!("{e} (knobs elevation, distance, fov, fit)"));
        let spot =
            Projector::perspective(position, SHADOW_TARGET, up, fov, 1.0, FIXED_NEAR, FIXED_FAR).map_err(fail)?;
        let fitted = || spot.with_fitted_depth(&scene.world_vertices()).map_err(fail);
        match knobs.choice("fit") {
            "fixed" => Ok(spot),
            "ratio" => fitted()?.with_depth_ratio(knobs.float("far_over_near") as f32).map_err(fail),
            _ => fitted(),
        }
    }

    /// The [`ShadowLight`] the knobs describe for `scene`: each filter
    /// and bias scheme with the amounts it reads.
    pub fn shadow_light(knobs: &Knobs, scene: &Scene) -> Result<ShadowLight, DemoError> {
        let filter = match knobs.choice("filter") {
            "none" => ShadowFilter::Nearest,
            "hardware" => ShadowFilter::Hardware,
            "pcf3" => ShadowFilter::Pcf { taps: 3 },
            "pcf5" => ShadowFilter::Pcf { taps: 5 },
            "pcf7" => ShadowFilter::Pcf { taps: 7 },
            "pcss" => ShadowFilter::Pcss { light_radius: knobs.float("light_radius") },
            _ => ShadowFilter::Vsm { blur: knobs.int("vsm_blur") as u32, bleed_reduction: knobs.float("vsm_bleed") },
        };
        let bias = match knobs.choice("bias") {
            "constant" => ShadowBias::Constant(knobs.float("constant_bias")),
            "slope" => ShadowBias::Slope {
                units: knobs.int("slope_units") as i32,
                slope_scale: knobs.float("slope_scale") as f32,
            },
            "normal_offset" => ShadowBias::NormalOffset(knobs.float("normal_offset")),
            _ => ShadowBias::Adaptive(knobs.float("adaptive_epsilon")),
        };
        let (projector, size) = (Self::projector(knobs, scene)?, knobs.int("map_size") as u32);
        Ok(ShadowLight { projector, size, filter, bias, depth_test: knobs.choice("view") != "camera" })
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
            scene.objects.push(Object::lit(mesh, transform, Model::Shadowed, material));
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
        crate::knob_table! {
            int map_size(64, 4096, 1024) "shadow map texels per side";
            choice filter(&Self::FILTERS, 2) "none (one texel), hardware 2x2 compare, NxN PCF, PCSS sized by the light's radius, or VSM (prefiltered moments)";
            choice bias(&Self::BIASES, 1) "constant (world units), slope (the hardware's polygon offset), normal_offset (texels), adaptive (receiver plane)";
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

    const QUALITY: Option<crate::Quality> = Some(crate::SHADOW_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let (renderer, scene, frame) =
            (ForwardRenderer::new(ctx, format), Self::scene(knobs)?, ShadowFrame::new(ctx, format)?);
        Ok(Self { renderer, scene, frame, knobs: knobs.clone(), slide: KnobTexture::new(TextureSlot::Albedo) })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let camera = self.scene.camera;
        self.scene = Self::scene(knobs)?;
        self.scene.camera = camera;
        self.knobs = knobs.clone();
        Ok(())
    }

    fn submitted(&mut self) {
        self.frame.submitted();
    }

    fn passes(&self) -> Vec<&'static str> {
        self.view().passes(&self.scene)
    }

    fn report(&self) -> Option<String> {
        Some(self.frame.report())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        let (light, size) = (self.scene.shadow.expect("the scene has its shadow light"), self.knobs.int("map_size"));
        let max = ctx.device.limits().max_texture_dimension_2d;
        if size > i64::from(max) {
            return Err(DemoError::Usage(format!("knob map_size = {size} exceeds this device's {max}; lower it")));
        }
        let from_light = self.knobs.choice("view") == "light";
        self.scene.camera = if from_light { Camera::at_projector(&light.projector, target.aspect()) } else { *camera };
        let eye = self.renderer.prepare(ctx, &self.scene)?;
        let slide = self.knobs.choice("slide");
        if slide != "none" {
            self.slide.bind(ctx, &mut self.renderer, &slide, |name| {
                Ok(GpuTexture::from_texture2d(ctx, &ProjectorDemo::slide(name)?, &SamplerPreset::LINEAR_CLAMP)?)
            })?;
        }
        let view = self.view();
        self.frame.encode(ctx, &mut self.renderer, &self.scene, &eye, view, target, encoder, timer)?;
        Ok(())
    }
}

impl HwShadowMap {
    /// What the `view` knob shows of the frame (the light's view and the
    /// visibility alone are views of the scene too).
    fn view(&self) -> ShadowView {
        use ShadowView::{DepthMap, Shadowed, Unshadowed};
        [Shadowed, Unshadowed, Unshadowed, DepthMap, Shadowed][self.knobs.choice_index("view")]
    }
}
