//! Properties over random input: generated attributes are always usable,
//! and no file content, however mangled, makes a loader panic.

mod common;

use common::scratch;
use lucent_scene::glam::{Vec3, Vec4};
use lucent_scene::{Mesh, Vertex, load_gltf, load_obj, save_gltf};
use proptest::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Small coordinates from a short list, so that random meshes often have
/// repeated points and UVs: the degenerate cases MikkTSpace must survive.
fn coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => prop_oneof![Just(0.0), Just(1.0), Just(-1.0), Just(0.5)],
        4 => -2.0f32..2.0,
        1 => prop_oneof![Just(f32::NAN), Just(1e30), Just(-1e30), Just(f32::MAX), Just(1e-30)],
    ]
}

fn vertex() -> impl Strategy<Value = Vertex> {
    (
        proptest::array::uniform3(coordinate()),
        proptest::array::uniform3(coordinate()),
        proptest::array::uniform2(coordinate()),
    )
        .prop_map(|(position, normal, uv)| Vertex { position, normal, uv, tangent: [0.0; 4] })
}

fn mesh() -> impl Strategy<Value = Mesh> {
    proptest::collection::vec(vertex(), 0..12).prop_flat_map(|vertices| {
        // Indices may run one past the end, to exercise the skipping.
        let n = vertices.len() as u32 + 1;
        proptest::collection::vec(0..n, 0..30).prop_map(move |indices| Mesh {
            name: "random".into(),
            vertices: vertices.clone(),
            indices,
        })
    })
}

proptest! {
    #[test]
    fn computed_tangents_are_unit_and_perpendicular(mut m in mesh()) {
        let triangles = m.indices.len() / 3;
        m.compute_tangents();
        prop_assert_eq!(m.indices.len() / 3, triangles);
        for v in &m.vertices {
            let t = Vec4::from(v.tangent);
            prop_assert!(t.is_finite() && (t.truncate().length() - 1.0).abs() < 1e-5, "{t}");
            prop_assert!(t.w == 1.0 || t.w == -1.0);
            let n = Vec3::from(v.normal);
            if n.is_finite() && (n.length() - 1.0).abs() < 1e-6 {
                prop_assert!(t.truncate().dot(n).abs() < 1e-5, "{t} against {n}");
            }
        }
    }

    #[test]
    fn computed_normals_are_unit(mut m in mesh()) {
        m.compute_normals();
        for v in &m.vertices {
            let n = Vec3::from(v.normal);
            prop_assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-5, "{n}");
        }
    }
}

static CASE: AtomicUsize = AtomicUsize::new(0);

fn obj_line() -> impl Strategy<Value = String> {
    let index = prop_oneof![-5i64..12, Just(0), Just(i64::MIN), Just(i64::MAX)];
    let entry = (index.clone(), proptest::option::of(index.clone()), proptest::option::of(index)).prop_map(
        |(v, t, n)| match (t, n) {
            (None, None) => format!("{v}"),
            (Some(t), None) => format!("{v}/{t}"),
            (t, Some(n)) => format!("{v}/{}/{n}", t.map_or(String::new(), |t| t.to_string())),
        },
    );
    prop_oneof![
        Just("v 0 0 0".to_owned()),
        Just("v 1 0 0".to_owned()),
        Just("v 0 1 0 2".to_owned()),
        Just("v 1 1".to_owned()),
        Just("vt 0.5 0.5".to_owned()),
        Just("vn 0 0 1".to_owned()),
        Just("vn 0 0 0".to_owned()),
        Just("o part".to_owned()),
        Just("usemtl steel".to_owned()),
        Just("mtllib missing.mtl".to_owned()),
        Just("f".to_owned()),
        proptest::collection::vec(entry.clone(), 1..6).prop_map(|e| format!("f {}", e.join(" "))),
        proptest::collection::vec(entry, 1..4).prop_map(|e| format!("l {}", e.join(" "))),
        "[ -~]{0,12}",
    ]
}

proptest! {
    #[test]
    fn no_obj_text_panics(lines in proptest::collection::vec(obj_line(), 0..20)) {
        let dir = scratch("no_obj_text_panics");
        let path = dir.join(format!("{}.obj", CASE.fetch_add(1, Ordering::Relaxed)));
        std::fs::write(&path, lines.join("\n")).expect("write");
        if let Ok(meshes) = load_obj(&path) {
            for m in &meshes {
                prop_assert!(m.validate().is_ok());
            }
        }
    }

    /// Replaces a few JSON numbers or strings of a valid file with other
    /// values: a cheap fuzzer for the glTF path through `gltf` and the checks
    /// before it.
    #[test]
    fn no_mangled_gltf_panics(edits in proptest::collection::vec((0usize..10_000, prop_oneof![
        Just("0"), Just("-1"), Just("1"), Just("3"), Just("7"), Just("4294967296"), Just("18446744073709551615"),
        Just("5120"), Just("5121"), Just("5122"), Just("5123"), Just("5125"), Just("5126"),
        Just("\"VEC2\""), Just("\"VEC4\""), Just("\"SCALAR\""), Just("\"MAT4\""), Just("null"), Just("[]"), Just("{}"),
        Just("\"x.bin\""), Just("\"%C3%28\""), Just("\"data:,\""), Just("\"data:application/octet-stream;base64,AAAA\""),
    ]), 1..4)) {
        let dir = scratch("no_mangled_gltf_panics");
        let source = dir.join("source.gltf");
        save_gltf(&Mesh::plane(1.0, 1.0, 1), &source).expect("save");
        let mut json = std::fs::read_to_string(&source).expect("read");
        for (at, with) in edits {
            let tokens = value_tokens(&json);
            let (start, end) = tokens[at % tokens.len()];
            json = format!("{}{with}{}", &json[..start], &json[end..]);
        }
        let path = dir.join(format!("{}.gltf", CASE.fetch_add(1, Ordering::Relaxed)));
        std::fs::write(&path, json).expect("write");
        if let Ok(meshes) = load_gltf(&path) {
            for m in &meshes {
                prop_assert!(m.validate().is_ok());
            }
        }
    }

    #[test]
    fn no_glb_bytes_panic(header in proptest::collection::vec(any::<u8>(), 0..40), length in any::<u32>()) {
        let dir = scratch("no_glb_bytes_panic");
        let mut bytes = b"glTF".to_vec();
        bytes.extend(2u32.to_le_bytes());
        bytes.extend(length.to_le_bytes());
        bytes.extend(header);
        let path = dir.join(format!("{}.glb", CASE.fetch_add(1, Ordering::Relaxed)));
        std::fs::write(&path, bytes).expect("write");
        prop_assert!(load_gltf(&path).is_err());
    }
}

/// Byte ranges of the numbers and of the short strings in `json`.
fn value_tokens(json: &str) -> Vec<(usize, usize)> {
    let b = json.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'"' {
            let end = i + 1 + json[i + 1..].find('"').unwrap_or(0) + 1;
            if end - i < 64 {
                out.push((i, end));
            }
            i = end;
        } else if b[i] == b'-' || b[i].is_ascii_digit() {
            let end = i + json[i..].find(|c: char| !(c == '-' || c == '.' || c.is_ascii_digit())).unwrap_or(0);
            out.push((i, end));
            i = end;
        } else {
            i += 1;
        }
    }
    out
}
