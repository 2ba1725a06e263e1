//! The CIE colour-matching fit against the CIE 1931 table, the sRGB matrix
//! against the sRGB primaries, and the white normalisation of spectra.

use lucent_light::{
    glam::DVec3,
    optics::{
        D65_WHITE_XYZ, SPECTRAL_MAX_NM, SPECTRAL_MIN_NM, SRGB_FROM_XYZ, cie_cmf, spectral_wavelength, spectrum_to_rgb,
        xyz_to_linear_srgb, xyz_to_srgb_white_balanced,
    },
};
use std::fmt::Write;

/// The CIE 1931 2-degree standard observer, `[x̄, ȳ, z̄]` from 380 to 780 nm
/// in 5 nm steps (CIE 15, table T.4).
const CIE_1931_5NM: [[f64; 3]; 81] = [
    [0.001368, 0.000039, 0.006450],
    [0.002236, 0.000064, 0.010550],
    [0.004243, 0.000120, 0.020050],
    [0.007650, 0.000217, 0.036210],
    [0.014310, 0.000396, 0.067850],
    [0.023190, 0.000640, 0.110200],
    [0.043510, 0.001210, 0.207400],
    [0.077630, 0.002180, 0.371300],
    [0.134380, 0.004000, 0.645600],
    [0.214770, 0.007300, 1.039050],
    [0.283900, 0.011600, 1.385600],
    [0.328500, 0.016840, 1.622960],
    [0.348280, 0.023000, 1.747060],
    [0.348060, 0.029800, 1.782600],
    [0.336200, 0.038000, 1.772110],
    [0.318700, 0.048000, 1.744100],
    [0.290800, 0.060000, 1.669200],
    [0.251100, 0.073900, 1.528100],
    [0.195360, 0.090980, 1.287640],
    [0.142100, 0.112600, 1.041900],
    [0.095640, 0.139020, 0.812950],
    [0.058010, 0.169300, 0.616200],
    [0.032010, 0.208020, 0.465180],
    [0.014700, 0.258600, 0.353300],
    [0.004900, 0.323000, 0.272000],
    [0.002400, 0.407300, 0.212300],
    [0.009300, 0.503000, 0.158200],
    [0.029100, 0.608200, 0.111700],
    [0.063270, 0.710000, 0.078250],
    [0.109600, 0.793200, 0.057250],
    [0.165500, 0.862000, 0.042160],
    [0.225750, 0.914850, 0.029840],
    [0.290400, 0.954000, 0.020300],
    [0.359700, 0.980300, 0.013400],
    [0.433450, 0.994950, 0.008750],
    [0.512050, 1.000000, 0.005750],
    [0.594500, 0.995000, 0.003900],
    [0.678400, 0.978600, 0.002750],
    [0.762100, 0.952000, 0.002100],
    [0.842500, 0.915400, 0.001800],
    [0.916300, 0.870000, 0.001650],
    [0.978600, 0.816300, 0.001400],
    [1.026300, 0.757000, 0.001100],
    [1.056700, 0.694900, 0.001000],
    [1.062200, 0.631000, 0.000800],
    [1.045600, 0.566800, 0.000600],
    [1.002600, 0.503000, 0.000340],
    [0.938400, 0.441200, 0.000240],
    [0.854450, 0.381000, 0.000190],
    [0.751400, 0.321000, 0.000100],
    [0.642400, 0.265000, 0.000050],
    [0.541900, 0.217000, 0.000030],
    [0.447900, 0.175000, 0.000020],
    [0.360800, 0.138200, 0.000010],
    [0.283500, 0.107000, 0.000000],
    [0.218700, 0.081600, 0.000000],
    [0.164900, 0.061000, 0.000000],
    [0.121200, 0.044580, 0.000000],
    [0.087400, 0.032000, 0.000000],
    [0.063600, 0.023200, 0.000000],
    [0.046770, 0.017000, 0.000000],
    [0.032900, 0.011920, 0.000000],
    [0.022700, 0.008210, 0.000000],
    [0.015840, 0.005723, 0.000000],
    [0.011359, 0.004102, 0.000000],
    [0.008111, 0.002929, 0.000000],
    [0.005790, 0.002091, 0.000000],
    [0.004109, 0.001484, 0.000000],
    [0.002899, 0.001047, 0.000000],
    [0.002049, 0.000740, 0.000000],
    [0.001440, 0.000520, 0.000000],
    [0.001000, 0.000361, 0.000000],
    [0.000690, 0.000249, 0.000000],
    [0.000476, 0.000172, 0.000000],
    [0.000332, 0.000120, 0.000000],
    [0.000235, 0.000085, 0.000000],
    [0.000166, 0.000060, 0.000000],
    [0.000117, 0.000042, 0.000000],
    [0.000083, 0.000030, 0.000000],
    [0.000059, 0.000021, 0.000000],
    [0.000042, 0.000015, 0.000000],
];

fn table_wavelength(k: usize) -> f64 {
    380.0 + 5.0 * k as f64
}

