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
    let count = |label: &str, column: &str| number(row(label), column);
    assert_says(
        &readme,
        &format!(
            "it executes {:.0} operations and {:.1} fetches per pixel against their {:.0} and {:.1}",
            count("gtao 2x4", "alu_ops"),
            count("gtao 2x4", "fetches"),
            count("disc 1 pass per vertex", "alu_ops"),
            count("disc 1 pass per vertex", "fetches")
        ),
    );
    assert_says(
        &readme,
        &format!(
            "(4x8 with and without it: {:.0} and {:.0} ms, intervals overlapping; {:.1} against {:.1} invocations per pixel)",
            ms("gtao 4x8"),
            ms("gtao 4x8 raw"),
            count("gtao 4x8", "invocations"),
            count("gtao 4x8 raw", "invocations")
        ),
    );
    assert_says(
        &readme,
        &format!(
            "though it executes {:.0}, {:.0} and {:.0} operations per pixel",
            count("disc 1 pass detail 1", "alu_ops"),
            count("disc 1 pass", "alu_ops"),
            count("disc 1 pass detail 4", "alu_ops")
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

/// The row of `rows` labelled `label`.
fn row<'a>(
    rows: &'a [std::collections::HashMap<String, String>],
    label: &str,
) -> &'a std::collections::HashMap<String, String> {
    rows.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}"))
}

/// Whether the 95% intervals of two rows overlap (a tie).
/// The labels of a sweep's Pareto front, in the CSV's order.
fn front(rows: &[std::collections::HashMap<String, String>]) -> Vec<&str> {
    rows.iter().filter(|r| r["pareto"] == "true").map(|r| r["label"].as_str()).collect()
}

fn ties(a: &std::collections::HashMap<String, String>, b: &std::collections::HashMap<String, String>) -> bool {
    number(a, "ms_lo") <= number(b, "ms_hi") && number(b, "ms_lo") <= number(a, "ms_hi")
}

#[test]
fn the_fresnel_timings_are_the_chart() {
    let readme = readme();
    let f = csv("fresnel");
    let (exact, schlick, naive) =
        (row(&f, "exact in f32 on the GPU"), row(&f, "Schlick"), row(&f, "naive Schlick inside"));
    assert!(ties(exact, schlick) && ties(schlick, naive) && ties(exact, naive), "the README says all three tie");
    assert_says(
        &readme,
        &format!(
            "{:.1} ms exact, {:.1} ms Schlick, {:.1} ms naive Schlick",
            number(exact, "ms"),
            number(schlick, "ms"),
            number(naive, "ms")
        ),
    );
}

#[test]
fn the_dispersion_figures_are_the_chart() {
    let readme = readme();
    let d = csv("dispersion");
    let e = |label: &str| number(row(&d, label), "error");
    assert_says(&readme, &format!("changes it by a FLIP mean of {:.5})", number(&d[0], "reference_self")));
    assert_says(
        &readme,
        &format!(
            "the FLIP mean is {:.3} for one wavelength per channel, {:.2} for 4 (ghost images), {:.3} for 8 and {:.3} for 16, 32 and 64",
            e("N=3 (per channel)"),
            e("N=4"),
            e("N=8"),
            e("N=16")
        ),
    );
    for label in ["N=32", "N=64"] {
        assert_eq!(format!("{:.3}", e(label)), format!("{:.3}", e("N=16")), "{label}");
    }
    assert_says(&readme, &format!("without dispersion is {:.3} off", number(&d[0], "no_dispersion_floor")));
    let ms = |label: &str| number(row(&d, label), "ms");
    assert_says(
        &readme,
        &format!(
            "on lavapipe cost {:.1} times as much ({:.0} against {:.1} ms a frame)",
            ms("N=16") / ms("N=3 (per channel)"),
            ms("N=16"),
            ms("N=3 (per channel)")
        ),
    );
    assert!(number(row(&d, "N=3 (per channel)"), "ms_hi") < number(row(&d, "N=16"), "ms_lo"));
    let solid: Vec<f64> = d.iter().map(|r| number(r, "flip_vs_solid_glass")).collect();
    let (lo, hi) = solid.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    assert_says(&readme, &format!("every setting is {lo:.2} to {hi:.2} off"));
}

