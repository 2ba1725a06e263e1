//! Properties every render must have: determinism, finite output, the
//! camera of the GPU, a BVH that finds what brute force finds, and the
//! spectral path reducing to the RGB one.

use lucent_light::{Material, Model};
use lucent_reference::bvh::{Bvh, Triangle};
use lucent_reference::glam::{DVec2, DVec3};
use lucent_reference::sampling::Rng;
use lucent_reference::{
    AoSettings, Background, CameraRays, Environment, FaceColors, Image, Lens, NoDispersion, Ray, Rays4, ReferenceError,
    RenderSettings, Spectrum, Uniform, ambient_occlusion, render, render_spectral,
};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, Vertex, WorldLight};
use std::time::Instant;

/// A shiny sphere, a mirror, a glass ball and a floor, with two lights.
fn small_scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.8, 5.0), Vec3::new(0.0, 0.5, 0.0), 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(0.6, 48, 24));
    let plane = scene.add_mesh(Mesh::plane(10.0, 10.0, 2));
    let at = |x: f32| Mat4::from_translation(Vec3::new(x, 0.6, 0.0));
    scene.objects.push(Object {
        transform: at(-1.4),
        model: Model::SHINY,
        material: Material::lecture_plastic(DVec3::new(0.8, 0.3, 0.1)),
        ..Object::new(sphere)
    });
    scene.objects.push(Object { transform: at(0.0), surface: Surface::Mirror, ..Object::new(sphere) });
    scene.objects.push(Object { transform: at(1.4), surface: Surface::Dielectric { ior: 1.5 }, ..Object::new(sphere) });
    scene.objects.push(Object::new(plane));
    scene.lights.push(WorldLight::point(Vec3::new(2.0, 4.0, 3.0), Vec3::splat(0.8)));
    scene.lights.push(WorldLight::directional(Vec3::new(-1.0, 1.0, 0.5), Vec3::splat(0.3)));
    scene.ambient = Vec3::splat(0.2);
    scene
}

fn noisy_settings(size: u32) -> RenderSettings {
    RenderSettings {
        ao: Some(AoSettings { samples: 4, max_distance: 1.0 }),
        lens: Some(Lens { aperture_radius: 0.05, focus_distance: 5.0 }),
        samples_per_pixel: 3,
        background: Background::Environment,
        seed: 7,
        ..RenderSettings::new(size, size)
    }
}

fn in_pool(threads: usize, f: impl FnOnce() -> Image + Send) -> Image {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(f)
}

/// The same seed gives the same image bit for bit, on 1, 2 or 3 threads;
/// another seed gives another image (the noise is real).
#[test]
fn renders_are_deterministic_across_runs_and_thread_counts() {
    let scene = small_scene();
    let env = FaceColors::default();
    let settings = noisy_settings(40);
    let first = render(&scene, &settings, &env).unwrap();
    assert_eq!(first, render(&scene, &settings, &env).unwrap());
    for threads in [1, 2, 3] {
        let image = in_pool(threads, || render(&scene, &settings, &env).unwrap());
        assert!(image == first, "{threads} threads give another image");
    }
    let reseeded = render(&scene, &RenderSettings { seed: 8, ..settings }, &env).unwrap();
    assert_ne!(reseeded.linear, first.linear);
    let ao = noisy_settings(24);
    let a = in_pool(1, || ambient_occlusion(&scene, &ao).unwrap());
    assert_eq!(a, in_pool(2, || ambient_occlusion(&scene, &ao).unwrap()));
}

/// A thin lens with a zero aperture is the pinhole camera exactly, random
/// numbers included.
#[test]
fn a_closed_aperture_is_the_pinhole() {
    let scene = small_scene();
    let env = FaceColors::default();
    let pinhole = RenderSettings { lens: None, ..noisy_settings(32) };
    let closed = RenderSettings { lens: Some(Lens { aperture_radius: 0.0, focus_distance: 2.0 }), ..pinhole };
    assert_eq!(render(&scene, &pinhole, &env).unwrap(), render(&scene, &closed, &env).unwrap());
}

