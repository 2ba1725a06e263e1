//! The four-wide hierarchy the traversals walk: the binary tree collapsed
//! so that one node holds four child boxes side by side in SIMD lanes, and
//! one slab test decides all four.
//!
//! The binary build stays the source of truth (its SAH splits, its leaves
//! and triangle order); collapsing only removes every other level of
//! boxes. Each child box is the binary node's own box and its slab test
//! computes the same lane-wise operations, so a box passes here exactly
//! when it passes in the binary tree: the closest hit (ties broken by the
//! lower triangle index) and the occlusion answer do not depend on which
//! tree is walked.

use super::{Node, ROBUST, Triangle, intersect_triangle};
use crate::Ray;
use crate::bvh::Hit;
use glam::Vec4;

/// Children per node.
pub(super) const WIDTH: usize = 4;
/// Entries a traversal stack holds before it spills to the heap: three per
/// level of a tree 16 wide levels deep (the benchmark scene's binary tree
/// is 16 deep, its wide one about half that). A larger array would cost
/// its initialisation on every ray.
const INLINE: usize = 48;

/// A last-in first-out stack that lives on the call stack up to
/// [`INLINE`] entries and spills beyond (a degenerate tree can be 96
/// levels deep); `Vec::new` allocates nothing until it is used.
pub(super) struct Stack<T: Copy + Default> {
    inline: [T; INLINE],
    len: usize,
    spill: Vec<T>,
}

impl<T: Copy + Default> Stack<T> {
    pub(super) fn new() -> Self {
        Self { inline: [T::default(); INLINE], len: 0, spill: Vec::new() }
    }

    #[inline]
    pub(super) fn push(&mut self, v: T) {
        if self.len < INLINE {
            self.inline[self.len] = v;
            self.len += 1;
        } else {
            self.spill.push(v);
        }
    }

    #[inline]
    pub(super) fn pop(&mut self) -> Option<T> {
        if let Some(v) = self.spill.pop() {
            return Some(v);
        }
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        Some(self.inline[self.len])
    }
}

/// Four child boxes in structure-of-arrays form, and what each child is:
/// 128 bytes, aligned to start a cache line, so a visit touches two.
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
pub(super) struct Node4 {
    /// `bounds[0][axis]` holds the four children's lower bounds on that
    /// axis, `bounds[1][axis]` their upper bounds: indexed by side, so a
    /// ray picks its near and far planes by the signs of its direction.
    pub(super) bounds: [[Vec4; 3]; 2],
    /// Interior child: index of its wide node. Leaf: first triangle.
    pub(super) child: [u32; WIDTH],
    /// Triangles of a leaf child (at most `MAX_LEAF`); 0 for an interior child.
    pub(super) count: [u8; WIDTH],
    /// Bit `i` set when child `i` exists.
    pub(super) valid: u32,
}

/// Collapses the binary tree `nodes` (root at 0) into wide nodes, root at 0.
pub(super) fn collapse(nodes: &[Node]) -> Vec<Node4> {
    let mut wide = Vec::with_capacity(nodes.len() / 2 + 1);
    let root = &nodes[0];
    if root.count > 0 || nodes.len() == 1 {
        // A single leaf (or an empty tree): one wide node with one child.
        wide.push(node4(nodes, &[0], |_| 0));
        return wide;
    }
    build(nodes, 0, &mut wide);
    wide
}

fn half_area(n: &Node) -> f32 {
    let d = (n.max - n.min).max(glam::Vec3::ZERO);
    d.x * d.y + d.y * d.z + d.z * d.x
}

/// Builds the wide node for the binary interior node `index` and returns
/// its position in `wide`.
fn build(nodes: &[Node], index: usize, wide: &mut Vec<Node4>) -> u32 {
    let children_of = |i: usize| [i + 1, nodes[i].offset as usize];
    let mut children: Vec<usize> = children_of(index).to_vec();
    // Open the largest interior child until there are four: large boxes are
    // the ones a ray most often enters.
    while children.len() < WIDTH {
        let widest = children
            .iter()
            .enumerate()
            .filter(|(_, c)| nodes[**c].count == 0)
            .max_by(|(_, a), (_, b)| half_area(&nodes[**a]).total_cmp(&half_area(&nodes[**b])));
        let Some((k, &c)) = widest else { break };
        children.splice(k..=k, children_of(c));
    }
    let at = wide.len();
    wide.push(node4(nodes, &children, |_| 0));
    let mut refs = [0u32; WIDTH];
    for (slot, &c) in children.iter().enumerate() {
        if nodes[c].count == 0 {
            refs[slot] = build(nodes, c, wide);
        }
    }
    wide[at] = node4(nodes, &children, |slot| refs[slot]);
    at as u32
}

