//! The projector's matrices against their definitions: frustum corners land
//! on the unit cube's corners, the eye-linear matrix equals the world one,
//! points behind are rejected, and fitted frusta contain and touch the scene.

use lucent_math::Frame;
use lucent_projector::glam::{DVec2, Mat4, Quat, Vec3, Vec4};
use lucent_projector::{Bounds, Lens, ProjectiveLookup, Projector, ProjectorError, UNIT_SQUARE_REMAP};
use proptest::prelude::*;

fn slide() -> Projector {
    Projector::perspective(Vec3::new(1.0, 4.0, 3.0), Vec3::new(0.0, 0.5, -1.0), Vec3::Y, 0.9, 1.5, 0.5, 12.0).unwrap()
}

/// The frustum's eight corners in world space, built from the lens's own
/// parameters (not from inverting the matrix under test), each with the
/// texture-space corner it must land on: (u, v, depth).
fn corners(p: &Projector) -> Vec<(Vec3, [f64; 3])> {
    let mut out = Vec::new();
    for (near_far, depth) in [(0, 0.0), (1, 1.0)] {
        for (sx, u) in [(-1.0f32, 0.0), (1.0, 1.0)] {
            // +y is the top of the image, which is texture row 0: v = 0.
            for (sy, v) in [(1.0f32, 0.0), (-1.0, 1.0)] {
                let local = match p.lens() {
                    Lens::Perspective { fov_y, aspect, near, far } => {
                        let d = if near_far == 0 { near } else { far };
                        let h = d * (0.5 * fov_y).tan();
                        Vec3::new(sx * h * aspect, sy * h, -d)
                    }
                    Lens::Orthographic { left, right, bottom, top, near, far } => {
                        let d = if near_far == 0 { near } else { far };
                        let x = if sx < 0.0 { left } else { right };
                        let y = if sy < 0.0 { bottom } else { top };
                        Vec3::new(x, y, -d)
                    }
                };
                out.push((p.frame().transform_point(local), [u, v, depth]));
            }
        }
    }
    out
}

fn lookup(m: Mat4, p: Vec3) -> ProjectiveLookup {
    ProjectiveLookup::of((m * p.extend(1.0)).as_dvec4())
}

fn assert_corners(p: &Projector) {
    for (world, [u, v, depth]) in corners(p) {
        let q = (p.texture_matrix() * world.extend(1.0)).as_dvec4();
        let (uv, d) = (DVec2::new(q.x / q.w, q.y / q.w), q.z / q.w);
        let err = (uv - DVec2::new(u, v)).abs().max_element().max((d - depth).abs());
        assert!(err < 2e-5, "corner {world} -> uv {uv} depth {d}, expected ({u}, {v}, {depth})");
    }
}

#[test]
fn the_frustum_corners_land_on_the_unit_cube_corners() {
    assert_corners(&slide());
    let ortho = Projector::new(
        Frame::look_at(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::Z),
        Lens::Orthographic { left: -2.0, right: 3.0, bottom: -1.0, top: 4.0, near: -1.0, far: 9.0 },
    )
    .unwrap();
    assert_corners(&ortho);
}

#[test]
fn the_remap_flips_v_and_keeps_wgpu_depth() {
    // Clip (x, y, z, w) = (1, 1, 0.25, 2): the top-right corner at w = 2.
    let q = UNIT_SQUARE_REMAP * Vec4::new(2.0, 2.0, 0.5, 2.0);
    assert_eq!(q, Vec4::new(2.0, 0.0, 0.5, 2.0));
    let q = UNIT_SQUARE_REMAP * Vec4::new(-1.0, -1.0, 0.0, 1.0);
    assert_eq!(q, Vec4::new(0.0, 1.0, 0.0, 1.0));
}

#[test]
fn the_eye_linear_matrix_equals_the_world_one() {
    let p = slide();
    let eye = Frame::look_at(Vec3::new(-3.0, 2.0, 6.0), Vec3::new(0.0, 0.0, -1.0), Vec3::Y);
    let view = eye.inverse();
    for world in [Vec3::ZERO, Vec3::new(0.3, -0.2, -1.0), Vec3::new(2.0, 1.0, 0.5)] {
        let a = p.texture_matrix() * world.extend(1.0);
        let b = p.eye_texture_matrix(&eye) * view.transform_point(world).extend(1.0);
        assert!((a - b).abs().max_element() < 1e-4, "{world}: {a} vs {b}");
    }
}

