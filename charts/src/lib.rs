//! The sweeps behind `cargo xtask chart`: each technique's quality knobs
//! run over a grid, every setting timed on the GPU and measured against the
//! technique's ground truth, then drawn by `lucent_eval::write_chart`; and
//! charts of a technique's error against one of its inputs, drawn by
//! `lucent_eval::write_series_chart`.
//!
//! A sweep is a function returning a [`Sweep`] (cost against error) or a
//! [`SeriesChart`] (lines of one quantity against another); adding one is
//! adding a module under `sweeps/` and a line to [`SWEEPS`]. Sweeps that
//! need no GPU are [`Runner::Cpu`], and the runner opens a GPU context only
//! when a chosen sweep needs one.

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

pub mod sweeps;

use lucent_eval::{Sweep, write_chart, write_interval_chart, write_series_chart};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Lines of y against x, one per named series, as `write_series_chart`
/// draws them.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesChart {
    /// Name, used for files (`target/charts/NAME.svg`).
    pub name: String,
    /// The chart's caption.
    pub title: String,
    /// What x is.
    pub x_label: String,
    /// What y is.
    pub y_label: String,
    /// `(name, points)` per line, in legend order.
    pub series: Vec<(String, Vec<(f64, f64)>)>,
    /// Whether the y axis is logarithmic.
    pub log_y: bool,
}

/// Lines of a measured median against x with their intervals, as
/// `write_interval_chart` draws them (speed against scene size, say).
#[derive(Clone, Debug, PartialEq)]
pub struct IntervalChart {
    /// Name, used for files.
    pub name: String,
    /// The chart's caption.
    pub title: String,
    /// What x is.
    pub x_label: String,
    /// What y is.
    pub y_label: String,
    /// `(name, points)` per line, each point a median with its interval.
    pub series: Vec<(String, Vec<(f64, lucent_eval::Interval)>)>,
    /// Whether the y axis is logarithmic (costs over decades of scene size).
    pub log_y: bool,
}

/// What a sweep produces.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepOutput {
    /// Cost against error, with its Pareto front.
    Pareto(Sweep),
    /// Lines of one quantity against another.
    Series(SeriesChart),
    /// Lines of measured medians with intervals.
    Intervals(IntervalChart),
}

impl From<IntervalChart> for SweepOutput {
    fn from(s: IntervalChart) -> Self {
        SweepOutput::Intervals(s)
    }
}

impl From<Sweep> for SweepOutput {
    fn from(s: Sweep) -> Self {
        SweepOutput::Pareto(s)
    }
}

impl From<SeriesChart> for SweepOutput {
    fn from(s: SeriesChart) -> Self {
        SweepOutput::Series(s)
    }
}

impl SweepOutput {
    /// Writes `DIR/NAME.{svg,png,csv}` and returns the line the runner
    /// prints about it.
    pub fn write(&self, name: &str, out: &Path) -> Result<String, String> {
        let list = |files: [PathBuf; 3]| files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(", ");
        match self {
            SweepOutput::Pareto(sweep) => {
                let files = write_chart(sweep, out).map_err(|e| e.to_string())?;
                let front: Vec<&str> = sweep.pareto_front().iter().map(|&i| sweep.points[i].label.as_str()).collect();
                Ok(format!(
                    "{name}: {} points, Pareto front {}; wrote {}",
                    sweep.points.len(),
                    front.join(" -> "),
                    list(files)
                ))
            }
            SweepOutput::Series(c) => {
                let files = write_series_chart(&c.name, &c.title, &c.x_label, &c.y_label, &c.series, c.log_y, out)
                    .map_err(|e| e.to_string())?;
                let points: usize = c.series.iter().map(|(_, p)| p.len()).sum();
                Ok(format!("{name}: {} series, {points} points; wrote {}", c.series.len(), list(files)))
            }
            SweepOutput::Intervals(c) => {
                let files = write_interval_chart(&c.name, &c.title, &c.x_label, &c.y_label, &c.series, c.log_y, out)
                    .map_err(|e| e.to_string())?;
                let points: usize = c.series.iter().map(|(_, p)| p.len()).sum();
                Ok(format!("{name}: {} series, {points} medians with intervals; wrote {}", c.series.len(), list(files)))
            }
        }
    }
}

