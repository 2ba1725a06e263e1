//! Glass by environment mapping (9.d3d.fresnel): reflection and refraction
//! of the cube map mixed by Fresnel, exact or Schlick's; twin of
//! `glass.wgsl`.
//!
//! Slots: `params.x` the index of refraction of the glass (the viewer is in
//! air, index 1; 1.5 is window glass, 1.33 water), clamped to
//! [[`GLASS_MIN_IOR`], [`GLASS_MAX_IOR`]]; `options[0]` the Fresnel term,
//! [`GLASS_EXACT`] ([`crate::fresnel_dielectric`]) or [`GLASS_SCHLICK`]
//! ([`crate::fresnel_schlick`]). `material.color` tints the refracted light
//! (white is clear glass).
//!
//! One interface only: the refracted ray looks the environment up directly,
//! as if the glass filled the half-space behind the surface. The back face
//! is not traced, so a glass sphere here does not turn the world upside down
//! as a real ball lens does; lucent-reference's `Surface::Dielectric` traces
//! both faces. Everything is in the eye frame and turned to the world frame
//! for the lookups ([`crate::environment_direction`]).

use crate::{
    CubeSampler, ENV_FRAME_WORLD, Lights, Material, bounce, environment_sample, fresnel_dielectric, fresnel_schlick,
    refract_dir, safe_normalize,
};
use glam::{DVec3, DVec4};

/// `options[0]` of [`glass`]: the exact unpolarised Fresnel reflectance.
pub const GLASS_EXACT: u32 = 0;
/// `options[0]` of [`glass`]: Schlick's approximation.
pub const GLASS_SCHLICK: u32 = 1;
/// The smallest index [`glass`] uses (smaller ones, zero and negative
/// included, are raised to it, so that `1 / ior` stays finite).
pub const GLASS_MIN_IOR: f64 = 1e-3;
/// The largest index [`glass`] uses.
pub const GLASS_MAX_IOR: f64 = 1e3;

/// The reflectance of glass of index `ior` seen from air at `cos_i`, by
/// `method` ([`GLASS_EXACT`], or [`GLASS_SCHLICK`]; any other value is exact).
pub fn glass_fresnel(cos_i: f64, ior: f64, method: u32) -> f64 {
    if method == GLASS_SCHLICK { fresnel_schlick(cos_i, 1.0, ior) } else { fresnel_dielectric(cos_i, 1.0, ior) }
}

/// `F env(B(v)) + (1 - F) color env(T)`, where `F` is the Fresnel
/// reflectance at `cos_i = max(n.v, 0)` and `T` the refracted view ray
/// (`refract_dir(-v, n, 1 / ior)`).
///
/// Under total internal reflection (an index below 1, seen beyond its
/// critical angle) there is no `T` and `F` is 1. A normal facing away from
/// the eye (interpolation at a silhouette) is grazing: `F = 1`. At index 1
/// the exact `F` is 0 and `T = -v`: the glass is invisible, the environment
/// straight through. Schlick's `F` is not 0 there but `(1 - cos_i)^5`, so
/// with [`GLASS_SCHLICK`] an index-1 sphere keeps a reflecting rim.
pub fn glass(normal: DVec3, position: DVec3, material: &Material, lights: &Lights, env: &dyn CubeSampler) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let ior = material.params.x.clamp(GLASS_MIN_IOR, GLASS_MAX_IOR);
    let f = glass_fresnel(n.dot(v).max(0.0), ior, material.options[0]);
    let reflected = environment_sample(env, bounce(v, n), lights, ENV_FRAME_WORLD);
    let transmitted = match refract_dir(-v, n, 1.0 / ior) {
        Some(t) => material.color * environment_sample(env, t, lights, ENV_FRAME_WORLD),
        None => DVec3::ZERO,
    };
    f * reflected + (1.0 - f) * transmitted
}

impl Material {
    /// Glass of index `ior`, tinted by `tint`, with the Fresnel term
    /// `method` ([`GLASS_EXACT`] or [`GLASS_SCHLICK`]).
    pub fn glass(tint: DVec3, ior: f64, method: u32) -> Result<Self, crate::LightError> {
        Ok(Material::new(tint, DVec3::ZERO, 1.0)?
            .with_params(DVec4::new(ior, 0.0, 0.0, 0.0))?
            .with_options([method, 0, 0, 0]))
    }
}
