//! Textures on the GPU, with the sampler they are read through.

use crate::{GpuContext, GpuError, bind};
use lucent_light::Lut2d;
use wgpu::util::DeviceExt;

/// A sampled texture: the texture, a view of it, and its sampler. Cheap
/// to clone (wgpu handles are shared); equal when it is the same three
/// handles.
#[derive(Clone, Debug, PartialEq)]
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

/// Format of VSM moments maps.
pub const MOMENTS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// The sampler VSM moments are read through: linear, clamped.
pub fn moments_sampler(ctx: &GpuContext) -> wgpu::Sampler {
    clamp_linear(ctx)
}

/// The shadow map's sampler: `LessEqual` (lit where the point's depth is at
/// or before the stored one), bilinear over four texels, clamped.
pub fn comparison_sampler(ctx: &GpuContext) -> wgpu::Sampler {
    ctx.device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("lucent shadow comparison"),
        address_mode_u: wgpu::AddressMode::ClampToEdge,
        address_mode_v: wgpu::AddressMode::ClampToEdge,
        address_mode_w: wgpu::AddressMode::ClampToEdge,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        compare: Some(wgpu::CompareFunction::LessEqual),
        ..Default::default()
    })
}

impl GpuTexture {
    /// A 1x1 opaque white texture, bound where an object has none so that
    /// one pipeline layout serves textured and untextured models alike.
    pub fn white(ctx: &GpuContext) -> Self {
        Self::rgba8(ctx, "lucent white", 1, 1, &[255; 4], wgpu::TextureFormat::Rgba8Unorm)
    }

    /// A 1x1 flat normal map texel (0.5, 0.5, 1), bound where an object
    /// has no normal map, so normal-mapped models see the geometric normal.
    /// It is a half-float texel because 8 bits cannot hold 0.5: (128, 128,
    /// 255) would tilt every normal by 1/255.
    pub fn flat_normal(ctx: &GpuContext) -> Self {
        let texel: Vec<u8> =
            [0.5f32, 0.5, 1.0, 1.0].iter().flat_map(|&v| half::f16::from_f32(v).to_le_bytes()).collect();
        Self::rgba8(ctx, "lucent flat normal", 1, 1, &texel, wgpu::TextureFormat::Rgba16Float)
    }