/// How a sweep runs.
#[derive(Clone, Copy)]
pub enum Runner {
    /// It times or evaluates on the GPU.
    Gpu(fn(&GpuContext) -> Result<SweepOutput, String>),
    /// It runs on the CPU alone.
    Cpu(fn() -> Result<SweepOutput, String>),
}

/// A named sweep.
pub struct SweepDef {
    /// Name on the command line and in file names.
    pub name: &'static str,
    /// What it shows, for `index.md`.
    pub about: &'static str,
    /// Runs it.
    pub run: Runner,
}

/// Every sweep, in the order `all` runs them.
pub const SWEEPS: &[SweepDef] = &[
    SweepDef {
        name: "shiny",
        about: "the Phong exponent: WGSL `pow` against the f64 value, and the forward pass's GPU time",
        run: Runner::Gpu(|ctx| sweeps::shiny::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "diffuse",
        about: "the diffuse scene at 128, 256 and 512 pixels: FLIP mean against the ray-traced reference, and the forward pass's GPU time",
        run: Runner::Gpu(|ctx| sweeps::diffuse::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "msaa",
        about: "multisampling: diffuse, reflection and hwshadowmap (its visibility view) at 256x256 at every msaa count the adapter draws, FLIP against lucent-reference's 64-sample picture over the pixels that straddle a silhouette (the interior's in the CSV), against the frame's wall time and counted invocations",
        run: Runner::Gpu(|ctx| sweeps::msaa::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "thinfilm",
        about: "thin-film colour of a soap film (1.33 in air) by RGB, the fringe texture and N = 4 to 128 wavelengths: mean CIEDE2000 against lucent-reference's spectral film (exact reflectance every 1 nm, tabulated CIE 1931 functions) over 0 to 2000 nm and n.v = 1, 0.8, 0.6, 0.4, and the GPU time of a forward pass drawing a 256x256 bubble",
        run: Runner::Gpu(|ctx| sweeps::thin_film::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "thinfilm-thickness",
        about: "the same thin-film errors against film thickness (mean over the four view cosines), one line per method; CPU only",
        run: Runner::Cpu(|| sweeps::thin_film::run_thickness().map(Into::into)),
    },
    SweepDef {
        name: "cie-fit",
        about: "the analytic fit of the CIE 1931 functions that the real-time spectral methods use, minus the tabulated 1 nm functions that lucent-reference integrates with, as a fraction of each function's peak; CPU only",
        run: Runner::Cpu(|| sweeps::cie::run_fit().map(Into::into)),
    },
    SweepDef {
        name: "kajiyakay",
        about: "Kajiya-Kay anisotropy: the analytic WGSL against f64, and the lookup table at 4 to 256 texels a side against the analytic model (exponent 48), against the GPU time of the `hlslanis` forward pass at 256x256",
        run: Runner::Gpu(|ctx| sweeps::kajiya_kay::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "mipmap",
        about: "texture filtering on the `texture` demo's receding checker plane: nearest and bilinear level 0, nearest-level and trilinear mipmaps, FLIP mean against an 8x8-supersampled trilinear reference (box-averaged in linear light), against the GPU time of the forward pass at 256x256",
        run: Runner::Gpu(|ctx| sweeps::mipmap::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "fresnel",
        about: "Schlick against exact Fresnel over every angle (0 to 90 degrees) and index of the demo's knob (1.0 to 2.5), from outside and from inside (total internal reflection included): the largest error of Schlick, of the naive Schlick inside, and of the exact formula in f32 on the GPU, against the GPU time of a compute pass evaluating each on 1.08M inputs (means in the CSV)",
        run: Runner::Gpu(|ctx| sweeps::fresnel::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "fresnel-index",
        about: "Schlick's worst and mean error over 0 to 90 degrees against the index, 1.0 to 2.5 every 0.01, air into the medium, one line each; CPU only",
        run: Runner::Cpu(|| sweeps::fresnel::run_index().map(Into::into)),
    },
    SweepDef {
        name: "dispersion",
        about: "the `glsldispersion` demo at 256x256 with one wavelength per channel (N = 3) and N = 4, 8 and 16 sampled wavelengths: FLIP mean against 64 wavelengths, against the GPU time of the forward pass",
        run: Runner::Gpu(|ctx| sweeps::dispersion::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "mirror",
        about: "a mirror sphere reading a cube map captured at the origin by lucent-reference, against lucent-reference's ray-traced reflection of the same surroundings, as the mirror moves away from the capture point: FLIP mean over the sphere, one line per face size (32, 128, 512)",
        run: Runner::Gpu(|ctx| sweeps::mirror::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "reflection",
        about: "the reflection demo's live cube map against lucent-reference's ray-traced mirror, the mirror off-centre near two walls: face sizes 32 to 1024, without and with parallax correction against the room's box, against the GPU time of the six faces and the main pass",
        run: Runner::Gpu(|ctx| {
            sweeps::reflection::run(ctx, "reflection", sweeps::reflection::OFF_CENTRE).map(Into::into)
        }),
    },
    SweepDef {
        name: "reflection-centred",
        about: "the same with the mirror at the room's centre",
        run: Runner::Gpu(|ctx| sweeps::reflection::run(ctx, "reflection-centred", glam::Vec3::ZERO).map(Into::into)),
    },
    SweepDef {
        name: "dof",
        about: "the depthoffield demo (50 mm, f/1.4, focused at 1.2 m) by the original's blur and mix, the depth-aware gather at 16 to 128 taps and at half resolution, and the accumulation of 4 to 64 pinhole frames, against lucent-reference's thin lens traced with 256 samples per pixel, by FLIP mean, against the GPU time of the demo's passes at 256x256 (the pinhole's FLIP is the floor: antialiasing and rounding)",
        run: Runner::Gpu(|ctx| sweeps::dof::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "ao",
        about: "the dynamicao demo: no AO, Bunnell's discs at 1, 2 and 3 passes (tree with opening 2 and 4, flat; 0.85k, 3.2k and 12k elements) and GTAO at 2x4 to 8x16 slices x steps with and without its denoise, against lucent-reference's traced AO with 1024 cosine rays per pixel and the same maximum distance (0.5 m), by mean absolute AO error over the surface pixels (FLIP of the grey AO in the CSV), against the frame's wall time at 256x256 (lavapipe's compute timestamps are not usable)",
        run: Runner::Gpu(|ctx| sweeps::ao::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "ao-detail",
        about: "dynamicao on the shared bunny split 4 times (940,544 triangles) at 256x256, Bunnell's discs at 2 passes: the elements made from levels of detail within 0.5 to 16 pixels of the full mesh (the gather per pixel) and the level drawn within 0.5 to 2 pixels (the AO per vertex), against the traced AO of the full mesh (1024 rays, 0.5 m), by mean absolute AO error, against the frame's wall time with the copy moving",
        run: Runner::Gpu(|ctx| sweeps::ao_detail::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "reference-speed",
        about: "lucent-reference on its benchmark scene (a sphere on a plane, a point and a directional light, hard shadows) at 10^4, 10^5 and 10^6 triangles, 256x256 at 8 samples per pixel with the geometry prepared once: primary plus shadow rays per second on 1 and 2 threads, medians of 9 interleaved rounds with 95% intervals (the charts' dev build: lucent-reference at opt-level 3 with overflow checks and without debug assertions; `cargo bench -p lucent-reference --bench rays` gives release figures); CPU only",
        run: Runner::Cpu(|| sweeps::reference::run_speed().map(Into::into)),
    },
    SweepDef {
        name: "scale-hwshadowmap",
        about: "hwshadowmap on the shared bunny split 1 to 4 times (14,696 to 940,544 triangles), 256x256: each pass's GPU time, the frame's wall time, peak memory, the mesh's upload and the traced truth's build and pass, log-log against the triangles",
        run: Runner::Gpu(|ctx| sweeps::scale::run_hwshadowmap(ctx).map(Into::into)),
    },
    SweepDef {
        name: "scale-dynamicao",
        about: "dynamicao the same way (the disc tree and its passes)",
        run: Runner::Gpu(|ctx| sweeps::scale::run_dynamicao(ctx).map(Into::into)),
    },
    SweepDef {
        name: "scale-depthoffield",
        about: "depthoffield the same way",
        run: Runner::Gpu(|ctx| sweeps::scale::run_depthoffield(ctx).map(Into::into)),
    },
    SweepDef {
        name: "scale-reflection",
        about: "reflection the same way (the cube faces and the eye pass)",
        run: Runner::Gpu(|ctx| sweeps::scale::run_reflection(ctx).map(Into::into)),
    },
    SweepDef {
        name: "reference-build",
        about: "lucent-reference's BVH build (binned SAH, then the four-wide collapse) at 10^4, 10^5 and 10^6 triangles: microseconds per triangle, medians of 9 interleaved rounds with 95% intervals, against what n log2 n growth from 10^4 would give; CPU only",
        run: Runner::Cpu(|| sweeps::reference::run_build().map(Into::into)),
    },
    SweepDef {
        name: "shadow",
        about: "the hwshadowmap demo's hard shadows: map size 256 to 2048 x filter (none, 2x2, 3x3 and 5x5 PCF, VSM) x bias (slope-scaled, adaptive), the fraction of lit receivers whose shadow state is wrong against lucent-reference's shadow rays from the same point light, against the GPU time of the depth pass plus the eye pass at 512x512",
        run: Runner::Gpu(|ctx| sweeps::shadow::run(ctx).map(Into::into)),
    },
    SweepDef {
        name: "shadow-soft",
        about: "soft shadows: 2x2, 3x3, 5x5, 7x7 PCF, PCSS and VSM (blur radius 2, bleed reduction 0.2) at maps of 512 to 2048 (adaptive bias), the mean visibility error in the penumbra against lucent-reference's disc light of radius 0.15 (256 shadow rays per pixel), against the GPU time",
        run: Runner::Gpu(|ctx| sweeps::shadow::run_soft(ctx).map(Into::into)),
    },
    SweepDef {
        name: "shadow-stability",
        about: "acne plus leaks on the floor against the light's elevation, 2 to 90 degrees, one line per bias scheme (map 1024, 3x3 PCF), against shadow rays",
        run: Runner::Gpu(|ctx| sweeps::shadow::run_stability(ctx).map(Into::into)),
    },
    SweepDef {
        name: "shadow-stability-range",
        about: "the same against the light's far / near, 10 to 100,000 (the near plane pulled towards the light), at elevation 30",
        run: Runner::Gpu(|ctx| sweeps::shadow::run_range(ctx).map(Into::into)),
    },
];

/// Runs the named sweeps (or `all`) and writes their charts under `out`,
/// plus `out/index.md` linking every chart there. Returns what was written.
/// A GPU context is opened only if a chosen sweep needs one.
pub fn run(names: &[String], out: &Path) -> Result<Vec<String>, String> {
    let chosen: Vec<&SweepDef> = if names.iter().any(|n| n == "all") {
        SWEEPS.iter().collect()
    } else {
        names
            .iter()
            .map(|n| {
                SWEEPS.iter().find(|s| s.name == n).ok_or_else(|| {
                    let valid: Vec<&str> = SWEEPS.iter().map(|s| s.name).collect();
                    format!("no sweep called {n:?}; one of: {}, or all", valid.join(", "))
                })
            })
            .collect::<Result<_, _>>()?
    };
    // Found before the first sweep, not after the last: a folder that
    // cannot be made (`/proc/...`) or written.
    if out.exists() && !out.is_dir() {
        return Err(format!("--out {} is a file, not a folder; choose a folder for the charts", out.display()));
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}; choose another --out", out.display()))?;
    let probe = out.join(format!(".lucent-chart-{}.write-check", std::process::id()));
    lucent_file::write_atomically(&probe, |_| Ok(())).map_err(|e| e.to_string())?;
    let _ = std::fs::remove_file(&probe);
    let mut ctx: Option<GpuContext> = None;
    let mut written = Vec::new();
    let start = std::time::Instant::now();
    let count = chosen.len();
    for (k, def) in chosen.into_iter().enumerate() {
        if count > 1 {
            let so_far = start.elapsed().as_secs();
            lucent_file::note(&format!(
                "lucent-chart: sweep {} of {count}, {} ({} min {} s so far)",
                k + 1,
                def.name,
                so_far / 60,
                so_far % 60
            ));
        }
        let output = match def.run {
            Runner::Cpu(f) => f(),
            Runner::Gpu(f) => {
                if ctx.is_none() {
                    let request = AdapterRequest::from_env().map_err(|e| e.to_string())?;
                    ctx = Some(GpuContext::headless(&request).map_err(|e| e.to_string())?);
                }
                f(ctx.as_ref().expect("opened above"))
            }
        }
        .map_err(|e| format!("sweep {}: {e}", def.name))?;
        written.push(output.write(def.name, out)?);
    }
    let index = write_index(out)?;
    let on = ctx.map(|c| format!(" on {}", c.describe())).unwrap_or_default();
    written.push(format!("wrote {}{on}", index.display()));
    Ok(written)
}

/// Writes `out/index.md` (and `out` if it is not there), whole or not at all.
fn write_index(out: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let index = out.join("index.md");
    lucent_file::write_atomically(&index, |w| std::io::Write::write_all(w, index_md(out).as_bytes()))
        .map_err(|e| e.to_string())?;
    Ok(index)
}

/// `index.md`: every chart present in `out`, so that charts from earlier
/// runs of other sweeps stay linked.
fn index_md(out: &Path) -> String {
    let mut s = String::from(
        "# lucent charts\n\nSpeed-against-accuracy charts have time on x and error on y, with the Pareto front in red; \
         the others draw a technique's error against one of its inputs, one line per method. \
         Regenerate with `cargo xtask chart all`.\n\n",
    );
    for def in SWEEPS {
        if out.join(format!("{}.svg", def.name)).exists() {
            let _ = writeln!(
                s,
                "## {name}\n\n{about}\n\n![{name}]({name}.svg)\n\n[SVG]({name}.svg) · [PNG]({name}.png) · [CSV]({name}.csv)\n",
                name = def.name,
                about = def.about
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    /// A folder that cannot hold the charts is said before the first sweep
    /// (no GPU is opened): a file in its place, one that cannot be made.
    #[test]
    fn a_bad_out_folder_is_said_before_any_sweep() {
        let dir = lucent_file::Scratch::new("lucent-charts", "bad-out").unwrap();
        let file = dir.join("a-file");
        std::fs::write(&file, b"").unwrap();
        let start = std::time::Instant::now();
        let e = super::run(&["mipmap".into()], &file).unwrap_err();
        assert!(e.contains("a-file is a file, not a folder"), "{e}");
        let e = super::run(&["mipmap".into()], std::path::Path::new("/proc/lucent-charts")).unwrap_err();
        assert!(e.contains("cannot create /proc/lucent-charts"), "{e}");
        assert!(start.elapsed().as_secs() < 5, "found before sweeping");
    }

    /// The charts' index under a full device, a file-size limit and a kill
    /// part-way (the charts themselves are lucent-eval's, tested there).
    #[test]
    fn the_index_is_never_lost() {
        lucent_file::faults::assert_writer_keeps_files("tests::the_index_is_never_lost", "index.md", |index, v| {
            // Version 1 lists one chart more: its SVG is there.
            let dir = index.parent().unwrap();
            let svg = dir.join(format!("{}.svg", super::SWEEPS[0].name));
            if v == 1 { std::fs::write(&svg, "<svg/>") } else { std::fs::remove_file(&svg).or(Ok(())) }
                .map_err(|e| e.to_string())?;
            super::write_index(dir)
        });
    }
}