#[test]
fn points_behind_the_projector_get_no_slide() {
    let p = slide();
    let behind = p.frame().transform_point(Vec3::new(0.1, 0.1, 2.0)); // +z is behind
    assert_eq!(lookup(p.texture_matrix(), behind), ProjectiveLookup::Behind);
    // On the projector's centre plane, w = 0 exactly.
    let centre = p.frame().transform_point(Vec3::new(0.3, 0.0, 0.0));
    assert_eq!(lookup(p.texture_matrix(), centre), ProjectiveLookup::Behind);
    // Dividing anyway would have put the mirrored point on the slide: the
    // back-projection the lookup exists to stop.
    let q = (p.texture_matrix() * behind.extend(1.0)).as_dvec4();
    let divided = DVec2::new(q.x / q.w, q.y / q.w);
    assert!((0.0..=1.0).contains(&divided.x) && (0.0..=1.0).contains(&divided.y), "{divided}");
    for q in [
        lucent_projector::glam::DVec4::new(1.0, 1.0, 1.0, f64::NAN),
        lucent_projector::glam::DVec4::new(f64::INFINITY, 0.0, 0.0, 1.0),
        lucent_projector::glam::DVec4::new(1e300, 0.0, 0.0, 1e-300),
        lucent_projector::glam::DVec4::new(0.5, 0.5, 0.5, -1e-30),
    ] {
        assert_eq!(ProjectiveLookup::of(q), ProjectiveLookup::Behind, "{q}");
    }
}

#[test]
fn points_off_the_slide_are_outside_with_their_coordinates() {
    let p = slide();
    let off = p.frame().transform_point(Vec3::new(40.0, 0.0, -2.0));
    match lookup(p.texture_matrix(), off) {
        ProjectiveLookup::Outside { uv, depth } => assert!(uv.x > 1.0 && (0.0..1.0).contains(&depth), "{uv} {depth}"),
        other => panic!("{other:?}"),
    }
    let on = p.frame().transform_point(Vec3::new(0.0, 0.0, -2.0));
    let uv = lookup(p.texture_matrix(), on).uv().expect("the axis is on the slide");
    assert!((uv - DVec2::splat(0.5)).abs().max_element() < 1e-6, "{uv}");
}

#[test]
fn bad_projectors_are_errors_that_say_what_to_do() {
    let at = Vec3::new(1.0, 2.0, 3.0);
    let cases: Vec<(&str, Result<Projector, ProjectorError>)> = vec![
        ("at its target", Projector::perspective(at, at, Vec3::Y, 0.8, 1.0, 0.1, 10.0)),
        ("up parallel", Projector::perspective(at, at - Vec3::Y, Vec3::Y, 0.8, 1.0, 0.1, 10.0)),
        ("zero up", Projector::perspective(at, Vec3::ZERO, Vec3::ZERO, 0.8, 1.0, 0.1, 10.0)),
        ("fov 0", Projector::perspective(at, Vec3::ZERO, Vec3::Y, 0.0, 1.0, 0.1, 10.0)),
        ("fov 180", Projector::perspective(at, Vec3::ZERO, Vec3::Y, std::f32::consts::PI, 1.0, 0.1, 10.0)),
        ("fov NaN", Projector::perspective(at, Vec3::ZERO, Vec3::Y, f32::NAN, 1.0, 0.1, 10.0)),
        ("aspect 0", Projector::perspective(at, Vec3::ZERO, Vec3::Y, 0.8, 0.0, 0.1, 10.0)),
        ("near 0", Projector::perspective(at, Vec3::ZERO, Vec3::Y, 0.8, 1.0, 0.0, 10.0)),
        ("near = far", Projector::perspective(at, Vec3::ZERO, Vec3::Y, 0.8, 1.0, 5.0, 5.0)),
        ("near > far", Projector::perspective(at, Vec3::ZERO, Vec3::Y, 0.8, 1.0, 6.0, 5.0)),
        ("NaN position", Projector::perspective(Vec3::NAN, Vec3::ZERO, Vec3::Y, 0.8, 1.0, 0.1, 10.0)),
        (
            "empty window",
            Projector::new(
                Frame::IDENTITY,
                Lens::Orthographic { left: 1.0, right: 1.0, bottom: 0.0, top: 1.0, near: 0.0, far: 1.0 },
            ),
        ),
        ("fit to nothing", Projector::fit_directional(Vec3::NEG_Y, Vec3::Z, &[])),
        (
            "fit behind",
            Projector::fit_spot(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y, 1.0, &[Vec3::Z, Vec3::new(1.0, 0.0, 2.0)]),
        ),
        ("fit NaN", Projector::fit_directional(Vec3::NEG_Y, Vec3::Z, &[Vec3::ZERO, Vec3::new(0.0, f32::NAN, 0.0)])),
        ("fit aspect", Projector::fit_spot(Vec3::Y, Vec3::ZERO, Vec3::Z, -1.0, &[Vec3::ZERO])),
    ];
    let mut report = String::new();
    for (name, result) in cases {
        let e = result.expect_err(name);
        report += &format!("{name}: {e}\n");
    }
    insta::assert_snapshot!(report);
}

