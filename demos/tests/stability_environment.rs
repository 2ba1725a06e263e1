//! The environment-mapping demos at their extreme knobs: no pixel is NaN
//! or infinite, and the image is the one-bounce trace of the same scene
//! (lucent-reference reading the demo's cube map through
//! `CubeEnvironment`, `max_depth` 0, which is the light transport a cube
//! map lookup computes) or, where the method is far from it by design, the
//! golden it drew when blessed (the pattern of stability.rs).

mod common;

use common::render_f32;
use lucent_demos::{CubeMapName, Demo, DemoError, EnvMap, Fresnel, GlslDispersion, environment_cube, skybox_transform};
use lucent_eval::{FlipStats, Tolerance, flip};
use lucent_reference::{Background, CubeEnvironment, RenderSettings, render};
use lucent_scene::Scene;

const SIZE: u32 = 128;

/// FLIP of the GPU's image of `D` with `sets` against the one-bounce trace
/// of its scene in the cube map its knobs name (`cubemap`), after checking
/// the float render for non-finite values.
fn against_trace<D: Demo>(
    sets: &[&str],
    scene: fn(&D::Knobs) -> Result<Scene, DemoError>,
    cubemap: fn(&D::Knobs) -> CubeMapName,
) -> FlipStats {
    let (drawn, knobs, mut scene) = common::finite_and_drawn::<D>(sets, SIZE, scene);
    scene.objects[0].transform = skybox_transform(&scene.camera);
    let cube = environment_cube(cubemap(&knobs.typed())).unwrap_or_else(|e| panic!("{e}"));
    let settings =
        RenderSettings { background: Background::Environment, max_depth: 0, ..RenderSettings::new(SIZE, SIZE) };
    let traced = render(&scene, &settings, &CubeEnvironment(&cube)).unwrap_or_else(|e| panic!("{e}")).to_srgb8();
    flip(&traced, &drawn).unwrap().stats
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_extreme_knobs_are_finite_and_the_one_bounce_trace() {
    let cases: Vec<(&str, FlipStats, Tolerance)> = vec![
        // Every cube map; black and white mirrors.
        (
            "envmap faces",
            against_trace::<EnvMap>(&["cubemap=faces"], EnvMap::scene, |k| k.cubemap),
            common::limit(0.015, 0.2, 0.3),
        ),
        (
            "envmap checker black",
            against_trace::<EnvMap>(&["cubemap=checker", "tint=0"], EnvMap::scene, |k| k.cubemap),
            common::limit(0.008, 0.2, 0.6),
        ),
        (
            "envmap sky white",
            against_trace::<EnvMap>(&["cubemap=sky", "tint=1"], EnvMap::scene, |k| k.cubemap),
            common::limit(0.02, 0.15, 0.25),
        ),
        // Index 1 (no interface at all) and the densest glass, exact Fresnel.
        (
            "fresnel ior 1 exact",
            against_trace::<Fresnel>(&["ior=1", "method=exact"], Fresnel::scene, |k| k.cubemap),
            common::limit(0.015, 0.06, 0.09),
        ),
        (
            "fresnel ior 2.5 exact checker",
            against_trace::<Fresnel>(&["ior=2.5", "method=exact", "cubemap=checker"], Fresnel::scene, |k| k.cubemap),
            common::limit(0.003, 0.03, 0.15),
        ),
    ];
    common::assert_within(&cases, "the one-bounce trace's");
}

/// Where the method is far from the one-bounce trace by design (the
/// eye-frame lookup the lecture shows as a mistake, Schlick at index 2.5,
/// the dispersion demo's `(1 - n.v)^p` mix, its clamped ratio 0, 128
/// wavelengths): finite, and the golden it drew when blessed
/// (`tests/golden/stability-*.png`, looked at).
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_methods_far_from_the_trace_are_finite_and_their_goldens() {
    fn case<D: Demo>(name: &str, sets: &[&str]) {
        assert!(render_f32::<D>(sets).iter().all(|v| v.is_finite()), "{name}: non-finite values");
        common::golden::<D>(name, sets);
    }
    case::<EnvMap>("stability-envmap-faces-eye", &["cubemap=faces", "frame=eye"]);
    case::<Fresnel>("stability-fresnel-ior-2.5-schlick", &["ior=2.5", "method=schlick"]);
    // Ratios of 0 (clamped), above 1 (total internal reflection beyond
    // the critical angle), Fresnel powers 0 (all reflection) and 10, and
    // 1 and 128 wavelengths.
    case::<GlslDispersion>("stability-glsldispersion-eta-0", &["eta=0", "method=spectral", "wavelengths=1"]);
    case::<GlslDispersion>("stability-glsldispersion-eta-above-1", &["eta=1.5,1.2,1.0", "fresnel_power=10"]);
    case::<GlslDispersion>(
        "stability-glsldispersion-128-wavelengths",
        &["method=spectral", "wavelengths=128", "eta=1.5,0.3,0.9"],
    );
    case::<GlslDispersion>("stability-glsldispersion-power-0", &["fresnel_power=0", "cubemap=sky"]);
}
