//! Mip chains: the WebGPU sizes, averages in linear light, exact means for
//! odd sizes, renormalised normal maps.

mod common;

use common::num;
use lucent_texture::glam::{Vec3, Vec4};
use lucent_texture::{
    GreenConvention, Role, TexelFormat, Texture2d, checker, decode_normal, encode_normal, mip_level_count,
};
use std::fmt::Write;

fn sizes(t: &Texture2d) -> Vec<(u32, u32)> {
    t.mips().iter().map(|m| (m.width(), m.height())).collect()
}

fn flat(w: u32, h: u32, role: Role) -> Texture2d {
    Texture2d::from_rgba8("flat", w, h, vec![200; (w * h * 4) as usize], role).unwrap()
}

#[test]
fn sizes_follow_the_webgpu_rule() {
    let t = flat(256, 64, Role::Color).with_mips();
    assert_eq!(t.level_count(), 9);
    assert_eq!(sizes(&t), [(256, 64), (128, 32), (64, 16), (32, 8), (16, 4), (8, 2), (4, 1), (2, 1), (1, 1)]);
    assert_eq!(sizes(&flat(1, 1, Role::Data).with_mips()), [(1, 1)]);
    assert_eq!(sizes(&flat(5, 3, Role::Data).with_mips()), [(5, 3), (2, 1), (1, 1)]);
    assert_eq!(sizes(&flat(1, 7, Role::Data).with_mips()), [(1, 7), (1, 3), (1, 1)]);
    for (w, h) in [(1, 1), (2, 1), (3, 3), (256, 64), (1000, 3), (4096, 4096), (u32::MAX, 1)] {
        let expected = (w.max(h) as f64).log2().floor() as u32 + 1;
        assert_eq!(mip_level_count(w, h), expected, "{w}x{h}");
    }
    for t in [flat(37, 11, Role::Color).with_mips(), flat(256, 64, Role::Normal).with_mips()] {
        assert_eq!(t.level_count(), mip_level_count(t.width(), t.height()));
        for (level, m) in t.mips().iter().enumerate() {
            assert_eq!(m.bytes().len(), (m.width() * m.height() * 4) as usize);
            assert_eq!(t.bytes_per_row(level as u32), Some(m.width() * 4));
        }
    }
}

#[test]
fn colour_is_averaged_in_linear_light() {
    let bw = checker(2, 2, Vec4::new(0.0, 0.0, 0.0, 1.0), Vec4::ONE, Role::Color).unwrap();
    assert_eq!(bw.mips()[0].bytes(), [0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255]);
    let mips = bw.clone().with_mips();
    assert_eq!(mips.mips()[1].bytes(), [188, 188, 188, 255], "sRGB(0.5) is 188, not the 128 of averaging codes");
    assert!((mips.texel(1, 0, 0).x - 0.5).abs() < 0.003);
    // The same bytes as data are averaged as they are.
    let data = Texture2d::from_rgba8("data", 2, 2, bw.mips()[0].bytes().to_vec(), Role::Data).unwrap().with_mips();
    assert_eq!(data.mips()[1].bytes(), [128, 128, 128, 255]);
}

/// The mean of each level's linear values, weighted by area.
fn mean(t: &Texture2d, level: u32) -> Vec4 {
    let v = t.level_linear(level);
    v.iter().copied().sum::<Vec4>() / v.len() as f32
}

