use thiserror::Error;

/// What a pass's recording returns when it fails: any error (a GPU error,
/// a [`GraphError`]), kept whole as the source of [`GraphError::Pass`].
pub type RecordError = Box<dyn std::error::Error + Send + Sync>;

/// Why a frame graph cannot be planned. Each is caught when compiling, so
/// a misuse is a message naming the passes, never a wgpu validation panic.
#[derive(Debug, Error)]
pub enum GraphError {
    /// A pass reads a resource that no pass writes and that holds nothing yet.
    #[error(
        "pass {pass:?} reads {resource:?}, which no pass writes and which holds no earlier content; add a pass that writes it before {pass:?}"
    )]
    UnwrittenRead {
        /// The reading pass.
        pass: String,
        /// The resource.
        resource: String,
    },
    /// A pass writes the same resource (or overlapping parts of it) twice.
    #[error(
        "pass {pass:?} writes {resource:?} twice ({first} and {second}); write each face or mip level once per pass"
    )]
    DoubleWrite {
        /// The pass.
        pass: String,
        /// The resource.
        resource: String,
        /// The first subresource written.
        first: String,
        /// The overlapping second one.
        second: String,
    },
    /// Passes depend on each other in a loop: a pass reads what it writes
    /// itself, or what only a later pass writes.
    #[error("cycle: {}; a pass may only read what an earlier pass wrote (or what a persistent resource kept from an earlier frame)", .passes.join(" -> "))]
    Cycle {
        /// The passes around the loop, with the resource on each edge.
        passes: Vec<String>,
    },
    /// A texture descriptor that cannot exist.
    #[error("resource {resource:?} is {width}x{height}, {layers} layer(s), {mip_levels} mip level(s): {reason}")]
    BadDescriptor {
        /// The resource.
        resource: String,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// Its layers.
        layers: u32,
        /// Its mip levels.
        mip_levels: u32,
        /// What is wrong, and what would be right.
        reason: String,
    },
    /// Two resources of one frame share a name (persistent resources are
    /// remembered by name from frame to frame, and plans print names).
    #[error("two resources are named {resource:?}; give each resource of a frame its own name")]
    DuplicateName {
        /// The name.
        resource: String,
    },
    /// A pass names a face or mip level the texture does not have.
    #[error(
        "pass {pass:?} uses {sub} of {resource:?}, which has {layers} layer(s) and {mip_levels} mip level(s); \
         faces count from 0 to {max_layer}, levels from 0 to {max_level}"
    )]
    OutOfRange {
        /// The pass.
        pass: String,
        /// The resource.
        resource: String,
        /// The part asked for.
        sub: String,
        /// The texture's layers.
        layers: u32,
        /// Its mip levels.
        mip_levels: u32,
        /// The last layer.
        max_layer: u32,
        /// The last level.
        max_level: u32,
    },
    /// A pass uses a texture in a way its format does not allow (a colour
    /// format as a depth attachment, a depth format as colour or storage).
    #[error("pass {pass:?} uses {resource:?} ({format}) as {access}, which {format} cannot be; {fix}")]
    WrongFormat {
        /// The pass.
        pass: String,
        /// The resource.
        resource: String,
        /// The texture's format.
        format: String,
        /// The access.
        access: String,
        /// What to do.
        fix: &'static str,
    },
    /// A pass asked, while recording, for a view of a resource it did not
    /// declare.
    #[error("a pass asked for resource #{resource} ({sub}) without declaring it; declare it with read() or write()")]
    Undeclared {
        /// The resource's index.
        resource: usize,
        /// The part asked for.
        sub: String,
    },
    /// A pass's recording failed; the source is its error, whole.
    #[error("pass {pass:?} could not be recorded: {source}")]
    Pass {
        /// The pass.
        pass: String,
        /// Why (a GPU error, a graph error).
        #[source]
        source: RecordError,
    },
    /// A handle from another graph.
    #[error(
        "pass {pass:?} uses resource #{resource} of another graph; use the handles of the graph the pass is added to"
    )]
    ForeignResource {
        /// The pass.
        pass: String,
        /// The handle's index.
        resource: usize,
    },
    /// A buffer descriptor that cannot exist.
    #[error("buffer {resource:?} is {size} bytes: {reason}")]
    BadBuffer {
        /// The buffer.
        resource: String,
        /// Its size in bytes.
        size: u64,
        /// What is wrong, and what would be right.
        reason: String,
    },
    /// A texture used as a buffer or a buffer as a texture (a handle of
    /// another graph whose index names the other kind here).
    #[error("pass {pass:?} uses {resource:?}, a {kind}, as {access}; {fix}")]
    WrongKind {
        /// The pass.
        pass: String,
        /// The resource.
        resource: String,
        /// What the resource is: "texture" or "buffer".
        kind: &'static str,
        /// The access.
        access: String,
        /// What to do.
        fix: &'static str,
    },
}
