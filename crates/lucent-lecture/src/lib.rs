//! The lecture's demos as a library: each demo's scene, knobs, passes and
//! ground truth, drawn headless into any wgpu target (no window, no
//! command line; those are the `lucent-demos` binaries').
//!
//! A demo is a type implementing [`Demo`]: it declares its knobs, builds its
//! scene from them, and records its passes through the library crates'
//! frames, so a demo stays a page of scene setup. The charts measure these.
//!
//! ```no_run
//! use lucent_lecture::{HwShadowMap, knobs_for, render_image};
//! let ctx = lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env()?)?;
//! let knobs = knobs_for::<HwShadowMap>(&["filter=pcf5".into(), "map_size=2048".into()])?;
//! let (image, times, passes) = render_image::<HwShadowMap>(&ctx, &knobs, (512, 512), 3)?;
//! image.save("shadow.png")?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

#[cfg(feature = "truth")]
mod auto;
mod depthoffield;
#[cfg(feature = "truth")]
mod depthoffield_truth;
mod diffuse;
mod dynamicao;
mod dynamicao_scene;
#[cfg(feature = "truth")]
mod dynamicao_truth;
mod environment;
mod envmap;
mod error;
mod fresnel;
mod glsldispersion;
#[cfg(feature = "truth")]
mod glsldispersion_truth;
mod glslthinfilm;
#[cfg(feature = "truth")]
mod glslthinfilm_truth;
mod headless;
mod hlslanis;
mod hwshadowmap;
mod hwshadowmap_scene;
#[cfg(feature = "truth")]
mod hwshadowmap_truth;
pub mod knob_set;
pub mod knobs;
mod lit;
#[cfg(feature = "truth")]
pub mod live_truth;
mod material;
#[cfg(feature = "truth")]
mod msaa_truth;
mod normalmap;
mod pbuffertotexture;
mod pbuffertotexture_frame;
mod progress;
mod projector;
mod reflection;
mod reflection_scene;
#[cfg(feature = "truth")]
mod reflection_truth;
mod separatespecular;
mod shiny;
mod texture;
#[cfg(feature = "truth")]
mod texture_truth;
pub mod user_files;
mod view;
#[cfg(feature = "truth")]
pub mod view_truths;

#[cfg(feature = "truth")]
pub use auto::{Choice, Measured, Quality, QualitySpace, cache_dir, choose, choose_shown, frame_ms, sweep_of};
pub use depthoffield::{DepthOfFieldDemo, DepthOfFieldKnobs, DofShown, DofTechnique, GatherResolution};
#[cfg(feature = "truth")]
pub use depthoffield_truth::{
    DOF_QUALITY, DOF_REFERENCE_SAMPLES, DOF_SETTINGS, depth_of_field_cost, depth_of_field_flip, traced_depth_of_field,
};
pub use diffuse::{Diffuse, DiffuseKnobs, DiffuseRecipe};
pub use dynamicao::{AoAt, AoTechnique, AoView, DiscHierarchy, DynamicAo, DynamicAoKnobs};
pub use dynamicao_scene::torus_pose;
#[cfg(feature = "truth")]
pub use dynamicao_truth::{
    AO_QUALITY, AO_REFERENCE_RAYS, AoFrame, ao_cost, ao_error, ao_first_frame_scene, ao_quality_errors, render_ao,
    traced_ao,
};
pub use environment::{CUBE_PRESET, CUBE_SIZE, CubeMapName, environment_cube, skybox_transform};
pub use envmap::{EnvMap, EnvMapKnobs, LookupFrame};
pub use error::DemoError;
pub use fresnel::{Fresnel, FresnelKnobs, FresnelTerm};
pub use glsldispersion::{DispersionKnobs, DispersionMethod, GlslDispersion};
#[cfg(feature = "truth")]
pub use glsldispersion_truth::{DISPERSION_QUALITY, DISPERSION_STEP_NM, dispersion_flip, traced_dispersion};
pub use glslthinfilm::{FilmMethod, GlslThinFilm, ThinFilmKnobs};
#[cfg(feature = "truth")]
pub use glslthinfilm_truth::{FILM_QUALITY, FILM_VIEW_COSINES, film_error};
#[cfg(feature = "truth")]
pub use headless::flip_of;
#[cfg(feature = "measure")]
pub use headless::frame_ops;
pub use headless::{render_float, render_frames, render_frames_from, render_image, render_once};
pub use hlslanis::{AnisoMethod, HlslAnis, HlslAnisKnobs};
pub use hwshadowmap::{
    Casters, DepthFit, HwShadowMap, HwShadowMapKnobs, ShadowMapBias, ShadowMapFilter, ShadowMapView, SpotSlide,
};
pub use hwshadowmap_scene::{FIXED_FAR, FIXED_NEAR, SHADOW_TARGET};
#[cfg(feature = "truth")]
pub use hwshadowmap_truth::{
    QUALITY_SIZE, SHADOW_QUALITY, shadow_visibility, traced_shadow_visibility, wrong_shadow_fractions,
};
pub use knob_set::{KnobChoice, KnobId, KnobSet, OnOff};
pub use knobs::{KnobKind, KnobSpec, KnobValue, Knobs, MSAA_COUNTS, SHARED_KNOBS, parse_quality};
pub use lit::{KeyLight, LightRig, LitDemo, LitKnobs, LitRecipe};
pub use lucent_eval::FrameTimes;
/// Where a frame is drawn (lucent-gpu's, so the library's frames take it).
pub use lucent_gpu::FrameTarget;
/// What became of each pass of a frame (lucent-graph's, which the
/// graph-planned frames report as planned and the others say themselves).
pub use lucent_graph::{PassStatus, PlannedPass};
pub use lucent_scene::Orbit;
pub use material::{ChartEntry, MaterialChart, MaterialKnobs};
#[cfg(feature = "truth")]
pub use msaa_truth::{EDGE_REFERENCE_SAMPLES, EdgeErrors, EdgeTruth, MsaaDemo, edge_masks};
pub use normalmap::{Compare, GreenConvention, NormalMap, NormalMapKnobs};
pub use pbuffertotexture::{OffscreenFilter, PbufferKnobs, PbufferToTexture};
pub use progress::{Progress, ProgressLine};
pub use projector::{Pattern, ProjectorDemo, ProjectorKnobs};
pub use reflection::{MirrorShown, Parallax, Reflection, ReflectionKnobs, UpdatePolicy};
pub use reflection_scene::{MIRROR_RADIUS, ROOM, WALL_COLORS};
#[cfg(feature = "truth")]
pub use reflection_truth::{
    REFLECTION_FRAMES, REFLECTION_QUALITY, masked_flip, reflection_camera, reflection_error, reflection_frame_errors,
    reflection_quality_cost, reflection_quality_errors, sphere_mask, traced_reflection, traced_reflection_at,
};
pub use separatespecular::{SeparateShown, SeparateSpecular, SeparateSpecularKnobs};
pub use shiny::{Shiny, ShinyKnobs, ShinyRecipe};
pub use texture::{TexelFilter, TexelMode, TexelWrap, TextureDemo, TextureKnobs};
#[cfg(feature = "truth")]
pub use texture_truth::{TEXTURE_QUALITY, TEXTURE_SUPERSAMPLE, supersampled_texture, texture_flip};

