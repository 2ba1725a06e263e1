//! `lucent-chart NAME|all [--out DIR]`: runs technique sweeps and writes a
//! speed-against-accuracy chart for each (`cargo xtask chart NAME` calls it).

use lucent_charts::{SWEEPS, run};
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut names = Vec::new();
    let mut out = PathBuf::from("target/charts");
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => match it.next() {
                Some(d) => out = PathBuf::from(d),
                None => return usage("--out needs a folder"),
            },
            "--help" | "-h" => return usage(""),
            name => names.push(name.to_string()),
        }
    }
    if names.is_empty() {
        return usage("name a sweep, or all");
    }
    match run(&names, &out) {
        Ok(written) => match lucent_file::print(&(written.join("\n") + "\n")) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) if e.is_closed_pipe() => ExitCode::SUCCESS,
            Err(e) => {
                lucent_file::note(&format!("lucent-chart: {e}"));
                ExitCode::from(2)
            }
        },
        Err(e) => {
            lucent_file::note(&format!("lucent-chart: {e}"));
            ExitCode::from(2)
        }
    }
}

fn usage(problem: &str) -> ExitCode {
    if !problem.is_empty() {
        lucent_file::note(&format!("lucent-chart: {problem}"));
    }
    let names: Vec<&str> = SWEEPS.iter().map(|s| s.name).collect();
    lucent_file::note(&format!("usage: lucent-chart NAME... | all [--out DIR]   (sweeps: {})", names.join(", ")));
    ExitCode::from(if problem.is_empty() { 0 } else { 2 })
}
