//! A demo window under a display of the test's own (Xvfb), driven with
//! real X input events (xdotool's XTEST events go through the same winit
//! and egui handlers as a person's) and looked at through the X server
//! (xwd) and the window's own F12 screenshots.
//!
//! Two test hooks of the window say where to click and when a frame has
//! been drawn (`LUCENT_OVERLAY_LAYOUT`, `LUCENT_WINDOW_STATUS`); they only
//! report, every event still comes from the X server.

use image::RgbaImage;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// How long a step may take on a loaded 2-core machine (a window's first
/// frame compiles its pipelines).
const PATIENCE: Duration = Duration::from_secs(90);

fn tool(name: &str) -> Command {
    let mut c = Command::new(name);
    c.stdin(Stdio::null());
    c
}

/// Fails with what to install when a tool the window tests use is missing.
fn require(name: &str, package: &str) {
    let found = tool("sh").args(["-c", &format!("command -v {name}")]).output().is_ok_and(|o| o.status.success());
    assert!(found, "the window tests need `{name}` (Debian package {package}); .ci/run installs it");
}

/// An X server of the test's own.
pub struct Display {
    server: Child,
    pub name: String,
    log: PathBuf,
    /// What `xdotool getdisplaygeometry` says on this server.
    geometry: String,
}

