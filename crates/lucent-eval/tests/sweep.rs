//! Sweeps, Pareto fronts, budgets, CSV and charts.

use lucent_eval::{
    Cheapest, Interval, Ops, Sweep, median_after_warmup, misclassified_fraction, write_chart, write_interval_chart,
    write_series_chart,
};

fn sample() -> Sweep {
    let mut s = Sweep::new("demo", "a made-up technique", "FLIP mean", "wall time");
    for (label, ms, err) in
        [("q=1", 1.0, 0.30), ("q=2", 2.0, 0.10), ("q=3", 2.5, 0.20), ("q=4", 4.0, 0.02), ("q=5", 5.0, 0.02)]
    {
        s.push(label, &[("quality", label[2..].to_string()), ("note", "a, b".into())], ms, err);
    }
    s
}

#[test]
fn the_pareto_front_keeps_only_undominated_points() {
    let s = sample();
    // q=3 is slower and worse than q=2; q=5 is slower than q=4 at equal error.
    let labels: Vec<&str> = s.pareto_front().iter().map(|&i| s.points[i].label.as_str()).collect();
    assert_eq!(labels, ["q=1", "q=2", "q=4"]);
}

#[test]
fn nan_points_are_never_on_the_front() {
    let mut s = sample();
    s.push("broken", &[], 0.5, f64::NAN);
    assert!(!s.pareto_front().contains(&(s.points.len() - 1)));
}

#[test]
fn the_cheapest_setting_within_a_budget() {
    let s = sample();
    assert_eq!(s.cheapest_within(0.15).unwrap().label, "q=2");
    assert_eq!(s.cheapest_within(0.05).unwrap().label, "q=4");
    assert_eq!(s.cheapest_within(1.0).unwrap().label, "q=1");
    assert!(s.cheapest_within(0.01).is_none());
    // What was given up for the budget: the front's point just cheaper.
    assert_eq!(s.cheapest(0.05), Some(Cheapest { within: 3, next_cheaper: Some(1) }));
    assert_eq!(s.cheapest(1.0), Some(Cheapest { within: 0, next_cheaper: None }));
}

/// With intervals (automatic quality's sweeps), a setting that ties the
/// cheapest on time and has less error is taken over it; a tie does not
/// chain into a setting that is surely slower.
#[test]
fn the_cheapest_within_a_budget_by_the_interval_rule() {
    let interval = |median: f64, lo: f64, hi: f64| Interval { median, lo, hi, confidence: 0.95 };
    let mut s = Sweep::new("auto", "t", "error", "time");
    s.push("q=1", &[], interval(10.0, 9.0, 11.0), 0.05);
    s.push("q=2", &[], interval(20.0, 19.0, 21.0), 0.01);
    // Ties with q=2 on time and has less error: taken over it.
    s.push("q=3", &[], interval(20.5, 18.5, 22.0), 0.004);
    s.push("q=4", &[], interval(40.0, 39.0, 41.0), 0.001);
    let pick = |budget| s.cheapest(budget).map(|c| (c.within, c.next_cheaper));
    assert_eq!(pick(0.1), Some((0, None)), "everything fits: the cheapest");
    assert_eq!(pick(0.02), Some((2, Some(0))), "q=2 ties with q=3, which has less error");
    assert_eq!(pick(0.002), Some((3, Some(2))));
    assert_eq!(pick(0.0001), None);
    // a ties b and b ties c, but a is surely faster than c. c beats b (less
    // error, tied time), so b is off the front, and a stays on it: within
    // 0.01 the pick is a, the cheapest, never b.
    let mut chain = Sweep::new("chain", "t", "error", "time");
    chain.push("a", &[], interval(10.0, 9.0, 12.0), 0.003);
    chain.push("b", &[], interval(12.5, 11.5, 14.0), 0.002);
    chain.push("c", &[], interval(15.0, 13.5, 16.0), 0.001);
    assert_eq!(chain.cheapest(0.01), Some(Cheapest { within: 0, next_cheaper: None }));
    assert_eq!(chain.cheapest(0.0025), Some(Cheapest { within: 2, next_cheaper: Some(0) }));
}

