//! A depth-of-field frame records the passes its method names, in order,
//! each timed under that name (what the timing reports list), planned by
//! lucent-graph with its images from the executor's pool.

mod common;

use common::ctx;
use lucent_gpu::{PassTimer, RenderTarget};
use lucent_graph::{PassStatus, Plan};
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

/// A lens whose circles reach 8 pixels, focused at 3.
fn uniforms(camera: &Camera) -> DofUniforms {
    DofUniforms {
        lens: [20.0, 3.0, 8.0, camera.lens.near],
        options: [camera.lens.far, 16.0, 1.0, 0.0],
        axis: [0.0, 0.0, 1.0, 1.0],
    }
}

/// Every method, the accumulation through three aperture points.
fn methods() -> [DofMethod; 5] {
    [
        DofMethod::Original,
        DofMethod::Gather { half: false },
        DofMethod::Gather { half: true },
        DofMethod::CocOnly,
        DofMethod::Accumulation { aperture: vec![Vec2::ZERO, Vec2::new(0.02, 0.0), Vec2::new(0.0, 0.02)], focus: 3.0 },
    ]
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_every_method_records_the_passes_it_names() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 48, 48).unwrap();
    let mut frame = DofFrame::new(ctx, target.format()).unwrap();
    let mut scene = scene();
    let (camera, uniforms, methods) = (scene.camera, uniforms(&scene.camera), methods());
    let mut timer = PassTimer::new(ctx, 16);
    // At one sample a pixel, then at four: the depth pass and the resolve join.
    for samples in [1, 4] {
        frame.set_samples(samples);
        for method in &methods {
            let timed = timer
                .time_frame(ctx, |encoder, timer| {
                    let into = (&target.color_view, target.size());
                    frame.encode(ctx, encoder, &mut scene, camera, method, &uniforms, into, timer)
                })
                .unwrap();
            let names: Vec<&str> = timed.passes.iter().map(|(n, _)| *n).collect();
            // Without timestamp queries nothing is timed (lavapipe and llvmpipe have them).
            let expected = if timer.is_gpu() { method.passes_at(samples) } else { Vec::new() };
            assert_eq!(names, expected, "{method:?} at {samples} samples");
        }
    }
    assert_eq!(methods[1].passes_at(4), ["scene depth", "scene", "resolve", "coc", "gather", "present"]);
}

/// Each method's frame as the graph plans it: every pass runs, the
/// images are transients the pool shares where their lifetimes do not
/// overlap (the scene, once the coc pass read it, holds the gather's or
/// the blur's result; every pinhole frame of an accumulation lives in one
/// texture), the accumulation's sum is a pooled buffer, and a second frame
/// of the same size takes every texture and buffer from the pool: it
/// plans the same and the pool holds no more than after the first.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_every_method_runs_on_the_graph_and_reuses_its_pool() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 48, 32).unwrap();
    let mut scene = scene();
    let (camera, uniforms, methods) = (scene.camera, uniforms(&scene.camera), methods());
    let mut timer = PassTimer::new(ctx, 16);
    let mut draw = |frame: &mut DofFrame, method: &DofMethod| {
        timer
            .time_frame(ctx, |encoder, timer| {
                let into = (&target.color_view, target.size());
                frame.encode(ctx, encoder, &mut scene, camera, method, &uniforms, into, timer)
            })
            .unwrap();
        frame.last_plan.clone().expect("a frame was planned")
    };
    // Which images share the texture that holds `name`.
    let sharing = |plan: &Plan, name: &str| -> Vec<String> {
        let holds =
            |p: &lucent_graph::PhysicalTexture| p.residents.iter().any(|r| plan.resources[r.index()].name == name);
        let p = plan.physical.iter().find(|p| holds(p)).unwrap_or_else(|| panic!("{name} has a texture"));
        p.residents.iter().map(|r| plan.resources[r.index()].name.clone()).collect()
    };
    let mut shown = String::new();
    let mut all = DofFrame::new(ctx, target.format()).unwrap();
    for method in &methods {
        let mut frame = DofFrame::new(ctx, target.format()).unwrap();
        let first = draw(&mut frame, method);
        let pooled = (frame.pooled(), frame.pooled_buffers());
        assert_eq!(first.count(PassStatus::Run), first.passes.len(), "{method:?}: every pass reaches the screen");
        // Every texture but the external screen is a pooled transient.
        assert_eq!(pooled.0, first.physical.len() - 1, "{method:?}:\n{first}");
        let second = draw(&mut frame, method);
        assert_eq!(second, first, "{method:?}: the second frame plans as the first");
        assert_eq!((frame.pooled(), frame.pooled_buffers()), pooled, "{method:?}: the second frame made nothing");
        draw(&mut all, method);
        shown += &format!("{method:?}\n{first}\n");
        let expected_sharing: &[&str] = match method {
            DofMethod::Original => &["scene", "blurred along x", "composite"],
            DofMethod::Gather { half: true } => &["scene", "upsampled"],
            DofMethod::Gather { half: false } => &["scene", "gathered"],
            DofMethod::CocOnly => &["scene"],
            DofMethod::Accumulation { .. } => &["pinhole 0", "pinhole 1", "pinhole 2", "accumulated"],
        };
        assert_eq!(sharing(&first, expected_sharing[0]), expected_sharing, "{method:?}:\n{first}");
        if let DofMethod::Accumulation { .. } = method {
            assert_eq!(pooled.1, 1, "the sum is one pooled buffer");
        }
    }
    // One frame drawing every method in turn keeps what the largest needed.
    let pooled = (all.pooled(), all.pooled_buffers());
    for method in &methods {
        draw(&mut all, method);
    }
    assert_eq!((all.pooled(), all.pooled_buffers()), pooled, "a second round of every method made nothing");
    // At four samples a pixel: the depth pass first, then the scene into
    // multisampled transients and its resolve (each pinhole frame's).
    for method in [&methods[1], &methods[4]] {
        let mut frame = DofFrame::new(ctx, target.format()).unwrap();
        frame.set_samples(4);
        let first = draw(&mut frame, method);
        let pooled = frame.pooled();
        assert_eq!(draw(&mut frame, method), first, "{method:?} at 4 samples: the second frame plans as the first");
        assert_eq!(frame.pooled(), pooled, "{method:?} at 4 samples: the second frame made nothing");
        assert_eq!(first.count(PassStatus::Run), first.passes.len(), "{method:?}:\n{first}");
        shown += &format!("{method:?} at 4 samples\n{first}\n");
    }
    insta::assert_snapshot!("every_method_plan", shown);
}

/// An accumulation through no point of the aperture is refused, naming what
/// to give, and records nothing.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn an_accumulation_without_aperture_points_is_refused() {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 16, 16).unwrap();
    let mut frame = DofFrame::new(ctx, target.format()).unwrap();
    let mut scene = scene();
    let (camera, uniforms) = (scene.camera, uniforms(&scene.camera));
    let method = DofMethod::Accumulation { aperture: Vec::new(), focus: 3.0 };
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let mut timer = PassTimer::new(ctx, 16);
    let into = (&target.color_view, target.size());
    let e = frame.encode(ctx, &mut encoder, &mut scene, camera, &method, &uniforms, into, &mut timer).unwrap_err();
    assert!(matches!(e, lucent_multipass::MultipassError::EmptyAperture), "{e:?}");
    assert!(e.to_string().contains("ThinLens::aperture_spiral(1)"), "{e}");
}
