//! Depth of field (the `depthoffield` demo) against lucent-reference's
//! thin lens: the same lens (aperture `f / (2 N)`, the same focal plane) and
//! camera traced with 256 lens and pixel samples per pixel, by FLIP mean,
//! against the GPU time of the demo's passes at 256x256.

use super::interleaved_times;
use lucent_demos::{Demo, DepthOfFieldDemo, knobs_for, render_image};
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;
use lucent_reference::{Background, Lens, RenderSettings, Uniform, glam::DVec3, render};

/// Image side.
pub const SIZE: u32 = 256;
/// Lens and pixel samples per pixel of the reference.
pub const REFERENCE_SAMPLES: u32 = 256;

/// lucent-reference's render of the demo's scene through its lens for `sets`.
pub fn reference(sets: &[String], samples: u32) -> Result<image::RgbaImage, String> {
    let knobs = knobs_for::<DepthOfFieldDemo>(sets).map_err(|e| e.to_string())?;
    let lens = DepthOfFieldDemo::lens(&knobs).map_err(|e| e.to_string())?;
    let mut scene = DepthOfFieldDemo::scene();
    scene.camera = DepthOfFieldDemo::camera(&lens, &DepthOfFieldDemo::initial_view().camera(1.0));
    let settings = RenderSettings {
        // The forward pass has no shadows; the demo clears to this sky.
        shadows: false,
        background: Background::Color(DVec3::new(0.55, 0.65, 0.8)),
        lens: Some(Lens { aperture_radius: lens.aperture_radius(), focus_distance: lens.focus_distance }),
        samples_per_pixel: samples,
        ..RenderSettings::new(SIZE, SIZE)
    };
    Ok(render(&scene, &settings, &Uniform(DVec3::ZERO)).map_err(|e| e.to_string())?.to_srgb8())
}

/// FLIP mean and 99th percentile of the demo's image for `sets` against `reference`.
pub fn error(ctx: &GpuContext, sets: &[String], reference: &image::RgbaImage) -> Result<(f64, f64), String> {
    let knobs = knobs_for::<DepthOfFieldDemo>(sets).map_err(|e| e.to_string())?;
    let (gpu, _, _) = render_image::<DepthOfFieldDemo>(ctx, &knobs, (SIZE, SIZE), 1).map_err(|e| e.to_string())?;
    let s = lucent_eval::flip(reference, &gpu).map_err(|e| e.to_string())?.stats;
    Ok((f64::from(s.mean), f64::from(s.p99)))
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
    let settings: Vec<(String, Vec<String>)> = [
        ("original", vec!["method=original"]),
        ("gather 16", vec!["method=gather", "samples=16"]),
        ("gather 48", vec!["method=gather", "samples=48"]),
        ("gather 128", vec!["method=gather", "samples=128"]),
        ("gather 48 half", vec!["method=gather", "samples=48", "resolution=half"]),
        ("accumulation 4", vec!["method=accumulation", "samples=4"]),
        ("accumulation 16", vec!["method=accumulation", "samples=16"]),
        ("accumulation 64", vec!["method=accumulation", "samples=64"]),
        ("pinhole", vec!["pinhole=true"]),
    ]
    .into_iter()
    .map(|(label, s)| (label.to_string(), s.into_iter().map(String::from).collect()))
    .collect();
    let costs = interleaved_times(settings.len(), |i| {
        let knobs = knobs_for::<DepthOfFieldDemo>(&settings[i].1).map_err(|e| e.to_string())?;
        let (_, times, passes) =
            render_image::<DepthOfFieldDemo>(ctx, &knobs, (SIZE, SIZE), 3).map_err(|e| e.to_string())?;
        // The accumulation times its first frame's scene and accumulate
        // passes; each of its N frames costs the same.
        let n = if settings[i].1.iter().any(|s| s == "method=accumulation") {
            settings[i]
                .1
                .iter()
                .find_map(|s| s.strip_prefix("samples="))
                .and_then(|n| n.parse::<f64>().ok())
                .unwrap_or(1.0)
        } else {
            1.0
        };
        let per_frame: f64 = passes.iter().filter(|p| **p != "present").filter_map(|p| times.pass_median_ms(p)).sum();
        let present = times.pass_median_ms("present").unwrap_or(0.0);
        Ok(per_frame * n + present)
    })?;
    for ((label, sets), ms) in settings.iter().zip(costs) {
        let (mean, p99) = error(ctx, sets, &reference)?;
        sweep.push(label.clone(), &[("settings", sets.join(" ")), ("p99", format!("{p99:.4}"))], ms, mean);
    }
    Ok(sweep)
}
