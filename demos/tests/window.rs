//! The demo window, tried as a person uses it: a real window on an X server
//! of the test's own (Xvfb), real pointer and key events, and what the X
//! server then shows. They run on the backend `WGPU_BACKEND` names, as the
//! other GPU tests; a window that cannot open fails them.
#![cfg(feature = "window")]

#[path = "window/harness.rs"]
mod harness;
#[path = "window/xdnd.rs"]
mod xdnd;
#[path = "window/xwd.rs"]
mod xwd;

use harness::DemoWindow;
use image::RgbaImage;
use lucent_demos::{Demo, HwShadowMap, Replay, knobs_for, render_frames_from};
use lucent_eval::{Tolerance, flip};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};

/// One window at a time: the pointer and the keyboard are the display's,
/// and the machine has two cores.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

const HWSHADOWMAP: &str = env!("CARGO_BIN_EXE_hwshadowmap");
/// Wide enough for the overlay's panel and some of the scene beside it.
const SIZE: &str = "480x360";

fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        GpuContext::headless(&req).unwrap_or_else(|e| panic!("the window tests need a GPU adapter: {e}"))
    })
}

/// Where failing comparisons leave their images.
fn out_dir() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("window-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn read(path: &std::path::Path) -> RgbaImage {
    image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgba8()
}

/// The share of pixels that differ between two images of one size, inside
/// `rect` (`[x, y, w, h]`) or outside it.
fn differing(a: &RgbaImage, b: &RgbaImage, rect: [u32; 4], inside: bool) -> f64 {
    assert_eq!(a.dimensions(), b.dimensions());
    let [rx, ry, rw, rh] = rect;
    let (mut n, mut diff) = (0u64, 0u64);
    for (x, y, p) in a.enumerate_pixels() {
        let within = x >= rx && x < rx + rw && y >= ry && y < ry + rh;
        if within == inside {
            n += 1;
            let q = b.get_pixel(x, y);
            if (0..3).any(|c| p[c].abs_diff(q[c]) > 2) {
                diff += 1;
            }
        }
    }
    diff as f64 / n.max(1) as f64
}

fn panel(w: &DemoWindow) -> [u32; 4] {
    let [x, y, pw, ph] = w.layout()["panel"];
    [x as u32, y as u32, pw as u32, ph as u32]
}

/// `rect` and the few pixels around it that its anti-aliased border
/// (the stroke and egui's feathering) touches.
fn with_border([x, y, w, h]: [u32; 4]) -> [u32; 4] {
    let m = 3;
    [x.saturating_sub(m), y.saturating_sub(m), w + 2 * m, h + 2 * m]
}

/// The overlay is drawn over the demo's image and only there, F1 hides it
/// and shows it again, and the F12 screenshot is the demo's image without it.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_overlay_is_drawn_over_the_scene_and_f1_hides_it() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut w = DemoWindow::open(HWSHADOWMAP, &["--size", SIZE]);
    let shown = w.capture();
    shown.save(out_dir().join("overlay-hwshadowmap.png")).unwrap();
    let scene = read(&w.screenshot());
    let panel = panel(&w);
    assert_eq!(shown.dimensions(), scene.dimensions(), "the screenshot is the window's size");
    let inside = differing(&shown, &scene, panel, true);
    let outside = differing(&shown, &scene, with_border(panel), false);
    assert!(inside > 0.5, "the panel covers the scene: {:.0}% of its pixels differ", inside * 100.0);
    assert!(outside < 0.002, "outside the panel the window is the scene: {:.2}% differ", outside * 100.0);

    // The CPU's share of a frame beside the passes': the whole recording
    // and the parts the shadow frame times apart.
    let cpu = w.status().cpu;
    for work in ["frame recording (CPU)", "prepare (CPU)", "frame graph (CPU)"] {
        let line = cpu.iter().find(|(name, _, _)| name == work);
        assert!(
            line.is_some_and(|&(_, ms, runs)| ms.is_finite() && ms > 0.0 && runs >= 1),
            "the overlay times {work}: {cpu:?}"
        );
    }

    let status = w.key("F1");
    assert!(!status.overlay, "F1 hides the overlay");
    let hidden = w.capture();
    let everywhere = differing(&hidden, &scene, [0, 0, 0, 0], false);
    assert!(everywhere < 0.002, "with the overlay hidden the window is the scene: {:.2}% differ", everywhere * 100.0);
    let status = w.key("F1");
    assert!(status.overlay, "F1 shows it again");
    // The figures it shows now may be wider or narrower than before.
    let (again, panel) = (w.capture(), self::panel(&w));
    assert!(differing(&again, &scene, panel, true) > 0.5, "the panel is back");
    let outside = differing(&again, &scene, with_border(panel), false);
    assert!(outside < 0.002, "and only the panel: {:.2}% differ outside it", outside * 100.0);
}

