//! Spinning brushed metal about its normal turns its highlight by the spin
//! angle; spinning an isotropic material does not change the image.

use lucent_demos::{Demo, HlslAnis, knobs_for, render_image};
use lucent_eval::flip;
use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, RenderTarget};
use lucent_light::Model;

fn ctx() -> GpuContext {
    GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_spinning_the_brushed_plate_turns_the_highlight() {
    let ctx = ctx();
    for method in ["analytic", "lut"] {
        let render = |spin: &str| {
            let knobs = knobs_for::<HlslAnis>(&[format!("method={method}"), format!("spin={spin}")]).unwrap();
            render_image::<HlslAnis>(&ctx, &knobs, (256, 256), 1).unwrap().0
        };
        let s = flip(&render("0"), &render("90")).unwrap().stats;
        assert!(s.mean > 0.01 && s.p99 > 0.3, "{method}: a 90-degree spin left the image unchanged: {s:?}");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_spinning_an_isotropic_plate_changes_nothing() {
    let ctx = ctx();
    let target = RenderTarget::new(&ctx, 256, 256).unwrap();
    let render = |spin: &str| {
        let knobs = knobs_for::<HlslAnis>(&[format!("spin={spin}")]).unwrap();
        let mut scene = HlslAnis::scene(&knobs.typed()).unwrap();
        scene.camera = HlslAnis::initial_view().camera(1.0);
        for o in &mut scene.objects {
            o.model = Model::SHINY;
        }
        ForwardRenderer::new(&ctx, target.format()).render_to_image(&ctx, &scene, &target).unwrap()
    };
    // The plate is a square grid, the same after a quarter turn; only its
    // tangents turned, which an isotropic model ignores.
    let s = flip(&render("0"), &render("90")).unwrap().stats;
    assert!(s.mean < 0.002, "an isotropic material changed under a 90-degree spin: {s:?}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_highlight_turns_by_the_spin_angle() {
    // The plate is flat with one tangent, so spinning it by an angle about
    // its normal must shade every point it still covers exactly as turning
    // the brush by that angle on the unspun plate does; and differently from
    // the unspun, unturned plate, or the highlight did not turn.
    let ctx = ctx();
    let target = RenderTarget::new(&ctx, 256, 256).unwrap();
    let plate_only = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let knobs = knobs_for::<HlslAnis>(&sets).unwrap();
        let mut scene = HlslAnis::scene(&knobs.typed()).unwrap();
        scene.camera = HlslAnis::initial_view().camera(1.0);
        scene.objects.truncate(1);
        let mut renderer = ForwardRenderer::new(&ctx, target.format());
        renderer.background = lucent_gpu::wgpu::Color::BLACK;
        renderer.render_to_image(&ctx, &scene, &target).unwrap()
    };
    for angle in ["30", "-45", "60"] {
        let spun = plate_only(&[&format!("spin={angle}")]);
        let brushed = plate_only(&[&format!("brush_angle={angle}")]);
        let still = plate_only(&[]);
        // Pixels both plates cover (the background is black, the plate is not).
        let covered = |p: &image::Rgba<u8>| p[0] > 0 || p[1] > 0 || p[2] > 0;
        let (mut both, mut same_worst, mut moved) = (0, 0u8, 0);
        for ((a, b), c) in spun.pixels().zip(brushed.pixels()).zip(still.pixels()) {
            if !(covered(a) && covered(b) && covered(c)) {
                continue;
            }
            both += 1;
            let diff = |x: &image::Rgba<u8>, y: &image::Rgba<u8>| (0..3).map(|i| x[i].abs_diff(y[i])).max().unwrap();
            same_worst = same_worst.max(diff(a, b));
            moved += usize::from(diff(a, c) > 16);
        }
        assert!(both > 5000, "spin {angle}: only {both} pixels covered by every plate");
        assert!(same_worst <= 2, "spin {angle}: the spun plate differs from the turned brush by {same_worst} codes");
        assert!(moved > both / 20, "spin {angle}: the highlight did not move ({moved} of {both} pixels changed)");
    }
}

/// A demo whose device is lost part-way ends with the device-lost message,
/// neither a panic nor a hang (the device is destroyed on purpose here).
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_demo_on_a_lost_device_ends_with_a_message() {
    let ctx = ctx();
    let knobs = lucent_demos::knobs_for::<lucent_demos::HlslAnis>(&[]).unwrap();
    lucent_demos::render_image::<lucent_demos::HlslAnis>(&ctx, &knobs, (32, 32), 1).expect("renders before the loss");
    ctx.device.destroy();
    let e = lucent_demos::render_image::<lucent_demos::HlslAnis>(&ctx, &knobs, (32, 32), 2)
        .expect_err("a lost device must not render");
    assert!(e.to_string().contains("the GPU device was lost"), "{e}");
}
