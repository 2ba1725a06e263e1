//! Colour differences: linear sRGB to CIELAB, and CIEDE2000.
//!
//! A ΔE2000 of about 1 is the smallest difference an observer notices
//! between two patches side by side; 2 to 3 is visible at a glance, and
//! beyond 10 the colours are simply different.

/// The rows of the linear sRGB -> CIE XYZ matrix (IEC 61966-2-1): the XYZ
/// of the primaries (0.64, 0.33), (0.30, 0.60), (0.15, 0.06) in the
/// columns, scaled so that RGB (1, 1, 1) is the D65 white (0.3127, 0.3290)
/// with Y = 1. It is the inverse of lucent-light's `SRGB_FROM_XYZ`.
pub const XYZ_FROM_LINEAR_SRGB: [[f64; 3]; 3] = [
    [0.412_390_799_265_959_5, 0.357_584_339_383_878, 0.180_480_788_401_834_3],
    [0.212_639_005_871_510_36, 0.715_168_678_767_755_9, 0.072_192_315_360_733_71],
    [0.019_330_818_715_591_85, 0.119_194_779_794_625_99, 0.950_532_152_249_660_6],
];

/// CIE XYZ of the D65 white with Y = 1: the row sums of
/// [`XYZ_FROM_LINEAR_SRGB`], so that linear RGB (1, 1, 1) has L* = 100.
pub const D65_WHITE: [f64; 3] = [
    XYZ_FROM_LINEAR_SRGB[0][0] + XYZ_FROM_LINEAR_SRGB[0][1] + XYZ_FROM_LINEAR_SRGB[0][2],
    XYZ_FROM_LINEAR_SRGB[1][0] + XYZ_FROM_LINEAR_SRGB[1][1] + XYZ_FROM_LINEAR_SRGB[1][2],
    XYZ_FROM_LINEAR_SRGB[2][0] + XYZ_FROM_LINEAR_SRGB[2][1] + XYZ_FROM_LINEAR_SRGB[2][2],
];

/// CIELAB's `f(t)`: the cube root above `(6/29)^3`, and below it the
/// straight line that meets it with the same slope.
fn lab_f(t: f64) -> f64 {
    const DELTA: f64 = 6.0 / 29.0;
    if t > DELTA * DELTA * DELTA { t.cbrt() } else { t / (3.0 * DELTA * DELTA) + 4.0 / 29.0 }
}

/// CIELAB `[L*, a*, b*]` of a linear sRGB colour, through XYZ, relative to
/// the D65 white (so linear (1, 1, 1) is `[100, 0, 0]` and black is
/// `[0, 0, 0]`).
///
/// The input is not clamped. Components above 1 (brighter than the white)
/// give L* above 100 by the cube root. Negative components (out of the
/// sRGB gamut, as a saturated spectral colour can be) go through the same
/// matrix, and XYZ values at or below 0 through CIELAB's linear segment,
/// continued below zero: the result is finite and continuous, L* can be
/// negative, and colours just outside the gamut stay close to their
/// neighbours inside it. Non-finite input gives non-finite output.
pub fn linear_srgb_to_lab(rgb: [f64; 3]) -> [f64; 3] {
    let xyz = XYZ_FROM_LINEAR_SRGB.map(|row| row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2]);
    let [fx, fy, fz] = [0, 1, 2].map(|i| lab_f(xyz[i] / D65_WHITE[i]));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// Hue angle in degrees in [0, 360); 0 for a neutral colour.
fn hue_degrees(b: f64, a: f64) -> f64 {
    if a == 0.0 && b == 0.0 {
        return 0.0;
    }
    let h = b.atan2(a).to_degrees();
    if h < 0.0 { h + 360.0 } else { h }
}

/// The CIEDE2000 colour difference of two CIELAB colours, with the
/// parametric factors `k_L = k_C = k_H = 1`.
///
/// This is the formulation of G. Sharma, W. Wu and E. N. Dalal, "The
/// CIEDE2000 color-difference formula: implementation notes, supplementary
/// test data, and mathematical observations", Color Research & Application
/// 30(1), 2005: the hue difference and mean hue of a pair with a neutral
/// colour (chroma 0) are taken as 0 and the plain sum, and the mean hue
/// of hues more than 180 degrees apart is taken the short way round. It is
/// symmetric, 0 for equal colours, and checked against that paper's 34
/// test pairs.
pub fn delta_e2000(lab1: [f64; 3], lab2: [f64; 3]) -> f64 {
    let [l1, a1, b1] = lab1;
    let [l2, a2, b2] = lab2;
    let pow7_25 = 25f64.powi(7);
    let c_mean = 0.5 * (a1.hypot(b1) + a2.hypot(b2));
    let c7 = c_mean.powi(7);
    let g = 0.5 * (1.0 - (c7 / (c7 + pow7_25)).sqrt());
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let (h1p, h2p) = (hue_degrees(b1, a1p), hue_degrees(b2, a2p));

    let dl = l2 - l1;
    let dc = c2p - c1p;
    let neutral = c1p * c2p == 0.0;
    let dh = if neutral {
        0.0
    } else {
        let d = h2p - h1p;
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let dh_big = 2.0 * (c1p * c2p).sqrt() * (0.5 * dh).to_radians().sin();

    let l_mean = 0.5 * (l1 + l2);
    let cp_mean = 0.5 * (c1p + c2p);
    let h_mean = if neutral {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        0.5 * (h1p + h2p)
    } else if h1p + h2p < 360.0 {
        0.5 * (h1p + h2p + 360.0)
    } else {
        0.5 * (h1p + h2p - 360.0)
    };
    let cos_deg = |d: f64| d.to_radians().cos();
    let t = 1.0 - 0.17 * cos_deg(h_mean - 30.0) + 0.24 * cos_deg(2.0 * h_mean) + 0.32 * cos_deg(3.0 * h_mean + 6.0)
        - 0.20 * cos_deg(4.0 * h_mean - 63.0);
    let d_theta = 30.0 * (-((h_mean - 275.0) / 25.0).powi(2)).exp();
    let cp7 = cp_mean.powi(7);
    let r_c = 2.0 * (cp7 / (cp7 + pow7_25)).sqrt();
    let l50 = (l_mean - 50.0).powi(2);
    let s_l = 1.0 + 0.015 * l50 / (20.0 + l50).sqrt();
    let s_c = 1.0 + 0.045 * cp_mean;
    let s_h = 1.0 + 0.015 * cp_mean * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    let (tl, tc, th) = (dl / s_l, dc / s_c, dh_big / s_h);
    (tl * tl + tc * tc + th * th + r_t * tc * th).max(0.0).sqrt()
}