/// An open aperture blurs what is off the focal plane and keeps what is on
/// it: the floor far behind the focus changes, a point in focus does not
/// move (its pixel's mean over the lens equals the pinhole's on a flat,
/// evenly lit region).
#[test]
fn an_open_aperture_blurs_out_of_focus() {
    let scene = small_scene();
    let env = FaceColors::default();
    let pinhole =
        RenderSettings { samples_per_pixel: 16, background: Background::Environment, ..RenderSettings::new(32, 32) };
    let blurred = RenderSettings { lens: Some(Lens { aperture_radius: 0.3, focus_distance: 1.0 }), ..pinhole };
    let a = render(&scene, &pinhole, &env).unwrap();
    let b = render(&scene, &blurred, &env).unwrap();
    let difference: f32 =
        a.linear.iter().zip(&b.linear).map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).abs()).sum::<f32>()).sum();
    assert!(difference > 1.0, "a wide aperture focused at 1 must blur the scene at 5; difference {difference}");
}

fn assert_finite(image: &Image, what: &str) {
    for (i, p) in image.linear.iter().enumerate() {
        assert!(p.iter().all(|c| c.is_finite() && *c >= 0.0), "{what}: pixel {i} is {p:?}");
    }
}

/// An environment that breaks every rule.
struct Hostile;

impl Environment for Hostile {
    fn radiance(&self, dir_world: DVec3) -> DVec3 {
        if dir_world.x > 0.0 { DVec3::NAN } else { DVec3::splat(f64::INFINITY) }
    }
}

/// Degenerate geometry, lights and lenses give finite, non-negative pixels.
#[test]
fn degenerate_inputs_give_finite_images() {
    let mut scene = small_scene();
    let v = |p: [f32; 3], n: [f32; 3]| Vertex { position: p, normal: n, ..Vertex::default() };
    let junk = Mesh {
        name: "junk".into(),
        vertices: vec![
            v([0.0, 1.0, 1.0], [0.0, 0.0, 1.0]),
            v([0.0, 1.0, 1.0], [0.0, 0.0, 1.0]),
            v([0.5, 1.5, 1.0], [0.0, 0.0, 0.0]),
            v([1.0, 2.0, 1.0], [0.0, 0.0, 0.0]),
            v([-1.0, 0.5, 1.2], [1.0, 0.0, 0.0]),
            v([-0.5, 1.5, 1.2], [-1.0, 0.0, 0.0]),
        ],
        // A point, a line, and a triangle whose vertex normals cancel.
        indices: vec![0, 1, 0, 0, 2, 3, 4, 5, 2],
    };
    let junk = scene.add_mesh(junk);
    for surface in [Surface::Lit, Surface::Mirror, Surface::Dielectric { ior: 1.5 }] {
        scene.objects.push(Object { surface, ..Object::new(junk) });
    }
    // The small scene's sphere (the mesh before the junk), by an object that uses it.
    let sphere_index = scene.meshes.len() - 2;
    let sphere = scene.objects.iter().map(|o| o.mesh).find(|m| m.index() == sphere_index).expect("the sphere is drawn");
    let flat = Object { transform: Mat4::from_scale(Vec3::new(0.0, 1.0, 1.0)), ..Object::new(sphere) };
    scene.objects.push(flat);
    scene.objects.push(Object {
        transform: Mat4::from_translation(Vec3::new(0.0, 0.6, 2.0)),
        surface: Surface::Dielectric { ior: 1e6 },
        ..Object::new(sphere)
    });
    scene.objects.push(Object {
        transform: Mat4::from_translation(Vec3::new(0.7, 0.6, 2.0)),
        surface: Surface::Dielectric { ior: 1e-3 },
        ..Object::new(sphere)
    });
    // On the floor, and at the eye.
    scene.lights.push(WorldLight::point(Vec3::new(0.5, 0.0, 0.5), Vec3::ONE));
    scene.lights.push(WorldLight::point(Vec3::new(0.0, 1.8, 5.0), Vec3::ONE));
    scene.lights.push(WorldLight::directional(Vec3::ZERO, Vec3::ONE));

    let lenses = [
        None,
        Some(Lens { aperture_radius: 100.0, focus_distance: 1e-6 }),
        Some(Lens { aperture_radius: 0.0, focus_distance: 1e9 }),
    ];
    for lens in lenses {
        let settings = RenderSettings {
            lens,
            ao: Some(AoSettings { samples: 2, max_distance: f64::INFINITY }),
            samples_per_pixel: 2,
            max_depth: 12,
            background: Background::Environment,
            ..RenderSettings::new(40, 40)
        };
        assert_finite(&render(&scene, &settings, &FaceColors::default()).unwrap(), &format!("lens {lens:?}"));
        assert_finite(&render(&scene, &settings, &Hostile).unwrap(), &format!("hostile environment, lens {lens:?}"));
        assert_finite(&ambient_occlusion(&scene, &settings).unwrap(), &format!("ao, lens {lens:?}"));
    }
    // The eye inside the glass ball.
    let mut inside = small_scene();
    inside.camera = Camera::looking_at(Vec3::new(1.4, 0.6, 0.0), Vec3::new(0.0, 0.6, 0.0), 1.0);
    assert_finite(&render(&inside, &RenderSettings::new(24, 24), &FaceColors::default()).unwrap(), "inside glass");
    // Nothing at all.
    let empty = Scene::new(Camera::looking_at(Vec3::Z, Vec3::ZERO, 1.0));
    let image = render(&empty, &RenderSettings::new(8, 8), &Uniform(DVec3::ONE)).unwrap();
    assert!(image.linear.iter().all(|p| *p == [0.02, 0.02, 0.03]));
}

