//! The `depthoffield` demo: the GPU's circle of confusion against the CPU's
//! on the floor, a pinhole drawing the sharp image exactly by every method,
//! focus at the near plane and at 100 m staying finite, golden images of
//! every method and view, and `msaa=4`: the same circles of confusion, the
//! colour closer to the traced lens at the silhouettes.

mod common;

use common::{ctx, golden};
use lucent_demos::{
    DOF_REFERENCE_SAMPLES, Demo, DepthOfFieldDemo, EDGE_REFERENCE_SAMPLES, edge_masks, knobs_for, render_float,
    render_image, traced_depth_of_field,
};
use lucent_gpu::{ForwardRenderer, RenderTarget, wgpu};
use lucent_reference::{CameraRays, glam::DVec2};

const SIZE: u32 = 256;

fn sets(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_circle_of_confusion_matches_the_cpu_lens_on_the_floor() {
    let s = sets(&["view=blurriness", "max_radius=32"]);
    let knobs = knobs_for::<DepthOfFieldDemo>(&s).unwrap();
    let lens = DepthOfFieldDemo::lens(&knobs.typed()).unwrap();
    let gpu = render_float::<DepthOfFieldDemo>(ctx(), &knobs, (SIZE, SIZE)).unwrap();
    let distance_knobs = knobs_for::<DepthOfFieldDemo>(&sets(&["view=distance"])).unwrap();
    let distance = render_float::<DepthOfFieldDemo>(ctx(), &distance_knobs, (SIZE, SIZE)).unwrap();
    let camera = lens.camera(&DepthOfFieldDemo::initial_view().camera(1.0));
    let (near, far) = (f64::from(camera.lens.near), f64::from(camera.lens.far));
    let rays = CameraRays::new(&camera, SIZE, SIZE, None).unwrap();
    let view = camera.view().as_dmat4();
    // The floor is y = 0; pixels whose floor point is hidden by an object
    // are told apart by the distance view: the depth the GPU drew there is
    // not the floor's.
    let (mut compared, mut worst, mut floor, mut exact_depth) = (0, 0.0f64, 0, 0);
    let mut spread = (f64::INFINITY, 0.0f64);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let i = ((y * SIZE + x) * 4) as usize;
            // The circle the GPU drew against the CPU's at the depth it drew.
            let drawn = near + f64::from(distance[i]) * (far - near);
            let cpu = lens.circle_of_confusion(drawn, SIZE).min(32.0);
            let g = f64::from(gpu[i]) * 32.0;
            compared += 1;
            worst = worst.max((g - cpu).abs() / cpu.max(1.0));
            spread = (spread.0.min(cpu), spread.1.max(cpu));
            // And the depth it drew on the floor against the ray's exact one.
            let (o, d) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
            if d.y < 0.0 {
                let p = o + d * (-o.y / d.y);
                let depth = -view.transform_point3(p).z;
                if p.x.abs() < 3.0 && p.z.abs() < 3.0 && (drawn - depth).abs() < 0.02 * depth {
                    floor += 1;
                    exact_depth += usize::from((drawn - depth).abs() < 2e-3 * depth);
                }
            }
        }
    }
    eprintln!(
        "{compared} pixels, circles {:.2} to {:.2} px, worst relative error {worst:.2e}; \
         {exact_depth} of {floor} floor pixels at their exact depth within 0.2%",
        spread.0, spread.1
    );
    assert!(spread.0 < 0.5 && spread.1 > 5.0, "the circles do not span the range: {spread:?}");
    // The distance view's half floats hold the depth to about 1 mm at 15 m.
    assert!(worst < 1e-2, "GPU and CPU circles differ by {worst:.2e} relative");
    assert!(floor > 20_000 && exact_depth * 100 > floor * 99, "{exact_depth} of {floor} floor pixels at their depth");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_pinhole_gives_the_sharp_image_by_every_method() {
    let render = |method: &str| {
        let knobs = knobs_for::<DepthOfFieldDemo>(&sets(&["pinhole=true", &format!("method={method}")])).unwrap();
        render_image::<DepthOfFieldDemo>(ctx(), &knobs, (SIZE, SIZE), 1).unwrap().0
    };
    let gather = render("gather");
    assert_eq!(gather, render("original"), "the original's mix is not the sharp image");
    assert_eq!(gather, render("accumulation"), "the accumulation is not the sharp image");
    // The plain forward pass of the same scene and camera, straight to sRGB.
    let knobs = knobs_for::<DepthOfFieldDemo>(&sets(&["pinhole=true"])).unwrap();
    let lens = DepthOfFieldDemo::lens(&knobs.typed()).unwrap();
    let mut scene = DepthOfFieldDemo::scene();
    scene.camera = lens.camera(&DepthOfFieldDemo::initial_view().camera(1.0));
    let target = RenderTarget::new(ctx(), SIZE, SIZE).unwrap();
    let mut renderer = ForwardRenderer::new(ctx(), target.format());
    renderer.background = wgpu::Color { r: 0.55, g: 0.65, b: 0.8, a: 1.0 };
    let sharp = renderer.render_to_image(ctx(), &scene, &target).unwrap();
    let worst = gather.as_raw().iter().zip(sharp.as_raw()).map(|(a, b)| a.abs_diff(*b)).max().unwrap();
    // The demo's image passes through half floats; one 8-bit step at most.
    assert!(worst <= 1, "the pinhole image differs from the forward pass by {worst} steps");
    // Not vacuous: with the lens open the image changes.
    let open = knobs_for::<DepthOfFieldDemo>(&[]).unwrap();
    let blurred = render_image::<DepthOfFieldDemo>(ctx(), &open, (SIZE, SIZE), 1).unwrap().0;
    let changed = blurred.as_raw().iter().zip(sharp.as_raw()).filter(|(a, b)| a.abs_diff(**b) > 8).count();
    assert!(changed > 2000, "an f/1.4 lens changed only {changed} channels");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn focus_at_the_near_plane_and_far_away_stays_finite() {
    for focus in ["focus_distance=0.1", "focus_distance=100"] {
        for method in ["gather", "original", "accumulation"] {
            for resolution in ["full", "half"] {
                let s = sets(&[focus, &format!("method={method}"), &format!("resolution={resolution}"), "samples=8"]);
                let knobs = knobs_for::<DepthOfFieldDemo>(&s).unwrap();
                let image = render_float::<DepthOfFieldDemo>(ctx(), &knobs, (64, 64)).unwrap();
                assert!(
                    image.iter().all(|v| v.is_finite() && *v >= 0.0 && *v <= 1.5),
                    "{s:?}: a value not finite or out of range"
                );
            }
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_depthoffield_methods_and_views() {
    for (name, extra) in [
        ("depthoffield", &[][..]),
        ("depthoffield-original", &["method=original"]),
        ("depthoffield-accumulation", &["method=accumulation", "samples=32"]),
        ("depthoffield-half", &["resolution=half"]),
        ("depthoffield-near-focus", &["focus_distance=0.75", "f_stop=2"]),
        ("depthoffield-blurriness", &["view=blurriness"]),
        ("depthoffield-distance", &["view=distance"]),
    ] {
        golden::<DepthOfFieldDemo>(name, extra);
    }
}

/// The default lens at msaa=4: the scene multisampled and resolved before
/// the gather, its circles of confusion msaa=1's.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_depthoffield_msaa_4() {
    golden::<DepthOfFieldDemo>("depthoffield-msaa-4", &["msaa=4"]);
}

#[test]
fn bad_lens_knobs_are_refused_by_name() {
    for (set, expect) in [("f_stop=0", "f_stop"), ("focal_length=5000", "focal_length"), ("method=bokeh", "method")] {
        let err = knobs_for::<DepthOfFieldDemo>(&[set.to_string()]).map(|_| ()).unwrap_err().to_string();
        assert!(err.contains(expect), "{set}: {err}");
    }
}

/// At msaa=4 the scene's colour is multisampled and resolved, and the
/// passes read the pixel centres' depth, the depth of a frame at one
/// sample: every circle of confusion is the same, so the blurriness and
/// distance views are the same bytes at msaa=4 as at msaa=1. Every method
/// draws at msaa=4 (a multisampled texture bound for sampling would leave
/// GL's frame black): close to its msaa=1 image over the whole frame, and
/// different from it at the silhouettes the resolve smooths.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn msaa_keeps_every_circle_of_confusion_and_smooths_the_colour() {
    let at = |list: &[&str], msaa: &str| {
        let knobs = knobs_for::<DepthOfFieldDemo>(&sets(&[list, &[msaa]].concat())).unwrap();
        render_image::<DepthOfFieldDemo>(ctx(), &knobs, (SIZE, SIZE), 1).unwrap().0
    };
    for view in ["view=blurriness", "view=distance"] {
        assert!(at(&[view], "msaa=1") == at(&[view], "msaa=4"), "{view}: the circles moved with msaa=4");
    }
    for method in [
        &["method=gather"][..],
        &["method=gather", "resolution=half"],
        &["method=original"],
        &["method=accumulation", "samples=8"],
    ] {
        let (one, four) = (at(method, "msaa=1"), at(method, "msaa=4"));
        let flip = lucent_eval::flip(&one, &four).unwrap().stats;
        let changed = one.as_raw().iter().zip(four.as_raw()).filter(|(a, b)| a.abs_diff(**b) > 8).count();
        eprintln!(
            "{method:?}: msaa=4 against msaa=1: FLIP mean {:.4}, {changed} channels moved by more than 8",
            flip.mean
        );
        assert!(flip.mean < 0.02, "{method:?}: msaa=4 is not the msaa=1 picture (FLIP mean {})", flip.mean);
        assert!(changed > 50, "{method:?}: msaa=4 changed only {changed} channels");
    }
}

/// The FLIP map's means of `gpu` against `truth` over `edge` and `interior`.
fn masked_means(truth: &image::RgbaImage, gpu: &image::RgbaImage, masks: (&[bool], &[bool])) -> (f64, f64) {
    let map = lucent_eval::flip_per_pixel(truth, gpu).unwrap();
    let mean = |mask: &[bool]| {
        let (sum, n) =
            map.iter().zip(mask).filter(|(_, m)| **m).fold((0.0, 0usize), |(s, n), (e, _)| (s + f64::from(*e), n + 1));
        sum / n.max(1) as f64
    };
    (mean(masks.0), mean(masks.1))
}

/// Against lucent-reference's thin lens, msaa=4 is closer to the truth at
/// the silhouettes and no worse inside them. Edge pixels are those of the
/// sharp scene (`edge_masks` of the pinhole traced through the pixel
/// centres and at 64 samples a pixel), interior pixels more than two
/// pixels from any. Through a pinhole the passes change nothing and
/// multisampling smooths the edges as in `diffuse`; through the default
/// f/1.4 lens the blur spreads the resolved colour, so the blurred edges
/// gain too. Measured at 128x128, the same on Vulkan lavapipe and GL
/// llvmpipe, 413 edge pixels: through the pinhole FLIP 0.1185 at msaa=1
/// and 0.0498 at msaa=4 (ratio 0.420), interior 0.00848 and 0.00626;
/// through the lens 0.1691 and 0.1126 (ratio 0.666), interior 0.01837 and
/// 0.01692. The interior gains a little (silhouettes of less contrast
/// than the edge mask's 8 levels, such as the horizon, lie in it), so it
/// is held to "not worse". The bounds leave room for another
/// rasteriser's sample pattern; with the samples ignored the ratios are 1.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn msaa_is_closer_to_the_traced_lens_at_the_edges() {
    const EDGE_SIZE: u32 = 128;
    let pinhole = knobs_for::<DepthOfFieldDemo>(&sets(&["pinhole=true"])).unwrap();
    let centre = traced_depth_of_field(&pinhole, EDGE_SIZE, 1).unwrap();
    let sharp = traced_depth_of_field(&pinhole, EDGE_SIZE, EDGE_REFERENCE_SAMPLES).unwrap();
    let (edge, interior) = edge_masks(&centre, &sharp);
    let edges = edge.iter().filter(|&&e| e).count();
    assert!(edges > 200, "{edges} edge pixels");
    let open = knobs_for::<DepthOfFieldDemo>(&[]).unwrap();
    let lens = traced_depth_of_field(&open, EDGE_SIZE, DOF_REFERENCE_SAMPLES).unwrap();
    let mut measured = Vec::new();
    for (name, list, truth) in [("pinhole", &["pinhole=true"][..], &sharp), ("f/1.4 gather", &[][..], &lens)] {
        let at = |msaa: &str| {
            let knobs = knobs_for::<DepthOfFieldDemo>(&sets(&[list, &[msaa]].concat())).unwrap();
            let gpu = render_image::<DepthOfFieldDemo>(ctx(), &knobs, (EDGE_SIZE, EDGE_SIZE), 1).unwrap().0;
            masked_means(truth, &gpu, (&edge, &interior))
        };
        let ((edge_1, inside_1), (edge_4, inside_4)) = (at("msaa=1"), at("msaa=4"));
        eprintln!(
            "{name}: {edges} edge pixels: FLIP {edge_1:.4} at msaa=1, {edge_4:.4} at msaa=4 (ratio {:.3}); \
             interior {inside_1:.5} -> {inside_4:.5} on {}",
            edge_4 / edge_1,
            ctx().describe()
        );
        measured.push((edge_4 / edge_1, inside_4 - inside_1));
    }
    let ((pinhole_ratio, pinhole_inside), (lens_ratio, lens_inside)) = (measured[0], measured[1]);
    assert!(pinhole_ratio < 0.6, "through a pinhole msaa=4 cut the edge error only to {pinhole_ratio:.3} of msaa=1's");
    assert!(lens_ratio < 0.85, "through the lens msaa=4 cut the edge error only to {lens_ratio:.3} of msaa=1's");
    assert!(
        pinhole_inside < 2e-4 && lens_inside < 2e-4,
        "msaa=4 made the interior worse by {pinhole_inside:.5} (pinhole), {lens_inside:.5} (lens)"
    );
}
