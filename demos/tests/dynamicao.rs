//! The `dynamicao` demo: the AO follows the torus, the elements are
//! rebuilt only when it moved, every method's output stays finite and in
//! [0, 1] at the knobs' extremes (GTAO searching off the screen's edges
//! included), and golden
//! images of every method and view.

mod common;

use common::{ctx, golden};
use lucent_demos::{Demo, DynamicAo, Frame, knobs_for};
use lucent_gpu::{PassTimer, RenderTarget};
use lucent_reference::{AoSettings, RenderSettings, ambient_occlusion};

const SIZE: u32 = 128;

fn sets(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).chain(["animate=false".to_string()]).collect()
}

/// lucent-reference's traced AO of the demo's first frame for `sets`.
fn traced(sets: &[String]) -> Vec<f32> {
    let knobs: lucent_demos::DynamicAoKnobs = knobs_for::<DynamicAo>(sets).unwrap().typed();
    let settings = RenderSettings {
        ao: Some(AoSettings { samples: 256, max_distance: knobs.max_distance }),
        ..RenderSettings::new(SIZE, SIZE)
    };
    let image = ambient_occlusion(&lucent_demos::ao_first_frame_scene(&knobs, 1.0).unwrap(), &settings).unwrap();
    image.linear.iter().map(|p| p[0]).collect()
}

