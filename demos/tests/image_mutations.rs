//! The golden tolerances can fail: each kind of golden (lit, textured, cube
//! mapped, projected) is rendered as its golden test renders it and passes
//! its tolerance, and then fails it once the image is mutated by a 2% hue
//! change, a shifted highlight, or a missing shadow of 256 pixels (0.4% of
//! the image).

mod common;

use common::ctx;
use image::RgbaImage;
use lucent_demos::{Demo, EnvMap, ProjectorDemo, Shiny, TextureDemo, knobs_for, render_image};
use lucent_eval::{Tolerance, flip};
use std::path::PathBuf;

fn render<D: Demo>() -> RgbaImage {
    let knobs = knobs_for::<D>(&[]).unwrap();
    render_image::<D>(ctx(), &knobs, (256, 256), 1).unwrap_or_else(|e| panic!("{e}")).0
}

fn reference(name: &str) -> RgbaImage {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(format!("{name}.png"));
    image::open(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8()
}

/// Every pixel's hue turned by 2% of the circle (7.2 degrees) about the
/// grey axis, keeping its brightness.
fn hue_turned(img: &RgbaImage) -> RgbaImage {
    let (c, s) = (7.2f32.to_radians().cos(), 7.2f32.to_radians().sin());
    let k = 1.0 / 3.0;
    let sq = (1.0f32 / 3.0).sqrt();
    // Rodrigues' rotation about (1, 1, 1) / sqrt(3).
    let m = [
        [c + (1.0 - c) * k, (1.0 - c) * k - sq * s, (1.0 - c) * k + sq * s],
        [(1.0 - c) * k + sq * s, c + (1.0 - c) * k, (1.0 - c) * k - sq * s],
        [(1.0 - c) * k - sq * s, (1.0 - c) * k + sq * s, c + (1.0 - c) * k],
    ];
    let mut out = img.clone();
    for p in out.pixels_mut() {
        let v = [p[0], p[1], p[2]].map(f32::from);
        for (row, ch) in m.iter().zip(0..3) {
            p[ch] = (row[0] * v[0] + row[1] * v[1] + row[2] * v[2]).round().clamp(0.0, 255.0) as u8;
        }
    }
    out
}

fn luma(p: &image::Rgba<u8>) -> u32 {
    2 * u32::from(p[0]) + 5 * u32::from(p[1]) + u32::from(p[2])
}

/// The 24x24 window around the brightest pixel, turned 8 pixels sideways
/// (wrapping within the window): the highlight moves, nothing else does.
fn highlight_shifted(img: &RgbaImage) -> RgbaImage {
    let (w, h) = img.dimensions();
    let (bx, by) = img.enumerate_pixels().max_by_key(|(_, _, p)| luma(p)).map(|(x, y, _)| (x, y)).unwrap();
    let (x0, y0) = (bx.saturating_sub(12).min(w - 24), by.saturating_sub(12).min(h - 24));
    let mut out = img.clone();
    for y in 0..24 {
        for x in 0..24 {
            out.put_pixel(x0 + (x + 8) % 24, y0 + y, *img.get_pixel(x0 + x, y0 + y));
        }
    }
    out
}

/// A 16x16 block (256 pixels) in the middle of the image, where the scene
/// is, lit 48 codes brighter: a shadow that went missing.
fn shadow_missing(img: &RgbaImage) -> RgbaImage {
    let mut out = img.clone();
    let (w, h) = img.dimensions();
    for y in h / 2..h / 2 + 16 {
        for x in w / 2..w / 2 + 16 {
            let p = out.get_pixel_mut(x, y);
            for c in 0..3 {
                p[c] = p[c].saturating_add(48);
            }
        }
    }
    out
}

/// A named change to an image.
type Mutation = (&'static str, fn(&RgbaImage) -> RgbaImage);

fn check(name: &str, image: RgbaImage, tolerance: Tolerance) {
    let golden = reference(name);
    let s = flip(&golden, &image).unwrap().stats;
    assert!(tolerance.admits(&s), "{name} as rendered fails its own tolerance: {s:?}");
    let mutations: [Mutation; 3] = [
        ("hue turned 2%", hue_turned),
        ("highlight shifted", highlight_shifted),
        ("256-pixel shadow missing", shadow_missing),
    ];
    for (what, mutate) in mutations {
        let s = flip(&golden, &mutate(&image)).unwrap().stats;
        eprintln!("{name}, {what}: FLIP mean {:.4}, p99 {:.4}, p99.9 {:.4}", s.mean, s.p99, s.p999);
        assert!(!tolerance.admits(&s), "{name}: {what} passes the tolerance {tolerance:?}: {s:?}");
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_lit_golden_fails_each_mutation() {
    check("shiny", render::<Shiny>(), Tolerance::default());
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_textured_golden_fails_each_mutation() {
    check("texture", render::<TextureDemo>(), Tolerance::default());
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_cube_mapped_golden_fails_each_mutation() {
    check("envmap", render::<EnvMap>(), Tolerance::default());
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_projected_golden_fails_each_mutation() {
    check("projector", render::<ProjectorDemo>(), Tolerance::default());
}
