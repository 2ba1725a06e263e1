//! Long work says where it is: which step, how many are left and about how
//! long, as a bar on a terminal (indicatif) and as a plain line every few
//! seconds otherwise (a log, a CI job). Nothing for work that ends quickly.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Work shorter than this says nothing.
const QUIET_FOR: Duration = Duration::from_secs(2);
/// A plain line at most this often.
const LINE_EVERY: Duration = Duration::from_secs(5);

/// The progress of `total` steps of one piece of work, on standard error.
pub struct Progress {
    what: String,
    total: u64,
    done: u64,
    start: Instant,
    last_line: Option<Instant>,
    bar: Option<ProgressBar>,
    terminal: bool,
    shown: Option<ProgressLine>,
}

/// The latest line of a piece of work, for another thread to show: the
/// window's overlay shows the quality sweep its worker measures.
#[derive(Clone, Debug, Default)]
pub struct ProgressLine(Arc<Mutex<Option<String>>>);

impl ProgressLine {
    /// "WHAT: 12 of 40 (STEP), about 1 min 5 s left", once a step is done.
    pub fn latest(&self) -> Option<String> {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    fn set(&self, line: String) {
        *self.0.lock().unwrap_or_else(|e| e.into_inner()) = Some(line);
    }
}

impl Progress {
    /// Starts counting `total` steps of `what` ("diffuse: the quality sweep").
    pub fn new(what: impl Into<String>, total: u64) -> Self {
        let terminal = std::io::stderr().is_terminal();
        Self {
            what: what.into(),
            total,
            done: 0,
            start: Instant::now(),
            last_line: None,
            bar: None,
            terminal,
            shown: None,
        }
    }

    /// Also keeps `line` at the latest step, every step (a window shows it).
    pub fn shown_in(mut self, line: Option<&ProgressLine>) -> Self {
        self.shown = line.cloned();
        self
    }

    /// Says which step has begun, for a step long enough to want saying
    /// before it ends (the errors of a sweep against its ground truth):
    /// in the shown line only; the bar and the plain lines count steps done.
    pub fn doing(&self, step: &str) {
        if let Some(shown) = &self.shown {
            shown.set(format!("{}: {} of {} done, now {step}", self.what, self.done, self.total));
        }
    }

    /// One more step done, `step` saying which ("setting 3 of 12, round 2").
    pub fn step(&mut self, step: &str) {
        self.done = (self.done + 1).min(self.total);
        let elapsed = self.start.elapsed();
        if let Some(shown) = &self.shown {
            shown.set(self.line(step, elapsed));
        }
        if elapsed < QUIET_FOR || self.done == self.total {
            return;
        }
        if self.terminal {
            let bar = self.bar.get_or_insert_with(|| {
                let bar = ProgressBar::new(self.total);
                if let Ok(style) = ProgressStyle::with_template("{prefix} {wide_bar} {pos}/{len} {msg} ({eta} left)") {
                    bar.set_style(style);
                }
                bar.set_prefix(self.what.clone());
                bar
            });
            bar.set_position(self.done);
            bar.set_message(step.to_string());
        } else if self.last_line.is_none_or(|t| t.elapsed() >= LINE_EVERY) {
            self.last_line = Some(Instant::now());
            lucent_file::note(&self.line(step, elapsed));
        }
    }

    /// "WHAT: 12 of 40 (STEP), about 1 min 5 s left".
    fn line(&self, step: &str, elapsed: Duration) -> String {
        let left = elapsed.as_secs_f64() / self.done.max(1) as f64 * (self.total - self.done) as f64;
        format!("{}: {} of {} ({step}), about {} left", self.what, self.done, self.total, say_seconds(left))
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// "45 s", "3 min 20 s", "1 h 5 min".
fn say_seconds(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {} s", s / 60, s % 60),
        _ => format!("{} h {} min", s / 3600, s / 60 % 60),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn seconds_are_said_in_the_largest_units() {
        assert_eq!(
            [0.4, 45.0, 200.0, 3900.0].map(super::say_seconds),
            ["0 s", "45 s", "3 min 20 s", "1 h 5 min"].map(String::from)
        );
    }
}
