use thiserror::Error;

/// Why a frame graph cannot be planned. Each is caught when compiling, so
/// a misuse is a message naming the passes, never a wgpu validation panic.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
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
    /// A handle from another graph, or a descriptor that cannot exist.
    #[error("{0}")]
    Invalid(String),
}