#[test]
fn the_kajiya_kay_figures_are_the_chart() {
    let readme = readme();
    let k = csv("kajiyakay");
    let e = |label: &str| number(row(&k, label), "error");
    assert_says(&readme, &format!("falls from {:.1} at 4 texels to {:.3} at 256", e("LUT 4"), e("LUT 256")));
    assert_says(&readme, &format!("analytic WGSL is within {:.1e} of f64", e("analytic")));
    let ms: Vec<f64> = k.iter().map(|r| number(r, "ms")).collect();
    let (lo, hi) = ms.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    assert_says(&readme, &format!("(medians {lo:.1} to {hi:.1} ms, intervals overlapping)"));
    let analytic = row(&k, "analytic");
    assert!(k.iter().all(|r| ties(r, analytic)), "the README says every setting ties with the analytic model");
}

#[test]
fn the_texture_filter_figures_are_the_chart() {
    let readme = readme();
    let m = csv("mipmap");
    let e = |label: &str| number(row(&m, label), "error");
    assert_says(
        &readme,
        &format!(
            "the FLIP mean is {:.3} for nearest texels of level 0, {:.3} for bilinear, {:.3} for the nearest mip level and {:.3} for trilinear",
            e("nearest"),
            e("linear"),
            e("nearest mip"),
            e("trilinear")
        ),
    );
    let (tri, nearest, mip) = (row(&m, "trilinear"), row(&m, "nearest"), row(&m, "nearest mip"));
    assert_says(
        &readme,
        &format!(
            "it costs {:.1} ms a frame on lavapipe against {:.1} for nearest texels of level 0 and {:.1} for the nearest mip level, whose interval it clears",
            number(tri, "ms"),
            number(nearest, "ms"),
            number(mip, "ms")
        ),
    );
    assert!(!ties(tri, mip), "the README says trilinear's interval clears the nearest mip level's");
    assert_eq!(front(&m), ["nearest mip", "trilinear"], "the README says the front is those two");
    let counts = |r: &std::collections::HashMap<String, String>| {
        (r["invocations"].clone(), r["alu_ops"].clone(), r["fetches"].clone())
    };
    assert!(m.iter().all(|r| counts(r) == counts(tri)), "the README says the four execute the same");
    assert_says(
        &readme,
        &format!(
            "execute the same per pixel ({:.2} invocations, {:.0} ALU and {:.2} fetches)",
            number(tri, "invocations"),
            number(tri, "alu_ops"),
            number(tri, "fetches")
        ),
    );
}

#[test]
fn the_mirror_figures_are_the_chart() {
    let readme = readme();
    let m = csv("mirror");
    let at = |x: f64| -> Vec<f64> {
        m.iter().filter(|r| (number(r, "x") - x).abs() < 1e-9).map(|r| number(r, "y")).collect()
    };
    let span = |v: Vec<f64>| v.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &y| (l.min(y), h.max(y)));
    let (c0, _) = span(at(0.0));
    let (_, t1) = span(at(0.1));
    assert_says(&readme, &format!("has doubled ({c0:.2} to {t1:.2})"));
    let (q0, q1) = span(at(0.25));
    assert!((q0 - 0.2).abs() < 0.03 && (q1 - 0.2).abs() < 0.03, "the README says it saturates near 0.2: {q0} to {q1}");
}

