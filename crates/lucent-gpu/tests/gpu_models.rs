//! The WGSL twins agree with the f64 CPU references: on 12,000 random
//! inputs within 1e-4 (looser for the models that filter a texture), and
//! closely where the inputs are degenerate.

mod common;

use common::ctx;
use lucent_gpu::{GpuTexture, ModelSample, TextureSlot, evaluate_model};
use lucent_light::glam::{DVec3, DVec4};
use lucent_light::{
    Light, Lights, Lut2d, Material, Model, ModelInput, ModelTextures, Slots, SurfacePoint, aniso_lut_table,
    optics::fringe_texture, random_inputs,
};

/// A table rounded to half floats, as the GPU stores it, so that the CPU
/// samples exactly the texel values the GPU filters.
fn as_uploaded(lut: &Lut2d) -> Lut2d {
    lut.map(|t| t.map(|v| half::f16::from_f32(v).to_f32()))
}

/// A coloured test pattern for the textured model.
fn pattern() -> Lut2d {
    Lut2d::from_fn(16, 16, |u, v| [u as f32, v as f32, ((u * 7.0).sin() * 0.5 + 0.5) as f32, 1.0])
}

/// The texture each model reads in these tests (CPU side, GPU side).
fn texture_for(model: Model, exponent: f64) -> Option<(Lut2d, GpuTexture)> {
    let table = if model == Model::ANISO_LUT {
        aniso_lut_table(64, exponent)
    } else if model == Model::TEXTURED {
        pattern()
    } else if model == Model::THIN_FILM {
        Lut2d::row(fringe_texture(256, 4000.0, 1.33, 1.0, 32))
    } else {
        return None;
    };
    let cpu = as_uploaded(&table);
    let gpu = GpuTexture::from_lut(ctx(), "test table", &table).unwrap();
    Some((cpu, gpu))
}

fn compare(model: Model, cases: &[ModelInput], texture: Option<&(Lut2d, GpuTexture)>, tolerance: f64) -> f64 {
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let bound: Vec<(TextureSlot, &GpuTexture)> = texture.iter().map(|t| (TextureSlot::Albedo, &t.1)).collect();
    let gpu = evaluate_model(ctx(), model, &samples, &bound).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(gpu.len(), cases.len());
    let textures = match texture {
        Some((lut, _)) => ModelTextures::albedo(lut),
        None => ModelTextures::default(),
    };
    let mut worst = 0.0f64;
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = case.shade(model, &textures);
        let g = DVec4::from(g.map(f64::from));
        assert!(g.is_finite(), "{model:?} case {i}: GPU gave {g}");
        let err = (g.truncate() - cpu).abs().max_element();
        worst = worst.max(err);
        assert!(
            err <= tolerance,
            "{model:?} case {i}: GPU {} vs CPU {cpu} (error {err:.2e}); {:?}, {:?}, {:?}",
            g.truncate(),
            case.surface,
            case.material,
            case.lights
        );
    }
    worst
}

