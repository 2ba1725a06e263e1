//! Automatic quality: `--set quality=auto:ERR` picks the cheapest setting of
//! a demo's quality knobs whose error against the technique's ground truth
//! is within ERR, for the scene the other knobs describe, on this adapter.
//!
//! The pick comes from a sweep measured on that scene (each candidate's
//! error from its demo's [`Quality::errors`], its frame cost timed in
//! [`lucent_eval::interleaved`] rounds with a 95% interval, the charts' own
//! loop), never from a table written by hand. The sweep is cached on disk,
//! keyed by demo, knobs, candidates, image size and adapter, so a second run
//! with the same scene reads it instead of measuring again. The choice is
//! lucent-eval's [`Sweep::cheapest`](lucent_eval::Sweep::cheapest): the
//! first point of the sweep's Pareto front within the budget, where a
//! setting is faster than another only if their time intervals separate,
//! so settings that tie on time are ranked by error.

use crate::{Demo, DemoError, Knobs, ProgressLine, render_image};
use lucent_gpu::GpuContext;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What a demo lets `quality=auto` choose among.
#[derive(Clone, Debug, PartialEq)]
pub struct QualitySpace {
    /// The candidate settings, each a list of `knob=value` applied over the
    /// user's knobs.
    pub candidates: Vec<Vec<String>>,
    /// What the error measures, for the printout.
    pub error: &'static str,
}

/// Each candidate's error against the ground truth for the base knobs' scene.
pub(crate) type QualityErrors = fn(&GpuContext, &Knobs, &[Knobs]) -> Result<Vec<f64>, DemoError>;
/// One frame's cost for some knobs at a size, in milliseconds.
pub(crate) type QualityCost = fn(&GpuContext, &Knobs, (u32, u32)) -> Result<f64, DemoError>;

/// A demo's automatic quality: the settings it chooses among for a scene,
/// their error against the technique's ground truth, and their cost. Each
/// demo's is defined next to its ground truth (`*_truth.rs`).
#[derive(Clone, Copy)]
pub struct Quality {
    /// The candidates for the scene the knobs describe, and what their error measures.
    pub space: fn(&Knobs) -> QualitySpace,
    /// The error of each candidate (the base knobs with one candidate
    /// applied) against the ground truth for the base knobs' scene.
    pub errors: QualityErrors,
    /// What one frame of the knobs costs at a size, in milliseconds
    /// ([`frame_ms`] for most demos).
    pub cost: QualityCost,
}

impl QualitySpace {
    /// A space from one line of space-separated `knob=value` per candidate.
    pub fn from_lines(lines: &[&str], error: &'static str) -> Self {
        let candidates = lines.iter().map(|l| setting(l)).collect();
        Self { candidates, error }
    }

    /// Every candidate at each of the `msaa` counts `counts`, the count
    /// varying fastest.
    pub fn with_msaa(self, counts: &[&str]) -> Self {
        let candidates = (self.candidates.into_iter())
            .flat_map(|c| counts.iter().map(move |n| [c.clone(), vec![format!("msaa={n}")]].concat()))
            .collect();
        Self { candidates, ..self }
    }

    /// Every combination of one setting from each axis, the last axis
    /// varying fastest: a sweep of knobs that do not depend on each other.
    /// A setting is a line of space-separated `knob=value`, as in
    /// [`QualitySpace::from_lines`] (an empty one sets nothing).
    pub fn grid(axes: &[&[&str]], error: &'static str) -> Self {
        let mut candidates = vec![Vec::new()];
        for axis in axes {
            candidates = (candidates.into_iter())
                .flat_map(|c: Vec<String>| axis.iter().map(move |v| [c.clone(), setting(v)].concat()))
                .collect();
        }
        Self { candidates, error }
    }
}

/// The `knob=value` assignments of a line.
fn setting(line: &str) -> Vec<String> {
    line.split_whitespace().map(String::from).collect()
}

/// Timing rounds per candidate: the charts' rule ([`lucent_eval::INTERVAL_ROUNDS`]).
const ROUNDS: usize = lucent_eval::INTERVAL_ROUNDS;
/// Frames per timed render; the first (pipeline compilation) is left out.
pub(crate) const FRAMES: u32 = 3;
/// Bumped when the measurement changes, so old caches are not read.
const CACHE_FORMAT: &str = "lucent auto-quality sweep v1";

