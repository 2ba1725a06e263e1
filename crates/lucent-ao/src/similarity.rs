//! Moving a built tree instead of building it again: under a similarity
//! (rotation, translation, uniform scale) every disc of a tree maps to the
//! disc the moved elements would have made, so a tree built once in an
//! object's own space serves every pose of the object in O(nodes).

use crate::tree::{DiscNode, DiscTree};
use glam::{Mat3, Mat4, Vec3, Vec4};

/// How far `RᵀR` of the rotation part may stray from the identity: a pose
/// made from quaternions and products of them in `f32` is a few 1e-7 off;
/// a non-uniform scale of 1.00001 or a shear is not a similarity.
const ORTHONORMAL: f32 = 1e-5;

/// Below this scale the rotation part cannot be recovered (and the areas
/// would underflow): such a pose is built from its world-space elements.
const MIN_SCALE: f32 = 1e-10;

/// A transform that maps discs to discs: a proper rotation, a positive
/// uniform scale and a translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    matrix: Mat4,
    rotation: Mat3,
    scale: f32,
}

impl Similarity {
    /// `m` as a similarity, or `None` for a transform whose discs would not
    /// stay discs (non-uniform scale, shear, projection), a mirror (which
    /// turns the fallback face normals of `elements_from_triangles` around,
    /// so that a placed tree would not match a built one), a singular or
    /// vanishing scale, or a value that is not finite.
    pub fn of(m: Mat4) -> Option<Self> {
        if !m.is_finite() || m.row(3) != Vec4::W {
            return None;
        }
        let linear = Mat3::from_mat4(m);
        // The cube root keeps the sign: a mirror's scale is negative.
        let scale = linear.determinant().cbrt();
        if !(scale.is_finite() && scale > MIN_SCALE) {
            return None;
        }
        let rotation = linear * scale.recip();
        let off = (rotation.transpose() * rotation - Mat3::IDENTITY).to_cols_array();
        off.iter().all(|e| e.abs() <= ORTHONORMAL).then_some(Self { matrix: m, rotation, scale })
    }

    /// The uniform scale.
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// `node` moved: the centre by the whole transform (as the elements'
    /// positions are), the normal rotated (its length, the agreement of
    /// the leaves below, kept), the area by s² and the radius by s.
    fn place(&self, node: &DiscNode) -> DiscNode {
        DiscNode {
            position: self.matrix.transform_point3(Vec3::from(node.position)).to_array(),
            area: node.area * self.scale * self.scale,
            normal: (self.rotation * Vec3::from(node.normal)).clamp_length_max(1.0).to_array(),
            radius: node.radius * self.scale,
            ..*node
        }
    }
}

impl DiscTree {
    /// This tree moved by `s`: the same layout and order, every disc
    /// placed. `None` where a placed value is not finite (a scale so large
    /// that areas overflow), for the caller to build from world-space
    /// elements, which reports or absorbs such values as a build does.
    pub fn placed(&self, s: &Similarity) -> Option<DiscTree> {
        let finite = |n: &DiscNode| Vec3::from(n.position).is_finite() && n.area.is_finite() && n.radius.is_finite();
        let nodes: Vec<DiscNode> = self.nodes.iter().map(|n| s.place(n)).collect();
        let elements: Vec<DiscNode> = self.elements.iter().map(|n| s.place(n)).collect();
        (nodes.iter().all(finite) && elements.iter().all(finite)).then(|| DiscTree {
            nodes,
            elements,
            order: self.order.clone(),
        })
    }
}
