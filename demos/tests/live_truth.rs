//! Every demo's ground truth for a view (what the window's live error
//! traces): its first pass compared by FLIP with the GPU's image of the
//! same view. A truth that does not match its view (another camera, another
//! background, channels that mean something else) shows as a large error.

mod common;

use lucent_demos::live_truth::Truth;
use lucent_demos::{Demo, Orbit, knobs_for, render_frames_from};

const SIZE: (u32, u32) = (96, 72);

/// The FLIP mean of `D`'s GPU image against its truth's first pass, from a
/// view turned away from the initial one.
fn first_pass<D: Demo>() -> (String, f32) {
    let knobs = knobs_for::<D>(&[]).unwrap();
    let view = Orbit { yaw: D::initial_view().yaw + 0.3, ..D::initial_view() };
    let mut truth: Truth =
        (D::TRUTH.expect("a truth"))(&knobs, &view, SIZE).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
    let mut gpu_knobs = knobs.clone();
    for s in &truth.gpu_sets {
        gpu_knobs.set(s).unwrap();
    }
    let (gpu, _, _) = render_frames_from::<D>(common::ctx(), &gpu_knobs, SIZE, 1, view, |_, _| Ok(())).unwrap();
    let traced = truth.pass(0).unwrap_or_else(|e| panic!("{}: {e}", D::NAME));
    assert!(traced.linear.iter().flatten().all(|v| v.is_finite()), "{}: a finite truth", D::NAME);
    assert_eq!((traced.width, traced.height), SIZE, "{}: the truth is the view's size", D::NAME);
    let stats = lucent_eval::flip(&traced.to_srgb8(), &gpu).unwrap().stats;
    (truth.name.clone(), stats.mean)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn every_truth_matches_its_view() {
    use lucent_demos::*;
    let results = [
        ("diffuse", first_pass::<Diffuse>()),
        ("shiny", first_pass::<Shiny>()),
        ("material", first_pass::<MaterialChart>()),
        ("hlslanis", first_pass::<HlslAnis>()),
        ("separatespecular", first_pass::<SeparateSpecular>()),
        ("glslthinfilm", first_pass::<GlslThinFilm>()),
        ("envmap", first_pass::<EnvMap>()),
        ("fresnel", first_pass::<Fresnel>()),
        ("glsldispersion", first_pass::<GlslDispersion>()),
        ("reflection", first_pass::<Reflection>()),
        ("normalmap", first_pass::<NormalMap>()),
        ("projector", first_pass::<ProjectorDemo>()),
        ("hwshadowmap", first_pass::<HwShadowMap>()),
        ("depthoffield", first_pass::<DepthOfFieldDemo>()),
        ("dynamicao", first_pass::<DynamicAo>()),
    ];
    for (demo, (name, mean)) in &results {
        eprintln!("{demo:<18} FLIP mean {mean:.4}  {name}");
    }
    for (demo, (_, mean)) in &results {
        // 0.02 to 0.08 where the truth traces what the technique leaves out (interreflections, both
        // interfaces of glass, the area light); a truth of another view or background was 0.44 or more.
        assert!(*mean < 0.15, "{demo}: the GPU's image against its truth, FLIP mean {mean}");
    }
}
