//! MikkTSpace tangents, the ones normal maps are baked against.
//!
//! A normal map only looks right when the renderer rebuilds the same tangent
//! frame the baker used; Blender, Substance and the glTF specification all
//! use Mikkelsen's algorithm, so lucent does too, through the `mikktspace`
//! crate. Its bitangent points along +v of the texture coordinates as
//! stored, which is this crate's convention (see [`crate::Vertex`]).

use crate::{Mesh, Vertex};
use glam::{Vec3, Vec4};

/// Corner tangents closer than this (and of equal sign) share a vertex.
const SAME_TANGENT: f32 = 1e-4;

/// A unit tangent perpendicular to `normal` when no texture direction can be
/// had (no UVs, a triangle of zero UV area): shading without a normal map
/// needs only *some* frame, and a finite one keeps the shaders NaN-free.
pub(crate) fn fallback_tangent(normal: Vec3) -> Vec4 {
    match normal.try_normalize() {
        Some(n) => n.any_orthonormal_vector().extend(1.0),
        None => Vec4::new(1.0, 0.0, 0.0, 1.0),
    }
}

/// Makes `t` a unit tangent perpendicular to `normal` with `w = ±1`, or the
/// fallback when nothing of it survives (zero, parallel to the normal, NaN).
pub(crate) fn orthonormal_tangent(t: Vec4, normal: Vec3) -> Vec4 {
    let Some(n) = normal.try_normalize() else {
        return fallback_tangent(normal);
    };
    let xyz = t.truncate();
    match (xyz - n * n.dot(xyz)).try_normalize() {
        Some(t3) => t3.extend(if t.w < 0.0 { -1.0 } else { 1.0 }),
        None => fallback_tangent(n),
    }
}

/// The triangles MikkTSpace may see: indices in range and every attribute
/// finite, since the transcribed C code has no guard against NaN.
struct Corners<'a> {
    vertices: &'a [Vertex],
    triangles: Vec<[u32; 3]>,
    /// One tangent per triangle corner; NaN until MikkTSpace sets it.
    tangents: Vec<[f32; 4]>,
}

impl Corners<'_> {
    fn vertex(&self, face: usize, vert: usize) -> &Vertex {
        &self.vertices[self.triangles[face][vert] as usize]
    }
}

impl mikktspace::Geometry for Corners<'_> {
    fn num_faces(&self) -> usize {
        self.triangles.len()
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.vertex(face, vert).position
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.vertex(face, vert).normal
    }

    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        self.vertex(face, vert).uv
    }

    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        if let Some(slot) = self.tangents.get_mut(3 * face + vert) {
            *slot = tangent;
        }
    }
}

fn usable(v: &Vertex) -> bool {
    v.position.iter().chain(&v.normal).chain(&v.uv).all(|x| x.is_finite())
}

/// Two corners at the same position. MikkTSpace 0.3 sets such triangles
/// aside, and when *every* triangle is one it computes `0 - 1` on a `usize`
/// triangle count: a panic in a debug build and out-of-bounds pointer
/// arithmetic in a release build. So they never reach it.
fn degenerate(vertices: &[Vertex], t: &[u32]) -> bool {
    let p = |k: usize| Vec3::from(vertices[t[k] as usize].position);
    p(0) == p(1) || p(0) == p(2) || p(1) == p(2)
}

impl Mesh {
    /// Replaces every tangent with the MikkTSpace tangent for the mesh's
    /// positions, normals and UVs.
    ///
    /// MikkTSpace works per triangle corner, and the corners that share a
    /// vertex may disagree (where a UV island is mirrored without a seam);
    /// such a vertex is split into one copy per distinct tangent, as a baker
    /// does, so `vertices` may grow while the triangles stay the same.
    /// Corners MikkTSpace cannot handle (zero UV area, two corners at one
    /// position, a non-finite attribute) get a unit tangent perpendicular to
    /// the normal instead, so every tangent is unit, finite and, where the
    /// normal is a unit vector, perpendicular to it.
    pub fn compute_tangents(&mut self) {
        let n = self.vertices.len();
        let ok = |i: &u32| self.vertices.get(*i as usize).is_some_and(usable);
        let (mut chunks, mut triangles) = (Vec::new(), Vec::new());
        for (k, t) in self.indices.chunks_exact(3).enumerate() {
            if t.iter().all(ok) && !degenerate(&self.vertices, t) {
                chunks.push(k);
                triangles.push([t[0], t[1], t[2]]);
            }
        }
        let tangents = vec![[f32::NAN; 4]; 3 * triangles.len()];
        let mut corners = Corners { vertices: &self.vertices, triangles, tangents };
        // `false` means there was no usable face: the fallbacks below cover it.
        let _ = mikktspace::generate_tangents(&mut corners);
        let Corners { triangles, tangents, .. } = corners;

        let mut vertices = self.vertices.clone();
        for v in &mut vertices {
            v.tangent = fallback_tangent(Vec3::from(v.normal)).to_array();
        }
        // For each original vertex, its copies so far and their tangents.
        let mut copies: Vec<Vec<(u32, Vec4)>> = vec![Vec::new(); n];
        for (f, (&k, tri)) in chunks.iter().zip(&triangles).enumerate() {
            for (c, &v) in tri.iter().enumerate() {
                let v = v as usize;
                let t = orthonormal_tangent(Vec4::from(tangents[3 * f + c]), Vec3::from(self.vertices[v].normal));
                let seen =
                    copies[v].iter().find(|(_, u)| u.w == t.w && (u.truncate() - t.truncate()).length() < SAME_TANGENT);
                let index = match seen {
                    Some(&(i, _)) => i,
                    None => {
                        let i = if copies[v].is_empty() {
                            vertices[v].tangent = t.to_array();
                            v as u32
                        } else {
                            vertices.push(Vertex { tangent: t.to_array(), ..self.vertices[v] });
                            (vertices.len() - 1) as u32
                        };
                        copies[v].push((i, t));
                        i
                    }
                };
                self.indices[3 * k + c] = index;
            }
        }
        self.vertices = vertices;
    }

    /// Gives every vertex an arbitrary unit tangent perpendicular to its
    /// normal with `w = 1`: what a mesh without UVs can have, since there is
    /// no texture direction to follow.
    pub(crate) fn set_fallback_tangents(&mut self) {
        for v in &mut self.vertices {
            v.tangent = fallback_tangent(Vec3::from(v.normal)).to_array();
        }
    }
}
