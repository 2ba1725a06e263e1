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
    let e = renderer.prepare(&ctx, &scene).unwrap_err();
    assert!(matches!(e, lucent_gpu::GpuError::Material { object: 1, .. }), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("object 1 has an invalid material"), "{e}");
    // A camera that cannot project is its own error, naming the lens.
    scene.objects[1].material.color.x = 0.5;
    scene.camera.lens.near = -1.0;
    let e = renderer.prepare(&ctx, &scene).unwrap_err();
    assert!(matches!(e, lucent_gpu::GpuError::Camera(_)), "{e:?}");
    assert!(e.to_string().contains("the camera cannot project: perspective depth range near = -1"), "{e}");
}

/// One renderer, two scenes: the second scene's mesh 0 is another mesh, so
/// drawing it with the meshes the renderer uploaded for the first would be
/// the wrong image; it is an error naming the mesh instead. Re-uploading it
/// (`replace_mesh`) or a renderer per scene draws it.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_scene_the_renderer_did_not_upload_is_refused_not_drawn_wrong() {
    use lucent_scene::{Camera, Mesh, Object, Scene, glam::Vec3};
    let ctx = ctx();
    let scene_with = |mesh: Mesh| {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, 1.0));
        let id = scene.add_mesh(mesh);
        scene.objects.push(Object::new(id));
        scene
    };
    let (cube, ball) = (scene_with(Mesh::cube(1.0)), scene_with(Mesh::sphere(0.8, 24, 12)));
    let target = RenderTarget::new(&ctx, 32, 32).unwrap();
    let mut renderer = lucent_gpu::ForwardRenderer::new(&ctx, target.format());
    let first = renderer.render_to_image(&ctx, &cube, &target).unwrap();
    let e = renderer.render_to_image(&ctx, &ball, &target).unwrap_err();
    assert!(matches!(&e, lucent_gpu::GpuError::ForeignMesh { index: 0, .. }), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("mesh 0 (sphere) is not the mesh this renderer uploaded"), "{e}");
    // The same scene again, and a copy of it, are the same meshes.
    renderer.render_to_image(&ctx, &cube, &target).unwrap();
    renderer.render_to_image(&ctx, &cube.clone(), &target).unwrap();
    // Told of the change, the renderer draws the ball; so does a fresh one.
    renderer.replace_mesh(&ctx, 0, &ball.meshes[0]).unwrap();
    let replaced = renderer.render_to_image(&ctx, &ball, &target).unwrap();
    let fresh = lucent_gpu::ForwardRenderer::new(&ctx, target.format()).render_to_image(&ctx, &ball, &target).unwrap();
    assert_eq!(replaced, fresh);
    assert_ne!(replaced, first);
    // A mesh edited in place is caught too.
    let mut edited = ball.clone();
    edited.meshes[0].vertices[0].position[0] += 0.1;
    assert!(renderer.render_to_image(&ctx, &edited, &target).is_err());
}

#[test]
fn a_mesh_over_the_buffer_limit_is_an_error_naming_it() {
    let mesh = lucent_scene::Mesh::sphere(1.0, 32, 16);
    let bytes = mesh.vertices.len() as u64 * std::mem::size_of::<lucent_scene::Vertex>() as u64;
    assert!(lucent_gpu::check_fits(&mesh, bytes).is_ok());
    let e = lucent_gpu::check_fits(&mesh, bytes - 1).unwrap_err().to_string();
    assert!(e.contains("mesh sphere") && e.contains("max_buffer_size") && e.contains("split the mesh"), "{e}");
    assert!(lucent_gpu::fingerprint(&mesh) != lucent_gpu::fingerprint(&lucent_scene::Mesh::sphere(1.0, 32, 17)));
}
