//! Frames do not grow the process: drawing the same scene again allocates
//! nothing that stays. Alone in its test binary, so that no other test's
//! allocations land between the two readings.
//!
//! lavapipe (Mesa 22.3) compiled a new copy of a fragment shader at every
//! draw whose shader branches on a uniform, and never freed it: 8.8 MB a
//! frame for the material chart's 16 spheres, 10 MB for the reflection's
//! cube faces. The first word of every uniform buffer a fragment shader
//! branches on is now one no shader reads (`lucent_light::GpuLights`'s
//! `reserved`), which that driver's inlining then leaves alone.

mod common;

use lucent_demos::{Demo, MaterialChart, Reflection, knobs_for, render_frames};

/// Resident memory in bytes, from /proc.
fn resident() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("Linux's /proc");
    let pages: u64 = statm.split_whitespace().nth(1).and_then(|p| p.parse().ok()).expect("statm's second field");
    pages * 4096
}

/// The growth of resident memory from frame 10 to frame 70 of `D`.
fn growth<D: Demo>() -> i64 {
    let knobs = knobs_for::<D>(&[]).unwrap();
    let (mut at10, mut at70) = (0, 0);
    render_frames::<D>(common::ctx(), &knobs, (64, 64), 70, |i, _| {
        match i + 1 {
            10 => at10 = resident(),
            70 => at70 = resident(),
            _ => {}
        }
        Ok(())
    })
    .unwrap();
    at70 as i64 - at10 as i64
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn sixty_more_frames_take_no_more_memory() {
    // 60 frames of the leak were 530 MB (material) and 600 MB (reflection);
    // without it the growth is a few hundred kilobytes of allocator slack.
    const BOUND: i64 = 16 << 20;
    for (name, grew) in [("material", growth::<MaterialChart>()), ("reflection", growth::<Reflection>())] {
        eprintln!("{name}: {:.1} MB over 60 frames on {}", grew as f64 / 1e6, common::ctx().describe());
        assert!(grew < BOUND, "{name} grew {:.1} MB over 60 frames (at most {} MB)", grew as f64 / 1e6, BOUND >> 20);
    }
}

/// RSS after the 5th and the 50th fresh instance of `D`, each drawing two
/// frames and dropping every GPU resource it made.
fn instances<D: Demo>() -> (u64, u64) {
    let knobs = knobs_for::<D>(&[]).unwrap();
    let (mut at5, mut at50) = (0, 0);
    for i in 1..=50 {
        render_frames::<D>(common::ctx(), &knobs, (64, 64), 2, |_, _| Ok(())).unwrap();
        match i {
            5 => at5 = resident(),
            50 => at50 = resident(),
            _ => {}
        }
    }
    (at5, at50)
}

/// A sweep renders a demo again and again in one process (`cargo xtask
/// chart all` makes hundreds of instances): each instance must give back
/// what it allocated. It grew about 13 MB an instance on lavapipe, and the
/// report's process was killed at 24 GB.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn fifty_instances_take_no_more_memory_than_five() {
    // 45 instances of the old growth were about 600 MB; measured now: 0.6 MB
    // (Vulkan) and 3.3 MB (GL) for reflection, 0.1 and 0.5 for material.
    const BOUND: i64 = 16 << 20;
    for (name, (at5, at50)) in [("reflection", instances::<Reflection>()), ("material", instances::<MaterialChart>())] {
        let grew = at50 as i64 - at5 as i64;
        eprintln!("{name}: {:.1} MB after 5 instances, {:.1} MB after 50", at5 as f64 / 1e6, at50 as f64 / 1e6);
        assert!(
            grew < BOUND,
            "{name} grew {:.1} MB from the 5th to the 50th instance (at most {} MB)",
            grew as f64 / 1e6,
            BOUND >> 20
        );
    }
}
