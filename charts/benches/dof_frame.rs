//! Each depth-of-field method's frame at 1024x1024 as a ratio against the
//! plain scene pass at the same size (the demo's `scene` pass, measured in
//! the same frame), by GPU timestamps, round-robin over the methods.
//!
//! `cargo bench -p lucent-charts --bench dof_frame` (ROUNDS=N to change the 5 rounds).

use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_lecture::{DepthOfFieldDemo, knobs_for, render_image};

const SIZE: u32 = 1024;

fn main() {
    let rounds: usize = std::env::var("ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(5);
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap();
    let methods: [(&str, &[&str]); 6] = [
        ("original", &["method=original"]),
        ("gather 48", &["method=gather", "samples=48"]),
        ("gather 48 half", &["method=gather", "samples=48", "resolution=half"]),
        ("gather 128", &["method=gather", "samples=128"]),
        ("accumulation 4", &["method=accumulation", "samples=4"]),
        ("accumulation 16", &["method=accumulation", "samples=16"]),
    ];
    let mut ratios = vec![Vec::new(); methods.len()];
    for round in 0..=rounds {
        for (i, (_, sets)) in methods.iter().enumerate() {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            let knobs = knobs_for::<DepthOfFieldDemo>(&sets).unwrap();
            let (_, times, passes) = render_image::<DepthOfFieldDemo>(&ctx, &knobs, (SIZE, SIZE), 2).unwrap();
            let scene = times.pass_median_ms("scene").expect("timestamp queries");
            // The accumulation times its first frame's passes; the other
            // N - 1 frames cost the same.
            let n = sets.iter().find_map(|s| s.strip_prefix("samples=")).and_then(|n| n.parse::<f64>().ok());
            let n = if sets.iter().any(|s| s == "method=accumulation") { n.unwrap_or(1.0) } else { 1.0 };
            let per_frame: f64 =
                passes.iter().filter(|p| **p != "present").filter_map(|p| times.pass_median_ms(p)).sum();
            let frame = per_frame * n + times.pass_median_ms("present").unwrap_or(0.0);
            if round > 0 {
                ratios[i].push(frame / scene);
            }
        }
    }
    println!(
        "depth of field at {SIZE}x{SIZE} on {}, frame / scene pass, median over {rounds} rounds (range):",
        ctx.describe()
    );
    for ((name, _), r) in methods.iter().zip(&mut ratios) {
        r.sort_by(f64::total_cmp);
        println!("{name:<16} {:6.2}  ({:.2} to {:.2})", r[r.len() / 2], r[0], r[r.len() - 1]);
    }
}
