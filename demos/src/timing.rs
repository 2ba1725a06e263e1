//! Frame times, reported as a median because software rasterisers and
//! shared machines are noisy (single frames vary by 2x on lavapipe).

use std::time::Duration;

/// Wall-clock times of rendered frames, from submit until the GPU is idle.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameTimes {
    times: Vec<Duration>,
}

impl FrameTimes {
    /// Records one frame.
    pub fn push(&mut self, d: Duration) {
        self.times.push(d);
    }

    /// Frames recorded.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// True before the first frame.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The median in milliseconds, leaving out the first frame (which pays
    /// for pipeline compilation and uploads) when there are others.
    pub fn median_ms(&self) -> Option<f64> {
        let skip = usize::from(self.times.len() > 1);
        let mut ms: Vec<f64> = self.times[skip..].iter().map(|d| d.as_secs_f64() * 1e3).collect();
        if ms.is_empty() {
            return None;
        }
        ms.sort_by(f64::total_cmp);
        let mid = ms.len() / 2;
        Some(if ms.len().is_multiple_of(2) { 0.5 * (ms[mid - 1] + ms[mid]) } else { ms[mid] })
    }

    /// Shortest and longest frame (after the first), in milliseconds.
    pub fn range_ms(&self) -> Option<(f64, f64)> {
        let skip = usize::from(self.times.len() > 1);
        let ms = self.times[skip..].iter().map(|d| d.as_secs_f64() * 1e3);
        ms.fold(None, |acc, x| Some(acc.map_or((x, x), |(lo, hi): (f64, f64)| (lo.min(x), hi.max(x)))))
    }

    /// The report line printed by `--frames N`.
    pub fn report(&self, passes: &[&str], device: &str) -> String {
        match (self.median_ms(), self.range_ms()) {
            (Some(median), Some((lo, hi))) => format!(
                "{}: median {median:.3} ms over {} frames (min {lo:.3}, max {hi:.3}; first frame excluded; \
                 wall time from submit to idle on {device})\n",
                passes.join(" + "),
                self.len().saturating_sub(usize::from(self.len() > 1)),
            ),
            _ => String::new(),
        }
    }
}
