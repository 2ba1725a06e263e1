//! The environment-mapped models (mirror, skybox, glass, dispersion) on the
//! CPU: the lecture's e-map shader transcribed, the frame change from eye to
//! world space (and what the lecture's eye-space lookup gets wrong once the
//! camera turns), glass at index 1 and under total internal reflection,
//! dispersion that keeps an achromatic environment achromatic, and finite
//! output everywhere. Their WGSL validates and keeps the CPU names and
//! argument order.

use lucent_light::glam::{DMat3, DQuat, DVec3, DVec4};
use lucent_light::{
    CubeSampler, DispersionMethod, DispersionParams, EnvironmentFrame, GlassFresnel, Lights, Material, Model,
    ModelTextures, Slots, SplitMix64, SurfacePoint, bounce, dispersion, dispersion_cauchy, dispersion_eta, glass,
    mirror,
    optics::{fresnel_dielectric, fresnel_schlick, refract_dir},
    safe_normalize, skybox, wgsl,
};
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// A cube map given by a function of the (normalised) world direction.
struct FnCube<F: Fn(DVec3) -> DVec3>(F);

impl<F: Fn(DVec3) -> DVec3> CubeSampler for FnCube<F> {
    fn sample_dir(&self, dir: DVec3) -> DVec4 {
        (self.0)(dir.normalize_or_zero()).extend(1.0)
    }
}

/// Encodes the direction itself: (d + 1) / 2.
fn direction_cube() -> FnCube<impl Fn(DVec3) -> DVec3> {
    FnCube(|d: DVec3| (d + DVec3::ONE) * 0.5)
}

/// What a colour of [`direction_cube`] says the direction was.
fn decoded(c: DVec3) -> DVec3 {
    c * 2.0 - DVec3::ONE
}

fn lights_with(environment: DMat3) -> Lights {
    let mut l = Lights::new(DVec3::ZERO, vec![]).unwrap();
    l.environment = environment;
    l
}

fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

/// The lecture's e-map shader, line by line: `reflect(w, n) = -w + n *
/// (dot(w, n) * 2)` of the normalised view vector, then `textureCube` with
/// the eye-space result.
fn lecture_emap(normal: DVec3, position: DVec3, cube: &dyn CubeSampler) -> DVec3 {
    let reflect = |w: DVec3, n: DVec3| -w + n * (w.dot(n) * 2.0);
    let n = normal.normalize();
    let reflected = reflect((-position).normalize(), n);
    cube.sample_dir(reflected).truncate()
}

#[test]
fn the_mirror_is_the_lecture_e_map_shader_when_the_camera_is_not_turned() {
    let cube = direction_cube();
    let mut rng = SplitMix64(11);
    for _ in 0..2000 {
        let n = rng.vec3(1.0) * rng.range(0.1, 3.0);
        let p = rng.vec3(3.0) - DVec3::new(0.0, 0.0, 4.0);
        let lecture = lecture_emap(n, p, &cube);
        let white = Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap();
        let eye = Material::mirror(DVec3::ONE, EnvironmentFrame::Eye).unwrap();
        // An unturned camera: eye and world directions coincide.
        assert!(close(mirror(n, p, &white, &lights_with(DMat3::IDENTITY), &cube), lecture, 1e-12));
        // The eye-frame option is the lecture's shader for any camera.
        let turned = lights_with(DMat3::from_quat(DQuat::from_rotation_y(1.0)));
        assert!(close(mirror(n, p, &eye, &turned, &cube), lecture, 1e-12));
    }
}

