//! One context used from several threads on a loaded machine. wgpu-hal's GL
//! backend keeps one GL context behind a lock that a call gives up on (a
//! panic: "Could not lock adapter context") after 6 s, and a wait for the
//! GPU holds that lock for the whole wait: a long submission (dynamicao's
//! extremes) waited on by one thread starved every other thread of the
//! context. lucent's headless runs take turns on a GL context
//! (`GpuContext::one_at_a_time`, waited for without a limit). Alone in its
//! test binary: the busy processes it starts load only it. Before the turns it failed here every time.

use lucent_demos::{Diffuse, DynamicAo, knobs_for, render_image};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::process::{Child, Command};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Busy shell loops, one per core, killed when dropped.
struct Load(Vec<Child>);

impl Load {
    fn start(n: usize) -> Self {
        Self((0..n).map(|_| Command::new("sh").args(["-c", "while :; do :; done"]).spawn().unwrap()).collect())
    }
}

impl Drop for Load {
    fn drop(&mut self) {
        for c in &mut self.0 {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn long_submissions_on_one_context_do_not_starve_other_threads_under_load() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    // Four busy processes on two cores: the load the fault was found under.
    let _load = Load::start(4);
    let heavy: &[&[&str]] = &[
        &["method=gtao", "slices=16", "steps=32", "max_distance=5"],
        &["method=disc", "passes=3", "ao_at=vertex", "max_distance=5"],
        &["method=disc", "passes=3", "hierarchy=flat", "detail=1"],
    ];
    let busy = AtomicBool::new(true);
    let start = Instant::now();
    let (mut heavy_frames, mut light_frames) = (0, 0);
    std::thread::scope(|s| {
        let long = s.spawn(|| {
            {
                for case in heavy {
                    let sets: Vec<String> = case.iter().map(|c| c.to_string()).collect();
                    let knobs = knobs_for::<DynamicAo>(&sets).unwrap();
                    render_image::<DynamicAo>(&ctx, &knobs, (512, 512), 1).unwrap();
                    lucent_demos::render_ao(&ctx, &knobs, (256, 256)).unwrap();
                    heavy_frames += 1;
                }
            }
            busy.store(false, Ordering::Relaxed);
        });
        // Small frames on the same context all the while: each call needs
        // the lock the long waits hold.
        let knobs = knobs_for::<Diffuse>(&[]).unwrap();
        while busy.load(Ordering::Relaxed) && start.elapsed() < Duration::from_secs(600) {
            render_image::<Diffuse>(&ctx, &knobs, (32, 32), 1).unwrap();
            light_frames += 1;
        }
        long.join().expect("the long submissions finished");
    });
    eprintln!(
        "{heavy_frames} heavy and {light_frames} light frames in {:.1} s under load on {}",
        start.elapsed().as_secs_f64(),
        ctx.describe()
    );
    assert_eq!(heavy_frames, 3);
    assert!(light_frames > 0, "the other thread drew while the long ones ran");
}
