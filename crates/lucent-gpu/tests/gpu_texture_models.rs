//! The texture models on the GPU against their f64 CPU references: `unlit`,
//! `textured` (with mip levels picked by gradients) and `normal_mapped`, on
//! random and degenerate inputs through real 8-bit textures; an sRGB texture
//! is decoded once; and the normal map's green convention lights a brick's
//! bevel on the side the light is on.

mod common;

use common::ctx;
use lucent_gpu::{ForwardRenderer, GpuTexture, ModelSample, RenderTarget, TextureSlot, evaluate_model};
use lucent_light::glam::{DVec2, DVec3, DVec4};
use lucent_light::{
    Light, Lights, Material, Model, ModelInput, ModelTextures, NormalMapGreen, NormalMapParams, SplitMix64,
    SurfacePoint, TextureSampler, WHITE_CUBE, random_inputs, shiny,
};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};
use lucent_texture::glam::{Mat4, Vec3, Vec4};
use lucent_texture::{
    Role, Sampled, SamplerPreset, TexelFormat, Texture2d, brick, checker, linear_to_srgb, srgb_to_linear,
};

/// A texture on both sides: the CPU copy and the GPU upload, read through
/// the same preset.
struct Pair {
    cpu: Texture2d,
    gpu: GpuTexture,
    preset: SamplerPreset,
}

impl Pair {
    fn new(cpu: Texture2d, preset: SamplerPreset) -> Self {
        let gpu = GpuTexture::from_texture2d(ctx(), &cpu, &preset).unwrap_or_else(|e| panic!("{e}"));
        Self { cpu, gpu, preset }
    }

    fn sampled(&self) -> Sampled<'_> {
        Sampled { texture: &self.cpu, preset: self.preset }
    }
}

/// A 64x64 sRGB checker of two colours with its full mip chain: the
/// sharpest albedo there is (every texel step is the full contrast).
fn albedo_texture() -> Texture2d {
    checker(64, 8, Vec4::new(0.9, 0.6, 0.1, 1.0), Vec4::new(0.05, 0.2, 0.7, 1.0), Role::Color).unwrap().with_mips()
}

/// lucent's brick normal map at 64x64, with its chain (renormalised).
fn brick_normals() -> Texture2d {
    brick(64).unwrap().1.with_mips()
}

/// A gently rolling 8-bit normal map (neighbouring texels differ by a few
/// degrees), with its chain.
fn rolling_normals() -> Texture2d {
    Texture2d::from_fn("rolling", 64, 64, TexelFormat::Rgba8, Role::Normal, |x, y| {
        let (u, v) = (x as f32 / 64.0 * std::f32::consts::TAU, y as f32 / 64.0 * std::f32::consts::TAU);
        let n = Vec3::new(0.5 * (2.0 * u).sin(), 0.5 * (3.0 * v).cos(), 1.0).normalize();
        (n * 0.5 + Vec3::splat(0.5)).extend(1.0)
    })
    .unwrap()
    .with_mips()
}

/// A 4x4 texture of one texel value everywhere.
fn constant(name: &str, texel: [u8; 4], role: Role) -> Texture2d {
    Texture2d::from_rgba8(name, 4, 4, texel.repeat(16), role).unwrap()
}

/// Gives every case random screen-space derivatives of uv: from an eighth
/// of a texel to 512 texels of a 64-texel texture per pixel (log-uniform,
/// so every level of the 7-level chain and beyond is read), along a random
/// direction, the y derivative perpendicular and up to 4 times shorter.
/// Every value is exactly representable in f32.
fn with_gradients(mut cases: Vec<ModelInput>, seed: u64) -> Vec<ModelInput> {
    let mut rng = SplitMix64(seed);
    for c in &mut cases {
        let length = 2f64.powf(rng.range(-3.0, 9.0)) / 64.0;
        let (s, co) = rng.range(0.0, std::f64::consts::TAU).sin_cos();
        let ratio = rng.range(0.25, 1.0);
        let (dx, dy) = (DVec2::new(co, s) * length, DVec2::new(-s, co) * length * ratio);
        let (dx, dy) = if rng.next_f64() < 0.5 { (dx, dy) } else { (dy, dx) };
        c.surface.uv_grad = DVec4::new(dx.x, dx.y, dy.x, dy.y).as_vec4().as_dvec4();
    }
    cases
}

