//! The interactive window: the demo under an orbit camera with the
//! overlay over it (every knob, the frame and pass times, what each pass
//! did), redrawn when something changed.

mod layer;
mod surface;
mod truth;
mod watch;

pub use layer::COMPOSITE_WGSL;

use crate::overlay::{Action, Overlay, OverlayView, RECENT_FRAMES};
use crate::{Demo, DemoError, FrameTimes, Knobs, Options, Orbit, PassStatus, PlannedPass};
use lucent_eval::RecentFrames;
use std::time::{Duration, Instant};
use surface::Running;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::WindowId;

const KEYS: &str = "keys: drag = orbit, wheel = zoom, F1 = hide or show the overlay, F12 = screenshot, R = reset knobs, \
A = automatic quality on / off (with --set quality=auto:ERR), Esc = quit";

/// Frames drawn after a change, so that the overlay's times are the new
/// setting's; then the window waits for the next change.
const MEASURE_FRAMES: usize = 12;

/// How often the overlay's figures are redrawn while frames go on without
/// anything else in the overlay changing (an animation, an orbit drag):
/// redrawing the panel costs as much as a frame on a software rasteriser,
/// laying the cached one over a frame a millisecond.
const FIGURES_EVERY: Duration = Duration::from_secs(1);

struct App<D: Demo> {
    opts: Options,
    knobs: Knobs,
    orbit: Orbit,
    dragging: bool,
    cursor: Option<(f64, f64)>,
    running: Option<Running<D>>,
    error: Option<DemoError>,
    /// Every frame, for the `--frames N` report.
    times: FrameTimes,
    /// The frames since the last change, for the overlay.
    recent: RecentFrames,
    frames_drawn: u32,
    /// The knobs as they were before automatic quality was switched on
    /// (the A key), to go back to when it is switched off.
    manual: Option<Knobs>,
    /// The quality sweep being measured for the A key, on a worker.
    sweep: Option<Sweep>,
    overlay: Overlay,
    /// What went wrong and can be fixed without closing the window.
    messages: Vec<String>,
    /// When egui asked to be drawn again.
    repaint_at: Option<Instant>,
    /// A screenshot is taken of the next frame.
    shot_requested: bool,
    /// The overlay must run egui again: input reached it, or what it shows
    /// changed from outside (knobs by key, a message, the measured figures).
    ui_due: bool,
    /// When egui last ran.
    last_ui: Option<Instant>,
    /// The WGSL files watched for edits.
    watch: watch::Watch,
    /// The files an edit replaced since the last frame drawn: put back if
    /// a pipeline then fails to build from them.
    just_replaced: Vec<&'static str>,
    /// The live error: asked for, and what is being traced.
    truth_on: bool,
    live: Option<truth::LiveError>,
    /// The GPU's image, the truth and the difference as egui textures, and
    /// the passes they show.
    truth_textures: Option<([egui::TextureHandle; 3], u32)>,
    /// When the view (knobs, camera, size) last changed: a truth is traced
    /// once it has stood still a moment, not for every step of a drag.
    view_changed: Instant,
}

/// The A key's quality sweep, measured on a worker thread with a headless
/// context of its own (the same adapter, and so the same cache key as a
/// headless `quality=auto` run), so that the window keeps answering for the
/// minutes it takes, and shows where it is in the overlay. While it runs
/// the window draws a frame only when the sweep's line changes (about one
/// per candidate frame cost measured), so the timings see little of it;
/// on GL the worker's context is its own, so neither waits on the other's
/// context lock.
struct Sweep {
    worker: std::thread::JoinHandle<Result<crate::Choice, DemoError>>,
    line: crate::ProgressLine,
    shown: Option<String>,
    started: Instant,
    budget: f64,
    error_name: &'static str,
}

/// How often the window looks at a running sweep.
const SWEEP_POLL: Duration = Duration::from_millis(200);

/// How long a view stands still before its ground truth is traced.
const TRUTH_SETTLE: Duration = Duration::from_millis(400);

impl<D: Demo> App<D> {
    fn request_redraw(&self) {
        if let Some(r) = &self.running {
            r.window.request_redraw();
        }
    }

    /// The knobs changed (a widget, a key, a reset): the demo rebuilds what
    /// depends on them and the times start again.
    fn knobs_changed(&mut self) -> Result<(), DemoError> {
        if let Some(r) = self.running.as_mut() {
            r.samples = lucent_lecture::frame_samples::<D>(&r.ctx, r.config.format, self.knobs.msaa())?;
            r.demo.knobs_changed(&mut self.knobs)?;
        }
        self.recent.clear();
        self.ui_due = true;
        self.view_changed = Instant::now();
        self.request_redraw();
        Ok(())
    }

