//! Disc elements: every vertex of a mesh stands for a small oriented disc
//! holding a third of the area of the triangles around it.

use crate::{AoError, MAX_ELEMENTS};
use glam::{Mat3, Mat4, Vec3};

/// One disc: where it is, which way it faces and how much surface it stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    /// World-space centre.
    pub position: Vec3,
    /// World-space unit normal (the side that occludes).
    pub normal: Vec3,
    /// World-space area, >= 0.
    pub area: f32,
}

/// A unit vector along `v`, or `None` where `v` has no direction (zero,
/// denormal or not finite): the one place lucent-ao normalises.
pub fn safe_normalize(v: Vec3) -> Option<Vec3> {
    let len = v.length();
    (len.is_finite() && len > 1e-20).then(|| v / len)
}

/// The elements of one mesh placed by `transform`: one per vertex, in vertex
/// order, each with a third of the area of its triangles (measured after the
/// transform, so a scaled object has scaled discs).
///
/// The normal is the vertex normal carried by the inverse transpose; where
/// that has no direction (a zero normal, a singular transform), the area
/// weighted normal of the vertex's triangles is used, and a vertex with
/// neither gets area 0, which occludes nothing. Vertices no triangle uses
/// get area 0 as well.
pub fn elements_from_triangles(
    positions: &[[f32; 3]],
    normals: &[[f32; 3]],
    indices: &[u32],
    transform: Mat4,
) -> Result<Vec<Element>, AoError> {
    if positions.len() != normals.len() {
        return Err(AoError::Normals { positions: positions.len(), normals: normals.len() });
    }
    if !indices.len().is_multiple_of(3) {
        return Err(AoError::Triangles(indices.len()));
    }
    if positions.len() > MAX_ELEMENTS {
        return Err(AoError::TooMany { count: positions.len(), max: MAX_ELEMENTS });
    }
    let world: Vec<Vec3> = positions.iter().map(|&p| transform.transform_point3(Vec3::from_array(p))).collect();
    if let Some((vertex, p)) = world.iter().enumerate().find(|(_, p)| !p.is_finite()) {
        return Err(AoError::Position { vertex, position: p.to_array() });
    }
    let mut area = vec![0.0f32; world.len()];
    let mut face_normal = vec![Vec3::ZERO; world.len()];
    for (triangle, t) in indices.chunks_exact(3).enumerate() {
        for &index in t {
            if index as usize >= world.len() {
                return Err(AoError::Index { triangle, index, vertices: world.len() });
            }
        }
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| world[i as usize]);
        // Twice the area, along the face normal.
        let cross = (b - a).cross(c - a);
        for &i in t {
            area[i as usize] += cross.length() / 6.0;
            face_normal[i as usize] += cross;
        }
    }
    let inverse_transpose = Mat3::from_mat4(transform).inverse().transpose();
    Ok(world
        .iter()
        .zip(normals)
        .zip(area.iter().zip(&face_normal))
        .map(|((&position, &n), (&area, &face))| {
            let normal = safe_normalize(inverse_transpose * Vec3::from_array(n)).or_else(|| safe_normalize(face));
            match normal {
                Some(normal) if area.is_finite() => Element { position, normal, area },
                _ => Element { position, normal: Vec3::Y, area: 0.0 },
            }
        })
        .collect())
}
