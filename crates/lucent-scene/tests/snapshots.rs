//! Snapshots of the procedural meshes and of every loader error message, so
//! that a change to either is seen and reviewed.

mod common;

use common::{bad_inputs, kind, scratch};
use lucent_scene::Mesh;
use std::fmt::Write;

/// Fixed precision with negative zero folded, so that snapshots are stable.
fn num(v: f32) -> String {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    format!("{v:>7.4}")
}

fn nums(v: &[f32]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(",")
}

/// Counts, bounds, the first triangles, and the vertices they use plus the
/// last vertex: enough to see the layout, the winding and the frames.
fn summary(m: &Mesh) -> String {
    let mut s = String::new();
    let b = m.bounds().expect("non-empty");
    writeln!(s, "{}: {} vertices, {} triangles", m.name, m.vertices.len(), m.triangle_count()).unwrap();
    writeln!(s, "bounds ({}) .. ({})", nums(&b.min.to_array()), nums(&b.max.to_array())).unwrap();
    let triangles: Vec<_> = m.indices.chunks_exact(3).take(2).collect();
    writeln!(s, "first triangles {triangles:?}").unwrap();
    let mut shown: Vec<usize> = triangles.concat().iter().map(|&i| i as usize).collect();
    shown.push(m.vertices.len() - 1);
    shown.sort_unstable();
    shown.dedup();
    for i in shown {
        let v = &m.vertices[i];
        writeln!(
            s,
            "v{i:<3} p({}) n({}) uv({}) t({})",
            nums(&v.position),
            nums(&v.normal),
            nums(&v.uv),
            nums(&v.tangent)
        )
        .unwrap();
    }
    s
}

#[test]
fn procedural_meshes() {
    let meshes = [Mesh::sphere(1.0, 8, 4), Mesh::torus(2.0, 0.5, 6, 4), Mesh::plane(2.0, 1.0, 2), Mesh::cube(1.0)];
    insta::assert_snapshot!(meshes.iter().map(summary).collect::<Vec<_>>().join("\n"));
}

#[test]
fn loader_error_messages() {
    let dir = scratch("error_messages");
    let mut s = String::new();
    for (what, _, result) in bad_inputs(&dir) {
        let message = match result {
            Ok(_) => "loaded".to_owned(),
            Err(e) => format!("{}: {e}", kind(&e)),
        };
        writeln!(s, "{what}\n  {}", message.replace(dir.to_str().expect("utf-8 temp dir"), "<tmp>")).unwrap();
    }
    insta::assert_snapshot!(s);
}
