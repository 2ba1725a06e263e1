//! The CPU references: the lecture's shaders exactly, their extensions, and
//! finite output at every degenerate input.

use lucent_light::glam::{DVec3, DVec4};
use lucent_light::{
    Light, LightError, Lights, MAX_LIGHTS, Material, Model, ModelTextures, SurfacePoint, diffuse, phong,
    safe_normalize, safe_pow, shiny,
};
use proptest::prelude::*;
use std::fmt::Write;

/// A model at a point with only a normal, untextured.
fn shade(model: Model, n: DVec3, p: DVec3, m: &Material, lights: &Lights) -> DVec3 {
    model.shade(&SurfacePoint::new(p, n), m, lights, &ModelTextures::default())
}

fn white_point(p: DVec3) -> Lights {
    Lights::new(DVec3::ZERO, vec![Light::point(p, DVec3::ONE)]).unwrap()
}

/// The lecture's diffuse shader, transcribed literally.
fn lecture_diffuse(light: DVec3, color: DVec3, normal: DVec3, position: DVec3) -> DVec3 {
    let tolight = (light - position).normalize();
    let normal = normal.normalize();
    color * normal.dot(tolight).max(0.0)
}

/// The lecture's shiny shader, transcribed literally.
fn lecture_shiny(light: DVec3, color: DVec3, normal: DVec3, position: DVec3) -> DVec3 {
    let normal = normal.normalize();
    let view_dir = (-position).normalize();
    let light_dir = (light - position).normalize();
    let n_dot_l = normal.dot(light_dir);
    let reflection = (2.0 * normal * n_dot_l - light_dir).normalize();
    let r_dot_v = reflection.dot(view_dir).max(0.0);
    let specular = r_dot_v.powf(64.0);
    let diffuse = n_dot_l.max(0.0);
    color * (diffuse + 0.2) + DVec3::splat(0.4) * specular
}

fn v3(r: f64) -> impl Strategy<Value = DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    #[test]
    fn diffuse_is_the_lecture_shader(light in v3(10.0), color in (0.0..1.0, 0.0..1.0, 0.0..1.0), n in v3(1.0), p in v3(10.0)) {
        prop_assume!(n.length() > 1e-3 && (light - p).length() > 1e-3);
        let color = DVec3::new(color.0, color.1, color.2);
        let ours = diffuse(n, p, &Material::matte(color), &white_point(light));
        prop_assert!((ours - lecture_diffuse(light, color, n, p)).abs().max_element() < 1e-12);
    }

    #[test]
    fn shiny_is_the_lecture_shader(light in v3(10.0), color in (0.0..1.0, 0.0..1.0, 0.0..1.0), n in v3(1.0), p in v3(10.0)) {
        prop_assume!(n.length() > 1e-3 && (light - p).length() > 1e-3 && p.length() > 1e-3);
        let color = DVec3::new(color.0, color.1, color.2);
        let lights = Lights::new(DVec3::splat(0.2), vec![Light::point(light, DVec3::ONE)]).unwrap();
        let ours = shiny(n, p, &Material::lecture_plastic(color), &lights);
        prop_assert!((ours - lecture_shiny(light, color, n, p)).abs().max_element() < 1e-12);
    }

    #[test]
    fn lights_add_up(a in v3(10.0), b in v3(10.0), n in v3(1.0), p in v3(3.0)) {
        // Several lights are the sum of each alone (light is additive): what
        // each light adds to the unlit surface (which may reflect its
        // surroundings, as the thin film does) adds up.
        let m = Material::lecture_plastic(DVec3::new(0.8, 0.4, 0.2));
        let la = Light::point(a, DVec3::new(1.0, 0.5, 0.0));
        let lb = Light::directional(b, DVec3::new(0.0, 0.3, 1.0));
        for model in Model::ALL {
            let lit = |items: Vec<Light>| shade(model, n, p, &m, &Lights::new(DVec3::ZERO, items).unwrap());
            let unlit = lit(vec![]);
            let both = lit(vec![la, lb]) - unlit;
            let sum = (lit(vec![la]) - unlit) + (lit(vec![lb]) - unlit);
            prop_assert!((both - sum).abs().max_element() < 1e-12, "{model:?}");
        }
    }

    #[test]
    fn outputs_are_finite_and_non_negative(n in v3(1.0), p in v3(5.0), l in v3(5.0), e in 0.0..300.0f64) {
        let m = Material::new(DVec3::ONE, DVec3::ONE, e).unwrap();
        for lights in [white_point(l), Lights::new(DVec3::splat(0.1), vec![Light::directional(l, DVec3::ONE)]).unwrap()] {
            for model in Model::ALL {
                let c = shade(model, n, p, &m, &lights);
                prop_assert!(c.is_finite() && c.min_element() >= 0.0, "{model:?} gave {c}");
            }
        }
    }
}

