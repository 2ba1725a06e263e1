//! The lecture's simplest texturing: a texture glued on by per-vertex
//! texture coordinates and sent straight to the framebuffer; twin of
//! `unlit.wgsl`.

use crate::ModelDef;
use crate::wgsl::Part;
use crate::{Material, TextureSampler};
use glam::{DVec2, DVec3, DVec4, Vec4Swizzles};

/// The Unlit model, registered as [`crate::Model::UNLIT`].
pub(crate) static UNLIT: ModelDef = ModelDef::new(
    "Unlit",
    "unlit(s.uv, s.uv_grad, m, material_texture, material_sampler)",
    &[Part::Unlit],
    |s, m, _, t| unlit(s.uv, s.uv_grad, m, t.albedo),
)
.reading_texture();

/// `color * texture(uv).rgb`, with no lighting at all: the lecture's "we
/// just fetch r,g,b values from the texture and send them directly to the
/// framebuffer". The texture is read at the mip level `uv_grad` (d uv / dx in
/// xy, d uv / dy in zw) selects; `material.color` tints it (white leaves the
/// texel as it is).
///
/// The texel is in linear light (an sRGB albedo is decoded by the sampler),
/// and the target encodes it back, so a texel is shown as it was authored.
pub fn unlit(uv: DVec2, uv_grad: DVec4, material: &Material, albedo: &dyn TextureSampler) -> DVec3 {
    material.color * albedo.sample_grad(uv, uv_grad.xy(), uv_grad.zw()).truncate()
}
