//! Automatic quality (`--set quality=auto:ERR`): the pick is the cheapest
//! setting within the budget in a sweep measured on the scene, its error is
//! what the ground truth says, and a second run reads the cached sweep.

use lucent_demos::{
    Demo, HwShadowMap, Measured, QualitySpace, knobs_for, parse_quality, sweep_of, wrong_shadow_fractions,
};
use std::process::Command;

fn row(sets: &str, ms: f64, lo: f64, hi: f64, error: f64) -> Measured {
    Measured { sets: sets.split(' ').map(String::from).collect(), ms, lo, hi, error }
}

/// The choice is lucent-eval's rule on the measured rows (its own cases are
/// lucent-eval's `the_cheapest_within_a_budget_by_the_interval_rule`): a
/// setting that ties the cheapest on time with less error is taken.
#[test]
fn the_pick_is_lucent_evals_cheapest_on_the_front() {
    let rows = [
        row("q=1", 10.0, 9.0, 11.0, 0.05),
        row("q=2", 20.0, 19.0, 21.0, 0.01),
        row("q=3", 20.5, 18.5, 22.0, 0.004),
        row("q=4", 40.0, 39.0, 41.0, 0.001),
    ];
    let sweep = sweep_of(&rows);
    let pick = |budget| sweep.cheapest(budget).map(|c| (c.within, c.next_cheaper));
    assert_eq!(pick(0.1), Some((0, None)));
    assert_eq!(pick(0.02), Some((2, Some(0))), "q=2 ties with q=3, which has less error");
    assert_eq!(sweep.points[2].ms_interval, Some((18.5, 22.0)), "the rows' intervals are the sweep's");
    assert_eq!(pick(0.0001), None);
}

#[test]
fn a_grid_holds_every_combination_once_the_last_axis_fastest() {
    let grid = QualitySpace::grid(&[&["a=1", "a=2 c=0"], &["b=x", "", "b=z"]], "e");
    let lines: Vec<String> = grid.candidates.iter().map(|c| c.join(" ")).collect();
    assert_eq!(lines, ["a=1 b=x", "a=1", "a=1 b=z", "a=2 c=0 b=x", "a=2 c=0", "a=2 c=0 b=z"]);
    // The shadow demo's sweep: 2 biases x 4 sizes x 5 filters x msaa 1 and
    // 4, none twice, each a valid setting of its knobs.
    let space = HwShadowMap::quality_space(&knobs_for::<HwShadowMap>(&[]).unwrap()).unwrap();
    let distinct: std::collections::HashSet<_> = space.candidates.iter().collect();
    assert_eq!((space.candidates.len(), distinct.len()), (80, 80));
    for c in &space.candidates {
        knobs_for::<HwShadowMap>(c).unwrap();
    }
}

#[test]
fn quality_budgets_are_checked() {
    assert_eq!(parse_quality("auto:0.005").unwrap(), 0.005);
    for bad in ["auto:", "auto:-1", "auto:0", "auto:nan", "best", "0.005"] {
        let e = parse_quality(bad).unwrap_err().to_string();
        assert!(e.contains("expected auto:ERR"), "{bad}: {e}");
    }
}

fn run(cache: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hwshadowmap"))
        .env("LUCENT_CACHE_DIR", cache)
        .args(["--size", "256x256"])
        .args(args)
        .output()
        .unwrap()
}

/// The sweep a run printed that it wrote or read.
fn printed_sweep(stdout: &str) -> (std::path::PathBuf, Vec<Measured>) {
    let path = stdout.lines().find_map(|l| l.split(" written to ").nth(1).or(l.split(" read from ").nth(1))).unwrap();
    let path = std::path::PathBuf::from(path.trim());
    let text = std::fs::read_to_string(&path).unwrap();
    let rows = text
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let n = |i: usize| f[i].parse::<f64>().unwrap();
            row(f[0], n(1), n(2), n(3), n(4))
        })
        .collect();
    (path, rows)
}

