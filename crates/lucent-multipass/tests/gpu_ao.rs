//! Ambient occlusion on the GPU against lucent-ao's CPU twins: the element
//! passes (every element's AO and every node's weight, 1 to 3 passes, flat
//! and in a tree), the per-pixel gather at the positions the geometry pass
//! drew, and GTAO's horizon integral on arbitrary inputs.

mod common;

use common::ctx;
use lucent_ao::{DiscParams, DiscTree, HORIZON_WGSL, disc_ambient, disc_gather, disc_passes, element_pass};
use lucent_gpu::{WgslProbe, read_depth, read_texture};
use lucent_light::SplitMix64;
use lucent_multipass::ao::{AoGeometry, AoImages, AoScreen, DiscAo, ScreenAo, read_ao, scene_elements};
use lucent_scene::glam::{Mat4, Quat, Vec3, Vec4};
use lucent_scene::{Camera, Mesh, Object, Scene};

/// A floor, a sphere resting on it and a torus close above it.
fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.4, 1.6, 2.0), Vec3::new(0.0, 0.1, 0.0), 1.0));
    let floor = scene.add_mesh(Mesh::plane(2.0, 2.0, 12));
    let sphere = scene.add_mesh(Mesh::sphere(0.25, 16, 8));
    let torus = scene.add_mesh(Mesh::torus(0.3, 0.1, 16, 8));
    for (mesh, transform) in [
        (floor, Mat4::IDENTITY),
        (sphere, Mat4::from_translation(Vec3::new(-0.5, 0.25, -0.2))),
        (torus, Mat4::from_translation(Vec3::new(0.2, 0.2, 0.1)) * Mat4::from_quat(Quat::from_rotation_x(0.4))),
    ] {
        scene.objects.push(Object { transform, ..Object::new(mesh) });
    }
    scene
}

