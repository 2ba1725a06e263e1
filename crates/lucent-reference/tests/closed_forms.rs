//! The reference against closed forms: where the exact answer is known, the
//! tracer must give it.

// The tracer's optics are lucent-light's own (no formula is written twice).
use lucent_light::{
    EnvironmentFrame, Material, Model,
    optics::{fresnel_dielectric, refract_dir},
};
use lucent_reference::glam::{DVec2, DVec3};
use lucent_reference::{
    AoSettings, Background, CameraRays, Environment, FaceColors, RenderSettings, ambient_occlusion, render,
};
use lucent_scene::glam::{Mat4, Quat, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};

/// A plane seen from above fills the frame; nothing else is in the scene,
/// so every cosine-weighted ray leaves without hitting anything, and the
/// ambient occlusion is exactly 1 (no self-intersection) at every pixel.
/// Checked at the origin and far from it, tilted, where the hit points'
/// rounding is a thousand times larger.
#[test]
fn ambient_occlusion_of_an_open_plane_is_one() {
    let placements = [
        (Mat4::IDENTITY, Vec3::new(0.0, 2.0, 0.5), Vec3::ZERO),
        (
            Mat4::from_rotation_translation(Quat::from_rotation_z(0.6), Vec3::new(900.0, -400.0, 250.0)),
            Vec3::new(900.0, -400.0, 250.0) + Quat::from_rotation_z(0.6) * Vec3::new(0.3, 2.0, 0.4),
            Vec3::new(900.0, -400.0, 250.0),
        ),
    ];
    for (transform, eye, target) in placements {
        let mut scene = Scene::new(Camera::looking_at(eye, target, 1.0));
        let plane = scene.add_mesh(Mesh::plane(20.0, 20.0, 8));
        scene.objects.push(Object { transform, ..Object::new(plane) });
        let settings = RenderSettings {
            ao: Some(AoSettings { samples: 64, max_distance: f64::INFINITY }),
            ..RenderSettings::new(64, 64)
        };
        let image = ambient_occlusion(&scene, &settings).unwrap();
        let pixels = 64 * 64;
        assert_eq!(image.stats.ao, pixels * 64, "every pixel must see the plane");
        for (i, p) in image.linear.iter().enumerate() {
            assert_eq!(*p, [1.0; 3], "pixel {i} (eye {eye}) is occluded");
        }
    }
}

/// From inside a closed box every ray hits a wall, so the ambient occlusion
/// is exactly 0: one ray slipping through an edge or a corner (the leak a
/// non-watertight triangle test has) would show. The camera looks into a
/// corner so that edges and corners fill the frame, through rotated and
/// non-uniformly scaled cubes.
#[test]
fn ambient_occlusion_inside_a_closed_box_is_zero() {
    let boxes = [
        Mat4::IDENTITY,
        Mat4::from_quat(Quat::from_euler(lucent_scene::glam::EulerRot::XYZ, 0.3, 0.7, -0.2)),
        Mat4::from_scale_rotation_translation(
            Vec3::new(3.0, 0.5, 1.5),
            Quat::from_rotation_y(0.4),
            Vec3::new(10.0, 5.0, -20.0),
        ),
    ];
    for (k, transform) in boxes.into_iter().enumerate() {
        let centre = transform.transform_point3(Vec3::ZERO);
        let corner = transform.transform_point3(Vec3::splat(0.5));
        let eye = transform.transform_point3(Vec3::new(-0.2, -0.1, -0.15));
        let mut camera = Camera::looking_at(eye, corner, 1.0);
        camera.lens.fov_y = 100f32.to_radians();
        camera.lens.near = 0.001;
        let mut scene = Scene::new(camera);
        let cube = scene.add_mesh(Mesh::cube(1.0));
        scene.objects.push(Object { transform, ..Object::new(cube) });
        let settings =
            RenderSettings { ao: Some(AoSettings { samples: 64, max_distance: 1e4 }), ..RenderSettings::new(64, 64) };
        let image = ambient_occlusion(&scene, &settings).unwrap();
        assert_eq!(image.stats.ao, 64 * 64 * 64, "box {k}: every pixel must see a wall");
        let open: Vec<usize> = (0..image.linear.len()).filter(|&i| image.linear[i] != [0.0; 3]).collect();
        assert!(open.is_empty(), "box {k} (centre {centre}): pixels {open:?} see out of a closed box");
    }
}

