//! The `msaa` knob against the ground truth and the adapter.
//!
//! Multisampling samples coverage and depth several times a pixel and
//! shades once, so against the converged ray-traced reference the error at
//! silhouettes falls and the error inside them stays; and a count the
//! adapter cannot draw is refused, naming the counts it can.

use lucent_demos::{
    DemoError, Diffuse, EDGE_REFERENCE_SAMPLES, EdgeTruth, MsaaDemo, Reflection, edge_masks, knobs_for, masked_flip,
    render_image,
};
use lucent_gpu::{AdapterRequest, COLOR_FORMAT, GpuContext, GpuError};

fn ctx() -> GpuContext {
    GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

const SIZE: u32 = 128;

/// At msaa=4 the GPU's FLIP against the converged reference (64 samples a
/// pixel) over the edge pixels falls to under 0.8 of what it is without
/// multisampling, and over the interior it moves by less than 0.0002 (it
/// shades once a pixel). Means of the image's per-pixel FLIP, measured at
/// 128x128 on Vulkan lavapipe and GL llvmpipe alike: 347 edge pixels, FLIP
/// 0.0661 at msaa=1 and 0.0437 at msaa=4 (ratio 0.662); interior 0.00270
/// and 0.00268. The bounds leave room for another rasteriser's sample
/// pattern; with the samples ignored the ratio is 1.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn four_samples_cut_the_error_at_edges_and_leave_the_interior() {
    let ctx = ctx();
    let truth = EdgeTruth::new(MsaaDemo::Diffuse, SIZE).unwrap();
    let errors =
        |msaa: &str| truth.errors(&MsaaDemo::Diffuse.render(&ctx, &[format!("msaa={msaa}")], SIZE).unwrap()).unwrap();
    let (one, four) = (errors("1"), errors("4"));
    let edges = one.edge_pixels;
    assert!(edges > 200 && truth.interior_pixels() > 4000, "{edges} edge pixels");
    let (edge_1, edge_4, inside_1, inside_4) = (one.edge, four.edge, one.interior, four.interior);
    eprintln!(
        "{edges} edge pixels: FLIP {edge_1:.4} at msaa=1, {edge_4:.4} at msaa=4 (ratio {:.3}); interior {inside_1:.5} -> {inside_4:.5} on {}",
        edge_4 / edge_1,
        ctx.describe()
    );
    assert!(edge_4 < 0.8 * edge_1, "edge FLIP {edge_4:.4} at msaa=4 against {edge_1:.4} at msaa=1");
    assert!((inside_4 - inside_1).abs() < 2e-4, "interior FLIP moved: {inside_1:.5} -> {inside_4:.5}");
}

/// The GPU without multisampling samples the pixel centre, as the tracer
/// at one sample does: at the edges it is closer to that than to the
/// converged picture, which is what makes the edge error aliasing.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn without_samples_the_edges_are_the_centre_samples() {
    let ctx = ctx();
    let (centre, converged) =
        (MsaaDemo::Diffuse.traced(SIZE, 1).unwrap(), MsaaDemo::Diffuse.traced(SIZE, EDGE_REFERENCE_SAMPLES).unwrap());
    let (edge, _) = edge_masks(&centre, &converged);
    let knobs = knobs_for::<Diffuse>(&[]).unwrap();
    let one = render_image::<Diffuse>(&ctx, &knobs, (SIZE, SIZE), 1).unwrap().0;
    let (to_centre, to_converged) =
        (masked_flip(&centre, &one, &edge).unwrap(), masked_flip(&converged, &one, &edge).unwrap());
    assert!(
        to_centre < 0.5 * to_converged,
        "edge FLIP {to_centre:.4} to the centre samples, {to_converged:.4} to the converged"
    );
}

/// A count the adapter cannot draw is a typed error, before any frame,
/// naming the counts it can (which always hold 1, and are what the device
/// reports); each supported count renders.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn an_unsupported_count_is_refused_naming_the_supported_ones() {
    let ctx = ctx();
    let supported = ctx.sample_counts(COLOR_FORMAT);
    assert!(supported.contains(&1) && supported.windows(2).all(|w| w[0] < w[1]), "{supported:?}");
    let unsupported: Vec<&str> =
        lucent_demos::MSAA_COUNTS.iter().copied().filter(|n| !supported.contains(&n.parse().unwrap())).collect();
    assert!(!unsupported.is_empty(), "16 is supported by no software adapter: {supported:?}");
    for n in unsupported {
        let knobs = knobs_for::<Reflection>(&[format!("msaa={n}")]).unwrap();
        let e = render_image::<Reflection>(&ctx, &knobs, (32, 32), 1).unwrap_err();
        let DemoError::Gpu(GpuError::SampleCount { samples, supported: named, .. }) = &e else {
            panic!("msaa={n}: {e}")
        };
        assert_eq!((samples.to_string().as_str(), named), (n, &supported));
        let listed = supported.iter().map(u32::to_string).collect::<Vec<_>>().join(", ");
        assert!(e.to_string().contains(&format!("msaa={n}")) && e.to_string().contains(&listed), "{e}");
    }
    for n in &supported {
        let knobs = knobs_for::<Reflection>(&[format!("msaa={n}")]).unwrap();
        render_image::<Reflection>(&ctx, &knobs, (32, 32), 2).unwrap_or_else(|e| panic!("msaa={n}: {e}"));
    }
    let e = knobs_for::<Reflection>(&["msaa=3".into()]).unwrap_err().to_string();
    assert!(e.contains("1 | 2 | 4 | 8 | 16"), "{e}");
    // depthoffield multisamples its scene pass too (its blur reads a
    // single-sample depth of its own) at every count the adapter draws.
    for n in &supported {
        let knobs = knobs_for::<lucent_demos::DepthOfFieldDemo>(&[format!("msaa={n}")]).unwrap();
        render_image::<lucent_demos::DepthOfFieldDemo>(&ctx, &knobs, (32, 32), 1)
            .unwrap_or_else(|e| panic!("depthoffield at msaa={n}: {e}"));
    }
}
