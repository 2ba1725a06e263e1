//! `Sampled::sample_grad`: the level of detail from the screen-space
//! derivatives (the Vulkan/WebGPU isotropic rule), and how the preset's
//! mipmaps and filter use it; and the normal-map decoding of lucent-light's
//! `normal_mapped` against lucent-texture's encoding, in both green
//! conventions.

use lucent_light::TextureSampler;
use lucent_light::glam::{DVec2, DVec3};
use lucent_texture::glam::{Vec3, Vec4};
use lucent_texture::{
    Filter, GreenConvention, Role, Sampled, SamplerPreset, TexelFormat, Texture2d, Wrap, decode_normal, encode_normal,
};

#[test]
fn lod_is_log2_of_the_longer_scaled_derivative() {
    let t = Texture2d::from_fn("t", 64, 32, TexelFormat::Rgba8, Role::Data, |_, _| Vec4::ONE).unwrap();
    let s = Sampled { texture: &t, preset: SamplerPreset::TRILINEAR_REPEAT };
    let lod = |dx: [f64; 2], dy: [f64; 2]| s.lod(DVec2::from(dx), DVec2::from(dy));
    // One texel per pixel along x is lod 0; u is scaled by the width, v by the height.
    assert_eq!(lod([1.0 / 64.0, 0.0], [0.0, 1.0 / 32.0]), 0.0);
    assert_eq!(lod([4.0 / 64.0, 0.0], [0.0, 1.0 / 32.0]), 2.0);
    assert_eq!(lod([1.0 / 64.0, 0.0], [0.0, 8.0 / 32.0]), 3.0);
    // The Euclidean length, not the largest component.
    assert!((lod([3.0 / 64.0, 4.0 / 32.0], [0.0, 0.0]) - 5f64.log2()).abs() < 1e-12);
    // Zero derivatives: -inf, which the sampler clamps to level 0.
    assert_eq!(lod([0.0; 2], [0.0; 2]), f64::NEG_INFINITY);
}

/// A 16x16 texture with a chain whose level means differ: a checker of 1 and
/// 0 in level 0 and 0.5 from level 1 down (box filtering), read at its
/// centre texel so level 0 gives 1 or 0.
fn checker16() -> Texture2d {
    Texture2d::from_fn("checker", 16, 16, TexelFormat::Rgba16Float, Role::Data, |x, y| {
        Vec4::splat(((x + y) % 2) as f32)
    })
    .unwrap()
    .with_mips()
}

#[test]
fn sample_grad_follows_the_preset() {
    let t = checker16();
    assert_eq!(t.level_count(), 5);
    // Texel (1, 0)'s centre: 1 in level 0, 0.5 in every other level.
    let uv = DVec2::new(1.5 / 16.0, 0.5 / 16.0);
    let grad = |texels: f64| (DVec2::new(texels / 16.0, 0.0), DVec2::ZERO);
    let read = |preset: SamplerPreset, texels: f64| {
        let (dx, dy) = grad(texels);
        Sampled { texture: &t, preset }.sample_grad(uv, dx, dy).x
    };
    let tri = SamplerPreset::new(Filter::Linear, true, Wrap::Repeat);
    let near = SamplerPreset::new(Filter::Nearest, true, Wrap::Repeat);
    let off = SamplerPreset::new(Filter::Linear, false, Wrap::Repeat);
    // Magnified or one texel per pixel: level 0.
    for p in [tri, near, off] {
        assert_eq!(read(p, 0.25), 1.0, "{p:?}");
        assert_eq!(read(p, 1.0), 1.0, "{p:?}");
    }
    // 2^0.25 texels per pixel: trilinear blends a quarter of level 1 in;
    // nearest mipmapping rounds to level 0; mipmaps off stays on level 0.
    let quarter = 2f64.powf(0.25);
    assert!((read(tri, quarter) - 0.875).abs() < 1e-3, "{}", read(tri, quarter));
    assert_eq!(read(near, quarter), 1.0);
    assert_eq!(read(off, quarter), 1.0);
    // 2^0.75: nearest rounds up to level 1.
    assert_eq!(read(near, 2f64.powf(0.75)), 0.5);
    // Far past the last level (and infinite): the 1x1 level, 0.5.
    for texels in [1e6, 1e30, f64::INFINITY] {
        assert_eq!(read(tri, texels), 0.5);
        assert_eq!(read(near, texels), 0.5);
        assert_eq!(read(off, texels), 1.0);
    }
    // NaN derivatives read level 0, and never panic.
    let nan = Sampled { texture: &t, preset: tri }.sample_grad(uv, DVec2::NAN, DVec2::NAN);
    assert_eq!(nan.x, 1.0);
    // Without gradients, level 0, exactly as `sample`.
    let s = Sampled { texture: &t, preset: tri };
    assert_eq!(s.sample_grad(uv, DVec2::ZERO, DVec2::ZERO), s.sample(uv));
}