/// A world-space mirror point seen by two cameras: the reflected world
/// direction is a property of the world, so it must not depend on where the
/// camera is or how it is turned. With the frame change it does not; with
/// the lecture's eye-space lookup it is right only for the unturned camera.
#[test]
fn the_frame_change_makes_the_reflection_independent_of_the_camera() {
    let cube = direction_cube();
    let p_world = DVec3::new(0.3, 0.2, -0.1);
    let n_world = DVec3::new(0.2, 1.0, 0.4).normalize();
    let cameras = [
        (DQuat::IDENTITY, DVec3::new(0.5, 2.0, 4.0)),
        (DQuat::from_rotation_y(2.0) * DQuat::from_rotation_x(-0.4), DVec3::new(3.0, 2.5, 2.0)),
        (DQuat::from_euler(lucent_light::glam::EulerRot::YXZ, -2.0, 0.3, 0.2), DVec3::new(-3.0, 1.0, -2.0)),
    ];
    let correct = Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap();
    let lecture = Material::mirror(DVec3::ONE, EnvironmentFrame::Eye).unwrap();
    let mut eye_errors = Vec::new();
    for (rotation, origin) in cameras {
        // World -> eye for points and directions; the eye -> world rotation
        // is what Scene::eye_lights puts in Lights::environment.
        let to_eye = |w: DVec3| rotation.inverse() * (w - origin);
        let p = to_eye(p_world);
        let n = rotation.inverse() * n_world;
        let lights = lights_with(DMat3::from_quat(rotation));
        // The truth, computed in world space.
        let expected = bounce((origin - p_world).normalize(), n_world);
        let got = decoded(mirror(n, p, &correct, &lights, &cube));
        assert!(close(got, expected, 1e-12), "world frame: {got} vs {expected}");
        let eye = decoded(mirror(n, p, &lecture, &lights, &cube));
        eye_errors.push((eye - expected).length());
    }
    assert!(eye_errors[0] < 1e-12, "unturned camera: the lecture's lookup is right");
    assert!(eye_errors[1] > 0.3 && eye_errors[2] > 0.3, "turned cameras: the lookup is wrong ({eye_errors:?})");
}

#[test]
fn the_skybox_looks_along_the_view_ray_in_the_world() {
    let cube = direction_cube();
    let q = DQuat::from_rotation_y(0.7);
    let lights = lights_with(DMat3::from_quat(q));
    let m = Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap();
    let p = DVec3::new(1.0, 2.0, -20.0);
    assert!(close(decoded(skybox(p, &m, &lights, &cube)), q * p.normalize(), 1e-12));
    // The mirror with a zero normal sees the skybox behind it: B(v) = -v.
    assert!(close(mirror(DVec3::ZERO, p, &m, &lights, &cube), skybox(p, &m, &lights, &cube), 1e-12));
    // The eye on the surface has no view vector: it looks along the eye's -z.
    assert!(close(decoded(skybox(DVec3::ZERO, &m, &lights, &cube)), q * DVec3::NEG_Z, 1e-12));
}

#[test]
fn glass_of_index_one_is_invisible_and_reflects_totally_beyond_the_critical_angle() {
    let cube = direction_cube();
    let mut rng = SplitMix64(5);
    let q = DQuat::from_rotation_x(0.5) * DQuat::from_rotation_z(-1.2);
    let lights = lights_with(DMat3::from_quat(q));
    for _ in 0..2000 {
        let n = rng.vec3(1.0);
        let p = rng.vec3(3.0) - DVec3::new(0.0, 0.0, 4.0);
        let v = safe_normalize(-p);
        if n.dot(v) <= 1e-9 {
            continue;
        }
        // Index 1: the environment straight through, -v.
        let clear = Material::glass(DVec3::ONE, 1.0, GlassFresnel::Exact).unwrap();
        let through = decoded(glass(n, p, &clear, &lights, &cube));
        assert!(close(through, q * -v, 1e-12), "{through} vs {}", q * -v);
        // Index 0.6 (a bubble seen from denser surroundings, or glass seen
        // from inside): beyond asin(0.6) everything is reflected.
        let cos = safe_normalize(n).dot(v);
        for method in [GlassFresnel::Exact, GlassFresnel::Schlick] {
            let bubble = Material::glass(DVec3::new(0.2, 0.5, 0.9), 0.6, method).unwrap();
            let c = glass(n, p, &bubble, &lights, &cube);
            if cos < 0.8 - 1e-9 {
                let reflected = cube.sample_dir(q * bounce(v, safe_normalize(n))).truncate();
                assert!(close(c, reflected, 1e-12), "cos {cos}: TIR must reflect everything");
            }
        }
    }
}