#[test]
fn the_shadow_map_figures_are_the_chart() {
    let readme = readme();
    let s = csv("shadow");
    let pct = |label: &str, digits: usize| format!("{:.*}%", digits, 100.0 * number(row(&s, label), "error"));
    assert_says(&readme, &format!("the worst is VSM on a 256 map ({}", pct("256 vsm slope", 2)));
    assert_says(
        &readme,
        &format!(
            "({} at 256 to {} at 2048 for one-texel lookups)",
            pct("256 none slope", 2),
            pct("2048 none slope", 3)
        ),
    );
    assert_says(&readme, &format!("the slope-scaled bias: {} wrong", pct("256 hardware slope", 2)));
    let ms = |label: &str| number(row(&s, label), "ms");
    assert_says(
        &readme,
        &format!(
            "holds two points: a 512 map with the 2x2 compare ({} wrong, {:.0} ms) and a 2048 map with 5x5 PCF ({} wrong, {:.0} ms",
            pct("512 hardware slope", 3),
            ms("512 hardware slope"),
            pct("2048 pcf5 slope", 3),
            ms("2048 pcf5 slope")
        ),
    );
    assert_eq!(front(&s), ["512 hardware slope", "2048 pcf5 slope"], "the README names the front");
    assert!(!ties(row(&s, "512 hardware slope"), row(&s, "2048 pcf5 slope")), "the README says they separate");
    let count = |label: &str, column: &str| number(row(&s, label), column);
    assert_says(
        &readme,
        &format!(
            "executes {:.0} operations and {:.1} fetches with the 2x2 compare, {:.0} and {:.1} with 3x3 PCF and {:.0} and {:.1} with 5x5",
            count("1024 hardware slope", "alu_ops"),
            count("1024 hardware slope", "fetches"),
            count("1024 pcf3 slope", "alu_ops"),
            count("1024 pcf3 slope", "fetches"),
            count("1024 pcf5 slope", "alu_ops"),
            count("1024 pcf5 slope", "fetches")
        ),
    );
    assert_says(
        &readme,
        &format!(
            "shades {:.2}, {:.2} and {:.2} invocations per pixel for maps of 512, 1024 and 2048",
            count("512 hardware slope", "invocations"),
            count("1024 hardware slope", "invocations"),
            count("2048 hardware slope", "invocations")
        ),
    );
    assert_says(&readme, &format!("unless the budget is under {}", pct("512 hardware slope", 3)));
    let slope: Vec<f64> = s.iter().filter(|r| r["bias"] == "slope").map(|r| number(r, "ms")).collect();
    let (lo, hi) = slope.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    assert_says(&readme, &format!("settings cost {lo:.0} to {hi:.0} ms for the depth and eye passes"));
    let worst = s.iter().map(|r| number(r, "error")).fold(0.0, f64::max);
    assert!(worst < 0.005, "the README says every setting stays under 0.5%: {worst}");
}

#[test]
fn the_soft_shadow_figures_are_the_chart() {
    let readme = readme();
    let s = csv("shadow-soft");
    let e = |label: &str| number(row(&s, label), "error");
    assert_says(&readme, &format!("is {:.3} for PCSS at maps of 1024 and 2048", e("1024 pcss")));
    assert_eq!(format!("{:.3}", e("2048 pcss")), format!("{:.3}", e("1024 pcss")));
    assert_says(&readme, &format!("3x3 PCF {:.2} at 512 and {:.2} at 2048", e("512 pcf3"), e("2048 pcf3")));
    assert_says(&readme, &format!("7x7 {:.3} at 512", e("512 pcf7")));
    assert_says(&readme, &format!("and {:.2} at 2048. VSM", e("2048 pcf7")));
    assert_says(&readme, &format!("a fixed kernel, {:.2} at 512 to {:.2} at 2048", e("512 vsm"), e("2048 vsm")));
}

/// The operation counts the README quotes are the CSVs' `alu_ops` and
/// `fetches` columns.
#[test]
fn the_counted_costs_are_the_charts() {
    let readme = readme();
    let ops = |chart: &str, label: &str| {
        let rows = csv(chart);
        let r = row(&rows, label);
        (number(r, "alu_ops"), number(r, "fetches"))
    };
    let thousands = |v: f64| format!("{:.1}k", v / 1e3);
    let (exact, schlick) = (ops("fresnel", "exact in f32 on the GPU").0, ops("fresnel", "Schlick").0);
    assert_says(
        &readme,
        &format!(
            "Schlick executes {:.1} operations per evaluation against the exact equations' {:.1}, a difference of {:.1} operations",
            schlick,
            exact,
            exact - schlick
        ),
    );
    let (rgb, texture, n4, n32) =
        (ops("thinfilm", "RGB"), ops("thinfilm", "texture"), ops("thinfilm", "N=4"), ops("thinfilm", "N=32"));
    assert_eq!(texture.1, 1.0);
    let per_wavelength = (n32.0 - ops("thinfilm", "N=16").0) / 16.0;
    assert_says(
        &readme,
        &format!(
            "RGB executes {:.0} operations, the texture {:.0} and a fetch, and the spectral method {:.0} at N = 4 and {} at N = 32, growing by {:.0} per wavelength",
            rgb.0,
            texture.0,
            n4.0,
            thousands(n32.0),
            per_wavelength
        ),
    );
    let (n16, rgb3) = (ops("dispersion", "N=16"), ops("dispersion", "N=3 (per channel)"));
    assert_says(
        &readme,
        &format!(
            "16 execute {} operations and {:.0} cube-map fetches per pixel against {:.0} and {:.0} for per channel",
            thousands(n16.0),
            n16.1,
            rgb3.0,
            rgb3.1
        ),
    );
    let (analytic, lut) = (ops("kajiyakay", "analytic"), ops("kajiyakay", "LUT 16"));
    assert_says(
        &readme,
        &format!(
            "the table saves {:.0} of the analytic model's {:.0} operations per pixel for {:.1} fetches",
            analytic.0 - lut.0,
            analytic.0,
            lut.1
        ),
    );
    let shiny = csv("shiny");
    let alu: Vec<f64> = shiny.iter().map(|r| number(r, "alu_ops")).collect();
    assert!(alu.iter().all(|a| *a == alu[0]), "the README says every exponent executes the same: {alu:?}");
    assert_says(&readme, &format!("executes the same {:.0} operations per pixel", alu[0]));
}

