//! `--bare`: a frame's counted work done bare, pass by pass, timed after
//! each frame so that both see the same load (`lucent_gpu::BareFrame`).

use crate::{Demo, DemoError, Knobs, Options, adapter_request};
use lucent_gpu::{BareFrame, FrameOps, GpuContext, PassTimer};
use std::time::Instant;

/// The bare twins of one frame's passes and their times so far.
pub(crate) struct BareTwin {
    /// Each counted pass of the frame, its totals and its bare twin.
    passes: Vec<(&'static str, FrameOps, BareFrame)>,
    timer: PassTimer,
    /// Wall time of all the twins in one submission, per frame.
    wall_ms: Vec<f64>,
    /// Each twin's GPU time, per frame (where the device has timestamps).
    pass_ms: Vec<Vec<f64>>,
}

impl BareTwin {
    /// Counts the second frame of `D` pass by pass on a counting context of
    /// `opts`' adapter, and makes each pass's bare twin on `ctx`.
    pub(crate) fn new<D: Demo>(opts: &Options, ctx: &GpuContext, knobs: &Knobs) -> Result<Self, DemoError> {
        let counting = GpuContext::headless(&adapter_request(opts)?)?.count_operations();
        let mut counted = Vec::new();
        counting.take_pass_ops()?;
        crate::render_frames::<D>(&counting, knobs, opts.size, 2, |i, _| {
            let passes = counting.take_pass_ops()?;
            if i == 1 {
                counted = passes;
            }
            Ok(())
        })?;
        let passes = counted
            .into_iter()
            .filter(|(_, ops)| ops.invocations > 0)
            .map(|(name, ops)| Ok((name, ops, BareFrame::new(ctx, &ops, opts.size)?)))
            .collect::<Result<Vec<_>, DemoError>>()?;
        let pass_ms = vec![Vec::new(); passes.len()];
        Ok(Self { timer: PassTimer::new(ctx, 2048), passes, wall_ms: Vec::new(), pass_ms })
    }

    /// Runs every twin once, in one submission, and records the times.
    pub(crate) fn run(&mut self, ctx: &GpuContext) -> Result<(), DemoError> {
        let start = Instant::now();
        self.timer.begin_frame();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        for (name, _, frame) in &self.passes {
            frame.encode(&mut encoder, &mut self.timer, name);
        }
        self.timer.resolve(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
        ctx.wait_idle()?;
        self.wall_ms.push(start.elapsed().as_secs_f64() * 1e3);
        let times = self.timer.read(ctx)?;
        for ((name, _, _), ms) in self.passes.iter().zip(&mut self.pass_ms) {
            let sum: f64 = times.iter().filter(|(n, _)| n == name).map(|(_, t)| t).sum();
            if times.iter().any(|(n, _)| n == name) {
                ms.push(sum);
            }
        }
        Ok(())
    }

    /// The `bare` lines of the report, for an image of `pixels` pixels.
    pub(crate) fn report(&self, pixels: u64) -> String {
        let mut s = String::new();
        let Some(ms) = lucent_eval::median_after_warmup(&self.wall_ms, 1) else { return s };
        let total = self.passes.iter().fold(FrameOps::default(), |t, (_, o, _)| FrameOps {
            invocations: t.invocations + o.invocations,
            alu: t.alu + o.alu,
            fetches: t.fetches + o.fetches,
        });
        let (inv, alu, fetches) = total.per_pixel(pixels);
        s += &format!(
            "bare: median {ms:.3} ms wall time for the frame's counted work done bare, pass by pass ({inv:.2} \
             invocations, {alu:.0} ALU and {fetches:.1} fetches per pixel) over {} frames\n",
            self.wall_ms.len().saturating_sub(1)
        );
        for ((name, ops, frame), times) in self.passes.iter().zip(&self.pass_ms) {
            let (inv, alu, fetches) = ops.per_pixel(pixels);
            let (iterations, fetch) = frame.work();
            let time = match lucent_eval::median_after_warmup(times, 1) {
                Some(t) => format!("median {t:.3} ms GPU time"),
                None => "no GPU timestamps".to_string(),
            };
            s += &format!(
                "bare {name}: {time} for its counted work ({inv:.2} invocations, {alu:.0} ALU and {fetches:.1} \
                 fetches per pixel: full-screen passes of {iterations} iterations and {fetch} fetches per fragment)\n"
            );
        }
        s
    }
}
