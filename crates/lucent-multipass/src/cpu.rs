//! The CPU side of a technique's frame, timed where it happens and
//! reported through the frame's `PassTimer` (`PassTimer::cpu`), apart
//! from the GPU's passes: what a frame redoes on the CPU, and whether it
//! grows with the model.

use lucent_gpu::{GpuContext, PassTimer, wgpu};
use lucent_graph::{Executor, FrameGraph, GraphError, Plan};
use std::cell::{Cell, RefCell};
use std::time::{Duration, Instant};

/// The timer's name of a frame's preparation before its graph runs:
/// uniforms written, levels of detail chosen, the keys of kept results
/// computed, the graph declared.
pub const PREPARE: &str = "prepare (CPU)";
/// The timer's name of the frame graph's run on the CPU: planning (which
/// passes run, which are culled, which kept results are up to date),
/// resources from the pool, and recording the passes that run, less what
/// a pass timed apart ([`Apart`]).
pub const GRAPH: &str = "frame graph (CPU)";

/// CPU work done inside the graph's run and timed under a name of its
/// own, so that [`run_graph`] leaves it out of [`GRAPH`].
#[derive(Default)]
pub(crate) struct Apart(Cell<Duration>);

impl Apart {
    /// Runs `work`, adding its time to what [`run_graph`] leaves out, and
    /// to the timer's work `name`.
    pub(crate) fn time<T>(&self, timer: &RefCell<&mut PassTimer>, name: &'static str, work: impl FnOnce() -> T) -> T {
        let start = Instant::now();
        let out = work();
        let took = start.elapsed();
        self.0.set(self.0.get() + took);
        timer.borrow_mut().cpu(name, took);
        out
    }
}

/// Runs `g` on `executor` into `encoder`, timing it as [`GRAPH`] less
/// what its passes timed `apart`; `prepared` is when the frame's
/// preparation began, timed up to now as [`PREPARE`].
pub(crate) fn run_graph(
    executor: &mut Executor,
    g: FrameGraph<'_>,
    ctx: &GpuContext,
    encoder: &mut wgpu::CommandEncoder,
    (timer, apart): (&RefCell<&mut PassTimer>, &Apart),
    prepared: Instant,
) -> Result<Plan, GraphError> {
    let start = Instant::now();
    timer.borrow_mut().cpu(PREPARE, start - prepared);
    let plan = executor.run(g, &ctx.device, &ctx.queue, encoder);
    timer.borrow_mut().cpu(GRAPH, start.elapsed().saturating_sub(apart.0.get()));
    plan
}
