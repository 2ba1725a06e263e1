//! `cargo xtask`: the project's commands (demo, list, test, bless, chart, report, bench, assets, adapters).
//!
//! It stays light on purpose (no dependencies, no GPU crates), so every
//! command starts at once; the work is done by cargo and the demo binaries.

use std::process::{Command, ExitCode};

mod bench;
mod fuzz;
mod report;

/// The crates with GPU tests, run again on every backend after the first.
const GPU_CRATES: [&str; 7] = [
    "lucent-gpu",
    "lucent-multipass",
    "lucent-graph",
    "lucent-lecture",
    "lucent-demos",
    "lucent-charts",
    "lucent-example-oren-nayar",
];

/// `cargo xtask test --quick`, the edit-test loop's suite: each crate's
/// unit tests (`--lib`), its snapshot tests, and one GPU test of each crate
/// with GPU tests, on one backend. The third field filters test names (the
/// arguments after `--`), so a package appears twice where only one target
/// is filtered. What it leaves out (goldens on
/// every demo, stability sweeps, windows, charts) the full suite runs.
const QUICK: &[(&str, &[&str], &str)] = &[
    ("lucent-math", &["--lib", "--test", "snapshots"], ""),
    (
        "lucent-light",
        &["--lib", "--test", "cie", "--test", "fresnel", "--test", "optics_wgsl", "--test", "reference"],
        "",
    ),
    ("lucent-light", &["--test", "shadow", "--test", "thin_film", "--test", "wgsl"], ""),
    ("lucent-projector", &["--lib", "--test", "projector"], ""),
    ("lucent-ao", &["--lib", "--test", "disc", "--test", "horizon"], ""),
    ("lucent-eval", &["--lib", "--test", "metrics", "--test", "sweep"], ""),
    ("lucent-file", &["--lib", "--test", "files"], ""),
    ("lucent-scene", &["--lib", "--test", "snapshots", "--test", "tessellation", "--test", "thin_lens"], ""),
    ("lucent-texture", &["--lib", "--test", "cube", "--test", "load", "--test", "mips", "--test", "procedural"], ""),
    ("lucent-texture", &["--test", "sampler"], ""),
    ("lucent-graph", &["--features", "execute", "--lib", "--test", "plan", "--test", "execute"], ""),
    ("lucent-reference", &["--lib", "--test", "snapshots"], ""),
    ("lucent-gpu", &["--lib", "--test", "shaders", "--test", "gpu_readback"], ""),
    ("lucent-multipass", &["--lib", "--test", "shaders", "--test", "gpu_dof_frame"], ""),
    ("lucent-lecture", &["--lib", "--test", "quality"], ""),
    ("lucent-demos", &["--lib", "--test", "cli", "--test", "multipass", "--test", "shaders"], ""),
    ("lucent-demos", &["--test", "golden"], "golden_diffuse"),
    ("lucent-charts", &["--lib", "--test", "charts"], ""),
    ("lucent-example-oren-nayar", &["--test", "model"], "gpu_the_forward_renderer"),
];

const CATALOG: &str = include_str!("../../demos/catalog.tsv");

const HELP: &str = "\
usage: cargo xtask <command>

  demo NAME [ARGS]   run a demo (lecture names such as 9.ogl.hwshadowmap work too);
                     ARGS go to the demo: --out FILE.png, --window, --size WxH, --frames N,
                     --backend vulkan|gl, --set knob=value, --knobs
  list               every demo with a one-line description
  test [--quick]     the whole test suite, on every GPU backend present (Vulkan, GL); --quick:
                     each crate's unit and snapshot tests and one GPU test per crate, one backend
  bless              re-render the golden reference images (look at each before committing)
  chart NAME... | all
                     run technique sweeps; writes target/charts/NAME.{svg,png,csv} and index.md
  report [--charts DIR] [--out DIR]
                     run every sweep and write target/report/index.html: every chart, each sweep's
                     Pareto front as a table, every golden image (--charts docs/charts: the
                     committed charts, without running the sweeps)
  bench [OPTIONS]    every demo's frame time at 512 and 1024 on Vulkan and GL, round-robin over
                     many rounds, with 95% intervals and paired ratios (--help for options,
                     --against DIR to compare with another build's demo binaries)
  fuzz TARGET [--minutes M]
                     coverage-guided fuzzing of a loader with AFL++ (cargo install cargo-afl);
                     TARGET: obj, gltf, png, jpeg, hdr, cube_cross, equirect, cli
  adapters           the GPU adapters wgpu can see on this machine
  assets             rewrite assets/ (meshes, textures, cube maps the project makes itself)
";

struct Entry<'a> {
    name: &'a str,
    alias: &'a str,
    about: &'a str,
}

