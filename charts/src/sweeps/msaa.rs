//! Multisampling against the ground truth: `diffuse`, `reflection` and
//! `hwshadowmap` (its visibility view) at every `msaa` count the adapter
//! draws, their FLIP against lucent-reference's converged picture (64
//! samples a pixel) over the pixels that straddle a silhouette and over
//! the interior, against the frame time and the counted invocations.
//!
//! The edge error falls with the samples; the interior error does not move
//! (multisampling shades once a pixel): what the edges lose at msaa=4 is
//! the share of the demo's whole error that was aliasing.

use lucent_eval::Sweep;
use lucent_gpu::{COLOR_FORMAT, GpuContext};
use lucent_lecture::{Demo, Diffuse, EdgeTruth, HwShadowMap, MsaaDemo, Reflection, knobs_for, render_image};

/// Side of the measured images.
pub const SIZE: u32 = 256;

/// One frame of `demo` with `sets`, the median wall time of 11 frames.
fn frame_ms(ctx: &GpuContext, demo: MsaaDemo, sets: &[String]) -> Result<f64, String> {
    let sets: Vec<String> = demo.sets().into_iter().chain(sets.iter().cloned()).collect();
    fn timed<D: Demo>(ctx: &GpuContext, sets: &[String]) -> Result<f64, String> {
        let knobs = knobs_for::<D>(sets).map_err(|e| e.to_string())?;
        let (_, times, _) = render_image::<D>(ctx, &knobs, (SIZE, SIZE), 11).map_err(|e| e.to_string())?;
        times.median_ms().ok_or_else(|| "no frame time".into())
    }
    match demo {
        MsaaDemo::Diffuse => timed::<Diffuse>(ctx, &sets),
        MsaaDemo::Reflection => timed::<Reflection>(ctx, &sets),
        MsaaDemo::HwShadowMap => timed::<HwShadowMap>(ctx, &sets),
    }
}

/// The counted cost of `demo`'s second frame with `sets`.
fn ops(counting: &GpuContext, demo: MsaaDemo, sets: &[String]) -> Result<lucent_eval::Ops, String> {
    let sets: Vec<String> = demo.sets().into_iter().chain(sets.iter().cloned()).collect();
    match demo {
        MsaaDemo::Diffuse => super::frame_ops::<Diffuse>(counting, &sets, SIZE, 2),
        MsaaDemo::Reflection => super::frame_ops::<Reflection>(counting, &sets, SIZE, 2),
        MsaaDemo::HwShadowMap => super::frame_ops::<HwShadowMap>(counting, &sets, SIZE, 2),
    }
}

/// Error is the FLIP mean over the edge pixels; the interior's and the
/// whole image's are in the CSV's `interior_flip` and `image_flip`
/// columns, with the edge pixel count. Time is the
/// frame's wall time (every pass, the resolves included), the median of
/// interleaved rounds with its interval.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "msaa",
        "msaa: samples a pixel, GPU vs the converged reference at silhouettes",
        "FLIP mean over edge pixels against lucent-reference (64 spp)",
        "frame (wall)",
    );
    let counts = ctx.sample_counts(COLOR_FORMAT);
    let settings: Vec<(MsaaDemo, u32)> =
        MsaaDemo::ALL.iter().flat_map(|&d| counts.iter().map(move |&n| (d, n))).collect();
    let sets = |n: u32| vec![format!("msaa={n}")];
    let times = super::interleaved_times(settings.len(), |i| frame_ms(ctx, settings[i].0, &sets(settings[i].1)))?;
    let counting = super::counting_context()?;
    for demo in MsaaDemo::ALL {
        let truth = EdgeTruth::new(demo, SIZE).map_err(|e| e.to_string())?;
        for (&(_, n), time) in settings.iter().zip(&times).filter(|((d, _), _)| *d == demo) {
            let gpu = demo.render(ctx, &sets(n), SIZE).map_err(|e| e.to_string())?;
            let e = truth.errors(&gpu).map_err(|e| e.to_string())?;
            sweep.push(
                format!("{} x{n}", demo.name()),
                &[
                    ("demo", demo.name().to_string()),
                    ("msaa", n.to_string()),
                    ("interior_flip", format!("{:.5}", e.interior)),
                    ("image_flip", format!("{:.5}", e.whole)),
                    ("edge_pixels", e.edge_pixels.to_string()),
                ],
                *time,
                e.edge,
            );
            sweep.set_last_ops(ops(&counting, demo, &sets(n))?);
        }
    }
    Ok(sweep)
}
