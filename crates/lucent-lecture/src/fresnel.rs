//! The `fresnel` demo (9.d3d.fresnel, which compared Fresnel approximations
//! side by side): glass spheres that reflect and refract the cube map, mixed
//! by the exact Fresnel reflectance (left) and by Schlick's approximation
//! (right), with the index of refraction as a knob.
//!
//! One interface only (`lucent_light::glass`): the refracted ray looks the
//! cube map up directly, so the spheres bend the surroundings as the front
//! face of a glass block would, without the image inversion of a real ball
//! lens. At `ior=1` the exact sphere disappears (no reflection, no bending);
//! Schlick's keeps a faint reflecting rim, `(1 - cos)^5`, which it has for
//! every pair of equal indices.

use crate::environment::{CubeMapName, EnvironmentView};
use crate::user_files::{EnvironmentFile, ModelFile};

use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{GlassFresnel, Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface};

/// Glass spheres, exact Fresnel and Schlick's.
pub struct Fresnel {
    env: EnvironmentView,
}

impl Fresnel {
    /// The Fresnel terms drawn, left to right.
    pub fn methods(knobs: &FresnelKnobs) -> Vec<GlassFresnel> {
        match knobs.method {
            FresnelTerm::Exact => vec![GlassFresnel::Exact],
            FresnelTerm::Schlick => vec![GlassFresnel::Schlick],
            FresnelTerm::Both => vec![GlassFresnel::Exact, GlassFresnel::Schlick],
        }
    }

    /// The glass of `method` at the knobs' index.
    pub fn material(knobs: &FresnelKnobs, method: GlassFresnel) -> Result<Material, DemoError> {
        Material::glass(DVec3::ONE, knobs.ior, method).map_err(DemoError::from)
    }

    /// The scene: the skybox (object 0), then one sphere per method.
    pub fn scene(knobs: &FresnelKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Self::initial_view().camera(1.0));
        scene.add_skybox();
        let sphere = scene.add_mesh(Mesh::sphere(1.0, 96, 48));
        let methods = Self::methods(knobs);
        let step = 2.25;
        // Side by side across the initial view, which looks along a face
        // edge of the cube map so that no face label sits behind the glass.
        let yaw = Self::initial_view().yaw;
        let across = Vec3::new(yaw.cos(), 0.0, -yaw.sin());
        let first = -(methods.len() as f32 - 1.0) * 0.5 * step;
        for (i, method) in methods.into_iter().enumerate() {
            scene.objects.push(Object {
                mesh: sphere,
                transform: Mat4::from_translation(across * (first + i as f32 * step)),
                model: Model::GLASS,
                material: Self::material(knobs, method)?,
                surface: Surface::Dielectric { ior: knobs.ior as f32 },
            });
        }
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere])?;
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `method` knob: which Fresnel terms are drawn.
    pub enum FresnelTerm { Both = "both", Exact = "exact", Schlick = "schlick" }
}

crate::knob_table! {
    /// The `fresnel` demo's knobs.
    pub struct FresnelKnobs {
        float ior(1.0, 2.5, 0.05, 1.5) "index of refraction of the glass (1 air, 1.33 water, 1.5 glass)";
        choice method: FresnelTerm(Both) "the Fresnel term: both side by side (exact left, Schlick right), or one";
        choice cubemap: CubeMapName(Sky) "the surroundings";
        knobs model: ModelFile "a user's model in place of the glass spheres";
        knobs environment: EnvironmentFile "a user's sky in place of the cube map";
    }
}

impl Demo for Fresnel {
    const NAME: &'static str = "fresnel";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(|k, v, s| {
        let k: FresnelKnobs = k.typed();
        crate::view_truths::environment(Self::scene(&k), (k.cubemap, &k.environment), v, s)
    });

    type Knobs = FresnelKnobs;

    fn initial_view() -> Orbit {
        Orbit { yaw: std::f32::consts::FRAC_PI_4, pitch: 0.12, distance: 6.5, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: FresnelKnobs = knobs.typed();
        let sky = (knobs.cubemap, &knobs.environment);
        Ok(Self { env: EnvironmentView::new(ctx, format, Self::scene(&knobs)?, sky)? })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: FresnelKnobs = knobs.typed();
        // The number of spheres can change: rebuild the objects, keep the
        // meshes (uploaded once), the skybox and the camera.
        let fresh = Self::scene(&knobs)?;
        let scene = &mut self.env.view.scene;
        let spheres: Vec<_> =
            fresh.objects[1..].iter().map(|o| scene.adopt(&fresh, o.clone())).collect::<Result<_, _>>()?;
        scene.objects.truncate(1);
        scene.objects.extend(spheres);
        self.env.wanted = knobs.cubemap;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.env.render(camera, frame)
    }
}