/// The timing loop visits every setting once per round, so a burst of load
/// lands on one round of several settings; each setting's interval is its
/// own rounds'. A timer that measures nothing is an error, not a NaN.
#[test]
fn interleaved_rounds_visit_every_setting_once_a_round() {
    let mut order = Vec::new();
    let times = lucent_eval::interleaved::<lucent_eval::EvalError>(3, 9, |i| {
        order.push(i);
        Ok((10 * (i + 1) + order.len() % 5) as f64)
    })
    .unwrap();
    assert_eq!(order, [0, 1, 2].repeat(9));
    assert_eq!(times.len(), 3);
    for (i, t) in times.iter().enumerate() {
        let base = (10 * (i + 1)) as f64;
        assert!(t.lo >= base && t.hi <= base + 4.0 && t.lo <= t.median && t.median <= t.hi, "{i}: {t:?}");
    }
    let none = lucent_eval::interleaved::<lucent_eval::EvalError>(2, 9, |i| Ok(if i == 1 { f64::NAN } else { 1.0 }));
    let e = none.unwrap_err().to_string();
    assert!(e.contains("setting 1 gave no finite time in 9 rounds"), "{e}");
}

#[test]
fn csv_has_one_row_per_setting() {
    insta::assert_snapshot!(sample().to_csv());
}

#[test]
fn medians_skip_warmup_and_non_finite_values() {
    assert_eq!(median_after_warmup(&[100.0, 3.0, 1.0, 2.0], 1), Some(2.0));
    assert_eq!(median_after_warmup(&[100.0, 4.0, 1.0, 2.0, 3.0], 1), Some(2.5));
    assert_eq!(median_after_warmup(&[1.0, f64::NAN, 3.0], 0), Some(2.0));
    assert_eq!(median_after_warmup(&[5.0], 1), None);
}

#[test]
fn misclassified_pixels() {
    let a = [true, true, false, false];
    let b = [true, false, false, true];
    assert_eq!(misclassified_fraction(&a, &b).unwrap(), 0.5);
    assert!(misclassified_fraction(&a, &b[..3]).is_err());
}

#[test]
fn charts_are_written_as_svg_png_and_csv() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("chart-test");
    let [svg, png, csv] = write_chart(&sample(), &dir).unwrap_or_else(|e| panic!("{e}"));
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.contains("<svg") && svg_text.contains("q=4") && svg_text.contains("Pareto front"));
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (900, 600));
    // Something other than the white background was drawn: the red front.
    assert!(img.pixels().any(|p| p[0] > 180 && p[1] < 100 && p[2] < 100));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), sample().to_csv());
}

#[test]
fn an_empty_sweep_is_an_error() {
    let s = Sweep::new("empty", "nothing", "error", "time");
    assert!(write_chart(&s, std::env::temp_dir()).is_err());
}

fn series() -> Vec<(String, Vec<(f64, f64)>)> {
    vec![
        ("rising".to_string(), vec![(0.0, 0.0), (10.0, 0.5), (20.0, 4.0)]),
        ("falling, quoted".to_string(), vec![(0.0, 2.0), (10.0, 0.25), (20.0, 0.0125)]),
    ]
}

#[test]
fn series_charts_are_written_as_svg_png_and_csv() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("series-chart-test");
    for log_y in [false, true] {
        let name = if log_y { "series-log" } else { "series-linear" };
        let [svg, png, csv] = write_series_chart(name, "two lines", "thickness (nm)", "error", &series(), log_y, &dir)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(svg, dir.join(format!("{name}.svg")));
        let svg_text = std::fs::read_to_string(&svg).unwrap();
        assert!(svg_text.contains("<svg") && svg_text.contains("rising") && svg_text.contains("thickness (nm)"));
        let img = image::open(&png).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (900, 600));
        // The first series is drawn in red, the second in orange.
        assert!(img.pixels().any(|p| p[0] > 190 && p[1] < 60 && p[2] < 60), "{name}: no red line");
        assert!(img.pixels().any(|p| p[0] > 230 && (110..150).contains(&p[1]) && p[2] < 40), "{name}: no orange line");
        let text = std::fs::read_to_string(&csv).unwrap();
        assert_eq!(text.lines().count(), 1 + 6, "{text}");
        if !log_y {
            insta::assert_snapshot!(text);
        }
    }
}

