//! `Texture2d`: texel data stored exactly as the GPU will hold it, with the
//! descriptor and copy layout lucent-gpu needs, and a linear f32 view of the
//! same bytes for CPU references.
//!
//! Keeping one copy (the upload bytes) and decoding on read means the CPU
//! samples the quantised values the GPU samples, not the values before
//! quantisation.

use crate::TextureError;
use crate::color::{f16_to_f32, f32_to_f16, linear_to_srgb, srgb8_to_linear, unorm8};
use crate::limits::{TextureLimits, byte_size};
use glam::Vec4;
use wgpu_types as wgt;

/// What the texel values mean, which decides their colour space.
///
/// Colour textures are authored in sRGB, so 8-bit colour is stored as
/// `Rgba8UnormSrgb` and the GPU decodes it to linear light before filtering.
/// Normal maps and data (roughness, height, masks) are not colours: decoding
/// them with the sRGB curve would bend every normal, so they are linear.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// Albedo, emission, environment maps: sRGB when 8-bit, linear when float.
    Color,
    /// A tangent-space normal map, stored as `n * 0.5 + 0.5`.
    Normal,
    /// Any other per-texel data, stored as given.
    Data,
}

/// How texels are stored. The sRGB-ness of 8-bit textures comes from the
/// [`Role`], so it cannot disagree with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TexelFormat {
    /// Four 8-bit unorm channels (sRGB for [`Role::Color`]).
    Rgba8,
    /// Four half floats: HDR images and float data. Half rather than f32
    /// because `Rgba32Float` is not filterable without an optional feature,
    /// and a texture the sampler cannot filter is useless for this crate.
    Rgba16Float,
}

impl TexelFormat {
    /// Bytes per texel.
    pub const fn bytes_per_texel(self) -> u32 {
        match self {
            TexelFormat::Rgba8 => 4,
            TexelFormat::Rgba16Float => 8,
        }
    }
}

/// One level of a mip chain: its size and its texels, rows from the top,
/// tightly packed.
#[derive(Debug, Clone, PartialEq)]
pub struct MipLevel {
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) bytes: Vec<u8>,
}

impl MipLevel {
    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// The texels as uploaded, row by row from the top, no padding.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}

/// One `queue.write_texture` call's worth of data: a level of a layer.
#[derive(Debug, Clone, Copy)]
pub struct Upload<'a> {
    /// The mip level.
    pub level: u32,
    /// The array layer (the cube face index for cube maps, else 0).
    pub layer: u32,
    /// The level's texels.
    pub bytes: &'a [u8],
    /// The layout of `bytes` (tightly packed: `write_texture` needs no 256-byte rows).
    pub layout: wgt::TexelCopyBufferLayout,
    /// The copy extent (depth 1).
    pub size: wgt::Extent3d,
}

/// A 2D texture with its mip chain, ready for upload.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture2d {
    pub(crate) name: String,
    pub(crate) format: TexelFormat,
    pub(crate) role: Role,
    pub(crate) mips: Vec<MipLevel>,
}

/// The number of levels of a full chain: sizes halve (rounding down, never
/// below 1) until both are 1, the WebGPU rule.
pub fn mip_level_count(width: u32, height: u32) -> u32 {
    32 - width.max(height).max(1).leading_zeros()
}

impl Texture2d {
    /// A single-level texture from 8-bit RGBA texels, row by row from the top.
    ///
    /// For [`Role::Color`] the bytes are sRGB-encoded (as in any PNG); for the
    /// other roles they are stored as given.
    pub fn from_rgba8(
        name: impl Into<String>,
        width: u32,
        height: u32,
        bytes: Vec<u8>,
        role: Role,
    ) -> Result<Self, TextureError> {
        let name = name.into();
        check_raw(&name, width, height, bytes.len())?;
        Ok(Self { name, format: TexelFormat::Rgba8, role, mips: vec![MipLevel { width, height, bytes }] })
    }

    /// A single-level half-float texture from f32 RGBA values, row by row from
    /// the top. The values are linear whatever the role (a float texture has
    /// no sRGB variant); values beyond ±65504 are clamped to it.
    pub fn from_rgba_f32(
        name: impl Into<String>,
        width: u32,
        height: u32,
        values: &[f32],
        role: Role,
    ) -> Result<Self, TextureError> {
        let name = name.into();
        check_raw(&name, width, height, values.len())?;
        let bytes = values.iter().flat_map(|&v| f32_to_f16(v).to_le_bytes()).collect();
        Ok(Self { name, format: TexelFormat::Rgba16Float, role, mips: vec![MipLevel { width, height, bytes }] })
    }

