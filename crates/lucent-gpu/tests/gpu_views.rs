//! One forward renderer, many views in one submission: each view keeps its
//! own uniforms and draw list, and a handle of another renderer or of an
//! earlier prepare is refused (a cube capture through one renderer is
//! lucent-multipass's test).

mod common;

use common::ctx;
use lucent_gpu::{ForwardRenderer, GpuError, RenderTarget, read_texture_rgba8};
use lucent_light::{Material, Model};
use lucent_scene::glam::{DVec3, Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// A red ball, and (with `extra`) a blue cube beside it: the second scene
/// shares the first's meshes and adds one.
fn scene(extra: bool, eye: Vec3) -> Scene {
    let mut scene = Scene::new(Camera::looking_at(eye, Vec3::ZERO, 1.0));
    let ball = scene.add_mesh(Mesh::sphere(0.8, 24, 12));
    let mut red = Object::new(ball);
    red.material = Material::matte(DVec3::new(0.9, 0.1, 0.1));
    scene.objects.push(red);
    if extra {
        let cube = scene.add_mesh(Mesh::cube(0.6));
        let mut blue = Object::new(cube);
        blue.transform = Mat4::from_translation(Vec3::new(1.2, 0.0, 0.0));
        blue.model = Model::SHINY;
        blue.material = Material::lecture_plastic(DVec3::new(0.1, 0.2, 0.9));
        scene.objects.push(blue);
    }
    scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 3.0), Vec3::ONE));
    scene
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_two_views_in_one_submission_draw_what_each_was_prepared_with() {
    let ctx = ctx();
    let (a, b) = (scene(false, Vec3::new(0.0, 0.0, 3.0)), scene(true, Vec3::new(1.0, 1.0, 4.0)));
    let targets = [RenderTarget::new(ctx, 48, 48).unwrap(), RenderTarget::new(ctx, 48, 48).unwrap()];
    let mut renderer = ForwardRenderer::new(ctx, targets[0].format());
    let views = [
        renderer.prepare_view(ctx, &a, 0, targets[0].format()).unwrap(),
        renderer.prepare_view(ctx, &b, 1, targets[1].format()).unwrap(),
    ];
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    for (view, t) in views.iter().zip(&targets) {
        renderer.encode(view, &mut encoder, &t.color_view, &t.depth_view, None).unwrap();
    }
    ctx.queue.submit([encoder.finish()]);
    let together: Vec<_> = targets.iter().map(|t| read_texture_rgba8(ctx, &t.color).unwrap()).collect();
    // Each scene alone, on a renderer of its own.
    let alone: Vec<_> = [&a, &b]
        .iter()
        .map(|s| ForwardRenderer::new(ctx, targets[0].format()).render_to_image(ctx, s, &targets[0]).unwrap())
        .collect();
    assert_eq!(together, alone, "a view drew another view's camera or objects");
    assert_ne!(alone[0], alone[1]);
    assert_eq!(renderer.built_models(), [Model::DIFFUSE, Model::SHINY]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_stale_or_foreign_view_is_an_error_not_a_wrong_image() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 32, 32).unwrap();
    let (a, b) = (scene(false, Vec3::new(0.0, 0.0, 3.0)), scene(true, Vec3::new(0.0, 0.0, 3.0)));
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    let mut other = ForwardRenderer::new(ctx, target.format());
    let old = renderer.prepare(ctx, &a).unwrap();
    let new = renderer.prepare(ctx, &b).unwrap();
    let theirs = other.prepare(ctx, &a).unwrap();
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let mut encode = |r: &ForwardRenderer, v| r.encode(v, &mut encoder, &target.color_view, &target.depth_view, None);
    assert!(matches!(encode(&renderer, &old), Err(GpuError::StaleView { index: 0 })));
    assert!(matches!(encode(&renderer, &theirs), Err(GpuError::ForeignView { index: 0 })));
    assert!(matches!(encode(&other, &new), Err(GpuError::ForeignView { .. })));
    encode(&renderer, &new).unwrap();
    encode(&other, &theirs).unwrap();
    let e = GpuError::StaleView { index: 0 }.to_string();
    assert!(e.contains("prepared again") && e.contains("latest prepare_view"), "{e}");
}

