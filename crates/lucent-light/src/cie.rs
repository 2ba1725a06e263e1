//! Colour from spectra: the CIE 1931 colour-matching functions (an analytic
//! fit), XYZ to linear sRGB, and the normalisation that maps a white
//! reflector to white; twin of `cie.wgsl`.
//!
//! A spectrum here is a reflectance sampled at `n` wavelengths spread evenly
//! over [`SPECTRAL_MIN_NM`, `SPECTRAL_MAX_NM`] by the midpoint rule
//! ([`spectral_wavelength`]), lit by an equal-energy illuminant (CIE E).
//! [`spectrum_to_rgb`] sums it against the matching functions into XYZ,
//! then scales each of X, Y, Z so that a perfect reflector (reflectance 1 at
//! every wavelength) lands on the D65 white point, and converts to linear
//! sRGB. So a reflectance of 1 everywhere gives RGB (1, 1, 1) for every `n`
//! (to 1e-15), a flat reflectance `r` gives `(r, r, r)`, and spectral
//! colours are directly comparable with a model that uses reflectances as
//! RGB (such as [`crate::optics::thin_film_rgb`]). The XYZ scaling is the simplest
//! chromatic adaptation (from E to D65, von Kries in XYZ); a saturated
//! spectrum can come out slightly outside the sRGB gamut, and the channels
//! are not clamped.

use glam::DVec3;

/// The shortest wavelength a spectrum covers, in nm.
pub const SPECTRAL_MIN_NM: f64 = 380.0;
/// The longest wavelength a spectrum covers, in nm.
pub const SPECTRAL_MAX_NM: f64 = 780.0;

/// CIE XYZ of the D65 white point, from its chromaticity (0.3127, 0.3290),
/// with Y = 1.
pub const D65_WHITE_XYZ: DVec3 = DVec3::new(0.9504559270516717, 1.0, 1.0890577507598784);

/// The rows of the XYZ -> linear sRGB matrix (IEC 61966-2-1): the inverse
/// of the matrix whose columns are the XYZ of the sRGB primaries (0.64,
/// 0.33), (0.30, 0.60), (0.15, 0.06), scaled so that they sum to D65 white.
/// A test rebuilds it from the primaries.
pub const SRGB_FROM_XYZ: [DVec3; 3] = [
    DVec3::new(3.2409699419045213, -1.5373831775700935, -0.4986107602930033),
    DVec3::new(-0.9692436362808798, 1.8759675015077206, 0.04155505740717561),
    DVec3::new(0.05563007969699361, -0.20397695888897657, 1.0569715142428786),
];

/// One lobe of the fit: `exp(-t^2 / 2)` with `t = (lambda - mu) / sigma`,
/// where the width is `1 / inv_below` left of the peak and `1 / inv_above`
/// right of it.
fn cie_lobe(lambda_nm: f64, mu: f64, inv_below: f64, inv_above: f64) -> f64 {
    let t = (lambda_nm - mu) * if lambda_nm < mu { inv_below } else { inv_above };
    (-0.5 * t * t).exp()
}