#[test]
fn sample_grad_equals_sample_at_the_lod() {
    let t = checker16();
    for preset in SamplerPreset::all() {
        let s = Sampled { texture: &t, preset };
        for (i, texels) in [0.1, 1.0, 1.7, 3.0, 5.5, 12.0, 40.0].into_iter().enumerate() {
            let uv = DVec2::new(0.13 * i as f64, 0.71 - 0.2 * i as f64);
            let (dx, dy) = (DVec2::new(0.0, texels / 16.0), DVec2::new(texels / 32.0, 0.0));
            let lod = (texels).log2() as f32;
            let want = t.sample(&preset, uv.as_vec2(), lod).as_dvec4();
            assert_eq!(s.sample_grad(uv, dx, dy), want, "{preset:?} at {texels} texels per pixel");
        }
    }
}

#[test]
fn normal_mapped_decodes_what_encode_normal_stores_in_both_conventions() {
    // lucent-texture's normals have +y up the image; lucent-light's tangent
    // frame has +y along +v, down the image. So a normal stored in either
    // convention comes back with y negated, within 8-bit quantisation.
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    let limit = 3f64.sqrt() / 255.0 + 1e-4;
    for (convention, green) in [
        (GreenConvention::OpenGl, lucent_light::NormalMapGreen::OpenGl),
        (GreenConvention::DirectX, lucent_light::NormalMapGreen::DirectX),
    ] {
        let mut worst = 0.0f64;
        for i in 0..5000 {
            // The upper hemisphere (tangent-space normals face out).
            let z = 1.0 - (i as f32 + 0.5) / 5000.0;
            let r = (1.0 - z * z).sqrt();
            let a = golden * i as f32;
            let n = Vec3::new(r * a.cos(), r * a.sin(), z);
            let rgb = encode_normal(n, convention);
            let texel = DVec3::from_array(rgb.map(|c| f64::from(c) / 255.0));
            let ours = lucent_light::tangent_space_normal(texel, 1.0, green);
            let want = n.as_dvec3() * DVec3::new(1.0, -1.0, 1.0);
            let angle = ours.dot(want).clamp(-1.0, 1.0).acos();
            worst = worst.max(angle);
            assert!(angle <= limit, "{convention:?}: {n} -> {rgb:?} -> {ours}");
            // And lucent-texture's own decoding agrees, y up.
            let theirs = decode_normal(rgb, convention).as_dvec3() * DVec3::new(1.0, -1.0, 1.0);
            assert!((theirs - ours).length() < 1e-6, "{convention:?}: {theirs} vs {ours}");
        }
        assert!(worst > limit * 0.3, "the test must reach the quantisation limit ({worst})");
    }
    // Sampling a normal-map texture through `Sampled` gives the stored
    // values linearly (no sRGB curve on Role::Normal).
    let rgb = encode_normal(Vec3::new(0.3, -0.4, 0.866), GreenConvention::OpenGl);
    let t = Texture2d::from_rgba8("n", 1, 1, vec![rgb[0], rgb[1], rgb[2], 255], Role::Normal).unwrap();
    let v = Sampled { texture: &t, preset: SamplerPreset::LINEAR_CLAMP }.sample(DVec2::splat(0.5));
    assert_eq!(v.truncate(), DVec3::from_array(rgb.map(|c| f64::from(f32::from(c) / 255.0))));
}