    /// A single-level texture with each texel given by `f(x, y)` as the linear
    /// value [`texel`](Self::texel) will return (up to quantisation).
    pub fn from_fn(
        name: impl Into<String>,
        width: u32,
        height: u32,
        format: TexelFormat,
        role: Role,
        mut f: impl FnMut(u32, u32) -> Vec4,
    ) -> Result<Self, TextureError> {
        let name = name.into();
        if width == 0 || height == 0 {
            return Err(TextureError::EmptyImage { name });
        }
        TextureLimits::default().check(&name, width, height)?;
        let capacity = byte_size(width, height, format.bytes_per_texel()).ok_or_else(|| TextureError::OverLimit {
            name: name.clone(),
            width,
            height,
            limits: TextureLimits::default(),
        })?;
        let mut bytes = Vec::with_capacity(capacity);
        for y in 0..height {
            for x in 0..width {
                encode_texel(format, role, f(x, y), &mut bytes);
            }
        }
        Ok(Self { name, format, role, mips: vec![MipLevel { width, height, bytes }] })
    }

    /// The name used in labels and error messages: the file for loaded
    /// textures, the generator for procedural ones.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Renames the texture (the label and error messages follow).
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }
    /// Width of level 0.
    pub fn width(&self) -> u32 {
        self.mips[0].width
    }
    /// Height of level 0.
    pub fn height(&self) -> u32 {
        self.mips[0].height
    }
    /// How texels are stored.
    pub fn format(&self) -> TexelFormat {
        self.format
    }
    /// What the texels mean.
    pub fn role(&self) -> Role {
        self.role
    }
    /// The mip levels, level 0 first; never empty.
    pub fn mips(&self) -> &[MipLevel] {
        &self.mips
    }
    /// The number of mip levels.
    pub fn level_count(&self) -> u32 {
        self.mips.len() as u32
    }

    /// The wgpu format: `Rgba8UnormSrgb` for 8-bit colour, `Rgba8Unorm` for
    /// 8-bit normal maps and data, `Rgba16Float` for float textures.
    pub fn wgpu_format(&self) -> wgt::TextureFormat {
        wgpu_format(self.format, self.role)
    }

    /// The descriptor to create this texture with (every level, sampled and
    /// copied into).
    pub fn descriptor<'a>(
        &self,
        label: Option<&'a str>,
    ) -> wgt::TextureDescriptor<Option<&'a str>, &'static [wgt::TextureFormat]> {
        descriptor(label, self.width(), self.height(), 1, self.level_count(), self.wgpu_format())
    }

    /// The bytes per row of `level` (unpadded), or `None` past the last level.
    pub fn bytes_per_row(&self, level: u32) -> Option<u32> {
        self.mips.get(level as usize).and_then(|m| m.width.checked_mul(self.format.bytes_per_texel()))
    }

    /// One upload per level, for `queue.write_texture`.
    pub fn uploads(&self) -> Vec<Upload<'_>> {
        self.layer_uploads(0)
    }

    pub(crate) fn layer_uploads(&self, layer: u32) -> Vec<Upload<'_>> {
        let bpt = self.format.bytes_per_texel();
        self.mips
            .iter()
            .enumerate()
            .map(|(level, m)| Upload {
                level: level as u32,
                layer,
                bytes: &m.bytes,
                layout: wgt::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(m.width * bpt),
                    rows_per_image: Some(m.height),
                },
                size: wgt::Extent3d { width: m.width, height: m.height, depth_or_array_layers: 1 },
            })
            .collect()
    }

    /// Checks the texture against the device's `max_texture_dimension_2d`
    /// before creating it, so an oversized image is a message, not a wgpu
    /// validation panic.
    pub fn check_limit(&self, max_texture_dimension_2d: u32) -> Result<(), TextureError> {
        if self.width() > max_texture_dimension_2d || self.height() > max_texture_dimension_2d {
            return Err(TextureError::TooLarge {
                name: self.name.clone(),
                width: self.width(),
                height: self.height(),
                limit: max_texture_dimension_2d,
            });
        }
        Ok(())
    }

    /// The texel at (x, y) of `level` as the shader reads it: linear light for
    /// sRGB colour, the stored value otherwise (a normal map's [0, 1] encoding
    /// included). Coordinates and level are clamped to the texture, so this
    /// never panics.
    pub fn texel(&self, level: u32, x: u32, y: u32) -> Vec4 {
        let m = &self.mips[(level as usize).min(self.mips.len() - 1)];
        let (x, y) = (x.min(m.width - 1), y.min(m.height - 1));
        let i = (y as usize * m.width as usize + x as usize) * self.format.bytes_per_texel() as usize;
        decode_texel(self.format, self.role, &m.bytes[i..])
    }

    /// Every texel of `level` as [`texel`](Self::texel) returns it, rows from the top.
    pub fn level_linear(&self, level: u32) -> Vec<Vec4> {
        let m = &self.mips[(level as usize).min(self.mips.len() - 1)];
        m.bytes
            .chunks_exact(self.format.bytes_per_texel() as usize)
            .map(|t| decode_texel(self.format, self.role, t))
            .collect()
    }

    /// A short description of the format and role, for messages.
    pub(crate) fn kind(&self) -> String {
        format!("{:?} {:?}", self.format, self.role)
    }
}

