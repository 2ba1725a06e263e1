//! `cargo xtask report`: one page with every chart, each speed-against-
//! accuracy sweep's Pareto front as a table, and every golden image.
//!
//! Plain HTML and copied images, no JavaScript framework: the page opens
//! from disk in any browser. Its one inline script only counts the images
//! that loaded into `data-images-loaded` on `<body>`, which the report test
//! reads back from headless Chromium.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const USAGE: &str = "\
usage: cargo xtask report [--charts DIR] [--out DIR]

  Runs every sweep (cargo xtask chart all, several minutes on a software
  rasteriser) into OUT/charts and writes OUT/index.html: every chart, the
  Pareto front of every speed-against-accuracy sweep (setting, median time
  and its 95% interval, counted operations, error), every golden image, and
  the demos' frame times from cargo xtask bench when target/bench/frames.csv
  exists. OUT defaults to target/report.
  --charts DIR  build the page from the charts already in DIR (docs/charts
                holds the committed ones) instead of running the sweeps.";

/// The command line of `cargo xtask report`.
#[derive(Debug, PartialEq)]
pub struct Options {
    /// Charts to use as they are; `None` runs the sweeps.
    pub charts: Option<PathBuf>,
    /// Where the page goes.
    pub out: PathBuf,
}

/// Parses the report's arguments; `root` is the workspace.
pub fn parse(root: &Path, args: &[String]) -> Result<Options, String> {
    let mut o = Options { charts: None, out: root.join("target/report") };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut value = || it.next().map(PathBuf::from).ok_or_else(|| format!("{flag} needs a folder\n\n{USAGE}"));
        match flag.as_str() {
            "--charts" => {
                let dir = value()?;
                if !dir.join("index.md").is_file() {
                    return Err(format!(
                        "--charts: {} has no index.md; give a folder `cargo xtask chart` wrote (docs/charts)",
                        dir.display()
                    ));
                }
                o.charts = Some(dir);
            }
            "--out" => o.out = value()?,
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown option {other:?}\n\n{USAGE}")),
        }
    }
    Ok(o)
}

/// Splits one CSV line, with double-quoted fields that may hold commas.
pub fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().expect("one field at least").push('"');
            }
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(String::new()),
            c => fields.last_mut().expect("one field at least").push(c),
        }
    }
    fields
}

/// One chart of the charts folder: its name and what `index.md` says of it.
#[derive(Debug, PartialEq)]
pub struct Chart {
    /// The file stem (`shadow` for shadow.svg, .png, .csv).
    pub name: String,
    /// The description line under its heading.
    pub about: String,
}

/// The charts `index.md` lists, in its order.
pub fn charts_of(index_md: &str) -> Vec<Chart> {
    let mut charts = Vec::new();
    let mut lines = index_md.lines();
    while let Some(line) = lines.next() {
        if let Some(name) = line.strip_prefix("## ") {
            let about = lines.by_ref().map(str::trim).find(|l| !l.is_empty()).unwrap_or("").to_string();
            charts.push(Chart { name: name.trim().to_string(), about });
        }
    }
    charts
}

/// A sweep's Pareto front as table rows (setting, time, ops, error), or
/// `None` when the CSV is not a speed-against-accuracy sweep.
pub fn front_rows(csv: &str) -> Option<Vec<[String; 4]>> {
    let mut lines = csv.lines();
    let header = csv_fields(lines.next()?);
    let col = |name: &str| header.iter().position(|h| h == name);
    let (label, ms, error, pareto) = (col("label")?, col("ms")?, col("error")?, col("pareto")?);
    let (lo, hi, alu, fetches) = (col("ms_lo"), col("ms_hi"), col("alu_ops"), col("fetches"));
    let mut rows = Vec::new();
    for line in lines.filter(|l| !l.trim().is_empty()) {
        let f = csv_fields(line);
        let get = |i: usize| f.get(i).map(String::as_str).unwrap_or("");
        if get(pareto) != "true" {
            continue;
        }
        let num = |i: usize| get(i).parse::<f64>().ok();
        let time = match (num(ms), lo.and_then(num), hi.and_then(num)) {
            (Some(m), Some(l), Some(h)) => format!("{m:.2} [{l:.2}, {h:.2}]"),
            (Some(m), _, _) => format!("{m:.2}"),
            _ => get(ms).to_string(),
        };
        let ops = match (alu.and_then(num), fetches.and_then(num)) {
            (Some(a), Some(t)) => format!("{a:.0} ops + {t:.1} fetches"),
            _ => "-".to_string(),
        };
        let err = num(error).map_or_else(|| get(error).to_string(), |e| format!("{e:.4}"));
        rows.push([get(label).to_string(), time, ops, err]);
    }
    Some(rows)
}

