//! Rendered into a float target at the lighting models' failure points,
//! no pixel is NaN or infinite.

use lucent_demos::{
    Demo, Diffuse, FrameTarget, GlslThinFilm, HlslAnis, MaterialChart, SeparateSpecular, Shiny, knobs_for,
};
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
fn half_float_decoding() {
    assert_eq!(f16_to_f32(0x3c00), 1.0);
    assert_eq!(f16_to_f32(0x3800), 0.5);
    assert_eq!(f16_to_f32(0xc000), -2.0);
    assert!(f16_to_f32(0x7c00).is_infinite());
    assert!(f16_to_f32(0x7e00).is_nan());
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_no_nan_or_inf_pixels_at_the_failure_points() {
    let req = AdapterRequest::from_env().unwrap();
    let ctx = GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let cases: [(&str, Vec<f32>); 12] = [
        // pow(0, 0) on every pixel whose bounce vector faces away.
        ("shiny exponent 0", render_f32::<Shiny>(&ctx, &["exponent=0"])),
        // A point light at the centre of the sphere: every sphere pixel has
        // the light behind it, and the light is at distance zero from no
        // pixel but close to many.
        (
            "shiny light at centre",
            render_f32::<Shiny>(&ctx, &["light_distance=0.5", "light_elevation=0", "light_azimuth=-90"]),
        ),
        // Light from straight above: grazing on every silhouette.
        ("diffuse grazing", render_f32::<Diffuse>(&ctx, &["light=directional", "light_elevation=90"])),
        // The brightest rig: several lights at full intensity.
        ("diffuse bright rig", render_f32::<Diffuse>(&ctx, &["lights=4", "light_color=4,4,4", "ambient=1"])),
        // A sphere with shininess 0 in the material chart: pow(0, 0) again.
        ("material shininess 0", render_f32::<MaterialChart>(&ctx, &["selected=0", "shininess=0"])),
        // Brushing along every direction: somewhere the tangent is parallel
        // to the light or the view, on the ball it turns through the normal.
        ("hlslanis analytic", render_f32::<HlslAnis>(&ctx, &["brush_angle=90", "exponent=512"])),
        ("hlslanis tiny table", render_f32::<HlslAnis>(&ctx, &["method=lut", "lut_size=2"])),
        ("separate specular", render_f32::<SeparateSpecular>(&ctx, &["exponent=1"])),
        // No film at all: it must reduce to the bare substrate, not divide by zero.
        ("thin film 0 nm", render_f32::<GlslThinFilm>(&ctx, &["thickness=0"])),
        ("thin film 0 nm rgb", render_f32::<GlslThinFilm>(&ctx, &["thickness=0", "method=rgb"])),
        ("thin film thick texture", render_f32::<GlslThinFilm>(&ctx, &["thickness=2000", "method=texture"])),
        (
            "thin film one wavelength",
            render_f32::<GlslThinFilm>(&ctx, &["wavelengths=1", "n_film=2.5", "n_substrate=2.5"]),
        ),
    ];
    for (name, pixels) in cases {
        let bad = pixels.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{name}: {bad} non-finite channel values");
        assert!(pixels.iter().any(|v| *v > 0.05), "{name}: image is black, nothing was drawn");
    }
}
