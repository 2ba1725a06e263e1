//! The scene flattened into eye-space triangles for tracing.
//!
//! The tracer works in the eye frame, the frame the lighting models shade
//! in (eye at the origin looking down -z): hit points and normals then go to
//! `lucent_light` without conversion, lights come straight from
//! `Scene::eye_lights`, and only environment lookups turn back to world
//! space. Vertices are carried to eye space with the same `model_view` and
//! normal matrix the GPU computes (`lucent_math::ObjectToEye`).

use crate::ReferenceError;
use crate::bvh::{Bvh, Hit, Triangle};
use glam::{DVec2, DVec3, DVec4, Vec2, Vec3, Vec4};
use lucent_light::lanes::{LANES, Lanes};
use lucent_light::{Material, Model};
use lucent_math::ObjectToEye;
use lucent_scene::{Scene, Surface};

/// Per-triangle data for shading, stored in BVH order.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleData {
    /// Eye-space vertices (the BVH's triangle), padded to four (w is 0) so
    /// that resolving hits four at a time loads each whole ([`Geometry::surfaces`]).
    pub vertices: [Vec4; 3],
    /// Eye-space vertex normals, not normalised (the GPU interpolates them
    /// so), padded likewise.
    pub normals: [Vec4; 3],
    /// Index into the scene's objects.
    pub object: u32,
    /// Whether the object's surface is [`Surface::Lit`] (shaded by its
    /// model, its shadow rays traced), kept here for the hits resolved
    /// four at a time.
    pub lit: bool,
    /// Whether the object's model reads the tangent or the texture
    /// coordinates ([`TriangleFrame`]).
    pub reads_frame: bool,
    /// Largest coordinate magnitude of the vertices: the scale of the
    /// rounding error of a hit on this triangle.
    pub scale: f32,
    /// The unit geometric normal on the side of the winding, in f64 from
    /// the f32 vertices (zero for a degenerate triangle): worked out once
    /// here instead of at every hit.
    pub normal: DVec3,
}

/// Per-triangle tangents and texture coordinates, in BVH order beside
/// [`TriangleData`]: most models read neither (`Model::reads_surface`), so
/// a hit on them leaves these 72 bytes a triangle out of the cache.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleFrame {
    /// Eye-space vertex tangents (xyz moved by the model-view matrix, as the
    /// GPU's vertex shader does) with their handedness in w.
    pub tangents: [Vec4; 3],
    /// Vertex texture coordinates.
    pub uvs: [Vec2; 3],
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct ObjectData {
    pub model: Model,
    pub material: Material,
    pub surface: Surface,
}

pub(crate) struct Geometry {
    pub bvh: Bvh,
    pub triangles: Vec<TriangleData>,
    pub frames: Vec<TriangleFrame>,
    pub objects: Vec<ObjectData>,
    /// Whether a hit's tangent and texture coordinates are interpolated only
    /// for the models that read them (`Prepared::with_lazy_hits`); off,
    /// for every hit resolved as a row.
    pub lazy_hits: bool,
    /// Whether lit points are shaded four at a time (`Model::shade_columns`);
    /// off, one at a time, as the bench measures the batches against.
    pub batch_shading: bool,
    /// Whether camera and shadow rays are made four at a time in lanes
    /// (`Prepared::with_lane_setup`); off, one at a time.
    pub lane_setup: bool,
}

/// How far a new ray's origin moves off the surface, relative to
/// [`TriangleData::scale`]: about 80 f32 ulps, far above the rounding of a
/// hit point and of the watertight test's translated vertices, and far below
/// any feature of a scene.
const OFFSET: f64 = 1e-5;

/// A ray's hit, resolved for shading.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SurfacePoint {
    /// Eye-space position.
    pub p: DVec3,
    /// Unit geometric normal, turned to face the incoming ray.
    pub ng: DVec3,
    /// Interpolated vertex normal, not normalised, turned with `ng`.
    pub ns: DVec3,
    /// Interpolated vertex tangent, not normalised (w: handedness); zero
    /// where the model reads none.
    pub tangent: DVec4,
    /// Interpolated texture coordinates; zero where the model reads none.
    pub uv: DVec2,
    /// Whether the ray hit the side the vertex normals point to (the outside).
    pub front: bool,
    pub object: usize,
    /// Distance to move a new ray's origin along `ng`.
    pub offset: f64,
}

impl SurfacePoint {
    /// Where a ray leaving on the side of `ng` (or against it) starts.
    pub(crate) fn origin(&self, towards_ng: bool) -> DVec3 {
        if towards_ng { self.p + self.offset * self.ng } else { self.p - self.offset * self.ng }
    }
}

