//! Normal-map texels to tangent-space normals and back (the lecture's "need
//! some conversions" from [0, 1] to [-1, 1]).

use glam::Vec3;

/// Which way the green channel points.
///
/// A texel stores `n * 0.5 + 0.5` in [0, 1]; decoding is `c * 2 - 1`. The one
/// convention that differs between tools is the sign of green: OpenGL
/// (Blender, Maya, glTF) stores +y pointing up the image, DirectX (3ds Max,
/// Unreal) stores +y pointing down. A map read with the wrong convention
/// lights bumps as dents, so the convention is an explicit argument
/// everywhere rather than a default. lucent's tangent frames are glTF's, so
/// lucent's own maps ([`brick`](crate::brick)) are OpenGL.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GreenConvention {
    /// Green is +y, up the image (towards row 0): OpenGL, glTF, Blender.
    OpenGl,
    /// Green is +y down the image: DirectX, Unreal.
    DirectX,
}

/// Decodes an 8-bit normal-map texel to a unit tangent-space normal.
///
/// A texel that decodes to (nearly) the zero vector, such as mid-grey
/// (127 or 128 in every channel), has no direction to keep and gives +z, the
/// unperturbed normal, rather than NaN or a random direction.
pub fn decode_normal(rgb: [u8; 3], convention: GreenConvention) -> Vec3 {
    decode_normal_value(Vec3::from_array(rgb.map(|c| f32::from(c) / 255.0)), convention)
}

/// Decodes a normal-map value already in [0, 1], such as a filtered sample
/// from [`Texture2d::sample`](crate::Texture2d::sample), to a unit normal.
pub fn decode_normal_value(rgb: Vec3, convention: GreenConvention) -> Vec3 {
    let mut n = rgb * 2.0 - Vec3::ONE;
    if convention == GreenConvention::DirectX {
        n.y = -n.y;
    }
    unit_or_z(n)
}

/// Encodes a tangent-space normal as an 8-bit texel. The normal is
/// normalised first; a zero or non-finite one is stored as +z.
pub fn encode_normal(n: Vec3, convention: GreenConvention) -> [u8; 3] {
    let mut n = unit_or_z(n);
    if convention == GreenConvention::DirectX {
        n.y = -n.y;
    }
    (n * 0.5 + Vec3::splat(0.5)).to_array().map(crate::color::unorm8)
}

/// The normalised vector, or +z where there is no direction to keep: shorter
/// than 0.01 is within 8-bit rounding of zero.
pub(crate) fn unit_or_z(n: Vec3) -> Vec3 {
    match n.try_normalize() {
        Some(u) if n.length_squared() >= 1e-4 => u,
        _ => Vec3::Z,
    }
}
