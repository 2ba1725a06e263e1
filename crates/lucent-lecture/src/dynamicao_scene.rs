//! The `dynamicao` demo's scene: a floor, a resting sphere and a torus that
//! moves, which the demo, its traced ground truth, the AO chart and the
//! tests all build from the same knobs.

use crate::{DemoError, DynamicAo, DynamicAoKnobs};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_light::{Material, Model};
use lucent_scene::{Camera, Mesh, MeshId, Object, Scene};

/// Where the torus is at time `t` (seconds): circling over the floor,
/// bobbing and tilting, so that its contact shadow sweeps and changes. Its
/// lowest point stays at least 2.5 cm above the floor (tilt at most 0.8
/// rad: 0.3 sin(0.8) + 0.1 below a centre at 0.34 or higher).
pub fn torus_pose(t: f32) -> Mat4 {
    let at = Vec3::new(0.15 + 0.4 * t.cos(), 0.42 + 0.08 * (2.0 * t).sin(), 0.05 + 0.35 * t.sin());
    Mat4::from_translation(at) * Mat4::from_quat(Quat::from_rotation_y(t) * Quat::from_rotation_x(0.5 + 0.3 * t.sin()))
}

impl DynamicAo {
    /// The scene at `detail` (845 elements at 1, growing as its square) with
    /// the torus at time `t`: a 2.4 m floor, a sphere and the torus.
    pub fn scene(detail: u32, t: f32) -> Scene {
        let d = detail.max(1);
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.3, 1.7, 2.2), Vec3::new(0.0, 0.15, 0.0), 1.0));
        let floor = scene.add_mesh(Mesh::plane(2.4, 2.4, 16 * d));
        let sphere = scene.add_mesh(Mesh::sphere(0.28, 20 * d, 10 * d));
        let torus = scene.add_mesh(Mesh::torus(0.3, 0.1, 24 * d, 12 * d));
        let mut push = |mesh: MeshId, transform, color: [f64; 3]| {
            let material = Material::matte(DVec3::from_array(color));
            scene.objects.push(Object::lit(mesh, transform, Model::DIFFUSE, material));
        };
        push(floor, Mat4::IDENTITY, [0.8, 0.8, 0.78]);
        push(sphere, Mat4::from_translation(Vec3::new(-0.75, 0.28, -0.35)), [0.85, 0.4, 0.3]);
        push(torus, torus_pose(t), [0.35, 0.6, 0.9]);
        scene.ambient = Vec3::ONE;
        scene
    }

    /// The scene the knobs describe (`detail`, `time`), with the `model`
    /// knob's model in place of the sphere and the torus.
    pub fn scene_for(knobs: &DynamicAoKnobs) -> Result<Scene, DemoError> {
        let mut scene = Self::scene(knobs.detail, knobs.time as f32);
        let meshes = [scene.objects[1].mesh, scene.objects[2].mesh];
        crate::user_files::put_model(&mut scene, &knobs.model, &meshes)?;
        Ok(scene)
    }
}