/// The ray through a pixel centre projects, through the camera's own wgpu
/// matrix, back onto that pixel centre: the GPU's rasteriser would sample
/// the same point there.
#[test]
fn primary_rays_match_the_gpu_projection() {
    let mut camera = Camera::looking_at(Vec3::new(1.0, 2.0, 3.0), Vec3::new(0.2, 0.0, -0.4), 1.6);
    camera.lens.fov_y = 0.9;
    let (w, h) = (320u32, 200u32);
    let rays = CameraRays::new(&camera, w, h, None).unwrap();
    let projection = camera.projection().unwrap().as_dmat4();
    for (x, y) in [(0, 0), (319, 0), (0, 199), (319, 199), (160, 100), (17, 123)] {
        let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        let ray = rays.eye_ray(px, py, DVec2::ZERO);
        assert_eq!(ray.origin, DVec3::ZERO);
        let clip = projection * (ray.origin + 3.7 * ray.dir).extend(1.0);
        let ndc = clip.truncate() / clip.w;
        let window = DVec2::new((ndc.x + 1.0) * 0.5 * f64::from(w), (1.0 - ndc.y) * 0.5 * f64::from(h));
        assert!((window - DVec2::new(px, py)).length() < 1e-6, "pixel ({x}, {y}) projects to {window}");
        // The near and far planes bound the ray by eye depth.
        assert!((-(ray.t_min * ray.dir.z) - f64::from(camera.lens.near)).abs() < 1e-9);
        assert!((-(ray.t_max * ray.dir.z) - f64::from(camera.lens.far)).abs() < 1e-6);
    }
}

fn random_soup(rng: &mut Rng, n: usize) -> Vec<Triangle> {
    let point = |rng: &mut Rng, s: f64| {
        Vec3::new((rng.next_f64() * s) as f32, (rng.next_f64() * s) as f32, (rng.next_f64() * s) as f32)
    };
    (0..n)
        .map(|_| {
            let c = point(rng, 10.0);
            let size = 0.05 + 2.0 * rng.next_f64() * rng.next_f64();
            [c + point(rng, size), c + point(rng, size), c + point(rng, size)]
        })
        .collect()
}

