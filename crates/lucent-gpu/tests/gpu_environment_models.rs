//! The environment-mapped models on the GPU against their f64 CPU twins:
//! mirror, skybox, glass (exact and Schlick) and dispersion (per channel and
//! N wavelengths) on 12,000 random inputs with a random eye -> world
//! rotation, reading a smooth procedural cube map; Fresnel and refraction
//! (lucent-light's WGSL and WGSL's builtin `refract`) against f64, total
//! internal reflection from inside glass included; the cube map's face and
//! texel on the GPU at the 26 axis, edge and corner directions; the
//! degenerate inputs; and bad cube maps as errors.
//!
//! # Tolerance
//!
//! The models agree with f64 within [`TOLERANCE`] = 1e-3. The cube map is
//! smooth on purpose (one slow oscillation over the sphere, 32 texels a
//! face), so neighbouring texels differ by at most about 0.03: a GPU that
//! filters with 8-bit fixed-point weights (1/512 of that step, 6e-5) and the
//! CPU's choice at the eight cube corners (where three faces meet, it takes
//! the missing fourth texel from one neighbour; a GPU averages the three,
//! a difference of a fraction of one step) both stay far below it, and so do
//! f32 directions (1e-7 rad, times the map's slope). What the margin is for:
//! near a critical angle the refracted direction goes as `sqrt(k)` with `k`
//! computed in f32, so it can move by `sqrt(1e-7) = 3e-4` rad there.

mod common;

use common::ctx;
use lucent_gpu::{GpuTexture, ModelSample, TextureSlot, WgslProbe, evaluate_model};
use lucent_light::glam::{DMat3, DQuat, DVec3, DVec4, Vec3};
use lucent_light::{
    CubeSampler, DispersionMethod, DispersionParams, EnvironmentFrame, GlassFresnel, GlassParams, Lights, Material,
    Model, ModelInput, ModelParams, ModelTextures, SplitMix64, SurfacePoint,
    optics::{fresnel_dielectric, fresnel_polarized, fresnel_schlick, refract_dir},
    random_inputs, wgsl,
};
use lucent_texture::{CubeFace, CubeMap, Role, SamplerPreset, TexelFormat, Texture2d};

/// See the module documentation.
const TOLERANCE: f64 = 1e-3;

/// The smooth cube map: each channel one slow oscillation over the sphere,
/// in [0.15, 0.85], stored as half floats (which the CPU decodes as well).
fn smooth_cube() -> CubeMap {
    CubeMap::from_direction_fn("smooth", 32, TexelFormat::Rgba16Float, Role::Data, |d| {
        Vec3::new(
            0.5 + 0.35 * (1.3 * d.x + 0.4 * d.y).sin(),
            0.5 + 0.35 * (1.1 * d.y - 0.7 * d.z).cos(),
            0.5 + 0.35 * (0.9 * d.z + 1.7 * d.x + 0.5).sin(),
        )
        .extend(1.0)
    })
    .unwrap()
}

fn f32ed(v: f64) -> f64 {
    f64::from(v as f32)
}

/// A random rotation, rounded to f32 as the GPU is given it.
fn random_rotation(rng: &mut SplitMix64) -> DMat3 {
    let axis = loop {
        let a = rng.vec3(1.0);
        if a.length() > 0.1 {
            break a.normalize();
        }
    };
    DMat3::from_quat(DQuat::from_axis_angle(axis, rng.range(-3.2, 3.2))).as_mat3().as_dmat3()
}

/// Runs `model` on the GPU reading `gpu_cube` and compares with the CPU
/// reading `cube` (seamless bilinear, on every backend); returns
/// the worst absolute error.
fn compare(model: Model, cases: &[ModelInput], cube: &CubeMap, gpu_cube: &GpuTexture, tolerance: f64) -> f64 {
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), model, &samples, &[(TextureSlot::Environment, gpu_cube)])
        .unwrap_or_else(|e| panic!("{e}"));
    let textures = ModelTextures { environment: cube, ..ModelTextures::default() };
    let mut worst = 0.0f64;
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = case.shade(model, &textures);
        let g = DVec4::from(g.map(f64::from)).truncate();
        assert!(g.is_finite(), "{model:?} case {i}: GPU gave {g}");
        let err = (g - cpu).abs().max_element();
        worst = worst.max(err);
        assert!(
            err <= tolerance,
            "{model:?} case {i}: GPU {g} vs CPU {cpu} (error {err:.2e}); {:?}, {:?}, {:?}",
            case.surface,
            case.material,
            case.lights.environment
        );
    }
    worst
}

