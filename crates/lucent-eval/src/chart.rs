//! Charts, written as SVG, PNG and CSV: speed against accuracy (time on x,
//! error on y, every setting labelled, the Pareto front drawn), and line
//! charts of one quantity against another, one line per series.

use crate::sweep::csv_field;
use crate::{EvalError, Interval, Sweep};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Font files tried in order for chart text; `LUCENT_FONT` overrides.
const FONT_PATHS: [&str; 4] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
];

/// Registers a sans-serif font once. plotters' pure-Rust text backend needs
/// the font's bytes; lucent reads a system font instead of shipping one.
fn ensure_font() -> Result<(), EvalError> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let candidates: Vec<PathBuf> =
            std::env::var_os("LUCENT_FONT").map(PathBuf::from).into_iter().chain(FONT_PATHS.iter().map(PathBuf::from)).collect();
        for path in &candidates {
            if let Ok(bytes) = std::fs::read(path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return Ok(());
                }
            }
        }
        Err(format!(
            "no usable TrueType font for chart text (tried {}); install one (apt-get install fonts-dejavu-core) or set LUCENT_FONT=/path/to/font.ttf",
            candidates.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
        ))
    })
    .clone()
    .map_err(|reason| EvalError::Chart { path: PathBuf::from("<font>"), reason })
}

/// Whether the error axis should be logarithmic: when all errors are
/// positive and span more than a decade.
fn wants_log(sweep: &Sweep) -> bool {
    let pos: Vec<f64> = sweep.points.iter().map(|p| p.error).filter(|e| *e > 0.0 && e.is_finite()).collect();
    let (lo, hi) = pos.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &e| (lo.min(e), hi.max(e)));
    pos.len() == sweep.points.len() && hi / lo > 10.0
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) =
        values.filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 * hi.abs().max(1e-12) { (lo * 0.9 - 1e-9, hi * 1.1 + 1e-9) } else { (lo, hi) }
}

/// Tick labels that stay readable from 1e-7 to 1e4.
fn axis_number(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() < 1e-2 || v.abs() >= 1e4 {
        format!("{v:.2e}")
    } else {
        format!("{v:.3}")
    }
}

