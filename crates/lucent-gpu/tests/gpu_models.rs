//! The WGSL twins agree with the f64 CPU references: on 10,000+ random
//! inputs within 1e-4, and exactly where the inputs are degenerate.

mod common;

use common::ctx;
use lucent_gpu::{ModelSample, evaluate_model};
use lucent_light::glam::{DVec3, DVec4};
use lucent_light::{Light, Lights, Material, Model, ModelInput, random_inputs};

fn compare(model: Model, cases: &[ModelInput], tolerance: f64) -> f64 {
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), model, &samples).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(gpu.len(), cases.len());
    let mut worst = 0.0f64;
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = case.shade(model);
        let g = DVec4::from(g.map(f64::from));
        assert!(g.is_finite(), "{model:?} case {i}: GPU gave {g}");
        let err = (g.truncate() - cpu).abs().max_element();
        worst = worst.max(err);
        assert!(
            err <= tolerance,
            "{model:?} case {i}: GPU {} vs CPU {cpu} (error {err:.2e}); normal {}, position {}, {:?}, {:?}",
            g.truncate(),
            case.normal,
            case.position,
            case.material,
            case.lights
        );
    }
    worst
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_models_agree_with_the_f64_references_on_random_inputs() {
    let cases = random_inputs(12_000, 0x00C0_FFEE, (1.0, 200.0));
    for model in [Model::Diffuse, Model::Shiny] {
        let worst = compare(model, &cases, 1e-4);
        eprintln!("{model:?}: worst absolute error {worst:.2e} over {} inputs", cases.len());
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_models_are_finite_and_match_at_degenerate_inputs() {
    let ambient = DVec3::splat(0.2);
    let plastic = Material::lecture_plastic(DVec3::new(0.9, 0.3, 0.1));
    let p = DVec3::new(0.0, 0.0, -2.0);
    let one = |l: Light| Lights::new(ambient, vec![l]).unwrap();
    let white = DVec3::ONE;
    let cases = [
        // A zero-length interpolated normal.
        ModelInput {
            normal: DVec3::ZERO,
            position: p,
            material: plastic,
            lights: one(Light::point(DVec3::Y * 3.0, white)),
        },
        // The light exactly at the surface point.
        ModelInput { normal: DVec3::Z, position: p, material: plastic, lights: one(Light::point(p, white)) },
        // The eye exactly at the surface point.
        ModelInput {
            normal: DVec3::Z,
            position: DVec3::ZERO,
            material: plastic,
            lights: one(Light::point(DVec3::Z, white)),
        },
        // Grazing view: v perpendicular to n.
        ModelInput { normal: DVec3::Y, position: p, material: plastic, lights: one(Light::point(DVec3::Y, white)) },
        // Grazing light: l perpendicular to n.
        ModelInput {
            normal: DVec3::Y,
            position: p,
            material: plastic,
            lights: one(Light::directional(DVec3::X, white)),
        },
        // pow(0, 0): exponent 0 where the bounce vector faces away (r.v <= 0).
        ModelInput {
            normal: DVec3::Z,
            position: p,
            material: Material::new(plastic.color, plastic.specular, 0.0).unwrap(),
            lights: one(Light::directional(-DVec3::Z, white)),
        },
        // pow(0, 0) with r.v exactly 0.
        ModelInput {
            normal: DVec3::Y,
            position: DVec3::new(0.0, 0.0, -1.0),
            material: Material::new(plastic.color, plastic.specular, 0.0).unwrap(),
            lights: one(Light::directional(DVec3::Y, white)),
        },
        // A denormal-length normal.
        ModelInput {
            normal: DVec3::splat(1e-20),
            position: p,
            material: plastic,
            lights: one(Light::point(DVec3::Y, white)),
        },
        // No lights at all.
        ModelInput { normal: DVec3::Z, position: p, material: plastic, lights: Lights::new(ambient, vec![]).unwrap() },
    ];
    for model in [Model::Diffuse, Model::Shiny] {
        compare(model, &cases, 1e-6);
    }
}
