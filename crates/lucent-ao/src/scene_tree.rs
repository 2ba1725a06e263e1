//! A scene's tree assembled from a tree of each object's own: a small
//! tree over the objects whose leaves are the objects' trees, in the same
//! stackless preorder as [`DiscTree::build`]'s. An object that moves
//! changes its own nodes and the few nodes above it, so a frame where one
//! object of many moved redoes O(that object) on the CPU and writes only
//! those ranges, not O(n log n) over the whole scene.

use crate::tree::{DiscNode, DiscTree, inner_node};
use crate::{AoError, MAX_ELEMENTS};
use glam::Vec3;
use std::ops::Range;

/// One object's tree (its nodes and leaves in world space) and where its
/// elements start among the scene's ([`DiscTree::order`] indexes all of
/// them, object after object).
#[derive(Clone, Copy, Debug)]
pub struct Part<'a> {
    /// The object's tree, indexed from 0 as [`DiscTree::build`] makes it.
    pub tree: &'a DiscTree,
    /// The scene's index of the object's first element.
    pub vertex_base: u32,
    /// Whether `tree` differs from the one this part had in the last
    /// [`SceneTree::update`]: only such parts are copied again.
    pub moved: bool,
}

/// Where a part's nodes and leaves sit in the assembled tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Slot {
    node: u32,
    leaf: u32,
    nodes: u32,
    vertex_base: u32,
}

/// A node of the tree over the objects and its two children.
#[derive(Clone, Copy, Debug)]
struct Top {
    at: u32,
    left: u32,
    right: u32,
}

/// What changed in the assembled tree since the last update, for an
/// upload that writes only that.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Change {
    /// The layout moved (parts reordered, resized, added or removed):
    /// every node, leaf and order entry may differ.
    Whole,
    /// Only these ranges differ, sorted and disjoint.
    Ranges {
        /// Of [`DiscTree::nodes`].
        nodes: Vec<Range<usize>>,
        /// Of [`DiscTree::elements`] and [`DiscTree::order`] alike.
        leaves: Vec<Range<usize>>,
    },
}

/// The scene's tree and how it was assembled, kept to patch in place.
#[derive(Clone, Debug)]
pub struct SceneTree {
    tree: DiscTree,
    slots: Vec<Slot>,
    /// Children before parents, as they are refitted.
    top: Vec<Top>,
    /// The parts in leaf order.
    sequence: Vec<u32>,
}

