//! `cargo xtask fuzz TARGET [--minutes M]`: coverage-guided fuzzing of one
//! of lucent-fuzz's targets with AFL++ through `cargo afl` (stable Rust;
//! `cargo install cargo-afl` once), from the seeds in `fuzz/seeds/TARGET`
//! into `target/fuzz/TARGET`, then a one-line report from AFL++'s
//! `fuzzer_stats`: executions, corpus, coverage, crashes and hangs. Crashing
//! inputs are listed; copy each into `fuzz/regressions/TARGET/` once fixed,
//! where the normal test suite runs it.

use std::path::Path;
use std::process::Command;

/// The targets, as `fuzz/afl/src/bin` names them.
pub const TARGETS: [&str; 8] = ["obj", "gltf", "png", "jpeg", "hdr", "cube_cross", "equirect", "cli"];

const USAGE: &str = "usage: cargo xtask fuzz TARGET [--minutes M]   (TARGET: obj, gltf, png, jpeg, hdr, cube_cross, equirect, cli; default 10 minutes)";

pub fn run(root: &Path, args: &[String], mut cargo: impl FnMut() -> Command) -> Result<(), String> {
    let target = args.first().ok_or(USAGE)?.as_str();
    if !TARGETS.contains(&target) {
        return Err(format!("unknown fuzz target {target:?}\n{USAGE}"));
    }
    let minutes: f64 = match args.get(1).map(String::as_str) {
        None => 10.0,
        Some("--minutes") => args
            .get(2)
            .and_then(|m| m.parse().ok())
            .filter(|m: &f64| *m > 0.0)
            .ok_or_else(|| format!("--minutes expects a positive number\n{USAGE}"))?,
        Some(other) => return Err(format!("unknown argument {other:?}\n{USAGE}")),
    };
    let build_dir = root.join("target/fuzz/build");
    let manifest = root.join("fuzz/afl/Cargo.toml");
    let mut build = cargo();
    build
        .args(["afl", "build", "--release", "--bin", target, "--manifest-path"])
        .arg(&manifest)
        .env("CARGO_TARGET_DIR", &build_dir);
    let built =
        build.status().map_err(|e| format!("cannot run cargo afl ({e}); install it with `cargo install cargo-afl`"))?;
    if !built.success() {
        return Err("cargo afl build failed (is cargo-afl installed? `cargo install cargo-afl`)".into());
    }
    let out = root.join("target/fuzz").join(target);
    let seeds = root.join("fuzz/seeds").join(target);
    let mut fuzz = cargo();
    fuzz.args(["afl", "fuzz", "-i"])
        .arg(&seeds)
        .arg("-o")
        .arg(&out)
        .args(["-V", &format!("{}", (minutes * 60.0).round() as u64), "--"])
        .arg(build_dir.join("release").join(target))
        .env("AFL_NO_UI", "1")
        .env("AFL_SKIP_CPUFREQ", "1")
        .env("AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES", "1")
        .env("AFL_AUTORESUME", "1")
        .stdout(std::process::Stdio::null());
    let status = fuzz.status().map_err(|e| format!("cannot run cargo afl fuzz: {e}"))?;
    if !status.success() {
        return Err(format!("afl-fuzz stopped with {status}; its log is in {}", out.display()));
    }
    report(target, &out.join("default"))
}

/// The fuzzer's own statistics and the crashing inputs it saved.
fn report(target: &str, dir: &Path) -> Result<(), String> {
    let stats = std::fs::read_to_string(dir.join("fuzzer_stats"))
        .map_err(|e| format!("no fuzzer_stats in {}: {e}", dir.display()))?;
    let field = |name: &str| {
        stats
            .lines()
            .find_map(|l| l.split_once(':').filter(|(k, _)| k.trim() == name).map(|(_, v)| v.trim().to_string()))
            .unwrap_or_else(|| "?".into())
    };
    println!(
        "fuzz {target}: {} executions in {} s ({} per second), corpus {}, coverage {}, {} crashes, {} hangs",
        field("execs_done"),
        field("run_time"),
        field("execs_per_sec"),
        field("corpus_count"),
        field("bitmap_cvg"),
        field("saved_crashes"),
        field("saved_hangs"),
    );
    for kind in ["crashes", "hangs"] {
        let Ok(entries) = std::fs::read_dir(dir.join(kind)) else { continue };
        for e in entries.flatten().filter(|e| e.file_name() != "README.txt") {
            println!("  {kind}: {}", e.path().display());
        }
    }
    Ok(())
}
