//! The `hwshadowmap` demo against ray-traced visibility from the same light,
//! pixel for pixel: acne under the default bias over the light's elevations,
//! contact between a box and its shadow, and PCSS against an area light.

use lucent_charts::sweeps::shadow::{errors, gpu_visibility, knobs, reference_visibility};
use lucent_eval::shadow_errors;
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_lecture::{Demo, HwShadowMap, HwShadowMapKnobs};
use lucent_scene::glam;
use std::sync::OnceLock;

fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        GpuContext::headless(&AdapterRequest::from_env().unwrap())
            .unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
    })
}

fn sets(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// The floor is object 0.
const FLOOR: Option<usize> = Some(0);

/// Errors of the shadow map for `sets` against the point light, at `size`.
fn hard(sets: &[String], size: u32, object: Option<usize>) -> lucent_eval::ShadowErrors {
    let reference = reference_visibility(sets, size, 0.0, 1).unwrap();
    errors(ctx(), sets, &reference, object).unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn default_bias_keeps_acne_under_a_tenth_of_a_percent_from_10_to_90_degrees() {
    for elevation in [10, 30, 50, 70, 90] {
        let s = sets(&[&format!("elevation={elevation}"), "map_size=1024"]);
        let e = hard(&s, 1024, FLOOR);
        eprintln!(
            "elevation {elevation}: acne {:.5}, leaks {:.5} of {}",
            e.acne_fraction(),
            e.leak_fraction(),
            e.receivers
        );
        assert!(e.receivers > 100_000, "elevation {elevation}: only {} floor pixels lit by the spot", e.receivers);
        assert!(
            e.acne_fraction() < 0.001,
            "elevation {elevation}: acne on {:.4}% of the floor",
            100.0 * e.acne_fraction()
        );
    }
    // The measure sees acne: without a bias, the floor shadows itself.
    let e = hard(&sets(&["elevation=30", "slope_scale=0", "slope_units=0", "filter=none"]), 512, FLOOR);
    assert!(e.acne_fraction() > 0.05, "no bias, yet acne on only {:.4}%", 100.0 * e.acne_fraction());
}

/// The world point on the floor (y = 0) that pixel `(x, y)` of a `size`
/// square image from `camera` sees, if it looks down at it.
fn floor_point(camera: &lucent_scene::Camera, size: u32, x: u32, y: u32) -> Option<glam::Vec3> {
    let t = (camera.lens.fov_y * 0.5).tan();
    let ndc = glam::Vec2::new(2.0 * (x as f32 + 0.5) / size as f32 - 1.0, 1.0 - 2.0 * (y as f32 + 0.5) / size as f32);
    let dir = camera.frame.rotation * glam::Vec3::new(ndc.x * t * camera.lens.aspect, ndc.y * t, -1.0);
    let origin = camera.frame.origin;
    (dir.y < 0.0).then(|| origin + dir * (-origin.y / dir.y))
}

/// The widest lit gap between the box's base and its shadow: the largest
/// distance from the box's footprint of a floor pixel drawn lit though the
/// reference shadows it and every pixel within 3 of it (so that aliasing
/// along the shadow's outline does not count), within 0.25 of the box;
/// and how many such shadowed pixels there are.
fn contact_gap(extra: &[&str], size: u32) -> (f32, usize) {
    let s = sets(extra);
    let gpu = gpu_visibility(ctx(), &s, size).unwrap();
    let traced = reference_visibility(&s, size, 0.0, 1).unwrap();
    let camera = HwShadowMap::initial_view().camera(1.0);
    let (centre, half) = (glam::Vec2::new(-0.3, 0.4), glam::Vec2::splat(0.5));
    let shadowed = |x: i64, y: i64| {
        let (x, y) = (x.clamp(0, size as i64 - 1) as usize, y.clamp(0, size as i64 - 1) as usize);
        let r = traced.linear[y * size as usize + x];
        r[1] == 1.0 && r[0] < 0.5
    };
    let (mut gap, mut band) = (0.0f32, 0);
    for y in 0..size {
        for x in 0..size {
            let interior = (-3..=3).all(|dy| (-3..=3).all(|dx| shadowed(i64::from(x) + dx, i64::from(y) + dy)));
            let Some(p) = floor_point(&camera, size, x, y).filter(|_| interior) else { continue };
            let d = ((glam::Vec2::new(p.x, p.z) - centre).abs() - half).max(glam::Vec2::ZERO).length();
            if d < 0.25 {
                band += 1;
                if gpu[(y * size + x) as usize] >= 0.5 {
                    gap = gap.max(d);
                }
            }
        }
    }
    (gap, band)
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_box_keeps_contact_with_its_shadow() {
    let knobs: HwShadowMapKnobs = knobs(&sets(&["map_size=1024"])).unwrap().typed();
    let scene = HwShadowMap::scene(&knobs).unwrap();
    let lookup = scene.shadow.unwrap().lookup(&scene.camera.frame);
    // A texel's width about `distance` from the light, where the box stands.
    let texel = (lookup.lens.texel * knobs.distance) as f32;
    for extra in [&["map_size=1024"][..], &["map_size=1024", "bias=adaptive"], &["map_size=1024", "bias=normal_offset"]]
    {
        let (gap, band) = contact_gap(extra, 768);
        eprintln!(
            "{extra:?}: widest lit gap at the base {gap:.4} (2 texels = {:.4}), {band} pixels in the band",
            2.0 * texel
        );
        assert!(band > 500, "{extra:?}: only {band} pixels of shadow at the box's base");
        assert!(
            gap <= 2.0 * texel,
            "{extra:?}: a lit gap {gap:.4} wide at the box's base (2 texels = {:.4})",
            2.0 * texel
        );
    }
    // The measure sees peter-panning: a constant bias past the box's thickness detaches the shadow.
    let (gap, _) = contact_gap(&["map_size=1024", "bias=constant", "constant_bias=1"], 768);
    assert!(gap > 4.0 * texel, "a bias of 1, yet a gap of only {gap:.4}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn pcss_is_closer_to_the_area_light_than_any_fixed_pcf_kernel() {
    let size = 384;
    let base = sets(&["light_radius=0.15", "bias=adaptive"]);
    let traced = reference_visibility(&base, size, 0.15, 256).unwrap();
    let error = |filter: &str| {
        let mut s = base.clone();
        s.push(format!("filter={filter}"));
        shadow_errors(&gpu_visibility(ctx(), &s, size).unwrap(), &traced.linear, None).unwrap()
    };
    let pcss = error("pcss");
    assert!(pcss.penumbra > 500, "only {} penumbra pixels", pcss.penumbra);
    for filter in ["hardware", "pcf3", "pcf5", "pcf7"] {
        let e = error(filter);
        eprintln!("{filter}: penumbra error {:.4}, PCSS {:.4}", e.penumbra_mean_abs, pcss.penumbra_mean_abs);
        assert!(
            pcss.penumbra_mean_abs < 0.85 * e.penumbra_mean_abs,
            "PCSS {:.4} is not clearly closer than {filter} {:.4} in the penumbra",
            pcss.penumbra_mean_abs,
            e.penumbra_mean_abs
        );
    }
}

/// Over the umbra (receivers the reference leaves in full shadow), the
/// 95th percentile of the visibility drawn, and the acne fraction.
fn umbra_p95(sets: &[String], reference: &lucent_reference::Image) -> (f32, f64) {
    let gpu = gpu_visibility(ctx(), sets, reference.width).unwrap();
    let mut umbra: Vec<f32> =
        gpu.iter().zip(&reference.linear).filter(|(_, r)| r[2] > 0.5 && r[0] == 0.0).map(|(g, _)| *g).collect();
    assert!(umbra.len() > 5000, "only {} umbra pixels", umbra.len());
    umbra.sort_by(f32::total_cmp);
    (umbra[umbra.len() * 95 / 100], shadow_errors(&gpu, &reference.linear, None).unwrap().acne_fraction())
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn vsm_bleeds_light_where_shadows_overlap_and_the_reduction_trades_it_for_acne() {
    // At 35 degrees the box's and the sphere's shadows overlap on the floor:
    // a filtered texel there mixes two occluder depths, and Chebyshev's
    // bound lets light through (Lauritzen's light bleeding).
    let at = |extra: &[&str]| {
        let mut s = sets(extra);
        s.push("elevation=35".into());
        s
    };
    let reference = reference_visibility(&at(&[]), 384, 0.0, 1).unwrap();
    let (pcf, _) = umbra_p95(&at(&["filter=pcf3"]), &reference);
    let (bleeding, acne_plain) = umbra_p95(&at(&["filter=vsm", "vsm_bleed=0"]), &reference);
    let (reduced, _) = umbra_p95(&at(&["filter=vsm", "vsm_bleed=0.2"]), &reference);
    let (_, acne_strong) = umbra_p95(&at(&["filter=vsm", "vsm_bleed=0.5"]), &reference);
    eprintln!(
        "umbra p95: pcf3 {pcf:.4}, VSM {bleeding:.4}, VSM reduced 0.2 {reduced:.4}; acne {acne_plain:.5} -> {acne_strong:.5} at 0.5"
    );
    assert!(pcf < 0.01, "3x3 PCF lets {pcf} through in the umbra");
    assert!(bleeding > 0.05, "VSM without reduction bleeds only {bleeding} in the umbra");
    assert!(reduced < 0.01, "a reduction of 0.2 still bleeds {reduced}");
    assert!(
        acne_strong > 5.0 * acne_plain.max(1e-4),
        "a reduction of 0.5 did not darken lit texels: {acne_plain} -> {acne_strong}"
    );
}

#[test]
fn the_composed_shadowed_reference_is_the_ray_traced_render_for_a_point_light() {
    // reference_shaded scales the direct light by the traced visibility;
    // for the point light that is exactly what the ray tracer's own shadow
    // rays do, so the soft-shadow reference is built the same way.
    let size = 128;
    let visibility = reference_visibility(&[], size, 0.0, 1).unwrap();
    let composed = lucent_charts::sweeps::shadow::reference_shaded(&[], &visibility).unwrap();
    let knobs = knobs(&[]).unwrap();
    let mut scene = HwShadowMap::scene(&knobs.typed()).unwrap();
    scene.camera = HwShadowMap::initial_view().camera(1.0);
    let traced = lucent_reference::render(
        &scene,
        &lucent_reference::RenderSettings::new(size, size),
        &lucent_reference::Uniform(lucent_reference::glam::DVec3::ZERO),
    )
    .unwrap()
    .to_srgb8();
    let different = composed.pixels().zip(traced.pixels()).filter(|(a, b)| a != b).count();
    assert!(different * 1000 < (size * size) as usize, "{different} pixels differ");
    // And a visibility of 0 everywhere leaves only the ambient light: darker.
    let mut none = visibility.clone();
    none.linear.iter_mut().for_each(|p| p[0] = 0.0);
    let dark = lucent_charts::sweeps::shadow::reference_shaded(&[], &none).unwrap();
    let darker = dark.pixels().zip(composed.pixels()).filter(|(d, c)| d[0] + 20 < c[0]).count();
    assert!(darker * 4 > (size * size) as usize, "only {darker} pixels lost their direct light");
}
