//! `cargo xtask bench`: demo frame times measured so that they rank.
//!
//! One run of a demo per setting ranks nothing on a shared machine: a
//! software rasteriser's frame time drifts by tens of percent with the load.
//! So every configuration (demo, size, backend, and the build when a
//! baseline is given) is run once per round, round-robin, for many rounds,
//! and each is summarised by the median of its rounds with a 95% interval.
//! Comparisons are ratios taken within a round (the two builds, or the two
//! backends, ran seconds apart) and summarised the same way, so slow drift of
//! the machine cancels out.

use std::path::{Path, PathBuf};
use std::process::Command;

const USAGE: &str = "\
usage: cargo xtask bench [--demos a,b,..] [--sizes 512,1024] [--backends vulkan,gl]
                         [--rounds N] [--frames N] [--against DIR]

  Runs each demo headless (--frames N --size S --backend B --bare) once per round, round-robin
  over every configuration, and prints the median frame time of each with a 95% interval over
  the rounds, each demo's frame time over the sum of its passes' GPU times (the overhead
  around its passes), its frame time over its counted work done bare (the same shader
  invocations, arithmetic and fetches as full-screen passes, timed after each frame: the
  overhead against the limit), and the GL/Vulkan ratio per demo and size.
  --against DIR  also runs the demo binaries in DIR (built from another commit, e.g.
                 `git worktree add ../old <rev>` and `cargo build -p lucent-demos --bins`
                 there) in the same rounds, and prints baseline/current ratios.
  Writes target/bench/frames.csv.

usage: cargo xtask bench --overlay [--demos a,b,..] [--sizes 512] [--backends vulkan,gl] [--rounds N] [--frames N]

  What the window's overlay and its live error cost: each demo in a window (on DISPLAY, or on an
  Xvfb of its own) for N frames without the overlay, with it, and with it and the live error
  tracing the view's ground truth, round-robin; prints each one's median frame time with a 95%
  interval, the ratios to the bare window paired by round, and the overlay's egui pass (run only
  when the panel changes) amortised over the frames.";

struct Options {
    demos: Vec<String>,
    sizes: Vec<u32>,
    backends: Vec<String>,
    rounds: usize,
    frames: u32,
    against: Option<PathBuf>,
}

fn list(v: &str) -> Vec<String> {
    v.split(',').map(str::trim).filter(|s| !s.is_empty()).map(String::from).collect()
}

fn parse(args: &[String], all_demos: Vec<String>) -> Result<Options, String> {
    let mut o = Options {
        demos: all_demos,
        sizes: vec![512, 1024],
        backends: vec!["vulkan".into(), "gl".into()],
        rounds: 7,
        frames: 12,
        against: None,
    };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value\n\n{USAGE}"));
        match flag.as_str() {
            "--demos" => o.demos = list(value()?),
            "--sizes" => {
                o.sizes = list(value()?)
                    .iter()
                    .map(|s| s.parse().map_err(|_| format!("--sizes: {s:?} is not a whole number of pixels")))
                    .collect::<Result<_, _>>()?
            }
            "--backends" => o.backends = list(value()?),
            "--rounds" => {
                let v = value()?;
                o.rounds = v.parse().ok().filter(|&n| n >= 3).ok_or_else(|| {
                    format!("--rounds: {v:?} is not a count of 3 or more (an interval needs at least 3 rounds)")
                })?
            }
            "--frames" => {
                let v = value()?;
                o.frames = v.parse().ok().filter(|&n| n >= 2).ok_or_else(|| {
                    format!("--frames: {v:?} is not a count of 2 or more (the first frame is left out)")
                })?
            }
            "--against" => {
                let dir = PathBuf::from(value()?);
                if !dir.is_dir() {
                    return Err(format!("--against: {} is not a folder of demo binaries", dir.display()));
                }
                o.against = Some(dir);
            }
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown option {other:?}\n\n{USAGE}")),
        }
    }
    Ok(o)
}

/// The median and a distribution-free 95% interval for it: the order
/// statistics whose ranks a binomial(n, 1/2) puts 2.5% outside on each side
/// (for 7 rounds, the smallest and largest; coverage is at least 95% from 6
/// rounds on, and below that the interval is the range, which covers less).
pub fn median_interval(values: &[f64]) -> (f64, f64, f64) {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) };
    // P(X < k) for X ~ Binomial(n, 1/2), growing k until it passes 2.5%.
    let mut k = 0;
    let mut below = 0.0;
    let mut term = 0.5f64.powi(n as i32);
    while k < n / 2 {
        if below + term > 0.025 {
            break;
        }
        below += term;
        term *= (n - k) as f64 / (k + 1) as f64;
        k += 1;
    }
    let lo = k.saturating_sub(1);
    (median, v[lo], v[n - 1 - lo])
}

