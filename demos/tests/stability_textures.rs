//! The texture demos rendered into a float target at their extreme knobs:
//! no pixel is NaN or infinite.

mod common;

use common::render_f32;
use lucent_demos::{Demo, FrameTarget, NormalMap, TextureDemo, knobs_for};
use lucent_gpu::{GpuContext, PassTimer, RenderTarget, read_texture};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_no_nan_or_inf_pixels_at_the_extreme_knobs() {
    let cases: Vec<(&str, Vec<f32>)> = vec![
        // The densest tiling: hundreds of texels per pixel at the horizon,
        // levels past the chain's end, without and with mipmaps.
        ("texture tiling 64 nearest", render_f32::<TextureDemo>(&["tiling=64", "filter=nearest", "mipmaps=off"])),
        ("texture tiling 64 trilinear", render_f32::<TextureDemo>(&["tiling=64", "mode=diffuse"])),
        // The sparsest: magnified far beyond level 0, every wrap mode.
        ("texture tiling 0.5 clamp", render_f32::<TextureDemo>(&["tiling=0.5", "wrap=clamp"])),
        ("texture tiling 0.5 mirror", render_f32::<TextureDemo>(&["tiling=0.5", "wrap=mirror", "pattern=grid"])),
        ("texture brick diffuse", render_f32::<TextureDemo>(&["pattern=brick", "mode=diffuse", "filter=nearest"])),
        // Light at the horizon and straight above or below, the tightest and
        // broadest highlights, both strengths, the wrong green convention.
        ("normalmap grazing light", render_f32::<NormalMap>(&["light_elevation=0", "exponent=512"])),
        ("normalmap light above", render_f32::<NormalMap>(&["light_elevation=90", "exponent=1"])),
        ("normalmap light below", render_f32::<NormalMap>(&["light_elevation=-90", "strength=1"])),
        ("normalmap strength 0", render_f32::<NormalMap>(&["strength=0", "compare=off"])),
        ("normalmap directx", render_f32::<NormalMap>(&["green=directx", "light_azimuth=180"])),
    ];
    for (name, pixels) in cases {
        let bad = pixels.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
        assert!(pixels.iter().any(|v| *v > 0.05), "{name}: image is black, nothing was drawn");
    }
}

/// One frame of `demo` into `target` (sRGB), read back.
fn frame<D: Demo>(ctx: &GpuContext, demo: &mut D, target: &RenderTarget) -> Vec<u8> {
    let (w, h) = (target.color.width(), target.color.height());
    let frame =
        FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size: (w, h) };
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    demo.render(ctx, &D::initial_view().camera(1.0), &frame, &mut encoder, &mut PassTimer::new(ctx, 1)).unwrap();
    ctx.queue.submit([encoder.finish()]);
    read_texture(ctx, &target.color).unwrap()
}

/// After each change of knobs, the running demo draws what a demo started
/// with those knobs draws: what it keeps between frames (the uploaded
/// texture, the sampler, the plane meshes, the bindings) follows the knobs.
fn knob_changes_match_a_fresh_demo<D: Demo>(ctx: &GpuContext, changes: &[&[&str]]) {
    let target = RenderTarget::new(ctx, 64, 64).unwrap();
    let mut knobs = knobs_for::<D>(&[]).unwrap();
    let mut running = D::new(ctx, target.format(), &knobs).unwrap();
    frame(ctx, &mut running, &target);
    for change in changes {
        for s in *change {
            knobs.set(s).unwrap();
        }
        running.knobs_changed(&mut knobs).unwrap();
        let kept = frame(ctx, &mut running, &target);
        let fresh = frame(ctx, &mut D::new(ctx, target.format(), &knobs).unwrap(), &target);
        assert!(kept == fresh, "{}: after {change:?} the running demo differs from a fresh one", D::NAME);
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_knob_changes_match_a_fresh_demo() {
    let ctx = common::ctx();
    knob_changes_match_a_fresh_demo::<TextureDemo>(
        ctx,
        &[
            &["filter=nearest"],
            &["mipmaps=off"],
            &["tiling=8"],
            &["pattern=grid", "wrap=mirror"],
            &["tiling=32", "filter=linear"],
            &["mode=diffuse", "wrap=clamp"],
            &["pattern=checker", "mipmaps=on"],
        ],
    );
    knob_changes_match_a_fresh_demo::<NormalMap>(
        ctx,
        &[
            &["compare=off"],
            &["strength=0.3", "exponent=8"],
            &["compare=side"],
            &["green=directx", "light_azimuth=-90"],
        ],
    );
}
