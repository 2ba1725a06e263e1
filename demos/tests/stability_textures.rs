//! The texture demos at their extreme knobs: no pixel is NaN or infinite,
//! and each draws its golden; knob changes match a fresh demo.

mod common;

use common::render_f32;
use lucent_demos::{Demo, Frame, Fresnel, NormalMap, SeparateSpecular, TextureDemo, knobs_for};
use lucent_gpu::{GpuContext, PassTimer, RenderTarget, read_texture};

/// Finite, and the golden the case drew when blessed
/// (`tests/golden/stability-*.png`, looked at): the filters' ground truth
/// (the box-filtered footprint) is charted by `cargo xtask chart mipmap`,
/// and these pin what each extreme draws.
fn case<D: Demo>(name: &str, sets: &[&str]) {
    let bad = render_f32::<D>(sets).iter().filter(|v| !v.is_finite()).count();
    assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
    common::golden::<D>(&format!("stability-{name}"), sets);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_extreme_knobs_are_finite_and_their_goldens() {
    // The densest tiling: hundreds of texels per pixel at the horizon,
    // levels past the chain's end, without and with mipmaps.
    case::<TextureDemo>("texture-tiling-64-nearest", &["tiling=64", "filter=nearest", "mipmaps=off"]);
    case::<TextureDemo>("texture-tiling-64-trilinear", &["tiling=64", "mode=diffuse"]);
    // The sparsest: magnified far beyond level 0, every wrap mode.
    case::<TextureDemo>("texture-tiling-0.5-clamp", &["tiling=0.5", "wrap=clamp"]);
    case::<TextureDemo>("texture-tiling-0.5-mirror", &["tiling=0.5", "wrap=mirror", "pattern=grid"]);
    case::<TextureDemo>("texture-brick-diffuse", &["pattern=brick", "mode=diffuse", "filter=nearest"]);
    // Light at the horizon and straight above or below, the tightest and
    // broadest highlights, both strengths, the wrong green convention.
    case::<NormalMap>("normalmap-grazing-light", &["light_elevation=0", "exponent=512"]);
    case::<NormalMap>("normalmap-light-above", &["light_elevation=90", "exponent=1"]);
    case::<NormalMap>("normalmap-light-below", &["light_elevation=-90", "strength=1"]);
    case::<NormalMap>("normalmap-strength-0", &["strength=0", "compare=off"]);
    case::<NormalMap>("normalmap-directx", &["green=directx", "light_azimuth=180"]);
}

/// One frame of `demo` into `target` (sRGB), read back.
fn frame<D: Demo>(ctx: &GpuContext, demo: &mut D, target: &RenderTarget) -> Vec<u8> {
    let frame = target.frame(1);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    demo.render(
        &D::initial_view().camera(1.0),
        Frame { ctx, target: &frame, encoder: &mut encoder, timer: &mut PassTimer::new(ctx, 1) },
    )
    .unwrap();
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
    // Knobs that change how many objects there are rebuild them from a
    // fresh scene, whose meshes the running scene adopts (Scene::adopt).
    knob_changes_match_a_fresh_demo::<SeparateSpecular>(ctx, &[&["separate=on"], &["separate=both", "texture=off"]]);
    knob_changes_match_a_fresh_demo::<Fresnel>(ctx, &[&["method=exact"], &["method=both", "ior=1.33"]]);
}