/// Tick labels for axes whose ticks are round numbers: plain decimals
/// without trailing zeros from 1e-4 to 1e5 ("2000", "0.5", "0.001"),
/// [`axis_number`]'s exponents outside that.
fn tick_number(v: f64) -> String {
    if v != 0.0 && (1e-4..1e5).contains(&v.abs()) {
        let s = format!("{v:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        axis_number(v)
    }
}

/// The range of a y axis, and whether it is logarithmic.
#[derive(Clone, Copy, Debug)]
enum YAxis {
    /// A log axis from half the smallest positive value to twice the largest.
    Log(f64, f64),
    /// A linear axis from zero (or the smallest value, if negative) to a
    /// little above the largest, so that a flat curve looks flat.
    Linear(f64, f64),
}

impl YAxis {
    fn new(values: impl Iterator<Item = f64>, log: bool) -> Self {
        if log {
            let (lo, hi) = range(values.filter(|v| *v > 0.0));
            // No positive value at all: an arbitrary decade, so the axis exists.
            let (lo, hi) = if lo > 0.0 { (lo, hi) } else { (0.1, 1.0) };
            YAxis::Log(lo / 2.0, hi * 2.0)
        } else {
            let (lo, hi) = range(values);
            YAxis::Linear(lo.min(0.0), if hi > 0.0 { hi * 1.15 } else { hi + 1.0 })
        }
    }
}

/// Builds the chart of `$builder` with x range `$x` and the y axis `$y`,
/// then expands `$body!(chart)`: the two kinds of y axis are different
/// types in plotters, so the drawing code is written once and expanded
/// for each.
macro_rules! with_y_axis {
    ($builder:expr, $x:expr, $y:expr, $body:ident) => {
        match $y {
            YAxis::Log(lo, hi) => {
                $body!($builder.build_cartesian_2d($x, (lo..hi).log_scale()).map_err(|e| e.to_string())?)
            }
            YAxis::Linear(lo, hi) => $body!($builder.build_cartesian_2d($x, lo..hi).map_err(|e| e.to_string())?),
        }
    };
}

/// The grid, the axis descriptions and the tick labels, the same on every chart.
macro_rules! draw_mesh {
    ($chart:expr, $x_desc:expr, $y_desc:expr, $x_format:expr, $y_format:expr) => {
        $chart
            .configure_mesh()
            .x_desc($x_desc)
            .y_desc($y_desc)
            .label_style(("sans-serif", 13))
            .y_label_formatter($y_format)
            .x_label_formatter($x_format)
            .light_line_style(GRID)
            .draw()
            .map_err(|e| e.to_string())?
    };
}

const GRID: RGBColor = RGBColor(238, 238, 238);
const FRONT: RGBColor = RGBColor(220, 60, 40);
const OFF_FRONT: RGBColor = RGBColor(60, 90, 160);

/// Line colours of a series chart, in series order (then repeated).
const PALETTE: [RGBColor; 8] = [
    RGBColor(214, 39, 40),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(31, 119, 180),
    RGBColor(23, 160, 190),
    RGBColor(44, 160, 44),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

/// The legend box, the same on every chart.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(|e| e.to_string())
}

/// Where each point's label goes, as an offset of its top-left corner from
/// the point (pixels): above and to the right, unless that overlaps an
/// earlier label or a marker or leaves the plot, in which case the first
/// free place among below-right, above-left, below-left and further up or
/// down. With nowhere free it stays above-right.
///
/// `centres` are the markers in pixels, `sizes` the labels' width and
/// height, `plot` the plot's top-left and bottom-right corners.
fn place_labels(centres: &[(i32, i32)], sizes: &[(i32, i32)], plot: ((i32, i32), (i32, i32))) -> Vec<(i32, i32)> {
    const MARKER: i32 = 6;
    let overlaps = |a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)| {
        a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
    };
    let markers: Vec<(i32, i32, i32, i32)> =
        centres.iter().map(|&(x, y)| (x - MARKER, y - MARKER, 2 * MARKER, 2 * MARKER)).collect();
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    let mut offsets = Vec::with_capacity(centres.len());
    for (&(x, y), &(w, h)) in centres.iter().zip(sizes) {
        let candidates = [(8, -16), (8, 4), (-8 - w, -16), (-8 - w, 4), (8, -30), (8, 18), (-w / 2, -12 - h)];
        let free = |&(dx, dy): &(i32, i32)| {
            let b = (x + dx, y + dy, w, h);
            let inside = b.0 >= plot.0.0 && b.1 >= plot.0.1 && b.0 + b.2 <= plot.1.0 && b.1 + b.3 <= plot.1.1;
            inside && !placed.iter().chain(&markers).any(|&o| overlaps(b, o))
        };
        let (dx, dy) = candidates.iter().copied().find(free).unwrap_or(candidates[0]);
        placed.push((x + dx, y + dy, w, h));
        offsets.push((dx, dy));
    }
    offsets
}

/// A chart that can draw itself on any plotters backend (SVG and PNG).
trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static;
}

/// Time against error, every point labelled, the Pareto front in red.
struct ParetoChart<'a>(&'a Sweep);