fn ray_sphere(origin: DVec3, dir: DVec3, centre: DVec3, radius: f64) -> Option<f64> {
    let oc = origin - centre;
    let b = oc.dot(dir);
    let c = oc.length_squared() - radius * radius;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then_some(t)
}

/// A point light over a sphere over a plane: the shadow is the plane's
/// section of the cone from the light tangent to the sphere, an ellipse.
/// `P` is inside it iff the angle between `P - L` and `C - L` is below
/// `asin(r / |C - L|)`, that is `((P - L).(C - L))^2 >= |P - L|^2 (|C - L|^2 - r^2)`.
///
/// Each pixel of the render is classified shadowed (it shows the ambient
/// term alone) or lit, and compared with the ellipse at the point its
/// camera ray meets the plane. Disagreement is allowed only at pixels the
/// ellipse's boundary crosses (their corners do not agree), where the
/// tessellated sphere's silhouette (inscribed, 3.8e-5 inside the sphere)
/// can fall on either side of a pixel centre.
#[test]
fn shadow_of_a_sphere_on_a_plane_is_the_analytic_ellipse() {
    let (centre, radius) = (DVec3::new(0.0, 0.8, 0.0), 0.5);
    let light = DVec3::new(-1.0, 2.6, -0.8);
    let ambient = 0.1;
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(-0.3, 3.4, 2.6), Vec3::new(0.4, 0.0, 0.3), 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(radius as f32, 256, 128));
    let plane = scene.add_mesh(Mesh::plane(20.0, 20.0, 1));
    scene.objects.push(Object {
        transform: Mat4::from_translation(centre.as_vec3()),
        material: Material::matte(DVec3::new(1.0, 0.0, 0.0)),
        ..Object::new(sphere)
    });
    scene.objects.push(Object { material: Material::matte(DVec3::ONE), ..Object::new(plane) });
    scene.lights.push(WorldLight::point(light.as_vec3(), Vec3::ONE));
    scene.ambient = Vec3::splat(ambient as f32);
    let (w, h) = (200, 200);
    let image = render(&scene, &RenderSettings::new(w, h), &lucent_reference::Uniform(DVec3::ZERO)).unwrap();
    let rays = CameraRays::new(&scene.camera, w, h, None).unwrap();

    let to_centre = centre - light;
    let in_ellipse = |p: DVec3| {
        let v = p - light;
        let along = v.dot(to_centre);
        along > 0.0 && along * along >= v.length_squared() * (to_centre.length_squared() - radius * radius)
    };
    // Where the camera ray through image point (px, py) meets the plane y = 0.
    let on_plane = |px: f64, py: f64| {
        let (o, d) = rays.world_ray(px, py, DVec2::ZERO);
        o - d * (o.y / d.y)
    };
    let (mut shadowed, mut boundary, mut wrong, mut wrong_inside) = (0, 0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            let (o, d) = rays.world_ray(px, py, DVec2::ZERO);
            // Pixels that see the sphere (with a margin for its tessellation) show no plane.
            if ray_sphere(o, d, centre, radius + 1e-3).is_some() {
                continue;
            }
            let expected = in_ellipse(on_plane(px, py));
            let v = image.pixel(x, y)[0];
            let rendered = f64::from(v) < ambient + 1e-6;
            let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]
                .map(|(cx, cy)| in_ellipse(on_plane(f64::from(x) + cx, f64::from(y) + cy)));
            let on_boundary = corners.iter().any(|&c| c != corners[0]);
            shadowed += usize::from(expected);
            boundary += usize::from(on_boundary);
            if rendered != expected {
                wrong += 1;
                if !on_boundary {
                    wrong_inside += 1;
                    eprintln!("pixel ({x}, {y}): rendered shadowed = {rendered}, ellipse says {expected} (value {v})");
                }
            }
        }
    }
    eprintln!("{shadowed} shadowed pixels, {boundary} on the boundary, {wrong} misclassified");
    assert!(shadowed > 4000, "the shadow must be large enough to test; got {shadowed} pixels");
    assert_eq!(wrong_inside, 0, "pixels away from the shadow boundary are misclassified");
    assert!(wrong * 10 <= boundary, "{wrong} of {boundary} boundary pixels misclassified: the outline is off");
}

