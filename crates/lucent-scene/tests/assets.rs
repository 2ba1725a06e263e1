//! The committed files under `assets/` are what `cargo xtask assets` makes
//! (crates/lucent-scene/examples/make_assets.rs), and the project's own
//! loaders read them back to the procedural originals.

use lucent_scene::{Mesh, load_gltf, load_obj};
use lucent_texture::{
    CubeFace, Role, Texture2d, brick, checker, glam::Vec4, load_cube_cross, load_cube_faces, load_png, sky_cube,
};
use std::path::PathBuf;

fn asset(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets").join(path)
}

fn same_texels(a: &Texture2d, b: &Texture2d) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()), "{} vs {}", a.name(), b.name());
    assert!(
        a.mips()[0].bytes() == b.mips()[0].bytes(),
        "{} differs from {}; run `cargo xtask assets`",
        a.name(),
        b.name()
    );
}

#[test]
fn the_meshes_load_back_to_their_procedural_originals() {
    let gltf = load_gltf(asset("meshes/sphere.gltf")).unwrap();
    let sphere = Mesh::sphere(1.0, 32, 16);
    assert_eq!(gltf.len(), 1);
    assert_eq!(gltf[0].indices, sphere.indices);
    for (a, b) in gltf[0].vertices.iter().zip(&sphere.vertices) {
        for (x, y) in a.position.iter().zip(&b.position).chain(a.normal.iter().zip(&b.normal)) {
            assert!((x - y).abs() < 1e-6);
        }
    }
    let obj = load_obj(asset("meshes/torus.obj")).unwrap();
    let torus = Mesh::torus(0.8, 0.32, 32, 16);
    assert_eq!(obj[0].triangle_count(), torus.triangle_count());
    let (a, b) = (obj[0].bounds().unwrap(), torus.bounds().unwrap());
    assert!(a.min.abs_diff_eq(b.min, 1e-5) && a.max.abs_diff_eq(b.max, 1e-5));
}

#[test]
fn the_textures_are_the_procedural_ones() {
    let check = checker(256, 8, Vec4::new(0.9, 0.9, 0.85, 1.0), Vec4::new(0.1, 0.12, 0.15, 1.0), Role::Color).unwrap();
    same_texels(&load_png(asset("textures/checker.png"), Role::Color).unwrap(), &check);
    let (albedo, normal) = brick(256).unwrap();
    same_texels(&load_png(asset("textures/brick-albedo.png"), Role::Color).unwrap(), &albedo);
    same_texels(&load_png(asset("textures/brick-normal.png"), Role::Normal).unwrap(), &normal);
}

#[test]
fn the_sky_cube_reads_back_from_faces_and_from_the_cross() {
    let sky = sky_cube(64).unwrap();
    let names = ["px", "nx", "py", "ny", "pz", "nz"].map(|n| asset(&format!("cubemaps/sky/{n}.png")));
    let faces = load_cube_faces(names, Role::Color).unwrap();
    let cross = load_cube_cross(asset("cubemaps/sky-cross.png"), Role::Color).unwrap();
    for face in CubeFace::ALL {
        same_texels(faces.face(face), sky.face(face));
        same_texels(cross.face(face), sky.face(face));
    }
}
