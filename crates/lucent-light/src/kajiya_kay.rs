//! Kajiya-Kay anisotropy for brushed surfaces (9.d3d.hlslanis), analytic
//! and through a lookup texture; twin of `kajiya_kay.wgsl`.
//!
//! The surface is modelled as tiny cylinders along the tangent `t`. A
//! cylinder reflects light into a cone around its axis, so the highlight
//! is where the view vector lies on the cone of the mirrored light
//! direction. With `l` and `v` both pointing away from the surface (as
//! everywhere in lucent) and `cos_l = t.l`, `cos_v = t.v`:
//!
//! ```text
//! diffuse  = sin(t, l)                              = sqrt(1 - cos_l^2)
//! specular = (sin_l sin_v - cos_l cos_v)^p           = cos(angle(t, v) - angle(-t, l))^p
//! ```
//!
//! This is the issue's `(cos(t,l) cos(t,v) + sin(t,l) sin(t,v))^p` written
//! for the light vector pointing at the light: that form takes `l` as the
//! direction the light travels (towards the surface), `-l` here. lucent
//! uses this form rather than the half-vector variant `sin(t, h)^p`
//! because it is the model Kajiya and Kay derived, and it is a function of
//! (t.l, t.v) only, so a 2D table indexed by those two reproduces it
//! exactly up to resolution: that is the original sample's lookup method,
//! and its error against this analytic form is what its chart measures.
//!
//! `params.x` turns the brushing direction about the normal by that many
//! radians from the mesh's tangent: the original sample's "tangent
//! direction" knob, without touching the mesh.
//!
//! Cylinders have no front or back, so a surface made of them would be lit
//! from behind; both terms are faded in over the first 15 degrees of the
//! light above the surface (`clamp(4 n.l, 0, 1)`), the usual
//! self-shadowing term for brushed metal.

use crate::{
    Lights, Lut2d, Material, ModelParams, Slots, TextureSampler, orthonormal_tangent, safe_normalize, safe_pow,
};

use crate::ModelDef;
use crate::wgsl::Part;
use glam::{DVec2, DVec3};

/// The KajiyaKay model, registered as [`crate::Model::KAJIYA_KAY`].
pub(crate) static KAJIYA_KAY: ModelDef = ModelDef::new(
    "KajiyaKay",
    "kajiya_kay(s.normal, s.tangent.xyz, s.position, m)",
    &[Part::KajiyaKay],
    |s, m, l, _| kajiya_kay(s.normal, s.tangent.truncate(), s.position, m, l),
);

/// The AnisoLut model, registered as [`crate::Model::ANISO_LUT`].
pub(crate) static ANISO_LUT: ModelDef = ModelDef::new(
    "AnisoLut",
    "aniso_lut(s.normal, s.tangent.xyz, s.position, m, material_texture, material_sampler)",
    &[Part::KajiyaKay],
    |s, m, l, t| aniso_lut(s.normal, s.tangent.truncate(), s.position, m, l, t.albedo),
)
.reading_texture();

/// The brushing direction: the mesh tangent made perpendicular to `n`,
/// then turned about `n` by `angle` radians.
pub fn brush_direction(tangent: DVec3, n: DVec3, angle: f64) -> DVec3 {
    let t = orthonormal_tangent(tangent, n);
    if angle == 0.0 {
        return t;
    }
    let (s, c) = angle.sin_cos();
    safe_normalize(c * t + s * n.cross(t))
}

/// `clamp(4 n.l, 0, 1)`: lights below the surface do not light it.
pub fn self_shadow(n: DVec3, l: DVec3) -> f64 {
    (4.0 * n.dot(l)).clamp(0.0, 1.0)
}

/// The two Kajiya-Kay terms (diffuse, specular) from `t.l` and `t.v`.
pub fn kajiya_kay_terms(cos_l: f64, cos_v: f64, exponent: f64) -> DVec2 {
    let sin_l = (1.0 - cos_l * cos_l).max(0.0).sqrt();
    let sin_v = (1.0 - cos_v * cos_v).max(0.0).sqrt();
    DVec2::new(sin_l, safe_pow((sin_l * sin_v - cos_l * cos_v).max(0.0), exponent))
}

/// Analytic Kajiya-Kay: `color * (ambient + sum light * diffuse) + specular * sum light * specular term`.
pub fn kajiya_kay(normal: DVec3, tangent: DVec3, position: DVec3, material: &Material, lights: &Lights) -> DVec3 {
    let n = safe_normalize(normal);
    let t = brush_direction(tangent, n, material.params::<BrushParams>().angle);
    let v = safe_normalize(-position);
    let mut diffuse = lights.ambient();
    let mut specular = DVec3::ZERO;
    for (light, l) in lights.towards(position) {
        let k = kajiya_kay_terms(t.dot(l), t.dot(v), material.exponent) * self_shadow(n, l);
        diffuse += light.color * k.x;
        specular += light.color * k.y;
    }
    material.color * diffuse + material.specular * specular
}

/// Where the lookup method samples its table: `((t.l + 1) / 2, (t.v + 1) / 2)`.
pub fn aniso_lut_uv(cos_l: f64, cos_v: f64) -> DVec2 {
    DVec2::new(cos_l, cos_v) * 0.5 + 0.5
}

/// The lookup table: texel (u, v) holds the terms at `t.l = 2u - 1`,
/// `t.v = 2v - 1` in r (diffuse) and g (specular), with the exponent baked
/// in, so a new exponent needs a new table.
pub fn aniso_lut_table(size: usize, exponent: f64) -> Lut2d {
    Lut2d::from_fn(size, size, |u, v| {
        let k = kajiya_kay_terms(2.0 * u - 1.0, 2.0 * v - 1.0, exponent);
        [k.x as f32, k.y as f32, 0.0, 1.0]
    })
}

/// The lookup method: [`kajiya_kay`] with both terms read from `lut`.
pub fn aniso_lut(
    normal: DVec3,
    tangent: DVec3,
    position: DVec3,
    material: &Material,
    lights: &Lights,
    lut: &dyn TextureSampler,
) -> DVec3 {
    let n = safe_normalize(normal);
    let t = brush_direction(tangent, n, material.params::<BrushParams>().angle);
    let v = safe_normalize(-position);
    let mut diffuse = lights.ambient();
    let mut specular = DVec3::ZERO;
    for (light, l) in lights.towards(position) {
        let k = lut.sample(aniso_lut_uv(t.dot(l), t.dot(v))).truncate().truncate() * self_shadow(n, l);
        diffuse += light.color * k.x;
        specular += light.color * k.y;
    }
    material.color * diffuse + material.specular * specular
}

/// The brushing of [`kajiya_kay`] and [`aniso_lut`]: the angle the strands
/// are turned by from the tangent, in radians about the normal.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BrushParams {
    /// Radians, counter-clockwise about the normal ([`brush_direction`]).
    pub angle: f64,
}

/// Slots: `params.x` the angle (`kajiya_kay.wgsl`).
impl ModelParams for BrushParams {
    fn to_slots(self) -> Slots {
        Slots::real(self.angle)
    }
    fn from_slots(slots: &Slots) -> Self {
        Self { angle: slots.reals.x }
    }
}
