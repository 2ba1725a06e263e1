//! The command line shared by every demo.

use crate::DemoError;
use std::path::PathBuf;

/// The most frames `--frames` takes: a frame-time median settles within a
/// few hundred, and a count in the billions is a typo that would run for
/// days (at 100,000 a 512x512 frame of 20 ms runs half an hour, with its
/// progress on standard error).
pub(crate) const MAX_FRAMES: u32 = 100_000;

/// Parsed demo options.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// `--out FILE.png`: render headless to this file.
    pub out: Option<PathBuf>,
    /// `--window`: open an interactive window.
    pub window: bool,
    /// `--size WxH`.
    pub size: (u32, u32),
    /// `--frames N`: frames to render (and time).
    pub frames: u32,
    /// `--bare`: with `--frames`, also time the frame's counted work done
    /// bare (`lucent_gpu::BareFrame`), interleaved with the frames.
    pub bare: bool,
    /// `--backend vulkan|gl`: overrides `WGPU_BACKEND`.
    pub backend: Option<String>,
    /// `--set name=value`, in order.
    pub sets: Vec<String>,
    /// `--set quality=auto:ERR`: choose the quality knobs by the error
    /// budget ERR (see `lucent_demos::choose`).
    pub quality: Option<f64>,
    /// `--knobs`: list the knobs and exit.
    pub list_knobs: bool,
    /// `--model FILE`: the `model` knob, for the demos that have it.
    pub model: Option<String>,
    /// `--environment FILE`: the `environment` knob, for the cube-map demos.
    pub environment: Option<String>,
    /// `--shader FILE`: WGSL functions in place of the demo's lighting-model
    /// functions of the same names (watched for edits in the window).
    pub shader: Option<PathBuf>,
    /// `--replay FILE.png`: render the image a window's screenshot was
    /// made from (its knobs, camera, size and frame), headless.
    pub replay: Option<PathBuf>,
    /// `--no-overlay`: the window starts with its overlay hidden (F1 shows it).
    pub no_overlay: bool,
    /// `--truth`: the window starts with the live error on (G turns it off).
    pub truth: bool,
    /// `--shots DIR`: where the window's F12 writes screenshots (default:
    /// the current folder).
    pub shots: Option<PathBuf>,
    /// The camera to render from instead of the demo's initial view (a
    /// replay's).
    pub orbit: Option<crate::Orbit>,
    /// `--help`.
    pub help: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            out: None,
            window: false,
            size: (512, 512),
            frames: 1,
            bare: false,
            backend: None,
            sets: Vec::new(),
            quality: None,
            list_knobs: false,
            model: None,
            environment: None,
            shader: None,
            replay: None,
            shots: None,
            no_overlay: false,
            truth: false,
            orbit: None,
            help: false,
        }
    }
}

