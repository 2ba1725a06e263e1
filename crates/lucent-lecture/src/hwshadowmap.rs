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

use crate::projector::Pattern;
use crate::user_files::ModelFile;
use crate::view::KnobTexture;
use crate::{Demo, DemoError, Frame, Knobs, Orbit, ProjectorDemo};
use glam::Vec3;
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_multipass::cpu::PREPARE;
use lucent_multipass::shadow::{ShadowFrame, ShadowView};
use lucent_scene::{Camera, Scene};
use lucent_texture::SamplerPreset;

/// The spot-lit scene and its shadow-mapped frame.
pub struct HwShadowMap {
    renderer: ForwardRenderer,
    scene: Scene,
    /// The depth pass, the map it keeps and the eye pass.
    pub frame: ShadowFrame,
    knobs: HwShadowMapKnobs,
    /// The slide for the `slide` knob, made again when it changes.
    slide: KnobTexture<Pattern>,
}

crate::knob_choice! {
    /// The `filter` knob: how the shadow map is filtered ("pcf5" is 5x5 PCF).
    pub enum ShadowMapFilter {
        None = "none", Hardware = "hardware", Pcf3 = "pcf3", Pcf5 = "pcf5", Pcf7 = "pcf7", Pcss = "pcss", Vsm = "vsm",
    }
    /// The `bias` knob: the scheme that keeps a surface from shadowing itself.
    pub enum ShadowMapBias { Constant = "constant", Slope = "slope", NormalOffset = "normal_offset", Adaptive = "adaptive" }
    /// The `fit` knob: where the light's frustum has its near and far planes.
    pub enum DepthFit { Fitted = "fitted", Fixed = "fixed", Ratio = "ratio" }
    /// The `view` knob: what the demo shows.
    pub enum ShadowMapView {
        Shadowed = "shadowed", Camera = "camera", Light = "light", Depth = "depth", Visibility = "visibility",
    }
    /// The `slide` knob: what the spot light projects.
    pub enum SpotSlide { None = "none", Checker = "checker", Grid = "grid" }
    /// The `casters` knob: whether anything stands over the floor.
    pub enum Casters { Objects = "objects", None = "none" }
}

crate::knob_table! {
    /// The `hwshadowmap` demo's knobs.
    pub struct HwShadowMapKnobs {
        int map_size: u32(64, 4096, 1024) "shadow map texels per side";
        choice filter: ShadowMapFilter(Pcf3) "none (one texel), hardware 2x2 compare, NxN PCF, PCSS sized by the light's radius, or VSM (prefiltered moments)";
        choice bias: ShadowMapBias(Slope) "constant (world units), slope (the hardware's polygon offset), normal_offset (texels), adaptive (receiver plane)";
        float constant_bias(0.0, 1.0, 0.005, 0.05) "the constant scheme's offset towards the light, world units";
        float slope_scale(0.0, 20.0, 0.5, 2.5) "the slope scheme's factor on the depth slope per texel";
        int slope_units: i32(0, 100_000, 10) "the slope scheme's constant, in the depth format's smallest steps";
        float normal_offset(0.0, 8.0, 0.25, 1.5) "the normal_offset scheme's offset along the normal, texels";
        float adaptive_epsilon(0.0, 0.2, 0.001, 0.01) "the adaptive scheme's margin, world units";
        int vsm_blur: u32(0, 8, 2) "VSM: the moments' box blur radius in texels (0: only the bilinear fetch)";
        float vsm_bleed(0.0, 0.9, 0.05, 0.2) "VSM: the part of Chebyshev's bound cut away as light bleeding (0 none; more darkens penumbrae)";
        float light_radius(0.0, 1.0, 0.05, 0.15) "PCSS: the spot light's radius, world units (the area light it stands for)";
        float elevation(2.0, 90.0, 1.0, 55.0) "the light's elevation above the floor, degrees";
        float distance(2.0, 12.0, 0.25, 5.0) "the light's distance from the scene's centre";
        float fov(10.0, 120.0, 5.0, 70.0) "the spot light's field of view, degrees";
        choice fit: DepthFit(Fitted) "near and far fitted to the scene, the original's fixed 0.5 and 5, or the fitted far over far_over_near";
        float far_over_near(2.0, 1e6, 10.0, 1000.0) "fit=ratio: far / near of the light's frustum";
        choice view: ShadowMapView(Shadowed) "camera (no shadows), shadowed, the light's view, the depth map, or the visibility alone";
        choice slide: SpotSlide(None) "a slide the spot light projects, or none";
        choice casters: Casters(Objects) "the cube, sphere and torus over the floor, or the floor alone (nothing to cast a shadow: no shadow pass)";
        knobs model: ModelFile "a user's model in place of the cube, the sphere and the torus";
    }
}

