//! The environment-mapping sweeps (`fresnel`, `dispersion`, `mirror`):
//! their files, their rows, and what each chart exists to show.

use lucent_charts::run;
use lucent_charts::sweeps::fresnel::{error_of, grid, schlick_naive};
use lucent_charts::sweeps::mirror::{self, OFFSETS};
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_light::optics::fresnel_schlick;
use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&out);
    out
}

/// The rows of a chart's CSV, header first.
fn csv(out: &std::path::Path, name: &str) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(out.join(format!("{name}.csv"))).unwrap();
    text.lines().map(|l| l.split(',').map(str::to_string).collect()).collect()
}

#[test]
fn schlick_errors_over_the_grid() {
    let inputs = grid();
    let (outside, inside) = inputs.split_at(inputs.len() / 2);
    let (out_max, out_mean, (angle, _, n)) = error_of(outside, fresnel_schlick);
    let (in_max, _, _) = error_of(inside, fresnel_schlick);
    // Schlick is worst at the smallest index, at grazing: at n = 1 there is
    // no interface (exact R = 0) and Schlick's (1 - cos)^5 reaches 1.
    assert!((out_max - 1.0).abs() < 1e-9 && angle > 89.9 && n == 1.0, "{out_max} at {angle}, {n}");
    assert!(out_mean < 0.03, "{out_mean}");
    // From n = 1.1 on, 0.21 at 83 degrees (where R0 is only 0.002).
    let glassy: Vec<_> = outside.iter().copied().filter(|i| i[2] >= 1.1 - 1e-6).collect();
    let (max, _, (angle, _, n)) = error_of(&glassy, fresnel_schlick);
    assert!((0.15..0.3).contains(&max) && angle > 75.0 && (n - 1.1).abs() < 1e-6, "{max} at {angle}, {n}");
    // Inside, Schlick with the transmitted cosine is reciprocal (the same
    // error as outside, at the refracted angle) and reflects totally where
    // the exact formula does; the naive form, with the incident cosine,
    // misses total internal reflection and is wrong by almost 1.
    assert!((in_max - out_max).abs() < 1e-3, "{in_max} vs {out_max}");
    for i in inside {
        let (c, a, b) = (f64::from(i[0]), f64::from(i[1]), f64::from(i[2]));
        if 1.0 - (a / b).powi(2) * (1.0 - c * c) < -1e-9 {
            assert_eq!(fresnel_schlick(c, a, b), 1.0, "{i:?}");
        }
    }
    let (naive, _, _) = error_of(inside, schlick_naive);
    assert!(naive > 0.9, "{naive}");
    // n = 1.33 from outside: about 0.06 near 85 degrees, as the technique table says.
    let water: Vec<_> = outside.iter().copied().filter(|i| (i[2] - 1.33).abs() < 1e-4).collect();
    let (max, _, (angle, _, _)) = error_of(&water, fresnel_schlick);
    assert!((0.04..0.08).contains(&max) && (80.0..89.0).contains(&angle), "{max} at {angle}");
}

