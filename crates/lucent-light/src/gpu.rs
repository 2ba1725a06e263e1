//! The uniform layouts of `common.wgsl`, as plain old data for upload.
//!
//! These mirror the WGSL structs byte for byte; a test reflects the WGSL with
//! naga and checks sizes and offsets against these, so the two cannot drift.

use crate::{Light, Lights, MAX_LIGHTS, Material};
use bytemuck::{Pod, Zeroable};

/// WGSL `Light`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuLight {
    /// xyz and w as in [`Light::position`].
    pub position: [f32; 4],
    /// rgb; a is unused.
    pub color: [f32; 4],
}

/// WGSL `Lights`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct GpuLights {
    /// Never read by a shader, and first. lavapipe in Mesa 22.3 compiles a
    /// new copy of a fragment shader that branches on a uniform at every
    /// draw that binds a pipeline or a uniform buffer, and never frees it
    /// (`update_inline_shader_state`), unless inlining leaves the shader
    /// unchanged the first time, when it stops for good. What it inlines is
    /// always the first word of the lowest uniform buffer a branch reads,
    /// whatever the branch reads (an indexing slip in
    /// `lvp_find_inlinable_uniforms`): here, this word.
    pub reserved: [u32; 4],
    /// rgb ambient; a is unused.
    pub ambient: [f32; 4],
    /// Number of valid entries in `items`.
    pub count: u32,
    /// WGSL aligns the array to 16 bytes.
    pub _pad: [u32; 3],
    /// The lights.
    pub items: [GpuLight; MAX_LIGHTS],
    /// Eye -> world rotation; WGSL pads each `mat3x3` column to 16 bytes.
    pub environment: [[f32; 4]; 3],
    /// The eye in the world.
    pub eye_world: [f32; 4],
    /// Parallax box minimum; w = 1 when there is a proxy.
    pub proxy_min: [f32; 4],
    /// Parallax box maximum.
    pub proxy_max: [f32; 4],
    /// Capture point.
    pub probe: [f32; 4],
    /// The slide projector's eye -> texture matrix, column by column.
    pub projector: [[f32; 4]; 4],
    /// x = 1 when there is a projector; y = 1 to reject w <= 0.
    pub projector_flags: [u32; 4],
    /// The shadow light's eye -> map texture matrix.
    pub shadow: [[f32; 4]; 4],
    /// Its inverse.
    pub shadow_inverse: [[f32; 4]; 4],
    /// near, far, texel size, 1 for a perspective lens.
    pub shadow_lens: [f32; 4],
    /// Bias amount, light radius, map size, VSM bleed reduction.
    pub shadow_params: [f32; 4],
    /// x = 1 with a shadow light (2: its cone without the depth test),
    /// y filter, z bias scheme, w kernel.
    pub shadow_flags: [u32; 4],
}

/// WGSL `Material`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuMaterial {
    /// Diffuse colour.
    pub color: [f32; 3],
    /// Phong exponent.
    pub exponent: f32,
    /// Specular colour.
    pub specular: [f32; 3],
    /// WGSL aligns `params` to 16 bytes.
    pub _pad: f32,
    /// Model-specific parameters.
    pub params: [f32; 4],
    /// Model-specific options.
    pub options: [u32; 4],
}

impl From<&Light> for GpuLight {
    fn from(l: &Light) -> Self {
        Self { position: l.position.as_vec4().to_array(), color: l.color.as_vec3().extend(1.0).to_array() }
    }
}

impl From<&Lights> for GpuLights {
    fn from(lights: &Lights) -> Self {
        let mut items = [GpuLight::default(); MAX_LIGHTS];
        for (slot, l) in items.iter_mut().zip(lights.items()) {
            *slot = l.into();
        }
        Self {
            reserved: [0; 4],
            ambient: lights.ambient().as_vec3().extend(1.0).to_array(),
            count: lights.items().len() as u32,
            _pad: [0; 3],
            items,
            environment: [lights.environment.x_axis, lights.environment.y_axis, lights.environment.z_axis]
                .map(|c| c.as_vec3().extend(0.0).to_array()),
            eye_world: lights.eye_world.as_vec3().extend(1.0).to_array(),
            proxy_min: lights.proxy.map_or([0.0; 4], |p| p.min.as_vec3().extend(1.0).to_array()),
            proxy_max: lights.proxy.map_or([0.0; 4], |p| p.max.as_vec3().extend(0.0).to_array()),
            probe: lights.proxy.map_or([0.0; 4], |p| p.probe.as_vec3().extend(0.0).to_array()),
            projector: lights.projector.map_or([[0.0; 4]; 4], |p| p.eye_to_texture.as_mat4().to_cols_array_2d()),
            projector_flags: lights.projector.map_or([0; 4], |p| [1, u32::from(p.reject_behind), 0, 0]),
            shadow: lights.shadow.map_or([[0.0; 4]; 4], |s| s.eye_to_shadow.as_mat4().to_cols_array_2d()),
            shadow_inverse: lights.shadow.map_or([[0.0; 4]; 4], |s| s.shadow_to_eye.as_mat4().to_cols_array_2d()),
            shadow_lens: lights.shadow.map_or([0.0; 4], |s| {
                let l = s.lens;
                [l.near as f32, l.far as f32, l.texel as f32, if l.perspective { 1.0 } else { 0.0 }]
            }),
            shadow_params: lights
                .shadow
                .map_or([0.0; 4], |s| [s.bias as f32, s.light_radius as f32, s.size as f32, s.bleed_reduction as f32]),
            shadow_flags: crate::shadow::shadow_pipeline_constants(lights),
        }
    }
}

impl From<&Material> for GpuMaterial {
    fn from(m: &Material) -> Self {
        Self {
            color: m.color.as_vec3().to_array(),
            exponent: m.exponent as f32,
            specular: m.specular.as_vec3().to_array(),
            _pad: 0.0,
            params: m.slots().reals.as_vec4().to_array(),
            options: m.slots().codes,
        }
    }
}
