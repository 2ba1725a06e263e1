//! A frame's counted work done bare: the least that work can cost on this
//! device, to hold a frame's time against.
//!
//! A frame spends time on what its shaders execute and on everything
//! around it: vertex work, overdraw the depth test does not stop, targets
//! larger than needed, passes that re-read what they wrote, submissions,
//! copies. [`crate::FrameOps`] counts the first part (fragment and compute
//! invocations, arithmetic and fetches). [`BareFrame`] executes the same
//! counted work as plainly as a GPU can run it: full-screen passes over a
//! target of the frame's size, as many fragments as the frame had
//! invocations, each doing the frame's mean arithmetic and fetches per
//! invocation in a loop (`bare.wgsl`). The frame's time over the bare
//! frame's, both measured in the same run, is what the frame costs beyond
//! its counted work; `cargo xtask bench` flags it above 1.3.

use crate::{FrameOps, GpuContext, GpuError};

/// The WGSL of the bare passes.
pub const BARE_WGSL: &str = include_str!("bare.wgsl");

/// Counted operations of one arithmetic iteration of `fs_bare`: its vec4
/// multiply and add, the loop's compare and increment.
pub const BARE_ALU_PER_ITERATION: u64 = 10;
/// Counted arithmetic of one fetch iteration (the add of the sample, the
/// loop's compare and increment), besides the fetch itself.
pub const BARE_ALU_PER_FETCH: u64 = 6;
/// Counted arithmetic of `fs_bare` with no iterations at all.
pub const BARE_ALU_BASE: u64 = 4;

/// The bare twin of a frame: its passes and what each fragment does.
pub struct BareFrame {
    pipeline: wgpu::RenderPipeline,
    group: wgpu::BindGroup,
    /// The operation totals on a counting context.
    counter: Option<wgpu::BindGroup>,
    target: wgpu::Texture,
    /// (arithmetic iterations, fetches) per fragment.
    work: (u32, u32),
    /// Full passes, then the rows of the last partial one.
    passes: (u64, u32),
}

/// Per fragment, the (iterations, fetches) of `fs_bare` closest to `ops`'
/// mean per invocation.
pub fn bare_work(ops: &FrameOps) -> (u32, u32) {
    let n = ops.invocations.max(1) as f64;
    let fetches = (ops.fetches as f64 / n).round();
    let alu = ops.alu as f64 / n - BARE_ALU_BASE as f64 - fetches * BARE_ALU_PER_FETCH as f64;
    let iterations = (alu / BARE_ALU_PER_ITERATION as f64).round().max(0.0);
    (iterations.min(f64::from(u32::MAX)) as u32, fetches.min(f64::from(u32::MAX)) as u32)
}

impl BareFrame {
    /// The bare twin of a frame of `size` pixels that executed `ops`.
    pub fn new(ctx: &GpuContext, ops: &FrameOps, size: (u32, u32)) -> Result<Self, GpuError> {
        let what = "the bare frame";
        let target = crate::RenderTarget::with_format(ctx, size.0, size.1, wgpu::TextureFormat::Rgba8Unorm)?.color;
        // Counted on a counting context, so a test can hold the bare
        // frame's counts to the frame's.
        let module = crate::hook::module(ctx, what, BARE_WGSL, 1)?;
        let pipeline = crate::fullscreen::fullscreen_pipeline(
            ctx,
            what,
            &module,
            None,
            "fs_bare",
            wgpu::TextureFormat::Rgba8Unorm,
            None,
        )?;
        // One texel, as the bare fetch is to cost the filter, not the memory.
        let image = crate::GpuTexture::white(ctx);
        let uniform = ctx.buffer_with("bare frame", &[0u8; 16], wgpu::BufferUsages::UNIFORM);
        let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some(what),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            ..Default::default()
        });
        let group = crate::bind::group(
            &ctx.device,
            what,
            &pipeline.get_bind_group_layout(0),
            &[
                uniform.as_entire_binding(),
                wgpu::BindingResource::TextureView(&image.view),
                wgpu::BindingResource::Sampler(&sampler),
            ],
        );
        let counter = crate::hook::implied_group(ctx, || pipeline.get_bind_group_layout(1));
        let work = bare_work(ops);
        let (w, h) = (u64::from(size.0.max(1)), u64::from(size.1.max(1)));
        let full = ops.invocations / (w * h);
        let rows = (ops.invocations % (w * h)).div_ceil(w) as u32;
        let words = [work.0, work.1, 0, 0];
        ctx.queue.write_buffer(&uniform, 0, bytemuck::cast_slice(&words));
        Ok(Self { pipeline, group, counter, target, work, passes: (full, rows) })
    }

    /// (arithmetic iterations, fetches) each bare fragment does.
    pub fn work(&self) -> (u32, u32) {
        self.work
    }

    /// Records the bare passes into `encoder`, each timed by `timer` as
    /// `name` (their times add up to the twin's).
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder, timer: &mut crate::PassTimer, name: &'static str) {
        let view = self.target.create_view(&Default::default());
        let (full, rows) = self.passes;
        let width = self.target.width();
        for k in 0..full + u64::from(rows > 0) {
            let mut pass =
                crate::fullscreen::begin_pass(encoder, "bare frame", &view, wgpu::LoadOp::Load, timer.pass(name));
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.group, &[]);
            if let Some(counter) = &self.counter {
                pass.set_bind_group(1, counter, &[]);
            }
            if k == full {
                pass.set_scissor_rect(0, 0, width, rows);
            }
            pass.draw(0..3, 0..1);
        }
    }
}
