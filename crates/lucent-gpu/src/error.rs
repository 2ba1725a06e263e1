use thiserror::Error;

/// Everything that can go wrong between lucent and the GPU.
#[derive(Debug, Error)]
pub enum GpuError {
    /// No adapter matched the request.
    #[error(
        "no GPU adapter found for backends {backends}{name_note}; adapters present: {available}.\n\
         On a machine without a GPU, {hint}"
    )]
    NoAdapter {
        /// The backends that were searched.
        backends: String,
        /// " matching WGPU_ADAPTER_NAME=..." when a name was given, else empty.
        name_note: String,
        /// Every adapter seen, on any backend, or "none".
        available: String,
        /// What to install or try, for the backends that were searched (no
        /// advice to use the backend that was just tried).
        hint: String,
    },
    /// A backend name that wgpu does not know.
    #[error("unknown backend {name:?} in {from}; use one of: vulkan, gl (also: metal, dx12)")]
    UnknownBackend {
        /// The name given.
        name: String,
        /// Where it was given: `WGPU_BACKEND`, `--backend`, or a list.
        from: &'static str,
    },
    /// The adapter refused to create a device.
    #[error("the adapter {adapter} could not create a device: {source}")]
    Device {
        /// The adapter's description.
        adapter: String,
        /// wgpu's reason.
        source: wgpu::RequestDeviceError,
    },
    /// A window surface could not be created or configured.
    #[error("cannot present to the window: {0}")]
    Surface(String),
    /// A render target size outside what the device supports.
    #[error("render target {width}x{height} is invalid; both sides must be in 1..={max} on this device")]
    TargetSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The device's `max_texture_dimension_2d`.
        max: u32,
    },
    /// A texture format the readback does not handle.
    #[error("cannot read back a {0:?} texture; use an 8-bit RGBA or a 32-bit float format")]
    ReadbackFormat(wgpu::TextureFormat),
    /// Mapping a buffer for readback failed.
    #[error("reading the GPU result back failed: {0}")]
    Readback(String),
    /// The device or the process ran out of memory: wgpu's out-of-memory
    /// error, or a host allocation sized by the image (the readback).
    #[error(
        "out of memory in {what}{}: render at a smaller --size, lower the knobs that size maps and targets, or raise the memory limit",
        .bytes.map(|b| format!(" ({:.1} MB)", b as f64 / 1e6)).unwrap_or_default()
    )]
    OutOfMemory {
        /// What was being made.
        what: String,
        /// How large it was, where known.
        bytes: Option<u64>,
    },
    /// wgpu reported a validation error (a bad shader, a bad binding).
    #[error("wgpu validation error in {what}: {message}")]
    Validation {
        /// What was being created.
        what: String,
        /// wgpu's message.
        message: String,
    },
    /// A multipass frame could not be planned or recorded (a pass's own
    /// error is its source).
    #[error(transparent)]
    Graph(#[from] lucent_graph::GraphError),
    /// A multisample count the device cannot draw the target's format with.
    #[error(
        "msaa={samples} is not supported by {adapter} for {format:?} targets; it supports {}: set msaa to one of them",
        .supported.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
    )]
    SampleCount {
        /// The count asked for.
        samples: u32,
        /// The colour format of the target.
        format: wgpu::TextureFormat,
        /// The adapter's description.
        adapter: String,
        /// The counts it supports for that format, ascending.
        supported: Vec<u32>,
    },
    /// An object's mesh is not one of its scene's (a handle of another
    /// scene, or one past the end of its meshes).
    #[error(transparent)]
    SceneInput(#[from] lucent_scene::SceneError),
    /// A material or the lights the scene describes are not physical
    /// (the light's own error names the field).
    #[error(transparent)]
    Light(#[from] lucent_light::LightError),
    /// An object's material is out of range.
    #[error("object {object} has an invalid material: {source}; build it with Material::new or fix the field")]
    Material {
        /// The object's index in the scene.
        object: usize,
        /// What is wrong with it.
        source: lucent_light::LightError,
    },
    /// The camera's lens cannot make a projection.
    #[error("the camera cannot project: {0}")]
    Camera(#[from] lucent_math::PerspectiveError),
    /// A texture or cube map could not be made.
    #[error(transparent)]
    Texture(#[from] lucent_texture::TextureError),
    /// A mesh larger than one buffer of this device holds.
    #[error(
        "mesh {mesh}: its {buffer} buffer would be {bytes} bytes, over this device's max_buffer_size of {max}; \
         split the mesh or simplify it"
    )]
    MeshTooLarge {
        /// The mesh's name.
        mesh: String,
        /// "vertex" or "index".
        buffer: &'static str,
        /// The bytes it would take.
        bytes: u64,
        /// The device's `max_buffer_size`.
        max: u64,
    },
    /// A scene's mesh that is not the one a renderer uploaded under its
    /// index (another scene's, or changed since).
    #[error(
        "mesh {index} ({name}) is not the mesh this renderer uploaded as mesh {index}: it was made for another \
         scene or changed since; draw scenes whose meshes differ with their own ForwardRenderer, or call \
         replace_mesh after changing a mesh"
    )]
    ForeignMesh {
        /// The mesh's index in the scene.
        index: usize,
        /// Its name.
        name: String,
    },
    /// An index past what exists or was prepared.
    #[error("{call}: there is no {what} {index}; {fix}")]
    NoSuch {
        /// The call that was given it.
        call: &'static str,
        /// What it indexes ("object", "mesh", "cube face").
        what: &'static str,
        /// The index given.
        index: usize,
        /// What the valid indices are, or what to call first.
        fix: &'static str,
    },
    /// A call against the API's order or pairing: a bug in the calling
    /// code, never in a user's input.
    #[error("{call}: {rule} (a bug in the code calling it)")]
    Misuse {
        /// The call.
        call: &'static str,
        /// The rule it broke.
        rule: String,
    },
    /// The scene cannot be drawn as given.
    #[error("{0}")]
    Scene(String),
    /// A [`crate::PreparedView`] encoded by a renderer that did not prepare it.
    #[error("view {index} was prepared by another ForwardRenderer; encode a view with the renderer that prepared it")]
    ForeignView {
        /// The view's index.
        index: usize,
    },
    /// A [`crate::PreparedView`] whose index was prepared again since.
    #[error(
        "view {index} was prepared again since this handle was made (it now draws what the later prepare saw); \
         encode the handle the latest prepare_view returned, or give each view its own index"
    )]
    StaleView {
        /// The view's index.
        index: usize,
    },
    /// The device is gone (a driver reset, a removed GPU, or
    /// `Device::destroy`); nothing more can run on it.
    #[error(
        "the GPU device was lost ({reason}); nothing more can be drawn on it: restart the program, and check the driver if it happens again"
    )]
    DeviceLost {
        /// wgpu's reason and message.
        reason: String,
    },
}
