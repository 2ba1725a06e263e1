//! Frame and pass times, reported as medians because software rasterisers
//! and shared machines are noisy (single frames vary by 2x on lavapipe).
//! GPU-free: lucent-gpu's `PassTimer::time_frame` gives the figures of
//! one frame, and this keeps them.

use crate::median_after_warmup;
use std::collections::VecDeque;
use std::time::Duration;

/// Times of rendered frames: the wall time from submit until the GPU is
/// idle, and each pass's GPU time when timestamp queries exist.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameTimes {
    wall_ms: Vec<f64>,
    passes: Vec<(&'static str, Vec<f64>)>,
    /// For each pass, the frames (indices into `wall_ms`) it ran in.
    ran_in: Vec<(&'static str, Vec<usize>)>,
    /// CPU work timed apart: for each name, `(frame, milliseconds)` of
    /// the frames it was done in.
    cpu: Vec<(&'static str, Vec<(usize, f64)>)>,
    /// The demo's own line on the frames (see `Demo::report`).
    note: Option<String>,
}

impl FrameTimes {
    /// Records one frame.
    pub fn push(&mut self, wall: Duration, passes: &[(&'static str, f64)]) {
        self.wall_ms.push(wall.as_secs_f64() * 1e3);
        let frame = self.wall_ms.len() - 1;
        for &(name, ms) in passes {
            match self.passes.iter_mut().find(|(n, _)| *n == name) {
                Some((_, v)) => v.push(ms),
                None => self.passes.push((name, vec![ms])),
            }
            match self.ran_in.iter_mut().find(|(n, _)| *n == name) {
                Some((_, v)) => v.push(frame),
                None => self.ran_in.push((name, vec![frame])),
            }
        }
    }

    /// Records the CPU work of the frame pushed last (`(name,
    /// milliseconds)`, lucent-gpu's `TimedFrame::cpu`): work a frame did
    /// not do (a kept result) is left out of it.
    pub fn push_cpu(&mut self, work: &[(&'static str, f64)]) {
        let Some(frame) = self.wall_ms.len().checked_sub(1) else { return };
        for &(name, ms) in work {
            match self.cpu.iter_mut().find(|(n, _)| *n == name) {
                Some((_, v)) => v.push((frame, ms)),
                None => self.cpu.push((name, vec![(frame, ms)])),
            }
        }
    }

    /// The names of the CPU work recorded, in the order first seen.
    pub fn cpu_names(&self) -> Vec<&'static str> {
        self.cpu.iter().map(|(n, _)| *n).collect()
    }

    /// Median CPU time of work `name` over the frames after the first that
    /// did it: its cost when it is done. `None` if no such frame.
    pub fn cpu_median_ms(&self, name: &str) -> Option<f64> {
        let (_, v) = self.cpu.iter().find(|(n, _)| *n == name)?;
        let later: Vec<f64> = v.iter().filter(|(f, _)| *f >= self.warmup()).map(|(_, ms)| *ms).collect();
        median_after_warmup(&later, 0)
    }

    /// How many of the frames after the first did work `name`.
    pub fn cpu_runs(&self, name: &str) -> usize {
        self.cpu
            .iter()
            .find(|(n, _)| *n == name)
            .map_or(0, |(_, v)| v.iter().filter(|(f, _)| *f >= self.warmup()).count())
    }

    /// Adds the demo's own line to the report.
    pub fn set_note(&mut self, note: Option<String>) {
        self.note = note;
    }

    /// Frames recorded.
    pub fn len(&self) -> usize {
        self.wall_ms.len()
    }

    /// True before the first frame.
    pub fn is_empty(&self) -> bool {
        self.wall_ms.is_empty()
    }

    /// The first frame pays for pipeline compilation and uploads; it is left
    /// out whenever there are others.
    fn warmup(&self) -> usize {
        usize::from(self.wall_ms.len() > 1)
    }

    /// Median wall time per frame in milliseconds.
    pub fn median_ms(&self) -> Option<f64> {
        median_after_warmup(&self.wall_ms, self.warmup())
    }

    /// Median GPU time of pass `name` in milliseconds, if it was timed.
    pub fn pass_median_ms(&self, name: &str) -> Option<f64> {
        let (_, v) = self.passes.iter().find(|(n, _)| *n == name)?;
        median_after_warmup(v, usize::from(v.len() > 1))
    }

    /// Mean GPU time of pass `name` per frame over the frames after the
    /// first, a frame that skipped it (its kept result was up to date)
    /// counting zero: what a pass run every Nth frame costs a frame on
    /// average, where its median over the frames it ran in is its cost
    /// when it runs. `None` if it was not timed or there is one frame.
    pub fn pass_mean_per_frame_ms(&self, name: &str) -> Option<f64> {
        let (_, times) = self.passes.iter().find(|(n, _)| *n == name)?;
        let (_, frames) = self.ran_in.iter().find(|(n, _)| *n == name)?;
        let later = self.wall_ms.len().checked_sub(1).filter(|&n| n > 0)?;
        let sum: f64 = times.iter().zip(frames).filter(|(_, f)| **f > 0).map(|(t, _)| t).sum();
        Some(sum / later as f64)
    }

    /// The lines printed by `--frames N`: one per pass, then the frame.
    pub fn report(&self, passes: &[&str], device: &str) -> String {
        let frames = self.len().saturating_sub(self.warmup());
        let mut s = String::new();
        for name in passes {
            let runs = self.passes.iter().find(|(n, _)| n == name).map_or(0, |(_, v)| v.len());
            match self.pass_median_ms(name) {
                Some(ms) if runs == self.len() => {
                    s += &format!("{name}: median {ms:.3} ms GPU time (timestamp queries) over {frames} frames\n")
                }
                // The plan skipped the pass on some frames: its result was up to date.
                Some(ms) => {
                    s += &format!(
                        "{name}: ran in {runs} of {} frames (skipped while its result was up to date), median {ms:.3} ms GPU time\n",
                        self.len()
                    )
                }
                None if self.passes.is_empty() => {
                    s += &format!("{name}: no GPU timestamps on this adapter; see the frame time below\n")
                }
                None => s += &format!("{name}: did not run in {} frames\n", self.len()),
            }
        }
        let later = self.len().saturating_sub(self.warmup());
        for name in self.cpu_names() {
            match self.cpu_median_ms(name) {
                Some(ms) if self.cpu_runs(name) == later => {
                    s += &format!("{name}: median {ms:.3} ms on the CPU (Instant) over {frames} frames\n")
                }
                Some(ms) => {
                    s += &format!(
                        "{name}: done in {} of {later} frames (skipped while its result was up to date), median {ms:.3} ms on the CPU\n",
                        self.cpu_runs(name)
                    )
                }
                None => s += &format!("{name}: not done after the first frame\n"),
            }
        }
        if let Some(ms) = self.median_ms() {
            s += &format!(
                "frame: median {ms:.3} ms wall time from submit to idle over {frames} frames (first frame excluded) on {device}\n"
            );
        }
        if let Some(note) = &self.note {
            s += note;
            s.push('\n');
        }
        s
    }
}

/// The last frames of a running window, for a live readout of the frame
/// time, each pass's GPU time and each timed part of the CPU's work as a
/// median with its 95% interval.
///
/// Only the newest `capacity` frames count, so a setting changed a few
/// frames ago is what the figures show once its frames fill the window; a
/// pass or CPU work that did not run in a frame (its kept result was up to
/// date) keeps the times of the frames it ran in, its cost when it runs.
#[derive(Clone, Debug, PartialEq)]
pub struct RecentFrames {
    capacity: usize,
    wall_ms: VecDeque<f64>,
    passes: Named,
    cpu: Named,
    /// The passes timed in the newest frame.
    last: Vec<&'static str>,
}

/// Times by name, the newest `capacity` of each, in the order first seen.
#[derive(Clone, Debug, Default, PartialEq)]
struct Named(Vec<(&'static str, VecDeque<f64>)>);

impl Named {
    fn push(&mut self, capacity: usize, name: &'static str, ms: f64) {
        let times = match self.0.iter().position(|(n, _)| *n == name) {
            Some(i) => &mut self.0[i].1,
            None => {
                self.0.push((name, VecDeque::new()));
                &mut self.0.last_mut().expect("just pushed").1
            }
        };
        if times.len() == capacity {
            times.pop_front();
        }
        times.push_back(ms);
    }

    fn times(&self, name: &str) -> Option<&VecDeque<f64>> {
        self.0.iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    fn interval(&self, name: &str) -> Option<crate::Interval> {
        crate::median_interval(&self.times(name)?.iter().copied().collect::<Vec<_>>())
    }

    fn runs(&self, name: &str) -> usize {
        self.times(name).map_or(0, VecDeque::len)
    }
}

impl RecentFrames {
    /// Keeps the newest `capacity` frames (at least one).
    pub fn new(capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self { capacity, wall_ms: VecDeque::new(), passes: Named::default(), cpu: Named::default(), last: Vec::new() }
    }

    /// Records one frame: its wall time and each timed pass's GPU time.
    pub fn push(&mut self, wall: Duration, passes: &[(&'static str, f64)]) {
        if self.wall_ms.len() == self.capacity {
            self.wall_ms.pop_front();
        }
        self.wall_ms.push_back(wall.as_secs_f64() * 1e3);
        self.last.clear();
        for &(name, ms) in passes {
            self.passes.push(self.capacity, name, ms);
            self.last.push(name);
        }
    }

    /// Records the CPU work of the frame [`Self::push`] recorded last:
    /// `(work, milliseconds)`, as lucent-gpu's `TimedFrame::cpu` lists it.
    pub fn push_cpu(&mut self, work: &[(&'static str, f64)]) {
        for &(name, ms) in work {
            self.cpu.push(self.capacity, name, ms);
        }
    }

    /// Forgets every frame (after a change that makes the old times another setting's).
    pub fn clear(&mut self) {
        self.wall_ms.clear();
        self.passes.0.clear();
        self.cpu.0.clear();
        self.last.clear();
    }

    /// Frames held.
    pub fn len(&self) -> usize {
        self.wall_ms.len()
    }

    /// True when no frame is held.
    pub fn is_empty(&self) -> bool {
        self.wall_ms.is_empty()
    }

    /// The wall time per frame: median and 95% interval.
    pub fn frame(&self) -> Option<crate::Interval> {
        crate::median_interval(&self.wall_ms.iter().copied().collect::<Vec<_>>())
    }

    /// Pass `name`'s GPU time over the frames it ran in: median and 95% interval.
    pub fn pass(&self, name: &str) -> Option<crate::Interval> {
        self.passes.interval(name)
    }

    /// How many of the held frames pass `name` was timed in.
    pub fn pass_runs(&self, name: &str) -> usize {
        self.passes.runs(name)
    }

    /// Whether pass `name` was timed in the newest frame.
    pub fn ran_last(&self, name: &str) -> bool {
        self.last.contains(&name)
    }

    /// The CPU work timed, in the order first seen.
    pub fn cpu_names(&self) -> Vec<&'static str> {
        self.cpu.0.iter().map(|(n, _)| *n).collect()
    }

    /// CPU work `name`'s time over the frames that did it: median and 95% interval.
    pub fn cpu(&self, name: &str) -> Option<crate::Interval> {
        self.cpu.interval(name)
    }

    /// How many times CPU work `name` is held (at most the capacity).
    pub fn cpu_runs(&self, name: &str) -> usize {
        self.cpu.runs(name)
    }
}

#[cfg(test)]
mod tests {
    use super::{FrameTimes, RecentFrames};
    use std::time::Duration;

    /// Only the newest frames count, and a pass skipped in a frame keeps
    /// the times of the frames it ran in.
    #[test]
    fn recent_frames_hold_the_newest_and_a_skipped_pass_keeps_its_runs() {
        let mut r = RecentFrames::new(5);
        for frame in 0..12 {
            let passes = [("eye", frame as f64), ("map", 100.0)];
            let ran = if frame == 0 { &passes[..] } else { &passes[..1] };
            r.push(Duration::from_millis(frame), ran);
        }
        assert_eq!(r.len(), 5);
        // Frames 7 to 11: the median is 9, the five samples' full range its interval.
        let frame = r.frame().unwrap();
        assert_eq!((frame.median, frame.lo, frame.hi), (9.0, 7.0, 11.0));
        assert_eq!(r.pass("eye").unwrap().median, 9.0);
        assert_eq!(r.pass("map").unwrap().median, 100.0);
        assert_eq!(r.pass_runs("map"), 1);
        assert!(r.ran_last("eye") && !r.ran_last("map"));
        r.clear();
        assert!(r.is_empty() && r.pass("eye").is_none());
    }

    /// CPU work is held like the passes: the newest of each, a work done in
    /// some frames keeping the times of those, and `clear` forgets it.
    #[test]
    fn recent_frames_hold_the_cpu_work_apart_from_the_passes() {
        let mut r = RecentFrames::new(3);
        for frame in 0..10 {
            r.push(Duration::from_millis(1), &[("eye", 1.0)]);
            let work = [("recording", frame as f64), ("tree", 500.0 + frame as f64)];
            r.push_cpu(if frame % 4 == 0 { &work[..] } else { &work[..1] });
        }
        assert_eq!(r.cpu_names(), ["recording", "tree"]);
        // Frames 7, 8, 9; the tree in frames 0, 4 and 8.
        assert_eq!(r.cpu("recording").map(|i| (i.median, i.lo, i.hi)), Some((8.0, 7.0, 9.0)));
        assert_eq!(r.cpu("tree").map(|i| i.median), Some(504.0));
        assert_eq!((r.cpu_runs("recording"), r.cpu_runs("tree"), r.cpu_runs("eye")), (3, 3, 0));
        assert!(r.pass("recording").is_none() && r.cpu("eye").is_none(), "passes and CPU work apart");
        r.clear();
        assert!(r.cpu_names().is_empty() && r.cpu("tree").is_none());
    }

    /// A pass that ran in frames 0, 4 and 8 of 9 costs the eight frames
    /// after the first its two later runs, an eighth each on average.
    #[test]
    fn a_pass_run_every_nth_frame_costs_a_frame_its_share() {
        let mut t = FrameTimes::default();
        for frame in 0..9 {
            let capture = [("capture", 10.0 + frame as f64), ("main", 1.0)];
            let passes = if frame % 4 == 0 { &capture[..] } else { &capture[1..] };
            t.push(Duration::from_millis(5), passes);
        }
        assert_eq!(t.pass_mean_per_frame_ms("capture"), Some((14.0 + 18.0) / 8.0));
        assert_eq!(t.pass_mean_per_frame_ms("main"), Some(1.0));
        assert_eq!(t.pass_mean_per_frame_ms("absent"), None);
    }

    /// CPU work done in some frames: its median over the later frames that
    /// did it, the first frame left out, and the report says how often.
    #[test]
    fn cpu_work_is_kept_per_frame_and_a_skipped_one_is_counted_apart() {
        let mut t = FrameTimes::default();
        t.push_cpu(&[("before any frame", 1.0)]);
        for frame in 0..5 {
            t.push(Duration::from_millis(5), &[]);
            let tree = [("graph", 0.5 + frame as f64), ("tree", 100.0 * (frame + 1) as f64)];
            t.push_cpu(if frame % 2 == 0 { &tree[..] } else { &tree[..1] });
        }
        assert_eq!(t.cpu_names(), ["graph", "tree"]);
        // Frames 1 to 4: 1.5, 2.5, 3.5, 4.5.
        assert_eq!(t.cpu_median_ms("graph"), Some(3.0));
        // The tree in frames 2 and 4 (frame 0 is the warm-up): 300 and 500.
        assert_eq!(t.cpu_median_ms("tree"), Some(400.0));
        assert_eq!((t.cpu_runs("graph"), t.cpu_runs("tree")), (4, 2));
        assert_eq!(t.cpu_median_ms("before any frame"), None);
        let report = t.report(&[], "test");
        assert!(report.contains("graph: median 3.000 ms on the CPU"), "{report}");
        assert!(report.contains("tree: done in 2 of 4 frames"), "{report}");
    }
}