#[test]
fn odd_sizes_keep_the_mean() {
    // A float ramp, so that no quantisation hides a weighting error.
    let (w, h) = (7u32, 5u32);
    let values: Vec<f32> = (0..w * h).flat_map(|i| [i as f32, (i * i) as f32 / 10.0, (i % 3) as f32, 1.0]).collect();
    let t = Texture2d::from_rgba_f32("ramp", w, h, &values, Role::Data).unwrap().with_mips();
    let m0 = mean(&t, 0);
    for level in 1..t.level_count() {
        let m = mean(&t, level);
        // Half floats hold about 3 significant digits.
        assert!((m - m0).abs().max_element() <= 2e-3 * m0.abs().max_element(), "level {level}: {m} vs {m0}");
    }
    // 3 texels to 1: the plain mean of the row.
    let row = Texture2d::from_rgba_f32("row", 3, 1, &[0., 0., 0., 1., 3., 3., 3., 1., 9., 9., 9., 1.], Role::Data)
        .unwrap()
        .with_mips();
    assert_eq!(row.texel(1, 0, 0), Vec4::new(4.0, 4.0, 4.0, 1.0));
    // 5 to 2: texel 0 covers texels 0, 1 fully and half of 2 (weights 0.4, 0.4, 0.2).
    let five: Vec<f32> = [0., 10., 20., 30., 40.].iter().flat_map(|&v| [v, v, v, 1.0]).collect();
    let five = Texture2d::from_rgba_f32("five", 5, 1, &five, Role::Data).unwrap().with_mips();
    assert_eq!(five.texel(1, 0, 0).x, 8.0);
    assert_eq!(five.texel(1, 1, 0).x, 32.0);
}

#[test]
fn normal_maps_are_renormalised() {
    // Two normals tilted 60 degrees either way average to +z, unit length, not 0.5 long.
    let tilt = |s: f32| encode_normal(Vec3::new(s * 0.866, 0.0, 0.5), GreenConvention::OpenGl);
    let [a, b] = [tilt(1.0), tilt(-1.0)];
    let bytes = [a[0], a[1], a[2], 255, b[0], b[1], b[2], 255].to_vec();
    let t = Texture2d::from_rgba8("tilts", 2, 1, bytes, Role::Normal).unwrap().with_mips();
    let m = t.mips()[1].bytes();
    let n = decode_normal([m[0], m[1], m[2]], GreenConvention::OpenGl);
    assert!((n - Vec3::Z).length() < 0.02, "{n}");
    assert!(m[2] >= 254, "z is stored at full length: {m:?}");
    // Opposite normals cancel: the degenerate average is +z, never NaN.
    let up = encode_normal(Vec3::X, GreenConvention::OpenGl);
    let down = encode_normal(-Vec3::X, GreenConvention::OpenGl);
    let t = Texture2d::from_rgba8(
        "cancel",
        2,
        1,
        [up[0], up[1], up[2], 255, down[0], down[1], down[2], 255].to_vec(),
        Role::Normal,
    )
    .unwrap()
    .with_mips();
    assert_eq!(t.mips()[1].bytes(), [128, 128, 255, 255], "+z, as 8 bits store it");
}

#[test]
fn alpha_is_averaged_linearly_in_colour_textures() {
    let t = Texture2d::from_rgba8("alpha", 2, 1, vec![255, 255, 255, 0, 255, 255, 255, 255], Role::Color)
        .unwrap()
        .with_mips();
    assert_eq!(t.mips()[1].bytes(), [255, 255, 255, 128]);
}

fn summary(t: &Texture2d) -> String {
    let mut s = format!("{} ({:?} {:?}, {:?})\n", t.name(), t.format(), t.role(), t.wgpu_format());
    for (level, m) in t.mips().iter().enumerate() {
        let mean = mean(t, level as u32);
        let first = t.texel(level as u32, 0, 0);
        writeln!(
            s,
            "  level {level}: {}x{}, {} bytes/row, mean ({}), texel (0,0) ({})",
            m.width(),
            m.height(),
            t.bytes_per_row(level as u32).unwrap(),
            mean.to_array().map(num).join(", "),
            first.to_array().map(num).join(", ")
        )
        .unwrap();
    }
    s
}

#[test]
fn mip_chain_summaries() {
    let chains = [
        checker(16, 4, Vec4::new(0.0, 0.0, 0.0, 1.0), Vec4::ONE, Role::Color).unwrap().with_mips(),
        checker(6, 3, Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(0.0, 0.0, 1.0, 1.0), Role::Data).unwrap().with_mips(),
        Texture2d::from_fn("gradient 8x3", 8, 3, TexelFormat::Rgba16Float, Role::Color, |x, y| {
            Vec4::new(x as f32 * 4.0, y as f32, 0.5, 1.0)
        })
        .unwrap()
        .with_mips(),
        lucent_texture::brick(32).unwrap().1.with_mips(),
    ];
    insta::assert_snapshot!(chains.iter().map(summary).collect::<Vec<_>>().join("\n"));
}