#[test]
fn projector_matrices() {
    let p = slide();
    let ortho = Projector::fit_directional(
        Vec3::new(-0.3, -1.0, -0.2),
        Vec3::Z,
        &Bounds { min: Vec3::new(-2.0, 0.0, -2.0), max: Vec3::new(2.0, 1.5, 2.0) }.corners(),
    )
    .unwrap();
    let eye = Frame::new(Quat::from_rotation_y(0.4), Vec3::new(0.0, 1.0, 5.0));
    let fmt = |m: Mat4| {
        (0..4)
            .map(|r| format!("[{}]", (0..4).map(|c| format!("{:9.5}", m.col(c)[r])).collect::<Vec<_>>().join(" ")))
            .collect::<Vec<_>>()
            .join("\n")
    };
    insta::assert_snapshot!(format!(
        "slide Ms\n{}\nslide Ps\n{}\nslide texture (world)\n{}\nslide texture (eye)\n{}\ndirectional Ps\n{}\ndirectional texture\n{}\nremap\n{}",
        fmt(p.view()),
        fmt(p.projection()),
        fmt(p.texture_matrix()),
        fmt(p.eye_texture_matrix(&eye)),
        fmt(ortho.projection()),
        fmt(ortho.texture_matrix()),
        fmt(UNIT_SQUARE_REMAP),
    ));
}

fn cloud() -> impl Strategy<Value = Vec<Vec3>> {
    prop::collection::vec((-3.0f32..3.0, -0.5f32..2.0, -3.0f32..3.0).prop_map(|(x, y, z)| Vec3::new(x, y, z)), 4..60)
}

/// Every point is on the map (uv and depth in [0, 1]); the nearest and
/// farthest touch near and far within 1% of the depth range.
fn assert_contains_and_touches(p: &Projector, points: &[Vec3]) {
    let mut depths = Vec::new();
    for &pt in points {
        match lookup(p.texture_matrix(), pt) {
            ProjectiveLookup::Inside { uv, depth } => {
                let ok = (-1e-4..=1.0 + 1e-4).contains(&depth) && uv.min_element() >= 0.0 && uv.max_element() <= 1.0;
                assert!(ok, "{pt} -> {uv} {depth}");
                depths.push(-p.frame().inverse().transform_point(pt).z);
            }
            other => panic!("{pt} is not on the fitted map: {other:?}"),
        }
    }
    let (near, far) = p.lens().depth_range();
    let lo = depths.iter().copied().fold(f32::INFINITY, f32::min);
    let hi = depths.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let tolerance = 0.01 * (far - near);
    assert!(
        (lo - near).abs() <= tolerance && (hi - far).abs() <= tolerance,
        "near {near} far {far}, points {lo}..{hi}"
    );
}