#[test]
fn the_reflection_figures_are_the_charts() {
    let readme = readme();
    let span = |chart: &str, parallax: &str| {
        csv(chart)
            .iter()
            .filter(|r| r["parallax"] == parallax)
            .map(|r| number(r, "error"))
            .fold((f64::INFINITY, 0.0f64), |(l, h), e| (l.min(e), h.max(e)))
    };
    let (centre, off) = (span("reflection-centred", "off"), span("reflection", "off"));
    // One figure for every face size: the spread must round away.
    assert_eq!(format!("{:.2}", centre.0), format!("{:.2}", centre.1), "{centre:?}");
    assert_eq!(format!("{:.2}", off.0), format!("{:.2}", off.1), "{off:?}");
    assert_says(
        &readme,
        &format!(
            "0.8 away from that point and the walls are near: without correction the reflection's FLIP mean against the ray-traced mirror is {:.2} at the room's centre and {:.2} with the mirror 2 from one wall",
            centre.0, off.0
        ),
    );
    let off_centre = csv("reflection");
    let invocations: Vec<String> = ["64", "128", "256", "512", "1024"]
        .iter()
        .map(|size| format!("{:.2}", number(row(&off_centre, size), "invocations")))
        .collect();
    assert_says(
        &readme,
        &format!(
            "a frame shades {}, {}, {}, {} and {} invocations per pixel of the 256x256 image",
            invocations[0], invocations[1], invocations[2], invocations[3], invocations[4]
        ),
    );
    let (boxed_centre, boxed_off) = (span("reflection-centred", "box"), span("reflection", "box"));
    assert_says(
        &readme,
        &format!(
            "brings it to {:.2} to {:.2} at the centre and {:.2} to {:.2} off-centre",
            boxed_centre.0, boxed_centre.1, boxed_off.0, boxed_off.1
        ),
    );
}

#[test]
fn the_reference_speed_figures_are_the_charts() {
    let readme = readme();
    let speed = csv("reference-speed");
    let at = |series: &str, k: usize| {
        let rows: Vec<_> = speed.iter().filter(|r| r["series"] == series).collect();
        assert_eq!(rows.len(), 3, "{series}: {rows:?}");
        number(rows[k], "median")
    };
    let (one, two) = ((at("1 thread", 0), at("2 threads", 0)), (at("1 thread", 2), at("2 threads", 2)));
    assert_says(
        &readme,
        &format!(
            "traces {:.1} M primary and shadow rays per second on one thread and {:.1} M on two at 10,000 triangles, \
             falling to {:.1} and {:.1} M at 1,000,000 triangles",
            one.0, one.1, two.0, two.1
        ),
    );
    assert_says(
        &readme,
        &format!("two threads give {:.1} times one thread at 10^4 and {:.1} at 10^6", one.1 / one.0, two.1 / two.0),
    );
    let build = csv("reference-build");
    let get = |series: &str, k: usize| number(build.iter().filter(|r| r["series"] == series).nth(k).unwrap(), "median");
    let (small, large, ideal) = (get("measured", 0), get("measured", 2), get("n log2 n growth from 10^4", 2));
    assert!(large <= ideal, "the committed build grows faster than n log2 n: {large} > {ideal}");
    assert_says(
        &readme,
        &format!(
            "The build costs {small:.2} microseconds per triangle at 10^4 and {large:.2} at 10^6, under the \
             {ideal:.2} that n log2 n growth"
        ),
    );
}