    /// One frame: egui's pass over the knobs first, so that an edit shows
    /// in the frame it was made in, then the demo and the overlay.
    fn redraw(&mut self) -> Result<(), DemoError> {
        self.update_truth();
        let Some(r) = self.running.as_ref() else { return Ok(()) };
        let stale = self.last_ui.is_none_or(|t| t.elapsed() >= FIGURES_EVERY);
        let egui_asked = self.repaint_at.is_some_and(|t| t <= Instant::now());
        let ui = self.overlay.visible && (self.ui_due || stale || egui_asked || !r.overlay_cached());
        let output = if ui { Some(self.run_ui()?) } else { None };
        let Some(r) = self.running.as_mut() else { return Ok(()) };
        let camera = self.orbit.camera(aspect(r.size()));
        let shot = std::mem::take(&mut self.shot_requested);
        let drawn = match r.draw(&camera, output, self.overlay.visible, shot) {
            Ok(drawn) => drawn,
            // An edit naga took but a pipeline did not: back to the last good text.
            Err(e) if !self.just_replaced.is_empty() => {
                if let Some(live) = r.ctx.live() {
                    self.just_replaced.drain(..).for_each(|p| live.restore(p));
                }
                self.messages = vec![format!("shader: {e}; the last good shaders draw again")];
                self.ui_due = true;
                r.window.request_redraw();
                return Ok(());
            }
            Err(e) => return Err(e),
        };
        self.just_replaced.clear();
        let Some(drawn) = drawn else {
            // No texture to draw into this time: what was asked for, and the
            // overlay egui just laid out (its cache still holds the last
            // one), come with the next frame.
            self.shot_requested |= shot;
            self.ui_due |= ui;
            r.window.request_redraw();
            return Ok(());
        };
        if ui {
            self.repaint_at =
                drawn.repaint_after.filter(|d| *d < Duration::from_secs(3600)).map(|d| Instant::now() + d);
        }
        if let Some(image) = drawn.image {
            let frame = self.frames_drawn + 1;
            let adapter = r.ctx.describe();
            self.messages = vec![match image.and_then(|image| self.save_shot(&image, frame, adapter)) {
                Ok(line) => line,
                Err(e) => format!("screenshot: {e}"),
            }];
            crate::run::say(&format!("{}: {}\n", D::NAME, self.messages[0]));
            self.ui_due = true;
            self.request_redraw();
        }
        self.times.push(drawn.wall, &drawn.passes);
        self.times.push_cpu(&drawn.cpu);
        self.recent.push(drawn.wall, &drawn.passes);
        self.recent.push_cpu(&drawn.cpu);
        self.frames_drawn += 1;
        if let Some(path) = std::env::var_os("LUCENT_WINDOW_STATUS") {
            self.write_status(std::path::Path::new(&path))?;
        }
        Ok(())
    }

    /// The test hook `LUCENT_WINDOW_STATUS=FILE`: after each frame, how many
    /// were drawn, whether the overlay shows, the knobs set and the last
    /// message, so that a test knows when its input has been drawn.
    fn write_status(&self, path: &std::path::Path) -> Result<(), DemoError> {
        let mut text = format!("frames={}\noverlay={}\n", self.frames_drawn, self.overlay.visible);
        for set in self.knobs.assignments() {
            text += &format!("set={set}\n");
        }
        for m in &self.messages {
            text += &format!("message={}\n", m.replace('\n', " "));
        }
        for name in self.recent.cpu_names() {
            let median = self.recent.cpu(name).map_or(f64::NAN, |i| i.median);
            text += &format!("cpu={name}\t{median}\t{}\n", self.recent.cpu_runs(name));
        }
        if let Some(u) = self.live.as_ref().and_then(|l| l.latest.as_ref()) {
            text += &format!("truth={} {} {} {}\n", u.passes, u.of, u.stats.mean, u.stats.p99);
        }
        crate::write_atomically(path, |w| std::io::Write::write_all(w, text.as_bytes()))
    }

