//! Glass by environment mapping (9.d3d.fresnel): reflection and refraction
//! of the cube map mixed by Fresnel, exact or Schlick's; twin of
//! `glass.wgsl`.
//!
//! Parameters: [`GlassParams`], the index of refraction and the Fresnel
//! term. `material.color` tints the refracted light (white is clear glass).
//!
//! One interface only: the refracted ray looks the environment up directly,
//! as if the glass filled the half-space behind the surface. The back face
//! is not traced, so a glass sphere here does not turn the world upside down
//! as a real ball lens does; lucent-reference's `Surface::Dielectric` traces
//! both faces. Everything is in the eye frame and turned to the world frame
//! for the lookups ([`crate::environment_direction`]).

use crate::wgsl::Part;
use crate::{
    CubeSampler, EnvironmentFrame, Lights, Material, ModelDef, ModelParams, Slots, bounce, environment_sample,
    optics::{fresnel_dielectric, fresnel_schlick, refract_dir},
    safe_normalize,
};
use glam::DVec3;

/// The glass model, registered as [`crate::Model::GLASS`].
pub(crate) static GLASS: ModelDef = ModelDef::new(
    "Glass",
    "glass(s.normal, s.position, m, environment_texture, environment_sampler)",
    &[Part::Glass],
    |s, m, l, t| glass(s.normal, s.position, m, l, t.environment),
)
.reading_environment();

/// The Fresnel term of [`glass`]; the codes are `glass.wgsl`'s constants of
/// the same names (`GLASS_EXACT`, `GLASS_SCHLICK`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum GlassFresnel {
    /// The exact unpolarised reflectance ([`crate::optics::fresnel_dielectric`]).
    #[default]
    Exact = 0,
    /// Schlick's approximation ([`crate::optics::fresnel_schlick`]).
    Schlick = 1,
}

/// [`glass`]'s parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlassParams {
    /// The glass's index of refraction (the viewer is in air, index 1; 1.5
    /// is window glass, 1.33 water), clamped to [[`GLASS_MIN_IOR`],
    /// [`GLASS_MAX_IOR`]] when shading.
    pub ior: f64,
    /// Which Fresnel term mixes reflection and refraction.
    pub fresnel: GlassFresnel,
}

/// Slots: `params.x` the index, `options.x` the Fresnel code (any code
/// but Schlick's is exact, as in `glass.wgsl`).
impl ModelParams for GlassParams {
    fn to_slots(self) -> Slots {
        Slots { codes: [self.fresnel as u32, 0, 0, 0], ..Slots::real(self.ior) }
    }
    fn from_slots(slots: &Slots) -> Self {
        let fresnel =
            if slots.codes[0] == GlassFresnel::Schlick as u32 { GlassFresnel::Schlick } else { GlassFresnel::Exact };
        Self { ior: slots.reals.x, fresnel }
    }
}
/// The smallest index [`glass`] uses (smaller ones, zero and negative
/// included, are raised to it, so that `1 / ior` stays finite).
pub const GLASS_MIN_IOR: f64 = 1e-3;
/// The largest index [`glass`] uses.
pub const GLASS_MAX_IOR: f64 = 1e3;

/// The reflectance of glass of index `ior` seen from air at `cos_i`, by
/// the Fresnel term `method`.
pub fn glass_fresnel(cos_i: f64, ior: f64, method: GlassFresnel) -> f64 {
    if method == GlassFresnel::Schlick { fresnel_schlick(cos_i, 1.0, ior) } else { fresnel_dielectric(cos_i, 1.0, ior) }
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
/// with [`GlassFresnel::Schlick`] an index-1 sphere keeps a reflecting rim.
pub fn glass(normal: DVec3, position: DVec3, material: &Material, lights: &Lights, env: &dyn CubeSampler) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let p: GlassParams = material.params();
    let ior = p.ior.clamp(GLASS_MIN_IOR, GLASS_MAX_IOR);
    let f = glass_fresnel(n.dot(v).max(0.0), ior, p.fresnel);
    let reflected = environment_sample(env, bounce(v, n), lights, EnvironmentFrame::World);
    let transmitted = match refract_dir(-v, n, 1.0 / ior) {
        Some(t) => material.color * environment_sample(env, t, lights, EnvironmentFrame::World),
        None => DVec3::ZERO,
    };
    f * reflected + (1.0 - f) * transmitted
}

impl Material {
    /// Glass of index `ior`, tinted by `tint`, with the Fresnel term
    /// `fresnel`.
    pub fn glass(tint: DVec3, ior: f64, fresnel: GlassFresnel) -> Result<Self, crate::LightError> {
        Material::new(tint, DVec3::ZERO, 1.0)?.with(GlassParams { ior, fresnel })
    }
}
