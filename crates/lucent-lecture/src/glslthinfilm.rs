//! The `glslthinfilm` demo (9.ogl.glslthinfil): a soap bubble coloured by
//! thin-film interference, by one of three methods. The film and substrate
//! indices are knobs, so the same sphere can be a soap film in air (1.33 on
//! 1.0) or an oil film on water (1.47 on 1.33).

use crate::user_files::ModelFile;
use crate::view::{ForwardView, KnobTexture};
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Vec3};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{Lut2d, Material, Model, ThinFilmParams, optics::fringe_texture};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// The fringe texture's width (texels) and largest view depth (nm): deep
/// enough for the thickest film at n.v = 0.25.
pub(crate) const FRINGE_TEXELS: usize = 256;
/// See [`FRINGE_TEXELS`].
pub(crate) const FRINGE_MAX_DEPTH_NM: f64 = 8000.0;

/// A thin film on a sphere.
pub struct GlslThinFilm {
    view: ForwardView,
    /// The fringe texture and the (film, substrate) indices it was made for.
    fringes: KnobTexture<(u64, u64)>,
    indices: (f64, f64),
}

impl GlslThinFilm {
    /// Film and substrate indices.
    pub fn indices(knobs: &ThinFilmKnobs) -> (f64, f64) {
        (knobs.n_film, knobs.n_substrate)
    }

    /// The fringe texture of the texture method for these indices.
    pub fn fringe_table(indices: (f64, f64)) -> Lut2d {
        Lut2d::row(fringe_texture(FRINGE_TEXELS, FRINGE_MAX_DEPTH_NM, indices.0, indices.1, 64))
    }

    /// The film material the knobs describe.
    pub fn material(knobs: &ThinFilmKnobs) -> Result<Material, DemoError> {
        let method = match knobs.method {
            FilmMethod::Spectral => lucent_light::FilmMethod::Spectral { wavelengths: knobs.wavelengths },
            FilmMethod::Texture => lucent_light::FilmMethod::Texture { max_view_depth_nm: FRINGE_MAX_DEPTH_NM },
            FilmMethod::Rgb => lucent_light::FilmMethod::Rgb,
        };
        let (film_index, substrate_index) = Self::indices(knobs);
        let film = ThinFilmParams { thickness_nm: knobs.thickness, film_index, substrate_index, method };
        let (color, sky) = (DVec3::from_array(knobs.color), DVec3::from_array(knobs.sky));
        Material::thin_film(color, sky, knobs.exponent, film).map_err(DemoError::from)
    }

    /// The scene for the given knobs.
    pub fn scene(knobs: &ThinFilmKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 5.0), Vec3::ZERO, 1.0));
        let mesh = scene.add_mesh(Mesh::sphere(1.3, 96, 48));
        scene.objects.push(Object::lit(mesh, Mat4::IDENTITY, Model::THIN_FILM, Self::material(knobs)?));
        scene.lights.push(WorldLight::point(Vec3::new(-3.0, 4.0, 4.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.02);
        crate::user_files::put_model(&mut scene, &knobs.model, &[mesh])?;
        Ok(scene)
    }
}

fn key(indices: (f64, f64)) -> (u64, u64) {
    (indices.0.to_bits(), indices.1.to_bits())
}

crate::knob_choice! {
    /// The `method` knob: how the film's colour is found.
    pub enum FilmMethod { Rgb = "rgb", Spectral = "spectral", Texture = "texture" }
}

crate::knob_table! {
    /// The `glslthinfilm` demo's knobs.
    pub struct ThinFilmKnobs {
        float thickness(0.0, 2000.0, 20.0, 380.0) "film thickness in nm (the original's 0 to 0.25 was in micrometres)";
        choice method: FilmMethod(Spectral) "one wavelength per channel, N wavelengths with the CIE functions, or the original's fringe texture";
        int wavelengths: u32(1, 128, 32) "wavelength count of the spectral method";
        float n_film(1.0, 2.5, 0.01, 1.33) "film index: 1.33 soap water, 1.47 oil";
        float n_substrate(1.0, 2.5, 0.01, 1.0) "index behind the film: 1.0 air (a bubble), 1.33 water";
        float exponent(1.0, 512.0, 8.0, 64.0) "specular exponent of the light's highlight";
        color color(1.0, [0.0, 0.0, 0.0]) "surface colour under the film";
        color sky(1.0, [0.55, 0.6, 0.7]) "colour of the surroundings the film reflects";
        knobs model: ModelFile "a user's model in place of the bubble";
    }
}

impl Demo for GlslThinFilm {
    const NAME: &'static str = "glslthinfilm";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::thin_film);

    type Knobs = ThinFilmKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.25, distance: 4.6, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::FILM_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: ThinFilmKnobs = knobs.typed();
        Ok(Self {
            view: ForwardView::new(ctx, format, Self::scene(&knobs)?),
            fringes: KnobTexture::new(TextureSlot::Albedo),
            indices: Self::indices(&knobs),
        })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: ThinFilmKnobs = knobs.typed();
        self.view.scene.objects[0].material = Self::material(&knobs)?;
        self.indices = Self::indices(&knobs);
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        let indices = self.indices;
        self.fringes.bind(ctx, &mut self.view.renderer, &key(indices), |_| {
            Ok(GpuTexture::from_lut(ctx, "thin-film fringes", &Self::fringe_table(indices))?)
        })?;
        self.view.encode(frame)
    }
}