/// A mirror sphere in a cube-map environment: each pixel must show the
/// environment along the analytic bounce of its camera ray about the
/// analytic sphere normal.
///
/// The mesh is a 256 x 128 UV sphere, so its interpolated normals differ from
/// the analytic ones by up to about 1e-4 rad (more near the silhouette, where
/// the flat triangles' hit point moves along the surface). Pixels must match
/// within 2e-3 except where the bounce lands within a hair of a cube edge
/// (the colour jumps there) or the view grazes the sphere (|d.n| < 0.1).
#[test]
fn mirror_sphere_reflects_the_cube_map_along_the_analytic_bounce() {
    let env = FaceColors::default();
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.4, 0.9, 3.2), Vec3::ZERO, 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(1.0, 256, 128));
    // A white mirror: the trace tints what a mirror sees by its colour.
    let white = Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap();
    scene.objects.push(Object { surface: Surface::Mirror, material: white, ..Object::new(sphere) });
    let background = DVec3::new(0.02, 0.02, 0.03);
    let settings =
        RenderSettings { background: Background::Color(background), max_depth: 4, ..RenderSettings::new(160, 160) };
    let image = render(&scene, &settings, &env).unwrap();
    let rays = CameraRays::new(&scene.camera, 160, 160, None).unwrap();

    let (mut checked, mut excused, mut worst) = (0, 0, 0f64);
    for y in 0..160 {
        for x in 0..160 {
            let (o, d) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
            let rendered = DVec3::from_array(image.pixel(x, y).map(f64::from));
            let Some(t) = ray_sphere(o, d, DVec3::ZERO, 1.0) else {
                // The inscribed mesh lies inside the sphere: a miss of one is a miss of both.
                assert!((rendered - background).abs().max_element() < 1e-6, "pixel ({x}, {y}) off the sphere");
                continue;
            };
            let n = o + t * d;
            let bounce = d - 2.0 * d.dot(n) * n;
            let expected = env.radiance(bounce);
            let error = (rendered - expected).abs().max_element();
            let a = bounce.abs();
            let mut sorted = [a.x, a.y, a.z];
            sorted.sort_by(f64::total_cmp);
            let near_edge = sorted[2] - sorted[1] < 0.01 * sorted[2];
            let grazing = d.dot(n).abs() < 0.1;
            if near_edge || grazing {
                excused += 1;
                continue;
            }
            checked += 1;
            worst = worst.max(error);
            assert!(error < 2e-3, "pixel ({x}, {y}): rendered {rendered}, analytic {expected}, error {error}");
        }
    }
    eprintln!("{checked} pixels checked (worst error {worst:.2e}), {excused} excused at cube edges or grazing");
    assert!(checked > 10 * excused, "too few pixels checked: {checked} against {excused} excused");
}