/// The random inputs of `model`: random points, normals of any length,
/// tints and eye -> world rotations, and each model's parameters over their
/// whole range (indices below 1 for total internal reflection, ratios above
/// 1, every method and 1 to 64 wavelengths).
fn cases_for(model: Model, count: usize, seed: u64) -> Vec<ModelInput> {
    let mut rng = SplitMix64(seed ^ 0x5EED);
    random_inputs(count, seed, (1.0, 2.0))
        .into_iter()
        .enumerate()
        .map(|(i, mut c)| {
            c.lights.environment = random_rotation(&mut rng);
            let frame = if i % 2 == 0 { EnvironmentFrame::World } else { EnvironmentFrame::Eye };
            let slots = if model == Model::MIRROR || model == Model::SKYBOX {
                frame.to_slots()
            } else if model == Model::GLASS {
                let fresnel = if i % 2 == 0 { GlassFresnel::Exact } else { GlassFresnel::Schlick };
                GlassParams { ior: f32ed(rng.range(0.5, 2.5)), fresnel }.to_slots()
            } else {
                let eta = DVec3::new(rng.range(0.5, 1.2), rng.range(0.5, 1.2), rng.range(0.5, 1.2));
                let p = DVec4::new(f32ed(eta.x), f32ed(eta.y), f32ed(eta.z), f32ed(rng.range(0.0, 8.0)));
                let method =
                    if i % 2 == 0 { DispersionMethod::Rgb } else { DispersionMethod::Spectral { wavelengths: 0 } };
                let mut slots = DispersionParams { eta: p.truncate(), fresnel_power: p.w, method }.to_slots();
                // The count in every case, read by the spectral method only
                // (so that forcing the method below keeps it).
                slots.codes[1] = 1 + (i as u32 / 2) % 64;
                slots
            };
            c.material = c.material.with(slots).unwrap();
            c
        })
        .collect()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn environment_models_agree_with_the_f64_references_on_random_inputs() {
    let cube = smooth_cube();
    let gpu_cube = GpuTexture::from_cube(ctx(), &cube, &SamplerPreset::LINEAR_CLAMP).unwrap();
    for (model, seed) in [(Model::MIRROR, 1), (Model::SKYBOX, 2), (Model::GLASS, 3), (Model::DISPERSION, 4)] {
        let cases = cases_for(model, 12_000, seed);
        let worst = compare(model, &cases, &cube, &gpu_cube, TOLERANCE);
        eprintln!("{model:?}: worst absolute error {worst:.2e} over {} inputs on {}", cases.len(), ctx().describe());
    }
    // The two Fresnel terms and the two dispersion methods separately.
    for (model, option, name) in [
        (Model::GLASS, GlassFresnel::Exact as u32, "glass exact"),
        (Model::GLASS, GlassFresnel::Schlick as u32, "glass Schlick"),
        (Model::DISPERSION, dispersion_code(DispersionMethod::Rgb), "dispersion per channel"),
        (Model::DISPERSION, dispersion_code(DispersionMethod::Spectral { wavelengths: 1 }), "dispersion spectral"),
    ] {
        let cases: Vec<ModelInput> = cases_for(model, 12_000, 10 + u64::from(option))
            .into_iter()
            .map(|mut c| {
                c.material = with_code(c.material, option);
                c
            })
            .collect();
        let worst = compare(model, &cases, &cube, &gpu_cube, TOLERANCE);
        eprintln!("{name}: worst absolute error {worst:.2e} over {} inputs", cases.len());
    }
}

/// The code the dispersion's `method` puts in the first option slot.
fn dispersion_code(method: DispersionMethod) -> u32 {
    DispersionParams { eta: DVec3::ONE, fresnel_power: 0.0, method }.to_slots().codes[0]
}

/// `material` with its first option slot (a model's method or frame) set
/// to `code`, the other slots as they were.
fn with_code(material: Material, code: u32) -> Material {
    let mut slots = material.slots();
    slots.codes[0] = code;
    material.with(slots).unwrap()
}

fn at(normal: DVec3, position: DVec3, material: Material, environment: DMat3) -> ModelInput {
    let mut lights = Lights::new(DVec3::ZERO, vec![]).unwrap();
    lights.environment = environment;
    ModelInput { surface: SurfacePoint::new(position, normal), material, lights }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn environment_models_are_finite_and_match_at_degenerate_inputs() {
    let cube = smooth_cube();
    let gpu_cube = GpuTexture::from_cube(ctx(), &cube, &SamplerPreset::LINEAR_CLAMP).unwrap();
    let turn = DMat3::from_quat(DQuat::from_rotation_y(0.8) * DQuat::from_rotation_x(0.3)).as_mat3().as_dmat3();
    let p = DVec3::new(0.0, 0.0, -2.0);
    let white = DVec3::ONE;
    let mut materials = vec![
        Material::mirror(white, EnvironmentFrame::World).unwrap(),
        Material::mirror(white, EnvironmentFrame::Eye).unwrap(),
        // Indices: air, glass, below 1 (total internal reflection), zero
        // and negative (clamped), huge.
        Material::glass(white, 1.0, GlassFresnel::Exact).unwrap(),
        Material::glass(white, 1.5, GlassFresnel::Schlick).unwrap(),
        Material::glass(white, 0.6, GlassFresnel::Exact).unwrap(),
        Material::glass(white, 0.6, GlassFresnel::Schlick).unwrap(),
        Material::glass(white, 0.0, GlassFresnel::Exact).unwrap(),
        Material::glass(white, -2.0, GlassFresnel::Schlick).unwrap(),
        Material::glass(white, 1e6, GlassFresnel::Exact).unwrap(),
    ];
    // The original's ratios, ratios above 1 (total internal reflection),
    // zero ratios, Fresnel powers 0 and 1e4, and 0, 1 and 10^4 wavelengths.
    for eta in [DVec3::new(0.65, 0.67, 0.69), DVec3::new(1.2, 1.3, 1.4), DVec3::ZERO] {
        for power in [0.0, 5.0, 1e4] {
            let spectral = [0, 1, 10_000].map(|wavelengths| DispersionMethod::Spectral { wavelengths });
            for method in [DispersionMethod::Rgb].into_iter().chain(spectral) {
                let params = DispersionParams { eta, fresnel_power: power, method };
                materials.push(Material::dispersion(white, params).unwrap());
            }
        }
    }
    let geometry = [
        // Head on, grazing (v perpendicular to n), a zero normal, a
        // denormal-length normal, a normal facing away, the eye on the surface.
        (DVec3::Z, p),
        (DVec3::Y, p),
        (DVec3::ZERO, p),
        (DVec3::splat(1e-20), p),
        (DVec3::NEG_Z, p),
        (DVec3::Z, DVec3::ZERO),
        (DVec3::new(0.3, 0.2, 1.0), DVec3::new(0.5, 0.5, -3.0)),
    ];
    for model in [Model::MIRROR, Model::SKYBOX, Model::GLASS, Model::DISPERSION] {
        let mut cases = Vec::new();
        for m in &materials {
            for (n, pos) in geometry {
                for env in [DMat3::IDENTITY, turn] {
                    cases.push(at(n, pos, *m, env));
                }
            }
        }
        compare(model, &cases, &cube, &gpu_cube, TOLERANCE);
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn glass_of_index_one_is_the_environment_straight_through_on_the_gpu() {
    let cube = smooth_cube();
    let gpu_cube = GpuTexture::from_cube(ctx(), &cube, &SamplerPreset::LINEAR_CLAMP).unwrap();
    let mut rng = SplitMix64(31);
    let clear = Material::glass(DVec3::ONE, 1.0, GlassFresnel::Exact).unwrap();
    let sky = Material::mirror(DVec3::ONE, EnvironmentFrame::World).unwrap();
    let mut glass_cases = Vec::new();
    let mut sky_cases = Vec::new();
    while glass_cases.len() < 10_000 {
        let n = rng.vec3(1.0).as_vec3().as_dvec3();
        let pos = (rng.vec3(2.0) - DVec3::new(0.0, 0.0, 4.0)).as_vec3().as_dvec3();
        if n.normalize_or_zero().dot(-pos.normalize()) < 1e-3 {
            continue;
        }
        let env = random_rotation(&mut rng);
        glass_cases.push(at(n, pos, clear, env));
        sky_cases.push(at(n, pos, sky, env));
    }
    let run = |model, cases: &[ModelInput]| {
        let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
        evaluate_model(ctx(), model, &samples, &[(TextureSlot::Environment, &gpu_cube)]).unwrap()
    };
    let (glass, sky) = (run(Model::GLASS, &glass_cases), run(Model::SKYBOX, &sky_cases));
    let mut worst = 0.0f32;
    for (i, (g, s)) in glass.iter().zip(&sky).enumerate() {
        let e = (0..3).map(|c| (g[c] - s[c]).abs()).fold(0.0, f32::max);
        worst = worst.max(e);
        assert!(e < 1e-4, "case {i}: glass of index 1 {g:?} is not the sky straight through {s:?}");
    }
    eprintln!("index-1 glass against the skybox behind it: worst {worst:.2e}");
    // And the CPU says the same.
    let textures = ModelTextures { environment: &cube, ..ModelTextures::default() };
    for c in glass_cases.iter().take(500) {
        let straight = cube.sample_dir(c.lights.environment * c.surface.position.normalize()).truncate();
        let glass = c.shade(Model::GLASS, &textures);
        assert!((glass - straight).abs().max_element() < 1e-6, "{glass} vs {straight}: {c:?}");
    }
}

// ---------------------------------------------------------------------------
// Fresnel and refraction in WGSL against f64.

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct FresnelIn {
    cos_i: f32,
    eta_i: f32,
    eta_t: f32,
    _pad: f32,
}

const FRESNEL_ENTRY: &str = r#"
struct FresnelIn { cos_i: f32, eta_i: f32, eta_t: f32, pad: f32 }
@group(0) @binding(0) var<storage, read> inputs: array<FresnelIn>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&inputs)) { return; }
    let f = inputs[id.x];
    let p = fresnel_polarized(f.cos_i, f.eta_i, f.eta_t);
    outputs[id.x] = vec4<f32>(fresnel_dielectric(f.cos_i, f.eta_i, f.eta_t), fresnel_schlick(f.cos_i, f.eta_i, f.eta_t), p);
}
"#;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct RefractIn {
    /// xyz: towards the surface; w: eta.
    i: [f32; 4],
    /// xyz: the normal on the incident side.
    n: [f32; 4],
}

