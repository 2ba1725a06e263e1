//! Cost against scene size, for real models: the shared Stanford bunny
//! split 1 to 4 times (every triangle into four at its edges' midpoints:
//! 14,696 to 940,544 triangles, the same surface at four densities) in
//! each multipass demo through `--model`, at 256x256. Per density: each
//! pass's GPU time when it runs, the frame's wall time, the CPU work the
//! frame code times apart where it does it (`PassTimer::cpu`: the whole
//! recording, its preparation, the frame graph's planning and recording,
//! dynamicao's disc tree build; with dynamicao's model still as well, whose
//! frames keep the tree; hwshadowmap's shadow fit, which a knob change
//! redoes, not a frame), the resident memory the frames added at their peak, the bytes of the
//! mesh as uploaded at full detail, lucent-reference's BVH build of the
//! model, and the demo's ground truth at 128x128: making its scene (the
//! model file read), its first pass (which prepares the scene: world
//! triangles and BVH) and a later pass (which reuses them). One
//! log-log chart a demo (`scale-DEMO`); the slope of a line is its growth
//! exponent (1 is linear in the triangles, 0 a cost they do not drive).

use crate::IntervalChart;
use crate::sweeps::interleaved_intervals;
use lucent_lecture::{
    Demo, DepthOfFieldDemo, DynamicAo, HwShadowMap, HwShadowMapKnobs, Knobs, Reflection, knobs_for, render_image,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How many times the bunny is split, one density each.
pub const SPLITS: [u32; 4] = [1, 2, 3, 4];
/// Image side of the GPU frames.
pub const SIZE: u32 = 256;
/// Image side of the traced truth's pass.
pub const TRUTH_SIZE: u32 = 128;
/// Interleaved rounds per density: 3, not the charts' 9, because one frame
/// of `dynamicao` at 10^6 triangles takes most of a minute on a software
/// rasteriser; each interval is then the range of three rounds (75%
/// confidence for the median).
pub const ROUNDS: usize = 3;
/// Frames per measurement; the first is left out of every median.
const FRAMES: u32 = 3;
/// Image side of the frames with the model still: their CPU work does not
/// depend on the pixels, and their per-pixel passes still run.
const STILL_SIZE: u32 = 32;
/// Frames with the model still: the first builds what the second keeps
/// (dynamicao's tree and element passes run in the first only).
const STILL_FRAMES: u32 = 2;

/// CPU work timed on its own for the knobs of a density, milliseconds.
type KnobWork = fn(&Knobs) -> Result<f64, String>;

/// What one demo measures beyond the passes every demo has.
#[derive(Clone, Copy, Default)]
struct Extra {
    /// The knob that keeps the model still (dynamicao's `animate=false`):
    /// [`STILL_FRAMES`] frames of it at [`STILL_SIZE`] give the CPU work of
    /// a frame that keeps what an earlier one built.
    still: Option<&'static str>,
    /// CPU work a knob change redoes rather than a frame, with its series'
    /// name: milliseconds, for the knobs of a density.
    on_change: Option<(&'static str, KnobWork)>,
}

/// hwshadowmap's shadow fit: the light's near and far planes fitted to
/// every vertex of the scene (`HwShadowMap::projector`), done when the
/// scene is made (a knob change), not in a frame.
fn shadow_fit(knobs: &Knobs) -> Result<f64, String> {
    let knobs: HwShadowMapKnobs = knobs.typed();
    let scene = HwShadowMap::scene(&knobs).map_err(|e| e.to_string())?;
    let start = Instant::now();
    std::hint::black_box(HwShadowMap::projector(&knobs, &scene).map_err(|e| e.to_string())?);
    Ok(start.elapsed().as_secs_f64() * 1e3)
}

/// The series' name of CPU work `name` ("prepare (CPU)" and the like).
fn cpu_series(name: &str, still: bool) -> String {
    let work = name.trim_end_matches(" (CPU)");
    if still { format!("cpu, model still: {work} (CPU ms)") } else { format!("cpu: {work} (CPU ms)") }
}

/// Each CPU work's median over a measurement's later frames that did it.
fn cpu_medians(times: &lucent_eval::FrameTimes) -> Vec<(&'static str, f64)> {
    times.cpu_names().into_iter().filter_map(|n| Some((n, times.cpu_median_ms(n)?))).collect()
}

/// The shared bunny beside the project.
pub fn bunny() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/models/bunny/bunny.obj")
}

/// The bunny at each of [`SPLITS`], written as OBJ under
/// `target/scale-models` (kept between runs: the 940k file takes seconds to
/// write), with its triangle count.
pub fn models() -> Result<Vec<(PathBuf, usize)>, String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/scale-models");
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let source = bunny();
    let mut mesh = lucent_scene::load_obj(&source)
        .map_err(|e| format!("{e} (the scale charts split the shared bunny)"))?
        .remove(0);
    let mut out = Vec::new();
    for k in 1..=*SPLITS.last().expect("splits") {
        mesh = mesh.split_triangles();
        if !SPLITS.contains(&k) {
            continue;
        }
        let path = dir.join(format!("bunny-split{k}.obj"));
        if !path.exists() {
            let mut smooth = mesh.clone();
            smooth.compute_normals();
            lucent_scene::save_obj(&smooth, &path).map_err(|e| e.to_string())?;
        }
        out.push((path, mesh.triangle_count()));
    }
    Ok(out)
}

