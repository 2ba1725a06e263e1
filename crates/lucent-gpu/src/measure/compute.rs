//! Evaluating any WGSL function on the GPU for arbitrary inputs: a compute
//! shader of the caller's, one `vec4<f32>` result per input. This is how
//! lucent-light's helper functions (Fresnel, refraction, cube-map lookups)
//! are compared with their f64 twins and timed, below the level of a whole
//! lighting model ([`crate::evaluate_model`]).

use crate::target::map_and_copy;
use crate::{GpuContext, GpuError, GpuTexture, PassTimer, bind};

/// A compute pipeline over a fixed array of inputs, ready to run (and be
/// timed) any number of times.
///
/// The shader must declare
///
/// ```wgsl
/// @group(0) @binding(0) var<storage, read> inputs: array<Input>;   // any Pod struct of the caller's
/// @group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
/// // only when an environment is given:
/// @group(0) @binding(2) var environment_texture: texture_cube<f32>;
/// @group(0) @binding(3) var environment_sampler: sampler;
/// @compute @workgroup_size(64) fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) { ... }
/// ```
///
/// and write `outputs[i]` for every `i < arrayLength(&inputs)`.
pub struct WgslProbe {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    outputs: wgpu::Buffer,
    readback: wgpu::Buffer,
    count: usize,
}

impl WgslProbe {
    /// Compiles `source` and uploads `inputs`; `environment` binds a cube
    /// map and its sampler at bindings 2 and 3. Shader and binding errors
    /// are [`GpuError::Validation`] naming `what`.
    pub fn new<I: bytemuck::Pod>(
        ctx: &GpuContext,
        what: &str,
        source: &str,
        inputs: &[I],
        environment: Option<&GpuTexture>,
    ) -> Result<Self, GpuError> {
        let (types, resources): (Vec<_>, Vec<_>) = match environment {
            Some(env) => (
                vec![bind::texture(true, wgpu::TextureViewDimension::Cube), bind::FILTERING_SAMPLER],
                vec![wgpu::BindingResource::TextureView(&env.view), wgpu::BindingResource::Sampler(&env.sampler)],
            ),
            None => (Vec::new(), Vec::new()),
        };
        Self::with_bindings(ctx, what, source, inputs, &types, &resources)
    }

    /// [`Self::new`] with any further bindings from binding 2 on (the
    /// lighting models' textures, for [`crate::evaluate_model`]).
    pub(crate) fn with_bindings<I: bytemuck::Pod>(
        ctx: &GpuContext,
        what: &str,
        source: &str,
        inputs: &[I],
        extra_types: &[wgpu::BindingType],
        extra_resources: &[wgpu::BindingResource<'_>],
    ) -> Result<Self, GpuError> {
        if inputs.is_empty() {
            return Err(GpuError::Scene(format!("{what}: no inputs to evaluate")));
        }
        let count = inputs.len();
        let max_groups = ctx.device.limits().max_compute_workgroups_per_dimension as usize;
        if count.div_ceil(64) > max_groups {
            return Err(GpuError::Scene(format!(
                "{what}: {count} inputs is more than {} per dispatch",
                max_groups * 64
            )));
        }
        let (pipeline, bind_group, outputs, readback) = ctx.checked(what, |device| {
            // An explicit layout: an automatic one would drop the bindings
            // a shader declares but does not read.
            let mut types = vec![bind::storage(true), bind::storage(false)];
            types.extend_from_slice(extra_types);
            let layout = bind::layout(device, what, wgpu::ShaderStages::COMPUTE, &types);
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(what),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            });
            let module =
                ctx.tally(crate::Made::ShaderModule, device).create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(what),
                    source: wgpu::ShaderSource::Wgsl(source.into()),
                });
            let pipeline = ctx.tally(crate::Made::ComputePipeline, device).create_compute_pipeline(
                &wgpu::ComputePipelineDescriptor {
                    label: Some(what),
                    layout: Some(&pipeline_layout),
                    module: &module,
                    entry_point: Some("cs_main"),
                    compilation_options: Default::default(),
                    cache: None,
                },
            );
            let input_buffer = ctx.buffer_with(what, bytemuck::cast_slice(inputs), wgpu::BufferUsages::STORAGE);
            let size = (count * std::mem::size_of::<[f32; 4]>()) as u64;
            let outputs = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(what),
                size,
                usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
                mapped_at_creation: false,
            });
            let readback = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(what),
                size,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            let mut resources = vec![input_buffer.as_entire_binding(), outputs.as_entire_binding()];
            resources.extend_from_slice(extra_resources);
            let bind_group = bind::group(device, what, &layout, &resources);
            (pipeline, bind_group, outputs, readback)
        })?;
        Ok(Self { pipeline, bind_group, outputs, readback, count })
    }

    /// The wall time of one dispatch over every input, from submit until
    /// the device is idle, with nothing read back. This is the cost to
    /// chart where timestamps cannot be trusted: on lavapipe a compute
    /// pass's timestamps do not bracket its dispatch (they report
    /// microseconds for work that takes milliseconds).
    pub fn time_dispatch(&self, ctx: &GpuContext) -> Result<std::time::Duration, GpuError> {
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("wgsl probe"), timestamp_writes: None });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.dispatch_workgroups(self.count.div_ceil(64) as u32, 1, 1);
        }
        let command = encoder.finish();
        let start = std::time::Instant::now();
        ctx.queue.submit([command]);
        ctx.wait_idle()?;
        Ok(start.elapsed())
    }

    /// Runs the shader over every input and reads the results back. With a
    /// `timer`, the pass is timed as "compute" (read it with
    /// [`PassTimer::read`] afterwards).
    pub fn run(&self, ctx: &GpuContext, mut timer: Option<&mut PassTimer>) -> Result<Vec<[f32; 4]>, GpuError> {
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        if let Some(t) = timer.as_deref_mut() {
            t.begin_frame();
        }
        {
            let timestamp_writes = timer.as_deref_mut().and_then(|t| t.compute_pass("compute"));
            let mut pass = encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("wgsl probe"), timestamp_writes });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.dispatch_workgroups(self.count.div_ceil(64) as u32, 1, 1);
        }
        if let Some(t) = &timer {
            t.resolve(&mut encoder);
        }
        encoder.copy_buffer_to_buffer(&self.outputs, 0, &self.readback, 0, self.outputs.size());
        ctx.queue.submit([encoder.finish()]);
        map_and_copy(ctx, &self.readback, bytemuck::pod_collect_to_vec)
    }
}