#[test]
fn glass_mixes_by_the_chosen_fresnel_term() {
    // A two-colour environment: the upper half (world y > 0) white, the rest black.
    let cube = FnCube(|d: DVec3| if d.y > 0.0 { DVec3::ONE } else { DVec3::ZERO });
    let lights = lights_with(DMat3::IDENTITY);
    // Looking straight down onto a horizontal surface: the reflection goes
    // up (white), the refraction down (black), so the colour is F itself.
    let p = DVec3::new(0.0, -3.0, 0.0);
    let angle = 0.6f64; // tilt the normal so that the incidence is oblique
    let n = DVec3::new(angle.sin(), angle.cos(), 0.0);
    let cos = n.dot(safe_normalize(-p));
    for ior in [1.1, 1.33, 1.5, 2.4] {
        let exact = glass(n, p, &Material::glass(DVec3::ONE, ior, GlassFresnel::Exact).unwrap(), &lights, &cube);
        let schlick = glass(n, p, &Material::glass(DVec3::ONE, ior, GlassFresnel::Schlick).unwrap(), &lights, &cube);
        assert!(close(exact, DVec3::splat(fresnel_dielectric(cos, 1.0, ior)), 1e-12));
        assert!(close(schlick, DVec3::splat(fresnel_schlick(cos, 1.0, ior)), 1e-12));
    }
    // A uniform environment and clear glass: reflection and refraction add to it.
    let grey = FnCube(|_| DVec3::splat(0.37));
    for ior in [0.5, 1.0, 1.5, 2.5] {
        for method in [GlassFresnel::Exact, GlassFresnel::Schlick] {
            let c = glass(n, p, &Material::glass(DVec3::ONE, ior, method).unwrap(), &lights, &grey);
            assert!(close(c, DVec3::splat(0.37), 1e-12), "ior {ior}: {c}");
        }
    }
}

#[test]
fn the_cauchy_fit_recovers_a_cauchy_index_and_is_flat_for_equal_ratios() {
    let flat = dispersion_cauchy(DVec3::splat(0.8));
    assert!((flat.x - 1.25).abs() < 1e-12 && flat.y.abs() < 1e-12);
    // Crown glass: A = 1.5046, B = 0.00420 µm².
    let index = |l_nm: f64| 1.5046 + 0.00420 / (l_nm * 1e-3).powi(2);
    let eta = DVec3::new(1.0 / index(650.0), 1.0 / index(510.0), 1.0 / index(475.0));
    let fit = dispersion_cauchy(eta);
    assert!((fit.x - 1.5046).abs() < 1e-9 && (fit.y - 0.0042).abs() < 1e-9, "{fit}");
    assert!((dispersion_eta(589.0, fit) - 1.0 / index(589.0)).abs() < 1e-9);
    // The original's ratios: red bends most (index 1.54), blue least (1.45).
    let original = dispersion_cauchy(DVec3::new(0.65, 0.67, 0.69));
    assert!(original.y < 0.0, "the original's ratios make the index rise with wavelength");
    assert!(dispersion_eta(700.0, original) < dispersion_eta(400.0, original));
}

#[test]
fn dispersion_keeps_an_achromatic_environment_achromatic() {
    let lights = lights_with(DMat3::from_quat(DQuat::from_rotation_y(0.3)));
    let mut rng = SplitMix64(9);
    let grey = FnCube(|_| DVec3::splat(0.6));
    // Grey that changes with direction: only the dispersion can colour it.
    let varying = FnCube(|d: DVec3| DVec3::splat(0.5 + 0.4 * (3.0 * d.x).sin() * d.y));
    for _ in 0..500 {
        let n = rng.vec3(1.0);
        let p = rng.vec3(2.0) - DVec3::new(0.0, 0.0, 4.0);
        let power = rng.range(0.0, 8.0);
        let spectral = [1, 3, 4, 8, 16, 64, 128].map(|wavelengths| DispersionMethod::Spectral { wavelengths });
        for method in [DispersionMethod::Rgb].into_iter().chain(spectral) {
            let m = dispersive(DVec3::new(0.65, 0.67, 0.69), power, method);
            let c = dispersion(n, p, &m, &lights, &grey);
            assert!(close(c, DVec3::splat(0.6), 1e-12), "{method:?}: uniform grey gave {c}");
            // No dispersion (three equal ratios): every wavelength sees the same grey.
            let m = dispersive(DVec3::splat(0.7), power, method);
            let c = dispersion(n, p, &m, &lights, &varying);
            assert!((c.max_element() - c.min_element()) < 1e-12, "{method:?}: equal ratios gave {c}");
        }
    }
}