/// A choice made in the overlay's drop-down renders as `--set` does, and
/// the screenshot says so.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_knob_changed_in_the_overlay_renders_as_set_does() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut w = DemoWindow::open(HWSHADOWMAP, &["--size", SIZE]);
    let before = read(&w.screenshot());
    w.click("filter");
    let status = w.click("filter=pcss");
    assert!(status.sets.contains(&"filter=pcss".to_string()), "the drop-down set the knob: {status:?}");
    let shot = w.screenshot();
    let after = read(&shot);
    let replay = Replay::read(&shot).unwrap();
    assert_eq!(replay.sets, ["filter=pcss"]);

    let knobs = knobs_for::<HwShadowMap>(&["filter=pcss".to_string()]).unwrap();
    let size = after.dimensions();
    let (set, _, _) =
        render_frames_from::<HwShadowMap>(ctx(), &knobs, size, 1, HwShadowMap::initial_view(), |_, _| Ok(())).unwrap();
    let same = flip(&set, &after).unwrap().stats;
    let changed = flip(&before, &after).unwrap().stats;
    if !Tolerance::default().admits(&same) {
        after.save(out_dir().join("overlay-filter-window.png")).unwrap();
        set.save(out_dir().join("overlay-filter-set.png")).unwrap();
    }
    assert!(Tolerance::default().admits(&same), "the window's image is --set filter=pcss's: {same:?}");
    assert!(changed.mean > 4.0 * same.mean.max(0.001), "soft shadows change the image: {changed:?}");
}

/// An orbit drag over the scene moves the camera, one over the overlay
/// does not, and the screenshot replays headless to the same image.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_camera_orbits_outside_the_overlay_and_a_screenshot_replays() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut w = DemoWindow::open(HWSHADOWMAP, &["--size", SIZE]);
    let [x, _, pw, _] = panel(&w);
    // From a button (released off it: no click), across the panel.
    let [bx, by, bw, bh] = w.layout()["Reset knobs"];
    let inside = (bx + bw / 2.0, by + bh / 2.0);
    w.drag(inside, (inside.0 + 80.0, inside.1 + 60.0));
    let still = Replay::read(&w.screenshot()).unwrap();
    assert_eq!(still.orbit, HwShadowMap::initial_view(), "a drag over the overlay leaves the camera");

    let size: Vec<u32> = SIZE.split('x').map(|v| v.parse().unwrap()).collect();
    let right = ((x + pw) as f32 + (size[0] - x - pw) as f32 / 2.0, size[1] as f32 / 2.0);
    w.drag(right, (right.0 - 40.0, right.1 + 30.0));
    let shot = w.screenshot();
    let moved = Replay::read(&shot).unwrap();
    assert_ne!(moved.orbit, HwShadowMap::initial_view(), "a drag over the scene orbits");

    let replayed = out_dir().join("replayed.png");
    let out = std::process::Command::new(HWSHADOWMAP)
        .arg("--replay")
        .arg(&shot)
        .arg("--out")
        .arg(&replayed)
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    assert!(out.status.success(), "--replay failed: {}", String::from_utf8_lossy(&out.stderr));
    let s = flip(&read(&shot), &read(&replayed)).unwrap().stats;
    assert!(Tolerance::default().admits(&s), "the replay is the window's image, within the golden tolerance: {s:?}");
}

