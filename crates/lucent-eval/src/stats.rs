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
