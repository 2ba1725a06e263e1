//! Rendering without a window: to an image, to a PNG, and timed.

use crate::{Demo, DemoError, Frame, FrameTimes, Knobs, Orbit};
use image::RgbaImage;
use lucent_gpu::{GpuContext, PassTimer, RenderTarget, read_texture_rgba8};

/// Renders `frames` frames of `D` at `size` and returns the last one, with
/// the frame times. Used by the command line and by the golden tests.
pub fn render_image<D: Demo>(
    ctx: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frames: u32,
) -> Result<(RgbaImage, FrameTimes, Vec<&'static str>), DemoError> {
    render_frames::<D>(ctx, knobs, size, frames, |_, _| Ok(()))
}

/// What frame number `frame` (from 1) of `D` at `size` executes, per
/// pixel of its image, on `counting`, a context made with
/// `GpuContext::count_operations`: the charts' cost that does not depend
/// on the machine's load. Take the frame the chart times: the second where
/// timings leave the first out (it draws what later frames may keep), the
/// first where the cost is the frame that draws a kept target.
#[cfg(feature = "measure")]
pub fn frame_ops<D: Demo>(
    counting: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frame: u32,
) -> Result<lucent_eval::Ops, DemoError> {
    let counted = count_frame::<D>(counting, knobs, size, frame)?;
    let (invocations, alu, fetches) = counted.per_pixel(u64::from(size.0) * u64::from(size.1));
    Ok(lucent_eval::Ops { alu, fetches, invocations: Some(invocations) })
}

/// [`frame_ops`]' totals, not yet divided by the pixels.
#[cfg(feature = "measure")]
fn count_frame<D: Demo>(
    counting: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frame: u32,
) -> Result<lucent_gpu::FrameOps, DemoError> {
    let mut counted = lucent_gpu::FrameOps::default();
    counting.take_frame_ops()?;
    render_frames::<D>(counting, knobs, size, frame.max(1), |i, _| {
        let ops = counting.take_frame_ops()?;
        if i + 1 == frame.max(1) {
            counted = ops;
        }
        Ok(())
    })?;
    Ok(counted)
}

/// [`render_image`], calling `after(i, target)` once frame `i` is done on
/// the GPU (`target` holds it).
pub fn render_frames<D: Demo>(
    ctx: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frames: u32,
    after: impl FnMut(u32, &RenderTarget) -> Result<(), DemoError>,
) -> Result<(RgbaImage, FrameTimes, Vec<&'static str>), DemoError> {
    render_frames_from::<D>(ctx, knobs, size, frames, D::initial_view(), after)
}

/// [`render_frames`] seen from `view` instead of the demo's initial view
/// (a window's camera, replayed from its screenshot).
pub fn render_frames_from<D: Demo>(
    ctx: &GpuContext,
    knobs: &Knobs,
    size: (u32, u32),
    frames: u32,
    view: Orbit,
    mut after: impl FnMut(u32, &RenderTarget) -> Result<(), DemoError>,
) -> Result<(RgbaImage, FrameTimes, Vec<&'static str>), DemoError> {
    // Threads sharing a GL context take turns, a whole run at a time.
    let _turn = ctx.one_at_a_time();
    let target = RenderTarget::new(ctx, size.0, size.1)?;
    let samples = crate::frame_samples::<D>(ctx, target.format(), knobs.msaa())?;
    let mut demo = D::new(ctx, target.format(), knobs)?;
    let frame = target.frame(samples);
    let camera = view.camera(frame.aspect());
    let mut times = FrameTimes::default();
    let mut timer = PassTimer::new(ctx, 32);
    for i in 0..frames.max(1) {
        let timed = timer
            .time_frame(ctx, |encoder, timer| demo.render(&camera, Frame { ctx, target: &frame, encoder, timer }))?;
        demo.submitted();
        times.push(timed.wall, &timed.passes);
        times.push_cpu(&timed.cpu);
        after(i, &target)?;
    }
    let image = read_texture_rgba8(ctx, &target.color)?;
    times.set_note(demo.report());
    Ok((image, times, demo.passes()))
}

/// Renders one frame of `D` at `size` into an Rgba16Float target and
/// returns every channel, decoded to f32: half floats keep NaN and Inf, and
/// every backend can render to them (GL cannot render to Rgba32Float), so
/// this is how a demo's output is scanned for non-finite values.
pub fn render_float<D: Demo>(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<Vec<f32>, DemoError> {
    let _turn = ctx.one_at_a_time();
    let target = RenderTarget::with_format(ctx, size.0, size.1, lucent_gpu::wgpu::TextureFormat::Rgba16Float)?;
    render_once::<D>(ctx, knobs, &target)?;
    let bytes = lucent_gpu::read_texture(ctx, &target.color)?;
    Ok(bytes.chunks_exact(2).map(|c| half::f16::from_le_bytes([c[0], c[1]]).to_f32()).collect())
}

/// FLIP mean of `D`'s first frame for `knobs` against `reference`, at
/// the reference's size: how the image-comparing truths judge a setting.
#[cfg(feature = "truth")]
pub fn flip_of<D: Demo>(ctx: &GpuContext, knobs: &Knobs, reference: &RgbaImage) -> Result<f64, DemoError> {
    let (gpu, _, _) = render_image::<D>(ctx, knobs, (reference.width(), reference.height()), 1)?;
    let s = lucent_eval::flip(reference, &gpu)?.stats;
    Ok(f64::from(s.mean))
}

/// Draws `D`'s first frame for `knobs`, from its initial view, into
/// `target` and submits it; returns the demo, whose passes' images can then
/// be read back. On a GL context shared by threads, hold
/// `ctx.one_at_a_time()` across this and the readback.
pub fn render_once<D: Demo>(ctx: &GpuContext, knobs: &Knobs, target: &RenderTarget) -> Result<D, DemoError> {
    let samples = crate::frame_samples::<D>(ctx, target.format(), knobs.msaa())?;
    let mut demo = D::new(ctx, target.format(), knobs)?;
    let frame = target.frame(samples);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let camera = D::initial_view().camera(frame.aspect());
    demo.render(&camera, Frame { ctx, target: &frame, encoder: &mut encoder, timer: &mut PassTimer::new(ctx, 32) })?;
    ctx.queue.submit([encoder.finish()]);
    demo.submitted();
    Ok(demo)
}