#[test]
fn dispersion_per_channel_refracts_each_channel_with_its_ratio() {
    let cube = direction_cube();
    let lights = lights_with(DMat3::IDENTITY);
    let n = DVec3::new(0.3, 0.2, 1.0);
    let p = DVec3::new(0.5, -0.4, -3.0);
    let eta = DVec3::new(0.65, 0.67, 0.69);
    // Fresnel power so large that F = (1 - n.v)^p is 0: refraction only.
    let m = dispersive(eta, 500.0, DispersionMethod::Rgb);
    let c = dispersion(n, p, &m, &lights, &cube);
    let v = safe_normalize(-p);
    let t = |e: f64| (refract_dir(-v, n, e).unwrap().normalize() + DVec3::ONE) * 0.5;
    assert!(close(c, DVec3::new(t(eta.x).x, t(eta.y).y, t(eta.z).z), 1e-12));
    // Power 0: F = 1, the reflection only.
    let m = dispersive(eta, 0.0, DispersionMethod::Rgb);
    let r = (bounce(v, safe_normalize(n)) + DVec3::ONE) * 0.5;
    assert!(close(dispersion(n, p, &m, &lights, &cube), r, 1e-12));
}

#[test]
fn the_spectral_sum_converges_and_three_channels_differ_from_it() {
    // A sharp white-over-black edge seen through the glass: dispersion fans
    // it into a spectrum. The error is averaged over edges placed across the
    // fan, since a single step converges erratically.
    let lights = lights_with(DMat3::IDENTITY);
    let (n, p) = (DVec3::new(0.6, 0.0, 1.0), DVec3::new(0.0, 0.0, -3.0));
    let eta = DVec3::new(0.65, 0.67, 0.69);
    let cauchy = dispersion_cauchy(eta);
    let x = |l: f64| refract_dir(-safe_normalize(-p), n, dispersion_eta(l, cauchy)).unwrap().normalize().x;
    let (lo, hi) = (x(400.0).min(x(700.0)), x(400.0).max(x(700.0)));
    let (mut e8, mut e64, mut rgb, mut colour) = (0.0, 0.0, 0.0, 0.0f64);
    for i in 0..40 {
        let middle = lo + (hi - lo) * (i as f64 + 0.5) / 40.0;
        let edge = FnCube(move |d: DVec3| if d.x > middle { DVec3::ONE } else { DVec3::splat(0.02) });
        let at = |method| dispersion(n, p, &dispersive(eta, 500.0, method), &lights, &edge);
        let spectral = |wavelengths| at(DispersionMethod::Spectral { wavelengths });
        let reference = spectral(128);
        e64 += (spectral(64) - reference).abs().max_element() / 40.0;
        e8 += (spectral(8) - reference).abs().max_element() / 40.0;
        rgb += (at(DispersionMethod::Rgb) - reference).abs().max_element() / 40.0;
        colour = colour.max(reference.max_element() - reference.min_element());
    }
    assert!(e8 > 1e-3 && e64 < 0.5 * e8, "64 wavelengths ({e64}) not better than 8 ({e8})");
    // The spectrum is coloured; three channels give other colours.
    assert!(colour > 0.1 && rgb > 1e-2, "colour {colour}, rgb error {rgb}");
}

/// Every input (degenerate ones included) gives a finite, non-negative colour.
#[test]
fn environment_models_are_finite_everywhere() {
    let cube = direction_cube();
    let mut rng = SplitMix64(77);
    let models = [Model::MIRROR, Model::GLASS, Model::DISPERSION, Model::SKYBOX];
    let textures = ModelTextures { environment: &cube, ..ModelTextures::default() };
    let specials = [DVec3::ZERO, DVec3::splat(1e-20), DVec3::Z, DVec3::Y, DVec3::new(0.0, 0.0, 1e-30)];
    for i in 0..3000 {
        let normal = if i % 7 == 0 { specials[i % 5] } else { rng.vec3(1.0) * rng.range(0.0, 3.0) };
        let position = if i % 11 == 0 { specials[(i / 11) % 5] } else { rng.vec3(3.0) - DVec3::new(0.0, 0.0, 3.0) };
        let params = DVec4::new(rng.range(-1.0, 3.0), rng.range(-1.0, 3.0), rng.range(0.0, 1.5), rng.range(-1.0, 12.0));
        // Raw slots: every code and count, those no parameter type makes included.
        let slots = Slots { reals: params, codes: [(i % 3) as u32, (i % 130) as u32, 0, 0] };
        let material = Material::default().with(slots).unwrap();
        let q = DQuat::from_axis_angle(safe_normalize(rng.vec3(1.0) + DVec3::X * 1e-3), rng.range(-3.2, 3.2));
        let lights = lights_with(DMat3::from_quat(q));
        let s = SurfacePoint::new(position, normal);
        for model in models {
            let c = model.shade(&s, &material, &lights, &textures);
            assert!(c.is_finite() && c.min_element() >= 0.0, "{model:?}: {c} at {s:?}, {material:?}");
        }
    }
}