/// The frame-over-passes ratio above which a demo's overhead is to be
/// found and removed, or explained.
const OVERHEAD_LIMIT: f64 = 1.3;

struct Config {
    demo: String,
    size: u32,
    backend: String,
}

/// One run of a demo: its median frame time (wall, submit to idle), the
/// sum of its passes' median GPU times, where the adapter has timestamps,
/// and the median wall time of its counted work done bare.
struct Run {
    frame_ms: f64,
    passes_ms: Option<f64>,
    bare_ms: Option<f64>,
}

/// Reads a demo's `--frames` report: "frame: median X ms ..." and one
/// "PASS: median X ms GPU time ..." line per timed pass.
fn parse_run(stdout: &str) -> Option<Run> {
    let frame_ms = stdout.lines().find_map(|l| l.strip_prefix("frame: median ")?.split(' ').next()?.parse().ok())?;
    let passes: Vec<f64> = stdout
        .lines()
        // The demo's own passes; not their bare twins' lines ("bare NAME: ...").
        .filter(|l| l.contains(" ms GPU time") && !l.starts_with("bare "))
        .filter_map(|l| l.split(": median ").nth(1)?.split(' ').next()?.parse().ok())
        .collect();
    let passes_ms = (!passes.is_empty()).then(|| passes.iter().sum());
    let bare_ms = stdout.lines().find_map(|l| l.strip_prefix("bare: median ")?.split(' ').next()?.parse().ok());
    Some(Run { frame_ms, passes_ms, bare_ms })
}

