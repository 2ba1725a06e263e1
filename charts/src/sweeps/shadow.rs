//! Shadow mapping (the `hwshadowmap` demo) against lucent-reference's shadow
//! rays from the same light, pixel for pixel in the demo's initial view:
//! hard shadows against the point light (acne and leaks), soft shadows
//! against a disc light of the PCSS radius (visibility error in the
//! penumbra), and how the bias schemes hold as the light sinks and as the
//! light's depth range grows.
//!
//! The cost is the frame that draws the map: the depth pass (drawn once per
//! demo, so each round of [`super::interleaved_times`] times a fresh
//! demo) plus the eye pass's median over the round's frames.

use super::interleaved_times;
use crate::SeriesChart;
use lucent_eval::{ShadowErrors, Sweep, shadow_errors};
use lucent_gpu::GpuContext;
use lucent_lecture::{Demo, HwShadowMap, HwShadowMapKnobs, Knobs, knobs_for, render_image};
use lucent_reference::{Image, RenderSettings};

/// Image side of the error measurements.
pub const SIZE: u32 = 384;
/// Image side of the timings: large enough that the eye pass outweighs
/// the fixed cost of a submission.
pub const TIMING_SIZE: u32 = 512;
/// The area light of the soft-shadow chart.
pub const SOFT_RADIUS: f64 = 0.15;
/// Shadow rays per pixel over that disc (a jittered 16 x 16 grid).
pub const SOFT_SAMPLES: u32 = 256;

/// The demo's knobs for `sets`.
pub fn knobs(sets: &[String]) -> Result<Knobs, String> {
    knobs_for::<HwShadowMap>(sets).map_err(|e| e.to_string())
}

/// The shadow map's visibility in every pixel of the demo's initial view
/// (`lucent_lecture::shadow_visibility`).
pub fn gpu_visibility(ctx: &GpuContext, sets: &[String], size: u32) -> Result<Vec<f32>, String> {
    lucent_lecture::shadow_visibility(ctx, &knobs(sets)?, size).map_err(|e| e.to_string())
}

/// lucent-reference's visibility of the demo's light in the same pixels
/// (`lucent_lecture::traced_shadow_visibility`): a disc of `radius` with
/// `samples` rays, or (radius 0) the point light itself.
pub fn reference_visibility(sets: &[String], size: u32, radius: f64, samples: u32) -> Result<Image, String> {
    lucent_lecture::traced_shadow_visibility(&knobs(sets)?, size, radius, samples).map_err(|e| e.to_string())
}

/// lucent-reference's shadowed image under a light whose visibility is
/// `visibility` (from [`reference_visibility`]): the point light's
/// unshadowed shading (the spot's cone included) with its direct part scaled
/// by the traced visibility, over the ambient part. For a disc light this is
/// the soft shadow PCSS approximates.
pub fn reference_shaded(sets: &[String], visibility: &Image) -> Result<image::RgbaImage, String> {
    let knobs: HwShadowMapKnobs = knobs(sets)?.typed();
    let mut scene = HwShadowMap::scene(&knobs).map_err(|e| e.to_string())?;
    scene.camera = HwShadowMap::initial_view().camera(1.0);
    let settings = RenderSettings { shadows: false, ..RenderSettings::new(visibility.width, visibility.height) };
    let env = lucent_reference::Uniform(glam::DVec3::ZERO);
    let lit = lucent_reference::render(&scene, &settings, &env).map_err(|e| e.to_string())?;
    let position = HwShadowMap::light_position(&knobs);
    scene.lights[0] = lucent_scene::WorldLight::point(position, glam::Vec3::ZERO);
    let ambient = lucent_reference::render(&scene, &settings, &env).map_err(|e| e.to_string())?;
    let mut out = image::RgbaImage::new(visibility.width, visibility.height);
    for (i, px) in out.pixels_mut().enumerate() {
        let (l, a, v) = (lit.linear[i], ambient.linear[i], visibility.linear[i][0]);
        let c = |k: usize| lucent_reference::srgb_encode(a[k] + (l[k] - a[k]) * v);
        *px = image::Rgba([c(0), c(1), c(2), 255]);
    }
    Ok(out)
}

