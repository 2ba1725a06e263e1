//! Models nobody here made, in the demos that take `--model`: the shared
//! Stanford bunny (OBJ without normals), Khronos's Duck (a scaling root
//! node, 4,212 triangles) and BoxTextured (a Z-up-to-Y-up node matrix).
//! Each demo's GPU image of the model is compared by FLIP with its ground
//! truth of the same loaded scene (what the window's live error traces:
//! lucent-reference's trace through the same camera, its passes averaged),
//! at the limits below: about 1.3 times the largest of the three models'
//! errors, which Vulkan (lavapipe) and GL (llvmpipe) measure alike to four
//! digits (`cargo test -p lucent-demos --test real_models -- --nocapture`
//! prints them; `LUCENT_WRITE_IMAGES=1` writes every image compared, a
//! failure writes its own). What they are against, per demo: diffuse and
//! shiny 0.002 to 0.004 mean (rounding and edge coverage), hwshadowmap
//! 0.010 to 0.015 (the map's texels at the silhouettes), depthoffield 0.036
//! to 0.039 (the gather against the traced lens), reflection 0.065 to 0.077
//! (one cube map from the mirror's centre against the traced mirror),
//! dynamicao 0.052 to 0.076 (Bunnell's discs against traced AO; the box,
//! 24 vertices, makes discs as large as its faces and the worst error). A
//! wrong model, the image of one against another's truth, is outside each
//! demo's limits (by a factor of 1.2 for dynamicao, whose method's own error
//! is near a wrong model's).
//!
//! normalmap's truth traces the map's texels at 64 jittered samples a pixel,
//! the pixel's average of the shading, which the GPU's trilinear mips
//! approximate by averaging the normals first: 0.009 to 0.041 mean, the
//! BoxTextured's brick faces the worst (their mortar lines, where the mips
//! average normals that point apart); a map read with the wrong green
//! convention on the GPU (bumps as dents) takes the Duck's p99 from 0.15 to
//! 0.55.

mod common;

use lucent_demos::live_truth::Truth;
use lucent_demos::{Demo, Orbit, knobs_for, render_frames_from};
use std::path::PathBuf;

const SIZE: (u32, u32) = (128, 128);
const MODELS: [&str; 3] = ["bunny/bunny.obj", "khronos/Duck/Duck.gltf", "khronos/BoxTextured/BoxTextured.gltf"];

fn shared(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/models").join(name);
    assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
    path
}

/// Where a failing comparison leaves the GPU's image, the truth and FLIP's
/// error map: `target/real-models/DEMO-MODEL-{gpu,truth,flip}.png`.
fn write_images(name: &str, gpu: &image::RgbaImage, truth: &image::RgbaImage, flip: &image::RgbImage) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/real-models");
    std::fs::create_dir_all(&dir).unwrap();
    lucent_eval::write_png(&dir.join(format!("{name}-gpu.png")), gpu).unwrap();
    lucent_eval::write_png(&dir.join(format!("{name}-truth.png")), truth).unwrap();
    lucent_eval::write_png(&dir.join(format!("{name}-flip.png")), flip).unwrap();
    eprintln!("wrote {}/{name}-{{gpu,truth,flip}}.png", dir.display());
}

/// The GPU's image of `D` with `model` against its truth's passes
/// averaged, from the demo's initial view: FLIP mean and 99th percentile,
/// and the three images for [`write_images`]. `truth_model` is the model
/// the truth is traced with (another one shows what the limits catch).
fn against_truth<D: Demo>(model: &str, truth_model: &str) -> (f32, f32, impl FnOnce(&str)) {
    let knobs = |m: &str| knobs_for::<D>(&[format!("model={}", shared(m).display())]).unwrap();
    let view: Orbit = D::initial_view();
    let mut truth: Truth =
        (D::TRUTH.expect("a truth"))(&knobs(truth_model), &view, SIZE).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
    let mut gpu_knobs = knobs(model);
    for s in &truth.gpu_sets {
        gpu_knobs.set(s).unwrap();
    }
    let (gpu, _, _) = render_frames_from::<D>(common::ctx(), &gpu_knobs, SIZE, 1, view, |_, _| Ok(()))
        .unwrap_or_else(|e| panic!("{} with {model}: {e}", D::NAME));
    let mut sum = truth.pass(0).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
    for k in 1..truth.passes {
        let pass = truth.pass(k).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
        sum.linear.iter_mut().zip(&pass.linear).for_each(|(s, p)| (0..3).for_each(|c| s[c] += p[c]));
    }
    let n = truth.passes as f32;
    sum.linear.iter_mut().for_each(|s| s.iter_mut().for_each(|c| *c /= n));
    assert!(sum.linear.iter().flatten().all(|v| v.is_finite()), "{}: a finite truth", D::NAME);
    let truth = sum.to_srgb8();
    let flip = lucent_eval::flip(&truth, &gpu).unwrap();
    (flip.stats.mean, flip.stats.p99, move |name: &str| write_images(name, &gpu, &truth, &flip.error_map))
}

