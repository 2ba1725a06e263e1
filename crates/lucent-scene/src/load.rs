//! Reading and writing meshes as OBJ and glTF files, and the checks every
//! mesh passes before the renderer sees it.
//!
//! Both loaders read the whole file into memory first and parse from there:
//! the operating system's error then names the real problem (a missing
//! file, a directory, no permission) instead of surfacing as a parse error
//! half-way through, and the parsers can be checked ahead for the inputs on
//! which they would panic.

#[cfg(feature = "gltf")]
mod base64;
#[cfg(feature = "gltf")]
mod gltf_file;
#[cfg(feature = "gltf")]
mod gltf_scene;
mod obj;

#[cfg(feature = "gltf")]
pub use gltf_file::{GltfOptions, load_gltf, load_gltf_with, parse_gltf, save_gltf};
#[cfg(feature = "gltf")]
pub use gltf_scene::{
    GltfImage, GltfMaterial, GltfPart, GltfSampler, GltfScene, GltfTexture, GltfWrap, load_gltf_scene,
    load_gltf_scene_with, parse_gltf_scene,
};
pub use obj::{load_obj, load_obj_with, parse_obj, save_obj};

use crate::tangents::orthonormal_tangent;
use crate::{Mesh, SceneError};
use glam::{Vec3, Vec4};
use std::io::Write;
use std::path::Path;

/// How far from 1 a normal's length may be before the renderer's lighting
/// visibly changes.
const UNIT_TOLERANCE: f32 = 1e-3;

/// Normals and tangents closer than this to unit length are kept bit for bit,
/// so that a save and load round trip reproduces them exactly.
const KEEP_TOLERANCE: f32 = 1e-5;

/// Checks what the renderer relies on; see [`Mesh::validate`].
pub(crate) fn validate_mesh(m: &Mesh) -> Result<(), SceneError> {
    let invalid = |reason: String| Err(SceneError::InvalidMesh { mesh: m.name.clone(), reason });
    if !m.indices.len().is_multiple_of(3) {
        return invalid(format!(
            "has {} indices, which is not a multiple of 3; a triangle list needs three indices per triangle",
            m.indices.len()
        ));
    }
    if let Some((k, &i)) = m.indices.iter().enumerate().find(|(_, i)| **i as usize >= m.vertices.len()) {
        return invalid(format!(
            "index {k} (triangle {}) is {i} but there are only {} vertices; fix the index buffer",
            k / 3,
            m.vertices.len()
        ));
    }
    for (k, v) in m.vertices.iter().enumerate() {
        let attributes: [(&str, &[f32]); 4] =
            [("position", &v.position), ("normal", &v.normal), ("uv", &v.uv), ("tangent", &v.tangent)];
        for (what, values) in attributes {
            if !values.iter().all(|x| x.is_finite()) {
                return invalid(format!(
                    "vertex {k} has a non-finite {what} {values:?}; remove NaN and infinite values from the source data"
                ));
            }
        }
        let length = Vec3::from(v.normal).length();
        if (length - 1.0).abs() > UNIT_TOLERANCE {
            return invalid(format!(
                "vertex {k} has a normal of length {length} instead of 1; \
                 normalise the normals, or drop them so that lucent computes them"
            ));
        }
    }
    Ok(())
}

/// How much a mesh file may make lucent read and build. Each is checked
/// before the allocation it bounds: the file's size from its metadata, the
/// vertex and index counts from the OBJ text or the glTF accessors, so a
/// file that claims a billion faces fails with [`SceneError::OverLimit`]
/// instead of exhausting memory. The defaults fit any model a real-time
/// renderer draws; raise them for trusted files that need more.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshLimits {
    /// The largest file, in bytes (default 1 GiB).
    pub file_bytes: u64,
    /// The most vertices of one mesh (default 2^25, 33.5 million).
    pub vertices: u64,
    /// The most indices of one mesh, three per triangle (default 3 * 2^25).
    pub indices: u64,
}

impl Default for MeshLimits {
    fn default() -> Self {
        Self { file_bytes: 1 << 30, vertices: 1 << 25, indices: 3 << 25 }
    }
}

impl MeshLimits {
    /// `count` of `what` against `limit` (the field `field`), for `path`.
    pub(crate) fn check(
        path: &Path,
        what: &'static str,
        count: u64,
        limit: u64,
        field: &'static str,
    ) -> Result<(), SceneError> {
        if count > limit {
            return Err(SceneError::OverLimit { path: path.to_owned(), what, count, limit, field });
        }
        Ok(())
    }
}

