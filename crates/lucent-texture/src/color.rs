//! Transfer functions and the half-float encoding the texel formats use.
//!
//! The sRGB curves are the exact piecewise IEC 61966-2-1 functions that GPUs
//! apply when they read an `Rgba8UnormSrgb` texel, so that CPU references see
//! the same linear values the shader sees. Half floats are converted by hand
//! (round to nearest even, as the GPU's own conversions do) to keep the crate's
//! dependencies to image and wgpu-types.

use std::sync::OnceLock;

/// Converts an sRGB-encoded value in [0, 1] to linear light.
pub fn srgb_to_linear(v: f32) -> f32 {
    let v = v.clamp(0.0, 1.0);
    if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
}

/// Converts a linear value to sRGB encoding, clamped to [0, 1].
pub fn linear_to_srgb(v: f32) -> f32 {
    let v = clamp01(v);
    if v <= 0.003_130_8 { v * 12.92 } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 }
}

/// The linear value of each 8-bit sRGB code, computed once: decoding every
/// texel of a mip chain or a sampling loop through `powf` would dominate.
pub(crate) fn srgb8_to_linear(code: u8) -> f32 {
    static TABLE: OnceLock<[f32; 256]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|i| srgb_to_linear(i as f32 / 255.0)))[code as usize]
}

/// Quantises a value in [0, 1] to 8 bits the way a GPU does for unorm
/// formats: round to nearest, NaN to 0.
pub(crate) fn unorm8(v: f32) -> u8 {
    (clamp01(v) * 255.0 + 0.5) as u8
}

/// Clamps to [0, 1] with NaN going to 0, so that it cannot reach a texel.
fn clamp01(v: f32) -> f32 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

/// Encodes an f32 as IEEE 754 binary16, rounding to nearest even. Values
/// beyond the half range become the largest finite half (65504) rather than
/// infinity, so that an over-bright HDR texel cannot turn shading into NaN;
/// NaN becomes 0 for the same reason.
pub fn f32_to_f16(value: f32) -> u16 {
    if value.is_nan() {
        return 0;
    }
    let bits = value.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let exp = ((bits >> 23) & 0xff) as i32;
    let mant = bits & 0x007f_ffff;
    let unbiased = exp - 127;
    if unbiased > 15 {
        return sign | 0x7bff;
    }
    if unbiased >= -14 {
        // Normal half: 10 mantissa bits, round to nearest even on the 13 dropped.
        let half_exp = (unbiased + 15) as u32;
        let mut h = (half_exp << 10) | (mant >> 13);
        let rest = mant & 0x1fff;
        if rest > 0x1000 || (rest == 0x1000 && (h & 1) == 1) {
            h += 1; // a carry into the exponent is still correctly rounded
        }
        if h >= 0x7c00 {
            return sign | 0x7bff;
        }
        return sign | h as u16;
    }
    if unbiased < -25 {
        return sign; // below half the smallest subnormal: rounds to zero
    }
    // Subnormal half: value = m * 2^-24 with m < 1024.
    let full = mant | 0x0080_0000; // implicit leading bit, value = full * 2^(unbiased - 23)
    let shift = (-unbiased - 14 + 13) as u32; // how many bits to drop to reach units of 2^-24
    let mut h = full >> shift;
    let rest = full & ((1 << shift) - 1);
    let halfway = 1 << (shift - 1);
    if rest > halfway || (rest == halfway && (h & 1) == 1) {
        h += 1;
    }
    sign | h as u16
}

/// Decodes IEEE 754 binary16 to f32 (exactly: every half is an f32).
pub fn f16_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = i32::from((h >> 10) & 0x1f);
    let mant = f32::from(h & 0x03ff);
    match exp {
        0 => sign * mant * 2f32.powi(-24),
        31 if mant == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        _ => sign * (1.0 + mant / 1024.0) * 2f32.powi(exp - 15),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips_every_code() {
        for code in 0..=255u8 {
            assert_eq!(unorm8(linear_to_srgb(srgb8_to_linear(code))), code);
        }
        assert_eq!(unorm8(linear_to_srgb(0.5)), 188);
    }

    #[test]
    fn half_known_values() {
        let cases = [
            (1.0, 0x3c00),
            (0.5, 0x3800),
            (-2.0, 0xc000),
            (65504.0, 0x7bff),
            (1e9, 0x7bff),
            (f32::INFINITY, 0x7bff),
            (6.103_515_6e-5, 0x0400),
            (5.960_464_5e-8, 0x0001),
            (2.0e-8, 0x0000),
            (3.0e-8, 0x0001),
            (1.0 + 1.0 / 2048.0, 0x3c00), // halfway, rounds to even
            (1.0 + 3.0 / 2048.0, 0x3c02), // halfway, rounds to even (up)
        ];
        for (f, h) in cases {
            assert_eq!(f32_to_f16(f), h, "{f}");
        }
        assert_eq!(f32_to_f16(f32::NAN), 0);
    }

    #[test]
    fn every_finite_half_round_trips() {
        for h in 0..=u16::MAX {
            let f = f16_to_f32(h);
            if f.is_finite() {
                assert_eq!(f32_to_f16(f), h, "{h:#06x} -> {f}");
            }
        }
    }

    #[test]
    fn half_rounding_is_nearest() {
        // Between every pair of neighbouring positive halves, a value a quarter
        // of the way up goes down and three quarters goes up.
        for h in 0..0x7bffu16 {
            let (a, b) = (f16_to_f32(h), f16_to_f32(h + 1));
            assert_eq!(f32_to_f16(a + (b - a) * 0.25), h);
            assert_eq!(f32_to_f16(a + (b - a) * 0.75), h + 1);
        }
    }
}
