//! Renders a small scene with every surface kind and writes it as a PNG.
//!
//! `cargo run -p lucent-reference --example showcase -- out.png [ao]`: a
//! shiny sphere, a mirror sphere and a glass sphere on a plane, under a
//! point and a directional light with hard shadows, in a cube-map
//! environment; with `ao`, the ambient term is occluded (64 rays per pixel).

use lucent_light::{Material, Model};
use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, Background, FaceColors, RenderSettings, render};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args.first().map_or("showcase.png", String::as_str);
    let ao = args.iter().any(|a| a == "ao");

    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 2.0, 6.0), Vec3::new(0.0, 0.6, 0.0), 1.5));
    let sphere = scene.add_mesh(Mesh::sphere(0.7, 96, 48));
    let plane = scene.add_mesh(Mesh::plane(12.0, 12.0, 4));
    let place = |surface, x: f32, model, material| Object {
        mesh: sphere,
        transform: Mat4::from_translation(Vec3::new(x, 0.7, 0.0)),
        model,
        material,
        surface,
    };
    scene.objects.push(place(Surface::Lit, -1.7, Model::SHINY, Material::lecture_plastic(DVec3::new(0.8, 0.2, 0.1))));
    scene.objects.push(place(Surface::Mirror, 0.0, Model::DIFFUSE, Material::matte(DVec3::ONE)));
    scene.objects.push(place(Surface::Dielectric { ior: 1.5 }, 1.7, Model::DIFFUSE, Material::matte(DVec3::ONE)));
    let mut floor = Object::new(plane);
    floor.material = Material::matte(DVec3::new(0.6, 0.6, 0.55));
    scene.objects.push(floor);
    scene.lights.push(WorldLight::point(Vec3::new(3.0, 5.0, 4.0), Vec3::splat(0.8)));
    scene.lights.push(WorldLight::directional(Vec3::new(-1.0, 1.5, 0.5), Vec3::splat(0.25)));
    scene.ambient = Vec3::splat(0.2);

    let settings = RenderSettings {
        background: Background::Environment,
        ao: ao.then_some(AoSettings { samples: 64, max_distance: 1.5 }),
        ..RenderSettings::new(384, 256)
    };
    let image = render(&scene, &settings, &FaceColors::default())?;
    image.save_png(out)?;
    println!("{out}: {} rays", image.stats.rays());
    Ok(())
}