impl Figure for ParetoChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let sweep = self.0;
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let spans = || sweep.points.iter().flat_map(|p| p.ms_interval.map_or([p.ms, p.ms], |(lo, hi)| [lo, hi]));
        let (t0, t1) = range(spans());
        let pad_t = (t1 - t0) * 0.12;
        let x = (t0 - pad_t).max(0.0)..t1 + pad_t;
        let y = YAxis::new(sweep.points.iter().map(|p| p.error), wants_log(sweep));
        let legend_at = pareto_legend_position(sweep, (x.start, x.end), y);
        let front = sweep.pareto_front();
        let caption = format!("{} ({})", sweep.title, sweep.time_label);
        let mut builder = ChartBuilder::on(&root);
        builder.caption(caption, ("sans-serif", 18)).margin(16).x_label_area_size(44).y_label_area_size(72);
        macro_rules! body {
            ($chart:expr) => {{
                let mut chart = $chart;
                draw_mesh!(
                    chart,
                    if sweep.points.iter().any(|p| p.ms_interval.is_some()) {
                        "time per frame (ms, median and 95% interval over rounds)"
                    } else {
                        "time per frame (ms, median)"
                    },
                    sweep.error_label.as_str(),
                    &|x| format!("{x:.2}"),
                    &|y| { axis_number(*y) }
                );
                let line: Vec<(f64, f64)> =
                    front.iter().map(|&i| (sweep.points[i].ms, sweep.points[i].error)).collect();
                chart
                    .draw_series(LineSeries::new(line, FRONT.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label("Pareto front")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], FRONT.stroke_width(2)));
                let area = chart.plotting_area();
                let font: TextStyle = ("sans-serif", 12).into();
                let texts: Vec<String> = sweep
                    .points
                    .iter()
                    .enumerate()
                    .map(|(i, p)| point_text(p, &front, i, sweep.points.len()))
                    .collect();
                let centres: Vec<(i32, i32)> =
                    sweep.points.iter().map(|p| chart.backend_coord(&(p.ms, p.error))).collect();
                let sizes = texts
                    .iter()
                    .map(|t| area.estimate_text_size(t, &font).map(|(w, h)| (w as i32, h as i32)))
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|e| e.to_string())?;
                let (xr, yr) = area.get_pixel_range();
                let offsets = place_labels(&centres, &sizes, ((xr.start, yr.start), (xr.end, yr.end)));
                // Each time's confidence interval, as a horizontal bar:
                // settings whose bars overlap tie on time.
                for (i, p) in sweep.points.iter().enumerate() {
                    let Some((lo, hi)) = p.ms_interval else { continue };
                    let color = if front.contains(&i) { FRONT } else { OFF_FRONT };
                    let bar = PathElement::new(vec![(lo, p.error), (hi, p.error)], color.stroke_width(2));
                    chart.draw_series(std::iter::once(bar)).map_err(|e| e.to_string())?;
                }
                for (i, p) in sweep.points.iter().enumerate() {
                    let color = if front.contains(&i) { FRONT } else { OFF_FRONT };
                    let marker = EmptyElement::at((p.ms, p.error))
                        + Circle::new((0, 0), 5, color.filled())
                        + Text::new(texts[i].clone(), offsets[i], font.clone());
                    chart.draw_series(std::iter::once(marker)).map_err(|e| e.to_string())?;
                }
                draw_legend(&mut chart, legend_at.clone())?;
            }};
        }
        with_y_axis!(builder, x, y, body);
        root.present().map_err(|e| e.to_string())
    }
}

/// Points above which only the front's labels carry their counts: forty
/// labels with counts cover the plot (the CSV has every count).
const COUNTED_LABELS: usize = 16;

/// Point `i`'s label, with what it executes per pixel where that was
/// counted (on a crowded chart, for the front's points only).
fn point_text(p: &crate::SweepPoint, front: &[usize], i: usize, points: usize) -> String {
    match p.ops {
        Some(ops) if points <= COUNTED_LABELS || front.contains(&i) => format!("{} ({})", p.label, ops.note()),
        _ => p.label.clone(),
    }
}

/// Where the Pareto chart's one-line legend goes: middle right, unless a
/// point lies under it there; then the corner (upper right, upper left,
/// lower right, lower left) whose box covers the fewest points.
fn pareto_legend_position(sweep: &Sweep, x: (f64, f64), y: YAxis) -> SeriesLabelPosition {
    let v_of = |v: f64| match y {
        YAxis::Log(lo, hi) => (v.ln() - lo.ln()) / (hi.ln() - lo.ln()),
        YAxis::Linear(lo, hi) => (v - lo) / (hi - lo),
    };
    // The box's share of the plot (as for SeriesChart::legend_corner), with
    // a marker's margin around it.
    let (w, h) = (0.24, 0.11);
    let points: Vec<(f64, f64)> = sweep
        .points
        .iter()
        .filter(|p| p.ms.is_finite() && p.error.is_finite() && (!matches!(y, YAxis::Log(..)) || p.error > 0.0))
        .map(|p| ((p.ms - x.0) / (x.1 - x.0), v_of(p.error)))
        .collect();
    let boxes = [
        (SeriesLabelPosition::MiddleRight, 1.0 - w, 0.5 - h / 2.0),
        (SeriesLabelPosition::UpperRight, 1.0 - w, 1.0 - h),
        (SeriesLabelPosition::UpperLeft, 0.0, 1.0 - h),
        (SeriesLabelPosition::LowerRight, 1.0 - w, 0.0),
        (SeriesLabelPosition::LowerLeft, 0.0, 0.0),
    ];
    let covered = |&(_, u0, v0): &(SeriesLabelPosition, f64, f64)| {
        points.iter().filter(|(u, v)| *u >= u0 && *u <= u0 + w && *v >= v0 && *v <= v0 + h).count()
    };
    boxes.iter().min_by_key(|b| covered(b)).expect("five places").0.clone()
}

