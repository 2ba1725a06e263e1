//! Loaders and writers: round trips, computed attributes, and a typed error
//! naming the file for every kind of bad input.

mod common;

use common::*;
use lucent_scene::glam::Vec3;
use lucent_scene::{Mesh, SceneError, load_gltf, load_obj, save_gltf, save_obj};

/// The vertices of each triangle corner in order: what a round trip must
/// keep even where a loader renumbers vertices.
fn corner_attributes(m: &Mesh) -> Vec<[f32; 8]> {
    m.indices
        .iter()
        .map(|&i| {
            let v = &m.vertices[i as usize];
            let mut out = [0.0; 8];
            out[..3].copy_from_slice(&v.position);
            out[3..6].copy_from_slice(&v.normal);
            out[6..].copy_from_slice(&v.uv);
            out
        })
        .collect()
}

fn shapes() -> Vec<Mesh> {
    vec![Mesh::sphere(1.0, 16, 8), Mesh::torus(2.0, 0.5, 12, 8), Mesh::plane(2.0, 1.0, 2), Mesh::cube(1.0)]
}

fn assert_good(m: &Mesh) {
    m.validate().unwrap_or_else(|e| panic!("{e}"));
    assert_tangent_frames(m);
}

const QUAD_OBJ: &str = "\
# a unit quad facing +z, as a single polygon
o quad
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 1
vt 1 1
vt 1 0
vt 0 0
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
";