/// The README's paragraph on dynamicao's levels of detail states the
/// `ao-detail` chart's figures, and the default `elements_px` is the
/// cheapest setting on the chart within 1% of the full mesh's error.
#[test]
fn the_ao_detail_figures_are_the_chart() {
    let readme = readme();
    let rows = csv("ao-detail");
    let row = |label: &str| rows.iter().find(|r| r["label"] == label).unwrap_or_else(|| panic!("no row {label}"));
    let (ms, error) = (|l: &str| number(row(l), "ms"), |l: &str| number(row(l), "error"));
    let (full, four) = ("per pixel, every vertex an element", "per pixel, elements within 4 px");
    assert_says(
        &readme,
        &format!(
            "every vertex an element {:.0} ms a frame at an error of {:.4}, elements within 4 pixels {:.0} ms ({:.1} \
             times less) at {:.4}, within 16 pixels {:.0} ms at {:.4}",
            ms(full),
            error(full),
            ms(four),
            ms(full) / ms(four),
            error(four),
            ms("per pixel, elements within 16 px"),
            error("per pixel, elements within 16 px")
        ),
    );
    let (vertex, half, one) =
        ("per vertex, every triangle", "per vertex, drawn within 0.5 px", "per vertex, drawn within 1 px");
    assert_says(
        &readme,
        &format!(
            "{:.0} ms drawn in full, {:.0} ms within half a pixel and {:.0} ms within 1 pixel, all at {:.4}",
            ms(vertex),
            ms(half),
            ms(one),
            error(one)
        ),
    );
    let budget = 1.01 * error(full);
    let cheapest = rows
        .iter()
        .filter(|r| r["label"].starts_with("per pixel") && number(r, "error") <= budget)
        .min_by(|a, b| number(a, "ms").total_cmp(&number(b, "ms")))
        .expect("a setting within the budget");
    let knobs = lucent_lecture::knobs_for::<lucent_lecture::DynamicAo>(&[]).unwrap();
    let default = knobs.assignment(knobs.position("elements_px").unwrap()).unwrap();
    assert!(
        cheapest["settings"].split(' ').any(|s| s == default),
        "the cheapest within 1% of the full mesh's error is {:?}, not the default {default}",
        cheapest["label"]
    );
}