/// FLIP mean of the GPU's shadowed image for `sets` against [`reference_shaded`].
pub fn shaded_flip(ctx: &GpuContext, sets: &[String], reference: &image::RgbaImage) -> Result<f64, String> {
    let size = (reference.width(), reference.height());
    let (gpu, _, _) = render_image::<HwShadowMap>(ctx, &knobs(sets)?, size, 1).map_err(|e| e.to_string())?;
    Ok(f64::from(lucent_eval::flip(reference, &gpu).map_err(|e| e.to_string())?.stats.mean))
}

/// The shadow map's errors for `sets` against `reference`, over `object`'s
/// receivers (every object's for `None`).
pub fn errors(
    ctx: &GpuContext,
    sets: &[String],
    reference: &Image,
    object: Option<usize>,
) -> Result<ShadowErrors, String> {
    let gpu = gpu_visibility(ctx, sets, reference.width)?;
    shadow_errors(&gpu, &reference.linear, object).map_err(|e| e.to_string())
}

/// Median cost of a frame that draws the map, with its interval, per
/// setting, interleaved.
fn frame_costs(ctx: &GpuContext, settings: &[Vec<String>]) -> Result<Vec<lucent_eval::Interval>, String> {
    interleaved_times(settings.len(), |i| {
        let (_, times, _) = render_image::<HwShadowMap>(ctx, &knobs(&settings[i])?, (TIMING_SIZE, TIMING_SIZE), 4)
            .map_err(|e| e.to_string())?;
        let map = times.pass_median_ms("shadow map").ok_or("no shadow-map time")?;
        let eye = times.pass_median_ms("eye").ok_or("no eye-pass time")?;
        Ok(map + eye)
    })
}

fn owned(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// Map sizes swept by the hard-shadow chart.
pub const MAP_SIZES: [u32; 4] = [256, 512, 1024, 2048];
/// Filters swept by the hard-shadow chart.
pub const HARD_FILTERS: [&str; 5] = ["none", "hardware", "pcf3", "pcf5", "vsm"];
/// Bias schemes swept.
pub const SCHEMES: [&str; 4] = ["slope", "constant", "normal_offset", "adaptive"];

/// Map size x filter x bias scheme: the fraction of floor and object
/// pixels whose shadow state is wrong (acne plus leaks) against the
/// ray-traced point light, against the frame's GPU time.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "shadow",
        "shadow: hwshadowmap vs lucent-reference shadow rays (point light)",
        "wrong shadow state, fraction of lit receivers (acne + leaks)",
        "depth pass + eye pass at 512x512",
    );
    let reference = reference_visibility(&[], SIZE, 0.0, 1)?;
    let mut settings = Vec::new();
    for scheme in ["slope", "adaptive"] {
        for filter in HARD_FILTERS {
            for size in MAP_SIZES {
                settings.push(owned(&[
                    &format!("bias={scheme}"),
                    &format!("filter={filter}"),
                    &format!("map_size={size}"),
                ]));
            }
        }
    }
    let costs = frame_costs(ctx, &settings)?;
    let counting = super::counting_context()?;
    for (sets, ms) in settings.iter().zip(costs) {
        let e = errors(ctx, sets, &reference, None)?;
        let value = |k: &str| sets.iter().find_map(|s| s.strip_prefix(&format!("{k}="))).unwrap_or("").to_string();
        let label = format!("{} {} {}", value("map_size"), value("filter"), value("bias"));
        let setting = [
            ("map_size", value("map_size")),
            ("filter", value("filter")),
            ("bias", value("bias")),
            ("acne", format!("{:.6}", e.acne_fraction())),
            ("leaks", format!("{:.6}", e.leak_fraction())),
        ];
        sweep.push(label, &setting, ms, e.wrong_fraction());
        sweep.set_last_ops(super::frame_ops::<HwShadowMap>(&counting, sets, TIMING_SIZE, 1)?);
    }
    Ok(sweep)
}

