//! A depth-of-field frame records the passes its method names, in order,
//! each timed under that name (what the timing reports list).

mod common;

use common::ctx;
use lucent_gpu::{PassTimer, RenderTarget};
use lucent_multipass::dof::{DofFrame, DofMethod, DofUniforms};
use lucent_scene::glam::{Vec2, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.5, 3.0), Vec3::ZERO, 1.0));
    let ball = scene.add_mesh(Mesh::sphere(0.8, 24, 12));
    scene.objects.push(Object::new(ball));
    scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 3.0), Vec3::ONE));
    scene
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_every_method_records_the_passes_it_names() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 48, 48).unwrap();
    let mut frame = DofFrame::new(ctx, target.format()).unwrap();
    let mut scene = scene();
    let camera = scene.camera;
    let uniforms = DofUniforms {
        lens: [20.0, 3.0, 8.0, camera.lens.near],
        options: [camera.lens.far, 16.0, 1.0, 0.0],
        axis: [0.0, 0.0, 1.0, 1.0],
    };
    let methods = [
        DofMethod::Original,
        DofMethod::Gather { half: false },
        DofMethod::Gather { half: true },
        DofMethod::CocOnly,
        DofMethod::Accumulation { aperture: vec![Vec2::ZERO, Vec2::new(0.02, 0.0), Vec2::new(0.0, 0.02)], focus: 3.0 },
    ];
    let mut timer = PassTimer::new(ctx, 16);
    for method in &methods {
        let timed = timer
            .time_frame(ctx, |encoder, timer| {
                let into = (&target.color_view, target.size());
                frame.encode(ctx, encoder, &mut scene, camera, method, &uniforms, into, timer)
            })
            .unwrap();
        let names: Vec<&str> = timed.passes.iter().map(|(n, _)| *n).collect();
        // Without timestamp queries nothing is timed (lavapipe and llvmpipe have them).
        let expected = if timer.is_gpu() { method.passes() } else { Vec::new() };
        assert_eq!(names, expected, "{method:?}");
    }
}
