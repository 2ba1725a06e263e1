//! Thin-film interference: the exact (Airy) reflectance of one film on a
//! substrate, three ways of turning it into colour, and the fringe texture
//! of the original real-time method; twin of `thin_film.wgsl`.
//!
//! The light arrives from a medium of index 1 (air) onto a film of index
//! `n_film` and thickness `thickness_nm`, on a substrate of index
//! `n_substrate` (a soap bubble in air is a film on a "substrate" of index 1).
//! Wavelengths and thicknesses are in nanometres.
//!
//! The guards, the same in both languages:
//! - `cos_i` is clamped to [0, 1]; below [`THIN_FILM_GRAZING_COS`] (1e-5,
//!   0.0006 degrees from grazing) the reflectance is 1, the limit at
//!   grazing of every film with an interface. Above it, no reflection
//!   amplitude rounds to magnitude 1, even in f32, which keeps the Airy
//!   denominator away from 0. (So below it a film of thickness 0 gives 1
//!   where [`crate::optics::fresnel_dielectric`], which needs no such margin, gives
//!   `1 - O(cos_i)`);
//! - the indices are clamped to [1, [`THIN_FILM_MAX_INDEX`]]. With nothing
//!   less dense than the surrounding medium, every angle in the film and the
//!   substrate is real and there is no total internal reflection anywhere,
//!   which covers the films the demos need (water 1.33, soap, oil, MgF2
//!   1.38, on air, water or glass). A film or substrate of index below 1
//!   would need complex angles (an evanescent wave); it is treated as 1;
//! - the thickness is clamped to [0, [`THIN_FILM_MAX_THICKNESS_NM`]] and the
//!   wavelength raised to at least 1 nm.

use crate::{
    TextureSampler,
    optics::{cie_cmf, spectral_wavelength, xyz_to_srgb_white_balanced},
};
use glam::{DVec2, DVec3};
use std::f64::consts::TAU;

/// Cosines below this are grazing: the reflectance is 1 there.
pub const THIN_FILM_GRAZING_COS: f64 = 1e-5;
/// The largest index a film or substrate may have; larger ones are clamped.
pub const THIN_FILM_MAX_INDEX: f64 = 10.0;
/// The thickest film, in nm (1 cm); thicker ones are clamped.
pub const THIN_FILM_MAX_THICKNESS_NM: f64 = 1e7;
/// The most wavelengths [`thin_film_spectral`] and [`fringe_texture`] sum.
pub const THIN_FILM_MAX_SAMPLES: u32 = 128;
/// The wavelengths [`thin_film_rgb`] evaluates for red, green and blue, in nm.
///
/// 650, 510 and 475 nm: one wavelength inside each of the red, green and
/// blue bands, the way simple real-time thin-film shaders pick them. They are
/// not derived from sRGB (whose primaries are not monochromatic), which is
/// part of the error the spectral method removes.
pub const THIN_FILM_RGB_WAVELENGTHS_NM: [f64; 3] = [650.0, 510.0, 475.0];

fn thin_film_clamp_index(n: f64) -> f64 {
    if n >= 1.0 { n.min(THIN_FILM_MAX_INDEX) } else { 1.0 }
}

fn thin_film_clamp_thickness(d: f64) -> f64 {
    if d > 0.0 { d.min(THIN_FILM_MAX_THICKNESS_NM) } else { 0.0 }
}

/// `|(r12 + r23 e^(i delta)) / (1 + r12 r23 e^(i delta))|^2` for real
/// amplitudes, with numerator and denominator written as sums of squares so
/// that neither can round below zero.
fn thin_film_airy(r12: f64, r23: f64, cos_delta: f64, sin_delta: f64) -> f64 {
    let x = r12 * r23;
    let (nr, ni) = (r12 + r23 * cos_delta, r23 * sin_delta);
    let (dr, di) = (1.0 + x * cos_delta, x * sin_delta);
    (nr * nr + ni * ni) / (dr * dr + di * di).max(1e-30)
}

