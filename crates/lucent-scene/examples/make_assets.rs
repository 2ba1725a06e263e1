//! Writes the files under `assets/`: lucent makes its own assets instead of
//! downloading them. `cargo xtask assets` runs this; a test checks that the
//! committed files are what it writes.
//!
//! `cargo run -p lucent-scene --example make_assets -- [DIR]` (default `assets`).

use lucent_scene::{Mesh, save_gltf, save_obj};
use lucent_texture::{CubeFace, Role, Texture2d, brick, checker, glam::Vec4, sky_cube};
use std::path::{Path, PathBuf};

/// The six face files of the sky cube, in layer order (+X, -X, +Y, -Y, +Z, -Z).
pub const FACE_FILES: [&str; 6] = ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"];

fn save_png(texture: &Texture2d, path: &Path) -> Result<(), String> {
    // Level 0 as stored: sRGB bytes for colour, linear bytes for normal maps.
    let level = &texture.mips()[0];
    let image = image::RgbaImage::from_raw(level.width(), level.height(), level.bytes().to_vec())
        .ok_or_else(|| format!("{}: not 8-bit RGBA", texture.name()))?;
    write_png(&image, path)
}

/// Written whole or not at all (lucent-file), a full disk an error.
fn write_png(image: &image::RgbaImage, path: &Path) -> Result<(), String> {
    let mut png = std::io::Cursor::new(Vec::new());
    image.write_to(&mut png, image::ImageFormat::Png).map_err(|e| format!("{}: {e}", path.display()))?;
    lucent_file::write_atomically(path, |w| w.write_all(png.get_ref())).map_err(|e| e.to_string())
}

fn cross(faces: &[Texture2d; 6], size: u32) -> image::RgbaImage {
    // The horizontal cross lucent-texture reads: +Y above +Z; -X, +Z, +X, -Z
    // in the middle row; -Y below +Z.
    let mut out = image::RgbaImage::new(4 * size, 3 * size);
    let cells = [
        (CubeFace::PosY, 1, 0),
        (CubeFace::NegX, 0, 1),
        (CubeFace::PosZ, 1, 1),
        (CubeFace::PosX, 2, 1),
        (CubeFace::NegZ, 3, 1),
        (CubeFace::NegY, 1, 2),
    ];
    for (face, cx, cy) in cells {
        let level = &faces[face.index() as usize].mips()[0];
        let img = image::RgbaImage::from_raw(size, size, level.bytes().to_vec()).expect("square RGBA8 face");
        image::imageops::replace(&mut out, &img, i64::from(cx * size), i64::from(cy * size));
    }
    out
}

fn run(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    let mkdir = |p: PathBuf| -> Result<PathBuf, String> {
        std::fs::create_dir_all(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        Ok(p)
    };
    let meshes = mkdir(dir.join("meshes"))?;
    let textures = mkdir(dir.join("textures"))?;
    let sky = mkdir(dir.join("cubemaps/sky"))?;
    let err = |e: &dyn std::fmt::Display| e.to_string();

    let torus = meshes.join("torus.obj");
    save_obj(&Mesh::torus(0.8, 0.32, 32, 16), &torus).map_err(|e| err(&e))?;
    let sphere = meshes.join("sphere.gltf");
    save_gltf(&Mesh::sphere(1.0, 32, 16), &sphere).map_err(|e| err(&e))?;
    written.extend([torus, sphere]);

    let check = checker(256, 8, Vec4::new(0.9, 0.9, 0.85, 1.0), Vec4::new(0.1, 0.12, 0.15, 1.0), Role::Color)
        .map_err(|e| err(&e))?;
    let (albedo, normal) = brick(256).map_err(|e| err(&e))?;
    for (texture, name) in [(&check, "checker.png"), (&albedo, "brick-albedo.png"), (&normal, "brick-normal.png")] {
        let path = textures.join(name);
        save_png(texture, &path)?;
        written.push(path);
    }

    let cube = sky_cube(64).map_err(|e| err(&e))?;
    for (face, file) in CubeFace::ALL.into_iter().zip(FACE_FILES) {
        let path = sky.join(file);
        save_png(cube.face(face), &path)?;
        written.push(path);
    }
    let path = dir.join("cubemaps/sky-cross.png");
    write_png(&cross(cube.faces(), 64), &path)?;
    written.push(path);
    Ok(written)
}

// In the test build the harness is the entry point.
#[cfg_attr(test, allow(dead_code))]
fn main() {
    let dir = std::env::args().nth(1).map_or_else(|| PathBuf::from("assets"), PathBuf::from);
    match run(&dir) {
        Ok(files) => {
            for f in files {
                println!("wrote {}", f.display());
            }
        }
        Err(e) => {
            eprintln!("make_assets: {e}");
            std::process::exit(2);
        }
    }
}

#[cfg(test)]
mod tests {
    /// The assets' PNG writer under a full device, a file-size limit and a
    /// kill part-way (the meshes' writers are lucent-scene's, tested there).
    #[test]
    fn an_asset_is_never_lost() {
        lucent_file::faults::assert_writer_keeps_files("tests::an_asset_is_never_lost", "brick.png", |path, v| {
            let (albedo, _) = lucent_texture::brick(64 + 64 * v as u32).map_err(|e| e.to_string())?;
            super::save_png(&albedo, path)
        });
    }
}