/// One measured candidate.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    /// Its `knob=value` settings.
    pub sets: Vec<String>,
    /// Frame cost: median, and its 95% interval, in milliseconds.
    pub ms: f64,
    /// Lower end of the interval.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Error against the ground truth.
    pub error: f64,
}

impl Measured {
    /// Its settings as one line, as the sweep and the cache name it.
    pub fn label(&self) -> String {
        self.sets.join(" ")
    }
}

/// What `quality=auto:ERR` chose.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// The cheapest candidate within the budget.
    pub chosen: Measured,
    /// The next cheaper candidate on the Pareto front, whose error is over
    /// the budget (none when the chosen one is the cheapest of all).
    pub next_cheaper: Option<Measured>,
    /// The whole sweep.
    pub sweep: Vec<Measured>,
    /// Whether the sweep was read from the cache.
    pub cached: bool,
    /// The cache file.
    pub cache: PathBuf,
    /// Why a measured sweep could not be written to the cache, if it could not.
    pub not_cached: Option<String>,
}

impl Choice {
    /// The lines a demo prints about its choice.
    pub fn describe(&self, demo: &str, budget: f64, what: &str) -> String {
        let mut s = String::new();
        let m = &self.chosen;
        let _ = writeln!(
            s,
            "{demo}: quality=auto:{budget}: chose {}: error {:.3e} ({what}), frame {:.2} ms [{:.2}, {:.2}]",
            m.label(),
            m.error,
            m.ms,
            m.lo,
            m.hi
        );
        match &self.next_cheaper {
            Some(n) => {
                let _ = writeln!(
                    s,
                    "{demo}: the next cheaper setting, {} ({:.2} ms), has error {:.3e}, over the budget",
                    n.label(),
                    n.ms,
                    n.error
                );
            }
            None => {
                let _ = writeln!(s, "{demo}: no setting is surely cheaper (the faster ones tie with it within noise)");
            }
        }
        let (n, cache) = (self.sweep.len(), self.cache.display());
        let _ = match (&self.not_cached, self.cached) {
            (_, true) => writeln!(s, "{demo}: the sweep of {n} settings was read from {cache}"),
            (None, false) => writeln!(s, "{demo}: the sweep of {n} settings was measured and written to {cache}"),
            (Some(why), false) => {
                writeln!(s, "{demo}: the sweep of {n} settings was measured, but could not be cached in {cache}: {why}")
            }
        };
        s
    }
}

/// Where sweeps are cached: `LUCENT_CACHE_DIR`, else the platform's cache
/// folder (`$XDG_CACHE_HOME/lucent`, `~/.cache/lucent`), else the temp folder.
pub fn cache_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("LUCENT_CACHE_DIR") {
        return PathBuf::from(dir);
    }
    if let Some(dir) = std::env::var_os("XDG_CACHE_HOME") {
        return PathBuf::from(dir).join("lucent");
    }
    if let Some(home) = std::env::var_os("HOME") {
        return PathBuf::from(home).join(".cache/lucent");
    }
    std::env::temp_dir().join("lucent-cache")
}

/// FNV-1a, 64 bits: a key that is the same on every run and every build
/// (std's hashers promise neither).
fn fnv1a(text: &str) -> u64 {
    fnv1a_bytes(text.as_bytes())
}

fn fnv1a_bytes(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
}

