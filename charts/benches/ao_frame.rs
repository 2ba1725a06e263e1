//! Two measurements of the `dynamicao` demo's methods, by GPU timestamps:
//!
//! 1. each method's frame at 1024x1024 as a ratio against the frame
//!    without AO (`method=none`: the geometry pass and the present pass)
//!    at the same size, wall time from submit to idle, round-robin over
//!    the methods;
//! 2. what a frame in which the torus moved does on the CPU to bring the
//!    disc tree up to date (lucent-multipass's `TreeCache`: the torus's
//!    tree placed, the scene's tree patched, the changed ranges written),
//!    by element count, from the frames' own CPU timings;
//! 3. the wall time of one Bunnell element pass (every element's AO from all
//!    the others, then the node weights) as the element count doubles,
//!    flat and with the tree: the flat pass should grow as n^2 (4x per
//!    doubling), the tree's as about n log n (a little over 2x).
//!
//! Wall time, not timestamps: lavapipe's timestamps around a compute pass
//! do not bracket its dispatches (3 ms reported for a pass that takes 10 s
//! from submit to idle).
//!
//! `cargo bench -p lucent-charts --bench ao_frame` (ROUNDS=N to change the 5
//! rounds, PART=1 for the first two measurements, PART=2 for the third).

use lucent_ao::{DiscParams, DiscTree, Element};
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_lecture::{DynamicAo, knobs_for, render_image};
use lucent_multipass::ao::{DiscAo, TREE_BUILD};
use lucent_scene::glam::Vec3;

const SIZE: u32 = 1024;

/// A wavy floor of about `n` elements: every element sees some of the others.
fn wavy_floor(n: usize) -> Vec<Element> {
    let side = (n as f64).sqrt().round() as usize;
    let h = 4.0 / side as f32;
    (0..side * side)
        .map(|i| {
            let (x, z) = ((i % side) as f32 * h - 2.0, (i / side) as f32 * h - 2.0);
            let y = 0.2 * (3.0 * x).sin() * (2.0 * z).cos();
            let slope =
                Vec3::new(-0.6 * (3.0 * x).cos() * (2.0 * z).cos(), 1.0, 0.4 * (3.0 * x).sin() * (2.0 * z).sin());
            Element { position: Vec3::new(x, y, z), normal: slope.normalize(), area: h * h }
        })
        .collect()
}

fn median(v: &mut [f64]) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0], v[v.len() - 1])
}

fn main() {
    let rounds: usize = std::env::var("ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(5);
    // PART=1 or PART=2 runs one of the two measurements.
    let only: Option<u32> = std::env::var("PART").ok().and_then(|p| p.parse().ok());
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap();
    let methods: [(&str, &[&str]); 9] = [
        ("none", &["method=none"]),
        ("disc 1 pass", &["method=disc", "passes=1"]),
        ("disc 2 passes", &["method=disc", "passes=2"]),
        ("disc 3 passes", &["method=disc", "passes=3"]),
        ("disc 1 per vertex", &["method=disc", "passes=1", "ao_at=vertex"]),
        ("disc 2 per vertex", &["method=disc", "passes=2", "ao_at=vertex"]),
        ("gtao 2x4", &["method=gtao", "slices=2", "steps=4"]),
        ("gtao 4x8", &["method=gtao", "slices=4", "steps=8"]),
        ("gtao 8x16", &["method=gtao", "slices=8", "steps=16"]),
    ];
    let mut ratios = vec![Vec::new(); methods.len()];
    for round in 0..=rounds {
        if only == Some(2) {
            break;
        }
        let mut frames = Vec::new();
        for (_, sets) in &methods {
            // The torus moving, as in the demo: a still scene keeps what
            // its element passes made, and its frames would not show them.
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).chain(["animate=true".into()]).collect();
            let knobs = knobs_for::<DynamicAo>(&sets).unwrap();
            let (_, times, _) = render_image::<DynamicAo>(&ctx, &knobs, (SIZE, SIZE), 3).unwrap();
            frames.push(times.median_ms().unwrap());
        }
        if round > 0 {
            for (r, f) in ratios.iter_mut().zip(&frames) {
                r.push(f / frames[0]);
            }
        }
    }
    if only != Some(2) {
        println!(
            "dynamicao at {SIZE}x{SIZE} on {}, frame / frame without AO (wall), median over {rounds} rounds (range):",
            ctx.describe()
        );
    }
    for ((name, _), r) in methods.iter().zip(&mut ratios).filter(|_| only != Some(2)) {
        let (m, lo, hi) = median(r);
        println!("{name:<16} {m:7.2}  ({lo:.2} to {hi:.2})");
    }

    // What a moving object costs on the CPU each frame it moves, as the
    // frames time it apart.
    if only != Some(2) {
        println!("the disc tree brought up to date in a frame whose torus moved, CPU, median of 20 frames:");
        for detail in 1..=4 {
            let sets = [format!("detail={detail}"), "method=disc".into(), "animate=true".into()];
            let knobs = knobs_for::<DynamicAo>(&sets).unwrap();
            let (_, times, _) = render_image::<DynamicAo>(&ctx, &knobs, (64, 64), 21).unwrap();
            let n = lucent_multipass::ao::scene_elements(&DynamicAo::scene(detail, 2.0)).unwrap().len();
            let ms = times.cpu_median_ms(TREE_BUILD).unwrap();
            println!("detail {detail}, {n:>6} elements: {ms:6.3} ms");
        }
    }

    let counts = [1024usize, 2048, 4096, 8192, 16384];
    let walks = [("flat", 0.0f32), ("tree", 2.0)];
    let mut ms = vec![vec![Vec::new(); counts.len()]; walks.len()];
    let mut disc = DiscAo::new(&ctx).unwrap();
    for round in 0..=rounds {
        if only == Some(1) {
            return;
        }
        for (c, &n) in counts.iter().enumerate() {
            let tree = DiscTree::build(&wavy_floor(n)).unwrap();
            disc.upload(&ctx, &tree).unwrap();
            for (w, &(_, opening)) in walks.iter().enumerate() {
                let params = DiscParams { opening, max_distance: f32::INFINITY };
                let mut encoder = ctx.device.create_command_encoder(&Default::default());
                disc.encode_passes(&ctx, &mut encoder, 2, &params, None).unwrap();
                let start = std::time::Instant::now();
                ctx.queue.submit([encoder.finish()]);
                ctx.wait_idle().unwrap();
                let wall = start.elapsed().as_secs_f64() * 1e3;
                if round > 0 {
                    ms[w][c].push(wall);
                }
            }
        }
    }
    println!(
        "one element pass (elements then node weights), median ms over {rounds} rounds, and the ratio to the half count:"
    );
    for (w, (name, _)) in walks.iter().enumerate() {
        let mut previous = None;
        for (c, &n) in counts.iter().enumerate() {
            let (m, lo, hi) = median(&mut ms[w][c]);
            let growth = previous.map_or(String::new(), |p: f64| format!("  x{:.2}", m / p));
            println!("{name} n = {n:>6}: {m:9.2} ms ({lo:.2} to {hi:.2}){growth}");
            previous = Some(m);
        }
    }
}
