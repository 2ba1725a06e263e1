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
        // Threads sharing a GL context take turns, a whole run at a time.
        let _turn = ctx().one_at_a_time();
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

/// `frames` frames of the demo for `sets` at 64x64, each submitted.
fn frames(sets: &[String], frames: usize) -> DynamicAo {
    // Threads sharing a GL context take turns, a whole run at a time.
    let _turn = ctx().one_at_a_time();
    let knobs = knobs_for::<DynamicAo>(sets).unwrap();
    let target = RenderTarget::new(ctx(), 64, 64).unwrap();
    let mut demo = DynamicAo::new(ctx(), target.format(), &knobs).unwrap();
    let frame = target.frame(1);
    let mut timer = PassTimer::new(ctx(), 16);
    for _ in 0..frames {
        let mut encoder = ctx().device.create_command_encoder(&Default::default());
        let camera = DynamicAo::initial_view().camera(1.0);
        demo.render(&camera, Frame { ctx: ctx(), target: &frame, encoder: &mut encoder, timer: &mut timer }).unwrap();
        ctx().queue.submit([encoder.finish()]);
        demo.submitted();
    }
    demo
}

/// Every method is planned by lucent-graph: the snapshots of a still
/// scene's second frame show each pass and its status, the pooled images
/// and the disc tree's buffers (the keys, hashes of float state, named by
/// their order). In that frame the tree's pass and the element passes are
/// skipped, their buffers are not written and nothing is rebuilt; a frame
/// in which the torus moved runs them again.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_each_method_runs_through_the_graph_and_a_still_tree_is_kept() {
    use lucent_graph::{PassStatus, Residency};
    let tree_pass = lucent_multipass::ao::TREE_PASS;
    for (name, method) in [
        ("disc", &["method=disc"][..]),
        ("disc_one_pass", &["method=disc", "passes=1"]),
        ("disc_vertex", &["method=disc", "ao_at=vertex"]),
        ("gtao", &["method=gtao"]),
        ("gtao_raw", &["method=gtao", "denoise=false"]),
        ("none", &["method=none"]),
    ] {
        let demo = frames(&sets(method), 2);
        let plan = demo.frame.last_plan.as_ref().unwrap();
        let mut text = plan.to_string();
        // Each key (a hash of float state) by the order it first appears:
        // the geometry's, then the element passes' output's.
        let mut keys = Vec::new();
        for r in &plan.resources {
            if let Residency::Persistent { key } = r.residency
                && !keys.contains(&key)
            {
                keys.push(key);
                text = text.replace(&format!("{key:#x}"), &format!("[key {}]", keys.len()));
            }
        }
        insta::assert_snapshot!(format!("dynamicao_plan_{name}"), text);
        let states = demo.pass_states().unwrap();
        let names: Vec<&str> = states.iter().map(|p| p.name.as_str()).collect();
        let disc = method[0] == "method=disc";
        let timed = demo.passes();
        assert_eq!(names[usize::from(disc)..], timed[..], "{name}: the timed passes in order");
        if disc {
            assert_eq!((names[0], states[0].status), (tree_pass, PassStatus::UpToDate), "{name}");
            for p in &states[1..] {
                let kept = if p.name == "elements" { PassStatus::UpToDate } else { PassStatus::Run };
                assert_eq!(p.status, kept, "{name}: {states:?}");
            }
            assert_eq!((demo.frame.rebuilds, demo.frame.rebuilt_last), (1, false), "{name}");
            for r in plan.resources.iter().filter(|r| matches!(r.residency, Residency::Persistent { .. })) {
                assert!(!r.drawn, "{name}: {} was written in a still frame", r.name);
            }
            let mut moving = sets(method);
            moving.push("animate=true".into());
            let demo = frames(&moving, 2);
            let states = demo.pass_states().unwrap();
            assert!(states.iter().all(|p| p.status == PassStatus::Run), "{name}: the torus moved: {states:?}");
            assert_eq!((demo.frame.rebuilds, demo.frame.rebuilt_last), (2, true), "{name}");
            let plan = demo.frame.last_plan.as_ref().unwrap();
            assert!(plan.resources.iter().any(|r| r.name == "disc nodes" && r.drawn), "{name}");
        }
    }
}

