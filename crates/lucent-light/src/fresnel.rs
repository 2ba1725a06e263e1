//! Fresnel reflectance of smooth dielectrics (exact and Schlick's) and
//! Snell refraction; twin of `fresnel.wgsl`.
//!
//! Every function takes the cosine of the angle of incidence and the two
//! refractive indices: `eta_i` on the side the light comes from, `eta_t` on
//! the side it goes into. Light going from glass into air is
//! `(cos_i, 1.5, 1.0)`. Only the ratio of the indices matters; both are
//! divided by the larger one first, so no product of them can overflow.
//!
//! The numeric guards, the same in both languages:
//! - `cos_i` is clamped to [0, 1] (orient it towards the incident side
//!   first; a negative cosine is grazing, not "from the other side");
//! - below [`FRESNEL_GRAZING_COS`] the light is grazing and the reflectance
//!   is 1, the limit of every mismatched pair of indices. Exactly at
//!   `cos_i = 0` the formulas are 0/0 for equal indices, and below about
//!   1e-19 the squares they need underflow in f32;
//! - an index that is not positive and finite (no physical medium has one),
//!   or a ratio of indices beyond 1 / [`FRESNEL_MIN_INDEX_RATIO`], reflects
//!   everything: 1, rather than NaN. (The true reflectance at a ratio of
//!   1e6 is 1 - 4e-6.)

use glam::{DVec2, DVec3};

/// Cosines below this are grazing: every reflectance is 1 there.
///
/// The same constant is in `fresnel.wgsl`. It keeps every product in the
/// formulas above f32's smallest normal number.
pub const FRESNEL_GRAZING_COS: f64 = 1e-18;

/// Index ratios below this (or above its inverse) reflect everything.
pub const FRESNEL_MIN_INDEX_RATIO: f64 = 1e-6;

/// The indices divided by the larger of them, or `None` where the guards
/// above make the reflectance 1 (the WGSL twin returns `vec3(a, b, ok)`).
fn fresnel_scaled_indices(eta_i: f64, eta_t: f64) -> Option<(f64, f64)> {
    let valid = |e: f64| e.is_finite() && e > 0.0;
    if !(valid(eta_i) && valid(eta_t)) {
        return None;
    }
    let m = eta_i.max(eta_t);
    let (a, b) = (eta_i / m, eta_t / m);
    if a.min(b) < FRESNEL_MIN_INDEX_RATIO { None } else { Some((a, b)) }
}

fn clamp_cos(cos_i: f64) -> f64 {
    if cos_i.is_nan() { 0.0 } else { cos_i.clamp(0.0, 1.0) }
}

/// The s- and p-polarised reflectances `(R_s, R_p)` of Fresnel's equations.
///
/// With `a = eta_i / m`, `b = eta_t / m` (`m` the larger index) and
/// `q = eta_t cos_t / m = sqrt(b^2 - a^2 + a^2 cos_i^2)`:
///
/// ```text
/// r_s = (a cos_i - q) / (a cos_i + q)        r_p = (b^2 cos_i - a q) / (b^2 cos_i + a q)
/// ```
///
/// which are the textbook `(n_i cos_i - n_t cos_t) / (n_i cos_i + n_t cos_t)`
/// and `(n_t cos_i - n_i cos_t) / (n_t cos_i + n_i cos_t)`, written without
/// `sin_t` so that nothing cancels near grazing. `q^2 <= 0` is total
/// internal reflection (or the critical angle): `(1, 1)`. `R_p` is 0 at
/// Brewster's angle, `tan(theta) = eta_t / eta_i`.
pub fn fresnel_polarized(cos_i: f64, eta_i: f64, eta_t: f64) -> DVec2 {
    let c = clamp_cos(cos_i);
    let Some((a, b)) = fresnel_scaled_indices(eta_i, eta_t) else { return DVec2::ONE };
    if c < FRESNEL_GRAZING_COS {
        return DVec2::ONE;
    }
    let k = (b - a) * (b + a) + a * a * c * c;
    if k <= 0.0 {
        return DVec2::ONE;
    }
    let q = k.sqrt();
    let rs = (a * c - q) / (a * c + q);
    let rp = (b * b * c - a * q) / (b * b * c + a * q);
    DVec2::new(rs * rs, rp * rp)
}

