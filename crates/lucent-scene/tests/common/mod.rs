//! Checks shared by the test files: mesh invariants, scratch folders and
//! the warnings the loaders log.
#![allow(dead_code)]

use lucent_scene::glam::{Vec2, Vec3, Vec4};
use lucent_scene::{Mesh, SceneError, Vertex, load_gltf, load_obj, save_gltf};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Every warning logged while a test binary runs, so a test can find its
/// own (the tests of a file run in parallel and name different files).
static WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            WARNINGS.lock().unwrap().push(record.args().to_string());
        }
    }
    fn flush(&self) {}
}

/// Starts keeping warnings; call it before the load whose warning a test
/// looks for.
pub fn capture_warnings() {
    static LOGGER: Capture = Capture;
    // Another test of the binary may have installed it already.
    let _ = log::set_logger(&LOGGER);
    log::set_max_level(log::LevelFilter::Warn);
}

/// The warnings kept so far that contain `file`.
pub fn warnings_about(file: &str) -> Vec<String> {
    WARNINGS.lock().unwrap().iter().filter(|w| w.contains(file)).cloned().collect()
}

/// A fresh folder for one test's files, removed when the test is done.
pub fn scratch(test: &str) -> lucent_file::Scratch {
    lucent_file::Scratch::new("lucent-scene", test).expect("create scratch dir")
}

pub fn corners(m: &Mesh) -> impl Iterator<Item = [usize; 3]> + '_ {
    m.indices.chunks_exact(3).map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
}

pub fn pos(m: &Mesh, i: usize) -> Vec3 {
    Vec3::from(m.vertices[i].position)
}

/// Every triangle's winding normal agrees with its corners' normals by at
/// least `min_cos` (skipping zero-area triangles).
pub fn assert_winding_matches_normals(m: &Mesh, min_cos: f32) {
    for (k, [a, b, c]) in corners(m).enumerate() {
        let g = (pos(m, b) - pos(m, a)).cross(pos(m, c) - pos(m, a));
        let Some(g) = g.try_normalize() else { continue };
        for i in [a, b, c] {
            let cos = g.dot(Vec3::from(m.vertices[i].normal));
            assert!(cos >= min_cos, "{}: triangle {k} winds against the normal of vertex {i} (cos {cos})", m.name);
        }
    }
}

/// Unit tangents perpendicular to unit normals with `w = ±1`.
pub fn assert_tangent_frames(m: &Mesh) {
    for (i, v) in m.vertices.iter().enumerate() {
        let (t, n) = (Vec4::from(v.tangent), Vec3::from(v.normal));
        assert!((t.truncate().length() - 1.0).abs() < 1e-5, "{}: vertex {i} tangent {t} is not unit", m.name);
        assert!(t.truncate().dot(n).abs() < 1e-5, "{}: vertex {i} tangent {t} is not perpendicular to {n}", m.name);
        assert!(t.w == 1.0 || t.w == -1.0, "{}: vertex {i} tangent w = {}", m.name, t.w);
    }
}

/// The directions of +u and +v across a triangle, from its positions and UVs.
pub fn uv_directions(m: &Mesh, [a, b, c]: [usize; 3]) -> Option<(Vec3, Vec3)> {
    let uv = |i: usize| Vec2::from(m.vertices[i].uv);
    let (e1, e2) = (pos(m, b) - pos(m, a), pos(m, c) - pos(m, a));
    let (d1, d2) = (uv(b) - uv(a), uv(c) - uv(a));
    let det = d1.x * d2.y - d2.x * d1.y;
    if det.abs() < 1e-9 {
        return None;
    }
    let du = (e1 * d2.y - e2 * d1.y) / det;
    let dv = (e2 * d1.x - e1 * d2.x) / det;
    Some((du.try_normalize()?, dv.try_normalize()?))
}