fn ctx() -> GpuContext {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_fresnel_and_dispersion_sweeps_write_their_rows() {
    let out = out_dir("environment-sweeps-test");
    let written = run(&["fresnel".to_string(), "dispersion".to_string()], &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(written.iter().any(|l| l.starts_with("fresnel: 3 points")), "{written:?}");
    assert!(written.iter().any(|l| l.starts_with("dispersion: 6 points")), "{written:?}");
    let rows = csv(&out, "fresnel");
    let labels: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
    // One measure for every point: the worst error over the grid.
    assert_eq!(labels, ["exact in f32 on the GPU", "Schlick", "naive Schlick inside"]);
    let error = |r: &[String]| r[r.len() - 2].parse::<f64>().unwrap();
    // The GPU's f32 exact formula is far more accurate than Schlick's.
    // The grid reaches n = 1, where Schlick's worst error is exactly 1.
    assert!(error(&rows[1]) < 1e-3 && (error(&rows[2]) - 1.0).abs() < 1e-6, "{rows:?}");
    let rows = csv(&out, "dispersion");
    let labels: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
    assert_eq!(labels, ["N=3 (per channel)", "N=4", "N=8", "N=16", "N=32", "N=64"]);
    let column = |name: &str| rows[0].iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name}"));
    let value = |r: &[String], name: &str| r[column(name)].parse::<f64>().unwrap();
    // Against the traced spectrum: 8 wavelengths beat one per channel, 16
    // beat 8, and from 16 on the error stays within 3% (the Fresnel mix's
    // floor), while 4 wavelengths are worse than per channel (ghosts).
    let e: Vec<f64> = rows[1..].iter().map(|r| error(r)).collect();
    assert!(e[2] < e[0] && e[3] < e[2] && e[1] > e[0], "{rows:?}");
    assert!(e[3..].iter().all(|x| (x / e[5] - 1.0).abs() < 0.03), "{rows:?}");
    // Most of that floor is there without dispersion too: the mix by
    // (1 - n.v)^p instead of Fresnel's reflectance.
    let floor = value(&rows[1], "no_dispersion_floor");
    assert!(floor < e[5] && floor > 0.6 * e[5], "floor {floor}: {rows:?}");
    // The reference has converged: half its step changes it by far less.
    assert!(value(&rows[1], "reference_self") < 0.1 * (e[0] - e[5]), "{rows:?}");
    // Solid glass (both interfaces) is a different image altogether.
    assert!(rows[1..].iter().all(|r| value(r, "flip_vs_solid_glass") > 0.25), "{rows:?}");
}

/// The dispersion chart's reference traces the demos' one-interface glass
/// with the same camera, mesh and cube map: with the exact Fresnel term the
/// GPU's `fresnel` demo and lucent-reference's trace with `max_depth` 0
/// agree to a FLIP mean of 0.0009 (p99 0.011) on lavapipe and on llvmpipe's
/// GL alike (GL's was 0.0018, p99 0.043, before lucent-gpu enabled seamless
/// cube maps there), so what the dispersion chart measures is the method,
/// not the setup.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_traced_one_interface_glass_is_the_fresnel_demo() {
    use lucent_lecture::{CubeMapName, Fresnel, environment_cube, knobs_for, render_image};
    use lucent_reference::{Background, CubeEnvironment, RenderSettings, render};
    use lucent_scene::skybox_transform;
    let sets = ["method=exact".to_string(), "cubemap=checker".to_string()];
    let knobs = knobs_for::<Fresnel>(&sets).unwrap();
    let (drawn, _, _) = render_image::<Fresnel>(&ctx(), &knobs, (256, 256), 1).unwrap();
    let mut scene = Fresnel::scene(&knobs.typed()).unwrap();
    scene.objects[0].transform = skybox_transform(&scene.camera);
    let cube = environment_cube(CubeMapName::Checker).unwrap();
    let settings =
        RenderSettings { background: Background::Environment, max_depth: 0, ..RenderSettings::new(256, 256) };
    let traced = render(&scene, &settings, &CubeEnvironment(&cube)).unwrap().to_srgb8();
    let f = lucent_eval::flip(&traced, &drawn).unwrap().stats;
    eprintln!("fresnel demo (exact) against the one-interface trace: {f:?}");
    assert!(f.mean < 0.002 && f.p99 < 0.025, "{f:?}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_mirror_error_grows_away_from_the_capture_point() {
    let chart = mirror::run(&ctx()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(chart.series.len(), 3);
    for (name, points) in &chart.series {
        assert_eq!(points.len(), OFFSETS.len(), "{name}");
        // At the capture point only the sphere's own size (0.04 of the
        // surroundings' radius) shifts the reflection; a tenth of the radius
        // away the error has doubled, a quarter away tripled.
        let y = |i: usize| points[i].1;
        assert!(y(0) < 0.08 && y(1) > 1.8 * y(0) && y(2) > 2.5 * y(0), "{name}: {points:?}");
    }
}

#[test]
fn schlicks_error_against_the_index_falls_from_1_at_n_1() {
    let series = lucent_charts::sweeps::fresnel::index_series();
    assert_eq!(series.len(), 2, "one line per measure");
    let (worst, mean) = (&series[0].1, &series[1].1);
    assert_eq!((worst.len(), worst[0].0, worst[worst.len() - 1].0), (151, 1.0, 2.5));
    let at = |s: &[(f64, f64)], n: f64| s.iter().find(|p| (p.0 - n).abs() < 1e-9).unwrap().1;
    // The figures the README quotes: 1.0 at n = 1, about 0.32 at 1.05, 0.21 at 1.1.
    assert!((at(worst, 1.0) - 1.0).abs() < 1e-9);
    assert!((0.28..0.36).contains(&at(worst, 1.05)), "{}", at(worst, 1.05));
    assert!((0.18..0.24).contains(&at(worst, 1.1)), "{}", at(worst, 1.1));
    // Falling over the low indices, and the mean far below the worst.
    assert!(worst.windows(2).take(30).all(|w| w[1].1 < w[0].1));
    assert!(worst.iter().zip(mean).all(|(w, m)| m.1 < w.1));
}