/// Hardware filters with fixed-point weights (8 fractional bits is
/// common), so a filtered texel may differ from exact bilinear by about
/// 1/512 of the step between neighbours; the sharpest step of these tables
/// is under 0.5. llvmpipe filters in f32 and stays near 1e-5.
fn tolerance(model: Model) -> f64 {
    if model.uses_texture() { 2e-3 } else { 1e-4 }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_models_agree_with_the_f64_references_on_random_inputs() {
    let cases = random_inputs(12_000, 0x00C0_FFEE, (1.0, 200.0));
    for model in Model::ALL {
        let cases: Vec<ModelInput> = if model == Model::ANISO_LUT {
            // The table bakes one exponent in, so its inputs share that exponent.
            cases.iter().cloned().map(|mut c| (c.material.exponent = 32.0, c).1).collect()
        } else if model == Model::THIN_FILM {
            // Films as the demo makes them: up to 2 micrometres thick, real
            // indices, every method, 1 to 128 wavelengths.
            cases.iter().cloned().enumerate().map(|(i, c)| film_case(i, c)).collect()
        } else {
            cases.clone()
        };
        let texture = texture_for(model, 32.0);
        let worst = compare(model, &cases, texture.as_ref(), tolerance(model));
        eprintln!("{model:?}: worst absolute error {worst:.2e} over {} inputs", cases.len());
    }
}

/// A random film for case `i` (thickness, indices, method and wavelength
/// count drawn from the case's own random parameters).
fn film_case(i: usize, mut c: ModelInput) -> ModelInput {
    let p = c.material.slots().reals;
    let f = |x: f64| f64::from(x as f32);
    // Raw slots, so that the method codes and counts are the random ones.
    let reals = DVec4::new(f(2000.0 * p.x), f(1.2 + 1.2 * p.y), f(1.0 + 0.8 * p.z), 4000.0);
    let codes = [(i % 3) as u32, 1 + (p.w * 127.0) as u32, 0, 0];
    c.material = c.material.with(Slots { reals, codes }).unwrap();
    c
}

fn at(normal: DVec3, tangent: DVec3, position: DVec3, material: Material, lights: Lights) -> ModelInput {
    let mut surface = SurfacePoint::new(position, normal);
    surface.tangent = tangent.extend(1.0);
    ModelInput { surface, material, lights }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_models_are_finite_and_match_at_degenerate_inputs() {
    let ambient = DVec3::splat(0.2);
    let plastic = Material::lecture_plastic(DVec3::new(0.9, 0.3, 0.1));
    let p = DVec3::new(0.0, 0.0, -2.0);
    let one = |l: Light| Lights::new(ambient, vec![l]).unwrap();
    let white = DVec3::ONE;
    let zero_exponent = Material::new(plastic.color, plastic.specular, 0.0).unwrap();
    let x = DVec3::X;
    let to_light = DVec3::new(0.0, 3.0, 0.0) - p;
    let cases = [
        // A zero-length interpolated normal.
        at(DVec3::ZERO, x, p, plastic, one(Light::point(DVec3::Y * 3.0, white))),
        // The light exactly at the surface point.
        at(DVec3::Z, x, p, plastic, one(Light::point(p, white))),
        // The eye exactly at the surface point.
        at(DVec3::Z, x, DVec3::ZERO, plastic, one(Light::point(DVec3::Z, white))),
        // Grazing view: v perpendicular to n.
        at(DVec3::Y, x, p, plastic, one(Light::point(DVec3::Y, white))),
        // Grazing light: l perpendicular to n.
        at(DVec3::Y, x, p, plastic, one(Light::directional(DVec3::X, white))),
        // pow(0, 0): exponent 0 where the bounce vector faces away (r.v <= 0).
        at(DVec3::Z, x, p, zero_exponent, one(Light::directional(-DVec3::Z, white))),
        // pow(0, 0) with r.v exactly 0.
        at(DVec3::Y, x, DVec3::new(0.0, 0.0, -1.0), zero_exponent, one(Light::directional(DVec3::Y, white))),
        // A denormal-length normal.
        at(DVec3::splat(1e-20), x, p, plastic, one(Light::point(DVec3::Y, white))),
        // No lights at all.
        at(DVec3::Z, x, p, plastic, Lights::new(ambient, vec![]).unwrap()),
        // A tangent parallel to the light, and one parallel to the view.
        at(DVec3::Z, to_light, p, plastic, one(Light::point(DVec3::new(0.0, 3.0, 0.0), white))),
        at(DVec3::Z, -p, p, plastic, one(Light::point(DVec3::new(0.0, 3.0, 0.0), white))),
        // A tangent along the normal (nothing left after orthogonalising),
        // one far from perpendicular, and a zero tangent.
        at(DVec3::Z, DVec3::Z * 2.0, p, plastic, one(Light::point(DVec3::Y * 3.0, white))),
        at(DVec3::Z, DVec3::new(0.2, 0.0, 1.0), p, plastic, one(Light::point(DVec3::Y * 3.0, white))),
        at(DVec3::Z, DVec3::ZERO, p, plastic, one(Light::point(DVec3::Y * 3.0, white))),
    ];
    // Thin films at their failure points: no film (the bare substrate's
    // Fresnel), the thickest film, grazing view, and every method, including
    // an unknown method number and zero wavelengths.
    let mut films = Vec::new();
    for (method, wavelengths) in [(0, 0), (1, 32), (1, 0), (2, 0), (7, 0)] {
        for thickness in [0.0, 2000.0] {
            let reals = DVec4::new(thickness, 1.33, 1.5, 4000.0);
            let slots = Slots { reals, codes: [method, wavelengths, 0, 0] };
            let m = Material::new(DVec3::ZERO, DVec3::splat(0.6), 64.0).and_then(|m| m.with(slots)).unwrap();
            films.push(at(DVec3::Z, x, p, m, one(Light::point(DVec3::Y * 3.0, white))));
            films.push(at(DVec3::Y, x, p, m, one(Light::point(DVec3::Y * 3.0, white))));
        }
    }
    compare(Model::THIN_FILM, &films, texture_for(Model::THIN_FILM, 64.0).as_ref(), 2e-3);
    for model in Model::ALL {
        let texture = texture_for(model, plastic.exponent);
        let tol = if model.uses_texture() { 2e-3 } else { 1e-5 };
        // The exponent-0 cases need a table made for exponent 0.
        let (zero, other): (Vec<ModelInput>, Vec<ModelInput>) =
            cases.iter().cloned().partition(|c| c.material.exponent == 0.0);
        compare(model, &other, texture.as_ref(), tol);
        compare(model, &zero, texture_for(model, 0.0).as_ref(), tol);
    }
}
