//! Repairs a loader makes to a mesh from a file lucent did not write, and
//! what it refuses instead.
//!
//! Two defects are common in exported models and harmless once fixed, so
//! they are repaired and counted: triangles without area (a repeated index,
//! or corners on one point or line) draw nothing yet break tangent frames
//! and ray-triangle tests, and zero or NaN normals (an exporter's "no
//! normal") would light a vertex black or poison every pixel it touches.
//! Non-finite positions, UVs and tangents are refused by
//! [`Mesh::validate`]: there is no right place to move a vertex to, and
//! guessing would hide a broken file.

use crate::Mesh;
use glam::Vec3;
use std::fmt;

/// What [`Mesh::repair`] changed. The loaders log it as a warning (through
/// the `log` crate) naming the mesh and the counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Repairs {
    /// Triangles removed because they have no area in f32: two equal
    /// indices, or three corners on one point or one line.
    pub degenerate_triangles: usize,
    /// Normals that were zero, NaN or infinite, replaced by the smooth
    /// normal of the faces around the vertex (area-weighted, as
    /// [`Mesh::compute_normals`]).
    pub normals: usize,
}

impl Repairs {
    /// Whether nothing was changed.
    pub fn is_empty(&self) -> bool {
        *self == Repairs::default()
    }
}

impl fmt::Display for Repairs {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        if self.degenerate_triangles > 0 {
            parts.push(format!(
                "removed {} degenerate triangle(s) (no area: a repeated index or corners on one line)",
                self.degenerate_triangles
            ));
        }
        if self.normals > 0 {
            parts.push(format!("replaced {} zero or non-finite normal(s) by the faces' smooth normal", self.normals));
        }
        if parts.is_empty() {
            return f.write_str("nothing repaired");
        }
        write!(f, "{}; fix the source model to silence this", parts.join(" and "))
    }
}

impl Mesh {
    /// Removes triangles without area and replaces unusable normals, and
    /// says how many of each. Triangles with an index out of range or a
    /// non-finite corner are kept, so that [`Mesh::validate`] reports them
    /// instead of their quietly disappearing.
    pub fn repair(&mut self) -> Repairs {
        let before = self.indices.len() / 3;
        let vertices = &self.vertices;
        let whole = self.indices.len() - self.indices.len() % 3;
        let mut kept = Vec::with_capacity(whole);
        for tri in self.indices[..whole].chunks_exact(3) {
            if !is_degenerate(vertices, [tri[0], tri[1], tri[2]]) {
                kept.extend_from_slice(tri);
            }
        }
        kept.extend_from_slice(&self.indices[whole..]);
        self.indices = kept;
        let degenerate_triangles = before - self.indices.len() / 3;

        let unusable: Vec<usize> = (0..self.vertices.len())
            .filter(|&k| Vec3::from(self.vertices[k].normal).try_normalize().is_none())
            .collect();
        if !unusable.is_empty() {
            let smooth = self.smooth_normals();
            for &k in &unusable {
                self.vertices[k].normal = smooth[k].to_array();
            }
        }
        Repairs { degenerate_triangles, normals: unusable.len() }
    }
}

/// A triangle whose indices are in range and corners finite, but which
/// covers no area.
fn is_degenerate(vertices: &[crate::Vertex], tri: [u32; 3]) -> bool {
    let [a, b, c] = tri;
    let corners = tri.map(|i| vertices.get(i as usize).map(|v| Vec3::from(v.position)));
    let [Some(pa), Some(pb), Some(pc)] = corners else {
        return false;
    };
    if !(pa.is_finite() && pb.is_finite() && pc.is_finite()) {
        return false;
    }
    a == b || b == c || a == c || (pb - pa).cross(pc - pa).length_squared() == 0.0
}