/// Fresnel's equations at the points where they have simple values.
#[test]
fn fresnel_reference_values() {
    // Head on: ((n1 - n2) / (n1 + n2))^2, from either side.
    assert!((fresnel_dielectric(1.0, 1.0, 1.5) - 0.04).abs() < 1e-15);
    assert!((fresnel_dielectric(1.0, 1.5, 1.0) - 0.04).abs() < 1e-15);
    // Grazing: everything reflects.
    assert_eq!(fresnel_dielectric(0.0, 1.0, 1.5), 1.0);
    // Inside glass, beyond the critical angle asin(1 / 1.5), total internal reflection.
    let critical = (1.0f64 / 1.5).asin();
    for angle in [critical + 1e-9, critical + 0.1, 1.2, 1.5] {
        assert_eq!(fresnel_dielectric(angle.cos(), 1.5, 1.0), 1.0, "angle {angle}");
    }
    assert!(fresnel_dielectric((critical - 1e-3).cos(), 1.5, 1.0) < 1.0);
    // Brewster's angle atan(n): the p-polarised part vanishes and theta_i + theta_t = 90
    // degrees, so R = R_s / 2 = sin^2(theta_i - theta_t) / 2.
    let brewster = 1.5f64.atan();
    let theta_t = (brewster.sin() / 1.5).asin();
    let expected = 0.5 * (brewster - theta_t).sin().powi(2);
    assert!((fresnel_dielectric(brewster.cos(), 1.0, 1.5) - expected).abs() < 1e-15);
    // Reciprocity: the same reflectance for the reversed path.
    for angle in [0.1f64, 0.5, 0.9, 1.3] {
        let theta_t = (angle.sin() / 1.5).asin();
        let forward = fresnel_dielectric(angle.cos(), 1.0, 1.5);
        let back = fresnel_dielectric(theta_t.cos(), 1.5, 1.0);
        assert!((forward - back).abs() < 1e-14, "angle {angle}: {forward} vs {back}");
    }
    // Unphysical indices reflect everything instead of producing NaN.
    for (a, b) in [(0.0, 1.5), (-1.0, 1.5), (f64::NAN, 1.0), (1.0, f64::INFINITY)] {
        assert_eq!(fresnel_dielectric(0.7, a, b), 1.0);
    }
}

/// Snell's law, unit length, and `None` exactly where Fresnel reflects everything.
#[test]
fn refraction_obeys_snell() {
    let n = DVec3::Y;
    for angle in [0.0f64, 0.3, 0.8, 1.2, 1.55] {
        let d = DVec3::new(angle.sin(), -angle.cos(), 0.0);
        let t = refract_dir(d, n, 1.0 / 1.5).unwrap();
        assert!((t.length() - 1.0).abs() < 1e-15);
        assert!(t.y < 0.0);
        assert!((angle.sin() - 1.5 * t.x).abs() < 1e-15, "angle {angle}");
        let inside = refract_dir(d, n, 1.5);
        assert_eq!(inside.is_none(), fresnel_dielectric(angle.cos(), 1.5, 1.0) == 1.0, "angle {angle}");
    }
}

/// A glass slab of index 1 is invisible: glass with `ior = 1` reflects
/// nothing and bends nothing, so the scene behind it is seen unchanged.
#[test]
fn index_matched_glass_is_invisible() {
    let env = FaceColors::default();
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.2, 0.3, 4.0), Vec3::ZERO, 1.0));
    let cube = scene.add_mesh(Mesh::cube(1.5));
    scene.objects.push(Object { surface: Surface::Dielectric { ior: 1.0 }, ..Object::new(cube) });
    let settings = RenderSettings { background: Background::Environment, ..RenderSettings::new(48, 48) };
    let image = render(&scene, &settings, &env).unwrap();
    let rays = CameraRays::new(&scene.camera, 48, 48, None).unwrap();
    for y in 0..48 {
        for x in 0..48 {
            let (_, d) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
            let expected = env.radiance(d);
            let rendered = DVec3::from_array(image.pixel(x, y).map(f64::from));
            assert!((rendered - expected).abs().max_element() < 1e-5, "pixel ({x}, {y}): {rendered} vs {expected}");
        }
    }
    assert!(image.stats.secondary > 0);
}

