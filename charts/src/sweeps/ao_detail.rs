//! dynamicao on a model far denser than its image: the shared bunny split
//! four times (940,544 triangles) at 256x256, its disc elements made from
//! coarser and coarser levels of detail (`elements_px`), and with the AO
//! interpolated from the vertices, the level drawn (`lod_px`), against
//! lucent-reference's traced AO of the full mesh (the `ao` chart's error
//! and time, the copy moving). What sets `elements_px`'s default: the
//! cheapest level whose error stays within 1% of the full mesh's.

use super::INTERVAL_ROUNDS;
use super::ao::{REFERENCE_RAYS, SIZE, error, frame_times, gpu, reference};
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;

/// The model's file name under `target/scale-models` (`scale::models`' last).
const MODEL: &str = "bunny-split4.obj";

/// The settings swept, each with the model and the frame still.
fn settings(model: &str) -> Vec<(String, Vec<String>)> {
    let pixel = [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0].map(|px: f64| {
        let label = if px == 0.0 {
            "per pixel, every vertex an element".into()
        } else {
            format!("per pixel, elements within {px} px")
        };
        (label, vec!["ao_at=pixel".to_string(), format!("elements_px={px}")])
    });
    let vertex = [0.0, 0.5, 1.0, 2.0].map(|px: f64| {
        let label =
            if px == 0.0 { "per vertex, every triangle".into() } else { format!("per vertex, drawn within {px} px") };
        (label, vec!["ao_at=vertex".to_string(), format!("lod_px={px}")])
    });
    pixel
        .into_iter()
        .chain(vertex)
        .map(|(label, mut sets)| {
            sets.extend(["method=disc".into(), "passes=2".into(), format!("model={model}"), "animate=false".into()]);
            (label, sets)
        })
        .collect()
}

/// The sweep.
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let (path, triangles) = super::scale::models()?.pop().ok_or("no scale model")?;
    if path.file_name().is_none_or(|n| n != MODEL) {
        return Err(format!("the densest scale model is {}, not {MODEL}", path.display()));
    }
    let mut sweep = Sweep::new(
        "ao-detail",
        &format!("dynamicao, {triangles} triangles: disc elements from levels of detail"),
        "mean absolute AO error against the traced AO of the full mesh",
        "frame wall time (submit to idle), 256x256",
    );
    let settings = settings(&path.display().to_string());
    let reference = reference(&settings[0].1, SIZE, REFERENCE_RAYS)?;
    let costs = frame_times(ctx, &settings, SIZE, INTERVAL_ROUNDS)?;
    for ((label, sets), time) in settings.iter().zip(costs) {
        let (mean, flip) = error(&gpu(ctx, sets, SIZE)?, &reference, SIZE)?;
        // The model by its name under target/, not this checkout's path.
        let shown: Vec<String> = sets
            .iter()
            .map(|s| if s.starts_with("model=") { format!("model=target/scale-models/{MODEL}") } else { s.clone() })
            .collect();
        sweep.push(label.clone(), &[("settings", shown.join(" ")), ("flip", format!("{flip:.4}"))], time, mean);
    }
    Ok(sweep)
}
