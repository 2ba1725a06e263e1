//! The command line, the knobs and the catalog (CPU only: every error here
//! is reported before a GPU is touched).

use lucent_demos::{
    CATALOG, Demo, DemoError, Diffuse, KeyLight, Options, ProjectorKnobs, Shiny, ShinyKnobs, knobs_for,
};
use std::path::Path;
use std::process::Command;

fn parse(args: &[&str]) -> Result<Options, DemoError> {
    Options::parse(args.iter().map(|s| s.to_string()))
}

#[test]
fn options_parse() {
    let o = parse(&[
        "--out",
        "x.png",
        "--size",
        "320x200",
        "--frames=30",
        "--backend",
        "gl",
        "--set",
        "exponent=8",
        "--set=ambient=0.1",
    ])
    .unwrap();
    assert_eq!(o.out.as_deref(), Some(std::path::Path::new("x.png")));
    assert_eq!(o.size, (320, 200));
    assert_eq!(o.frames, 30);
    assert_eq!(o.backend.as_deref(), Some("gl"));
    assert_eq!(o.sets, ["exponent=8", "ambient=0.1"]);
}

#[test]
fn bad_command_lines_are_explained() {
    let cases: &[&[&str]] = &[
        &["--size", "big"],
        &["--size", "0x10"],
        &["--frames", "0"],
        &["--frames", "4294967295"],
        &["--frames", "100001"],
        &["--out"],
        &["--window", "--out", "a.png"],
        &["--bare", "--out", "a.png"],
        &["--bogus"],
    ];
    let msgs: Vec<String> = cases.iter().map(|c| format!("{c:?} -> {}", parse(c).unwrap_err())).collect();
    insta::assert_snapshot!(msgs.join("\n"));
}

#[test]
fn bad_knobs_name_the_valid_choices() {
    let cases: &[&str] = &[
        "nope=1",
        "exponent=-1",
        "exponent=abc",
        "light=spot",
        "lights=9",
        "color=1,2",
        "specular=0.1,0.2,x",
        "exponent",
    ];
    let msgs: Vec<String> =
        cases.iter().map(|c| format!("{c} -> {}", knobs_for::<Shiny>(&[c.to_string()]).unwrap_err())).collect();
    insta::assert_snapshot!(msgs.join("\n"));
}

#[test]
fn knob_tables() {
    let d = knobs_for::<Diffuse>(&[]).unwrap();
    let s = knobs_for::<Shiny>(&[]).unwrap();
    insta::assert_snapshot!(format!("{d}\n{s}"));
}

#[test]
fn knob_keys_step_within_range() {
    let mut k = knobs_for::<Shiny>(&["exponent=508".to_string()]).unwrap();
    let i = k.specs().iter().position(|s| s.name == "exponent").unwrap();
    k.nudge(i, 1);
    let read = |k: &lucent_demos::Knobs| k.typed::<ShinyKnobs>();
    assert_eq!(read(&k).exponent, 512.0, "clamped at the top of the range");
    let l = k.specs().iter().position(|s| s.name == "light").unwrap();
    k.nudge(l, 1);
    assert_eq!(read(&k).rig.light, KeyLight::Directional);
    k.nudge(l, 1);
    assert_eq!(read(&k).rig.light, KeyLight::Point, "choices wrap around");
    k.reset();
    assert_eq!(read(&k).exponent, 64.0);
}

fn catalog_names() -> Vec<String> {
    CATALOG.lines().filter(|l| !l.trim().is_empty()).map(|l| l.split('\t').next().unwrap().to_string()).collect()
}

#[test]
fn the_catalog_lists_every_demo_binary() {
    let mut bins: Vec<String> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/src/bin"))
        .unwrap()
        .map(|e| e.unwrap().path().file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    bins.sort();
    let mut names = catalog_names();
    names.sort();
    assert_eq!(bins, names);
    for line in CATALOG.lines().filter(|l| !l.trim().is_empty()) {
        assert_eq!(line.split('\t').count(), 3, "catalog line {line:?} needs name, alias and description");
    }
    assert_eq!(Diffuse::NAME, "diffuse");
    assert_eq!(Shiny::NAME, "shiny");
}

#[test]
fn the_readme_demo_table_lists_every_demo() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md")).unwrap();
    for name in catalog_names() {
        assert!(readme.contains(&format!("| `{name}` |")), "README.md has no demo table row for {name}");
    }
}

#[test]
fn the_binary_reports_bad_input_with_status_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_shiny")).args(["--set", "exponent=-3"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("knob exponent does not take \"-3\"") && err.contains("0..=512"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let out = Command::new(env!("CARGO_BIN_EXE_diffuse")).arg("--knobs").output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("light_azimuth"));
}

