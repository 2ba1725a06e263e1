//! The shared real models broken the ways real files break: a buffer that
//! is not beside the model, an extension the file requires and lucent does
//! not read, an image lucent cannot decode, a primitive without normals.
//! Each is a typed error or a logged repair that names the file and the
//! part, never a panic and never a silent change.

mod common;

use common::{capture_warnings, scratch, warnings_about, write};
use lucent_scene::{SceneError, load_gltf_scene};
use std::path::{Path, PathBuf};

fn shared(name: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models").join(name);
    assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
    path
}

/// The Duck's JSON with the data URI that starts with `prefix` replaced.
fn duck_with_uri(prefix: &str, uri: &str) -> String {
    let text = std::fs::read_to_string(shared("khronos/Duck/Duck.gltf")).unwrap();
    let start = text.find(prefix).unwrap_or_else(|| panic!("the Duck has a {prefix} URI"));
    let end = start + text[start..].find('"').unwrap();
    format!("{}{uri}{}", &text[..start], &text[end..])
}

#[test]
fn a_buffer_missing_beside_the_model_is_named() {
    let dir = scratch("missing_buffer");
    let path = write(&dir.join("duck.gltf"), duck_with_uri("data:application/octet-stream;base64,", "Duck0.bin"));
    match load_gltf_scene(&path) {
        Err(SceneError::MissingReference { path: p, referenced, .. }) => {
            assert_eq!(p, path);
            assert_eq!(referenced, dir.join("Duck0.bin"));
        }
        other => panic!("expected the missing buffer named, got {other:?}"),
    }
}

#[test]
fn a_required_extension_is_refused_by_name() {
    let dir = scratch("required_extension");
    let text = std::fs::read_to_string(shared("khronos/Duck/Duck.gltf")).unwrap().replacen(
        '{',
        r#"{"extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"],"#,
        1,
    );
    let path = write(&dir.join("draco.gltf"), text.as_bytes());
    let e = load_gltf_scene(&path).expect_err("lucent reads no Draco");
    let message = e.to_string();
    assert!(matches!(e, SceneError::Parse { .. }), "{e:?}");
    for part in
        [path.display().to_string().as_str(), "requires the extension(s) KHR_draco_mesh_compression", "re-export"]
    {
        assert!(message.contains(part), "{message:?} lacks {part:?}");
    }
    // Used but not required: the file is readable without it.
    let optional = text.replacen(r#""extensionsRequired": ["KHR_draco_mesh_compression"],"#, "", 1);
    load_gltf_scene(write(&dir.join("optional.gltf"), optional)).expect("an optional extension is ignored");
}

#[test]
fn an_image_lucent_cannot_decode_drops_its_texture_with_a_warning() {
    capture_warnings();
    let dir = scratch("webp_image");
    // A 1x1 lossy WebP: a format glTF allows through EXT_texture_webp.
    let webp = "data:image/webp;base64,UklGRiQAAABXRUJQVlA4IBgAAAAwAQCdASoBAAEAAwA0JaQAA3AA/vuUAAA=";
    let path = write(&dir.join("webp.gltf"), duck_with_uri("data:image/png;base64,", webp));
    let scene = load_gltf_scene(&path).expect("the geometry is fine");
    assert!(!scene.images[0].is_readable());
    assert_eq!(scene.materials.len(), 1);
    assert_eq!(scene.materials[0].base_color_texture, None, "a texture nobody can decode is not offered");
    let warnings = warnings_about(&path.display().to_string());
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    for part in ["image 0", "image/webp", "1 material(s)", "convert the image to PNG or JPEG"] {
        assert!(warnings[0].contains(part), "{:?} lacks {part:?}", warnings[0]);
    }
    // The untouched Duck keeps its texture and says nothing.
    let duck = load_gltf_scene(shared("khronos/Duck/Duck.gltf")).unwrap();
    assert!(duck.images[0].is_readable());
    assert_eq!(duck.materials[0].base_color_texture.as_ref().map(|t| t.image), Some(0));
    assert!(warnings_about(&shared("khronos/Duck/Duck.gltf").display().to_string()).is_empty());
}

#[test]
fn a_primitive_without_normals_gets_smooth_ones_and_a_warning() {
    capture_warnings();
    let dir = scratch("no_normals");
    let text = std::fs::read_to_string(shared("khronos/Duck/Duck.gltf")).unwrap();
    assert_eq!(text.matches(r#""NORMAL": 1,"#).count(), 1);
    let path = write(&dir.join("flat.gltf"), text.replacen(r#""NORMAL": 1,"#, "", 1));
    let scene = load_gltf_scene(&path).expect("normals can be made");
    let given = load_gltf_scene(shared("khronos/Duck/Duck.gltf")).unwrap();
    let (made, given) = (&scene.parts[0].mesh, &given.parts[0].mesh);
    assert_eq!(made.vertices.len(), given.vertices.len());
    // The smooth normals agree with the exporter's on most of the Duck
    // (its hard edges, where the file splits vertices, are what differs).
    let close = made
        .vertices
        .iter()
        .zip(&given.vertices)
        .filter(|(a, b)| lucent_scene::glam::Vec3::from(a.normal).dot(b.normal.into()) > 0.9)
        .count();
    assert!(close * 10 > made.vertices.len() * 9, "{close} of {} normals near the file's", made.vertices.len());
    let warnings = warnings_about(&path.display().to_string());
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("#0") && warnings[0].contains("no NORMAL attribute"), "{:?}", warnings[0]);
}
