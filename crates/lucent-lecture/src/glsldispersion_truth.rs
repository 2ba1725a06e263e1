//! The `glsldispersion` demo against its ground truth: lucent-reference's
//! spectral trace of the same glass (the same camera, mesh and cube map),
//! one pass per wavelength with the glass's Cauchy index at it, coloured by
//! the tabulated CIE 1931 functions, compared by FLIP. The dispersion chart
//! and automatic quality both measure with these.

use crate::{DemoError, DispersionKnobs, GlslDispersion, Knobs, Quality, QualitySpace, frame_ms, skybox_transform};
use lucent_gpu::GpuContext;
use lucent_light::{dispersion_cauchy, dispersion_eta};
use lucent_reference::{Background, CubeEnvironment, RenderSettings, Spectrum, render_spectral};

/// The reference's wavelength step, nm.
pub const DISPERSION_STEP_NM: f64 = 5.0;

/// lucent-reference's spectral render of the scene of `knobs` at `size`,
/// every `step_nm`, tracing `max_depth` bounces (0: one interface, the
/// demo's optics).
pub fn traced_dispersion(
    knobs: &Knobs,
    size: u32,
    step_nm: f64,
    max_depth: u32,
) -> Result<image::RgbaImage, DemoError> {
    let knobs: DispersionKnobs = knobs.typed();
    let camera = GlslDispersion::scene(&knobs)?.camera;
    Ok(traced_dispersion_seen(&knobs, camera, (size, size), step_nm, max_depth)?.to_srgb8())
}

/// [`traced_dispersion`] seen by `camera` at `size`, in linear RGB.
pub(crate) fn traced_dispersion_seen(
    knobs: &DispersionKnobs,
    camera: lucent_scene::Camera,
    size: (u32, u32),
    step_nm: f64,
    max_depth: u32,
) -> Result<lucent_reference::Image, DemoError> {
    let mut scene = GlslDispersion::scene(knobs)?;
    scene.camera = camera;
    scene.objects[0].transform = skybox_transform(&scene.camera);
    let cube = crate::environment::surroundings(knobs.cubemap, &knobs.environment)?;
    let cauchy = dispersion_cauchy(glam::DVec3::from_array(knobs.eta));
    let glass = move |_: usize, _: f64, nm: f64| 1.0 / dispersion_eta(nm, cauchy);
    let settings =
        RenderSettings { background: Background::Environment, max_depth, ..RenderSettings::new(size.0, size.1) };
    let spectrum = Spectrum::cie_1931(step_nm)?;
    Ok(render_spectral(&scene, &settings, &CubeEnvironment(&cube), &spectrum, &glass)?)
}

/// FLIP mean of the demo's image for `knobs` against `reference`.
pub fn dispersion_flip(ctx: &GpuContext, knobs: &Knobs, reference: &image::RgbaImage) -> Result<f64, DemoError> {
    crate::flip_of::<GlslDispersion>(ctx, knobs, reference)
}

/// `glsldispersion`'s automatic quality: per channel or a number of
/// wavelengths, judged by FLIP against the spectral trace.
pub const DISPERSION_QUALITY: Quality =
    Quality { space: dispersion_space, errors: dispersion_quality_errors, cost: frame_ms::<GlslDispersion> };

fn dispersion_space(_: &Knobs) -> QualitySpace {
    let axes: [&[&str]; 2] = [
        &["method=spectral"],
        &["wavelengths=4", "wavelengths=8", "wavelengths=16", "wavelengths=32", "wavelengths=64"],
    ];
    let mut space = QualitySpace::grid(&axes, "FLIP mean against the spectral trace (CIE 1931 table)");
    space.candidates.insert(0, vec!["method=rgb".into()]);
    space
}

fn dispersion_quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    let reference = traced_dispersion(base, crate::QUALITY_SIZE, DISPERSION_STEP_NM, 0)?;
    candidates.iter().map(|k| dispersion_flip(ctx, k, &reference)).collect()
}