/// The shared models nobody here made (see their README and licences).
fn shared_model(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/models").join(name);
    assert!(path.exists(), "{} is missing: the window tests read the shared models beside the project", path.display());
    path
}

/// A model dropped on the window takes the place of the demo's objects as
/// `--model` does; a file that does not load leaves the scene and says why.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_dropped_model_appears_and_a_bad_one_leaves_the_scene() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut w = DemoWindow::open(HWSHADOWMAP, &["--size", SIZE]);
    let bunny = shared_model("bunny/bunny.obj");
    let bad = out_dir().join("not-a-model.obj");
    std::fs::write(&bad, "v 1 2\nf 1 2 9\n").unwrap();
    let size: Vec<i16> = SIZE.split('x').map(|v| v.parse().unwrap()).collect();
    let over_scene = (size[0] - 40, size[1] / 2);
    let status = w.drop_file(&bunny, over_scene);
    assert!(status.sets.iter().any(|s| s.starts_with("model=") && s.ends_with("bunny.obj")), "{status:?}");
    let shot = w.screenshot();
    let dropped = read(&shot);
    let knobs = knobs_for::<HwShadowMap>(&[format!("model={}", bunny.display())]).unwrap();
    let (set, _, _) = render_frames_from::<HwShadowMap>(
        ctx(),
        &knobs,
        dropped.dimensions(),
        1,
        HwShadowMap::initial_view(),
        |_, _| Ok(()),
    )
    .unwrap();
    let s = flip(&set, &dropped).unwrap().stats;
    assert!(Tolerance::default().admits(&s), "the dropped model renders as --model does: {s:?}");

    let status = w.drop_file(&bad, over_scene);
    assert!(status.messages.iter().any(|m| m.contains("not-a-model.obj")), "the error names the file: {status:?}");
    assert!(status.sets.iter().any(|s| s.ends_with("bunny.obj")), "the knob keeps the model that loaded");
    let after = read(&w.screenshot());
    let s = flip(&dropped, &after).unwrap().stats;
    assert!(s.mean < 0.001, "the old scene stays: {s:?}");
}

const DIFFUSE: &str = env!("CARGO_BIN_EXE_diffuse");

/// `path` after `f` edited its text; the modification time moves on, so
/// the window's look at it sees the edit.
fn edit(path: &std::path::Path, f: impl Fn(&str) -> String) {
    let text = std::fs::read_to_string(path).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(20));
    std::fs::write(path, f(&text)).unwrap();
}

/// `--shader`, edited while the window runs: a typo shows its file, line
/// and column while the last good image stays; the fix is drawn, as
/// headless `--shader` draws it.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn an_edited_shader_is_drawn_and_a_broken_one_keeps_the_last_image() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let shader = out_dir().join("my-lambert.wgsl");
    let example = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("shaders/half-lambert.wgsl");
    std::fs::copy(&example, &shader).unwrap();
    let mut w = DemoWindow::open(DIFFUSE, &["--size", SIZE, "--shader", shader.to_str().unwrap()]);
    let first = read(&w.screenshot());

    edit(&shader, |t| t.replace("return h * h;", "return h * hh;"));
    let line = std::fs::read_to_string(&shader).unwrap().lines().position(|l| l.contains("h * hh")).unwrap() + 1;
    let place = format!("my-lambert.wgsl:{line}:");
    let status = w.wait_for_message(|m| m.contains(&place));
    assert!(status.messages.iter().any(|m| m.contains("hh")), "the error says what is wrong: {status:?}");
    let s = flip(&first, &read(&w.screenshot())).unwrap().stats;
    assert!(s.mean < 1e-4, "the last good image stays: {s:?}");

    edit(&shader, |t| t.replace("return h * hh;", "return h;"));
    w.wait_for_message(|m| m.contains("shader: took"));
    let fixed = read(&w.screenshot());
    let changed = flip(&first, &fixed).unwrap().stats;
    assert!(changed.mean > 0.005, "the edit is drawn: {changed:?}");
    let headless = out_dir().join("headless-shader.png");
    let out = std::process::Command::new(DIFFUSE)
        .args(["--shader", shader.to_str().unwrap(), "--size", SIZE, "--out", headless.to_str().unwrap()])
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let s = flip(&read(&headless), &fixed).unwrap().stats;
    fixed.save(out_dir().join("window-shader.png")).unwrap();
    assert!(Tolerance::default().admits(&s), "the window draws what headless --shader draws: {s:?}");
}

