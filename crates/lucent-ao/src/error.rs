//! Why elements, a tree or a setting cannot be used.

/// Every variant names the input, what is wrong with it and what to pass instead.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AoError {
    /// A triangle refers to a vertex that does not exist.
    #[error("triangle {triangle} refers to vertex {index}, but the mesh has {vertices} vertices; fix the index buffer")]
    Index {
        /// The triangle.
        triangle: usize,
        /// The index it holds.
        index: u32,
        /// How many vertices there are.
        vertices: usize,
    },
    /// The index buffer's length is not a multiple of three.
    #[error(
        "the index buffer holds {0} indices, which is not a whole number of triangles; pass three indices per triangle"
    )]
    Triangles(usize),
    /// Positions and normals differ in number.
    #[error("{positions} positions but {normals} normals; pass one normal per vertex")]
    Normals {
        /// Positions given.
        positions: usize,
        /// Normals given.
        normals: usize,
    },
    /// A position (after the transform) is NaN or infinite.
    #[error(
        "vertex {vertex} is at {position:?} after the transform, which is not finite; fix the mesh or its transform"
    )]
    Position {
        /// The vertex.
        vertex: usize,
        /// Where it ended up.
        position: [f32; 3],
    },
    /// No elements at all: nothing to occlude with.
    #[error("no disc elements: the scene has no vertices; add a mesh with triangles")]
    Empty,
    /// More elements than one dispatch or a `u32` index can address.
    #[error("{count} disc elements is more than the {max} lucent-ao addresses; use coarser meshes")]
    TooMany {
        /// Elements given.
        count: usize,
        /// The limit, [`crate::MAX_ELEMENTS`].
        max: usize,
    },
    /// A tree breaks the layout the stackless walk relies on
    /// ([`crate::DiscTree::check`]): a bug in what assembled it, never
    /// the user's input.
    #[error("disc tree node {node}: {broken}; the walk needs the layout DiscTree::build and SceneTree make")]
    Layout {
        /// The first node found wrong.
        node: usize,
        /// What is wrong with it.
        broken: String,
    },
    /// A setting is outside its range.
    #[error("ambient occlusion setting {name} = {value} is invalid; {expected}")]
    Setting {
        /// The setting's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}
