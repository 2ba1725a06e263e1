//! What a multipass technique reports: the backend's and the graph's
//! errors as they are, and the techniques' own inputs by name.

use lucent_gpu::GpuError;
use thiserror::Error;

/// Everything a multipass frame or pass can fail with.
#[derive(Debug, Error)]
pub enum MultipassError {
    /// The GPU backend failed, or was called against its rules.
    #[error(transparent)]
    Gpu(#[from] GpuError),
    /// A frame could not be planned or recorded.
    #[error(transparent)]
    Graph(#[from] lucent_graph::GraphError),
    /// An object's mesh is not one of its scene's.
    #[error(transparent)]
    Scene(#[from] lucent_scene::SceneError),
    /// A disc AO setting, or the tree of a scene's elements (none, or more
    /// than lucent-ao addresses).
    #[error(transparent)]
    Ao(#[from] lucent_ao::AoError),
    /// A mesh whose triangles make no disc elements.
    #[error("the AO elements of mesh {mesh} (object {object}): {source}")]
    AoMesh {
        /// The object's index in the scene.
        object: usize,
        /// The mesh's name.
        mesh: String,
        /// What lucent-ao found.
        source: lucent_ao::AoError,
    },
    /// A number of disc AO evaluations outside 1 to [`lucent_ao::MAX_PASSES`].
    #[error("disc AO passes = {passes}; use 1 to {max}")]
    DiscPasses {
        /// The passes asked for.
        passes: u32,
        /// The most there are.
        max: u32,
    },
    /// A disc tree larger than one storage binding of this device.
    #[error(
        "{elements} disc elements need a {bytes}-byte tree, more than this device's {limit}-byte storage buffers; \
         use coarser meshes"
    )]
    TreeTooLarge {
        /// The elements.
        elements: usize,
        /// The tree's bytes.
        bytes: u64,
        /// The device's `max_storage_buffer_binding_size`.
        limit: u64,
    },
    /// An accumulation through no point of the aperture.
    #[error(
        "a depth-of-field accumulation needs at least one aperture point; give DofMethod::Accumulation a \
         non-empty aperture, e.g. ThinLens::aperture_spiral(1)"
    )]
    EmptyAperture,
}
