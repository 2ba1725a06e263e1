//! Normal mapping: a texture's rgb read as the normal, remapped from [0, 1]
//! to [-1, 1], in tangent space, and lit by the shiny model; twin of
//! `normal_mapped.wgsl`.
//!
//! The tangent frame is the interpolated normal `n`, the tangent `t` made
//! perpendicular to it, and the bitangent `b = w * cross(n, t)`, where `w`
//! (the tangent's fourth component) is the handedness. In lucent's meshes
//! (lucent-scene: its procedural meshes and MikkTSpace tangents) `b` points
//! along +v of the texture coordinates as stored, that is *down* the image,
//! since v = 0 is the image's top row; glTF states the same frame with `w`
//! negated (its bitangent points up the image).
//!
//! A normal map says which way its green channel points. An OpenGL-style
//! map (glTF, Blender, lucent-texture's `brick`) stores +y *up* the image,
//! along `-b`; a DirectX-style map (Unreal, 3ds Max) stores +y down the
//! image, along `b`. `options[0]` names the map's convention
//! ([`NORMAL_MAP_OPENGL`], the default, or [`NORMAL_MAP_DIRECTX`]); read with
//! the wrong one, bumps light up as dents.
//!
//! `params.x` is the map's strength: 0 is the geometric normal exactly, 1 the
//! map's normal, and in between the tangent-space normal is blended towards
//! +z and renormalised. A texel that decodes to (nearly) zero, such as
//! mid-grey, has no direction and reads as +z, the unperturbed normal.
//!
//! Objects without a normal map are bound a flat one, (0.5, 0.5, 1), which
//! decodes to +z exactly; so do float maps. An 8-bit map cannot store 0.5: its
//! flat texel (128, 128, 255) decodes to (1/255, 1/255, 1), a tilt of 0.3
//! degrees, which is the map's own quantisation and not the model's.

use crate::{Lights, Material, TextureSampler, lambert, orthonormal_tangent, phong, safe_normalize};
use glam::{DVec2, DVec3, DVec4, Vec4Swizzles};

/// `options[0]` of a map whose green channel points up the image (OpenGL,
/// glTF, Blender, lucent-texture's maps): the default.
pub const NORMAL_MAP_OPENGL: u32 = 0;
/// `options[0]` of a map whose green channel points down the image
/// (DirectX, Unreal).
pub const NORMAL_MAP_DIRECTX: u32 = 1;

/// Decoded normals with a squared length below this have no direction and
/// read as +z: shorter than 0.01 is within 8-bit rounding of zero (the
/// threshold of lucent-texture's `decode_normal`). The same constant is in
/// `normal_mapped.wgsl`.
pub const NORMAL_MAP_MIN_LENGTH2: f64 = 1e-4;

/// A tangent whose part perpendicular to the normal is shorter than this
/// fraction of it, squared (within 0.06 degrees of the normal), is treated
/// as having no direction: what is left after orthogonalising is rounding
/// noise in f32, which would turn the frame at random on the GPU. The same
/// constant is in `normal_mapped.wgsl`.
pub const TANGENT_MIN_SIN2: f64 = 1e-6;

/// The unit tangent-space normal a normal-map texel (rgb in [0, 1]) stands
/// for, in lucent's tangent frame: x along the tangent (+u), y along the
/// bitangent (+v, down the image), z along the normal.
///
/// The texel is decoded by `c * 2 - 1`, its green flipped for an OpenGL map
/// (`green` is [`NORMAL_MAP_OPENGL`] or [`NORMAL_MAP_DIRECTX`]), normalised
/// (a (nearly) zero one reads as +z), then blended towards +z by
/// `1 - strength` (clamped to [0, 1]) and renormalised. `strength = 0` or a
/// texel of exactly (0.5, 0.5, 1) gives +z exactly; the result is always
/// unit and finite for finite input.
pub fn tangent_space_normal(texel: DVec3, strength: f64, green: u32) -> DVec3 {
    let mut d = texel * 2.0 - 1.0;
    if green == NORMAL_MAP_OPENGL {
        d.y = -d.y;
    }
    let len2 = d.length_squared();
    let unit = if len2 >= NORMAL_MAP_MIN_LENGTH2 { d / len2.sqrt() } else { DVec3::Z };
    // z + s (unit - z) rather than a mix: exactly z when unit is z.
    let m = safe_normalize(DVec3::Z + strength.clamp(0.0, 1.0) * (unit - DVec3::Z));
    if m == DVec3::ZERO { DVec3::Z } else { m }
}