impl Display {
    /// Starts an Xvfb that picks a free display number itself and says
    /// which (`-displayfd`) only once it takes connections: no number is
    /// guessed. It listens on the abstract socket as well as the socket
    /// file: a number is taken only where both bind, and an abstract socket
    /// cannot be unlinked by another server, so two servers never share a
    /// number (with the socket file alone, a second Xvfb took the same
    /// number and replaced the first one's file).
    pub fn start() -> Self {
        for tool in [("Xvfb", "xvfb"), ("xdotool", "xdotool"), ("xwd", "x11-apps")] {
            require(tool.0, tool.1);
        }
        // Its own log, read when something goes wrong.
        static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
        let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let log = std::env::temp_dir().join(format!("lucent-xvfb-{}-{k}.log", std::process::id()));
        // A screen height of its own: the server that answers is this one.
        let height = 768 + (std::process::id() * 7 + k) % 200;
        let mut server = tool("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", &format!("1024x{height}x24"), "-nolisten", "tcp"])
            .stdout(Stdio::piped())
            .stderr(std::fs::File::create(&log).map(Stdio::from).unwrap_or(Stdio::null()))
            .spawn()
            .expect("Xvfb starts");
        let mut said = String::new();
        let mut out = server.stdout.take().expect("Xvfb's stdout is piped");
        // Xvfb writes the number and a newline; a server that cannot start closes the pipe.
        let mut byte = [0u8; 1];
        while std::io::Read::read(&mut out, &mut byte).is_ok_and(|n| n == 1) && byte[0] != b'\n' {
            said.push(byte[0] as char);
        }
        let number: u32 = said.trim().parse().unwrap_or_else(|_| {
            let _ = server.kill();
            panic!(
                "Xvfb did not say which display it took (it said {said:?}): is it installed and can it write /tmp/.X11-unix? Its log: {}",
                std::fs::read_to_string(&log).unwrap_or_default()
            )
        });
        let mut display = Self { server, name: format!(":{number}"), log, geometry: format!("1024 {height}") };
        // A client of its own is served before the demo is started.
        let start = Instant::now();
        while !display.answers() {
            if start.elapsed() > Duration::from_secs(20) {
                let state = display.state();
                panic!("Xvfb {} never answered a client as itself; {state}", display.name);
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        display
    }

    /// Whether a client connects and is answered by this server (its screen
    /// size is this server's own).
    pub fn answers(&self) -> bool {
        tool("xdotool")
            .arg("getdisplaygeometry")
            .env("DISPLAY", &self.name)
            .stderr(Stdio::null())
            .output()
            .is_ok_and(|o| o.status.success() && String::from_utf8_lossy(&o.stdout).trim() == self.geometry)
    }

    /// What a failure message needs: whether the server still runs, what
    /// xdotool sees there, the X sockets the kernel knows and Xvfb's log.
    pub fn state(&mut self) -> String {
        let running = matches!(self.server.try_wait(), Ok(None));
        let seen = tool("xdotool")
            .arg("getdisplaygeometry")
            .env("DISPLAY", &self.name)
            .output()
            .map(|o| {
                format!("{}{}", String::from_utf8_lossy(&o.stdout).trim(), String::from_utf8_lossy(&o.stderr).trim())
            })
            .unwrap_or_default();
        let sockets: Vec<String> = std::fs::read_to_string("/proc/net/unix")
            .unwrap_or_default()
            .lines()
            .filter(|l| l.contains(".X11-unix"))
            .filter_map(|l| l.split_whitespace().last().map(str::to_string))
            .collect();
        format!(
            "Xvfb pid {} running: {running}; its screen is {:?}, xdotool there says {seen:?}; X sockets: {sockets:?}; Xvfb's log: {:?}",
            self.server.id(),
            self.geometry,
            self.log()
        )
    }

    /// What Xvfb wrote to its standard error.
    pub fn log(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }
}

impl Drop for Display {
    /// SIGTERM, so that Xvfb removes its lock and socket.
    fn drop(&mut self) {
        let _ = tool("kill").args(["-TERM", &self.server.id().to_string()]).status();
        let start = Instant::now();
        while start.elapsed() < Duration::from_secs(5) {
            if let Ok(Some(_)) = self.server.try_wait() {
                break;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.server.kill();
        let _ = self.server.wait();
        let _ = std::fs::remove_file(&self.log);
    }
}

/// A running demo window on a display of its own.
pub struct DemoWindow {
    child: Child,
    /// Dropped after the window's process (fields drop in order).
    display: Display,
    pub dir: PathBuf,
    window: String,
    last_frames: u64,
}

/// The window's status file, parsed.
#[derive(Clone, Debug, Default)]
pub struct Status {
    pub frames: u64,
    pub overlay: bool,
    pub sets: Vec<String>,
    pub messages: Vec<String>,
    /// The live error: passes traced, of how many, FLIP mean and 99th percentile.
    pub truth: Option<(u32, u32, f32, f32)>,
    /// The CPU work the overlay lists: name, median in ms, frames it ran in.
    pub cpu: Vec<(String, f64, usize)>,
}

impl DemoWindow {
    /// Opens demo binary `bin` with `args` in a window on a new display,
    /// and waits until its overlay has been laid out and drawing has stopped.
    pub fn open(bin: &str, args: &[&str]) -> Self {
        Self::open_with(bin, args, &[])
    }

    /// [`Self::open`] with more environment variables for the demo.
    pub fn open_with(bin: &str, args: &[&str], env: &[(&str, &Path)]) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "lucent-window-{}-{}",
            std::process::id(),
            Path::new(bin).file_name().unwrap().to_string_lossy()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let spawn = |display: &Display| {
            tool(bin)
                .args(["--window", "--shots"])
                .arg(&dir)
                .args(args)
                .env("DISPLAY", &display.name)
                .env("LUCENT_OVERLAY_LAYOUT", dir.join("layout.tsv"))
                .env("LUCENT_WINDOW_STATUS", dir.join("status.txt"))
                .envs(env.iter().copied())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap_or_else(|e| panic!("cannot start {bin}: {e}"))
        };
        // A demo that found no X server on a display that had just answered
        // as the test's own: said with the server's state, and tried twice
        // more on new displays, a second apart. (Seen in CI while the servers
        // listened on the socket file alone: a second Xvfb took a number in
        // use and replaced the first one's socket file; see `Display::start`.
        // Seen again in a clean-clone run with abstract sockets, on GL, in a
        // test that started as another test's server was stopping: the demo
        // could not connect to two fresh servers in a row, 0.8 s in all,
        // where xdotool could; its cause is not known.)
        let title = format!("lucent: {}", Path::new(bin).file_name().unwrap().to_string_lossy());
        let shown = |display: &Display| {
            let out = tool("xdotool").args(["search", "--name", &title]).env("DISPLAY", &display.name).output();
            out.is_ok_and(|o| !o.stdout.is_empty())
        };
        let mut display = Display::start();
        let mut child = spawn(&display);
        for attempt in 0.. {
            // It connects first thing: until it has a window or has exited.
            let start = Instant::now();
            let exited = loop {
                match child.try_wait() {
                    Ok(Some(status)) => break Some(status),
                    _ if shown(&display) || start.elapsed() > PATIENCE => break None,
                    _ => std::thread::sleep(Duration::from_millis(100)),
                }
            };
            let Some(status) = exited else { break };
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            let no_server = err.contains("connection to X server");
            let state = display.state();
            assert!(
                no_server && attempt < 2,
                "the demo window exited ({status}):\n{err}\nX server {}: {state}",
                display.name
            );
            eprintln!("{bin} found no X server at {} ({state}); once more on a new display", display.name);
            std::thread::sleep(Duration::from_secs(1));
            display = Display::start();
            child = spawn(&display);
        }
        let mut w = Self { child, display, dir, window: String::new(), last_frames: 0 };
        let start = Instant::now();
        while w.window.is_empty() {
            w.check_alive();
            assert!(start.elapsed() < PATIENCE, "no window titled {title:?} appeared");
            let out = w.xdotool(&["search", "--name", &title]);
            w.window = out.lines().next().unwrap_or_default().trim().to_string();
            std::thread::sleep(Duration::from_millis(100));
        }
        w.xdotool(&["windowfocus", "--sync", &w.window.clone()]);
        w.settle();
        w
    }

    fn xdotool(&self, args: &[&str]) -> String {
        let out = tool("xdotool").args(args).env("DISPLAY", &self.display.name).output().expect("xdotool runs");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn check_alive(&mut self) {
        if let Ok(Some(status)) = self.child.try_wait() {
            let mut err = String::new();
            if let Some(mut e) = self.child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            panic!("the demo window exited ({status}):\n{err}");
        }
    }

    pub fn status(&self) -> Status {
        let text = std::fs::read_to_string(self.dir.join("status.txt")).unwrap_or_default();
        let mut s = Status::default();
        for line in text.lines() {
            match line.split_once('=') {
                Some(("frames", v)) => s.frames = v.parse().unwrap_or(0),
                Some(("overlay", v)) => s.overlay = v == "true",
                Some(("set", v)) => s.sets.push(v.to_string()),
                Some(("message", v)) => s.messages.push(v.to_string()),
                Some(("cpu", v)) => {
                    let f: Vec<&str> = v.split('\t').collect();
                    if let [name, median, runs] = f[..] {
                        s.cpu.push((name.to_string(), median.parse().unwrap_or(f64::NAN), runs.parse().unwrap_or(0)));
                    }
                }
                Some(("truth", v)) => {
                    let f: Vec<&str> = v.split(' ').collect();
                    s.truth = (|| {
                        Some((
                            f.first()?.parse().ok()?,
                            f.get(1)?.parse().ok()?,
                            f.get(2)?.parse().ok()?,
                            f.get(3)?.parse().ok()?,
                        ))
                    })();
                }
                _ => {}
            }
        }
        s
    }

    /// Waits until the window has drawn a frame since the last wait and
    /// then drawn nothing for half a second (after a change it measures
    /// its new setting over a dozen frames, then waits for input).
    pub fn settle(&mut self) -> Status {
        let start = Instant::now();
        let mut quiet_since = Instant::now();
        let mut seen = self.status().frames;
        loop {
            self.check_alive();
            let now = self.status();
            if now.frames != seen {
                seen = now.frames;
                quiet_since = Instant::now();
            }
            if seen > self.last_frames && quiet_since.elapsed() > Duration::from_millis(500) {
                self.last_frames = seen;
                return now;
            }
            assert!(start.elapsed() < PATIENCE, "the window did not draw and settle (frames: {seen})");
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// [`Self::settle`], counting only frames after frame `seen`.
    fn settle_after(&mut self, seen: u64) -> Status {
        self.last_frames = self.last_frames.min(seen.saturating_sub(1));
        self.settle()
    }

    /// Waits until the window says, in one of its messages, something
    /// `says` accepts, then until it settles.
    pub fn wait_for_message(&mut self, says: impl Fn(&str) -> bool) -> Status {
        let start = Instant::now();
        loop {
            self.check_alive();
            if self.status().messages.iter().any(|m| says(m)) {
                return self.settle_after(self.status().frames);
            }
            assert!(start.elapsed() < PATIENCE, "the window never said it; status: {:?}", self.status());
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Waits until the window's status satisfies `done` (frames keep
    /// coming or not), then until it settles.
    pub fn wait_for(&mut self, what: &str, done: impl Fn(&Status) -> bool) -> Status {
        let start = Instant::now();
        loop {
            self.check_alive();
            let s = self.status();
            if done(&s) {
                return self.settle_after(s.frames);
            }
            assert!(start.elapsed() < PATIENCE * 2, "waited in vain for {what}; status: {s:?}");
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Where the overlay's widgets are, by name, `[x, y, width, height]` in window pixels.
    pub fn layout(&self) -> HashMap<String, [f32; 4]> {
        let text = std::fs::read_to_string(self.dir.join("layout.tsv")).unwrap_or_default();
        text.lines()
            .filter_map(|l| {
                let f: Vec<&str> = l.split('\t').collect();
                let n: Vec<f32> = f.get(1..5)?.iter().map(|v| v.parse().ok()).collect::<Option<_>>()?;
                Some((f[0].to_string(), [n[0], n[1], n[2], n[3]]))
            })
            .collect()
    }

    /// A left click at the centre of widget `name`, then the frames it
    /// causes. The widget must have stood still for a moment (a drop-down
    /// just opened is laid out over egui's next passes).
    pub fn click(&mut self, name: &str) -> Status {
        let start = Instant::now();
        let rect = loop {
            let first = self.layout().get(name).copied();
            std::thread::sleep(Duration::from_millis(200));
            let second = self.layout().get(name).copied();
            match (first, second) {
                (Some(a), Some(b)) if a == b => break a,
                _ => {}
            }
            assert!(start.elapsed() < PATIENCE, "no widget {name:?} stood still in {:?}", self.layout());
        };
        let [x, y, w, h] = rect;
        let [px, py, pw, ph] = self.layout()["panel"];
        let inside = |[x, y, w, h]: [f32; 4]| x >= px && y >= py && x + w <= px + pw && y + h <= py + ph;
        // A drop-down's items lie outside the panel; its other widgets must
        // be in sight, not scrolled away.
        assert!(name.contains('=') || inside(rect), "widget {name:?} at {rect:?} is out of the panel's sight");
        let (x, y) = (x + w / 2.0, y + h / 2.0);
        let win = self.window.clone();
        self.xdotool(&["mousemove", "--window", &win, &x.round().to_string(), &y.round().to_string()]);
        std::thread::sleep(Duration::from_millis(300));
        // The overlay has been drawn again with the pointer over it: the
        // widget must still be where it was (a panel that moves its widgets
        // under a still pointer is a fault of the overlay, not of the test).
        let now = self.layout().get(name).copied();
        assert!(
            now.is_some_and(|r| r[..2] == rect[..2]),
            "widget {name:?} moved under the pointer from {rect:?} to {now:?}"
        );
        self.click_at(x, y)
    }

    pub fn click_at(&mut self, x: f32, y: f32) -> Status {
        let (x, y) = (x.round().to_string(), y.round().to_string());
        let win = self.window.clone();
        self.xdotool(&["mousemove", "--window", &win, &x, &y]);
        std::thread::sleep(Duration::from_millis(100));
        self.xdotool(&["click", "1"]);
        self.settle()
    }

    /// A left-button drag from `from` to `to`, window pixels, in steps.
    pub fn drag(&mut self, from: (f32, f32), to: (f32, f32)) -> Status {
        let win = self.window.clone();
        let at = |p: (f32, f32)| [p.0.round().to_string(), p.1.round().to_string()];
        let [x, y] = at(from);
        // The press comes in the same breath as the move to it (one xdotool
        // run, no frame between them), as from a fast hand: where the press
        // belongs (overlay or camera) must follow the pointer's new place,
        // not where egui last saw it.
        self.xdotool(&["mousemove", "--window", &win, &x, &y, "mousedown", "1"]);
        for k in 1..=8 {
            let t = k as f32 / 8.0;
            let [x, y] = at((from.0 + (to.0 - from.0) * t, from.1 + (to.1 - from.1) * t));
            self.xdotool(&["mousemove", "--window", &win, &x, &y]);
            std::thread::sleep(Duration::from_millis(30));
        }
        self.xdotool(&["mouseup", "1"]);
        self.settle()
    }

    /// A key press (xdotool's key names: F1, F12, a, ...).
    pub fn key(&mut self, key: &str) -> Status {
        let win = self.window.clone();
        self.xdotool(&["windowfocus", "--sync", &win]);
        self.xdotool(&["key", key]);
        self.settle()
    }

    /// Drops `path` on the window at window pixel (`x`, `y`), as a file
    /// manager does, then waits for the frames it causes.
    pub fn drop_file(&mut self, path: &Path, at: (i16, i16)) -> Status {
        let target: u32 = self.window.parse().expect("xdotool gives decimal window ids");
        super::xdnd::drop_file(&self.display.name, target, at, path).unwrap_or_else(|e| panic!("{e}"));
        self.settle()
    }

    /// What the X server shows of the window now.
    pub fn capture(&self) -> RgbaImage {
        let out = tool("xwd")
            .args(["-id", &self.window, "-silent"])
            .env("DISPLAY", &self.display.name)
            .output()
            .expect("xwd runs");
        assert!(out.status.success(), "xwd failed: {}", String::from_utf8_lossy(&out.stderr));
        super::xwd::decode(&out.stdout).unwrap_or_else(|e| panic!("xwd's image: {e}"))
    }

    /// F12, and the screenshot it wrote.
    pub fn screenshot(&mut self) -> PathBuf {
        let before: Vec<PathBuf> = self.shots();
        self.key("F12");
        let start = Instant::now();
        loop {
            // Written, and the frame that says so in the overlay drawn.
            let new = self.shots().into_iter().find(|p| !before.contains(p));
            if let Some(new) = new.filter(|p| self.status().messages.iter().any(|m| m.contains(&*p.to_string_lossy())))
            {
                self.settle_after(self.status().frames);
                return new;
            }
            assert!(start.elapsed() < PATIENCE, "F12 wrote no screenshot; status: {:?}", self.status());
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn shots(&self) -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = std::fs::read_dir(&self.dir)
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
            .collect();
        v.sort();
        v
    }
}

impl Drop for DemoWindow {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