/// The usage text of demo `name`, saying whether it takes `--model` and
/// `--environment` (`knobs` are its knob table).
pub fn usage(name: &str, knobs: &[crate::KnobSpec]) -> String {
    let has = |knob: &str| knobs.iter().any(|k| k.name == knob);
    let takes = |knob: &str, demos: &str| {
        if has(knob) {
            format!("\n                   {name} takes it")
        } else {
            format!("\n                   {name} does not take it; it is for {demos}")
        }
    };
    let model = takes("model", MODEL_DEMOS);
    let environment = takes("environment", ENVIRONMENT_DEMOS);
    format!(
        "usage: {name} [--out FILE.png | --window] [--size WxH] [--frames N [--bare]] [--backend vulkan|gl]\n\
         \x20           [--set knob=value]... [--knobs] [--replay SHOT.png]\n\n\
         \x20 --out FILE.png   render headless and write a PNG (the default when there is no display: {name}.png)\n\
         \x20 --window         open a window: the overlay (F1) has every knob, the frame and pass times;\n\
         \x20                  drag to orbit, wheel to zoom, F12 writes a screenshot that --replay renders\n\
         \x20 --size WxH       image or window size (default 512x512)\n\
         \x20 --frames N       render N frames (1 to 100000) and print the median frame time (default 1)\n\
         \x20 --bare           with --frames: also time the frame's counted work done bare (full-screen\n\
         \x20                  passes of the same invocations, arithmetic and fetches), after each frame\n\
         \x20 --backend B      vulkan or gl; overrides WGPU_BACKEND (WGPU_ADAPTER_NAME picks a device)\n\
         \x20 --set k=v        set a knob; repeatable\n\
         \x20 --set quality=auto:ERR\n\
         \x20                  (demos with quality knobs) the cheapest setting whose error against the\n\
         \x20                  ground truth is within ERR, from a sweep on this scene, cached on disk\n\
         \x20 --knobs          list every knob with its range and default\n\
         \x20 --model FILE     your own OBJ, glTF or GLB model in place of the demo's objects, framed by\n\
         \x20                  their bounds, with their materials (the same as --set model=FILE){model}\n\
         \x20 --environment FILE\n\
         \x20                  your own sky for the cube-map demos: an HDR, PNG or JPEG equirectangular\n\
         \x20                  panorama (2:1) or horizontal cross (4:3){environment}\n\
         \x20 --no-overlay     start the window with its overlay hidden (F1 shows it)\n\
         \x20 --truth          start the window with the live error on: the view's ground truth traced on\n\
         \x20                  worker threads and compared with the GPU's image (G turns it off)\n\
         \x20 --shots DIR      where the window's F12 writes its screenshots (default: the current folder)\n\
         \x20 --shader FILE    WGSL functions that take the place of the demo's lighting-model functions\n\
         \x20                  of the same names (copy one, with its signature, from its file in\n\
         \x20                  crates/lucent-light/src; demos/shaders/half-lambert.wgsl is one); the\n\
         \x20                  window watches it and the demo's own WGSL files, and takes each edit that\n\
         \x20                  naga validates, or shows the error and keeps drawing\n\
         \x20 --replay SHOT.png\n\
         \x20                  render headless the image a window's F12 screenshot was made from (the\n\
         \x20                  knobs, camera, size and frame stored in it); --set applies on top\n"
    )
}

/// The demos that take `--model`.
pub(crate) const MODEL_DEMOS: &str = "every demo but texture (whose subject is its plane's filtering)";
/// The demos that take `--environment`.
pub(crate) const ENVIRONMENT_DEMOS: &str = "envmap, fresnel, glsldispersion";

