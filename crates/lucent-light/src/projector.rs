//! Projector texture mapping: a slide thrown onto whatever the projector
//! sees, found from the eye-space position alone (no texture coordinates on
//! the mesh); twin of `projector.wgsl`.
//!
//! The divide by w is `lucent_projector::ProjectiveLookup`, so the rule for
//! points behind the projector is written once.

use crate::ModelDef;
use crate::wgsl::Part;
use crate::{Lights, Material, ModelParams, Slots, TextureSampler, diffuse};
use glam::{DVec3, DVec4};
use lucent_projector::ProjectiveLookup;

/// The Projected model, registered as [`crate::Model::PROJECTED`].
pub(crate) static PROJECTED: ModelDef = ModelDef::new(
    "Projected",
    "projected(s.normal, s.position, m, material_texture, material_sampler)",
    &[Part::Projector],
    |s, m, l, t| projected(s.normal, s.position, m, l, t.albedo),
)
.reading_texture();

/// `projective_lookup`'s state (w of its result): the point is behind the
/// projector (or on its centre plane), or there is no projector.
pub const PROJECTION_BEHIND: f64 = 0.0;
/// In front of the projector, off the slide: the border (no slide light).
pub const PROJECTION_OUTSIDE: f64 = 1.0;
/// On the slide.
pub const PROJECTION_INSIDE: f64 = 2.0;

/// The lecture's `texture2DProj` divide on `q = (u w, v w, depth, w)`:
/// `(u, v, depth, state)`. With `reject_behind` off, a point behind the
/// projector (w < 0) is divided anyway, as the lecture's shader does, which
/// is the same as dividing `-q`; w = 0 never divides.
pub fn projective_lookup(q: DVec4, reject_behind: bool) -> DVec4 {
    let q = if !reject_behind && q.w < 0.0 { -q } else { q };
    match ProjectiveLookup::of(q) {
        ProjectiveLookup::Behind => DVec4::new(0.0, 0.0, 0.0, PROJECTION_BEHIND),
        ProjectiveLookup::Outside { uv, depth } => DVec4::new(uv.x, uv.y, depth, PROJECTION_OUTSIDE),
        ProjectiveLookup::Inside { uv, depth } => DVec4::new(uv.x, uv.y, depth, PROJECTION_INSIDE),
    }
}

/// The slide's colour at eye-space `position`: level 0 of `slide` where the
/// point lands on it, black (the border: no light from the slide) elsewhere,
/// behind the projector unless the back-projection is asked for, and
/// without a projector.
pub fn slide_color(position: DVec3, lights: &Lights, slide: &dyn TextureSampler) -> DVec3 {
    let Some(projector) = lights.projector else { return DVec3::ZERO };
    let hit = projective_lookup(projector.eye_to_texture * position.extend(1.0), projector.reject_behind);
    if hit.w == PROJECTION_INSIDE { slide.sample(hit.truncate().truncate()).truncate() } else { DVec3::ZERO }
}

/// A diffuse surface with a slide projected onto it, blended by
/// [`ProjectedParams::blend`].
pub fn projected(
    normal: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    slide: &dyn TextureSampler,
) -> DVec3 {
    let shaded = diffuse(normal, position, material, lights);
    let blend = material.params::<ProjectedParams>().blend.clamp(0.0, 1.0);
    shaded * (1.0 - blend) + slide_color(position, lights, slide) * blend
}

/// [`projected`]'s parameter.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProjectedParams {
    /// Blends the surface's own shading (0) with the slide alone (1, the
    /// lecture's projector shader, whose output is the texel); clamped to
    /// [0, 1] when shading.
    pub blend: f64,
}

/// Slots: `params.x` the blend (`projector.wgsl`).
impl ModelParams for ProjectedParams {
    fn to_slots(self) -> Slots {
        Slots::real(self.blend)
    }
    fn from_slots(slots: &Slots) -> Self {
        Self { blend: slots.reals.x }
    }
}
