//! MikkTSpace tangents and smooth normals on hand-made meshes, including the
//! degenerate ones MikkTSpace cannot handle on its own.

mod common;

use common::*;
use lucent_scene::glam::Vec3;
use lucent_scene::{Mesh, Vertex};

fn vertex(p: [f32; 3], uv: [f32; 2]) -> Vertex {
    Vertex { position: p, normal: [0.0, 0.0, 1.0], uv, tangent: [0.0; 4] }
}

#[test]
fn a_mirrored_uv_island_splits_the_shared_vertices() {
    // Two triangles of a square facing +z; the second maps its UVs mirrored.
    let vertices = vec![
        vertex([0.0, 0.0, 0.0], [0.0, 0.0]),
        vertex([1.0, 0.0, 0.0], [1.0, 0.0]),
        vertex([1.0, 1.0, 0.0], [1.0, 1.0]),
        vertex([0.0, 1.0, 0.0], [1.0, 0.0]),
    ];
    let mut m = Mesh { name: "mirrored".into(), vertices, indices: vec![0, 1, 2, 0, 2, 3] };
    let before: Vec<[f32; 3]> = m.indices.iter().map(|&i| m.vertices[i as usize].position).collect();
    m.compute_tangents();
    assert_eq!(m.vertices.len(), 6, "the diagonal's two vertices get a copy each");
    let after: Vec<[f32; 3]> = m.indices.iter().map(|&i| m.vertices[i as usize].position).collect();
    assert_eq!(before, after, "the triangles keep their corners");
    assert_tangent_frames(&m);
    assert_handedness(&m);
    let w: Vec<f32> = m.indices.iter().map(|&i| m.vertices[i as usize].tangent[3]).collect();
    assert!(w[..3].iter().all(|&x| x == w[0]) && w[3..].iter().all(|&x| x == -w[0]), "{w:?}");
}

#[test]
fn degenerate_triangles_get_fallback_tangents() {
    // Every triangle has two corners at one point: MikkTSpace 0.3 itself
    // would underflow on this (see `tangents.rs`).
    let mut m = Mesh {
        name: "slivers".into(),
        vertices: vec![vertex([0.0; 3], [0.0, 0.0]), vertex([0.0; 3], [1.0, 0.0]), vertex([1.0, 0.0, 0.0], [0.0, 1.0])],
        indices: vec![0, 1, 2, 2, 1, 0],
    };
    m.compute_tangents();
    assert_eq!(m.vertices.len(), 3);
    assert_tangent_frames(&m);
    assert!(m.vertices.iter().all(|v| v.tangent[3] == 1.0));
}

#[test]
fn zero_uv_area_and_broken_indices_fall_back() {
    let mut m = Mesh {
        name: "flat uvs".into(),
        vertices: vec![
            vertex([0.0; 3], [0.5; 2]),
            vertex([1.0, 0.0, 0.0], [0.5; 2]),
            vertex([0.0, 1.0, 0.0], [0.5; 2]),
        ],
        indices: vec![0, 1, 2, 0, 1, 7],
    };
    m.compute_tangents();
    m.compute_normals();
    assert_tangent_frames(&m);
    assert!(m.vertices.iter().all(|v| v.normal == [0.0, 0.0, 1.0]));
}

#[test]
fn smooth_normals_are_area_weighted() {
    // A corner shared by a large face along +y and a small one along +x.
    let p = |x: f32, y: f32, z: f32| vertex([x, y, z], [0.0; 2]);
    let mut m = Mesh {
        name: "corner".into(),
        vertices: vec![p(0.0, 0.0, 0.0), p(0.0, 0.0, 4.0), p(4.0, 0.0, 0.0), p(0.0, -1.0, 0.0)],
        // (0, 1, 2) faces +y with area 8; (0, 3, 1) faces -x with area 2.
        indices: vec![0, 1, 2, 0, 3, 1],
    };
    m.compute_normals();
    let n = Vec3::from(m.vertices[0].normal);
    let expected = Vec3::new(-2.0, 8.0, 0.0).normalize();
    assert!(n.abs_diff_eq(expected, 1e-6), "{n} != {expected}");
    assert_winding_matches_normals(&m, 0.0);
}
