//! Depth textures read back where they cannot be copied to buffers (GL):
//! drawn bit for bit into an `R32Uint` target, which can.

use crate::{GpuContext, GpuError};

/// The readback's WGSL.
pub const DEPTH_READBACK_WGSL: &str = include_str!("depth_readback.wgsl");

/// [`crate::read_depth`] where depth textures cannot be copied to buffers:
/// the depths' bits are drawn into an `R32Uint` target, which can.
pub(crate) fn read_depth_by_drawing(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<Vec<f32>, GpuError> {
    let what = "the depth readback pipeline";
    let module = crate::hook::module(ctx, what, DEPTH_READBACK_WGSL, 1)?;
    let pipeline = crate::fullscreen::fullscreen_pipeline(
        ctx,
        what,
        &module,
        None,
        "fs_copy_depth",
        wgpu::TextureFormat::R32Uint,
        None,
    )?;
    let target =
        crate::RenderTarget::with_format(ctx, texture.width(), texture.height(), wgpu::TextureFormat::R32Uint)?;
    let view = texture.create_view(&Default::default());
    // `depth_readback.wgsl` declares its one binding at 1.
    let layout = pipeline.get_bind_group_layout(0);
    let group = crate::bind::group_from(&ctx.device, what, &layout, 1, &[wgpu::BindingResource::TextureView(&view)]);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    {
        let mut pass = crate::fullscreen::begin_pass(
            &mut encoder,
            what,
            &target.color_view,
            wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            None,
        );
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &group, &[]);
        crate::hook::bind_render_implied(ctx, &mut pass, &pipeline, 1);
        pass.draw(0..3, 0..1);
    }
    ctx.queue.submit([encoder.finish()]);
    let bytes = crate::read_texture(ctx, &target.color)?;
    Ok(bytes.chunks_exact(4).map(|b| f32::from_bits(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))).collect())
}
