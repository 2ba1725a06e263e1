//! Depth of field (the `depthoffield` demo) against lucent-reference's
//! thin lens: the same lens (aperture `f / (2 N)`, the same focal plane) and
//! camera traced with 256 lens and pixel samples per pixel, by FLIP mean,
//! against the GPU time of the demo's passes at 256x256.

use super::interleaved_times;
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;
use lucent_lecture::{DepthOfFieldDemo, knobs_for};

/// Image side.
pub const SIZE: u32 = 256;
/// Lens and pixel samples per pixel of the reference.
pub const REFERENCE_SAMPLES: u32 = lucent_lecture::DOF_REFERENCE_SAMPLES;

/// lucent-reference's render of the demo's scene through its lens for `sets`
/// (`lucent_lecture::traced_depth_of_field`).
pub fn reference(sets: &[String], samples: u32) -> Result<image::RgbaImage, String> {
    let knobs = knobs_for::<DepthOfFieldDemo>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::traced_depth_of_field(&knobs, SIZE, samples).map_err(|e| e.to_string())
}

/// FLIP mean and 99th percentile of the demo's image for `sets` against `reference`.
pub fn error(ctx: &GpuContext, sets: &[String], reference: &image::RgbaImage) -> Result<(f64, f64), String> {
    let knobs = knobs_for::<DepthOfFieldDemo>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::depth_of_field_flip(ctx, &knobs, reference).map_err(|e| e.to_string())
}

/// The methods at their quality knobs.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "dof",
        "dof: depthoffield vs lucent-reference thin lens (256 samples per pixel)",
        "FLIP mean against the traced thin lens",
        "GPU time of the demo's passes, 256x256",
    );
    let reference = reference(&[], REFERENCE_SAMPLES)?;
    // Labelled by their values: "method=gather samples=48 resolution=half" is "gather 48 half".
    let label = |line: &str| line.split(' ').filter_map(|kv| Some(kv.split_once('=')?.1)).collect::<Vec<_>>().join(" ");
    let settings: Vec<(String, Vec<String>)> = (lucent_lecture::DOF_SETTINGS.iter().copied())
        .chain(["pinhole=true"])
        .map(|line| {
            let label = if line == "pinhole=true" { "pinhole".to_string() } else { label(line) };
            (label, line.split(' ').map(String::from).collect())
        })
        .collect();
    let costs = interleaved_times(settings.len(), |i| {
        let knobs = knobs_for::<DepthOfFieldDemo>(&settings[i].1).map_err(|e| e.to_string())?;
        lucent_lecture::depth_of_field_cost(ctx, &knobs, (SIZE, SIZE)).map_err(|e| e.to_string())
    })?;
    let counting = super::counting_context()?;
    for ((label, sets), ms) in settings.iter().zip(costs) {
        let (mean, p99) = error(ctx, sets, &reference)?;
        sweep.push(label.clone(), &[("settings", sets.join(" ")), ("p99", format!("{p99:.4}"))], ms, mean);
        sweep.set_last_ops(super::frame_ops::<DepthOfFieldDemo>(&counting, sets, SIZE, 2)?);
    }
    Ok(sweep)
}