pub(crate) fn check_raw(name: &str, width: u32, height: u32, len: usize) -> Result<(), TextureError> {
    if width == 0 || height == 0 {
        return Err(TextureError::EmptyImage { name: name.to_owned() });
    }
    // Within the limits, every later size product (bytes per row, level
    // sizes) fits in a u32.
    TextureLimits::default().check(name, width, height)?;
    // Checked: u32::MAX squared times 4 does not fit in 64 bits.
    let Some(expected) = byte_size(width, height, 4) else {
        return Err(TextureError::OverLimit { name: name.to_owned(), width, height, limits: TextureLimits::default() });
    };
    if len != expected {
        return Err(TextureError::RawSize { name: name.to_owned(), width, height, expected, actual: len });
    }
    Ok(())
}

pub(crate) fn wgpu_format(format: TexelFormat, role: Role) -> wgt::TextureFormat {
    match (format, role) {
        (TexelFormat::Rgba8, Role::Color) => wgt::TextureFormat::Rgba8UnormSrgb,
        (TexelFormat::Rgba8, Role::Normal | Role::Data) => wgt::TextureFormat::Rgba8Unorm,
        (TexelFormat::Rgba16Float, _) => wgt::TextureFormat::Rgba16Float,
    }
}

pub(crate) fn descriptor(
    label: Option<&str>,
    width: u32,
    height: u32,
    layers: u32,
    levels: u32,
    format: wgt::TextureFormat,
) -> wgt::TextureDescriptor<Option<&str>, &'static [wgt::TextureFormat]> {
    wgt::TextureDescriptor {
        label,
        size: wgt::Extent3d { width, height, depth_or_array_layers: layers },
        mip_level_count: levels,
        sample_count: 1,
        dimension: wgt::TextureDimension::D2,
        format,
        usage: wgt::TextureUsages::TEXTURE_BINDING | wgt::TextureUsages::COPY_DST,
        view_formats: &[],
    }
}

/// The shader's view of one stored texel.
pub(crate) fn decode_texel(format: TexelFormat, role: Role, t: &[u8]) -> Vec4 {
    match format {
        TexelFormat::Rgba8 => {
            let unorm = |c: u8| f32::from(c) / 255.0;
            let rgb = |c: u8| if role == Role::Color { srgb8_to_linear(c) } else { unorm(c) };
            Vec4::new(rgb(t[0]), rgb(t[1]), rgb(t[2]), unorm(t[3]))
        }
        TexelFormat::Rgba16Float => {
            let h = |i: usize| f16_to_f32(u16::from_le_bytes([t[2 * i], t[2 * i + 1]]));
            Vec4::new(h(0), h(1), h(2), h(3))
        }
    }
}

/// The inverse of [`decode_texel`], quantising as the GPU would.
pub(crate) fn encode_texel(format: TexelFormat, role: Role, v: Vec4, out: &mut Vec<u8>) {
    match format {
        TexelFormat::Rgba8 => {
            let rgb = |c: f32| if role == Role::Color { unorm8(linear_to_srgb(c)) } else { unorm8(c) };
            out.extend([rgb(v.x), rgb(v.y), rgb(v.z), unorm8(v.w)]);
        }
        TexelFormat::Rgba16Float => {
            for c in v.to_array() {
                out.extend(f32_to_f16(c).to_le_bytes());
            }
        }
    }
}