fn chosen(stdout: &str) -> String {
    let line = stdout.lines().find(|l| l.contains(": chose ")).unwrap_or_else(|| panic!("no choice in {stdout}"));
    line.split(": chose ").nth(1).unwrap().split(':').next().unwrap().to_string()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_hwshadowmap_picks_the_cheapest_map_within_the_budget_and_caches_the_sweep() {
    let dir = std::env::temp_dir().join(format!("lucent-auto-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let png = dir.join("a.png");
    std::fs::create_dir_all(&dir).unwrap();
    let png = png.to_str().unwrap();

    let first = run(&dir, &["--set", "quality=auto:0.005", "--out", png]);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let out = String::from_utf8_lossy(&first.stdout).into_owned();
    assert!(out.contains("measured and written to"), "{out}");
    let (cache, rows) = printed_sweep(&out);
    assert_eq!(rows.len(), 80, "four map sizes by five filters by two bias schemes by msaa 1 and 4");
    let mut picked = Vec::new();
    for (budget, args) in [(0.005, None), (0.0008, Some("quality=auto:0.0008"))] {
        let text = match args {
            None => out.clone(),
            Some(q) => {
                let again = run(&dir, &["--set", q, "--out", png]);
                assert!(again.status.success(), "{}", String::from_utf8_lossy(&again.stderr));
                String::from_utf8_lossy(&again.stdout).into_owned()
            }
        };
        let label = chosen(&text);
        let c = rows.iter().find(|r| r.sets.join(" ") == label).unwrap_or_else(|| panic!("{label} not in the sweep"));
        assert!(c.error <= budget, "{label}: {} over {budget}", c.error);
        // The cheapest: the front's first within the budget, and no setting
        // within the budget is surely faster and at least as accurate.
        let sweep = sweep_of(&rows);
        let i = sweep.cheapest(budget).unwrap().within;
        assert_eq!(rows[i].sets, c.sets);
        assert!(sweep.pareto_front().contains(&i), "{label} is on the front");
        let faster = rows.iter().find(|r| r.error <= c.error && r.hi < c.lo);
        assert!(faster.is_none(), "{faster:?} is as accurate as {label} and surely faster");
        // Its error is the ground truth's: measured again, the same.
        let sets: Vec<String> = c.sets.clone();
        let knobs = knobs_for::<HwShadowMap>(&[]).unwrap();
        let ctx = lucent_gpu::GpuContext::headless(&lucent_gpu::AdapterRequest::from_env().unwrap()).unwrap();
        let candidate = knobs_for::<HwShadowMap>(&sets).unwrap();
        let again = wrong_shadow_fractions(&ctx, &knobs, &[candidate]).unwrap()[0];
        assert!((again - c.error).abs() < 1e-12, "{label}: {again} against the sweep's {}", c.error);
        eprintln!("budget {budget}: {label}, error {:.2e}, {:.1} ms [{:.1}, {:.1}]", c.error, c.ms, c.lo, c.hi);
        picked.push(c.error);
    }
    assert!(picked[1] <= picked[0], "a tighter budget never takes more error: {picked:?}");
    let bytes = std::fs::read(&cache).unwrap();
    let second = run(&dir, &["--set", "quality=auto:0.005", "--out", png]);
    let out2 = String::from_utf8_lossy(&second.stdout).into_owned();
    assert!(out2.contains(&format!("read from {}", cache.display())), "{out2}");
    assert_eq!(chosen(&out2), chosen(&out));
    assert_eq!(std::fs::read(&cache).unwrap(), bytes, "a cached sweep is not measured again");
    // A budget nothing meets says what to do.
    let none = run(&dir, &["--set", "quality=auto:1e-9", "--out", png]);
    assert_eq!(none.status.code(), Some(2));
    let err = String::from_utf8_lossy(&none.stderr);
    assert!(err.contains("no setting of hwshadowmap is within") && err.contains("raise the budget"), "{err}");
    // A demo without quality knobs refuses it.
    let shiny = Command::new(env!("CARGO_BIN_EXE_shiny")).args(["--set", "quality=auto:0.01", "--out", png]).output();
    let shiny = shiny.unwrap();
    assert_eq!(shiny.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&shiny.stderr).contains("has no automatic quality"));
    // The sweep said where it was as it went (plain lines off a terminal).
    let stderr = String::from_utf8_lossy(&first.stderr);
    assert!(
        stderr
            .lines()
            .any(|l| l.starts_with("hwshadowmap: the quality sweep: ") && l.contains(" of ") && l.contains("left")),
        "the sweep said where it was: {stderr}"
    );
    // A damaged cache (a row naming a knob hwshadowmap lacks) is measured
    // again, naming the file, instead of failing with "has no knob bogus".
    // The run is stopped once it says so: the sweep is tested above.
    let first_line = String::from_utf8_lossy(&bytes).lines().next().unwrap().to_string();
    std::fs::write(&cache, format!("{first_line}\nbogus=1\t1\t1\t1\t0.001\n")).unwrap();
    let mut again = Command::new(env!("CARGO_BIN_EXE_hwshadowmap"))
        .env("LUCENT_CACHE_DIR", &dir)
        .args(["--size", "256x256", "--set", "quality=auto:0.005", "--out", png])
        .stderr(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let err = std::io::BufReader::new(again.stderr.take().unwrap());
    let said = std::io::BufRead::lines(err).map_while(Result::ok).find(|l| l.contains("does not hold this sweep"));
    let _ = again.kill();
    let _ = again.wait();
    let said = said.expect("the damaged cache is named");
    assert!(said.contains(&cache.display().to_string()) && said.contains("measuring it again"), "{said}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A sweep that could not be cached says so, not "written to".
#[test]
fn an_uncached_sweep_is_not_said_to_be_written() {
    let m = Measured { sets: vec!["map_size=512".into()], ms: 1.0, lo: 0.9, hi: 1.1, error: 0.001 };
    let choice = lucent_demos::Choice {
        chosen: m.clone(),
        next_cheaper: None,
        sweep: vec![m],
        cached: false,
        cache: "/proc/lucent/hwshadowmap.tsv".into(),
        not_cached: Some("cannot create /proc/lucent: No such file or directory (os error 2)".into()),
    };
    let said = choice.describe("hwshadowmap", 0.005, "wrong-shadow fraction");
    assert!(!said.contains("written to") && said.contains("could not be cached in /proc/lucent"), "{said}");
}
