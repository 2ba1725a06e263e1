//! What the stackless walk takes on trust, checked: the WGSL walk follows
//! `skip` and reads `first..first + count` with no bounds of its own, so a
//! tree assembled from parts (or patched in place) must keep exactly the
//! layout [`DiscTree::build`] makes. For tests and debugging: O(n log n).

use crate::AoError;
use crate::tree::{DiscNode, DiscTree};
use glam::Vec3;

/// Relative slack of the sums and distances recomputed here against the
/// tree's own, which added the same terms in another order in `f32`.
const SLACK: f32 = 1e-4;

impl DiscTree {
    /// Walks the tree and checks its layout and discs: 2n - 1 nodes in
    /// preorder, each `skip` the end of its subtree, every inner node with
    /// exactly two children whose leaf ranges make its own, leaves in
    /// order (leaf k is `elements[k]`), `order` a permutation, every value
    /// finite, and each inner disc consistent with its leaves (its area
    /// their sum, its sphere holding every leaf's disc).
    pub fn check(&self) -> Result<(), AoError> {
        let n = self.elements.len();
        if n == 0 || self.nodes.len() != 2 * n - 1 || self.order.len() != n {
            let broken = format!(
                "{} nodes, {} leaves and {} order entries; a tree of n leaves has 2n - 1 nodes and n of each",
                self.nodes.len(),
                n,
                self.order.len()
            );
            return Err(AoError::Layout { node: 0, broken });
        }
        let mut seen = vec![false; n];
        for (k, &o) in self.order.iter().enumerate() {
            if seen.get(o as usize).copied() != Some(false) {
                return Err(AoError::Layout {
                    node: 0,
                    broken: format!("order[{k}] = {o} repeats or is out of range"),
                });
            }
            seen[o as usize] = true;
        }
        let mut next_leaf = 0;
        self.visit(0, self.nodes.len(), &mut next_leaf)
    }

    /// Checks the subtree at `i`, which must end at `end`.
    fn visit(&self, i: usize, end: usize, next_leaf: &mut u32) -> Result<(), AoError> {
        let fail = |broken: String| Err(AoError::Layout { node: i, broken });
        let node = &self.nodes[i];
        let finite = Vec3::from(node.position).is_finite() && Vec3::from(node.normal).is_finite();
        if !(finite && node.area.is_finite() && node.radius.is_finite()) {
            return fail(format!("a value is not finite: {node:?}"));
        }
        if node.area < 0.0 || node.radius < 0.0 || Vec3::from(node.normal).length() > 1.0 + SLACK {
            return fail(format!("negative area or radius, or a normal longer than 1: {node:?}"));
        }
        if node.skip as usize != end {
            return fail(format!("skip {} but its subtree ends at {end}", node.skip));
        }
        if node.count == 1 {
            if end != i + 1 || node.first != *next_leaf {
                return fail(format!(
                    "a leaf with skip {} and first {}, expected leaf {next_leaf}",
                    node.skip, node.first
                ));
            }
            if self.elements.get(node.first as usize) != Some(node) {
                return fail(format!("elements[{}] is not this leaf", node.first));
            }
            *next_leaf += 1;
            return Ok(());
        }
        let left = i + 1;
        let right = self.nodes.get(left).map_or(end, |l| l.skip as usize);
        if node.count < 2 || right <= left || right >= end {
            return fail(format!("count {}, but its children do not split [{}, {end})", node.count, i + 1));
        }
        self.visit(left, right, next_leaf)?;
        self.visit(right, end, next_leaf)?;
        let (l, r) = (&self.nodes[left], &self.nodes[right]);
        if node.first != l.first || node.count != l.count + r.count {
            return fail(format!(
                "first {} count {}, but its children cover {} + {}",
                node.first, node.count, l.count, r.count
            ));
        }
        self.check_disc(i)
    }

    /// Checks node `i`'s disc against the leaves below it.
    fn check_disc(&self, i: usize) -> Result<(), AoError> {
        let node = &self.nodes[i];
        let leaves: &[DiscNode] = &self.elements[node.first as usize..(node.first + node.count) as usize];
        let sum: f64 = leaves.iter().map(|l| f64::from(l.area)).sum();
        if (f64::from(node.area) - sum).abs() > f64::from(SLACK) * sum + 1e-30 {
            return Err(AoError::Layout { node: i, broken: format!("area {} but its leaves' sum {sum}", node.area) });
        }
        let centre = Vec3::from(node.position);
        let slack = SLACK * (node.radius + centre.abs().max_element()) + 1e-30;
        for (k, l) in leaves.iter().enumerate() {
            let reach = (Vec3::from(l.position) - centre).length() + l.radius;
            if reach > node.radius + slack {
                let broken = format!(
                    "radius {} but leaf {} reaches {reach} from its centre",
                    node.radius,
                    node.first as usize + k
                );
                return Err(AoError::Layout { node: i, broken });
            }
        }
        Ok(())
    }
}
