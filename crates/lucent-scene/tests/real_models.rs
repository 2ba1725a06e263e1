//! Models nobody here made, read as their authors placed them: the shared
//! Stanford bunny (OBJ, positions only) and Khronos's Duck and BoxTextured
//! (glTF with node matrices, embedded buffers, textures and samplers), with
//! what loads snapshotted; and the glTF layouts those two files do not use
//! (TRS nodes, an instanced and a mirrored part, several primitives and
//! materials, u8/u16/u32 indices, one interleaved buffer with a stride,
//! an image file beside the model), made here from BoxTextured's data and
//! checked against placements computed independently with glam.

mod common;

use common::{assert_tangent_frames, assert_winding_matches_normals, scratch, write};
use lucent_scene::glam::{Mat4, Quat, Vec3};
use lucent_scene::{
    GltfOptions, GltfScene, GltfWrap, Mesh, MeshLimits, SceneError, load_gltf, load_gltf_scene, load_gltf_scene_with,
    load_obj,
};
use lucent_texture::Role;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn shared(name: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models").join(name);
    assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
    path
}

/// FNV-1a over the positions rounded to 1e-4 of the model's extent: a
/// fingerprint of the placed geometry that survives last-bit differences.
fn position_hash(m: &Mesh) -> u64 {
    let b = m.bounds().expect("triangles");
    let unit = (b.max - b.min).length() * 1e-4;
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for v in &m.vertices {
        for x in v.position {
            for byte in ((x / unit).round() as i64).to_le_bytes() {
                h = (h ^ u64::from(byte)).wrapping_mul(0x100_0000_01b3);
            }
        }
    }
    h
}

/// Corners whose normal points against their triangle's winding: what a
/// placement must not change (a mirror that kept the winding would turn
/// every corner).
fn corners_against_winding(m: &Mesh) -> usize {
    common::corners(m)
        .flat_map(|[a, b, c]| {
            let g = (common::pos(m, b) - common::pos(m, a)).cross(common::pos(m, c) - common::pos(m, a));
            [a, b, c].map(|i| g.dot(Vec3::from(m.vertices[i].normal)) < 0.0)
        })
        .filter(|&against| against)
        .count()
}

fn v3(v: Vec3) -> String {
    format!("[{:.4}, {:.4}, {:.4}]", v.x, v.y, v.z)
}

/// What a placed mesh is, for the snapshot.
fn geometry(out: &mut String, m: &Mesh) {
    let b = m.bounds().expect("triangles");
    writeln!(out, "  world: {} vertices, {} triangles", m.vertices.len(), m.triangle_count()).unwrap();
    writeln!(out, "  bounds: {} to {}", v3(b.min), v3(b.max)).unwrap();
    writeln!(out, "  positions hash: {:016x}", position_hash(m)).unwrap();
    writeln!(out, "  corners whose normal is against the winding: {}", corners_against_winding(m)).unwrap();
}

fn summary(scene: &GltfScene, name: &str) -> String {
    let mut out = format!("{name}: {} parts\n", scene.parts.len());
    for (k, part) in scene.parts.iter().enumerate() {
        let cols = part.to_world.to_cols_array().map(|x| format!("{x:.4}")).join(", ");
        writeln!(
            out,
            "  part {k}: {} vertices, {} triangles, material {:?}, to_world [{cols}]",
            part.mesh.vertices.len(),
            part.mesh.triangle_count(),
            part.material
        )
        .unwrap();
    }
    for (k, m) in scene.materials.iter().enumerate() {
        writeln!(
            out,
            "  material {k}: {:?}, base colour {:?}, texture {:?}",
            m.name, m.base_color, m.base_color_texture
        )
        .unwrap();
    }
    for (k, image) in scene.images.iter().enumerate() {
        let texture = lucent_texture::decode(&image.bytes, &format!("{name} image {k}"), Role::Color)
            .unwrap_or_else(|e| panic!("{e}"));
        writeln!(
            out,
            "  image {k}: {:?}, {} bytes, decodes to {}x{}",
            image.mime_type,
            image.bytes.len(),
            texture.width(),
            texture.height()
        )
        .unwrap();
    }
    geometry(&mut out, &scene.world_mesh(name));
    out
}