use lucent_gpu::{GpuContext, PassTimer, wgpu};
use lucent_scene::Camera;

/// One lecture demo.
pub trait Demo: Sized + 'static {
    /// Name in the catalog and on the command line.
    const NAME: &'static str;

    /// The demo's knobs: one struct declared with [`knob_table!`], whose
    /// table is the demo's `--knobs` and which [`Demo::new`] and
    /// [`Demo::knobs_changed`] read from the store ([`Knobs::typed`]). A
    /// demo that takes a user's model or sky (the `model` and `environment`
    /// knobs, `--model`, `--environment`) nests [`user_files::ModelFile`] or
    /// [`user_files::EnvironmentFile`] in it.
    type Knobs: KnobSet;

    /// Every knob: the table of [`Demo::Knobs`].
    fn knob_table() -> Vec<KnobSpec> {
        Self::Knobs::specs()
    }

    /// Why the demo draws at one sample a pixel whatever its `msaa` knob
    /// (a larger count is refused, with this reason), or `None` (the
    /// default) where it multisamples every pass that draws geometry.
    const SINGLE_SAMPLED: Option<&'static str> = None;

    /// The ground truth the window's live error traces for a view
    /// ([`view_truths`]); `None` where the demo has none to offer.
    #[cfg(feature = "truth")]
    const TRUTH: Option<view_truths::TruthFn> = None;

    /// The view the demo starts from.
    fn initial_view() -> Orbit {
        Orbit::default()
    }

    /// The key bindings the demo adds to the framework's (for the window).
    fn extra_keys() -> &'static str {
        ""
    }

    /// Builds GPU resources for targets of `format`.
    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError>;

    /// Called after any knob changed. A demo may write values back (the
    /// material chart shows the newly selected sphere's parameters).
    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError>;

    /// Names of the passes [`Demo::render`] records, for timing reports:
    /// by default the one forward pass most demos are.
    fn passes(&self) -> Vec<&'static str> {
        vec!["forward"]
    }

    /// What happened to each of the passes of [`Demo::passes`] in the last
    /// frame: run, culled because nothing on screen needed it, or kept
    /// from an earlier frame because what it draws did not change. The
    /// window's overlay shows it; `None` (the default) where the demo
    /// does not know more than which passes were timed.
    fn pass_states(&self) -> Option<Vec<PlannedPass>> {
        None
    }

    /// Whether the picture changes by itself (an animation): the window then
    /// redraws continuously instead of only on input.
    fn animating(&self) -> bool {
        false
    }

    /// Called after the frame `render` recorded was submitted, so that a
    /// demo that skips unchanged persistent work (through lucent-graph's
    /// `Executor::submitted`) does so only for work that reached the queue.
    fn submitted(&mut self) {}

    /// A line on what the demo did over the frames it drew (printed after
    /// the timings), such as how often a cached result was redrawn.
    fn report(&self) -> Option<String> {
        None
    }

    /// Automatic quality (`--set quality=auto:ERR`): what it chooses
    /// among, measured how; `None` (the default) where the demo has none.
    #[cfg(feature = "truth")]
    const QUALITY: Option<Quality> = None;

    /// The quality knobs automatic quality chooses among for the scene of
    /// `knobs`, if the demo has automatic quality.
    /// Every candidate is tried at one and at four samples a pixel (four
    /// is what every adapter draws) where the demo multisamples
    /// ([`Demo::SINGLE_SAMPLED`]), so a cheaper setting with anti-aliasing
    /// can win over a costlier one without.
    #[cfg(feature = "truth")]
    fn quality_space(knobs: &Knobs) -> Option<QualitySpace> {
        Self::QUALITY.map(|q| {
            let space = (q.space)(knobs);
            if Self::SINGLE_SAMPLED.is_some() { space } else { space.with_msaa(&["1", "4"]) }
        })
    }

    /// Records one frame seen by `camera` into `encoder`, taking each
    /// pass's timestamp writes from `timer`.
    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError>;
}

