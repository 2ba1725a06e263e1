//! Rays per second of the reference tracer on a 10,000-triangle scene.
//!
//! `cargo bench -p lucent-reference --bench rays` prints, for a sphere of
//! 9,800 triangles on a plane of 200, lit by a point and a directional light
//! with hard shadows: the rays traced (primary plus shadow), the best wall
//! time of three renders (BVH build included) and their ratio, then the time
//! of a 256x256 render with 64 ambient-occlusion rays per pixel. It asserts
//! nothing: timings depend on the machine and its load.

use lucent_reference::bvh::Bvh;
use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, RenderSettings, Uniform, ambient_occlusion, render};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};
use std::time::Instant;

fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 4.0), Vec3::new(0.0, 0.3, 0.0), 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(1.0, 100, 50));
    let plane = scene.add_mesh(Mesh::plane(8.0, 8.0, 10));
    let mut ball = Object::new(sphere);
    ball.transform = Mat4::from_translation(Vec3::new(0.0, 1.0, 0.0));
    scene.objects.push(ball);
    scene.objects.push(Object::new(plane));
    scene.lights.push(WorldLight::point(Vec3::new(2.0, 4.0, 3.0), Vec3::splat(0.8)));
    scene.lights.push(WorldLight::directional(Vec3::new(-1.0, 2.0, 1.0), Vec3::splat(0.3)));
    scene.ambient = Vec3::splat(0.1);
    scene
}

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs {
        let t = Instant::now();
        let out = f();
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(out);
    }
    (best, last.expect("at least one run"))
}

fn main() {
    let scene = scene();
    let triangles: usize = scene.objects.iter().map(|o| scene.meshes[o.mesh.0].triangle_count()).sum();
    let threads = rayon::current_num_threads();
    println!("scene: {triangles} triangles, 2 lights, shadows on; {threads} threads");

    let soup: Vec<[Vec3; 3]> = scene
        .objects
        .iter()
        .flat_map(|o| {
            let m = &scene.meshes[o.mesh.0];
            m.indices
                .chunks_exact(3)
                .map(|t| {
                    [t[0], t[1], t[2]]
                        .map(|i| o.transform.transform_point3(Vec3::from(m.vertices[i as usize].position)))
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let (build, bvh) = best_of(5, || Bvh::build(&soup));
    let stats = bvh.stats();
    println!(
        "bvh: {:.2} ms, {} nodes, {} leaves, depth {}, SAH cost {:.1}",
        build * 1e3,
        stats.nodes,
        stats.leaves,
        stats.depth,
        stats.sah_cost
    );

    let settings = RenderSettings::new(1024, 1024);
    let env = Uniform(DVec3::ZERO);
    let (seconds, image) = best_of(3, || render(&scene, &settings, &env).expect("valid scene"));
    let s = image.stats;
    let rays = s.primary + s.shadow;
    println!(
        "render 1024x1024: {} primary + {} shadow = {rays} rays in {seconds:.3} s: {:.2} M rays/s",
        s.primary,
        s.shadow,
        rays as f64 / seconds / 1e6
    );

    let ao =
        RenderSettings { ao: Some(AoSettings { samples: 64, max_distance: 2.0 }), ..RenderSettings::new(256, 256) };
    let (seconds, image) = best_of(3, || ambient_occlusion(&scene, &ao).expect("valid scene"));
    let s = image.stats;
    println!(
        "ambient occlusion 256x256, 64 rays per pixel: {} rays in {seconds:.3} s: {:.2} M rays/s",
        s.rays(),
        s.rays() as f64 / seconds / 1e6
    );
}
