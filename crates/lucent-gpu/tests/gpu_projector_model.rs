//! The `projected` model and its projective lookup on the GPU against the
//! f64 references: random projectors, cameras and surfaces, both with points
//! behind the projector rejected (w <= 0 gets no slide) and with the
//! back-projection the lecture warns about.

mod common;

use common::ctx;
use lucent_gpu::{GpuTexture, ModelSample, TextureSlot, evaluate_model};
use lucent_light::glam::{DMat4, DVec3, DVec4};
use lucent_light::{
    Lut2d, Material, Model, ModelInput, ModelTextures, ProjectedParams, SlideProjector, SplitMix64, SurfacePoint,
    WHITE_CUBE, projective_lookup, random_inputs, slide_color,
};
use lucent_math::Frame;
use lucent_projector::Projector;
use lucent_projector::glam::Vec3;

/// A smooth slide whose texels are multiples of 1/256, so the GPU's
/// half-float copy holds them exactly.
fn slide() -> Lut2d {
    Lut2d::from_fn(32, 16, |u, v| {
        let q = |x: f64| ((x.clamp(0.0, 1.0) * 256.0).round() / 256.0) as f32;
        [q(0.2 + 0.7 * u), q(0.9 - 0.6 * v), q(0.5 + 0.4 * (6.0 * u * v).sin()), 1.0]
    })
}

fn random_projector(rng: &mut SplitMix64) -> (Projector, Frame) {
    let position = Vec3::new(rng.range(-3.0, 3.0) as f32, rng.range(0.5, 4.0) as f32, rng.range(-3.0, 3.0) as f32);
    let target = Vec3::new(rng.range(-1.0, 1.0) as f32, 0.0, rng.range(-1.0, 1.0) as f32);
    let fov = rng.range(0.3, 2.0) as f32;
    let aspect = rng.range(0.5, 2.0) as f32;
    let projector = Projector::perspective(position, target, Vec3::Y, fov, aspect, 0.1, 30.0).unwrap();
    let eye = Frame::look_at(
        Vec3::new(rng.range(-4.0, 4.0) as f32, rng.range(1.0, 5.0) as f32, rng.range(3.0, 8.0) as f32),
        Vec3::ZERO,
        Vec3::Y,
    );
    (projector, eye)
}

/// Random inputs lit as usual, each with a random projector and camera, a
/// random blend, and every other one keeping the back-projection. A third
/// of the points are put behind their projector.
fn cases(count: usize, seed: u64) -> Vec<ModelInput> {
    let mut rng = SplitMix64(seed);
    let mut cases = random_inputs(count, seed, (1.0, 64.0));
    for (i, c) in cases.iter_mut().enumerate() {
        let (projector, eye) = random_projector(&mut rng);
        let eye_to_texture = projector.eye_texture_matrix(&eye).as_dmat4();
        // A point on the slide's axis, in front of the projector or behind it.
        let local = DVec3::new(rng.range(-1.5, 1.5), rng.range(-1.5, 1.5), rng.range(-8.0, 8.0));
        let local =
            if i % 3 == 0 { local.with_z(local.z.abs().max(0.05)) } else { local.with_z(-local.z.abs().max(0.05)) };
        let world = (projector.frame().to_mat4().as_dmat4()).transform_point3(local);
        c.surface.position = eye.inverse().to_mat4().as_dmat4().transform_point3(world);
        c.lights.projector = Some(SlideProjector { eye_to_texture, reject_behind: i % 2 == 0 });
        c.material = c.material.with(ProjectedParams { blend: rng.range(0.0, 1.0) }).unwrap();
    }
    cases
}