/// What the scene of `base` is, for the sweep's cache: every knob's value
/// (the scene, the light, the model's place), and for a file knob the
/// hash of the file's bytes as well as its path, so that a model or sky
/// edited in place is measured again while a copy of the same file at
/// another path is not.
fn scene_key(base: &Knobs) -> String {
    (0..base.specs().len())
        .filter_map(|i| {
            let assignment = base.assignment(i)?;
            Some(match base.path_at(i) {
                Some(path) => match std::fs::read(path) {
                    Ok(bytes) => format!("{assignment} #{:016x}", fnv1a_bytes(&bytes)),
                    Err(e) => format!("{assignment} ({e})"),
                },
                None => assignment,
            })
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn parse_cache(text: &str) -> Option<Vec<Measured>> {
    let mut lines = text.lines();
    if lines.next()? != CACHE_FORMAT {
        return None;
    }
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let [sets, ms, lo, hi, error] = f.as_slice() else { return None };
            let num = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
            Some(Measured {
                sets: sets.split(' ').map(String::from).collect(),
                ms: num(ms)?,
                lo: num(lo)?,
                hi: num(hi)?,
                error: num(error)?,
            })
        })
        .collect()
}

fn write_cache(rows: &[Measured]) -> String {
    let mut s = format!("{CACHE_FORMAT}\n");
    for m in rows {
        let _ = writeln!(s, "{}\t{}\t{}\t{}\t{}", m.label(), m.ms, m.lo, m.hi, m.error);
    }
    s
}

/// Writes the cache file (and its folder), whole or not at all.
fn store_cache(cache: &Path, rows: &[Measured]) -> Result<(), String> {
    let folder = cache.parent().unwrap_or(cache);
    std::fs::create_dir_all(folder).map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
    lucent_file::write_atomically(cache, |w| std::io::Write::write_all(w, write_cache(rows).as_bytes()))
        .map_err(|e| e.to_string())
}

/// The knobs of `base` with `sets` applied over them.
fn with_sets(base: &Knobs, sets: &[String]) -> Result<Knobs, DemoError> {
    let mut k = base.clone();
    for s in sets {
        k.set(s)?;
    }
    Ok(k)
}

/// A frame's cost: the sum of its passes' GPU times where the adapter has
/// timestamps, else the wall time from submit to idle.
pub fn frame_ms<D: Demo>(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<f64, DemoError> {
    let (_, times, passes) = render_image::<D>(ctx, knobs, size, FRAMES)?;
    let gpu: Option<f64> = if passes.is_empty() { None } else { passes.iter().map(|p| times.pass_median_ms(p)).sum() };
    gpu.or_else(|| times.median_ms()).ok_or(DemoError::Internal("a frame's render measured no time"))
}

/// Measures every candidate of `space` on the scene of `base`: its error,
/// then its frame cost at `size` in [`ROUNDS`] interleaved rounds.
fn measure<D: Demo>(
    ctx: &GpuContext,
    base: &Knobs,
    (quality, space): (&Quality, &QualitySpace),
    size: (u32, u32),
    shown: Option<&ProgressLine>,
) -> Result<Vec<Measured>, DemoError> {
    let knobs: Vec<Knobs> = space.candidates.iter().map(|c| with_sets(base, c)).collect::<Result<_, _>>()?;
    // One to five minutes on a software rasteriser: say where it is.
    let mut progress =
        crate::Progress::new(format!("{}: the quality sweep", D::NAME), 1 + (ROUNDS * knobs.len()) as u64)
            .shown_in(shown);
    progress.doing(&format!("the error of {} settings against the ground truth", knobs.len()));
    let errors = (quality.errors)(ctx, base, &knobs)?;
    progress.step(&format!("the error of {} settings", knobs.len()));
    if errors.len() != knobs.len() || errors.iter().any(|e| !e.is_finite()) {
        return Err(DemoError::Internal("a demo's quality errors are not one finite number per setting"));
    }
    let (count, mut calls) = (knobs.len(), 0);
    let times = lucent_eval::interleaved::<DemoError>(count, ROUNDS, |i| {
        calls += 1;
        let ms = (quality.cost)(ctx, &knobs[i], size)?;
        progress.step(&format!("timing round {} of {ROUNDS}, setting {} of {count}", (calls - 1) / count + 1, i + 1));
        Ok(ms)
    })?;
    Ok((space.candidates.iter().zip(times).zip(errors))
        .map(|((sets, t), error)| Measured { sets: sets.clone(), ms: t.median, lo: t.lo, hi: t.hi, error })
        .collect())
}

/// `rows` as a sweep of lucent-eval's, whose front and budget rule
/// ([`lucent_eval::Sweep::cheapest`]) make the choice: the setting chosen is
/// always on the front the charts draw.
pub fn sweep_of(rows: &[Measured]) -> lucent_eval::Sweep {
    let mut sweep = lucent_eval::Sweep::new("auto", "automatic quality", "error", "frame ms");
    for m in rows {
        sweep.push(m.label(), &[], lucent_eval::Timed { ms: m.ms, interval: Some((m.lo, m.hi)) }, m.error);
    }
    sweep
}

/// Chooses the cheapest setting of `D`'s quality knobs within `budget` for
/// the scene of `base`, at image `size`, measuring the sweep or reading it
/// from the cache.
pub fn choose<D: Demo>(ctx: &GpuContext, base: &Knobs, budget: f64, size: (u32, u32)) -> Result<Choice, DemoError> {
    choose_shown::<D>(ctx, base, budget, size, None)
}

/// [`choose`], keeping `shown` at the sweep's latest step for another
/// thread to show (the window's overlay, while its worker measures).
pub fn choose_shown<D: Demo>(
    ctx: &GpuContext,
    base: &Knobs,
    budget: f64,
    size: (u32, u32),
    shown: Option<&ProgressLine>,
) -> Result<Choice, DemoError> {
    let quality = D::QUALITY.ok_or_else(|| {
        DemoError::Usage(format!(
            "demo {} has no automatic quality; set its knobs yourself (see --knobs), or drop quality=auto",
            D::NAME
        ))
    })?;
    let space = D::quality_space(base).unwrap_or_else(|| (quality.space)(base));
    let key_text = format!(
        "{CACHE_FORMAT}\n{}\n{}\n{:?}\n{}x{}\n{}",
        D::NAME,
        scene_key(base),
        space.candidates,
        size.0,
        size.1,
        ctx.describe()
    );
    let cache = cache_dir().join(format!("{}-{:016x}.tsv", D::NAME, fnv1a(&key_text)));
    // A cache row is taken only for the candidate it names: a damaged or
    // edited file is measured again, never read as knobs.
    let fits = |rows: &Vec<Measured>| {
        rows.len() == space.candidates.len()
            && rows.iter().zip(&space.candidates).all(|(m, c)| m.label() == c.join(" "))
    };
    let read = std::fs::read_to_string(&cache).ok().map(|t| parse_cache(&t).filter(fits));
    if let Some(None) = read {
        lucent_file::note(&format!(
            "{}: the quality cache {} does not hold this sweep (damaged, or written by another version); measuring it again",
            D::NAME,
            cache.display()
        ));
    }
    let (rows, cached, not_cached) = match read.flatten() {
        Some(rows) => (rows, true, None),
        None => {
            let rows = measure::<D>(ctx, base, (&quality, &space), size, shown)?;
            // A cache that cannot be written costs the next run a sweep, not
            // this one its result; the report says which it was.
            let written = store_cache(&cache, &rows);
            (rows, false, written.err())
        }
    };
    let best = rows.iter().min_by(|a, b| a.error.total_cmp(&b.error)).expect("candidates are not empty");
    let cheapest = sweep_of(&rows).cheapest(budget).ok_or_else(|| {
        DemoError::Usage(format!(
            "quality=auto:{budget}: no setting of {} is within {budget} on this scene; the best, {}, has {} {:.3e}: raise the budget",
            D::NAME,
            best.label(),
            space.error,
            best.error
        ))
    })?;
    Ok(Choice {
        chosen: rows[cheapest.within].clone(),
        next_cheaper: cheapest.next_cheaper.map(|n| rows[n].clone()),
        sweep: rows,
        cached,
        cache,
        not_cached,
    })
}

#[cfg(test)]
mod tests {
    use super::{Measured, scene_key, store_cache};

    /// The sweep's cache follows the scene: a knob the sweep does not
    /// vary, and a model file's content, change its key; the same file
    /// unchanged gives the same key.
    #[test]
    fn the_cache_key_follows_the_knobs_and_the_model_files_content() {
        let dir = lucent_file::Scratch::new("lucent-lecture", "scene_key").unwrap();
        let model = dir.join("model.obj");
        std::fs::write(&model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let knobs = |sets: &[String]| crate::knobs_for::<crate::HwShadowMap>(sets).unwrap();
        let with_model = vec![format!("model={}", model.display())];
        let key = scene_key(&knobs(&with_model));
        assert_eq!(key, scene_key(&knobs(&with_model)), "the same scene, the same key");
        assert_ne!(key, scene_key(&knobs(&[])), "a model changes the key");
        let mut moved = with_model.clone();
        moved.push("light_radius=0.3".into());
        assert_ne!(key, scene_key(&knobs(&moved)), "a knob the sweep does not vary changes the key");
        std::fs::write(&model, "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert_ne!(key, scene_key(&knobs(&with_model)), "a model edited in place changes the key");
    }

    /// The quality cache under a full device, a file-size limit and a kill
    /// part-way: the old cache whole, every failure said naming the file.
    #[test]
    fn a_quality_cache_is_never_lost() {
        lucent_file::faults::assert_writer_keeps_files(
            "auto::tests::a_quality_cache_is_never_lost",
            "sweep.tsv",
            |path, v| {
                let rows: Vec<Measured> = (0..200 + 100 * v as usize)
                    .map(|k| Measured {
                        sets: vec![format!("samples={k}")],
                        ms: k as f64,
                        lo: 0.9,
                        hi: 1.1,
                        error: 0.01,
                    })
                    .collect();
                store_cache(path, &rows)
            },
        );
    }
}
