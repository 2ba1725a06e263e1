//! The `reflection` demo (the lecture's reflection mapping): a mirror
//! reflecting a moving room through a cube map rendered each frame from
//! the mirror's centre, six 90-degree faces, then looked up through the
//! envmap model.
//!
//! The cube map is kept between frames (lucent-gpu's `ReflectionFrame`) and
//! redrawn by the update policy: every frame, every Nth frame, or only when
//! something moved. A box proxy (the room's walls) can correct the lookup
//! for parallax.

use crate::{Demo, DemoError, Frame, KnobSpec, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{CubeCapture, CubeFaces, CubeUpdate, ForwardRenderer, GpuContext, ReflectionFrame, wgpu};
use lucent_light::{ENV_FRAME_WORLD, EnvironmentProxy, Material, Model};
use lucent_scene::{Camera, Mesh, MeshId, Object, Scene, Surface, WorldLight};

/// Half the room's side: the walls are at +-ROOM.
pub const ROOM: f32 = 4.0;
/// The mirror sphere's radius.
pub const MIRROR_RADIUS: f32 = 0.8;
const CUBE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// The mirror in the moving room.
pub struct Reflection {
    /// Draws the six faces (views 0 to 5) and the main pass (view 6) in
    /// one submission, with one set of meshes and pipelines.
    renderer: ForwardRenderer,
    /// The room the faces see (made once; poses are updated in place).
    room: Scene,
    scene: Scene,
    /// The face passes, the main pass and the cube they keep.
    pub frame: ReflectionFrame,
    knobs: Knobs,
}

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
const MOVING: usize = 6;

/// The parallax proxy: the room's box, probed at the mirror's centre.
fn proxy(at: Vec3) -> EnvironmentProxy {
    EnvironmentProxy { min: DVec3::splat(-f64::from(ROOM)), max: DVec3::splat(f64::from(ROOM)), probe: at.as_dvec3() }
}

impl Reflection {
    /// Where the room's three moving objects are at time `t`.
    fn moving(t: f32) -> [Mat4; 3] {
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
            scene.objects.push(Object::lit(wall, transform, Model::Diffuse, Material::matte(DVec3::from_array(color))));
        }
        let torus = scene.add_mesh(Mesh::torus(0.7, 0.25, 48, 16));
        let ball = scene.add_mesh(Mesh::sphere(0.5, 32, 16));
        let plastic = |c: [f64; 3]| Material::lecture_plastic(DVec3::from_array(c));
        let shiny = |mesh: MeshId, transform, color| Object::lit(mesh, transform, Model::Shiny, plastic(color));
        let [torus_at, ball_at, other_at] = Self::moving(t);
        scene.objects.push(shiny(torus, torus_at, [0.9, 0.5, 0.1]));
        scene.objects.push(shiny(ball, ball_at, [0.2, 0.4, 0.95]));
        scene.objects.push(shiny(ball, other_at, [0.85, 0.2, 0.6]));
        scene.lights.push(WorldLight::point(Vec3::new(0.5, 3.2, 1.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.25);
        scene
    }

    /// The room with the mirror sphere at `mirror_at`: `Model::Mirror` on
    /// the GPU (reading the captured cube map), `Surface::Mirror` for
    /// lucent-reference (traced among the real geometry).
    pub fn scene(t: f32, mirror_at: Vec3, parallax: bool) -> Scene {
        let mut scene = Self::room(t);
        let sphere = scene.add_mesh(Mesh::sphere(MIRROR_RADIUS, 64, 32));
        scene.objects.push(Object {
            mesh: sphere,
            transform: Mat4::from_translation(mirror_at),
            model: Model::Mirror,
            material: Material::mirror(DVec3::ONE, ENV_FRAME_WORLD).expect("white is a valid tint"),
            surface: Surface::Mirror,
        });
        scene.environment_proxy = parallax.then(|| proxy(mirror_at));
        scene
    }

    fn time(&self) -> f32 {
        let frames = self.frame.face_passes.len() as u64;
        if self.knobs.boolean("animate") { Self::time_of_frame(frames) } else { 0.0 }
    }

    /// The room's time at frame `frame` of an animated run (the first is 0).
    pub fn time_of_frame(frame: u64) -> f32 {
        frame as f32 * 0.05
    }

    /// Where the mirror stands for `knobs`.
    pub fn mirror_at(knobs: &Knobs) -> Vec3 {
        Vec3::new(knobs.float("mirror_x") as f32, 0.0, knobs.float("mirror_z") as f32)
    }
}

impl Demo for Reflection {
    const NAME: &'static str = "reflection";

    fn knob_specs() -> Vec<KnobSpec> {
        crate::knob_table! {
            int face_size(8, 1024, 128) "cube-map face size in pixels";
            choice update(&["every-frame", "every-n", "on-change"], 0) "when the six faces are redrawn";
            int update_every(1, 120, 4) "N of update=every-n";
            boolean animate(true) "move the room's contents";
            choice parallax(&["off", "box"], 0) "correct the lookup against the room's box (Lagarde 2012), or not";
            float mirror_x(-2.5, 2.5, 0.25, 0.0) "the mirror's offset from the room's centre along x";
            float mirror_z(-2.5, 2.5, 0.25, 0.0) "the mirror's offset along z";
            choice mirror(&["sphere", "none"], 0) "the mirror sphere, or none (nothing reads the cube map: its six passes are culled)";
        }
    }

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.25, distance: 3.4, ..Orbit::default() }
    }

    const QUALITY: Option<crate::Quality> = Some(crate::REFLECTION_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let (renderer, room, frame) =
            (ForwardRenderer::new(ctx, format), Self::room(0.0), ReflectionFrame::new(ctx, CUBE_FORMAT));
        let mut demo = Self { renderer, room, scene: Self::scene(0.0, Vec3::ZERO, false), frame, knobs: knobs.clone() };
        demo.knobs_changed(&mut knobs.clone())?;
        Ok(demo)
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        self.knobs = knobs.clone();
        // The mirror is the scene's last object; its mesh stays either way,
        // so the renderer's mesh indices do not change with the knob.
        self.scene = Self::scene(self.time(), Self::mirror_at(knobs), knobs.choice("parallax") == "box");
        if knobs.choice("mirror") == "none" {
            self.scene.objects.pop();
        }
        Ok(())
    }

    fn submitted(&mut self) {
        self.frame.submitted();
    }

    fn passes(&self) -> Vec<&'static str> {
        ReflectionFrame::passes()
    }

    fn animating(&self) -> bool {
        self.knobs.boolean("animate")
    }

    fn report(&self) -> Option<String> {
        Some(self.frame.report())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        // Only the poses change from frame to frame; meshes stay uploaded.
        let poses = Self::moving(self.time());
        for scene in [&mut self.room, &mut self.scene] {
            for (object, pose) in scene.objects[MOVING..].iter_mut().zip(poses) {
                object.transform = pose;
            }
        }
        // The orbit circles the mirror, wherever it stands (the knobs placed it).
        let at = Self::mirror_at(&self.knobs);
        self.scene.camera = *camera;
        self.scene.camera.frame.origin += at;
        let update = match self.knobs.choice("update") {
            "every-n" => CubeUpdate::EveryNth(self.knobs.int("update_every") as u64),
            "on-change" => CubeUpdate::OnChange,
            _ => CubeUpdate::EveryFrame,
        };
        let capture = CubeCapture { at, near: 0.05, far: 4.0 * ROOM, first_view: 0 };
        let faces = CubeFaces { capture, size: self.knobs.int("face_size") as u32, update };
        let (renderer, room, scene) = (&mut self.renderer, &mut self.room, &self.scene);
        self.frame.encode(ctx, renderer, room, scene, faces, target, encoder, timer)?;
        Ok(())
    }
}
