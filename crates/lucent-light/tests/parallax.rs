//! Parallax correction of cube-map lookups against a box proxy.

use lucent_light::glam::{DMat3, DVec3};
use lucent_light::{EnvironmentProxy, Lights, parallax_direction};

fn lights(proxy: Option<EnvironmentProxy>, turn: f64, eye: DVec3) -> Lights {
    let mut l = Lights::new(DVec3::ZERO, vec![]).unwrap();
    l.environment = DMat3::from_rotation_y(turn);
    l.eye_world = eye;
    l.proxy = proxy;
    l
}

#[test]
fn from_the_probe_itself_nothing_changes() {
    let proxy = EnvironmentProxy { min: DVec3::splat(-2.0), max: DVec3::splat(3.0), probe: DVec3::new(0.5, 0.2, -0.3) };
    let l = lights(Some(proxy), 0.7, DVec3::new(1.0, 0.0, 4.0));
    // The eye-space point whose world position is the probe.
    let p_eye = l.environment.transpose() * (proxy.probe - l.eye_world);
    for dir in [DVec3::X, DVec3::new(0.3, -0.8, 0.5).normalize(), DVec3::NEG_Z] {
        let d = parallax_direction(p_eye, dir, &l);
        assert!((d - dir).length() < 1e-12, "{dir} -> {d}");
    }
}

#[test]
fn away_from_the_probe_the_lookup_aims_at_the_wall_the_ray_reaches() {
    let proxy = EnvironmentProxy { min: DVec3::splat(-4.0), max: DVec3::splat(4.0), probe: DVec3::ZERO };
    let l = lights(Some(proxy), 0.0, DVec3::ZERO);
    // From (2, 0, 0) along +x the ray meets the wall x = 4 at (4, 0, 0):
    // the probe sees that point along +x too. Along +y it meets y = 4 at
    // (2, 4, 0), which the probe sees along (2, 4, 0).
    let p = DVec3::new(2.0, 0.0, 0.0);
    assert!((parallax_direction(p, DVec3::X, &l) - DVec3::X).length() < 1e-12);
    let d = parallax_direction(p, DVec3::Y, &l);
    assert!((d - DVec3::new(2.0, 4.0, 0.0).normalize()).length() < 1e-12, "{d}");
}

#[test]
fn outside_the_box_or_without_one_the_lookup_is_plain() {
    let dir = DVec3::new(0.2, 0.9, -0.3).normalize();
    let proxy = EnvironmentProxy { min: DVec3::splat(-1.0), max: DVec3::splat(1.0), probe: DVec3::ZERO };
    let outside = lights(Some(proxy), 0.0, DVec3::new(5.0, 0.0, 0.0));
    assert_eq!(parallax_direction(DVec3::ZERO, dir, &outside), dir);
    assert_eq!(parallax_direction(DVec3::ZERO, dir, &lights(None, 0.3, DVec3::ZERO)), dir);
    // Degenerate: a zero direction and a flat box stay finite.
    let flat = EnvironmentProxy { min: DVec3::ZERO, max: DVec3::new(1.0, 0.0, 1.0), probe: DVec3::ZERO };
    assert!(parallax_direction(DVec3::ZERO, DVec3::ZERO, &lights(Some(flat), 0.0, DVec3::ZERO)).is_finite());
    assert!(parallax_direction(DVec3::ZERO, DVec3::Y, &lights(Some(flat), 0.0, DVec3::ZERO)).is_finite());
}
