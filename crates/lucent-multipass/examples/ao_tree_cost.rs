//! What a frame in which one object moved costs the disc tree on the CPU
//! (the work `TREE_BUILD` times): the whole tree built again from every
//! element and uploaded, as every such frame did before per-object trees,
//! against the kept trees brought up to date (`TreeCache`: the moved
//! object's tree placed, the scene's patched, the changed ranges written).
//!
//! The scene is the scale chart's: the shared bunny split `k` times (14,696
//! triangles at 1, 235,136 at 3) standing on a floor, and either a small
//! torus moving beside it or, as dynamicao's `--model` does (the model
//! stands in for the torus too), a second copy of the bunny moving. The
//! two ways alternate frame by frame, so that a noisy, shared machine
//! slows both alike; the ratio is taken per round and its median shown.
//!
//! `cargo run -p lucent-multipass --example ao_tree_cost --release`
//! (SPLITS=1,2,3 to pick the densities, ROUNDS=N for the 9 rounds of 4
//! frames each). Without --release lucent-ao is still optimised (the
//! workspace's dev profile) and lucent-multipass is not, as in the demos.

use lucent_ao::DiscTree;
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_multipass::ao::{DiscAo, DiscBuffers, DiscLayout, TreeCache, scene_elements};
use lucent_scene::glam::{Mat4, Quat, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene};
use std::time::Instant;

/// The pose of the moving object at time `t`, as dynamicao's torus moves.
fn pose(t: f32, scale: f32) -> Mat4 {
    let at = Vec3::new(0.15 + 0.4 * t.cos(), 0.42 + 0.08 * (2.0 * t).sin(), 0.05 + 0.35 * t.sin());
    Mat4::from_scale_rotation_translation(Vec3::splat(scale), Quat::from_rotation_y(t) * Quat::from_rotation_x(0.5), at)
}

/// The floor, the still model, and the mover (the model again, or a torus).
fn scene(model: &Mesh, model_moves: bool) -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.3, 1.7, 2.2), Vec3::ZERO, 1.0));
    let floor = scene.add_mesh(Mesh::plane(2.4, 2.4, 16));
    let still = scene.add_mesh(model.clone());
    let mover = scene.add_mesh(if model_moves { model.clone() } else { Mesh::torus(0.3, 0.1, 24, 12) });
    scene.objects.push(Object::new(floor));
    scene
        .objects
        .push(Object { transform: Mat4::from_translation(Vec3::new(-0.75, 0.0, -0.35)), ..Object::new(still) });
    scene.objects.push(Object { transform: pose(0.0, 1.0), ..Object::new(mover) });
    scene
}

fn buffers(ctx: &GpuContext, layout: DiscLayout) -> DiscBuffers {
    let make = |size: u64| {
        Some(ctx.device.create_buffer(&lucent_gpu::wgpu::BufferDescriptor {
            label: Some("disc tree"),
            size,
            usage: lucent_gpu::wgpu::BufferUsages::STORAGE | lucent_gpu::wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        }))
    };
    DiscBuffers {
        layout,
        nodes: make(layout.nodes_bytes()).expect("made"),
        leaves: make(layout.leaves_bytes()),
        order: make(layout.per_element_bytes()),
        ao: [None, None],
        vertex_ao: None,
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rounds: usize = std::env::var("ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(9);
    let splits: Vec<u32> = std::env::var("SPLITS")
        .unwrap_or_else(|_| "1,3".into())
        .split(',')
        .map(|s| s.trim().parse().expect("SPLITS=1,2,3"))
        .collect();
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap();
    let disc = DiscAo::new(&ctx).unwrap();
    let bunny = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models/bunny/bunny.obj");
    let mut model = lucent_scene::load_obj(&bunny).unwrap().remove(0);
    let (mut k, mut models) = (0, Vec::new());
    for &s in &splits {
        while k < s {
            model = model.split_triangles();
            k += 1;
        }
        let mut m = model.clone();
        m.compute_normals();
        // Fitted to half a metre, as dynamicao fits a model into its sphere.
        let b = m.bounds().unwrap();
        let (c, r) = (b.center(), b.radius());
        for v in &mut m.vertices {
            v.position = ((Vec3::from(v.position) - c) * (0.3 / r) + Vec3::Y * 0.3).to_array();
        }
        models.push(m);
    }
    println!("disc tree work of a frame in which one object moved, on {} (median of {rounds} rounds):", ctx.describe());
    for (m, &s) in models.iter().zip(&splits) {
        for model_moves in [false, true] {
            let mut scene = scene(m, model_moves);
            let n = scene_elements(&scene).unwrap().len();
            let b = buffers(&ctx, DiscLayout::new(&ctx, n).unwrap());
            let mut cache = TreeCache::default();
            let change = cache.update(&scene).unwrap();
            cache.write(&ctx, &disc, &change, &b).unwrap();
            let (mut old, mut new, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
            let mut t = 0.0;
            for round in 0..rounds {
                let (mut o, mut w) = (0.0, 0.0);
                for frame in 0..4 {
                    t += 0.05;
                    scene.objects[2].transform = pose(t, 1.0);
                    let rebuild = || {
                        let start = Instant::now();
                        let tree = DiscTree::build(&scene_elements(&scene).unwrap()).unwrap();
                        disc.write_tree(&ctx, &tree, &b).unwrap();
                        start.elapsed().as_secs_f64() * 1e3
                    };
                    let mut kept = || {
                        let start = Instant::now();
                        let change = cache.update(&scene).unwrap();
                        cache.write(&ctx, &disc, &change, &b).unwrap();
                        start.elapsed().as_secs_f64() * 1e3
                    };
                    // Which goes first alternates, frame by frame and round by round.
                    if (frame + round) % 2 == 0 {
                        o += rebuild();
                        w += kept();
                    } else {
                        w += kept();
                        o += rebuild();
                    }
                    ctx.queue.submit([]);
                    ctx.wait_idle().unwrap();
                }
                old.push(o / 4.0);
                new.push(w / 4.0);
                ratio.push(o / w);
            }
            let mover = if model_moves { "the model's copy" } else { "a torus" };
            println!(
                "split {s}, {:>7} triangles, {n:>7} elements, {mover:<16} moving: rebuilt {:8.2} ms, kept {:7.3} ms, \
                 ratio {:6.1} (range {:.1} to {:.1}); {} builds, {} object placed last",
                m.triangle_count(),
                median(&mut old),
                median(&mut new),
                median(&mut ratio.clone()),
                ratio.iter().cloned().fold(f64::INFINITY, f64::min),
                ratio.iter().cloned().fold(0.0, f64::max),
                cache.builds,
                cache.placed,
            );
        }
    }
}
