//! Shared by the golden-image and stability test files (`golden*.rs` and
//! `stability*.rs`, which `cargo xtask bless` runs together).

use image::RgbaImage;
use lucent_demos::{Demo, DemoError, Knobs, knobs_for, render_image};
use lucent_eval::{FlipStats, GoldenReport, Tolerance, check_golden};
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_scene::Scene;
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

/// [`golden`] with its own tolerance.
#[allow(dead_code)]
pub fn golden_within<D: Demo>(name: &str, sets: &[&str], tolerance: Tolerance) {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let (image, _, _) = render_image::<D>(ctx(), &knobs, (256, 256), 1).unwrap_or_else(|e| panic!("{e}"));
    check(name, &image, tolerance);
}

/// Compares `image` with `tests/golden/NAME.png` (or rewrites it under
/// `LUCENT_BLESS=1`).
#[allow(dead_code)]
pub fn check(name: &str, image: &RgbaImage, tolerance: Tolerance) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
    match check_golden(&path, image, tolerance) {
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

/// A stability case's limits, set from the spread measured on lavapipe and
/// on llvmpipe's GL, two to three
/// times the larger: rasterised and traced silhouettes differ by a few
/// pixels, which is the floor of every case.
#[allow(dead_code)]
pub const fn limit(mean: f32, p99: f32, p999: f32) -> Tolerance {
    Tolerance { mean, p99, p999 }
}

/// Prints every case's FLIP statistics, then fails naming each case
/// outside its limits, compared against `truth`.
#[allow(dead_code)]
pub fn assert_within(cases: &[(&str, FlipStats, Tolerance)], truth: &str) {
    let mut failed = Vec::new();
    for (name, s, tolerance) in cases {
        eprintln!("{name}: FLIP mean {:.5}, p99 {:.4}, p99.9 {:.4}, max {:.4}", s.mean, s.p99, s.p999, s.max);
        if !tolerance.admits(s) {
            failed.push(format!("{name}: {s:?} beyond {tolerance:?}"));
        }
    }
    assert!(failed.is_empty(), "the GPU's image left {truth} image at: {failed:#?}");
}

/// After checking that `D`'s float render with `sets` holds no NaN or
/// Inf: its image at `size` x `size`, its knobs, and the scene `scene`
/// builds from them, seen from the demo's initial view (what a trace of
/// the same frame needs).
#[allow(dead_code)]
pub fn finite_and_drawn<D: Demo>(
    sets: &[&str],
    size: u32,
    scene: fn(&D::Knobs) -> Result<Scene, DemoError>,
) -> (RgbaImage, Knobs, Scene) {
    let bad = render_f32::<D>(sets).iter().filter(|v| !v.is_finite()).count();
    assert_eq!(bad, 0, "{} {sets:?}: {bad} non-finite channel values", D::NAME);
    let owned: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&owned).unwrap();
    let (drawn, _, _) = render_image::<D>(ctx(), &knobs, (size, size), 1).unwrap_or_else(|e| panic!("{e}"));
    let mut scene = scene(&knobs.typed()).unwrap_or_else(|e| panic!("{e}"));
    scene.camera = D::initial_view().camera(1.0);
    (drawn, knobs, scene)
}
