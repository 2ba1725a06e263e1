//! The `hwshadowmap` demo against ray-traced visibility from the same light,
//! pixel for pixel: acne under the default bias over the light's elevations,
//! contact between a box and its shadow, PCSS against an area light, and
//! the demo's views as golden images.

mod common;

use common::golden;
use lucent_demos::{Demo, HwShadowMap, knobs_for, render_float};
use lucent_eval::{ShadowErrors, shadow_errors};
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_reference::{DiscLight, Image, RenderSettings, light_visibility};

fn ctx() -> GpuContext {
    GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

fn knobs(sets: &[String]) -> lucent_demos::Knobs {
    knobs_for::<HwShadowMap>(sets).unwrap()
}

/// The shadow map's visibility in every pixel of the demo's initial view.
fn gpu_visibility(ctx: &GpuContext, sets: &[String], size: u32) -> Vec<f32> {
    let mut sets = sets.to_vec();
    sets.push("view=visibility".into());
    let rgba = render_float::<HwShadowMap>(ctx, &knobs(&sets), (size, size)).unwrap();
    rgba.chunks_exact(4).map(|p| p[0]).collect()
}

/// Ray-traced visibility of the demo's light (a disc of `radius` with
/// `samples` rays, or the point light) in the same pixels.
fn reference(sets: &[String], size: u32, radius: f64, samples: u32) -> Image {
    let knobs = knobs(sets);
    let mut scene = HwShadowMap::scene(&knobs).unwrap();
    scene.camera = HwShadowMap::initial_view().camera(1.0);
    let center = HwShadowMap::light_position(&knobs).as_dvec3();
    let axis = lucent_demos::SHADOW_TARGET.as_dvec3() - center;
    light_visibility(&scene, &RenderSettings::new(size, size), &DiscLight { center, axis, radius, samples }).unwrap()
}

fn errors(ctx: &GpuContext, sets: &[String], size: u32, object: Option<usize>) -> ShadowErrors {
    let gpu = gpu_visibility(ctx, sets, size);
    shadow_errors(&gpu, &reference(sets, size, 0.0, 1).linear, object).unwrap()
}

fn sets(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

#[test]
#[ignore = "measurement: prints acne and leaks for every bias over the elevations"]
fn print_bias_schemes_over_elevations() {
    let ctx = ctx();
    for bias in ["slope", "constant", "normal_offset", "adaptive"] {
        for elevation in [10, 20, 40, 60, 90] {
            let s = sets(&[&format!("bias={bias}"), &format!("elevation={elevation}")]);
            let e = errors(&ctx, &s, 512, Some(0));
            eprintln!(
                "{bias} {elevation}: receivers {} acne {:.5} leaks {:.5}",
                e.receivers,
                e.acne_fraction(),
                e.leak_fraction()
            );
        }
    }
}
