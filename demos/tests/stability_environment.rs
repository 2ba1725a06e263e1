//! The environment-mapping demos rendered into a float target at their
//! extreme knobs: no pixel is NaN or infinite (the pattern of stability.rs).

use lucent_demos::{Demo, EnvMap, FrameTarget, Fresnel, GlslDispersion, knobs_for};
use lucent_gpu::{AdapterRequest, GpuContext, PassTimer, RenderTarget, read_texture, wgpu};

/// Renders into Rgba16Float, the float format every backend can render to
/// (GL cannot render to Rgba32Float); half floats keep NaN and Inf.
fn render_f32<D: Demo>(ctx: &GpuContext, sets: &[&str]) -> Vec<f32> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let target = RenderTarget::with_format(ctx, 128, 128, wgpu::TextureFormat::Rgba16Float).unwrap();
    let mut demo = D::new(ctx, target.format(), &knobs).unwrap();
    let frame =
        FrameTarget { color: &target.color_view, format: target.format(), depth: &target.depth_view, size: (128, 128) };
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    demo.render(ctx, &D::initial_view().camera(1.0), &frame, &mut encoder, &mut PassTimer::new(ctx, 1)).unwrap();
    ctx.queue.submit([encoder.finish()]);
    read_texture(ctx, &target.color)
        .unwrap()
        .chunks_exact(2)
        .map(|c| f16_to_f32(u16::from_le_bytes([c[0], c[1]])))
        .collect()
}

/// IEEE half to single, keeping Inf and NaN.
fn f16_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = i32::from((h >> 10) & 0x1f);
    let frac = f32::from(h & 0x3ff);
    match exp {
        0 => sign * frac * 2f32.powi(-24),
        31 if frac == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        _ => sign * (1.0 + frac / 1024.0) * 2f32.powi(exp - 15),
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_no_nan_or_inf_pixels_at_the_extreme_knobs() {
    let req = AdapterRequest::from_env().unwrap();
    let ctx = GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let cases: Vec<(&str, Vec<f32>)> = vec![
        // Every cube map, both frames, black and white mirrors.
        ("envmap faces eye", render_f32::<EnvMap>(&ctx, &["cubemap=faces", "frame=eye"])),
        ("envmap checker black", render_f32::<EnvMap>(&ctx, &["cubemap=checker", "tint=0"])),
        ("envmap sky white", render_f32::<EnvMap>(&ctx, &["cubemap=sky", "tint=1"])),
        // Index 1 (no interface; Schlick's rim) and the densest glass.
        ("fresnel ior 1", render_f32::<Fresnel>(&ctx, &["ior=1"])),
        ("fresnel ior 2.5 schlick", render_f32::<Fresnel>(&ctx, &["ior=2.5", "method=schlick"])),
        ("fresnel ior 2.5 exact checker", render_f32::<Fresnel>(&ctx, &["ior=2.5", "method=exact", "cubemap=checker"])),
        // Ratios of 0 (clamped), above 1 (total internal reflection beyond
        // the critical angle), Fresnel powers 0 (all reflection) and 10,
        // and 1 and 128 wavelengths.
        ("dispersion eta 0", render_f32::<GlslDispersion>(&ctx, &["eta=0", "method=spectral", "wavelengths=1"])),
        ("dispersion eta 1.5", render_f32::<GlslDispersion>(&ctx, &["eta=1.5,1.2,1.0", "fresnel_power=10"])),
        (
            "dispersion 128 wavelengths",
            render_f32::<GlslDispersion>(&ctx, &["method=spectral", "wavelengths=128", "eta=1.5,0.3,0.9"]),
        ),
        ("dispersion power 0", render_f32::<GlslDispersion>(&ctx, &["fresnel_power=0", "cubemap=sky"])),
    ];
    for (name, pixels) in cases {
        let bad = pixels.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
        assert!(pixels.iter().any(|v| *v > 0.05), "{name}: image is black, nothing was drawn");
    }
}
