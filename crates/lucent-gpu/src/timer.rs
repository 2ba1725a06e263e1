//! Per-pass GPU timing with timestamp queries.

use crate::target::map_and_copy;
use crate::{GpuContext, GpuError};

struct Queries {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    /// Nanoseconds per timestamp tick.
    period_ns: f64,
}

/// Times each pass of a frame on the GPU, when the device offers timestamp
/// queries (lavapipe and llvmpipe both do, through Vulkan and GL).
///
/// Without them [`PassTimer::pass`] hands out `None` and
/// [`PassTimer::read`] returns nothing, and callers fall back to the wall
/// time from submit to idle, which includes the CPU side of the frame.
pub struct PassTimer {
    queries: Option<Queries>,
    names: Vec<&'static str>,
    capacity: u32,
    /// On a counting context, where the passes' counted work goes.
    counting: Option<std::sync::Arc<crate::hook::Slots>>,
    /// This frame's CPU work timed apart ([`PassTimer::cpu`]), milliseconds.
    cpu: Vec<(&'static str, f64)>,
}

impl PassTimer {
    /// A timer for frames of up to `max_passes` passes, at most 2048 (a
    /// query set holds 4096 timestamps, two a pass); passes past the
    /// capacity run untimed.
    pub fn new(ctx: &GpuContext, max_passes: u32) -> Self {
        let capacity = max_passes.clamp(1, wgpu::QUERY_SET_MAX_QUERIES / 2);
        let queries = ctx.device.features().contains(wgpu::Features::TIMESTAMP_QUERY).then(|| {
            let size = u64::from(capacity) * 2 * 8;
            Queries {
                set: ctx.device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("lucent pass timer"),
                    ty: wgpu::QueryType::Timestamp,
                    count: capacity * 2,
                }),
                resolve: ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("lucent pass timer resolve"),
                    size,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                }),
                readback: ctx.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("lucent pass timer readback"),
                    size,
                    usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                    mapped_at_creation: false,
                }),
                period_ns: f64::from(ctx.queue.get_timestamp_period()),
            }
        });
        Self { queries, names: Vec::new(), capacity, counting: ctx.counter().map(|c| c.slots()), cpu: Vec::new() }
    }

    /// True when passes are timed on the GPU.
    pub fn is_gpu(&self) -> bool {
        self.queries.is_some()
    }

    /// Forgets the previous frame's passes and CPU work.
    pub fn begin_frame(&mut self) {
        self.names.clear();
        self.cpu.clear();
    }

    /// Adds `took` to this frame's CPU work called `name`: work a frame
    /// does on the CPU (building what it uploads, choosing levels of
    /// detail, planning its graph), timed with `Instant` where it happens,
    /// so that it is reported apart from the GPU's passes and the wall
    /// time. Work of one name done twice in a frame adds up.
    pub fn cpu(&mut self, name: &'static str, took: std::time::Duration) {
        let ms = took.as_secs_f64() * 1e3;
        match self.cpu.iter_mut().find(|(n, _)| *n == name) {
            Some((_, total)) => *total += ms,
            None => self.cpu.push((name, ms)),
        }
    }

    /// Runs `work`, adding its time to this frame's CPU work `name` ([`Self::cpu`]).
    pub fn time_cpu<T>(&mut self, name: &'static str, work: impl FnOnce() -> T) -> T {
        let start = std::time::Instant::now();
        let out = work();
        self.cpu(name, start.elapsed());
        out
    }

    /// This frame's CPU work so far, `(name, milliseconds)` in the order first timed.
    pub fn cpu_times(&self) -> &[(&'static str, f64)] {
        &self.cpu
    }

    /// Counts the work recorded from now on to pass `name`, on a counting
    /// context (`GpuContext::take_pass_ops`), without timing it: for a
    /// pass recorded again in a frame without timestamps of its own (an
    /// accumulation's later frames).
    pub fn attribute(&self, name: &'static str) {
        if let Some(slots) = &self.counting {
            slots.enter(name);
        }
    }

    fn slot(&mut self, name: &'static str) -> Option<(&wgpu::QuerySet, u32)> {
        self.attribute(name);
        if self.names.len() as u32 >= self.capacity {
            return None;
        }
        let q = self.queries.as_ref()?;
        self.names.push(name);
        Some((&q.set, (self.names.len() as u32 - 1) * 2))
    }

    /// Timestamp writes for a render pass called `name`.
    pub fn pass(&mut self, name: &'static str) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
        self.slot(name).map(|(query_set, i)| wgpu::RenderPassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(i),
            end_of_pass_write_index: Some(i + 1),
        })
    }

    /// Timestamp writes for a compute pass called `name`.
    pub fn compute_pass(&mut self, name: &'static str) -> Option<wgpu::ComputePassTimestampWrites<'_>> {
        self.slot(name).map(|(query_set, i)| wgpu::ComputePassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(i),
            end_of_pass_write_index: Some(i + 1),
        })
    }

    /// Records the copy of this frame's timestamps; call after the last
    /// pass and before `submit`.
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        if let (Some(q), n) = (&self.queries, self.names.len() as u32)
            && n > 0
        {
            encoder.resolve_query_set(&q.set, 0..n * 2, &q.resolve, 0);
            encoder.copy_buffer_to_buffer(&q.resolve, 0, &q.readback, 0, u64::from(n) * 16);
        }
    }

    /// Each pass's GPU time in milliseconds, after the frame was submitted.
    pub fn read(&self, ctx: &GpuContext) -> Result<Vec<(&'static str, f64)>, GpuError> {
        let Some(q) = &self.queries else { return Ok(Vec::new()) };
        if self.names.is_empty() {
            return Ok(Vec::new());
        }
        let ticks: Vec<u64> = map_and_copy(ctx, &q.readback, bytemuck::pod_collect_to_vec)?;
        Ok(self
            .names
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let (start, end) = (ticks[2 * i], ticks[2 * i + 1]);
                (*name, end.saturating_sub(start) as f64 * q.period_ns * 1e-6)
            })
            .collect())
    }
}

