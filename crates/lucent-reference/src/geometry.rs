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
use lucent_light::{Material, Model};
use lucent_math::ObjectToEye;
use lucent_scene::{Scene, Surface};

/// Per-triangle data for shading, stored in BVH order.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TriangleData {
    /// Eye-space vertex normals, not normalised (the GPU interpolates them so).
    pub normals: [Vec3; 3],
    /// Index into the scene's objects.
    pub object: u32,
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
    /// for every hit, as the bench measures it against.
    pub lazy_hits: bool,
    /// Whether lit points are shaded four at a time (`Model::shade_lanes`);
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
                    normals: [normals[a], normals[b], normals[c]],
                    object: index as u32,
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
        let tri = &self.bvh.triangles()[hit.prim as usize];
        let data = &self.triangles[hit.prim as usize];
        let [a, b, c] = tri.map(|v| v.as_dvec3());
        let [w0, w1, w2] = hit.bary;
        // From the barycentrics rather than origin + t dir: the point then
        // lies on the triangle's plane to f64 precision.
        let p = w0 * a + w1 * b + w2 * c;
        let mut ng = data.normal;
        let [n0, n1, n2] = data.normals.map(|n| n.as_dvec3());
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
}
