//! The live error: the view's ground truth traced on worker threads, pass
//! by pass, each pass's average compared by FLIP with the GPU's image of the
//! same view. The window only looks at what has arrived: tracing never
//! holds up a frame.

use crate::live_truth::Truth;
use image::{RgbImage, RgbaImage};
use lucent_eval::FlipStats;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::time::Instant;

/// What the truth has come to so far.
pub(super) struct Update {
    /// Passes traced, of how many.
    pub passes: u32,
    /// How many passes make the truth.
    pub of: u32,
    /// The average of the passes, 8-bit sRGB.
    pub truth: RgbaImage,
    /// FLIP's error map of the GPU's image against it (magma: black is none).
    pub difference: RgbImage,
    /// FLIP's summary.
    pub stats: FlipStats,
    /// Seconds since the tracing began.
    pub seconds: f64,
}

/// A truth being traced for one view.
pub(super) struct LiveError {
    /// Which truth.
    pub name: String,
    /// The knobs the GPU's image was drawn with over the view's.
    pub gpu_sets: Vec<String>,
    /// The GPU's image of the view.
    pub gpu: Arc<RgbaImage>,
    /// What the view was (knobs, camera, size), to know when it is stale.
    pub key: String,
    /// The newest update, once one arrived.
    pub latest: Option<Update>,
    /// Why tracing stopped, if it failed.
    pub failed: Option<String>,
    updates: Receiver<Result<Update, String>>,
    cancel: Arc<AtomicBool>,
}

impl LiveError {
    /// Starts tracing `truth` on `threads` worker threads against `gpu`.
    pub(super) fn start(mut truth: Truth, gpu: RgbaImage, key: String, threads: usize) -> Self {
        let (send, updates) = channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let (stop, gpu) = (cancel.clone(), Arc::new(gpu));
        let (name, gpu_sets, reference) = (truth.name.clone(), truth.gpu_sets.clone(), gpu.clone());
        std::thread::spawn(move || {
            let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
                Ok(pool) => pool,
                Err(e) => return drop(send.send(Err(format!("no worker threads for the ground truth: {e}")))),
            };
            let start = Instant::now();
            let mut sum: Vec<[f64; 3]> = Vec::new();
            for k in 0..truth.passes {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                let pass = match pool.install(|| truth.pass(k)) {
                    Ok(pass) => pass,
                    Err(e) => return drop(send.send(Err(e.to_string()))),
                };
                sum.resize(pass.linear.len(), [0.0; 3]);
                for (s, p) in sum.iter_mut().zip(&pass.linear) {
                    (0..3).for_each(|c| s[c] += f64::from(p[c]));
                }
                let n = f64::from(k + 1);
                let encode = |v: f64| lucent_reference::srgb_encode((v / n) as f32);
                let truth_image = RgbaImage::from_fn(pass.width, pass.height, |x, y| {
                    let s = sum[(y * pass.width + x) as usize];
                    image::Rgba([encode(s[0]), encode(s[1]), encode(s[2]), 255])
                });
                let compared = match lucent_eval::flip(&truth_image, &reference) {
                    Ok(f) => f,
                    Err(e) => return drop(send.send(Err(format!("FLIP: {e}")))),
                };
                let update = Update {
                    passes: k + 1,
                    of: truth.passes,
                    truth: truth_image,
                    difference: compared.error_map,
                    stats: compared.stats,
                    seconds: start.elapsed().as_secs_f64(),
                };
                if send.send(Ok(update)).is_err() {
                    return;
                }
            }
        });
        Self { name, gpu_sets, gpu, key, latest: None, failed: None, updates, cancel }
    }

    /// Takes what arrived; true when something did.
    pub(super) fn poll(&mut self) -> bool {
        let mut new = false;
        loop {
            match self.updates.try_recv() {
                Ok(Ok(update)) => {
                    self.latest = Some(update);
                    new = true;
                }
                Ok(Err(e)) => {
                    self.failed = Some(e);
                    new = true;
                }
                Err(TryRecvError::Empty | TryRecvError::Disconnected) => return new,
            }
        }
    }
}

impl Drop for LiveError {
    /// A stale view's tracing stops after its pass in flight.
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::Relaxed);
    }
}