/// `image` averaged over blocks of `k` x `k` pixels, in linear light (as
/// a resolve averages an sRGB target's samples).
fn box_down(image: &image::RgbaImage, k: u32) -> image::RgbaImage {
    let decode = |c: u8| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    let encode = |l: f32| {
        let c = if l <= 0.0031308 { l * 12.92 } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
        (c * 255.0).round().clamp(0.0, 255.0) as u8
    };
    image::RgbaImage::from_fn(image.width() / k, image.height() / k, |x, y| {
        let mut sum = [0.0f32; 3];
        for (dx, dy) in (0..k).flat_map(|dy| (0..k).map(move |dx| (dx, dy))) {
            let p = image.get_pixel(x * k + dx, y * k + dy).0;
            (0..3).for_each(|c| sum[c] += decode(p[c]));
        }
        let n = (k * k) as f32;
        image::Rgba([encode(sum[0] / n), encode(sum[1] / n), encode(sum[2] / n), 255])
    })
}

/// dynamicao multisamples its present pass: at msaa=4 the lit image is
/// closer at its silhouettes to the picture averaged over each pixel than
/// at msaa=1, and inside the surfaces it does not move (the AO is computed
/// once a pixel either way). The average is the same frame drawn 4 times
/// larger and box-filtered: the disc gather is computed at each pixel's
/// surface point, so it does not depend on the resolution, and the traced
/// AO cannot judge the edges (it has no silhouettes to speak of: the AO on
/// either side of one is near 1; msaa=4 moves its silhouette error from
/// 0.0035 to 0.0036). Edge and interior pixels as the msaa chart's
/// (`edge_masks`, the single-sample frame as the centre samples). Measured
/// at 128x128 on Vulkan lavapipe and GL llvmpipe alike: 231 edge pixels,
/// FLIP 0.327 at msaa=1 and 0.167 at msaa=4 (ratio 0.512); interior 0.00225
/// and 0.00221. The bounds leave room for another rasteriser's sample
/// pattern; with the present pass single-sampled the ratio is 1.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn four_samples_bring_the_silhouettes_closer_to_the_supersampled_frame() {
    let render = |size: u32, msaa: &str| {
        let knobs = knobs_for::<DynamicAo>(&sets(&["method=disc", &format!("msaa={msaa}")])).unwrap();
        lucent_demos::render_image::<DynamicAo>(ctx(), &knobs, (size, size), 1).unwrap().0
    };
    let reference = box_down(&render(4 * SIZE, "1"), 4);
    let (one, four) = (render(SIZE, "1"), render(SIZE, "4"));
    let (edge, interior) = lucent_demos::edge_masks(&one, &reference);
    let flip = |gpu: &image::RgbaImage, mask: &[bool]| lucent_demos::masked_flip(&reference, gpu, mask).unwrap();
    let (edge_1, edge_4, inside_1, inside_4) =
        (flip(&one, &edge), flip(&four, &edge), flip(&one, &interior), flip(&four, &interior));
    let edges = edge.iter().filter(|&&e| e).count();
    eprintln!(
        "{edges} edge pixels: FLIP {edge_1:.4} at msaa=1, {edge_4:.4} at msaa=4 (ratio {:.3}); interior {inside_1:.5} -> {inside_4:.5} on {}",
        edge_4 / edge_1,
        ctx().describe()
    );
    assert!(edges > 200, "{edges} edge pixels");
    assert!(edge_4 < 0.8 * edge_1, "edge FLIP {edge_4:.4} at msaa=4 against {edge_1:.4} at msaa=1");
    assert!((inside_4 - inside_1).abs() < 3e-4, "interior FLIP moved: {inside_1:.5} -> {inside_4:.5}");
}

/// `--set msaa=4` renders every method and view, and differs from msaa=1
/// (by more than 2 of 255 in a channel) at some pixels but not at most:
/// at the silhouettes.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn every_method_renders_at_four_samples() {
    for (method, views) in [
        (&["method=disc"][..], &["view=image", "view=ao"][..]),
        (&["method=disc", "ao_at=vertex"], &["view=image", "view=ao"]),
        (&["method=gtao"], &["view=image", "view=ao"]),
        // Without AO the AO view is white whatever the samples.
        (&["method=none"], &["view=image"]),
    ] {
        for view in views {
            let render = |msaa: &str| {
                let mut s = sets(method);
                s.extend([view.to_string(), format!("msaa={msaa}")]);
                let knobs = knobs_for::<DynamicAo>(&s).unwrap();
                lucent_demos::render_image::<DynamicAo>(ctx(), &knobs, (64, 64), 2).unwrap().0
            };
            let (one, four) = (render("1"), render("4"));
            let far =
                one.pixels().zip(four.pixels()).filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 2));
            let differ = far.count();
            assert!(differ > 0, "{method:?} {view}: msaa=4 drew the same image as msaa=1");
            assert!(differ < 64 * 64 / 5, "{method:?} {view}: {differ} pixels differ from msaa=1");
        }
    }
}
