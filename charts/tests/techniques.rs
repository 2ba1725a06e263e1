//! The thin-film and Kajiya-Kay sweeps: their files, one CSV row per
//! setting, and the science each chart exists to show.

use lucent_charts::sweeps::kajiya_kay::{LUT_SIZES, gpu_lut_error, inputs, lut_error};
use lucent_charts::sweeps::thin_film::{Method, errors, fringe_table, thicknesses};
use lucent_charts::sweeps::{as_uploaded, thin_film};
use lucent_charts::{SWEEPS, run};
use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&out);
    out
}

fn mean(v: impl IntoIterator<Item = f64>) -> f64 {
    let v: Vec<f64> = v.into_iter().collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// Mean ΔE2000 of a method over the whole grid, and over thicknesses in `range` (nm).
fn film_error(method: Method, range: std::ops::RangeInclusive<f64>) -> f64 {
    let fringes = as_uploaded(&fringe_table());
    let e = errors(method, &fringes);
    mean(thicknesses().into_iter().zip(e).filter(|(d, _)| range.contains(d)).flat_map(|(_, e)| e))
}

/// Against the CIE-table reference, the spectral method's error falls
/// with N until it meets the error of its fitted CIE functions (about 0.19,
/// lucent-reference's tests measure the same from the other side), and
/// then stays there: more wavelengths cannot buy back the fit.
#[test]
fn spectral_film_error_falls_with_the_wavelength_count_to_the_fits_floor() {
    let all = 0.0..=2000.0;
    let by_n: Vec<(u32, f64)> =
        [4, 8, 16, 32, 64, 128].map(|n| (n, film_error(Method::Spectral(n), all.clone()))).to_vec();
    eprintln!("mean CIEDE2000 by wavelength count: {by_n:?}");
    for w in by_n[..4].windows(2) {
        assert!(w[1].1 < w[0].1, "N={} ({}) is not below N={} ({})", w[1].0, w[1].1, w[0].0, w[0].1);
    }
    // 32 wavelengths are below what anyone can see; 4 are not.
    assert!(by_n[3].1 < 0.3 && by_n[0].1 > 5.0, "{by_n:?}");
    // 32, 64 and 128 sit on the fit's floor, within 3% of each other.
    let floor = by_n[5].1;
    assert!((0.15..0.25).contains(&floor), "{by_n:?}");
    assert!(by_n[3..].iter().all(|(_, e)| (e / floor - 1.0).abs() < 0.03), "{by_n:?}");
}

#[test]
fn rgb_film_error_grows_with_thickness() {
    let thin = film_error(Method::Rgb, 0.0..=500.0);
    let thick = film_error(Method::Rgb, 1500.0..=2000.0);
    eprintln!("RGB mean CIEDE2000: {thin:.2} over 0-500 nm, {thick:.2} over 1500-2000 nm");
    assert!(thick > thin, "RGB: {thick} over 1500-2000 nm, {thin} over 0-500 nm");
}

#[test]
fn films_of_thickness_zero_are_black_in_every_method() {
    // A soap film of thickness 0 is air on air: nothing reflects, and
    // every method agrees with the reference exactly.
    let fringes = as_uploaded(&fringe_table());
    for m in Method::all() {
        assert_eq!(errors(m, &fringes)[0], [0.0; 4], "{m:?}");
    }
}

#[test]
fn the_texture_method_is_close_at_normal_incidence_only() {
    // At n.v = 1 the fringe texture holds the spectral colour itself, so
    // only resolution and half floats are left; off normal its view-depth
    // model is wrong (it ignores refraction), and the error is large.
    let fringes = as_uploaded(&fringe_table());
    let e = errors(Method::Texture, &fringes);
    let normal = mean(e.iter().map(|c| c[0]));
    let oblique = mean(e.iter().map(|c| c[3]));
    eprintln!("texture mean CIEDE2000: {normal:.3} at n.v = 1, {oblique:.2} at n.v = 0.4");
    assert!(normal < 1.0 && oblique > 5.0 * normal, "{normal} {oblique}");
}

/// The chart draws the GPU's filtered lookup; its error is the CPU twin's
/// to within what the hardware's fixed-point filter weights add.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_lookup_on_the_gpu_has_the_cpu_twins_error() {
    let ctx = lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env().unwrap())
        .unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let inputs = inputs();
    for size in LUT_SIZES {
        let (cpu_max, cpu_mean) = lut_error(size, &inputs);
        let (gpu_max, gpu_mean) = gpu_lut_error(&ctx, size, &inputs).unwrap();
        eprintln!("LUT {size}: max {cpu_max:.4} CPU, {gpu_max:.4} GPU; mean {cpu_mean:.3e} CPU, {gpu_mean:.3e} GPU");
        assert!((gpu_max - cpu_max).abs() < 0.02 * cpu_max.max(0.5), "LUT {size}: max {gpu_max} vs {cpu_max}");
        assert!((gpu_mean - cpu_mean).abs() < 0.05 * cpu_mean + 2e-5, "LUT {size}: mean {gpu_mean} vs {cpu_mean}");
    }
}