fn catalog() -> Vec<Entry<'static>> {
    CATALOG
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let mut f = l.split('\t');
            Some(Entry { name: f.next()?, alias: f.next()?, about: f.next()? })
        })
        .collect()
}

fn cargo() -> Command {
    with_mesa_runtime(Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())))
}

/// `cmd` with a runtime folder for Mesa when the session has none.
fn with_mesa_runtime(mut cmd: Command) -> Command {
    // Mesa's WSI warns "XDG_RUNTIME_DIR is invalid or not set" on every
    // device it opens, even headless; give it a private folder when the
    // session has none, so a normal run prints nothing but its own output.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let dir = std::env::temp_dir().join("lucent-xdg-runtime");
        if std::fs::create_dir_all(&dir).is_ok() && restrict(&dir) {
            cmd.env("XDG_RUNTIME_DIR", dir);
        }
    }
    cmd
}

/// Mode 0700, as the XDG spec requires of a runtime folder.
#[cfg(unix)]
fn restrict(dir: &std::path::Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o700)).is_ok()
}

#[cfg(not(unix))]
fn restrict(_: &std::path::Path) -> bool {
    false
}

fn status(mut cmd: Command) -> Result<(), String> {
    let shown = format!("{cmd:?}");
    match cmd.status() {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("{shown} failed ({s})")),
        Err(e) => Err(format!("cannot run {shown}: {e}")),
    }
}

/// Runs the demo and hands back its exit status: the demo has already said
/// what went wrong, so xtask adds nothing to it.
fn demo(args: &[String]) -> Result<ExitCode, String> {
    let Some(name) = args.first() else {
        return Err(format!("cargo xtask demo needs a demo name; one of: {}", names()));
    };
    let entries = catalog();
    let entry = entries
        .iter()
        .find(|e| e.name == name || e.alias == name)
        .ok_or_else(|| format!("no demo called {name:?}; one of: {} (see cargo xtask list)", names()))?;
    let mut cmd = cargo();
    cmd.args(["run", "--quiet", "--package", "lucent-demos", "--bin", entry.name]);
    // A headless run builds without the window and its toolkit (winit,
    // egui): a first image does not wait for them to compile.
    // Nor with the ground truths (feature `truth`: the tracer, FLIP)
    // unless quality=auto measures with them, nor with the glTF reader
    // unless the model is a glTF file.
    if !wants_window(&args[1..]) {
        cmd.arg("--no-default-features");
        let features = headless_features(&args[1..]);
        if !features.is_empty() {
            cmd.args(["--features", &features.join(",")]);
        }
    }
    cmd.arg("--").args(&args[1..]);
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    Ok(match status.code() {
        Some(0) => ExitCode::SUCCESS,
        Some(code) => ExitCode::from(u8::try_from(code).unwrap_or(1)),
        // Killed by a signal: no code to pass on.
        None => ExitCode::FAILURE,
    })
}

/// Whether a demo run with `args` opens a window: `--window`, or no
/// headless request (`--out`, `--replay`, `--knobs`, `--help`) while a
/// display is there, as the demo binaries decide.
fn wants_window(args: &[String]) -> bool {
    let flag = |names: &[&str]| args.iter().any(|a| names.iter().any(|n| a == n || a.starts_with(&format!("{n}="))));
    if flag(&["--window"]) {
        return true;
    }
    let headless = flag(&["--out", "-o", "--replay", "--knobs", "--help", "-h"]);
    let display = std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some();
    !headless && display
}

/// Whether `args` ask for automatic quality (`--set quality=auto:ERR`).
fn wants_quality(args: &[String]) -> bool {
    args.iter().any(|a| a.starts_with("quality=") || a.starts_with("--set=quality="))
}

