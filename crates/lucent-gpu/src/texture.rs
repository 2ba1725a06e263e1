//! Textures on the GPU, with the sampler they are read through.

use crate::{GpuContext, GpuError};
use lucent_light::Lut2d;
use wgpu::util::DeviceExt;

/// A sampled texture: the texture, a view of it, and its sampler.
pub struct GpuTexture {
    /// The texture.
    pub texture: wgpu::Texture,
    /// A view of all its mips.
    pub view: wgpu::TextureView,
    /// How it is filtered and wrapped.
    pub sampler: wgpu::Sampler,
}

/// Linear filtering, clamped at the edges: what lookup tables need, since
/// their edges are the ends of a parameter range, not a repeating pattern.
fn clamp_linear(ctx: &GpuContext) -> wgpu::Sampler {
    ctx.device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("lucent clamp linear"),
        address_mode_u: wgpu::AddressMode::ClampToEdge,
        address_mode_v: wgpu::AddressMode::ClampToEdge,
        address_mode_w: wgpu::AddressMode::ClampToEdge,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    })
}

impl GpuTexture {
    /// A 1x1 opaque white texture, bound where an object has none so that
    /// one pipeline layout serves textured and untextured models alike.
    pub fn white(ctx: &GpuContext) -> Self {
        Self::rgba8(ctx, "lucent white", 1, 1, &[255; 4], wgpu::TextureFormat::Rgba8Unorm)
    }

    fn rgba8(
        ctx: &GpuContext,
        label: &str,
        width: u32,
        height: u32,
        bytes: &[u8],
        format: wgpu::TextureFormat,
    ) -> Self {
        let texture = ctx.device.create_texture_with_data(
            &ctx.queue,
            &wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            bytes,
        );
        Self { view: texture.create_view(&Default::default()), texture, sampler: clamp_linear(ctx) }
    }

    /// Uploads a lucent-texture image with every mip level it has, to be
    /// read through `preset`. The size is checked against the device first,
    /// so an oversized image is an error naming the limit.
    pub fn from_texture2d(
        ctx: &GpuContext,
        texture: &lucent_texture::Texture2d,
        preset: &lucent_texture::SamplerPreset,
    ) -> Result<Self, GpuError> {
        texture
            .check_limit(ctx.device.limits().max_texture_dimension_2d)
            .map_err(|e| GpuError::Scene(e.to_string()))?;
        let gpu = ctx.checked(&format!("texture {}", texture.name()), |device| {
            device.create_texture(&texture.descriptor(Some(texture.name())))
        })?;
        for up in texture.uploads() {
            ctx.queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &gpu,
                    mip_level: up.level,
                    origin: wgpu::Origin3d { x: 0, y: 0, z: up.layer },
                    aspect: wgpu::TextureAspect::All,
                },
                up.bytes,
                up.layout,
                up.size,
            );
        }
        let sampler = ctx.device.create_sampler(&preset.descriptor());
        Ok(Self { view: gpu.create_view(&Default::default()), texture: gpu, sampler })
    }

    /// A lookup table as an Rgba16Float texture, filtered linearly and
    /// clamped. Half floats are the widest format every backend can filter
    /// (32-bit float filtering is an optional feature); they keep about
    /// three decimal digits, which is part of the table method's error.
    pub fn from_lut(ctx: &GpuContext, label: &str, lut: &Lut2d) -> Result<Self, GpuError> {
        let too_large = |_| GpuError::Scene(format!("{label}: table too large"));
        let (width, height) =
            (u32::try_from(lut.width).map_err(too_large)?, u32::try_from(lut.height).map_err(too_large)?);
        let max = ctx.device.limits().max_texture_dimension_2d;
        if width > max || height > max {
            return Err(GpuError::TargetSize { width, height, max });
        }
        let halves: Vec<u16> = lut.texels.iter().flatten().map(|&v| half::f16::from_f32(v).to_bits()).collect();
        let texture = ctx.device.create_texture_with_data(
            &ctx.queue,
            &wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba16Float,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            bytemuck::cast_slice(&halves),
        );
        Ok(Self { view: texture.create_view(&Default::default()), texture, sampler: clamp_linear(ctx) })
    }
}

/// The bind group layout entries of a texture and its sampler at
/// `binding` and `binding + 1`.
pub(crate) fn texture_entries(binding: u32, visibility: wgpu::ShaderStages) -> [wgpu::BindGroupLayoutEntry; 2] {
    [
        wgpu::BindGroupLayoutEntry {
            binding,
            visibility,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        },
        wgpu::BindGroupLayoutEntry {
            binding: binding + 1,
            visibility,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            count: None,
        },
    ]
}
