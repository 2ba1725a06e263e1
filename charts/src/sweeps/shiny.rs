//! The shiny model's exponent: WGSL `pow(x, e)` is `exp2(e * log2(x))` in
//! f32, so its error grows with `e`; the cost of the forward pass does not.

use lucent_eval::Sweep;
use lucent_gpu::{GpuContext, ModelSample, evaluate_model};
use lucent_lecture::{Shiny, knobs_for, render_image};
use lucent_light::{Model, ModelTextures, random_inputs};

const EXPONENTS: [f64; 10] = [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0];

/// Sweeps the exponent: error is the largest |GPU - f64| over 10,000 random
/// inputs at that exponent; time is the GPU time of the `shiny` demo's
/// forward pass at 256x256, the median of interleaved rounds with its
/// interval.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "shiny",
        "shiny: Phong exponent, WGSL pow vs f64",
        "max |GPU - f64| over 10k inputs",
        "forward pass, 256x256",
    );
    let times = super::interleaved_times(EXPONENTS.len(), |i| {
        let knobs = knobs_for::<Shiny>(&[format!("exponent={}", EXPONENTS[i])]).map_err(|e| e.to_string())?;
        let (_, times, _) = render_image::<Shiny>(ctx, &knobs, (256, 256), 11).map_err(|e| e.to_string())?;
        times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
    })?;
    for (e, time) in EXPONENTS.into_iter().zip(times) {
        let inputs = random_inputs(10_000, 7, (e, e));
        let samples: Vec<ModelSample> = inputs.iter().map(ModelSample::from).collect();
        let gpu = evaluate_model(ctx, Model::SHINY, &samples, &[]).map_err(|e| e.to_string())?;
        let error = inputs
            .iter()
            .zip(&gpu)
            .map(|(i, g)| {
                (i.shade(Model::SHINY, &ModelTextures::default()) - glam::Vec3::from_slice(&g[..3]).as_dvec3())
                    .abs()
                    .max_element()
            })
            .fold(0.0, f64::max);
        sweep.push(format!("e={e}"), &[("exponent", e.to_string())], time, error);
        let mut material = inputs[0].material;
        material.exponent = e;
        sweep.set_last_ops(super::model_ops(ctx, Model::SHINY, &material, &[])?);
    }
    Ok(sweep)
}
