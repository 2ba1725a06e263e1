//! One module per technique.

pub mod ao;
pub mod cie;
pub mod diffuse;
pub mod dispersion;
pub mod dof;
pub mod fresnel;
pub mod kajiya_kay;
pub mod mipmap;
pub mod mirror;
pub mod reflection;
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

/// Rounds of timing per setting for [`interleaved_intervals`]: 9 is the
/// fewest for which the interval between the second-smallest and the
/// second-largest time holds the median with 95% confidence (96.1%).
pub const INTERVAL_ROUNDS: usize = 9;

/// [`interleaved_times`] with `rounds` rounds: each setting's median
/// with its confidence interval (`lucent_eval::median_interval`): two
/// settings rank only where their intervals separate.
pub fn interleaved_intervals(
    settings: usize,
    rounds: usize,
    mut time: impl FnMut(usize) -> Result<f64, String>,
) -> Result<Vec<lucent_eval::Interval>, String> {
    let mut samples = vec![Vec::with_capacity(rounds); settings];
    for _ in 0..rounds {
        for (i, s) in samples.iter_mut().enumerate() {
            s.push(time(i)?);
        }
    }
    samples.iter().map(|s| lucent_eval::median_interval(s).ok_or_else(|| "no finite time".to_string())).collect()
}