/// Lines of y against x, one per named series, with a legend.
struct SeriesChart<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    series: &'a [(String, Vec<(f64, f64)>)],
    log_y: bool,
    /// Per series, `(x, lo, hi)` bars drawn through its points (intervals
    /// of a measured median); empty for none.
    bars: &'a [Vec<(f64, f64, f64)>],
}

impl SeriesChart<'_> {
    /// The corner of the plot whose legend box would cover the fewest
    /// points (the first of upper right, upper left, lower right, lower
    /// left on a tie), so that the legend hides as little as it can.
    fn legend_corner(&self, x: (f64, f64), y: YAxis) -> SeriesLabelPosition {
        let v_of = |v: f64| match y {
            YAxis::Log(lo, hi) => (v.ln() - lo.ln()) / (hi.ln() - lo.ln()),
            YAxis::Linear(lo, hi) => (v - lo) / (hi - lo),
        };
        // The box's share of the plot: about 160 of 800 pixels across, and
        // 20 of 500 pixels down per line.
        let (w, h) = (0.22, (0.045 * self.series.len() as f64 + 0.04).min(0.9));
        let points: Vec<(f64, f64)> = self
            .series
            .iter()
            .flat_map(|(_, p)| p.iter().copied())
            .filter(|&(px, py)| px.is_finite() && py.is_finite() && (!self.log_y || py > 0.0))
            .map(|(px, py)| ((px - x.0) / (x.1 - x.0), v_of(py)))
            .collect();
        let corners = [
            (SeriesLabelPosition::UpperRight, true, true),
            (SeriesLabelPosition::UpperLeft, false, true),
            (SeriesLabelPosition::LowerRight, true, false),
            (SeriesLabelPosition::LowerLeft, false, false),
        ];
        let covered = |&(_, right, upper): &(SeriesLabelPosition, bool, bool)| {
            points
                .iter()
                .filter(|(u, v)| {
                    (if right { *u > 1.0 - w } else { *u < w }) && (if upper { *v > 1.0 - h } else { *v < h })
                })
                .count()
        };
        let best = corners.iter().min_by_key(|c| covered(c)).expect("four corners");
        best.0.clone()
    }
}

