//! Chromatic dispersion by environment mapping (9.ogl.glsldispersion):
//! refraction with a different index per wavelength, for three wavelengths
//! (one per channel, as the original) or N sampled wavelengths weighted by
//! the CIE colour-matching functions, mixed with the reflection by the
//! original's Fresnel term; twin of `dispersion.wgsl`.
//!
//! # Parameters and units
//!
//! [`DispersionParams`]:
//!
//! - `eta`: the original's `etaRatio`, per channel, in its units: the
//!   ratio `eta = n_outside / n_inside` that GLSL's `refract(I, N, eta)`
//!   takes, for red, green and blue. The glass's index is `1 / eta`; the
//!   original's 0.65, 0.67 and 0.69 are indices 1.538, 1.493 and 1.449. (Note
//!   that these bend red the most and blue the least, the reverse of real
//!   glass, whose index falls with wavelength, and about ten times as much:
//!   crown glass has 1.514 at 656 nm and 1.522 at 486 nm, ratios 0.660 and
//!   0.657.) Each is clamped to [[`DISPERSION_MIN_ETA`],
//!   [`DISPERSION_MAX_ETA`]]; above 1 the glass is less dense than the air
//!   and reflects totally beyond its critical angle.
//! - `fresnel_power`: the original's Fresnel power `p`: the reflection is mixed
//!   in by `F = (1 - n.v)^p` (clamped to [0, 1]; `p` below 0 counts as 0,
//!   which reflects everything).
//! - `method`: [`DispersionMethod::Rgb`] (three wavelengths, one per channel:
//!   channel `c` of the refracted colour is channel `c` of the environment
//!   seen along the ray refracted with `eta_c`) or
//!   [`DispersionMethod::Spectral`], with its wavelength count clamped to
//!   [1, [`DISPERSION_MAX_SAMPLES`]].
//! - `material.color` tints the refracted light.
//!
//! # The spectral method
//!
//! The three ratios are taken as samples of a Cauchy index
//! `n(lambda) = A + B / lambda^2` (lambda in micrometres) at the channel
//! wavelengths [`DISPERSION_RGB_WAVELENGTHS_NM`] (650, 510 and 475 nm, the
//! thin film's), fitted by least squares in `1 / lambda^2`
//! ([`dispersion_cauchy`]). N wavelengths spread over 380 to 780 nm
//! ([`crate::optics::spectral_wavelength`]) each refract with `eta = 1 / n(lambda)`
//! and look the environment up; lookup `k` is weighted by the colour of its
//! wavelength, the CIE 1931 functions normalised so that the weights of all
//! N sum to white (1, 1, 1) ([`crate::optics::xyz_to_srgb_white_balanced`]). So an
//! achromatic environment stays achromatic for every N, and the colour of a
//! lookup is carried channel by channel: channel `c` of the result is
//! channel `c` of `sum_k w_k env_k`. Weights of saturated wavelengths are
//! outside the sRGB gamut and can make a channel negative in front of a
//! coloured environment; the result is clamped at 0.
//!
//! One interface, as [`crate::glass`]: the refracted rays look the
//! environment up directly and the back face is not traced.

use crate::wgsl::Part;
use crate::{
    CubeSampler, EnvironmentFrame, Lights, Material, ModelDef, ModelParams, Slots, bounce, environment_sample,
    optics::{cie_cmf, refract_dir, spectral_wavelength, xyz_to_srgb_white_balanced},
    safe_normalize, safe_pow,
};
use glam::{DVec2, DVec3};

/// The dispersion model, registered as [`crate::Model::DISPERSION`].
pub(crate) static DISPERSION: ModelDef = ModelDef::new(
    "Dispersion",
    "dispersion(s.normal, s.position, m, environment_texture, environment_sampler)",
    &[Part::Dispersion],
    |s, m, l, t| dispersion(s.normal, s.position, m, l, t.environment),
)
.reading_environment();

/// How [`dispersion`] spreads the light over wavelengths.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum DispersionMethod {
    /// One wavelength per channel (the original); `dispersion.wgsl`'s
    /// `DISPERSION_RGB`.
    #[default]
    Rgb,
    /// N wavelengths weighted by the CIE functions; `DISPERSION_SPECTRAL`.
    Spectral {
        /// How many, clamped to [1, [`DISPERSION_MAX_SAMPLES`]] when shading.
        wavelengths: u32,
    },
}

/// `options.x` of the one-wavelength-per-channel method, as in
/// `dispersion.wgsl`.
const DISPERSION_RGB: u32 = 0;
/// `options.x` of the spectral method, as in `dispersion.wgsl`.
const DISPERSION_SPECTRAL: u32 = 1;

/// [`dispersion`]'s parameters (see the module documentation for units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DispersionParams {
    /// `n_outside / n_inside` per channel, the original's `etaRatio`.
    pub eta: DVec3,
    /// The power `p` of the Fresnel mix `(1 - n.v)^p`.
    pub fresnel_power: f64,
    /// One wavelength per channel or N.
    pub method: DispersionMethod,
}