#[test]
fn the_lut_error_falls_with_its_resolution() {
    let inputs = inputs();
    let errors: Vec<(usize, (f64, f64))> = LUT_SIZES.map(|s| (s, lut_error(s, &inputs))).to_vec();
    eprintln!("LUT (size, (max, mean)): {errors:?}");
    let at = |size: usize| errors.iter().find(|(s, _)| *s == size).unwrap().1;
    assert!(at(256).0 < at(8).0, "max: {:?} at 256, {:?} at 8", at(256), at(8));
    assert!(at(256).1 < at(8).1, "mean: {:?} at 256, {:?} at 8", at(256), at(8));
}

#[test]
fn the_thickness_chart_runs_on_the_cpu_with_a_row_per_point() {
    let out = out_dir("thinfilm-thickness-test");
    let written = run(&["thinfilm-thickness".to_string()], &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(written.iter().any(|l| l.starts_with("thinfilm-thickness: 6 series, 1206 points")), "{written:?}");
    for ext in ["svg", "png", "csv"] {
        assert!(out.join(format!("thinfilm-thickness.{ext}")).exists(), "thinfilm-thickness.{ext} missing");
    }
    let csv = std::fs::read_to_string(out.join("thinfilm-thickness.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("series,x,y"));
    let rows: Vec<(String, f64, f64)> = lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].to_string(), f[1].parse().unwrap(), f[2].parse().unwrap())
        })
        .collect();
    // One row per (method, thickness): 6 methods, 0 to 2000 nm every 10 nm.
    assert_eq!(rows.len(), 6 * 201);
    for name in ["RGB", "texture", "N=4", "N=8", "N=16", "N=32"] {
        assert_eq!(rows.iter().filter(|r| r.0 == name).count(), 201, "{name}");
    }
    assert!(rows.iter().all(|r| r.2.is_finite() && r.2 >= 0.0));
    let series_mean = |name: &str, lo: f64, hi: f64| {
        mean(rows.iter().filter(|r| r.0 == name && (lo..=hi).contains(&r.1)).map(|r| r.2))
    };
    assert!(series_mean("RGB", 1500.0, 2000.0) > series_mean("RGB", 0.0, 500.0), "{csv}");
    assert!(series_mean("N=32", 0.0, 2000.0) < series_mean("N=4", 0.0, 2000.0), "{csv}");
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    assert!(index.contains("![thinfilm-thickness](thinfilm-thickness.svg)"), "{index}");
    // No GPU sweep ran, so no adapter is named.
    assert!(!written.last().unwrap().contains(" on "), "{written:?}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_thin_film_sweep_writes_one_row_per_method() {
    let out = out_dir("thinfilm-test");
    let written = run(&["thinfilm".to_string()], &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(written.iter().any(|l| l.starts_with("thinfilm: 8 points")), "{written:?}");
    for ext in ["svg", "png", "csv"] {
        assert!(out.join(format!("thinfilm.{ext}")).exists(), "thinfilm.{ext} missing");
    }
    let csv = std::fs::read_to_string(out.join("thinfilm.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "label",
            "method",
            "wavelengths",
            "max_de2000",
            "ms",
            "ms_lo",
            "ms_hi",
            "alu_ops",
            "fetches",
            "error",
            "pareto"
        ]
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let labels: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(labels, ["RGB", "texture", "N=4", "N=8", "N=16", "N=32", "N=64", "N=128"], "{csv}");
    let num = |r: &[&str], i: usize| r[i].parse::<f64>().unwrap();
    let err = |r: &[&str]| num(r, 9);
    // Each median lies inside its interval.
    assert!(rows.iter().all(|r| 0.0 < num(r, 5) && num(r, 5) <= num(r, 4) && num(r, 4) <= num(r, 6)), "{csv}");
    assert!(rows.iter().all(|r| err(r).is_finite()), "{csv}");
    assert!(err(&rows[5]) < err(&rows[2]), "N=32 is not below N=4:\n{csv}");
    // The counted cost: the texture method is one fetch, the spectral
    // method's arithmetic doubles with N (its loop), whatever the timings.
    let alu = |r: &[&str]| num(r, 7);
    assert_eq!(num(&rows[1], 8), 1.0, "{csv}");
    assert!(alu(&rows[1]) < alu(&rows[0]) && alu(&rows[0]) < alu(&rows[2]), "{csv}");
    for w in rows[2..].windows(2) {
        let ratio = alu(&w[1]) / alu(&w[0]);
        assert!((1.5..2.0).contains(&ratio), "{} / {}: {ratio}\n{csv}", w[1][0], w[0][0]);
    }
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    assert!(index.contains("![thinfilm](thinfilm.svg)"));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_bubble_is_drawn_by_every_method() {
    // The timed pass draws something: a lit bubble over the background,
    // not an empty frame (which would time nothing). The images are left
    // in target/tmp/bubbles to look at.
    let out = out_dir("bubbles");
    std::fs::create_dir_all(&out).unwrap();
    let ctx = lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env().unwrap()).unwrap();
    for m in [Method::Rgb, Method::Texture, Method::Spectral(16)] {
        let (_, image) = thin_film::time_bubble(&ctx, m, 256, 2).unwrap_or_else(|e| panic!("{e}"));
        image.save(out.join(format!("bubble-{}.png", m.label()))).unwrap();
        let background = *image.get_pixel(0, 0);
        let covered = image.pixels().filter(|p| **p != background).count();
        assert!(covered > 256 * 256 / 3, "{m:?}: only {covered} pixels differ from the background");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_kajiya_kay_sweep_writes_one_row_per_setting() {
    let out = out_dir("kajiyakay-test");
    let written = run(&["kajiyakay".to_string()], &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(written.iter().any(|l| l.starts_with("kajiyakay: 8 points")), "{written:?}");
    for ext in ["svg", "png", "csv"] {
        assert!(out.join(format!("kajiyakay.{ext}")).exists(), "kajiyakay.{ext} missing");
    }
    let csv = std::fs::read_to_string(out.join("kajiyakay.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "label",
            "method",
            "lut_size",
            "exponent",
            "compared",
            "mean_error",
            "ms",
            "ms_lo",
            "ms_hi",
            "alu_ops",
            "fetches",
            "error",
            "pareto"
        ]
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 1 + LUT_SIZES.len(), "{csv}");
    let err = |label: &str| rows.iter().find(|r| r[0] == label).unwrap()[11].parse::<f64>().unwrap();
    assert!(err("LUT 256") < err("LUT 8"), "{csv}");
    // The analytic WGSL is an f32 evaluation of the same formula.
    assert!(err("analytic") < 1e-3, "{csv}");
    let num = |r: &[&str], i: usize| r[i].parse::<f64>().unwrap();
    assert!(rows.iter().all(|r| 0.0 < num(r, 7) && num(r, 7) <= num(r, 6) && num(r, 6) <= num(r, 8)), "{csv}");
    // Every table size does the same work: one fetch per light instead of
    // the analytic model's arithmetic.
    let row = |label: &str| rows.iter().find(|r| r[0] == label).unwrap();
    assert_eq!(num(row("analytic"), 10), 0.0, "{csv}");
    assert!(rows[1..].iter().all(|r| r[9..11] == row("LUT 4")[9..11] && num(r, 10) >= 1.0), "{csv}");
    assert!(num(row("LUT 4"), 9) < num(row("analytic"), 9), "{csv}");
}

#[test]
fn every_new_sweep_is_listed() {
    for name in ["thinfilm", "thinfilm-thickness", "kajiyakay"] {
        assert!(SWEEPS.iter().any(|s| s.name == name), "{name}");
    }
}

/// Automatic quality judges the thin-film demo's methods at its one
/// thickness with the chart's ground truth: at a thickness of the chart's
/// grid the two give the same error (RGB and spectral, which read no
/// fringe table; the demo's table is its own).
#[test]
fn the_demos_film_error_is_the_charts_at_its_thickness() {
    let grid = thicknesses();
    let at = grid.iter().position(|&d| d == 500.0).unwrap();
    for (method, sets) in [
        (Method::Rgb, vec!["method=rgb"]),
        (Method::Spectral(16), vec!["method=spectral", "wavelengths=16"]),
        (Method::Spectral(128), vec!["method=spectral", "wavelengths=128"]),
    ] {
        let chart = errors(method, &fringe_table())[at];
        let chart = chart.iter().sum::<f64>() / chart.len() as f64;
        let mut sets: Vec<String> = sets.into_iter().map(String::from).collect();
        sets.extend(["thickness=500".into(), "n_film=1.33".into(), "n_substrate=1".into()]);
        let knobs = lucent_lecture::knobs_for::<lucent_lecture::GlslThinFilm>(&sets).unwrap();
        let demo = lucent_lecture::film_error(&knobs).unwrap();
        assert!((demo - chart).abs() < 1e-9, "{method:?}: demo {demo}, chart {chart}");
    }
}
