//! CPU cost of a 16-pass frame: build the graph and compile the plan (what
//! every frame pays before any GPU work), median of many frames.
//!
//! `cargo bench -p lucent-graph --bench graph` (or `cargo test --bench graph`
//! for the dev profile).

use lucent_graph::wgpu_types::TextureFormat;
use lucent_graph::{Access, FrameGraph, History, Sub, TextureDesc};
use std::time::Instant;

const COLOR: TextureDesc = TextureDesc::d2(512, 512, TextureFormat::Rgba8Unorm);

fn build(key: u64) -> FrameGraph<'static> {
    let mut g = FrameGraph::new();
    let cube = g.persistent("reflection cube", TextureDesc::cube(256, TextureFormat::Rgba8Unorm), key);
    let cube_depth = g.transient("cube depth", TextureDesc::d2(256, 256, TextureFormat::Depth32Float));
    let shadow = g.transient("shadow map", TextureDesc::d2(1024, 1024, TextureFormat::Depth32Float));
    let depth = g.transient("depth", TextureDesc::d2(512, 512, TextureFormat::Depth32Float));
    let hdr = g.transient("scene colour", COLOR);
    let bright = g.transient("bright", COLOR);
    let blur_a = g.transient("blur a", COLOR);
    let blur_b = g.transient("blur b", COLOR);
    let ao = g.transient("ao", COLOR);
    let screen = g.output("screen", COLOR);
    g.pass("shadow").write(shadow, Sub::All, Access::Depth);
    for face in 0..6 {
        g.pass(&format!("cube face {face}"))
            .read(shadow, Sub::All, Access::Sampled)
            .write(cube, Sub::Face(face), Access::Color)
            .write(cube_depth, Sub::All, Access::Depth);
    }
    g.pass("depth prepass").write(depth, Sub::All, Access::Depth);
    g.pass("ao").read(depth, Sub::All, Access::Sampled).write(ao, Sub::All, Access::Color);
    g.pass("main")
        .read(shadow, Sub::All, Access::Sampled)
        .read(cube, Sub::All, Access::Sampled)
        .read(ao, Sub::All, Access::Sampled)
        .write(hdr, Sub::All, Access::Color);
    g.pass("bright").read(hdr, Sub::All, Access::Sampled).write(bright, Sub::All, Access::Color);
    g.pass("blur h").read(bright, Sub::All, Access::Sampled).write(blur_a, Sub::All, Access::Color);
    g.pass("blur v").read(blur_a, Sub::All, Access::Sampled).write(blur_b, Sub::All, Access::Color);
    g.pass("composite").read(hdr, Sub::All, Access::Sampled).read(blur_b, Sub::All, Access::Sampled).write(
        screen,
        Sub::All,
        Access::Color,
    );
    g
}

fn main() {
    let history = History::default();
    let mut kept = History::default();
    build(1).compile(&history).unwrap().commit(&mut kept);
    for (label, history) in [("cube stale (all 16 passes run)", &history), ("cube up to date (6 skipped)", &kept)] {
        let mut times = Vec::new();
        for _ in 0..2000 {
            let t = Instant::now();
            let g = build(1);
            let plan = g.compile(history).unwrap();
            std::hint::black_box(&plan);
            times.push(t.elapsed().as_secs_f64() * 1e6);
        }
        times.sort_by(f64::total_cmp);
        println!(
            "16-pass frame, {label}: build + compile median {:.1} us (p10 {:.1}, p90 {:.1}) over {} frames",
            times[times.len() / 2],
            times[times.len() / 10],
            times[times.len() * 9 / 10],
            times.len()
        );
    }
}
