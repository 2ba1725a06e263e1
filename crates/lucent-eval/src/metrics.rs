//! FLIP, RMSE and PSNR on 8-bit images.

use crate::EvalError;
use image::{RgbImage, RgbaImage};

/// Summary of a FLIP error map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlipStats {
    /// Mean error, 0 (identical) to 1.
    pub mean: f32,
    /// 99th percentile of the per-pixel error.
    pub p99: f32,
    /// 99.9th percentile: sees a wrong area of 0.1% of the image (65 pixels
    /// at 256x256), which the mean and the 99th percentile let through.
    pub p999: f32,
    /// Largest per-pixel error.
    pub max: f32,
}

/// FLIP statistics and the error map, coloured with the magma palette.
pub struct FlipResult {
    /// The summary.
    pub stats: FlipStats,
    /// Per-pixel error as an image (black: none, yellow: large).
    pub error_map: RgbImage,
}

fn rgb(img: &RgbaImage) -> Vec<u8> {
    img.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect()
}

fn same_size(reference: &RgbaImage, test: &RgbaImage) -> Result<(), EvalError> {
    if reference.dimensions() != test.dimensions() {
        return Err(EvalError::SizeMismatch { expected: reference.dimensions(), actual: test.dimensions() });
    }
    Ok(())
}

/// FLIP of `test` against `reference` (alpha is ignored), viewed at
/// nv-flip's default of 67 pixels per degree (a 0.7 m viewing distance from
/// a 24-inch 4K monitor).
#[cfg(feature = "flip")]
pub fn flip(reference: &RgbaImage, test: &RgbaImage) -> Result<FlipResult, EvalError> {
    let map = flip_map(reference, test)?;
    let (w, h) = reference.dimensions();
    let mut pool = nv_flip::FlipPool::from_image(&map);
    let stats = FlipStats {
        mean: pool.mean(),
        p99: pool.get_percentile(0.99, false),
        p999: pool.get_percentile(0.999, false),
        max: pool.max_value(),
    };
    let colored = map.apply_color_lut(&nv_flip::magma_lut());
    let error_map = RgbImage::from_raw(w, h, colored.to_vec()).expect("nv-flip returns w*h*3 bytes");
    Ok(FlipResult { stats, error_map })
}

/// FLIP of `test` against `reference` pixel by pixel, row by row, each
/// error in 0..=1: what [`flip`] summarises, for a mean over a part of the
/// image (its silhouettes, say) that no filter of the error spreads into.
#[cfg(feature = "flip")]
pub fn flip_per_pixel(reference: &RgbaImage, test: &RgbaImage) -> Result<Vec<f32>, EvalError> {
    Ok(flip_map(reference, test)?.to_vec())
}

#[cfg(feature = "flip")]
fn flip_map(reference: &RgbaImage, test: &RgbaImage) -> Result<nv_flip::FlipImageFloat, EvalError> {
    same_size(reference, test)?;
    let (w, h) = reference.dimensions();
    let r = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference));
    let t = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    Ok(nv_flip::flip(r, t, nv_flip::DEFAULT_PIXELS_PER_DEGREE))
}

/// Root-mean-square difference of the RGB channels, in [0, 1] units.
pub fn rmse(reference: &RgbaImage, test: &RgbaImage) -> Result<f64, EvalError> {
    same_size(reference, test)?;
    let (a, b) = (rgb(reference), rgb(test));
    if a.is_empty() {
        return Ok(0.0);
    }
    let sum: f64 = a.iter().zip(&b).map(|(&x, &y)| ((f64::from(x) - f64::from(y)) / 255.0).powi(2)).sum();
    Ok((sum / a.len() as f64).sqrt())
}

/// Peak signal-to-noise ratio in dB; infinite for identical images.
pub fn psnr(reference: &RgbaImage, test: &RgbaImage) -> Result<f64, EvalError> {
    let e = rmse(reference, test)?;
    Ok(if e == 0.0 { f64::INFINITY } else { -20.0 * e.log10() })
}