/// lucent-light's `refract_dir` (w = 0 under total internal reflection) or
/// WGSL's builtin `refract` (zero under total internal reflection).
fn refract_entry(builtin: bool) -> String {
    let call = if builtin {
        "vec4<f32>(refract(r.i.xyz, r.n.xyz, r.i.w), 0.0)"
    } else {
        "refract_dir(r.i.xyz, r.n.xyz, r.i.w)"
    };
    format!(
        "struct RefractIn {{ i: vec4<f32>, n: vec4<f32> }}
@group(0) @binding(0) var<storage, read> inputs: array<RefractIn>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= arrayLength(&inputs)) {{ return; }}
    let r = inputs[id.x];
    outputs[id.x] = {call};
}}"
    )
}

fn optics_source(entry: &str) -> String {
    [wgsl::COMMON, wgsl::FRESNEL, entry].join("\n")
}

/// The quantity under the square root of Snell's law, `1 - (eta_i/eta_t)^2 sin^2`:
/// where it is near 0 (the critical angle) f32 loses `sqrt` of its precision.
fn snell_k(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let r = eta_i / eta_t;
    1.0 - r * r * (1.0 - cos_i * cos_i)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn fresnel_in_wgsl_agrees_with_f64_and_reflects_totally_from_inside() {
    let mut rng = SplitMix64(2024);
    let critical_cos = (1.0 - 1.0 / (1.5f64 * 1.5)).sqrt(); // cos(asin(1 / 1.5)) = 0.745
    let inputs: Vec<FresnelIn> = (0..12_000)
        .map(|k| {
            let n = rng.range(1.0, 2.5);
            let (eta_i, eta_t) = match k % 4 {
                0 => (1.0, n),
                1 => (n, 1.0),
                2 => (1.5, 1.0),
                _ => (1.0, 1.5),
            };
            let cos_i = match k % 50 {
                0 => 0.0,
                1 => 1.0,
                2 => 1e-20,
                3 => critical_cos + rng.range(-1e-3, 1e-3),
                _ => rng.next_f64(),
            };
            FresnelIn { cos_i: cos_i as f32, eta_i: eta_i as f32, eta_t: eta_t as f32, _pad: 0.0 }
        })
        .collect();
    let probe = WgslProbe::new(ctx(), "fresnel probe", &optics_source(FRESNEL_ENTRY), &inputs, None).unwrap();
    let gpu = probe.run(ctx(), None).unwrap();
    let (mut worst, mut worst_near_critical, mut tir_checked) = ([0.0f64; 2], 0.0f64, 0);
    for (i, (f, g)) in inputs.iter().zip(&gpu).enumerate() {
        let (c, a, b) = (f64::from(f.cos_i), f64::from(f.eta_i), f64::from(f.eta_t));
        let p = fresnel_polarized(c, a, b);
        let cpu = [fresnel_dielectric(c, a, b), fresnel_schlick(c, a, b), p.x, p.y];
        assert!(g.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v)), "case {i}: {g:?}");
        let k = snell_k(c, a, b);
        for j in 0..4 {
            let e = (f64::from(g[j]) - cpu[j]).abs();
            if k.abs() < 1e-3 {
                worst_near_critical = worst_near_critical.max(e);
                assert!(e < 2e-2, "case {i} (near the critical angle, k = {k:.1e}): GPU {g:?} vs CPU {cpu:?}");
            } else {
                worst[j.min(1)] = worst[j.min(1)].max(e);
                assert!(e < 1e-5, "case {i} ({c}, {a}, {b}): GPU {g:?} vs CPU {cpu:?}");
            }
        }
        // Inside glass beyond asin(1 / 1.5): exactly 1, both ways.
        if (a, b) == (1.5, 1.0) && c < critical_cos - 1e-5 {
            assert_eq!((g[0], g[1], g[2], g[3]), (1.0, 1.0, 1.0, 1.0), "case {i}: cos {c} inside glass");
            tir_checked += 1;
        }
    }
    assert!(tir_checked > 1500, "only {tir_checked} total internal reflections checked");
    eprintln!(
        "fresnel on {}: exact and polarised {:.2e}, Schlick {:.2e} (|k| > 1e-3); {:.2e} within 1e-3 of the critical angle",
        ctx().describe(),
        worst[0],
        worst[1],
        worst_near_critical
    );
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn refraction_in_wgsl_agrees_with_f64_and_with_the_builtin() {
    let mut rng = SplitMix64(77);
    let unit = |rng: &mut SplitMix64| loop {
        let v = rng.vec3(1.0);
        if v.length() > 0.1 {
            break v.normalize().as_vec3().as_dvec3();
        }
    };
    let mut cases = Vec::new();
    for k in 0..12_000 {
        let n = unit(&mut rng);
        let mut i = unit(&mut rng);
        if i.dot(n) > 0.0 {
            i = -i;
        }
        let eta = match k % 3 {
            0 => 1.0 / 1.5, // into glass
            1 => 1.5,       // out of glass: total internal reflection beyond 41.8 degrees
            _ => rng.range(0.3, 2.5),
        };
        // refract_dir normalises; give it lengths other than 1 half the time.
        let (li, ln) = if k % 2 == 0 { (1.0, 1.0) } else { (rng.range(0.1, 3.0), rng.range(0.1, 3.0)) };
        cases.push(((i * li).as_vec3().as_dvec3(), (n * ln).as_vec3().as_dvec3(), f32ed(eta)));
    }
    let inputs: Vec<RefractIn> = cases
        .iter()
        .map(|(i, n, eta)| RefractIn {
            i: i.as_vec3().extend(*eta as f32).to_array(),
            n: n.as_vec3().extend(0.0).to_array(),
        })
        .collect();
    let ours = WgslProbe::new(ctx(), "refract_dir probe", &optics_source(&refract_entry(false)), &inputs, None)
        .unwrap()
        .run(ctx(), None)
        .unwrap();
    let builtin = WgslProbe::new(ctx(), "refract probe", &optics_source(&refract_entry(true)), &inputs, None)
        .unwrap()
        .run(ctx(), None)
        .unwrap();
    let (mut worst, mut worst_builtin, mut worst_near, mut tir) = (0.0f64, 0.0f64, 0.0f64, 0);
    for (k, ((i, n, eta), (g, b))) in cases.iter().zip(ours.iter().zip(&builtin)).enumerate() {
        let cos_i = -i.normalize().dot(n.normalize());
        let near = snell_k(cos_i, *eta, 1.0).abs() < 1e-4;
        let cpu = refract_dir(*i, *n, *eta);
        let g3 = DVec3::new(g[0].into(), g[1].into(), g[2].into());
        assert!(g.iter().chain(b).all(|v| v.is_finite()), "case {k}: {g:?} {b:?}");
        match cpu {
            None => {
                tir += 1;
                if !near {
                    assert_eq!(*g, [0.0; 4], "case {k}: TIR must give w = 0 and a zero direction");
                }
            }
            Some(t) => {
                if near {
                    worst_near = worst_near.max((g3 - t).abs().max_element());
                    continue;
                }
                assert_eq!(g[3], 1.0, "case {k}: refracted on the CPU, not on the GPU");
                let e = (g3 - t).abs().max_element();
                worst = worst.max(e);
                assert!(e < 1e-5, "case {k}: refract_dir GPU {g3} vs CPU {t} ({e:.1e})");
            }
        }
        // WGSL's builtin, for unit vectors (the even cases).
        if k % 2 == 0 && !near {
            let b3 = DVec3::new(b[0].into(), b[1].into(), b[2].into());
            let e = (b3 - cpu.unwrap_or(DVec3::ZERO)).abs().max_element();
            worst_builtin = worst_builtin.max(e);
            assert!(e < 1e-5, "case {k}: builtin refract {b3} vs CPU {cpu:?}");
        }
    }
    assert!(tir > 1000, "only {tir} cases of total internal reflection");
    eprintln!(
        "refraction on {}: refract_dir {worst:.2e}, builtin refract {worst_builtin:.2e}, {tir} TIR cases, {worst_near:.2e} within 1e-4 of the critical angle",
        ctx().describe()
    );
}

