//! Texture filtering on the `texture` demo's receding checker plane:
//! nearest and bilinear texels of level 0, nearest-level and trilinear
//! mipmapping, each against the cost of the forward pass.
//!
//! The error is the FLIP mean of the 256x256 image against a supersampled
//! reference of the same scene and view: rendered at 2048x2048 (64 samples
//! per output pixel, the largest target the downlevel limits allow) with
//! trilinear mipmapping into a half-float target, averaged 8x8 in linear
//! light, then encoded to sRGB as the target would. That is the box
//! integral of the texture over each output pixel, up to a prefilter an
//! eighth of a pixel wide: fine enough not to blur the result, and unlike a
//! supersampled level-0 render it does not alias near the horizon, where
//! even a 2048-pixel footprint covers dozens of texels (its moiré would not
//! average out over 64 samples). It does not favour the mipmapped settings:
//! their blur is a whole pixel wide and isotropic, the reference's is not.

use super::interleaved_times;
use lucent_eval::{Sweep, flip};
use lucent_gpu::GpuContext;
use lucent_lecture::{TextureDemo, knobs_for, render_image};

/// Output size, and the reference's supersampling factor per axis.
pub const SIZE: u32 = 256;
/// Samples per output pixel along each axis in the reference.
pub const SUPERSAMPLE: u32 = lucent_lecture::TEXTURE_SUPERSAMPLE;

/// The swept settings: label and the `texture` demo's knobs.
pub const SETTINGS: [(&str, [&str; 2]); 4] = [
    ("nearest", ["filter=nearest", "mipmaps=off"]),
    ("linear", ["filter=linear", "mipmaps=off"]),
    ("nearest mip", ["filter=nearest", "mipmaps=on"]),
    ("trilinear", ["filter=linear", "mipmaps=on"]),
];

/// The reference: the demo at `SIZE * SUPERSAMPLE` with trilinear
/// mipmapping, in linear half floats, box-averaged to `SIZE` and encoded to
/// sRGB 8-bit (`lucent_lecture::supersampled_texture`).
pub fn reference(ctx: &GpuContext) -> Result<image::RgbaImage, String> {
    let knobs = knobs_for::<TextureDemo>(&[]).map_err(|e| e.to_string())?;
    lucent_lecture::supersampled_texture(ctx, &knobs, SIZE).map_err(|e| e.to_string())
}

/// Median GPU time of the demo's forward pass at `SIZE` (11 frames, the
/// first left out) with the knobs `sets`.
fn forward_ms(ctx: &GpuContext, sets: &[&str]) -> Result<f64, String> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<TextureDemo>(&sets).map_err(|e| e.to_string())?;
    let (_, times, _) = render_image::<TextureDemo>(ctx, &knobs, (SIZE, SIZE), 11).map_err(|e| e.to_string())?;
    times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
}

/// `mipmap`: FLIP mean against the supersampled reference of each setting,
/// against the forward pass's GPU time (the median of
/// [`super::INTERVAL_ROUNDS`] interleaved rounds).
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "mipmap",
        "texture filtering on a receding checker plane, 256x256",
        "FLIP mean against an 8x8-supersampled reference",
        "texture forward pass, 256x256",
    );
    let reference = reference(ctx)?;
    let times = interleaved_times(SETTINGS.len(), |i| forward_ms(ctx, &SETTINGS[i].1))?;
    let counting = super::counting_context()?;
    for ((label, sets), ms) in SETTINGS.iter().zip(times) {
        let sets_owned: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let knobs = knobs_for::<TextureDemo>(&sets_owned).map_err(|e| e.to_string())?;
        let (image, _, _) = render_image::<TextureDemo>(ctx, &knobs, (SIZE, SIZE), 1).map_err(|e| e.to_string())?;
        let stats = flip(&reference, &image).map_err(|e| e.to_string())?.stats;
        sweep.push(
            *label,
            &[("knobs", sets.join(" ")), ("flip_p99", format!("{:.4}", stats.p99))],
            ms,
            f64::from(stats.mean),
        );
        sweep.set_last_ops(super::frame_ops::<TextureDemo>(&counting, &sets_owned, SIZE, 2)?);
    }
    Ok(sweep)
}
