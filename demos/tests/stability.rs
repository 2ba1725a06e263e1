//! The lighting models at their failure points (pow(0, 0), a light at
//! distance zero, grazing light, brushing along the light, a film of no
//! thickness): no pixel is NaN or infinite, and the image is the exact
//! formula's. The ground truth is lucent-reference's ray trace of the
//! demo's own scene, which evaluates the same model in f64 on the CPU: what
//! these points break is the arithmetic (a NaN, a division by zero, a
//! clamp in the wrong place), and the f64 evaluation is what the GPU's f32
//! one must still agree with there.

mod common;

use common::render_f32;
use lucent_demos::{
    ChartEntry, Demo, DemoError, Diffuse, GlslThinFilm, HlslAnis, MaterialChart, MaterialKnobs, OnOff,
    SeparateSpecular, Shiny, knobs_for,
};
use lucent_eval::{FlipStats, Tolerance, flip};
use lucent_reference::{RenderSettings, Uniform, glam::DVec3, render, render_textured};
use lucent_scene::Scene;
use lucent_texture::{Sampled, SamplerPreset, Texture2d};

/// The side of the compared images: big enough for a highlight to cover
/// hundreds of pixels, small enough to trace in a fraction of a second.
const SIZE: u32 = 128;

/// FLIP of the GPU's image of `D` with `sets` against the trace of the
/// scene `scene` builds from the same knobs (reading `albedo` as the
/// forward pass binds it, or white), seen from the demo's initial view,
/// after checking the float render for non-finite values.
fn against_trace<D: Demo>(
    sets: &[&str],
    scene: fn(&D::Knobs) -> Result<Scene, DemoError>,
    albedo: Option<(Texture2d, SamplerPreset)>,
) -> FlipStats {
    let (drawn, _, scene) = common::finite_and_drawn::<D>(sets, SIZE, scene);
    // The forward pass draws no shadows; the trace is asked for the same
    // light transport.
    let settings = RenderSettings { shadows: false, ..RenderSettings::new(SIZE, SIZE) };
    let traced = match &albedo {
        Some((texture, preset)) => {
            let sampler = Sampled { texture, preset: *preset };
            render_textured(&scene, &settings, &Uniform(DVec3::ZERO), &sampler)
        }
        None => render(&scene, &settings, &Uniform(DVec3::ZERO)),
    };
    flip(&traced.unwrap_or_else(|e| panic!("{e}")).to_srgb8(), &drawn).unwrap().stats
}

/// The chart with the selected sphere showing the knobs' values (what the
/// demo draws once the knobs have edited it).
fn material_chart(knobs: &MaterialKnobs) -> Result<Scene, DemoError> {
    let mut entries: Vec<ChartEntry> = MaterialChart::entries(&knobs_for::<MaterialChart>(&[]).unwrap()).0;
    entries[knobs.selected].values = [knobs.ambient, knobs.diffuse, knobs.specular, knobs.shininess];
    MaterialChart::scene(&entries, knobs.selected)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_failure_points_are_finite_and_the_exact_formulas() {
    let checker = || Some((SeparateSpecular::albedo(OnOff::On).unwrap(), SeparateSpecular::SAMPLER));
    let cases: Vec<(&str, FlipStats, Tolerance)> = vec![
        // pow(0, 0) on every pixel whose bounce vector faces away.
        (
            "shiny exponent 0",
            against_trace::<Shiny>(&["exponent=0"], Shiny::scene, None),
            common::limit(0.006, 0.04, 0.06),
        ),
        // A point light at the centre of the sphere: every sphere pixel has
        // the light behind it, and the light is at distance zero from no
        // pixel but close to many.
        (
            "shiny light at centre",
            against_trace::<Shiny>(
                &["light_distance=0.5", "light_elevation=0", "light_azimuth=-90"],
                Shiny::scene,
                None,
            ),
            common::limit(0.002, 0.03, 0.04),
        ),
        // Light from straight above: grazing on every silhouette.
        (
            "diffuse grazing",
            against_trace::<Diffuse>(&["light=directional", "light_elevation=90"], Diffuse::scene, None),
            common::limit(0.006, 0.04, 0.05),
        ),
        // The brightest rig: several lights at full intensity.
        (
            "diffuse bright rig",
            against_trace::<Diffuse>(&["lights=4", "light_color=4,4,4", "ambient=1"], Diffuse::scene, None),
            common::limit(0.003, 0.03, 0.06),
        ),
        // A sphere with shininess 0 in the material chart: pow(0, 0) again.
        (
            "material shininess 0",
            against_trace::<MaterialChart>(&["selected=0", "shininess=0"], material_chart, None),
            common::limit(0.012, 0.08, 0.1),
        ),
        // Brushing along every direction: somewhere the tangent is parallel
        // to the light or the view, on the ball it turns through the normal.
        (
            "hlslanis analytic",
            against_trace::<HlslAnis>(&["brush_angle=90", "exponent=512"], HlslAnis::scene, None),
            common::limit(0.004, 0.05, 0.06),
        ),
        // The broadest highlight, added after the checker texture.
        (
            "separate specular",
            against_trace::<SeparateSpecular>(&["exponent=1"], SeparateSpecular::scene, checker()),
            common::limit(0.01, 0.06, 0.08),
        ),
        // No film at all: it must reduce to the bare substrate, not divide
        // by zero, whatever the colour method.
        (
            "thin film 0 nm",
            against_trace::<GlslThinFilm>(&["thickness=0"], GlslThinFilm::scene, None),
            common::limit(0.0005, 0.002, 0.1),
        ),
        (
            "thin film 0 nm rgb",
            against_trace::<GlslThinFilm>(&["thickness=0", "method=rgb"], GlslThinFilm::scene, None),
            common::limit(0.0005, 0.002, 0.1),
        ),
        // One wavelength, and a film of the substrate's own index.
        (
            "thin film one wavelength",
            against_trace::<GlslThinFilm>(
                &["wavelengths=1", "n_film=2.5", "n_substrate=2.5"],
                GlslThinFilm::scene,
                None,
            ),
            common::limit(0.01, 0.08, 0.35),
        ),
    ];
    common::assert_within(&cases, "the exact formula's");
}

/// The approximations at the ends of their tables, where they are far
/// from the exact formula by design (a 2 x 2 Kajiya-Kay table, a fringe
/// texture asked for 2000 nm): finite, and what they drew when blessed
/// (`tests/golden/stability-*.png`, looked at).
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_tables_at_their_ends_are_finite_and_their_goldens() {
    let sets = ["method=lut", "lut_size=2"];
    assert!(render_f32::<HlslAnis>(&sets).iter().all(|v| v.is_finite()), "hlslanis 2 x 2 table");
    common::golden::<HlslAnis>("stability-hlslanis-lut-2", &sets);
    let sets = ["thickness=2000", "method=texture"];
    assert!(render_f32::<GlslThinFilm>(&sets).iter().all(|v| v.is_finite()), "thin film 2000 nm texture");
    common::golden::<GlslThinFilm>("stability-glslthinfilm-texture-2000nm", &sets);
}