    /// A 1x1 white cube map, bound where a scene has no environment.
    pub fn white_cube(ctx: &GpuContext) -> Self {
        let texture = ctx.device.create_texture_with_data(
            &ctx.queue,
            &wgpu::TextureDescriptor {
                label: Some("lucent white cube"),
                size: wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 6 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba8Unorm,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            },
            wgpu::util::TextureDataOrder::LayerMajor,
            &[255; 24],
        );
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        });
        Self { view, texture, sampler: clamp_linear(ctx) }
    }

    /// 1x1 VSM moments at the far plane, (1, 1), bound where a scene has none.
    pub fn far_moments(ctx: &GpuContext) -> Self {
        let texel: Vec<u8> =
            [1.0f32, 1.0, 0.0, 1.0].iter().flat_map(|&v| half::f16::from_f32(v).to_le_bytes()).collect();
        Self::rgba8(ctx, "lucent far moments", 1, 1, &texel, wgpu::TextureFormat::Rgba16Float)
    }

    /// A `size` x `size` moments map for variance shadow maps (`Rgba16Float`,
    /// the widest format every backend can both render to and filter),
    /// drawn by lucent-multipass's `ShadowPass` and read through a linear sampler.
    pub fn shadow_moments(ctx: &GpuContext, label: &str, size: u32) -> Self {
        let texture = ctx.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: MOMENTS_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        Self { view: texture.create_view(&Default::default()), texture, sampler: clamp_linear(ctx) }
    }

    /// A 1x1 depth map at the far plane (1.0), bound where a scene has no
    /// shadow map: every point passes the comparison. Depth textures cannot
    /// be written by a copy, so it is cleared by a render pass.
    pub fn far_depth(ctx: &GpuContext) -> Self {
        Self::shadow_map(ctx, "lucent far depth", 1, &[])
    }

    /// A `size` x `size` `Depth32Float` shadow map (RENDER_ATTACHMENT,
    /// TEXTURE_BINDING and COPY_SRC), cleared to the far plane and read
    /// through a `LessEqual` linear comparison sampler clamped to the edge.
    /// `extra` usages are added. The size is checked by the caller against
    /// the device's limit.
    pub fn shadow_map(ctx: &GpuContext, label: &str, size: u32, extra: &[wgpu::TextureUsages]) -> Self {
        let usage = extra.iter().fold(
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            |a, &b| a | b,
        );
        let texture = ctx.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: crate::DEPTH_FORMAT,
            usage,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("clear shadow map"),
            color_attachments: &[],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        ctx.queue.submit([encoder.finish()]);
        Self { view, texture, sampler: comparison_sampler(ctx) }
    }

    /// Uploads a lucent-texture cube map (six layers, every mip level it
    /// has), viewed as a cube and read through `preset` (whose wrapping a
    /// cube ignores).
    pub fn from_cube(
        ctx: &GpuContext,
        cube: &lucent_texture::CubeMap,
        preset: &lucent_texture::SamplerPreset,
    ) -> Result<Self, GpuError> {
        cube.check_limit(ctx.device.limits().max_texture_dimension_2d)?;
        let gpu =
            ctx.checked("a cube map", |device| device.create_texture(&cube.descriptor(Some("lucent cube map"))))?;
        for up in cube.uploads() {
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
        let view = gpu.create_view(&cube.view_descriptor(Some("lucent cube map")));
        Ok(Self { view, texture: gpu, sampler: ctx.device.create_sampler(&preset.descriptor()) })
    }

    /// [`Self::from_cube`] of six face images in layer order (+X, -X, +Y,
    /// -Y, +Z, -Z). Faces that are not square or not all of one size and
    /// format are an error naming the face, never a panic.
    pub fn cube_from_faces(
        ctx: &GpuContext,
        name: &str,
        faces: [lucent_texture::Texture2d; 6],
        preset: &lucent_texture::SamplerPreset,
    ) -> Result<Self, GpuError> {
        let cube = lucent_texture::CubeMap::from_faces(name, faces)?;
        Self::from_cube(ctx, &cube, preset)
    }

    /// [`Self::from_cube`] of a horizontal-cross image (the layout of
    /// `lucent_texture::CubeMap::from_horizontal_cross`). Other proportions
    /// are an error giving the expected 4:3, never a panic.
    pub fn cube_from_cross(
        ctx: &GpuContext,
        image: &lucent_texture::Texture2d,
        preset: &lucent_texture::SamplerPreset,
    ) -> Result<Self, GpuError> {
        let cube = lucent_texture::CubeMap::from_horizontal_cross(image)?;
        Self::from_cube(ctx, &cube, preset)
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
        texture.check_limit(ctx.device.limits().max_texture_dimension_2d)?;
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
            (u32::try_from(lut.width()).map_err(too_large)?, u32::try_from(lut.height()).map_err(too_large)?);
        let max = ctx.device.limits().max_texture_dimension_2d;
        if width > max || height > max {
            return Err(GpuError::TargetSize { width, height, max });
        }
        let halves: Vec<u16> = lut.texels().iter().flatten().map(|&v| half::f16::from_f32(v).to_bits()).collect();
        let texture = ctx.checked(&format!("uploading the table {label}"), |device| {
            device.create_texture_with_data(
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
            )
        })?;
        Ok(Self { view: texture.create_view(&Default::default()), texture, sampler: clamp_linear(ctx) })
    }
}