/// How a GPU's read of a texture may differ from the exact one: the level
/// of detail moved by `lod`, the sample point by `texels` texels of the level
/// read, and the filtered value by `codes` 8-bit codes per channel (in the
/// sRGB encoding for an sRGB texture, linearly otherwise).
#[derive(Clone, Copy, Default)]
struct Nudge {
    lod: f64,
    texels: DVec2,
    codes: Vec3,
}

/// A texture read as [`Sampled`] reads it, nudged.
struct Nudged<'a> {
    inner: Sampled<'a>,
    nudge: Nudge,
}

impl TextureSampler for Nudged<'_> {
    fn sample(&self, uv: DVec2) -> DVec4 {
        self.sample_grad(uv, DVec2::ZERO, DVec2::ZERO)
    }

    fn dimensions(&self) -> (usize, usize) {
        self.inner.dimensions()
    }

    fn sample_grad(&self, uv: DVec2, dx: DVec2, dy: DVec2) -> DVec4 {
        let (t, nudge) = (self.inner.texture, self.nudge);
        let exact = self.inner.lod(dx, dy);
        let level = if self.inner.preset.mipmaps { exact.clamp(0.0, f64::from(t.level_count() - 1)) } else { 0.0 };
        let size = DVec2::new(f64::from(t.width()), f64::from(t.height()));
        let uv = uv + nudge.texels * level.exp2() / size;
        let v = t.sample(&self.inner.preset, uv.as_vec2(), (exact + nudge.lod) as f32);
        let shift = nudge.codes / 255.0;
        let rgb = if t.wgpu_format().is_srgb() {
            let s = Vec3::new(linear_to_srgb(v.x), linear_to_srgb(v.y), linear_to_srgb(v.z)) + shift;
            Vec3::new(srgb_to_linear(s.x), srgb_to_linear(s.y), srgb_to_linear(s.z))
        } else {
            v.truncate() + shift
        };
        rgb.extend(v.w).as_dvec4()
    }
}

/// How far a GPU's level of detail may be from the exact one, in levels.
/// Vulkan and WebGPU let the hardware approximate the derivatives' length
/// and the logarithm, and do not bound the result; lavapipe's fast `log2`
/// reads about 0.03 to 0.045 levels low. A sixteenth of a level is 4 bits,
/// the precision Vulkan requires of the level fraction (mipmapPrecisionBits).
const LOD_ERROR: f64 = 1.0 / 16.0;

/// How far a GPU's sample point may be from the exact one, in texels of the
/// level read: 8 bits of sub-texel precision put it within 1/512 (Vulkan
/// requires 4 bits; every desktop GPU and lavapipe have 8).
const SUBTEXEL_ERROR: f64 = 1.0 / 256.0;

/// How far a GPU's filtered value of an 8-bit texture may be from the exact
/// one, in 8-bit codes: half a code, which is what rounding to the texture's
/// own precision costs (lavapipe filters 8-bit textures in 8 bits), and
/// what an sRGB decoder that rounds to the nearest code is allowed
/// (lavapipe's polynomial is within a fifth of a code, 1.2e-3 at code 218).
const CODE_ERROR: f32 = 0.5;