/// A field of `/proc/self/status` in MiB (`None` off Linux).
fn status_mib(field: &str) -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// Starts a new peak of resident memory at what is resident now (Linux's
/// `clear_refs` 5) and returns that, so that the peak over a measurement
/// less it is what the measurement added (the process already holds the
/// driver, the earlier densities' freed pages and the charts' code).
fn reset_peak_memory() -> Option<f64> {
    // A control file of the kernel's, not a file anyone keeps: not a write
    // `lucent_file::write_atomically` could make (it renames into place).
    std::fs::write("/proc/self/clear_refs", "5").ok()?;
    status_mib("VmRSS:")
}

/// One density's measurements of one round, in milliseconds (memory in MiB).
struct Round {
    passes: Vec<(&'static str, f64)>,
    /// Each pass's mean time per frame (a kept pass counts zero in the
    /// frames it was not drawn): what the wall time holds of it.
    per_frame: f64,
    wall: f64,
    /// The CPU work the frames timed apart, each its median.
    cpu: Vec<(&'static str, f64)>,
    /// The same with the model still ([`Extra::still`]).
    still: Vec<(&'static str, f64)>,
    /// [`Extra::on_change`]'s work.
    on_change: Option<f64>,
    peak_mib: Option<f64>,
    bvh: f64,
    prepare: f64,
    first: f64,
    later: f64,
}

/// The model's triangles, as lucent-reference's BVH takes them.
fn triangles(mesh: &lucent_scene::Mesh) -> Vec<lucent_reference::bvh::Triangle> {
    let p = |i: u32| lucent_scene::glam::Vec3::from(mesh.vertices[i as usize].position);
    mesh.indices.chunks_exact(3).map(|t| [p(t[0]), p(t[1]), p(t[2])]).collect()
}

fn measure<D: Demo>(
    ctx: &lucent_gpu::GpuContext,
    knobs: &Knobs,
    still: Option<&Knobs>,
    extra: &Extra,
    soup: &[lucent_reference::bvh::Triangle],
) -> Result<Round, String> {
    let start = Instant::now();
    std::hint::black_box(lucent_reference::bvh::Bvh::build(soup));
    let bvh = start.elapsed().as_secs_f64() * 1e3;
    let before = reset_peak_memory();
    let (_, times, passes) = render_image::<D>(ctx, knobs, (SIZE, SIZE), FRAMES).map_err(|e| e.to_string())?;
    let peak_mib = status_mib("VmHWM:").zip(before).map(|(peak, before)| (peak - before).max(0.0));
    let per_frame = passes.iter().filter_map(|p| times.pass_mean_per_frame_ms(p)).sum();
    let passes = passes.iter().filter_map(|p| Some((*p, times.pass_median_ms(p)?))).collect();
    let wall = times.median_ms().ok_or("no frame time")?;
    let cpu = cpu_medians(&times);
    let still = match still {
        Some(k) => cpu_medians(
            &render_image::<D>(ctx, k, (STILL_SIZE, STILL_SIZE), STILL_FRAMES).map_err(|e| e.to_string())?.1,
        ),
        None => Vec::new(),
    };
    let on_change = extra.on_change.map(|(_, f)| f(knobs)).transpose()?;
    let truth = D::TRUTH.ok_or_else(|| format!("{} has no ground truth", D::NAME))?;
    let start = Instant::now();
    let mut traced = truth(knobs, &D::initial_view(), (TRUTH_SIZE, TRUTH_SIZE)).map_err(|e| e.to_string())?;
    let prepare = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    traced.pass(0).map_err(|e| e.to_string())?;
    let first = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    traced.pass(1).map_err(|e| e.to_string())?;
    let later = start.elapsed().as_secs_f64() * 1e3;
    Ok(Round { passes, per_frame, wall, cpu, still, on_change, peak_mib, bvh, prepare, first, later })
}

/// Cube faces and cascades as one line: the six faces' passes are named
/// "cube face +x" and so on, and what scales is their sum.
fn series_of(pass: &str) -> String {
    match pass.strip_prefix("cube face") {
        Some(_) => "cube faces (all six)".into(),
        None => pass.to_string(),
    }
}

/// `scale-DEMO` for `D`: every line of the module's description against
/// log10 of the triangles, on a log10 y axis.
fn run<D: Demo>(ctx: &lucent_gpu::GpuContext, extra: Extra) -> Result<IntervalChart, String> {
    let models = models()?;
    let meshes: Vec<lucent_scene::Mesh> = models
        .iter()
        .map(|(path, _)| lucent_scene::load_obj(path).map(|mut m| m.remove(0)).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let soups: Vec<_> = meshes.iter().map(triangles).collect();
    let knobs: Vec<Knobs> = models
        .iter()
        .map(|(path, _)| knobs_for::<D>(&[format!("model={}", path.display())]).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let still: Vec<Option<Knobs>> = models
        .iter()
        .map(|(path, _)| {
            let knobs = extra.still.map(|k| knobs_for::<D>(&[format!("model={}", path.display()), k.to_string()]));
            knobs.transpose().map_err(|e| e.to_string())
        })
        .collect::<Result<_, _>>()?;
    let mut rounds: Vec<Vec<Round>> = (0..models.len()).map(|_| Vec::new()).collect();
    // Each round measures every density once, smallest first.
    let mut failed = None;
    let _ = interleaved_intervals(models.len(), ROUNDS, |i| {
        match measure::<D>(ctx, &knobs[i], still[i].as_ref(), &extra, &soups[i]) {
            Ok(r) => {
                let wall = r.wall;
                rounds[i].push(r);
                Ok(wall)
            }
            Err(e) => {
                failed = Some(e.clone());
                Err(e)
            }
        }
    });
    if let Some(e) = failed {
        return Err(e);
    }
    let mut names: Vec<String> = Vec::new();
    for r in rounds.iter().flatten() {
        for (p, _) in &r.passes {
            let s = series_of(p);
            if !names.contains(&s) {
                names.push(s);
            }
        }
    }
    let x = |k: usize| (models[k].1 as f64).log10();
    let interval =
        |v: Vec<f64>| lucent_eval::median_interval(&v).ok_or_else(|| "a time that is not finite".to_string());
    let mut series = Vec::new();
    for name in &names {
        let mut points = Vec::new();
        for (k, rs) in rounds.iter().enumerate() {
            let v: Vec<f64> = rs
                .iter()
                .map(|r| r.passes.iter().filter(|(p, _)| series_of(p) == *name).map(|(_, ms)| ms).sum())
                .collect();
            points.push((x(k), interval(v)?));
        }
        series.push((format!("pass: {name} (GPU ms)"), points));
    }
    let line = |f: &dyn Fn(&Round) -> Option<f64>| -> Result<Vec<(f64, lucent_eval::Interval)>, String> {
        rounds.iter().enumerate().map(|(k, rs)| Ok((x(k), interval(rs.iter().filter_map(f).collect())?))).collect()
    };
    series.push(("frame, wall (ms)".into(), line(&|r| Some(r.wall))?));
    // What the frame spends outside its timed GPU passes: the CPU work it
    // redoes (the disc tree of a moving object, culling, the shadow fit)
    // and the submission's own overhead.
    let outside = |r: &Round| Some((r.wall - r.per_frame).max(0.0));
    series.push(("frame outside its GPU passes (ms)".into(), line(&outside)?));
    // The CPU work, by name in the order first timed; a density whose
    // frames did not do it (none timed it) has no point of it.
    for still in [false, true] {
        let of = |r: &Round| if still { r.still.clone() } else { r.cpu.clone() };
        let mut work: Vec<&'static str> = Vec::new();
        for (n, _) in rounds.iter().flatten().flat_map(of) {
            if !work.contains(&n) {
                work.push(n);
            }
        }
        for name in work {
            let ms = |r: &Round| of(r).iter().find(|(n, _)| *n == name).map(|(_, ms)| *ms);
            if rounds.iter().all(|rs| rs.iter().any(|r| ms(r).is_some())) {
                series.push((cpu_series(name, still), line(&ms)?));
            }
        }
    }
    if let Some((name, _)) = extra.on_change {
        series.push((name.to_string(), line(&|r| r.on_change)?));
    }
    if rounds.iter().flatten().all(|r| r.peak_mib.is_some()) {
        series.push(("peak resident memory added (MiB)".into(), line(&|r| r.peak_mib)?));
    }
    // The mesh as the forward renderer uploads it: 48-byte vertices, u32 indices.
    let mesh_mib = |k: usize| {
        let m = &meshes[k];
        let bytes = m.vertices.len() * std::mem::size_of::<lucent_scene::Vertex>() + m.indices.len() * 4;
        let v = bytes as f64 / (1024.0 * 1024.0);
        (x(k), lucent_eval::Interval { median: v, lo: v, hi: v, confidence: 1.0 })
    };
    series.push(("mesh upload, full detail (MiB)".into(), (0..models.len()).map(mesh_mib).collect()));
    series.push(("tracer: BVH build of the model (ms)".into(), line(&|r| Some(r.bvh))?));
    series.push(("truth: its scene made, the model read (ms)".into(), line(&|r| Some(r.prepare))?));
    series.push(("truth: first pass, 128x128, its BVH built (ms)".into(), line(&|r| Some(r.first))?));
    series.push(("truth: a later pass, 128x128 (ms)".into(), line(&|r| Some(r.later))?));
    Ok(IntervalChart {
        name: format!("scale-{}", D::NAME),
        title: format!("{}: cost against triangles, the bunny split 1 to 4 times, {SIZE}x{SIZE}", D::NAME),
        x_label: "triangles (log10: 4 is 10,000, 6 is 1,000,000)".into(),
        y_label: "milliseconds or MiB (log scale)".into(),
        series,
        log_y: true,
    })
}

/// [`run`] for each multipass demo; hwshadowmap's with its shadow fit.
pub fn run_hwshadowmap(ctx: &lucent_gpu::GpuContext) -> Result<IntervalChart, String> {
    let on_change = Some(("cpu, on a knob change: shadow fit (CPU ms)", shadow_fit as KnobWork));
    run::<HwShadowMap>(ctx, Extra { on_change, ..Extra::default() })
}
/// [`run`] for `dynamicao`, with its model still as well.
pub fn run_dynamicao(ctx: &lucent_gpu::GpuContext) -> Result<IntervalChart, String> {
    run::<DynamicAo>(ctx, Extra { still: Some("animate=false"), ..Extra::default() })
}
/// [`run`] for `depthoffield`.
pub fn run_depthoffield(ctx: &lucent_gpu::GpuContext) -> Result<IntervalChart, String> {
    run::<DepthOfFieldDemo>(ctx, Extra::default())
}
/// [`run`] for `reflection`.
pub fn run_reflection(ctx: &lucent_gpu::GpuContext) -> Result<IntervalChart, String> {
    run::<Reflection>(ctx, Extra::default())
}