/// A figure as the scale table prints it: three significant digits, or
/// whole milliseconds from 100.
fn sig(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else if v >= 1.0 {
        format!("{v:.2}")
    } else {
        // The CPU's figures under a millisecond: three digits after the zeros.
        let decimals = (2 - v.log10().floor() as i64).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

/// `series` of `scale-DEMO` at its smallest and its largest density, as
/// (log10 of the triangles, median).
fn scale_ends(demo: &str, series: &str) -> ((f64, f64), (f64, f64)) {
    let chart = csv(&format!("scale-{demo}"));
    let points: Vec<(f64, f64)> =
        chart.iter().filter(|r| r["series"] == series).map(|r| (number(r, "x"), number(r, "median"))).collect();
    assert_eq!(points.len(), 4, "scale-{demo} has four densities of {series:?}");
    (points[0], points[3])
}

#[test]
fn the_scale_table_is_the_charts() {
    let readme = readme();
    let rows = [
        ("hwshadowmap", "pass: shadow map (GPU ms)", "shadow map pass, GPU"),
        ("hwshadowmap", "pass: eye (GPU ms)", "eye pass, GPU"),
        ("hwshadowmap", "cpu: frame recording (CPU ms)", "frame recording, CPU"),
        ("hwshadowmap", "cpu: prepare (CPU ms)", "its preparation (both views' uniforms and levels of detail), CPU"),
        ("hwshadowmap", "cpu: frame graph (CPU ms)", "its frame graph (plan, culling, recording), CPU"),
        ("hwshadowmap", "frame, wall (ms)", "frame, wall"),
        ("hwshadowmap", "cpu, on a knob change: shadow fit (CPU ms)", "shadow fit on a knob change (not a frame), CPU"),
        ("reflection", "pass: cube faces (all six) (GPU ms)", "six cube faces, GPU"),
        ("reflection", "pass: main (GPU ms)", "main pass, GPU"),
        ("reflection", "cpu: frame recording (CPU ms)", "frame recording, CPU"),
        ("reflection", "cpu: frame graph (CPU ms)", "its frame graph (seven views prepared and recorded), CPU"),
        ("reflection", "frame, wall (ms)", "frame, wall"),
        ("depthoffield", "pass: scene (GPU ms)", "scene pass, GPU"),
        ("depthoffield", "pass: gather (GPU ms)", "gather pass, GPU"),
        ("depthoffield", "cpu: frame recording (CPU ms)", "frame recording, CPU"),
        ("depthoffield", "frame, wall (ms)", "frame, wall"),
        ("dynamicao", "pass: geometry (GPU ms)", "geometry pass, GPU"),
        ("dynamicao", "pass: elements (GPU ms)", "element passes, GPU"),
        ("dynamicao", "pass: disc pixels (GPU ms)", "per-pixel disc gather, GPU"),
        ("dynamicao", "cpu: disc tree build and upload (CPU ms)", "disc tree build and upload (the model moves), CPU"),
        ("dynamicao", "cpu: frame recording (CPU ms)", "frame recording, the tree built in it, CPU"),
        ("dynamicao", "cpu, model still: frame recording (CPU ms)", "frame recording, model still (tree kept), CPU"),
        ("dynamicao", "cpu, model still: frame graph (CPU ms)", "its frame graph, model still (plans the skip), CPU"),
        ("dynamicao", "frame outside its GPU passes (ms)", "frame outside its timed passes (the disc compute passes)"),
        ("dynamicao", "frame, wall (ms)", "frame, wall"),
        ("hwshadowmap", "tracer: BVH build of the model (ms)", "lucent-reference: BVH build"),
        (
            "hwshadowmap",
            "truth: first pass, 128x128, its BVH built (ms)",
            "truth's first pass, 128x128 (prepares the scene)",
        ),
        ("hwshadowmap", "truth: a later pass, 128x128 (ms)", "truth's later pass, 128x128"),
        ("depthoffield", "truth: a later pass, 128x128 (ms)", "truth's later pass, 128x128 (16 lens samples)"),
    ];
    for (demo, series, label) in rows {
        let ((x0, y0), (x1, y1)) = scale_ends(demo, series);
        let growth = (y1.log10() - y0.log10()) / (x1 - x0);
        assert_says(&readme, &format!("| {demo} | {label} | {} | {} | {growth:.2} |", sig(y0), sig(y1)));
    }
}

/// The paragraph on the frames' CPU work states pairs of the scale table's
/// figures (at the smallest and the largest density) and their growth.
#[test]
fn the_cpu_paragraph_is_the_charts() {
    let readme = readme();
    let pairs = [
        ("hwshadowmap", "cpu: frame recording (CPU ms)", true),
        ("reflection", "cpu: frame recording (CPU ms)", false),
        ("depthoffield", "cpu: frame recording (CPU ms)", false),
        ("dynamicao", "cpu: disc tree build and upload (CPU ms)", true),
        ("dynamicao", "cpu, model still: frame recording (CPU ms)", false),
        ("dynamicao", "cpu, model still: frame graph (CPU ms)", false),
        ("hwshadowmap", "cpu, on a knob change: shadow fit (CPU ms)", true),
    ];
    for (demo, series, with_growth) in pairs {
        let ((x0, y0), (x1, y1)) = scale_ends(demo, series);
        let pair = format!("{} and {} ms", sig(y0), sig(y1));
        // The paragraph: from its first words to the table after it.
        let after = readme.split("The CPU's part of a frame").nth(1).expect("the README's CPU paragraph");
        let flat = after.split("| `reference-speed`").next().unwrap_or_default();
        assert!(flat.contains(&pair), "the CPU paragraph does not say {pair:?} of scale-{demo}'s {series:?}");
        if with_growth {
            let growth = format!("{:.2}", (y1.log10() - y0.log10()) / (x1 - x0));
            let stated = flat.split(&pair).nth(1).and_then(|rest| rest.split("growth ").nth(1));
            assert!(
                stated.is_some_and(|g| g.starts_with(&growth)),
                "the CPU paragraph's growth after {pair:?} is not {growth} (scale-{demo}'s {series:?})"
            );
        }
    }
}

/// Every committed sweep's `pareto` column is the front lucent-eval's rule
/// gives for its committed times and errors: a CSV written by an older
/// rule, or edited by hand, fails here.
#[test]
fn every_committed_front_is_the_rule_applied_to_its_rows() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/charts");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let Some(name) = path.file_name().and_then(|n| n.to_str()).and_then(|n| n.strip_suffix(".csv")) else {
            continue;
        };
        let rows = csv(name);
        if rows.first().is_none_or(|r| !r.contains_key("pareto") || !r.contains_key("ms_lo")) {
            continue;
        }
        let mut sweep = lucent_eval::Sweep::new(name, name, "error", "time");
        for r in &rows {
            let (median, lo, hi) = (number(r, "ms"), number(r, "ms_lo"), number(r, "ms_hi"));
            let interval = lucent_eval::Interval { median, lo, hi, confidence: 0.95 };
            sweep.push(r["label"].clone(), &[], interval, number(r, "error"));
        }
        let rule: Vec<&str> = sweep.pareto_front().into_iter().map(|i| rows[i]["label"].as_str()).collect();
        let mut committed = front(&rows);
        let mut sorted_rule = rule.clone();
        committed.sort_unstable();
        sorted_rule.sort_unstable();
        assert_eq!(sorted_rule, committed, "{name}.csv: its pareto column is not the rule's front");
        checked += 1;
    }
    assert!(checked >= 12, "only {checked} sweeps with intervals found");
}

