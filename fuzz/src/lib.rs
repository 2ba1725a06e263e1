//! The fuzz targets: every loader of untrusted input, as a function of the
//! bytes an attacker controls, that must return (an error is fine) and
//! never panic, hang or allocate without bound.
//!
//! The same functions run two ways: under AFL++ (`cargo xtask fuzz
//! TARGET`, coverage-guided, from `fuzz/afl`), and over every committed
//! input under `fuzz/regressions/TARGET/` in the normal test suite
//! (`tests/regressions.rs`), where each input that once crashed a target
//! stays as a test. Each target also checks what must hold of a success:
//! meshes that validate, textures of the size they claim.

use lucent_scene::{GltfOptions, MeshLimits};
use lucent_texture::{CubeMap, Role, TextureLimits, decode_with};

/// A fuzz target: returns on every input, panics only on a bug.
pub type Target = fn(&[u8]);

/// Every target, by name, as `cargo xtask fuzz` and the regression test
/// call them.
pub const TARGETS: &[(&str, Target)] = &[
    ("obj", obj),
    ("gltf", gltf),
    ("png", png),
    ("jpeg", jpeg),
    ("hdr", hdr),
    ("cube_cross", cube_cross),
    ("equirect", equirect),
    ("cli", cli),
];

/// The fuzzing limits: small enough that one input runs in milliseconds
/// (a 1 M texel image), so that a hang is a bug and not a large image.
fn texture_limits() -> TextureLimits {
    TextureLimits { max_dimension: 4096, max_texels: 1 << 20 }
}

fn mesh_limits() -> MeshLimits {
    MeshLimits { file_bytes: 1 << 20, vertices: 1 << 16, indices: 1 << 18 }
}

fn check_meshes(result: Result<Vec<lucent_scene::Mesh>, lucent_scene::SceneError>) {
    if let Ok(meshes) = result {
        assert!(!meshes.is_empty(), "a success has a mesh");
        for m in &meshes {
            m.validate().expect("a loaded mesh is valid");
        }
    }
}

/// An OBJ file's text.
pub fn obj(data: &[u8]) {
    check_meshes(lucent_scene::parse_obj(data, "fuzz.obj", &mesh_limits()));
}

/// A glTF file, JSON or binary (`.glb`); external buffers resolve inside an
/// empty folder, so only embedded and data-URI buffers load.
pub fn gltf(data: &[u8]) {
    let folder = std::env::temp_dir().join("lucent-fuzz-gltf");
    let _ = std::fs::create_dir_all(&folder);
    let options = GltfOptions { confine_to_folder: true, limits: mesh_limits() };
    check_meshes(lucent_scene::parse_gltf(data, folder.join("fuzz.gltf"), options));
    // The same bytes as a placed scene: node hierarchies (cycles, depth,
    // instancing past the vertex limit), materials and images too.
    if let Ok(scene) = lucent_scene::parse_gltf_scene(data, folder.join("fuzz.gltf"), options) {
        assert!(!scene.parts.is_empty(), "a success has a part");
        let placed: usize = scene.parts.iter().map(|p| p.mesh.vertices.len()).sum();
        assert!(placed as u64 <= options.limits.vertices, "placed vertices within the limit");
        for part in &scene.parts {
            part.mesh.validate().expect("a loaded part is valid");
            assert!(part.to_world.is_finite(), "a finite placement");
            assert!(part.material.is_none_or(|m| m < scene.materials.len()), "a material the file has");
        }
        for m in &scene.materials {
            assert!(m.base_color_texture.is_none_or(|t| t.image < scene.images.len()), "an image the file has");
        }
    }
}

fn image(data: &[u8], name: &str) -> Option<lucent_texture::Texture2d> {
    let limits = texture_limits();
    let t = decode_with(data, name, Role::Color, &limits).ok()?;
    assert!(u64::from(t.width()) * u64::from(t.height()) <= limits.max_texels, "within its limits");
    assert!(t.width() > 0 && t.height() > 0);
    Some(t)
}

/// A PNG file.
pub fn png(data: &[u8]) {
    image(data, "fuzz.png");
}

/// A JPEG file.
pub fn jpeg(data: &[u8]) {
    image(data, "fuzz.jpg");
}

/// A Radiance HDR file.
pub fn hdr(data: &[u8]) {
    image(data, "fuzz.hdr");
}

/// An image file (any format the loaders read) assembled as a horizontal
/// cube-map cross.
pub fn cube_cross(data: &[u8]) {
    if let Some(t) = image(data, "fuzz-cross.png")
        && let Ok(cube) = CubeMap::from_horizontal_cross(&t)
    {
        assert_eq!(cube.size() * 4, t.width());
    }
}

/// An image file resampled from an equirectangular panorama into a cube
/// map; the first byte picks the face size (1 to 64).
pub fn equirect(data: &[u8]) {
    let Some((&first, rest)) = data.split_first() else { return };
    if let Some(t) = image(rest, "fuzz-panorama.png") {
        let face = u32::from(first % 64) + 1;
        if let Ok(cube) = CubeMap::from_equirect(&t, face) {
            assert_eq!(cube.size(), face);
        }
    }
}

/// A demo's command line, arguments separated by NUL or newline bytes:
/// `--size`, `--set` and the rest, then the knobs of demos with every kind
/// of knob (float, int, colour, choice, bool).
pub fn cli(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let args: Vec<String> = text.split(['\0', '\n']).map(str::to_string).collect();
    let Ok(options) = lucent_demos::Options::parse(args) else { return };
    let (w, h) = options.size;
    assert!((1..=8192).contains(&w) && (1..=8192).contains(&h), "{w}x{h}");
    let _ = lucent_demos::knobs_for::<lucent_demos::Shiny>(&options.sets);
    let _ = lucent_demos::knobs_for::<lucent_demos::GlslDispersion>(&options.sets);
    let _ = lucent_demos::knobs_for::<lucent_demos::HwShadowMap>(&options.sets);
    let _ = lucent_demos::knobs_for::<lucent_demos::DynamicAo>(&options.sets);
}
