//! The one error type of the crate, so that callers match on what went wrong
//! and show its message to a person as it is.

use std::path::PathBuf;
use thiserror::Error;

/// Why a mesh or scene could not be loaded or used.
#[derive(Debug, Error)]
pub enum SceneError {
    /// A thin lens that cannot form an image.
    #[error("lens {what} = {value} is invalid; use {expect}")]
    Lens {
        /// Which parameter.
        what: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expect: &'static str,
    },
    /// The file could not be opened or read.
    #[error("cannot read {path}: {source}; check that the file exists and is readable")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file was read but is not a valid mesh of its format.
    #[error("{path} is not a valid {format} file: {reason}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// "OBJ" or "glTF".
        format: &'static str,
        /// What the parser reported.
        reason: String,
    },
    /// The file could not be created or written.
    #[error("cannot write {path}: {source}; check that its folder exists and is writable")]
    Write {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The model refers to another file (a glTF buffer) that cannot be read.
    #[error(
        "{path} refers to {referenced}, which cannot be read: {source}; \
         keep that file beside the model or re-export the model with embedded data"
    )]
    MissingReference {
        /// The model file.
        path: PathBuf,
        /// The file it refers to, resolved against the model's folder.
        referenced: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A glTF buffer URI points outside the model's folder (`../`, an
    /// absolute path, a `file:` URI, or a link that leads out).
    #[error(
        "{path} refers to `{uri}`, outside the model's folder {folder}; lucent reads only data: URIs and files in \
         that folder, so a model cannot read arbitrary files. Move the buffer beside the model, or load a model \
         you trust with load_gltf_with(path, GltfOptions {{ confine_to_folder: false, ..Default::default() }})"
    )]
    OutsideFolder {
        /// The model file.
        path: PathBuf,
        /// The URI as written in the file.
        uri: String,
        /// The folder its references must stay in.
        folder: PathBuf,
    },
    /// The file is larger, or claims more vertices or indices, than its
    /// [`crate::MeshLimits`] allow; found before the allocation.
    #[error(
        "{path} has {count} {what}, over lucent's limit of {limit}; raise MeshLimits::{field} if the file is trusted"
    )]
    OverLimit {
        /// The file.
        path: PathBuf,
        /// What was counted ("bytes", "vertices", "indices").
        what: &'static str,
        /// How many the file has or claims.
        count: u64,
        /// The limit.
        limit: u64,
        /// The [`crate::MeshLimits`] field to raise.
        field: &'static str,
    },
    /// The file parsed but holds no triangles lucent can draw.
    #[error("{path} contains no triangle meshes; export the model with triangulated geometry")]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// A [`crate::MeshId`] used with a scene it was not made by.
    #[error(
        "mesh handle {index} belongs to another Scene; add the mesh to this scene with Scene::add_mesh and use the handle it returns"
    )]
    ForeignMesh {
        /// The handle's index.
        index: usize,
    },
    /// A [`crate::MeshId`] past the end of its scene's meshes (the list was
    /// cut after the handle was made).
    #[error("mesh {index} does not exist: the scene has {meshes} meshes; keep every mesh an object uses")]
    MissingMesh {
        /// The handle's index.
        index: usize,
        /// How many meshes the scene holds.
        meshes: usize,
    },
    /// What is wrong with one object of a scene.
    #[error("object {object}: {source}")]
    Object {
        /// The object's index in `Scene::objects`.
        object: usize,
        /// What is wrong.
        source: Box<crate::SceneError>,
    },
    /// A mesh breaks an invariant the renderer relies on.
    #[error("mesh {mesh}: {reason}")]
    InvalidMesh {
        /// The mesh's name (its file and index when loaded).
        mesh: String,
        /// What is wrong, and what to do.
        reason: String,
    },
}
