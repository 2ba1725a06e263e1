//! A textured shiny surface, with the specular term added before or after
//! the texture (9.ogl.separatespecular); twin of `textured.wgsl`.
//!
//! Old fixed-function GL lit a vertex first and multiplied the texture in
//! afterwards, so a highlight on a dark texel came out dark and tinted:
//! `texture * (ambient + diffuse + specular)`. GL 1.2's separate specular
//! colour adds the highlight after texturing, so it stays the light's
//! colour: `texture * (ambient + diffuse) + specular`. `options[0]` picks:
//! 0 for the single sum, 1 for separate specular.

use crate::{Lights, Material, TextureSampler, lambert, phong, safe_normalize};
use glam::{DVec2, DVec3, DVec4, Vec4Swizzles};

/// `options[0]` value of the single-sum version.
pub const SINGLE_SUM: u32 = 0;
/// `options[0]` value of the separate-specular version.
pub const SEPARATE_SPECULAR: u32 = 1;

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
    if material.options[0] == SEPARATE_SPECULAR { texel * diffuse + specular } else { texel * (diffuse + specular) }
}