// ---------------------------------------------------------------------------
// The cube map's orientation on the GPU.

/// A cube whose every texel holds (face, x, y) exactly.
fn id_cube(n: u32) -> CubeMap {
    CubeMap::from_fn("ids", n, TexelFormat::Rgba16Float, Role::Data, |f, x, y| {
        lucent_light::glam::Vec4::new(f.index() as f32, x as f32, y as f32, 1.0)
    })
    .unwrap()
}

const LOOKUP_ENTRY: &str = r#"
@group(0) @binding(0) var<storage, read> inputs: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> outputs: array<vec4<f32>>;
@group(0) @binding(2) var environment_texture: texture_cube<f32>;
@group(0) @binding(3) var environment_sampler: sampler;
@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (id.x >= arrayLength(&inputs)) { return; }
    outputs[id.x] = textureSampleLevel(environment_texture, environment_sampler, inputs[id.x].xyz, 0.0);
}
"#;

/// What the GPU reads with nearest filtering along each direction.
fn gpu_texels(cube: &CubeMap, dirs: &[Vec3]) -> Vec<(u32, u32, u32)> {
    let gpu_cube = GpuTexture::from_cube(ctx(), cube, &SamplerPreset::NEAREST_CLAMP).unwrap();
    let inputs: Vec<[f32; 4]> = dirs.iter().map(|d| d.extend(0.0).to_array()).collect();
    WgslProbe::new(ctx(), "cube lookup", LOOKUP_ENTRY, &inputs, Some(&gpu_cube))
        .unwrap()
        .run(ctx(), None)
        .unwrap()
        .iter()
        .map(|t| (t[0] as u32, t[1] as u32, t[2] as u32))
        .collect()
}

