//! The `texture` demo's filtering against its ground truth: the same scene
//! and view rendered at 8x the size per axis with trilinear mipmapping into
//! a half-float target, averaged 8x8 in linear light (the box integral of
//! the texture over each output pixel, up to a prefilter an eighth of a
//! pixel wide), compared by FLIP. The mipmap chart and automatic quality
//! both measure with these.

use crate::{DemoError, Knobs, Quality, QualitySpace, TextureDemo, frame_ms};
use lucent_gpu::{GpuContext, RenderTarget, read_texture, wgpu};
use lucent_reference::srgb_encode;

/// Samples per output pixel along each axis in the reference.
pub const TEXTURE_SUPERSAMPLE: u32 = 8;

/// The reference for the scene of `knobs` at `size` square: the demo at
/// `size * TEXTURE_SUPERSAMPLE` with trilinear mipmapping, box-averaged.
pub fn supersampled_texture(ctx: &GpuContext, knobs: &Knobs, size: u32) -> Result<image::RgbaImage, DemoError> {
    let (s, big) = (TEXTURE_SUPERSAMPLE, size * TEXTURE_SUPERSAMPLE);
    let mut knobs = knobs.clone();
    knobs.put_choice(crate::TextureKnobs::filter, crate::TexelFilter::Linear)?;
    knobs.put_choice(crate::TextureKnobs::mipmaps, crate::OnOff::On)?;
    let _turn = ctx.one_at_a_time();
    let target = RenderTarget::with_format(ctx, big, big, wgpu::TextureFormat::Rgba16Float)?;
    crate::render_once::<TextureDemo>(ctx, &knobs, &target)?;
    let bytes = read_texture(ctx, &target.color)?;
    let halves: Vec<f32> = bytes.chunks_exact(2).map(|c| half::f16::from_le_bytes([c[0], c[1]]).to_f32()).collect();
    let n = (s * s) as f32;
    Ok(image::RgbaImage::from_fn(size, size, |x, y| {
        let mut sum = [0.0f32; 3];
        for j in 0..s {
            for i in 0..s {
                let p = (((y * s + j) * big + x * s + i) * 4) as usize;
                for (c, v) in sum.iter_mut().enumerate() {
                    *v += halves[p + c];
                }
            }
        }
        image::Rgba([srgb_encode(sum[0] / n), srgb_encode(sum[1] / n), srgb_encode(sum[2] / n), 255])
    }))
}

/// FLIP mean of the demo's image for `knobs` against `reference`.
pub fn texture_flip(ctx: &GpuContext, knobs: &Knobs, reference: &image::RgbaImage) -> Result<f64, DemoError> {
    crate::flip_of::<TextureDemo>(ctx, knobs, reference)
}

/// `texture`'s automatic quality: filter and mipmaps (the mipmap chart's
/// settings), judged by FLIP against the supersampled reference.
pub const TEXTURE_QUALITY: Quality =
    Quality { space: texture_space, errors: texture_quality_errors, cost: frame_ms::<TextureDemo> };

fn texture_space(_: &Knobs) -> QualitySpace {
    let axes: [&[&str]; 2] = [&["mipmaps=off", "mipmaps=on"], &["filter=nearest", "filter=linear"]];
    QualitySpace::grid(&axes, "FLIP mean against the 8x8-supersampled reference")
}

fn texture_quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    let reference = supersampled_texture(ctx, base, crate::QUALITY_SIZE)?;
    candidates.iter().map(|k| texture_flip(ctx, k, &reference)).collect()
}