/// Whether `args` may read a glTF model: a `--model` or `--set model=` file
/// named `.gltf` or `.glb`, or a `--replay` (a screenshot's knobs may name
/// one).
fn wants_gltf(args: &[String]) -> bool {
    let gltf = |a: &str| {
        let a = a.to_ascii_lowercase();
        a.ends_with(".gltf") || a.ends_with(".glb")
    };
    args.iter().any(|a| a == "--replay" || a.starts_with("--replay="))
        || args.windows(2).any(|w| w[0] == "--model" && gltf(&w[1]))
        || args.iter().any(|a| (a.starts_with("model=") || a.starts_with("--set=model=")) && gltf(a))
}

/// The demo binaries' features a headless run with `args` builds: `truth`
/// for quality=auto, `gltf` for a glTF model, and every feature an earlier
/// headless run built, remembered in the target folder. Cargo keeps one
/// build of the binaries; a run without a feature the last one had would
/// rebuild the lucent crates, and the next with it rebuild them again.
fn headless_features(args: &[String]) -> Vec<String> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    let memo = target.join("xtask-demo-features");
    let mut features: std::collections::BTreeSet<String> = std::fs::read_to_string(&memo)
        .unwrap_or_default()
        .split_whitespace()
        .filter(|f| HEADLESS_FEATURES.contains(f))
        .map(str::to_string)
        .collect();
    if wants_quality(args) {
        features.insert("truth".into());
    }
    if wants_gltf(args) {
        features.insert("gltf".into());
    }
    if !features.is_empty() {
        // Remembering is only to spare rebuilds: a folder that cannot be
        // written costs one, not the run.
        let text = features.iter().cloned().collect::<Vec<_>>().join("\n") + "\n";
        if std::fs::create_dir_all(&target).is_ok() {
            let _ = lucent_file::write_atomically(&memo, |w| std::io::Write::write_all(w, text.as_bytes()));
        }
    }
    features.into_iter().collect()
}

/// The features [`headless_features`] turns on and remembers.
const HEADLESS_FEATURES: [&str; 2] = ["truth", "gltf"];

fn names() -> String {
    catalog().iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
}

fn list() {
    let entries = catalog();
    let width = entries.iter().map(|e| e.name.len()).max().unwrap_or(0);
    let alias_width = entries.iter().map(|e| e.alias.len()).max().unwrap_or(0);
    for e in entries {
        println!("{:<width$}  {:<alias_width$}  {}", e.name, e.alias, e.about);
    }
}

/// True if an adapter exists on `backend`, asked of the `adapters` example.
fn backend_present(backend: &str) -> bool {
    let mut cmd = cargo();
    cmd.args(["run", "--quiet", "--package", "lucent-gpu", "--example", "adapters", "--", "--backend", backend]);
    cmd.status().is_ok_and(|s| s.success())
}

fn test(extra: &[String]) -> Result<(), String> {
    if extra.first().is_some_and(|a| a == "--quick") {
        return quick(&extra[1..]);
    }
    let nextest = has_nextest();
    if !nextest {
        println!(
            "xtask test: cargo-nextest not found, so the test binaries run one after another with cargo test \
             (`cargo install cargo-nextest --locked` runs them side by side, several minutes sooner)"
        );
    }
    // Each phase says how long it took (its build and its tests), so a CI
    // log shows where the suite's time goes.
    let timed = |what: String, cmd: Command| {
        let start = std::time::Instant::now();
        let result = status(cmd);
        println!("xtask test: {what} took {:.0} s", start.elapsed().as_secs_f64());
        result
    };
    if std::env::var("LUCENT_SKIP_GPU").is_ok_and(|v| v == "1") {
        println!("xtask test: LUCENT_SKIP_GPU=1, GPU tests are compiled as ignored");
        timed("the workspace".into(), workspace_tests(nextest, extra, None))?;
        if nextest {
            timed("the workspace's doctests".into(), doctests(extra, None))?;
        }
        return headless_build_tests();
    }
    let backends: Vec<&str> = ["vulkan", "gl"].into_iter().filter(|b| backend_present(b)).collect();
    println!(
        "xtask test: GPU backends present: {}",
        if backends.is_empty() { "none".into() } else { backends.join(", ") }
    );
    let Some((first, rest)) = backends.split_first() else {
        return Err("no GPU adapter on Vulkan or GL. Install Mesa's software drivers \
                    (apt-get install mesa-vulkan-drivers libegl1 libgl1-mesa-dri), or set LUCENT_SKIP_GPU=1 \
                    to run only the CPU tests (GPU tests then show as ignored)"
            .into());
    };
    // The whole suite on the first backend, then every crate with GPU
    // tests again on each other backend.
    println!("xtask test: workspace on {first}");
    timed(format!("the workspace on {first}"), workspace_tests(nextest, extra, Some(first)))?;
    if nextest {
        timed(format!("the workspace's doctests on {first}"), doctests(extra, Some(first)))?;
    }
    for b in rest {
        println!("xtask test: GPU crates on {b}");
        timed(format!("the GPU crates on {b}"), gpu_crate_tests(nextest, extra, b))?;
    }
    let start = std::time::Instant::now();
    let result = headless_build_tests();
    println!("xtask test: the headless build's tests took {:.0} s", start.elapsed().as_secs_f64());
    result
}

