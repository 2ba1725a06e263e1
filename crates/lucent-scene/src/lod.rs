//! Levels of detail by vertex clustering, with an error bound a renderer can
//! compare with the size of a pixel or a shadow-map texel.
//!
//! A real model may have far more triangles than a view can show: a
//! million-triangle scan drawn 150 pixels tall puts dozens of triangles in
//! every pixel, and a rasteriser pays for each. Clustering (Rossignac and
//! Borrel's method) snaps every vertex into a grid cell, merges the
//! vertices of a cell into their mean, and drops the triangles that
//! collapse. It is chosen over quadric edge collapse (meshoptimizer's
//! simplifier) because its error has a bound that holds for every point:
//! each simplified triangle is the image of an original one under the
//! vertex map, so a point of the surface moves by at most the largest
//! distance a vertex moved, which is measured and kept as
//! [`Level::max_error`]. A renderer draws the coarsest level whose error,
//! projected, is under half a pixel, and no point of the surface it draws
//! is more than half a pixel from where the full mesh puts it. Quadrics
//! reach fewer triangles for the same look but bound nothing a renderer
//! can test against a pixel, and would bring a C++ build into every
//! binary that draws a mesh.
//!
//! Vertices are merged only with others whose normals point into the same
//! sixth of the sphere (by their largest component), so a hard edge (a
//! cube's, the Duck's bill) stays hard instead of being averaged round.

use crate::{Mesh, Vertex};
use glam::{Vec2, Vec3, Vec4};
use std::collections::HashMap;

/// Meshes with fewer triangles get no coarser levels: what they cost is
/// not worth a second upload, and the demos' own procedural meshes (cut
/// for their screen size already) stay exactly as drawn.
pub const LOD_MIN_TRIANGLES: usize = 32_768;

/// One level: a mesh and how far, at most, any point of the full mesh's
/// surface moved to reach it (in the mesh's own units).
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// The simplified mesh.
    pub mesh: Mesh,
    /// The largest distance a vertex moved to its cluster's mean, which
    /// bounds the distance of every surface point (0 for the full mesh).
    pub max_error: f32,
}

/// A mesh and its coarser versions, finest first.
#[derive(Clone, Debug, PartialEq)]
pub struct LevelsOfDetail {
    /// The full mesh first (error 0), then each coarser level, every one
    /// with at most half the triangles of the one before.
    pub levels: Vec<Level>,
}

impl LevelsOfDetail {
    /// The full mesh and, if it has at least [`LOD_MIN_TRIANGLES`]
    /// triangles, coarser levels with cells doubling from 1/4096 of its
    /// bounding box's diagonal, each kept only if it at least halves the
    /// triangles of the last kept, down to about a thousand triangles.
    pub fn new(mesh: &Mesh) -> Self {
        let mut levels = vec![Level { mesh: mesh.clone(), max_error: 0.0 }];
        levels.extend(coarser_levels(mesh));
        Self { levels }
    }

    /// The coarsest level whose error is at most `max_error` (mesh units):
    /// 0, the full mesh, when none is coarse enough or the bound is not a
    /// positive number.
    pub fn choose(&self, max_error: f32) -> usize {
        self.levels.iter().rposition(|l| l.max_error <= max_error).unwrap_or(0)
    }
}

