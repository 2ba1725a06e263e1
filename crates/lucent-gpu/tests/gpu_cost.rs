//! The run-time operation counter: exact counts on small shaders, the
//! branches and loops it follows, and the models' costs it is for.

use lucent_gpu::{
    AdapterRequest, GpuContext, ModelSample, OpCount, TextureSlot, WgslProbe, instrument_wgsl, model_cost,
};

fn ctx() -> GpuContext {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

/// A compute shader calling `body` (WGSL defining `fn f(x: f32, n: u32) -> f32`)
/// on each input `(x, n)` and writing the counters.
fn harness(body: &str) -> String {
    format!(
        "var<private> lucent_alu_ops: u32;
var<private> lucent_fetches: u32;
@group(0) @binding(0) var<storage, read> inputs: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
{body}
@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= arrayLength(&inputs)) {{ return; }}
    let v = inputs[id.x];
    let r = f(v.x, u32(v.y));
    outputs[id.x] = vec4<f32>(f32(lucent_alu_ops), f32(lucent_fetches), r, 1.0);
}}"
    )
}

fn counts(ctx: &GpuContext, body: &str, inputs: &[[f32; 4]]) -> Vec<[f32; 4]> {
    let source = instrument_wgsl(&harness(body)).unwrap_or_else(|e| panic!("{e}"));
    let probe = WgslProbe::new(ctx, "cost test", &source, inputs, None).unwrap_or_else(|e| panic!("{e}"));
    probe.run(ctx, None).unwrap()
}

/// Straight-line code: `x * 2 + 1` is 2 operations, a `vec3` multiply 3,
/// `dot` of two `vec3`s 3, and the result is unchanged by counting.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_straight_line_code_counts_each_component() {
    let ctx = ctx();
    let out = counts(&ctx, "fn f(x: f32, n: u32) -> f32 { return x * 2.0 + 1.0; }", &[[3.0, 0.0, 0.0, 0.0]]);
    assert_eq!((out[0][0], out[0][1], out[0][2]), (2.0, 0.0, 7.0), "{out:?}");
    let out = counts(
        &ctx,
        "fn f(x: f32, n: u32) -> f32 { let v = vec3<f32>(x) * vec3<f32>(1.0, 2.0, 3.0); return dot(v, v); }",
        &[[1.0, 0.0, 0.0, 0.0]],
    );
    assert_eq!((out[0][0], out[0][2]), (6.0, 14.0), "{out:?}");
}

/// A loop counts its body once per iteration it runs, and a branch only
/// when it is taken: the count follows each input.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_loops_and_branches_count_what_runs() {
    let ctx = ctx();
    let body = "fn f(x: f32, n: u32) -> f32 {
        var s = x;
        for (var i = 0u; i < n; i++) { s = s * 1.5; }
        if (x > 10.0) { s = s + x * x; }
        return s;
    }";
    let inputs: Vec<[f32; 4]> =
        [(1.0, 0.0), (1.0, 1.0), (1.0, 5.0), (1.0, 10.0), (20.0, 5.0)].map(|(x, n)| [x, n, 0.0, 0.0]).to_vec();
    let out = counts(&ctx, body, &inputs);
    let alu: Vec<f32> = out.iter().map(|o| o[0]).collect();
    eprintln!("loop counts for n = 0, 1, 5, 10 and the branch: {alu:?}");
    // Each iteration costs the same; the step is what one iteration runs.
    let step = alu[1] - alu[0];
    assert!(step >= 2.0, "an iteration is at least a multiply and the counter's update: {alu:?}");
    assert_eq!(alu[2] - alu[0], 5.0 * step, "{alu:?}");
    assert_eq!(alu[3] - alu[0], 10.0 * step, "{alu:?}");
    // The taken branch adds its two operations.
    assert_eq!(alu[4] - alu[2], 2.0, "{alu:?}");
    // The results are those of the shader without counters.
    assert_eq!(out[2][2], 1.5f32.powi(5));
}

