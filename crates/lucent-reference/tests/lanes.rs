//! The walks' lane widths: four lanes everywhere, eight where the CPU has
//! AVX2, chosen at run time. Both must give today's images bit for bit: the
//! hashes snapshotted here were taken before the eight-lane walks existed.

use lucent_light::{Material, Model};
use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, Background, FaceColors, Image, Lens, Prepared, RenderSettings, benchmark};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Mesh, Object, Scene, Surface};

/// FNV-1a over every pixel's bits and the ray counts: one number that any
/// changed bit changes.
fn bits_hash(image: &Image) -> u64 {
    let s = image.stats;
    let words = image.linear.iter().flatten().map(|c| u64::from(c.to_bits()));
    words.chain([s.primary, s.shadow, s.secondary, s.ao]).fold(0xcbf2_9ce4_8422_2325, |h, w| {
        w.to_le_bytes().iter().fold(h, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
    })
}

/// The bench's scene with a mirror, a glass and a shiny ball beside the
/// sphere, so that secondary rays walk too and another model shades.
fn scene() -> Scene {
    let mut scene = benchmark::scene(10_000);
    let ball = scene.add_mesh(Mesh::sphere(0.5, 24, 12));
    let plastic = Material::lecture_plastic(DVec3::new(0.8, 0.3, 0.1));
    let balls = [
        (Vec3::new(-1.3, 0.5, 0.5), Surface::Mirror, Model::DIFFUSE),
        (Vec3::new(1.3, 0.5, 0.5), Surface::Dielectric { ior: 1.5 }, Model::DIFFUSE),
        (Vec3::new(0.0, 0.4, 1.6), Surface::Lit, Model::SHINY),
    ];
    scene.objects.extend(balls.map(|(at, surface, model)| Object {
        transform: Mat4::from_translation(at),
        surface,
        model,
        material: if model == Model::SHINY { plastic } else { Object::new(ball).material },
        ..Object::new(ball)
    }));
    scene
}

/// Every way the tracer walks coherent rays: a row's pixels at one sample,
/// a pixel's samples as beams, AO rays, a lens, and ambient occlusion alone.
fn renders(prepared: &Prepared) -> Vec<(&'static str, Image)> {
    let env = FaceColors::default();
    let base = RenderSettings { background: Background::Environment, ..RenderSettings::new(48, 40) };
    let cases = [
        ("one sample, rows", base),
        ("32 samples, beams", RenderSettings { samples_per_pixel: 32, ..RenderSettings::new(24, 20) }),
        ("ao", RenderSettings { ao: Some(AoSettings { samples: 8, max_distance: 1.0 }), ..base }),
        (
            "lens",
            RenderSettings {
                lens: Some(Lens { aperture_radius: 0.1, focus_distance: 4.0 }),
                samples_per_pixel: 9,
                seed: 3,
                ..RenderSettings::new(24, 20)
            },
        ),
    ];
    let mut images: Vec<_> = cases.iter().map(|(name, s)| (*name, prepared.render(s, &env).unwrap())).collect();
    let ao = RenderSettings { ao: Some(AoSettings { samples: 16, max_distance: 2.0 }), ..RenderSettings::new(32, 32) };
    images.push(("ambient occlusion", prepared.ambient_occlusion(&ao).unwrap()));
    images
}

/// The default width's images are today's (the hashes were taken before
/// the eight-lane walks and before the batch shading).
#[test]
fn the_images_are_todays() {
    let scene = scene();
    let prepared = Prepared::new(&scene).unwrap();
    let hashes: Vec<String> =
        renders(&prepared).iter().map(|(name, image)| format!("{name}: {:016x}", bits_hash(image))).collect();
    insta::assert_snapshot!(hashes.join("\n"));
}

/// The images of `variant` of the default tracer are the default's at
/// both widths, bit for bit.
fn same_images_at_both_widths(variant: impl Fn(Prepared) -> Prepared) {
    same_images_of_at_both_widths(&scene(), variant);
}

/// [`same_images_at_both_widths`] of `scene`.
fn same_images_of_at_both_widths(scene: &Scene, variant: impl Fn(Prepared) -> Prepared) {
    use lucent_reference::LaneWidth;
    let hashes = |prepared: Prepared| renders(&prepared).iter().map(|(n, i)| (*n, bits_hash(i))).collect::<Vec<_>>();
    let other = hashes(variant(Prepared::new(scene).unwrap()));
    for width in [LaneWidth::Four, LaneWidth::Eight] {
        let default = hashes(Prepared::new(scene).unwrap().with_lanes(width));
        assert_eq!(default, other, "{width:?} lanes");
    }
}

/// Lit points shaded one at a time give the images shaded four at a
/// time, bit for bit, at both widths (the four-lane walks shade with
/// lucent-light's arrays, the eight-lane ones in AVX registers).
#[test]
fn shading_one_point_at_a_time_gives_the_same_images() {
    same_images_at_both_widths(|p| p.with_batch_shading(false));
}

/// Camera and shadow rays made one at a time give the images made four
/// at a time in lanes, bit for bit, at both widths.
#[test]
fn making_rays_one_at_a_time_gives_the_same_images() {
    same_images_at_both_widths(|p| p.with_lane_setup(false));
}

/// Hits resolved whole (every hit's tangent and texture coordinates
/// interpolated) give the images resolved as each model reads them, bit
/// for bit, at both widths: on the scene with two more balls whose models
/// read them (Kajiya-Kay's tangent, the normal map's tangent and
/// coordinates), beside the ones that read neither.
#[test]
fn resolving_every_hit_whole_gives_the_same_images() {
    let mut scene = scene();
    let mut ball = Mesh::sphere(0.4, 24, 12);
    ball.compute_tangents();
    let ball = scene.add_mesh(ball);
    let hair = Material::lecture_plastic(DVec3::new(0.4, 0.3, 0.2));
    let mapped = Material::normal_mapped(DVec3::ONE, DVec3::splat(0.3), 16.0, Default::default()).unwrap();
    for (at, model, material) in
        [(Vec3::new(-0.8, 0.4, 1.4), Model::KAJIYA_KAY, hair), (Vec3::new(0.8, 0.4, 1.4), Model::NORMAL_MAPPED, mapped)]
    {
        scene.objects.push(Object { transform: Mat4::from_translation(at), model, material, ..Object::new(ball) });
    }
    same_images_of_at_both_widths(&scene, |p| p.with_lazy_hits(false));
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(f)
}

/// Four lanes and eight give the same images, bit for bit, on 1, 2 and 3
/// threads; and eight is what runs where the CPU has AVX2 and FMA (else
/// this would compare four lanes with themselves).
#[test]
fn four_and_eight_lanes_give_the_same_images_on_any_thread_count() {
    use lucent_reference::LaneWidth;
    let scene = scene();
    let hashes = |width: LaneWidth, threads: usize| {
        let prepared = Prepared::new(&scene).unwrap().with_lanes(width);
        let images = in_pool(threads, || renders(&prepared));
        (prepared.lanes(), images.iter().map(|(name, image)| (*name, bits_hash(image))).collect::<Vec<_>>())
    };
    let (four, reference) = hashes(LaneWidth::Four, 1);
    assert_eq!(four, LaneWidth::Four);
    #[cfg(target_arch = "x86_64")]
    let eight_here = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    let eight_here = false;
    for width in [LaneWidth::Four, LaneWidth::Eight] {
        for threads in [1, 2, 3] {
            let (ran, got) = hashes(width, threads);
            let expected = if width == LaneWidth::Eight && eight_here { LaneWidth::Eight } else { LaneWidth::Four };
            assert_eq!(ran, expected, "{width:?} asked for on {threads} threads");
            assert_eq!(got, reference, "{width:?} lanes on {threads} threads give other images than four on one");
        }
    }
    eprintln!("eight lanes on this CPU: {eight_here}");
}
