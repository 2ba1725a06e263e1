//! The `dynamicao` demo (9.gl.dynamicao): AO that follows a torus moving over
//! a floor beside a sphere, after one geometry pass: `disc`, Bunnell's
//! elements (GPU Gems 2, ch. 14), or `gtao`, screen-space horizons (see
//! lucent-gpu's `AoMethod`). Both measure what lucent-reference's traced AO
//! does: the cosine-weighted open hemisphere within `max_distance`.

use crate::user_files::ModelFile;
use crate::{Demo, DemoError, Frame, Knobs, Orbit, torus_pose};
use glam::Vec3;
use lucent_ao::DiscParams;
use lucent_gpu::{GpuContext, wgpu};
use lucent_multipass::ao::{AoDetail, AoFrameRecorder, AoMethod, AoSettings};
use lucent_scene::{Camera, Scene};

/// The background, linear.
const SKY: [f32; 3] = [0.55, 0.65, 0.8];

/// The AO demo and its passes.
pub struct DynamicAo {
    scene: Scene,
    torus: usize,
    /// The geometry pass, the AO method's passes and the present pass.
    pub frame: AoFrameRecorder,
    frames: u64,
    knobs: DynamicAoKnobs,
}

impl DynamicAo {
    fn time(&self) -> f32 {
        let t = self.knobs.time as f32;
        if self.knobs.animate { t + self.frames as f32 * 0.05 } else { t }
    }

    /// The walk and the distance the knobs describe.
    pub fn disc_params(knobs: &DynamicAoKnobs) -> DiscParams {
        let opening = if knobs.hierarchy == DiscHierarchy::Flat { 0.0 } else { knobs.opening as f32 };
        DiscParams { opening, max_distance: knobs.max_distance as f32 }
    }

    /// The method the knobs describe.
    pub fn method(knobs: &DynamicAoKnobs) -> AoMethod {
        let (passes, per_vertex) = (knobs.passes, knobs.ao_at == AoAt::Vertex);
        let (slices, steps, denoise) = (knobs.slices, knobs.steps, knobs.denoise);
        match knobs.method {
            AoTechnique::None => AoMethod::None,
            AoTechnique::Gtao => AoMethod::Gtao { slices, steps, denoise },
            AoTechnique::Disc => AoMethod::Disc { passes, per_vertex },
        }
    }
}

crate::knob_choice! {
    /// The `method` knob: how the occlusion is found.
    pub enum AoTechnique { Disc = "disc", Gtao = "gtao", None = "none" }
    /// The `ao_at` knob: where the disc method's last evaluation is made.
    pub enum AoAt { Pixel = "pixel", Vertex = "vertex" }
    /// The `hierarchy` knob: whether far groups of elements are one disc.
    pub enum DiscHierarchy { Tree = "tree", Flat = "flat" }
    /// The `view` knob: the lit image or the occlusion alone.
    pub enum AoView { Image = "image", Ao = "ao" }
}

crate::knob_table! {
    /// The `dynamicao` demo's knobs.
    pub struct DynamicAoKnobs {
        choice method: AoTechnique(Disc) "disc (Bunnell's elements, follows off-screen geometry), gtao (screen-space horizons), or none (no occlusion: the baseline)";
        int passes: u32(1, 3, 2) "disc: evaluations, 1 plain, 2 weighted by the first (the chapter's), 3";
        choice ao_at: AoAt(Pixel) "disc: the last evaluation per pixel (a gather each), or per vertex and interpolated (the chapter's cheap final step)";
        choice hierarchy: DiscHierarchy(Tree) "disc: far groups of elements as one disc (tree) or every element (flat)";
        float opening(0.5, 16.0, 0.5, 2.0) "disc tree: a group is one disc beyond this many radii";
        int detail: u32(1, 6, 2) "disc elements: tessellation level (about 800 elements times its square)";
        int slices: u32(1, 16, 4) "gtao: screen directions per pixel";
        int steps: u32(1, 32, 8) "gtao: depth samples per direction and side";
        boolean denoise(true) "gtao: average the 4x4 noise pattern (edge-aware)";
        float max_distance(0.05, 5.0, 0.05, 0.5) "occluders farther than this do not count, metres";
        float lod_px(0.0, 4.0, 0.25, 0.5) "a model's level of detail drawn: the coarsest within this many pixels of the full mesh (0: every triangle)";
        float elements_px(0.0, 16.0, 0.5, 4.0) "disc: a model's level of detail made elements, within this many pixels of the full mesh (0: every vertex; per vertex: lod_px's)";
        choice view: AoView(Image) "the ambient-lit image, or the AO alone";
        float time(0.0, 100.0, 0.1, 2.0) "the torus's time, seconds";
        boolean animate(true) "move the torus each frame";
        knobs model: ModelFile "a user's model in place of the sphere and the torus";
    }
}

impl Demo for DynamicAo {
    const NAME: &'static str = "dynamicao";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::dynamic_ao);

    type Knobs = DynamicAoKnobs;

    // Multisampled: the G-buffer and the AO passes stay single-sample and
    // the present pass draws the objects again at `msaa` samples, resolved
    // into the screen (lucent-multipass's ao/present.rs says why).

    fn initial_view() -> Orbit {
        Orbit { target: Vec3::new(-0.1, 0.1, 0.0), yaw: 0.25, pitch: 0.7, distance: 3.0, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::AO_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: DynamicAoKnobs = knobs.typed();
        let scene = Self::scene_for(&knobs)?;
        let frame = AoFrameRecorder::new(ctx, format)?;
        Ok(Self { torus: scene.objects.len() - 1, scene, frame, frames: 0, knobs })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: DynamicAoKnobs = knobs.typed();
        Self::disc_params(&knobs)
            .validate()
            .map_err(|e| DemoError::Usage(format!("{e} (knobs opening, max_distance)")))?;
        if knobs.detail != self.knobs.detail {
            let camera = self.scene.camera;
            self.scene = Self::scene_for(&knobs)?;
            self.scene.camera = camera;
        }
        self.knobs = knobs;
        Ok(())
    }

    fn passes(&self) -> Vec<&'static str> {
        Self::method(&self.knobs).passes()
    }

    fn animating(&self) -> bool {
        self.knobs.animate
    }

    fn pass_states(&self) -> Option<Vec<crate::PlannedPass>> {
        Some(self.frame.pass_states(&Self::method(&self.knobs)))
    }

    fn report(&self) -> Option<String> {
        (self.knobs.method == AoTechnique::Disc).then(|| self.frame.report())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.scene.objects[self.torus].transform = torus_pose(self.time());
        self.frames += 1;
        self.scene.camera = *camera;
        let (method, params) = (Self::method(&self.knobs), Self::disc_params(&self.knobs));
        let settings = AoSettings {
            method,
            params,
            ao_only: self.knobs.view == AoView::Ao,
            background: SKY,
            detail: AoDetail { drawn_px: self.knobs.lod_px as f32, elements_px: self.knobs.elements_px as f32 },
        };
        Ok(self.frame.encode(frame.ctx, &self.scene, &settings, frame.target, frame.encoder, frame.timer)?)
    }
}
