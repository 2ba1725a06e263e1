//! The CPU sampler against the WebGPU/Vulkan rules, and the presets'
//! wgpu descriptors.

mod common;

use common::assert_close;
use lucent_texture::glam::{Vec2, Vec4};
use lucent_texture::wgpu_types::{AddressMode, FilterMode, MipmapFilterMode};
use lucent_texture::{Filter, Role, SamplerPreset, TexelFormat, Texture2d, Wrap};
use std::fmt::Write;

/// A 4x2 float texture whose texel (x, y) holds (x, y, 10x + y, 1), so a
/// sample says exactly which texels it read and how much of each.
fn ids() -> Texture2d {
    Texture2d::from_fn("ids", 4, 2, TexelFormat::Rgba16Float, Role::Data, |x, y| {
        Vec4::new(x as f32, y as f32, (10 * x + y) as f32, 1.0)
    })
    .unwrap()
}

fn nearest(wrap: Wrap) -> SamplerPreset {
    SamplerPreset::new(Filter::Nearest, false, wrap)
}

#[test]
fn nearest_picks_the_texel_under_the_coordinate() {
    let t = ids();
    let at = |u: f32, v: f32, wrap| t.sample(&nearest(wrap), Vec2::new(u, v), 0.0).truncate().truncate();
    // Texel i spans [i / w, (i + 1) / w): its left edge belongs to it.
    assert_eq!(at(0.0, 0.0, Wrap::Clamp), Vec2::new(0.0, 0.0));
    assert_eq!(at(0.2499, 0.4999, Wrap::Clamp), Vec2::new(0.0, 0.0));
    assert_eq!(at(0.25, 0.5, Wrap::Clamp), Vec2::new(1.0, 1.0));
    assert_eq!(at(0.99, 0.99, Wrap::Clamp), Vec2::new(3.0, 1.0));
    // Outside [0, 1): the address modes on texel indices.
    let xs = |wrap| [-0.9, -0.1, 1.0, 1.3, 1.8, 2.1].map(|u| at(u, 0.25, wrap).x as i32);
    assert_eq!(xs(Wrap::Clamp), [0, 0, 3, 3, 3, 3]);
    assert_eq!(xs(Wrap::Repeat), [0, 3, 0, 1, 3, 0]);
    assert_eq!(xs(Wrap::Mirror), [3, 0, 3, 2, 0, 0]);
}

#[test]
fn bilinear_blends_around_texel_centres() {
    let t = ids();
    let linear = |wrap| SamplerPreset::new(Filter::Linear, false, wrap);
    // At a texel centre, exactly that texel.
    for (x, y) in [(0, 0), (3, 1), (2, 0)] {
        let uv = Vec2::new((x as f32 + 0.5) / 4.0, (y as f32 + 0.5) / 2.0);
        assert_close(t.sample(&linear(Wrap::Repeat), uv, 0.0), t.texel(0, x, y), 1e-6, "centre");
    }
    // A quarter of the way from texel 1's centre to texel 2's.
    let v = t.sample(&linear(Wrap::Clamp), Vec2::new((1.5 + 0.25) / 4.0, 0.25), 0.0);
    assert_close(v, Vec4::new(1.25, 0.0, 12.5, 1.0), 1e-5, "quarter");
    // At u = 0 the footprint straddles the edge: clamp reads texel 0 twice,
    // repeat blends texel 3 with texel 0, mirror reads texel 0 and its mirror image (texel 0).
    let edge = |wrap| t.sample(&linear(wrap), Vec2::new(0.0, 0.25), 0.0).x;
    assert_eq!(edge(Wrap::Clamp), 0.0);
    assert_eq!(edge(Wrap::Repeat), 1.5);
    assert_eq!(edge(Wrap::Mirror), 0.0);
    assert_eq!(t.sample_bilinear(Vec2::new(0.0, 0.25), 0), t.sample(&linear(Wrap::Clamp), Vec2::new(0.0, 0.25), 0.0));
}