    /// One pass of egui over the overlay, its edits applied to the knobs.
    fn run_ui(&mut self) -> Result<(egui::FullOutput, Option<egui::Rect>), DemoError> {
        let r = self.running.as_mut().expect("the window is open");
        self.ui_due = false;
        self.last_ui = Some(Instant::now());
        let raw = r.input.take_egui_input(&r.window);
        let ran = |name: &str| PlannedPass { name: name.to_string(), status: PassStatus::Run };
        let mut passes = r.demo.pass_states().unwrap_or_else(|| r.demo.passes().into_iter().map(ran).collect());
        // The overlay's own two passes: egui, now, into the cached panel, and
        // the cached panel laid over every frame.
        passes.extend([ran("overlay ui"), ran("overlay")]);
        let adapter = r.ctx.describe();
        let (watched, found) = self.watch.watched();
        let shaders = match (&self.opts.shader, found) {
            (Some(s), _) => {
                format!("WGSL: --shader {} and {} of the demo's files watched", s.display(), found.saturating_sub(1))
            }
            (None, 0) => format!("WGSL: none of the demo's {watched} files is where it was built"),
            (None, n) => format!("WGSL: {n} of the demo's files watched; save an edit to see it"),
        };
        let textures = truth_textures(&self.live, &mut self.truth_textures, &r.egui);
        let progress = match &self.live {
            Some(l) if l.failed.is_some() => format!("tracing failed: {}", l.failed.as_deref().unwrap_or_default()),
            Some(l) => match &l.latest {
                Some(u) => format!(
                    "pass {} of {}, {:.1} s{}",
                    u.passes,
                    u.of,
                    u.seconds,
                    if u.passes == u.of { ", done" } else { "; the GPU's frames go on meanwhile" }
                ),
                None => "tracing the first pass on the worker threads...".into(),
            },
            None => "waiting for the view to stand still".into(),
        };
        let truth_name = self.live.as_ref().map_or(String::new(), |l| l.name.clone());
        let gpu_view = self.live.as_ref().map_or(String::new(), |l| l.gpu_sets.join(" "));
        let truth = D::TRUTH.map(|_| crate::overlay::TruthView {
            on: self.truth_on,
            name: &truth_name,
            gpu_view: &gpu_view,
            progress: &progress,
            stats: self.live.as_ref().and_then(|l| l.latest.as_ref()).map(|u| u.stats),
            images: textures,
            size: self.live.as_ref().map_or([1.0, 1.0], |l| [l.gpu.width() as f32, l.gpu.height() as f32]),
        });
        let view = OverlayView {
            demo: D::NAME,
            adapter: &adapter,
            recent: &self.recent,
            passes: &passes,
            auto: D::QUALITY.map(|_| self.manual.is_some()),
            messages: &self.messages,
            shaders: &shaders,
            truth,
        };
        let mut actions = Vec::new();
        let output = r.egui.run_ui(raw, |ui| actions = self.overlay.show(ui.ctx(), &view, &mut self.knobs));
        let mut output = output;
        r.input.handle_platform_output(&r.window, std::mem::take(&mut output.platform_output));
        if let Some(path) = std::env::var_os("LUCENT_OVERLAY_LAYOUT") {
            write_layout(std::path::Path::new(&path), &self.overlay, output.pixels_per_point)?;
        }
        for action in actions {
            self.act(action)?;
        }
        Ok((output, self.overlay.panel))
    }

    fn act(&mut self, action: Action) -> Result<(), DemoError> {
        match action {
            Action::KnobsChanged => self.knobs_changed(),
            Action::Reset => {
                self.knobs.reset();
                self.overlay.sync_files(&self.knobs);
                self.knobs_changed()
            }
            Action::ToggleAuto => {
                self.toggle_auto()?;
                self.knobs_changed()
            }
            Action::Screenshot => {
                self.shot_requested = true;
                self.request_redraw();
                Ok(())
            }
            Action::LoadFile { index, path } => self.load_file(index, &path),
            Action::ToggleTruth => {
                self.truth_on = !self.truth_on && D::TRUTH.is_some();
                self.view_changed = Instant::now() - TRUTH_SETTLE;
                self.ui_due = true;
                self.request_redraw();
                Ok(())
            }
        }
    }

