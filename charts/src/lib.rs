//! The sweeps behind `cargo xtask chart`: each technique's quality knobs
//! run over a grid, every setting timed on the GPU and measured against the
//! technique's ground truth, then drawn by `lucent_eval::write_chart`.
//!
//! A sweep is a function from a GPU context to a [`Sweep`]; adding one is
//! adding a module under `sweeps/` and a line to [`SWEEPS`].

mod sweeps;

use lucent_eval::{Sweep, write_chart};
use lucent_gpu::{AdapterRequest, GpuContext};
use std::fmt::Write;
use std::path::Path;

/// A named sweep.
pub struct SweepDef {
    /// Name on the command line and in file names.
    pub name: &'static str,
    /// What it shows, for `index.md`.
    pub about: &'static str,
    /// Runs it.
    pub run: fn(&GpuContext) -> Result<Sweep, String>,
}

/// Every sweep, in the order `all` runs them.
pub const SWEEPS: &[SweepDef] = &[
    SweepDef {
        name: "shiny",
        about: "the Phong exponent: WGSL `pow` against the f64 value, and the forward pass's GPU time",
        run: sweeps::shiny::run,
    },
    SweepDef {
        name: "diffuse",
        about: "the diffuse scene at 128, 256 and 512 pixels: FLIP mean against the ray-traced reference, and the forward pass's GPU time",
        run: sweeps::diffuse::run,
    },
];

/// Runs the named sweeps (or `all`) and writes their charts under `out`,
/// plus `out/index.md` linking every chart there. Returns what was written.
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
    let ctx =
        GpuContext::headless(&AdapterRequest::from_env().map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    let mut written = Vec::new();
    for def in chosen {
        let sweep = (def.run)(&ctx).map_err(|e| format!("sweep {}: {e}", def.name))?;
        let files = write_chart(&sweep, out).map_err(|e| e.to_string())?;
        let front: Vec<&str> = sweep.pareto_front().iter().map(|&i| sweep.points[i].label.as_str()).collect();
        written.push(format!(
            "{}: {} points, Pareto front {}; wrote {}",
            def.name,
            sweep.points.len(),
            front.join(" -> "),
            files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(", ")
        ));
    }
    let index = out.join("index.md");
    std::fs::write(&index, index_md(out)).map_err(|e| format!("cannot write {}: {e}", index.display()))?;
    written.push(format!("wrote {} on {}", index.display(), ctx.describe()));
    Ok(written)
}

/// `index.md`: every chart present in `out`, so that charts from earlier
/// runs of other sweeps stay linked.
fn index_md(out: &Path) -> String {
    let mut s = String::from(
        "# lucent charts\n\nTime on x, error on y; the Pareto front in red. Regenerate with `cargo xtask chart all`.\n\n",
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