/// Soft shadows: every filter at three map sizes (adaptive bias, which
/// holds for every kernel) against a disc light of [`SOFT_RADIUS`]: the mean
/// absolute visibility error over the reference's penumbra.
pub fn run_soft(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "shadow-soft",
        "shadow-soft: filters vs lucent-reference's disc light (radius 0.15, 256 rays)",
        "mean |visibility error| in the penumbra",
        "depth pass + eye pass at 512x512",
    );
    let base = owned(&["bias=adaptive", &format!("light_radius={SOFT_RADIUS}")]);
    let reference = reference_visibility(&base, SIZE, SOFT_RADIUS, SOFT_SAMPLES)?;
    let shaded = reference_shaded(&base, &reference)?;
    let mut settings = Vec::new();
    for filter in ["hardware", "pcf3", "pcf5", "pcf7", "pcss", "vsm"] {
        for size in [512, 1024, 2048] {
            let mut s = base.clone();
            s.extend(owned(&[&format!("filter={filter}"), &format!("map_size={size}")]));
            settings.push(s);
        }
    }
    let costs = frame_costs(ctx, &settings)?;
    let counting = super::counting_context()?;
    for (sets, ms) in settings.iter().zip(costs) {
        let e = errors(ctx, sets, &reference, None)?;
        let value = |k: &str| sets.iter().find_map(|s| s.strip_prefix(&format!("{k}="))).unwrap_or("").to_string();
        let setting = [
            ("map_size", value("map_size")),
            ("filter", value("filter")),
            ("p99", format!("{:.4}", e.p99_abs)),
            ("mean_all", format!("{:.5}", e.mean_abs)),
            ("flip", format!("{:.5}", shaded_flip(ctx, sets, &shaded)?)),
        ];
        sweep.push(format!("{} {}", value("map_size"), value("filter")), &setting, ms, e.penumbra_mean_abs);
        sweep.set_last_ops(super::frame_ops::<HwShadowMap>(&counting, sets, TIMING_SIZE, 1)?);
    }
    Ok(sweep)
}

/// Light elevations of the stability chart, degrees.
pub const ELEVATIONS: [f64; 9] = [2.0, 5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 75.0, 90.0];

/// Acne and leaks on the floor as the light goes from 2 to 90 degrees
/// elevation, one line per bias scheme (map 1024, 3x3 PCF). Two lines per
/// scheme would crowd the chart; the line is acne + leaks and the CSV is
/// read by the README test.
pub fn run_stability(ctx: &GpuContext) -> Result<SeriesChart, String> {
    let mut series = Vec::new();
    for scheme in SCHEMES {
        let mut points = Vec::new();
        for elevation in ELEVATIONS {
            let sets = owned(&[&format!("bias={scheme}"), &format!("elevation={elevation}")]);
            let reference = reference_visibility(&sets, SIZE, 0.0, 1)?;
            let e = errors(ctx, &sets, &reference, Some(0))?;
            points.push((elevation, e.wrong_fraction().max(1e-6)));
        }
        series.push((scheme.to_string(), points));
    }
    Ok(SeriesChart {
        name: "shadow-stability".into(),
        title: "shadow-stability: wrong floor pixels vs the light's elevation (map 1024, pcf3)".into(),
        x_label: "light elevation, degrees".into(),
        y_label: "acne + leaks, fraction of lit floor (vs shadow rays)".into(),
        series,
        log_y: true,
    })
}

/// far / near ratios of the depth-range chart.
pub const RANGES: [f64; 5] = [10.0, 100.0, 1000.0, 10_000.0, 100_000.0];

/// The same error as the light's far / near grows from 10 to 100,000 (the
/// near plane pulled towards the light, far fitted), at elevation 30.
pub fn run_range(ctx: &GpuContext) -> Result<SeriesChart, String> {
    let mut series = Vec::new();
    let reference = reference_visibility(&owned(&["elevation=30"]), SIZE, 0.0, 1)?;
    for scheme in SCHEMES {
        let mut points = Vec::new();
        for ratio in RANGES {
            let sets =
                owned(&[&format!("bias={scheme}"), "elevation=30", "fit=ratio", &format!("far_over_near={ratio}")]);
            let e = errors(ctx, &sets, &reference, Some(0))?;
            points.push((ratio.log10(), e.wrong_fraction().max(1e-6)));
        }
        series.push((scheme.to_string(), points));
    }
    Ok(SeriesChart {
        name: "shadow-stability-range".into(),
        title: "shadow-stability-range: wrong floor pixels vs the light's far / near (map 1024, pcf3)".into(),
        x_label: "log10(far / near)".into(),
        y_label: "acne + leaks, fraction of lit floor (vs shadow rays)".into(),
        series,
        log_y: true,
    })
}
