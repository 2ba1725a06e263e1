//! A soap-film or oil-film surface (9.ogl.glslthinfil): a diffuse base
//! plus reflections coloured by thin-film interference; twin of `film.wgsl`.
//!
//! Slots: `params.x` film thickness in nm, `params.y` film index,
//! `params.z` substrate index (1 for a bubble in air), `params.w` the
//! largest view depth of the fringe texture in nm; `options[0]` the colour
//! method ([`FILM_RGB`], [`FILM_SPECTRAL`], [`FILM_TEXTURE`]), `options[1]`
//! the wavelength count of the spectral method. `specular` is the colour of
//! the surroundings the film reflects (the uniform sky of the demo), and
//! the highlight of each light is reflected by the film as well.

use crate::{
    Lights, Material, TextureSampler, lambert, phong, safe_normalize, thin_film_rgb, thin_film_spectral,
    thin_film_texture_lookup,
};
use glam::DVec3;

/// One wavelength per channel (650, 510, 475 nm): cheapest, aliases for
/// thick films.
pub const FILM_RGB: u32 = 0;
/// N wavelengths integrated with the CIE 1931 colour-matching functions.
pub const FILM_SPECTRAL: u32 = 1;
/// The original sample's fringe texture at view depth `d / (n.v)`.
pub const FILM_TEXTURE: u32 = 2;

/// The film's reflectance colour seen at `n_dot_v`, by the material's method.
/// An unknown method falls back to RGB.
pub fn film_color(n_dot_v: f64, material: &Material, fringe: &dyn TextureSampler) -> DVec3 {
    let p = material.params;
    match material.options[0] {
        FILM_SPECTRAL => thin_film_spectral(n_dot_v, p.x, p.y, p.z, material.options[1]),
        FILM_TEXTURE => thin_film_texture_lookup(fringe, p.x, n_dot_v, p.w),
        _ => thin_film_rgb(n_dot_v, p.x, p.y, p.z),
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
    /// A thin film of `thickness_nm` and index `n_film` on a substrate of
    /// index `n_substrate`, coloured by `method` with `wavelengths` samples
    /// (spectral) or a fringe texture reaching `max_view_depth_nm` (texture).
    #[allow(clippy::too_many_arguments)]
    pub fn thin_film(
        base: DVec3,
        reflected: DVec3,
        exponent: f64,
        thickness_nm: f64,
        n_film: f64,
        n_substrate: f64,
        method: u32,
        wavelengths: u32,
        max_view_depth_nm: f64,
    ) -> Result<Self, crate::LightError> {
        Ok(Material::new(base, reflected, exponent)?
            .with_params(glam::DVec4::new(thickness_nm, n_film, n_substrate, max_view_depth_nm))?
            .with_options([method, wavelengths, 0, 0]))
    }
}
