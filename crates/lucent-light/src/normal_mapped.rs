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
//! image, along `b`. [`NormalMapParams::green`] names the map's convention
//! ([`NormalMapGreen::OpenGl`], the default, or [`NormalMapGreen::DirectX`]);
//! read with the wrong one, bumps light up as dents.
//!
//! [`NormalMapParams::strength`] is the map's strength: 0 is the geometric normal exactly, 1 the
//! map's normal, and in between the tangent-space normal is blended towards
//! +z and renormalised. A texel that decodes to (nearly) zero, such as
//! mid-grey, has no direction and reads as +z, the unperturbed normal.
//!
//! Objects without a normal map are bound a flat one, (0.5, 0.5, 1), which
//! decodes to +z exactly; so do float maps. An 8-bit map cannot store 0.5: its
//! flat texel (128, 128, 255) decodes to (1/255, 1/255, 1), a tilt of 0.3
//! degrees, which is the map's own quantisation and not the model's.

use crate::wgsl::Part;
use crate::{
    Lights, Material, ModelDef, ModelParams, Slots, TextureSampler, lambert, orthonormal_tangent, phong, safe_normalize,
};
use glam::{DVec2, DVec3, DVec4, Vec4Swizzles};

/// The normal-mapped model, registered as [`crate::Model::NORMAL_MAPPED`].
pub(crate) static NORMAL_MAPPED: ModelDef = ModelDef::new(
    "NormalMapped",
    "normal_mapped(s.normal, s.tangent, s.position, s.uv, s.uv_grad, m, \
           material_texture, material_sampler, normal_texture, normal_sampler)",
    &[Part::NormalMapped],
    |s, m, l, t| normal_mapped(s.normal, s.tangent, s.position, s.uv, s.uv_grad, m, l, t.albedo, t.normal),
)
.reading_texture();

/// Which way a normal map's green channel points; the codes are
/// `normal_mapped.wgsl`'s (`NORMAL_MAP_OPENGL` is 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum NormalMapGreen {
    /// Up the image (OpenGL, glTF, Blender, lucent-texture's maps).
    #[default]
    OpenGl = 0,
    /// Down the image (DirectX, Unreal).
    DirectX = 1,
}

/// [`normal_mapped`]'s parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalMapParams {
    /// The map's strength, in [0, 1] (clamped when shading).
    pub strength: f64,
    /// The map's green convention.
    pub green: NormalMapGreen,
}

impl Default for NormalMapParams {
    /// The whole map, OpenGL's convention.
    fn default() -> Self {
        Self { strength: 1.0, green: NormalMapGreen::OpenGl }
    }
}

/// Slots: `params.x` the strength, `options.x` the green code (any but
/// OpenGL's is DirectX, as in `normal_mapped.wgsl`).
impl ModelParams for NormalMapParams {
    fn to_slots(self) -> Slots {
        Slots { codes: [self.green as u32, 0, 0, 0], ..Slots::real(self.strength) }
    }
    fn from_slots(slots: &Slots) -> Self {
        let green = if slots.codes[0] == NormalMapGreen::OpenGl as u32 {
            NormalMapGreen::OpenGl
        } else {
            NormalMapGreen::DirectX
        };
        Self { strength: slots.reals.x, green }
    }
}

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
/// ([`NormalMapGreen::OpenGl`]), normalised
/// (a (nearly) zero one reads as +z), then blended towards +z by
/// `1 - strength` (clamped to [0, 1]) and renormalised. `strength = 0` or a
/// texel of exactly (0.5, 0.5, 1) gives +z exactly; the result is always
/// unit and finite for finite input.
pub fn tangent_space_normal(texel: DVec3, strength: f64, green: NormalMapGreen) -> DVec3 {
    let mut d = texel * 2.0 - 1.0;
    if green == NormalMapGreen::OpenGl {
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
    let p: NormalMapParams = material.params();
    let mapped = tangent_space_normal(texel, p.strength, p.green);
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
    /// A normal-mapped shiny material with the map's `strength` and
    /// `green` convention.
    pub fn normal_mapped(
        color: DVec3,
        specular: DVec3,
        exponent: f64,
        map: NormalMapParams,
    ) -> Result<Self, crate::LightError> {
        Material::new(color, specular, exponent)?.with(map)
    }
}