/// Reflectance of unpolarised light of wavelength `lambda_nm` from a film of
/// index `n_film`, `thickness_nm` thick, on a substrate of index
/// `n_substrate`, in air, at incidence cosine `cos_i`; in [0, 1].
///
/// Exact for a smooth, non-absorbing film (Airy's sum of all the multiply
/// reflected beams, each polarisation separately, then averaged):
///
/// ```text
/// R = |(r12 + r23 e^(i delta)) / (1 + r12 r23 e^(i delta))|^2,    delta = 4 pi n_film d cos_t / lambda
/// ```
///
/// with Fresnel's amplitudes `r12` (air to film) and `r23` (film to
/// substrate) at the refracted angles, written with
/// `q_j = n_j cos_j = sqrt(n_j^2 - 1 + cos_i^2)` (Snell's law, no `sin`):
///
/// ```text
/// s:  r12 = (cos_i - q2) / (cos_i + q2)              r23 = (q2 - q3) / (q2 + q3)
/// p:  r12 = (n2^2 cos_i - q2) / (n2^2 cos_i + q2)    r23 = (n3^2 q2 - n2^2 q3) / (n3^2 q2 + n2^2 q3)
/// ```
///
/// The phase is reduced to [-pi, pi) before `sin` and `cos`: with
/// `t = 2 d q2 / lambda` (the path difference in wavelengths),
/// `delta = 2 pi (fract(t + 0.5) - 0.5)`. In f64 this changes nothing
/// (a test checks it against the unreduced textbook formula); in f32 it
/// keeps `sin` and `cos` in [-pi, pi], where WGSL bounds their error. f32's
/// resolution of `t` itself (6e-8 of it) remains: about 3e-3 rad of phase
/// for a 1e6 nm film, 3e-6 rad for a 1000 nm one.
///
/// Thickness 0 is the bare substrate, [`crate::optics::fresnel_dielectric`]`(cos_i,
/// 1, n_substrate)`; a quarter-wave film at normal incidence gives
/// `((n_film^2 - n_substrate) / (n_film^2 + n_substrate))^2`.
pub fn thin_film_reflectance(cos_i: f64, thickness_nm: f64, n_film: f64, n_substrate: f64, lambda_nm: f64) -> f64 {
    let c = if cos_i.is_nan() { 0.0 } else { cos_i.clamp(0.0, 1.0) };
    if c < THIN_FILM_GRAZING_COS {
        return 1.0;
    }
    let (n2, n3) = (thin_film_clamp_index(n_film), thin_film_clamp_index(n_substrate));
    let d = thin_film_clamp_thickness(thickness_nm);
    let lambda = if lambda_nm > 1.0 { lambda_nm } else { 1.0 };
    let (n2s, n3s) = (n2 * n2, n3 * n3);
    let q2 = ((n2 - 1.0) * (n2 + 1.0) + c * c).sqrt();
    let q3 = ((n3 - 1.0) * (n3 + 1.0) + c * c).sqrt();
    let t = 2.0 * d * q2 / lambda;
    let u = t + 0.5;
    let delta = TAU * ((u - u.floor()) - 0.5);
    let (sin_delta, cos_delta) = delta.sin_cos();
    let s = thin_film_airy((c - q2) / (c + q2), (q2 - q3) / (q2 + q3), cos_delta, sin_delta);
    let p = thin_film_airy(
        (n2s * c - q2) / (n2s * c + q2),
        (n3s * q2 - n2s * q3) / (n3s * q2 + n2s * q3),
        cos_delta,
        sin_delta,
    );
    (0.5 * (s + p)).clamp(0.0, 1.0)
}

/// The film's colour by the cheap method: the reflectance at one wavelength
/// per channel, [`THIN_FILM_RGB_WAVELENGTHS_NM`] (650, 510, 475 nm), used
/// directly as linear RGB.
///
/// A perfect reflector gives (1, 1, 1), as with [`thin_film_spectral`], so
/// the two are comparable; they agree for thin films, whose spectra are
/// smooth, and diverge for thick ones, where three samples alias the fast
/// oscillation of the spectrum into false colours while the eye (and the
/// spectral sum) averages it towards grey.
pub fn thin_film_rgb(cos_i: f64, thickness_nm: f64, n_film: f64, n_substrate: f64) -> DVec3 {
    let [r, g, b] =
        THIN_FILM_RGB_WAVELENGTHS_NM.map(|l| thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, l));
    DVec3::new(r, g, b)
}

