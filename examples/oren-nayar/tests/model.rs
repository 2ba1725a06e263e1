//! The added model holds to the same standard as lucent's own: its WGSL
//! agrees with its f64 twin on random and degenerate inputs, its closed
//! forms hold, and the forward renderer draws it as lucent-reference
//! traces it.

use glam::DVec3;
use lucent_example_oren_nayar::{OREN_NAYAR, Roughness, oren_nayar, oren_nayar_terms, rough, scene};
use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, ModelSample, RenderTarget, evaluate_model};
use lucent_light::{Light, Lights, Model, ModelInput, ModelTextures, SurfacePoint, diffuse, random_inputs};
use std::sync::OnceLock;

/// One device for the file; a missing adapter fails (LUCENT_SKIP_GPU=1
/// lists the GPU tests as ignored instead).
fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        GpuContext::headless(&req).unwrap_or_else(|e| panic!("GPU test needs an adapter: {e}"))
    })
}

const MODEL: Model = Model::new(&OREN_NAYAR);

/// Random inputs with roughness from 0 to 1.6 radians.
fn cases(count: usize) -> Vec<ModelInput> {
    random_inputs(count, 0x0BE5_1994, (1.0, 100.0))
        .into_iter()
        .map(|mut c| {
            let radians = c.material.slots().reals.x;
            let radians = f64::from((1.6 * radians.fract().abs()) as f32);
            c.material = c.material.with(Roughness { radians }).unwrap();
            c
        })
        .collect()
}

fn worst_gpu_error(cases: &[ModelInput]) -> f64 {
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), MODEL, &samples, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut worst = 0.0f64;
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let g = DVec3::new(g[0].into(), g[1].into(), g[2].into());
        assert!(g.is_finite(), "case {i}: GPU gave {g}");
        let cpu = case.shade(MODEL, &ModelTextures::default());
        assert!(cpu.is_finite(), "case {i}: CPU gave {cpu}");
        worst = worst.max((g - cpu).abs().max_element());
    }
    worst
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_wgsl_twin_agrees_with_the_f64_model_on_random_inputs() {
    let worst = worst_gpu_error(&cases(12_000));
    eprintln!("oren_nayar: worst absolute GPU error {worst:.2e} over 12000 inputs");
    assert!(worst <= 1e-4, "worst {worst:.2e}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_degenerate_inputs_are_finite_and_agree() {
    let p = DVec3::new(0.0, 0.0, -2.0);
    let clay = rough(DVec3::new(0.8, 0.5, 0.3), 1.0).unwrap();
    let one = |l: Light| Lights::new(DVec3::splat(0.1), vec![l]).unwrap();
    let at = |normal: DVec3, position: DVec3, lights: Lights| ModelInput {
        surface: SurfacePoint::new(position, normal),
        material: clay,
        lights,
    };
    let cases = [
        at(DVec3::ZERO, p, one(Light::point(DVec3::Y * 3.0, DVec3::ONE))), // zero normal
        at(DVec3::Z, p, one(Light::point(p, DVec3::ONE))),                 // light at the point
        at(DVec3::Z, DVec3::ZERO, one(Light::point(DVec3::Z, DVec3::ONE))), // eye at the point
        at(DVec3::Y, p, one(Light::point(DVec3::Y, DVec3::ONE))),          // grazing view
        at(DVec3::Z, p, one(Light::directional(DVec3::X, DVec3::ONE))),    // grazing light
        at(-DVec3::Z, p, one(Light::point(DVec3::Z * 3.0, DVec3::ONE))),   // facing away
    ];
    let worst = worst_gpu_error(&cases);
    assert!(worst <= 1e-5, "worst {worst:.2e}");
}

#[test]
fn smooth_is_lambert_and_roughness_brightens_the_terminator() {
    for case in cases(2000) {
        let s = &case.surface;
        let smooth = case.material.with(Roughness { radians: 0.0 }).unwrap();
        let (on, lambert) = (
            oren_nayar(s.normal, s.position, &smooth, &case.lights),
            diffuse(s.normal, s.position, &smooth, &case.lights),
        );
        assert!((on - lambert).abs().max_element() < 1e-12, "{on} vs {lambert}");
    }
    // Lit from the side and seen from the front, as at a sphere's terminator
    // seen head on: a rough surface returns more than A times Lambert, and
    // a retro-reflecting view (light behind the eye) most of all.
    let lights = |at: DVec3| Lights::new(DVec3::ZERO, vec![Light::directional(at, DVec3::ONE)]).unwrap();
    let n = DVec3::new(0.8, 0.0, 0.6).normalize();
    let p = DVec3::new(0.0, 0.0, -3.0);
    let clay = rough(DVec3::ONE, 0.5).unwrap();
    let (a, b) = oren_nayar_terms(0.5);
    let back_lit = oren_nayar(n, p, &clay, &lights(DVec3::Z)).x;
    let nl = n.z;
    // phi = 0, theta_i = theta_r: the closed form A + B sin(t) tan(t).
    let t = nl.acos();
    assert!((back_lit - nl * (a + b * t.sin() * t.tan())).abs() < 1e-12, "{back_lit}");
    assert!(back_lit > 1.2 * a * nl);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_forward_renderer_draws_the_model_as_lucent_reference_traces_it() {
    let target = RenderTarget::new(ctx(), 128, 128).unwrap();
    let render = |roughness: f64| {
        let mut renderer = ForwardRenderer::new(ctx(), target.format());
        let image = renderer.render_to_image(ctx(), &scene(roughness).unwrap(), &target).unwrap();
        assert_eq!(renderer.built_models(), [MODEL], "one pipeline, for the added model");
        image
    };
    let mut settings = lucent_reference::RenderSettings::new(128, 128);
    settings.shadows = false;
    let traced = lucent_reference::render(&scene(0.6).unwrap(), &settings, &lucent_reference::Uniform(DVec3::ZERO))
        .unwrap()
        .to_srgb8();
    let rough_gpu = lucent_eval::flip(&traced, &render(0.6)).unwrap().stats;
    // The same scene drawn Lambert-smooth is what a wrong model looks like.
    let smooth_gpu = lucent_eval::flip(&traced, &render(0.0)).unwrap().stats;
    eprintln!("FLIP against the trace: rough {rough_gpu:?}, smooth {smooth_gpu:?}");
    assert!(rough_gpu.mean < 0.012 && rough_gpu.p99 < 0.05, "{rough_gpu:?}");
    assert!(smooth_gpu.mean > 2.0 * rough_gpu.mean, "{smooth_gpu:?} against {rough_gpu:?}");
}

#[test]
fn the_pipeline_compiles_only_what_the_model_needs() {
    let source = lucent_gpu::shader::compose(MODEL, lucent_gpu::shader::FORWARD);
    assert!(source.contains("fn oren_nayar(") && !source.contains("fn shiny(") && !source.contains("fn glass("));
    let module = naga::front::wgsl::parse_str(&source).unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
}