/// The demo's own WGSL files, edited in a copy of the source tree
/// (`LUCENT_WGSL_ROOT`): a model's file rebuilds its pipelines, a broken
/// edit is shown with its place, a technique's file builds the demo again.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_demos_own_wgsl_files_are_watched() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let root = out_dir().join("source-copy");
    let workspace = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    for file in ["crates/lucent-light/src/shadow.wgsl", "crates/lucent-multipass/src/shadow/shadow.wgsl"] {
        let to = root.join(file);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(workspace.join(file), &to).unwrap();
    }
    let mut w = DemoWindow::open_with(HWSHADOWMAP, &["--size", SIZE], &[("LUCENT_WGSL_ROOT", &root)]);
    let first = read(&w.screenshot());
    let model = root.join("crates/lucent-light/src/shadow.wgsl");
    edit(&model, |t| t.replacen("fn shadowed(", "fn shadowed(oops", 1));
    let status = w.wait_for_message(|m| m.contains("lucent-light/src/shadow.wgsl:"));
    assert!(!status.messages.is_empty());
    let s = flip(&first, &read(&w.screenshot())).unwrap().stats;
    assert!(s.mean < 1e-4, "the last good image stays: {s:?}");
    // A darker spot light: every lit pixel changes.
    edit(&model, |t| {
        t.replacen("fn shadowed(oops", "fn shadowed(", 1).replacen(
            "return material.color * light;",
            "return 0.5 * material.color * light;",
            1,
        )
    });
    w.wait_for_message(|m| m.contains("shader: took shadow.wgsl"));
    let darker = read(&w.screenshot());
    assert!(flip(&first, &darker).unwrap().stats.mean > 0.005, "the edit is drawn");

    let technique = root.join("crates/lucent-multipass/src/shadow/shadow.wgsl");
    edit(&technique, |t| format!("{t}\n// an edit that changes nothing drawn\n"));
    w.wait_for_message(|m| m.contains("shader: took shadow.wgsl") && m.contains("modules"));
    let s = flip(&darker, &read(&w.screenshot())).unwrap().stats;
    assert!(s.mean < 1e-4, "the technique made again draws the same: {s:?}");
}

/// The live error: the view's ground truth traced while the window goes on
/// drawing, compared by FLIP, and traced again when the view changes.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_live_error_traces_the_view_and_follows_it() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    // Large enough for the README's picture of the overlay and the live error.
    const SIZE: &str = "760x520";
    let mut w = DemoWindow::open(HWSHADOWMAP, &["--size", SIZE]);
    w.click("ground truth");
    let first = w.wait_for("the point light's visibility traced", |s| s.truth.is_some_and(|(k, n, _, _)| k == n));
    let (_, _, mean, p99) = first.truth.unwrap();
    // The shadow map against the traced point light: the same shadows, but
    // for a few pixels along their edges (PCF blurs them over 3x3 texels).
    assert!(mean > 0.0 && mean < 0.05 && p99 < 0.9, "FLIP mean {mean}, p99 {p99}");

    // A soft light: 16 passes of disc samples. Frames keep coming while it traces.
    w.click("filter");
    w.click("filter=pcss");
    let before = w.status().frames;
    let [x, _, pw, _] = panel(&w);
    let size: Vec<u32> = SIZE.split('x').map(|v| v.parse().unwrap()).collect();
    let right = ((x + pw) as f32 + (size[0] - x - pw) as f32 / 2.0, size[1] as f32 / 2.0);
    let tracing = w.status();
    let dragged = w.drag(right, (right.0 - 30.0, right.1 + 20.0));
    assert!(dragged.frames > before, "the window drew while the truth was traced: {tracing:?} {dragged:?}");
    let soft = w.wait_for("the disc light's visibility traced for the new view", |s| {
        s.truth.is_some_and(|(k, n, m, _)| k == n && n == 16 && m != mean)
    });
    let (_, _, soft_mean, _) = soft.truth.unwrap();
    let picture = w.capture();
    picture.save(out_dir().join("live-error.png")).unwrap();
    if lucent_eval::bless_requested() {
        let docs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/overlay.png");
        picture.save(&docs).unwrap();
        eprintln!("blessed {}", docs.display());
    }
    // PCSS's penumbrae are approximate (the shadow chart's penumbra error is
    // 0.08); a truth that does not match the view (another camera, the
    // traced background left white, the object index in green) gave 0.44 to 0.71.
    assert!(soft_mean < 0.2, "PCSS against the traced disc light: FLIP mean {soft_mean}");
}

