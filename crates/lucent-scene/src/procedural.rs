//! Procedural meshes with analytic normals and tangents.
//!
//! Every generator maps its texture so that a picture reads un-mirrored when
//! seen from outside: u grows to the right and v grows downwards, the way an
//! image is stored (v = 0 is its top row). With the crate's convention that the
//! bitangent `w * cross(n, t)` points along +v, such an un-mirrored mapping has
//! `w = -1` everywhere, see [`W`].
//!
//! Arguments that cannot make a valid mesh are clamped rather than rejected,
//! because a generator with a silly argument is usually a slider in a demo
//! and a slightly different mesh is more useful there than a panic.

use crate::{Mesh, Vertex};
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// Handedness of every procedural tangent frame: with u to the right and v
/// downwards seen from outside, `cross(n, t)` points up, against +v.
const W: f32 = -1.0;

/// Upper bound on segment, ring, side and subdivision counts, whatever a
/// caller passes: it keeps every index inside `u32` and the largest mesh
/// (a 2048 x 2048 torus) near 300 MB instead of exhausting memory.
pub const MAX_DIVISIONS: u32 = 2048;

/// A length usable as a size: its magnitude, and 1 for NaN or infinity, so
/// that a mesh built from it is finite and keeps its outward winding.
fn size(v: f32) -> f32 {
    if v.is_finite() { v.abs() } else { 1.0 }
}

fn divisions(v: u32, min: u32) -> u32 {
    v.clamp(min, MAX_DIVISIONS)
}

fn vertex(position: Vec3, normal: Vec3, uv: Vec2, tangent: Vec3) -> Vertex {
    Vertex {
        position: position.to_array(),
        normal: normal.to_array(),
        uv: uv.to_array(),
        tangent: tangent.extend(W).to_array(),
    }
}

/// Appends the two triangles of every cell of a grid of `(cols + 1) x (rows + 1)`
/// vertices stored row after row from `first`, where moving along a row
/// follows the tangent (+u) and moving to the next row follows +v.
///
/// Because `(+v) x (+u)` is the outward normal when `w = -1`, the triangles
/// `(a, b, c)` and `(a, c, d)` below are counter-clockwise seen from outside.
fn grid_indices(indices: &mut Vec<u32>, first: u32, cols: u32, rows: u32) {
    let stride = cols + 1;
    for r in 0..rows {
        for c in 0..cols {
            let a = first + r * stride + c;
            let b = a + stride;
            let (cc, d) = (b + 1, a + 1);
            indices.extend_from_slice(&[a, b, cc, a, cc, d]);
        }
    }
}

/// The unit tangent of a surface of revolution around +y at azimuth `phi`:
/// it does not depend on the height, which is what keeps it defined at the
/// sphere's poles.
fn around(phi: f32) -> Vec3 {
    let (s, c) = phi.sin_cos();
    Vec3::new(c, 0.0, -s)
}

/// The outward horizontal direction at azimuth `phi`; `phi = 0` faces +z.
fn radial(phi: f32) -> Vec3 {
    let (s, c) = phi.sin_cos();
    Vec3::new(s, 0.0, c)
}

impl Mesh {
    /// A UV sphere around the origin with `segments` columns around +y and
    /// `rings` rows from the north pole (+y, v = 0) to the south pole (v = 1).
    ///
    /// `segments` is clamped to at least 3 and `rings` to at least 2 (the
    /// fewest that enclose a volume), both to at most [`MAX_DIVISIONS`]; a
    /// negative radius uses its magnitude and a non-finite one becomes 1.
    ///
    /// Each pole is one vertex per column, placed at the middle of its
    /// column's u range: the pole triangle then maps to a symmetric wedge of
    /// the texture, and the pole's tangent is the analytic limit instead of
    /// the zero vector that `d position / du` is there.
    pub fn sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
        let r = size(radius);
        let segments = divisions(segments, 3);
        let rings = divisions(rings, 2);
        let mut vertices = Vec::with_capacity((2 * segments + (rings - 1) * (segments + 1)) as usize);
        let pole = |y: f32, v: f32, vertices: &mut Vec<Vertex>| {
            for j in 0..segments {
                let u = (j as f32 + 0.5) / segments as f32;
                let n = Vec3::new(0.0, y, 0.0);
                vertices.push(vertex(r * n, n, Vec2::new(u, v), around(TAU * u)));
            }
        };
        pole(1.0, 0.0, &mut vertices);
        for i in 1..rings {
            let v = i as f32 / rings as f32;
            let (sin_t, cos_t) = (PI * v).sin_cos();
            for j in 0..=segments {
                let u = j as f32 / segments as f32;
                let phi = TAU * u;
                let n = sin_t * radial(phi) + Vec3::new(0.0, cos_t, 0.0);
                vertices.push(vertex(r * n, n, Vec2::new(u, v), around(phi)));
            }
        }
        pole(-1.0, 1.0, &mut vertices);

