//! The `dynamicao` demo against its ground truth: lucent-reference's
//! traced AO of the same scene, camera and maximum distance, by mean
//! absolute AO over the pixels that see a surface. The AO chart and
//! automatic quality both measure with these.

use crate::{DemoError, DynamicAo, Knobs, render_image};
use lucent_gpu::GpuContext;
use lucent_reference::{AoSettings, RenderSettings, ambient_occlusion};

/// Rays per pixel of the traced AO: its own noise is then about 0.002 in
/// mean absolute AO, a fifth of the best method's error.
pub const AO_REFERENCE_RAYS: u32 = 1024;

/// The traced AO of the demo's first frame for `knobs` at `size`, row by row.
pub fn traced_ao(knobs: &Knobs, size: u32, rays: u32) -> Result<Vec<f32>, DemoError> {
    let scene = DynamicAo::first_frame_scene(knobs, 1.0);
    let settings = RenderSettings {
        ao: Some(AoSettings { samples: rays, max_distance: knobs.float("max_distance") }),
        ..RenderSettings::new(size, size)
    };
    Ok(ambient_occlusion(&scene, &settings)?.linear.iter().map(|p| p[0]).collect())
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
/// frames after a warm-up one). Not timestamps: lavapipe's timestamps
/// around a compute pass do not bracket its dispatches.
pub fn ao_cost(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<f64, DemoError> {
    let (_, times, _) = render_image::<DynamicAo>(ctx, knobs, size, 4)?;
    times.median_ms().ok_or_else(|| DemoError::Usage("no frame time was measured".into()))
}
