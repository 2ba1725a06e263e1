//! The `hwshadowmap` demo's views as golden images, and its knobs refused
//! when out of range. Its accuracy against ray-traced visibility is tested
//! in lucent-charts (`charts/tests/shadow.rs`), beside the sweeps that
//! chart it.

mod common;

use common::golden;
use lucent_demos::{HwShadowMap, knobs_for};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn golden_hwshadowmap_views() {
    for (name, extra) in [
        ("hwshadowmap", &[][..]),
        ("hwshadowmap-camera", &["view=camera"]),
        ("hwshadowmap-light", &["view=light"]),
        ("hwshadowmap-depth", &["view=depth"]),
        ("hwshadowmap-visibility", &["view=visibility"]),
        ("hwshadowmap-pcss", &["filter=pcss", "bias=adaptive", "light_radius=0.3"]),
        ("hwshadowmap-slide", &["slide=checker", "filter=hardware"]),
        ("hwshadowmap-low-light-no-filter", &["elevation=15", "filter=none", "map_size=256"]),
        // VSM's light bleeding where the box's and the sphere's shadows overlap.
        ("hwshadowmap-vsm-bleeding", &["filter=vsm", "vsm_bleed=0", "elevation=35"]),
    ] {
        golden::<HwShadowMap>(name, extra);
    }
}

#[test]
fn bad_knobs_are_refused_with_the_knob_named() {
    for (set, expect) in [
        ("map_size=0", "map_size"),
        ("map_size=100000", "map_size"),
        ("filter=evsm", "filter"),
        ("bias=polygon", "bias"),
        ("elevation=-5", "elevation"),
        ("fov=180", "fov"),
    ] {
        let err = knobs_for::<HwShadowMap>(&[set.to_string()]).map(|_| ()).unwrap_err().to_string();
        assert!(err.contains(expect), "{set}: {err}");
    }
}

/// Two lights on `Shadowed` surfaces, drawn by lucent-multipass's shadow
/// frame: the spot through its map and a directional fill. Where the box
/// hides the spot (inside its cone, and facing it), the GPU keeps the fill
/// as the tracer does; lucent-reference's
/// `closed_forms::a_shadowed_spot_leaves_the_fill_light_whole` holds the
/// tracer to the closed form there. A shader whose shadow darkened every
/// light would draw those pixels with the ambient alone.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_shadowed_spot_leaves_the_fill_light_whole() {
    use lucent_gpu::{FrameTarget, PassTimer};
    use lucent_light::{Material, Model};
    use lucent_multipass::shadow::{ShadowFrame, ShadowView};
    use lucent_reference::{RenderSettings, Uniform, render};
    use lucent_scene::glam::{DVec3, Mat4, Vec3};
    use lucent_scene::{Camera, Mesh, Object, Scene, ShadowBias, ShadowFilter, ShadowLight, WorldLight};
    const W: u32 = 160;
    const H: u32 = 120;
    let scene = |fill: f32| {
        let mut scene =
            Scene::new(Camera::looking_at(Vec3::new(7.0, 5.0, 6.0), Vec3::new(2.0, 0.0, 0.0), W as f32 / H as f32));
        let floor = scene.add_mesh(Mesh::plane(30.0, 30.0, 1));
        let cube = scene.add_mesh(Mesh::cube(1.0));
        let material = Material::matte(DVec3::new(0.8, 0.7, 0.6));
        scene.objects.push(Object::lit(floor, Mat4::IDENTITY, Model::SHADOWED, material));
        let at = Mat4::from_translation(Vec3::new(1.2, 1.0, 0.0));
        scene.objects.push(Object::lit(cube, at, Model::SHADOWED, material));
        let spot = Vec3::new(0.0, 4.0, 0.0);
        scene.lights.push(WorldLight::point(spot, Vec3::new(1.0, 0.9, 0.8)));
        scene.lights.push(WorldLight::directional(Vec3::new(1.0, 2.0, 0.5), Vec3::new(0.2, 0.3, 0.4) * fill));
        scene.ambient = Vec3::splat(0.1);
        let projector =
            lucent_projector::Projector::perspective(spot, Vec3::ZERO, Vec3::Z, 100f32.to_radians(), 1.0, 0.5, 20.0)
                .unwrap();
        let bias = ShadowBias::Slope { units: 4, slope_scale: 2.0 };
        scene.shadow =
            Some(ShadowLight { projector, size: 1024, filter: ShadowFilter::Hardware, bias, depth_test: true });
        scene
    };
    let ctx = common::ctx();
    let gpu = |scene: &Scene| {
        let target = lucent_gpu::RenderTarget::new(ctx, W, H).unwrap();
        let mut renderer = lucent_gpu::ForwardRenderer::new(ctx, target.format());
        let mut frame = ShadowFrame::new(ctx, target.format()).unwrap();
        let eye = renderer.prepare_view(ctx, scene, 0, target.format()).unwrap();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        let into: FrameTarget<'_> = target.frame(1);
        let mut timer = PassTimer::new(ctx, 8);
        frame.encode(ctx, &mut renderer, scene, &eye, ShadowView::Shadowed, &into, &mut encoder, &mut timer).unwrap();
        ctx.queue.submit([encoder.finish()]);
        frame.submitted();
        lucent_gpu::read_texture_rgba8(ctx, &target.color).unwrap()
    };
    let traced = |scene: &Scene, shadows: bool| {
        let settings = RenderSettings { shadows, ..RenderSettings::new(W, H) };
        render(scene, &settings, &Uniform(DVec3::ZERO)).unwrap().to_srgb8()
    };
    let (lit, unlit) = (scene(1.0), scene(0.0));
    let (truth, spot_alone, spot_unshadowed) = (traced(&lit, true), traced(&unlit, true), traced(&unlit, false));
    let (on_gpu, on_gpu_without_fill) = (gpu(&lit), gpu(&unlit));
    let green = |img: &image::RgbaImage, x, y| f64::from(img.get_pixel(x, y)[1]);
    // The spot's shadow where the fill reaches: pixels the spot lights
    // without shadows and not with them, and the fill lights in the traced
    // image, all well inside (a shadow edge of the map's is a texel off the
    // tracer's). The tracer shadows the fill too; the shadow frame has one
    // map, the spot's, so where the box hides the fill the two differ by
    // design and those pixels are left out.
    let (mut n, mut off, mut without_fill) = (0, 0.0, 0.0);
    for y in 1..H - 1 {
        for x in 1..W - 1 {
            let inside = (0..9).all(|k| {
                let (u, v) = (x + k % 3 - 1, y + k / 3 - 1);
                let spot_hidden = green(&spot_unshadowed, u, v) > green(&spot_alone, u, v) + 40.0;
                spot_hidden && green(&truth, u, v) > green(&spot_alone, u, v) + 20.0
            });
            if inside {
                n += 1;
                off += (green(&on_gpu, x, y) - green(&truth, x, y)).abs();
                without_fill += (green(&on_gpu_without_fill, x, y) - green(&truth, x, y)).abs();
            }
        }
    }
    let (off, without_fill) = (off / f64::from(n), without_fill / f64::from(n));
    eprintln!(
        "{n} pixels in the spot's shadow: GPU off the tracer by {off:.2} of 255; without the fill {without_fill:.1}"
    );
    assert!(n >= 150, "the box's shadow covers {n} pixels");
    assert!(off < 1.0, "the GPU keeps the fill in the spot's shadow: {off:.2} of 255 off the tracer");
    assert!(without_fill > 20.0, "the fill is what lights those pixels: {without_fill:.1}");
}
