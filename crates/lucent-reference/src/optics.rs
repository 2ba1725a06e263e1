//! Exact Fresnel reflectance and Snell refraction for smooth dielectrics.
//!
//! These live here until a later issue moves Fresnel into lucent-light,
//! where the GPU's approximations (Schlick) will be tested against them.

use glam::DVec3;

/// Reflectance of unpolarised light at a smooth boundary between media of
/// indices `eta_i` (incident side) and `eta_t` (transmitted side).
///
/// `cos_i` is the cosine of the angle of incidence; its magnitude is used
/// and clamped to 1, so the caller need not orient it. The result is the
/// mean of the s- and p-polarised reflectances of Fresnel's equations, 1
/// under total internal reflection, and always in [0, 1]: indices that are
/// not positive and finite (which no physical medium has) reflect
/// everything rather than produce NaN.
///
/// ```
/// use lucent_reference::fresnel_dielectric;
/// assert!((fresnel_dielectric(1.0, 1.0, 1.5) - 0.04).abs() < 1e-12); // glass, head on
/// assert_eq!(fresnel_dielectric(0.0, 1.0, 1.5), 1.0); // grazing
/// assert_eq!(fresnel_dielectric(0.5, 1.5, 1.0), 1.0); // 60 degrees inside glass: total internal reflection
/// ```
pub fn fresnel_dielectric(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let valid = |e: f64| e.is_finite() && e > 0.0;
    if !(valid(eta_i) && valid(eta_t)) || cos_i.is_nan() {
        return 1.0;
    }
    let cos_i = cos_i.abs().min(1.0);
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    let sin_t = eta_i / eta_t * sin_i;
    if sin_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin_t * sin_t).max(0.0).sqrt();
    let parallel = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
    let perpendicular = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
    let r = 0.5 * (parallel * parallel + perpendicular * perpendicular);
    // cos_i = cos_t = 0 only at sin_t = 1, handled above; the clamp is for rounding.
    if r.is_finite() { r.clamp(0.0, 1.0) } else { 1.0 }
}

/// The refracted direction of the unit `incident` direction (pointing
/// *towards* the surface) through the unit normal `n` on the incident side,
/// with `eta = eta_i / eta_t`; `None` under total internal reflection.
///
/// The result is unit length and lies on the far side of the surface.
pub fn refract(incident: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let cos_i = (-incident.dot(n)).clamp(-1.0, 1.0);
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i).max(0.0);
    if sin2_t > 1.0 || !sin2_t.is_finite() {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    Some(eta * incident + (eta * cos_i - cos_t) * n)
}
