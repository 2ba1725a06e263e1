//! Normal-map decoding: the [0, 1] <-> [-1, 1] mapping, the green-channel
//! conventions, the 8-bit round trip and degenerate texels.

use lucent_texture::glam::Vec3;
use lucent_texture::{GreenConvention, decode_normal, decode_normal_value, encode_normal};

const BOTH: [GreenConvention; 2] = [GreenConvention::OpenGl, GreenConvention::DirectX];

/// Deterministic, roughly uniform unit vectors (a Fibonacci sphere).
fn sphere(n: usize) -> impl Iterator<Item = Vec3> {
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    (0..n).map(move |i| {
        let z = 1.0 - 2.0 * (i as f32 + 0.5) / n as f32;
        let r = (1.0 - z * z).sqrt();
        let a = golden * i as f32;
        Vec3::new(r * a.cos(), r * a.sin(), z)
    })
}

#[test]
fn flat_texel_is_plus_z() {
    for c in BOTH {
        assert!((decode_normal([128, 128, 255], c) - Vec3::Z).length() < 0.01);
        assert_eq!(encode_normal(Vec3::Z, c), [128, 128, 255]);
    }
}

#[test]
fn green_conventions_flip_y() {
    let up = [128, 255, 128]; // green full: +y in OpenGL, -y in DirectX
    assert!((decode_normal(up, GreenConvention::OpenGl) - Vec3::Y).length() < 0.01);
    assert!((decode_normal(up, GreenConvention::DirectX) + Vec3::Y).length() < 0.01);
    // Red and blue are the same in both.
    for c in BOTH {
        assert!((decode_normal([255, 128, 128], c) - Vec3::X).length() < 0.01);
    }
    let n = Vec3::new(0.3, 0.5, 0.81).normalize();
    let (gl, dx) = (encode_normal(n, GreenConvention::OpenGl), encode_normal(n, GreenConvention::DirectX));
    assert_eq!((gl[0], gl[2]), (dx[0], dx[2]));
    assert_eq!(u16::from(gl[1]) + u16::from(dx[1]), 255);
    // Converting a map between conventions is inverting green.
    assert!((decode_normal([dx[0], 255 - dx[1], dx[2]], GreenConvention::OpenGl) - n).length() < 0.01);
}

#[test]
fn round_trip_within_8_bit_quantisation() {
    // Each channel is off by at most half a code, 1/255 in [-1, 1]; the
    // direction by at most about sqrt(3)/255 radians.
    let limit = 3f32.sqrt() / 255.0 + 1e-4;
    let mut worst = 0.0f32;
    for c in BOTH {
        for n in sphere(20_000) {
            let back = decode_normal(encode_normal(n, c), c);
            assert!((back.length() - 1.0).abs() < 1e-5, "{n} -> {back} is not unit");
            let angle = n.dot(back).clamp(-1.0, 1.0).acos();
            worst = worst.max(angle);
            assert!(angle <= limit, "{n} -> {back}: {angle} rad");
        }
    }
    assert!(worst > limit * 0.3, "the test must reach the quantisation limit ({worst})");
    // Non-unit input is normalised before encoding.
    assert_eq!(encode_normal(Vec3::new(0.0, 0.0, 7.0), GreenConvention::OpenGl), [128, 128, 255]);
}

#[test]
fn every_texel_decodes_to_a_unit_vector_or_plus_z() {
    for r in (0..=255u8).step_by(3) {
        for g in (0..=255u8).step_by(5) {
            for b in [0u8, 1, 127, 128, 200, 255] {
                for c in BOTH {
                    let n = decode_normal([r, g, b], c);
                    assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-5, "[{r}, {g}, {b}] -> {n}");
                }
            }
        }
    }
    // Mid-grey is the zero vector within rounding: no direction, so +z.
    for rgb in [[127, 127, 127], [128, 128, 128], [127, 128, 128]] {
        assert_eq!(decode_normal(rgb, GreenConvention::OpenGl), Vec3::Z, "{rgb:?}");
    }
    assert_eq!(decode_normal_value(Vec3::splat(0.5), GreenConvention::DirectX), Vec3::Z);
    assert_eq!(decode_normal_value(Vec3::NAN, GreenConvention::OpenGl), Vec3::Z);
    assert_eq!(encode_normal(Vec3::ZERO, GreenConvention::DirectX), [128, 128, 255]);
    assert_eq!(encode_normal(Vec3::NAN, GreenConvention::OpenGl), [128, 128, 255]);
}
