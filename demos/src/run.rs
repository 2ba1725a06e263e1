//! The demo binaries' runner: the command line, then headless or a window.

use crate::{Demo, DemoError, Knobs, Options, knobs_for, render_frames_from, usage};
use lucent_gpu::GpuContext;

/// The `main` of every demo binary: parses the command line, runs the demo
/// headless or in a window, and turns every error into a message and exit
/// status 2 instead of a panic. What it prints goes out at the end, through
/// lucent-file: a reader that has gone (`--knobs | head -1`) ends the
/// program quietly, a standard output that fails otherwise is status 2.
pub fn main_for<D: Demo>() {
    let result = Options::parse(std::env::args().skip(1)).and_then(|mut opts| {
        if opts.help {
            return Ok(usage(D::NAME, &D::knob_table()));
        }
        for (flag, knob, file, demos) in [
            ("--model", "model", opts.model.take(), crate::cli::MODEL_DEMOS),
            ("--environment", "environment", opts.environment.take(), crate::cli::ENVIRONMENT_DEMOS),
        ] {
            let Some(file) = file else { continue };
            if !D::knob_table().iter().any(|k| k.name == knob) {
                return Err(DemoError::Usage(format!("demo {} does not take {flag}; it is for {demos}", D::NAME)));
            }
            opts.sets.push(format!("{knob}={file}"));
        }
        if let Some(shot) = opts.replay.clone() {
            replaying::<D>(&mut opts, &shot)?;
        }
        let knobs = knobs_for::<D>(&opts.sets)?;
        if opts.quality.is_some() {
            has_quality::<D>(&knobs)?;
        }
        if opts.list_knobs {
            return Ok(knobs.to_string());
        }
        let has_display = std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some();
        if opts.window || (opts.out.is_none() && opts.replay.is_none() && has_display) {
            window::<D>(&opts, knobs).map(|()| String::new())
        } else {
            run_headless::<D>(&opts, knobs)
        }
    });
    let failed = match result.map(|text| lucent_file::print(&text)) {
        Ok(Ok(())) => return,
        Ok(Err(e)) if e.is_closed_pipe() => return,
        Ok(Err(e)) => e.to_string(),
        Err(e) => e.to_string(),
    };
    lucent_file::note(&format!("{}: {failed}", D::NAME));
    std::process::exit(2);
}

/// Fails unless `D` has automatic quality for `knobs` in this build.
#[cfg(feature = "truth")]
fn has_quality<D: Demo>(knobs: &Knobs) -> Result<(), DemoError> {
    match D::quality_space(knobs) {
        Some(_) => Ok(()),
        None => Err(DemoError::Usage(format!(
            "demo {} has no automatic quality; set its knobs yourself (see --knobs), or drop quality=auto",
            D::NAME
        ))),
    }
}

/// Automatic quality measures with the ground truths, which a build
/// without the `truth` feature leaves out so that a first image compiles
/// sooner.
#[cfg(not(feature = "truth"))]
fn has_quality<D: Demo>(_: &Knobs) -> Result<(), DemoError> {
    Err(DemoError::Usage(format!(
        "quality=auto needs the ground truths, and this {name} was built without them (feature `truth`): \
         run it through `cargo xtask demo {name} ...`, which builds them in when quality=auto is set, \
         or build it with `cargo build -p lucent-demos --features truth --bin {name}`",
        name = D::NAME
    )))
}

/// `quality=auto:ERR`: sets the chosen quality knobs and says what was chosen.
#[cfg(feature = "truth")]
fn choose_quality<D: Demo>(opts: &Options, ctx: &GpuContext, mut knobs: Knobs) -> Result<(Knobs, String), DemoError> {
    let (Some(budget), Some(space)) = (opts.quality, D::quality_space(&knobs)) else {
        return Ok((knobs, String::new()));
    };
    let choice = crate::choose::<D>(ctx, &knobs, budget, opts.size)?;
    for s in &choice.chosen.sets {
        knobs.set(s)?;
    }
    let said = choice.describe(D::NAME, budget, space.error);
    Ok((knobs, said))
}

#[cfg(feature = "window")]
fn window<D: Demo>(opts: &Options, knobs: Knobs) -> Result<(), DemoError> {
    crate::run_window::<D>(opts, knobs)
}

/// Built without the `window` feature (as `cargo xtask demo` builds headless
/// runs): say how to get a window instead of opening none.
#[cfg(not(feature = "window"))]
fn window<D: Demo>(opts: &Options, knobs: Knobs) -> Result<(), DemoError> {
    if !opts.window {
        // No --out but a display: headless is what this build can do.
        return run_headless::<D>(opts, knobs).map(|report| say(&report));
    }
    Err(DemoError::Usage(format!(
        "this build of {} has no window (the `window` feature is off); run `cargo xtask demo {} --window`, \
         or render headless with --out FILE.png",
        D::NAME,
        D::NAME
    )))
}

/// `--replay SHOT.png`: the screenshot's knobs (before the command line's
/// own `--set`s), camera, size and frame count.
fn replaying<D: Demo>(opts: &mut Options, shot: &std::path::Path) -> Result<(), DemoError> {
    let replay = crate::Replay::read(shot)?;
    if replay.demo != D::NAME {
        return Err(DemoError::Usage(format!(
            "--replay {}: the screenshot is of {}, not {}; run `cargo xtask demo {} --replay {}`",
            shot.display(),
            replay.demo,
            D::NAME,
            replay.demo,
            shot.display()
        )));
    }
    opts.sets = replay.sets.iter().cloned().chain(opts.sets.drain(..)).collect();
    opts.orbit = Some(replay.orbit);
    opts.size = replay.size;
    opts.frames = replay.frame;
    Ok(())
}