/// Points within this of the slide's edge or of the projector's centre
/// plane may land on either side of it in f32: they are excused, counted.
fn near_an_edge(q: DVec4) -> bool {
    let hit = projective_lookup(q, false);
    let edge = [hit.x, 1.0 - hit.x, hit.y, 1.0 - hit.y].into_iter().any(|d| d.abs() < 1e-3);
    edge || q.w.abs() < 1e-3
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_projected_agrees_with_the_f64_reference_and_rejects_points_behind() {
    let lut = slide();
    let gpu_slide = GpuTexture::from_lut(ctx(), "slide", &lut).unwrap();
    let cases = cases(12_000, 0x5_11DE);
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), Model::PROJECTED, &samples, &[(TextureSlot::Albedo, &gpu_slide)]).unwrap();
    let textures = ModelTextures { albedo: &lut, normal: &lut, environment: &WHITE_CUBE, ..ModelTextures::default() };
    let (mut worst, mut excused, mut back_projected, mut rejected) = (0.0f64, 0, 0, 0);
    for (i, (c, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = c.shade(Model::PROJECTED, &textures);
        let g = DVec3::new(g[0].into(), g[1].into(), g[2].into());
        assert!(g.is_finite(), "case {i}: GPU gave {g}");
        let p = c.lights.projector.unwrap();
        let q = p.eye_to_texture * c.surface.position.extend(1.0);
        if near_an_edge(q) {
            excused += 1;
            continue;
        }
        let err = (g - cpu).abs().max_element();
        worst = worst.max(err);
        assert!(err < 2e-3, "case {i}: GPU {g} vs CPU {cpu}; w = {}, reject {}", q.w, p.reject_behind);
        let slide = slide_color(c.surface.position, &c.lights, &lut);
        if q.w < 0.0 && p.reject_behind {
            assert_eq!(slide, DVec3::ZERO, "case {i}: a point behind the projector got slide light");
            rejected += 1;
        }
        if q.w < 0.0 && !p.reject_behind && slide != DVec3::ZERO {
            back_projected += 1;
        }
    }
    eprintln!(
        "projected, {} inputs on {}: worst {worst:.2e}; {excused} excused at an edge; {rejected} behind and rejected, {back_projected} back-projected",
        cases.len(),
        ctx().describe()
    );
    assert!(excused < cases.len() / 50, "{excused} cases excused");
    // Both sides of the knob were exercised where they differ.
    assert!(rejected > 1000 && back_projected > 100, "{rejected} rejected, {back_projected} back-projected");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_projected_is_finite_at_degenerate_lookups() {
    let lut = slide();
    let gpu_slide = GpuTexture::from_lut(ctx(), "slide", &lut).unwrap();
    let base = random_inputs(1, 9, (1.0, 8.0)).remove(0);
    // Matrices whose w is 0, negative, tiny, or whose xy are huge.
    let rows = |w: DVec4, x: DVec4| DMat4::from_cols(x, x, DVec4::ZERO, w).transpose();
    let matrices = [
        rows(DVec4::ZERO, DVec4::new(1.0, 0.0, 0.0, 0.0)),
        rows(DVec4::new(0.0, 0.0, 0.0, -1.0), DVec4::new(0.0, 0.0, 0.0, 0.5)),
        rows(DVec4::new(0.0, 0.0, 0.0, 1e-30), DVec4::new(0.0, 0.0, 0.0, 1.0)),
        rows(DVec4::new(0.0, 0.0, 0.0, 1.0), DVec4::new(0.0, 0.0, 0.0, 1e30)),
    ];
    let mut cases = Vec::new();
    for m in matrices {
        for reject_behind in [true, false] {
            let mut c = base.clone();
            c.surface = SurfacePoint::new(DVec3::new(0.1, 0.2, -3.0), DVec3::Z);
            c.material = Material::matte(DVec3::splat(0.7)).with(ProjectedParams { blend: 1.0 }).unwrap();
            c.lights.projector = Some(SlideProjector { eye_to_texture: m, reject_behind });
            cases.push(c);
        }
    }
    let samples: Vec<ModelSample> = cases.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), Model::PROJECTED, &samples, &[(TextureSlot::Albedo, &gpu_slide)]).unwrap();
    let textures = ModelTextures { albedo: &lut, normal: &lut, environment: &WHITE_CUBE, ..ModelTextures::default() };
    for (i, (c, g)) in cases.iter().zip(&gpu).enumerate() {
        let cpu = c.shade(Model::PROJECTED, &textures);
        let g = DVec3::new(g[0].into(), g[1].into(), g[2].into());
        assert!(g.is_finite() && cpu.is_finite(), "case {i}: GPU {g}, CPU {cpu}");
        assert!((g - cpu).abs().max_element() < 2e-3, "case {i}: GPU {g} vs CPU {cpu}");
    }
    // w = 0 never divides; w < 0 is rejected, or back-projected onto the
    // slide's centre (0.5 / 1 after flipping the sign) when asked.
    assert_eq!(projective_lookup(DVec4::new(1.0, 1.0, 0.0, 0.0), false).w, 0.0);
    assert_eq!(projective_lookup(DVec4::new(-0.5, -0.5, 0.0, -1.0), true).w, 0.0);
    assert_eq!(projective_lookup(DVec4::new(-0.5, -0.5, 0.0, -1.0), false), DVec4::new(0.5, 0.5, 0.0, 2.0));
}
