//! Mesh hygiene: what a loader repairs (triangles without area, zero or NaN
//! normals), the warning that names the counts, and what it refuses.

mod common;

use common::*;
use lucent_scene::glam::Vec3;
use lucent_scene::{Mesh, Repairs, SceneError, Vertex, load_gltf, load_obj};

fn vertex(p: [f32; 3], n: [f32; 3]) -> Vertex {
    Vertex { position: p, normal: n, ..Vertex::default() }
}

#[test]
fn triangles_without_area_are_removed_and_counted() {
    let mut cube = Mesh::cube(1.0);
    let triangles = cube.triangle_count();
    let n = cube.vertices.len() as u32;
    // Two corners at one point, three corners on one line, a repeated index.
    cube.vertices.push(vertex([2.0, 0.0, 0.0], [0.0, 0.0, 1.0]));
    cube.vertices.push(vertex([2.0, 0.0, 0.0], [0.0, 0.0, 1.0]));
    cube.vertices.push(vertex([3.0, 1.0, 0.0], [0.0, 0.0, 1.0]));
    cube.vertices.push(vertex([4.0, 2.0, 0.0], [0.0, 0.0, 1.0]));
    cube.indices.extend([n, n + 1, n + 2, n + 1, n + 2, n + 3, 0, 0, 1]);
    let repairs = cube.repair();
    assert_eq!(repairs, Repairs { degenerate_triangles: 3, normals: 0 });
    assert_eq!(cube.triangle_count(), triangles);
    assert_eq!(cube.indices, Mesh::cube(1.0).indices);
    cube.validate().unwrap();
    // A repaired mesh needs nothing more.
    assert!(cube.repair().is_empty());
    // A thin sliver has area, and stays.
    let mut sliver = Mesh {
        name: "sliver".into(),
        vertices: vec![
            vertex([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            vertex([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            vertex([0.5, 1e-6, 0.0], [0.0, 0.0, 1.0]),
        ],
        indices: vec![0, 1, 2],
    };
    assert!(sliver.repair().is_empty());
    assert_eq!(sliver.triangle_count(), 1);
}

#[test]
fn zero_and_non_finite_normals_get_the_faces_normal() {
    let mut plane = Mesh::plane(1.0, 1.0, 1);
    let up = Vec3::from(plane.vertices[0].normal);
    plane.vertices[0].normal = [0.0; 3];
    plane.vertices[1].normal = [f32::NAN; 3];
    plane.vertices[2].normal = [f32::INFINITY, 0.0, 0.0];
    let repairs = plane.repair();
    assert_eq!(repairs, Repairs { degenerate_triangles: 0, normals: 3 });
    for v in &plane.vertices {
        assert!(Vec3::from(v.normal).distance(up) < 1e-6, "{:?} instead of {up}", v.normal);
    }
    plane.validate().unwrap();
    let text = repairs.to_string();
    assert!(text.contains("replaced 3 zero or non-finite normal(s)"), "{text}");
}

#[test]
fn what_cannot_be_repaired_is_kept_for_validate_to_refuse() {
    // An index out of range: the triangle stays, and validate names it.
    let mut out_of_range = Mesh::plane(1.0, 1.0, 1);
    out_of_range.indices.extend([0, 1, 99]);
    assert!(out_of_range.repair().is_empty());
    let e = out_of_range.validate().expect_err("index 99");
    assert!(e.to_string().contains("is 99 but there are only 4 vertices"), "{e}");
    // A NaN corner: there is no right place to move it to.
    let mut nan = Mesh::plane(1.0, 1.0, 1);
    nan.vertices[3].position[1] = f32::NAN;
    assert_eq!(nan.repair().degenerate_triangles, 0);
    let e = nan.validate().expect_err("NaN position");
    assert!(e.to_string().contains("vertex 3 has a non-finite position"), "{e}");
}

#[test]
fn the_obj_loader_repairs_and_warns_with_the_counts() {
    capture_warnings();
    let dir = scratch("repair_obj");
    // A quad as two triangles, then a triangle on one line and one with a
    // repeated corner; the first vertex's normal is zero, the third's NaN.
    let text = "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\nv 3 3 0\n\
                vn 0 0 0\nvn 0 0 1\nvn nan nan nan\n\
                f 1//1 2//2 3//3\nf 1//1 3//3 4//2\nf 1//2 5//2 6//2\nf 2//2 2//2 3//2\n";
    let path = write(&dir.join("dirty quad.obj"), text);
    let m = &load_obj(&path).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_eq!(m.triangle_count(), 2);
    m.validate().unwrap();
    for v in &m.vertices {
        assert!(Vec3::from(v.normal).distance(Vec3::Z) < 1e-6, "{:?}", v.normal);
    }
    let warnings = warnings_about("dirty quad.obj");
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("removed 2 degenerate triangle(s)"), "{}", warnings[0]);
    assert!(warnings[0].contains("normal(s)"), "{}", warnings[0]);
    // A clean file logs nothing.
    let clean = write(&dir.join("clean.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    load_obj(&clean).unwrap();
    assert!(warnings_about("clean.obj").is_empty());
    // Only triangles without area: nothing left to draw.
    let flat = write(&dir.join("line.obj"), "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n");
    assert!(matches!(load_obj(&flat), Err(SceneError::Empty { .. })));
    // NaN positions are refused, not repaired.
    let nan = write(&dir.join("nan.obj"), "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    let e = load_obj(&nan).expect_err("NaN position");
    assert!(matches!(e, SceneError::InvalidMesh { .. }) && e.to_string().contains("nan.obj"), "{e}");
}

#[test]
fn the_gltf_loader_repairs_zero_normals_and_warns() {
    capture_warnings();
    let dir = scratch("repair_gltf");
    let sphere = Mesh::sphere(1.0, 16, 8);
    // The JSON of the clean sphere (save_gltf refuses a broken one), with
    // a buffer whose normals are zero at three vertices.
    let json = gltf_json(&dir, &sphere, Some("sphere.bin"));
    let mut broken_sphere = sphere.clone();
    let broken = [3usize, 40, 77];
    for &k in &broken {
        broken_sphere.vertices[k].normal = [0.0; 3];
    }
    write(&dir.join("sphere.bin"), buffer_of(&broken_sphere));
    let path = write(&dir.join("zero normals.gltf"), json);
    let m = &load_gltf(&path).unwrap_or_else(|e| panic!("{e}"))[0];
    m.validate().unwrap();
    for &k in &broken {
        let (p, n) = (Vec3::from(m.vertices[k].position), Vec3::from(m.vertices[k].normal));
        assert!(n.dot(p.normalize()) > 0.95, "vertex {k}: normal {n} at {p} is not radial");
    }
    let warnings = warnings_about("zero normals.gltf");
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("replaced 3 zero or non-finite normal(s)"), "{}", warnings[0]);
}