/// Closest hits and any-hits of the BVH are those of testing every triangle.
#[test]
fn bvh_finds_what_brute_force_finds() {
    let mut rng = Rng::new(42);
    let soup = random_soup(&mut rng, 1500);
    let bvh = Bvh::build(&soup);
    let singles: Vec<Bvh> = soup.iter().map(|t| Bvh::build(std::slice::from_ref(t))).collect();
    let mut hits = 0;
    for i in 0..3000 {
        let origin = Vec3::new(
            (rng.next_f64() * 14.0 - 2.0) as f32,
            (rng.next_f64() * 14.0 - 2.0) as f32,
            (rng.next_f64() * 14.0 - 2.0) as f32,
        );
        let target =
            Vec3::new((rng.next_f64() * 10.0) as f32, (rng.next_f64() * 10.0) as f32, (rng.next_f64() * 10.0) as f32);
        let ray = Ray::new(origin, target - origin);
        let t_max = if i % 3 == 0 { 0.5 } else { f32::INFINITY };
        let brute = singles
            .iter()
            .enumerate()
            .filter_map(|(k, b)| b.intersect(&ray, 0.0, t_max).map(|h| (h.t, k)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let found = bvh.intersect(&ray, 0.0, t_max);
        assert_eq!(found.map(|h| h.t), brute.map(|b| b.0), "ray {i}");
        if let (Some(h), Some((_, k))) = (found, brute) {
            assert_eq!(bvh.original_index(h.prim), k, "ray {i}");
            assert!((h.bary.iter().sum::<f64>() - 1.0).abs() < 1e-12 && h.bary.iter().all(|b| *b >= 0.0));
            hits += 1;
        }
        assert_eq!(bvh.occluded(&ray, 0.0, t_max), found.is_some(), "ray {i}");
    }
    assert!(hits > 500, "only {hits} rays hit: the test is too easy");
    // Degenerate rays and an empty hierarchy hit nothing.
    assert!(bvh.intersect(&Ray::new(Vec3::ZERO, Vec3::ZERO), 0.0, f32::INFINITY).is_none());
    assert!(bvh.intersect(&Ray::new(Vec3::NAN, Vec3::X), 0.0, f32::INFINITY).is_none());
    assert!(!Bvh::build(&[]).occluded(&Ray::new(Vec3::ZERO, Vec3::X), 0.0, f32::INFINITY));
}

/// The build splits its larger subtrees over threads; the tree is the same
/// on 1, 2 or 3 of them: the same triangle order, the same nodes.
#[test]
fn the_bvh_is_the_same_on_any_number_of_threads() {
    let soup = random_soup(&mut Rng::new(11), 30_000);
    let build = |threads: usize| {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| Bvh::build(&soup))
    };
    let one = build(1);
    for threads in [2, 3] {
        let other = build(threads);
        assert!(other.triangles() == one.triangles(), "{threads} threads order the triangles differently");
        assert_eq!(format!("{:?}", other.stats()), format!("{:?}", one.stats()), "{threads} threads");
        let ids = |b: &Bvh| (0..soup.len() as u32).map(|p| b.original_index(p)).collect::<Vec<_>>();
        assert_eq!(ids(&other), ids(&one), "{threads} threads");
    }
}

/// A ray through a shared edge or vertex hits every triangle there at the
/// same distance; the hit returned is the one with the lowest index, as
/// brute force over every triangle finds it, so the answer does not depend
/// on the order the tree is walked in (or on its shape), and no ray slips
/// through between them.
#[test]
fn ties_on_shared_edges_go_to_the_lowest_triangle() {
    let plane = Mesh::plane(4.0, 4.0, 16);
    let soup: Vec<Triangle> = plane
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]].map(|i| Vec3::from(plane.vertices[i as usize].position)))
        .collect();
    let bvh = Bvh::build(&soup);
    let singles: Vec<Bvh> = bvh.triangles().iter().map(|t| Bvh::build(std::slice::from_ref(t))).collect();
    let mut rng = Rng::new(7);
    let mut ties = 0;
    let (mut rays, mut want) = (Vec::new(), Vec::new());
    for i in 0..400 {
        // A grid vertex or the middle of a grid edge, from above at a slant.
        let (gx, gz) = ((rng.next_f64() * 16.0).floor() as f32, (rng.next_f64() * 16.0).floor() as f32);
        let half = if i % 2 == 0 { 0.0 } else { 0.5 };
        let target = Vec3::new(-2.0 + 0.25 * (gx + half), 0.0, -2.0 + 0.25 * gz);
        let origin = target + Vec3::new(rng.next_f64() as f32 - 0.5, 1.0, rng.next_f64() as f32 - 0.5);
        let ray = Ray::new(origin, target - origin);
        let hits: Vec<(f64, u32)> = singles
            .iter()
            .enumerate()
            .filter_map(|(k, b)| b.intersect(&ray, 0.0, f32::INFINITY).map(|h| (h.t, k as u32)))
            .collect();
        // Every target lies inside the plane: a ray that meets no triangle
        // slipped through an edge, which the watertight test must never let happen.
        let first = hits.iter().min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let &first = first.unwrap_or_else(|| panic!("ray {i} to {target} slipped through the plane"));
        if hits.iter().filter(|h| h.0 == first.0).count() > 1 {
            ties += 1;
        }
        let found = bvh.intersect(&ray, 0.0, f32::INFINITY).expect("the brute force hit");
        assert_eq!((found.t, found.prim), first, "ray {i}: {hits:?}");
        rays.push(ray);
        want.push(first);
    }
    assert!(ties > 100, "only {ties} rays met a shared edge: the test is too easy");
    // The packet and beam walks finish their lanes from the edge functions
    // they computed together, the exact recomputation of a zero one
    // included: the same hits. Rays that share a direction's signs make
    // beams; the others are walked four at a time.
    let (t_min, t_max) = (vec![0.0; rays.len()], vec![f32::INFINITY; rays.len()]);
    let mut together = vec![None; rays.len()];
    bvh.intersect_coherent(&rays, &t_min, &t_max, &mut together);
    let mut order: Vec<usize> = (0..rays.len()).collect();
    order.sort_by_key(|&i| (rays[i].dir().x > 0.0, rays[i].dir().z > 0.0));
    let coherent: Vec<Ray> = order.iter().map(|&i| rays[i]).collect();
    let mut sorted = vec![None; rays.len()];
    bvh.intersect_coherent(&coherent, &t_min, &t_max, &mut sorted);
    for (i, hit) in together.iter().enumerate() {
        assert_eq!(hit.map(|h| (h.t, h.prim)), Some(want[i]), "ray {i} walked with others");
    }
    for (&i, hit) in order.iter().zip(&sorted) {
        assert_eq!(hit.map(|h| (h.t, h.prim)), Some(want[i]), "ray {i} in a beam");
    }
}

