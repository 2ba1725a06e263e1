//! A textured shiny surface, with the specular term added before or after
//! the texture (9.ogl.separatespecular); twin of `textured.wgsl`.
//!
//! Old fixed-function GL lit a vertex first and multiplied the texture in
//! afterwards, so a highlight on a dark texel came out dark and tinted:
//! `texture * (ambient + diffuse + specular)`. GL 1.2's separate specular
//! colour adds the highlight after texturing, so it stays the light's
//! colour: `texture * (ambient + diffuse) + specular`. [`SpecularSum`]
//! picks.

use crate::ModelDef;
use crate::wgsl::Part;
use crate::{Lights, Material, ModelParams, Slots, TextureSampler, lambert, phong, safe_normalize};
use glam::{DVec2, DVec3, DVec4, Vec4Swizzles};

/// The Textured model, registered as [`crate::Model::TEXTURED`].
pub(crate) static TEXTURED: ModelDef = ModelDef::new(
    "Textured",
    "textured(s.normal, s.position, s.uv, s.uv_grad, m, material_texture, material_sampler)",
    &[Part::Textured],
    |s, m, l, t| textured(s.normal, s.position, s.uv, s.uv_grad, m, l, t.albedo),
)
.reading_texture();

/// Where [`textured`] adds the highlight: its one parameter. The codes
/// are `textured.wgsl`'s `SPECULAR_SUM_SINGLE` and `SPECULAR_SUM_SEPARATE`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum SpecularSum {
    /// `texture * (ambient + diffuse + specular)`: old fixed-function GL.
    #[default]
    Single = 0,
    /// `texture * (ambient + diffuse) + specular`: GL 1.2's separate
    /// specular colour.
    Separate = 1,
}

/// Slots: `options.x` the code (1 is separate, anything else the single
/// sum, as in `textured.wgsl`).
impl ModelParams for SpecularSum {
    fn to_slots(self) -> Slots {
        Slots::code(self as u32)
    }
    fn from_slots(slots: &Slots) -> Self {
        if slots.codes[0] == SpecularSum::Separate as u32 { SpecularSum::Separate } else { SpecularSum::Single }
    }
}

/// The textured surface: albedo = `color * texture(uv).rgb`, the texture
/// read at the mip level that `uv_grad` (d uv / dx in xy, d uv / dy in zw)
/// selects, as WGSL's `textureSampleGrad`.
pub fn textured(
    normal: DVec3,
    position: DVec3,
    uv: DVec2,
    uv_grad: DVec4,
    material: &Material,
    lights: &Lights,
    albedo: &dyn TextureSampler,
) -> DVec3 {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let texel = material.color * albedo.sample_grad(uv, uv_grad.xy(), uv_grad.zw()).truncate();
    let mut diffuse = lights.ambient();
    let mut specular = DVec3::ZERO;
    for (light, l) in lights.towards(position) {
        diffuse += light.color * lambert(n, l);
        specular += light.color * phong(n, l, v, material.exponent) * material.specular;
    }
    if material.params::<SpecularSum>() == SpecularSum::Separate {
        texel * diffuse + specular
    } else {
        texel * (diffuse + specular)
    }
}