impl Figure for SeriesChart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let points = || self.series.iter().flat_map(|(_, p)| p.iter().copied());
        let bar_ends = || self.bars.iter().flatten().flat_map(|&(x, lo, hi)| [(x, lo), (x, hi)]);
        let (x0, x1) = range(points().map(|p| p.0));
        // Room for the bars' caps at the first and last points.
        let pad = if self.bars.is_empty() { 0.0 } else { 0.03 * (x1 - x0) };
        let (x0, x1) = (x0 - pad, x1 + pad);
        let y = YAxis::new(points().chain(bar_ends()).map(|p| p.1), self.log_y);
        let corner = self.legend_corner((x0, x1), y);
        let mut builder = ChartBuilder::on(&root);
        builder.caption(self.title, ("sans-serif", 18)).margin(16).x_label_area_size(44).y_label_area_size(72);
        macro_rules! body {
            ($chart:expr) => {{
                let mut chart = $chart;
                // A linear axis through zero puts its zero tick a rounding
                // error off 0; label it 0.
                let zero = match y {
                    YAxis::Linear(lo, hi) => (hi - lo) * 1e-9,
                    YAxis::Log(..) => 0.0,
                };
                draw_mesh!(chart, self.x_label, self.y_label, &|x| tick_number(*x), &|y| {
                    tick_number(if y.abs() < zero { 0.0 } else { *y })
                });
                for (i, (name, points)) in self.series.iter().enumerate() {
                    let style = PALETTE[i % PALETTE.len()].stroke_width(2);
                    // A log axis cannot show zero or negative values: the
                    // line skips them (the CSV keeps them).
                    let line = points
                        .iter()
                        .copied()
                        .filter(|&(x, y)| x.is_finite() && y.is_finite())
                        .filter(|&(_, y)| !self.log_y || y > 0.0);
                    chart
                        .draw_series(LineSeries::new(line, style))
                        .map_err(|e| e.to_string())?
                        .label(name.as_str())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
                    let bars = self.bars.get(i).map(Vec::as_slice).unwrap_or_default();
                    let cap = 0.006 * (x1 - x0);
                    let finite = |&&(x, lo, hi): &&(f64, f64, f64)| {
                        x.is_finite() && lo.is_finite() && hi.is_finite() && (!self.log_y || lo > 0.0)
                    };
                    for &(x, lo, hi) in bars.iter().filter(finite) {
                        let style = PALETTE[i % PALETTE.len()].stroke_width(1);
                        for segment in [
                            vec![(x, lo), (x, hi)],
                            vec![(x - cap, lo), (x + cap, lo)],
                            vec![(x - cap, hi), (x + cap, hi)],
                        ] {
                            chart
                                .draw_series(std::iter::once(PathElement::new(segment, style)))
                                .map_err(|e| e.to_string())?;
                        }
                    }
                }
                draw_legend(&mut chart, corner)?;
            }};
        }
        with_y_axis!(builder, x0..x1, y, body);
        root.present().map_err(|e| e.to_string())
    }
}

/// Writes `DIR/NAME.svg`, `DIR/NAME.png` (both 900x600) and `DIR/NAME.csv`.
fn write_figure(dir: &Path, name: &str, figure: &impl Figure, csv: &str) -> Result<[PathBuf; 3], EvalError> {
    std::fs::create_dir_all(dir).map_err(|e| EvalError::Chart { path: dir.to_path_buf(), reason: e.to_string() })?;
    ensure_font()?;
    let svg = dir.join(format!("{name}.svg"));
    let png = dir.join(format!("{name}.png"));
    let csv_path = dir.join(format!("{name}.csv"));
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |reason: String| EvalError::Chart { path, reason }
    };
    // Drawn in memory and written through lucent-file, so that a full disk
    // is an error and an old chart is never left half overwritten.
    let mut text = String::new();
    figure.draw(SVGBackend::with_string(&mut text, (900, 600)).into_drawing_area()).map_err(fail(&svg))?;
    let write = |path: &Path, bytes: &[u8]| {
        lucent_file::write_atomically(path, |out| std::io::Write::write_all(out, bytes))
            .map_err(|e| fail(path)(e.to_string()))
    };
    write(&svg, text.as_bytes())?;
    let mut pixels = vec![0u8; 900 * 600 * 3];
    figure.draw(BitMapBackend::with_buffer(&mut pixels, (900, 600)).into_drawing_area()).map_err(fail(&png))?;
    let bitmap = image::RgbImage::from_raw(900, 600, pixels).expect("900x600 RGB");
    crate::write_png(&png, &bitmap).map_err(|e| fail(&png)(e.to_string()))?;
    write(&csv_path, csv.as_bytes())?;
    Ok([svg, png, csv_path])
}

/// Writes `DIR/NAME.svg`, `DIR/NAME.png` and `DIR/NAME.csv` and returns
/// their paths.
pub fn write_chart(sweep: &Sweep, dir: impl AsRef<Path>) -> Result<[PathBuf; 3], EvalError> {
    let dir = dir.as_ref();
    if sweep.points.is_empty() {
        return Err(EvalError::Chart { path: dir.join(&sweep.name), reason: "the sweep has no points".into() });
    }
    write_figure(dir, &sweep.name, &ParetoChart(sweep), &sweep.to_csv())
}

