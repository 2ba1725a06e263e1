//! The textures the traced models read, as the forward pass binds one set
//! to every object of a demo: the object's texture (albedo, a slide, a
//! lookup table) and its tangent-space normal map.
//!
//! The tracer samples both at level 0, the texels themselves: it has no ray
//! differentials, and needs none to be a ground truth. Jittered samples over
//! a pixel (`RenderSettings::samples_per_pixel`) average the shaded result
//! across the pixel's footprint, which is the integral the GPU's mip chain
//! approximates by averaging the texels first.

use lucent_light::{FLAT_NORMAL, TextureSampler, WHITE};

/// Every object's textures in a trace.
#[derive(Clone, Copy)]
pub struct Textures<'a> {
    /// The object's texture; white where a demo binds none.
    pub albedo: &'a (dyn TextureSampler + Sync),
    /// The object's tangent-space normal map; flat, (0.5, 0.5, 1), where a
    /// demo binds none.
    pub normal: &'a (dyn TextureSampler + Sync),
}

impl Textures<'static> {
    /// What the forward pass binds when a demo binds nothing: white, flat.
    pub const NONE: Textures<'static> = Textures { albedo: &WHITE, normal: &FLAT_NORMAL };
}

impl<'a> Textures<'a> {
    /// `albedo` as every object's texture, with the flat normal map.
    pub fn albedo(albedo: &'a (dyn TextureSampler + Sync)) -> Self {
        Self { albedo, normal: &FLAT_NORMAL }
    }
}