/// [`LevelsOfDetail::new`]'s levels after the full mesh, without a copy
/// of it: what a renderer that uploads the full mesh itself needs (at 10^6
/// triangles a copy is tens of megabytes made at start-up for nothing).
pub fn coarser_levels(mesh: &Mesh) -> Vec<Level> {
    let mut levels: Vec<Level> = Vec::new();
    let Some(bounds) = mesh.bounds() else { return levels };
    let diagonal = (bounds.max - bounds.min).length();
    if mesh.triangle_count() < LOD_MIN_TRIANGLES || !(diagonal > 0.0 && diagonal.is_finite()) {
        return levels;
    }
    // Each level clusters the one before (far fewer vertices than the full
    // mesh), and its error is measured from the full mesh's own vertices
    // through the composed maps, so the bound stays exact.
    let mut cell = diagonal / 4096.0;
    let mut map: Vec<u32> = (0..mesh.vertices.len() as u32).collect();
    loop {
        let last = levels.last().map_or(mesh, |l| &l.mesh);
        if last.triangle_count() <= 1_000 || cell >= diagonal {
            return levels;
        }
        let (coarser, step) = cluster(last, cell);
        if coarser.triangle_count() > 0 && 2 * coarser.triangle_count() <= last.triangle_count() {
            map.iter_mut().for_each(|k| *k = step[*k as usize]);
            levels.push(Level { max_error: displacement(mesh, &map, &coarser), mesh: coarser });
        }
        cell *= 2.0;
    }
}

/// Which sixth of the sphere a normal points into: its largest component
/// and that component's sign.
fn normal_bin(n: [f32; 3]) -> u8 {
    let n = Vec3::from(n);
    let a = n.abs();
    let (axis, v) = if a.x >= a.y && a.x >= a.z {
        (0, n.x)
    } else if a.y >= a.z {
        (1, n.y)
    } else {
        (2, n.z)
    };
    axis * 2 + u8::from(v < 0.0)
}

impl Mesh {
    /// This mesh with every triangle split into four at its edges'
    /// midpoints (a shared edge's midpoint made once, so the surface stays
    /// closed where it was, normals and UVs interpolated): the same surface
    /// with four times the triangles, which is how lucent makes a real
    /// model dense enough to measure what its techniques cost at 10^6
    /// triangles.
    pub fn split_triangles(&self) -> Mesh {
        let mut vertices = self.vertices.clone();
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, vertices: &mut Vec<Vertex>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (vertices[a as usize], vertices[b as usize]);
                let mid = |x: &[f32], y: &[f32], out: &mut [f32]| {
                    out.iter_mut().zip(x.iter().zip(y)).for_each(|(o, (x, y))| *o = 0.5 * (x + y));
                };
                let mut v = p;
                mid(&p.position, &q.position, &mut v.position);
                mid(&p.uv, &q.uv, &mut v.uv);
                v.normal = (Vec3::from(p.normal) + Vec3::from(q.normal))
                    .try_normalize()
                    .unwrap_or(Vec3::from(p.normal))
                    .to_array();
                vertices.push(v);
                (vertices.len() - 1) as u32
            })
        };
        let mut indices = Vec::with_capacity(self.indices.len() * 4);
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] = [t[0], t[1], t[2]];
            if [a, b, c].iter().any(|&i| i as usize >= self.vertices.len()) {
                continue;
            }
            let ab = midpoint(a, b, &mut vertices);
            let bc = midpoint(b, c, &mut vertices);
            let ca = midpoint(c, a, &mut vertices);
            indices.extend([a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca]);
        }
        Mesh { name: format!("{} split", self.name), vertices, indices }
    }

    /// This mesh with its vertices clustered in cells of side `cell` (its
    /// units), and the largest distance a vertex moved: see [`clustered`].
    pub fn clustered(&self, cell: f32) -> Level {
        clustered(self, cell)
    }
}

/// `mesh` with its vertices clustered in cells of side `cell` (its units):
/// each cluster's position, UV and normal are its vertices' means (the
/// normal renormalised), its tangent the first vertex's made perpendicular
/// to that normal; triangles with two corners in one cluster are dropped
/// and a triangle repeated over the same three clusters is kept once.
fn clustered(mesh: &Mesh, cell: f32) -> Level {
    let (clustered, cluster_of) = cluster(mesh, cell);
    Level { max_error: displacement(mesh, &cluster_of, &clustered), mesh: clustered }
}