/// Medians with intervals: the CSV keeps every end, and the bars are
/// drawn, reaching beyond the line (the axis includes their ends).
#[test]
fn interval_charts_draw_bars_and_keep_the_ends() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("interval-chart-test");
    let i = |median: f64, lo: f64, hi: f64| Interval { median, lo, hi, confidence: 0.961 };
    let series = vec![("speed".to_string(), vec![(4.0, i(3.0, 2.5, 3.1)), (5.0, i(2.4, 2.2, 9.0))])];
    let [_, png, csv] =
        write_interval_chart("intervals", "speed", "log10 n", "M rays/s", &series, false, &dir).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().next(), Some("series,x,median,lo,hi,confidence"), "{text}");
    assert!(text.contains("speed,5,2.400000e0,2.200000e0,9.000000e0,0.961"), "{text}");
    // The axis reaches the bar's end at 9, so the line (3 to 2.4) stays
    // in the lower part of the plot, and the bar at x = 5 (the right edge)
    // rises above it into the upper part.
    let img = image::open(&png).unwrap().to_rgb8();
    let red: Vec<(u32, u32)> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| p[0] > 190 && p[1] < 60 && p[2] < 60)
        .map(|(x, y, _)| (x, y))
        .collect();
    let highest =
        |keep: &dyn Fn(u32) -> bool| red.iter().filter(|(x, _)| keep(*x)).map(|(_, y)| *y).min().unwrap_or(600);
    let (line, bar) = (highest(&|x| (200..600).contains(&x)), highest(&|x| x > 800));
    assert!(line > 300, "the line's highest pixel is at row {line}: the axis does not reach the bar's end");
    assert!(bar < 150, "the highest red pixel at the right is at row {bar}: no bar reaches 9");
    assert!(write_interval_chart("none", "t", "x", "y", &[], false, &dir).is_err());
}

#[test]
fn a_series_chart_without_points_is_an_error() {
    let dir = std::env::temp_dir();
    assert!(write_series_chart("none", "t", "x", "y", &[], false, &dir).is_err());
    assert!(write_series_chart("none", "t", "x", "y", &[("a".into(), vec![])], true, &dir).is_err());
}

/// Counted operations go into their own CSV columns and into the label the
/// chart draws; a sweep without them keeps its columns.
#[test]
fn counted_operations_are_columns_and_notes() {
    let mut sweep = Sweep::new("counted", "a made-up technique", "FLIP mean", "wall time");
    sweep.push("q=1", &[("quality", "1".into())], 1.0, 0.3);
    sweep.push("q=2", &[("quality", "2".into())], 2.0, 0.1);
    assert!(!sweep.to_csv().contains("alu_ops"));
    sweep.set_last_ops(Ops { alu: 2658.4, fetches: 0.0, invocations: None });
    let csv = sweep.to_csv();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let (alu, fetches) =
        (header.iter().position(|h| *h == "alu_ops").unwrap(), header.iter().position(|h| *h == "fetches").unwrap());
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let last = rows.last().unwrap();
    assert_eq!((last[alu], last[fetches]), ("2658.4", "0.00"), "{csv}");
    assert!(rows[..rows.len() - 1].iter().all(|r| r[alu].is_empty()), "{csv}");
    assert_eq!(Ops { alu: 2658.4, fetches: 0.0, invocations: None }.note(), "2.7k ALU");
    assert_eq!(Ops { alu: 327.0, fetches: 1.0, invocations: None }.note(), "327 ALU + 1 fetch");
    assert_eq!(Ops { alu: 18964.0, fetches: 4.43, invocations: None }.note(), "19k ALU + 4.4 fetches");
    assert!(!csv.contains("invocations"), "{csv}");
}

/// A frame's count per pixel also gives the invocations per pixel: a
/// column of its own and the start of the note.
#[test]
fn a_frames_count_adds_its_invocations() {
    let mut sweep = Sweep::new("frame", "a made-up frame", "FLIP mean", "frame time");
    sweep.push("a", &[], 1.0, 0.3);
    sweep.set_last_ops(Ops { alu: 450.0, fetches: 12.0, invocations: Some(1.25) });
    let csv = sweep.to_csv();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| row[header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("{name}: {csv}"))];
    assert_eq!((at("invocations"), at("alu_ops"), at("fetches")), ("1.250", "450.0", "12.00"), "{csv}");
    assert_eq!(Ops { alu: 450.0, fetches: 12.0, invocations: Some(1.25) }.note(), "1.25 inv, 450 ALU + 12.0 fetches");
}