/// Untinted dispersive glass of ratios `eta` and Fresnel power `power`.
fn dispersive(eta: DVec3, power: f64, method: DispersionMethod) -> Material {
    Material::dispersion(DVec3::ONE, DispersionParams { eta, fresnel_power: power, method }).unwrap()
}

fn validate(name: &str, source: &str) -> naga::Module {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
    module
}

#[test]
fn environment_wgsl_validates_on_its_prerequisites() {
    let mirror = [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::MIRROR];
    let glass = [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::MIRROR, wgsl::GLASS];
    let dispersion = [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::CIE, wgsl::MIRROR, wgsl::DISPERSION];
    validate("mirror", &mirror.join("\n"));
    validate("glass", &glass.join("\n"));
    validate("dispersion", &dispersion.join("\n"));
    validate("all models", &[wgsl::all_models().as_str(), wgsl::PRIVATE_LIGHTS].join("\n"));
}

/// `(name, argument names)` of every `fn` declared at the start of a line
/// (or after `pub `) in a Rust source.
fn rust_functions(source: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    for line in source.lines() {
        let Some(rest) = line.strip_prefix("pub fn ").or_else(|| line.strip_prefix("fn ")) else { continue };
        let Some(open) = rest.find('(') else { continue };
        let name = rest[..open].trim().to_string();
        // Arguments may continue on the following lines: read up to the ')'.
        let from = source.find(line).unwrap() + line.find('(').unwrap() + 1;
        let close = source[from..].find(')').unwrap() + from;
        let args = source[from..close]
            .split(',')
            .filter_map(|a| a.split(':').next())
            .map(|a| a.trim().to_string())
            .filter(|a| !a.is_empty())
            .collect();
        out.push((name, args));
    }
    out
}

#[test]
fn environment_wgsl_keeps_its_twins_names_and_arguments() {
    let source =
        [wgsl::COMMON, wgsl::PRIVATE_LIGHTS, wgsl::FRESNEL, wgsl::CIE, wgsl::MIRROR, wgsl::GLASS, wgsl::DISPERSION]
            .join("\n");
    let module = validate("environment", &source);
    let rust: Vec<(String, Vec<String>)> =
        [include_str!("../src/mirror.rs"), include_str!("../src/glass.rs"), include_str!("../src/dispersion.rs")]
            .iter()
            .flat_map(|s| rust_functions(s))
            .collect();
    let mut checked = 0;
    for (name, args) in &rust {
        let f = module
            .functions
            .iter()
            .find(|(_, f)| f.name.as_deref() == Some(name))
            .unwrap_or_else(|| panic!("no WGSL twin of {name}"))
            .1;
        let wargs: Vec<String> = f.arguments.iter().map(|a| a.name.clone().unwrap_or_default()).collect();
        // The cube map and its sampler where the CPU takes a CubeSampler;
        // `lights` is read in place from module scope in WGSL (see common.wgsl).
        let expected: Vec<String> = args
            .iter()
            .filter(|a| *a != "lights")
            .flat_map(|a| if a == "env" { vec!["env".to_string(), "env_sampler".to_string()] } else { vec![a.clone()] })
            .collect();
        assert_eq!(wargs, expected, "{name}: WGSL arguments differ from the CPU twin's");
        checked += 1;
    }
    assert!(checked >= 11, "only {checked} twins found");
    for own in [wgsl::MIRROR, wgsl::GLASS, wgsl::DISPERSION] {
        for name in own.lines().filter_map(|l| l.strip_prefix("fn ")).filter_map(|l| l.split('(').next()) {
            assert!(rust.iter().any(|(n, _)| n == name), "WGSL function {name} has no CPU twin");
        }
    }
}
