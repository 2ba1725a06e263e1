//! The background of an environment-mapped scene: an inward-facing sphere
//! centred on the eye, shaded by `Model::SKYBOX` (the cube map looked up
//! along the view ray). The lookup depends only on the direction, so the
//! sphere can be any size between the near and far planes, behind
//! everything else.

use crate::{Camera, Mesh, Object, Scene, Surface};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_light::{EnvironmentFrame, Material, Model};

impl Mesh {
    /// A unit sphere whose triangles face inwards (each winding reversed,
    /// each normal negated), so back-face culling keeps the inside.
    pub fn inward_sphere() -> Mesh {
        let mut mesh = Mesh::sphere(1.0, 48, 24);
        for tri in mesh.indices.chunks_exact_mut(3) {
            tri.swap(1, 2);
        }
        for v in &mut mesh.vertices {
            v.normal = v.normal.map(|c| -c);
        }
        mesh.name = "inward sphere".into();
        mesh
    }
}

impl Scene {
    /// Adds the skybox (white tint, world-frame lookups) and returns its
    /// object index; move it with [`skybox_transform`] each frame.
    pub fn add_skybox(&mut self) -> usize {
        let mesh = self.add_mesh(Mesh::inward_sphere());
        self.objects.push(Object {
            mesh,
            transform: Mat4::IDENTITY,
            model: Model::SKYBOX,
            material: Material::mirror(DVec3::ONE, EnvironmentFrame::World).expect("white is a valid tint"),
            surface: Surface::Lit,
        });
        self.objects.len() - 1
    }
}

/// The skybox's transform for `camera`: centred on the eye, with a radius
/// half way to the far plane (past whatever the scene holds nearer).
pub fn skybox_transform(camera: &Camera) -> Mat4 {
    let radius = 0.5 * (camera.lens.near + camera.lens.far);
    Mat4::from_scale_rotation_translation(Vec3::splat(radius), Quat::IDENTITY, camera.frame.origin)
}
