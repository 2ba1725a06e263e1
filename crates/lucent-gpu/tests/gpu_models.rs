//! The WGSL twins agree with the f64 CPU references: on 10,000+ random
//! inputs within 1e-4, and exactly where the inputs are degenerate.

mod common;

use common::ctx;
use lucent_gpu::{ModelSample, evaluate_model};
use lucent_light::glam::{DVec3, DVec4};
use lucent_light::{GpuLights, GpuMaterial, Light, Lights, MAX_LIGHTS, Material, Model};

/// A small deterministic generator (SplitMix64), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn vec(&mut self, r: f64) -> DVec3 {
        DVec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }
    fn color(&mut self) -> DVec3 {
        DVec3::new(self.next(), self.next(), self.next())
    }
}

/// Rounds to f32 and back, so the CPU sees exactly the GPU's inputs.
fn f32ed(v: DVec3) -> DVec3 {
    v.as_vec3().as_dvec3()
}

struct Case {
    normal: DVec3,
    position: DVec3,
    material: Material,
    lights: Lights,
}

impl Case {
    fn sample(&self) -> ModelSample {
        ModelSample {
            normal: self.normal.as_vec3().extend(0.0).to_array(),
            position: self.position.as_vec3().extend(1.0).to_array(),
            material: GpuMaterial::from(&self.material),
            lights: GpuLights::from(&self.lights),
        }
    }
}

fn random_case(rng: &mut Rng) -> Case {
    let count = 1 + (rng.next() * MAX_LIGHTS as f64) as usize % MAX_LIGHTS;
    let lights = (0..count)
        .map(|_| {
            let p = f32ed(rng.vec(10.0));
            let c = f32ed(rng.color());
            if rng.next() < 0.5 { Light::point(p, c) } else { Light::directional(p, c) }
        })
        .collect();
    // Normals of random length: the model must normalise them itself.
    let normal = f32ed(rng.vec(1.0) * rng.range(0.1, 3.0));
    let position = f32ed(rng.vec(3.0) - DVec3::new(0.0, 0.0, 4.0));
    let material =
        Material::new(f32ed(rng.color()), f32ed(rng.color()), f64::from(rng.range(1.0, 200.0) as f32)).unwrap();
    Case { normal, position, material, lights: Lights::new(f32ed(rng.color() * 0.3), lights).unwrap() }
}

fn compare(model: Model, cases: &[Case], tolerance: f64) -> f64 {
    let samples: Vec<ModelSample> = cases.iter().map(Case::sample).collect();
    let gpu = evaluate_model(ctx(), model, &samples).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(gpu.len(), cases.len());
    let mut worst = 0.0f64;
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = model.shade(case.normal, case.position, &case.material, &case.lights);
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
    let mut rng = Rng(0x00C0_FFEE);
    let cases: Vec<Case> = (0..12_000).map(|_| random_case(&mut rng)).collect();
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
        Case { normal: DVec3::ZERO, position: p, material: plastic, lights: one(Light::point(DVec3::Y * 3.0, white)) },
        // The light exactly at the surface point.
        Case { normal: DVec3::Z, position: p, material: plastic, lights: one(Light::point(p, white)) },
        // The eye exactly at the surface point.
        Case { normal: DVec3::Z, position: DVec3::ZERO, material: plastic, lights: one(Light::point(DVec3::Z, white)) },
        // Grazing view: v perpendicular to n.
        Case { normal: DVec3::Y, position: p, material: plastic, lights: one(Light::point(DVec3::Y, white)) },
        // Grazing light: l perpendicular to n.
        Case { normal: DVec3::Y, position: p, material: plastic, lights: one(Light::directional(DVec3::X, white)) },
        // pow(0, 0): exponent 0 where the bounce vector faces away (r.v <= 0).
        Case {
            normal: DVec3::Z,
            position: p,
            material: Material::new(plastic.color, plastic.specular, 0.0).unwrap(),
            lights: one(Light::directional(-DVec3::Z, white)),
        },
        // pow(0, 0) with r.v exactly 0.
        Case {
            normal: DVec3::Y,
            position: DVec3::new(0.0, 0.0, -1.0),
            material: Material::new(plastic.color, plastic.specular, 0.0).unwrap(),
            lights: one(Light::directional(DVec3::Y, white)),
        },
        // A denormal-length normal.
        Case {
            normal: DVec3::splat(1e-20),
            position: p,
            material: plastic,
            lights: one(Light::point(DVec3::Y, white)),
        },
        // No lights at all.
        Case { normal: DVec3::Z, position: p, material: plastic, lights: Lights::new(ambient, vec![]).unwrap() },
    ];
    for model in [Model::Diffuse, Model::Shiny] {
        compare(model, &cases, 1e-6);
    }
}