    /// Puts `path` into file knob `index` and builds the demo again (a new
    /// model or sky means new meshes and textures). A file that does not
    /// load leaves the old scene and knob, and says why in the overlay.
    fn load_file(&mut self, index: usize, path: &str) -> Result<(), DemoError> {
        let name = self.knobs.specs()[index].name;
        let mut knobs = self.knobs.clone();
        let built = knobs.set(&format!("{name}={path}")).and_then(|()| match self.running.as_ref() {
            Some(r) => D::new(&r.ctx, r.config.format, &knobs).map(Some),
            None => Ok(None),
        });
        match built {
            Ok(demo) => {
                if let (Some(r), Some(demo)) = (self.running.as_mut(), demo) {
                    r.demo = demo;
                }
                self.knobs = knobs;
                self.messages.clear();
            }
            Err(e) => {
                lucent_file::note(&format!("{}: {e}", D::NAME));
                self.messages = vec![format!("{e}")];
            }
        }
        self.overlay.sync_files(&self.knobs);
        self.knobs_changed()
    }

    /// A file dropped on the window: a model for the `model` knob, an image
    /// for the `environment` knob or else the demo's first file knob.
    fn dropped(&mut self, path: &std::path::Path) -> Result<(), DemoError> {
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
        let wanted: &[&str] = match ext.as_str() {
            "obj" | "gltf" | "glb" => &["model"],
            "png" | "jpg" | "jpeg" | "hdr" => &["environment", "image_file"],
            _ => &[],
        };
        let knob = wanted.iter().find_map(|k| self.knobs.position(k));
        match knob {
            Some(index) => self.load_file(index, &path.to_string_lossy()),
            None => {
                self.messages = vec![format!(
                    "{}: {} takes no such file; drop an OBJ, glTF or GLB model{}",
                    path.display(),
                    D::NAME,
                    if self.knobs.position("environment").is_some() { ", or an HDR, PNG or JPEG sky" } else { "" }
                )];
                self.knobs_changed()
            }
        }
    }

    fn key(&mut self, key: &Key, event_loop: &ActiveEventLoop) -> Result<(), DemoError> {
        match key {
            Key::Named(NamedKey::Escape) => event_loop.exit(),
            Key::Named(NamedKey::F12) => self.act(Action::Screenshot)?,
            Key::Named(NamedKey::F1) => {
                self.overlay.visible = !self.overlay.visible;
                self.ui_due = true;
                self.request_redraw();
            }
            Key::Character(c) => match c.as_str() {
                "r" | "R" => self.act(Action::Reset)?,
                "a" | "A" => self.act(Action::ToggleAuto)?,
                "g" | "G" => self.act(Action::ToggleTruth)?,
                _ => {}
            },
            _ => {}
        }
        Ok(())
    }

    /// The live error: a truth traced for the view once it stands still,
    /// again when it changes; what arrived since the last look taken.
    fn update_truth(&mut self) {
        let (Some(truth_fn), Some(r)) = (D::TRUTH, self.running.as_ref()) else { return };
        if !self.truth_on {
            (self.live, self.truth_textures) = (None, None);
            return;
        }
        let size = r.size();
        let key = format!("{:?} {:?} {size:?}", self.knobs.assignments(), self.orbit);
        if self.live.as_ref().is_some_and(|l| l.key == key) {
            if self.live.as_mut().is_some_and(|l| l.poll()) {
                self.ui_due = true;
            }
            return;
        }
        let settled = self.view_changed + TRUTH_SETTLE;
        if Instant::now() < settled {
            self.repaint_at = Some(self.repaint_at.map_or(settled, |t| t.min(settled)));
            return;
        }
        let started = (|| {
            let truth = truth_fn(&self.knobs, &self.orbit, size)?;
            let mut knobs = self.knobs.clone();
            for s in &truth.gpu_sets {
                knobs.set(s)?;
            }
            let (gpu, _, _) = crate::render_frames_from::<D>(&r.ctx, &knobs, size, 1, self.orbit, |_, _| Ok(()))?;
            // One core stays with the window and its rasteriser.
            let threads = std::thread::available_parallelism().map_or(1, |n| n.get().saturating_sub(1).max(1));
            Ok::<_, DemoError>(truth::LiveError::start(truth, gpu, key, threads))
        })();
        self.truth_textures = None;
        self.ui_due = true;
        match started {
            Ok(live) => self.live = Some(live),
            Err(e) => {
                self.messages = vec![format!("ground truth: {e}")];
                self.truth_on = false;
            }
        }
    }

    /// The `--shader` file, once the window is open.
    fn first_shader(&mut self) -> Result<(), DemoError> {
        let Some(path) = self.opts.shader.clone() else { return Ok(()) };
        self.take_shader(watch::Changed::User(path))
    }

