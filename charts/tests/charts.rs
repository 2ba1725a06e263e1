//! `cargo xtask chart` end to end: a sweep writes its SVG, PNG, CSV and the
//! index, and a bad name is refused before any GPU work.

use lucent_charts::{SWEEPS, run};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_shiny_sweep_writes_its_chart() {
    let out = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("charts-test");
    let _ = std::fs::remove_dir_all(&out);
    let written = run(&["shiny".to_string()], &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(written.iter().any(|l| l.starts_with("shiny: 10 points")), "{written:?}");
    for ext in ["svg", "png", "csv"] {
        assert!(out.join(format!("shiny.{ext}")).exists(), "shiny.{ext} missing");
    }
    let csv = std::fs::read_to_string(out.join("shiny.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 10, "one row per exponent:\n{csv}");
    // Time and error are real numbers, and the error grows with the exponent
    // (f32 pow's relative error scales with e), from e=1 to e=512.
    // Columns: label, exponent, ms, ms_lo, ms_hi, alu_ops, fetches, error, pareto.
    let field = |row: &str, i: usize| row.split(',').nth(i).unwrap().parse::<f64>().unwrap();
    let err = |row: &str| field(row, 7);
    // `pow` is one operation whatever the exponent: every setting executes the same.
    assert!(rows.iter().all(|r| field(r, 5) == field(rows[0], 5) && field(r, 5) > 100.0), "{csv}");
    assert!(rows.iter().all(|r| 0.0 < field(r, 3) && field(r, 3) <= field(r, 2) && field(r, 2) <= field(r, 4)));
    assert!(rows.iter().all(|r| err(r).is_finite()));
    assert!(err(rows[9]) > err(rows[0]), "{csv}");
    assert!(err(rows[9]) < 1e-4, "{csv}");
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    assert!(index.contains("![shiny](shiny.svg)"));
}

#[test]
fn unknown_sweeps_are_refused_with_the_valid_names() {
    let err = run(&["nope".to_string()], std::path::Path::new("unused")).unwrap_err();
    for s in SWEEPS {
        assert!(err.contains(s.name), "{err}");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_parallax_correction_lowers_the_off_centre_reflection_error() {
    use lucent_charts::sweeps::reflection::{OFF_CENTRE, run_sizes};
    let ctx = lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env().unwrap()).unwrap();
    let sweep = run_sizes(&ctx, "reflection-test", OFF_CENTRE, &[64]).unwrap();
    let error = |label: &str| sweep.points.iter().find(|p| p.label == label).unwrap().error;
    let (plain, corrected) = (error("64"), error("64 box"));
    assert!(corrected < 0.7 * plain, "parallax correction: {corrected} against {plain} without");
    assert!(sweep.points.iter().all(|p| p.ms > 0.0 && p.error.is_finite()));
}
