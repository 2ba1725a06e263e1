//! One module per technique.

pub mod ao;
pub mod ao_detail;
pub mod cie;
pub mod diffuse;
pub mod dispersion;
pub mod dof;
pub mod fresnel;
pub mod kajiya_kay;
pub mod mipmap;
pub mod mirror;
pub mod msaa;
pub mod reference;
pub mod reflection;
pub mod scale;
pub mod shadow;
pub mod shiny;
pub mod thin_film;

use lucent_light::Lut2d;

/// A lookup table rounded to half floats, as `GpuTexture::from_lut` stores
/// it, so that the CPU reads exactly the texel values the GPU filters.
pub fn as_uploaded(lut: &Lut2d) -> Lut2d {
    lut.map(|t| t.map(|v| half::f16::from_f32(v).to_f32()))
}

/// Times `settings` settings in [`INTERVAL_ROUNDS`] interleaved rounds
/// (every setting once per round, in order) and returns each setting's
/// median with its 95% interval. `time(i)` is one measurement of setting
/// `i` (itself a median over frames). On a shared machine a burst of load
/// then lands on one round of several settings rather than on every frame
/// of one; the median over rounds drops it, and the interval says how far
/// apart two settings must be to rank.
pub fn interleaved_times(
    settings: usize,
    time: impl FnMut(usize) -> Result<f64, String>,
) -> Result<Vec<lucent_eval::Interval>, String> {
    interleaved_intervals(settings, INTERVAL_ROUNDS, time)
}

/// Rounds of timing per setting: automatic quality's too.
pub use lucent_eval::INTERVAL_ROUNDS;

/// [`interleaved_times`] with `rounds` rounds, through lucent-eval's one
/// timing loop ([`lucent_eval::interleaved`]): each setting's median with
/// its confidence interval; two settings rank only where their intervals
/// separate.
pub fn interleaved_intervals(
    settings: usize,
    rounds: usize,
    mut time: impl FnMut(usize) -> Result<f64, String>,
) -> Result<Vec<lucent_eval::Interval>, String> {
    /// A failure of the loop or of a measurement, as the charts report it.
    struct Failed(String);
    impl From<lucent_eval::EvalError> for Failed {
        fn from(e: lucent_eval::EvalError) -> Self {
            Self(e.to_string())
        }
    }
    lucent_eval::interleaved(settings, rounds, |i| time(i).map_err(Failed)).map_err(|Failed(e)| e)
}

/// A context on the charts' adapter (the same `WGPU_BACKEND` and
/// `WGPU_ADAPTER_NAME`) that counts what every frame executes
/// (`GpuContext::count_operations`), for `lucent_lecture::frame_ops`; its
/// frames are never timed.
pub fn counting_context() -> Result<lucent_gpu::GpuContext, String> {
    let request = lucent_gpu::AdapterRequest::from_env().map_err(|e| e.to_string())?;
    Ok(lucent_gpu::GpuContext::headless(&request).map_err(|e| e.to_string())?.count_operations())
}

/// `lucent_lecture::frame_ops` with its error as text.
pub fn frame_ops<D: lucent_lecture::Demo>(
    counting: &lucent_gpu::GpuContext,
    sets: &[String],
    size: u32,
    frame: u32,
) -> Result<lucent_eval::Ops, String> {
    let knobs = lucent_lecture::knobs_for::<D>(sets).map_err(|e| e.to_string())?;
    lucent_lecture::frame_ops::<D>(counting, &knobs, (size, size), frame).map_err(|e| e.to_string())
}

/// Inputs [`model_ops`] counts over: random points, lights and views
/// (lucent-light's `random_inputs`).
pub const OPS_INPUTS: usize = 256;

/// What `model` with `material` executes per shaded pixel on the GPU, the
/// mean over [`OPS_INPUTS`] random inputs with that material (lucent-gpu's
/// `model_cost`: counted from the shader's IR as it runs, so it follows
/// the material's method and loop counts). Textures as in
/// `evaluate_model`.
pub fn model_ops(
    ctx: &lucent_gpu::GpuContext,
    model: lucent_light::Model,
    material: &lucent_light::Material,
    textures: &[(lucent_gpu::TextureSlot, &lucent_gpu::GpuTexture)],
) -> Result<lucent_eval::Ops, String> {
    let samples: Vec<lucent_gpu::ModelSample> = lucent_light::random_inputs(OPS_INPUTS, 0x0C05_7000, (16.0, 16.0))
        .into_iter()
        .map(|mut i| {
            i.material = *material;
            lucent_gpu::ModelSample::from(&i)
        })
        .collect();
    let counts = lucent_gpu::model_cost(ctx, model, &samples, textures).map_err(|e| e.to_string())?;
    let mean = lucent_gpu::OpCount::mean(&counts);
    Ok(lucent_eval::Ops { alu: mean.alu, fetches: mean.fetches, invocations: None })
}
