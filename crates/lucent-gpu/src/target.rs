//! Offscreen colour and depth targets, and reading textures back.

use crate::{GpuContext, GpuError};
use image::RgbaImage;

/// Colour format of offscreen targets. Shading happens in linear light and
/// the target encodes to sRGB on write, so a linear 0.5 is stored as 188.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Depth format of every depth target.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A colour texture plus a matching depth buffer.
pub struct RenderTarget {
    /// The colour texture (RENDER_ATTACHMENT | COPY_SRC | TEXTURE_BINDING).
    pub color: wgpu::Texture,
    /// A view of `color`.
    pub color_view: wgpu::TextureView,
    /// The depth texture.
    pub depth: wgpu::Texture,
    /// A view of `depth`.
    pub depth_view: wgpu::TextureView,
}

impl RenderTarget {
    /// A `width` x `height` target in [`COLOR_FORMAT`].
    pub fn new(ctx: &GpuContext, width: u32, height: u32) -> Result<Self, GpuError> {
        Self::with_format(ctx, width, height, COLOR_FORMAT)
    }

    /// A target in another colour format (say `Rgba32Float` to scan for NaN).
    pub fn with_format(
        ctx: &GpuContext,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
    ) -> Result<Self, GpuError> {
        let max = ctx.device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::TargetSize { width, height, max });
        }
        let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
        // GL and other downlevel adapters cannot render to some formats
        // (Rgba32Float on GL ES); that is a reported error, not a panic.
        let what = format!("a {width}x{height} {format:?} render target");
        let color = ctx.checked(&what, |device| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("lucent colour target"),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            })
        })?;
        let depth = depth_texture(ctx, width, height);
        Ok(Self {
            color_view: color.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            color,
            depth,
        })
    }

    /// The colour target as a texture another pass samples through
    /// `preset` (render to texture: draw into the target, then bind this
    /// as an object's albedo). It shares the target's texture, so what is
    /// drawn next into the target is what is sampled next.
    pub fn texture(&self, ctx: &GpuContext, preset: &lucent_texture::SamplerPreset) -> crate::GpuTexture {
        crate::GpuTexture {
            texture: self.color.clone(),
            view: self.color_view.clone(),
            sampler: ctx.device.create_sampler(&preset.descriptor()),
        }
    }

    /// Width and height in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.color.width(), self.color.height())
    }

    /// The colour format.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.color.format()
    }

    /// Width over height.
    pub fn aspect(&self) -> f32 {
        let (w, h) = self.size();
        w as f32 / h as f32
    }

    /// The target as a frame's attachments, drawn at `samples` a pixel
    /// (1: straight into it; more: resolved into it).
    pub fn frame(&self, samples: u32) -> FrameTarget<'_> {
        let (color, depth) = (&self.color_view, &self.depth_view);
        FrameTarget { color, format: self.format(), depth, size: self.size(), samples }
    }
}

/// A [`DEPTH_FORMAT`] depth buffer for a `width` x `height` colour target
/// (a window's swap chain, say); sides of 0 are raised to 1.
pub fn depth_texture(ctx: &GpuContext, width: u32, height: u32) -> wgpu::Texture {
    ctx.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("lucent depth"),
        size: wgpu::Extent3d { width: width.max(1), height: height.max(1), depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DEPTH_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    })
}

