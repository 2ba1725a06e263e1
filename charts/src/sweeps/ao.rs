//! Ambient occlusion (the `dynamicao` demo) against lucent-reference's
//! traced AO: the same scene, camera and maximum distance, 1024 cosine
//! rays per pixel, by mean absolute AO error over the pixels that see a
//! surface and by FLIP of the AO as a grey image, against the frame's wall
//! time from submit to idle. Not timestamps: lavapipe's timestamps around
//! a compute pass do not bracket its dispatches, and Bunnell's element
//! passes are compute.

use super::{INTERVAL_ROUNDS, interleaved_intervals};
use lucent_demos::{AoFrame, DynamicAo, knobs_for, render_image};
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;
use lucent_reference::{AoSettings, RenderSettings, ambient_occlusion};

/// Image side.
pub const SIZE: u32 = 256;
/// Rays per pixel of the reference: its own noise is then about 0.002 in
/// mean absolute AO, a fifth of the best method's error.
pub const REFERENCE_RAYS: u32 = 1024;

/// The traced AO of the demo's first frame for `sets` at `size`, row by row.
pub fn reference(sets: &[String], size: u32, rays: u32) -> Result<Vec<f32>, String> {
    let knobs = knobs_for::<DynamicAo>(sets).map_err(|e| e.to_string())?;
    let scene = DynamicAo::first_frame_scene(&knobs, 1.0);
    let settings = RenderSettings {
        ao: Some(AoSettings { samples: rays, max_distance: knobs.float("max_distance") }),
        ..RenderSettings::new(size, size)
    };
    let image = ambient_occlusion(&scene, &settings).map_err(|e| e.to_string())?;
    Ok(image.linear.iter().map(|p| p[0]).collect())
}

/// The demo's AO for `sets` at `size`.
pub fn gpu(ctx: &GpuContext, sets: &[String], size: u32) -> Result<AoFrame, String> {
    let knobs = knobs_for::<DynamicAo>(sets).map_err(|e| e.to_string())?;
    DynamicAo::render_ao(ctx, &knobs, (size, size)).map_err(|e| e.to_string())
}

/// AO as a grey sRGB image, as the `view=ao` present pass shows it.
pub fn grey(ao: &[f32], size: u32) -> image::RgbaImage {
    image::RgbaImage::from_fn(size, size, |x, y| {
        let v = lucent_reference::srgb_encode(ao[(y * size + x) as usize]);
        image::Rgba([v, v, v, 255])
    })
}

/// Mean absolute AO error over the surface pixels, and the FLIP mean of
/// the two as grey images.
pub fn error(frame: &AoFrame, reference: &[f32], size: u32) -> Result<(f64, f64), String> {
    let (sum, n) = frame
        .ao
        .iter()
        .zip(reference)
        .zip(&frame.surface)
        .filter(|(_, s)| **s)
        .fold((0.0, 0usize), |(sum, n), ((a, r), _)| (sum + f64::from((a - r).abs()), n + 1));
    let flip = lucent_eval::flip(&grey(reference, size), &grey(&frame.ao, size)).map_err(|e| e.to_string())?;
    Ok((sum / n.max(1) as f64, f64::from(flip.stats.mean)))
}

/// Each method's settings the chart sweeps.
pub fn settings() -> Vec<(String, Vec<String>)> {
    [
        ("no AO", vec!["method=none"]),
        ("disc 1 pass", vec!["method=disc", "passes=1"]),
        ("disc 1 pass detail 1", vec!["method=disc", "passes=1", "detail=1"]),
        ("disc 1 pass detail 4", vec!["method=disc", "passes=1", "detail=4"]),
        ("disc 2 passes", vec!["method=disc", "passes=2"]),
        ("disc 1 pass per vertex", vec!["method=disc", "passes=1", "ao_at=vertex"]),
        ("disc 1 pass per vertex detail 4", vec!["method=disc", "passes=1", "ao_at=vertex", "detail=4"]),
        ("disc 2 passes per vertex", vec!["method=disc", "passes=2", "ao_at=vertex"]),
        ("disc 3 passes", vec!["method=disc", "passes=3"]),
        ("disc 2 passes flat", vec!["method=disc", "passes=2", "hierarchy=flat"]),
        ("disc 2 passes opening 4", vec!["method=disc", "passes=2", "opening=4"]),
        ("gtao 2x4", vec!["method=gtao", "slices=2", "steps=4"]),
        ("gtao 4x8", vec!["method=gtao", "slices=4", "steps=8"]),
        ("gtao 8x16", vec!["method=gtao", "slices=8", "steps=16"]),
        ("gtao 4x8 raw", vec!["method=gtao", "slices=4", "steps=8", "denoise=false"]),
    ]
    .into_iter()
    .map(|(label, s)| {
        let mut sets: Vec<String> = s.into_iter().map(String::from).collect();
        sets.push("animate=false".into());
        (label.to_string(), sets)
    })
    .collect()
}

/// Each setting's frame wall time at `size`, in `rounds` interleaved
/// rounds (each round's time the median of 3 frames after a warm-up one):
/// the median and its confidence interval.
pub fn frame_times(
    ctx: &GpuContext,
    settings: &[(String, Vec<String>)],
    size: u32,
    rounds: usize,
) -> Result<Vec<lucent_eval::Interval>, String> {
    interleaved_intervals(settings.len(), rounds, |i| {
        let knobs = knobs_for::<DynamicAo>(&settings[i].1).map_err(|e| e.to_string())?;
        let (_, times, _) = render_image::<DynamicAo>(ctx, &knobs, (size, size), 4).map_err(|e| e.to_string())?;
        times.median_ms().ok_or_else(|| "no frame time".to_string())
    })
}

/// The methods at their quality knobs.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "ao",
        "ao: dynamicao vs traced AO (1024 rays, 0.5 m)",
        "mean absolute AO error against the traced AO",
        "frame wall time (submit to idle), 256x256",
    );
    let settings = settings();
    let reference = reference(&settings[0].1, SIZE, REFERENCE_RAYS)?;
    let costs = frame_times(ctx, &settings, SIZE, INTERVAL_ROUNDS)?;
    for ((label, sets), time) in settings.iter().zip(costs) {
        let (mean, flip) = error(&gpu(ctx, sets, SIZE)?, &reference, SIZE)?;
        sweep.push(label.clone(), &[("settings", sets.join(" ")), ("flip", format!("{flip:.4}"))], time, mean);
    }
    Ok(sweep)
}
