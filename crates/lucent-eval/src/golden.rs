//! Comparing a rendered image with a committed reference PNG.

#[cfg(feature = "flip")]
use crate::EvalError;
use crate::FlipStats;
use image::codecs::png::PngEncoder;
use image::{ImageBuffer, ImageEncoder, PixelWithColorType};
use std::path::{Path, PathBuf};

/// The largest FLIP differences a golden test accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Limit on the FLIP mean.
    pub mean: f32,
    /// Limit on the FLIP 99th percentile.
    pub p99: f32,
    /// Limit on the FLIP 99.9th percentile: a wrong area of 0.1% of the
    /// image (a misplaced highlight, a missing shadow) pushes it to 0.3 or
    /// more while leaving the mean and the 99th percentile nearly alone.
    pub p999: f32,
}

impl Tolerance {
    /// Whether `stats` are within every limit.
    pub fn admits(&self, stats: &FlipStats) -> bool {
        stats.mean <= self.mean && stats.p99 <= self.p99 && stats.p999 <= self.p999
    }
}

impl Default for Tolerance {
    /// Calibrated on the goldens: lavapipe and llvmpipe GL agree exactly
    /// where no cube map is read, and a rounding change of one code in the
    /// shaders moves a golden by at most FLIP mean 0.0036, p99 0.017, p99.9
    /// 0.034. The limits leave room for a GPU that rounds differently, and
    /// still fail a 2% hue change, a shifted highlight and a missing shadow
    /// of a few hundred pixels (demos/tests/golden_mutations.rs).
    fn default() -> Self {
        Self { mean: 0.01, p99: 0.06, p999: 0.12 }
    }
}

/// What a passing check found.
#[derive(Clone, Debug, PartialEq)]
pub enum GoldenReport {
    /// The image matched within tolerance.
    Matched(FlipStats),
    /// `LUCENT_BLESS=1` was set and the reference was (re)written.
    Blessed(PathBuf),
}

/// True when `LUCENT_BLESS=1`, which `cargo xtask bless` sets.
pub fn bless_requested() -> bool {
    std::env::var("LUCENT_BLESS").is_ok_and(|v| v == "1")
}

#[cfg(feature = "flip")]
fn sibling(reference: &Path, suffix: &str) -> PathBuf {
    let stem = reference.file_stem().and_then(|s| s.to_str()).unwrap_or("image");
    reference.with_file_name(format!("{stem}-{suffix}.png"))
}

#[cfg(feature = "flip")]
fn save<P: PixelWithColorType<Subpixel = u8>>(img: &ImageBuffer<P, Vec<u8>>, path: &Path) -> Result<(), EvalError> {
    write_png(path, img).map_err(|e| EvalError::Image { path: path.to_path_buf(), reason: e.to_string() })
}

/// Writes an 8-bit image as PNG through lucent-file: a failed write (a full
/// disk) is an error naming the file and never leaves half an image.
pub fn write_png<P: PixelWithColorType<Subpixel = u8>>(
    path: &Path,
    image: &ImageBuffer<P, Vec<u8>>,
) -> Result<(), lucent_file::FileError> {
    lucent_file::write_atomically(path, |out| {
        PngEncoder::new(out)
            .write_image(image.as_raw(), image.width(), image.height(), P::COLOR_TYPE)
            .map_err(std::io::Error::other)
    })
}

/// Compares `actual` with the PNG at `reference`.
///
/// On a mismatch, `NAME-actual.png` and `NAME-difference.png` (the FLIP
/// error map) are written next to the reference so that the failure can be
/// looked at. With `LUCENT_BLESS=1` the reference is replaced instead.
#[cfg(feature = "flip")]
pub fn check_golden(
    reference: impl AsRef<Path>,
    actual: &image::RgbaImage,
    tolerance: Tolerance,
) -> Result<GoldenReport, EvalError> {
    let reference = reference.as_ref();
    if bless_requested() {
        if let Some(dir) = reference.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| EvalError::Image { path: dir.to_path_buf(), reason: e.to_string() })?;
        }
        save(actual, reference)?;
        return Ok(GoldenReport::Blessed(reference.to_path_buf()));
    }
    if !reference.exists() {
        return Err(EvalError::MissingReference(reference.to_path_buf()));
    }
    let expected = image::open(reference)
        .map_err(|e| EvalError::Image { path: reference.to_path_buf(), reason: e.to_string() })?
        .to_rgba8();
    let result = crate::flip(&expected, actual)?;
    let s = result.stats;
    // Remove stale failure images so that only current failures leave files.
    let (actual_path, diff_path) = (sibling(reference, "actual"), sibling(reference, "difference"));
    if tolerance.admits(&s) {
        let _ = std::fs::remove_file(&actual_path);
        let _ = std::fs::remove_file(&diff_path);
        return Ok(GoldenReport::Matched(s));
    }
    save(actual, &actual_path)?;
    save(&result.error_map, &diff_path)?;
    Err(EvalError::Mismatch {
        reference: reference.to_path_buf(),
        actual: actual_path,
        difference: diff_path,
        mean: s.mean,
        p99: s.p99,
        p999: s.p999,
        mean_limit: tolerance.mean,
        p99_limit: tolerance.p99,
        p999_limit: tolerance.p999,
    })
}
