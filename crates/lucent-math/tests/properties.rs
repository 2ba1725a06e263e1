//! Properties of the bounce vector and the normal matrix, over random inputs.

use lucent_math::glam::{Mat4, Quat, Vec3};
use lucent_math::{Frame, bounce, bounce_f64, normal_matrix};
use proptest::prelude::*;

fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
    (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn unit() -> impl Strategy<Value = Vec3> {
    vec3(1.0).prop_filter_map("non-degenerate", |v| v.try_normalize())
}

fn close(a: f32, b: f32, scale: f32) -> bool {
    (a - b).abs() <= 1e-5 * scale.max(1.0)
}

proptest! {
    #[test]
    fn bounce_preserves_length(w in vec3(100.0), n in unit()) {
        let b = bounce(w, n);
        prop_assert!(close(b.length(), w.length(), w.length()), "|B(w)| = {} but |w| = {}", b.length(), w.length());
    }

    #[test]
    fn bounce_is_an_involution(w in vec3(100.0), n in unit()) {
        let back = bounce(bounce(w, n), n);
        prop_assert!((back - w).length() <= 1e-4 * w.length().max(1.0), "B(B(w)) = {back} != w = {w}");
    }

    #[test]
    fn bounce_makes_equal_angles_with_n(w in vec3(100.0), n in unit()) {
        // Equal angles with n: the components along n agree, and B(w) lies in
        // the plane of w and n (on the other side of n).
        let b = bounce(w, n);
        prop_assert!(close(b.dot(n), w.dot(n), w.length()));
        prop_assert!(b.dot(n.cross(w)).abs() <= 1e-4 * w.length_squared().max(1.0));
    }

    #[test]
    fn bounce_f64_agrees_with_f32(w in vec3(10.0), n in unit()) {
        let b32 = bounce(w, n);
        let b64 = bounce_f64(w.as_dvec3(), n.as_dvec3());
        prop_assert!((b64 - b32.as_dvec3()).length() < 1e-4);
    }

    #[test]
    fn normal_matrix_keeps_normals_perpendicular(
        scale in (0.05f32..20.0, 0.05f32..20.0, 0.05f32..20.0),
        axis in unit(), angle in -std::f32::consts::PI..std::f32::consts::PI,
        t in unit(), n_seed in unit(),
    ) {
        let m = Mat4::from_scale_rotation_translation(
            Vec3::new(scale.0, scale.1, scale.2), Quat::from_axis_angle(axis, angle), Vec3::new(1.0, 2.0, 3.0));
        // A tangent t and a normal n perpendicular to it, in object space.
        let n = (n_seed - t * n_seed.dot(t)).try_normalize();
        prop_assume!(n.is_some());
        let n = n.unwrap();
        let t_world = m.transform_vector3(t);
        let n_world = (normal_matrix(m) * n).normalize();
        let cos = n_world.dot(t_world.normalize());
        prop_assert!(cos.abs() < 1e-3, "transformed normal and tangent make cos = {cos}");
        // The normal must not flip to the inside of the surface.
        prop_assert!(n_world.dot(m.transform_vector3(n)) > 0.0);
    }

    #[test]
    fn frame_inverse_undoes_frame(axis in unit(), angle in -std::f32::consts::PI..std::f32::consts::PI, o in vec3(50.0), p in vec3(50.0)) {
        let f = Frame::new(Quat::from_axis_angle(axis, angle), o);
        let back = f.inverse().transform_point(f.transform_point(p));
        prop_assert!((back - p).length() < 1e-3);
        let m = f.inverse().to_mat4() * f.to_mat4();
        prop_assert!(m.abs_diff_eq(Mat4::IDENTITY, 1e-6 * o.length().max(1.0) * 4.0), "{m}");
    }
}

#[test]
fn normal_matrix_is_finite_for_a_flattening_scale() {
    let m = Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0));
    let nm = normal_matrix(m);
    assert!(nm.to_cols_array().iter().all(|v| v.is_finite()), "{nm}");
    // Flattened onto the xz-plane, every normal becomes +-y.
    let n = nm * Vec3::new(0.3, 0.8, 0.1);
    assert!(n.normalize().abs_diff_eq(Vec3::Y, 1e-6), "{n}");
}

#[test]
fn normal_matrix_keeps_normals_outward_under_a_mirror() {
    let m = Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0));
    // The outward normal +x of a unit sphere at (1,0,0) lands at (-1,0,0) and
    // must still point outward, along -x.
    let n = normal_matrix(m) * Vec3::X;
    assert!(n.abs_diff_eq(Vec3::NEG_X, 1e-6), "{n}");
}

#[test]
fn look_at_never_produces_nan() {
    for (eye, target, up) in [
        (Vec3::ZERO, Vec3::ZERO, Vec3::Y),
        (Vec3::ZERO, Vec3::Y, Vec3::Y),
        (Vec3::ONE, Vec3::ONE, Vec3::ZERO),
        (Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::Y),
    ] {
        let f = Frame::look_at(eye, target, up);
        let m = f.to_mat4();
        assert!(m.is_finite(), "look_at({eye}, {target}, {up}) = {m}");
        assert!((f.rotation.length() - 1.0).abs() < 1e-5);
    }
}

#[test]
fn look_at_points_minus_z_at_the_target() {
    let eye = Vec3::new(3.0, 2.0, 5.0);
    let f = Frame::look_at(eye, Vec3::ZERO, Vec3::Y);
    let target_in_eye = f.inverse().transform_point(Vec3::ZERO);
    assert!(target_in_eye.x.abs() < 1e-5 && target_in_eye.y.abs() < 1e-5);
    assert!(target_in_eye.z < 0.0);
    assert!((target_in_eye.length() - eye.length()).abs() < 1e-4);
    // The camera's up axis leans towards world +y.
    assert!(f.axes()[1].y > 0.0);
}
