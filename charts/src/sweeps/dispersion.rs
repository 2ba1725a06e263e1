//! Dispersion (9.ogl.glsldispersion): the `glsldispersion` demo with one
//! wavelength per channel (N = 3, the original) and with 4, 8 and 16
//! sampled wavelengths, against the same demo with 64 wavelengths, against
//! cost.
//!
//! Every image is the demo at its default knobs (the original's ratios
//! 0.65, 0.67, 0.69 and Fresnel power, the grey checker) at 256x256 on the
//! GPU, with only `method` and `wavelengths` changed. The error is the FLIP
//! mean of the whole image against the 64-wavelength image (the sphere
//! covers about 45% of it; the background is the same in both); the cost is
//! the median GPU time of the forward pass (11 frames, the first left out,
//! median of [`super::INTERVAL_ROUNDS`] interleaved rounds). The per-channel
//! method refracts the three ratios themselves, the spectral ones a Cauchy
//! index fitted through them, so N = 3 differs from the reference by that
//! fit as well as by its sampling.

use super::interleaved_times;
use lucent_demos::{GlslDispersion, knobs_for, render_image};
use lucent_eval::{Sweep, flip};
use lucent_gpu::GpuContext;

/// The wavelength counts of the chart; 3 is the per-channel method.
pub const COUNTS: [u32; 4] = [3, 4, 8, 16];
/// The reference's wavelength count.
pub const REFERENCE: u32 = 64;

/// The knob settings of `n` wavelengths (3: per channel).
pub fn sets(n: u32) -> Vec<String> {
    if n == 3 { vec!["method=rgb".into()] } else { vec!["method=spectral".into(), format!("wavelengths={n}")] }
}

/// `dispersion`: FLIP mean against 64 wavelengths, against the forward
/// pass's GPU time.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let render = |n: u32, frames: u32| {
        let knobs = knobs_for::<GlslDispersion>(&sets(n)).map_err(|e| e.to_string())?;
        render_image::<GlslDispersion>(ctx, &knobs, (256, 256), frames).map_err(|e| e.to_string())
    };
    let (reference, _, _) = render(REFERENCE, 1)?;
    let times = interleaved_times(COUNTS.len(), |i| {
        let (_, times, _) = render(COUNTS[i], 11)?;
        times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
    })?;
    let mut sweep = Sweep::new(
        "dispersion",
        "dispersion: N wavelengths vs 64, glsldispersion at 256x256",
        "FLIP mean against 64 wavelengths",
        "forward pass, 256x256",
    );
    for (n, ms) in COUNTS.into_iter().zip(times) {
        let (image, _, _) = render(n, 1)?;
        let f = flip(&reference, &image).map_err(|e| e.to_string())?.stats;
        let label = if n == 3 { "N=3 (per channel)".to_string() } else { format!("N={n}") };
        sweep.push(
            label,
            &[
                ("method", if n == 3 { "rgb" } else { "spectral" }.into()),
                ("wavelengths", n.to_string()),
                ("flip_p99", format!("{:.4}", f.p99)),
            ],
            ms,
            f64::from(f.mean),
        );
    }
    Ok(sweep)
}