#[test]
fn diffuse_ignores_the_view() {
    let m = Material::matte(DVec3::ONE);
    let lights = Lights::new(DVec3::ZERO, vec![Light::directional(DVec3::new(0.0, 1.0, 1.0), DVec3::ONE)]).unwrap();
    // The same surface point and normal seen from two eye positions (eye
    // space moves the point): Lambert does not change.
    let a = diffuse(DVec3::Y, DVec3::new(0.0, 0.0, -3.0), &m, &lights);
    let b = diffuse(DVec3::Y, DVec3::new(4.0, -2.0, -9.0), &m, &lights);
    assert_eq!(a, b);
}

#[test]
fn a_directional_light_does_not_depend_on_position() {
    let m = Material::matte(DVec3::ONE);
    let dir = Lights::new(DVec3::ZERO, vec![Light::directional(DVec3::new(1.0, 1.0, 0.0), DVec3::ONE)]).unwrap();
    let a = diffuse(DVec3::Y, DVec3::ZERO, &m, &dir);
    let b = diffuse(DVec3::Y, DVec3::new(100.0, 0.0, 50.0), &m, &dir);
    assert!((a - b).length() < 1e-15 && (a.x - 0.5f64.sqrt()).abs() < 1e-12);
}

#[test]
fn degenerate_inputs_give_finite_output() {
    let m = Material::lecture_plastic(DVec3::new(0.9, 0.3, 0.1));
    let ambient = DVec3::splat(0.2);
    let p = DVec3::new(0.0, 0.0, -2.0);
    let light_at = |pos| Lights::new(ambient, vec![Light::point(pos, DVec3::ONE)]).unwrap();
    let unlit = Lights::new(ambient, vec![]).unwrap();
    // A zero interpolated normal: no direct light from any direction (a
    // light behind the point included), only ambient.
    for model in Model::ALL {
        let ambient_only = shade(model, DVec3::ZERO, p, &m, &unlit);
        for light in [DVec3::new(0.0, 3.0, 0.0), DVec3::new(0.0, 0.0, -9.0), DVec3::new(2.0, -1.0, -1.0)] {
            let c = shade(model, DVec3::ZERO, p, &m, &light_at(light));
            assert_eq!(c, ambient_only, "{model:?}, zero normal, light at {light}");
        }
    }
    // The light exactly at the surface point: the direction is undefined, so
    // the light contributes nothing.
    for model in Model::ALL {
        let c = shade(model, DVec3::Z, p, &m, &light_at(p));
        assert_eq!(c, shade(model, DVec3::Z, p, &m, &unlit), "{model:?}, light on the surface");
    }
    // The eye exactly at the surface point (p = 0): no view vector.
    let c = shiny(DVec3::Z, DVec3::ZERO, &m, &light_at(DVec3::new(0.0, 0.0, 3.0)));
    assert!(c.is_finite());
    // Grazing view: v perpendicular to n.
    let graze = shiny(DVec3::Y, DVec3::new(0.0, 0.0, -2.0), &m, &light_at(DVec3::new(0.0, 1.0, 0.0)));
    assert!(graze.is_finite() && graze.min_element() >= 0.0);
    // pow(0, 0): exponent 0 makes the highlight 1 everywhere, also where the
    // bounce vector points away (r.v clamped to 0).
    assert_eq!(safe_pow(0.0, 0.0), 1.0);
    assert_eq!(safe_pow(0.0, 64.0), 0.0);
    assert_eq!(safe_pow(-0.5, 3.0), 0.0);
    assert_eq!(phong(DVec3::Z, DVec3::Z, -DVec3::Z, 0.0), 1.0);
    assert!(safe_normalize(DVec3::splat(1e-200)).is_finite());
    assert_eq!(safe_normalize(DVec3::ZERO), DVec3::ZERO);
}

