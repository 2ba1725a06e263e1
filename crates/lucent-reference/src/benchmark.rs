//! The scene lucent-reference's speed is measured on, so that the bench
//! (`cargo bench -p lucent-reference --bench rays`), the `reference-speed`
//! chart and a peer renderer all trace the same triangles.
//!
//! A UV sphere on a plane of 200 triangles, lit by a point light and a
//! directional light with hard shadows: about half the pixels see the
//! sphere, a quarter the plane in its shadow or in light, a quarter
//! nothing, so primary rays, shadow rays that pass and shadow rays that
//! stop are all in the mix.

use crate::bvh::Triangle;
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, MAX_DIVISIONS, Mesh, Object, Scene, WorldLight};

/// The plane's triangles.
pub const PLANE_TRIANGLES: usize = 200;

/// The sphere segments (rings are half as many) for about `triangles`
/// triangles in all: the sphere has `segments * (segments - 2)`.
pub fn sphere_segments(triangles: usize) -> u32 {
    let sphere = triangles.saturating_sub(PLANE_TRIANGLES).max(1) as f64;
    // s^2 - 2s = n: s = 1 + sqrt(1 + n); even, so the rings are exact.
    let s = (1.0 + (1.0 + sphere).sqrt()).round() as u32;
    (s + s % 2).clamp(4, MAX_DIVISIONS)
}

/// The benchmark scene with about `triangles` triangles (10,000 for the
/// figures in the README: a sphere of 100 segments, 9,800 triangles).
pub fn scene(triangles: usize) -> Scene {
    let segments = sphere_segments(triangles);
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 4.0), Vec3::new(0.0, 0.3, 0.0), 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(1.0, segments, segments / 2));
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

/// Every triangle of `scene` in world space, as [`crate::bvh::Bvh::build`] takes them.
pub fn world_triangles(scene: &Scene) -> Vec<Triangle> {
    scene
        .objects
        .iter()
        .filter_map(|o| scene.mesh(o.mesh).ok().map(|m| (o, m)))
        .flat_map(|(o, m)| {
            m.indices.chunks_exact(3).filter_map(move |t| {
                let corner =
                    |i: u32| m.vertices.get(i as usize).map(|v| o.transform.transform_point3(Vec3::from(v.position)));
                Some([corner(t[0])?, corner(t[1])?, corner(t[2])?])
            })
        })
        .collect()
}

/// How many triangles `scene` has.
pub fn triangle_count(scene: &Scene) -> usize {
    scene.objects.iter().filter_map(|o| scene.mesh(o.mesh).ok()).map(Mesh::triangle_count).sum()
}