    /// Looks at the watched WGSL files and takes the edits naga validates.
    fn shaders_changed(&mut self) -> Result<(), DemoError> {
        let Some(r) = self.running.as_ref() else { return Ok(()) };
        let Some(live) = r.ctx.live() else { return Ok(()) };
        for change in self.watch.poll(live) {
            self.take_shader(change)?;
        }
        Ok(())
    }

    /// Checks one changed file and takes it: a model's file rebuilds the
    /// forward pipelines that hold it at the next frame, a technique's
    /// builds the demo again. A broken edit is shown and changes nothing.
    fn take_shader(&mut self, change: watch::Changed) -> Result<(), DemoError> {
        let Some(r) = self.running.as_ref() else { return Ok(()) };
        let Some(live) = r.ctx.live() else { return Ok(()) };
        let taken = match &change {
            watch::Changed::Source(path) => watch::read(&watch::source_path(path))
                .and_then(|text| live.replace(path, &text).map(|r| vec![r]).map_err(|e| e.to_string())),
            watch::Changed::User(path) => watch::read(path)
                .and_then(|text| live.replace_functions(&path.display().to_string(), &text).map_err(|e| e.to_string())),
        };
        self.ui_due = true;
        self.request_redraw();
        let replaced = match taken {
            Ok(replaced) => replaced,
            Err(e) => {
                lucent_file::note(&format!("{}: {e}", D::NAME));
                self.messages = vec![format!("shader: {e}")];
                return Ok(());
            }
        };
        let modules: usize = replaced.iter().map(|r| r.modules.len()).sum();
        let files: Vec<&str> = replaced.iter().map(|r| r.path.rsplit('/').next().unwrap_or(r.path)).collect();
        self.messages = vec![format!("shader: took {} ({modules} modules hold it)", files.join(", "))];
        self.just_replaced = replaced.iter().map(|r| r.path).collect();
        if replaced.iter().any(|r| !r.model) {
            // A technique's pipelines are made with the technique.
            let r = self.running.as_mut().expect("checked above");
            match D::new(&r.ctx, r.config.format, &self.knobs) {
                Ok(demo) => r.demo = demo,
                Err(e) => {
                    if let Some(live) = r.ctx.live() {
                        self.just_replaced.drain(..).for_each(|p| live.restore(p));
                    }
                    self.messages = vec![format!("shader: {e}; the last good shaders draw again")];
                }
            }
        }
        self.recent.clear();
        Ok(())
    }

    /// Writes frame `frame`'s image with its replay, to the first free
    /// `NAME-shot-K.png` in the screenshot folder; returns what to tell.
    fn save_shot(&self, image: &image::RgbaImage, frame: u32, adapter: String) -> Result<String, DemoError> {
        let folder = self.opts.shots.clone().unwrap_or_else(|| ".".into());
        let path = (1..)
            .map(|k| folder.join(format!("{}-shot-{k}.png", D::NAME)))
            .find(|p| !p.exists())
            .expect("some name is free");
        let size = (image.width(), image.height());
        let replay = crate::Replay {
            demo: D::NAME.to_string(),
            sets: self.knobs.assignments(),
            orbit: self.orbit,
            size,
            frame,
            adapter,
        };
        replay.write_png(&path, image)?;
        Ok(format!(
            "wrote {}; `cargo xtask demo {} --replay {}` renders it again",
            path.display(),
            D::NAME,
            path.display()
        ))
    }

    /// The A key: the cheapest setting within the budget for the scene as
    /// the knobs now describe it, or back to the knobs from before.
    fn toggle_auto(&mut self) -> Result<(), DemoError> {
        if let Some(manual) = self.manual.take() {
            self.knobs = manual;
            crate::run::say(&format!("{}: automatic quality off\n", D::NAME));
            return Ok(());
        }
        let (Some(budget), Some(space)) = (self.opts.quality, D::quality_space(&self.knobs)) else {
            let why = if D::quality_space(&self.knobs).is_some() {
                "start it with --set quality=auto:ERR to give the error budget"
            } else {
                "this demo has no quality knobs to choose"
            };
            self.messages = vec![format!("automatic quality: {why}")];
            crate::run::say(&format!("{}: automatic quality: {why}\n", D::NAME));
            return Ok(());
        };
        if self.sweep.is_some() {
            self.messages = vec!["automatic quality: the sweep is still being measured".into()];
            return Ok(());
        }
        let Some(r) = self.running.as_ref() else { return Ok(()) };
        let said = "automatic quality: measuring the quality sweep on this scene (cached for next time)";
        crate::run::say(&format!("{}: {said}...\n", D::NAME));
        self.messages = vec![format!("{said}...")];
        let line = crate::ProgressLine::default();
        let (opts, knobs, size, shown) = (self.opts.clone(), self.knobs.clone(), r.size(), line.clone());
        let worker = std::thread::Builder::new()
            .name("quality sweep".into())
            .spawn(move || {
                let ctx = crate::run::headless_context(&opts)?;
                crate::choose_shown::<D>(&ctx, &knobs, budget, size, Some(&shown))
            })
            .map_err(|e| DemoError::Usage(format!("automatic quality: cannot start its worker thread: {e}")))?;
        self.sweep =
            Some(Sweep { worker, line, shown: None, started: Instant::now(), budget, error_name: space.error });
        Ok(())
    }