        let mut indices = Vec::with_capacity(6 * (segments * (rings - 1)) as usize);
        let stride = segments + 1;
        let first_ring = segments;
        let south = first_ring + (rings - 1) * stride;
        for j in 0..segments {
            let (b, c) = (first_ring + j, first_ring + j + 1);
            indices.extend_from_slice(&[j, b, c]);
        }
        grid_indices(&mut indices, first_ring, segments, rings - 2);
        let last_ring = south - stride;
        for j in 0..segments {
            let (a, d) = (last_ring + j, last_ring + j + 1);
            indices.extend_from_slice(&[a, south + j, d]);
        }
        Mesh { name: "sphere".into(), vertices, indices }
    }

    /// A torus around +y: a tube of radius `minor` whose centre runs on a
    /// circle of radius `major` in the xz-plane. u runs around +y like the
    /// sphere's; v runs around the tube from the outer equator downwards.
    ///
    /// `segments` (around +y) and `sides` (around the tube) are clamped to
    /// 3..=[`MAX_DIVISIONS`]; negative radii use their magnitude, non-finite
    /// ones become 1, and `minor` is clamped to `major` so that the tube never
    /// crosses the axis, where the surface would turn inside out.
    pub fn torus(major: f32, minor: f32, segments: u32, sides: u32) -> Mesh {
        let major = size(major);
        let minor = size(minor).min(major);
        let segments = divisions(segments, 3);
        let sides = divisions(sides, 3);
        let mut vertices = Vec::with_capacity(((segments + 1) * (sides + 1)) as usize);
        for k in 0..=sides {
            let v = k as f32 / sides as f32;
            let (sin_p, cos_p) = (TAU * v).sin_cos();
            for j in 0..=segments {
                let u = j as f32 / segments as f32;
                let phi = TAU * u;
                let n = cos_p * radial(phi) - Vec3::new(0.0, sin_p, 0.0);
                let p = major * radial(phi) + minor * n;
                vertices.push(vertex(p, n, Vec2::new(u, v), around(phi)));
            }
        }
        let mut indices = Vec::with_capacity((6 * segments * sides) as usize);
        grid_indices(&mut indices, 0, segments, sides);
        Mesh { name: "torus".into(), vertices, indices }
    }

    /// A flat rectangle centred on the origin in the xz-plane, facing +y,
    /// split into `subdivisions x subdivisions` cells. u follows +x and v
    /// follows +z, so that a picture reads un-mirrored from above with -z up.
    ///
    /// `subdivisions` is clamped to 1..=[`MAX_DIVISIONS`]; negative sizes use
    /// their magnitude and non-finite ones become 1.
    pub fn plane(size_x: f32, size_z: f32, subdivisions: u32) -> Mesh {
        let (sx, sz) = (size(size_x), size(size_z));
        let n = divisions(subdivisions, 1);
        let mut vertices = Vec::with_capacity(((n + 1) * (n + 1)) as usize);
        for k in 0..=n {
            let v = k as f32 / n as f32;
            for i in 0..=n {
                let u = i as f32 / n as f32;
                let p = Vec3::new(sx * (u - 0.5), 0.0, sz * (v - 0.5));
                vertices.push(vertex(p, Vec3::Y, Vec2::new(u, v), Vec3::X));
            }
        }
        let mut indices = Vec::with_capacity((6 * n * n) as usize);
        grid_indices(&mut indices, 0, n, n);
        Mesh { name: "plane".into(), vertices, indices }
    }

    /// An axis-aligned cube of edge `size` centred on the origin, with four
    /// vertices per face so that every face has its own flat normal and the
    /// whole texture (seen un-mirrored from outside, sides upright).
    ///
    /// A negative size uses its magnitude and a non-finite one becomes 1.
    pub fn cube(size: f32) -> Mesh {
        let h = 0.5 * self::size(size);
        // (outward normal, tangent = +u seen from outside); +v is t x n.
        let faces = [
            (Vec3::Z, Vec3::X),
            (Vec3::NEG_Z, Vec3::NEG_X),
            (Vec3::X, Vec3::NEG_Z),
            (Vec3::NEG_X, Vec3::Z),
            (Vec3::Y, Vec3::X),
            (Vec3::NEG_Y, Vec3::X),
        ];
        let mut vertices = Vec::with_capacity(24);
        let mut indices = Vec::with_capacity(36);
        for (n, t) in faces {
            let b = t.cross(n);
            grid_indices(&mut indices, vertices.len() as u32, 1, 1);
            for v in [0.0, 1.0] {
                for u in [0.0, 1.0] {
                    let p = h * (n + (2.0 * u - 1.0) * t + (2.0 * v - 1.0) * b);
                    vertices.push(vertex(p, n, Vec2::new(u, v), t));
                }
            }
        }
        Mesh { name: "cube".into(), vertices, indices }
    }
}
