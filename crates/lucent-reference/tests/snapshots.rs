//! Snapshots of the BVH's shape, of reference pixel values, and of every
//! error message, so that a change to any of them is seen and reviewed.

use lucent_light::{EnvironmentFrame, Material, Model};
use lucent_reference::bvh::{Bvh, BvhStats};
use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, Background, Lens, RenderSettings, Spectrum, Uniform, ambient_occlusion, render};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, Vertex, WorldLight};
use std::fmt::Write;

fn summary(s: &BvhStats) -> String {
    let sizes: Vec<String> =
        s.leaf_sizes.iter().enumerate().filter(|(_, n)| **n > 0).map(|(k, n)| format!("{k}: {n}")).collect();
    format!(
        "triangles {}\nnodes {}\nleaves {}\ndepth {}\nleaf sizes {{{}}}\nSAH cost {:.3}\n",
        s.triangles,
        s.nodes,
        s.leaves,
        s.depth,
        sizes.join(", "),
        s.sah_cost
    )
}

fn soup(mesh: &Mesh) -> Vec<[Vec3; 3]> {
    mesh.indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]].map(|i| Vec3::from(mesh.vertices[i as usize].position)))
        .collect()
}

#[test]
fn bvh_statistics() {
    let mut s = String::new();
    for mesh in [Mesh::torus(1.0, 0.35, 48, 24), Mesh::sphere(1.0, 100, 50), Mesh::cube(1.0)] {
        writeln!(s, "== {}", mesh.name).unwrap();
        s += &summary(&Bvh::build(&soup(&mesh)).stats());
    }
    // Every triangle at one point: no split can separate them, so leaves
    // are cut by index until each holds at most eight.
    let point = vec![[Vec3::ONE; 3]; 20];
    writeln!(s, "== 20 triangles at one point").unwrap();
    s += &summary(&Bvh::build(&point).stats());
    insta::assert_snapshot!(s);
}

/// A shiny sphere and a mirror on a floor: hard shadows, occluded ambient,
/// a reflection of the floor and of the environment.
fn pixel_scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 4.0), Vec3::new(0.0, 0.5, 0.0), 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(0.6, 32, 16));
    let plane = scene.add_mesh(Mesh::plane(8.0, 8.0, 1));
    scene.objects.push(Object {
        transform: Mat4::from_translation(Vec3::new(-0.7, 0.6, 0.0)),
        model: Model::SHINY,
        material: Material::lecture_plastic(DVec3::new(0.8, 0.3, 0.1)),
        ..Object::new(sphere)
    });
    scene.objects.push(Object {
        transform: Mat4::from_translation(Vec3::new(0.7, 0.6, 0.0)),
        surface: Surface::Mirror,
        material: Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap(),
        ..Object::new(sphere)
    });
    scene.objects.push(Object { material: Material::matte(DVec3::new(0.5, 0.6, 0.5)), ..Object::new(plane) });
    scene.lights.push(WorldLight::point(Vec3::new(1.5, 3.0, 2.0), Vec3::splat(0.9)));
    scene.lights.push(WorldLight::directional(Vec3::new(-1.0, 1.0, 1.0), Vec3::new(0.2, 0.2, 0.4)));
    scene.ambient = Vec3::splat(0.15);
    scene
}

#[test]
fn reference_pixel_values() {
    let scene = pixel_scene();
    let env = Uniform(DVec3::new(0.3, 0.4, 0.5));
    let settings =
        RenderSettings { ao: Some(AoSettings { samples: 16, max_distance: 1.0 }), ..RenderSettings::new(64, 64) };
    let image = render(&scene, &settings, &env).unwrap();
    let ao = ambient_occlusion(&scene, &settings).unwrap();
    let mut s = String::new();
    let st = image.stats;
    writeln!(s, "rays: {} primary, {} shadow, {} secondary, {} ao", st.primary, st.shadow, st.secondary, st.ao)
        .unwrap();
    writeln!(s, "pixel      linear rgb                  srgb8         ao").unwrap();
    let srgb = image.to_srgb8();
    for (x, y) in [(5, 5), (20, 30), (22, 36), (40, 30), (44, 24), (32, 50), (10, 55), (50, 45), (38, 40), (32, 10)] {
        let [r, g, b] = image.pixel(x, y);
        let e = srgb.get_pixel(x, y).0;
        writeln!(
            s,
            "({x:>2}, {y:>2})  ({r:.4}, {g:.4}, {b:.4})  ({:>3}, {:>3}, {:>3})  {:.4}",
            e[0],
            e[1],
            e[2],
            ao.pixel(x, y)[0]
        )
        .unwrap();
    }
    insta::assert_snapshot!(s);
}

