//! Measuring techniques: image metrics, colour differences (CIEDE2000),
//! golden-image checks, timing statistics, parameter sweeps with their
//! Pareto fronts, and charts.
//!
//! FLIP (NVIDIA's perceptual difference, through `nv-flip`) is the main
//! image metric: its mean says how different two images look overall, and
//! a high percentile catches a small region that is badly wrong, which a
//! mean alone would average away (shifting half an image by one pixel gives
//! a mean of only about 0.04 but a 99th percentile near 0.74).
//!
//! ```no_run
//! use lucent_eval::{flip, Tolerance, check_golden};
//! # let (a, b) = (image::RgbaImage::new(4, 4), image::RgbaImage::new(4, 4));
//! let stats = flip(&a, &b)?.stats;
//! println!("FLIP mean {:.4}, p99 {:.4}", stats.mean, stats.p99);
//! check_golden("tests/golden/diffuse.png", &b, Tolerance::default())?;
//! # Ok::<(), lucent_eval::EvalError>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

#[cfg(feature = "chart")]
mod chart;
mod color;
mod error;
mod golden;
mod metrics;
mod shadow;
mod stats;
mod sweep;
mod timing;

#[cfg(feature = "chart")]
pub use chart::{write_chart, write_interval_chart, write_series_chart};
pub use color::{D65_WHITE, XYZ_FROM_LINEAR_SRGB, delta_e2000, linear_srgb_to_lab};
pub use error::EvalError;
#[cfg(feature = "flip")]
pub use golden::check_golden;
pub use golden::{GoldenReport, Tolerance, bless_requested, write_png};
pub use metrics::{FlipResult, FlipStats, psnr, rmse};
#[cfg(feature = "flip")]
pub use metrics::{flip, flip_per_pixel};
pub use shadow::{ShadowErrors, shadow_errors};
pub use stats::{INTERVAL_ROUNDS, Interval, interleaved, median_after_warmup, median_interval, misclassified_fraction};
pub use sweep::{Cheapest, Ops, Sweep, SweepPoint, Timed};
pub use timing::{FrameTimes, RecentFrames};