/// Slots: `params.xyz` the ratios, `params.w` the Fresnel power,
/// `options.x` the method's code (any but the spectral one is RGB, as in
/// `dispersion.wgsl`), `options.y` the spectral method's wavelengths.
impl ModelParams for DispersionParams {
    fn to_slots(self) -> Slots {
        let codes = match self.method {
            DispersionMethod::Rgb => [DISPERSION_RGB, 0, 0, 0],
            DispersionMethod::Spectral { wavelengths } => [DISPERSION_SPECTRAL, wavelengths, 0, 0],
        };
        Slots { reals: self.eta.extend(self.fresnel_power), codes }
    }
    fn from_slots(slots: &Slots) -> Self {
        let method = if slots.codes[0] == DISPERSION_SPECTRAL {
            DispersionMethod::Spectral { wavelengths: slots.codes[1] }
        } else {
            DispersionMethod::Rgb
        };
        Self { eta: slots.reals.truncate(), fresnel_power: slots.reals.w, method }
    }
}
/// The most wavelengths the spectral method samples.
pub const DISPERSION_MAX_SAMPLES: u32 = 128;
/// The wavelengths, in nm, that the red, green and blue ratios belong to.
pub const DISPERSION_RGB_WAVELENGTHS_NM: [f64; 3] = crate::optics::THIN_FILM_RGB_WAVELENGTHS_NM;
/// The smallest ratio `n_outside / n_inside` used (smaller ones, zero and
/// negative included, are raised to it).
pub const DISPERSION_MIN_ETA: f64 = 1e-3;
/// The largest ratio used.
pub const DISPERSION_MAX_ETA: f64 = 1e3;

/// The Cauchy coefficients `(A, B)` of `n(lambda) = A + B / lambda^2`
/// (lambda in micrometres, so B is in µm²) fitted by least squares to the
/// indices `1 / eta` of the three channel ratios at
/// [`DISPERSION_RGB_WAVELENGTHS_NM`]. Three equal ratios give `B = 0`.
pub fn dispersion_cauchy(eta: DVec3) -> DVec2 {
    let e = eta.clamp(DVec3::splat(DISPERSION_MIN_ETA), DVec3::splat(DISPERSION_MAX_ETA));
    let n = DVec3::ONE / e;
    let [lr, lg, lb] = DISPERSION_RGB_WAVELENGTHS_NM.map(|l| 1e6 / (l * l));
    let x = DVec3::new(lr, lg, lb);
    let (mx, mn) = (x.element_sum() / 3.0, n.element_sum() / 3.0);
    let dx = x - mx;
    let b = dx.dot(n - mn) / dx.dot(dx);
    DVec2::new(mn - b * mx, b)
}

/// The ratio `n_outside / n_inside` at `lambda_nm` of the Cauchy index
/// `cauchy` ([`dispersion_cauchy`]), clamped like the ratios themselves.
pub fn dispersion_eta(lambda_nm: f64, cauchy: DVec2) -> f64 {
    let l = lambda_nm.max(1.0) * 1e-3;
    let n = cauchy.x + cauchy.y / (l * l);
    (1.0 / n.max(1.0 / DISPERSION_MAX_ETA)).clamp(DISPERSION_MIN_ETA, DISPERSION_MAX_ETA)
}

/// The eye-space direction of the view ray `-v` refracted with `eta` at
/// `n`, or the reflected one, `B(v)`, under total internal reflection.
fn dispersion_ray(v: DVec3, n: DVec3, eta: f64) -> DVec3 {
    refract_dir(-v, n, eta).unwrap_or_else(|| bounce(v, n))
}

/// The refracted colour by the material's method (see the module
/// documentation), before the tint and the Fresnel mix.
pub fn dispersion_refracted(v: DVec3, n: DVec3, material: &Material, lights: &Lights, env: &dyn CubeSampler) -> DVec3 {
    let p: DispersionParams = material.params();
    let eta = p.eta.clamp(DVec3::splat(DISPERSION_MIN_ETA), DVec3::splat(DISPERSION_MAX_ETA));
    let DispersionMethod::Spectral { wavelengths } = p.method else {
        let r = environment_sample(env, dispersion_ray(v, n, eta.x), lights, EnvironmentFrame::World).x;
        let g = environment_sample(env, dispersion_ray(v, n, eta.y), lights, EnvironmentFrame::World).y;
        let b = environment_sample(env, dispersion_ray(v, n, eta.z), lights, EnvironmentFrame::World).z;
        return DVec3::new(r, g, b);
    };
    let count = wavelengths.clamp(1, DISPERSION_MAX_SAMPLES);
    let cauchy = dispersion_cauchy(eta);
    // XYZ of each environment channel's spectrum, and of white.
    let (mut xr, mut xg, mut xb, mut white) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
    for k in 0..count {
        let lambda = spectral_wavelength(k, count);
        let cmf = cie_cmf(lambda);
        let c = environment_sample(
            env,
            dispersion_ray(v, n, dispersion_eta(lambda, cauchy)),
            lights,
            EnvironmentFrame::World,
        );
        xr += c.x * cmf;
        xg += c.y * cmf;
        xb += c.z * cmf;
        white += cmf;
    }
    let rgb = DVec3::new(
        xyz_to_srgb_white_balanced(xr, white).x,
        xyz_to_srgb_white_balanced(xg, white).y,
        xyz_to_srgb_white_balanced(xb, white).z,
    );
    rgb.max(DVec3::ZERO)
}

/// `mix(color * refracted, env(B(v)), F)` with `F = (1 - n.v)^p`: the
/// original's chromatic dispersion (see the module documentation for the
/// slots, the units and the two methods).
pub fn dispersion(
    normal: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    env: &dyn CubeSampler,
) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let cos = n.dot(v).clamp(0.0, 1.0);
    let power = material.params::<DispersionParams>().fresnel_power;
    let f = safe_pow(1.0 - cos, power.max(0.0)).clamp(0.0, 1.0);
    let reflected = environment_sample(env, bounce(v, n), lights, EnvironmentFrame::World);
    let refracted = material.color * dispersion_refracted(v, n, material, lights, env);
    refracted * (1.0 - f) + reflected * f
}

impl Material {
    /// Dispersive glass with the refracted light tinted by `tint`.
    pub fn dispersion(tint: DVec3, params: DispersionParams) -> Result<Self, crate::LightError> {
        Material::new(tint, DVec3::ZERO, 1.0)?.with(params)
    }
}