/// A lit pixel is exactly the lighting model evaluated where the pixel's
/// ray meets the surface, in eye space, as the GPU shades it: checked on a
/// plane (whose interpolated normal is exact) against `Model::shade`.
#[test]
fn lit_pixels_are_the_model_at_the_ray_hit() {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.5, 2.0, 3.0), Vec3::ZERO, 1.3));
    let plane = scene.add_mesh(Mesh::plane(30.0, 30.0, 1));
    let material = Material::lecture_plastic(DVec3::new(0.7, 0.4, 0.2));
    scene.objects.push(Object { model: Model::SHINY, material, ..Object::new(plane) });
    scene.lights.push(WorldLight::point(Vec3::new(0.3, 1.5, 0.4), Vec3::new(1.0, 0.9, 0.8)));
    scene.lights.push(WorldLight::directional(Vec3::new(-1.0, 1.0, 0.5), Vec3::new(0.1, 0.2, 0.3)));
    scene.ambient = Vec3::splat(0.05);
    let (w, h) = (52, 40);
    let image = render(&scene, &RenderSettings::new(w, h), &lucent_reference::Uniform(DVec3::ZERO)).unwrap();
    let rays = CameraRays::new(&scene.camera, w, h, None).unwrap();
    let lights = scene.eye_lights().unwrap();
    let view = scene.camera.view().as_dmat4();
    let normal = view.transform_vector3(DVec3::Y);
    let mut hits = 0;
    for y in 0..h {
        for x in 0..w {
            let (o, d) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
            if d.y >= 0.0 {
                continue;
            }
            let p = view.transform_point3(o - d * (o.y / d.y));
            let expected = lucent_light::shiny(normal, p, &material, &lights);
            let rendered = DVec3::from_array(image.pixel(x, y).map(f64::from));
            let error = (rendered - expected).abs().max_element();
            assert!(error < 1e-5 * expected.max_element().max(1.0), "pixel ({x}, {y}): {rendered} vs {expected}");
            hits += 1;
        }
    }
    assert!(hits > w * h / 3);
}

