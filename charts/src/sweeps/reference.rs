//! lucent-reference's own speed: rays per second on its benchmark scene as
//! the scene grows and threads are added, and the BVH build time. Every
//! chart's ground truth runs on it, so its cost is every reference's cost.

use crate::IntervalChart;
use crate::sweeps::interleaved_times;
use lucent_reference::bvh::Bvh;
use lucent_reference::glam::DVec3;
use lucent_reference::{Prepared, RenderSettings, Uniform, benchmark};
use std::time::Instant;

/// Scene sizes, in triangles.
pub const TRIANGLES: [usize; 3] = [10_000, 100_000, 1_000_000];
/// Thread counts.
pub const THREADS: [usize; 2] = [1, 2];

fn pool(threads: usize) -> Result<rayon::ThreadPool, String> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())
}

/// `reference-speed`: M rays per second (primary plus shadow) against
/// log10 of the triangles, one line per thread count.
pub fn run_speed() -> Result<IntervalChart, String> {
    let scenes: Vec<_> = TRIANGLES.iter().map(|&n| benchmark::scene(n)).collect();
    let prepared = scenes.iter().map(Prepared::new).collect::<Result<Vec<_>, _>>().map_err(|e| e.to_string())?;
    let pools = THREADS.iter().map(|&t| pool(t)).collect::<Result<Vec<_>, _>>()?;
    let settings = RenderSettings { samples_per_pixel: 8, ..RenderSettings::new(256, 256) };
    let env = Uniform(DVec3::ZERO);
    // Setting i: scene i / THREADS.len(), threads i % THREADS.len().
    let rates = interleaved_times(TRIANGLES.len() * THREADS.len(), |i| {
        let (scene, threads) = (i / THREADS.len(), i % THREADS.len());
        let start = Instant::now();
        let image = pools[threads].install(|| prepared[scene].render(&settings, &env)).map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        Ok((image.stats.primary + image.stats.shadow) as f64 / seconds / 1e6)
    })?;
    let series = THREADS
        .iter()
        .enumerate()
        .map(|(t, threads)| {
            let name = if *threads == 1 { "1 thread".to_string() } else { format!("{threads} threads") };
            let points = scenes
                .iter()
                .enumerate()
                .map(|(k, s)| ((benchmark::triangle_count(s) as f64).log10(), rates[k * THREADS.len() + t]))
                .collect();
            (name, points)
        })
        .collect();
    Ok(IntervalChart {
        name: "reference-speed".into(),
        title: "lucent-reference: rays per second on the benchmark scene, 256x256 at 8 samples".into(),
        x_label: "triangles (log10: 4 is 10,000, 6 is 1,000,000)".into(),
        y_label: "M rays per second (primary + shadow)".into(),
        series,
        log_y: false,
    })
}

/// `reference-build`: the build in microseconds per triangle against log10
/// of the triangles, and what `n log2 n` growth from the smallest scene
/// would give: a measured line at or below it grows no faster.
pub fn run_build() -> Result<IntervalChart, String> {
    let soups: Vec<_> = TRIANGLES.iter().map(|&n| benchmark::world_triangles(&benchmark::scene(n))).collect();
    // One measurement is the mean over builds filling at least 0.2 s, so
    // that the 5 ms build of 10^4 triangles is not one scheduler tick.
    let per_triangle = interleaved_times(soups.len(), |i| {
        let start = Instant::now();
        let mut builds = 0;
        while builds == 0 || start.elapsed().as_secs_f64() < 0.2 {
            std::hint::black_box(Bvh::build(&soups[i]));
            builds += 1;
        }
        Ok(start.elapsed().as_secs_f64() * 1e6 / (builds as f64 * soups[i].len() as f64))
    })?;
    let x = |k: usize| (soups[k].len() as f64).log10();
    let log2 = |k: usize| (soups[k].len() as f64).log2();
    let measured = (0..soups.len()).map(|k| (x(k), per_triangle[k])).collect();
    let ideal = (0..soups.len())
        .map(|k| {
            let v = per_triangle[0].median * log2(k) / log2(0);
            (x(k), lucent_eval::Interval { median: v, lo: v, hi: v, confidence: 1.0 })
        })
        .collect();
    Ok(IntervalChart {
        name: "reference-build".into(),
        title: "lucent-reference: BVH build time per triangle against scene size".into(),
        x_label: "triangles (log10: 4 is 10,000, 6 is 1,000,000)".into(),
        y_label: "build time per triangle (microseconds)".into(),
        series: vec![("measured".into(), measured), ("n log2 n growth from 10^4".into(), ideal)],
        log_y: false,
    })
}