impl Geometry {
    pub(crate) fn new(scene: &Scene) -> Result<Self, ReferenceError> {
        let mut positions: Vec<Triangle> = Vec::new();
        let mut data: Vec<TriangleData> = Vec::new();
        let mut frames: Vec<TriangleFrame> = Vec::new();
        let mut objects = Vec::with_capacity(scene.objects.len());
        for (index, object) in scene.objects.iter().enumerate() {
            let mesh = scene.mesh(object.mesh).map_err(|source| ReferenceError::Mesh { object: index, source })?;
            object.material.validate().map_err(|source| ReferenceError::Material { object: index, source })?;
            let invalid =
                |reason: String| ReferenceError::InvalidMesh { object: index, mesh: mesh.name.clone(), reason };
            if !mesh.indices.len().is_multiple_of(3) {
                return Err(invalid(format!(
                    "it has {} indices, not a multiple of 3; a triangle list needs three per triangle",
                    mesh.indices.len()
                )));
            }
            if let Some((k, &i)) = mesh.indices.iter().enumerate().find(|(_, i)| **i as usize >= mesh.vertices.len()) {
                return Err(invalid(format!(
                    "its index {k} is {i} but it has only {} vertices; fix the index buffer",
                    mesh.vertices.len()
                )));
            }
            if let Some(k) = mesh
                .vertices
                .iter()
                .position(|v| !(v.position.iter().all(|x| x.is_finite()) && v.normal.iter().all(|x| x.is_finite())))
            {
                return Err(invalid(format!(
                    "its vertex {k} has a non-finite position or normal; remove NaN and infinite values"
                )));
            }
            if !object.transform.is_finite() {
                return Err(ReferenceError::Transform { object: index });
            }
            if let Surface::Dielectric { ior } = object.surface
                && !(ior.is_finite() && ior > 0.0)
            {
                return Err(ReferenceError::Ior { object: index, ior: f64::from(ior) });
            }
            let chain = ObjectToEye::new(object.transform, &scene.camera.frame);
            let model_view = chain.model_view.as_dmat4();
            if !model_view.is_finite() {
                return Err(ReferenceError::Transform { object: index });
            }
            let eye: Vec<Vec3> = mesh
                .vertices
                .iter()
                .map(|v| model_view.transform_point3(Vec3::from(v.position).as_dvec3()).as_vec3())
                .collect();
            if eye.iter().any(|p| !p.is_finite()) {
                return Err(ReferenceError::Transform { object: index });
            }
            // f32, as the GPU's vertex shader computes `object.normal * in.normal`.
            let normals: Vec<Vec3> = mesh.vertices.iter().map(|v| chain.normal * Vec3::from(v.normal)).collect();
            let tangents: Vec<Vec4> = mesh
                .vertices
                .iter()
                .map(|v| chain.model_view.transform_vector3(Vec4::from(v.tangent).truncate()).extend(v.tangent[3]))
                .collect();
            // A mirroring transform reverses the winding; swapping two vertices
            // keeps the geometric normal on the side the vertex normals point to.
            let mirrored = chain.model_view.determinant() < 0.0;
            let reads_frame = ["tangent", "uv", "uv_grad"].iter().any(|f| object.model.reads_surface(f));
            for t in mesh.indices.chunks_exact(3) {
                let [a, b, c] = if mirrored { [t[0], t[2], t[1]] } else { [t[0], t[1], t[2]] }.map(|i| i as usize);
                let tri = [eye[a], eye[b], eye[c]];
                let scale = tri.iter().map(|p| p.abs().max_element()).fold(0.0, f32::max);
                let [pa, pb, pc] = tri.map(|v| v.as_dvec3());
                let normal = lucent_light::safe_normalize((pb - pa).cross(pc - pa));
                positions.push(tri);
                data.push(TriangleData {
                    vertices: tri.map(|v| v.extend(0.0)),
                    normals: [normals[a], normals[b], normals[c]].map(|n| n.extend(0.0)),
                    object: index as u32,
                    lit: matches!(object.surface, Surface::Lit),
                    reads_frame,
                    scale,
                    normal,
                });
                frames.push(TriangleFrame {
                    tangents: [tangents[a], tangents[b], tangents[c]],
                    uvs: [a, b, c].map(|i| Vec2::from(mesh.vertices[i].uv)),
                });
            }
            objects.push(ObjectData { model: object.model, material: object.material, surface: object.surface });
        }
        if positions.len() > u32::MAX as usize {
            return Err(ReferenceError::TooManyTriangles { count: positions.len() });
        }
        let bvh = Bvh::build(&positions);
        let triangles = (0..positions.len() as u32).map(|i| data[bvh.original_index(i)]).collect();
        let frames = (0..positions.len() as u32).map(|i| frames[bvh.original_index(i)]).collect();
        Ok(Self { bvh, triangles, frames, objects, batch_shading: true, lane_setup: true, lazy_hits: true })
    }