/// `(peak value, wavelength)` of each function on a 0.01 nm grid.
fn fit_peaks() -> [(f64, f64); 3] {
    let mut peaks = [(f64::MIN, 0.0); 3];
    for k in 0..=40_000 {
        let l = 380.0 + 0.01 * f64::from(k);
        let v = cie_cmf(l).to_array();
        for (p, v) in peaks.iter_mut().zip(v) {
            if v > p.0 {
                *p = (v, l);
            }
        }
    }
    peaks
}

#[test]
fn the_fit_peaks_where_the_cie_table_does() {
    let [x, y, z] = fit_peaks();
    // The table: x̄ 1.0622 at 599 nm (1 nm table; 600 at 5 nm), ȳ 1.0 at
    // 555 nm, z̄ 1.7826 at 445 nm (1 nm table: 446 nm).
    assert!((x.0 - 1.0622).abs() < 0.01 && (x.1 - 599.0).abs() < 3.0, "x̄ peak {x:?}");
    assert!((y.0 - 1.0).abs() < 0.03 && (y.1 - 555.0).abs() < 5.0, "ȳ peak {y:?}");
    assert!((z.0 - 1.7826).abs() < 0.03 && (z.1 - 446.0).abs() < 5.0, "z̄ peak {z:?}");
}

#[test]
fn the_fit_is_within_about_one_percent_of_peak_of_the_cie_table() {
    let peaks = [1.0622, 1.0, 1.7826];
    let mut max = [(0.0f64, 0.0); 3];
    let mut sum = [0.0f64; 3];
    for (k, row) in CIE_1931_5NM.iter().enumerate() {
        let fit = cie_cmf(table_wavelength(k)).to_array();
        for c in 0..3 {
            let e = (fit[c] - row[c]).abs();
            sum[c] += e;
            if e > max[c].0 {
                max[c] = (e, table_wavelength(k));
            }
        }
    }
    let mut s = String::from("fit against the CIE 1931 5 nm table, 380-780 nm\n");
    for (c, name) in ["x̄", "ȳ", "z̄"].iter().enumerate() {
        let (e, at) = max[c];
        writeln!(
            s,
            "{name}: max abs error {e:.4} at {at} nm ({:.2}% of peak), mean {:.5}",
            100.0 * e / peaks[c],
            sum[c] / CIE_1931_5NM.len() as f64
        )
        .unwrap();
        assert!(e / peaks[c] < 0.015, "{name}: {e} at {at} nm");
    }
    println!("{s}");
    insta::assert_snapshot!(s);
}

#[test]
fn the_integral_of_y_bar_matches_the_cie_sum() {
    // CIE's 1 nm table sums to 106.856895 over 360-830 nm; its 5 nm table
    // (above, times 5) to 106.857 over 380-780.
    let table: f64 = CIE_1931_5NM.iter().map(|r| r[1]).sum::<f64>() * 5.0;
    assert!((table - 106.857).abs() < 1e-3, "{table}");
    let fit: f64 = (360..=830).map(|l| cie_cmf(f64::from(l)).y).sum();
    println!("sum of the fit's ȳ at 1 nm over 360-830 nm: {fit:.4}");
    assert!((fit - 106.856895).abs() / 106.856895 < 0.01, "{fit}");
    // Almost nothing lies outside 380-780 nm.
    let outside: f64 = (360..380).chain(781..=830).map(|l| cie_cmf(f64::from(l)).y).sum();
    assert!(outside < 0.02, "{outside}");
}

#[test]
fn the_srgb_matrix_is_the_inverse_of_the_srgb_primaries() {
    // Columns: XYZ of the primaries at Y = 1, scaled so that they sum to
    // the white point (0.3127, 0.3290).
    let xyz = |x: f64, y: f64| DVec3::new(x / y, 1.0, (1.0 - x - y) / y);
    let (r, g, b, w) = (xyz(0.64, 0.33), xyz(0.30, 0.60), xyz(0.15, 0.06), xyz(0.3127, 0.3290));
    let m = lucent_light::glam::DMat3::from_cols(r, g, b);
    let scale = m.inverse() * w;
    let rgb_to_xyz = lucent_light::glam::DMat3::from_cols(r * scale.x, g * scale.y, b * scale.z);
    assert!((w - D65_WHITE_XYZ).abs().max_element() < 1e-15);
    for (k, axis) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
        let back = xyz_to_linear_srgb(rgb_to_xyz * axis);
        assert!((back - axis).abs().max_element() < 1e-14, "primary {k}: {back}");
    }
    // The familiar 4-digit matrix of IEC 61966-2-1.
    let iec = [[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]];
    for (row, iec) in SRGB_FROM_XYZ.iter().zip(iec) {
        assert!((*row - DVec3::from_array(iec)).abs().max_element() < 6e-4, "{row}");
    }
    // D65 is white, and Y is luminance: the second row of the inverse sums the
    // primaries' luminances 0.2126, 0.7152, 0.0722.
    assert!((xyz_to_linear_srgb(D65_WHITE_XYZ) - DVec3::ONE).abs().max_element() < 1e-15);
    let lum = DVec3::new(rgb_to_xyz.x_axis.y, rgb_to_xyz.y_axis.y, rgb_to_xyz.z_axis.y);
    assert!((lum - DVec3::new(0.2126, 0.7152, 0.0722)).abs().max_element() < 1e-4, "{lum}");
}