#[test]
fn the_output_is_checked_before_anything_is_rendered() {
    let e = parse(&["--out", "x.jpg"]).unwrap_err().to_string();
    assert!(e.contains("--out x.jpg") && e.contains("PNG images only"), "{e}");
    let o = parse(&["--out", "/nonexistent-lucent-folder/x.png"]).unwrap();
    let e = o.check_output("diffuse").unwrap_err().to_string();
    assert!(e.contains("/nonexistent-lucent-folder does not exist"), "{e}");
    let dir = std::env::temp_dir().join(format!("lucent-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let o = parse(&["--out", dir.join("ok.PNG").to_str().unwrap()]).unwrap();
    assert_eq!(o.check_output("diffuse").unwrap(), dir.join("ok.PNG"));
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "the write check leaves nothing behind");
    // A file where the folder should be is said as that, not as missing.
    std::fs::write(dir.join("a-file"), b"").unwrap();
    let o = parse(&["--out", dir.join("a-file/x.png").to_str().unwrap()]).unwrap();
    let e = o.check_output("diffuse").unwrap_err().to_string();
    assert!(e.contains("a-file is a file, not a folder"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
    // The binary says so with status 2, and no GPU is needed to find out.
    let out = Command::new(env!("CARGO_BIN_EXE_diffuse"))
        .args(["--out", "/nonexistent-lucent-folder/x.png"])
        .env("WGPU_BACKEND", "metal")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("does not exist") && !err.contains("adapter"), "{err}");
}

#[test]
fn knob_steps_stay_on_their_grid() {
    let mut k = knobs_for::<lucent_demos::ProjectorDemo>(&[]).unwrap();
    let i = k.specs().iter().position(|s| s.name == "blend").unwrap();
    for _ in 0..5 {
        k.nudge(i, 1);
    }
    let blend = |k: &lucent_demos::Knobs| k.typed::<ProjectorKnobs>().blend;
    assert_eq!(blend(&k), 1.0, "clamped at the top");
    for _ in 0..7 {
        k.nudge(i, -1);
    }
    assert_eq!(blend(&k), 0.3, "seven steps of 0.1 down from 1, exactly");
    for _ in 0..3 {
        k.nudge(i, -1);
    }
    assert_eq!(blend(&k), 0.0, "exactly 0, not 6.9e-17");
}

/// What the overlay's widgets write: checked against the knob table like
/// `--set`, and every knob's assignment reads back as the same knobs.
#[test]
fn widget_values_are_checked_and_assignments_read_back() {
    use lucent_demos::KnobValue;
    let mut k = knobs_for::<Shiny>(&[]).unwrap();
    let exponent = k.position("exponent").unwrap();
    let light = k.position("light").unwrap();
    let specular = k.position("specular").unwrap();
    k.put(exponent, KnobValue::Float(100.5)).unwrap();
    k.put(light, KnobValue::Choice(1)).unwrap();
    k.put(specular, KnobValue::Color([0.1, 0.2, 0.30000000000000004])).unwrap();
    let refused = [
        (exponent, KnobValue::Float(513.0)),
        (exponent, KnobValue::Float(f64::NAN)),
        (exponent, KnobValue::Bool(true)),
        (light, KnobValue::Choice(2)),
        (specular, KnobValue::Color([0.5, 1.5, 0.5])),
        (99, KnobValue::Float(1.0)),
    ];
    let msgs: Vec<String> =
        refused.iter().map(|(i, v)| format!("{i} {v:?} -> {}", k.put(*i, *v).unwrap_err())).collect();
    insta::assert_snapshot!(msgs.join("\n"));
    let sets = k.assignments();
    assert_eq!(sets, ["light=directional", "exponent=100.5", "specular=0.1,0.2,0.30000000000000004"]);
    assert_eq!(knobs_for::<Shiny>(&sets).unwrap(), k, "the assignments give the same knobs back");
    // A float slider's value is put on its knob's grid.
    assert_eq!(k.specs()[exponent].on_grid(100.7), 104.0, "steps of 8 from 0");
}

#[test]
fn replay_and_window_options_parse() {
    let o = parse(&["--replay", "shot.png", "--set", "filter=pcf5", "--out", "r.png"]).unwrap();
    assert_eq!(o.replay.as_deref(), Some(std::path::Path::new("shot.png")));
    let o = parse(&["--window", "--no-overlay", "--shots", "/tmp"]).unwrap();
    assert!(o.no_overlay && o.shots.is_some());
    for bad in [&["--replay", "a.png", "--size", "64x64"][..], &["--replay", "a.png", "--window"]] {
        let e = parse(bad).unwrap_err().to_string();
        assert!(e.contains("--replay renders headless at the screenshot's size"), "{e}");
    }
}

/// `--help` says which demos take `--model` and `--environment`, and each
/// demo's own answer is what its knobs say.
#[test]
fn help_says_which_demos_take_a_model_and_a_sky() {
    let folder = std::path::Path::new(env!("CARGO_BIN_EXE_diffuse")).parent().unwrap().to_path_buf();
    let mut takes = Vec::new();
    for name in catalog_names() {
        let help = Command::new(folder.join(&name)).arg("--help").output().unwrap();
        let help = String::from_utf8_lossy(&help.stdout).into_owned();
        let knobs = Command::new(folder.join(&name)).arg("--knobs").output().unwrap();
        let knobs = String::from_utf8_lossy(&knobs.stdout).into_owned();
        for knob in ["model", "environment"] {
            let listed = knobs.lines().any(|l| l.trim_start().starts_with(&format!("{knob} ")));
            let says = help.matches(&format!("{name} takes it")).count()
                + help.matches(&format!("{name} does not take it")).count();
            assert_eq!(says, 2, "{name} --help says for both options whether it takes them:\n{help}");
            if listed {
                takes.push(format!("{name} {knob}"));
            }
        }
        let model_says = help.split("--model FILE").nth(1).unwrap().split("--environment").next().unwrap().to_string();
        let has_model = knobs.lines().any(|l| l.trim_start().starts_with("model "));
        assert_eq!(model_says.contains(&format!("{name} takes it")), has_model, "{name}: --help and --knobs agree");
    }
    insta::assert_snapshot!(takes.join("\n"));
    let out = Command::new(folder.join("texture")).args(["--model", "a.obj"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("demo texture does not take --model"));
}

/// `--backend` overrides `WGPU_BACKEND`, as `--help` says, even when the
/// variable holds a name no backend has; without the option, the bad
/// variable is an error that names it.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_backend_option_beats_a_bad_variable_and_a_bad_variable_is_named() {
    let dir = std::env::temp_dir().join(format!("lucent-cli-backend-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let backend = std::env::var("WGPU_BACKEND").unwrap_or_else(|_| "vulkan".into());
    let out = Command::new(env!("CARGO_BIN_EXE_diffuse"))
        .args(["--backend", &backend, "--size", "16x16", "--out"])
        .arg(dir.join("d.png"))
        .env("WGPU_BACKEND", "bogus")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = Command::new(env!("CARGO_BIN_EXE_diffuse"))
        .args(["--size", "16x16", "--out"])
        .arg(dir.join("e.png"))
        .env("WGPU_BACKEND", "bogus")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("unknown backend \"bogus\" in WGPU_BACKEND"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// No adapter on the backend asked for: the advice is about other
/// backends and drivers, never to use the backend that was just tried.
#[test]
fn no_adapter_advice_never_names_the_backend_tried() {
    let out = Command::new(env!("CARGO_BIN_EXE_diffuse"))
        .args(["--backend", "metal", "--size", "16x16", "--out", "/tmp/lucent-never-written.png"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no GPU adapter found") && err.contains("--backend vulkan"), "{err}");
    assert!(!err.contains("--backend metal"), "{err}");
}

/// `--window` where no display answers: status 2 and winit's reason
/// without winit's source path, naming the display it tried.
#[test]
fn a_window_without_a_display_says_so_plainly() {
    for display in [None, Some(":77")] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_diffuse"));
        cmd.arg("--window").env_remove("WAYLAND_DISPLAY").env_remove("DISPLAY");
        if let Some(d) = display {
            cmd.env("DISPLAY", d);
        }
        let out = cmd.output().unwrap();
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("cannot open a window") && err.contains("--out FILE.png"), "{err}");
        assert!(!err.contains(".rs:") && !err.contains(".;"), "no source path, no stray full stop: {err}");
        if display.is_some() {
            assert!(err.contains("DISPLAY=:77"), "{err}");
        }
    }
}

/// `--shader` is read once with a bound, before a device is opened:
/// `/dev/zero` is cut at 1 MB (it filled memory), bytes that are not UTF-8
/// are named as such.
#[test]
fn a_shader_file_is_bounded_and_checked_before_rendering() {
    let bad = std::env::temp_dir().join(format!("lucent-cli-bad-{}.wgsl", std::process::id()));
    std::fs::write(&bad, [0xff, 0xfe, b'\n']).unwrap();
    for (file, says) in [(Path::new("/dev/zero"), "too large for a WGSL file"), (bad.as_path(), "not UTF-8")] {
        let out = Command::new(env!("CARGO_BIN_EXE_diffuse"))
            .arg("--shader")
            .arg(file)
            .args(["--out", "/tmp/lucent-never-written.png"])
            .env("WGPU_BACKEND", "metal")
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--shader") && err.contains(says) && !err.contains("adapter"), "{err}");
    }
    std::fs::remove_file(&bad).unwrap();
}
