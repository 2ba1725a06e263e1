//! The shadow-map lookup on the GPU against its f64 twin, reading the same
//! depth map: a real one, drawn by `ShadowPass` from a light over a floor,
//! a box and a sphere, and read back. Every filter with every bias scheme,
//! at points on every surface, plus points behind the light, at the light
//! and with zero normals (which must stay finite).

mod common;

use common::ctx;
use lucent_gpu::{ForwardRenderer, GpuTexture, ModelSample, TextureSlot, evaluate_model, read_depth, read_texture};
use lucent_light::glam::DVec3;
use lucent_light::{
    DepthMap, Light, Lights, Lut2d, Material, Model, ModelInput, ModelTextures, ShadowMaps, ShadowedOutput, SplitMix64,
    SurfacePoint, WHITE, shadow::DepthGrid, shadowed,
};
use lucent_multipass::shadow::{DepthBias, ShadowPass};
use lucent_projector::Projector;
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, ShadowBias, ShadowFilter, ShadowLight};

const SIZE: u32 = 96;

fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(5.0, 5.0, 6.0), Vec3::ZERO, 1.0));
    let floor = scene.add_mesh(Mesh::plane(6.0, 6.0, 1));
    let cube = scene.add_mesh(Mesh::cube(1.0));
    let sphere = scene.add_mesh(Mesh::sphere(0.6, 32, 16));
    for (mesh, at) in [(floor, Vec3::ZERO), (cube, Vec3::new(0.0, 0.5, 0.0)), (sphere, Vec3::new(1.2, 0.6, -0.5))] {
        scene.objects.push(Object { transform: Mat4::from_translation(at), ..Object::new(mesh) });
    }
    scene
}

fn light(scene: &Scene) -> Projector {
    let vertices: Vec<Vec3> = scene
        .objects
        .iter()
        .flat_map(|o| {
            scene.mesh(o.mesh).unwrap().vertices.iter().map(|v| o.transform.transform_point3(v.position.into()))
        })
        .collect();
    Projector::perspective(Vec3::new(2.0, 4.0, 3.0), Vec3::ZERO, Vec3::Y, 1.0, 1.0, 0.5, 20.0)
        .unwrap()
        .with_fitted_depth(&vertices)
        .unwrap()
}

/// A map drawn by the shadow pass, on the GPU and read back: depth, and
/// VSM's moments blurred by one texel.
struct Maps {
    depth: GpuTexture,
    moments: GpuTexture,
    depth_grid: DepthGrid,
    moments_grid: Lut2d,
}

/// Draws the map with `bias` and returns it on the GPU and read back.
fn draw_map(scene: &Scene, light: &Projector, bias: DepthBias) -> Maps {
    let ctx = ctx();
    let mut renderer = ForwardRenderer::new(ctx, lucent_gpu::COLOR_FORMAT);
    renderer.prepare(ctx, scene).unwrap();
    let mut pass = ShadowPass::new(ctx);
    pass.prepare(ctx, scene, light, bias, true, None).unwrap();
    let depth = GpuTexture::shadow_map(ctx, "test shadow map", SIZE, &[]);
    let moments = GpuTexture::shadow_moments(ctx, "test moments", SIZE);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let vsm = Some((moments.texture.clone(), moments.view.clone()));
    lucent_multipass::shadow::ShadowMaps::new(ctx)
        .unwrap()
        .encode(ctx, &mut encoder, &pass, scene, &renderer, &depth.view, vsm, 1, None)
        .unwrap();
    ctx.queue.submit([encoder.finish()]);
    let depths = read_depth(ctx, &depth.texture).unwrap();
    let halves = read_texture(ctx, &moments.texture).unwrap();
    let texels: Vec<[f32; 4]> = halves
        .chunks_exact(8)
        .map(|t| std::array::from_fn(|c| half::f16::from_le_bytes([t[2 * c], t[2 * c + 1]]).to_f32()))
        .collect();
    Maps {
        depth_grid: DepthGrid::new(SIZE as usize, SIZE as usize, depths).unwrap(),
        moments_grid: Lut2d::new(SIZE as usize, SIZE as usize, texels).unwrap(),
        depth,
        moments,
    }
}