impl SceneTree {
    /// The tree over `parts`: their roots grouped by median splits along
    /// the longest side of their centres' bounds, as [`DiscTree::build`]
    /// groups elements, each part's tree below its leaf of that grouping.
    pub fn assemble(parts: &[Part<'_>]) -> Result<Self, AoError> {
        let leaves: usize = parts.iter().map(|p| p.tree.elements.len()).sum();
        if leaves > MAX_ELEMENTS {
            return Err(AoError::TooMany { count: leaves, max: MAX_ELEMENTS });
        }
        if parts.is_empty() || parts.iter().any(|p| p.tree.nodes.is_empty()) {
            return Err(AoError::Empty);
        }
        let mut out = Self {
            tree: DiscTree {
                nodes: Vec::with_capacity(2 * leaves),
                elements: Vec::with_capacity(leaves),
                order: Vec::with_capacity(leaves),
            },
            slots: vec![Slot { node: 0, leaf: 0, nodes: 0, vertex_base: 0 }; parts.len()],
            top: Vec::with_capacity(parts.len()),
            sequence: sequence(parts),
        };
        let sequence = std::mem::take(&mut out.sequence);
        out.emit(parts, &sequence);
        out.sequence = sequence;
        Ok(out)
    }

    /// The assembled tree.
    pub fn tree(&self) -> &DiscTree {
        &self.tree
    }

    /// The tree over `parts` again, patched in place where the layout
    /// holds (the same parts of the same sizes, grouped in the same order):
    /// the moved parts copied into their slots and the nodes above them
    /// refitted. Otherwise assembled anew.
    pub fn update(&mut self, parts: &[Part<'_>]) -> Result<Change, AoError> {
        let same_slots = parts.len() == self.slots.len()
            && parts.iter().zip(&self.slots).all(|(p, s)| {
                p.tree.nodes.len() == s.nodes as usize
                    && p.tree.elements.len() == (s.nodes as usize).div_ceil(2)
                    && p.vertex_base == s.vertex_base
            });
        if !same_slots || sequence(parts) != self.sequence {
            *self = Self::assemble(parts)?;
            return Ok(Change::Whole);
        }
        let (mut nodes, mut leaves) = (Vec::new(), Vec::new());
        for (part, slot) in parts.iter().zip(self.slots.clone()).filter(|(p, _)| p.moved) {
            let (at, leaf) = (slot.node as usize, slot.leaf as usize);
            for (dst, src) in self.tree.nodes[at..].iter_mut().zip(&part.tree.nodes) {
                *dst = shifted(src, slot);
            }
            for (k, src) in part.tree.elements.iter().enumerate() {
                self.tree.elements[leaf + k] = shifted(src, slot);
                self.tree.order[leaf + k] = part.vertex_base + part.tree.order[k];
            }
            nodes.push(at..at + part.tree.nodes.len());
            leaves.push(leaf..leaf + part.tree.elements.len());
        }
        if !nodes.is_empty() {
            for t in self.top.clone() {
                let n = &self.tree.nodes;
                self.tree.nodes[t.at as usize] =
                    combine(&n[t.left as usize], &n[t.right as usize], n[t.at as usize].skip);
                nodes.push(t.at as usize..t.at as usize + 1);
            }
        }
        Ok(Change::Ranges { nodes: merged(nodes), leaves: merged(leaves) })
    }

    /// Appends the subtree over `seq` (parts in leaf order) and returns its root.
    fn emit(&mut self, parts: &[Part<'_>], seq: &[u32]) -> u32 {
        let at = self.tree.nodes.len() as u32;
        if let [p] = seq {
            let part = &parts[*p as usize];
            let slot = Slot {
                node: at,
                leaf: self.tree.elements.len() as u32,
                nodes: part.tree.nodes.len() as u32,
                vertex_base: part.vertex_base,
            };
            self.tree.nodes.extend(part.tree.nodes.iter().map(|n| shifted(n, slot)));
            self.tree.elements.extend(part.tree.elements.iter().map(|n| shifted(n, slot)));
            self.tree.order.extend(part.tree.order.iter().map(|&o| part.vertex_base + o));
            self.slots[*p as usize] = slot;
            return at;
        }
        self.tree.nodes.push(DiscNode::default());
        let (left, right) = seq.split_at(seq.len() / 2);
        let left = self.emit(parts, left);
        let right = self.emit(parts, right);
        let n = &self.tree.nodes;
        self.tree.nodes[at as usize] = combine(&n[left as usize], &n[right as usize], n.len() as u32);
        self.top.push(Top { at, left, right });
        at
    }
}

/// `node` of a part's own tree at the part's place in the scene's.
fn shifted(node: &DiscNode, slot: Slot) -> DiscNode {
    DiscNode { skip: node.skip + slot.node, first: node.first + slot.leaf, ..*node }
}

/// The parts in the leaf order of the tree over them: median splits of
/// their roots' centres, the left half the first `len / 2`, as
/// [`SceneTree::emit`] splits them.
fn sequence(parts: &[Part<'_>]) -> Vec<u32> {
    let centres: Vec<Vec3> =
        parts.iter().map(|p| p.tree.nodes.first().map_or(Vec3::ZERO, |n| n.position.into())).collect();
    let mut ids: Vec<u32> = (0..parts.len() as u32).collect();
    split(&centres, &mut ids);
    ids
}

fn split(centres: &[Vec3], ids: &mut [u32]) {
    if ids.len() < 2 {
        return;
    }
    let (lo, hi) = ids.iter().fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), &i| {
        (lo.min(centres[i as usize]), hi.max(centres[i as usize]))
    });
    let axis = (hi - lo).max_position();
    let mid = ids.len() / 2;
    ids.select_nth_unstable_by(mid, |&a, &b| centres[a as usize][axis].total_cmp(&centres[b as usize][axis]));
    let (left, right) = ids.split_at_mut(mid);
    split(centres, left);
    split(centres, right);
}

/// The disc standing for two subtrees, from their discs alone: the same
/// area, centre and normal as the union of their leaves (each is an area
/// weighted mean), and a radius that holds both children's spheres, so it
/// holds every leaf (at most the children's spread looser than the
/// tightest, which only makes the walk open the node a little sooner).
fn combine(a: &DiscNode, b: &DiscNode, skip: u32) -> DiscNode {
    let area = a.area + b.area;
    let (pa, pb) = (Vec3::from(a.position), Vec3::from(b.position));
    // Without area the centre is the plain mean of the leaves, as
    // `group_disc` takes it.
    let (wa, wb) = if area > 0.0 {
        (a.area / area, b.area / area)
    } else {
        let n = (a.count + b.count) as f32;
        (a.count as f32 / n, b.count as f32 / n)
    };
    let centre = pa * wa + pb * wb;
    let normal = if area > 0.0 { Vec3::from(a.normal) * wa + Vec3::from(b.normal) * wb } else { Vec3::ZERO };
    let radius = ((pa - centre).length() + a.radius).max((pb - centre).length() + b.radius);
    inner_node([centre, normal], area, radius, [skip, a.first, a.count + b.count])
}

/// `ranges` sorted, with the overlapping and adjacent ones joined: fewer,
/// larger writes.
fn merged(mut ranges: Vec<Range<usize>>) -> Vec<Range<usize>> {
    ranges.sort_by_key(|r| r.start);
    let mut out: Vec<Range<usize>> = Vec::with_capacity(ranges.len());
    for r in ranges {
        match out.last_mut() {
            Some(last) if r.start <= last.end => last.end = last.end.max(r.end),
            _ => out.push(r),
        }
    }
    out
}