/// The CSV of a series chart: a `series,x,y` header, then one row per
/// point, series by series in the order given.
fn series_csv(series: &[(String, Vec<(f64, f64)>)]) -> String {
    let mut s = String::from("series,x,y\n");
    for (name, points) in series {
        for (x, y) in points {
            let _ = writeln!(s, "{},{x},{y:.6e}", csv_field(name));
        }
    }
    s
}

/// A line chart of y against x, one line per named series, with a legend:
/// writes `DIR/NAME.svg`, `DIR/NAME.png` and `DIR/NAME.csv` (columns
/// `series,x,y`, one row per point) and returns their paths.
///
/// It shares [`write_chart`]'s font, size and axis formatting. With
/// `log_y` the y axis is logarithmic and the lines leave out points whose y
/// is zero or negative (the CSV keeps every point); without it the y axis
/// starts at zero. An empty list, or series with no points at all, is an
/// error.
pub fn write_series_chart(
    name: &str,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(String, Vec<(f64, f64)>)],
    log_y: bool,
    dir: impl AsRef<Path>,
) -> Result<[PathBuf; 3], EvalError> {
    let dir = dir.as_ref();
    if series.iter().all(|(_, p)| p.is_empty()) {
        return Err(EvalError::Chart { path: dir.join(name), reason: "the chart has no points".into() });
    }
    let figure = SeriesChart { title, x_label, y_label, series, log_y, bars: &[] };
    write_figure(dir, name, &figure, &series_csv(series))
}

/// [`write_series_chart`] of measured medians with their intervals: each
/// series' line goes through the medians, with a bar from `lo` to `hi` at
/// each point. The CSV has the columns `series,x,median,lo,hi,confidence`.
pub fn write_interval_chart(
    name: &str,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(String, Vec<(f64, Interval)>)],
    log_y: bool,
    dir: impl AsRef<Path>,
) -> Result<[PathBuf; 3], EvalError> {
    let dir = dir.as_ref();
    if series.iter().all(|(_, p)| p.is_empty()) {
        return Err(EvalError::Chart { path: dir.join(name), reason: "the chart has no points".into() });
    }
    let lines: Vec<(String, Vec<(f64, f64)>)> =
        series.iter().map(|(n, p)| (n.clone(), p.iter().map(|(x, i)| (*x, i.median)).collect())).collect();
    let bars: Vec<Vec<(f64, f64, f64)>> =
        series.iter().map(|(_, p)| p.iter().map(|(x, i)| (*x, i.lo, i.hi)).collect()).collect();
    let figure = SeriesChart { title, x_label, y_label, series: &lines, log_y, bars: &bars };
    let mut csv = String::from("series,x,median,lo,hi,confidence\n");
    for (n, points) in series {
        for (x, i) in points {
            let _ =
                writeln!(csv, "{},{x},{:.6e},{:.6e},{:.6e},{:.3}", csv_field(n), i.median, i.lo, i.hi, i.confidence);
        }
    }
    write_figure(dir, name, &figure, &csv)
}

#[cfg(test)]
mod tests {
    use super::place_labels;

    const PLOT: ((i32, i32), (i32, i32)) = ((0, 0), (800, 500));

    #[test]
    fn a_lone_label_goes_above_right() {
        assert_eq!(place_labels(&[(100, 100)], &[(40, 14)], PLOT), [(8, -16)]);
    }

    #[test]
    fn labels_of_neighbouring_points_do_not_overlap() {
        // Two points 4 pixels apart, as RGB and texture are in the thinfilm chart.
        let offsets = place_labels(&[(100, 100), (104, 106)], &[(30, 14), (50, 14)], PLOT);
        assert_eq!(offsets[0], (8, -16));
        let (a, b) = ((108, 84, 30, 14), (104 + offsets[1].0, 106 + offsets[1].1, 50, 14));
        assert!(a.0 + a.2 <= b.0 || b.0 + b.2 <= a.0 || a.1 + a.3 <= b.1 || b.1 + b.3 <= a.1, "{offsets:?}");
    }

    #[test]
    fn labels_stay_inside_the_plot() {
        // At the right edge, the label moves to the left of its point.
        let offsets = place_labels(&[(790, 100)], &[(60, 14)], PLOT);
        assert!(790 + offsets[0].0 + 60 <= 800, "{offsets:?}");
    }
}