/// Every corner's tangent follows +u and its bitangent `w * cross(n, t)`
/// follows +v of the triangle it belongs to.
pub fn assert_handedness(m: &Mesh) {
    for (k, tri) in corners(m).enumerate() {
        let Some((du, dv)) = uv_directions(m, tri) else { continue };
        for i in tri {
            let v = &m.vertices[i];
            let t = Vec3::from_slice(&v.tangent[..3]);
            let b = v.tangent[3] * Vec3::from(v.normal).cross(t);
            assert!(t.dot(du) > 0.0, "{}: triangle {k} vertex {i}: tangent {t} against +u {du}", m.name);
            assert!(b.dot(dv) > 0.0, "{}: triangle {k} vertex {i}: bitangent {b} against +v {dv}", m.name);
        }
    }
}

/// Welds vertices by position, so that UV seams and split poles do not
/// count as borders, then checks that every edge has exactly two triangles,
/// which run it in opposite directions (a closed, consistently wound surface).
pub fn assert_closed(m: &Mesh) {
    let mut ids: HashMap<[i64; 3], usize> = HashMap::new();
    let mut weld = |p: Vec3| {
        let key = (p * 1e4).round().to_array().map(|x| x as i64);
        let next = ids.len();
        *ids.entry(key).or_insert(next)
    };
    let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
    for (k, [a, b, c]) in corners(m).enumerate() {
        let [a, b, c] = [a, b, c].map(|i| weld(pos(m, i)));
        assert!(a != b && b != c && c != a, "{}: triangle {k} collapses when welded", m.name);
        for e in [(a, b), (b, c), (c, a)] {
            *directed.entry(e).or_default() += 1;
        }
    }
    for (&(a, b), &count) in &directed {
        assert_eq!(count, 1, "{}: edge {a}->{b} is run {count} times in the same direction", m.name);
        assert_eq!(directed.get(&(b, a)), Some(&1), "{}: edge {a}-{b} has only one triangle", m.name);
    }
}

/// Asserts `a` and `b` are within `tol` component by component.
pub fn assert_close(a: &[f32], b: &[f32], tol: f32, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol, "{what}: {a:?} != {b:?}");
    }
}

pub fn write(path: &Path, bytes: impl AsRef<[u8]>) -> PathBuf {
    std::fs::write(path, bytes).expect("write test file");
    path.to_owned()
}

/// The binary buffer `save_gltf` embeds, rebuilt here to write `.bin` and
/// `.glb` variants of the same file.
pub fn buffer_of(m: &Mesh) -> Vec<u8> {
    let mut bin = Vec::new();
    let floats = |bin: &mut Vec<u8>, f: &dyn Fn(&Vertex) -> Vec<f32>| {
        for v in &m.vertices {
            bin.extend(f(v).iter().flat_map(|x| x.to_le_bytes()));
        }
    };
    floats(&mut bin, &|v| v.position.to_vec());
    floats(&mut bin, &|v| v.normal.to_vec());
    floats(&mut bin, &|v| v.uv.to_vec());
    floats(&mut bin, &|v| vec![v.tangent[0], v.tangent[1], v.tangent[2], -v.tangent[3]]);
    bin.extend(m.indices.iter().flat_map(|i| i.to_le_bytes()));
    bin
}

/// `save_gltf`'s JSON for `m` with the embedded buffer's URI replaced by
/// `uri`, or removed (a GLB's own buffer) for `None`.
pub fn gltf_json(dir: &Path, m: &Mesh, uri: Option<&str>) -> String {
    let path = dir.join("source.gltf");
    save_gltf(m, &path).unwrap_or_else(|e| panic!("{e}"));
    let json = std::fs::read_to_string(&path).expect("read back");
    let key = ", \"uri\": \"";
    let start = json.find(key).expect("a uri");
    let end = start + key.len() + json[start + key.len()..].find('"').expect("closing quote") + 1;
    let replacement = uri.map_or(String::new(), |u| format!("{key}{u}\""));
    format!("{}{}{}", &json[..start], replacement, &json[end..])
}

