//! The `hwshadowmap` demo against its ground truth: the shadow map's
//! visibility in every pixel, next to lucent-reference's shadow rays from
//! the same light in the same pixels. The shadow charts and automatic
//! quality (`--set quality=auto:ERR`) both measure with these.

use crate::{
    Demo, DemoError, HwShadowMap, HwShadowMapKnobs, Knobs, Quality, QualitySpace, SHADOW_TARGET, frame_ms, render_float,
};
use lucent_gpu::GpuContext;
use lucent_reference::{DiscLight, Image, RenderSettings, light_visibility};

/// The shadow map's visibility in every pixel of the demo's initial view
/// (the `visibility` view of `knobs`), row by row.
pub fn shadow_visibility(ctx: &GpuContext, knobs: &Knobs, size: u32) -> Result<Vec<f32>, DemoError> {
    let mut knobs = knobs.clone();
    knobs.put_choice(HwShadowMapKnobs::view, crate::ShadowMapView::Visibility)?;
    let rgba = render_float::<HwShadowMap>(ctx, &knobs, (size, size))?;
    Ok(rgba.chunks_exact(4).map(|p| p[0]).collect())
}

/// lucent-reference's visibility of the demo's light in the same pixels: a
/// disc of `radius` facing the scene with `samples` rays, or (radius 0) the
/// point light itself. Channels as `lucent_eval::shadow_errors` reads them.
pub fn traced_shadow_visibility(knobs: &Knobs, size: u32, radius: f64, samples: u32) -> Result<Image, DemoError> {
    let knobs: HwShadowMapKnobs = knobs.typed();
    let mut scene = HwShadowMap::scene(&knobs)?;
    scene.camera = HwShadowMap::initial_view().camera(1.0);
    let center = HwShadowMap::light_position(&knobs).as_dvec3();
    let light = DiscLight { center, axis: SHADOW_TARGET.as_dvec3() - center, radius, samples };
    Ok(light_visibility(&scene, &RenderSettings::new(size, size), &light)?)
}

/// Image side of automatic quality's error measurement: big enough that
/// one wrong pixel is 1.5e-5 of the receivers, small enough that the
/// twenty candidates take seconds.
pub const QUALITY_SIZE: u32 = 256;

/// The fraction of lit receivers whose shadow state is wrong (acne plus
/// leaks) against the traced point light, for each of `candidates`: the
/// hard-shadow chart's error.
pub fn wrong_shadow_fractions(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    let truth = traced_shadow_visibility(base, QUALITY_SIZE, 0.0, 1)?;
    candidates
        .iter()
        .map(|k| {
            let gpu = shadow_visibility(ctx, k, QUALITY_SIZE)?;
            let e = lucent_eval::shadow_errors(&gpu, &truth.linear, None)?;
            Ok(e.wrong_fraction())
        })
        .collect()
}

/// `hwshadowmap`'s automatic quality: map size, filter and bias scheme (the
/// hard-shadow chart's settings), judged by the wrong-shadow fraction.
pub const SHADOW_QUALITY: Quality =
    Quality { space: shadow_space, errors: wrong_shadow_fractions, cost: frame_ms::<HwShadowMap> };

fn shadow_space(_: &Knobs) -> QualitySpace {
    let axes: [&[&str]; 3] = [
        &["bias=slope", "bias=adaptive"],
        &["map_size=256", "map_size=512", "map_size=1024", "map_size=2048"],
        &["filter=none", "filter=hardware", "filter=pcf3", "filter=pcf5", "filter=vsm"],
    ];
    QualitySpace::grid(&axes, "the fraction of lit receivers in the wrong shadow state")
}