fn run_demo(bin: &Path, c: &Config, frames: u32, out: &Path) -> Result<Run, String> {
    let size = format!("{0}x{0}", c.size);
    let output = crate::with_mesa_runtime(Command::new(bin))
        .args(["--frames", &frames.to_string(), "--bare", "--size", &size, "--backend", &c.backend, "--out"])
        .arg(out)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    if !output.status.success() {
        return Err(format!(
            "{} --size {size} --backend {} failed:\n{}{}",
            bin.display(),
            c.backend,
            stdout,
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    parse_run(&stdout).ok_or_else(|| format!("{} printed no frame time:\n{stdout}", bin.display()))
}

fn show(v: &[f64]) -> String {
    let (m, lo, hi) = median_interval(v);
    format!("{m:8.2} [{lo:.2}, {hi:.2}]")
}

fn ratios(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x / y).collect()
}

/// Runs the bench; `root` is the workspace, `demos` the catalog's names.
pub fn run(root: &Path, args: &[String], demos: Vec<String>, cargo: Command) -> Result<(), String> {
    if args.first().is_some_and(|a| a == "--overlay") {
        return overlay(root, &args[1..], demos, cargo);
    }
    let o = parse(args, demos)?;
    let mut build = cargo;
    build.args(["build", "--quiet", "--package", "lucent-demos", "--bins"]);
    crate::status(build)?;
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let mut builds = vec![("current", target.join("debug"))];
    if let Some(dir) = &o.against {
        builds.insert(0, ("baseline", dir.clone()));
    }
    let out_dir = target.join("bench");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let image = out_dir.join("frame.png");
    let configs: Vec<Config> = o
        .demos
        .iter()
        .flat_map(|d| o.sizes.iter().map(move |&s| (d, s)))
        .flat_map(|(d, s)| o.backends.iter().map(move |b| Config { demo: d.clone(), size: s, backend: b.clone() }))
        .collect();
    // times[config][build] = one median frame time per round; over[config]
    // = the current build's frame time over its passes' GPU time, per round.
    let mut times = vec![vec![Vec::new(); builds.len()]; configs.len()];
    let mut over: Vec<Vec<f64>> = vec![Vec::new(); configs.len()];
    // over_bare[config] = the current build's frame time over its bare twin's, per round.
    let mut over_bare: Vec<Vec<f64>> = vec![Vec::new(); configs.len()];
    for round in 0..o.rounds {
        eprintln!("xtask bench: round {} of {}", round + 1, o.rounds);
        for (ci, c) in configs.iter().enumerate() {
            // Alternate which build goes first, so neither always runs on a
            // machine the other has just warmed.
            let order: Vec<usize> =
                if round % 2 == 0 { (0..builds.len()).collect() } else { (0..builds.len()).rev().collect() };
            for bi in order {
                let bin = builds[bi].1.join(&c.demo);
                let run = run_demo(&bin, c, o.frames, &image)?;
                times[ci][bi].push(run.frame_ms);
                if bi == builds.len() - 1 {
                    if let Some(passes) = run.passes_ms.filter(|&p| p > 0.0) {
                        over[ci].push(run.frame_ms / passes);
                    }
                    if let Some(bare) = run.bare_ms.filter(|&b| b > 0.0) {
                        over_bare[ci].push(run.frame_ms / bare);
                    }
                }
            }
        }
    }
    let mut csv = String::from("demo,size,backend,build,round,frame_ms,frame_over_passes,frame_over_bare\n");
    println!(
        "frame time, ms: median over {} rounds [95% interval], each round the median of {} frames after the first",
        o.rounds,
        o.frames - 1
    );
    for (ci, c) in configs.iter().enumerate() {
        let mut line = format!("{:<18} {:>4} {:<6}", c.demo, c.size, c.backend);
        for (bi, (name, _)) in builds.iter().enumerate() {
            line += &format!("  {name} {}", show(&times[ci][bi]));
            for (r, t) in times[ci][bi].iter().enumerate() {
                let current = bi == builds.len() - 1;
                let ratio = |v: &[f64]| if current { v.get(r).map(|v| format!("{v:.4}")) } else { None };
                csv += &format!(
                    "{},{},{},{name},{r},{t:.4},{},{}\n",
                    c.demo,
                    c.size,
                    c.backend,
                    ratio(&over[ci]).unwrap_or_default(),
                    ratio(&over_bare[ci]).unwrap_or_default()
                );
            }
        }
        if builds.len() == 2 {
            line += &format!("  baseline/current {}", show(&ratios(&times[ci][0], &times[ci][1])));
        }
        println!("{line}");
    }
    println!(
        "frame over its passes: the wall time from submit to idle over the sum of the passes' GPU times \
         (timestamps), paired by round; 1 is a frame that costs only its passes, and what is above 1 is \
         the work around them (uniform writes, encoding, submission, readback); above {OVERHEAD_LIMIT} is \
         flagged"
    );
    for (ci, c) in configs.iter().enumerate() {
        if over[ci].len() < 3 {
            println!("{:<18} {:>4} {:<6}  no GPU timestamps for its passes", c.demo, c.size, c.backend);
            continue;
        }
        let (m, _, _) = median_interval(&over[ci]);
        let flag = if m > OVERHEAD_LIMIT { "  above the limit" } else { "" };
        println!("{:<18} {:>4} {:<6}  {}{flag}", c.demo, c.size, c.backend, show(&over[ci]));
    }
    println!(
        "frame over its counted work done bare: the frame's wall time over that of full-screen passes \
         executing the same shader invocations, arithmetic and fetches (lucent_gpu::BareFrame), paired \
         by round; what is above 1 is what the counts leave out (vertex work, rasterising, targets, \
         copies, submissions); above {OVERHEAD_LIMIT} is flagged"
    );
    for (ci, c) in configs.iter().enumerate() {
        if over_bare[ci].len() < 3 {
            println!("{:<18} {:>4} {:<6}  no bare time", c.demo, c.size, c.backend);
            continue;
        }
        let (m, _, _) = median_interval(&over_bare[ci]);
        let flag = if m > OVERHEAD_LIMIT { "  above the limit" } else { "" };
        println!("{:<18} {:>4} {:<6}  {}{flag}", c.demo, c.size, c.backend, show(&over_bare[ci]));
    }
    if let (Some(vk), Some(gl)) =
        (o.backends.iter().position(|b| b == "vulkan"), o.backends.iter().position(|b| b == "gl"))
    {
        let current = builds.len() - 1;
        println!("GL/Vulkan frame-time ratio of the current build (above 1: Vulkan is faster), paired by round:");
        for (ci, c) in configs.iter().enumerate().filter(|(_, c)| c.backend == o.backends[vk]) {
            let gl_ci = ci - vk + gl;
            let r = ratios(&times[gl_ci][current], &times[ci][current]);
            println!("{:<18} {:>4}  {}", c.demo, c.size, show(&r));
        }
    }
    let csv_path = write_rounds(&out_dir, &csv)?;
    println!("xtask bench: every round in {}", csv_path.display());
    Ok(())
}

/// One window run's figures: the frame's median, and the egui pass's median
/// and the frames it ran in.
struct WindowRun {
    frame_ms: f64,
    ui: Option<(f64, usize, usize)>,
}

fn parse_window(stdout: &str) -> Option<WindowRun> {
    let frame_ms = stdout.lines().find_map(|l| l.strip_prefix("frame: median ")?.split(' ').next()?.parse().ok())?;
    // "overlay ui: ran in K of N frames (...), median X ms GPU time"
    let ui = stdout.lines().find_map(|l| {
        let rest = l.strip_prefix("overlay ui: ran in ")?;
        let mut words = rest.split(' ');
        let k: usize = words.next()?.parse().ok()?;
        let n: usize = words.nth(1)?.parse().ok()?;
        let ms: f64 = rest.split("median ").nth(1)?.split(' ').next()?.parse().ok()?;
        Some((ms, k, n))
    });
    Some(WindowRun { frame_ms, ui })
}

/// An X display for the windows: `DISPLAY`, or an Xvfb started here.
struct Screen {
    name: String,
    server: Option<std::process::Child>,
}

impl Screen {
    fn open() -> Result<Self, String> {
        if let Some(d) = std::env::var_os("DISPLAY") {
            return Ok(Self { name: d.to_string_lossy().into_owned(), server: None });
        }
        // Xvfb picks a free number and says which once it takes connections
        // (`-displayfd`); with its abstract socket as well as the file, no
        // two servers ever share one.
        let mut server = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .map_err(|e| format!("no DISPLAY and cannot start Xvfb ({e}); apt-get install xvfb"))?;
        let mut said = String::new();
        if let Some(out) = server.stdout.take() {
            let _ = std::io::BufRead::read_line(&mut std::io::BufReader::new(out), &mut said);
        }
        let Ok(number) = said.trim().parse::<u32>() else {
            let _ = server.kill();
            return Err(format!("Xvfb did not say which display it took (it said {said:?})"));
        };
        let name = format!(":{number}");
        Ok(Self { name, server: Some(server) })
    }
}

impl Drop for Screen {
    fn drop(&mut self) {
        if let Some(s) = &mut self.server {
            let _ = Command::new("kill").args(["-TERM", &s.id().to_string()]).status();
            let _ = s.wait();
        }
    }
}

/// `cargo xtask bench --overlay`.
fn overlay(root: &Path, args: &[String], demos: Vec<String>, cargo: Command) -> Result<(), String> {
    let mut o = parse(args, demos)?;
    if !args.iter().any(|a| a == "--sizes") {
        o.sizes = vec![512];
    }
    if !args.iter().any(|a| a == "--frames") {
        o.frames = 40;
    }
    let mut build = cargo;
    build.args(["build", "--quiet", "--package", "lucent-demos", "--bins"]);
    crate::status(build)?;
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let screen = Screen::open()?;
    const VARIANTS: [(&str, &[&str]); 3] =
        [("bare", &["--no-overlay"]), ("overlay", &[]), ("overlay + truth", &["--truth"])];
    let configs: Vec<Config> = o
        .demos
        .iter()
        .flat_map(|d| o.sizes.iter().map(move |&s| (d, s)))
        .flat_map(|(d, s)| o.backends.iter().map(move |b| Config { demo: d.clone(), size: s, backend: b.clone() }))
        .collect();
    // frames[config][variant] per round; ui[config] the overlay's amortised egui pass per round.
    let mut frames = vec![vec![Vec::new(); VARIANTS.len()]; configs.len()];
    let mut ui = vec![Vec::new(); configs.len()];
    for round in 0..o.rounds {
        eprintln!("xtask bench --overlay: round {} of {}", round + 1, o.rounds);
        for (ci, c) in configs.iter().enumerate() {
            let size = format!("{0}x{0}", c.size);
            for k in 0..VARIANTS.len() {
                let vi = (k + round) % VARIANTS.len();
                let bin = target.join("debug").join(&c.demo);
                let out = crate::with_mesa_runtime(Command::new(&bin))
                    .args(["--window", "--frames", &o.frames.to_string(), "--size", &size, "--backend", &c.backend])
                    .args(VARIANTS[vi].1)
                    .env("DISPLAY", &screen.name)
                    .output()
                    .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
                let stdout = String::from_utf8_lossy(&out.stdout);
                if !out.status.success() {
                    return Err(format!("{} failed:\n{stdout}{}", bin.display(), String::from_utf8_lossy(&out.stderr)));
                }
                let run =
                    parse_window(&stdout).ok_or_else(|| format!("{} printed no frame time:\n{stdout}", c.demo))?;
                frames[ci][vi].push(run.frame_ms);
                if let (1, Some((ms, k, n))) = (vi, run.ui) {
                    ui[ci].push(ms * k as f64 / n.max(1) as f64);
                }
            }
        }
    }
    println!(
        "window frame time, ms: median over {} rounds [95% interval], each round the median of {} frames after the first",
        o.rounds,
        o.frames - 1
    );
    for (ci, c) in configs.iter().enumerate() {
        let mut line = format!("{:<18} {:>4} {:<6}", c.demo, c.size, c.backend);
        for (vi, (name, _)) in VARIANTS.iter().enumerate() {
            line += &format!("  {name} {}", show(&frames[ci][vi]));
        }
        println!("{line}");
        let over = ratios(&frames[ci][1], &frames[ci][0]);
        let truth = ratios(&frames[ci][2], &frames[ci][0]);
        let amortised = if ui[ci].len() >= 3 { show(&ui[ci]) } else { "n/a".into() };
        println!(
            "{:<30}  overlay/bare {}  (overlay + truth)/bare {}  egui pass amortised over the frames {amortised} ms",
            "",
            show(&over),
            show(&truth)
        );
    }
    Ok(())
}

/// Writes `out_dir/frames.csv`, whole or not at all.
fn write_rounds(out_dir: &Path, csv: &str) -> Result<PathBuf, String> {
    let path = out_dir.join("frames.csv");
    lucent_file::write_atomically(&path, |w| std::io::Write::write_all(w, csv.as_bytes()))
        .map_err(|e| e.to_string())?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::{median_interval, parse_run, write_rounds};

    /// The rounds' CSV under a full device, a file-size limit and a kill
    /// part-way: the old file whole, every failure said naming it.
    #[test]
    fn the_rounds_are_never_lost() {
        lucent_file::faults::assert_writer_keeps_files(
            "bench::tests::the_rounds_are_never_lost",
            "frames.csv",
            |path, v| {
                let rows: String =
                    (0..50 + 50 * v as usize).map(|r| format!("shiny,64,gl,current,{r},1.0,,\n")).collect();
                write_rounds(path.parent().unwrap(), &format!("demo,size,backend,build,round,frame_ms\n{rows}"))
            },
        );
    }

    #[test]
    fn a_report_gives_the_frame_and_the_sum_of_its_passes() {
        let out = "shiny: wrote a.png\nshadow map: median 1.5 ms GPU time (timestamp queries) over 3 frames\n\
                   eye: median 2.5 ms GPU time (timestamp queries) over 3 frames\n\
                   frame: median 5.0 ms wall time from submit to idle over 3 frames\n";
        let r = parse_run(out).unwrap();
        assert_eq!((r.frame_ms, r.passes_ms, r.bare_ms), (5.0, Some(4.0), None));
        let with_bare = format!(
            "{out}bare: median 2.5 ms wall time for the frame's counted work done bare\n\
             bare eye: median 2.0 ms GPU time for its counted work\n"
        );
        let r = parse_run(&with_bare).unwrap();
        assert_eq!((r.bare_ms, r.passes_ms), (Some(2.5), Some(4.0)), "a twin's time is not a pass's");
        let bare = parse_run("eye: no GPU timestamps on this adapter\nframe: median 3.0 ms wall time\n").unwrap();
        assert_eq!((bare.frame_ms, bare.passes_ms), (3.0, None));
        assert!(parse_run("nothing").is_none());
    }

    #[test]
    fn the_interval_is_the_binomial_order_statistics() {
        // n = 7: P(X <= 0) = 1/128 < 2.5% but P(X <= 1) = 8/128 > 2.5%, so the
        // extremes; n = 20: ranks 6 and 15 (P(X <= 5) = 2.07%).
        let seven = [5.0, 1.0, 4.0, 2.0, 7.0, 3.0, 6.0];
        assert_eq!(median_interval(&seven), (4.0, 1.0, 7.0));
        let twenty: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(median_interval(&twenty), (10.5, 6.0, 15.0));
        let three = [3.0, 1.0, 2.0];
        assert_eq!(median_interval(&three), (2.0, 1.0, 3.0));
    }
}