/// What a demo records one frame with: the device, where the frame goes,
/// the encoder its passes go into and the timer that hands out each pass's
/// timestamps.
pub struct Frame<'a> {
    /// The device.
    pub ctx: &'a GpuContext,
    /// The colour and depth attachments.
    pub target: &'a FrameTarget<'a>,
    /// The frame's one encoder.
    pub encoder: &'a mut wgpu::CommandEncoder,
    /// Timestamps by pass name.
    pub timer: &'a mut PassTimer,
}

/// `samples` for a frame of `D` into `format` on `ctx`: a count the device
/// draws, and 1 where the demo does not multisample.
pub fn frame_samples<D: Demo>(ctx: &GpuContext, format: wgpu::TextureFormat, samples: u32) -> Result<u32, DemoError> {
    let samples = ctx.check_samples(format, samples)?;
    match D::SINGLE_SAMPLED {
        Some(reason) if samples > 1 => Err(DemoError::SingleSampled { demo: D::NAME, reason }),
        _ => Ok(samples),
    }
}

/// Knobs of `D`, its own then the framework's shared ones (`msaa`), with
/// `sets` applied in order.
pub fn knobs_for<D: Demo>(sets: &[String]) -> Result<Knobs, DemoError> {
    let mut knobs = Knobs::with_shared(D::NAME, D::knob_table());
    for s in sets {
        knobs.set(s)?;
    }
    Ok(knobs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `D`'s struct reads the table it declared: as many knobs, and every
    /// knob read at its own field after a key press moved each (a knob the
    /// reader found out of place or of another kind would stop a debug
    /// build), then the defaults again after a reset.
    fn reads_its_table<D: Demo>()
    where
        D::Knobs: PartialEq + std::fmt::Debug,
    {
        let mut knobs = knobs_for::<D>(&[]).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
        assert_eq!(D::Knobs::LEN, knobs.own_len(), "{}", D::NAME);
        assert_eq!(knobs.specs().len(), knobs.own_len() + SHARED_KNOBS.len(), "{}", D::NAME);
        let defaults: D::Knobs = knobs.typed();
        (0..knobs.specs().len()).for_each(|i| knobs.nudge(i, 1));
        let _nudged: D::Knobs = knobs.typed();
        knobs.reset();
        assert_eq!(knobs.typed::<D::Knobs>(), defaults, "{}", D::NAME);
    }

    #[test]
    fn every_demo_reads_its_struct_from_its_own_table() {
        reads_its_table::<Diffuse>();
        reads_its_table::<Shiny>();
        reads_its_table::<MaterialChart>();
        reads_its_table::<HlslAnis>();
        reads_its_table::<SeparateSpecular>();
        reads_its_table::<GlslThinFilm>();
        reads_its_table::<ProjectorDemo>();
        reads_its_table::<EnvMap>();
        reads_its_table::<Fresnel>();
        reads_its_table::<GlslDispersion>();
        reads_its_table::<Reflection>();
        reads_its_table::<HwShadowMap>();
        reads_its_table::<DepthOfFieldDemo>();
        reads_its_table::<DynamicAo>();
        reads_its_table::<PbufferToTexture>();
        reads_its_table::<TextureDemo>();
        reads_its_table::<NormalMap>();
    }
}
