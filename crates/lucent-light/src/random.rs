//! Seeded random shading inputs for testing and sweeping the models (the
//! GPU twins are compared with the references on these). Scaffolding, not
//! API: behind the `test-util` feature.

use crate::{Light, Lights, MAX_LIGHTS, Material, ModelInput, Slots, SurfacePoint};
use glam::{DVec2, DVec3};

/// SplitMix64: tiny, seedable and good enough for test inputs, so that a
/// failing case reproduces from its seed on any machine.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Each component uniform in [-r, r).
    pub fn vec3(&mut self, r: f64) -> DVec3 {
        DVec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }

    /// Each component uniform in [0, 1).
    pub fn color(&mut self) -> DVec3 {
        DVec3::new(self.next_f64(), self.next_f64(), self.next_f64())
    }
}

/// Rounds to f32 and back, so the CPU sees exactly what the GPU is given.
fn f32ed(v: DVec3) -> DVec3 {
    v.as_vec3().as_dvec3()
}

/// `count` random inputs: 1 to 8 point or directional lights of random
/// colour, normals and tangents of random length (0.1 to 3) and direction
/// (the tangent not perpendicular to the normal), points in front of the
/// eye, texture coordinates in [-0.5, 1.5), exponents uniform in
/// `exponents`, model parameters in [0, 1) and `options[0]` 0 or 1. Every
/// value is exactly representable in f32. Behind the `test-util` feature.
pub fn random_inputs(count: usize, seed: u64, exponents: (f64, f64)) -> Vec<ModelInput> {
    let mut rng = SplitMix64(seed);
    (0..count)
        .map(|_| {
            let n_lights = 1 + (rng.next_f64() * MAX_LIGHTS as f64) as usize % MAX_LIGHTS;
            let lights = (0..n_lights)
                .map(|_| {
                    let (p, c) = (f32ed(rng.vec3(10.0)), f32ed(rng.color()));
                    if rng.next_f64() < 0.5 { Light::point(p, c) } else { Light::directional(p, c) }
                })
                .collect();
            let normal = f32ed(rng.vec3(1.0) * rng.range(0.1, 3.0));
            let tangent = f32ed(rng.vec3(1.0) * rng.range(0.1, 3.0));
            let uv = DVec2::new(rng.range(-0.5, 1.5), rng.range(-0.5, 1.5)).as_vec2().as_dvec2();
            let position = f32ed(rng.vec3(3.0) - DVec3::new(0.0, 0.0, 4.0));
            let exponent = f64::from(rng.range(exponents.0, exponents.1) as f32);
            let params = f32ed(rng.color()).extend(f64::from(rng.next_f64() as f32));
            let options = [u32::from(rng.next_f64() < 0.5), 0, 0, 0];
            let material = Material::new(f32ed(rng.color()), f32ed(rng.color()), exponent)
                .and_then(|m| m.with(Slots { reals: params, codes: options }))
                .expect("finite colours, exponent and params");
            let lights = Lights::new(f32ed(rng.color() * 0.3), lights).expect("at most MAX_LIGHTS finite lights");
            let surface =
                SurfacePoint { position, normal, tangent: tangent.extend(1.0), uv, uv_grad: glam::DVec4::ZERO };
            ModelInput { surface, material, lights }
        })
        .collect()
}