/// Reads mip 0 of a 2D texture into tightly packed rows.
///
/// wgpu copies texture rows into buffers at a stride that is a multiple of
/// 256 bytes, so a 257-pixel RGBA row occupies 1280 bytes in the buffer,
/// not 1028; the padding is stripped here.
pub fn read_texture(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<Vec<u8>, GpuError> {
    read_texture_layer(ctx, texture, 0)
}

/// [`read_texture`] of array layer `layer` (a cube map's face).
pub fn read_texture_layer(ctx: &GpuContext, texture: &wgpu::Texture, layer: u32) -> Result<Vec<u8>, GpuError> {
    let format = texture.format();
    let texel = format
        .block_copy_size(None)
        .filter(|_| format.block_dimensions() == (1, 1))
        .ok_or(GpuError::ReadbackFormat(format))?;
    if layer >= texture.depth_or_array_layers() {
        return Err(GpuError::Readback(format!(
            "layer {layer} of a texture of {} layers; read a layer below that",
            texture.depth_or_array_layers()
        )));
    }
    read_rows(ctx, texture, wgpu::TextureAspect::All, texel, layer)
}

/// Reads a [`DEPTH_FORMAT`] texture (a shadow map) as depths, row by row
/// (row 0 is v = 0, the top of the light's view).
pub fn read_depth(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<Vec<f32>, GpuError> {
    if texture.format() != DEPTH_FORMAT {
        return Err(GpuError::ReadbackFormat(texture.format()));
    }
    let copies = wgpu::DownlevelFlags::DEPTH_TEXTURE_AND_BUFFER_COPIES;
    if !ctx.adapter.get_downlevel_capabilities().flags.contains(copies) {
        return crate::depth_readback::read_depth_by_drawing(ctx, texture);
    }
    let bytes = read_rows(ctx, texture, wgpu::TextureAspect::DepthOnly, 4, 0)?;
    Ok(bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect())
}

/// Copies `aspect` of mip 0 into a buffer and returns its rows of `texel`
/// bytes per texel without wgpu's row padding.
fn read_rows(
    ctx: &GpuContext,
    texture: &wgpu::Texture,
    aspect: wgpu::TextureAspect,
    texel: u32,
    layer: u32,
) -> Result<Vec<u8>, GpuError> {
    let (width, height) = (texture.width(), texture.height());
    let row = width * texel;
    // Sized by the user's --size: an allocation the process has no room
    // for is an error, not an abort.
    let bytes = u64::from(row) * u64::from(height);
    let out_of_memory =
        || GpuError::OutOfMemory { what: format!("the readback of a {width}x{height} image"), bytes: Some(bytes) };
    let mut out = Vec::new();
    out.try_reserve_exact(usize::try_from(bytes).map_err(|_| out_of_memory())?).map_err(|_| out_of_memory())?;
    let stride = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("lucent readback"),
        size: u64::from(stride) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo { texture, mip_level: 0, origin: wgpu::Origin3d { x: 0, y: 0, z: layer }, aspect },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(stride),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
    );
    ctx.queue.submit([encoder.finish()]);
    map_and_copy(ctx, &buffer, |bytes| {
        for y in 0..height as usize {
            let start = y * stride as usize;
            out.extend_from_slice(&bytes[start..start + row as usize]);
        }
        out
    })
}

/// Maps a whole `MAP_READ` buffer, blocks until it is ready, and hands the
/// bytes to `f`.
/// Reads a buffer back (it needs `COPY_SRC`): copies it into a mappable
/// one, waits for the GPU and returns its bytes.
pub fn read_buffer(ctx: &GpuContext, buffer: &wgpu::Buffer) -> Result<Vec<u8>, GpuError> {
    let readback = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("lucent buffer readback"),
        size: buffer.size(),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &readback, 0, buffer.size());
    ctx.queue.submit([encoder.finish()]);
    map_and_copy(ctx, &readback, <[u8]>::to_vec)
}

pub(crate) fn map_and_copy<T>(
    ctx: &GpuContext,
    buffer: &wgpu::Buffer,
    f: impl FnOnce(&[u8]) -> T,
) -> Result<T, GpuError> {
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    ctx.wait_idle()?;
    rx.recv().map_err(|e| GpuError::Readback(e.to_string()))?.map_err(|e| GpuError::Readback(e.to_string()))?;
    let value = {
        let view = buffer.get_mapped_range(..).map_err(|e| GpuError::Readback(e.to_string()))?;
        f(&view)
    };
    buffer.unmap();
    Ok(value)
}

/// Reads an 8-bit RGBA or BGRA texture (sRGB or not) into an RGBA image;
/// the bytes are exactly what the texture stores, BGRA's put in RGBA order.
pub fn read_texture_rgba8(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<RgbaImage, GpuError> {
    use wgpu::TextureFormat as F;
    let bgra = match texture.format() {
        F::Rgba8Unorm | F::Rgba8UnormSrgb => false,
        // A window's surface is often BGRA.
        F::Bgra8Unorm | F::Bgra8UnormSrgb => true,
        other => return Err(GpuError::ReadbackFormat(other)),
    };
    let mut bytes = read_texture(ctx, texture)?;
    if bgra {
        bytes.chunks_exact_mut(4).for_each(|p| p.swap(0, 2));
    }
    RgbaImage::from_raw(texture.width(), texture.height(), bytes)
        .ok_or_else(|| GpuError::Readback("texture size and pixel count disagree".into()))
}

/// Where a frame is drawn: a colour attachment and a depth attachment of
/// the same size (a window's surface or a [`RenderTarget`]).
#[derive(Clone, Copy)]
pub struct FrameTarget<'a> {
    /// Colour attachment.
    pub color: &'a wgpu::TextureView,
    /// Its format.
    pub format: wgpu::TextureFormat,
    /// Depth attachment of the same size.
    pub depth: &'a wgpu::TextureView,
    /// Width and height in pixels.
    pub size: (u32, u32),
    /// Samples a pixel the passes that draw geometry take (the `msaa`
    /// knob): 1 draws straight into `color` and `depth`; more draws into
    /// multisampled attachments of the frame's own, which a resolve pass
    /// averages into `color` ([`resolve_pass`]). A count the device
    /// supports for `format` (`GpuContext::check_samples`).
    pub samples: u32,
}

impl FrameTarget<'_> {
    /// Width over height.
    pub fn aspect(&self) -> f32 {
        self.size.0 as f32 / self.size.1 as f32
    }
}

/// Records a pass that averages each pixel's samples of `multisampled` (a
/// colour attachment of several samples a pixel that earlier passes drew)
/// into `into` (single-sample, of the same size and format) and keeps
/// nothing else: the resolve, as a pass of its own so that a frame graph
/// can plan, time and cull it like any other.
pub fn resolve_pass(
    encoder: &mut wgpu::CommandEncoder,
    multisampled: &wgpu::TextureView,
    into: &wgpu::TextureView,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) {
    let _pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("resolve"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: multisampled,
            depth_slice: None,
            resolve_target: Some(into),
            ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Discard },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: timestamps,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}
