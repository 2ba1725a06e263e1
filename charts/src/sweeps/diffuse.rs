//! The `diffuse` scene at three render sizes against the ray tracer: the
//! error should stay flat (nothing in the scene is approximate) while the
//! cost grows with the pixel count.

use lucent_eval::{Sweep, flip};
use lucent_gpu::GpuContext;
use lucent_lecture::{Demo, Diffuse, knobs_for, render_image};
use lucent_reference::{RenderSettings, Uniform, glam::DVec3, render};

const SIZES: [u32; 3] = [128, 256, 512];

/// Error is the FLIP mean of the GPU image against lucent-reference's image
/// of the same scene and size (no shadows, as the forward pass has none);
/// time is the GPU time of the forward pass, the median of interleaved
/// rounds with its interval.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "diffuse",
        "diffuse: render size, GPU vs ray-traced reference",
        "FLIP mean against lucent-reference",
        "forward pass",
    );
    let knobs = knobs_for::<Diffuse>(&[]).map_err(|e| e.to_string())?;
    let times = super::interleaved_times(SIZES.len(), |i| {
        let (_, times, _) =
            render_image::<Diffuse>(ctx, &knobs, (SIZES[i], SIZES[i]), 11).map_err(|e| e.to_string())?;
        times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
    })?;
    let counting = super::counting_context()?;
    for (size, time) in SIZES.into_iter().zip(times) {
        let (gpu, _, _) = render_image::<Diffuse>(ctx, &knobs, (size, size), 1).map_err(|e| e.to_string())?;
        let mut scene = Diffuse::scene(&knobs.typed()).map_err(|e| e.to_string())?;
        scene.camera = Diffuse::initial_view().camera(1.0);
        let settings = RenderSettings { shadows: false, ..RenderSettings::new(size, size) };
        let reference = render(&scene, &settings, &Uniform(DVec3::ZERO)).map_err(|e| e.to_string())?.to_srgb8();
        let error = f64::from(flip(&reference, &gpu).map_err(|e| e.to_string())?.stats.mean);
        sweep.push(format!("{size} px"), &[("size", format!("{size}x{size}"))], time, error);
        sweep.set_last_ops(super::frame_ops::<Diffuse>(&counting, &[], size, 2)?);
    }
    Ok(sweep)
}
