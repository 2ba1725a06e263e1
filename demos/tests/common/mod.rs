//! Shared by the golden-image test files (`golden*.rs`, which `cargo
//! xtask bless` runs together).

use lucent_demos::{Demo, knobs_for, render_image};
use lucent_eval::{GoldenReport, Tolerance, check_golden};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::path::PathBuf;
use std::sync::OnceLock;

/// One device per test binary; a missing adapter fails the test.
#[allow(dead_code)]
pub fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        GpuContext::headless(&req).unwrap_or_else(|e| panic!("golden tests need a GPU adapter: {e}"))
    })
}

/// Renders `D` at 256x256 with the knob assignments `sets` and compares it
/// with `tests/golden/NAME.png` (or rewrites it under `LUCENT_BLESS=1`).
#[allow(dead_code)]
pub fn golden<D: Demo>(name: &str, sets: &[&str]) {
    golden_within::<D>(name, sets, Tolerance::default());
}

/// [`golden`] for an image that reads a cube map, which desktop GL filters
/// with seams (see `Tolerance::CUBE_MAP_SEAMS`).
#[allow(dead_code)]
pub fn golden_cube<D: Demo>(name: &str, sets: &[&str]) {
    golden_within::<D>(name, sets, Tolerance::CUBE_MAP_SEAMS);
}

/// [`golden`] with its own tolerance.
#[allow(dead_code)]
pub fn golden_within<D: Demo>(name: &str, sets: &[&str], tolerance: Tolerance) {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let (image, _, _) = render_image::<D>(ctx(), &knobs, (256, 256), 1).unwrap_or_else(|e| panic!("{e}"));
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
    match check_golden(&path, &image, tolerance) {
        Ok(GoldenReport::Matched(s)) => {
            eprintln!(
                "{name}: FLIP mean {:.5}, p99 {:.4}, p99.9 {:.4}, max {:.4} on {}",
                s.mean,
                s.p99,
                s.p999,
                s.max,
                ctx().describe()
            )
        }
        Ok(GoldenReport::Blessed(p)) => eprintln!("{name}: blessed {}", p.display()),
        Err(e) => panic!("{e}"),
    }
}

/// One frame of `D` with the knob assignments `sets`, every channel of an
/// Rgba16Float target decoded to f32 (see `lucent_demos::render_float`).
#[allow(dead_code)]
pub fn render_f32<D: Demo>(sets: &[&str]) -> Vec<f32> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = lucent_demos::knobs_for::<D>(&sets).unwrap();
    lucent_demos::render_float::<D>(ctx(), &knobs, (128, 128)).unwrap_or_else(|e| panic!("{e}"))
}