/// The GPU's allowance at `case`: to first order, the sum over each way the
/// hardware may round of the most the CPU reference moves when the textures
/// are read rounded that way alone: the level of detail off by
/// [`LOD_ERROR`], the sample point by [`SUBTEXEL_ERROR`] along u and along
/// v, and each channel of each texture by [`CODE_ERROR`], either way. The
/// roundings combine a little beyond first order where a normal passes
/// through a tight highlight (lavapipe reaches 105% of the sum there), so
/// half as much again is allowed, plus 2e-4 for the f32 arithmetic.
///
/// A fixed tolerance would either be loose where the texture is smooth or
/// fail where a sharp checker's levels differ by its full contrast, and it
/// would not follow the lighting (a tight highlight magnifies a normal's
/// error a hundredfold); this one is tight everywhere and says what the GPU
/// is allowed to round.
fn allowance(model: Model, case: &ModelInput, albedo: &Sampled<'_>, normal: &Sampled<'_>, cpu: DVec3) -> f64 {
    let mut ways: Vec<(Nudge, Nudge)> = Vec::new();
    for sign in [-1.0, 1.0] {
        for n in [
            Nudge { lod: sign * LOD_ERROR, ..Nudge::default() },
            Nudge { texels: DVec2::new(sign * SUBTEXEL_ERROR, 0.0), ..Nudge::default() },
            Nudge { texels: DVec2::new(0.0, sign * SUBTEXEL_ERROR), ..Nudge::default() },
        ] {
            ways.push((n, n));
        }
        for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
            let codes = axis * sign as f32 * CODE_ERROR;
            ways.push((Nudge { codes, ..Nudge::default() }, Nudge::default()));
            ways.push((Nudge::default(), Nudge { codes, ..Nudge::default() }));
        }
    }
    // Each way, both signs: the larger move counts.
    let half = ways.len() / 2;
    let moved: Vec<f64> = ways
        .iter()
        .map(|&(na, nn)| {
            let a = Nudged { inner: *albedo, nudge: na };
            let n = Nudged { inner: *normal, nudge: nn };
            let textures =
                ModelTextures { albedo: &a, normal: &n, environment: &WHITE_CUBE, ..ModelTextures::default() };
            (case.shade(model, &textures) - cpu).abs().max_element()
        })
        .collect();
    1.5 * (0..half).map(|k| moved[k].max(moved[k + half])).sum::<f64>() + 2e-4
}

