//! Values with invariants cannot be stored invalid: the ambient light is
//! set through a check, and a material whose public fields were set
//! directly is caught by `Material::validate`, which the renderers call.

use lucent_light::{GlassFresnel, GlassParams, LightError, Lights, Material, Slots, glam::DVec3, glam::DVec4};

#[test]
fn the_ambient_light_is_checked_wherever_it_is_set() {
    assert!(Lights::new(DVec3::new(f64::NAN, 0.0, 0.0), vec![]).is_err());
    let mut lights = Lights::new(DVec3::splat(0.2), vec![]).unwrap();
    let e = lights.set_ambient(DVec3::new(0.0, f64::INFINITY, 0.0)).unwrap_err();
    assert!(matches!(e, LightError::NonFinite { what: "ambient", .. }), "{e}");
    assert_eq!(lights.ambient(), DVec3::splat(0.2), "a refused value leaves the old one");
    lights.set_ambient(DVec3::splat(0.5)).unwrap();
    assert_eq!(lights.ambient(), DVec3::splat(0.5));
}

#[test]
fn a_material_set_field_by_field_is_validated() {
    let good = Material::lecture_plastic(DVec3::ONE);
    good.validate().unwrap();
    let set = |f: fn(&mut Material)| {
        let mut m = good;
        f(&mut m);
        m
    };
    let cases = [
        ("colour", set(|m| m.color = DVec3::new(f64::NAN, 0.0, 0.0))),
        ("specular", set(|m| m.specular = DVec3::splat(f64::INFINITY))),
        ("exponent -1", set(|m| m.exponent = -1.0)),
        ("exponent NaN", set(|m| m.exponent = f64::NAN)),
    ];
    for (what, m) in cases {
        let e = m.validate().expect_err(what);
        assert!(!e.to_string().is_empty(), "{what}");
    }
    // Parameters are checked where they are given: a material never holds
    // non-finite ones.
    let nan = Slots { reals: DVec4::new(0.0, f64::NAN, 0.0, 0.0), codes: [0; 4] };
    let e = good.with(nan).expect_err("NaN params");
    assert!(e.to_string().contains("material params"), "{e}");
    let e = good.with(GlassParams { ior: f64::INFINITY, fresnel: GlassFresnel::Exact }).expect_err("infinite index");
    assert!(e.to_string().contains("material params"), "{e}");
}