#[test]
fn a_white_reflector_is_white_for_every_sample_count() {
    for n in 1..=300usize {
        let white = spectrum_to_rgb(&vec![1.0; n]);
        assert!((white - DVec3::ONE).abs().max_element() < 1e-14, "{n} samples: {white}");
        let grey = spectrum_to_rgb(&vec![0.3; n]);
        assert!((grey - DVec3::splat(0.3)).abs().max_element() < 1e-14, "{n} samples: {grey}");
    }
    assert_eq!(spectrum_to_rgb(&[]), DVec3::ZERO);
    assert_eq!(spectrum_to_rgb(&[0.0; 64]), DVec3::ZERO);
    // Linear in the spectrum.
    let a: Vec<f64> = (0..64).map(|k| (f64::from(k) * 0.37).sin().abs()).collect();
    let b: Vec<f64> = (0..64).map(|k| (f64::from(k) * 0.11).cos().abs()).collect();
    let sum: Vec<f64> = a.iter().zip(&b).map(|(a, b)| a + 2.0 * b).collect();
    let lin = spectrum_to_rgb(&a) + 2.0 * spectrum_to_rgb(&b);
    assert!((spectrum_to_rgb(&sum) - lin).abs().max_element() < 1e-14);
    // The white point is the reflector's XYZ under the same sampling.
    let w = (0..16).map(|k| cie_cmf(spectral_wavelength(k, 16))).sum::<DVec3>();
    assert!((xyz_to_srgb_white_balanced(w, w) - DVec3::ONE).abs().max_element() < 1e-15);
}

#[test]
fn narrow_bands_have_their_colours() {
    let band = |lo: f64, hi: f64| {
        let n = 400u32;
        let s: Vec<f64> =
            (0..n).map(|k| if (lo..hi).contains(&spectral_wavelength(k, n)) { 1.0 } else { 0.0 }).collect();
        spectrum_to_rgb(&s)
    };
    let (red, green, blue) = (band(610.0, 700.0), band(510.0, 560.0), band(420.0, 480.0));
    assert!(red.x > 5.0 * red.y.abs() && red.x > 5.0 * red.z.abs(), "{red}");
    assert!(green.y > 2.0 * green.x.abs() && green.y > 2.0 * green.z.abs(), "{green}");
    assert!(blue.z > 2.0 * blue.x.abs() && blue.z > 2.0 * blue.y.abs(), "{blue}");
    // Complementary halves add up to white.
    assert!((band(380.0, 560.0) + band(560.0, 781.0) - DVec3::ONE).abs().max_element() < 1e-14);
}

#[test]
fn spectral_wavelengths_are_midpoints() {
    assert_eq!(spectral_wavelength(0, 1), 580.0);
    assert_eq!(spectral_wavelength(0, 0), 580.0);
    assert_eq!(spectral_wavelength(0, 4), 430.0);
    assert_eq!(spectral_wavelength(3, 4), 730.0);
    assert_eq!(spectral_wavelength(0, 400), SPECTRAL_MIN_NM + 0.5);
    assert_eq!(spectral_wavelength(399, 400), SPECTRAL_MAX_NM - 0.5);
}

#[test]
fn everything_is_finite_for_awkward_inputs() {
    for l in [0.0, -1.0, 1.0, 1e-300, 1e300, -1e300, f64::MAX, f64::MIN, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        let c = cie_cmf(l);
        assert!(c.is_finite(), "cie_cmf({l}) = {c}");
    }
    assert_eq!(cie_cmf(f64::NAN), DVec3::ZERO);
    assert_eq!(cie_cmf(1e300), DVec3::ZERO);
    for white in [DVec3::ZERO, DVec3::splat(-1.0), DVec3::splat(1e-300), DVec3::new(1.0, 0.0, 1.0)] {
        let rgb = xyz_to_srgb_white_balanced(DVec3::ONE, white);
        assert!(rgb.is_finite(), "white {white}: {rgb}");
    }
    assert!(spectrum_to_rgb(&[1e30, -1e30, 0.0]).is_finite());
}

#[test]
fn reference_values() {
    let mut s = String::new();
    for l in [400.0, 450.0, 500.0, 550.0, 600.0, 650.0, 700.0] {
        writeln!(s, "cmf({l}) = {:.9}", cie_cmf(l)).unwrap();
    }
    for n in [1usize, 3, 8, 64] {
        let ramp: Vec<f64> = (0..n).map(|k| (k as f64 + 0.5) / n as f64).collect();
        writeln!(s, "rgb of the ramp 0..1 at {n} samples = {:.9}", spectrum_to_rgb(&ramp)).unwrap();
    }
    writeln!(s, "srgb(1, 1, 1) = {:.9}", xyz_to_linear_srgb(DVec3::ONE)).unwrap();
    insta::assert_snapshot!(s);
}
