//! The `texture` demo's filtering against its ground truth: the same scene
//! and view rendered at 8x the size per axis with trilinear mipmapping into
//! a half-float target, averaged 8x8 in linear light (the box integral of
//! the texture over each output pixel, up to a prefilter an eighth of a
//! pixel wide), compared by FLIP. The mipmap chart and automatic quality
//! both measure with these.

use crate::{Demo, DemoError, Frame, FrameTarget, Knobs, TextureDemo, render_image};
use lucent_gpu::{GpuContext, PassTimer, RenderTarget, read_texture, wgpu};
use lucent_reference::srgb_encode;

/// Samples per output pixel along each axis in the reference.
pub const TEXTURE_SUPERSAMPLE: u32 = 8;

/// The reference for the scene of `knobs` at `size` square: the demo at
/// `size * TEXTURE_SUPERSAMPLE` with trilinear mipmapping, box-averaged.
pub fn supersampled_texture(ctx: &GpuContext, knobs: &Knobs, size: u32) -> Result<image::RgbaImage, DemoError> {
    let (s, big) = (TEXTURE_SUPERSAMPLE, size * TEXTURE_SUPERSAMPLE);
    let mut knobs = knobs.clone();
    knobs.set("filter=linear")?;
    knobs.set("mipmaps=on")?;
    let target = RenderTarget::with_format(ctx, big, big, wgpu::TextureFormat::Rgba16Float)?;
    let mut demo = TextureDemo::new(ctx, target.format(), &knobs)?;
    let frame =
        FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size: (big, big) };
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let camera = TextureDemo::initial_view().camera(1.0);
    demo.render(&camera, Frame { ctx, target: &frame, encoder: &mut encoder, timer: &mut PassTimer::new(ctx, 1) })?;
    ctx.queue.submit([encoder.finish()]);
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
    let (gpu, _, _) = render_image::<TextureDemo>(ctx, knobs, (reference.width(), reference.height()), 1)?;
    let s = lucent_eval::flip(reference, &gpu).map_err(|e| DemoError::Usage(format!("FLIP: {e}")))?.stats;
    Ok(f64::from(s.mean))
}
