//! Kajiya-Kay anisotropy (9.d3d.hlslanis): the analytic WGSL against its
//! f64 reference, and the original's lookup table at several resolutions,
//! read on the GPU through its filtered lookup, against the analytic model
//! in f64, each against the GPU time of the `hlslanis` demo's forward pass.

use super::{as_uploaded, interleaved_times};
use lucent_eval::Sweep;
use lucent_gpu::{GpuContext, GpuTexture, ModelSample, TextureSlot, evaluate_model};
use lucent_lecture::{HlslAnis, knobs_for, render_image};
use lucent_light::{Model, ModelInput, ModelTextures, aniso_lut_table, random_inputs};

/// The exponent of every input: the table bakes one in, and 48 is the
/// demo's default.
pub const EXPONENT: f64 = 48.0;
/// Texels per side of the lookup tables swept.
pub const LUT_SIZES: [usize; 7] = [4, 8, 16, 32, 64, 128, 256];
/// Random inputs per measurement.
pub const INPUTS: usize = 10_000;

/// The inputs every error is measured on: [`INPUTS`] seeded random points,
/// lights and materials (lucent-light's `random_inputs`), all with exponent
/// [`EXPONENT`].
pub fn inputs() -> Vec<ModelInput> {
    random_inputs(INPUTS, 0x4B41_4A49, (EXPONENT, EXPONENT))
}

fn summary(errors: impl Iterator<Item = f64>) -> (f64, f64) {
    let (max, sum, n) = errors.fold((0.0f64, 0.0, 0usize), |(m, s, n), e| (m.max(e), s + e, n + 1));
    (max, sum / n.max(1) as f64)
}

/// (max, mean) over `inputs` of the largest channel of
/// |lookup method - analytic|, both on the CPU in f64, the lookup method
/// reading the `size` x `size` table for [`EXPONENT`] rounded to half floats
/// as it is uploaded: the method's own error (resolution, bilinear
/// filtering and half-float storage) as the CPU twin models it. The chart
/// measures the GPU's lookup instead ([`gpu_lut_error`]); a test checks the
/// two agree.
pub fn lut_error(size: usize, inputs: &[ModelInput]) -> (f64, f64) {
    let table = as_uploaded(&aniso_lut_table(size, EXPONENT));
    let plain = ModelTextures::default();
    summary(inputs.iter().map(|i| {
        (i.shade(Model::ANISO_LUT, &ModelTextures::albedo(&table)) - i.shade(Model::KAJIYA_KAY, &plain))
            .abs()
            .max_element()
    }))
}

/// (max, mean) over `inputs` of the largest channel of |GPU lookup -
/// analytic f64|: the WGSL `AnisoLut` model evaluated on the GPU
/// (`evaluate_model`), reading the `size` x `size` table uploaded as the
/// demo uploads it and filtered by the GPU's sampler, against the f64
/// analytic model. This is what the chart draws: the hardware's filtering
/// (fixed-point weights) and f32 arithmetic included.
pub fn gpu_lut_error(ctx: &GpuContext, size: usize, inputs: &[ModelInput]) -> Result<(f64, f64), String> {
    let table = aniso_lut_table(size, EXPONENT);
    let texture = GpuTexture::from_lut(ctx, "kajiya-kay table", &table).map_err(|e| e.to_string())?;
    let samples: Vec<ModelSample> = inputs.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx, Model::ANISO_LUT, &samples, &[(TextureSlot::Albedo, &texture)])
        .map_err(|e| e.to_string())?;
    Ok(summary(inputs.iter().zip(&gpu).map(|(i, g)| {
        (i.shade(Model::KAJIYA_KAY, &ModelTextures::default()) - glam::Vec3::from_slice(&g[..3]).as_dvec3())
            .abs()
            .max_element()
    })))
}

/// (max, mean) over `inputs` of the largest channel of |WGSL - f64| of the
/// analytic model, evaluated on the GPU by `evaluate_model`.
pub fn gpu_error(ctx: &GpuContext, inputs: &[ModelInput]) -> Result<(f64, f64), String> {
    let samples: Vec<ModelSample> = inputs.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx, Model::KAJIYA_KAY, &samples, &[]).map_err(|e| e.to_string())?;
    Ok(summary(inputs.iter().zip(&gpu).map(|(i, g)| {
        (i.shade(Model::KAJIYA_KAY, &ModelTextures::default()) - glam::Vec3::from_slice(&g[..3]).as_dvec3())
            .abs()
            .max_element()
    })))
}

/// Median GPU time of the `hlslanis` forward pass at 256x256 (11 frames,
/// the first left out) with the knobs `sets`; [`run`] takes the median of
/// [`super::INTERVAL_ROUNDS`] interleaved rounds of it.
fn forward_ms(ctx: &GpuContext, sets: &[String]) -> Result<f64, String> {
    let knobs = knobs_for::<HlslAnis>(sets).map_err(|e| e.to_string())?;
    let (_, times, _) = render_image::<HlslAnis>(ctx, &knobs, (256, 256), 11).map_err(|e| e.to_string())?;
    times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
}

/// `kajiyakay`: the analytic model's GPU error and the lookup table's error
/// per size, each against the cost of the demo's forward pass with that
/// method. The error axis is max |difference| over the inputs; the CSV
/// also has the mean.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "kajiyakay",
        "Kajiya-Kay: analytic WGSL vs f64; lookup table vs analytic",
        "max |error| over 10k inputs (exponent 48)",
        "hlslanis forward pass, 256x256",
    );
    let inputs = inputs();
    let exponent = format!("exponent={EXPONENT}");
    let mut knobs = vec![vec!["method=analytic".to_string(), exponent.clone()]];
    knobs.extend(LUT_SIZES.map(|size| vec!["method=lut".into(), format!("lut_size={size}"), exponent.clone()]));
    let times = interleaved_times(knobs.len(), |i| forward_ms(ctx, &knobs[i]))?;
    let (max, mean) = gpu_error(ctx, &inputs)?;
    sweep.push(
        "analytic",
        &[
            ("method", "analytic".into()),
            ("lut_size", "-".into()),
            ("exponent", EXPONENT.to_string()),
            ("compared", "WGSL vs f64".into()),
            ("mean_error", format!("{mean:.4e}")),
        ],
        times[0],
        max,
    );
    let mut material = inputs[0].material;
    material.exponent = EXPONENT;
    sweep.set_last_ops(super::model_ops(ctx, Model::KAJIYA_KAY, &material, &[])?);
    for (size, ms) in LUT_SIZES.into_iter().zip(&times[1..]) {
        let (max, mean) = gpu_lut_error(ctx, size, &inputs)?;
        sweep.push(
            format!("LUT {size}"),
            &[
                ("method", "lut".into()),
                ("lut_size", size.to_string()),
                ("exponent", EXPONENT.to_string()),
                ("compared", "GPU lookup of the f16 table vs analytic (f64)".into()),
                ("mean_error", format!("{mean:.4e}")),
            ],
            *ms,
            max,
        );
        let table = GpuTexture::from_lut(ctx, "kajiya-kay table", &aniso_lut_table(size, EXPONENT))
            .map_err(|e| e.to_string())?;
        sweep.set_last_ops(super::model_ops(ctx, Model::ANISO_LUT, &material, &[(TextureSlot::Albedo, &table)])?);
    }
    Ok(sweep)
}
