//! The `dynamicao` demo against its ground truth: lucent-reference's
//! traced AO of the same scene, camera and maximum distance, by mean
//! absolute AO over the pixels that see a surface. The AO chart and
//! automatic quality both measure with these.

use crate::{Demo, DemoError, DynamicAo, DynamicAoKnobs, Knobs, Quality, QualitySpace, render_image, render_once};
use lucent_gpu::{GpuContext, RenderTarget};
use lucent_reference::{AoSettings, RenderSettings, ambient_occlusion};

/// Rays per pixel of the traced AO: its own noise is then about 0.002 in
/// mean absolute AO, a fifth of the best method's error.
pub const AO_REFERENCE_RAYS: u32 = 1024;

/// The demo's scene for `knobs` as its first frame sees it: the torus at
/// `time`, the camera of the initial view. This is what the truth traces.
pub fn ao_first_frame_scene(knobs: &DynamicAoKnobs, aspect: f32) -> Result<lucent_scene::Scene, DemoError> {
    let mut scene = DynamicAo::scene_for(knobs)?;
    scene.camera = DynamicAo::initial_view().camera(aspect);
    Ok(scene)
}

/// The traced AO of the demo's first frame for `knobs` at `size`, row by row.
pub fn traced_ao(knobs: &Knobs, size: u32, rays: u32) -> Result<Vec<f32>, DemoError> {
    let knobs: DynamicAoKnobs = knobs.typed();
    let scene = ao_first_frame_scene(&knobs, 1.0)?;
    let settings = RenderSettings {
        ao: Some(AoSettings { samples: rays, max_distance: knobs.max_distance }),
        ..RenderSettings::new(size, size)
    };
    Ok(ambient_occlusion(&scene, &settings)?.linear.iter().map(|p| p[0]).collect())
}

/// The AO of one frame, row by row from the top-left.
#[derive(Clone, Debug, PartialEq)]
pub struct AoFrame {
    /// AO per pixel, in [0, 1]; 1 where no surface is.
    pub ao: Vec<f32>,
    /// Whether the pixel sees a surface.
    pub surface: Vec<bool>,
    /// The geometry pass's depth buffer (wgpu's [0, 1]; 1 where no surface is).
    pub depth: Vec<f32>,
}

/// The demo's first frame for `knobs` at `size` from the initial view: its
/// AO per pixel, what the image is lit by before the present pass.
pub fn render_ao(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<AoFrame, DemoError> {
    // The frame and its readback in one turn of a shared GL context.
    let _turn = ctx.one_at_a_time();
    let demo = render_once::<DynamicAo>(ctx, knobs, &RenderTarget::new(ctx, size.0, size.1)?)?;
    let ao = demo.frame.read_ao(ctx, &DynamicAo::method(&knobs.typed()))?;
    let depth = demo.frame.read_depth(ctx)?;
    let surface = depth.iter().map(|&d| d < 1.0).collect();
    Ok(AoFrame { ao, surface, depth })
}

/// Automatic quality's errors for the AO: each candidate's first frame
/// against the AO traced with [`AO_REFERENCE_RAYS`].
pub fn ao_quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    let size = crate::QUALITY_SIZE;
    let reference = traced_ao(base, size, AO_REFERENCE_RAYS)?;
    let error = |k| render_ao(ctx, k, (size, size)).map(|frame| ao_error(&frame.ao, &frame.surface, &reference));
    candidates.iter().map(error).collect()
}

/// Mean absolute difference of `ao` from `reference` over the `surface`
/// pixels.
pub fn ao_error(ao: &[f32], surface: &[bool], reference: &[f32]) -> f64 {
    let (sum, n) = ao
        .iter()
        .zip(reference)
        .zip(surface)
        .filter(|(_, s)| **s)
        .fold((0.0, 0usize), |(sum, n), ((a, r), _)| (sum + f64::from((a - r).abs()), n + 1));
    sum / n.max(1) as f64
}

/// A frame's wall time from submit to idle for `knobs` (the median of 3
/// frames after a warm-up one), with the torus moving whatever `knobs`
/// say: a still scene keeps its element passes' output and its frames
/// would time only the final step, which is not what a method costs in a
/// scene that moves. Not timestamps: lavapipe's timestamps around a
/// compute pass do not bracket its dispatches.
pub fn ao_cost(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<f64, DemoError> {
    let mut moving = knobs.clone();
    moving.set("animate=true")?;
    let (_, times, _) = render_image::<DynamicAo>(ctx, &moving, size, 4)?;
    times.median_ms().ok_or(DemoError::Internal("a frame's render measured no time"))
}

/// `dynamicao`'s automatic quality: each method at its quality knobs (the AO
/// chart's, at the scene's own detail, which is geometry rather than
/// quality), judged by the mean absolute AO against the traced AO.
pub const AO_QUALITY: Quality = Quality { space: ao_space, errors: ao_quality_errors, cost: ao_cost };

fn ao_space(_: &Knobs) -> QualitySpace {
    let candidates = [
        "method=disc passes=1",
        "method=disc passes=2",
        "method=disc passes=3",
        "method=disc passes=1 ao_at=vertex",
        "method=disc passes=2 ao_at=vertex",
        "method=gtao slices=2 steps=4",
        "method=gtao slices=4 steps=8",
        "method=gtao slices=8 steps=16",
    ];
    QualitySpace::from_lines(&candidates, "mean absolute AO against the traced AO")
}
