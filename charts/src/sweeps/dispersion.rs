//! Dispersion (9.ogl.glsldispersion): the `glsldispersion` demo with one
//! wavelength per channel (N = 3, the original) and with 4 to 64 sampled
//! wavelengths, against lucent-reference's spectral ray trace of the same
//! glass, against cost.
//!
//! Every image is the demo at its default knobs (the original's ratios
//! 0.65, 0.67, 0.69 and Fresnel power, the grey checker) at 256x256 on the
//! GPU, with only `method` and `wavelengths` changed. The reference traces
//! the same scene (the same camera, sphere mesh and checker cube map, read
//! bilinearly at level 0 as the GPU does) once per wavelength every
//! [`REFERENCE_STEP_NM`] from 360 to 830 nm, each pass with the glass's
//! index at that wavelength (the Cauchy index the demo fits through the
//! three ratios) and coloured by the tabulated CIE 1931 functions
//! (`Spectrum::cie_1931`). It traces the demo's optics, one interface
//! (`max_depth` 0: the refracted and reflected rays read the surroundings
//! directly), but with the exact Fresnel reflectance, where the demo mixes
//! by the original's `(1 - n.v)^p`: that difference is the floor no
//! wavelength count goes below. The error is the FLIP mean of the whole
//! image (the sphere covers about 45% of it; the background is the same in
//! both); the CSV also gives the FLIP mean against a reference that traces
//! the sphere as solid glass (both interfaces, `max_depth` 8), what the
//! one-interface model itself costs, and the error of the same glass
//! without dispersion (every ratio 0.67), which only the Fresnel mix
//! leaves. The cost is the median GPU time of
//! the forward pass (11 frames, the first left out, median of
//! [`super::INTERVAL_ROUNDS`] interleaved rounds). The per-channel method
//! refracts the three ratios themselves, the spectral ones the Cauchy
//! index, so N = 3 differs from the reference by that fit as well as by
//! its sampling.

use super::interleaved_times;
use image::RgbaImage;
use lucent_eval::{Sweep, flip};
use lucent_gpu::GpuContext;
use lucent_lecture::{GlslDispersion, knobs_for, render_image};

/// The wavelength counts of the chart; 3 is the per-channel method.
pub const COUNTS: [u32; 6] = [3, 4, 8, 16, 32, 64];
/// The reference's wavelength step, nm: halving it changes the reference
/// by a FLIP mean of [`run`]'s `reference_self` column.
pub const REFERENCE_STEP_NM: f64 = lucent_lecture::DISPERSION_STEP_NM;
/// Image size of the sweep.
pub const SIZE: u32 = 256;

/// The knob settings of `n` wavelengths (3: per channel).
pub fn sets(n: u32) -> Vec<String> {
    if n == 3 { vec!["method=rgb".into()] } else { vec!["method=spectral".into(), format!("wavelengths={n}")] }
}

/// lucent-reference's spectral render of the demo's scene with the knob
/// settings `sets` at `size`, every `step_nm`, tracing `max_depth` bounces
/// (0: one interface; `lucent_lecture::traced_dispersion`).
pub fn reference(sets: &[String], size: u32, step_nm: f64, max_depth: u32) -> Result<RgbaImage, String> {
    let knobs = knobs_for::<GlslDispersion>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::traced_dispersion(&knobs, size, step_nm, max_depth).map_err(|e| e.to_string())
}

/// `dispersion`: FLIP mean against the one-interface spectral reference,
/// against the forward pass's GPU time.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let render = |n: u32, frames: u32| {
        let knobs = knobs_for::<GlslDispersion>(&sets(n)).map_err(|e| e.to_string())?;
        render_image::<GlslDispersion>(ctx, &knobs, (SIZE, SIZE), frames).map_err(|e| e.to_string())
    };
    let one_interface = reference(&[], SIZE, REFERENCE_STEP_NM, 0)?;
    let finer = reference(&[], SIZE, REFERENCE_STEP_NM / 2.0, 0)?;
    let solid = reference(&[], SIZE, REFERENCE_STEP_NM, 8)?;
    let mean = |a: &RgbaImage, b: &RgbaImage| flip(a, b).map(|f| f.stats).map_err(|e| e.to_string());
    let reference_self = mean(&one_interface, &finer)?.mean;
    // The same glass without dispersion (every ratio the green one), drawn
    // and traced: what the Fresnel mix alone costs.
    let flat = ["eta=0.67,0.67,0.67".to_string(), "method=rgb".to_string()];
    let no_dispersion = {
        let knobs = knobs_for::<GlslDispersion>(&flat).map_err(|e| e.to_string())?;
        let (image, _, _) = render_image::<GlslDispersion>(ctx, &knobs, (SIZE, SIZE), 1).map_err(|e| e.to_string())?;
        mean(&reference(&flat, SIZE, REFERENCE_STEP_NM, 0)?, &image)?.mean
    };
    let times = interleaved_times(COUNTS.len(), |i| {
        let (_, times, _) = render(COUNTS[i], 11)?;
        times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
    })?;
    let mut sweep = Sweep::new(
        "dispersion",
        "dispersion: N wavelengths vs a spectral ray trace",
        "FLIP mean against the traced spectral reference",
        "forward pass, 256x256",
    );
    for (n, ms) in COUNTS.into_iter().zip(times) {
        let (image, _, _) = render(n, 1)?;
        let f = mean(&one_interface, &image)?;
        let label = if n == 3 { "N=3 (per channel)".to_string() } else { format!("N={n}") };
        sweep.push(
            label,
            &[
                ("method", if n == 3 { "rgb" } else { "spectral" }.into()),
                ("wavelengths", n.to_string()),
                ("flip_p99", format!("{:.4}", f.p99)),
                ("flip_vs_solid_glass", format!("{:.4}", mean(&solid, &image)?.mean)),
                ("reference_self", format!("{reference_self:.5}")),
                ("no_dispersion_floor", format!("{no_dispersion:.4}")),
            ],
            ms,
            f64::from(f.mean),
        );
        let knobs = knobs_for::<GlslDispersion>(&sets(n)).map_err(|e| e.to_string())?;
        let material = GlslDispersion::material(&knobs.typed()).map_err(|e| e.to_string())?;
        sweep.set_last_ops(super::model_ops(ctx, lucent_light::Model::DISPERSION, &material, &[])?);
    }
    Ok(sweep)
}