/// The entry distance of the ray `o + t d` (t > 0) into the box `[lo, hi]`
/// and the axis of the face it enters through, or `None` where it misses.
fn ray_box(o: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> Option<(f64, usize)> {
    let (mut near, mut far, mut axis) = (0.0f64, f64::INFINITY, 3);
    for a in 0..3 {
        let (t0, t1) = ((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]);
        let (t0, t1) = (t0.min(t1), t0.max(t1));
        if t0 > near {
            (near, axis) = (t0, a);
        }
        far = far.min(t1);
    }
    (near <= far && far > 0.0).then_some((near, axis))
}

/// Whether the segment from `p` along `d` for `t_max` passes through the
/// box: `Some(true)` through the box shrunk by `margin`, `Some(false)` clear
/// of the box grown by it, `None` near its edges (not classified).
fn segment_blocked(p: DVec3, d: DVec3, t_max: f64, (lo, hi): (DVec3, DVec3), margin: f64) -> Option<bool> {
    let through = |m: f64| ray_box(p, d, lo + m, hi - m).is_some_and(|(t, _)| t < t_max);
    match (through(margin), through(-margin)) {
        (true, _) => Some(true),
        (false, false) => Some(false),
        _ => None,
    }
}

/// Two lights, the first the shadowing spot: a light keeps its identity
/// whatever else is occluded. A floor and a floating box straddling the
/// edge of the spot's square cone, lit by the spot (from straight above)
/// and a directional fill; every surface `Shadowed`. Each classified point
/// is `colour (ambient + spot + fill)`, where the spot's term is its
/// Lambert term inside its cone and unblocked (else 0) and the fill's is
/// its Lambert term unblocked (else 0). Checked on the floor in the spot's
/// shadow inside and outside the cone, lit, outside the cone, and on the
/// box face the spot is behind: there the fill alone must light it, not
/// the fill cut by the spot's cone.
#[test]
fn a_shadowed_spot_leaves_the_fill_light_whole() {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(7.0, 5.0, 6.0), Vec3::new(2.0, 0.0, 0.0), 1.0));
    let floor = scene.add_mesh(Mesh::plane(30.0, 30.0, 1));
    let cube = scene.add_mesh(Mesh::cube(1.0));
    let centre = DVec3::new(2.0, 1.0, 0.0);
    let (lo, hi) = (centre - 0.5, centre + 0.5);
    let colour = DVec3::new(0.8, 0.7, 0.6);
    let material = Material::matte(colour);
    scene.objects.push(Object::lit(floor, Mat4::IDENTITY, Model::SHADOWED, material));
    scene.objects.push(Object::lit(cube, Mat4::from_translation(centre.as_vec3()), Model::SHADOWED, material));
    let spot = DVec3::new(0.0, 4.0, 0.0);
    let (spot_colour, fill_colour) = (DVec3::new(1.0, 0.9, 0.8), DVec3::new(0.2, 0.3, 0.4));
    let to_fill = DVec3::new(1.0, 2.0, 0.5);
    scene.lights.push(WorldLight::point(spot.as_vec3(), spot_colour.as_vec3()));
    scene.lights.push(WorldLight::directional(to_fill.as_vec3(), fill_colour.as_vec3()));
    let ambient = 0.1;
    scene.ambient = Vec3::splat(ambient as f32);
    let half_fov = 30f64.to_radians();
    let projector = lucent_projector::Projector::perspective(
        spot.as_vec3(),
        Vec3::ZERO,
        Vec3::Z,
        (2.0 * half_fov) as f32,
        1.0,
        0.5,
        20.0,
    )
    .unwrap();
    scene.shadow = Some(lucent_scene::ShadowLight {
        projector,
        size: 1024,
        filter: lucent_scene::ShadowFilter::Hardware,
        bias: lucent_scene::ShadowBias::Constant(0.0),
        depth_test: true,
    });
    let (w, h) = (160, 120);
    let image = render(&scene, &RenderSettings::new(w, h), &lucent_reference::Uniform(DVec3::ZERO)).unwrap();
    let rays = CameraRays::new(&scene.camera, w, h, None).unwrap();
    let margin = 0.03;
    let tan = half_fov.tan();
    // (shadowed in the cone, shadowed outside it, lit, outside the cone, the spot behind)
    let mut counts = [0usize; 5];
    for y in 0..h {
        for x in 0..w {
            let (o, d) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
            // What the pixel sees: the box's +x face (the spot behind it), or the floor.
            let (p, n) = match (ray_box(o, d, lo - margin, hi + margin), ray_box(o, d, lo, hi)) {
                (Some(_), Some((t, 0))) if d.x < 0.0 => {
                    let p = o + d * t;
                    let inner = |a: usize| p[a] > lo[a] + margin && p[a] < hi[a] - margin;
                    if !(inner(1) && inner(2)) {
                        continue;
                    }
                    (DVec3::new(hi.x, p.y, p.z), DVec3::X)
                }
                (Some(_), _) => continue,
                (None, _) if d.y < 0.0 => (o - d * (o.y / d.y), DVec3::Y),
                (None, _) => continue,
            };
            // The floor ends 15 from the origin.
            if p.x.abs().max(p.z.abs()) > 14.0 {
                continue;
            }
            // The spot's cone: the square |x|, |z| <= (4 - y) tan(fov / 2).
            let reach = (spot.y - p.y) * tan;
            let side = p.x.abs().max(p.z.abs());
            if (side - reach).abs() < margin {
                continue;
            }
            let in_cone = side < reach;
            let to_spot = spot - p;
            let facing = to_spot.dot(n) > 0.0;
            let Some(spot_blocked) = (if facing {
                segment_blocked(p + n * (2.0 * margin), to_spot.normalize(), to_spot.length(), (lo, hi), margin)
            } else {
                Some(true)
            }) else {
                continue;
            };
            let Some(fill_blocked) =
                segment_blocked(p + n * (2.0 * margin), to_fill.normalize(), 1e9, (lo, hi), margin)
            else {
                continue;
            };
            let lambert = |l: DVec3| n.dot(l.normalize()).max(0.0);
            let spot_term = if in_cone && !spot_blocked { spot_colour * lambert(to_spot) } else { DVec3::ZERO };
            let fill_term = if fill_blocked { DVec3::ZERO } else { fill_colour * lambert(to_fill) };
            let expected = colour * (ambient + spot_term + fill_term);
            let rendered = DVec3::from_array(image.pixel(x, y).map(f64::from));
            let error = (rendered - expected).abs().max_element();
            let class = match (n == DVec3::X, facing && !spot_blocked, in_cone) {
                (true, _, _) => 4,
                (false, false, true) => 0,
                (false, false, false) => 1,
                (false, true, true) => 2,
                (false, true, false) => 3,
            };
            assert!(
                error < 1e-4,
                "pixel ({x}, {y}), class {class}, at {p}: rendered {rendered}, the closed form {expected}"
            );
            counts[class] += 1;
        }
    }
    eprintln!(
        "pixels checked (shadowed in the cone, shadowed outside, lit, outside the cone, spot behind): {counts:?}"
    );
    assert!(counts.iter().all(|&c| c >= 20), "every kind of point must be seen: {counts:?}");
}

