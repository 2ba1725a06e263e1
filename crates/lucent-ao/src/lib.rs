//! Ambient occlusion without rays, for any renderer: Bunnell's disc
//! elements (GPU Gems 2, chapter 14) and the horizon integral of
//! screen-space GTAO. Each is a CPU function here with its WGSL twin of the
//! same name next to it; lucent-gpu runs the WGSL, and the CPU side is what
//! its tests hold it to.
//!
//! ```
//! use lucent_ao::{DiscParams, DiscTree, disc_ambient, disc_gather, disc_passes, elements_from_triangles, glam::{Mat4, Vec3}};
//! // A 2 x 2 floor (two triangles) and a point above it, facing down at it.
//! let (p, n) = ([[-1.0, 0.0, -1.0], [1.0, 0.0, -1.0], [1.0, 0.0, 1.0], [-1.0, 0.0, 1.0]], [[0.0, 1.0, 0.0]; 4]);
//! let tree = DiscTree::build(&elements_from_triangles(&p, &n, &[0, 2, 1, 0, 3, 2], Mat4::IDENTITY)?)?;
//! let params = DiscParams { opening: 2.0, max_distance: f32::INFINITY };
//! let weights = disc_passes(&tree, 2, &params)?; // one element pass, then the gather weighted by it
//! let ao = disc_ambient(disc_gather(&tree.nodes, weights.as_deref(), Vec3::new(0.0, 2.0, 0.0), -Vec3::Y, u32::MAX, &params));
//! assert!((0.8..0.9).contains(&ao)); // four discs this coarse see 0.87; elements must be small against distances
//! # Ok::<(), lucent_ao::AoError>(())
//! ```
//!
//! Disc AO makes its elements from the geometry ([`elements_from_triangles`],
//! then [`DiscTree::build`]), so it needs no rays and no screen: what is off
//! screen still occludes. It follows animation without building again: a
//! tree built once in an object's own space is moved with the object
//! ([`DiscTree::placed`], O(nodes) for a [`Similarity`]), and the scene's
//! tree is assembled from the objects' ([`SceneTree`]), patched in place
//! where only some of them moved. Only an object whose mesh changes, or
//! whose transform is not a similarity, pays O(n log n) again.

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod check;
mod disc;
mod element;
mod error;
mod horizon;
mod scene_tree;
mod similarity;
mod tree;

pub use disc::{
    COINCIDENT, DiscParams, STRADDLE, disc_ambient, disc_gather, disc_occlusion, disc_passes, element_pass, node_pass,
};
pub use element::{Element, elements_from_triangles, safe_normalize};
pub use error::AoError;
pub use horizon::{SliceFrame, slice_arc, slice_frame, slice_visibility};
pub use scene_tree::{Change, Part, SceneTree};
pub use similarity::Similarity;
pub use tree::{DiscNode, DiscTree, node_weight};

/// Re-exported so that users name the same `glam` version as lucent.
pub use glam;

/// The WGSL of [`disc_occlusion`], [`disc_gather`] and [`disc_ambient`],
/// with the tree and its weights at group 0, bindings 0 and 1.
pub const DISC_WGSL: &str = include_str!("disc.wgsl");

/// The element passes (`cs_elements`, `cs_nodes`), appended to [`DISC_WGSL`].
pub const DISC_PASSES_WGSL: &str = include_str!("disc_passes.wgsl");

/// The WGSL of [`slice_frame`], [`slice_arc`] and [`slice_visibility`].
pub const HORIZON_WGSL: &str = include_str!("horizon.wgsl");

/// Each WGSL file above with the path it was compiled from (what a
/// live-shader window watches for edits).
pub const WGSL_FILES: [(&str, &str); 3] = [
    (concat!(env!("CARGO_MANIFEST_DIR"), "/src/disc.wgsl"), DISC_WGSL),
    (concat!(env!("CARGO_MANIFEST_DIR"), "/src/disc_passes.wgsl"), DISC_PASSES_WGSL),
    (concat!(env!("CARGO_MANIFEST_DIR"), "/src/horizon.wgsl"), HORIZON_WGSL),
];

/// Most disc elements: their tree has 2n - 1 nodes, and one dispatch of
/// 64-wide workgroups addresses 65535 * 64 on downlevel limits.
pub const MAX_ELEMENTS: usize = 1 << 20;

/// Most evaluations [`disc_passes`] chains: the chapter's two, and a third.
pub const MAX_PASSES: u32 = 3;
