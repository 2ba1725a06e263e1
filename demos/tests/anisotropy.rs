//! Spinning brushed metal about its normal turns its highlight; spinning an
//! isotropic material does not change the image.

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
        let mut scene = HlslAnis::scene(&knobs).unwrap();
        scene.camera = HlslAnis::initial_view().camera(1.0);
        for o in &mut scene.objects {
            o.model = Model::Shiny;
        }
        ForwardRenderer::new(&ctx, target.format()).render_to_image(&ctx, &scene, &target).unwrap()
    };
    // The plate is a square grid, the same after a quarter turn; only its
    // tangents turned, which an isotropic model ignores.
    let s = flip(&render("0"), &render("90")).unwrap().stats;
    assert!(s.mean < 0.002, "an isotropic material changed under a 90-degree spin: {s:?}");
}