/// The texel of `face` that `dir` reads when the GPU picks that face: the
/// face table of `CubeMap`, the index clamped to the face.
fn texel_on(face: CubeFace, dir: Vec3, n: u32) -> (u32, u32, u32) {
    let (axis, right, down) = face.basis();
    let ma = dir.dot(axis);
    let k = |c: f32| (((c / ma + 1.0) * 0.5 * n as f32).floor().max(0.0) as u32).min(n - 1);
    (face.index(), k(dir.dot(right)), k(dir.dot(down)))
}

/// The faces that meet at `dir`: those of its largest-magnitude components.
fn faces_at(dir: Vec3) -> Vec<CubeFace> {
    let a = dir.abs();
    let m = a.max_element();
    CubeFace::ALL.into_iter().filter(|f| f.basis().0.dot(dir) == m && m > 0.0).collect()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_gpu_reads_the_documented_face_and_texel_at_the_26_directions() {
    let n = 3;
    let cube = id_cube(n);
    let mut dirs = Vec::new();
    for x in -1..=1 {
        for y in -1..=1 {
            for z in -1..=1 {
                if (x, y, z) != (0, 0, 0) {
                    dirs.push(Vec3::new(x as f32, y as f32, z as f32));
                }
            }
        }
    }
    assert_eq!(dirs.len(), 26);
    let gpu = gpu_texels(&cube, &dirs);
    let (mut exact, mut other_face) = (0, Vec::new());
    for (d, g) in dirs.iter().zip(&gpu) {
        let (face, x, y) = cube.texel_at(*d);
        let documented = (face.index(), x, y);
        if *g == documented {
            exact += 1;
            continue;
        }
        // An exact edge or corner: any face that meets there, at its texel.
        let allowed: Vec<_> = faces_at(*d).into_iter().map(|f| texel_on(f, *d, n)).collect();
        assert!(
            allowed.len() > 1 && allowed.contains(g),
            "{d}: the GPU read {g:?}; documented {documented:?}, faces meeting there {allowed:?}"
        );
        other_face.push(format!("{d} -> face {}", CubeFace::from_index(g.0).unwrap().label()));
    }
    eprintln!("26 directions on {}: {exact} on the documented texel; ties elsewhere: {other_face:?}", ctx().describe());
    // Every axis direction is a face centre on every implementation.
    for (d, g) in dirs.iter().zip(&gpu) {
        if d.abs().element_sum() == 1.0 {
            assert_eq!(*g, (cube.texel_at(*d).0.index(), 1, 1), "{d}");
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_gpu_reads_the_documented_texel_in_generic_directions() {
    let n = 16;
    let cube = id_cube(n);
    let mut rng = SplitMix64(3);
    let mut dirs = Vec::new();
    while dirs.len() < 10_000 {
        let d = rng.vec3(1.0).as_vec3();
        let (face, uv) = CubeMap::direction_to_face_uv(d);
        let a = d.abs();
        let mut sorted = a.to_array();
        sorted.sort_by(f32::total_cmp);
        // Away from ties between faces and from texel boundaries, where f32
        // rounding may pick either side.
        let off_boundary = |c: f32| {
            let f = (c * n as f32).fract();
            f > 1e-3 && f < 1.0 - 1e-3
        };
        if d.length() < 0.1 || sorted[2] - sorted[1] < 1e-4 || !off_boundary(uv.x) || !off_boundary(uv.y) {
            continue;
        }
        let _ = face;
        dirs.push(d);
    }
    let gpu = gpu_texels(&cube, &dirs);
    for (d, g) in dirs.iter().zip(&gpu) {
        let (face, x, y) = cube.texel_at(*d);
        assert_eq!(*g, (face.index(), x, y), "{d}");
    }
}

/// The mirror model lands on the right face: each axis seen head on
/// reflects straight back, and a turned camera moves the lookup to the
/// world face the eye direction is turned to.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_mirror_model_reads_the_documented_face() {
    let cube = id_cube(3);
    let gpu_cube = GpuTexture::from_cube(ctx(), &cube, &SamplerPreset::NEAREST_CLAMP).unwrap();
    let turn = DMat3::from_quat(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2)); // eye +z -> world +x
    let mut cases = Vec::new();
    let mut expected = Vec::new();
    for axis in [DVec3::X, DVec3::NEG_X, DVec3::Y, DVec3::NEG_Y, DVec3::Z, DVec3::NEG_Z] {
        // The eye looks at a point 2 away along -axis whose normal faces it:
        // v = axis and B(v) = axis.
        for (env, frame) in
            [(DMat3::IDENTITY, EnvironmentFrame::World), (turn, EnvironmentFrame::World), (turn, EnvironmentFrame::Eye)]
        {
            cases.push(at(axis, -2.0 * axis, Material::mirror(DVec3::ONE, frame).unwrap(), env));
            let world = if frame == EnvironmentFrame::Eye { axis } else { env * axis };
            expected.push(cube.texel_at(world.as_vec3()));
        }
    }
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), Model::MIRROR, &samples, &[(TextureSlot::Environment, &gpu_cube)]).unwrap();
    for ((g, (face, x, y)), c) in gpu.iter().zip(&expected).zip(&cases) {
        assert_eq!((g[0] as u32, g[1] as u32, g[2] as u32), (face.index(), *x, *y), "{:?}", c.surface);
        assert_eq!((*x, *y), (1, 1));
    }
}