#[test]
fn a_shader_without_the_counters_is_refused_by_name() {
    let e = instrument_wgsl("@compute @workgroup_size(1) fn main() {}").unwrap_err().to_string();
    assert!(e.contains("lucent_alu_ops") && e.contains("add it"), "{e}");
    let e = instrument_wgsl("fn broken( {").unwrap_err().to_string();
    assert!(e.contains("the shader to instrument"), "{e}");
}

/// `samples` copies of one random input with `material`.
fn samples_with(material: lucent_light::Material, count: usize) -> Vec<ModelSample> {
    lucent_light::random_inputs(count, 7, (16.0, 16.0))
        .into_iter()
        .map(|mut i| {
            i.material = material;
            ModelSample::from(&i)
        })
        .collect()
}

fn mean_cost(ctx: &GpuContext, model: lucent_light::Model, samples: &[ModelSample]) -> OpCount {
    OpCount::mean(&model_cost(ctx, model, samples, &[]).unwrap_or_else(|e| panic!("{e}")))
}

/// The spectral thin film's loop runs N times: its count grows by the same
/// amount per wavelength, exactly; one wavelength per channel costs less
/// than four wavelengths, and the fringe texture is one fetch.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_thin_film_cost_follows_its_method_and_wavelengths() {
    use lucent_light::{FilmMethod, Material, Model, ThinFilmParams, glam::DVec3};
    let ctx = ctx();
    let film = |method| {
        let film = ThinFilmParams { thickness_nm: 500.0, film_index: 1.33, substrate_index: 1.0, method };
        Material::thin_film(DVec3::splat(0.1), DVec3::ONE, 32.0, film).unwrap()
    };
    let cost = |method| mean_cost(&ctx, Model::THIN_FILM, &samples_with(film(method), 64));
    let spectral = |wavelengths| cost(FilmMethod::Spectral { wavelengths });
    let [c8, c16, c32] = [8, 16, 32].map(spectral);
    let texture = cost(FilmMethod::Texture { max_view_depth_nm: 5000.0 });
    let (rgb, c4) = (cost(FilmMethod::Rgb), spectral(4));
    eprintln!(
        "thin film ALU per pixel: RGB {}, texture {}, N=4 {}, 8 {}, 16 {}, 32 {}",
        rgb.alu, texture.alu, c4.alu, c8.alu, c16.alu, c32.alu
    );
    assert_eq!(c32.alu - c16.alu, 2.0 * (c16.alu - c8.alu), "linear in N");
    assert!(rgb.alu < c4.alu && texture.alu < rgb.alu, "RGB {rgb:?}, texture {texture:?}, N=4 {c4:?}");
    assert_eq!((texture.fetches, rgb.fetches, c32.fetches), (1.0, 0.0, 0.0));
}

/// The Kajiya-Kay table replaces arithmetic by one fetch per light.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_kajiya_kay_table_trades_arithmetic_for_fetches() {
    use lucent_light::Model;
    let ctx = ctx();
    let inputs = lucent_light::random_inputs(64, 11, (48.0, 48.0));
    let samples: Vec<ModelSample> = inputs.iter().map(ModelSample::from).collect();
    let lights: f64 = inputs.iter().map(|i| i.lights.items().len() as f64).sum::<f64>() / inputs.len() as f64;
    let analytic = mean_cost(&ctx, Model::KAJIYA_KAY, &samples);
    let table = lucent_gpu::GpuTexture::from_lut(&ctx, "table", &lucent_light::aniso_lut_table(16, 48.0)).unwrap();
    let lut = OpCount::mean(&model_cost(&ctx, Model::ANISO_LUT, &samples, &[(TextureSlot::Albedo, &table)]).unwrap());
    eprintln!("Kajiya-Kay per pixel: analytic {analytic:?}, table {lut:?}, {lights} lights");
    assert_eq!(analytic.fetches, 0.0);
    assert!((lut.fetches - lights).abs() < 1e-9, "one fetch per light: {lut:?}, {lights}");
}
