//! Levels of detail where geometry is drawn: a real model far denser than
//! its target (the shared bunny split three times, 235,136 triangles, 128
//! pixels tall) drawn by the forward pass and into a shadow map at the
//! detail the target shows, and its ambient occlusion made from that
//! level's disc elements, against the same at full detail.

mod common;

use common::ctx;
use lucent_gpu::{ForwardRenderer, GpuTexture, RenderTarget, read_depth, read_texture_rgba8};
use lucent_light::{Material, Model};
use lucent_multipass::ao::AoDetail;
use lucent_multipass::shadow::{DepthBias, ShadowMaps, ShadowPass};
use lucent_projector::Projector;
use lucent_scene::glam::{DVec3, Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};
use std::path::Path;
use std::sync::OnceLock;

const SIZE: u32 = 128;

/// The bunny split three times, as the scale charts make it.
fn dense_bunny() -> &'static Mesh {
    static MESH: OnceLock<Mesh> = OnceLock::new();
    MESH.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models/bunny/bunny.obj");
        assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
        let mut m =
            lucent_scene::load_obj(&path).unwrap().remove(0).split_triangles().split_triangles().split_triangles();
        m.compute_normals();
        m
    })
}

/// The bunny, moved and scaled into the unit sphere (its file is in
/// millimetres), seen from `distance` units.
fn scene(distance: f32) -> Scene {
    let mesh = dense_bunny().clone();
    let b = mesh.bounds().unwrap();
    let (center, radius) = ((b.min + b.max) * 0.5, (b.max - b.min).length() * 0.5);
    let eye = Vec3::new(0.3, 0.2, 1.0).normalize() * distance;
    let mut scene = Scene::new(Camera::looking_at(eye, Vec3::ZERO, 1.0));
    let id = scene.add_mesh(mesh);
    let mut bunny = Object::new(id);
    bunny.transform = Mat4::from_scale(Vec3::splat(1.0 / radius)) * Mat4::from_translation(-center);
    bunny.model = Model::SHINY;
    bunny.material = Material::lecture_plastic(DVec3::new(0.8, 0.6, 0.4));
    scene.objects.push(bunny);
    scene.lights.push(WorldLight::point(eye + Vec3::new(1.0, 2.0, 0.0), Vec3::ONE));
    scene
}

