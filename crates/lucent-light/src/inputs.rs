//! Shading inputs: everything a model's shade function takes, as one
//! value that the GPU probes turn into their uniform layout.

use crate::{Lights, Material, Model, ModelTextures, SurfacePoint};
use glam::DVec3;

/// Everything a model's shade function takes, but the texture.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInput {
    /// The point: position, normal and tangent of any length (zero
    /// included), texture coordinates.
    pub surface: SurfacePoint,
    /// The material.
    pub material: Material,
    /// The lights.
    pub lights: Lights,
}

impl ModelInput {
    /// The CPU reference of `model` at this input.
    pub fn shade(&self, model: Model, textures: &ModelTextures<'_>) -> DVec3 {
        model.shade(&self.surface, &self.material, &self.lights, textures)
    }
}
