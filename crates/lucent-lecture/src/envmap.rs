//! The `envmap` demo (the lecture's e-map shader): a mirror sphere and a
//! mirror torus that look the cube map up along `B(v)`, in front of the
//! same cube map drawn as the background.
//!
//! `frame=eye` does the lookup with the eye-space vector, as the lecture's
//! shader does; the default view is turned away from the world axes, so the
//! mirrors then reflect a sky that does not match the one behind them (and
//! the reflection follows the camera when the view orbits).

use crate::environment::{CubeMapName, EnvironmentView};
use crate::user_files::{EnvironmentFile, ModelFile};

use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{EnvironmentFrame, Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface};

/// Mirrors in a cube map.
pub struct EnvMap {
    env: EnvironmentView,
}

impl EnvMap {
    /// The mirrors' material: `tint`, in the frame the `frame` knob picks.
    pub fn material(knobs: &EnvMapKnobs) -> Result<Material, DemoError> {
        let frame = match knobs.frame {
            LookupFrame::Eye => EnvironmentFrame::Eye,
            LookupFrame::World => EnvironmentFrame::World,
        };
        Material::mirror(DVec3::from_array(knobs.tint), frame).map_err(DemoError::from)
    }

    /// The scene: the skybox (object 0), a mirror sphere on the left and a
    /// tilted mirror torus on the right.
    pub fn scene(knobs: &EnvMapKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Self::initial_view().camera(1.0));
        scene.add_skybox();
        let material = Self::material(knobs)?;
        let sphere = scene.add_mesh(Mesh::sphere(1.0, 96, 48));
        let torus = scene.add_mesh(Mesh::torus(0.8, 0.32, 96, 48));
        scene.objects.push(Object {
            mesh: sphere,
            transform: Mat4::from_translation(Vec3::new(-1.2, 0.0, 0.0)),
            model: Model::MIRROR,
            material,
            surface: Surface::Mirror,
        });
        scene.objects.push(Object {
            mesh: torus,
            transform: Mat4::from_rotation_translation(Quat::from_rotation_x(1.1), Vec3::new(1.3, 0.0, 0.0)),
            model: Model::MIRROR,
            material,
            surface: Surface::Mirror,
        });
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere, torus])?;
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `frame` knob: the space the reflected vector is looked up in.
    pub enum LookupFrame { World = "world", Eye = "eye" }
}

crate::knob_table! {
    /// The `envmap` demo's knobs.
    pub struct EnvMapKnobs {
        choice cubemap: CubeMapName(Sky) "the surroundings: the labelled sky, one solid colour per face, or a grey checker";
        choice frame: LookupFrame(World) "world: B(v) turned from eye to world space before the lookup; eye: the lecture's eye-space lookup";
        color tint(1.0, [1.0, 1.0, 1.0]) "the mirror's colour (white reflects everything)";
        knobs model: ModelFile "a user's model in place of the mirror sphere and torus";
        knobs environment: EnvironmentFile "a user's sky in place of the cube map";
    }
}

impl Demo for EnvMap {
    const NAME: &'static str = "envmap";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(|k, v, s| {
        let k: EnvMapKnobs = k.typed();
        crate::view_truths::environment(Self::scene(&k), (k.cubemap, &k.environment), v, s)
    });

    type Knobs = EnvMapKnobs;

    fn initial_view() -> Orbit {
        Orbit { yaw: 0.75, pitch: 0.3, distance: 6.0, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: EnvMapKnobs = knobs.typed();
        let sky = (knobs.cubemap, &knobs.environment);
        Ok(Self { env: EnvironmentView::new(ctx, format, Self::scene(&knobs)?, sky)? })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: EnvMapKnobs = knobs.typed();
        let material = Self::material(&knobs)?;
        let skybox = self.env.skybox();
        for (i, o) in self.env.view.scene.objects.iter_mut().enumerate() {
            if i != skybox {
                o.material = material;
            }
        }
        self.env.wanted = knobs.cubemap;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.env.render(camera, frame)
    }
}