/// The forward pass's `SIZE`-pixel image, at full detail or at the detail
/// of a `detail`-pixel target, and the level drawn.
fn forward(scene: &Scene, detail: Option<u32>) -> (image::RgbaImage, usize) {
    let ctx = ctx();
    let target = RenderTarget::new(ctx, SIZE, SIZE).unwrap();
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    let height = detail;
    let view = renderer.prepare_view_at(ctx, scene, 0, target.format(), height).unwrap();
    let level = renderer.drawn_levels(&view).unwrap()[0];
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    renderer.encode(&view, &mut encoder, &target.color_view, &target.depth_view, None).unwrap();
    ctx.queue.submit([encoder.finish()]);
    (read_texture_rgba8(ctx, &target.color).unwrap(), level)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_dense_model_is_drawn_coarser_and_looks_the_same() {
    let near = scene(12.0);
    let (full, level) = forward(&near, None);
    assert_eq!(level, 0);
    let (lod, level) = forward(&near, Some(SIZE));
    let levels = lucent_scene::LevelsOfDetail::new(dense_bunny());
    eprintln!(
        "level {level} of {} drawn: {:?} triangles",
        levels.levels.len(),
        levels.levels.iter().map(|l| l.mesh.triangle_count()).collect::<Vec<_>>()
    );
    assert!(level >= 1, "235k triangles 128 pixels tall are drawn at full detail");
    // Measured: FLIP mean 0.0008, p99 0.026 on Vulkan; the limits are 1.5
    // times that. The level a 32-pixel target would take, drawn at 128
    // pixels (what a bound four times too loose would choose), is outside
    // them.
    let flip = lucent_eval::flip(&full, &lod).unwrap();
    eprintln!("FLIP full against level {level}: mean {:.4}, p99 {:.4}", flip.stats.mean, flip.stats.p99);
    assert!(flip.stats.mean <= 0.0012 && flip.stats.p99 <= 0.04, "level {level} looks unlike the full mesh");
    let (coarse, coarse_level) = forward(&near, Some(SIZE / 4));
    let flip = lucent_eval::flip(&full, &coarse).unwrap();
    eprintln!("FLIP full against level {coarse_level}: mean {:.4}, p99 {:.4}", flip.stats.mean, flip.stats.p99);
    assert!(
        coarse_level > level && (flip.stats.mean > 0.0012 || flip.stats.p99 > 0.04),
        "the limits catch a level too coarse"
    );
    // Farther away, coarser; at a target 16 times taller, finer.
    let (_, far_level) = forward(&scene(48.0), Some(SIZE));
    assert!(far_level > level, "level {far_level} from 4 times as far, {level} near");
    let tall = {
        let ctx = ctx();
        let mut renderer = ForwardRenderer::new(ctx, lucent_gpu::COLOR_FORMAT);
        let view = renderer.prepare_view_at(ctx, &near, 0, lucent_gpu::COLOR_FORMAT, Some(16 * SIZE)).unwrap();
        renderer.drawn_levels(&view).unwrap()[0]
    };
    assert!(tall < level, "level {tall} on a 2048-pixel target, {level} on {SIZE}");
    // The camera inside the bounds: full detail.
    let (_, inside) = forward(&scene(0.5), Some(SIZE));
    assert_eq!(inside, 0);
}

/// The light's `SIZE`-texel depth map of the bunny, from 13 units away (so
/// that it is about ten texels across and far denser than the map), at
/// full detail or at the detail of a `detail`-texel map.
fn shadow_depths(scene: &Scene, detail: Option<u32>) -> Vec<f32> {
    let ctx = ctx();
    let light =
        Projector::perspective(Vec3::new(1.0, 3.0, 1.0) * 4.0, Vec3::ZERO, Vec3::Y, 0.8, 1.0, 1.0, 40.0).unwrap();
    let mut renderer = ForwardRenderer::new(ctx, lucent_gpu::COLOR_FORMAT);
    renderer.prepare(ctx, scene).unwrap();
    let mut pass = ShadowPass::new(ctx);
    pass.prepare(ctx, scene, &light, DepthBias::POLYGON_OFFSET, false, detail).unwrap();
    let depth = GpuTexture::shadow_map(ctx, "lod shadow map", SIZE, &[]);
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    ShadowMaps::new(ctx)
        .unwrap()
        .encode(ctx, &mut encoder, &pass, scene, &renderer, &depth.view, None, 0, None)
        .unwrap();
    ctx.queue.submit([encoder.finish()]);
    read_depth(ctx, &depth.texture).unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_shadow_map_of_a_coarser_level_covers_the_same_texels() {
    let scene = scene(1.5);
    let full = shadow_depths(&scene, None);
    let compare = |detail: u32| {
        let lod = shadow_depths(&scene, Some(detail));
        let covered = |d: &f32| *d < 1.0;
        let differ = full.iter().zip(&lod).filter(|(a, b)| covered(a) != covered(b)).count();
        let both: Vec<f32> =
            full.iter().zip(&lod).filter(|(a, b)| covered(a) && covered(b)).map(|(a, b)| (a - b).abs()).collect();
        let mean = both.iter().sum::<f32>() / both.len() as f32;
        eprintln!(
            "detail of {detail}: coverage differs in {differ} of {} texels; mean depth difference {mean:e}",
            both.len()
        );
        (differ, mean)
    };
    // Measured on Vulkan: no texel changes coverage and the depths move by
    // 1.2e-4 on average at the map's own detail; the level a 16-texel map
    // would take changes 6 of 104 texels and moves them 3.8e-4. The limits
    // (2% of the texels, 2e-4) hold the first and catch the second.
    let within = |(differ, mean): (usize, f32), covered: usize| differ * 50 <= covered && mean <= 2e-4;
    let covered = full.iter().filter(|d| **d < 1.0).count();
    assert!(within(compare(SIZE), covered), "the map's own level of detail moved the shadow");
    assert!(!within(compare(SIZE / 8), covered), "the limits catch a level too coarse for the map");
}

/// dynamicao's frame of the bunny seen from `distance`, the AO alone, two
/// disc passes (the last per pixel or per vertex) at `detail`: each
/// pixel's AO (NaN where no surface is), the disc elements and the levels
/// drawn and made elements.
fn disc_ao(distance: f32, per_vertex: bool, detail: AoDetail) -> (Vec<f32>, usize, (usize, usize)) {
    use lucent_ao::DiscParams;
    use lucent_multipass::ao::{AoFrameRecorder, AoMethod, AoSettings};
    let c = ctx();
    let _turn = c.one_at_a_time();
    let target = RenderTarget::new(c, SIZE, SIZE).unwrap();
    let settings = AoSettings {
        method: AoMethod::Disc { passes: 2, per_vertex },
        params: DiscParams { opening: 2.0, max_distance: 0.5 },
        ao_only: true,
        background: [0.0; 3],
        detail,
    };
    let scene = scene(distance);
    let mut recorder = AoFrameRecorder::new(c, target.format()).unwrap();
    let mut timer = lucent_gpu::PassTimer::new(c, 16);
    let mut encoder = c.device.create_command_encoder(&Default::default());
    recorder.encode(c, &scene, &settings, &target.frame(1), &mut encoder, &mut timer).unwrap();
    c.queue.submit([encoder.finish()]);
    let (ao, depth) = (recorder.read_ao(c, &settings.method).unwrap(), recorder.read_depth(c).unwrap());
    let ao = ao.iter().zip(&depth).map(|(&a, &d)| if d < 1.0 { a } else { f32::NAN }).collect();
    (ao, recorder.elements, recorder.levels(0))
}

/// The mean absolute difference of two AO images over the pixels both
/// cover, and the share of pixels whose coverage differs.
fn ao_difference(a: &[f32], b: &[f32]) -> (f32, f32) {
    let both: Vec<f32> =
        a.iter().zip(b).filter(|(x, y)| !x.is_nan() && !y.is_nan()).map(|(x, y)| (x - y).abs()).collect();
    let differ = a.iter().zip(b).filter(|(x, y)| x.is_nan() != y.is_nan()).count();
    (both.iter().sum::<f32>() / both.len().max(1) as f32, differ as f32 / a.len() as f32)
}

/// The disc method models a dense mesh at the levels asked: from 8 units
/// (the bunny about 30 pixels across) the drawn level within half a pixel
/// a sixth of the elements, and the AO, gathered per pixel or interpolated
/// from the level's vertices, as at full detail within a limit that a
/// level four times too coarse exceeds. The gather per pixel takes its
/// elements from a level of their own, coarser than the one drawn; the
/// AO interpolated from vertices takes the drawn level's whatever asked.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_disc_elements_come_from_a_level_of_detail_and_their_ao_is_the_full_meshs() {
    let at = |drawn_px, elements_px| AoDetail { drawn_px, elements_px };
    for per_vertex in [false, true] {
        let (full, full_elements, levels) = disc_ao(8.0, per_vertex, AoDetail::FULL);
        assert_eq!((full_elements, levels), (dense_bunny().vertices.len(), (0, 0)));
        let (lod, elements, (level, element_level)) = disc_ao(8.0, per_vertex, at(0.5, 0.5));
        let (coarse, coarse_elements, (_, coarse_level)) = disc_ao(8.0, per_vertex, at(2.0, 2.0));
        let (d, differ) = ao_difference(&full, &lod);
        let (dc, differ_c) = ao_difference(&full, &coarse);
        eprintln!(
            "per vertex {per_vertex}: level {level}, {elements} of {full_elements} elements: AO differs by {d:.4} \
             (coverage {differ:.4}); level {coarse_level}, {coarse_elements} elements: {dc:.4} ({differ_c:.4})"
        );
        assert!(level >= 1 && element_level == level, "per vertex {per_vertex}: levels {level} and {element_level}");
        assert!(elements * 4 <= full_elements, "per vertex {per_vertex}: {elements} elements");
        // Measured on Vulkan and GL alike: 0.0031 per pixel and 0.0032 per
        // vertex at the level half a pixel allows (the method's own error
        // against the traced AO is about 0.05), 0.0095 and 0.0088 at the
        // level 2 pixels allow; no pixel changes coverage at the first,
        // 0.05% at the second. The limit is 1.4 times the first.
        let limit = 0.0045;
        assert!(d <= limit && differ <= 0.001, "per vertex {per_vertex}: level {level}'s AO differs by {d}");
        assert!(dc > limit, "per vertex {per_vertex}: the limit misses a level four times too coarse ({dc})");
        // Drawn within half a pixel, elements within 2 pixels.
        let (apart, apart_elements, levels) = disc_ao(8.0, per_vertex, at(0.5, 2.0));
        let (da, _) = ao_difference(&full, &apart);
        let (_, coverage) = ao_difference(&lod, &apart);
        eprintln!("per vertex {per_vertex}: levels {levels:?}, {apart_elements} elements: AO differs by {da:.4}");
        if per_vertex {
            assert_eq!((levels, apart_elements), ((level, level), elements), "the drawn level's elements");
            assert_eq!(ao_difference(&lod, &apart), (0.0, 0.0), "the same frame as at half a pixel");
        } else {
            assert_eq!(levels, (level, coarse_level), "elements from their own level");
            assert_eq!((apart_elements, coverage), (coarse_elements, 0.0), "drawn as at half a pixel");
        }
    }
}
