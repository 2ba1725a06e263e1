//! Ambient occlusion (the `dynamicao` demo) against lucent-reference's
//! traced AO: the same scene, camera and maximum distance, 1024 cosine
//! rays per pixel, by mean absolute AO error over the pixels that see a
//! surface and by FLIP of the AO as a grey image, against the frame's wall
//! time from submit to idle. Not timestamps: lavapipe's timestamps around
//! a compute pass do not bracket its dispatches, and Bunnell's element
//! passes are compute.

use super::{INTERVAL_ROUNDS, interleaved_intervals};
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;
use lucent_lecture::{AoFrame, DynamicAo, knobs_for};

/// Image side.
pub const SIZE: u32 = 256;
/// Rays per pixel of the reference (`lucent_lecture::AO_REFERENCE_RAYS`).
pub const REFERENCE_RAYS: u32 = lucent_lecture::AO_REFERENCE_RAYS;

/// The traced AO of the demo's first frame for `sets` at `size`, row by row
/// (`lucent_lecture::traced_ao`).
pub fn reference(sets: &[String], size: u32, rays: u32) -> Result<Vec<f32>, String> {
    let knobs = knobs_for::<DynamicAo>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::traced_ao(&knobs, size, rays).map_err(|e| e.to_string())
}

/// The demo's AO for `sets` at `size`.
pub fn gpu(ctx: &GpuContext, sets: &[String], size: u32) -> Result<AoFrame, String> {
    let knobs = knobs_for::<DynamicAo>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::render_ao(ctx, &knobs, (size, size)).map_err(|e| e.to_string())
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
    let mean = lucent_lecture::ao_error(&frame.ao, &frame.surface, reference);
    let flip = lucent_eval::flip(&grey(reference, size), &grey(&frame.ao, size)).map_err(|e| e.to_string())?;
    Ok((mean, f64::from(flip.stats.mean)))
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
        lucent_lecture::ao_cost(ctx, &knobs, (size, size)).map_err(|e| e.to_string())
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
    let counting = super::counting_context()?;
    for ((label, sets), time) in settings.iter().zip(costs) {
        let (mean, flip) = error(&gpu(ctx, sets, SIZE)?, &reference, SIZE)?;
        sweep.push(label.clone(), &[("settings", sets.join(" ")), ("flip", format!("{flip:.4}"))], time, mean);
        // The second frame with the torus moving, as `ao_cost` times: a
        // still one keeps the element passes' output.
        let moving: Vec<String> = sets.iter().filter(|s| *s != "animate=false").cloned().collect();
        sweep.set_last_ops(super::frame_ops::<DynamicAo>(&counting, &moving, SIZE, 2)?);
    }
    Ok(sweep)
}