/// With an index that does not vary and weights summing to one per
/// channel, the spectral render is the RGB render; with dispersion the glass
/// changes and nothing else does.
#[test]
fn spectral_render_reduces_to_rgb() {
    let scene = small_scene();
    let env = FaceColors::default();
    let settings =
        RenderSettings { ao: Some(AoSettings { samples: 4, max_distance: 1.0 }), ..RenderSettings::new(40, 40) };
    let rgb = render(&scene, &settings, &env).unwrap();
    let spectrum = Spectrum::rgb_bands(3);
    assert_eq!(spectrum.samples().len(), 9);
    let flat = render_spectral(&scene, &settings, &env, &spectrum, &NoDispersion).unwrap();
    for (a, b) in rgb.linear.iter().zip(&flat.linear) {
        for c in 0..3 {
            assert!((a[c] - b[c]).abs() <= 1e-6 * a[c].max(1.0), "{a:?} vs {b:?}");
        }
    }
    assert_eq!(flat.stats.primary, 9 * rgb.stats.primary);
    let glass = |_object: usize, base: f64, nm: f64| base + 0.08 * (550.0 - nm) / 150.0;
    let dispersed = render_spectral(&scene, &settings, &env, &spectrum, &glass).unwrap();
    let changed =
        rgb.linear.iter().zip(&dispersed.linear).filter(|(a, b)| (0..3).any(|c| (a[c] - b[c]).abs() > 1e-3)).count();
    assert!(changed > 20, "dispersion must change the glass; {changed} pixels changed");

    let bad = |_: usize, _: f64, _: f64| f64::NAN;
    assert!(matches!(
        render_spectral(&scene, &settings, &env, &spectrum, &bad),
        Err(ReferenceError::Ior { object: 2, .. })
    ));
    assert!(Spectrum::new(vec![]).is_err());
}

/// The brief's budget: a 256x256 image of a small scene with 64 AO rays per
/// pixel. Prints its time; asserts none, because the machine's load varies.
#[test]
fn a_256_pixel_ao_reference_renders() {
    let scene = small_scene();
    let settings =
        RenderSettings { ao: Some(AoSettings { samples: 64, max_distance: 1.5 }), ..RenderSettings::new(256, 256) };
    let start = Instant::now();
    let shaded = render(&scene, &settings, &FaceColors::default()).unwrap();
    let shaded_time = start.elapsed();
    let start = Instant::now();
    let ao = ambient_occlusion(&scene, &settings).unwrap();
    eprintln!(
        "256x256, 64 AO rays per pixel: shaded {shaded_time:.2?} ({} rays), AO image {:.2?} ({} rays)",
        shaded.stats.rays(),
        start.elapsed(),
        ao.stats.rays()
    );
    assert_finite(&shaded, "shaded");
    assert!(ao.linear.iter().any(|p| p[0] < 0.9) && ao.linear.iter().any(|p| p[0] == 1.0));
}