    /// Shows where the sweep is, and takes its choice when it is done.
    fn poll_sweep(&mut self) -> Result<(), DemoError> {
        let Some(sweep) = self.sweep.as_mut() else { return Ok(()) };
        if !sweep.worker.is_finished() {
            // The line, and the seconds so far once a second: a step (the
            // errors against the ground truth) can take minutes.
            let so_far = sweep.started.elapsed().as_secs();
            let latest = sweep.line.latest().map(|l| format!("{l} ({so_far} s so far)"));
            if latest.is_some() && latest != sweep.shown {
                sweep.shown = latest.clone();
                self.messages = latest.into_iter().collect();
                self.ui_due = true;
                self.request_redraw();
            }
            return Ok(());
        }
        let sweep = self.sweep.take().expect("looked at above");
        let choice =
            sweep.worker.join().map_err(|_| DemoError::Internal("automatic quality's sweep worker panicked"))?;
        self.ui_due = true;
        self.request_redraw();
        let choice = match choice {
            Ok(choice) => choice,
            // A budget no setting meets, a device that would not open: said
            // in the overlay, and the knobs stay the user's.
            Err(e) => {
                self.messages = vec![format!("automatic quality: {e}")];
                crate::run::say(&format!("{}: automatic quality: {e}\n", D::NAME));
                return Ok(());
            }
        };
        let described = choice.describe(D::NAME, sweep.budget, sweep.error_name);
        crate::run::say(&described);
        self.messages = vec![format!("automatic quality: chose {}", choice.chosen.sets.join(" "))];
        self.manual = Some(self.knobs.clone());
        for s in &choice.chosen.sets {
            self.knobs.set(s)?;
        }
        self.knobs_changed()
    }

    fn handle(&mut self, event_loop: &ActiveEventLoop, event: WindowEvent) -> Result<(), DemoError> {
        let consumed = match self.running.as_mut() {
            // egui asks to repaint after every redraw; what it needs of a
            // frame it says in the frame's output instead.
            Some(_) if matches!(event, WindowEvent::RedrawRequested) => false,
            Some(r) => {
                let response = r.input.on_window_event(&r.window, &event);
                // Over the overlay the mouse is the overlay's, not the camera's.
                let at = match &event {
                    WindowEvent::CursorMoved { position, .. } => Some((position.x, position.y)),
                    _ => self.cursor,
                };
                let over = self.overlay.visible && !self.dragging && pointer_on_overlay(&r.egui, at);
                // The pointer moving over the scene changes nothing egui shows.
                let moved_elsewhere = matches!(event, WindowEvent::CursorMoved { .. }) && !over;
                if response.repaint && self.overlay.visible && !moved_elsewhere {
                    self.ui_due = true;
                    r.window.request_redraw();
                }
                // egui-winit says a pointer event is consumed from egui's
                // last pass too; for those `over` decides.
                let pointer = matches!(
                    event,
                    WindowEvent::MouseInput { .. } | WindowEvent::CursorMoved { .. } | WindowEvent::MouseWheel { .. }
                );
                if pointer { over } else { response.consumed }
            }
            None => false,
        };
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::DroppedFile(path) => self.dropped(&path)?,
            WindowEvent::Resized(size) => {
                if let Some(r) = self.running.as_mut() {
                    r.resize(size.width, size.height);
                }
                self.view_changed = Instant::now();
                self.recent.clear();
                self.request_redraw();
            }
            WindowEvent::RedrawRequested => {
                self.redraw()?;
                self.after_frame(event_loop);
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                // A focused slider or drop-down leaves the keys to the window;
                // a text field being typed in keeps the letters.
                let typing = self.running.as_ref().is_some_and(|r| r.egui.text_edit_focused());
                let letter = matches!(event.logical_key, Key::Character(_));
                if !(typing && letter) {
                    self.key(&event.logical_key, event_loop)?
                }
            }
            WindowEvent::MouseInput { state, button: MouseButton::Left, .. } => {
                self.dragging = state == ElementState::Pressed && !consumed;
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let (true, Some((x, y))) = (self.dragging, self.cursor) {
                    self.orbit.drag((position.x - x) as f32, (position.y - y) as f32);
                    self.view_changed = Instant::now();
                    self.recent.clear();
                    self.request_redraw();
                }
                self.cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { delta, .. } if !consumed => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => (p.y / 40.0) as f32,
                };
                self.orbit.zoom(lines);
                self.view_changed = Instant::now();
                self.recent.clear();
                self.request_redraw();
            }
            _ => {}
        }
        Ok(())
    }

    /// What to draw next: with `--frames N`, N frames back to back and
    /// exit; otherwise frames while the demo animates or its new setting's
    /// times are measured, then nothing until the next change.
    fn after_frame(&mut self, event_loop: &ActiveEventLoop) {
        let Some(r) = &self.running else { return };
        if self.opts.frames > 1 {
            if self.frames_drawn >= self.opts.frames {
                event_loop.exit();
            } else {
                r.window.request_redraw();
            }
        } else if r.demo.animating() || self.recent.len() < MEASURE_FRAMES {
            r.window.request_redraw();
        } else if self.recent.len() == MEASURE_FRAMES {
            // The new setting is measured: one more frame shows its figures.
            self.ui_due = true;
            r.window.request_redraw();
        }
    }
}