/// Which texture of an object a model reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureSlot {
    /// The albedo, lookup table or fringe texture (`material_texture`).
    Albedo,
    /// The tangent-space normal map (`normal_texture`).
    Normal,
    /// The environment cube map (`environment_texture`).
    Environment,
    /// The shadow light's depth map (`shadow_map`), a `Depth32Float`
    /// texture read through a comparison sampler ([`GpuTexture::shadow_map`]).
    ShadowMap,
    /// The shadow map's moments for VSM (`shadow_moments`), an `Rgba16Float`
    /// texture read through a linear, clamped sampler.
    ShadowMoments,
}

/// The textures bound for one object, in the order of the WGSL bindings.
#[derive(Clone, Debug)]
pub(crate) struct MaterialTextures {
    pub albedo: GpuTexture,
    pub normal: GpuTexture,
    pub environment: GpuTexture,
    pub shadow: GpuTexture,
    pub moments: GpuTexture,
}

impl MaterialTextures {
    pub(crate) fn defaults(ctx: &GpuContext) -> Self {
        Self {
            albedo: GpuTexture::white(ctx),
            normal: GpuTexture::flat_normal(ctx),
            environment: GpuTexture::white_cube(ctx),
            shadow: GpuTexture::far_depth(ctx),
            moments: GpuTexture::far_moments(ctx),
        }
    }

    pub(crate) fn get(&self, slot: TextureSlot) -> &GpuTexture {
        match slot {
            TextureSlot::Albedo => &self.albedo,
            TextureSlot::Normal => &self.normal,
            TextureSlot::Environment => &self.environment,
            TextureSlot::ShadowMap => &self.shadow,
            TextureSlot::ShadowMoments => &self.moments,
        }
    }

    pub(crate) fn set(&mut self, slot: TextureSlot, texture: &GpuTexture) {
        match slot {
            TextureSlot::Albedo => self.albedo = texture.clone(),
            TextureSlot::Normal => self.normal = texture.clone(),
            TextureSlot::Environment => self.environment = texture.clone(),
            TextureSlot::ShadowMap => self.shadow = texture.clone(),
            TextureSlot::ShadowMoments => self.moments = texture.clone(),
        }
    }

    /// The bindings' types, in binding order: albedo, its sampler, normal
    /// map, its sampler, environment cube, its sampler, shadow map, its
    /// comparison sampler, and the shadow map again as plain floats:
    /// `textureLoad` of a depth texture has no GLSL form, so the raw depths
    /// (PCSS's blocker search, the unfiltered lookup) are read through a
    /// float binding. Then the moments of variance shadow maps and their
    /// sampler.
    pub(crate) const BINDING_TYPES: [wgpu::BindingType; 11] = {
        let d2 = wgpu::TextureViewDimension::D2;
        [
            bind::texture(true, d2),
            bind::FILTERING_SAMPLER,
            bind::texture(true, d2),
            bind::FILTERING_SAMPLER,
            bind::texture(true, wgpu::TextureViewDimension::Cube),
            bind::FILTERING_SAMPLER,
            wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Depth,
                view_dimension: d2,
                multisampled: false,
            },
            wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
            bind::texture(false, d2),
            bind::texture(true, d2),
            bind::FILTERING_SAMPLER,
        ]
    };

    /// What [`Self::BINDING_TYPES`] binds, in the same order.
    pub(crate) fn resources(&self) -> [wgpu::BindingResource<'_>; 11] {
        fn view(t: &GpuTexture) -> wgpu::BindingResource<'_> {
            wgpu::BindingResource::TextureView(&t.view)
        }
        fn sampler(t: &GpuTexture) -> wgpu::BindingResource<'_> {
            wgpu::BindingResource::Sampler(&t.sampler)
        }
        [
            view(&self.albedo),
            sampler(&self.albedo),
            view(&self.normal),
            sampler(&self.normal),
            view(&self.environment),
            sampler(&self.environment),
            view(&self.shadow),
            sampler(&self.shadow),
            view(&self.shadow),
            view(&self.moments),
            sampler(&self.moments),
        ]
    }
}