/// The error budgets each front row is chosen for: from its own error up
/// to the error of the next faster row (rows by increasing time), so the
/// fastest row takes every budget above its error.
pub fn budget_ranges(rows: &[[String; 4]]) -> Vec<String> {
    (0..rows.len())
        .map(|i| match i.checked_sub(1) {
            None => format!("&ge; {}", rows[i][3]),
            Some(p) => format!("{} to {}", rows[i][3], rows[p][3]),
        })
        .collect()
}

/// The bench's rounds summarised per (demo, size, backend, build): the
/// median frame time, the median frame-over-passes ratio and the median
/// frame-over-bare ratio.
type BenchRow = ([String; 4], f64, Option<f64>, Option<f64>);

fn median(mut v: Vec<f64>) -> Option<f64> {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    (n > 0).then(|| if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) })
}

/// Summarises `target/bench/frames.csv` (one row per round).
pub fn bench_rows(csv: &str) -> Vec<BenchRow> {
    // (key, frame times, frame-over-passes ratios, frame-over-bare ratios)
    type Rounds = ([String; 4], Vec<f64>, Vec<f64>, Vec<f64>);
    let mut groups: Vec<Rounds> = Vec::new();
    for line in csv.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let f = csv_fields(line);
        let get = |i: usize| f.get(i).cloned().unwrap_or_default();
        let key = [get(0), get(1), get(2), get(3)];
        let Ok(ms) = get(5).parse::<f64>() else { continue };
        let (ratio, bare) = (get(6).parse::<f64>().ok(), get(7).parse::<f64>().ok());
        let at = match groups.iter().position(|g| g.0 == key) {
            Some(i) => i,
            None => {
                groups.push((key, Vec::new(), Vec::new(), Vec::new()));
                groups.len() - 1
            }
        };
        groups[at].1.push(ms);
        groups[at].2.extend(ratio);
        groups[at].3.extend(bare);
    }
    groups.into_iter().filter_map(|(k, ms, r, b)| Some((k, median(ms)?, median(r), median(b)))).collect()
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn copy_dir_files(from: &Path, to: &Path, keep: impl Fn(&Path) -> bool) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    let mut names = Vec::new();
    let entries = std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    for entry in entries {
        let path = entry.map_err(|e| format!("cannot read {}: {e}", from.display()))?.path();
        if path.is_file() && keep(&path) {
            let name = path.file_name().expect("a file has a name").to_string_lossy().to_string();
            // Through lucent-file as every file lucent writes: a copy cut
            // short (a full disk) is an error and leaves the old copy.
            let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            lucent_file::write_atomically(&to.join(&name), |w| std::io::Write::write_all(w, &bytes))
                .map_err(|e| e.to_string())?;
            names.push(name);
        }
    }
    names.sort();
    Ok(names)
}