/// Every model in `D` within `(mean, p99)` of its truth; and the image of
/// `wrong.0` against the truth of `wrong.1` outside them, so the limits
/// would see a model that did not load as placed.
fn check<D: Demo>((mean_limit, p99_limit): (f32, f32), wrong: (usize, usize)) {
    for model in MODELS {
        let (mean, p99, write) = against_truth::<D>(model, model);
        eprintln!("{:<14} {model:<40} FLIP mean {mean:.4}  p99 {p99:.4}", D::NAME);
        let stem = std::path::Path::new(model).file_stem().unwrap().to_string_lossy().to_string();
        if mean > mean_limit || p99 > p99_limit || std::env::var_os("LUCENT_WRITE_IMAGES").is_some() {
            write(&format!("{}-{stem}", D::NAME));
        }
        assert!(mean <= mean_limit && p99 <= p99_limit, "{} with {model}: FLIP mean {mean}, p99 {p99}", D::NAME);
    }
    let (mean, p99, _) = against_truth::<D>(MODELS[wrong.0], MODELS[wrong.1]);
    eprintln!(
        "{:<14} {} against {}'s truth: FLIP mean {mean:.4}  p99 {p99:.4}",
        D::NAME,
        MODELS[wrong.0],
        MODELS[wrong.1]
    );
    assert!(mean > mean_limit || p99 > p99_limit, "{}: the wrong model within the limits", D::NAME);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn diffuse_draws_real_models_as_traced() {
    check::<lucent_demos::Diffuse>((0.006, 0.025), (0, 1));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn shiny_draws_real_models_as_traced() {
    check::<lucent_demos::Shiny>((0.006, 0.025), (0, 1));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn hwshadowmap_shadows_real_models_as_traced() {
    check::<lucent_demos::HwShadowMap>((0.022, 0.45), (0, 1));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn dynamicao_occludes_real_models_as_traced() {
    check::<lucent_demos::DynamicAo>((0.085, 0.60), (0, 2));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn depthoffield_blurs_real_models_as_traced() {
    check::<lucent_demos::DepthOfFieldDemo>((0.05, 0.40), (0, 1));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn reflection_mirrors_real_models_as_traced() {
    check::<lucent_demos::Reflection>((0.10, 0.90), (0, 1));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn normalmap_maps_real_models_as_traced() {
    check::<lucent_demos::NormalMap>((0.055, 0.34), (0, 1));
}

/// normalmap on the models: the Duck (UVs, no tangents: MikkTSpace makes
/// them) shows the bricks' relief, so the map at full strength differs
/// from none; the bunny (no UVs: one texel of the map everywhere) draws.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn normalmap_maps_real_models_with_texture_coordinates() {
    use lucent_demos::{NormalMap, render_image};
    let render = |model: &str, strength: f64| {
        let sets = [format!("model={}", shared(model).display()), format!("strength={strength}")];
        let knobs = knobs_for::<NormalMap>(&sets).unwrap();
        render_image::<NormalMap>(common::ctx(), &knobs, SIZE, 1).unwrap_or_else(|e| panic!("{model}: {e}")).0
    };
    let relief = |model: &str| lucent_eval::flip(&render(model, 0.0), &render(model, 1.0)).unwrap().stats.mean;
    let (duck, bunny) = (relief(MODELS[1]), relief(MODELS[0]));
    eprintln!("normalmap: FLIP mean of the map at full strength against none: Duck {duck:.4}, bunny {bunny:.4}");
    // Measured 0.017 for the Duck against 0.0027 for the bunny, whose one
    // texel only tilts the normals a little.
    assert!(duck > 0.01 && duck > 3.0 * bunny, "the Duck's bricks do not show: {duck} (bunny {bunny})");
}
