//! A cube capture through one forward renderer is the six face renders made
//! one by one, each read back through `capture.wgsl`; a face outside 0 to 5
//! and an empty cube are errors.

mod common;

use common::ctx;
use lucent_gpu::{ForwardRenderer, GpuError, PassTimer, RenderTarget};
use lucent_light::{Material, Model};
use lucent_multipass::MultipassError;
use lucent_multipass::reflection::{CubeCapture, CubeTarget};
use lucent_scene::glam::{DVec3, Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// A red ball and a blue shiny torus beside it, lit from above.
fn room() -> Scene {
    let mut room = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 1.0));
    let (ball, torus) = (room.add_mesh(Mesh::sphere(0.8, 24, 12)), room.add_mesh(Mesh::torus(0.5, 0.2, 24, 12)));
    room.objects.push(Object { material: Material::matte(DVec3::new(0.9, 0.1, 0.1)), ..Object::new(ball) });
    room.objects.push(Object {
        transform: Mat4::from_translation(Vec3::new(1.4, 0.0, 0.0)),
        model: Model::SHINY,
        material: Material::lecture_plastic(DVec3::new(0.1, 0.2, 0.9)),
        ..Object::new(torus)
    });
    room.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 3.0), Vec3::ONE));
    room.ambient = Vec3::splat(0.2);
    room
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_cube_capture_through_one_renderer_is_six_face_renders() {
    let ctx = ctx();
    let (size, format) = (32, lucent_gpu::wgpu::TextureFormat::Rgba8UnormSrgb);
    let mut room = room();
    let capture = CubeCapture { at: Vec3::new(0.0, 0.0, 2.5), near: 0.05, far: 20.0, first_view: 3 };
    let cube = CubeTarget::new(ctx, size, format).unwrap();
    let mut renderer = ForwardRenderer::new(ctx, format);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    capture.encode(ctx, &mut renderer, &mut room, &cube, &mut encoder, &mut PassTimer::new(ctx, 8)).unwrap();
    ctx.queue.submit([encoder.finish()]);
    let target = RenderTarget::new(ctx, size, size).unwrap();
    let mut lit = 0;
    for face in 0..6 {
        room.camera = Camera::cube_face(capture.at, face, capture.near, capture.far);
        let alone = ForwardRenderer::new(ctx, format).render_to_image(ctx, &room, &target).unwrap();
        assert_eq!(cube.read_face(ctx, face).unwrap(), alone.as_raw().as_slice(), "face {face}");
        lit += usize::from(alone.pixels().any(|p| p[0] > 100 || p[2] > 100));
    }
    // From +z the objects are behind the point: the -Z face sees them.
    assert!(lit >= 1, "no face saw the objects");
    let bad = capture.prepare_face(ctx, &mut renderer, &mut room, 6, format, 64);
    assert!(bad.unwrap_err().to_string().contains("faces are 0 to 5"));
    assert!(matches!(CubeTarget::new(ctx, 0, format), Err(MultipassError::Gpu(GpuError::TargetSize { .. }))));
}
