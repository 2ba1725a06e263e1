//! GPU faults come back as errors: a lost device and an error outside any
//! error scope end in a `GpuError` from `wait_idle`, not a panic or a hang.

use lucent_gpu::{AdapterRequest, GpuContext, GpuError, RenderTarget, wgpu};

fn ctx() -> GpuContext {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

fn clear(ctx: &GpuContext, target: &RenderTarget) {
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("clear"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &target.color_view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::RED), store: wgpu::StoreOp::Store },
        })],
        ..Default::default()
    });
    ctx.queue.submit([encoder.finish()]);
}

/// `Device::destroy` is how a test loses a device on purpose: the work
/// after it, and the wait for it, end in `DeviceLost` with a message that
/// says what to do.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_lost_device_is_an_error_with_a_message() {
    let ctx = ctx();
    let target = RenderTarget::new(&ctx, 16, 16).unwrap();
    clear(&ctx, &target);
    ctx.wait_idle().expect("a healthy device waits without error");
    ctx.device.destroy();
    clear(&ctx, &target);
    let e = ctx.wait_idle().expect_err("a destroyed device must not wait as if healthy");
    let message = e.to_string();
    assert!(matches!(e, GpuError::DeviceLost { .. }), "{message}");
    assert!(message.contains("lost") && message.contains("restart the program"), "{message}");
    // Reading back after the loss is an error too, not a hang.
    assert!(lucent_gpu::read_texture_rgba8(&ctx, &target.color).is_err());
}

/// An invalid call outside any scope (a buffer both mappable for reading
/// and a storage buffer) is recorded and returned by the next wait, once.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_an_error_outside_a_scope_is_returned_not_a_panic() {
    let ctx = ctx();
    let _bad = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("invalid usages"),
        size: 16,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    let e = ctx.wait_idle().expect_err("the invalid buffer is reported");
    assert!(matches!(e, GpuError::Validation { .. }), "{e}");
    assert!(e.to_string().contains("outside any error scope"), "{e}");
    ctx.wait_idle().expect("reported once");
}

/// The forward renderer checks every object's material before drawing: a
/// field set out of range is an error naming the object, not NaN pixels.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_an_invalid_material_is_refused_by_the_forward_renderer() {
    use lucent_scene::{Camera, Mesh, Object, Scene, glam::Vec3};
    let ctx = ctx();
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, 1.0));
    let mesh = scene.add_mesh(Mesh::cube(1.0));
    scene.objects.push(Object::new(mesh));
    scene.objects.push(Object::new(mesh));
    scene.objects[1].material.color.x = f64::NAN;
    let mut renderer = lucent_gpu::ForwardRenderer::new(&ctx, wgpu::TextureFormat::Rgba8UnormSrgb);
    let e = renderer.prepare(&ctx, &scene).unwrap_err().to_string();
    assert!(e.contains("object 1 has an invalid material"), "{e}");
}