/// Random points on the floor, the box and the sphere (eye space, with
/// their normals), and a few degenerate ones.
fn points(scene: &Scene, rng: &mut SplitMix64, count: usize) -> Vec<(DVec3, DVec3)> {
    let view = scene.camera.view().as_dmat4();
    let mut out = Vec::with_capacity(count);
    for i in 0..count {
        let (p, n) = match i % 4 {
            0 | 1 => (DVec3::new(rng.range(-3.0, 3.0), 0.0, rng.range(-3.0, 3.0)), DVec3::Y),
            2 => {
                let face = (rng.range(0.0, 5.0) as usize).min(4);
                let (a, b) = (rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
                let (p, n) = [
                    (DVec3::new(a, 1.0, b), DVec3::Y),
                    (DVec3::new(0.5, 0.5 + a, b), DVec3::X),
                    (DVec3::new(-0.5, 0.5 + a, b), DVec3::NEG_X),
                    (DVec3::new(a, 0.5 + b, 0.5), DVec3::Z),
                    (DVec3::new(a, 0.5 + b, -0.5), DVec3::NEG_Z),
                ][face];
                (p, n)
            }
            _ => {
                let d = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                (DVec3::new(1.2, 0.6, -0.5) + d * 0.6, d)
            }
        };
        out.push((view.transform_point3(p), view.transform_vector3(n)));
    }
    // Behind the light, at the light, and with no normal at all.
    let at_light = view.transform_point3(DVec3::new(2.0, 4.0, 3.0));
    out.push((view.transform_point3(DVec3::new(4.0, 8.0, 6.0)), DVec3::Y));
    out.push((at_light, DVec3::Y));
    out.push((view.transform_point3(DVec3::new(0.3, 0.0, 1.5)), DVec3::ZERO));
    out
}

/// A map whose every depth is moved by `shift`: the CPU twin run on it
/// brackets what f32 rounding can flip at a depth tie.
struct Shifted<'a>(&'a DepthGrid, f64);