/// Writes `out/index.html` from the charts in `charts` and the golden
/// images in `goldens` (copied under `out`), plus the bench table when
/// `bench_csv` exists. Returns the page's path.
pub fn write(charts: &Path, goldens: &Path, bench_csv: &Path, out: &Path) -> Result<PathBuf, String> {
    let index = std::fs::read_to_string(charts.join("index.md"))
        .map_err(|e| format!("cannot read {}: {e}", charts.join("index.md").display()))?;
    let list = charts_of(&index);
    if list.is_empty() {
        return Err(format!("{} lists no charts", charts.join("index.md").display()));
    }
    let is = |ext: &'static str| move |p: &Path| p.extension().is_some_and(|e| e == ext);
    let chart_files = copy_dir_files(charts, &out.join("charts"), |p| is("png")(p) || is("csv")(p))?;
    let golden_files = copy_dir_files(goldens, &out.join("golden"), is("png"))?;

    let mut html = String::new();
    html.push_str(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>lucent report</title>\n<style>\n\
         body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em; color: #222; }\n\
         img.chart { max-width: 100%; border: 1px solid #ddd; }\n\
         table { border-collapse: collapse; margin: 0.5em 0 1.5em; }\n\
         td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; font-size: 0.9em; }\n\
         .goldens { display: flex; flex-wrap: wrap; gap: 8px; }\n\
         .goldens figure { margin: 0; width: 132px; font-size: 0.7em; overflow-wrap: anywhere; }\n\
         .goldens img { width: 128px; height: 128px; }\n\
         </style>\n</head>\n<body>\n<h1>lucent report</h1>\n",
    );
    let _ = writeln!(
        html,
        "<p>Every technique's chart (time against error where the technique has quality knobs, with 95% \
         intervals), the Pareto front of each sweep as a table of the setting chosen for each range of error \
         budgets (what <code>--set quality=auto:ERR</code> picks from the same kind of sweep on the scene at \
         hand), and the {} golden images the tests compare against. Timings are from a software rasteriser unless the charts were made on a GPU: \
         compare them only within one chart.</p>",
        golden_files.len()
    );
    html.push_str("<h2>Contents</h2>\n<ul>\n");
    for c in &list {
        let _ = writeln!(html, "<li><a href=\"#{0}\">{0}</a></li>", escape(&c.name));
    }
    html.push_str("<li><a href=\"#fronts\">Pareto fronts</a></li>\n<li><a href=\"#goldens\">golden images</a></li>\n");
    if bench_csv.is_file() {
        html.push_str("<li><a href=\"#bench\">demo frame times</a></li>\n");
    }
    html.push_str("</ul>\n");

    let mut fronts = String::new();
    for c in &list {
        let png = format!("{}.png", c.name);
        if !chart_files.contains(&png) {
            return Err(format!(
                "{} lists {} but {} has no {png}",
                charts.join("index.md").display(),
                c.name,
                charts.display()
            ));
        }
        let _ = writeln!(
            html,
            "<h2 id=\"{0}\">{0}</h2>\n<p>{1}</p>\n<img class=\"chart\" src=\"charts/{0}.png\" alt=\"{0} chart\">\n\
             <p><a href=\"charts/{0}.csv\">CSV</a></p>",
            escape(&c.name),
            escape(&c.about)
        );
        let csv = std::fs::read_to_string(charts.join(format!("{}.csv", c.name))).unwrap_or_default();
        if let Some(rows) = front_rows(&csv) {
            let _ = writeln!(
                fronts,
                "<h3>{}</h3>\n<table>\n<tr><th>chosen for error budgets</th><th>setting</th>\
                 <th>median ms [95% interval]</th><th>counted per pixel</th><th>error</th></tr>",
                escape(&c.name)
            );
            let budgets = budget_ranges(&rows);
            for ([setting, time, ops, err], budget) in rows.into_iter().zip(budgets) {
                let _ = writeln!(
                    fronts,
                    "<tr><td>{budget}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                    escape(&setting),
                    escape(&time),
                    escape(&ops),
                    escape(&err)
                );
            }
            fronts.push_str("</table>\n");
        }
    }
    html.push_str("<h2 id=\"fronts\">Pareto fronts</h2>\n");
    html.push_str(&fronts);

    html.push_str("<h2 id=\"goldens\">Golden images</h2>\n<div class=\"goldens\">\n");
    for g in &golden_files {
        let stem = g.trim_end_matches(".png");
        let _ = writeln!(
            html,
            "<figure><img src=\"golden/{0}\" alt=\"{1}\"><figcaption>{1}</figcaption></figure>",
            escape(g),
            escape(stem)
        );
    }
    html.push_str("</div>\n");

    if let Ok(bench) = std::fs::read_to_string(bench_csv) {
        html.push_str(
            "<h2 id=\"bench\">Demo frame times</h2>\n<p>From <code>cargo xtask bench</code>: each demo's median \
             frame time over its rounds, its frame time over the sum of its passes' GPU times (1 is a frame \
             that costs only its passes), and over its counted work done bare (the same shader invocations, \
             arithmetic and fetches as plain full-screen passes: the cost against the limit).</p>\n<table>\n\
             <tr><th>demo</th><th>size</th><th>backend</th><th>build</th><th>frame ms</th><th>frame / passes</th>\
             <th>frame / bare</th></tr>\n",
        );
        for r in bench_rows(&bench) {
            let _ = writeln!(
                html,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2}</td><td>{}</td><td>{}</td></tr>",
                escape(&r.0[0]),
                escape(&r.0[1]),
                escape(&r.0[2]),
                escape(&r.0[3]),
                r.1,
                r.2.map_or("-".to_string(), |v| format!("{v:.2}")),
                r.3.map_or("-".to_string(), |v| format!("{v:.2}"))
            );
        }
        html.push_str("</table>\n");
    }

    html.push_str(
        "<script>\n// Counts the images that loaded, for the report test; the page needs no script.\n\
         window.addEventListener('load', () => {\n  const all = Array.from(document.images);\n  \
         const ok = all.filter(i => i.complete && i.naturalWidth > 0).length;\n  \
         document.body.dataset.imagesLoaded = ok + '/' + all.length;\n});\n</script>\n</body>\n</html>\n",
    );
    let page = out.join("index.html");
    lucent_file::write_atomically(&page, |w| std::io::Write::write_all(w, html.as_bytes()))
        .map_err(|e| e.to_string())?;
    Ok(page)
}

