//! How wrong a shadow is: a shadow map's visibility against ray-traced
//! visibility, pixel for pixel.

use crate::EvalError;

/// Misclassified and mis-weighted pixels of a shadow, over its receivers.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadowErrors {
    /// Pixels counted: receivers (see [`shadow_errors`]).
    pub receivers: usize,
    /// Lit in the reference (visibility >= 0.5), drawn shadowed: shadow acne.
    pub acne: usize,
    /// Shadowed in the reference, drawn lit: light leaks and peter-panning.
    pub leaks: usize,
    /// Mean absolute visibility difference.
    pub mean_abs: f64,
    /// 99th percentile of the absolute visibility difference.
    pub p99_abs: f64,
    /// Receivers in the reference's penumbra (visibility strictly between 0 and 1).
    pub penumbra: usize,
    /// Mean absolute visibility difference over the penumbra: where soft
    /// shadows differ, which the mean over every receiver dilutes.
    pub penumbra_mean_abs: f64,
}

impl ShadowErrors {
    /// Acne as a fraction of the receivers.
    pub fn acne_fraction(&self) -> f64 {
        self.acne as f64 / self.receivers.max(1) as f64
    }

    /// Leaks as a fraction of the receivers.
    pub fn leak_fraction(&self) -> f64 {
        self.leaks as f64 / self.receivers.max(1) as f64
    }

    /// Acne and leaks together: the pixels whose shadow state is wrong.
    pub fn wrong_fraction(&self) -> f64 {
        (self.acne + self.leaks) as f64 / self.receivers.max(1) as f64
    }
}

/// Compares a shadow map's per-pixel visibility `test` (in [0, 1]) with the
/// reference's `(visibility, object + 1, receiver)` pixels
/// (`lucent_reference::light_visibility`). Only receivers count (blue 1:
/// facing the light, inside its cone), and of them only object `object`'s
/// when one is given. A pixel's state is lit at visibility >= 0.5.
pub fn shadow_errors(test: &[f32], reference: &[[f32; 3]], object: Option<usize>) -> Result<ShadowErrors, EvalError> {
    if test.len() != reference.len() {
        return Err(EvalError::SizeMismatch { expected: (reference.len() as u32, 1), actual: (test.len() as u32, 1) });
    }
    let mut errors = ShadowErrors::default();
    let mut diffs = Vec::new();
    for (&t, r) in test.iter().zip(reference) {
        let receiver = r[2] > 0.5 && object.is_none_or(|o| (r[1] - (o as f32 + 1.0)).abs() < 0.5);
        if !receiver {
            continue;
        }
        let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
        errors.receivers += 1;
        let (lit_ref, lit_test) = (r[0] >= 0.5, t >= 0.5);
        errors.acne += usize::from(lit_ref && !lit_test);
        errors.leaks += usize::from(!lit_ref && lit_test);
        let diff = f64::from((t - r[0]).abs());
        if r[0] > 0.0 && r[0] < 1.0 {
            errors.penumbra += 1;
            errors.penumbra_mean_abs += diff;
        }
        diffs.push(diff);
    }
    errors.penumbra_mean_abs /= errors.penumbra.max(1) as f64;
    if !diffs.is_empty() {
        errors.mean_abs = diffs.iter().sum::<f64>() / diffs.len() as f64;
        diffs.sort_by(f64::total_cmp);
        errors.p99_abs = diffs[((diffs.len() - 1) as f64 * 0.99).round() as usize];
    }
    Ok(errors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acne_and_leaks_are_told_apart_and_non_receivers_ignored() {
        let reference = [[1.0, 1.0, 1.0], [0.0, 1.0, 1.0], [1.0, 2.0, 1.0], [0.0, 1.0, 0.0], [0.2, 1.0, 1.0]];
        let test = [0.2, 0.9, 1.0, 1.0, 0.2];
        let e = shadow_errors(&test, &reference, None).unwrap();
        assert_eq!((e.receivers, e.acne, e.leaks, e.penumbra), (4, 1, 1, 1));
        assert!((e.penumbra_mean_abs - 0.0).abs() < 1e-6, "{e:?}");
        assert!((e.mean_abs - (0.8 + 0.9) / 4.0).abs() < 1e-6, "{e:?}");
        let soft = shadow_errors(&[0.5], &[[0.2, 1.0, 1.0]], None).unwrap();
        assert!((soft.penumbra_mean_abs - 0.3).abs() < 1e-6, "{soft:?}");
        let floor = shadow_errors(&test, &reference, Some(0)).unwrap();
        assert_eq!((floor.receivers, floor.acne, floor.leaks), (3, 1, 1));
        assert!(shadow_errors(&test[..2], &reference, None).is_err());
    }
}