/// The farthest any vertex of `mesh` moved to the vertex `map` sends it to
/// in `to`: the bound every point of the surface keeps.
fn displacement(mesh: &Mesh, map: &[u32], to: &Mesh) -> f32 {
    mesh.vertices
        .iter()
        .zip(map)
        .map(|(v, &k)| Vec3::from(v.position).distance(Vec3::from(to.vertices[k as usize].position)))
        .fold(0.0f32, f32::max)
}

/// [`clustered`]'s mesh and the cluster of each of `mesh`'s vertices.
fn cluster(mesh: &Mesh, cell: f32) -> (Mesh, Vec<u32>) {
    #[derive(Default)]
    struct Sum {
        position: Vec3,
        normal: Vec3,
        uv: Vec2,
        tangent: Option<Vec4>,
        count: u32,
    }
    let origin = mesh.bounds().map_or(Vec3::ZERO, |b| b.min);
    let key = |v: &Vertex| {
        let c = ((Vec3::from(v.position) - origin) / cell).floor();
        (c.x as i64, c.y as i64, c.z as i64, normal_bin(v.normal))
    };
    let mut cluster_of = Vec::with_capacity(mesh.vertices.len());
    let mut clusters: HashMap<(i64, i64, i64, u8), u32> = HashMap::new();
    let mut sums: Vec<Sum> = Vec::new();
    for v in &mesh.vertices {
        let next = sums.len() as u32;
        let k = *clusters.entry(key(v)).or_insert(next);
        if k == next {
            sums.push(Sum::default());
        }
        let s = &mut sums[k as usize];
        s.position += Vec3::from(v.position);
        s.normal += Vec3::from(v.normal);
        s.uv += Vec2::from(v.uv);
        s.tangent.get_or_insert(Vec4::from(v.tangent));
        s.count += 1;
        cluster_of.push(k);
    }
    let vertices: Vec<Vertex> = sums
        .iter()
        .map(|s| {
            let n = s.count as f32;
            let normal = s.normal.try_normalize().unwrap_or(Vec3::Y);
            let t = s.tangent.unwrap_or(Vec4::X);
            let along = (t.truncate() - normal * normal.dot(t.truncate()))
                .try_normalize()
                .unwrap_or(normal.any_orthonormal_vector());
            Vertex {
                position: (s.position / n).to_array(),
                normal: normal.to_array(),
                uv: (s.uv / n).to_array(),
                tangent: along.extend(if t.w < 0.0 { -1.0 } else { 1.0 }).to_array(),
            }
        })
        .collect();
    let mut seen = std::collections::HashSet::new();
    let mut indices = Vec::new();
    for t in mesh.indices.chunks_exact(3) {
        let c = [t[0], t[1], t[2]].map(|i| cluster_of.get(i as usize).copied().unwrap_or(u32::MAX));
        if c.contains(&u32::MAX) || c[0] == c[1] || c[1] == c[2] || c[0] == c[2] {
            continue;
        }
        let mut sorted = c;
        sorted.sort_unstable();
        if seen.insert(sorted) {
            indices.extend(c);
        }
    }
    (Mesh { name: format!("{} (cells of {cell:e})", mesh.name), vertices, indices }, cluster_of)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_mesh_has_one_level_and_any_bound_chooses_it() {
        let lods = LevelsOfDetail::new(&Mesh::sphere(1.0, 64, 32));
        assert_eq!(lods.levels.len(), 1);
        assert_eq!(lods.choose(10.0), 0);
        assert_eq!(lods.choose(f32::NAN), 0);
    }

    #[test]
    fn a_hard_edge_is_not_averaged() {
        // A cube's corners have three vertices, one per face normal, at one
        // place: in one cell, they stay three.
        let cube = Mesh::cube(1.0);
        let level = clustered(&cube, 4.0);
        assert_eq!(level.mesh.vertices.len(), 6, "one cluster per face direction");
        for v in &level.mesh.vertices {
            let n = Vec3::from(v.normal);
            assert!((n.abs().max_element() - 1.0).abs() < 1e-6, "{n}");
        }
    }
}
