//! The ground truth of a view, traced while a window runs: what a demo's
//! [`crate::Demo::TRUTH`] hands the window, which traces it pass by pass on
//! worker threads and compares each pass's image with the GPU's.

use crate::{DemoError, Orbit};
use lucent_reference::{Environment, Image, RenderSettings, Uniform, glam::DVec3};
use lucent_scene::Scene;

/// One pass of a truth: the `k`-th (from 0) of its passes, as linear RGB.
type Pass = Box<dyn FnMut(u32) -> Result<Image, DemoError> + Send>;

/// A ground truth of one view, traced in passes whose images average to it.
pub struct Truth {
    /// What it is, for the overlay ("lucent-reference: ...").
    pub name: String,
    /// Knob assignments the GPU image it is compared with is drawn with,
    /// over the view's own (`view=visibility` where the truth is the light's
    /// visibility, not the shaded image).
    pub gpu_sets: Vec<String>,
    /// How many passes make it; each pass's image is one more equal share
    /// of the average.
    pub passes: u32,
    trace: Pass,
}

/// What a traced truth's models read as the object's textures.
pub enum Albedo {
    /// White: the models that read none.
    White,
    /// An image with the sampler the demo binds it with.
    Texture(lucent_texture::Texture2d, lucent_texture::SamplerPreset),
    /// A generated table (a lookup the demo uploads as its texture).
    Table(lucent_light::Lut2d),
    /// An image and a tangent-space normal map, both read with one sampler.
    Mapped {
        /// The object's texture.
        albedo: lucent_texture::Texture2d,
        /// Its normal map (linear).
        normals: lucent_texture::Texture2d,
        /// The sampler the demo binds both with.
        preset: lucent_texture::SamplerPreset,
    },
}

/// A cube map as the environment the traced rays see.
pub struct Sky(pub lucent_texture::CubeMap);

impl Environment for Sky {
    fn radiance(&self, dir_world: DVec3) -> DVec3 {
        lucent_light::CubeSampler::sample_dir(&self.0, dir_world).truncate()
    }
}

impl Truth {
    /// A truth of `passes` passes, the `k`-th traced by `trace(k)`.
    pub fn new(
        name: impl Into<String>,
        gpu_sets: Vec<String>,
        passes: u32,
        trace: impl FnMut(u32) -> Result<Image, DemoError> + Send + 'static,
    ) -> Self {
        Self { name: name.into(), gpu_sets, passes: passes.max(1), trace: Box::new(trace) }
    }

    /// Traces pass `k`.
    pub fn pass(&mut self, k: u32) -> Result<Image, DemoError> {
        (self.trace)(k)
    }

    /// `scene` traced by lucent-reference with `settings` under `env`, its
    /// models reading `albedo`: one pass through the pixel centres (as the
    /// GPU samples) when `settings.samples_per_pixel` is 1, else `passes`
    /// passes of that many jittered samples, each with its own seed.
    pub fn traced(
        name: impl Into<String>,
        (scene, settings): (Scene, RenderSettings),
        env: impl Environment + Send + 'static,
        albedo: Albedo,
        passes: u32,
    ) -> Self {
        let passes = if settings.samples_per_pixel == 1 { 1 } else { passes };
        let mut prepared = Prepare::new(scene);
        Self::new(name, Vec::new(), passes, move |k| {
            let settings = RenderSettings { seed: settings.seed.wrapping_add(u64::from(k)), ..settings };
            let scene = prepared.get()?;
            let image = match &albedo {
                Albedo::White => scene.render(&settings, &env),
                Albedo::Texture(texture, preset) => {
                    let sampled = lucent_texture::Sampled { texture, preset: *preset };
                    scene.render_textured(&settings, &env, &sampled)
                }
                Albedo::Table(table) => scene.render_textured(&settings, &env, table),
                Albedo::Mapped { albedo, normals, preset } => {
                    let albedo = lucent_texture::Sampled { texture: albedo, preset: *preset };
                    let normal = lucent_texture::Sampled { texture: normals, preset: *preset };
                    scene.render_with(&settings, &env, lucent_reference::Textures { albedo: &albedo, normal: &normal })
                }
            };
            Ok(image?)
        })
    }
}

/// A truth's scene, prepared for the tracer (world triangles and BVH) at
/// its first pass and kept for the others: a truth of sixteen passes over
/// a million triangles would otherwise build its BVH sixteen times, which
/// costs more than the passes. Made at the first pass, not with the truth,
/// so that asking for a truth stays as quick as it was.
pub(crate) struct Prepare {
    scene: Option<Scene>,
    prepared: Option<lucent_reference::Prepared<'static>>,
}

impl Prepare {
    pub(crate) fn new(scene: Scene) -> Self {
        Self { scene: Some(scene), prepared: None }
    }

    /// The prepared scene, built the first time.
    pub(crate) fn get(&mut self) -> Result<&lucent_reference::Prepared<'static>, DemoError> {
        if let Some(scene) = self.scene.take() {
            self.prepared = Some(lucent_reference::Prepared::owned(scene)?);
        }
        self.prepared.as_ref().ok_or(DemoError::Internal("a truth whose scene failed to prepare was used"))
    }
}

/// The lit demos' truth: their scene seen from `view`, traced through the
/// pixel centres with the models' f64 twins, no shadows (the forward pass
/// casts none), against the GPU's clear colour.
pub fn forward_truth(mut scene: Scene, view: &Orbit, size: (u32, u32), albedo: Albedo) -> Truth {
    scene.camera = view.camera(size.0 as f32 / size.1.max(1) as f32);
    let settings = RenderSettings { shadows: false, ..RenderSettings::new(size.0, size.1) };
    Truth::traced(
        "lucent-reference: the same scene traced in f64 by the models' CPU twins, through each pixel's centre",
        (scene, settings),
        Uniform(DVec3::ZERO),
        albedo,
        1,
    )
}
