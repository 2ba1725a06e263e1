//! Evaluating a lighting model's WGSL on the GPU for arbitrary inputs.

use crate::shader::{PROBE, compose};
use crate::target::map_and_copy;
use crate::{GpuContext, GpuError};
use bytemuck::{Pod, Zeroable};
use lucent_light::{GpuLights, GpuMaterial, Model, ModelInput};
use wgpu::util::DeviceExt;

/// One input of [`evaluate_model`]; WGSL `Sample` of `probe.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct ModelSample {
    /// Eye-space normal in xyz (any length, even zero).
    pub normal: [f32; 4],
    /// Eye-space position in xyz.
    pub position: [f32; 4],
    /// The material.
    pub material: GpuMaterial,
    /// The lights.
    pub lights: GpuLights,
}

impl From<&ModelInput> for ModelSample {
    fn from(i: &ModelInput) -> Self {
        Self {
            normal: i.normal.as_vec3().extend(0.0).to_array(),
            position: i.position.as_vec3().extend(1.0).to_array(),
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
pub fn evaluate_model(ctx: &GpuContext, model: Model, samples: &[ModelSample]) -> Result<Vec<[f32; 4]>, GpuError> {
    if samples.is_empty() {
        return Ok(Vec::new());
    }
    let what = format!("the probe pipeline for the {model:?} model");
    let source = compose(model, PROBE);
    let (pipeline, inputs, outputs, readback) = ctx.checked(&what, |device| {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&what),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(&what),
            layout: None,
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
        (pipeline, inputs, outputs, readback)
    })?;
    let bind_group = ctx.checked("the probe bind group", |device| {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("probe"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: inputs.as_entire_binding() },
                wgpu::BindGroupEntry { binding: 1, resource: outputs.as_entire_binding() },
            ],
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
