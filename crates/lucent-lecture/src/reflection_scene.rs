//! The `reflection` demo's scene: a room of six coloured walls, one for
//! each cube face, with three objects moving through it, and the mirror
//! sphere. The demo draws it (the faces see the room, the eye sees the
//! mirror in it); its ground truth (`reflection_truth`) traces the same
//! scene, mirror included, and the tests find a face by its wall's colour.

use crate::{Reflection, ReflectionKnobs};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_light::{EnvironmentFrame, EnvironmentProxy, Material, Model};
use lucent_scene::{Camera, Mesh, MeshId, Object, Scene, Surface, WorldLight};

/// Half the room's side: the walls are at +-ROOM.
pub const ROOM: f32 = 4.0;
/// The mirror sphere's radius.
pub const MIRROR_RADIUS: f32 = 0.8;

/// The walls' colours, by the cube face that looks at them (+X, -X, +Y,
/// -Y, +Z, -Z): six hues far apart, so a face is told by its colour.
pub const WALL_COLORS: [[f64; 3]; 6] =
    [[0.2, 0.6, 0.25], [0.8, 0.25, 0.2], [0.3, 0.75, 0.8], [0.6, 0.45, 0.6], [0.85, 0.75, 0.2], [0.25, 0.35, 0.8]];

fn wall_transforms() -> [(Mat4, [f64; 3]); 6] {
    // Plane meshes face +y; each wall is turned to face the room's centre.
    let q = |axis: Vec3, angle: f32| Quat::from_axis_angle(axis, angle);
    let h = std::f32::consts::FRAC_PI_2;
    let c = WALL_COLORS;
    [
        (Mat4::from_rotation_translation(q(Vec3::Z, h), Vec3::new(ROOM, 0.0, 0.0)), c[0]),
        (Mat4::from_rotation_translation(q(Vec3::Z, -h), Vec3::new(-ROOM, 0.0, 0.0)), c[1]),
        (Mat4::from_rotation_translation(q(Vec3::X, std::f32::consts::PI), Vec3::new(0.0, ROOM, 0.0)), c[2]),
        (Mat4::from_rotation_translation(Quat::IDENTITY, Vec3::new(0.0, -ROOM, 0.0)), c[3]),
        (Mat4::from_rotation_translation(q(Vec3::X, -h), Vec3::new(0.0, 0.0, ROOM)), c[4]),
        (Mat4::from_rotation_translation(q(Vec3::X, h), Vec3::new(0.0, 0.0, -ROOM)), c[5]),
    ]
}

/// Index of the first moving object of the room (after the six walls).
pub(crate) const MOVING: usize = 6;

impl Reflection {
    /// Where the room's three moving objects are at time `t`.
    pub(crate) fn moving(t: f32) -> [Mat4; 3] {
        [
            Mat4::from_rotation_translation(
                Quat::from_rotation_x(1.0 + t) * Quat::from_rotation_z(0.4 * t),
                Vec3::new(0.0, 1.8, -2.0),
            ),
            Mat4::from_translation(Vec3::new(2.2 * t.cos(), -1.2, 2.2 * t.sin())),
            Mat4::from_translation(Vec3::new(-2.5, 0.3 * (2.0 * t).sin(), 1.5)),
        ]
    }

    /// The room without the mirror: six coloured walls (the first six
    /// objects, in cube-face order) and three moving objects, posed at `t`.
    pub fn room(t: f32) -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, 1.0));
        let wall = scene.add_mesh(Mesh::plane(2.0 * ROOM, 2.0 * ROOM, 8));
        for (transform, color) in wall_transforms() {
            scene.objects.push(Object::lit(wall, transform, Model::DIFFUSE, Material::matte(DVec3::from_array(color))));
        }
        let torus = scene.add_mesh(Mesh::torus(0.7, 0.25, 48, 16));
        let ball = scene.add_mesh(Mesh::sphere(0.5, 32, 16));
        let plastic = |c: [f64; 3]| Material::lecture_plastic(DVec3::from_array(c));
        let shiny = |mesh: MeshId, transform, color| Object::lit(mesh, transform, Model::SHINY, plastic(color));
        let [torus_at, ball_at, other_at] = Self::moving(t);
        scene.objects.push(shiny(torus, torus_at, [0.9, 0.5, 0.1]));
        scene.objects.push(shiny(ball, ball_at, [0.2, 0.4, 0.95]));
        scene.objects.push(shiny(ball, other_at, [0.85, 0.2, 0.6]));
        scene.lights.push(WorldLight::point(Vec3::new(0.5, 3.2, 1.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.25);
        scene
    }

    /// The room with the mirror sphere at `mirror_at`: `Model::MIRROR` on
    /// the GPU (reading the captured cube map), `Surface::Mirror` for
    /// lucent-reference (traced among the real geometry).
    pub fn scene(t: f32, mirror_at: Vec3, parallax: bool) -> Scene {
        let mut scene = Self::room(t);
        let sphere = scene.add_mesh(Mesh::sphere(MIRROR_RADIUS, 64, 32));
        scene.objects.push(Object {
            mesh: sphere,
            transform: Mat4::from_translation(mirror_at),
            model: Model::MIRROR,
            material: Material::mirror(DVec3::ONE, EnvironmentFrame::World).expect("white is a valid tint"),
            surface: Surface::Mirror,
        });
        // The parallax proxy: the room's box, probed at the mirror's centre.
        let (wall, probe) = (DVec3::splat(f64::from(ROOM)), mirror_at.as_dvec3());
        scene.environment_proxy = parallax.then_some(EnvironmentProxy { min: -wall, max: wall, probe });
        scene
    }

    /// The room's time at frame `frame` of an animated run (the first is 0).
    pub fn time_of_frame(frame: u64) -> f32 {
        frame as f32 * 0.05
    }

    /// Where the mirror stands for `knobs`.
    pub fn mirror_at(knobs: &ReflectionKnobs) -> Vec3 {
        Vec3::new(knobs.mirror_x as f32, 0.0, knobs.mirror_z as f32)
    }
}
