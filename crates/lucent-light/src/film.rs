//! A soap-film or oil-film surface (9.ogl.glslthinfil): a diffuse base
//! plus reflections coloured by thin-film interference; twin of `film.wgsl`.
//!
//! Parameters: [`ThinFilmParams`], the film's thickness and indices and
//! the method that colours it ([`FilmMethod`]). `specular` is the colour of
//! the surroundings the film reflects (the uniform sky of the demo), and
//! the highlight of each light is reflected by the film as well.

use crate::wgsl::Part;
use crate::{
    Lights, Material, ModelDef, ModelParams, Slots, TextureSampler, lambert,
    optics::{thin_film_rgb, thin_film_spectral, thin_film_texture_lookup},
    phong, safe_normalize,
};
use glam::{DVec3, DVec4};

/// The thin-film model, registered as [`crate::Model::THIN_FILM`].
pub(crate) static THIN_FILM: ModelDef = ModelDef::new(
    "ThinFilm",
    "thin_film_surface(s.normal, s.position, m, material_texture, material_sampler)",
    &[Part::Film],
    |s, m, l, t| thin_film_surface(s.normal, s.position, m, l, t.albedo),
)
.reading_texture();

/// How a film's reflectance is coloured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum FilmMethod {
    /// One wavelength per channel (650, 510, 475 nm): cheapest, aliases for
    /// thick films.
    #[default]
    Rgb,
    /// N wavelengths integrated with the CIE 1931 colour-matching functions.
    Spectral {
        /// How many ([`crate::optics::thin_film_spectral`] clamps them).
        wavelengths: u32,
    },
    /// The original sample's fringe texture (the object's texture) at view
    /// depth `d / (n.v)`.
    Texture {
        /// The largest view depth the texture reaches, in nm.
        max_view_depth_nm: f64,
    },
}

/// `options.x` of [`FilmMethod::Rgb`], as in `film.wgsl` (whose `switch`
/// takes any unknown code for it).
const FILM_RGB: u32 = 0;
/// `options.x` of [`FilmMethod::Spectral`].
const FILM_SPECTRAL: u32 = 1;
/// `options.x` of [`FilmMethod::Texture`].
const FILM_TEXTURE: u32 = 2;

/// [`thin_film_surface`]'s parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThinFilmParams {
    /// The film's thickness in nm.
    pub thickness_nm: f64,
    /// The film's index of refraction.
    pub film_index: f64,
    /// The substrate's index (1 for a bubble in air).
    pub substrate_index: f64,
    /// How the reflectance is coloured.
    pub method: FilmMethod,
}

/// Slots: `params.xyz` thickness and the two indices, `params.w` the
/// texture method's view depth; `options.x` the method's code (an unknown
/// one is RGB, as in `film.wgsl`), `options.y` the spectral wavelengths.
impl ModelParams for ThinFilmParams {
    fn to_slots(self) -> Slots {
        let (depth, codes) = match self.method {
            FilmMethod::Rgb => (0.0, [FILM_RGB, 0, 0, 0]),
            FilmMethod::Spectral { wavelengths } => (0.0, [FILM_SPECTRAL, wavelengths, 0, 0]),
            FilmMethod::Texture { max_view_depth_nm } => (max_view_depth_nm, [FILM_TEXTURE, 0, 0, 0]),
        };
        Slots { reals: DVec4::new(self.thickness_nm, self.film_index, self.substrate_index, depth), codes }
    }
    fn from_slots(slots: &Slots) -> Self {
        let r = slots.reals;
        let method = match slots.codes[0] {
            FILM_SPECTRAL => FilmMethod::Spectral { wavelengths: slots.codes[1] },
            FILM_TEXTURE => FilmMethod::Texture { max_view_depth_nm: r.w },
            _ => FilmMethod::Rgb,
        };
        Self { thickness_nm: r.x, film_index: r.y, substrate_index: r.z, method }
    }
}

/// The film's reflectance colour seen at `n_dot_v`, by the material's method.
pub fn film_color(n_dot_v: f64, material: &Material, fringe: &dyn TextureSampler) -> DVec3 {
    let p: ThinFilmParams = material.params();
    let (d, n_film, n_substrate) = (p.thickness_nm, p.film_index, p.substrate_index);
    match p.method {
        FilmMethod::Spectral { wavelengths } => thin_film_spectral(n_dot_v, d, n_film, n_substrate, wavelengths),
        FilmMethod::Texture { max_view_depth_nm } => thin_film_texture_lookup(fringe, d, n_dot_v, max_view_depth_nm),
        FilmMethod::Rgb => thin_film_rgb(n_dot_v, d, n_film, n_substrate),
    }
}

/// `color * (ambient + sum light * max(0, n.l)) + film * (specular + sum light * phong)`.
pub fn thin_film_surface(
    normal: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    fringe: &dyn TextureSampler,
) -> DVec3 {
    thin_film_surface_with(normal, position, material, lights, |n_dot_v| film_color(n_dot_v, material, fringe))
}

/// [`thin_film_surface`] with the film's reflectance colour at `n.v` given
/// by `film` instead of the material's method. The surface is linear in
/// that colour, so a spectral renderer can pass one wavelength's
/// reflectance as grey, trace once per wavelength and sum the passes with
/// the wavelengths' colours (lucent-reference's `render_spectral` does):
/// the film is then judged against its spectrum, not against its own
/// method. CPU only (WGSL has no closures).
pub fn thin_film_surface_with(
    normal: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    film: impl Fn(f64) -> DVec3,
) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let film = film(n.dot(v).max(0.0));
    let mut diffuse = lights.ambient();
    let mut reflected = material.specular;
    for (light, l) in lights.towards(position) {
        diffuse += light.color * lambert(n, l);
        reflected += light.color * phong(n, l, v, material.exponent);
    }
    material.color * diffuse + film * reflected
}

impl Material {
    /// A thin film on a base of colour `base`, reflecting `reflected` (the
    /// surroundings) and the lights' highlights of `exponent`.
    pub fn thin_film(
        base: DVec3,
        reflected: DVec3,
        exponent: f64,
        film: ThinFilmParams,
    ) -> Result<Self, crate::LightError> {
        Material::new(base, reflected, exponent)?.with(film)
    }
}