fn parse_size(s: &str) -> Result<(u32, u32), DemoError> {
    let bad = || DemoError::Usage(format!("--size expects WxH with each side in 1..=8192, such as 512x512; got {s:?}"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(1..=8192).contains(&w) || !(1..=8192).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

impl Options {
    /// One `--set`: a knob, or `quality=auto:ERR`.
    fn set(&mut self, assignment: String) -> Result<(), DemoError> {
        match assignment.strip_prefix("quality=") {
            Some(value) => self.quality = Some(crate::parse_quality(value)?),
            None => self.sets.push(assignment),
        }
        Ok(())
    }

    /// Parses the arguments after the program name.
    pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Self, DemoError> {
        let mut o = Options::default();
        let mut sized = false;
        let mut args = args.into_iter();
        while let Some(arg) = args.next() {
            // Accept both "--flag value" and "--flag=value".
            let (flag, inline) = match arg.split_once('=') {
                Some((f, v)) if f.starts_with("--") && f != "--set" => (f.to_string(), Some(v.to_string())),
                _ => (arg.clone(), None),
            };
            let mut value = |what: &str| -> Result<String, DemoError> {
                inline.clone().or_else(|| args.next()).ok_or_else(|| DemoError::Usage(format!("{flag} needs {what}")))
            };
            match flag.as_str() {
                "--out" | "-o" => o.out = Some(PathBuf::from(value("a file name such as out.png")?)),
                "--window" => o.window = true,
                "--size" => {
                    o.size = parse_size(&value("WxH")?)?;
                    sized = true;
                }
                "--frames" => {
                    let v = value("a frame count")?;
                    o.frames = v.parse().ok().filter(|n| (1..=MAX_FRAMES).contains(n)).ok_or_else(|| {
                        DemoError::Usage(format!(
                            "--frames expects a whole number from 1 to {MAX_FRAMES}, got {v:?}; timings settle within a few hundred"
                        ))
                    })?;
                }
                "--bare" => o.bare = true,
                "--backend" => o.backend = Some(value("vulkan or gl")?),
                "--set" => o.set(value("knob=value")?)?,
                s if s.starts_with("--set=") => o.set(s["--set=".len()..].to_string())?,
                "--knobs" => o.list_knobs = true,
                "--model" => o.model = Some(value("an OBJ, glTF or GLB file")?),
                "--environment" => o.environment = Some(value("an HDR, PNG or JPEG panorama or cube cross")?),
                "--shader" => o.shader = Some(PathBuf::from(value("a WGSL file of lighting-model functions")?)),
                "--no-overlay" => o.no_overlay = true,
                "--truth" => o.truth = true,
                "--shots" => o.shots = Some(PathBuf::from(value("a folder for the window's screenshots")?)),
                "--replay" => o.replay = Some(PathBuf::from(value("a screenshot such as hwshadowmap-1.png")?)),
                "--help" | "-h" => o.help = true,
                other => return Err(DemoError::Usage(format!("unknown argument {other:?}; see --help"))),
            }
        }
        if o.window && o.out.is_some() {
            return Err(DemoError::Usage("--window and --out exclude each other; pick one".into()));
        }
        if let Some(out) = &o.out {
            check_png_name(out)?;
        }
        if o.replay.is_some() && (o.window || sized) {
            return Err(DemoError::Usage(
                "--replay renders headless at the screenshot's size and frame; drop --window and --size".into(),
            ));
        }
        if o.bare && (o.frames < 2 || o.window) {
            return Err(DemoError::Usage(
                "--bare times frames headless: give it with --frames N (N >= 2) and without --window".into(),
            ));
        }
        Ok(o)
    }

    /// Checks, before anything is rendered, that `--out` (or the default
    /// `NAME.png`) can be written: its folder exists and takes a new file.
    /// A bad path found only after every frame was drawn wastes the run.
    pub fn check_output(&self, default_name: &str) -> Result<PathBuf, DemoError> {
        let out = self.out.clone().unwrap_or_else(|| format!("{default_name}.png").into());
        check_png_name(&out)?;
        let folder = match out.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let unwritable = |reason: String| DemoError::Output { path: out.display().to_string(), reason };
        // Found now, not after every frame was drawn.
        if out.file_name().is_some_and(|n| n.len() > 255) {
            return Err(unwritable(
                "its name is longer than the 255 bytes a file name may have; choose a shorter one".into(),
            ));
        }
        if std::fs::metadata(&out).is_ok_and(|m| m.permissions().readonly()) {
            return Err(unwritable(
                "it exists and is read-only, so lucent leaves it alone; make it writable or choose another name".into(),
            ));
        }
        if !folder.is_dir() {
            let what = if folder.exists() { "is a file, not a folder" } else { "does not exist" };
            return Err(unwritable(format!("{} {what}; create the folder or write somewhere else", folder.display())));
        }
        // Writing a probe file is the only check that holds for every kind
        // of permission (modes, read-only mounts, ACLs).
        let probe = folder.join(format!(".{default_name}-{}.lucent-write-check", std::process::id()));
        std::fs::write(&probe, b"").map_err(|e| {
            unwritable(format!("the folder {} takes no new file ({e}); pick a writable one", folder.display()))
        })?;
        let _ = std::fs::remove_file(&probe);
        Ok(out)
    }
}

/// lucent writes PNG only (8-bit sRGB with alpha, lossless, as the goldens).
fn check_png_name(out: &std::path::Path) -> Result<(), DemoError> {
    let png = out.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if png {
        Ok(())
    } else {
        Err(DemoError::Usage(format!(
            "--out {}: lucent writes PNG images only; give a file name ending in .png",
            out.display()
        )))
    }
}