/// Whether `cargo nextest` runs here. It runs every test in a process of
/// its own, as many at once as there are cores, across test binaries:
/// where `cargo test` waits for one binary's last slow test (a window, a
/// traced reference) with a core idle, nextest starts the next binary's.
fn has_nextest() -> bool {
    let mut cmd = cargo();
    cmd.args(["nextest", "--version"]).stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null());
    cmd.status().is_ok_and(|s| s.success())
}

/// Every test of the workspace (nextest: all but the doctests, which it
/// does not run), on `backend`.
fn workspace_tests(nextest: bool, extra: &[String], backend: Option<&str>) -> Command {
    let mut cmd = cargo();
    if nextest {
        cmd.args(["nextest", "run", "--workspace", "--no-fail-fast"]);
    } else {
        cmd.args(["test", "--workspace", "--no-fail-fast"]);
    }
    cmd.args(extra);
    if let Some(b) = backend {
        cmd.env("WGPU_BACKEND", b);
    }
    cmd
}

fn doctests(extra: &[String], backend: Option<&str>) -> Command {
    let mut cmd = cargo();
    cmd.args(["test", "--workspace", "--doc", "--no-fail-fast"]).args(extra);
    if let Some(b) = backend {
        cmd.env("WGPU_BACKEND", b);
    }
    cmd
}

/// The tests of [`GPU_CRATES`] on `backend`. With nextest, the workspace's
/// build with a filter: `cargo test -p ...` of a few packages unifies
/// features differently and rebuilds some crates first.
fn gpu_crate_tests(nextest: bool, extra: &[String], backend: &str) -> Command {
    let mut cmd = cargo();
    if nextest {
        let filter = GPU_CRATES.iter().map(|c| format!("package({c})")).collect::<Vec<_>>().join(" | ");
        cmd.args(["nextest", "run", "--workspace", "--no-fail-fast", "-E", &filter]);
    } else {
        cmd.args(["test", "--no-fail-fast"]).args(GPU_CRATES.iter().flat_map(|c| ["--package", c]));
    }
    cmd.args(extra).env("WGPU_BACKEND", backend);
    cmd
}

/// The demos' unit tests as `cargo xtask demo` builds them without
/// quality=auto (no `truth`, no `window`): what only that build does, such
/// as answering quality=auto with how to get the ground truths.
fn headless_build_tests() -> Result<(), String> {
    println!("xtask test: the headless demo build's unit tests (no default features)");
    let mut cmd = cargo();
    cmd.args(["test", "--quiet", "--package", "lucent-demos", "--no-default-features", "--lib"]);
    status(cmd)
}