/// The wide node over the binary `children`, interior ones pointing at
/// `interior(slot)`.
fn node4(nodes: &[Node], children: &[usize], interior: impl Fn(usize) -> u32) -> Node4 {
    let mut n = Node4 { bounds: [[Vec4::ZERO; 3]; 2], child: [0; WIDTH], count: [0; WIDTH], valid: 0 };
    for (slot, &c) in children.iter().enumerate() {
        let b = &nodes[c];
        for axis in 0..3 {
            n.bounds[0][axis][slot] = b.min[axis];
            n.bounds[1][axis][slot] = b.max[axis];
        }
        if b.count > 0 {
            n.child[slot] = b.offset;
            n.count[slot] = u8::try_from(b.count).expect("the build makes leaves of at most MAX_LEAF triangles");
        } else {
            n.child[slot] = interior(slot);
        }
        n.valid |= 1 << slot;
    }
    n
}

/// A ray's origin and inverse direction splatted across the lanes, and
/// which side of a box it meets first on each axis.
struct Lanes {
    origin: [Vec4; 3],
    inv_dir: [Vec4; 3],
    /// 0 where the direction is positive (the lower bound is met first),
    /// 1 where it is negative.
    near: [usize; 3],
}

impl Lanes {
    fn new(ray: &Ray) -> Self {
        let (o, d) = (ray.origin, ray.inv_dir);
        Self {
            origin: [Vec4::splat(o.x), Vec4::splat(o.y), Vec4::splat(o.z)],
            inv_dir: [Vec4::splat(d.x), Vec4::splat(d.y), Vec4::splat(d.z)],
            // The inverse direction is never zero (see `Ray::inv_dir`).
            near: [d.x, d.y, d.z].map(|v| usize::from(v < 0.0)),
        }
    }

    /// The entry distances of the four boxes and the mask of those the ray
    /// meets within `(t_min, t_max)`. The binary tree's slab test per lane,
    /// with the same results: on each axis the near plane's distance is
    /// the smaller of the two (the planes are ordered by the direction's
    /// sign), and scaling the far distance by `ROBUST` after the minimum
    /// over the axes rounds to the same value as before it (rounding is
    /// monotonic).
    #[inline]
    fn slab(&self, n: &Node4, t_min: f32, t_max: f32) -> (Vec4, u32) {
        let t = |side: usize, axis: usize| (n.bounds[side & 1][axis] - self.origin[axis]) * self.inv_dir[axis];
        let [nx, ny, nz] = self.near;
        let near = t(nx, 0).max(t(ny, 1)).max(t(nz, 2)).max(Vec4::splat(t_min));
        let far = (t(1 - nx, 0).min(t(1 - ny, 1)).min(t(1 - nz, 2)) * ROBUST).min(Vec4::splat(t_max));
        (near, near.cmple(far).bitmask() & n.valid)
    }
}

/// The closest hit in `(t_min, t_max)`; see [`super::Bvh::intersect`].
pub(super) fn intersect(wide: &[Node4], triangles: &[Triangle], ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
    let lanes = Lanes::new(ray);
    let mut best: Option<Hit> = None;
    let mut t_far = t_max;
    // (child, count, entry distance); count 0 is a wide node.
    let mut stack: Stack<(u32, u32, f32)> = Stack::new();
    let mut current = (0u32, 0u32);
    loop {
        let (child, count) = current;
        if count > 0 {
            let first = child as usize;
            for (i, tri) in triangles[first..first + count as usize].iter().enumerate() {
                let prim = (first + i) as u32;
                let t_best = best.map_or(f64::from(t_max), |h| h.t.next_up());
                if let Some(c) = intersect_triangle(&ray.probe(), tri, f64::from(t_min), t_best)
                    && best.is_none_or(|b| c.t < b.t || prim < b.prim)
                {
                    best = Some(c.hit(prim));
                    t_far = t_far.min(super::cull_distance(c.t));
                }
            }
        } else {
            let n = &wide[child as usize];
            let (near, mask) = lanes.slab(n, t_min, t_far);
            if let Some(next) = descend(n, near, mask, &mut stack) {
                current = next;
                continue;
            }
        }
        // Pop the next subtree that can still hold a closer hit.
        loop {
            let Some((child, count, entry)) = stack.pop() else {
                return best;
            };
            if entry <= t_far * ROBUST {
                current = (child, count);
                break;
            }
        }
    }
}