#[test]
fn lod_selects_and_blends_levels() {
    // f = x + 4y on 4x4: at uv (0.25, 0.25) bilinear reads 2.5 from level 0
    // (texels 0, 1, 4, 5), 2.5 from level 1 (its texel 0) and 7.5 from level 2.
    let t =
        Texture2d::from_fn("ramp", 4, 4, TexelFormat::Rgba16Float, Role::Data, |x, y| Vec4::splat((x + 4 * y) as f32))
            .unwrap()
            .with_mips();
    assert_eq!(t.level_count(), 3);
    let uv = Vec2::splat(0.25);
    let at = |preset: SamplerPreset, lod: f32| t.sample(&preset, uv, lod).x;
    let tri = SamplerPreset::TRILINEAR_REPEAT;
    assert_eq!(
        [-1.0, 0.0, 1.0, 1.25, 1.5, 2.0, 9.0, f32::NAN].map(|l| at(tri, l)),
        [2.5, 2.5, 2.5, 3.75, 5.0, 7.5, 7.5, 2.5]
    );
    // Nearest: level 0 reads texel (1, 1) = 5; nearest mipmapping rounds with .5 going down.
    let near = SamplerPreset::new(Filter::Nearest, true, Wrap::Repeat);
    assert_eq!([0.0, 0.5, 0.6, 1.5, 1.51, 7.0].map(|l| at(near, l)), [5.0, 5.0, 2.5, 2.5, 7.5, 7.5]);
    // Mipmaps off reads level 0 whatever the lod.
    let off = SamplerPreset::new(Filter::Linear, false, Wrap::Repeat);
    assert_eq!([0.0, 1.0, 3.0].map(|l| at(off, l)), [2.5; 3]);
}

#[test]
fn never_panics_on_wild_coordinates() {
    let t = ids().with_mips();
    for preset in SamplerPreset::all() {
        for uv in [Vec2::NAN, Vec2::INFINITY, Vec2::NEG_INFINITY, Vec2::splat(1e30), Vec2::splat(-1e30)] {
            for lod in [f32::NAN, -1e30, 1e30, 0.5] {
                let v = t.sample(&preset, uv, lod);
                assert!(v.is_finite(), "{preset:?} at {uv} lod {lod}: {v}");
            }
        }
    }
    assert_eq!(t.texel(99, 99, 99), t.texel(t.level_count() - 1, 0, 0));
}

#[test]
fn preset_descriptors() {
    let mut s = String::new();
    for p in SamplerPreset::all() {
        let d = p.descriptor();
        writeln!(
            s,
            "{:<22} u={:?} v={:?} w={:?} mag={:?} min={:?} mip={:?} lod=[{}, {}] aniso={} compare={:?}",
            d.label.unwrap(),
            d.address_mode_u,
            d.address_mode_v,
            d.address_mode_w,
            d.mag_filter,
            d.min_filter,
            d.mipmap_filter,
            d.lod_min_clamp,
            d.lod_max_clamp,
            d.anisotropy_clamp,
            d.compare
        )
        .unwrap();
    }
    insta::assert_snapshot!(s);
    let d = SamplerPreset::TRILINEAR_REPEAT.descriptor();
    assert_eq!(
        (d.address_mode_u, d.min_filter, d.mipmap_filter),
        (AddressMode::Repeat, FilterMode::Linear, MipmapFilterMode::Linear)
    );
    assert_eq!(SamplerPreset::NEAREST_CLAMP.descriptor().lod_max_clamp, 0.0);
    assert_eq!(
        SamplerPreset::new(Filter::Linear, false, Wrap::Mirror).descriptor().address_mode_v,
        AddressMode::MirrorRepeat
    );
    assert_eq!(SamplerPreset::all().count(), 12);
}

#[test]
fn filters_and_wraps_parse_from_their_names_and_refuse_others() {
    assert_eq!(["nearest", "linear"].map(|n| n.parse::<Filter>().unwrap()), [Filter::Nearest, Filter::Linear]);
    assert_eq!(
        ["repeat", "clamp", "mirror"].map(|n| n.parse::<Wrap>().unwrap()),
        [Wrap::Repeat, Wrap::Clamp, Wrap::Mirror]
    );
    let e = "trilinear".parse::<Filter>().unwrap_err().to_string();
    assert_eq!(e, "unknown filter \"trilinear\"; use one of: nearest, linear");
    let e = "Repeat".parse::<Wrap>().unwrap_err().to_string();
    assert_eq!(e, "unknown wrap mode \"Repeat\"; use one of: repeat, clamp, mirror");
}