/// The live error's three images as egui textures, loaded again when a new
/// pass arrived.
fn truth_textures(
    live: &Option<truth::LiveError>,
    textures: &mut Option<([egui::TextureHandle; 3], u32)>,
    egui: &egui::Context,
) -> Option<[egui::TextureId; 3]> {
    let live = live.as_ref()?;
    let update = live.latest.as_ref()?;
    if textures.as_ref().is_none_or(|(_, passes)| *passes != update.passes) {
        let rgba = |i: &image::RgbaImage| {
            egui::ColorImage::from_rgba_unmultiplied([i.width() as usize, i.height() as usize], i.as_raw())
        };
        let diff = image::DynamicImage::ImageRgb8(update.difference.clone()).to_rgba8();
        let load = |name: &str, image: egui::ColorImage| egui.load_texture(name, image, egui::TextureOptions::LINEAR);
        let handles =
            [load("gpu", rgba(&live.gpu)), load("truth", rgba(&update.truth)), load("difference", rgba(&diff))];
        *textures = Some((handles, update.passes));
    }
    textures.as_ref().map(|(h, _)| [h[0].id(), h[1].id(), h[2].id()])
}

/// The test hook `LUCENT_OVERLAY_LAYOUT=FILE`: after each pass of egui, where
/// the panel and each widget are, one `name x y width height` a line in
/// window pixels, so that a test drives the overlay with real pointer
/// events at the right places.
fn write_layout(path: &std::path::Path, overlay: &Overlay, pixels_per_point: f32) -> Result<(), DemoError> {
    let mut text = String::new();
    for (name, r) in overlay.panel.iter().map(|p| ("panel".to_string(), *p)).chain(overlay.layout.iter().cloned()) {
        let r = r * pixels_per_point;
        text += &format!("{name}\t{}\t{}\t{}\t{}\n", r.min.x, r.min.y, r.width(), r.height());
    }
    crate::write_atomically(path, |w| std::io::Write::write_all(w, text.as_bytes()))
}

fn aspect((w, h): (u32, u32)) -> f32 {
    w.max(1) as f32 / h.max(1) as f32
}