/// Reads the whole file, naming it in the error, after checking its size
/// against `limits`.
fn read_file(path: &Path, limits: &MeshLimits) -> Result<Vec<u8>, SceneError> {
    // Once, bounded: the size from metadata before a byte is read, and a
    // pipe or device cut at the bound.
    lucent_file::read_bounded(path, limits.file_bytes).map_err(|e| match e {
        lucent_file::FileError::TooLarge { size, limit, .. } => {
            SceneError::OverLimit { path: path.to_owned(), what: "bytes", count: size, limit, field: "file_bytes" }
        }
        lucent_file::FileError::Read { source, .. } => SceneError::Io { path: path.to_owned(), source },
        lucent_file::FileError::Folder { .. } => SceneError::Io {
            path: path.to_owned(),
            source: std::io::Error::new(std::io::ErrorKind::IsADirectory, "it is a folder, not a file"),
        },
        other => SceneError::Io { path: path.to_owned(), source: std::io::Error::other(other.to_string()) },
    })
}

/// Writes `path` through lucent-file: a failure part-way leaves whatever
/// the file held, and every error (a full disk's included) names it.
fn write_file(path: &Path, fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> Result<(), SceneError> {
    lucent_file::write_atomically(path, fill).map_err(|e| match e {
        lucent_file::FileError::Write { path, source } => SceneError::Write { path, source },
        other => SceneError::Write { path: path.to_owned(), source: std::io::Error::other(other.to_string()) },
    })
}

fn parse_error(path: &Path, format: &'static str, reason: impl Into<String>) -> SceneError {
    SceneError::Parse { path: path.to_owned(), format, reason: reason.into() }
}

/// `path#k`, the mesh's position in the returned list, with the file's own
/// name for it when there is one: the first finds the mesh in code, the
/// second in a modelling tool.
fn mesh_name(path: &Path, k: usize, name: Option<&str>) -> String {
    match name.map(str::trim).filter(|n| !n.is_empty()) {
        Some(name) => format!("{}#{k} ({name})", path.display()),
        None => format!("{}#{k}", path.display()),
    }
}

/// What a file gave besides positions, so that [`finish`] fills the rest.
struct Given {
    normals: bool,
    uvs: bool,
    tangents: bool,
}

/// Completes a freshly read mesh: unit normals (computed when absent),
/// the [`Mesh::repair`]s (logged as a warning that names the counts),
/// tangents (kept, computed from UVs, or arbitrary without UVs), then the
/// checks of [`validate_mesh`].
fn finish(mut mesh: Mesh, given: Given) -> Result<Mesh, SceneError> {
    if given.normals {
        for v in &mut mesh.vertices {
            let n = Vec3::from(v.normal);
            if (n.length() - 1.0).abs() > KEEP_TOLERANCE {
                // A zero or NaN normal becomes zero here and is replaced
                // by the faces' normal in repair.
                v.normal = n.normalize_or_zero().to_array();
            }
        }
    } else {
        mesh.compute_normals();
    }
    let repairs = mesh.repair();
    if !repairs.is_empty() {
        log::warn!("mesh {}: {repairs}", mesh.name);
    }
    if given.tangents && given.normals {
        for v in &mut mesh.vertices {
            let t = Vec4::from(v.tangent);
            let n = Vec3::from(v.normal);
            let unit = (t.truncate().length() - 1.0).abs() <= KEEP_TOLERANCE;
            let perpendicular = t.truncate().dot(n).abs() <= KEEP_TOLERANCE;
            if !(unit && perpendicular && t.w.abs() == 1.0) {
                v.tangent = orthonormal_tangent(t, n).to_array();
            }
        }
    } else if given.uvs {
        mesh.compute_tangents();
    } else {
        mesh.set_fallback_tangents();
    }
    validate_mesh(&mesh)?;
    Ok(mesh)
}

/// Refuses to write what a loader would refuse to read back.
fn check_savable(mesh: &Mesh) -> Result<(), SceneError> {
    validate_mesh(mesh)?;
    if mesh.indices.is_empty() {
        return Err(SceneError::InvalidMesh {
            mesh: mesh.name.clone(),
            reason: "has no triangles, so there is nothing to save; add geometry first".into(),
        });
    }
    Ok(())
}
