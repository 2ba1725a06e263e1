//! The `depthoffield` demo against its ground truth: lucent-reference's
//! thin lens (the same aperture `f / (2 N)` and focal plane, the same camera)
//! traced with many lens and pixel samples, compared by FLIP. The depth of
//! field chart and automatic quality both measure with these.

use crate::{
    Demo, DemoError, DepthOfFieldDemo, DepthOfFieldKnobs, DofTechnique, Knobs, Quality, QualitySpace, render_image,
};
use lucent_gpu::GpuContext;
use lucent_reference::{Background, Lens, RenderSettings, Uniform, glam::DVec3, render};

/// The methods at their quality knobs: what the depth-of-field chart
/// sweeps and automatic quality picks among.
pub const DOF_SETTINGS: [&str; 8] = [
    "method=original",
    "method=gather samples=16",
    "method=gather samples=48",
    "method=gather samples=128",
    "method=gather samples=48 resolution=half",
    "method=accumulation samples=4",
    "method=accumulation samples=16",
    "method=accumulation samples=64",
];

/// Lens and pixel samples per pixel of the traced reference.
pub const DOF_REFERENCE_SAMPLES: u32 = 256;

/// lucent-reference's render of the demo's scene through the lens of
/// `knobs`, `size` square, with `samples` lens and pixel samples per pixel.
pub fn traced_depth_of_field(knobs: &Knobs, size: u32, samples: u32) -> Result<image::RgbaImage, DemoError> {
    let knobs: DepthOfFieldKnobs = knobs.typed();
    let lens = DepthOfFieldDemo::lens(&knobs)?;
    let mut scene = DepthOfFieldDemo::scene_for(&knobs)?;
    scene.camera = lens.camera(&DepthOfFieldDemo::initial_view().camera(1.0));
    let settings = RenderSettings {
        // The forward pass has no shadows; the demo clears to this sky.
        shadows: false,
        background: Background::Color(DVec3::new(0.55, 0.65, 0.8)),
        lens: Some(Lens { aperture_radius: lens.aperture_radius(), focus_distance: lens.focus_distance }),
        samples_per_pixel: samples,
        ..RenderSettings::new(size, size)
    };
    Ok(render(&scene, &settings, &Uniform(DVec3::ZERO))?.to_srgb8())
}

/// FLIP mean and 99th percentile of the demo's image for `knobs` against
/// `reference` (of the same size).
pub fn depth_of_field_flip(
    ctx: &GpuContext,
    knobs: &Knobs,
    reference: &image::RgbaImage,
) -> Result<(f64, f64), DemoError> {
    let size = (reference.width(), reference.height());
    let (gpu, _, _) = render_image::<DepthOfFieldDemo>(ctx, knobs, size, 1)?;
    let s = lucent_eval::flip(reference, &gpu)?.stats;
    Ok((f64::from(s.mean), f64::from(s.p99)))
}

/// A frame's cost for `knobs`: its passes' GPU time, an accumulation's
/// scene, resolve and accumulate passes once per accumulated frame (its
/// first frame times them once; each of the N costs the same). The present
/// pass and, at msaa above 1, the single-sample depth pass run once.
pub fn depth_of_field_cost(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<f64, DemoError> {
    let (_, times, passes) = render_image::<DepthOfFieldDemo>(ctx, knobs, size, 3)?;
    let typed: DepthOfFieldKnobs = knobs.typed();
    let n = if typed.method == DofTechnique::Accumulation { f64::from(typed.samples) } else { 1.0 };
    let once = ["present", "scene depth"];
    let per_frame: f64 = passes.iter().filter(|p| !once.contains(p)).filter_map(|p| times.pass_median_ms(p)).sum();
    let per_image: f64 = once.iter().filter_map(|p| times.pass_median_ms(p)).sum();
    Ok(per_frame * n + per_image)
}

/// `depthoffield`'s automatic quality: [`DOF_SETTINGS`], judged by FLIP
/// against the thin lens traced with [`DOF_REFERENCE_SAMPLES`].
pub const DOF_QUALITY: Quality = Quality { space: dof_space, errors: dof_quality_errors, cost: depth_of_field_cost };

fn dof_space(_: &Knobs) -> QualitySpace {
    QualitySpace::from_lines(&DOF_SETTINGS, "FLIP mean against the traced thin lens")
}

fn dof_quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    let reference = traced_depth_of_field(base, crate::QUALITY_SIZE, DOF_REFERENCE_SAMPLES)?;
    candidates.iter().map(|k| Ok(depth_of_field_flip(ctx, k, &reference)?.0)).collect()
}
