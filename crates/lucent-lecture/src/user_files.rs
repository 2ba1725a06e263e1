//! A user's own model and sky in a demo: the `model` and `environment` file
//! knobs (`--model FILE`, `--environment FILE`, or a file dropped on the
//! window), for the demos where they make sense.
//!
//! A model takes the place of the demo's own meshes rather than of its
//! objects: each mesh it replaces keeps its objects, their transforms,
//! materials and models, so the demo's frame, its textures and its ground
//! truth see the same scene they always do, with another shape in it.

use crate::DemoError;
use glam::Vec3;
use lucent_scene::{Aabb, Mesh, MeshId, Scene};
use lucent_texture::{CubeMap, Role};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

crate::knob_table! {
    /// The `model` knob, which a demo that takes a user's model nests in its
    /// knobs (last, as `knobs model: ModelFile "...";`).
    pub struct ModelFile {
        file model() "an OBJ, glTF or GLB file drawn in place of the demo's objects, scaled into each one's bounds, with its material";
    }
}

crate::knob_table! {
    /// The `environment` knob, which a cube-map demo nests in its knobs
    /// after [`ModelFile`].
    pub struct EnvironmentFile {
        file environment() "a sky to reflect and refract instead of the cubemap knob's: an HDR, PNG or JPEG equirectangular panorama (2:1) or horizontal cube cross (4:3)";
    }
}

impl ModelFile {
    /// The file the `model` knob names, if it names one.
    pub fn path(&self) -> Option<&Path> {
        self.model.as_deref()
    }
}

impl EnvironmentFile {
    /// The file the `environment` knob names, if it names one.
    pub fn path(&self) -> Option<&Path> {
        self.environment.as_deref()
    }
}

/// The model `file` names, its meshes merged into one, or `None` when it
/// names no file. A file is read once per content (its size and
/// modification time), however often the knobs change.
pub fn user_model(file: &ModelFile) -> Result<Option<Arc<Mesh>>, DemoError> {
    let Some(path) = file.path() else { return Ok(None) };
    static LAST: Mutex<Option<(PathBuf, Stamp, Arc<Mesh>)>> = Mutex::new(None);
    let stamp = stamp(path)?;
    let mut last = LAST.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((p, s, mesh)) = last.as_ref()
        && p == path
        && *s == stamp
    {
        return Ok(Some(mesh.clone()));
    }
    let mesh = Arc::new(load_model(path)?);
    *last = Some((path.to_path_buf(), stamp, mesh.clone()));
    Ok(Some(mesh))
}

/// A file's size and modification time: what says it changed.
type Stamp = (u64, Option<std::time::SystemTime>);

fn stamp(path: &Path) -> Result<Stamp, DemoError> {
    let meta = std::fs::metadata(path).map_err(|e| {
        DemoError::Usage(format!(
            "knob model: cannot read {} ({e}); give an OBJ, glTF or GLB file that exists",
            path.display()
        ))
    })?;
    Ok((meta.len(), meta.modified().ok()))
}

/// Every mesh of an OBJ, glTF or GLB file, in one mesh; a glTF file's
/// primitives placed by its nodes (a model's root often turns Z-up into
/// Y-up or scales centimetres to metres, and a part may be instanced).
pub fn load_model(path: &Path) -> Result<Mesh, DemoError> {
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    let meshes = match ext.as_str() {
        "obj" => lucent_scene::load_obj(path)?,
        #[cfg(feature = "gltf")]
        "gltf" | "glb" => vec![lucent_scene::load_gltf_scene(path)?.world_mesh(path.display().to_string())],
        #[cfg(not(feature = "gltf"))]
        "gltf" | "glb" => {
            return Err(DemoError::Usage(format!(
                "knob model: {} is a glTF file, and this build reads none (feature `gltf` is off, so that a \
                 first image need not compile the glTF parser): run it through `cargo xtask demo NAME --model {}`, \
                 which builds it in for a glTF model, or build the demo with `--features gltf`",
                path.display(),
                path.display()
            )));
        }
        _ => {
            return Err(DemoError::Usage(format!(
                "knob model: {} is not an OBJ, glTF or GLB file (by its extension); give one of those",
                path.display()
            )));
        }
    };
    let mut merged = Mesh { name: path.display().to_string(), vertices: Vec::new(), indices: Vec::new() };
    for mesh in meshes {
        let base = merged.vertices.len() as u32;
        merged.indices.extend(mesh.indices.iter().map(|i| base + i));
        merged.vertices.extend(mesh.vertices);
    }
    if merged.triangle_count() == 0 {
        return Err(DemoError::Usage(format!(
            "knob model: {} holds no triangles; give a model with some",
            path.display()
        )));
    }
    Ok(merged)
}

/// `model` moved and scaled, uniformly, from its bounding box's centre
/// and half diagonal onto `onto`'s: normals and tangents stay as they are.
pub fn fitted(model: &Mesh, onto: Aabb) -> Mesh {
    let from = model.bounds().expect("a loaded model has triangles");
    let scale = if from.radius() > 0.0 { onto.radius() / from.radius() } else { 1.0 };
    let (c, target) = (from.center(), onto.center());
    let mut mesh = model.clone();
    for v in &mut mesh.vertices {
        v.position = (target + (Vec3::from_array(v.position) - c) * scale).to_array();
    }
    mesh
}

/// Puts the model of the `model` knob `file` in place of each of `meshes`
/// of `scene`, each fitted into the bounds of the mesh it replaces (so its
/// objects keep their place, size, material and model). Nothing happens
/// when the knob names no file. Returns whether a model was put in.
pub fn put_model(scene: &mut Scene, file: &ModelFile, meshes: &[MeshId]) -> Result<bool, DemoError> {
    let Some(model) = user_model(file)? else { return Ok(false) };
    for id in meshes {
        let bounds = scene.mesh(*id)?.bounds().expect("the demos' own meshes have triangles");
        scene.meshes[id.index()] = fitted(&model, bounds);
    }
    Ok(true)
}

/// The cube map of the `environment` knob `file`, `face_size` texels a
/// face, or `None` when the knob names no file. A 2:1 image is an
/// equirectangular panorama, a 4:3 one a horizontal cross.
pub fn user_environment(file: &EnvironmentFile, face_size: u32) -> Result<Option<CubeMap>, DemoError> {
    let Some(path) = file.path() else { return Ok(None) };
    let image = lucent_texture::load(path, Role::Color)?;
    let (w, h) = (image.width(), image.height());
    let cube = if w == 2 * h {
        CubeMap::from_equirect(&image, face_size)?
    } else if 3 * w == 4 * h {
        CubeMap::from_horizontal_cross(&image)?
    } else {
        return Err(DemoError::Usage(format!(
            "knob environment: {} is {w}x{h}; an environment is an equirectangular panorama twice as wide as \
             it is high, or a horizontal cube cross of 4 by 3 faces",
            path.display()
        )));
    };
    Ok(Some(cube))
}