/// The eye-space normal for the tangent-space normal `mapped` (unit), in the
/// frame of the interpolated `normal` and `tangent` (any length; `w < 0` is a
/// mirrored frame, anything else counts as `+1`).
///
/// The tangent is made perpendicular to the normal first (a zero tangent or
/// one within [`TANGENT_MIN_SIN2`] of the normal gets an arbitrary
/// perpendicular, see [`orthonormal_tangent`]); a zero normal has no frame and gives zero, so
/// that the point gets only ambient light, as in the other models. For
/// `mapped = +z` the result is the normalised geometric normal exactly.
pub fn perturbed_normal(normal: DVec3, tangent: DVec4, mapped: DVec3) -> DVec3 {
    let n = safe_normalize(normal);
    if n == DVec3::ZERO {
        return DVec3::ZERO;
    }
    let t = tangent.truncate();
    let along = (t - n * n.dot(t)).length_squared() > TANGENT_MIN_SIN2 * t.length_squared();
    let t = orthonormal_tangent(if along { t } else { DVec3::ZERO }, n);
    let w = if tangent.w < 0.0 { -1.0 } else { 1.0 };
    let b = n.cross(t) * w;
    t * mapped.x + b * mapped.y + n * mapped.z
}

/// A normal-mapped shiny surface: albedo `color * albedo(uv).rgb`, the normal
/// from `normal_map(uv)` in the tangent frame (see the module notes), then
/// ambient, diffuse and the lecture's Phong highlight in `specular`:
///
/// ```text
/// albedo * (ambient + sum light.color * max(0, n'.l)) + specular * sum light.color * phong(n', l, v, exponent)
/// ```
///
/// Both textures are read at the mip level `uv_grad` (d uv / dx in xy,
/// d uv / dy in zw) selects. With a flat map (or strength 0) and a white
/// albedo this is [`shiny`](crate::shiny) bit for bit.
#[allow(clippy::too_many_arguments)]
pub fn normal_mapped(
    normal: DVec3,
    tangent: DVec4,
    position: DVec3,
    uv: DVec2,
    uv_grad: DVec4,
    material: &Material,
    lights: &Lights,
    albedo: &dyn TextureSampler,
    normal_map: &dyn TextureSampler,
) -> DVec3 {
    let (dx, dy) = (uv_grad.xy(), uv_grad.zw());
    let texel = normal_map.sample_grad(uv, dx, dy).truncate();
    let mapped = tangent_space_normal(texel, material.params.x, material.options[0]);
    let n = perturbed_normal(normal, tangent, mapped);
    let v = safe_normalize(-position);
    let color = material.color * albedo.sample_grad(uv, dx, dy).truncate();
    let mut diffuse = lights.ambient();
    let mut specular = DVec3::ZERO;
    for (light, l) in lights.towards(position) {
        diffuse += light.color * lambert(n, l);
        specular += light.color * phong(n, l, v, material.exponent);
    }
    color * diffuse + material.specular * specular
}

impl Material {
    /// A normal-mapped shiny material: `strength` of the map in [0, 1]
    /// (`params.x`), and the map's green convention (`options[0]`,
    /// [`NORMAL_MAP_OPENGL`] or [`NORMAL_MAP_DIRECTX`]).
    pub fn normal_mapped(
        color: DVec3,
        specular: DVec3,
        exponent: f64,
        strength: f64,
        green: u32,
    ) -> Result<Self, crate::LightError> {
        Ok(Material::new(color, specular, exponent)?
            .with_params(DVec4::new(strength, 0.0, 0.0, 0.0))?
            .with_options([green, 0, 0, 0]))
    }
}