#[test]
fn obj_with_everything() {
    let dir = scratch("obj_with_everything");
    let path = write(&dir.join("quad.obj"), QUAD_OBJ);
    let meshes = load_obj(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(meshes.len(), 1);
    let m = &meshes[0];
    assert_eq!(m.name, format!("{}#0 (quad)", path.display()));
    assert_eq!((m.vertices.len(), m.triangle_count()), (4, 2));
    assert_good(m);
    assert_winding_matches_normals(m, 0.999);
    assert_handedness(m);
    assert!(m.vertices.iter().all(|v| v.normal == [0.0, 0.0, 1.0]));
    // UVs as stored: the file's (0, 1) at the origin stays (0, 1).
    assert_eq!(m.vertices[0].uv, [0.0, 1.0]);
}

#[test]
fn obj_without_normals_gets_outward_normals() {
    let dir = scratch("obj_without_normals");
    // A cube of 8 shared corners, faces counter-clockwise from outside.
    let cube = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
                f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";
    let m = &load_obj(write(&dir.join("cube.obj"), cube)).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_eq!((m.vertices.len(), m.triangle_count()), (8, 12));
    assert_good(m);
    for v in &m.vertices {
        let (p, n) = (Vec3::from(v.position), Vec3::from(v.normal));
        assert!(n.dot(p.normalize()) > 0.5, "normal {n} at {p} does not point outwards");
        assert_eq!(v.uv, [0.0, 0.0], "no UVs in the file");
    }
    assert_winding_matches_normals(m, 0.3);

    // A sphere written with positions and UVs only.
    let sphere = Mesh::sphere(1.0, 24, 12);
    let mut text = String::new();
    for v in &sphere.vertices {
        let ([x, y, z], [s, t]) = (v.position, v.uv);
        text += &format!("v {x} {y} {z}\nvt {s} {t}\n");
    }
    for t in sphere.indices.chunks_exact(3) {
        let [a, b, c] = [t[0] + 1, t[1] + 1, t[2] + 1];
        text += &format!("f {a}/{a} {b}/{b} {c}/{c}\n");
    }
    let m = &load_obj(write(&dir.join("sphere.obj"), text)).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_good(m);
    for v in &m.vertices {
        let (p, n) = (Vec3::from(v.position), Vec3::from(v.normal));
        assert!(n.dot(p.normalize()) > 0.98, "normal {n} at {p} is not radial");
    }
}

#[test]
fn obj_round_trip_keeps_every_corner() {
    let dir = scratch("obj_round_trip");
    for shape in shapes() {
        let path = dir.join(format!("{}.obj", shape.name));
        save_obj(&shape, &path).unwrap_or_else(|e| panic!("{e}"));
        let back = load_obj(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(back.len(), 1);
        let back = &back[0];
        assert_eq!(back.name, format!("{}#0 ({})", path.display(), shape.name));
        assert_eq!(back.vertices.len(), shape.vertices.len());
        let (a, b) = (corner_attributes(&shape), corner_attributes(back));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert_close(x, y, 1e-6, &shape.name);
        }
        // Tangents are recomputed (OBJ has none) and keep the handedness.
        assert_good(back);
        assert_handedness(back);
    }
}

#[test]
fn gltf_round_trip_is_exact() {
    let dir = scratch("gltf_round_trip");
    for shape in shapes() {
        let path = dir.join(format!("{}.gltf", shape.name));
        save_gltf(&shape, &path).unwrap_or_else(|e| panic!("{e}"));
        let back = load_gltf(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(back.len(), 1);
        let back = &back[0];
        assert_eq!(back.name, format!("{}#0 ({})", path.display(), shape.name));
        assert_eq!(back.indices, shape.indices);
        assert_eq!(back.vertices.len(), shape.vertices.len());
        for (a, b) in shape.vertices.iter().zip(&back.vertices) {
            assert_close(floats(a), floats(b), 1e-6, &shape.name);
        }
    }
}

fn floats(v: &lucent_scene::Vertex) -> &[f32] {
    bytemuck::cast_slice(std::slice::from_ref(v))
}

#[test]
fn gltf_with_a_bin_beside_it_and_glb() {
    let dir = scratch("gltf_bin_and_glb");
    let cube = Mesh::cube(1.0);
    write(&dir.join("cube data.bin"), buffer_of(&cube));
    let path = write(&dir.join("cube.gltf"), gltf_json(&dir, &cube, Some("cube%20data.bin")));
    let back = &load_gltf(&path).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_eq!((&back.vertices, &back.indices), (&cube.vertices, &cube.indices));

    let path = write(&dir.join("cube.glb"), glb(&gltf_json(&dir, &cube, None), Some(&buffer_of(&cube))));
    let back = &load_gltf(&path).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_eq!((&back.vertices, &back.indices), (&cube.vertices, &cube.indices));
}

#[test]
fn gltf_without_normals_or_tangents_gets_them() {
    let dir = scratch("gltf_without_normals");
    let sphere = Mesh::sphere(1.0, 24, 12);
    let json = gltf_json(&dir, &sphere, Some("sphere.bin"));
    write(&dir.join("sphere.bin"), buffer_of(&sphere));
    let json = json.replace(r#""NORMAL": 1, "#, "").replace(r#", "TANGENT": 3"#, "");
    let m = &load_gltf(write(&dir.join("bare.gltf"), json)).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_good(m);
    assert_handedness(m);
    for v in &m.vertices {
        let (p, n) = (Vec3::from(v.position), Vec3::from(v.normal));
        assert!(n.dot(p.normalize()) > 0.98, "normal {n} at {p} is not radial");
    }
}

#[test]
fn gltf_strips_and_fans_become_lists() {
    let dir = scratch("gltf_strips_and_fans");
    let plane = Mesh::plane(1.0, 1.0, 1);
    // Without indices, the four vertices in order: 0 1 2 3.
    let json = gltf_json(&dir, &plane, Some("plane.bin"));
    write(&dir.join("plane.bin"), buffer_of(&plane));
    for (mode, expected) in [(5, [0, 1, 2, 1, 3, 2]), (6, [1, 2, 0, 2, 3, 0])] {
        let path = dir.join(format!("mode{mode}.gltf"));
        write(&path, json.replace(r#""indices": 4, "mode": 4"#, &format!(r#""mode": {mode}"#)));
        let m = &load_gltf(&path).unwrap_or_else(|e| panic!("{e}"))[0];
        assert_eq!(m.indices, expected, "mode {mode}");
    }
}

#[test]
fn mesh_without_uvs_gets_an_arbitrary_frame() {
    let dir = scratch("no_uvs");
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n";
    let m = &load_obj(write(&dir.join("tri.obj"), text)).unwrap_or_else(|e| panic!("{e}"))[0];
    assert_good(m);
    assert!(m.vertices.iter().all(|v| v.uv == [0.0, 0.0] && v.tangent[3] == 1.0));
}

#[test]
fn every_bad_input_gives_a_typed_error_naming_the_file() {
    let dir = scratch("bad_inputs");
    let expected = [
        ("obj: missing file", "Io"),
        ("obj: a directory", "Io"),
        ("obj: empty file", "Empty"),
        ("obj: only vertices", "Empty"),
        ("obj: truncated in a v line", "Parse"),
        ("obj: garbage bytes", "Parse"),
        ("obj: face past the last vertex", "Parse"),
        ("obj: index 0", "Parse"),
        ("obj: relative uv index before the first (panics in tobj)", "Parse"),
        ("obj: mixed face forms", "Parse"),
        ("obj: NaN position", "InvalidMesh"),
        ("gltf: missing file", "Io"),
        ("gltf: a directory", "Io"),
        ("gltf: empty file", "Parse"),
        ("gltf: truncated", "Parse"),
        ("gltf: garbage bytes", "Parse"),
        ("gltf: bad JSON", "Parse"),
        ("gltf: not glTF JSON", "Parse"),
        ("gltf: missing .bin", "MissingReference"),
        ("gltf: URI escapes that are not UTF-8 (panics in gltf)", "Parse"),
        ("gltf: .bin too short", "Parse"),
        ("gltf: float indices (unreachable! in gltf)", "Parse"),
        ("gltf: POSITION of the wrong type (debug assertion in gltf)", "Parse"),
        ("gltf: empty accessor (overflow in gltf)", "Parse"),
        ("gltf: accessor past its view", "Parse"),
        ("gltf: index out of range", "InvalidMesh"),
        ("gltf: POSITION names no accessor (panics in gltf's validator)", "Parse"),
        ("gltf: only points", "Empty"),
        ("glb: header shorter than itself (panics in gltf)", "Parse"),
        ("glb: cut short", "Parse"),
        ("glb: no BIN chunk", "Parse"),
    ];
    let results = bad_inputs(&dir);
    assert_eq!(results.len(), expected.len());
    for ((what, path, result), (expected_what, expected_kind)) in results.iter().zip(expected) {
        assert_eq!(*what, expected_what);
        let e = match result {
            Ok(m) => panic!("{what}: loaded {} meshes", m.len()),
            Err(e) => e,
        };
        assert_eq!(kind(e), expected_kind, "{what}: {e}");
        let file = path.file_name().and_then(|f| f.to_str()).expect("file name");
        assert!(e.to_string().contains(file), "{what}: the message does not name {file}: {e}");
    }
}

#[test]
fn writers_refuse_what_loaders_would_refuse() {
    let dir = scratch("writers_refuse");
    let empty = Mesh { name: "nothing".into(), ..Mesh::default() };
    let mut broken = Mesh::cube(1.0);
    broken.indices.push(0);
    for m in [&empty, &broken] {
        assert!(matches!(save_obj(m, dir.join("x.obj")), Err(SceneError::InvalidMesh { .. })));
        assert!(matches!(save_gltf(m, dir.join("x.gltf")), Err(SceneError::InvalidMesh { .. })));
    }
    let e = save_obj(&Mesh::cube(1.0), dir.join("no such folder").join("x.obj")).expect_err("no folder");
    assert!(matches!(e, SceneError::Write { .. }) && e.to_string().contains("no such folder"), "{e}");
}

#[test]
fn validate_names_the_mesh_and_the_problem() {
    let mut m = Mesh::cube(1.0);
    m.vertices[3].normal = [0.0, 2.0, 0.0];
    let e = m.validate().expect_err("long normal").to_string();
    assert!(e.contains("cube") && e.contains("vertex 3") && e.contains("length 2"), "{e}");
    let mut m = Mesh::cube(1.0);
    m.vertices[5].uv[0] = f32::INFINITY;
    assert!(m.validate().expect_err("inf").to_string().contains("vertex 5 has a non-finite uv"));
}

#[test]
fn gltf_buffers_outside_the_models_folder_are_refused_unless_allowed() {
    use lucent_scene::{GltfOptions, load_gltf_with};
    let dir = scratch("gltf_confinement");
    let model = dir.join("model");
    std::fs::create_dir_all(&model).unwrap();
    let cube = Mesh::cube(1.0);
    let outside = write(&dir.join("outside.bin"), buffer_of(&cube));
    let absolute = outside.to_str().unwrap().replace('\\', "/");
    let mut cases = vec![
        ("parent", "../outside.bin".to_string()),
        ("parent after a dot", "./../outside.bin".to_string()),
        ("absolute", absolute.clone()),
        ("file URI", format!("file://{absolute}")),
    ];
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&outside, model.join("link.bin")).unwrap();
        cases.push(("a link leading out", "link.bin".to_string()));
    }
    let open = GltfOptions { confine_to_folder: false, ..GltfOptions::default() };
    for (what, uri) in &cases {
        let path = write(&model.join(format!("{}.gltf", what.replace(' ', "-"))), gltf_json(&dir, &cube, Some(uri)));
        let e = load_gltf(&path).expect_err(what);
        assert!(matches!(e, SceneError::OutsideFolder { .. }), "{what}: {e}");
        let message = e.to_string();
        assert!(message.contains(uri.as_str()) && message.contains("outside the model's folder"), "{what}: {message}");
        // The caller can opt out for files it trusts.
        let back = load_gltf_with(&path, open).unwrap_or_else(|e| panic!("{what}, opted out: {e}"));
        assert_eq!(back[0].indices, cube.indices, "{what}");
    }
    // Inside the folder, and data: URIs, load as before.
    write(&model.join("cube.bin"), buffer_of(&cube));
    let beside = write(&model.join("beside.gltf"), gltf_json(&dir, &cube, Some("./cube.bin")));
    assert_eq!(load_gltf(&beside).unwrap()[0].indices, cube.indices);
    save_gltf(&cube, model.join("embedded.gltf")).unwrap();
    assert_eq!(load_gltf(model.join("embedded.gltf")).unwrap()[0].indices, cube.indices);
}

/// A file that claims more than its limits allow fails with `OverLimit`
/// before anything is built, naming the count and the field to raise: the
/// file size (from its metadata), the vertices an OBJ declares, the indices
/// its faces imply (a fan of k corners is k - 2 triangles), and the counts a
/// glTF's accessors claim (2^31 positions with no data behind them).
#[test]
fn files_over_their_limits_fail_before_allocating() {
    use lucent_scene::{GltfOptions, MeshLimits, load_gltf_with, load_obj_with, parse_gltf, parse_obj};
    let dir = scratch("mesh_limits");
    let over = |e: SceneError, what: &str, field: &str| {
        let message = e.to_string();
        assert!(matches!(e, SceneError::OverLimit { .. }), "{message}");
        assert!(message.contains(what) && message.contains(&format!("MeshLimits::{field}")), "{message}");
    };
    let triangle = write(&dir.join("triangle.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let small = MeshLimits { file_bytes: 16, ..MeshLimits::default() };
    over(load_obj_with(&triangle, &small).unwrap_err(), "32 bytes", "file_bytes");
    assert_eq!(load_obj_with(&triangle, &MeshLimits { file_bytes: 32, ..small }).unwrap().len(), 1);

    let few = MeshLimits { vertices: 2, ..MeshLimits::default() };
    over(parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", &few).unwrap_err(), "3 vertices", "vertices");
    // One face of 1000 corners implies 998 triangles, 2994 indices.
    let mut fan = String::new();
    for k in 0..1000 {
        let a = k as f32 * std::f32::consts::TAU / 1000.0;
        fan += &format!("v {} {} 0\n", a.cos(), a.sin());
    }
    fan += &format!("f {}\n", (1..=1000).map(|i| i.to_string()).collect::<Vec<_>>().join(" "));
    let tight = MeshLimits { indices: 2993, ..MeshLimits::default() };
    over(parse_obj(fan.as_bytes(), "fan.obj", &tight).unwrap_err(), "2994 indices", "indices");
    let meshes = parse_obj(fan.as_bytes(), "fan.obj", &MeshLimits { indices: 2994, ..tight }).unwrap();
    assert_eq!(meshes[0].indices.len(), 2994);

    let huge = r#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":12}],
        "bufferViews":[{"buffer":0,"byteLength":12}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":2147483648,"type":"VEC3","min":[0,0,0],"max":[1,1,1]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]}"#;
    over(
        parse_gltf(huge.as_bytes(), dir.join("huge.gltf"), GltfOptions::default()).unwrap_err(),
        "2147483648 vertices",
        "vertices",
    );
    let path = write(&dir.join("huge.gltf"), huge);
    let e = load_gltf_with(
        &path,
        GltfOptions { limits: MeshLimits { file_bytes: 100, ..MeshLimits::default() }, ..GltfOptions::default() },
    );
    over(e.unwrap_err(), "bytes", "file_bytes");
}

/// Exported meshes under a full device, a file-size limit and a kill
/// part-way: the old file whole, every failure an error naming the file.
#[test]
fn an_exported_obj_is_never_lost() {
    lucent_file::faults::assert_writer_keeps_files("an_exported_obj_is_never_lost", "model.obj", |path, v| {
        save_obj(&Mesh::sphere(1.0, 16 + 8 * v as u32, 12), path)
    });
}

#[test]
fn an_exported_gltf_is_never_lost() {
    lucent_file::faults::assert_writer_keeps_files("an_exported_gltf_is_never_lost", "model.gltf", |path, v| {
        save_gltf(&Mesh::sphere(1.0, 16 + 8 * v as u32, 12), path)
    });
}