/// Reflectance of unpolarised light: the mean of [`fresnel_polarized`]'s
/// `R_s` and `R_p`, in [0, 1]; 1 under total internal reflection and at
/// grazing incidence.
///
/// ```
/// use lucent_light::optics::fresnel_dielectric;
/// assert!((fresnel_dielectric(1.0, 1.0, 1.5) - 0.04).abs() < 1e-12); // glass, head on
/// assert_eq!(fresnel_dielectric(0.0, 1.0, 1.5), 1.0); // grazing
/// assert_eq!(fresnel_dielectric(0.5, 1.5, 1.0), 1.0); // 60 degrees inside glass: total internal reflection
/// ```
pub fn fresnel_dielectric(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let r = fresnel_polarized(cos_i, eta_i, eta_t);
    (0.5 * (r.x + r.y)).clamp(0.0, 1.0)
}

/// Schlick's approximation, `R0 + (1 - R0) (1 - cos)^5` with
/// `R0 = ((eta_i - eta_t) / (eta_i + eta_t))^2`, in the variant that is right
/// on both sides of the boundary.
///
/// Schlick's `cos` is the cosine on the *less dense* side. Going into the
/// denser medium that is `cos_i`; coming out of it (`eta_i > eta_t`) it is
/// the cosine of the transmitted ray, `cos_t`, and past the critical angle
/// (where there is no transmitted ray) the result is 1. So, like the exact
/// reflectance, it is reciprocal: `schlick(cos_t, eta_t, eta_i) =
/// schlick(cos_i, eta_i, eta_t)`. Using `cos_i` inside the dense medium, as
/// a plain `R0 + (1 - R0) (1 - cos_i)^5` does, misses total internal
/// reflection entirely.
///
/// The guards are those of [`fresnel_dielectric`]; `(1 - cos)^5` is
/// multiplied out, not `pow`ed.
pub fn fresnel_schlick(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let c = clamp_cos(cos_i);
    let Some((a, b)) = fresnel_scaled_indices(eta_i, eta_t) else { return 1.0 };
    let r0 = (a - b) / (a + b);
    let r0 = r0 * r0;
    let mut cos_rare = c;
    if a > b {
        let k = (b - a) * (b + a) + a * a * c * c;
        if k <= 0.0 {
            return 1.0;
        }
        cos_rare = (k.sqrt() / b).min(1.0);
    }
    let x = 1.0 - cos_rare;
    let x2 = x * x;
    (r0 + (1.0 - r0) * (x2 * x2 * x)).clamp(0.0, 1.0)
}

/// The refracted direction of `i` through a surface with normal `n`, with
/// `eta = eta_i / eta_t`; `None` under total internal reflection.
///
/// The convention is WGSL's `refract(e1, e2, e3)`: `i` points *towards* the
/// surface and `n` faces the incident side (`dot(i, n) <= 0`); neither is
/// flipped. Both are normalised first ([`crate::safe_normalize`]), so that
/// interpolated normals of any length work; a zero `i` or `n`, or an `eta`
/// that is not positive and finite, gives `None`.
///
/// For unit `i` and `n` this is WGSL's formula
///
/// ```text
/// k = 1 - eta^2 (1 - dot(n, i)^2);    k < 0: TIR;    else  eta i - (eta dot(n, i) + sqrt(k)) n
/// ```
///
/// rearranged so that `eta` only ever multiplies the tangential part
/// `t = i - dot(n, i) n`: `k = 1 - (eta |t|)^2` and the result is
/// `eta t - sqrt(k) n`, which is unit length and cannot overflow for any
/// finite `eta` (`eta^2` could).
pub fn refract_dir(i: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let (e1, e2) = (crate::safe_normalize(i), crate::safe_normalize(n));
    if e1 == DVec3::ZERO || e2 == DVec3::ZERO || !(eta.is_finite() && eta > 0.0) {
        return None;
    }
    let d = e2.dot(e1);
    let t = e1 - d * e2;
    let s = eta * t.length();
    let k = 1.0 - s * s;
    if k < 0.0 {
        return None;
    }
    Some(eta * t - k.sqrt() * e2)
}