#[test]
fn the_shared_models_load_as_placed() {
    let mut out = String::new();
    let bunny = load_obj(shared("bunny/bunny.obj")).unwrap_or_else(|e| panic!("{e}"));
    writeln!(out, "bunny.obj: {} meshes", bunny.len()).unwrap();
    for m in &bunny {
        assert_tangent_frames(m);
        geometry(&mut out, m);
    }
    for name in ["khronos/Duck/Duck.gltf", "khronos/BoxTextured/BoxTextured.gltf"] {
        let scene = load_gltf_scene(shared(name)).unwrap_or_else(|e| panic!("{e}"));
        let world = scene.world_mesh(name);
        assert_tangent_frames(&world);
        // Duck's own data has 4 of 12,636 corners whose normal is against
        // the winding; placing it must keep exactly those.
        let local: usize = load_gltf(shared(name)).unwrap().iter().map(corners_against_winding).sum();
        assert_eq!(corners_against_winding(&world), local, "{name}: the placement changed which way triangles face");
        out.push_str(&summary(&scene, name));
    }
    insta::assert_snapshot!(out);
}

/// The node matrix is applied: BoxTextured's root turns Z-up into Y-up
/// (its columns send mesh y to world -z and mesh z to world y), and Duck's
/// root scales by 0.01.
#[test]
fn node_matrices_move_the_meshes() {
    let boxed = load_gltf_scene(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap();
    let local = &load_gltf(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap()[0];
    let world = boxed.world_mesh("box");
    for (l, w) in local.vertices.iter().zip(&world.vertices) {
        let [x, y, z] = l.position;
        common::assert_close(&w.position, &[x, z, -y], 1e-6, "the root's rotation of a corner");
        let [nx, ny, nz] = l.normal;
        common::assert_close(&w.normal, &[nx, nz, -ny], 1e-6, "the root's rotation of a normal");
    }
    let duck = load_gltf_scene(shared("khronos/Duck/Duck.gltf")).unwrap();
    let (local, world) = (&load_gltf(shared("khronos/Duck/Duck.gltf")).unwrap()[0], duck.world_mesh("duck"));
    let (lb, wb) = (local.bounds().unwrap(), world.bounds().unwrap());
    common::assert_close(&(wb.max - wb.min).to_array(), &((lb.max - lb.min) * 0.01).to_array(), 1e-4, "0.01 scale");
}

/// A glTF of BoxTextured's vertices laid out as the shared files are not:
/// one buffer file with the vertices interleaved (position, 4 bytes of
/// padding, normal, uv: a 36-byte stride) and the indices in `index_type`
/// (5121 u8, 5123 u16, 5125 u32) split over two primitives with a material
/// each; the mesh instanced by two nodes under a TRS root, the second
/// mirrored across x; the second material samples an image file beside
/// the model through a clamping, nearest sampler.
fn layout_variant(dir: &Path, local: &Mesh, index_type: u32) -> PathBuf {
    let size = match index_type {
        5121 => 1,
        5123 => 2,
        _ => 4,
    };
    let mut bin = Vec::new();
    let padding = [f32::from_bits(0x7fc0_0000)]; // a NaN no reader may see
    for v in &local.vertices {
        let floats = v.position.iter().chain(&padding).chain(&v.normal).chain(&v.uv);
        bin.extend(floats.flat_map(|x| x.to_le_bytes()));
    }
    let vertex_bytes = bin.len();
    for &i in &local.indices {
        bin.extend(&i.to_le_bytes()[..size]);
    }
    let half = local.indices.len() / 2;
    let b = local.bounds().unwrap();
    let json = format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}],
  "nodes": [
    {{"translation": [1, 2, 3], "rotation": [0, 0.38268343, 0, 0.9238795], "scale": [2, 2, 2], "children": [1, 2]}},
    {{"mesh": 0}},
    {{"mesh": 0, "translation": [4, 0, 0], "scale": [-1, 1, 1]}}
  ],
  "meshes": [{{"primitives": [
    {{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 3, "material": 0}},
    {{"attributes": {{"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}}, "indices": 4, "material": 1}}
  ]}}],
  "materials": [
    {{"name": "red", "pbrMetallicRoughness": {{"baseColorFactor": [1, 0, 0, 1]}}}},
    {{"name": "slide", "pbrMetallicRoughness": {{"baseColorTexture": {{"index": 0}}}}}}
  ],
  "textures": [{{"sampler": 0, "source": 0}}],
  "samplers": [{{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33648}}],
  "images": [{{"uri": "slide.png", "mimeType": "image/png"}}],
  "accessors": [
    {{"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": {n}, "type": "VEC3",
      "min": [{min}], "max": [{max}]}},
    {{"bufferView": 0, "byteOffset": 16, "componentType": 5126, "count": {n}, "type": "VEC3"}},
    {{"bufferView": 0, "byteOffset": 28, "componentType": 5126, "count": {n}, "type": "VEC2"}},
    {{"bufferView": 1, "byteOffset": 0, "componentType": {index_type}, "count": {half}, "type": "SCALAR"}},
    {{"bufferView": 1, "byteOffset": {second}, "componentType": {index_type}, "count": {rest}, "type": "SCALAR"}}
  ],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": {vertex_bytes}, "byteStride": 36, "target": 34962}},
    {{"buffer": 0, "byteOffset": {vertex_bytes}, "byteLength": {index_bytes}, "target": 34963}}
  ],
  "buffers": [{{"uri": "box.bin", "byteLength": {total}}}]
}}"#,
        n = local.vertices.len(),
        min = b.min.to_array().map(|x| x.to_string()).join(", "),
        max = b.max.to_array().map(|x| x.to_string()).join(", "),
        second = half * size,
        rest = local.indices.len() - half,
        index_bytes = local.indices.len() * size,
        total = bin.len(),
    );
    let mut png = Vec::new();
    image::RgbImage::from_fn(4, 2, |x, y| image::Rgb([x as u8 * 60, y as u8 * 120, 9]))
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    write(&dir.join("slide.png"), png);
    write(&dir.join("box.bin"), bin);
    write(&dir.join(format!("box-{index_type}.gltf")), json)
}

