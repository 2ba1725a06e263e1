//! The hierarchy of discs: a binary tree over the elements whose inner
//! nodes are discs standing for everything below them, so that a receiver
//! far from a group of elements takes them as one.

use crate::element::safe_normalize;
use crate::{AoError, Element, MAX_ELEMENTS};
use glam::Vec3;

/// One node of a [`DiscTree`], laid out as WGSL `DiscNode` (48 bytes).
///
/// A leaf is one element (`count == 1`); an inner node is the area-weighted
/// union of its leaves. Nodes are stored in depth-first preorder, so a
/// node's first child is the next node and `skip` is the node after its
/// subtree: the tree is walked with no stack, on the CPU and in WGSL alike.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct DiscNode {
    /// Area-weighted centre.
    pub position: [f32; 3],
    /// Total area of the leaves.
    pub area: f32,
    /// Area-weighted mean normal: unit length for a leaf, shorter the more
    /// its leaves disagree (zero for a closed object).
    pub normal: [f32; 3],
    /// Radius of a sphere about `position` holding every leaf disc.
    pub radius: f32,
    /// Index of the node after this subtree.
    pub skip: u32,
    /// Index of the first leaf below, in leaf order ([`DiscTree::elements`]).
    pub first: u32,
    /// Number of leaves below.
    pub count: u32,
    /// Padding to 16 bytes.
    pub pad: u32,
}

/// The elements of a scene in a tree, rebuilt whenever they move.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscTree {
    /// Every node, root first, in depth-first preorder.
    pub nodes: Vec<DiscNode>,
    /// The leaves in tree order: `elements[k]` is leaf `k` (as a node).
    pub elements: Vec<DiscNode>,
    /// `order[k]` is the index, in the input, of leaf `k`'s element.
    pub order: Vec<u32>,
}

impl DiscTree {
    /// Builds the tree by splitting at the median along the longest side of
    /// the centres' bounds, down to one element per leaf: 2n - 1 nodes and
    /// depth ceil(log2 n), in O(n log n).
    pub fn build(elements: &[Element]) -> Result<Self, AoError> {
        if elements.is_empty() {
            return Err(AoError::Empty);
        }
        if elements.len() > MAX_ELEMENTS {
            return Err(AoError::TooMany { count: elements.len(), max: MAX_ELEMENTS });
        }
        if let Some((vertex, e)) = elements.iter().enumerate().find(|(_, e)| !e.position.is_finite()) {
            return Err(AoError::Position { vertex, position: e.position.to_array() });
        }
        let mut ids: Vec<u32> = (0..elements.len() as u32).collect();
        let mut tree = Self {
            nodes: Vec::with_capacity(2 * elements.len()),
            elements: Vec::with_capacity(elements.len()),
            order: Vec::with_capacity(elements.len()),
        };
        tree.split(elements, &mut ids);
        Ok(tree)
    }

    fn split(&mut self, elements: &[Element], ids: &mut [u32]) {
        let at = self.nodes.len();
        self.nodes.push(DiscNode::default());
        let first = self.elements.len() as u32;
        if let [id] = ids {
            let e = elements[*id as usize];
            let leaf = DiscNode {
                position: e.position.to_array(),
                area: sanitize_area(e.area),
                normal: safe_normalize(e.normal).unwrap_or(Vec3::Y).to_array(),
                radius: (sanitize_area(e.area) / std::f32::consts::PI).sqrt(),
                skip: at as u32 + 1,
                first,
                count: 1,
                pad: 0,
            };
            self.nodes[at] = leaf;
            self.elements.push(leaf);
            self.order.push(*id);
            return;
        }
        let (lo, hi) = ids.iter().fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &i| {
            let p = elements[i as usize].position;
            (lo.min(p), hi.max(p))
        });
        let axis = (hi - lo).max_position();
        let mid = ids.len() / 2;
        ids.select_nth_unstable_by(mid, |&a, &b| {
            elements[a as usize].position[axis].total_cmp(&elements[b as usize].position[axis])
        });
        let (left, right) = ids.split_at_mut(mid);
        self.split(elements, left);
        self.split(elements, right);
        let leaves = &self.elements[first as usize..];
        self.nodes[at] = group_disc(leaves, self.nodes.len() as u32, first);
    }
}

impl DiscTree {
    /// `leaf_values` (leaf order) back in the order of the elements the
    /// tree was built from: one value per mesh vertex, as a renderer that
    /// interpolates AO over triangles wants it. Twin of WGSL `cs_scatter`.
    pub fn input_order(&self, leaf_values: &[f32]) -> Vec<f32> {
        let mut out = vec![1.0; self.order.len()];
        for (&i, &v) in self.order.iter().zip(leaf_values) {
            out[i as usize] = v;
        }
        out
    }
}

/// The weight of `node`: its leaves' values (leaf order) averaged by area,
/// or the plain mean where they have no area. A group of occluders must
/// count for the average of what its members would. Twin of WGSL
/// `node_weight`.
pub fn node_weight(elements: &[DiscNode], leaf_values: &[f32], node: &DiscNode) -> f32 {
    let (mut sum, mut area, mut plain) = (0.0f32, 0.0f32, 0.0f32);
    for k in node.first..node.first + node.count {
        let v = leaf_values[k as usize];
        sum += elements[k as usize].area * v;
        area += elements[k as usize].area;
        plain += v;
    }
    if area > 0.0 { sum / area } else { plain / node.count as f32 }
}

/// A negative, NaN or infinite area counts as none.
fn sanitize_area(a: f32) -> f32 {
    if a.is_finite() && a > 0.0 { a } else { 0.0 }
}

/// The disc standing for `leaves`.
fn group_disc(leaves: &[DiscNode], skip: u32, first: u32) -> DiscNode {
    let area: f32 = leaves.iter().map(|l| l.area).sum();
    let centre = if area > 0.0 {
        leaves.iter().map(|l| Vec3::from(l.position) * l.area).sum::<Vec3>() / area
    } else {
        leaves.iter().map(|l| Vec3::from(l.position)).sum::<Vec3>() / leaves.len() as f32
    };
    let normal =
        if area > 0.0 { leaves.iter().map(|l| Vec3::from(l.normal) * l.area).sum::<Vec3>() / area } else { Vec3::ZERO };
    let radius = leaves.iter().map(|l| (Vec3::from(l.position) - centre).length() + l.radius).fold(0.0, f32::max);
    inner_node([centre, normal], area, radius, [skip, first, leaves.len() as u32])
}

/// An inner node of `[centre, mean normal]`, `area` and `radius`, at
/// `[skip, first, count]` of the layout.
pub(crate) fn inner_node(
    [centre, normal]: [Vec3; 2],
    area: f32,
    radius: f32,
    [skip, first, count]: [u32; 3],
) -> DiscNode {
    DiscNode {
        position: centre.to_array(),
        area,
        // Rounding can push the mean a hair past unit length.
        normal: normal.clamp_length_max(1.0).to_array(),
        radius,
        skip,
        first,
        count,
        pad: 0,
    }
}
