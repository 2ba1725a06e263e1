//! Smooth vertex normals for meshes whose file gave none.

use crate::Mesh;
use glam::Vec3;

/// The normal given to a vertex that no usable triangle touches: any unit
/// vector keeps [`Mesh::validate`] satisfied, and such a vertex is never lit.
const LONELY_NORMAL: Vec3 = Vec3::Y;

impl Mesh {
    /// Replaces every normal with the area-weighted average of the faces
    /// around the vertex.
    ///
    /// Weighting by area (the unnormalised cross product of two edges) lets
    /// large faces dominate and sliver triangles, which a triangulator adds
    /// freely, count for almost nothing. Faces are averaged per vertex index,
    /// so vertices that a file split on purpose (along a UV seam or a hard
    /// edge) keep separate normals. Triangles with an index out of range are
    /// skipped; [`Mesh::validate`] reports them.
    pub fn compute_normals(&mut self) {
        let smooth = self.smooth_normals();
        for (v, n) in self.vertices.iter_mut().zip(smooth) {
            v.normal = n.to_array();
        }
    }

    /// The unit area-weighted normal of every vertex ([`LONELY_NORMAL`]
    /// where no usable triangle touches it), leaving the mesh as it is.
    pub(crate) fn smooth_normals(&self) -> Vec<Vec3> {
        let mut sums = vec![Vec3::ZERO; self.vertices.len()];
        for tri in self.indices.chunks_exact(3) {
            let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| i as usize);
            let (Some(pa), Some(pb), Some(pc)) = (self.vertices.get(a), self.vertices.get(b), self.vertices.get(c))
            else {
                continue;
            };
            let [pa, pb, pc] = [pa, pb, pc].map(|v| Vec3::from(v.position));
            let n = (pb - pa).cross(pc - pa);
            if n.is_finite() {
                for i in [a, b, c] {
                    sums[i] += n;
                }
            }
        }
        sums.into_iter().map(|n| n.try_normalize().unwrap_or(LONELY_NORMAL)).collect()
    }
}