/// The CIE 1931 2-degree colour-matching functions `(x̄, ȳ, z̄)` at
/// `lambda_nm`, by the multi-lobe piecewise-Gaussian fit of Wyman, Sloan and
/// Shirley, "Simple Analytic Approximations to the CIE XYZ Color Matching
/// Functions", JCGT 2(2), 2013:
///
/// ```text
/// x̄ = 1.056 g(599.8, 0.0264, 0.0323) + 0.362 g(442.0, 0.0624, 0.0374) - 0.065 g(501.1, 0.0490, 0.0382)
/// ȳ = 0.821 g(568.8, 0.0213, 0.0247) + 0.286 g(530.9, 0.0613, 0.0322)
/// z̄ = 1.217 g(437.0, 0.0845, 0.0278) + 0.681 g(459.0, 0.0385, 0.0725)
/// ```
///
/// with `g(mu, a, b) = exp(-((lambda - mu) * (lambda < mu ? a : b))^2 / 2)`
/// (the numbers are the inverse widths, in 1/nm, as in the paper's code).
///
/// It is a fit, not the CIE table: its largest deviation from the tabulated
/// functions is about 1% of each function's peak (measured against the 5 nm
/// table by a test: x̄ 1.3% at 630 nm, ȳ 0.7% at 620 nm, z̄ 1.2% at 425 nm),
/// and the sum of its ȳ at 1 nm over 360 to 830 nm is 106.95, against the
/// table's 106.86. x̄'s negative lobe lets it dip a little below
/// zero around 500 nm, where the table is 0.002 to 0.005. It is finite for
/// every input (0 far outside the visible range; NaN gives 0).
pub fn cie_cmf(lambda_nm: f64) -> DVec3 {
    if lambda_nm.is_nan() {
        return DVec3::ZERO;
    }
    let l = lambda_nm;
    DVec3::new(
        1.056 * cie_lobe(l, 599.8, 0.0264, 0.0323) + 0.362 * cie_lobe(l, 442.0, 0.0624, 0.0374)
            - 0.065 * cie_lobe(l, 501.1, 0.0490, 0.0382),
        0.821 * cie_lobe(l, 568.8, 0.0213, 0.0247) + 0.286 * cie_lobe(l, 530.9, 0.0613, 0.0322),
        1.217 * cie_lobe(l, 437.0, 0.0845, 0.0278) + 0.681 * cie_lobe(l, 459.0, 0.0385, 0.0725),
    )
}

/// CIE XYZ to linear sRGB (D65), by [`SRGB_FROM_XYZ`]. Not clamped.
pub fn xyz_to_linear_srgb(xyz: DVec3) -> DVec3 {
    DVec3::new(SRGB_FROM_XYZ[0].dot(xyz), SRGB_FROM_XYZ[1].dot(xyz), SRGB_FROM_XYZ[2].dot(xyz))
}

/// Linear sRGB of `xyz`, after scaling X, Y and Z so that `white_xyz` (the
/// XYZ of a perfect reflector under the same illuminant and sampling)
/// becomes [`D65_WHITE_XYZ`]: `white_xyz` itself maps to (1, 1, 1).
///
/// Components of `white_xyz` below 1e-30 are raised to it (no sampling of
/// the visible range gets there), so the result is always finite.
pub fn xyz_to_srgb_white_balanced(xyz: DVec3, white_xyz: DVec3) -> DVec3 {
    xyz_to_linear_srgb(xyz * (D65_WHITE_XYZ / white_xyz.max(DVec3::splat(1e-30))))
}

/// The `k`-th of `n` wavelengths spread evenly over the spectral range by
/// the midpoint rule: `380 + 400 (k + 0.5) / n` nm. `n = 0` counts as 1.
pub fn spectral_wavelength(k: u32, n: u32) -> f64 {
    SPECTRAL_MIN_NM + (SPECTRAL_MAX_NM - SPECTRAL_MIN_NM) * (f64::from(k) + 0.5) / f64::from(n.max(1))
}

/// Linear sRGB of a reflectance spectrum: `samples[k]` is the reflectance
/// at `spectral_wavelength(k, samples.len())`, under an equal-energy
/// illuminant, normalised so that all ones give (1, 1, 1) (see the module
/// documentation). Any number of samples; none gives black.
///
/// There is no WGSL twin (WGSL functions cannot take runtime-sized arrays):
/// a shader accumulates `xyz` and `white` in its own loop and calls
/// `xyz_to_srgb_white_balanced`, as `thin_film_spectral` does.
///
/// ```
/// use lucent_light::{glam::DVec3, optics::spectrum_to_rgb};
/// let white = spectrum_to_rgb(&[1.0; 40]);
/// assert!((white - DVec3::ONE).abs().max_element() < 1e-12);
/// ```
pub fn spectrum_to_rgb(samples: &[f64]) -> DVec3 {
    if samples.is_empty() {
        return DVec3::ZERO;
    }
    let n = u32::try_from(samples.len()).unwrap_or(u32::MAX);
    let (mut xyz, mut white) = (DVec3::ZERO, DVec3::ZERO);
    for (k, r) in (0..n).zip(samples) {
        let cmf = cie_cmf(spectral_wavelength(k, n));
        xyz += *r * cmf;
        white += cmf;
    }
    xyz_to_srgb_white_balanced(xyz, white)
}