/// One frame [`PassTimer::time_frame`] ran: its wall time from the start
/// of recording until the GPU was idle, each pass's GPU time (empty
/// without timestamp queries) and the CPU work its recording timed apart.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedFrame {
    /// Recording, submission and GPU work, until idle.
    pub wall: std::time::Duration,
    /// `(pass name, milliseconds)` in the order the passes were recorded.
    pub passes: Vec<(&'static str, f64)>,
    /// `(work, milliseconds)` on the CPU: [`RECORDING`], the whole of the
    /// recording, first, then the parts of it the frame code timed apart
    /// ([`PassTimer::cpu`]), which it holds.
    pub cpu: Vec<(&'static str, f64)>,
}

/// [`TimedFrame::cpu`]'s name of the whole recording of a frame on the CPU
/// (the frame code's work up to the submission, GPU work excluded).
pub const RECORDING: &str = "frame recording (CPU)";

impl PassTimer {
    /// Records one frame with `record` (which takes each pass's timestamps
    /// from the timer it is given), submits it, waits for the GPU and reads
    /// the times: the measurement loop every timed frame of lucent runs.
    pub fn time_frame<E: From<GpuError>>(
        &mut self,
        ctx: &GpuContext,
        record: impl FnOnce(&mut wgpu::CommandEncoder, &mut PassTimer) -> Result<(), E>,
    ) -> Result<TimedFrame, E> {
        let start = std::time::Instant::now();
        self.begin_frame();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        record(&mut encoder, self)?;
        let recording = start.elapsed();
        self.resolve(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
        ctx.wait_idle()?;
        let wall = start.elapsed();
        let mut cpu = vec![(RECORDING, recording.as_secs_f64() * 1e3)];
        cpu.extend_from_slice(&self.cpu);
        Ok(TimedFrame { wall, passes: self.read(ctx)?, cpu })
    }
}
