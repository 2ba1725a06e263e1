//! Summaries of repeated timings.

/// The median of `samples` after dropping the first `warmup` (which pay for
/// pipeline compilation, uploads and cold caches). `None` when nothing is
/// left. The median, not the mean, because one descheduled frame on a
/// shared machine can be ten times slower than the rest.
pub fn median_after_warmup(samples: &[f64], warmup: usize) -> Option<f64> {
    let mut v: Vec<f64> = samples.iter().skip(warmup).copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let mid = v.len() / 2;
    Some(if v.len().is_multiple_of(2) { 0.5 * (v[mid - 1] + v[mid]) } else { v[mid] })
}

/// A median with a distribution-free confidence interval: the interval
/// between two order statistics of the samples, which holds the true median
/// with probability `confidence` whatever the distribution (the samples
/// need only be independent draws of it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// The samples' median.
    pub median: f64,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Probability that [lo, hi] holds the true median: at least 0.95 from
    /// 6 samples on; below that the full range, and what it covers (0.94
    /// for 5 samples, 0.75 for 3).
    pub confidence: f64,
}

impl Interval {
    /// Whether the two intervals share no point: only then does one
    /// setting rank above the other.
    pub fn separated(&self, other: &Interval) -> bool {
        self.hi < other.lo || other.hi < self.lo
    }
}

/// Rounds of timing per setting for [`interleaved`]: 9 is the fewest for
/// which the interval from the second-smallest to the second-largest time
/// holds the median with 95% confidence (96.1%).
pub const INTERVAL_ROUNDS: usize = 9;

/// Times `settings` settings in `rounds` interleaved rounds (every setting
/// once per round, in order) and gives each setting's median with its
/// confidence interval ([`median_interval`]). `time(i)` is one measurement
/// of setting `i` (itself usually a median over frames). On a shared
/// machine a burst of load then lands on one round of several settings
/// rather than on every frame of one; the median over rounds drops it, and
/// the interval says how far apart two settings must be to rank. The one
/// timing loop of lucent's charts and of automatic quality.
pub fn interleaved<E: From<crate::EvalError>>(
    settings: usize,
    rounds: usize,
    mut time: impl FnMut(usize) -> Result<f64, E>,
) -> Result<Vec<Interval>, E> {
    let mut samples = vec![Vec::with_capacity(rounds); settings];
    for _ in 0..rounds {
        for (i, s) in samples.iter_mut().enumerate() {
            s.push(time(i)?);
        }
    }
    (samples.iter().enumerate())
        .map(|(setting, s)| median_interval(s).ok_or(crate::EvalError::NoFiniteTime { setting, rounds }.into()))
        .collect()
}

/// The median of the finite `samples` and the narrowest interval between
/// order statistics `x(j)` and `x(n - 1 - j)` that holds the true median
/// with probability 0.95 (`1 - 2 P(Binomial(n, 1/2) <= j)`), or the full
/// range when even that is less. `None` without finite samples.
pub fn median_interval(samples: &[f64]) -> Option<Interval> {
    let mut v: Vec<f64> = samples.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = median_after_warmup(&v, 0)?;
    // P(Binomial(n, 1/2) <= j), accumulated term by term.
    let coverage = |j: usize| {
        let mut term = 0.5f64.powi(n as i32);
        let mut cdf = term;
        for k in 0..j {
            term *= (n - k) as f64 / (k + 1) as f64;
            cdf += term;
        }
        1.0 - 2.0 * cdf
    };
    let mut j = 0;
    while j + 1 < n / 2 && coverage(j + 1) >= 0.95 {
        j += 1;
    }
    Some(Interval { median, lo: v[j], hi: v[n - 1 - j], confidence: coverage(j) })
}

/// Fraction of positions where two masks disagree: for shadows, the share
/// of pixels classified lit in one image and shadowed in the other.
pub fn misclassified_fraction(reference: &[bool], test: &[bool]) -> Result<f64, crate::EvalError> {
    if reference.len() != test.len() {
        return Err(crate::EvalError::SizeMismatch {
            expected: (reference.len() as u32, 1),
            actual: (test.len() as u32, 1),
        });
    }
    if reference.is_empty() {
        return Ok(0.0);
    }
    let wrong = reference.iter().zip(test).filter(|(a, b)| a != b).count();
    Ok(wrong as f64 / reference.len() as f64)
}