impl Demo for HwShadowMap {
    const NAME: &'static str = "hwshadowmap";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::hwshadowmap);

    type Knobs = HwShadowMapKnobs;

    fn initial_view() -> Orbit {
        Orbit { target: Vec3::new(0.0, 0.4, 0.0), yaw: 0.7, pitch: 0.55, distance: 8.5, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::SHADOW_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: HwShadowMapKnobs = knobs.typed();
        let (renderer, scene, frame) =
            (ForwardRenderer::new(ctx, format), Self::scene(&knobs)?, ShadowFrame::new(ctx, format)?);
        Ok(Self { renderer, scene, frame, knobs, slide: KnobTexture::new(TextureSlot::Albedo) })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: HwShadowMapKnobs = knobs.typed();
        let camera = self.scene.camera;
        self.scene = Self::scene(&knobs)?;
        self.scene.camera = camera;
        self.knobs = knobs;
        Ok(())
    }

    fn submitted(&mut self) {
        self.frame.submitted();
    }

    fn pass_states(&self) -> Option<Vec<crate::PlannedPass>> {
        self.frame.last_plan.as_ref().map(|plan| plan.passes.clone())
    }

    fn passes(&self) -> Vec<&'static str> {
        self.view().passes(&self.scene)
    }

    fn report(&self) -> Option<String> {
        Some(self.frame.report())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        let (light, size) = (self.scene.shadow.expect("the scene has its shadow light"), self.knobs.map_size);
        let max = ctx.device.limits().max_texture_dimension_2d;
        if size > max {
            return Err(DemoError::Usage(format!("knob map_size = {size} exceeds this device's {max}; lower it")));
        }
        let from_light = self.knobs.view == ShadowMapView::Light;
        self.scene.camera = if from_light { Camera::at_projector(&light.projector, target.aspect()) } else { *camera };
        // The eye pass is multisampled; the shadow map's depth pass never is.
        self.renderer.set_samples(target.samples);
        // The eye view's uniforms and level of detail: CPU work of the
        // frame's preparation, with the shadow frame's own.
        let (renderer, scene) = (&mut self.renderer, &self.scene);
        let eye = timer.time_cpu(PREPARE, || renderer.prepare_at(ctx, scene, target.size.1))?;
        if let Some(pattern) = self.knobs.slide.pattern() {
            self.slide.bind(ctx, &mut self.renderer, &pattern, |&pattern| {
                Ok(GpuTexture::from_texture2d(ctx, &ProjectorDemo::pattern(pattern)?, &SamplerPreset::LINEAR_CLAMP)?)
            })?;
        }
        let view = self.view();
        self.frame.encode(ctx, &mut self.renderer, &self.scene, &eye, view, target, encoder, timer)?;
        Ok(())
    }
}

impl SpotSlide {
    /// The pattern the spot light projects, if any.
    fn pattern(self) -> Option<Pattern> {
        match self {
            SpotSlide::None => None,
            SpotSlide::Checker => Some(Pattern::Checker),
            SpotSlide::Grid => Some(Pattern::Grid),
        }
    }
}

impl HwShadowMap {
    /// What the `view` knob shows of the frame (the light's view and the
    /// visibility alone are views of the scene too).
    fn view(&self) -> ShadowView {
        use ShadowView::{DepthMap, Shadowed, Unshadowed};
        match self.knobs.view {
            ShadowMapView::Shadowed | ShadowMapView::Visibility => Shadowed,
            ShadowMapView::Camera | ShadowMapView::Light => Unshadowed,
            ShadowMapView::Depth => DepthMap,
        }
    }
}