#[test]
fn bad_parameters_are_rejected() {
    let too_many = vec![Light::point(DVec3::ZERO, DVec3::ONE); MAX_LIGHTS + 1];
    let errors = [
        Lights::new(DVec3::ZERO, too_many).unwrap_err(),
        Material::new(DVec3::ONE, DVec3::ONE, -1.0).unwrap_err(),
        Material::new(DVec3::ONE, DVec3::ONE, f64::INFINITY).unwrap_err(),
        Material::new(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::ONE, 8.0).unwrap_err(),
        Lights::new(DVec3::ZERO, vec![Light::point(DVec3::new(0.0, f64::INFINITY, 0.0), DVec3::ONE)]).unwrap_err(),
    ];
    assert!(matches!(errors[0], LightError::TooManyLights { count: 9, max: 8 }));
    insta::assert_snapshot!(errors.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"));
}

#[test]
fn reference_values() {
    // Fixed inputs, printed to 9 digits: a change in any model shows here.
    let m = Material::lecture_plastic(DVec3::new(0.8, 0.2, 0.1));
    let lights = Lights::new(
        DVec3::splat(0.2),
        vec![
            Light::point(DVec3::new(2.0, 3.0, 1.0), DVec3::ONE),
            Light::directional(DVec3::new(-1.0, 0.5, 1.0), DVec3::new(0.2, 0.2, 0.6)),
        ],
    )
    .unwrap();
    let mut s = String::new();
    for (n, p) in [
        (DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 0.0, -4.0)),
        // On the highlight: n halfway between the first light and the eye.
        (((DVec3::new(2.0, 3.0, 5.0).normalize() + DVec3::Z) / 2.0), DVec3::new(0.0, 0.0, -4.0)),
        (DVec3::new(-0.7, 0.1, 0.7), DVec3::new(-0.7, 0.1, -3.3)),
        (DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, -1.0, -4.0)),
    ] {
        let d = diffuse(n, p, &m, &lights);
        let sh = shiny(n, p, &m, &lights);
        writeln!(s, "n={n:.2} p={p:.2}\n  diffuse={d:.9}\n  shiny  ={sh:.9}").unwrap();
    }
    insta::assert_snapshot!(s);
}

/// `Lights::towards` gives each light's `Light::to_light`, bit for bit,
/// though a directional light's direction is worked out once: for points
/// anywhere (negative zeros, huge, NaN and infinite ones included) and for
/// directional lights with and without a zero component, whose sign in
/// `xyz - p * 0` depends on the point.
#[test]
fn lights_towards_a_point_are_to_light_bit_for_bit() {
    let lights = Lights::new(
        DVec3::ZERO,
        vec![
            Light { position: DVec4::new(1.0, 2.0, -3.0, 0.0), color: DVec3::ONE },
            Light { position: DVec4::new(0.0, 1.0, -1.0, 0.0), color: DVec3::ONE },
            Light { position: DVec4::new(-0.0, 0.0, 2.0, 0.0), color: DVec3::ONE },
            Light::point(DVec3::new(1.0, 2.0, 3.0), DVec3::ONE),
            Light { position: DVec4::new(2.0, 4.0, 6.0, 2.0), color: DVec3::ONE },
        ],
    )
    .unwrap();
    let points = [
        DVec3::ZERO,
        DVec3::new(-0.0, 1.0, -0.0),
        DVec3::new(0.3, -2.0, 5.0),
        DVec3::splat(1e300),
        DVec3::new(f64::NAN, 0.0, 1.0),
        DVec3::new(0.0, f64::INFINITY, 1.0),
    ];
    let bits = |v: DVec3| v.to_array().map(f64::to_bits);
    for p in points {
        let towards: Vec<_> = lights.towards(p).map(|(_, d)| bits(d)).collect();
        let each: Vec<_> = lights.items().iter().map(|l| bits(l.to_light(p))).collect();
        assert_eq!(towards, each, "at {p}");
    }
}
