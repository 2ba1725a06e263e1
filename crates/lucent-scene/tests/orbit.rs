//! The orbit camera looks at its target from its distance, never flips
//! over the pole, and keeps its zoom in range.

use lucent_scene::Orbit;
use lucent_scene::glam::Vec3;

#[test]
fn the_orbit_looks_at_its_target_and_stays_off_the_poles() {
    let mut orbit = Orbit { target: Vec3::new(1.0, 0.5, -2.0), distance: 4.0, ..Orbit::default() };
    for (dx, dy) in [(0.0, 0.0), (120.0, -40.0), (-300.0, 10_000.0), (50.0, -20_000.0)] {
        orbit.drag(dx, dy);
        assert!(orbit.pitch.abs() < 89.5f32.to_radians(), "pitch {}", orbit.pitch);
        let camera = orbit.camera(1.5);
        let eye = camera.frame.origin;
        assert!(((eye - orbit.target).length() - orbit.distance).abs() < 1e-4);
        // The target lies straight ahead (-z of the eye frame).
        let ahead = camera.view().transform_point3(orbit.target);
        assert!(ahead.x.abs() < 1e-4 && ahead.y.abs() < 1e-4 && ahead.z < 0.0, "{ahead}");
        assert!(camera.lens.near > 0.0 && camera.lens.far > orbit.distance + 1.0);
    }
}

#[test]
fn zoom_is_clamped() {
    let mut orbit = Orbit::default();
    orbit.zoom(1000.0);
    assert_eq!(orbit.distance, 0.5);
    orbit.zoom(-1000.0);
    assert_eq!(orbit.distance, 100.0);
    // A non-finite scroll (a broken input device) leaves the view as it was.
    orbit.zoom(f32::NAN);
    orbit.zoom(f32::INFINITY);
    assert_eq!(orbit.distance, 100.0);
    orbit.drag(f32::NAN, f32::NAN);
    assert!(orbit.camera(1.0).view().is_finite());
}