/// The tracer shades with the normal map it is given: a plane whose map
/// tilts every normal by `a` towards its tangent, lit along the tilted
/// normal, is lit head on (`n' . l = 1`) wherever it is seen; with no map
/// (the flat texel) the same light meets the plane at `cos a`. Diffuse
/// only (no specular, no ambient), so each pixel is the albedo times that
/// cosine, exactly.
#[test]
fn a_normal_map_tilts_the_traced_normals() {
    use lucent_light::{ConstantTexture, NormalMapParams};
    use lucent_reference::{Prepared, Textures};
    let a = 0.6f64;
    let mut mesh = Mesh::plane(30.0, 30.0, 1);
    mesh.compute_tangents();
    let t = DVec3::from_array(mesh.vertices[0].tangent.map(f64::from)[..3].try_into().unwrap());
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.5, 2.0, 3.0), Vec3::ZERO, 1.3));
    let plane = scene.add_mesh(mesh);
    let color = DVec3::new(0.7, 0.4, 0.2);
    let material = Material::normal_mapped(color, DVec3::ZERO, 8.0, NormalMapParams::default()).unwrap();
    scene.objects.push(Object { model: Model::NORMAL_MAPPED, material, ..Object::new(plane) });
    let tilted = (a.sin() * t + a.cos() * DVec3::Y).normalize();
    scene.lights.push(WorldLight::directional(tilted.as_vec3(), Vec3::ONE));
    let (w, h) = (40, 32);
    let prepared = Prepared::new(&scene).unwrap();
    let env = lucent_reference::Uniform(DVec3::ZERO);
    let texel =
        ConstantTexture(DVec3::new(a.sin(), 0.0, a.cos()).mul_add(DVec3::splat(0.5), DVec3::splat(0.5)).extend(1.0));
    let mapped = prepared.render_with(&RenderSettings::new(w, h), &env, Textures { normal: &texel, ..Textures::NONE });
    let flat = prepared.render_with(&RenderSettings::new(w, h), &env, Textures::NONE);
    let (mapped, flat) = (mapped.unwrap(), flat.unwrap());
    let mut hits = 0;
    for y in 0..h {
        for x in 0..w {
            let [m, f] = [&mapped, &flat].map(|i| DVec3::from_array(i.pixel(x, y).map(f64::from)));
            if f == DVec3::ZERO {
                continue;
            }
            assert!((m - color).abs().max_element() < 1e-5, "pixel ({x}, {y}) with the map: {m}, not {color}");
            let lit = color * a.cos();
            assert!((f - lit).abs().max_element() < 1e-5, "pixel ({x}, {y}) without: {f}, not {lit}");
            hits += 1;
        }
    }
    assert!(hits > w * h / 3, "the plane fills a third of the frame: {hits} pixels");
}