/// `cargo xtask report`.
pub fn run(root: &Path, args: &[String], mut cargo: impl FnMut() -> std::process::Command) -> Result<(), String> {
    let o = parse(root, args)?;
    let charts = match &o.charts {
        Some(dir) => dir.clone(),
        None => {
            let dir = o.out.join("sweeps");
            let mut cmd = cargo();
            cmd.args(["run", "--quiet", "--package", "lucent-charts", "--bin", "lucent-chart", "--", "all", "--out"])
                .arg(&dir);
            crate::status(cmd)?;
            dir
        }
    };
    let page = write(&charts, &root.join("demos/tests/golden"), &root.join("target/bench/frames.csv"), &o.out)?;
    println!("xtask report: wrote {}", page.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::process::Command;

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask sits in the workspace").to_path_buf()
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("lucent-report-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    /// Debian's `chromium` (what `.ci/run` installs), headless, on a local
    /// page; `args` before the URL. Fails (does not skip) without it.
    fn chromium(args: &[&str], page: &Path) -> String {
        let out = Command::new("chromium")
            .args(["--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=20000"])
            .args(args)
            .arg(format!("file://{}", page.display()))
            .output()
            .unwrap_or_else(|e| panic!("the report test needs chromium (apt-get install chromium): {e}"));
        assert!(out.status.success(), "chromium failed: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// What the page's script counted: (loaded, all).
    fn images_loaded(dom: &str) -> (usize, usize) {
        let at = dom.find("data-images-loaded=\"").unwrap_or_else(|| panic!("the page never counted its images"));
        let rest = &dom[at + "data-images-loaded=\"".len()..];
        let value = &rest[..rest.find('"').expect("a closed attribute")];
        let (a, b) = value.split_once('/').expect("loaded/all");
        (a.parse().unwrap(), b.parse().unwrap())
    }

    #[test]
    fn csv_fields_keep_quoted_commas() {
        assert_eq!(csv_fields("a,\"b, c\",d"), ["a", "b, c", "d"]);
        assert_eq!(csv_fields("\"say \"\"hi\"\"\",2"), ["say \"hi\"", "2"]);
    }

    #[test]
    fn the_front_table_holds_the_front_rows_only() {
        let csv = "label,ms,ms_lo,ms_hi,alu_ops,fetches,error,pareto\n\
                   fast,1.0,0.9,1.1,10,1,0.5,true\nslow,3.0,2.9,3.1,30,2,0.6,false\nbest,4.0,3.8,4.4,40,4,0.01,true\n";
        let rows = front_rows(csv).unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0], ["fast", "1.00 [0.90, 1.10]", "10 ops + 1.0 fetches", "0.5000"].map(String::from));
        assert_eq!(rows[1][0], "best");
        assert!(front_rows("series,x,y\na,1,2\n").is_none(), "a series chart has no front");
        assert_eq!(budget_ranges(&rows), ["&ge; 0.5000", "0.0100 to 0.5000"]);
    }

    /// The page built from the committed charts lists every chart of
    /// docs/charts/index.md and every golden image, and every one of its
    /// images loads in headless Chromium; a page with one image missing is
    /// caught. The screenshot is left in target/report-test/ (docs/report.png
    /// is a copy of one).
    #[test]
    fn the_report_opens_in_chromium_with_every_image_loaded() {
        let root = root();
        let out = scratch("page");
        let page = write(&root.join("docs/charts"), &root.join("demos/tests/golden"), &out.join("no-bench.csv"), &out)
            .unwrap();
        let html = std::fs::read_to_string(&page).unwrap();
        let charts = charts_of(&std::fs::read_to_string(root.join("docs/charts/index.md")).unwrap());
        assert!(charts.len() >= 20, "{charts:?}");
        for c in &charts {
            assert!(html.contains(&format!("src=\"charts/{}.png\"", c.name)), "{} missing", c.name);
        }
        let goldens = std::fs::read_dir(root.join("demos/tests/golden")).unwrap().count();
        assert!(goldens >= 50);
        assert_eq!(html.matches("src=\"golden/").count(), goldens);
        assert!(html.contains("<h3>shadow</h3>"), "the shadow sweep's front is a table");

        let (loaded, all) = images_loaded(&chromium(&["--dump-dom"], &page));
        assert_eq!(all, charts.len() + goldens);
        assert_eq!(loaded, all, "images that did not load in Chromium");

        let shot = root.join("target/report-test/screenshot.png");
        std::fs::create_dir_all(shot.parent().unwrap()).unwrap();
        let _ = std::fs::remove_file(&shot);
        chromium(&[&format!("--screenshot={}", shot.display()), "--window-size=1200,1800"], &page);
        let size = std::fs::metadata(&shot).map(|m| m.len()).unwrap_or(0);
        assert!(size > 20_000, "the screenshot is {size} bytes: nothing drawn?");

        // The check can fail: remove one chart and its image does not load.
        std::fs::remove_file(out.join("charts/shadow.png")).unwrap();
        let (loaded, all) = images_loaded(&chromium(&["--dump-dom"], &page));
        assert_eq!((loaded, all), (all - 1, charts.len() + goldens));
        std::fs::remove_dir_all(&out).unwrap();
    }

    /// The report's page and its copies under a full device, a file-size
    /// limit and a kill part-way: the old page whole, every failure said.
    #[test]
    fn the_report_is_never_lost() {
        let root = root();
        lucent_file::faults::assert_writer_keeps_files(
            "report::tests::the_report_is_never_lost",
            "index.html",
            |page, v| {
                // Version 1 with the bench table, version 0 without. The
                // table's CSV lies beside the page, in the folder the fault
                // test removes: the test's reruns of itself (killed part-way)
                // find it there and leave nothing in the temporary folder.
                let bench_csv = page.with_file_name(if v == 1 { "frames.csv" } else { "none.csv" });
                if v == 1 && !bench_csv.exists() {
                    let rows = "demo,size,backend,build,round,frame_ms,frame_over_passes,frame_over_bare\n\
                                shiny,64,gl,current,0,1.0,,\n";
                    std::fs::write(&bench_csv, rows).map_err(|e| e.to_string())?;
                }
                write(&root.join("docs/charts"), &root.join("demos/tests/golden"), &bench_csv, page.parent().unwrap())
            },
        );
    }

    #[test]
    fn bench_rounds_are_summarised_per_demo() {
        let csv = "demo,size,backend,build,round,frame_ms,frame_over_passes,frame_over_bare\n\
                   shiny,512,vulkan,current,0,10.0,1.1,2.0\nshiny,512,vulkan,current,1,12.0,1.3,2.4\n\
                   shiny,512,vulkan,current,2,11.0,1.2,2.2\ndiffuse,512,gl,current,0,5.0,,\n";
        let rows = bench_rows(csv);
        assert_eq!(rows.len(), 2);
        assert_eq!((rows[0].1, rows[0].2, rows[0].3), (11.0, Some(1.2), Some(2.2)));
        assert_eq!((rows[1].0[0].as_str(), rows[1].2, rows[1].3), ("diffuse", None, None));
    }

    #[test]
    fn bad_options_say_what_to_do() {
        let root = root();
        let e = parse(&root, &["--charts".into(), "/nonexistent".into()]).unwrap_err();
        assert!(e.contains("has no index.md") && e.contains("docs/charts"), "{e}");
        assert!(parse(&root, &["--colour".into()]).unwrap_err().contains("unknown option"));
        let o = parse(&root, &["--charts".into(), root.join("docs/charts").display().to_string()]).unwrap();
        assert_eq!(o.out, root.join("target/report"));
    }
}