/// The A key measures the quality sweep on a worker while the window goes
/// on drawing, its overlay saying which step it is on, how many are left
/// and the time left; it picks what headless `--set quality=auto:ERR` picks
/// from the same sweep (read from the cache the window wrote), and gives
/// the user's knobs back when pressed again.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_a_key_measures_on_a_worker_and_picks_what_headless_automatic_quality_picks() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let cache = out_dir().join("auto-quality-cache");
    let _ = std::fs::remove_dir_all(&cache);
    let budget = "quality=auto:0.005";
    let sorted = |sets: &[String]| {
        let mut v = sets.to_vec();
        v.sort();
        v
    };
    let step = |s: &harness::Status| {
        s.messages.iter().find(|m| m.contains("the quality sweep: ") && m.contains(" left")).cloned()
    };
    // Started with automatic quality on and nothing cached: it measures.
    let mut w = DemoWindow::open_with(
        HWSHADOWMAP,
        &["--size", "128x128", "--set", budget, "--set", "filter=pcf5"],
        &[("LUCENT_CACHE_DIR", &cache)],
    );
    // Watched without waiting for the window to settle: it draws whenever
    // the sweep's line changes.
    let mut seen: Vec<(u64, String)> = Vec::new();
    let start = std::time::Instant::now();
    while w.status().sets == ["filter=pcf5"] {
        let s = w.status();
        if let Some(m) = step(&s).filter(|m| seen.last().is_none_or(|(_, last)| last != m)) {
            seen.push((s.frames, m));
        }
        assert!(start.elapsed() < std::time::Duration::from_secs(600), "no choice after 10 minutes: {seen:?}");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let ends = || format!("{} lines, first {:?}, last {:?}", seen.len(), seen.first(), seen.last());
    let timing = seen.iter().filter(|(_, m)| m.contains(" (timing round ")).count();
    assert!(timing >= 3, "the timing steps shown as they went: {}", ends());
    assert!(seen.windows(2).all(|p| p[1].0 > p[0].0), "each new line drawn in a frame of its own: {}", ends());
    let done = w.settle();
    assert!(done.messages.iter().any(|m| m.starts_with("automatic quality: chose ")), "{done:?}");

    let headless = std::process::Command::new(HWSHADOWMAP)
        .args(["--set", budget, "--set", "filter=pcf5", "--size", "128x128", "--out"])
        .arg(out_dir().join("auto.png"))
        .env("LUCENT_CACHE_DIR", &cache)
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    assert!(headless.status.success(), "{}", String::from_utf8_lossy(&headless.stderr));
    let stdout = String::from_utf8_lossy(&headless.stdout);
    assert!(stdout.contains("was read from"), "headless reads the sweep the window measured: {stdout}");
    let line = stdout.lines().find(|l| l.contains(": chose ")).unwrap_or_else(|| panic!("no choice in {stdout}"));
    let chosen: Vec<String> =
        line.split(": chose ").nth(1).unwrap().split(':').next().unwrap().split(' ').map(String::from).collect();
    assert_eq!(sorted(&done.sets), sorted(&chosen), "the window took the headless choice");

    let off = w.key("a");
    assert_eq!(off.sets, ["filter=pcf5"], "A gives the user's knobs back");
    w.key("a");
    let on = w.wait_for("the cached choice", |s| s.sets != ["filter=pcf5"]);
    assert_eq!(sorted(&on.sets), sorted(&chosen), "and A again takes the same choice");
}
