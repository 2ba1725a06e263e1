//! Values with invariants cannot be stored invalid: the ambient light is
//! set through a check, and a material whose public fields were set
//! directly is caught by `Material::validate`, which the renderers call.

use lucent_light::{LightError, Lights, Material, glam::DVec3, glam::DVec4};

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
    let cases = [
        ("colour", Material { color: DVec3::new(f64::NAN, 0.0, 0.0), ..good }),
        ("specular", Material { specular: DVec3::splat(f64::INFINITY), ..good }),
        ("params", Material { params: DVec4::new(0.0, f64::NAN, 0.0, 0.0), ..good }),
        ("exponent -1", Material { exponent: -1.0, ..good }),
        ("exponent NaN", Material { exponent: f64::NAN, ..good }),
    ];
    for (what, m) in cases {
        let e = m.validate().expect_err(what);
        assert!(!e.to_string().is_empty(), "{what}");
    }
}