    /// Resolves a hit of a ray travelling along `dir`. Inlined: it is
    /// called once a hit and its result is large, so a call would copy it.
    #[inline(always)]
    pub(crate) fn surface(&self, hit: &Hit, dir: DVec3) -> SurfacePoint {
        let data = &self.triangles[hit.prim as usize];
        let [a, b, c] = data.vertices.map(|v| v.truncate().as_dvec3());
        let [w0, w1, w2] = hit.bary;
        // From the barycentrics rather than origin + t dir: the point then
        // lies on the triangle's plane to f64 precision.
        let p = w0 * a + w1 * b + w2 * c;
        let mut ng = data.normal;
        let [n0, n1, n2] = data.normals.map(|n| n.truncate().as_dvec3());
        let mut ns = w0 * n0 + w1 * n1 + w2 * n2;
        let front = ng.dot(dir) <= 0.0;
        if !front {
            ng = -ng;
            ns = -ns;
        }
        let offset = OFFSET * f64::from(data.scale);
        let (tangent, uv) = if data.reads_frame || !self.lazy_hits {
            let frame = &self.frames[hit.prim as usize];
            let [t0, t1, t2] = frame.tangents.map(|t| t.as_dvec4());
            let [u0, u1, u2] = frame.uvs.map(|u| u.as_dvec2());
            (w0 * t0 + w1 * t1 + w2 * t2, w0 * u0 + w1 * u1 + w2 * u2)
        } else {
            (DVec4::ZERO, DVec2::ZERO)
        };
        SurfacePoint { p, ng, ns, tangent, uv, front, object: data.object as usize, offset }
    }

    /// What [`Geometry::surface`] gives of up to four hits of rays
    /// travelling along `dirs`: the point, the normals and the offset, as
    /// columns of `L`'s lanes. Each hit is resolved as a row (x, y, z and
    /// a zero, in `L`'s four lanes: one multiply of a weight by a whole
    /// vertex) with `surface`'s operations in its order, no fused
    /// multiply-add, so the same bits; the rows are then turned into
    /// columns in registers. A lane without a hit (or past `hits`) is zero
    /// throughout.
    #[inline(always)]
    pub(crate) fn surfaces<L: Lanes>(
        &self,
        t: L::Token,
        hits: &[Option<Hit>],
        dirs: &[DVec3; LANES],
    ) -> SurfaceLanes<L> {
        // (Loops, not closures: a closure may be compiled without the
        // caller's CPU features.)
        let (mut p, mut ng, mut ns) = ([[0.0; LANES]; LANES], [[0.0; LANES]; LANES], [[0.0; LANES]; LANES]);
        let (mut offset, mut object, mut lit) = ([0.0; LANES], [0; LANES], 0);
        for i in 0..LANES {
            let Some(Some(h)) = hits.get(i) else {
                (p[i], ng[i], ns[i]) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
                continue;
            };
            let data = &self.triangles[h.prim as usize];
            (object[i], lit) = (data.object, lit | u32::from(data.lit) << i);
            // f32 to f64 is exact: a whole row converted is each component.
            let [a, b, c] = data.vertices;
            let (a, b, c) = (row::<L>(t, a), row::<L>(t, b), row::<L>(t, c));
            let [n0, n1, n2] = data.normals;
            let (n0, n1, n2) = (row::<L>(t, n0), row::<L>(t, n1), row::<L>(t, n2));
            let (w0, w1, w2) = (L::splat(t, h.bary[0]), L::splat(t, h.bary[1]), L::splat(t, h.bary[2]));
            let mut normal = L::from_array(t, data.normal.extend(0.0).to_array());
            let mut shading = w0 * n0 + w1 * n1 + w2 * n2;
            let front = data.normal.dot(dirs[i]) <= 0.0;
            if !front {
                (normal, shading) = (normal.neg(), shading.neg());
            }
            (p[i], ng[i], ns[i]) = ((w0 * a + w1 * b + w2 * c).to_array(), normal.to_array(), shading.to_array());
            offset[i] = OFFSET * f64::from(data.scale);
        }
        SurfaceLanes {
            p: L::columns(t, &p),
            ng: L::columns(t, &ng),
            ns: L::columns(t, &ns),
            offset: L::from_array(t, offset),
            object,
            lit,
        }
    }
}