/// Of the children of `n` in `mask`, entered at distances `near`: pushes
/// all but the nearest onto `stack`, farthest first (an insertion sort of
/// at most four), and returns the nearest (child, triangle count) to walk
/// next; `None` for an empty mask.
#[inline]
pub(super) fn descend(n: &Node4, near: Vec4, mut mask: u32, stack: &mut Stack<(u32, u32, f32)>) -> Option<(u32, u32)> {
    let mut hits = [(0f32, 0usize); WIDTH];
    let near = near.to_array();
    let mut k = 0;
    while mask != 0 {
        let slot = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        k = insert_farthest_first(&mut hits, k, (near[slot], slot));
    }
    if k == 0 {
        return None;
    }
    for &(t, slot) in &hits[..k - 1] {
        stack.push((n.child[slot], u32::from(n.count[slot]), t));
    }
    let slot = hits[k - 1].1;
    Some((n.child[slot], u32::from(n.count[slot])))
}

/// Inserts `entry` (entry distance first) among the first `k` of `hits`,
/// kept sorted farthest first, and returns the new count: an insertion
/// sort of at most four boxes.
#[inline]
pub(super) fn insert_farthest_first<T: Copy>(hits: &mut [(f32, T); WIDTH], k: usize, entry: (f32, T)) -> usize {
    let mut j = k;
    while j > 0 && hits[j - 1].0 < entry.0 {
        hits[j] = hits[j - 1];
        j -= 1;
    }
    hits[j] = entry;
    k + 1
}

/// Whether anything lies in `(t_min, t_max)`; see [`super::Bvh::occluded`].
pub(super) fn occluded(wide: &[Node4], triangles: &[Triangle], ray: &Ray, t_min: f32, t_max: f32) -> bool {
    let lanes = Lanes::new(ray);
    let mut stack: Stack<u32> = Stack::new();
    stack.push(0);
    while let Some(node) = stack.pop() {
        let n = &wide[node as usize];
        let (_, mut mask) = lanes.slab(n, t_min, t_max);
        while mask != 0 {
            let slot = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let count = n.count[slot] as usize;
            if count == 0 {
                stack.push(n.child[slot]);
                continue;
            }
            let first = n.child[slot] as usize;
            let tris = &triangles[first..first + count];
            if tris.iter().any(|t| intersect_triangle(&ray.probe(), t, f64::from(t_min), f64::from(t_max)).is_some()) {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::{INLINE, Stack};

    /// Past its inline entries the stack spills to the heap and still pops
    /// last in, first out (a degenerate tree needs it; no test scene is
    /// deep enough to reach it through a traversal).
    #[test]
    fn the_stack_spills_and_stays_last_in_first_out() {
        let mut stack: Stack<u32> = Stack::new();
        let n = 3 * INLINE as u32 + 5;
        for v in 0..n {
            stack.push(v);
        }
        assert_eq!(stack.spill.len(), n as usize - INLINE);
        let popped: Vec<u32> = std::iter::from_fn(|| stack.pop()).collect();
        assert_eq!(popped, (0..n).rev().collect::<Vec<_>>());
        // Interleaved pushes and pops across the boundary.
        for v in 0..INLINE as u32 + 2 {
            stack.push(v);
        }
        assert_eq!(stack.pop(), Some(INLINE as u32 + 1));
        stack.push(99);
        assert_eq!(stack.pop(), Some(99));
        assert_eq!(stack.pop(), Some(INLINE as u32));
        assert_eq!(stack.pop(), Some(INLINE as u32 - 1));
    }
}