#[test]
fn trs_instances_mirrors_primitives_index_widths_and_strides_are_read() {
    let dir = scratch("layouts");
    let local = load_gltf(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap().remove(0);
    let root = Mat4::from_scale_rotation_translation(
        Vec3::splat(2.0),
        Quat::from_rotation_y(std::f32::consts::FRAC_PI_4),
        Vec3::new(1.0, 2.0, 3.0),
    );
    let mirrored = Mat4::from_scale_rotation_translation(Vec3::new(-1.0, 1.0, 1.0), Quat::IDENTITY, Vec3::X * 4.0);
    let mut worlds = Vec::new();
    for index_type in [5121, 5123, 5125] {
        let scene = load_gltf_scene(layout_variant(&dir, &local, index_type)).unwrap_or_else(|e| panic!("{e}"));
        let half = local.indices.len() / 2;
        assert_eq!(scene.parts.len(), 4, "two primitives in each of two instances");
        for (k, part) in scene.parts.iter().enumerate() {
            let (expected, first) = ([root, root * mirrored][k / 2], k % 2 == 0);
            assert!(part.to_world.abs_diff_eq(expected, 1e-5), "part {k}: {} against {expected}", part.to_world);
            assert_eq!(part.material, Some(k % 2), "part {k}'s material");
            let indices = if first { &local.indices[..half] } else { &local.indices[half..] };
            assert_eq!(part.mesh.triangle_count() * 3, indices.len(), "part {k}'s triangles");
            for (v, l) in part.mesh.vertices.iter().zip(&local.vertices) {
                common::assert_close(&v.position, &l.position, 0.0, "an interleaved position");
                common::assert_close(&v.normal, &l.normal, 1e-6, "an interleaved normal past the padding");
                common::assert_close(&v.uv, &l.uv, 0.0, "an interleaved uv");
            }
        }
        let world = scene.world_mesh("variant");
        for (k, part) in scene.parts.iter().enumerate() {
            let at = scene.parts[..k].iter().map(|p| p.mesh.vertices.len()).sum::<usize>();
            for (i, v) in part.mesh.vertices.iter().enumerate() {
                let placed = part.to_world.transform_point3(Vec3::from(v.position));
                common::assert_close(&world.vertices[at + i].position, &placed.to_array(), 1e-5, "a placed corner");
            }
        }
        // The mirrored instance still winds counter-clockwise seen from
        // outside, with its normals outwards and its tangent frames whole.
        assert_winding_matches_normals(&world, 0.99);
        assert_tangent_frames(&world);
        common::assert_handedness(&world);
        assert_eq!(scene.materials[0].base_color, [1.0, 0.0, 0.0, 1.0]);
        let texture = scene.materials[1].base_color_texture.expect("the slide");
        assert_eq!((texture.sampler.wrap_u, texture.sampler.wrap_v), (GltfWrap::Clamp, GltfWrap::Mirror));
        assert_eq!(
            (texture.sampler.mag_linear, texture.sampler.min_linear, texture.sampler.mip_linear),
            (false, false, None)
        );
        let slide = lucent_texture::decode(&scene.images[texture.image].bytes, "slide", Role::Color).unwrap();
        assert_eq!((slide.width(), slide.height()), (4, 2));
        worlds.push(world.vertices.iter().map(|v| v.position).collect::<Vec<_>>());
    }
    assert!(worlds.windows(2).all(|w| w[0] == w[1]), "u8, u16 and u32 indices place the same corners");
}

#[test]
fn a_node_that_is_its_own_ancestor_is_an_error() {
    let dir = scratch("cycle");
    let local = load_gltf(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap().remove(0);
    let path = layout_variant(&dir, &local, 5123);
    let json = std::fs::read_to_string(&path).unwrap().replace(r#"{"mesh": 0}"#, r#"{"mesh": 0, "children": [0]}"#);
    let cyclic = write(&dir.join("cycle.gltf"), json);
    let message = match load_gltf_scene(&cyclic) {
        Err(e @ SceneError::Parse { .. }) => e.to_string(),
        other => panic!("a cycle must be a parse error, got {other:?}"),
    };
    assert!(message.contains("cycle.gltf") && message.contains("cycle"), "{message}");
}

#[test]
fn an_image_outside_the_models_folder_is_refused() {
    let dir = scratch("image-outside");
    let local = load_gltf(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap().remove(0);
    let inner = dir.join("model");
    std::fs::create_dir_all(&inner).unwrap();
    let path = layout_variant(&inner, &local, 5123);
    let json = std::fs::read_to_string(&path).unwrap().replace(r#""uri": "slide.png""#, r#""uri": "../secret.png""#);
    write(&dir.join("secret.png"), b"not for the model");
    let outside = write(&inner.join("outside.gltf"), json);
    match load_gltf_scene(&outside) {
        Err(SceneError::OutsideFolder { uri, .. }) => assert_eq!(uri, "../secret.png"),
        other => panic!("an image outside the folder must be refused, got {other:?}"),
    }
}

/// Nodes sharing their children at every level are a tree of 2^40 paths
/// to walk: refused once the walk passes the vertex limit, not hung on
/// (the limit lowered to the fuzz targets' 65,536 vertices, so the refusal
/// comes in milliseconds; the default's 32 M takes seconds).
#[test]
fn a_hierarchy_that_doubles_at_every_level_is_an_error() {
    let dir = scratch("doubling");
    let local = load_gltf(shared("khronos/BoxTextured/BoxTextured.gltf")).unwrap().remove(0);
    let path = layout_variant(&dir, &local, 5123);
    let levels: Vec<String> = (0..40).map(|k| format!(r#"{{"children": [{0}, {0}]}}"#, k + 1)).collect();
    let json = std::fs::read_to_string(&path).unwrap();
    let start = json.find("\"nodes\": [\n").unwrap() + "\"nodes\": [\n".len();
    let end = start + json[start..].find("\n  ],").unwrap();
    let json = format!("{}{}, {{\"mesh\": 0}}{}", &json[..start], levels.join(", "), &json[end..]);
    let doubling = write(&dir.join("doubling.gltf"), json);
    let started = std::time::Instant::now();
    let options =
        GltfOptions { limits: MeshLimits { vertices: 1 << 16, ..MeshLimits::default() }, ..GltfOptions::default() };
    let message = load_gltf_scene_with(&doubling, options).map(|_| ()).expect_err("refused").to_string();
    assert!(message.contains("placed vertices") || message.contains("more than"), "{message}");
    assert!(started.elapsed().as_secs() < 20, "refused in {:?}", started.elapsed());
}