impl DepthMap for Shifted<'_> {
    fn size(&self) -> (usize, usize) {
        self.0.size()
    }

    fn depth(&self, x: usize, y: usize) -> f64 {
        self.0.depth(x, y) + self.1
    }
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_shadow_lookup_agrees_with_the_f64_twin_for_every_filter_and_bias() {
    let scene = scene();
    let projector = light(&scene);
    let view = scene.camera.view().as_dmat4();
    let light_eye = Light::point(view.transform_point3(DVec3::new(2.0, 4.0, 3.0)), DVec3::ONE);
    let mut rng = SplitMix64(0x5AD0);
    let points = points(&scene, &mut rng, 1600);
    let filters = [
        ShadowFilter::Nearest,
        ShadowFilter::Hardware,
        ShadowFilter::Pcf { taps: 3 },
        ShadowFilter::Pcss { light_radius: 0.2 },
        ShadowFilter::Vsm { blur: 0, bleed_reduction: 0.2 },
    ];
    let (offset, slope_scale) = (DepthBias::POLYGON_OFFSET.constant, DepthBias::POLYGON_OFFSET.slope_scale);
    let schemes = [
        (ShadowBias::Constant(0.03), DepthBias::NONE),
        (ShadowBias::Slope { units: offset, slope_scale }, DepthBias::POLYGON_OFFSET),
        (ShadowBias::NormalOffset(1.0), DepthBias::NONE),
        (ShadowBias::Adaptive(0.005), DepthBias::NONE),
    ];
    let mut report = Vec::new();
    for (scheme, depth_bias) in schemes {
        let maps = draw_map(&scene, &projector, depth_bias);
        let bound = [(TextureSlot::ShadowMap, &maps.depth), (TextureSlot::ShadowMoments, &maps.moments)];
        for filter in filters {
            let shadow = ShadowLight { projector, size: SIZE, filter, bias: scheme, depth_test: true };
            let mut lights = Lights::new(DVec3::ZERO, vec![light_eye]).unwrap();
            lights.shadow = Some(shadow.lookup(&scene.camera.frame));
            let material = Material::matte(DVec3::ONE).with(ShadowedOutput::Visibility).unwrap();
            let inputs: Vec<ModelInput> = points
                .iter()
                .map(|&(p, n)| ModelInput { surface: SurfacePoint::new(p, n), material, lights: lights.clone() })
                .collect();
            let samples: Vec<ModelSample> = inputs.iter().map(ModelSample::from).collect();
            let gpu = evaluate_model(ctx(), Model::SHADOWED, &samples, &bound).unwrap();
            let (mut excused, mut partial, mut dark, mut worst) = (0, 0, 0, 0.0f64);
            for ((input, g), i) in inputs.iter().zip(&gpu).zip(0..) {
                let g = f64::from(g[0]);
                assert!(g.is_finite() && (0.0..=1.0).contains(&g), "visibility {g} at case {i}");
                let cpu = |shift: f64| {
                    let map = Shifted(&maps.depth_grid, shift);
                    let shadow_maps = ShadowMaps { depth: &map, moments: &maps.moments_grid };
                    let s = &input.surface;
                    shadowed(s.normal, s.position, &material, &input.lights, &WHITE, &shadow_maps).x
                };
                let (lo, mid, hi) = (cpu(-2e-5), cpu(0.0), cpu(2e-5));
                assert!(mid.is_finite());
                if mid > 0.0 && mid < 1.0 {
                    partial += 1;
                }
                if mid == 0.0 {
                    dark += 1;
                }
                let error = (g - mid).abs();
                if error > 0.02 {
                    excused += 1;
                    assert!(
                        g >= lo.min(hi) - 0.02 && g <= lo.max(hi) + 0.02,
                        "filter {filter:?} scheme {scheme:?} case {i}: GPU {g}, CPU {mid} (bracket {lo}..{hi})"
                    );
                } else {
                    worst = worst.max(error);
                }
            }
            let n = inputs.len();
            report.push(format!("filter {filter:?} scheme {scheme:?}: worst {worst:.4}, {excused}/{n} at ties"));
            // Not vacuous: shadows, penumbrae (for the filtered lookups) and few ties.
            assert!(dark > n / 20, "filter {filter:?} scheme {scheme:?}: only {dark} shadowed points");
            if filter != ShadowFilter::Nearest {
                assert!(partial > n / 100, "filter {filter:?} scheme {scheme:?}: only {partial} partly lit points");
            }
            assert!(
                excused * 50 < n,
                "filter {filter:?} scheme {scheme:?}: {excused} of {n} cases only agree at a tie"
            );
        }
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn points_behind_the_light_get_no_spot_light_and_stay_finite() {
    let scene = scene();
    let projector = light(&scene);
    let view = scene.camera.view().as_dmat4();
    let light_eye = Light::point(view.transform_point3(DVec3::new(2.0, 4.0, 3.0)), DVec3::ONE);
    let maps = draw_map(&scene, &projector, DepthBias::POLYGON_OFFSET);
    let bias = ShadowBias::Slope { units: 0, slope_scale: 0.0 };
    let shadow = ShadowLight { projector, size: SIZE, filter: ShadowFilter::Pcf { taps: 3 }, bias, depth_test: true };
    let mut lights = Lights::new(DVec3::ZERO, vec![light_eye]).unwrap();
    lights.shadow = Some(shadow.lookup(&scene.camera.frame));
    // Points behind the light, facing it: lit by a plain point light, but
    // outside the spot's cone (w <= 0), so they must be black.
    let behind: Vec<ModelInput> = (0..64)
        .map(|i| {
            let p = DVec3::new(2.0, 4.0, 3.0) + DVec3::new(2.0, 4.0, 3.0).normalize() * (0.5 + f64::from(i) * 0.1);
            let n = (DVec3::new(2.0, 4.0, 3.0) - p).normalize();
            ModelInput {
                surface: SurfacePoint::new(view.transform_point3(p), view.transform_vector3(n)),
                material: Material::matte(DVec3::ONE),
                lights: lights.clone(),
            }
        })
        .collect();
    let samples: Vec<ModelSample> = behind.iter().map(ModelSample::from).collect();
    let gpu = evaluate_model(ctx(), Model::SHADOWED, &samples, &[(TextureSlot::ShadowMap, &maps.depth)]).unwrap();
    for (g, input) in gpu.iter().zip(&behind) {
        assert_eq!(g[..3], [0.0; 3], "a point behind the spot light is lit");
        let cpu = Model::SHADOWED.shade(&input.surface, &input.material, &input.lights, &ModelTextures::default());
        assert_eq!(cpu, DVec3::ZERO);
    }
    // Without the shadow light the same points are lit: the test can fail.
    let mut unshadowed = behind[0].clone();
    unshadowed.lights.shadow = None;
    let lit =
        Model::SHADOWED.shade(&unshadowed.surface, &unshadowed.material, &unshadowed.lights, &ModelTextures::default());
    assert!(lit.x > 0.1, "{lit}");
}

/// `ShadowMaps::bind` gives the eye pass the map (shadows appear), and
/// `None` gives it the far-plane map again: the picture of a renderer that
/// never had a map, so a map of an earlier scene cannot linger.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_shadow_maps_bind_the_map_and_unbind_it_to_nothing() {
    let ctx = ctx();
    let mut scene = scene();
    let light = light(&scene);
    scene.lights.push(lucent_scene::WorldLight::point(light.frame().origin, Vec3::ONE));
    let bias = ShadowBias::Slope { units: 0, slope_scale: 0.0 };
    scene.shadow =
        Some(ShadowLight { projector: light, size: SIZE, filter: ShadowFilter::Hardware, bias, depth_test: true });
    for o in &mut scene.objects {
        o.model = Model::SHADOWED;
    }
    let target = lucent_gpu::RenderTarget::new(ctx, 64, 64).unwrap();
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    renderer.prepare(ctx, &scene).unwrap();
    let mut pass = ShadowPass::new(ctx);
    pass.prepare(ctx, &scene, &light, DepthBias::POLYGON_OFFSET, false, None).unwrap();
    let map = GpuTexture::shadow_map(ctx, "bound map", SIZE, &[]);
    let mut maps = lucent_multipass::shadow::ShadowMaps::new(ctx).unwrap();
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    maps.encode(ctx, &mut encoder, &pass, &scene, &renderer, &map.view, None, 0, None).unwrap();
    ctx.queue.submit([encoder.finish()]);
    let unshadowed = renderer.render_to_image(ctx, &scene, &target).unwrap();
    maps.bind(ctx, &mut renderer, Some((map.texture.clone(), map.view.clone())), None).unwrap();
    let shadowed = renderer.render_to_image(ctx, &scene, &target).unwrap();
    maps.bind(ctx, &mut renderer, None, None).unwrap();
    let unbound = renderer.render_to_image(ctx, &scene, &target).unwrap();
    let darker = unshadowed.pixels().zip(shadowed.pixels()).filter(|(a, b)| a[0] > b[0].saturating_add(20)).count();
    // 21 pixels of 4096 at this size (the sphere's and the box's shadows
    // on the floor); none without the map bound.
    assert!(darker >= 12, "the map casts shadows: {darker} pixels darker");
    assert_eq!(unbound, unshadowed, "unbinding leaves no shadow behind");
}
