//! Evaluating a lighting model's WGSL on the GPU for arbitrary inputs.

use crate::shader::{PROBE, compose};
use crate::target::map_and_copy;
use crate::texture::{MaterialTextures, TextureSlot};
use crate::{GpuContext, GpuError, GpuTexture};
use bytemuck::{Pod, Zeroable};
use lucent_light::{GpuLights, GpuMaterial, Model, ModelInput};
use wgpu::util::DeviceExt;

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
    let source = compose(model, PROBE);
    let (layout, pipeline, inputs, outputs, readback) = ctx.checked(&what, |device| {
        let storage = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        // An explicit layout: an automatic one would drop the texture
        // bindings of models that do not read them.
        let mut entries = vec![storage(0, true), storage(1, false)];
        entries.extend(MaterialTextures::layout_entries(2, wgpu::ShaderStages::COMPUTE));
        let layout = device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("probe"), entries: &entries });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("probe"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&what),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(&what),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("cs_main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let inputs = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("probe samples"),
            contents: bytemuck::cast_slice(samples),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let size = (samples.len() * std::mem::size_of::<[f32; 4]>()) as u64;
        let outputs = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe results"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        (layout, pipeline, inputs, outputs, readback)
    })?;
    let bind_group = ctx.checked("the probe bind group", |device| {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("probe"),
            layout: &layout,
            entries: &[
                [
                    wgpu::BindGroupEntry { binding: 0, resource: inputs.as_entire_binding() },
                    wgpu::BindGroupEntry { binding: 1, resource: outputs.as_entire_binding() },
                ]
                .as_slice(),
                &bound.bind_entries(2),
            ]
            .concat(),
        })
    })?;
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups((samples.len() as u32).div_ceil(64), 1, 1);
    }
    encoder.copy_buffer_to_buffer(&outputs, 0, &readback, 0, outputs.size());
    ctx.queue.submit([encoder.finish()]);
    map_and_copy(ctx, &readback, bytemuck::pod_collect_to_vec)
}