/// A mesh handle carried from one scene to another is refused where the
/// index alone would have drawn the other scene's mesh at that index.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_another_scenes_mesh_handle_is_an_error_not_a_wrong_image() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 32, 32).unwrap();
    let (a, mut b) = (scene(false, Vec3::new(0.0, 0.0, 3.0)), scene(true, Vec3::new(0.0, 0.0, 3.0)));
    // b's cube (its mesh 1) drawn with a's ball handle (a's mesh 0): b has a
    // mesh 0 too, its own ball, which is what an index would draw.
    b.objects[1].mesh = a.objects[0].mesh;
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    let e = renderer.prepare(ctx, &b).expect_err("another scene's handle is refused");
    assert!(matches!(&e, GpuError::SceneInput(lucent_scene::SceneError::Object { object: 1, .. })), "{e}");
    assert!(e.to_string().contains("belongs to another Scene"), "{e}");
    // The same scene with its own handle draws.
    b.objects[1].mesh = b.objects[0].mesh;
    renderer.prepare(ctx, &b).unwrap();
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_render_target_drawn_in_one_view_is_the_texture_of_the_next() {
    use lucent_scene::glam::Quat;
    let ctx = ctx();
    let inner = RenderTarget::new(ctx, 32, 32).unwrap();
    let outer = RenderTarget::new(ctx, 32, 32).unwrap();
    // The red ball alone fills the middle of the offscreen image ...
    let ball = scene(false, Vec3::new(0.0, 0.0, 2.0));
    // ... which an unlit plane facing the camera shows, filling the screen.
    let mut screen = Scene::new(Camera::looking_at(Vec3::new(0.0, 3.0, 0.0), Vec3::ZERO, 1.0));
    let plane = screen.add_mesh(Mesh::plane(4.0, 4.0, 1));
    let mut shown = Object::new(plane);
    shown.model = Model::UNLIT;
    shown.material = Material::matte(DVec3::ONE);
    shown.transform = Mat4::from_quat(Quat::IDENTITY);
    screen.objects.push(shown);
    let mut renderer = ForwardRenderer::new(ctx, inner.format());
    let first = renderer.prepare_view(ctx, &ball, 0, inner.format()).unwrap();
    let second = renderer.prepare_view(ctx, &screen, 1, outer.format());
    // The two scenes' mesh 0 differ: one renderer cannot draw both.
    assert!(second.is_err());
    let mut outer_renderer = ForwardRenderer::new(ctx, outer.format());
    let second = outer_renderer.prepare(ctx, &screen).unwrap();
    let texture = inner.texture(ctx, &lucent_texture::SamplerPreset::LINEAR_CLAMP);
    outer_renderer.set_texture(ctx, 0, lucent_gpu::TextureSlot::Albedo, &texture).unwrap();
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    renderer.encode(&first, &mut encoder, &inner.color_view, &inner.depth_view, None).unwrap();
    outer_renderer.encode(&second, &mut encoder, &outer.color_view, &outer.depth_view, None).unwrap();
    ctx.queue.submit([encoder.finish()]);
    let offscreen = read_texture_rgba8(ctx, &inner.color).unwrap();
    let shown = read_texture_rgba8(ctx, &outer.color).unwrap();
    let centre = offscreen.get_pixel(16, 16);
    assert!(centre[0] > 2 * centre[2].max(10), "the ball is red: {centre:?}");
    let middle = shown.get_pixel(16, 16);
    let diff = |a: u8, b: u8| a.abs_diff(b);
    assert!(
        diff(middle[0], centre[0]) <= 24 && diff(middle[2], centre[2]) <= 24,
        "the plane shows the offscreen image: {middle:?} against {centre:?}"
    );
}
