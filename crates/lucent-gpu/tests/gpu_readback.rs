//! Readback handles wgpu's 256-byte row alignment at any width, and the
//! sRGB target encodes exactly once.

mod common;

use common::ctx;
use lucent_gpu::{GpuError, RenderTarget, read_texture, read_texture_rgba8, wgpu};

fn upload_pattern(width: u32, height: u32) -> (wgpu::Texture, Vec<u8>) {
    let ctx = ctx();
    let texture = ctx.device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::COPY_DST | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let data: Vec<u8> = (0..width * height * 4).map(|i| (i * 7 + i / 1031) as u8).collect();
    ctx.queue.write_texture(
        texture.as_image_copy(),
        &data,
        wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(width * 4), rows_per_image: Some(height) },
        wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
    );
    (texture, data)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_readback_strips_row_padding_at_any_width() {
    for (w, h) in [(1, 1), (3, 5), (63, 2), (64, 3), (65, 4), (257, 3), (300, 7)] {
        let (texture, data) = upload_pattern(w, h);
        let back = read_texture(ctx(), &texture).unwrap();
        assert_eq!(back.len(), data.len(), "{w}x{h}");
        assert!(back == data, "{w}x{h}: pixels differ after readback");
        let img = read_texture_rgba8(ctx(), &texture).unwrap();
        assert_eq!(img.dimensions(), (w, h));
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_srgb_target_stores_linear_half_as_188() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 5, 3).unwrap();
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &target.color_view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r: 0.5, g: 0.5, b: 0.5, a: 1.0 }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    ctx.queue.submit([encoder.finish()]);
    let img = read_texture_rgba8(ctx, &target.color).unwrap();
    for p in img.pixels() {
        // 188 is sRGB(0.5); about 223 would mean gamma applied twice.
        assert!((i32::from(p[0]) - 188).abs() <= 1, "linear 0.5 read back as {p:?}");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_bad_target_sizes_are_errors() {
    let max = ctx().device.limits().max_texture_dimension_2d;
    for (w, h) in [(0, 10), (10, 0), (max + 1, 1)] {
        match RenderTarget::new(ctx(), w, h) {
            Err(GpuError::TargetSize { width, height, .. }) => assert_eq!((width, height), (w, h)),
            Err(e) => panic!("{w}x{h}: unexpected error {e}"),
            Ok(_) => panic!("{w}x{h}: accepted"),
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_timer_asked_for_more_passes_than_a_query_set_holds_is_clamped() {
    // `capacity * 2` queries used to overflow u32 (and exceed wgpu's 4096).
    let mut timer = lucent_gpu::PassTimer::new(ctx(), u32::MAX);
    timer.begin_frame();
    if timer.is_gpu() {
        for i in 0..2048 {
            assert!(timer.pass("pass").is_some(), "pass {i} of the 2048 a query set holds is untimed");
        }
        assert!(timer.pass("one too many").is_none(), "past the capacity a pass runs untimed");
    }
}