fn encode(f: impl FnOnce(&mut lucent_gpu::wgpu::CommandEncoder)) {
    let c = ctx();
    let mut encoder = c.device.create_command_encoder(&Default::default());
    f(&mut encoder);
    c.queue.submit([encoder.finish()]);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn element_passes_match_the_cpu_twin() {
    let c = ctx();
    let tree = DiscTree::build(&scene_elements(&scene()).unwrap()).unwrap();
    let mut disc = DiscAo::new(c).unwrap();
    disc.upload(c, &tree).unwrap();
    let mut worst = 0.0f32;
    for params in [DiscParams { opening: 0.0, max_distance: 0.6 }, DiscParams { opening: 2.0, max_distance: 0.6 }] {
        for passes in 2..=3 {
            encode(|e| disc.encode_passes(c, e, passes, &params, None).unwrap());
            let (leaf, weights) = disc.read_last_pass(c, passes).unwrap();
            let before = disc_passes(&tree, passes - 1, &params).unwrap();
            let cpu_leaf = element_pass(&tree, before.as_deref(), &params);
            let cpu_weights = disc_passes(&tree, passes, &params).unwrap().unwrap();
            for (g, c) in leaf.iter().zip(&cpu_leaf).chain(weights.iter().zip(&cpu_weights)) {
                assert!(g.is_finite() && (0.0..=1.0).contains(g));
                worst = worst.max((g - c).abs());
            }
            assert!(cpu_leaf.iter().any(|&a| a < 0.7), "the scene must occlude something");
        }
    }
    eprintln!("element passes: worst |GPU - CPU| = {worst:e}");
    assert!(worst < 2e-5, "{worst}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_vertices_ao_is_the_last_element_pass_in_mesh_order_and_is_interpolated() {
    let c = ctx();
    let scene = scene();
    let tree = DiscTree::build(&scene_elements(&scene).unwrap()).unwrap();
    let params = DiscParams { opening: 2.0, max_distance: 0.6 };
    let mut disc = DiscAo::new(c).unwrap();
    disc.upload(c, &tree).unwrap();
    let size = 64;
    let images = AoImages::new(c, size, size);
    let mut geometry = AoGeometry::new(c).unwrap();
    geometry.prepare(c, &scene, (size, lucent_multipass::ao::AoDetail::FULL)).unwrap();
    for passes in 1..=3 {
        encode(|e| {
            disc.encode_vertex_ao(c, e, passes, &params, None).unwrap();
            geometry.encode(&scene, e, &images, disc.vertex_ao(), None);
        });
        let gpu = disc.read_vertex_ao(c).unwrap();
        let before = disc_passes(&tree, passes, &params).unwrap();
        let cpu = tree.input_order(&element_pass(&tree, before.as_deref(), &params));
        let worst = gpu.iter().zip(&cpu).map(|(g, c)| (g - c).abs()).fold(0.0f32, f32::max);
        assert!(worst < 2e-5, "passes {passes}: {worst}");
        // The geometry pass interpolates it: every drawn pixel's w lies
        // within the range of the vertices' AO, and some are occluded.
        let normal = read_texture(c, &images.normal).unwrap();
        let depth = read_depth(c, &images.depth).unwrap();
        let (lo, hi) = cpu.iter().fold((1.0f32, 0.0f32), |(lo, hi), &a| (lo.min(a), hi.max(a)));
        let drawn: Vec<f32> = (0..depth.len())
            .filter(|&i| depth[i] < 1.0)
            .map(|i| half::f16::from_le_bytes([normal[i * 8 + 6], normal[i * 8 + 7]]).to_f32())
            .collect();
        assert!(drawn.iter().all(|&a| a >= lo - 1e-3 && a <= hi + 1e-3), "outside [{lo}, {hi}]");
        assert!(drawn.iter().any(|&a| a < 0.8), "nothing occluded");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_pixel_gather_matches_the_cpu_twin_at_the_drawn_positions() {
    let c = ctx();
    let scene = scene();
    let size = 64;
    let tree = DiscTree::build(&scene_elements(&scene).unwrap()).unwrap();
    let params = DiscParams { opening: 2.0, max_distance: 0.6 };
    let images = AoImages::new(c, size, size);
    let mut geometry = AoGeometry::new(c).unwrap();
    let screen = ScreenAo::new(c, lucent_gpu::COLOR_FORMAT).unwrap();
    let mut disc = DiscAo::new(c).unwrap();
    disc.upload(c, &tree).unwrap();
    geometry.prepare(c, &scene, (size, lucent_multipass::ao::AoDetail::FULL)).unwrap();
    let mut worst = 0.0f32;
    for passes in 1..=3 {
        let uniforms =
            AoScreen::new(&scene, (size, size), &params, passes > 1, [4.0, 8.0, 16.0], true, [0.0; 3]).unwrap();
        screen.write(c, &uniforms);
        encode(|e| {
            geometry.encode(&scene, e, &images, None, None);
            disc.encode_passes(c, e, passes, &params, None).unwrap();
            disc.encode_pixels(c, e, &screen, passes, &images, None).unwrap();
        });
        let ao = read_ao(c, &images.ao).unwrap();
        let depth = read_depth(c, &images.depth).unwrap();
        let view_from_clip = Mat4::from_cols_array_2d(&uniforms.view_from_clip);
        let normal = read_texture(c, &images.normal).unwrap();
        let world = scene.camera.view().inverse();
        let weights = disc_passes(&tree, passes, &params).unwrap();
        let mut surfaces = 0;
        for (i, &gpu) in ao.iter().enumerate() {
            if depth[i] >= 1.0 {
                assert_eq!(gpu, 1.0, "background pixel {i}");
                continue;
            }
            surfaces += 1;
            let n = &normal[i * 8..i * 8 + 8];
            let half_at = |k: usize| half::f16::from_le_bytes([n[2 * k], n[2 * k + 1]]).to_f32();
            // The pixel centre at the drawn depth, as the pass reconstructs it.
            let (x, y) = ((i as u32 % size) as f32 + 0.5, (i as u32 / size) as f32 + 0.5);
            let ndc = Vec4::new(x / size as f32 * 2.0 - 1.0, 1.0 - y / size as f32 * 2.0, depth[i], 1.0);
            let h = view_from_clip * ndc;
            let pw = world.transform_point3(h.truncate() / h.w);
            let nw = (world * Vec4::new(half_at(0), half_at(1), half_at(2), 0.0)).truncate().normalize();
            let cpu = disc_ambient(disc_gather(&tree.nodes, weights.as_deref(), pw, nw, u32::MAX, &params));
            // The AO image is half-float (2^-11 relative), and the normal
            // the CPU is given was rounded to half-float too.
            worst = worst.max((gpu - cpu).abs());
        }
        assert!(surfaces > 1000);
    }
    eprintln!("pixel gather: worst |GPU - CPU| = {worst:e}");
    assert!(worst < 1.5e-3, "{worst}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_horizon_integral_matches_the_cpu_twin() {
    #[repr(C)]
    #[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
    struct Input {
        n: [f32; 4],
        v: [f32; 4],
        d: [f32; 4],
        horizon: [f32; 4],
    }
    let mut rng = SplitMix64(7);
    let mut unit = || {
        let v = Vec3::new(rng.next_f64() as f32, rng.next_f64() as f32, rng.next_f64() as f32) * 2.0 - 1.0;
        v.try_normalize().unwrap_or(Vec3::Z)
    };
    let mut inputs = Vec::new();
    for i in 0..4096 {
        let (n, v, d) = (unit(), unit(), unit());
        // Degenerate slices among them: d along v, n along the slice axis.
        let d = if i % 64 == 0 { v } else { d };
        let h = unit();
        inputs.push(Input {
            n: n.extend(0.0).into(),
            v: v.extend(0.0).into(),
            d: d.extend(0.0).into(),
            horizon: [h.x, h.y, 0.0, 0.0],
        });
    }
    let source = format!(
        "{HORIZON_WGSL}
struct Input {{ n: vec4<f32>, v: vec4<f32>, d: vec4<f32>, horizon: vec4<f32> }}
@group(0) @binding(0) var<storage, read> inputs: array<Input>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
@compute @workgroup_size(64) fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {{
    let i = id.x;
    if i >= arrayLength(&inputs) {{ return; }}
    let x = inputs[i];
    let f = slice_frame(x.n.xyz, x.v.xyz, x.d.xyz);
    outputs[i] = vec4<f32>(f.gamma, f.projected, slice_visibility(f, x.horizon.xy), 0.0);
}}"
    );
    let out = WgslProbe::new(ctx(), "horizon twin", &source, &inputs, None).unwrap().run(ctx(), None).unwrap();
    let mut worst = 0.0f32;
    for (x, o) in inputs.iter().zip(&out) {
        let f = lucent_ao::slice_frame(
            Vec3::from_slice(&x.n[..3]),
            Vec3::from_slice(&x.v[..3]),
            Vec3::from_slice(&x.d[..3]),
        );
        let vis = lucent_ao::slice_visibility(&f, [x.horizon[0], x.horizon[1]]);
        assert!(o.iter().all(|c| c.is_finite()));
        let e = (o[2] - vis).abs().max((o[1] - f.projected).abs());
        if e > 1e-3 {
            eprintln!("n {:?} v {:?} d {:?} h {:?}: gpu {o:?} cpu {f:?} {vis}", x.n, x.v, x.d, x.horizon);
        }
        worst = worst.max(e);
    }
    eprintln!("horizon: worst |GPU - CPU| = {worst:e}");
    // acos near +-1 turns one rounding step of its argument into 2.5e-4
    // (measured on lavapipe and llvmpipe GL); a slice integral off by a
    // term is off by 0.01 or more.
    assert!(worst < 1e-3, "{worst}");
}

/// The disc passes' inputs are refused by name as lucent-multipass's own
/// errors: a number of evaluations outside 1 to 3, a setting out of its
/// range, a scene with no elements, and a pass before any tree was uploaded
/// (a bug of the caller: the backend's `Misuse`).
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn bad_disc_inputs_are_typed_errors_naming_them() {
    use lucent_multipass::MultipassError;
    let c = ctx();
    let mut disc = DiscAo::new(c).unwrap();
    let params = DiscParams { opening: 1.0, max_distance: 0.6 };
    let run = |disc: &mut DiscAo, passes, params: &DiscParams| {
        let mut encoder = c.device.create_command_encoder(&Default::default());
        disc.encode_passes(c, &mut encoder, passes, params, None).unwrap_err()
    };
    let e = run(&mut disc, 2, &params);
    assert!(matches!(&e, MultipassError::Gpu(lucent_gpu::GpuError::Misuse { .. })), "{e:?}");
    assert!(e.to_string().contains("upload a tree (DiscAo::upload) before"), "{e}");
    disc.upload(c, &DiscTree::build(&scene_elements(&scene()).unwrap()).unwrap()).unwrap();
    let e = run(&mut disc, 4, &params);
    assert!(matches!(e, MultipassError::DiscPasses { passes: 4, max: 3 }), "{e:?}");
    assert_eq!(e.to_string(), "disc AO passes = 4; use 1 to 3");
    let e = run(&mut disc, 2, &DiscParams { opening: f32::NAN, ..params });
    assert!(matches!(e, MultipassError::Ao(lucent_ao::AoError::Setting { name: "opening", .. })), "{e:?}");
    let empty = Scene::new(Camera::looking_at(Vec3::Z, Vec3::ZERO, 1.0));
    let e = lucent_multipass::ao::DiscLayout::new(c, scene_elements(&empty).unwrap().len()).unwrap_err();
    assert!(matches!(e, MultipassError::Ao(lucent_ao::AoError::Empty)), "{e:?}");
}
