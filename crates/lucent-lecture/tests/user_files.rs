//! A user's model and sky: fitted where the demo's own meshes were, read
//! once, and every bad file a typed error naming it (CPU only).

use lucent_lecture::user_files::{fitted, load_model, put_model, user_environment};
use lucent_lecture::{EnvMapKnobs, HwShadowMap, HwShadowMapKnobs, knobs_for};
use std::path::{Path, PathBuf};

fn shared(name: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models").join(name);
    assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
    path
}

fn temp(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("lucent-user-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

/// The model lands in the bounding box's centre and half diagonal of each
/// mesh it replaces, the objects keep their transforms and materials, and
/// the glTF's several meshes arrive as one.
#[test]
fn a_model_is_fitted_into_the_meshes_it_replaces() {
    let bunny = load_model(&shared("bunny/bunny.obj")).unwrap();
    assert_eq!(bunny.triangle_count(), 3674);
    let sets = vec![format!("model={}", shared("bunny/bunny.obj").display())];
    let plain = HwShadowMap::scene(&knobs_for::<HwShadowMap>(&[]).unwrap().typed()).unwrap();
    let with = HwShadowMap::scene(&knobs_for::<HwShadowMap>(&sets).unwrap().typed()).unwrap();
    assert_eq!(plain.objects.len(), with.objects.len());
    for (a, b) in plain.objects.iter().zip(&with.objects) {
        assert_eq!((a.transform, a.material, a.model), (b.transform, b.material, b.model));
    }
    assert_eq!(plain.meshes[0], with.meshes[0], "the floor stays");
    for i in 1..4 {
        let (before, after) = (plain.meshes[i].bounds().unwrap(), with.meshes[i].bounds().unwrap());
        assert!((before.center() - after.center()).length() < 1e-5, "mesh {i} centred: {before:?} {after:?}");
        assert!((before.radius() - after.radius()).abs() < 1e-5 * before.radius(), "mesh {i} scaled");
        assert_eq!(with.meshes[i].triangle_count(), 3674);
    }
    let duck = load_model(&shared("khronos/Duck/Duck.gltf")).unwrap();
    assert_eq!(duck.triangle_count(), 4212);
    let onto = lucent_scene::Aabb { min: lucent_scene::glam::Vec3::splat(-2.0), max: lucent_scene::glam::Vec3::ZERO };
    let b = fitted(&duck, onto).bounds().unwrap();
    assert!((b.center() - onto.center()).length() < 1e-5 && (b.radius() - onto.radius()).abs() < 1e-5);
}

/// Knobs without a model leave the scene alone.
#[test]
fn no_model_changes_nothing() {
    let knobs: HwShadowMapKnobs = knobs_for::<HwShadowMap>(&[]).unwrap().typed();
    let mut scene = HwShadowMap::scene(&knobs).unwrap();
    let before = scene.clone();
    let ids: Vec<_> = scene.objects.iter().map(|o| o.mesh).collect();
    assert!(!put_model(&mut scene, &knobs.model, &ids).unwrap());
    assert_eq!(scene, before);
}

#[test]
fn bad_models_and_skies_are_errors_that_name_the_file() {
    let not_obj = temp("broken.obj", b"v 1 2\nf 1 2 9\n");
    let empty = temp("empty.obj", b"# nothing\n");
    let cases = [
        (PathBuf::from("/nonexistent/lucent/model.obj"), "model.obj"),
        (not_obj, "broken.obj"),
        (empty, "empty.obj"),
        (temp("model.fbx", b"x"), "model.fbx"),
    ];
    for (path, name) in cases {
        let knobs = knobs_for::<HwShadowMap>(&[format!("model={}", path.display())]).unwrap();
        let e = HwShadowMap::scene(&knobs.typed()).unwrap_err().to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    let square = temp("square.png", &png(4, 4));
    let knobs = knobs_for::<lucent_lecture::EnvMap>(&[format!("environment={}", square.display())]).unwrap();
    let e = user_environment(&knobs.typed::<EnvMapKnobs>().environment, 16).unwrap_err().to_string();
    assert!(e.contains("square.png is 4x4") && e.contains("twice as wide"), "{e}");
    for (w, h) in [(8, 4), (16, 12)] {
        let sky = temp(&format!("sky-{w}x{h}.png"), &png(w, h));
        let knobs = knobs_for::<lucent_lecture::EnvMap>(&[format!("environment={}", sky.display())]).unwrap();
        let cube = user_environment(&knobs.typed::<EnvMapKnobs>().environment, 8).unwrap().expect("a sky");
        assert!(cube.size() == 8 || cube.size() == w / 4, "{w}x{h}: a cube of {}", cube.size());
    }
}

fn png(w: u32, h: u32) -> Vec<u8> {
    let image = image::RgbaImage::from_fn(w, h, |x, y| image::Rgba([(x * 40) as u8, (y * 40) as u8, 90, 255]));
    let mut bytes = Vec::new();
    image.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).unwrap();
    bytes
}