impl<D: Demo> ApplicationHandler for App<D> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() {
            return;
        }
        match Running::<D>::open(event_loop, &self.opts, &self.knobs) {
            Ok(r) => {
                crate::run::say(&format!("{}: {} on {}\n", D::NAME, KEYS, r.ctx.describe()));
                let extra = D::extra_keys();
                if !extra.is_empty() {
                    crate::run::say(&format!("{}: {extra}\n", D::NAME));
                }
                r.window.request_redraw();
                self.running = Some(r);
                if let Err(e) = self.first_shader() {
                    self.error = Some(e);
                    event_loop.exit();
                    return;
                }
                // --set quality=auto:ERR starts with automatic quality on.
                if self.opts.quality.is_some()
                    && let Err(e) = self.act(Action::ToggleAuto)
                {
                    self.error = Some(e);
                    event_loop.exit();
                }
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        if let Err(e) = self.handle(event_loop, event) {
            self.error = Some(e);
            event_loop.exit();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if self.live.as_mut().is_some_and(|l| l.poll()) {
            self.ui_due = true;
            self.request_redraw();
        }
        if let Err(e) = self.poll_sweep() {
            self.error = Some(e);
            event_loop.exit();
            return;
        }
        if Instant::now() >= self.watch.next
            && let Err(e) = self.shaders_changed()
        {
            self.error = Some(e);
            event_loop.exit();
            return;
        }
        if self.repaint_at.is_some_and(|at| at <= Instant::now()) {
            self.repaint_at = None;
            self.ui_due = true;
            self.request_redraw();
        }
        // Wake for egui's next repaint or the next look at the watched files.
        let mut wake = self.repaint_at.map_or(self.watch.next, |at| at.min(self.watch.next));
        if self.sweep.is_some() {
            wake = wake.min(Instant::now() + SWEEP_POLL);
        }
        event_loop.set_control_flow(ControlFlow::WaitUntil(wake));
    }
}

/// `--window`: runs `D` interactively until the window closes.
pub fn run_window<D: Demo>(opts: &Options, knobs: Knobs) -> Result<(), DemoError> {
    let event_loop = EventLoop::new().map_err(|e| DemoError::Window(window_error(&e.to_string())))?;
    event_loop.set_control_flow(ControlFlow::Wait);
    let mut app = App::<D> {
        opts: opts.clone(),
        overlay: Overlay::new(&knobs, !opts.no_overlay),
        knobs,
        orbit: D::initial_view(),
        dragging: false,
        cursor: None,
        running: None,
        error: None,
        times: FrameTimes::default(),
        recent: RecentFrames::new(RECENT_FRAMES),
        frames_drawn: 0,
        manual: None,
        sweep: None,
        messages: Vec::new(),
        repaint_at: None,
        shot_requested: false,
        ui_due: true,
        last_ui: None,
        watch: watch::Watch::new(opts.shader.clone()),
        just_replaced: Vec::new(),
        truth_on: opts.truth && D::TRUTH.is_some(),
        live: None,
        truth_textures: None,
        view_changed: Instant::now(),
    };
    event_loop.run_app(&mut app).map_err(|e| DemoError::Window(window_error(&e.to_string())))?;
    if let Some(e) = app.error {
        return Err(e);
    }
    if opts.frames > 1
        && let Some(r) = &app.running
    {
        app.times.set_note(r.demo.report());
        let mut passes = r.demo.passes();
        passes.extend(["overlay ui", "overlay"]);
        crate::run::say(&app.times.report(&passes, &r.ctx.describe()));
    }
    Ok(())
}

/// winit's error as a user should read it: without the "os error at
/// SOURCE-FILE:LINE:" of its own source it prefixes, and naming the
/// display it could not reach.
pub(crate) fn window_error(winit: &str) -> String {
    let said = match winit.find(".rs:") {
        Some(at) => {
            let rest = &winit[at + 4..];
            rest.split_once(": ").map_or(rest, |(_, m)| m).to_string()
        }
        None => winit.to_string(),
    };
    let said = said.trim_end_matches('.').to_string();
    match std::env::var("DISPLAY") {
        Ok(display) if said.contains("X server") => format!("{said} at DISPLAY={display}"),
        _ => said,
    }
}

/// Whether the pointer at window pixel `at` is the overlay's: over one of
/// its windows or drop-downs where egui last laid them out, or held by one
/// of its widgets (a slider being dragged). Decided from the position the
/// event brings, not from egui's hover state, which is only as new as
/// egui's last pass: a press that comes right after a move off the panel,
/// before a frame ran egui again (a fast hand, or a busy machine), would
/// otherwise still be the panel's and not orbit the camera, and a press
/// right after a move onto a button would orbit it.
fn pointer_on_overlay(egui: &egui::Context, at: Option<(f64, f64)>) -> bool {
    if egui.egui_is_using_pointer() {
        return true;
    }
    let Some((x, y)) = at else { return egui.egui_wants_pointer_input() };
    let per_point = f64::from(egui.pixels_per_point());
    // egui keeps a background layer under the whole screen; the overlay's
    // windows and drop-downs are above it.
    let layer = egui.layer_id_at(egui::pos2((x / per_point) as f32, (y / per_point) as f32));
    layer.is_some_and(|l| l.order != egui::Order::Background)
}
