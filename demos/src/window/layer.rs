//! The overlay as a cached layer: egui draws into a texture of its own only
//! when what it shows changed, and every frame lays that texture over the
//! demo's image: a copy of the opaque panel's rectangle where the surface
//! takes copies, else one blended full-screen pass cut to the overlay's
//! rectangle (a drop-down open beside the panel, GL's surfaces).
//!
//! Why: on a software rasteriser egui's own pass over a panel of knobs
//! costs as much as a demo's whole frame (its fragments are many and
//! translucent), while laying a finished image over the frame costs about
//! a millisecond. Redrawing the panel only when it changed keeps the
//! overlay within a few percent of the frame.

use crate::gui::Painter;
use lucent_gpu::{GpuContext, GpuError, PassTimer, wgpu};

/// The WGSL of the pass that lays the cached overlay over a frame.
pub const COMPOSITE_WGSL: &str = include_str!("composite.wgsl");

/// The overlay's cached image and the pass that lays it over a frame.
pub(super) struct OverlayLayer {
    painter: Painter,
    format: wgpu::TextureFormat,
    pipeline: wgpu::RenderPipeline,
    cache: Option<Cache>,
}

struct Cache {
    size: (u32, u32),
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    group: wgpu::BindGroup,
    /// The pixels egui drew into, `[x, y, width, height]`; `None` when it drew nothing.
    rect: Option<[u32; 4]>,
    /// The panel's pixels when the panel is all egui drew (no drop-down or
    /// tooltip beside it): opaque, so a copy of them is the overlay.
    opaque: Option<[u32; 4]>,
}

impl OverlayLayer {
    /// A layer for frames of `format`: the format egui draws in and the
    /// view of the frame the layer is laid over (the surface's non-sRGB
    /// view where it has one).
    pub(super) fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, GpuError> {
        let module = lucent_gpu::shader_module(ctx, "overlay composite", COMPOSITE_WGSL)?;
        let blend = Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING);
        let pipeline =
            lucent_gpu::fullscreen_pipeline(ctx, "overlay composite", &module, None, "fs_composite", format, blend)?;
        Ok(Self { painter: Painter::new(ctx, format), format, pipeline, cache: None })
    }

    /// Draws egui's `output` into the cache (cleared first), `size` pixels,
    /// as the pass "overlay ui" of `timer`. `panel` is where the overlay's
    /// panel was laid out, in points.
    pub(super) fn update(
        &mut self,
        ctx: &GpuContext,
        egui: &egui::Context,
        output: egui::FullOutput,
        encoder: &mut wgpu::CommandEncoder,
        (size, panel): ((u32, u32), Option<egui::Rect>),
        timer: &mut PassTimer,
    ) {
        let pixels_per_point = output.pixels_per_point;
        if self.cache.as_ref().is_none_or(|c| c.size != size) {
            self.cache = Some(self.create(ctx, size));
        }
        let cache = self.cache.as_mut().expect("just made");
        let clear = wgpu::LoadOp::Clear(Default::default());
        drop(lucent_gpu::begin_pass(encoder, "overlay clear", &cache.view, clear, None));
        let target = crate::gui::PaintTarget { view: &cache.view, size };
        cache.rect = self.painter.paint(ctx, egui, output, encoder, target, timer);
        // Within the panel but for its border: the stroke centred on its
        // edge, the feathering past it, the drawn rectangle's margin and
        // rounding (the copy leaves those few pixels of edge out).
        let inside = |[x, y, w, h]: [u32; 4], [px, py, pw, ph]: [u32; 4]| {
            x + 4 >= px && y + 4 >= py && x + w <= px + pw + 4 && y + h <= py + ph + 4
        };
        let panel = panel.and_then(|p| crate::gui::pixel_rect(p, pixels_per_point, size, false));
        cache.opaque = panel.filter(|p| cache.rect.is_some_and(|r| inside(r, *p)));
    }

    /// Forgets the cached image (the next frame must draw the overlay again).
    pub(super) fn invalidate(&mut self) {
        self.cache = None;
    }

    /// Whether there is a cached image of this size to lay over a frame.
    pub(super) fn is_cached(&self, size: (u32, u32)) -> bool {
        self.cache.as_ref().is_some_and(|c| c.size == size)
    }

    /// Drops an egui output that is not drawn, keeping egui's textures in
    /// step with its atlas.
    pub(super) fn skip(&mut self, ctx: &GpuContext, output: egui::FullOutput) {
        self.painter.skip(ctx, output);
    }

    /// Lays the cached overlay over `frame` (its texture, and a view of it
    /// in the layer's format): a copy of the panel's pixels where `copy`
    /// (the frame takes copies) and the panel is all there is, else a
    /// blended pass timed as "overlay". Nothing is recorded when the
    /// overlay is empty.
    pub(super) fn composite(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        (frame, view): (&wgpu::Texture, &wgpu::TextureView),
        copy: bool,
        timer: &mut PassTimer,
    ) {
        let Some(cache) = &self.cache else { return };
        if let (true, Some([x, y, w, h])) = (copy, cache.opaque) {
            let origin = wgpu::Origin3d { x, y, z: 0 };
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &cache.texture,
                    mip_level: 0,
                    origin,
                    aspect: Default::default(),
                },
                wgpu::TexelCopyTextureInfo { texture: frame, mip_level: 0, origin, aspect: Default::default() },
                wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
            );
            return;
        }
        let Some([x, y, w, h]) = cache.rect else { return };
        let mut pass = lucent_gpu::begin_pass(encoder, "overlay", view, wgpu::LoadOp::Load, timer.pass("overlay"));
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &cache.group, &[]);
        pass.set_scissor_rect(x, y, w, h);
        pass.draw(0..3, 0..1);
    }

    /// Lays all of `source` (a view of the layer's format, `size` pixels)
    /// over `dest`: a frame drawn off screen shown on the surface.
    pub(super) fn lay(
        &self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        source: &wgpu::TextureView,
        dest: &wgpu::TextureView,
        size: (u32, u32),
    ) {
        let layout = self.pipeline.get_bind_group_layout(0);
        let resources = [wgpu::BindingResource::TextureView(source)];
        let group = lucent_gpu::bind::group(&ctx.device, "frame laid on the surface", &layout, &resources);
        let clear = wgpu::LoadOp::Clear(Default::default());
        let mut pass = lucent_gpu::begin_pass(encoder, "frame laid on the surface", dest, clear, None);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &group, &[]);
        pass.set_scissor_rect(0, 0, size.0, size.1);
        pass.draw(0..3, 0..1);
    }

    fn create(&self, ctx: &GpuContext, (width, height): (u32, u32)) -> Cache {
        let texture = ctx.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("overlay cache"),
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let layout = self.pipeline.get_bind_group_layout(0);
        let resources = [wgpu::BindingResource::TextureView(&view)];
        let group = lucent_gpu::bind::group(&ctx.device, "overlay composite", &layout, &resources);
        Cache { size: (width, height), texture, view, group, rect: None, opaque: None }
    }
}