pub fn glb(json: &str, bin: Option<&[u8]>) -> Vec<u8> {
    let mut json = json.as_bytes().to_vec();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let mut chunks = Vec::new();
    chunks.extend((json.len() as u32).to_le_bytes());
    chunks.extend(b"JSON");
    chunks.extend(&json);
    if let Some(bin) = bin {
        chunks.extend((bin.len() as u32).to_le_bytes());
        chunks.extend(b"BIN\0");
        chunks.extend(bin);
    }
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    out.extend((12 + chunks.len() as u32).to_le_bytes());
    out.extend(chunks);
    out
}

/// What a loader makes of one file.
pub type Loaded = Result<Vec<Mesh>, SceneError>;

/// A loader, as the bad-input table names it.
type Loader = fn(&Path) -> Loaded;

/// Every bad input of the brief: what it is, its file, and what loading it gave.
pub fn bad_inputs(dir: &Path) -> Vec<(&'static str, PathBuf, Loaded)> {
    let obj = |name: &str, text: &[u8]| write(&dir.join(name), text);
    let cube = Mesh::cube(1.0);
    let good_json = gltf_json(dir, &cube, Some("cube.bin"));
    write(&dir.join("cube.bin"), buffer_of(&cube));
    let gltf = |name: &str, text: &str| write(&dir.join(name), text);
    let buffer_length = format!("\"byteLength\": {}, \"uri\"", buffer_of(&cube).len());
    assert!(good_json.contains(&buffer_length));
    let mut saved = std::fs::read(dir.join("source.gltf")).expect("saved");
    saved.truncate(saved.len() / 2);
    std::fs::create_dir_all(dir.join("folder.obj")).expect("mkdir");
    std::fs::create_dir_all(dir.join("folder.gltf")).expect("mkdir");

    let cases: Vec<(&str, PathBuf, Loader)> = vec![
        ("obj: missing file", dir.join("missing.obj"), |p| load_obj(p)),
        ("obj: a directory", dir.join("folder.obj"), |p| load_obj(p)),
        ("obj: empty file", obj("empty.obj", b""), |p| load_obj(p)),
        ("obj: only vertices", obj("points.obj", b"v 0 0 0\nv 1 0 0\n"), |p| load_obj(p)),
        ("obj: truncated in a v line", obj("cut.obj", b"v 0 0 0\nv 1 0 0\nv 1 1"), |p| load_obj(p)),
        ("obj: garbage bytes", obj("garbage.obj", &[0x89, b'P', b'N', b'G', 0xff, 0xfe, 0, 1, 2]), |p| load_obj(p)),
        ("obj: face past the last vertex", obj("far.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), |p| load_obj(p)),
        ("obj: index 0", obj("zero.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), |p| load_obj(p)),
        (
            "obj: relative uv index before the first (panics in tobj)",
            obj("relative.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/-3 2/1 3/1\n"),
            |p| load_obj(p),
        ),
        (
            "obj: mixed face forms",
            obj("mixed.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n"),
            |p| load_obj(p),
        ),
        ("obj: NaN position", obj("nan.obj", b"v 0 0 0\nv 1 0 0\nv 0 NaN 0\nf 1 2 3\n"), |p| load_obj(p)),
        ("gltf: missing file", dir.join("missing.gltf"), |p| load_gltf(p)),
        ("gltf: a directory", dir.join("folder.gltf"), |p| load_gltf(p)),
        ("gltf: empty file", gltf("empty.gltf", ""), |p| load_gltf(p)),
        ("gltf: truncated", write(&dir.join("cut.gltf"), &saved), |p| load_gltf(p)),
        ("gltf: garbage bytes", obj("garbage.gltf", &[0x89, b'P', b'N', b'G', 0xff, 0xfe, 0, 1, 2]), |p| load_gltf(p)),
        ("gltf: bad JSON", gltf("bad.gltf", r#"{"asset": {"version": "2.0"}, "meshes": [}"#), |p| load_gltf(p)),
        ("gltf: not glTF JSON", gltf("other.gltf", r#"{"hello": "world"}"#), |p| load_gltf(p)),
        ("gltf: missing .bin", gltf("nobin.gltf", &good_json.replace("cube.bin", "gone.bin")), |p| load_gltf(p)),
        (
            "gltf: URI escapes that are not UTF-8 (panics in gltf)",
            gltf("escape.gltf", &good_json.replace("cube.bin", "%FF.bin")),
            |p| load_gltf(p),
        ),
        (
            "gltf: .bin too short",
            gltf("short.gltf", &good_json.replace(&buffer_length, "\"byteLength\": 9999, \"uri\"")),
            |p| load_gltf(p),
        ),
        (
            "gltf: float indices (unreachable! in gltf)",
            gltf("float_indices.gltf", &good_json.replace("\"componentType\": 5125", "\"componentType\": 5126")),
            |p| load_gltf(p),
        ),
        (
            "gltf: POSITION of the wrong type (debug assertion in gltf)",
            gltf("vec2.gltf", &good_json.replace("\"type\": \"VEC3\", \"min\"", "\"type\": \"VEC2\", \"min\"")),
            |p| load_gltf(p),
        ),
        (
            "gltf: empty accessor (overflow in gltf)",
            gltf(
                "count0.gltf",
                &good_json
                    .replace("\"count\": 24, \"type\": \"VEC3\", \"min\"", "\"count\": 0, \"type\": \"VEC3\", \"min\""),
            ),
            |p| load_gltf(p),
        ),
        (
            "gltf: accessor past its view",
            gltf("past.gltf", &good_json.replace("\"count\": 36", "\"count\": 37")),
            |p| load_gltf(p),
        ),
        (
            "gltf: index out of range",
            write(&dir.join("range.gltf"), {
                let mut bin = buffer_of(&cube);
                let n = bin.len();
                bin[n - 4..].copy_from_slice(&99u32.to_le_bytes());
                write(&dir.join("range.bin"), bin);
                good_json.replace("cube.bin", "range.bin")
            }),
            |p| load_gltf(p),
        ),
        (
            "gltf: POSITION names no accessor (panics in gltf's validator)",
            gltf("dangling.gltf", &good_json.replace("\"POSITION\": 0", "\"POSITION\": 9")),
            |p| load_gltf(p),
        ),
        ("gltf: only points", gltf("points.gltf", &good_json.replace("\"mode\": 4", "\"mode\": 0")), |p| load_gltf(p)),
        (
            "glb: header shorter than itself (panics in gltf)",
            obj("tiny.glb", &{
                let mut b = b"glTF".to_vec();
                b.extend(2u32.to_le_bytes());
                b.extend(4u32.to_le_bytes());
                b.extend([0; 16]);
                b
            }),
            |p| load_gltf(p),
        ),
        ("glb: cut short", obj("cut.glb", &glb(&gltf_json(dir, &cube, None), Some(&buffer_of(&cube)))[..40]), |p| {
            load_gltf(p)
        }),
        ("glb: no BIN chunk", obj("nobin.glb", &glb(&gltf_json(dir, &cube, None), None)), |p| load_gltf(p)),
    ];
    cases.into_iter().map(|(what, path, load)| (what, path.clone(), load(&path))).collect()
}

pub fn kind(e: &SceneError) -> &'static str {
    match e {
        SceneError::Io { .. } => "Io",
        SceneError::Write { .. } => "Write",
        SceneError::MissingReference { .. } => "MissingReference",
        SceneError::Parse { .. } => "Parse",
        SceneError::Empty { .. } => "Empty",
        SceneError::InvalidMesh { .. } => "InvalidMesh",
        SceneError::OutsideFolder { .. } => "OutsideFolder",
        SceneError::Lens { .. } => "Lens",
        SceneError::OverLimit { .. } => "OverLimit",
        SceneError::ForeignMesh { .. } => "ForeignMesh",
        SceneError::MissingMesh { .. } => "MissingMesh",
        SceneError::Object { .. } => "Object",
    }
}
