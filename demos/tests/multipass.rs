//! Multipass demos through lucent-graph: what is redrawn, and when.

use lucent_demos::{Demo, FrameTarget, PbufferToTexture, knobs_for};
use lucent_gpu::{AdapterRequest, GpuContext, PassTimer, RenderTarget};

fn frames<D: Demo>(ctx: &GpuContext, sets: &[&str], n: usize) -> D {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let target = RenderTarget::new(ctx, 64, 64).unwrap();
    let mut demo = D::new(ctx, target.format(), &knobs).unwrap();
    let frame =
        FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size: (64, 64) };
    let mut timer = PassTimer::new(ctx, 16);
    for _ in 0..n {
        timer.begin_frame();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        demo.render(ctx, &D::initial_view().camera(1.0), &frame, &mut encoder, &mut timer).unwrap();
        timer.resolve(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
    }
    demo
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_offscreen_image_is_drawn_only_when_it_changes() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    assert_eq!(frames::<PbufferToTexture>(&ctx, &["animate=false"], 5).offscreen_draws, 1);
    assert_eq!(frames::<PbufferToTexture>(&ctx, &["animate=true"], 5).offscreen_draws, 5);
}