#[test]
fn the_msaa_figures_are_the_chart() {
    let readme = readme();
    let rows = csv("msaa");
    let at = |demo: &str, n: &str| {
        rows.iter().find(|r| r["demo"] == demo && r["msaa"] == n).unwrap_or_else(|| panic!("no {demo} at msaa={n}"))
    };
    let demos = [("diffuse", "`diffuse`"), ("reflection", "`reflection`"), ("hwshadowmap", "`hwshadowmap`")];
    let edge: Vec<String> = demos
        .iter()
        .map(|(d, _)| format!("{:.4} to {:.4}", number(at(d, "1"), "error"), number(at(d, "4"), "error")))
        .collect();
    assert_says(
        &readme,
        &format!(
            "the edge FLIP falls from {} for `diffuse`, from {} for `reflection` and from {} for `hwshadowmap`",
            edge[0], edge[1], edge[2]
        ),
    );
    let interior: Vec<f64> = demos
        .iter()
        .map(|(d, _)| (number(at(d, "4"), "interior_flip") - number(at(d, "1"), "interior_flip")).abs())
        .collect();
    assert!(interior.iter().all(|&d| d <= 3e-4), "the interior moved by {interior:?}");
    assert_says(
        &readme,
        &format!(
            "({:.5} and {:.5} for `diffuse`)",
            number(at("diffuse", "1"), "interior_flip"),
            number(at("diffuse", "4"), "interior_flip")
        ),
    );
    let share: Vec<String> = demos
        .iter()
        .map(|(d, _)| {
            let (one, four) = (number(at(d, "1"), "image_flip"), number(at(d, "4"), "image_flip"));
            format!("{:.1}%", 100.0 * (one - four) / one)
        })
        .collect();
    assert_says(
        &readme,
        &format!(
            "aliasing was {} of `diffuse`'s error against the reference, {} of `reflection`'s and {} of `hwshadowmap`'s",
            share[0], share[1], share[2]
        ),
    );
    let ratios: Vec<f64> = demos.iter().map(|(d, _)| number(at(d, "4"), "ms") / number(at(d, "1"), "ms")).collect();
    let (lo, hi) = ratios.iter().fold((f64::MAX, 0.0f64), |(lo, hi), &r| (lo.min(r), hi.max(r)));
    assert_says(&readme, &format!("The frame takes {lo:.1} to {hi:.1} times as long"));
}
