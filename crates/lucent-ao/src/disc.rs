//! Bunnell's occlusion between discs (GPU Gems 2, chapter 14), twinned in
//! `disc.wgsl` with the same names.
//!
//! A receiver at `p` with normal `n` is shadowed by an element of area `A`
//! at distance `d` in direction `w` by
//!
//! ```text
//! F = P (n . w) / (pi d^2 + P),   P = A (max(0, -m . w) + (1 - |m|) / 4)
//! ```
//!
//! For one disc `m` is its unit normal and `P` its area seen from `p`;
//! then `F` is exactly the cosine-weighted solid angle of a disc seen
//! face-on along its axis (`A / (A + pi d^2)`), and falls with both cosines
//! away from it. For a group of discs `m` is their mean normal: a flat patch
//! (`|m| = 1`) keeps its orientation, a closed object (`m = 0`) shows a
//! quarter of its area from every side, as a sphere does. Only the side a
//! disc faces occludes: the far side of a closed object is hidden behind its
//! near side, and counting both would darken twice.
//!
//! Occlusion from many elements is summed, `AO = 1 - sum`, so elements
//! behind one another are counted twice (the first pass is too dark). The
//! next pass weights each occluder by its own AO from the previous one:
//! an element that is itself in shadow stands behind something else.

use crate::tree::{DiscNode, DiscTree, node_weight};
use crate::{AoError, MAX_PASSES};
use glam::Vec3;

/// Squared distance under which two discs count as coincident and do not
/// occlude each other (the duplicated vertices of a texture seam, or a
/// pixel lying on an element): there is no direction between them.
pub const COINCIDENT: f32 = 1e-12;

/// How many times farther than the opening asks a group across the
/// maximum distance must be to count as one disc. Opening every such group
/// (an infinite factor) would take dynamicao's walk from about 250 nodes an
/// element to 800; 2 takes it to about 330 and the error against every
/// leaf from 0.0079 to 0.0040 (one tree over the scene) or 0.0132 to
/// 0.0057 (a tree of each object's own, whose pure groups are smaller
/// and more often across that sphere).
pub const STRADDLE: f32 = 2.0;

/// How the tree is walked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscParams {
    /// A group of discs is taken as one disc when the receiver is farther
    /// than `opening` times the group's radius; 0 walks every element (the
    /// flat n^2 method). Larger is slower and closer to flat.
    pub opening: f32,
    /// Occluders farther than this do not count, > 0 (may be infinite).
    pub max_distance: f32,
}

impl DiscParams {
    /// Checks both settings, naming the one that is unusable.
    pub fn validate(&self) -> Result<(), AoError> {
        if !(self.opening >= 0.0 && self.opening.is_finite()) {
            return Err(AoError::Setting {
                name: "opening",
                value: f64::from(self.opening),
                expected: "use 0 (every element) or a finite factor such as 2",
            });
        }
        if self.max_distance.is_nan() || self.max_distance <= 0.0 {
            return Err(AoError::Setting {
                name: "max_distance",
                value: f64::from(self.max_distance),
                expected: "use a positive distance in scene units (infinity for no limit)",
            });
        }
        Ok(())
    }
}

/// The occlusion of the receiver (`p`, unit `n`) by one disc or group,
/// in [0, 1): 0 when coincident, edge-on, behind the receiver or facing
/// away. Twin of WGSL `disc_occlusion`.
pub fn disc_occlusion(p: Vec3, n: Vec3, disc: &DiscNode) -> f32 {
    let v = Vec3::from(disc.position) - p;
    let d2 = v.length_squared();
    if d2.is_nan() || d2 <= COINCIDENT {
        return 0.0;
    }
    let w = v / d2.sqrt();
    let cos_r = n.dot(w).max(0.0);
    let m = Vec3::from(disc.normal);
    let projected = disc.area * ((-m.dot(w)).max(0.0) + (1.0 - m.length()).max(0.0) * 0.25);
    projected * cos_r / (std::f32::consts::PI * d2 + projected)
}

/// The summed occlusion at `p` from every element within
/// `params.max_distance`, walking the tree, each node counted with its
/// weight (`None`: 1); leaf `exclude` (the receiver itself) is left out.
/// Twin of WGSL `disc_gather`.
pub fn disc_gather(
    nodes: &[DiscNode],
    weights: Option<&[f32]>,
    p: Vec3,
    n: Vec3,
    exclude: u32,
    params: &DiscParams,
) -> f32 {
    let max2 = params.max_distance * params.max_distance;
    let mut sum = 0.0;
    let mut i = 0usize;
    while i < nodes.len() {
        let node = &nodes[i];
        let d2 = (Vec3::from(node.position) - p).length_squared();
        let reach = params.max_distance + node.radius;
        let leaf = node.count == 1;
        let far = params.opening * node.radius;
        // A group across the maximum distance counts all its elements or
        // none by where its centre falls, so how a tree happens to group
        // them near that sphere would decide the AO: such a group is one
        // disc only [`STRADDLE`] times as far as the opening asks.
        let far = if d2.sqrt() + node.radius <= params.max_distance { far } else { STRADDLE * far };
        if d2 > reach * reach {
            // The whole group is beyond the maximum distance.
            i = node.skip as usize;
        } else if leaf || (params.opening > 0.0 && d2 > far * far) {
            if d2 <= max2 && !(leaf && node.first == exclude) {
                sum += weights.map_or(1.0, |w| w[i]) * disc_occlusion(p, n, node);
            }
            i = node.skip as usize;
        } else {
            i += 1;
        }
    }
    sum
}

/// Ambient occlusion from the summed occlusion, in [0, 1] (twin of WGSL
/// `disc_ambient`).
pub fn disc_ambient(occlusion: f32) -> f32 {
    (1.0 - occlusion).clamp(0.0, 1.0)
}

/// The weights a final gather uses after `passes` evaluations in all: the
/// per-node weights from `passes - 1` element passes, or `None` for one
/// pass (every occluder counts fully). Pass k >= 2 weights each occluder by
/// its AO from pass k - 1.
pub fn disc_passes(tree: &DiscTree, passes: u32, params: &DiscParams) -> Result<Option<Vec<f32>>, AoError> {
    params.validate()?;
    if passes == 0 || passes > MAX_PASSES {
        return Err(AoError::Setting {
            name: "passes",
            value: f64::from(passes),
            expected: "use 1 (plain), 2 (double shadowing undone) or 3",
        });
    }
    let mut weights: Option<Vec<f32>> = None;
    for _ in 1..passes {
        let leaf_ao = element_pass(tree, weights.as_deref(), params);
        weights = Some(node_pass(tree, &leaf_ao));
    }
    Ok(weights)
}

/// Every element's AO (leaf order) from the others, occluders weighted by
/// `weights` (twin of WGSL `cs_elements`).
pub fn element_pass(tree: &DiscTree, weights: Option<&[f32]>, params: &DiscParams) -> Vec<f32> {
    tree.elements
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let occlusion = disc_gather(&tree.nodes, weights, e.position.into(), e.normal.into(), k as u32, params);
            disc_ambient(occlusion)
        })
        .collect()
}

/// Each node's weight from the leaves' AO (twin of WGSL `cs_nodes`).
pub fn node_pass(tree: &DiscTree, leaf_ao: &[f32]) -> Vec<f32> {
    tree.nodes.iter().map(|n| node_weight(&tree.elements, leaf_ao, n)).collect()
}
