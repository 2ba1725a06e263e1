use std::path::PathBuf;
use thiserror::Error;

/// Why a comparison could not be made or did not pass.
#[derive(Debug, Error)]
pub enum EvalError {
    /// The two images differ in size.
    #[error("cannot compare a {actual:?} image with a {expected:?} reference; render at the reference's size")]
    SizeMismatch {
        /// Reference width and height.
        expected: (u32, u32),
        /// Test width and height.
        actual: (u32, u32),
    },
    /// There is no reference image yet.
    #[error("no reference image at {0}; run `cargo xtask bless`, then look at the new image before committing it")]
    MissingReference(PathBuf),
    /// An image file could not be read or written.
    #[error("{path}: {reason}")]
    Image {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// The image differs from its reference by more than the tolerance.
    #[error(
        "{reference} differs: FLIP mean {mean:.4} (limit {mean_limit}), 99th percentile {p99:.4} (limit {p99_limit}), \
         99.9th percentile {p999:.4} (limit {p999_limit}); \
         wrote {actual} and {difference}. If the change is intended, run `cargo xtask bless` and review the image"
    )]
    Mismatch {
        /// The reference file.
        reference: PathBuf,
        /// Where the rendered image was written.
        actual: PathBuf,
        /// Where the FLIP error map was written.
        difference: PathBuf,
        /// Measured FLIP mean.
        mean: f32,
        /// Measured 99th percentile.
        p99: f32,
        /// Allowed mean.
        mean_limit: f32,
        /// Allowed 99th percentile.
        p99_limit: f32,
        /// Measured 99.9th percentile.
        p999: f32,
        /// Allowed 99.9th percentile.
        p999_limit: f32,
    },
    /// A setting's timing rounds gave no finite time (a timer that never
    /// measured, or a clock that failed): a bug of the caller's timing.
    #[error("setting {setting} gave no finite time in {rounds} rounds; its timer measured nothing")]
    NoFiniteTime {
        /// The setting's index.
        setting: usize,
        /// The rounds it was timed in.
        rounds: usize,
    },
    /// A chart could not be drawn or written.
    #[error("cannot write chart {path}: {reason}")]
    Chart {
        /// The file (or `<font>`).
        path: PathBuf,
        /// Why.
        reason: String,
    },
}
