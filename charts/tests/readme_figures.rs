//! The README's figures come from the committed charts: each figure below is
//! read from its CSV under docs/charts, formatted as the README prints it,
//! and must appear in the README in its sentence. Regenerating a chart
//! (`cargo xtask chart NAME --out docs/charts`) with different results makes
//! this test fail until the README says what the chart now shows.

use std::path::Path;

/// One CSV row as fields (quoted fields may hold commas).
fn fields(line: &str) -> Vec<String> {
    let (mut out, mut field, mut quoted) = (Vec::new(), String::new(), false);
    for ch in line.chars() {
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut field)),
            c => field.push(c),
        }
    }
    out.push(field);
    out
}

/// The rows of `docs/charts/NAME.csv` as (header -> value) maps.
fn csv(name: &str) -> Vec<std::collections::HashMap<String, String>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/charts").join(format!("{name}.csv"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = fields(lines.next().expect("a header"));
    lines.map(|l| header.iter().cloned().zip(fields(l)).collect()).collect()
}

fn number(row: &std::collections::HashMap<String, String>, column: &str) -> f64 {
    row[column].trim().parse().unwrap_or_else(|_| panic!("{column} = {:?} is not a number", row[column]))
}

/// The README with every run of whitespace made one space, so a sentence
/// can wrap anywhere.
fn readme() -> String {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md")).unwrap();
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn assert_says(readme: &str, sentence: &str) {
    assert!(readme.contains(sentence), "the README does not say {sentence:?}, which the committed CSV now gives");
}

#[test]
fn the_fresnel_figures_are_the_charts() {
    let readme = readme();
    let index = csv("fresnel-index");
    let worst: Vec<(f64, f64)> = index
        .iter()
        .filter(|r| r["series"].starts_with("Schlick, worst"))
        .map(|r| (number(r, "x"), number(r, "y")))
        .collect();
    assert!(worst.len() > 100, "the fresnel-index CSV has {} worst-error points", worst.len());
    let at = |n: f64| worst.iter().find(|p| (p.0 - n).abs() < 1e-9).unwrap_or_else(|| panic!("no n = {n}")).1;
    assert_says(&readme, &format!("Schlick's worst error is {:.1}, at n = 1 and grazing", at(1.0)));
    assert_says(&readme, &format!("it is {:.2} at n = 1.05, {:.2} at 1.1", at(1.05), at(1.1)));
    assert_says(&readme, &format!("{:.3} for water (1.33) and {:.3} for glass (1.5)", at(1.33), at(1.5)));
    let least = worst.iter().copied().fold((0.0, f64::INFINITY), |m, p| if p.1 < m.1 { p } else { m });
    assert_says(&readme, &format!("least near {:.2} ({:.3})", least.0, least.1));
    assert_says(&readme, &format!("rising again to {:.3} at 2.5", at(2.5)));
    let below = worst.iter().find(|p| p.1 < 0.1).expect("Schlick gets below 0.1 somewhere").0;
    assert_says(&readme, &format!("drops below 0.1 only from n = {below:.2} on"));

    let fresnel = csv("fresnel");
    let row = |label: &str| fresnel.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}"));
    let exact = number(row("exact in f32 on the GPU"), "error");
    assert_says(&readme, &format!("stay within {exact:.1e} of f64"));
    let naive = number(row("naive Schlick inside"), "inside_mean");
    assert_says(&readme, &format!("(mean error {naive:.2} inside)"));
}

#[test]
fn the_depth_of_field_figures_are_the_chart() {
    let readme = readme();
    let dof = csv("dof");
    let error = |label: &str| {
        number(dof.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}")), "error")
    };
    assert_says(&readme, &format!("the FLIP mean is {:.3} for no blur at all", error("pinhole")));
    assert_says(&readme, &format!("{:.3} for the original's blurred copy", error("original")));
    assert_says(
        &readme,
        &format!(
            "{:.3}, {:.3} and {:.3} for the gather at 16, 48 and 128 taps ({:.3} at half resolution with 48)",
            error("gather 16"),
            error("gather 48"),
            error("gather 128"),
            error("gather 48 half")
        ),
    );
    assert_says(
        &readme,
        &format!(
            "{:.3}, {:.3} and {:.3} for 4, 16 and 64 accumulated",
            error("accumulation 4"),
            error("accumulation 16"),
            error("accumulation 64")
        ),
    );
}

#[test]
fn the_shadow_stability_figures_are_the_charts() {
    let readme = readme();
    let percent = |v: f64| format!("{:.3}%", 100.0 * v);
    let series = |name: &str, scheme: &str| -> Vec<(f64, f64)> {
        csv(name).iter().filter(|r| r["series"] == scheme).map(|r| (number(r, "x"), number(r, "y"))).collect()
    };
    let range = |points: &[(f64, f64)]| {
        let lo = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let hi = points.iter().map(|p| p.1).fold(0.0, f64::max);
        (lo, hi)
    };
    let (lo, hi) = range(&series("shadow-stability", "slope"));
    assert_says(&readme, &format!("{} to {} of the lit floor wrong from 2 to 90 degrees", percent(lo), percent(hi)));
    let (lo, hi) = range(&series("shadow-stability-range", "slope"));
    assert_says(&readme, &format!("{} to {} as far / near grows from 10 to 100,000", percent(lo), percent(hi)));
    let at = |points: Vec<(f64, f64)>, x: f64| points.iter().find(|p| (p.0 - x).abs() < 1e-9).expect("the point").1;
    let adaptive = at(series("shadow-stability-range", "adaptive"), 5.0);
    assert_says(&readme, &format!("breaks at far / near 100,000 ({:.1}%", 100.0 * adaptive));
}

