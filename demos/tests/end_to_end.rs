//! The demo binaries run headless as a user would run them: each reports
//! its frame times and the time of its counted work done bare, and its
//! default image is its golden.

use lucent_eval::{Tolerance, flip};
use std::process::Command;

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_binaries_write_a_png_and_report_frame_times() {
    let dir = std::env::temp_dir().join(format!("lucent-e2e-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Every demo of the catalog, next to the binary cargo built for this test.
    let bins = std::path::Path::new(env!("CARGO_BIN_EXE_diffuse")).parent().unwrap();
    let names: Vec<&str> =
        lucent_demos::CATALOG.lines().filter_map(|l| l.split('\t').next()).filter(|n| !n.is_empty()).collect();
    assert!(names.len() >= 2);
    for name in names {
        let png = dir.join(format!("{name}.png"));
        let out = Command::new(bins.join(name))
            .args(["--size", "96x64", "--frames", "3", "--bare", "--out"])
            .arg(&png)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(stdout.contains("frame: median"), "{name}: {stdout}");
        // One line per pass: its GPU time, or why there is none.
        assert!(stdout.contains("GPU time") || stdout.contains("no GPU timestamps"), "{name}: {stdout}");
        // Its counted work done bare: every pipeline of the demo was built counted.
        assert!(stdout.contains("bare: median") && stdout.contains("invocations"), "{name}: {stdout}");
        // And each counted pass's twin, named as the pass is.
        let twins: Vec<&str> = stdout.lines().filter_map(|l| l.strip_prefix("bare ")?.split(':').next()).collect();
        assert!(!twins.is_empty(), "{name}: no pass's twin: {stdout}");
        let timed = |t: &str| stdout.lines().any(|l| l.starts_with(&format!("{t}: ")));
        let untimed = "(before any timed pass)";
        assert!(twins.iter().all(|t| *t == untimed || timed(t)), "{name}: a twin of no pass: {stdout}");
        let img = image::open(&png).unwrap();
        assert_eq!((img.width(), img.height()), (96, 64));
        // The default image, as the golden tests render it (256x256, one frame).
        let out = Command::new(bins.join(name))
            .args(["--size", "256x256", "--frames", "1", "--out"])
            .arg(&png)
            .output()
            .unwrap();
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
        let golden = image::open(&golden).unwrap_or_else(|e| panic!("{name}: no golden {}: {e}", golden.display()));
        let s = flip(&golden.to_rgba8(), &image::open(&png).unwrap().to_rgba8()).unwrap().stats;
        assert!(Tolerance::default().admits(&s), "{name}: the binary's default image differs from its golden: {s:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
