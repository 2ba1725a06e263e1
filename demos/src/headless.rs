//! Rendering without a window: to an image, to a PNG, and timed.

use crate::{Demo, DemoError, FrameTarget, FrameTimes, Knobs, Options, adapter_request};
use image::RgbaImage;
use lucent_gpu::{GpuContext, PassTimer, RenderTarget, read_texture_rgba8};
use std::time::Instant;

/// Renders `frames` frames of `D` at `size` and returns the last one, with
/// the frame times. Used by the command line and by the golden tests.
pub fn render_image<D: Demo>(
    ctx: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frames: u32,
) -> Result<(RgbaImage, FrameTimes, Vec<&'static str>), DemoError> {
    let target = RenderTarget::new(ctx, size.0, size.1)?;
    let mut demo = D::new(ctx, target.format(), knobs)?;
    let frame = FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size };
    let camera = D::initial_view().camera(frame.aspect());
    let mut times = FrameTimes::default();
    let mut timer = PassTimer::new(ctx, 32);
    for _ in 0..frames.max(1) {
        let start = Instant::now();
        timer.begin_frame();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        demo.render(ctx, &camera, &frame, &mut encoder, &mut timer)?;
        timer.resolve(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
        demo.submitted();
        ctx.wait_idle()?;
        let wall = start.elapsed();
        times.push(wall, &timer.read(ctx)?);
    }
    let image = read_texture_rgba8(ctx, &target.color)?;
    times.set_note(demo.report());
    Ok((image, times, demo.passes()))
}

/// `--out`: renders headless, writes the PNG and returns what to print.
pub fn run_headless<D: Demo>(opts: &Options, knobs: Knobs) -> Result<String, DemoError> {
    let out = opts.check_output(D::NAME)?;
    let ctx = GpuContext::headless(&adapter_request(opts)?)?;
    let mut knobs = knobs;
    let mut chose = String::new();
    if let (Some(budget), Some(space)) = (opts.quality, D::quality_space(&knobs)) {
        let choice = crate::choose::<D>(&ctx, &knobs, budget, opts.size)?;
        chose = choice.describe(D::NAME, budget, space.error);
        for s in &choice.chosen.sets {
            knobs.set(s)?;
        }
    }
    let (image, times, passes) = render_image::<D>(&ctx, &knobs, opts.size, opts.frames)?;
    image.save(&out).map_err(|e| DemoError::Output { path: out.display().to_string(), reason: e.to_string() })?;
    let mut report = chose;
    report +=
        &format!("{}: wrote {} ({}x{}) on {}\n", D::NAME, out.display(), opts.size.0, opts.size.1, ctx.describe());
    if opts.frames > 1 {
        report += &times.report(&passes, &ctx.describe());
    }
    Ok(report)
}

/// Renders one frame of `D` at `size` into an Rgba16Float target and
/// returns every channel, decoded to f32: half floats keep NaN and Inf, and
/// every backend can render to them (GL cannot render to Rgba32Float), so
/// this is how a demo's output is scanned for non-finite values.
pub fn render_float<D: Demo>(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<Vec<f32>, DemoError> {
    let target = RenderTarget::with_format(ctx, size.0, size.1, lucent_gpu::wgpu::TextureFormat::Rgba16Float)?;
    let mut demo = D::new(ctx, target.format(), knobs)?;
    let frame = FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size };
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let camera = D::initial_view().camera(frame.aspect());
    demo.render(ctx, &camera, &frame, &mut encoder, &mut PassTimer::new(ctx, 32))?;
    ctx.queue.submit([encoder.finish()]);
    demo.submitted();
    let bytes = lucent_gpu::read_texture(ctx, &target.color)?;
    Ok(bytes.chunks_exact(2).map(|c| half::f16::from_le_bytes([c[0], c[1]]).to_f32()).collect())
}
