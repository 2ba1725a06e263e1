//! The `projector` demo against lucent-reference's ray-traced render of the
//! same scene (the projective maths is exact, so the two must agree), points
//! behind the projector left without slide light, and every degenerate
//! projector refused with a message.

use lucent_demos::{Demo, ProjectorDemo, knobs_for, render_image};
use lucent_eval::flip;
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_reference::{RenderSettings, Uniform, glam::DVec3, render_textured};
use lucent_texture::{Sampled, SamplerPreset};

const SIZE: u32 = 256;

fn ctx() -> GpuContext {
    GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

/// The GPU frame and the ray-traced one for the knob assignments `sets`,
/// both seen from the demo's initial view, the reference reading the same
/// slide through the same sampler.
fn gpu_and_reference(ctx: &GpuContext, sets: &[&str]) -> (image::RgbaImage, image::RgbaImage) {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<ProjectorDemo>(&sets).unwrap();
    let (gpu, _, _) = render_image::<ProjectorDemo>(ctx, &knobs, (SIZE, SIZE), 1).unwrap();
    let typed = knobs.typed();
    let mut scene = ProjectorDemo::scene(&typed).unwrap();
    scene.camera = ProjectorDemo::initial_view().camera(1.0);
    let slide = ProjectorDemo::slide(&ProjectorDemo::slide_source(&typed)).unwrap();
    let sampler = Sampled { texture: &slide, preset: SamplerPreset::LINEAR_CLAMP };
    // The forward pass has no shadows.
    let settings = RenderSettings { shadows: false, ..RenderSettings::new(SIZE, SIZE) };
    let reference = render_textured(&scene, &settings, &Uniform(DVec3::ZERO), &sampler).unwrap().to_srgb8();
    (gpu, reference)
}

fn channel_difference(a: &image::RgbaImage, b: &image::RgbaImage, i: usize) -> u8 {
    let (p, q) = (a.as_raw(), b.as_raw());
    (0..3).map(|c| p[4 * i + c].abs_diff(q[4 * i + c])).max().unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_projector_matches_the_ray_traced_reference() {
    let ctx = ctx();
    for sets in [&[][..], &["reject_behind=false"], &["image=grid", "aspect=2.5", "fov=30", "projector_x=3"]] {
        let (gpu, reference) = gpu_and_reference(&ctx, sets);
        let s = flip(&reference, &gpu).unwrap().stats;
        eprintln!("{sets:?}: FLIP mean {:.4}, p99 {:.4}", s.mean, s.p99);
        assert!(s.mean < 0.005, "{sets:?}: GPU and reference differ, FLIP mean {:.4} (p99 {:.4})", s.mean, s.p99);
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_points_behind_the_projector_get_no_slide() {
    let ctx = ctx();
    let (rejected, reference) = gpu_and_reference(&ctx, &[]);
    let (back, _) = gpu_and_reference(&ctx, &["reject_behind=false"]);
    // Only points with w < 0 change between the two: they are the pixels
    // that the back-projection lights.
    let pixels = (SIZE * SIZE) as usize;
    let behind: Vec<usize> = (0..pixels).filter(|&i| channel_difference(&rejected, &back, i) > 8).collect();
    assert!(behind.len() > pixels / 50, "only {} back-projected pixels: the slab behind is not in view", behind.len());
    // There, with rejection on, the GPU shows what the reference shows for
    // no slide at all, to within rounding (the slide adds up to 0.7 of its
    // texel, over 100 codes, where it leaks).
    let leaks = behind.iter().filter(|&&i| channel_difference(&rejected, &reference, i) > 6).count();
    eprintln!("{} back-projected pixels; {leaks} differ from the reference with rejection on", behind.len());
    assert!(leaks * 200 < behind.len(), "{leaks} of {} pixels behind the projector got slide light", behind.len());
}

#[test]
fn degenerate_projectors_are_refused_with_the_knobs_to_change() {
    for (sets, expected) in [
        (
            &["projector_x=0", "projector_y=0.3", "projector_z=0", "target_x=0", "target_y=0.3", "target_z=0"][..],
            "looks at its own position",
        ),
        // Straight down on the target: up (+y) is parallel to the view.
        (&["projector_x=0", "projector_y=4", "projector_z=0", "target_z=0"], "parallel to the viewing direction"),
    ] {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let knobs = knobs_for::<ProjectorDemo>(&sets).unwrap();
        let e = ProjectorDemo::scene(&knobs.typed()).expect_err("a degenerate projector");
        let message = e.to_string();
        assert!(message.contains(expected) && message.contains("knobs projector_x"), "{message}");
    }
    // Out-of-range lens knobs are refused by the knob parser.
    for bad in ["fov=0", "fov=180", "aspect=0", "blend=1.5", "projector_y=nan"] {
        assert!(knobs_for::<ProjectorDemo>(&[bad.to_string()]).is_err(), "{bad} accepted");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_slide_from_a_file_matches_the_reference_and_a_bad_file_is_named() {
    let ctx = ctx();
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/textures/brick-albedo.png");
    let set = format!("image_file={file}");
    let (gpu, reference) = gpu_and_reference(&ctx, &[set.as_str()]);
    let s = flip(&reference, &gpu).unwrap().stats;
    assert!(s.mean < 0.005, "brick slide: FLIP mean {:.4} (p99 {:.4})", s.mean, s.p99);
    // It differs from the default checker slide: the file was read.
    let (checker, _) = gpu_and_reference(&ctx, &[]);
    assert!(flip(&checker, &gpu).unwrap().stats.mean > 0.02);
    let knobs = knobs_for::<ProjectorDemo>(&["image_file=/nonexistent/slide.png".to_string()]).unwrap();
    let e = render_image::<ProjectorDemo>(&ctx, &knobs, (32, 32), 1).expect_err("a missing file");
    assert!(e.to_string().contains("knob image_file") && e.to_string().contains("/nonexistent/slide.png"), "{e}");
}