// ---------------------------------------------------------------------------
// Bad cube maps.

fn face(name: &str, w: u32, h: u32) -> Texture2d {
    Texture2d::from_fn(name, w, h, TexelFormat::Rgba8, Role::Color, |_, _| lucent_light::glam::Vec4::ONE).unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn bad_cube_maps_are_errors_naming_the_face_or_the_proportions() {
    let preset = SamplerPreset::LINEAR_CLAMP;
    let faces = |odd: usize, w: u32, h: u32| {
        std::array::from_fn(|i| if i == odd { face(&format!("face{i}.png"), w, h) } else { face("ok.png", 8, 8) })
    };
    // -Y (layer 3) of another size.
    let e = GpuTexture::cube_from_faces(ctx(), "sky", faces(3, 16, 16), &preset).unwrap_err().to_string();
    assert!(e.contains("-Y") && e.contains("face3.png"), "{e}");
    // +Z (layer 4) not square.
    let e = GpuTexture::cube_from_faces(ctx(), "sky", faces(4, 8, 6), &preset).unwrap_err().to_string();
    assert!(e.contains("+Z") && e.contains("face4.png"), "{e}");
    // A cross of the wrong proportions: 3:4 (vertical), and 2:1.
    for (w, h) in [(24, 32), (32, 16), (30, 20)] {
        let e = GpuTexture::cube_from_cross(ctx(), &face("cross.png", w, h), &preset).unwrap_err().to_string();
        assert!(e.contains("4:3") && e.contains("cross.png"), "{w}x{h}: {e}");
    }
    // A good cross uploads.
    assert!(GpuTexture::cube_from_cross(ctx(), &face("cross.png", 32, 24), &preset).is_ok());
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_parallax_corrected_mirror_agrees_with_the_f64_reference() {
    let cube = smooth_cube();
    let gpu_cube = GpuTexture::from_cube(ctx(), &cube, &SamplerPreset::LINEAR_CLAMP).unwrap();
    let mut rng = SplitMix64(0xB0C5);
    let v = |rng: &mut SplitMix64, r: f64| {
        DVec3::new(f32ed(rng.range(-r, r)), f32ed(rng.range(-r, r)), f32ed(rng.range(-r, r)))
    };
    let cases: Vec<ModelInput> = cases_for(Model::MIRROR, 12_000, 77)
        .into_iter()
        .enumerate()
        .map(|(i, mut c)| {
            c.material = c.material.with(EnvironmentFrame::World).unwrap();
            c.lights.eye_world = v(&mut rng, 5.0);
            let p = c.lights.environment * c.surface.position + c.lights.eye_world;
            // A box around the point for most cases; every tenth point lies
            // outside its box and must fall back to the plain lookup.
            let lo = DVec3::new(rng.range(0.2, 3.0), rng.range(0.2, 3.0), rng.range(0.2, 3.0));
            let hi = DVec3::new(rng.range(0.2, 3.0), rng.range(0.2, 3.0), rng.range(0.2, 3.0));
            let shift = if i % 10 == 0 { DVec3::splat(4.0) } else { DVec3::ZERO };
            let (min, max) = ((p - lo + shift).as_vec3().as_dvec3(), (p + hi + shift).as_vec3().as_dvec3());
            let probe = min.lerp(max, rng.range(0.1, 0.9)).as_vec3().as_dvec3();
            c.lights.proxy = Some(lucent_light::EnvironmentProxy { min, max, probe });
            c
        })
        .collect();
    let worst = compare(Model::MIRROR, &cases, &cube, &gpu_cube, TOLERANCE);
    eprintln!("parallax mirror: worst absolute error {worst:.2e} over {} inputs", cases.len());
}