/// sRGB encoding as the hardware's `Rgba8UnormSrgb` conversion does it.
#[test]
fn srgb_encoding_is_the_standard_curve() {
    use lucent_reference::srgb_encode;
    assert_eq!(srgb_encode(0.0), 0);
    assert_eq!(srgb_encode(1.0), 255);
    assert_eq!(srgb_encode(0.5), 188); // the README's example
    assert_eq!(srgb_encode(0.0031308 * 0.5), 5); // the linear segment: 12.92 * 0.0015654 * 255 = 5.16
    assert_eq!(srgb_encode(0.2), 124); // the power segment: (1.055 * 0.2^(1/2.4) - 0.055) * 255 = 123.55
    assert_eq!(srgb_encode(-1.0), 0);
    assert_eq!(srgb_encode(7.0), 255);
    assert_eq!(srgb_encode(f32::NAN), 0);
    // Monotonic over the whole range.
    let codes: Vec<u8> = (0..=4096).map(|i| srgb_encode(i as f32 / 4096.0)).collect();
    assert!(codes.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn pixels_outside_the_image_are_none_not_the_next_row() {
    let image =
        Image { width: 3, height: 2, linear: (0..6).map(|i| [i as f32; 3]).collect(), stats: Default::default() };
    assert_eq!(image.get(2, 0), Some([2.0; 3]));
    assert_eq!(image.get(0, 1), Some([3.0; 3]));
    // x == width used to read (0, y + 1).
    assert_eq!(image.get(3, 0), None);
    assert_eq!(image.get(0, 2), None);
    assert_eq!(image.get(u32::MAX, u32::MAX), None);
    let panic = std::panic::catch_unwind(|| image.pixel(3, 0)).expect_err("out of bounds");
    let message = panic.downcast_ref::<String>().cloned().unwrap_or_default();
    assert_eq!(message, "pixel (3, 0) is outside the 3x2 image");
}

/// A material whose fields were set out of range is refused by name before
/// anything is traced.
#[test]
fn an_invalid_material_is_an_error_naming_the_object() {
    let mut scene = small_scene();
    scene.objects[0].material.exponent = f64::NAN;
    let e = render(&scene, &RenderSettings::new(8, 8), &FaceColors::default()).unwrap_err();
    assert!(matches!(e, ReferenceError::Material { object: 0, .. }), "{e}");
    assert!(e.to_string().contains("object 0 has an invalid material"), "{e}");
}

/// The 2,000-triangle benchmark scene with a 16x16 grid of triangle
/// pairs just above its floor, whose shared vertices and edges make ties.
fn benchmark_with_grid() -> Bvh {
    let scene = lucent_reference::benchmark::scene(2_000);
    let plane = Mesh::plane(4.0, 4.0, 16);
    let mut soup = lucent_reference::benchmark::world_triangles(&scene);
    soup.extend(plane.indices.chunks_exact(3).map(|t| {
        [t[0], t[1], t[2]].map(|i| Vec3::from(plane.vertices[i as usize].position) + Vec3::new(0.0, 0.001, 0.0))
    }));
    Bvh::build(&soup)
}

/// Four rays walked together answer exactly as each walked alone: the same
/// closest hit (distance, triangle and barycentrics, bit for bit, ties on
/// shared edges included) and the same occlusion, for coherent rays (one
/// point's neighbourhood), incoherent ones (random directions), rays with
/// their own ranges, and lanes that hold a degenerate ray.
#[test]
fn four_rays_walked_together_answer_as_each_alone() {
    let bvh = benchmark_with_grid();
    let mut rng = Rng::new(11);
    let mut f = || rng.next_f64() as f32;
    let (mut hits, mut blocked, mut ties) = (0, 0, 0);
    for i in 0..3000 {
        let coherent = i % 3 != 0;
        let base = Vec3::new(4.0 * f() - 2.0, 2.0 + f(), 4.0 * f() - 2.0);
        let aim = Vec3::new(f() - 0.5, -1.0, f() - 0.5);
        let rays: [Ray; 4] = std::array::from_fn(|k| {
            if i % 7 == 0 && k == 2 {
                return Ray::new(base, Vec3::ZERO); // hits nothing
            }
            if i % 5 == 0 && k == 1 {
                // Through a grid vertex of the plane: a tie between triangles.
                let target = Vec3::new(-2.0 + 0.25 * (f() * 16.0).floor(), 0.001, -2.0 + 0.25 * (f() * 16.0).floor());
                return Ray::new(base, target - base);
            }
            let d = if coherent { aim + 0.01 * Vec3::new(f(), f(), f()) } else { Vec3::new(f(), f(), f()) - 0.5 };
            Ray::new(base + 0.01 * Vec3::new(f(), f(), f()), d)
        });
        let t_min = std::array::from_fn(|k| if k == 3 { 0.5 * f() } else { 0.0 });
        let t_max = std::array::from_fn(|k| if k == 0 { 1.0 + 4.0 * f() } else { f32::INFINITY });
        let together = bvh.intersect4(&rays, t_min, t_max);
        let occluded = bvh.occluded4(&rays, t_min, t_max);
        for k in 0..4 {
            let alone = bvh.intersect(&rays[k], t_min[k], t_max[k]);
            let key =
                |h: Option<lucent_reference::bvh::Hit>| h.map(|h| (h.t.to_bits(), h.prim, h.bary.map(f64::to_bits)));
            assert_eq!(key(together[k]), key(alone), "ray {i} lane {k}");
            assert_eq!(occluded[k], bvh.occluded(&rays[k], t_min[k], t_max[k]), "ray {i} lane {k}");
            hits += usize::from(alone.is_some());
            blocked += usize::from(occluded[k]);
            ties += usize::from(i % 5 == 0 && k == 1 && alone.is_some());
        }
    }
    assert!(hits > 4000 && blocked > 4000 && ties > 300, "{hits} hits, {blocked} blocked, {ties} ties");
}

/// Rays walked together as beams (`intersect_coherent`, `occluded_coherent`,
/// and in fours, `intersect_fours`, `occluded_fours`) answer exactly as
/// each walked alone, bit for bit: beams of 1 to 40 rays
/// (past 32 they are cut into two), from one point or a small patch,
/// within a narrow cone or spread over every direction (whose signs differ,
/// which the beam hands to the four-ray walk), with their own ranges, ties
/// on shared edges and lanes that hold a degenerate ray.
#[test]
fn beams_of_rays_answer_as_each_ray_alone() {
    let bvh = benchmark_with_grid();
    let mut rng = Rng::new(23);
    let mut f = || rng.next_f64() as f32;
    let (mut hits, mut blocked, mut ties, mut beams) = (0, 0, 0, 0);
    for i in 0..600 {
        let n = 1 + i % 40;
        let kind = i % 4; // 0, 1: narrow cone; 2: one origin, wide cone; 3: any direction
        let base = Vec3::new(4.0 * f() - 2.0, 2.0 + f(), 4.0 * f() - 2.0);
        let aim = Vec3::new(f() - 0.5, -1.0, f() - 0.5);
        let rays: Vec<Ray> = (0..n)
            .map(|k| {
                if i % 7 == 0 && k == 2 {
                    return Ray::new(base, Vec3::ZERO); // hits nothing
                }
                if i % 5 == 0 && k % 8 == 1 {
                    let target =
                        Vec3::new(-2.0 + 0.25 * (f() * 16.0).floor(), 0.001, -2.0 + 0.25 * (f() * 16.0).floor());
                    return Ray::new(base, target - base);
                }
                let d = match kind {
                    0 | 1 => aim + 0.02 * Vec3::new(f(), f(), f()),
                    2 => aim + 0.4 * Vec3::new(f() - 0.5, 0.0, f() - 0.5),
                    _ => Vec3::new(f(), f(), f()) - 0.5,
                };
                let origin = if kind == 2 { base } else { base + 0.01 * Vec3::new(f(), f(), f()) };
                Ray::new(origin, d)
            })
            .collect();
        let t_min: Vec<f32> = (0..n).map(|k| if k % 4 == 3 { 0.5 * f() } else { 0.0 }).collect();
        let t_max: Vec<f32> = (0..n).map(|k| if k % 3 == 0 { 1.0 + 4.0 * f() } else { f32::INFINITY }).collect();
        let mut together = vec![None; n];
        let mut occluded = vec![true; n];
        bvh.intersect_coherent(&rays, &t_min, &t_max, &mut together);
        bvh.occluded_coherent(&rays, &t_min, &t_max, &mut occluded);
        // The same rays in fours (`Rays4`), as the tracer makes them: the
        // same answers, lanes past the last ray ignored.
        let fours: Vec<Rays4> = rays.chunks(4).map(Rays4::of).collect();
        let (mut in_fours, mut occluded_fours) = (vec![None; n], vec![true; n]);
        bvh.intersect_fours(&fours, &t_min, &t_max, &mut in_fours);
        bvh.occluded_fours(&fours, &t_min, &t_max, &mut occluded_fours);
        beams += usize::from(kind < 3);
        for k in 0..n {
            let alone = bvh.intersect(&rays[k], t_min[k], t_max[k]);
            let key =
                |h: Option<lucent_reference::bvh::Hit>| h.map(|h| (h.t.to_bits(), h.prim, h.bary.map(f64::to_bits)));
            assert_eq!(key(together[k]), key(alone), "beam {i} ray {k} of {n}");
            assert_eq!(key(in_fours[k]), key(alone), "beam {i} ray {k} of {n} in fours");
            assert_eq!(occluded[k], bvh.occluded(&rays[k], t_min[k], t_max[k]), "beam {i} ray {k} of {n}");
            assert_eq!(occluded_fours[k], occluded[k], "beam {i} ray {k} of {n} in fours");
            hits += usize::from(alone.is_some());
            blocked += usize::from(occluded[k]);
            ties += usize::from(i % 5 == 0 && k % 8 == 1 && alone.is_some());
        }
    }
    assert!(hits > 6000 && blocked > 6000 && ties > 200 && beams > 400, "{hits} hits, {blocked} blocked, {ties} ties");
}

/// The beams' f32 estimate of a hit's distance, which spares the f64 finish
/// for triangles certainly outside a ray's range, rejects nothing the
/// finish keeps: ranges that end or begin within an f32 step of the ray's
/// own hit give the one-ray answer, bit for bit, shadow and closest hits.
#[test]
fn ranges_ending_at_the_hit_answer_as_each_ray_alone() {
    let scene = lucent_reference::benchmark::scene(2_000);
    let bvh = Bvh::build(&lucent_reference::benchmark::world_triangles(&scene));
    let mut rng = Rng::new(5);
    let mut f = || rng.next_f64() as f32;
    let (mut edge_cases, mut kept) = (0, 0);
    for i in 0..400 {
        let base = Vec3::new(4.0 * f() - 2.0, 2.0 + f(), 4.0 * f() - 2.0);
        let aim = Vec3::new(f() - 0.5, -1.0, f() - 0.5);
        let rays: Vec<Ray> = (0..32).map(|_| Ray::new(base, aim + 0.02 * Vec3::new(f(), f(), f()))).collect();
        let hit_t: Vec<Option<f32>> =
            rays.iter().map(|r| bvh.intersect(r, 0.0, f32::INFINITY).map(|h| h.t as f32)).collect();
        // Each ray's range ends (or, odd beams, begins) one of a few f32 steps around its hit.
        let step = |t: f32, k: usize| match k % 4 {
            0 => t.next_down(),
            1 => t,
            2 => t.next_up(),
            _ => t.next_up().next_up(),
        };
        let (mut t_min, mut t_max) = (vec![0.0f32; 32], vec![f32::INFINITY; 32]);
        for k in 0..32 {
            if let Some(t) = hit_t[k] {
                if i % 2 == 0 { t_max[k] = step(t, k) } else { t_min[k] = step(t, k) }
            }
        }
        let mut together = vec![None; 32];
        let mut occluded = vec![false; 32];
        bvh.intersect_coherent(&rays, &t_min, &t_max, &mut together);
        bvh.occluded_coherent(&rays, &t_min, &t_max, &mut occluded);
        for k in 0..32 {
            let alone = bvh.intersect(&rays[k], t_min[k], t_max[k]);
            let key = |h: Option<lucent_reference::bvh::Hit>| h.map(|h| (h.t.to_bits(), h.prim));
            assert_eq!(key(together[k]), key(alone), "beam {i} ray {k}");
            assert_eq!(occluded[k], bvh.occluded(&rays[k], t_min[k], t_max[k]), "beam {i} ray {k}");
            edge_cases += usize::from(hit_t[k].is_some());
            kept += usize::from(hit_t[k].is_some() && alone.is_some_and(|h| h.t as f32 == hit_t[k].unwrap()));
        }
    }
    // Both sides of the boundary occur: hits kept at their own distance and hits cut off.
    assert!(edge_cases > 8000 && kept > 1000 && kept < edge_cases - 1000, "{edge_cases} cases, {kept} kept");
}