proptest! {
    #[test]
    fn a_fitted_directional_frustum_contains_and_touches_the_scene(points in cloud(), dx in -1.0f32..1.0, dz in -1.0f32..1.0) {
        let p = Projector::fit_directional(Vec3::new(dx, -1.0, dz), Vec3::Z, &points).unwrap();
        assert_contains_and_touches(&p, &points);
    }

    #[test]
    fn a_fitted_spot_frustum_contains_and_touches_the_scene(points in cloud(), x in -2.0f32..2.0, aspect in 0.5f32..2.0) {
        let light = Vec3::new(x, 6.0, 1.0);
        let p = Projector::fit_spot(light, Vec3::ZERO, Vec3::Z, aspect, &points).unwrap();
        assert_contains_and_touches(&p, &points);
    }
}

#[test]
fn refitting_the_depth_keeps_the_cone_and_tightens_the_range() {
    let p = slide();
    let box_corners = Bounds { min: Vec3::new(-0.5, 0.0, -1.5), max: Vec3::new(0.5, 1.0, -0.5) }.corners();
    let fitted = p.with_fitted_depth(&box_corners).unwrap();
    let (Lens::Perspective { fov_y, aspect, near, far }, Lens::Perspective { fov_y: f0, aspect: a0, .. }) =
        (fitted.lens(), p.lens())
    else {
        panic!("not perspective")
    };
    assert_eq!((fov_y, aspect), (f0, a0));
    let depths: Vec<f32> = box_corners.iter().map(|&c| -p.frame().inverse().transform_point(c).z).collect();
    let lo = depths.iter().copied().fold(f32::INFINITY, f32::min);
    let hi = depths.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    // Outside the points by the 0.1% margin, no more.
    let margin = 1e-3 * (hi - lo) * 1.01;
    assert!(near <= lo && lo - near <= margin && far >= hi && far - hi <= margin, "{near} {far} vs {lo} {hi}");
    // A point at the light itself cannot pull near to 0.
    let with_light = [box_corners.as_slice(), &[p.frame().origin]].concat();
    let (near, far) = p.with_fitted_depth(&with_light).unwrap().lens().depth_range();
    assert!(near >= 1e-3 * far * 0.999, "{near} {far}");
    // A wall of points at one depth still gets near < far.
    let flat = Projector::fit_directional(Vec3::NEG_Y, Vec3::Z, &[Vec3::ZERO, Vec3::X, Vec3::Z]).unwrap();
    let (near, far) = flat.lens().depth_range();
    assert!(far > near && far - near < 1e-3, "{near} {far}");
}

#[test]
fn a_depth_ratio_moves_the_near_plane_alone() {
    let p = slide();
    let pulled = p.with_depth_ratio(1000.0).unwrap();
    let (Lens::Perspective { fov_y, aspect, near, far }, Lens::Perspective { fov_y: f0, aspect: a0, far: far0, .. }) =
        (pulled.lens(), p.lens())
    else {
        panic!("not perspective")
    };
    assert_eq!((fov_y, aspect, far, pulled.frame()), (f0, a0, far0, p.frame()));
    assert_eq!(near, far0 / 1000.0);
    // The same frustum as a perspective projector made with that near plane.
    let made =
        Projector::perspective(Vec3::new(1.0, 4.0, 3.0), Vec3::new(0.0, 0.5, -1.0), Vec3::Y, 0.9, 1.5, near, far)
            .unwrap();
    assert_eq!(pulled.view_projection(), made.view_projection());
    // A ratio at or below 1 (near at or past far) or not finite is refused.
    for bad in [1.0, 0.5, 0.0, -3.0, f32::NAN, f32::INFINITY] {
        assert!(matches!(p.with_depth_ratio(bad), Err(ProjectorError::DepthRange { .. })), "{bad}");
    }
    // An orthographic lens's depth is linear: nothing to move.
    let flat = Projector::fit_directional(Vec3::NEG_Y, Vec3::Z, &[Vec3::ZERO, Vec3::X, Vec3::Z]).unwrap();
    assert_eq!(flat.with_depth_ratio(10.0).unwrap(), flat);
}
