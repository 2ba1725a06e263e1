//! What every AO pass shares: the images one frame draws (AO in red, view
//! depth in green, [`AO_FORMAT`], so the denoise and the present pass read
//! any of them) and their readback.

use super::GBUFFER_FORMATS;
use crate::MultipassError;
use lucent_gpu::{GpuContext, wgpu};

/// Format of the AO images: AO in red, view depth in green.
pub const AO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// The images one AO frame draws, for one size.
pub struct AoImages {
    /// Width and height.
    pub size: (u32, u32),
    /// View-space normal facing the camera ([`GBUFFER_FORMATS`]\[0\]).
    pub normal: wgpu::Texture,
    /// Albedo.
    pub albedo: wgpu::Texture,
    /// The geometry pass's depth buffer, 1 where no surface is; the passes
    /// reconstruct view-space positions from it.
    pub depth: wgpu::Texture,
    /// The AO as computed (GTAO's is noisy).
    pub raw: wgpu::Texture,
    /// The AO after the denoise, or the disc gather's.
    pub ao: wgpu::Texture,
}

impl AoImages {
    /// Every image at `width` x `height`.
    pub fn new(ctx: &GpuContext, width: u32, height: u32) -> Self {
        let make = |label, format, extra| {
            ctx.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING | extra,
                view_formats: &[],
            })
        };
        let copy = wgpu::TextureUsages::COPY_SRC;
        Self {
            size: (width, height),
            normal: make("ao normal", GBUFFER_FORMATS[0], copy),
            albedo: make("ao albedo", GBUFFER_FORMATS[1], copy),
            depth: make("ao depth", lucent_gpu::DEPTH_FORMAT, copy),
            raw: make("ao raw", AO_FORMAT, copy),
            ao: make("ao", AO_FORMAT, copy),
        }
    }
}

impl AoImages {
    /// Views of the G-buffer, as the screen passes bind it.
    pub fn gbuffer(&self) -> GBufferViews {
        GBufferViews { depth: view(&self.depth), normal: view(&self.normal), albedo: view(&self.albedo) }
    }
}

/// The G-buffer as a pass binds it: views of [`AoImages`] or of a frame
/// graph's textures, so that the passes draw the same either way.
pub struct GBufferViews {
    /// The depth buffer (positions come back from it).
    pub depth: wgpu::TextureView,
    /// The view-space normal, the vertices' AO in w.
    pub normal: wgpu::TextureView,
    /// The albedo.
    pub albedo: wgpu::TextureView,
}

/// Fills `images.ao` with AO 1 (nothing occluded): the frame without
/// ambient occlusion, to compare the methods with.
pub fn clear_ao(encoder: &mut wgpu::CommandEncoder, images: &AoImages) {
    clear_ao_view(encoder, &view(&images.ao));
}

/// [`clear_ao`] into `target`, an [`AO_FORMAT`] view.
pub fn clear_ao_view(encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("ao none"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: target,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r: 1.0, g: 0.0, b: 0.0, a: 1.0 }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}

pub(super) fn view(t: &wgpu::Texture) -> wgpu::TextureView {
    t.create_view(&Default::default())
}

pub(super) fn read_buffer(ctx: &GpuContext, buffer: &wgpu::Buffer) -> Result<Vec<f32>, MultipassError> {
    lucent_gpu::read_buffer(ctx, buffer).map(|bytes| bytemuck::pod_collect_to_vec(&bytes)).map_err(MultipassError::from)
}

/// Reads an [`AO_FORMAT`] image's AO channel, row by row.
pub fn read_ao(ctx: &GpuContext, texture: &wgpu::Texture) -> Result<Vec<f32>, MultipassError> {
    let bytes = lucent_gpu::read_texture(ctx, texture)?;
    Ok(bytes.chunks_exact(8).map(|t| half::f16::from_le_bytes([t[0], t[1]]).to_f32()).collect())
}