/// Mean absolute difference over the pixels where `surface` holds.
fn mean_error(a: &[f32], b: &[f32], surface: &[bool]) -> f32 {
    let (sum, n) = a
        .iter()
        .zip(b)
        .zip(surface)
        .filter(|(_, s)| **s)
        .fold((0.0, 0), |(s, n), ((a, b), _)| (s + (a - b).abs(), n + 1));
    sum / n as f32
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_occlusion_follows_the_torus() {
    // The traced AO at two times the torus is over different parts of the
    // floor. Each method's AO at a time must match that time's truth far
    // better than the other time's: stale elements or a stale image would not.
    let (a, b) = (sets(&["time=2"]), sets(&["time=4.5"]));
    let (truth_a, truth_b) = (traced(&a), traced(&b));
    for method in ["method=disc", "method=gtao", "ao_at=vertex"] {
        let render = |s: &[String]| {
            let mut s = s.to_vec();
            s.push(method.into());
            lucent_demos::render_ao(ctx(), &knobs_for::<DynamicAo>(&s).unwrap(), (SIZE, SIZE)).unwrap()
        };
        let (at_a, at_b) = (render(&a), render(&b));
        let (now, stale) =
            (mean_error(&at_a.ao, &truth_a, &at_a.surface), mean_error(&at_a.ao, &truth_b, &at_a.surface));
        eprintln!("{method} at t = 2: {now:.4} against its own time's truth, {stale:.4} against t = 4.5's");
        assert!(now * 1.5 < stale, "{method}: {now} vs {stale}");
        let (now, stale) =
            (mean_error(&at_b.ao, &truth_b, &at_b.surface), mean_error(&at_b.ao, &truth_a, &at_b.surface));
        eprintln!("{method} at t = 4.5: {now:.4} against its own time's truth, {stale:.4} against t = 2's");
        assert!(now * 1.5 < stale, "{method}: {now} vs {stale}");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_elements_are_rebuilt_only_when_the_torus_moved() {
    for (animate, expected) in [(false, 1), (true, 4)] {
        let mut s = sets(&["method=disc"]);
        s.push(format!("animate={animate}"));
        let knobs = knobs_for::<DynamicAo>(&s).unwrap();
        let target = RenderTarget::new(ctx(), SIZE, SIZE).unwrap();
        let mut demo = DynamicAo::new(ctx(), target.format(), &knobs).unwrap();
        let frame = target.frame(1);
        let camera = DynamicAo::initial_view().camera(1.0);
        let mut timer = PassTimer::new(ctx(), 8);
        for _ in 0..4 {
            let mut encoder = ctx().device.create_command_encoder(&Default::default());
            demo.render(&camera, Frame { ctx: ctx(), target: &frame, encoder: &mut encoder, timer: &mut timer })
                .unwrap();
            ctx().queue.submit([encoder.finish()]);
        }
        assert_eq!(demo.frame.rebuilds, expected, "animate={animate}");
        assert!(demo.frame.elements > 3000, "{} elements", demo.frame.elements);
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn every_method_stays_finite_and_in_range_at_the_extremes() {
    // Each case with the fewest pixels it must occlude (below 0.9): a
    // maximum distance of 5 cm finds almost nothing, and that is right.
    let cases: &[(&[&str], usize)] = &[
        (&["method=disc", "passes=1", "max_distance=5"], 200),
        (&["method=disc", "passes=3", "max_distance=0.05"], 0),
        (&["method=disc", "passes=3", "hierarchy=flat", "detail=1"], 50),
        (&["method=disc", "passes=2", "opening=0.5"], 50),
        (&["method=disc", "passes=3", "ao_at=vertex", "max_distance=5"], 200),
        (&["method=disc", "passes=1", "ao_at=vertex", "detail=1", "hierarchy=flat"], 50),
        (&["method=gtao", "slices=1", "steps=1"], 20),
        (&["method=gtao", "slices=16", "steps=32", "max_distance=5"], 200),
        (&["method=gtao", "denoise=false", "max_distance=0.05"], 0),
        // A reach of 2 m puts GTAO's search radius at its limit (a quarter of
        // the screen): every pixel within 32 of an edge searches off screen.
        (&["method=gtao", "time=0.3", "max_distance=2"], 100),
    ];
    for (case, fewest) in cases {
        let knobs = knobs_for::<DynamicAo>(&sets(case)).unwrap();
        let frame = lucent_demos::render_ao(ctx(), &knobs, (SIZE, SIZE)).unwrap();
        let bad = frame.ao.iter().filter(|a| !(a.is_finite() && (0.0..=1.0).contains(*a))).count();
        assert_eq!(bad, 0, "{case:?}: {bad} pixels outside [0, 1] or not finite");
        let occluded = frame.ao.iter().zip(&frame.surface).filter(|(a, s)| **s && **a < 0.9).count();
        assert!(occluded >= *fewest, "{case:?}: only {occluded} occluded pixels");
        assert!(frame.ao.iter().zip(&frame.surface).all(|(a, s)| *s || *a == 1.0), "{case:?}: background not 1");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_dynamicao_methods_and_views() {
    for (name, extra) in [
        ("dynamicao", &["animate=false"][..]),
        ("dynamicao-ao", &["animate=false", "view=ao"]),
        ("dynamicao-one-pass", &["animate=false", "view=ao", "passes=1"]),
        ("dynamicao-vertex", &["animate=false", "view=ao", "passes=1", "ao_at=vertex"]),
        ("dynamicao-flat", &["animate=false", "view=ao", "hierarchy=flat", "passes=3"]),
        ("dynamicao-moved", &["animate=false", "view=ao", "time=4.5"]),
        ("dynamicao-gtao", &["animate=false", "method=gtao"]),
        ("dynamicao-gtao-ao", &["animate=false", "method=gtao", "view=ao"]),
        ("dynamicao-gtao-raw", &["animate=false", "method=gtao", "view=ao", "denoise=false"]),
    ] {
        golden::<DynamicAo>(name, extra);
    }
}

#[test]
fn bad_knobs_are_refused_by_name() {
    for (set, expect) in [
        ("method=ssao", "method"),
        ("passes=4", "passes"),
        ("max_distance=0", "max_distance"),
        ("opening=-1", "opening"),
        ("slices=0", "slices"),
        ("hierarchy=bvh", "hierarchy"),
        ("ao_at=face", "ao_at"),
    ] {
        let err = knobs_for::<DynamicAo>(&[set.to_string()]).map(|_| ()).unwrap_err().to_string();
        assert!(err.contains(expect), "{set}: {err}");
    }
}