/// Every way a render is refused, with its message.
#[test]
fn error_messages() {
    let scene = pixel_scene();
    let env = Uniform(DVec3::ZERO);
    let ok = RenderSettings::new(8, 8);
    let mut s = String::new();
    let mut case = |name: &str, scene: &Scene, settings: &RenderSettings| {
        let e = render(scene, settings, &env).expect_err(name);
        writeln!(s, "{name}:\n  {e}").unwrap();
    };
    case("zero width", &scene, &RenderSettings { width: 0, ..ok });
    case("too many pixels", &scene, &RenderSettings { width: 1 << 16, height: 1 << 16, ..ok });
    case("zero samples", &scene, &RenderSettings { samples_per_pixel: 0, ..ok });
    case("zero AO samples", &scene, &RenderSettings { ao: Some(AoSettings { samples: 0, max_distance: 1.0 }), ..ok });
    case(
        "NaN AO distance",
        &scene,
        &RenderSettings { ao: Some(AoSettings { samples: 4, max_distance: f64::NAN }), ..ok },
    );
    case(
        "NaN lens",
        &scene,
        &RenderSettings { lens: Some(Lens { aperture_radius: f64::NAN, focus_distance: 1.0 }), ..ok },
    );
    case(
        "negative focus",
        &scene,
        &RenderSettings { lens: Some(Lens { aperture_radius: 0.1, focus_distance: -1.0 }), ..ok },
    );
    case("infinite background", &scene, &RenderSettings { background: Background::Color(DVec3::INFINITY), ..ok });
    case("deep recursion", &scene, &RenderSettings { max_depth: 1000, ..ok });

    let mut bad = scene.clone();
    bad.camera.lens.fov_y = 0.0;
    case("zero field of view", &bad, &ok);
    let mut bad = scene.clone();
    bad.camera.frame.origin = Vec3::NAN;
    case("NaN camera", &bad, &ok);
    let mut bad = scene.clone();
    bad.lights = vec![WorldLight::point(Vec3::Y, Vec3::ONE); 9];
    case("nine lights", &bad, &ok);
    let mut bad = scene.clone();
    let elsewhere = Scene::new(bad.camera).add_mesh(Mesh::cube(1.0));
    bad.objects.push(Object::new(elsewhere));
    case("another scene's mesh", &bad, &ok);
    let mut bad = scene.clone();
    let cut = bad.add_mesh(Mesh::cube(1.0));
    bad.meshes.pop();
    bad.objects.push(Object::new(cut));
    case("missing mesh", &bad, &ok);
    let mut bad = scene.clone();
    let broken =
        bad.add_mesh(Mesh { name: "broken".into(), vertices: vec![Vertex::default(); 3], indices: vec![0, 1, 5] });
    bad.objects.push(Object::new(broken));
    case("index out of range", &bad, &ok);
    let mut bad = scene.clone();
    let ragged =
        bad.add_mesh(Mesh { name: "ragged".into(), vertices: vec![Vertex::default(); 3], indices: vec![0, 1] });
    bad.objects.push(Object::new(ragged));
    case("partial triangle", &bad, &ok);
    let mut bad = scene.clone();
    let nan = Vertex { position: [f32::NAN, 0.0, 0.0], ..Vertex::default() };
    let nan = bad.add_mesh(Mesh { name: "nan".into(), vertices: vec![nan; 3], indices: vec![0, 1, 2] });
    bad.objects.push(Object::new(nan));
    case("NaN vertex", &bad, &ok);
    let mut bad = scene.clone();
    bad.objects[0].transform = Mat4::from_scale(Vec3::splat(f32::INFINITY));
    case("infinite transform", &bad, &ok);
    let mut bad = scene.clone();
    bad.objects[0].surface = Surface::Dielectric { ior: 0.0 };
    case("zero ior", &bad, &ok);

    let e = ambient_occlusion(&scene, &ok).expect_err("no AO settings");
    writeln!(s, "ambient occlusion without settings:\n  {e}").unwrap();
    let e = Spectrum::new(vec![]).expect_err("empty spectrum");
    writeln!(s, "empty spectrum:\n  {e}").unwrap();
    let e = render(&scene, &ok, &env).unwrap().save_png("/nonexistent-folder/x.png").expect_err("unwritable");
    writeln!(s, "unwritable PNG:\n  {e}").unwrap();
    insta::assert_snapshot!(s);
}
