//! Speed-against-accuracy charts: time on x, error on y, every setting
//! labelled, the Pareto front drawn, written as SVG and PNG.

use crate::{EvalError, Sweep};
use plotters::coord::Shift;
use plotters::prelude::*;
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

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, sweep: &Sweep) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (t0, t1) = range(sweep.points.iter().map(|p| p.ms));
    let (e0, e1) = range(sweep.points.iter().map(|p| p.error));
    let pad_t = (t1 - t0) * 0.12;
    let x = (t0 - pad_t).max(0.0)..t1 + pad_t;
    let front = sweep.pareto_front();
    let caption = format!("{} ({})", sweep.title, sweep.time_label);
    let mut builder = ChartBuilder::on(&root);
    builder.caption(caption, ("sans-serif", 18)).margin(16).x_label_area_size(44).y_label_area_size(72);
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc("time per frame (ms, median)")
                .y_desc(sweep.error_label.as_str())
                .label_style(("sans-serif", 13))
                .y_label_formatter(&|y| axis_number(*y))
                .x_label_formatter(&|x| format!("{x:.2}"))
                .light_line_style(RGBColor(238, 238, 238))
                .draw()
                .map_err(|e| e.to_string())?;
            let line: Vec<(f64, f64)> = front.iter().map(|&i| (sweep.points[i].ms, sweep.points[i].error)).collect();
            chart
                .draw_series(LineSeries::new(line, RGBColor(220, 60, 40).stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("Pareto front")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], RGBColor(220, 60, 40).stroke_width(2)));
            for (i, p) in sweep.points.iter().enumerate() {
                let on_front = front.contains(&i);
                let color = if on_front { RGBColor(220, 60, 40) } else { RGBColor(60, 90, 160) };
                let marker = EmptyElement::at((p.ms, p.error))
                    + Circle::new((0, 0), 5, color.filled())
                    + Text::new(p.label.clone(), (8, -16), ("sans-serif", 12));
                chart.draw_series(std::iter::once(marker)).map_err(|e| e.to_string())?;
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| e.to_string())?;
        }};
    }
    if wants_log(sweep) {
        body!(builder.build_cartesian_2d(x, (e0 / 2.0..e1 * 2.0).log_scale()).map_err(|e| e.to_string())?);
    } else {
        // A linear error axis starts at zero, so that a flat error looks flat.
        let top = if e1 > 0.0 { e1 * 1.15 } else { e1 + 1.0 };
        body!(builder.build_cartesian_2d(x, e0.min(0.0)..top).map_err(|e| e.to_string())?);
    }
    root.present().map_err(|e| e.to_string())
}

/// Writes `DIR/NAME.svg`, `DIR/NAME.png` and `DIR/NAME.csv` and returns
/// their paths.
pub fn write_chart(sweep: &Sweep, dir: impl AsRef<Path>) -> Result<[PathBuf; 3], EvalError> {
    let dir = dir.as_ref();
    std::fs::create_dir_all(dir).map_err(|e| EvalError::Chart { path: dir.to_path_buf(), reason: e.to_string() })?;
    if sweep.points.is_empty() {
        return Err(EvalError::Chart { path: dir.join(&sweep.name), reason: "the sweep has no points".into() });
    }
    ensure_font()?;
    let svg = dir.join(format!("{}.svg", sweep.name));
    let png = dir.join(format!("{}.png", sweep.name));
    let csv = dir.join(format!("{}.csv", sweep.name));
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |reason: String| EvalError::Chart { path, reason }
    };
    draw(SVGBackend::new(&svg, (900, 600)).into_drawing_area(), sweep).map_err(fail(&svg))?;
    draw(BitMapBackend::new(&png, (900, 600)).into_drawing_area(), sweep).map_err(fail(&png))?;
    std::fs::write(&csv, sweep.to_csv()).map_err(|e| fail(&csv)(e.to_string()))?;
    Ok([svg, png, csv])
}
