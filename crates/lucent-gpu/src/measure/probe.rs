//! Evaluating a lighting model's WGSL on the GPU for arbitrary inputs.

use crate::shader::compose;
use crate::texture::{MaterialTextures, TextureSlot};
use crate::{GpuContext, GpuError, GpuTexture, WgslProbe};
use bytemuck::{Pod, Zeroable};
use lucent_light::{GpuLights, GpuMaterial, Model, ModelInput};

/// The compute entry point that evaluates a model on arbitrary inputs.
pub const PROBE: &str = include_str!("probe.wgsl");

/// WGSL `Surface` of lucent-light's `common.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuSurface {
    /// Eye-space position; w is padding.
    pub position: [f32; 4],
    /// Eye-space normal (any length, even zero); w is padding.
    pub normal: [f32; 4],
    /// Eye-space tangent and handedness.
    pub tangent: [f32; 4],
    /// Texture coordinates; zw are padding.
    pub uv: [f32; 4],
    /// d(uv)/dx in xy, d(uv)/dy in zw.
    pub uv_grad: [f32; 4],
}

/// One input of [`evaluate_model`]; WGSL `Sample` of `probe.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct ModelSample {
    /// The point.
    pub surface: GpuSurface,
    /// The material.
    pub material: GpuMaterial,
    /// The lights.
    pub lights: GpuLights,
}

impl From<&ModelInput> for ModelSample {
    fn from(i: &ModelInput) -> Self {
        let s = &i.surface;
        Self {
            surface: GpuSurface {
                position: s.position.as_vec3().extend(1.0).to_array(),
                normal: s.normal.as_vec3().extend(0.0).to_array(),
                tangent: s.tangent.as_vec4().to_array(),
                uv: [s.uv.x as f32, s.uv.y as f32, 0.0, 0.0],
                uv_grad: s.uv_grad.as_vec4().to_array(),
            },
            material: GpuMaterial::from(&i.material),
            lights: GpuLights::from(&i.lights),
        }
    }
}

/// Runs `model`'s WGSL on every sample in a compute pass and returns its
/// RGB results (alpha is 1).
///
/// This is how the GPU twin of each CPU reference is tested: the same
/// inputs go through both, and nothing but the model itself sits between
/// them (no rasterisation, no interpolation, no 8-bit rounding).
///
/// Models that read a texture read the one given for its slot in
/// `textures` (white, flat and a white cube by default).
pub fn evaluate_model(
    ctx: &GpuContext,
    model: Model,
    samples: &[ModelSample],
    textures: &[(TextureSlot, &GpuTexture)],
) -> Result<Vec<[f32; 4]>, GpuError> {
    if samples.is_empty() {
        return Ok(Vec::new());
    }
    let mut bound = MaterialTextures::defaults(ctx);
    for (slot, texture) in textures {
        bound.set(*slot, texture);
    }
    let what = format!("the probe pipeline for the {model:?} model");
    let probe = WgslProbe::with_bindings(
        ctx,
        &what,
        &compose(model, PROBE),
        samples,
        &MaterialTextures::BINDING_TYPES,
        &bound.resources(),
    )?;
    probe.run(ctx, None)
}
