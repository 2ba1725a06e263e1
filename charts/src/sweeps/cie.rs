//! The colour-matching functions: lucent-light's analytic fit (the
//! real-time methods' `cie_cmf`) against the tabulated CIE 1931 2-degree
//! functions lucent-reference integrates with, every 1 nm from 360 to
//! 830 nm. The fit's deviation is what keeps the spectral thin-film and
//! dispersion methods from converging to the reference as N grows.

use crate::SeriesChart;
use lucent_light::optics::cie_cmf;
use lucent_reference::{CIE_TABLE_MIN_NM, cie_1931_table};

/// Fit minus table for each of x̄, ȳ and z̄, as a fraction of that
/// function's tabulated peak, at every row of the table.
pub fn fit_deviation() -> Vec<(String, Vec<(f64, f64)>)> {
    let table = cie_1931_table();
    ["x-bar", "y-bar", "z-bar"]
        .into_iter()
        .enumerate()
        .map(|(c, name)| {
            let peak = table.iter().map(|v| v[c]).fold(0.0, f64::max);
            let points = table
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let nm = CIE_TABLE_MIN_NM + i as f64;
                    (nm, (cie_cmf(nm)[c] - v[c]) / peak)
                })
                .collect();
            (format!("{name} fit - table"), points)
        })
        .collect()
}

/// `cie-fit`: [`fit_deviation`] as a chart. No GPU.
pub fn run_fit() -> Result<SeriesChart, String> {
    Ok(SeriesChart {
        name: "cie-fit".into(),
        title: "CIE 1931 2-degree functions: the analytic fit (real-time) minus the 1 nm table (reference)".into(),
        x_label: "wavelength (nm)".into(),
        y_label: "fit - table, fraction of the function's peak".into(),
        series: fit_deviation(),
        log_y: false,
    })
}