/// A padded f32 vector as a row of `L`'s lanes.
#[inline(always)]
fn row<L: Lanes>(t: L::Token, v: Vec4) -> L {
    L::from_array(t, v.as_dvec4().to_array())
}

/// [`Geometry::surfaces`] of four hits: a lane a hit, a column an axis.
pub(crate) struct SurfaceLanes<L> {
    pub p: [L; 3],
    pub ng: [L; 3],
    pub ns: [L; 3],
    pub offset: L,
    /// Each hit's object (0 without a hit).
    pub object: [u32; LANES],
    /// The lanes whose hit is on a lit surface.
    pub lit: u32,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Rng;

    /// `surfaces` in lucent-light's arrays and in AVX registers (where the
    /// CPU has them) gives `surface`'s point, normals and offset, bit for
    /// bit, on random hits of the benchmark scene and on the awkward ones:
    /// lanes without a hit, a zero direction (the dot product 0, which
    /// faces) and a NaN one (turned, as `<=` is false), fours of 1 to 4.
    #[test]
    fn hits_resolved_four_at_a_time_are_each_resolved_alone() {
        let geometry = Geometry::new(&crate::benchmark::scene(600)).expect("the benchmark scene");
        let count = geometry.triangles.len();
        let mut rng = Rng::new(4);
        let mut checked = 0;
        for round in 0..200 {
            let len = 1 + round % LANES;
            let mut hits = [None; LANES];
            let mut dirs = [DVec3::ZERO; LANES];
            for i in 0..len {
                let (a, b) = (rng.next_f64(), rng.next_f64());
                let prim = ((rng.next_f64() * count as f64) as u32).min(count as u32 - 1);
                let hit = Hit { t: 1.0, prim, bary: [1.0 - a - b * (1.0 - a), a, b * (1.0 - a)] };
                hits[i] = (round % 7 != i).then_some(hit);
                dirs[i] = match round % 11 {
                    3 if i == 0 => DVec3::ZERO,
                    5 if i == 1 => DVec3::new(f64::NAN, 0.0, -1.0),
                    _ => DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, rng.next_f64() - 0.5),
                };
            }
            let mut check = |got: [[[f64; LANES]; 3]; 3], offset: [f64; LANES], how: &str| {
                for i in 0..len {
                    let Some(hit) = &hits[i] else { continue };
                    let want = geometry.surface(hit, dirs[i]);
                    for (name, v, w) in [("p", got[0], want.p), ("ng", got[1], want.ng), ("ns", got[2], want.ns)] {
                        let lane = DVec3::new(v[0][i], v[1][i], v[2][i]);
                        let bits = |v: DVec3| v.to_array().map(f64::to_bits);
                        assert_eq!(bits(lane), bits(w), "{how}: {name} of lane {i}, round {round}: {lane} against {w}");
                    }
                    assert_eq!(offset[i].to_bits(), want.offset.to_bits(), "{how}: offset of lane {i}");
                    checked += 1;
                }
            };
            let arrays = |l: [lucent_light::lanes::F64x4; 3]| l.map(|v| v.0);
            let s = geometry.surfaces::<lucent_light::lanes::F64x4>((), &hits[..len], &dirs);
            check([arrays(s.p), arrays(s.ng), arrays(s.ns)], s.offset.0, "arrays");
            #[cfg(target_arch = "x86_64")]
            if let Some(v3) = pulp::x86::V3::try_new() {
                let s = v3.vectorize(InAvx { geometry: &geometry, v3, hits: &hits[..len], dirs: &dirs });
                check(s.0, s.1, "AVX");
            }
        }
        assert!(checked > 400, "{checked} lanes checked");
    }

    /// `surfaces` compiled with AVX2 enabled, as the tracer runs it.
    #[cfg(target_arch = "x86_64")]
    struct InAvx<'a> {
        geometry: &'a Geometry,
        v3: pulp::x86::V3,
        hits: &'a [Option<Hit>],
        dirs: &'a [DVec3; LANES],
    }

    #[cfg(target_arch = "x86_64")]
    impl pulp::NullaryFnOnce for InAvx<'_> {
        type Output = ([[[f64; LANES]; 3]; 3], [f64; LANES]);

        #[inline(always)]
        fn call(self) -> Self::Output {
            use lucent_light::lanes::Lanes as _;
            let s = self.geometry.surfaces::<crate::shade_lanes::Avx>(self.v3, self.hits, self.dirs);
            let arrays = |l: [crate::shade_lanes::Avx; 3]| l.map(|v| v.to_array());
            ([arrays(s.p), arrays(s.ng), arrays(s.ns)], s.offset.to_array())
        }
    }
}