/// The worst error of `model` over `cases`, GPU against CPU, and the worst
/// error beyond what rounding the level and the sample point explains;
/// asserts each case within its [`allowance`] and finite.
fn compare(model: Model, cases: &[ModelInput], albedo: &Pair, normal: &Pair) -> (f64, f64) {
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let bound = [(TextureSlot::Albedo, &albedo.gpu), (TextureSlot::Normal, &normal.gpu)];
    let gpu = evaluate_model(ctx(), model, &samples, &bound).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(gpu.len(), cases.len());
    let (a, n) = (albedo.sampled(), normal.sampled());
    let textures = ModelTextures { albedo: &a, normal: &n, environment: &WHITE_CUBE, ..ModelTextures::default() };
    let (mut worst, mut used) = (0.0f64, 0.0f64);
    for (i, (case, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = case.shade(model, &textures);
        let g = DVec4::from(g.map(f64::from));
        assert!(g.is_finite() && cpu.is_finite(), "{model:?} case {i}: GPU gave {g}, CPU {cpu}");
        let err = (g.truncate() - cpu).abs().max_element();
        worst = worst.max(err);
        let tol = allowance(model, case, &a, &n, cpu);
        used = used.max(err / tol);
        assert!(
            err <= tol,
            "{model:?} case {i}: GPU {} vs CPU {cpu} (error {err:.2e} > allowance {tol:.2e}); {:?}, {:?}, {:?}",
            g.truncate(),
            case.surface,
            case.material,
            case.lights
        );
    }
    (worst, used)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_texture_models_agree_with_the_f64_references_on_random_inputs() {
    // 12,000 inputs, each with random derivatives (every mip level and past
    // the last), and the same inputs without (level 0, magnified).
    let level0 = random_inputs(12_000, 0x7E57_0001, (1.0, 200.0));
    let graded = with_gradients(level0.clone(), 0x6AD);
    let albedo = Pair::new(albedo_texture(), SamplerPreset::TRILINEAR_REPEAT);
    let rolling = Pair::new(rolling_normals(), SamplerPreset::TRILINEAR_REPEAT);
    let bricks = Pair::new(brick_normals(), SamplerPreset::TRILINEAR_REPEAT);
    let mut report = Vec::new();
    for model in [Model::UNLIT, Model::TEXTURED, Model::NORMAL_MAPPED] {
        for (name, map) in [("rolling", &rolling), ("brick", &bricks)] {
            if model != Model::NORMAL_MAPPED && name == "brick" {
                continue;
            }
            let (worst, used) = compare(model, &graded, &albedo, map);
            let (flat, _) = compare(model, &level0, &albedo, map);
            let map = if model == Model::NORMAL_MAPPED { format!(" ({name} map)") } else { String::new() };
            report.push(format!(
                "{model:?}{map}: worst absolute error {worst:.2e} with gradients (at most {:.0}% of its allowance), \
                 {flat:.2e} at level 0",
                used * 100.0
            ));
        }
    }
    eprintln!("{} inputs on {}:\n  {}", graded.len(), ctx().describe(), report.join("\n  "));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_every_sampler_preset_agrees_with_the_cpu_sampler() {
    // Nearest and linear, mipmaps on and off, repeat, clamp and mirror:
    // texture coordinates in [-0.5, 1.5) cross every edge.
    let cases = with_gradients(random_inputs(2_000, 0x9E5E7, (1.0, 64.0)), 0xF11);
    let mut report = Vec::new();
    for preset in SamplerPreset::all() {
        let albedo = Pair::new(albedo_texture(), preset);
        let normal = Pair::new(brick_normals(), preset);
        let mut worst = 0.0f64;
        for model in [Model::UNLIT, Model::TEXTURED, Model::NORMAL_MAPPED] {
            worst = worst.max(compare(model, &cases, &albedo, &normal).0);
        }
        report.push(format!("{} {worst:.1e}", preset.label()));
    }
    eprintln!("worst absolute error per preset: {}", report.join(", "));
}

/// A point of the degenerate set: `normal`, `tangent` (with w) and
/// derivatives, the lecture's plastic under one white point light.
fn degenerate(normal: DVec3, tangent: DVec4, uv: DVec2, uv_grad: DVec4) -> ModelInput {
    let material =
        Material::normal_mapped(DVec3::new(0.9, 0.6, 0.3), DVec3::splat(0.4), 64.0, NormalMapParams::default())
            .unwrap();
    let lights = Lights::new(DVec3::splat(0.2), vec![Light::point(DVec3::new(1.0, 3.0, 0.0), DVec3::ONE)]).unwrap();
    let surface = SurfacePoint { position: DVec3::new(0.3, -0.2, -2.0), normal, tangent, uv, uv_grad };
    ModelInput { surface, material, lights }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_texture_models_are_finite_and_match_at_degenerate_inputs() {
    let n = DVec3::new(0.0, 0.6, 0.8);
    let t = DVec4::new(1.0, 0.0, 0.0, 1.0);
    let mut cases = Vec::new();
    for uv_grad in [
        DVec4::ZERO,
        DVec4::new(0.02, 0.0, 0.0, 0.01),
        // Far past the last level (lod 16 and 26 of a 7-level chain).
        DVec4::new(1e3, 0.0, 0.0, 1e3),
        DVec4::splat(1e6),
        DVec4::new(1e-30, -1e-30, 0.0, 1e-30),
    ] {
        for uv in [DVec2::new(0.3, 0.7), DVec2::new(-3.25, 1e4), DVec2::new(0.0, 1.0)] {
            for (normal, tangent) in [
                // A zero normal, and one of denormal length.
                (DVec3::ZERO, t),
                (DVec3::splat(1e-20), t),
                // A zero tangent, one along the normal, one against it.
                (n, DVec4::ZERO),
                (n, (n * 3.0).extend(1.0)),
                (n, (-n).extend(-1.0)),
                // Handedness 0 and -1; a grazing normal.
                (n, DVec4::new(1.0, 0.0, 0.0, 0.0)),
                (n, DVec4::new(0.0, 0.8, -0.6, -1.0)),
                (DVec3::X, DVec4::new(0.0, 1.0, 0.0, 1.0)),
            ] {
                cases.push(degenerate(normal, tangent, uv, uv_grad));
            }
        }
    }
    // Strength 0 and beyond [0, 1], both conventions, exponent 0.
    for (strength, green, exponent) in [(0.0, NormalMapGreen::OpenGl, 64.0), (3.0, NormalMapGreen::DirectX, 0.0)] {
        let mut c = degenerate(n, t, DVec2::new(0.1, 0.2), DVec4::ZERO);
        let map = NormalMapParams { strength, green };
        c.material = Material::normal_mapped(c.material.color, c.material.specular, exponent, map).unwrap();
        cases.push(c);
    }
    let albedo = Pair::new(albedo_texture(), SamplerPreset::TRILINEAR_REPEAT);
    // Mid-grey decodes to about zero (1/255 per channel); black to (-1, -1, -1).
    let maps = [
        ("brick", brick_normals()),
        ("mid-grey", constant("mid-grey", [128, 128, 128, 255], Role::Normal)),
        ("black", constant("black", [0, 0, 0, 255], Role::Normal)),
        ("8-bit flat", constant("flat", [128, 128, 255, 255], Role::Normal)),
    ];
    for (name, map) in maps {
        let map = Pair::new(map, SamplerPreset::TRILINEAR_REPEAT);
        for model in [Model::UNLIT, Model::TEXTURED, Model::NORMAL_MAPPED] {
            let (worst, _) = compare(model, &cases, &albedo, &map);
            eprintln!("{model:?} with the {name} map: worst absolute error {worst:.2e} over {} cases", cases.len());
            // Derivatives whose square overflows f32 leave the hardware's
            // level of detail undefined (lavapipe reads level 0 at 1e30):
            // only finite output is required there.
            let huge: Vec<ModelSample> = cases
                .iter()
                .flat_map(|c| {
                    [1e30, f64::from(f32::MAX)].map(|g| ModelInput {
                        surface: SurfacePoint { uv_grad: DVec4::splat(g), ..c.surface },
                        ..c.clone()
                    })
                })
                .map(|c| ModelSample::from(&c))
                .collect();
            let bound = [(TextureSlot::Albedo, &albedo.gpu), (TextureSlot::Normal, &map.gpu)];
            for v in evaluate_model(ctx(), model, &huge, &bound).unwrap() {
                assert!(v.iter().all(|c| c.is_finite()), "{model:?}, {name} map, derivatives 1e30 or more: {v:?}");
            }
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_flat_normal_map_gives_the_geometric_shading() {
    // A half-float map holds (0.5, 0.5, 1) exactly, as does the map bound by
    // default; with a white albedo both give shiny's shading on the GPU.
    let cases = with_gradients(random_inputs(12_000, 0xF1A7, (1.0, 200.0)), 0x5EED);
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let flat =
        Texture2d::from_fn("flat", 4, 4, TexelFormat::Rgba16Float, Role::Normal, |_, _| Vec4::new(0.5, 0.5, 1.0, 1.0))
            .unwrap()
            .with_mips();
    let flat = GpuTexture::from_texture2d(ctx(), &flat, &SamplerPreset::TRILINEAR_REPEAT).unwrap();
    let geometric = evaluate_model(ctx(), Model::SHINY, &samples, &[]).unwrap();
    let by_default = evaluate_model(ctx(), Model::NORMAL_MAPPED, &samples, &[]).unwrap();
    let bound = evaluate_model(ctx(), Model::NORMAL_MAPPED, &samples, &[(TextureSlot::Normal, &flat)]).unwrap();
    let (mut worst_gpu, mut worst_cpu) = (0.0f64, 0.0f64);
    for (i, c) in cases.iter().enumerate() {
        let g = DVec3::from_array([0, 1, 2].map(|k| f64::from(geometric[i][k])));
        let cpu = shiny(c.surface.normal, c.surface.position, &c.material, &c.lights);
        for m in [by_default[i], bound[i]] {
            let m = DVec3::from_array([0, 1, 2].map(|k| f64::from(m[k])));
            let (e, ec) = ((m - g).abs().max_element(), (m - cpu).abs().max_element());
            assert!(e <= 1e-5, "case {i}: flat map {m} vs shiny {g} on the GPU ({e:.1e})");
            assert!(ec <= 1e-4, "case {i}: flat map {m} vs shiny {cpu} on the CPU ({ec:.1e})");
            (worst_gpu, worst_cpu) = (worst_gpu.max(e), worst_cpu.max(ec));
        }
    }
    eprintln!("flat normal map against shiny: {worst_gpu:.1e} on the GPU, {worst_cpu:.1e} against f64");
}

/// A 3x3 plane facing +y (u along +x, v along +z: lucent-scene's
/// `Mesh::plane`, whose bitangent is +v), seen from straight above with -z
/// up, so the texture reads un-mirrored with v growing down the image.
fn plane_scene(model: Model, material: Material, mikktspace: bool, to_light: Vec3) -> Scene {
    let frame = lucent_math::Frame::look_at(Vec3::new(0.0, 3.0, 0.0), Vec3::ZERO, Vec3::NEG_Z);
    let lens = lucent_math::Perspective { fov_y: 60f32.to_radians(), aspect: 1.0, near: 0.1, far: 10.0 };
    let mut scene = Scene::new(Camera { frame, lens, mirrored: false, shear: lucent_scene::glam::Vec2::ZERO });
    let mut plane = Mesh::plane(3.0, 3.0, 1);
    if mikktspace {
        plane.compute_tangents();
    }
    let mesh = scene.add_mesh(plane);
    scene.objects.push(Object { mesh, transform: Mat4::IDENTITY, model, material, surface: Surface::Lit });
    scene.lights.push(WorldLight::directional(to_light, Vec3::ONE));
    scene
}

/// The world point of the plane at `uv`.
fn on_plane(uv: DVec2) -> Vec3 {
    Vec3::new(3.0 * (uv.x as f32 - 0.5), 0.0, 3.0 * (uv.y as f32 - 0.5))
}

/// Points on both sides of each course of `brick(256)`: halfway up the
/// bevel next to the course's -v joint and next to its +v joint, in the
/// middle of a brick (courses are a quarter of the texture high, odd ones
/// offset by half a brick; the bevel runs from 4 to 9.3 texels from a joint).
fn bevel_points() -> Vec<(DVec2, DVec2)> {
    let inset = 6.7 / 256.0;
    (0..4)
        .map(|k| {
            let u = if k % 2 == 0 { 0.25 } else { 0.5 };
            let (v0, v1) = (k as f64 / 4.0, (k + 1) as f64 / 4.0);
            (DVec2::new(u, v0 + inset), DVec2::new(u, v1 - inset))
        })
        .collect()
}

/// A white, purely diffuse normal-mapped material at full strength.
fn bevel_material(green: NormalMapGreen) -> Material {
    Material::normal_mapped(DVec3::ONE, DVec3::ZERO, 1.0, NormalMapParams { strength: 1.0, green }).unwrap()
}

#[test]
fn a_brick_lit_from_plus_v_is_brighter_on_its_plus_v_side() {
    // The CPU model on lucent-scene's own tangent frames (the plane's
    // analytic one and MikkTSpace's), taken to eye space as the forward pass
    // does: the bevel on the side of each brick facing the light is lit, the
    // other is dark. Read as DirectX, the same map lights the wrong side.
    let normals = brick(256).unwrap().1;
    let map = Sampled { texture: &normals, preset: SamplerPreset::NEAREST_CLAMP };
    let textures = ModelTextures { normal: &map, ..ModelTextures::default() };
    for mikktspace in [false, true] {
        for (to_light, lit_side) in [(Vec3::new(0.0, 1.0, 2.0), 1), (Vec3::new(0.0, 1.0, -2.0), 0)] {
            for green in [NormalMapGreen::OpenGl, NormalMapGreen::DirectX] {
                let scene = plane_scene(Model::NORMAL_MAPPED, bevel_material(green), mikktspace, to_light);
                let view = scene.camera.view();
                let lights = scene.eye_lights().unwrap();
                let v = &scene.meshes[0].vertices[0];
                let (normal, t) = (Vec3::from(v.normal), Vec4::from(v.tangent));
                assert_eq!(t.w, -1.0, "lucent's plane: bitangent w * cross(n, t) = +v");
                let shade = |uv: DVec2| {
                    let s = SurfacePoint {
                        position: view.transform_point3(on_plane(uv)).as_dvec3(),
                        normal: view.transform_vector3(normal).as_dvec3(),
                        tangent: view.transform_vector3(t.truncate()).extend(t.w).as_dvec4(),
                        uv,
                        uv_grad: DVec4::ZERO,
                    };
                    Model::NORMAL_MAPPED.shade(&s, &scene.objects[0].material, &lights, &textures).x
                };
                let flat = shade(DVec2::new(0.25, 0.125)); // the middle of a brick's face
                for (minus_v, plus_v) in bevel_points() {
                    let (lit, dark) = if lit_side == 1 { (plus_v, minus_v) } else { (minus_v, plus_v) };
                    let (lit, dark) = if green == NormalMapGreen::OpenGl { (lit, dark) } else { (dark, lit) };
                    let (l, d) = (shade(lit), shade(dark));
                    assert!(
                        l > flat + 0.1 && d < flat - 0.1,
                        "mikktspace {mikktspace}, light {to_light}, green {green:?}: lit side {l}, dark side {d}, face {flat}"
                    );
                }
            }
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_brick_lit_from_plus_v_is_brighter_on_its_plus_v_side() {
    // The same through the forward pass: vertex tangents carried to eye
    // space by the model-view matrix, interpolated, and the WGSL model.
    let ctx = ctx();
    let size = 256;
    let target = RenderTarget::new(ctx, size, size).unwrap();
    let normals = brick(256).unwrap().1;
    let map = GpuTexture::from_texture2d(ctx, &normals, &SamplerPreset::LINEAR_CLAMP).unwrap();
    for (to_light, lit_side) in [(Vec3::new(0.0, 1.0, 2.0), 1), (Vec3::new(0.0, 1.0, -2.0), 0)] {
        let scene = plane_scene(Model::NORMAL_MAPPED, bevel_material(NormalMapGreen::OpenGl), true, to_light);
        let mut renderer = ForwardRenderer::new(ctx, target.format());
        renderer.prepare(ctx, &scene).unwrap();
        renderer.set_texture(ctx, 0, TextureSlot::Normal, &map).unwrap();
        let image = renderer.render_to_image(ctx, &scene, &target).unwrap();
        let clip = scene.camera.projection().unwrap() * scene.camera.view();
        let brightness = |uv: DVec2| {
            let p = clip.project_point3(on_plane(uv));
            let (x, y) = ((p.x * 0.5 + 0.5) * size as f32, (0.5 - p.y * 0.5) * size as f32);
            f64::from(image.get_pixel(x as u32, y as u32)[0])
        };
        let face = brightness(DVec2::new(0.25, 0.125));
        for (minus_v, plus_v) in bevel_points() {
            let (lit, dark) = if lit_side == 1 { (plus_v, minus_v) } else { (minus_v, plus_v) };
            let (l, d) = (brightness(lit), brightness(dark));
            assert!(l > face + 20.0 && d < face - 20.0, "light {to_light}: lit side {l}, dark side {d}, face {face}");
        }
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_an_srgb_texture_is_decoded_once() {
    // A 188 texel (sRGB for linear 0.5) drawn unlit into an sRGB target
    // reads back 188: decoded by the sampler, encoded by the target. Not
    // decoding would show 223 (0.737 encoded), decoding twice 128.
    let ctx = ctx();
    let target = RenderTarget::new(ctx, 16, 16).unwrap();
    let scene = plane_scene(Model::UNLIT, Material::matte(DVec3::ONE), false, Vec3::Y);
    let texture = constant("grey 188", [188, 188, 188, 255], Role::Color);
    assert!((texture.texel(0, 0, 0).x - 0.5).abs() < 3e-3, "188 is linear 0.5");
    let gpu = GpuTexture::from_texture2d(ctx, &texture, &SamplerPreset::LINEAR_CLAMP).unwrap();
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    renderer.prepare(ctx, &scene).unwrap();
    renderer.set_texture(ctx, 0, TextureSlot::Albedo, &gpu).unwrap();
    let image = renderer.render_to_image(ctx, &scene, &target).unwrap();
    // The middle of the image, which the plane covers.
    for (x, y) in (4..12).flat_map(|x| (4..12).map(move |y| (x, y))) {
        let p = image.get_pixel(x, y);
        assert!(p.0[..3].iter().all(|&c| c.abs_diff(188) <= 1), "a 188 texel was drawn as {p:?} at ({x}, {y})");
    }
    // And the probe sees the decoded, linear value.
    let mut c = degenerate(DVec3::Z, DVec4::X, DVec2::splat(0.5), DVec4::ZERO);
    c.material.color = DVec3::ONE;
    let v = evaluate_model(ctx, Model::UNLIT, &[ModelSample::from(&c)], &[(TextureSlot::Albedo, &gpu)]).unwrap();
    assert!((f64::from(v[0][0]) - f64::from(texture.texel(0, 0, 0).x)).abs() < 2e-3, "{:?}", v[0]);
}
