//! The thin lens: its circle of confusion at fixed depths (snapshot), the
//! limits (zero on the focal plane, A / F at infinity, unbounded towards
//! the lens, none behind it), the lens lucent-reference traces, and every
//! bad parameter refused by name.

use lucent_scene::glam::Vec2;
use lucent_scene::{ThinLens, circle_of_confusion, concentric_disk};
use std::fmt::Write;

#[test]
fn circle_of_confusion_at_fixed_depths() {
    let lens = ThinLens::new(50.0, 1.2, 1.4).unwrap();
    let mut s = String::new();
    writeln!(s, "aperture radius {:.6} m, fov {:.4} deg", lens.aperture_radius(), lens.fov_y().to_degrees()).unwrap();
    for depth in [0.1, 0.5, 0.8, 1.0, 1.2, 1.5, 2.0, 5.0, 100.0, 1e9] {
        writeln!(s, "depth {depth}: {:.4} px at 512", lens.circle_of_confusion(depth, 512)).unwrap();
    }
    insta::assert_snapshot!(s);
}

#[test]
fn the_limits_hold() {
    let lens = ThinLens::new(85.0, 2.0, 2.0).unwrap();
    assert_eq!(lens.circle_of_confusion(2.0, 512), 0.0);
    // Far away the circle tends to A / F times the pixel scale, from below.
    let limit = lens.coc_scale(512);
    let far = lens.circle_of_confusion(1e12, 512);
    assert!(far < limit && (limit - far) / limit < 1e-9, "{far} {limit}");
    // Towards the lens it grows without bound; behind it there is no image.
    assert!(lens.circle_of_confusion(1e-6, 512) > 1e4 * limit);
    for z in [0.0, -1.0, f64::NAN] {
        assert_eq!(lens.circle_of_confusion(z, 512), 0.0);
    }
    // A pinhole blurs nothing, anywhere.
    let pinhole = ThinLens::new(85.0, 2.0, f64::INFINITY).unwrap();
    assert_eq!(pinhole.aperture_radius(), 0.0);
    assert_eq!(pinhole.circle_of_confusion(0.3, 512), 0.0);
    // Half the f-stop, twice the aperture, twice the blur.
    let wide = ThinLens::new(85.0, 2.0, 1.0).unwrap();
    let ratio = wide.circle_of_confusion(5.0, 512) / lens.circle_of_confusion(5.0, 512);
    assert!((ratio - 2.0).abs() < 1e-12, "{ratio}");
    assert_eq!(circle_of_confusion(3.0, 1.0, 2.0), 1.5);
}

#[test]
fn the_circle_is_what_the_traced_lens_draws() {
    // A point at depth z seen through the aperture edge lands A (z - F) / z
    // from the pinhole ray on the image plane at the focal distance, which
    // the pinhole image scales by 1 / F: the same circle, derived from the
    // rays lucent-reference traces (origin on the aperture, aimed at the
    // focal plane).
    let lens = ThinLens::new(50.0, 1.2, 2.0).unwrap();
    let a = lens.aperture_radius();
    for z in [0.4, 0.9, 3.0, 20.0] {
        // The ray from the aperture edge (a, 0) through the focal point on
        // the axis (0, F) crosses depth z at x = a (1 - z / F); seen from the
        // pinhole its slope x / z, against the sharp point's 0.
        let slope = a * (1.0 - z / lens.focus_distance) / z;
        let pixels = slope.abs() * 512.0 / (2.0 * (lens.fov_y() * 0.5).tan());
        let coc = lens.circle_of_confusion(z, 512);
        assert!((pixels - coc).abs() < 1e-9 * coc.max(1.0), "depth {z}: {pixels} vs {coc}");
    }
}

#[test]
fn bad_lenses_are_refused_by_name() {
    for (lens, name) in [
        (ThinLens::new(0.0, 1.0, 2.0), "focal_length"),
        (ThinLens::new(f64::NAN, 1.0, 2.0), "focal_length"),
        (ThinLens::new(50.0, 0.04, 2.0), "focus_distance"),
        (ThinLens::new(50.0, f64::INFINITY, 2.0), "focus_distance"),
        (ThinLens::new(50.0, 1.0, 0.0), "f_stop"),
        (ThinLens::new(50.0, 1.0, f64::NAN), "f_stop"),
    ] {
        let e = lens.unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
}

#[test]
fn aperture_points_fill_the_disc() {
    let lens = ThinLens::new(50.0, 1.2, 1.4).unwrap();
    let r = lens.aperture_radius() as f32;
    for (u, v) in [(0.0, 0.0), (1.0, 0.5), (0.5, 1.0), (0.999, 0.999), (0.25, 0.75)] {
        let p = lens.aperture_point(Vec2::new(u, v));
        assert!(p.length() <= r * 1.000_001, "{p} outside {r}");
    }
    assert_eq!(concentric_disk(Vec2::splat(0.5)), Vec2::ZERO);
    assert!((concentric_disk(Vec2::new(1.0, 0.5)).length() - 1.0).abs() < 1e-6);
}

#[test]
fn the_aperture_spiral_spreads_n_points_over_the_disc() {
    let lens = ThinLens::new(50.0, 1.2, 1.4).unwrap();
    let r = lens.aperture_radius() as f32;
    for n in [1, 4, 16, 64] {
        let points = lens.aperture_spiral(n);
        assert_eq!(points.len(), n as usize);
        assert!(points.iter().all(|p| p.length() <= r * 1.000_001), "{n}: a point outside {r}");
        // Even spread: as many points in the inner half of the area as in the outer.
        let inner = points.iter().filter(|p| p.length() < r * std::f32::consts::FRAC_1_SQRT_2).count();
        assert!(inner.abs_diff(n as usize / 2) <= 1, "{n}: {inner} in the inner half");
        // Their mean is near the centre: the lens is not tilted.
        let mean = points.iter().sum::<Vec2>() / n as f32;
        assert!(n < 16 || mean.length() < 0.1 * r, "{n}: mean {mean}");
    }
    let pinhole = ThinLens::new(50.0, 1.2, f64::INFINITY).unwrap();
    assert_eq!(pinhole.aperture_spiral(16), vec![Vec2::ZERO]);
}

#[test]
fn the_lens_camera_keeps_the_pose_and_takes_the_lens_field_of_view() {
    let lens = ThinLens::new(85.0, 2.0, 2.0).unwrap();
    let orbit = lucent_scene::Camera::looking_at(
        lucent_scene::glam::Vec3::new(1.0, 2.0, 3.0),
        lucent_scene::glam::Vec3::ZERO,
        1.5,
    );
    let camera = lens.camera(&orbit);
    assert_eq!(camera.lens.fov_y, lens.fov_y() as f32);
    assert_eq!((camera.frame, camera.lens.aspect, camera.lens.near), (orbit.frame, orbit.lens.aspect, orbit.lens.near));
}