/// The film's colour from its spectrum: the reflectance at `n_samples`
/// wavelengths over 380 to 780 nm (midpoint rule, [`spectral_wavelength`]),
/// weighted by the CIE matching functions into XYZ and converted to linear
/// sRGB with the normalisation of [`crate::optics::spectrum_to_rgb`] (a perfect
/// reflector gives (1, 1, 1)).
///
/// `n_samples` is clamped to [1, [`THIN_FILM_MAX_SAMPLES`]], as the WGSL
/// loop is; for a denser reference, sample [`thin_film_reflectance`]
/// yourself and call [`crate::optics::spectrum_to_rgb`].
pub fn thin_film_spectral(cos_i: f64, thickness_nm: f64, n_film: f64, n_substrate: f64, n_samples: u32) -> DVec3 {
    let n = n_samples.clamp(1, THIN_FILM_MAX_SAMPLES);
    let (mut xyz, mut white) = (DVec3::ZERO, DVec3::ZERO);
    for k in 0..n {
        let lambda = spectral_wavelength(k, n);
        let cmf = cie_cmf(lambda);
        xyz += thin_film_reflectance(cos_i, thickness_nm, n_film, n_substrate, lambda) * cmf;
        white += cmf;
    }
    xyz_to_srgb_white_balanced(xyz, white)
}

/// The lookup texture of the original real-time method, `width` texels of
/// RGBA (a = 1): texel `i` holds [`thin_film_spectral`] at *normal
/// incidence* for a film of thickness
/// `p_i = max_view_depth_nm * i / (width - 1)`, so the u axis is the "view
/// depth" from 0 to `max_view_depth_nm` at both end texels' centres.
///
/// The original shades a film of thickness `d` seen at `n.v` by reading the
/// texture at the view depth `d / (n.v)` ([`thin_film_texture_lookup`]).
/// That models the extra path as the slanted length through the film and
/// ignores three things: refraction (the light crosses the film at the
/// refracted angle, not the view angle); the exit offset of the second beam,
/// which makes the true phase difference `4 pi n_film d cos_t / lambda`
/// shrink towards grazing where `d / (n.v)` grows, so the fringes move the
/// wrong way; and the change of the Fresnel amplitudes with angle (the
/// texture holds normal incidence's). `max_view_depth_nm` is clamped to
/// [0, [`THIN_FILM_MAX_THICKNESS_NM`]], `n_samples` as in
/// [`thin_film_spectral`].
pub fn fringe_texture(
    width: usize,
    max_view_depth_nm: f64,
    n_film: f64,
    n_substrate: f64,
    n_samples: u32,
) -> Vec<[f32; 4]> {
    let max_depth = thin_film_clamp_thickness(max_view_depth_nm);
    let last = width.saturating_sub(1).max(1) as f64;
    (0..width)
        .map(|i| {
            let rgb = thin_film_spectral(1.0, max_depth * i as f64 / last, n_film, n_substrate, n_samples);
            [rgb.x as f32, rgb.y as f32, rgb.z as f32, 1.0]
        })
        .collect()
}

/// The smallest `n.v` and `max_view_depth_nm` [`thin_film_texture_lookup`]
/// divides by.
pub const THIN_FILM_LOOKUP_EPSILON: f64 = 1e-6;

/// Reads a [`fringe_texture`] the way the original shader does: at the view
/// depth `thickness_nm / n_dot_v`, interpolating linearly between the two
/// nearest texels and clamping at both ends (as a linear, clamp-to-edge
/// sampler does), through `texture` (a one-row [`crate::Lut2d`]).
///
/// `n_dot_v` is clamped to [1e-6, 1], `max_view_depth_nm` raised to 1e-6,
/// the thickness clamped as in [`thin_film_reflectance`]. The WGSL twin
/// samples the texture (which must be width x 1, and filterable: upload it
/// as `Rgba16Float`, or `Rgba32Float` with the float32-filterable feature)
/// with `textureSampleLevel`; hardware filtering uses fixed-point weights
/// (typically 8 fractional bits), so it matches this function to about
/// 1/256 of the difference between neighbouring texels.
pub fn thin_film_texture_lookup(
    texture: &dyn TextureSampler,
    thickness_nm: f64,
    n_dot_v: f64,
    max_view_depth_nm: f64,
) -> DVec3 {
    let w = texture.dimensions().0 as f64;
    let last = (w - 1.0).max(0.0);
    let d = thin_film_clamp_thickness(thickness_nm);
    let nv = if n_dot_v > THIN_FILM_LOOKUP_EPSILON { n_dot_v.min(1.0) } else { THIN_FILM_LOOKUP_EPSILON };
    let max_depth =
        if max_view_depth_nm > THIN_FILM_LOOKUP_EPSILON { max_view_depth_nm } else { THIN_FILM_LOOKUP_EPSILON };
    let x = (d / (nv * max_depth) * last).clamp(0.0, last);
    texture.sample(DVec2::new((x + 0.5) / w.max(1.0), 0.5)).truncate()
}