/// The adapter request of `opts`: `--backend` over `WGPU_BACKEND`.
pub fn adapter_request(opts: &Options) -> Result<lucent_gpu::AdapterRequest, DemoError> {
    Ok(lucent_gpu::AdapterRequest::from_option_or_env(opts.backend.as_deref())?)
}

/// `--out`: renders headless, writes the PNG and returns what to print.
pub fn run_headless<D: Demo>(opts: &Options, knobs: Knobs) -> Result<String, DemoError> {
    let out = opts.check_output(D::NAME)?;
    let ctx = headless_context(opts)?;
    #[cfg(feature = "truth")]
    let (knobs, chose) = choose_quality::<D>(opts, &ctx, knobs)?;
    #[cfg(not(feature = "truth"))]
    let chose = String::new();
    let mut bare = if opts.bare { Some(crate::bare::BareTwin::new::<D>(opts, &ctx, &knobs)?) } else { None };
    // Each frame is followed by its bare twin, so both see the same load.
    let view = opts.orbit.unwrap_or_else(D::initial_view);
    let mut progress = lucent_lecture::Progress::new(format!("{}: frames", D::NAME), u64::from(opts.frames));
    let (image, times, passes) = render_frames_from::<D>(&ctx, &knobs, opts.size, opts.frames, view, |i, _| {
        progress.step(&format!("frame {}", i + 1));
        match &mut bare {
            Some(twin) => twin.run(&ctx),
            None => Ok(()),
        }
    })?;
    crate::output::write_png(&out, &image)?;
    let mut report = chose;
    report +=
        &format!("{}: wrote {} ({}x{}) on {}\n", D::NAME, out.display(), opts.size.0, opts.size.1, ctx.describe());
    if opts.frames > 1 {
        report += &times.report(&passes, &ctx.describe());
    }
    if let Some(twin) = &bare {
        report += &twin.report(u64::from(opts.size.0) * u64::from(opts.size.1));
    }
    Ok(report)
}

/// A headless context for `opts`: its backend, and `--shader`'s functions
/// in place of the lighting models' (the window's quality sweep measures
/// on one of these too). The file is read before a device is opened and
/// checked by naga once it is: a broken file is an error with its line and
/// column, exit status 2.
pub(crate) fn headless_context(opts: &Options) -> Result<GpuContext, DemoError> {
    let shader = match &opts.shader {
        Some(path) => Some((
            path,
            crate::output::read_wgsl(path).map_err(|reason| DemoError::Usage(format!("--shader: {reason}")))?,
        )),
        None => None,
    };
    let mut ctx = GpuContext::headless(&adapter_request(opts)?)?;
    if let Some((path, text)) = shader {
        ctx = ctx.live_shaders_with(&lucent_multipass::wgsl_files());
        ctx.live().expect("made live").replace_functions(&path.display().to_string(), &text)?;
    }
    Ok(ctx)
}

/// Prints what the window (or a headless run inside it) reports as it goes;
/// a standard output that is gone or full is no reason to stop drawing.
pub(crate) fn say(text: &str) {
    let _ = lucent_file::print(text);
}

#[cfg(all(test, not(feature = "truth")))]
mod tests {
    /// A build without the ground truths (what `cargo xtask demo` builds
    /// unless quality=auto is set) answers quality=auto with how to get
    /// them, not with a panic or a silent manual setting.
    #[test]
    fn quality_auto_without_the_truths_says_how_to_build_them() {
        let knobs = crate::knobs_for::<crate::HwShadowMap>(&[]).unwrap();
        let e = super::has_quality::<crate::HwShadowMap>(&knobs).unwrap_err().to_string();
        assert!(e.contains("cargo xtask demo hwshadowmap") && e.contains("--features truth"), "{e}");
    }

    /// Nor the glTF reader, unless `--model` names a glTF file: a glTF model
    /// given to this build says how to build it in.
    #[test]
    #[cfg(not(feature = "gltf"))]
    fn a_gltf_model_without_the_reader_says_how_to_build_it() {
        let e = lucent_lecture::user_files::load_model(std::path::Path::new("Duck.gltf")).unwrap_err().to_string();
        assert!(e.contains("Duck.gltf") && e.contains("cargo xtask demo") && e.contains("--features gltf"), "{e}");
    }

    /// The same build has no operation counting either (lucent-gpu's
    /// `measure` feature): `--bare` says which build has it, before any
    /// frame is drawn or file written.
    #[test]
    #[cfg(not(feature = "measure"))]
    #[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
    fn bare_without_measurement_says_which_build_has_it() {
        let out = std::env::temp_dir().join(format!("lucent-bare-absent-{}.png", std::process::id()));
        let opts = crate::Options { out: Some(out.clone()), frames: 2, bare: true, ..Default::default() };
        let knobs = crate::knobs_for::<crate::Diffuse>(&[]).unwrap();
        let e = super::run_headless::<crate::Diffuse>(&opts, knobs).unwrap_err().to_string();
        assert!(e.contains("cargo xtask bench --demos diffuse") && e.contains("--features measure"), "{e}");
        assert!(!out.exists(), "no image is written for a run that cannot do what was asked");
    }
}
