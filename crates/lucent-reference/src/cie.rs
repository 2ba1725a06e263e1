//! The tabulated CIE 1931 2-degree standard observer, the colour-matching
//! functions every spectral ground truth in lucent is integrated with.
//!
//! lucent-light's real-time methods use an analytic fit of these functions
//! (Wyman, Sloan and Shirley 2013), whose deviation of about 1% of each
//! peak shows in colour as a CIEDE2000 of 0.1 to 1 on thin films: a
//! reference built on the fit would judge the fit against itself. So the
//! reference uses the CIE's own 1 nm table, 360 to 830 nm, committed as
//! `data/cie1931_2deg_1nm.csv` (its header names the source), between whose
//! rows it interpolates linearly.
//!
//! The illuminant is equal-energy (CIE E) with the white mapped to D65 by
//! scaling X, Y and Z, as lucent-light's spectral methods do, so that a
//! perfect reflector is (1, 1, 1) and a reference colour is directly
//! comparable with a method's.

use glam::DVec3;
use std::sync::OnceLock;

/// The first wavelength of the table, nm.
pub const CIE_TABLE_MIN_NM: f64 = 360.0;
/// The last wavelength of the table, nm.
pub const CIE_TABLE_MAX_NM: f64 = 830.0;

const CIE_CSV: &str = include_str!("../data/cie1931_2deg_1nm.csv");

/// The rows of the table, `(x̄, ȳ, z̄)` at `360 + i` nm, parsed once.
///
/// The file is part of the crate, so a row that does not parse is a
/// packaging error; a test reads all 471 rows.
pub fn cie_1931_table() -> &'static [DVec3] {
    static TABLE: OnceLock<Vec<DVec3>> = OnceLock::new();
    TABLE.get_or_init(|| {
        CIE_CSV
            .lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with("nm"))
            .filter_map(|l| {
                let v: Vec<f64> = l.split(',').filter_map(|f| f.trim().parse().ok()).collect();
                (v.len() == 4).then(|| DVec3::new(v[1], v[2], v[3]))
            })
            .collect()
    })
}

/// The CIE 1931 2-degree functions at `lambda_nm`, interpolated linearly
/// between the table's 1 nm rows; 0 outside 360 to 830 nm and for NaN.
pub fn cie_1931(lambda_nm: f64) -> DVec3 {
    let table = cie_1931_table();
    if !(CIE_TABLE_MIN_NM..=CIE_TABLE_MAX_NM).contains(&lambda_nm) || table.is_empty() {
        return DVec3::ZERO;
    }
    let x = lambda_nm - CIE_TABLE_MIN_NM;
    let i = (x.floor() as usize).min(table.len() - 1);
    let j = (i + 1).min(table.len() - 1);
    table[i].lerp(table[j], x - i as f64)
}