#[test]
fn the_ambient_occlusion_figures_are_the_chart() {
    let readme = readme();
    let ao = csv("ao");
    let error = |label: &str| {
        number(ao.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}")), "error")
    };
    assert_says(
        &readme,
        &format!("the mean absolute AO error over the surface pixels is {:.3} with no AO at all", error("no AO")),
    );
    assert_says(
        &readme,
        &format!(
            "{:.4} for Bunnell's discs at one pass with the vertices' AO interpolated (3.2k elements; {:.4} at 12k), {:.4} with a gather per pixel instead",
            error("disc 1 pass per vertex"),
            error("disc 1 pass per vertex detail 4"),
            error("disc 1 pass")
        ),
    );
    let gtao = ["gtao 2x4", "gtao 4x8", "gtao 8x16"].map(error);
    let (lo, hi) = gtao.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &e| (lo.min(e), hi.max(e)));
    assert_says(
        &readme,
        &format!(
            "{lo:.3} to {hi:.3} for GTAO from 2x4 to 8x16 slices x steps ({:.3} for 4x8 without its denoise)",
            error("gtao 4x8 raw")
        ),
    );
    let row = |label: &str| ao.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}"));
    let ms = |label: &str| number(row(label), "ms");
    let span = |label: &str| (number(row(label), "ms_lo"), number(row(label), "ms_hi"));
    assert_says(
        &readme,
        &format!(
            "{:.0} ms with the per-vertex discs, {:.0} ms with GTAO 4x8 and {:.0} ms with the per-pixel gather, against {:.1} ms without AO",
            ms("disc 1 pass per vertex"),
            ms("gtao 4x8"),
            (ms("disc 1 pass") / 10.0).round() * 10.0,
            ms("no AO")
        ),
    );
    // The ties the README names must be ties in the CSV's intervals.
    let overlap = |a: &str, b: &str| {
        let ((a0, a1), (b0, b1)) = (span(a), span(b));
        a0 <= b1 && b0 <= a1
    };
    assert!(overlap("gtao 2x4", "disc 1 pass per vertex") && overlap("gtao 4x8", "gtao 4x8 raw"));
    assert!(overlap("disc 1 pass", "disc 1 pass detail 1") && overlap("disc 1 pass", "disc 1 pass detail 4"));
    let (g, d) = (span("gtao 2x4"), span("disc 1 pass per vertex"));
    assert_says(
        &readme,
        &format!(
            "({:.0} ms, interval {:.0} to {:.0}, against {:.0}, {:.0} to {:.0})",
            ms("gtao 2x4"),
            g.0,
            g.1,
            ms("disc 1 pass per vertex"),
            d.0,
            d.1
        ),
    );
    assert_says(
        &readme,
        &format!(
            "(4x8 with and without it: {:.0} and {:.0} ms, intervals overlapping)",
            ms("gtao 4x8"),
            ms("gtao 4x8 raw")
        ),
    );
}

/// Two significant figures, as the README writes errors: 17, 8.0, 0.78.
fn two_figures(x: f64) -> String {
    if x >= 10.0 {
        format!("{x:.0}")
    } else if x >= 1.0 {
        format!("{x:.1}")
    } else {
        format!("{x:.2}")
    }
}

#[test]
fn the_thin_film_figures_are_the_chart() {
    let readme = readme();
    let film = csv("thinfilm");
    let row = |label: &str| film.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}"));
    let error = |label: &str| two_figures(number(row(label), "error"));
    assert_says(
        &readme,
        &format!(
            "is {} for one wavelength per channel (RGB), {} for the original's fringe",
            error("RGB"),
            error("texture")
        ),
    );
    let spectral: Vec<String> = ["N=4", "N=8", "N=16", "N=32", "N=64"].map(error).to_vec();
    assert_says(
        &readme,
        &format!(
            "texture, and {} and {} for 4, 8, 16, 32, 64 and 128 wavelengths",
            spectral.join(", "),
            error("N=128")
        ),
    );
    let ms = |label: &str| number(row(label), "ms");
    let (rgb, n32) = (row("RGB"), row("N=32"));
    assert!(number(rgb, "ms_hi") < number(n32, "ms_lo"), "the README says the intervals are apart");
    assert_says(
        &readme,
        &format!(
            "32 cost {:.1} times RGB ({:.1} against {:.1} ms a frame, intervals apart)",
            ms("N=32") / ms("RGB"),
            ms("N=32"),
            ms("RGB")
        ),
    );
}
