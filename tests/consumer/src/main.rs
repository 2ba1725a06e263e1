//! Uses lucent's CPU crates from outside the workspace: the README's
//! snippets, one ray-traced image, one planned frame graph. Exits non-zero
//! (by panicking) if any result is wrong.

use lucent_graph::{Access, FrameGraph, History, Sub, TextureDesc};
use lucent_light::{Light, Lights, Material, Model, glam::DVec3, shiny};
use lucent_math::{Frame, bounce, glam::Vec3};
use lucent_projector::{ProjectiveLookup, Projector, glam::Vec4};
use lucent_reference::{RenderSettings, Uniform, render};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The README's lucent-math snippet.
    let eye = Frame::look_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, Vec3::Y);
    let view = eye.inverse().to_mat4();
    let mirror = bounce(Vec3::new(1.0, 1.0, 0.0), Vec3::Y);
    assert!((mirror - Vec3::new(-1.0, 1.0, 0.0)).length() < 1e-6);
    assert!((view.transform_point3(Vec3::new(0.0, 1.0, 4.0))).length() < 1e-5);

    // The README's lucent-light snippet.
    let lights = Lights::new(DVec3::splat(0.2), vec![Light::point(DVec3::new(2.0, 3.0, 1.0), DVec3::ONE)])?;
    let rgb =
        shiny(DVec3::Z, DVec3::new(0.0, 0.0, -4.0), &Material::lecture_plastic(DVec3::new(0.8, 0.2, 0.1)), &lights);
    assert!(rgb.is_finite() && rgb.x > rgb.z);

    // The README's lucent-projector snippet.
    let spot = Projector::perspective(Vec3::new(0.0, 3.0, 3.0), Vec3::ZERO, Vec3::Y, 0.8, 1.0, 0.5, 20.0)?;
    let q = spot.texture_matrix() * Vec4::new(0.2, 0.0, 0.1, 1.0);
    let ProjectiveLookup::Inside { uv, depth } = ProjectiveLookup::of(q.as_dvec4()) else {
        panic!("a point near the target must land on the slide")
    };
    assert!(uv.x > 0.5 && (0.0..1.0).contains(&depth));

    // One image from lucent-reference: a lit sphere on the dark background.
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 4.0), Vec3::ZERO, 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(1.0, 32, 16));
    scene.objects.push(Object {
        mesh: sphere,
        transform: lucent_math::glam::Mat4::IDENTITY,
        model: Model::DIFFUSE,
        material: Material::matte(DVec3::new(0.9, 0.5, 0.2)),
        surface: Surface::Lit,
    });
    scene.lights.push(WorldLight::point(Vec3::new(2.0, 2.0, 3.0), Vec3::ONE));
    let image = render(&scene, &RenderSettings::new(64, 64), &Uniform(DVec3::ZERO))?;
    let [r, g, b] = image.pixel(32, 32);
    assert!(r > g && g > b && b > 0.0, "the sphere's centre is orange: {r} {g} {b}");
    let corner = image.pixel(0, 0);
    assert!(corner.iter().all(|&c| c < 0.05), "the corner sees the dark background: {corner:?}");
    let srgb = image.to_srgb8();
    let same = lucent_eval::flip(&srgb, &srgb)?.stats;
    assert_eq!(same.mean, 0.0);

    // One frame graph, planned without a device.
    let mut g = FrameGraph::new();
    let format = lucent_graph::wgpu_types::TextureFormat::Rgba8Unorm;
    let offscreen = g.transient("offscreen", TextureDesc::d2(64, 64, format));
    let unused = g.transient("unused", TextureDesc::d2(64, 64, format));
    let screen = g.output("screen", TextureDesc::d2(64, 64, format));
    g.pass("draw").write(offscreen, Sub::All, Access::Color);
    g.pass("dead end").write(unused, Sub::All, Access::Color);
    g.pass("blit").read(offscreen, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
    let plan = g.compile(&History::default())?;
    assert_eq!(plan.executed().count(), 2, "the pass whose result reaches no output is culled");

    // The README's lucent-ao snippet: a sphere resting on a floor darkens
    // the floor around where it touches.
    use lucent_ao::{DiscParams, DiscTree, disc_ambient, disc_gather, disc_passes, elements_from_triangles};
    let mut elements = Vec::new();
    for (mesh, at) in [(Mesh::plane(3.0, 3.0, 24), Vec3::ZERO), (Mesh::sphere(0.5, 24, 12), Vec3::new(0.0, 0.5, 0.0))] {
        let positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.position).collect();
        let normals: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.normal).collect();
        let to_world = lucent_math::glam::Mat4::from_translation(at);
        elements.extend(elements_from_triangles(&positions, &normals, &mesh.indices, to_world)?);
    }
    let tree = DiscTree::build(&elements)?;
    let params = DiscParams { opening: 2.0, max_distance: 1.0 };
    let weights = disc_passes(&tree, 2, &params)?;
    let ao = |x: f32| {
        disc_ambient(disc_gather(&tree.nodes, weights.as_deref(), Vec3::new(x, 0.0, 0.0), Vec3::Y, u32::MAX, &params))
    };
    assert!(
        ao(0.3) < 0.9 && ao(0.3) < ao(0.7) && ao(1.4) > 0.95,
        "near the sphere {}, far from it {}",
        ao(0.3),
        ao(1.4)
    );

    // A texture, CPU only.
    let checker = lucent_texture::checker(
        16,
        4,
        lucent_math::glam::Vec4::ONE,
        lucent_math::glam::Vec4::ZERO,
        lucent_texture::Role::Color,
    )?;
    assert_eq!(checker.width(), 16);

    println!("lucent-consumer: every crate works from outside the workspace");
    Ok(())
}
