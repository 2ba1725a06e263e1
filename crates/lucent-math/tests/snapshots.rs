//! Snapshots of the matrices lucent hands to its shaders.

use lucent_math::glam::{Mat3, Mat4, Quat, Vec3};
use lucent_math::{Frame, ObjectToEye, Perspective, bounce, normal_matrix};
use std::fmt::Write;

/// Row-major, fixed precision, with negative zero folded, so that snapshots
/// are stable across platforms.
fn rows4(m: Mat4) -> String {
    let mut s = String::new();
    for r in 0..4 {
        let row = m.row(r);
        writeln!(s, "[{}]", [row.x, row.y, row.z, row.w].map(num).join(", ")).unwrap();
    }
    s
}

fn rows3(m: Mat3) -> String {
    let mut s = String::new();
    for r in 0..3 {
        let row = m.row(r);
        writeln!(s, "[{}]", [row.x, row.y, row.z].map(num).join(", ")).unwrap();
    }
    s
}

fn num(v: f32) -> String {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    format!("{v:>10.6}")
}

#[test]
fn view_matrix_of_a_look_at_camera() {
    let eye = Frame::look_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, Vec3::Y);
    insta::assert_snapshot!(rows4(eye.inverse().to_mat4()));
}

#[test]
fn perspective_for_wgpu_depth() {
    let p = Perspective { fov_y: 60f32.to_radians(), aspect: 1.0, near: 0.5, far: 5.0 };
    let m = p.to_mat4().unwrap();
    // Near maps to depth 0 and far to depth 1, not OpenGL's -1..1.
    let near = m.project_point3(Vec3::new(0.0, 0.0, -0.5));
    let far = m.project_point3(Vec3::new(0.0, 0.0, -5.0));
    assert!(near.z.abs() < 1e-6 && (far.z - 1.0).abs() < 1e-6, "{near} {far}");
    insta::assert_snapshot!(rows4(m));
}

#[test]
fn object_to_eye_with_nonuniform_scale() {
    let model = Mat4::from_scale_rotation_translation(
        Vec3::new(2.0, 0.5, 1.0),
        Quat::from_rotation_y(30f32.to_radians()),
        Vec3::new(1.0, 0.0, -1.0),
    );
    let eye = Frame::look_at(Vec3::new(0.0, 2.0, 6.0), Vec3::ZERO, Vec3::Y);
    let chain = ObjectToEye::new(model, &eye);
    insta::assert_snapshot!(format!(
        "model_view:\n{}normal:\n{}normal_matrix(scale 2, 0.5, 1):\n{}",
        rows4(chain.model_view),
        rows3(chain.normal),
        rows3(normal_matrix(Mat4::from_scale(Vec3::new(2.0, 0.5, 1.0)))),
    ));
}

#[test]
fn bounce_of_the_lecture_figure() {
    // Light arriving at 45 degrees bounces to the mirror direction.
    let n = Vec3::Y;
    let cases =
        [Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.0, 2.0, 0.0), Vec3::new(3.0, 0.0, 4.0), Vec3::new(-1.0, -1.0, 0.5)];
    let mut s = String::new();
    for w in cases {
        let b = bounce(w, n);
        writeln!(s, "B({}) = ({})", [w.x, w.y, w.z].map(num).join(","), [b.x, b.y, b.z].map(num).join(",")).unwrap();
    }
    insta::assert_snapshot!(s);
}

#[test]
fn invalid_perspective_is_reported() {
    let errors: Vec<String> = [
        Perspective { fov_y: 0.0, aspect: 1.0, near: 0.1, far: 10.0 },
        Perspective { fov_y: 1.0, aspect: f32::NAN, near: 0.1, far: 10.0 },
        Perspective { fov_y: 1.0, aspect: 1.0, near: 0.0, far: 10.0 },
        Perspective { fov_y: 1.0, aspect: 1.0, near: 5.0, far: 1.0 },
    ]
    .iter()
    .map(|p| p.to_mat4().unwrap_err().to_string())
    .collect();
    insta::assert_snapshot!(errors.join("\n"));
}
