//! Indexed triangle meshes with the attributes the lecture's shaders need.

use crate::SceneError;
use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// One interleaved vertex, laid out for a vertex buffer.
///
/// `tangent.w` is the handedness sign: the bitangent is
/// `tangent.w * cross(normal, tangent.xyz)`, the glTF convention.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Object-space position.
    pub position: [f32; 3],
    /// Object-space unit normal.
    pub normal: [f32; 3],
    /// Texture coordinates; (0, 0) where the source has none.
    pub uv: [f32; 2],
    /// Object-space unit tangent and handedness sign.
    pub tangent: [f32; 4],
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: Vec3,
    /// Largest corner.
    pub max: Vec3,
}

impl Aabb {
    /// The box around `points`, or `None` when there are none.
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Option<Aabb> {
        let mut it = points.into_iter();
        let first = it.next()?;
        Some(it.fold(Aabb { min: first, max: first }, |b, p| Aabb { min: b.min.min(p), max: b.max.max(p) }))
    }

    /// Centre of the box.
    pub fn center(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// Half the diagonal: the radius of a sphere around the box.
    pub fn radius(&self) -> f32 {
        0.5 * (self.max - self.min).length()
    }
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Human-readable origin ("sphere", "assets/bunny.obj#0"), used in errors.
    pub name: String,
    /// The vertices.
    pub vertices: Vec<Vertex>,
    /// Three indices per triangle, counter-clockwise seen from the outside.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The same mesh with its texture repeated `tiling` times across it,
    /// one copy centred on the texture coordinate `about` (which becomes
    /// (0.5, 0.5)): what a sampler's wrap mode then repeats, clamps or
    /// mirrors around that copy.
    pub fn tiled(mut self, tiling: f32, about: glam::Vec2) -> Mesh {
        for v in &mut self.vertices {
            v.uv = ((glam::Vec2::from(v.uv) - about) * tiling + 0.5).to_array();
        }
        self
    }

    /// The mesh moved by `m` (a glTF node's world matrix): positions by
    /// `m`, normals by its normal matrix, tangents by its linear part, kept
    /// unit and orthogonal. A mirroring `m` (negative determinant) turns
    /// the triangles' winding back to counter-clockwise from outside and
    /// flips the tangent frame's handedness, as glTF asks. A normal or
    /// tangent that `m` collapses (a scale of zero) keeps its old
    /// direction rather than becoming NaN.
    pub fn transformed(&self, m: glam::Mat4) -> Mesh {
        let normals = lucent_math::normal_matrix(m);
        let linear = glam::Mat3::from_mat4(m);
        let mirrored = linear.determinant() < 0.0;
        let vertices = self
            .vertices
            .iter()
            .map(|v| {
                let n0 = Vec3::from(v.normal);
                let n = (normals * n0).try_normalize().unwrap_or(n0);
                let t0 = Vec3::from_slice(&v.tangent[..3]);
                let t = linear * t0;
                let t = (t - n * n.dot(t)).try_normalize().unwrap_or(t0);
                let w = if mirrored { -v.tangent[3] } else { v.tangent[3] };
                Vertex {
                    position: m.transform_point3(Vec3::from(v.position)).to_array(),
                    normal: n.to_array(),
                    uv: v.uv,
                    tangent: [t.x, t.y, t.z, w],
                }
            })
            .collect();
        let indices = if mirrored {
            self.indices.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect()
        } else {
            self.indices.clone()
        };
        Mesh { name: self.name.clone(), vertices, indices }
    }

    /// Object-space bounds, or `None` for an empty mesh.
    pub fn bounds(&self) -> Option<Aabb> {
        Aabb::from_points(self.vertices.iter().map(|v| Vec3::from(v.position)))
    }

    /// Whether every vertex lies on one plane (to a millionth of the mesh's
    /// extent). A flat mesh cannot shadow itself: its front faces all face
    /// one way, and a light behind the plane reaches none of them anyway.
    pub fn is_flat(&self) -> bool {
        let Some(bounds) = self.bounds() else { return true };
        let p = |i: u32| self.vertices.get(i as usize).map(|v| Vec3::from(v.position));
        let normal = self.indices.chunks_exact(3).find_map(|t| {
            let (a, b, c) = (p(t[0])?, p(t[1])?, p(t[2])?);
            (b - a).cross(c - a).try_normalize().map(|n| (n, a))
        });
        let Some((n, origin)) = normal else { return true };
        let tolerance = 1e-6 * (bounds.max - bounds.min).length().max(f32::MIN_POSITIVE);
        self.vertices.iter().all(|v| (Vec3::from(v.position) - origin).dot(n).abs() <= tolerance)
    }

    /// Checks what the renderer relies on: whole triangles, indices in
    /// range, finite attributes, unit normals. The loaders run
    /// [`Mesh::repair`] first, so what this refuses in a loaded mesh is what
    /// cannot be repaired (an index out of range, a NaN position or UV).
    pub fn validate(&self) -> Result<(), SceneError> {
        crate::load::validate_mesh(self)
    }
}