/// The quick suite ([`QUICK`]) on the first GPU backend present.
fn quick(extra: &[String]) -> Result<(), String> {
    let skip = std::env::var("LUCENT_SKIP_GPU").is_ok_and(|v| v == "1");
    let backend =
        if skip {
            None
        } else {
            let found = ["vulkan", "gl"].into_iter().find(|b| backend_present(b));
            Some(found.ok_or(
                "no GPU adapter on Vulkan or GL (see `cargo xtask test`); LUCENT_SKIP_GPU=1 runs the CPU tests",
            )?)
        };
    println!("xtask test --quick: unit, snapshot and one GPU test per crate, on {}", backend.unwrap_or("no GPU"));
    let start = std::time::Instant::now();
    let mut failed = Vec::new();
    for (package, targets, filter) in QUICK {
        let mut cmd = cargo();
        cmd.args(["test", "--quiet", "--package", package]).args(*targets).args(extra);
        if !filter.is_empty() {
            cmd.args(["--", filter]);
        }
        if let Some(b) = backend {
            cmd.env("WGPU_BACKEND", b);
        }
        if let Err(e) = status(cmd) {
            failed.push(e);
        }
    }
    let crates = QUICK.iter().map(|q| q.0).collect::<std::collections::BTreeSet<_>>().len();
    println!("xtask test --quick: {} runs over {crates} crates in {:.0} s", QUICK.len(), start.elapsed().as_secs_f64());
    if failed.is_empty() { Ok(()) } else { Err(failed.join("\n")) }
}

fn bless() -> Result<(), String> {
    let mut cmd = cargo();
    // The goldens, the overlay's, and the README's picture of the window
    // (docs/overlay.png, taken by the live-error window test under Xvfb).
    cmd.args(["test", "--package", "lucent-demos", "--test", "golden*", "--test", "stability*", "--test", "overlay"])
        .args(["--test", "window"])
        .env("LUCENT_BLESS", "1");
    status(cmd)?;
    println!(
        "xtask bless: references rewritten under demos/tests/golden/. Look at every changed image (git status) before committing it."
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("demo") => match demo(&args[1..]) {
            Ok(code) => return code,
            Err(e) => Err(e),
        },
        Some("list") => {
            list();
            Ok(())
        }
        Some("test") => test(&args[1..]),
        Some("bless") => bless(),
        Some("chart") => {
            let mut cmd = cargo();
            cmd.args(["run", "--quiet", "--package", "lucent-charts", "--bin", "lucent-chart", "--"]).args(&args[1..]);
            status(cmd)
        }
        Some("assets") => {
            let mut cmd = cargo();
            cmd.args(["run", "--quiet", "--package", "lucent-scene", "--example", "make_assets", "--", "assets"]);
            status(cmd)
        }
        Some("bench") => {
            let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask sits in the workspace");
            bench::run(root, &args[1..], catalog().iter().map(|e| e.name.to_string()).collect(), cargo())
        }
        Some("report") => {
            let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask sits in the workspace");
            report::run(root, &args[1..], cargo)
        }
        Some("fuzz") => {
            let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask sits in the workspace");
            fuzz::run(root, &args[1..], cargo)
        }
        Some("adapters") => {
            let mut cmd = cargo();
            cmd.args(["run", "--quiet", "--package", "lucent-gpu", "--example", "adapters", "--"]).args(&args[1..]);
            status(cmd)
        }
        None | Some("help" | "--help" | "-h") => {
            print!("{HELP}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command {other:?}\n\n{HELP}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::wants_gltf;

    /// ARCHITECTURE.md is a map, kept to the 15,000 characters the
    /// project's layout guide allows; detail goes to docs/internals.md.
    #[test]
    fn the_architecture_file_stays_within_its_length() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../ARCHITECTURE.md");
        let text = std::fs::read_to_string(&path).expect("ARCHITECTURE.md at the workspace root");
        let n = text.chars().count();
        assert!(
            n <= 15_000,
            "ARCHITECTURE.md has {n} characters; keep it at most 15,000 (move detail to docs/internals.md)"
        );
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    /// A glTF model, however it is given, builds the glTF reader; an OBJ
    /// model or none does not, so a first image skips it.
    #[test]
    fn a_gltf_model_in_any_spelling_asks_for_the_gltf_reader() {
        for given in [
            &["--model", "Duck.gltf", "--out", "d.png"][..],
            &["--model", "../models/BOX.GLB"],
            &["--set", "model=a/b.gltf"],
            &["--set=model=b.glb"],
            &["--replay", "hwshadowmap-1.png"],
        ] {
            assert!(wants_gltf(&args(given)), "{given:?}");
        }
        for given in [
            &["--out", "d.png"][..],
            &["--model", "bunny.obj", "--out", "gltf.png"],
            &["--set", "model=bunny.obj"],
            &["--environment", "sky.gltf.hdr"],
        ] {
            assert!(!wants_gltf(&args(given)), "{given:?}");
        }
    }
}
