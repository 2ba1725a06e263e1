//! Meshes cut for their screen size: the silhouette stays within the
//! stated pixels of the true surface, with the fewest divisions that do.

use lucent_scene::glam::Vec3;
use lucent_scene::{Camera, MAX_DIVISIONS, Mesh, ScreenTolerance, chord_error, pixels_per_unit};

#[test]
fn the_segments_are_the_fewest_within_the_tolerance() {
    for e in [0.25f32, 0.5, 1.0, 2.0] {
        // The silhouette bound alone: a normal step no circle reaches.
        let tol = ScreenTolerance { max_error_px: e, max_normal_step: 7.0 };
        for r in [2.0f32, 10.0, 47.0, 100.0, 300.0, 1000.0] {
            let n = tol.circle_segments(r);
            assert!(chord_error(r, n) <= e * (1.0 + 1e-5), "r {r} px, {n} segments: {} > {e}", chord_error(r, n));
            if n > 3 {
                assert!(chord_error(r, n - 1) > e, "r {r} px: {} segments would do", n - 1);
            }
        }
    }
    // Four times the size on screen: twice the segments (n ~ pi sqrt(r / 2e)).
    let tol = ScreenTolerance { max_error_px: 0.5, max_normal_step: 7.0 };
    let (small, large) = (tol.circle_segments(50.0), tol.circle_segments(200.0));
    assert!((large as f32 / small as f32 - 2.0).abs() < 0.1, "{small} -> {large}");
}

#[test]
fn the_normal_step_bounds_small_circles() {
    let tol = ScreenTolerance::default();
    // Small on screen: 48 segments, 7.5 degrees apart, whatever the pixels.
    for r in [1.0f32, 10.0, 100.0, 150.0] {
        assert_eq!(tol.circle_segments(r), 48, "{r} px");
    }
    // Large: the silhouette needs more.
    assert!(tol.circle_segments(1000.0) > 48);
    assert_eq!(ScreenTolerance { max_normal_step: std::f32::consts::TAU / 12.0, ..tol }.circle_segments(5.0), 12);
    assert_eq!(ScreenTolerance::pixels(2.0).max_normal_step, tol.max_normal_step);
}

#[test]
fn degenerate_sizes_and_tolerances_stay_in_range() {
    let tol = ScreenTolerance { max_error_px: 0.5, max_normal_step: 7.0 };
    assert_eq!(tol.circle_segments(0.0), 3);
    assert_eq!(tol.circle_segments(-5.0), 3);
    assert_eq!(tol.circle_segments(f32::NAN), MAX_DIVISIONS);
    assert_eq!(tol.circle_segments(f32::INFINITY), MAX_DIVISIONS);
    assert_eq!(tol.circle_segments(1e12), MAX_DIVISIONS);
    for bad in [0.0, -1.0, f32::NAN] {
        let odd = ScreenTolerance { max_error_px: bad, max_normal_step: bad };
        assert_eq!(odd.circle_segments(400.0), ScreenTolerance::default().circle_segments(400.0));
    }
    // Behind or around the eye: the largest finite scale, not infinity.
    let camera = Camera::looking_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 1.0);
    let inside = pixels_per_unit(&camera, 512, Vec3::new(0.0, 0.0, 5.0), 1.0);
    assert!(inside.is_finite() && inside > pixels_per_unit(&camera, 512, Vec3::ZERO, 1.0));
}

/// The sphere's own vertices: its widest ring is a circle of `segments`
/// chords, and the true silhouette seen from the camera lies within the
/// tolerance of it.
#[test]
fn a_sphere_on_screen_is_within_the_tolerance_of_its_silhouette() {
    let camera = Camera::looking_at(Vec3::new(0.0, 0.0, 6.0), Vec3::ZERO, 1.0);
    // The silhouette bound alone, so that "fewer would do" is about it.
    let tol = ScreenTolerance { max_error_px: 0.5, max_normal_step: 7.0 };
    for height in [128u32, 512, 2048] {
        let ppu = pixels_per_unit(&camera, height, Vec3::ZERO, 1.0);
        let mesh = Mesh::sphere_on_screen(1.0, ppu, tol);
        // Around the axis: the distinct angles of the vertices of one ring;
        // from pole to pole: the distinct heights (rings - 1 of them, poles
        // aside), so each meridian, half the side view's silhouette, has
        // `rings` chords.
        let points: Vec<Vec3> = mesh.vertices.iter().map(|v| Vec3::from(v.position)).collect();
        let mut heights: Vec<i64> =
            points.iter().filter(|p| p.y.abs() < 0.999_999).map(|p| (p.y * 1e5).round() as i64).collect();
        heights.sort_unstable();
        heights.dedup();
        let ring_y = heights[heights.len() / 2] as f32 / 1e5;
        let mut angles: Vec<i64> = points
            .iter()
            .filter(|p| (p.y - ring_y).abs() < 1e-4)
            .map(|p| (p.z.atan2(p.x).rem_euclid(std::f32::consts::TAU) * 1e4).round() as i64 % 62832)
            .collect();
        angles.sort_unstable();
        angles.dedup();
        let (segments, rings) = (angles.len() as u32, heights.len() as u32 + 1);
        for (what, chords) in [("around", segments), ("over the poles", 2 * rings)] {
            let gap_px = chord_error(1.0, chords) * ppu;
            assert!(gap_px <= 0.5 + 1e-3, "{height} px, {what}: {chords} chords leave {gap_px} px");
        }
        assert!(chord_error(1.0, segments - 1) * ppu > 0.5 || segments == 3, "{height} px: fewer would do");
    }
    let small = Mesh::sphere_on_screen(1.0, pixels_per_unit(&camera, 128, Vec3::ZERO, 1.0), tol);
    let large = Mesh::sphere_on_screen(1.0, pixels_per_unit(&camera, 2048, Vec3::ZERO, 1.0), tol);
    assert!(large.triangle_count() > 10 * small.triangle_count());
    // With the normal step as well: never coarser than 48 around.
    let tol = ScreenTolerance::default();
    let small = Mesh::sphere_on_screen(1.0, pixels_per_unit(&camera, 128, Vec3::ZERO, 1.0), tol);
    let large = Mesh::sphere_on_screen(1.0, pixels_per_unit(&camera, 2048, Vec3::ZERO, 1.0), tol);
    insta::assert_snapshot!(format!(
        "sphere r=1 at 6, 45 degrees, within 0.5 px and 7.5 degrees: {} triangles at 128 px, {} at 512, {} at 2048; \
         torus 0.8/0.32 at 512: {} triangles",
        small.triangle_count(),
        Mesh::sphere_on_screen(1.0, pixels_per_unit(&camera, 512, Vec3::ZERO, 1.0), tol).triangle_count(),
        large.triangle_count(),
        Mesh::torus_on_screen(0.8, 0.32, pixels_per_unit(&camera, 512, Vec3::ZERO, 1.12), tol).triangle_count()
    ));
}
