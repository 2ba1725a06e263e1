//! The `glsldispersion` demo (9.ogl.glsldispersion): a glass sphere whose
//! index of refraction differs per wavelength, so the edges it refracts
//! show colour fringes, mixed with its reflection by the original's
//! `(1 - n.v)^fresnel_power`.
//!
//! The `eta` knob is in the original's units: per channel, the ratio
//! `n_outside / n_inside` that GLSL's `refract` takes (index = 1 / eta), for
//! red, green and blue; the default 0.65, 0.67, 0.69 is the original's (an
//! index of 1.54 for red down to 1.45 for blue, ten times the dispersion of
//! real glass and the other way round, see `lucent_light::dispersion`).
//! `method=rgb` refracts each channel with its own ratio, as the original
//! did: three sharp images, one per primary. `method=spectral` fits a Cauchy
//! index through the three ratios and refracts `wavelengths` wavelengths
//! between 380 and 780 nm, each weighted by its CIE colour: a continuous
//! spectrum. The default surroundings are a grey checker, so every colour
//! is the glass's dispersion.

use crate::environment::{CubeMapName, EnvironmentView};
use crate::user_files::{EnvironmentFile, ModelFile};

use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{DISPERSION_MAX_SAMPLES, DispersionParams, Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface};

/// A dispersive glass sphere.
pub struct GlslDispersion {
    env: EnvironmentView,
}

impl GlslDispersion {
    /// The sphere's material for the knobs.
    pub fn material(knobs: &DispersionKnobs) -> Result<Material, DemoError> {
        let method = match knobs.method {
            DispersionMethod::Spectral => lucent_light::DispersionMethod::Spectral { wavelengths: knobs.wavelengths },
            DispersionMethod::Rgb => lucent_light::DispersionMethod::Rgb,
        };
        let params = DispersionParams { eta: DVec3::from_array(knobs.eta), fresnel_power: knobs.fresnel_power, method };
        Material::dispersion(DVec3::ONE, params).map_err(DemoError::from)
    }

    /// The scene: the skybox (object 0) and the sphere.
    pub fn scene(knobs: &DispersionKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Self::initial_view().camera(1.0));
        scene.add_skybox();
        let sphere = scene.add_mesh(Mesh::sphere(1.4, 128, 64));
        scene.objects.push(Object {
            mesh: sphere,
            transform: Mat4::IDENTITY,
            model: Model::DISPERSION,
            material: Self::material(knobs)?,
            surface: Surface::Dielectric { ior: (1.0 / knobs.eta[1].max(1e-3)) as f32 },
        });
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere])?;
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `method` knob: a wavelength per channel, or a spectrum.
    pub enum DispersionMethod { Rgb = "rgb", Spectral = "spectral" }
}

crate::knob_table! {
    /// The `glsldispersion` demo's knobs.
    pub struct DispersionKnobs {
        color eta(1.5, [0.65, 0.67, 0.69]) "per-channel n_outside / n_inside (index = 1 / eta) for red, green, blue; the original's 0.65,0.67,0.69";
        float fresnel_power(0.0, 10.0, 0.5, 5.0) "the reflection is mixed in by (1 - n.v)^fresnel_power";
        choice method: DispersionMethod(Rgb) "rgb: one wavelength per channel (the original); spectral: N wavelengths with the CIE functions";
        int wavelengths: u32(1, DISPERSION_MAX_SAMPLES as i64, 16) "wavelength count of the spectral method (rgb always uses 3)";
        choice cubemap: CubeMapName(Checker) "the surroundings";
        knobs model: ModelFile "a user's model in place of the glass sphere";
        knobs environment: EnvironmentFile "a user's sky in place of the cube map";
    }
}

impl Demo for GlslDispersion {
    const NAME: &'static str = "glsldispersion";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::dispersion);

    type Knobs = DispersionKnobs;

    fn initial_view() -> Orbit {
        Orbit { yaw: 0.3, pitch: 0.25, distance: 4.8, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::DISPERSION_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: DispersionKnobs = knobs.typed();
        let sky = (knobs.cubemap, &knobs.environment);
        Ok(Self { env: EnvironmentView::new(ctx, format, Self::scene(&knobs)?, sky)? })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: DispersionKnobs = knobs.typed();
        self.env.view.scene.objects[1].material = Self::material(&knobs)?;
        self.env.wanted = knobs.cubemap;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.env.render(camera, frame)
    }
}
