//! The window's device, surface and overlay, and how one frame is drawn:
//! the demo's passes into the sRGB surface, then egui through a non-sRGB
//! view of the same texture, timed like the demo's passes.

use super::layer::OverlayLayer;
use crate::{Demo, DemoError, Frame, FrameTarget, Options, adapter_request};
use lucent_gpu::{GpuContext, PassTimer, wgpu};
use lucent_scene::Camera;
use std::sync::Arc;
use std::time::{Duration, Instant};
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

/// Everything that exists once the window is open.
pub(super) struct Running<D: Demo> {
    pub window: Arc<Window>,
    pub ctx: GpuContext,
    surface: wgpu::Surface<'static>,
    pub config: wgpu::SurfaceConfiguration,
    /// The format egui draws in: the surface's without the sRGB suffix.
    overlay_format: wgpu::TextureFormat,
    depth: wgpu::TextureView,
    pub demo: D,
    /// Samples a pixel the demo draws at (its `msaa` knob, checked
    /// against the surface's format).
    pub samples: u32,
    timer: PassTimer,
    pub egui: egui::Context,
    pub input: egui_winit::State,
    layer: OverlayLayer,
}

/// One drawn frame's figures.
pub(super) struct Drawn {
    pub wall: Duration,
    pub passes: Vec<(&'static str, f64)>,
    /// The demo's CPU work: its whole recording ([`lucent_gpu::RECORDING`])
    /// first, then the parts it timed apart, as `TimedFrame::cpu` lists them.
    pub cpu: Vec<(&'static str, f64)>,
    /// When egui wants to be drawn again (an animation, a tooltip's delay).
    pub repaint_after: Option<Duration>,
    /// The demo's image without the overlay, when a screenshot was asked for.
    pub image: Option<Result<image::RgbaImage, DemoError>>,
}

fn depth_view(ctx: &GpuContext, w: u32, h: u32) -> wgpu::TextureView {
    lucent_gpu::depth_texture(ctx, w, h).create_view(&Default::default())
}

impl<D: Demo> Running<D> {
    pub(super) fn open(event_loop: &ActiveEventLoop, opts: &Options, knobs: &crate::Knobs) -> Result<Self, DemoError> {
        let (w, h) = opts.size;
        let attrs = Window::default_attributes()
            .with_title(format!("lucent: {}", D::NAME))
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = Arc::new(
            event_loop.create_window(attrs).map_err(|e| DemoError::Window(super::window_error(&e.to_string())))?,
        );
        let display = Box::new(event_loop.owned_display_handle());
        let (ctx, surface) = GpuContext::windowed(&adapter_request(opts)?, display, window.clone())?;
        // The window takes edits of the demo's WGSL files as it runs.
        let ctx = ctx.live_shaders_with(&lucent_multipass::wgsl_files());
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&ctx.adapter, size.width.max(1), size.height.max(1))
            .ok_or_else(|| DemoError::Window(format!("{} cannot present to this window", ctx.describe())))?;
        // Shading is linear; an sRGB surface encodes it, as the offscreen
        // targets do, so the window and the PNG look the same. egui blends
        // encoded colours, so it draws through a view without the encoding
        // (egui-wgpu warns on sRGB targets).
        let caps = surface.get_capabilities(&ctx.adapter);
        if let Some(srgb) = caps.formats.iter().copied().find(wgpu::TextureFormat::is_srgb) {
            config.format = srgb;
        } else {
            lucent_file::note(&format!(
                "{}: no sRGB surface format; colours will look darker than in --out images",
                D::NAME
            ));
        }
        // GL surfaces take no other view format: there egui draws into the
        // sRGB view with its linear-framebuffer shader, blending in linear
        // space (edges of text look a little thinner than on Vulkan).
        let views = ctx.adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::SURFACE_VIEW_FORMATS);
        let overlay_format = if views { config.format.remove_srgb_suffix() } else { config.format };
        if overlay_format != config.format {
            config.view_formats = vec![overlay_format];
        }
        // Screenshots copy the surface's texture, and the overlay is copied
        // onto it, where the surface allows it.
        config.usage |= caps.usages & (wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST);
        surface.configure(&ctx.device, &config);
        let depth = depth_view(&ctx, config.width, config.height);
        let samples = lucent_lecture::frame_samples::<D>(&ctx, config.format, knobs.msaa())?;
        let demo = D::new(&ctx, config.format, knobs)?;
        let egui = egui::Context::default();
        crate::overlay::style(&egui);
        let max_side = ctx.device.limits().max_texture_dimension_2d as usize;
        let input = egui_winit::State::new(
            egui.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        let layer = OverlayLayer::new(&ctx, overlay_format)?;
        let timer = PassTimer::new(&ctx, 64);
        Ok(Self { window, ctx, surface, config, overlay_format, depth, demo, samples, timer, egui, input, layer })
    }

    /// The surface's size.
    pub(super) fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    pub(super) fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.ctx.device, &self.config);
            self.depth = depth_view(&self.ctx, width, height);
            self.layer.invalidate();
        }
    }

    /// Whether the overlay's cached image fits the surface as it is now.
    pub(super) fn overlay_cached(&self) -> bool {
        self.layer.is_cached(self.size())
    }

    /// Draws the demo seen by `camera` and, with `overlay`, the overlay's
    /// cached image over it, redrawn first from `ui` where egui ran this
    /// frame. `None` when the surface had no texture to draw into this
    /// time (it was reconfigured; the caller asks for another frame).
    pub(super) fn draw(
        &mut self,
        camera: &Camera,
        ui: Option<(egui::FullOutput, Option<egui::Rect>)>,
        overlay: bool,
        shot: bool,
    ) -> Result<Option<Drawn>, DemoError> {
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            other => {
                if matches!(other, wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost) {
                    self.surface.configure(&self.ctx.device, &self.config);
                }
                if let Some((output, _)) = ui {
                    self.layer.skip(&self.ctx, output);
                }
                return Ok(None);
            }
        };
        let view = frame.texture.create_view(&Default::default());
        let size = self.size();
        // A screenshot is the demo's image without the overlay. Where the
        // surface cannot be read back (GL's), the frame is drawn into a
        // texture that can, and that texture is then laid on the surface.
        let readable = self.config.usage.contains(wgpu::TextureUsages::COPY_SRC);
        let offscreen = (shot && !readable).then(|| self.offscreen(size));
        let color = offscreen.as_ref().map_or(&view, |(_, v)| v);
        let target = FrameTarget { color, format: self.config.format, depth: &self.depth, size, samples: self.samples };
        let start = Instant::now();
        self.timer.begin_frame();
        let mut encoder = self.ctx.device.create_command_encoder(&Default::default());
        let ctx = &self.ctx;
        let repaint_after =
            ui.as_ref().and_then(|(o, _)| o.viewport_output.get(&egui::ViewportId::ROOT)).map(|v| v.repaint_delay);
        if let Some((output, panel)) = ui {
            self.layer.update(ctx, &self.egui, output, &mut encoder, (size, panel), &mut self.timer);
        }
        let recording = Instant::now();
        self.demo.render(camera, Frame { ctx, target: &target, encoder: &mut encoder, timer: &mut self.timer })?;
        let mut cpu = vec![(lucent_gpu::RECORDING, recording.elapsed().as_secs_f64() * 1e3)];
        cpu.extend_from_slice(self.timer.cpu_times());
        // Read back between the demo's passes and the overlay's, in a
        // submission of their own.
        let mut image = None;
        if shot {
            self.ctx.queue.submit([encoder.finish()]);
            encoder = self.ctx.device.create_command_encoder(&Default::default());
            let texture = offscreen.as_ref().map_or(&frame.texture, |(t, _)| t);
            image = Some(lucent_gpu::read_texture_rgba8(&self.ctx, texture).map_err(DemoError::from));
        }
        if let Some((texture, _)) = &offscreen {
            let source = texture
                .create_view(&wgpu::TextureViewDescriptor { format: Some(self.overlay_format), ..Default::default() });
            let dest = frame
                .texture
                .create_view(&wgpu::TextureViewDescriptor { format: Some(self.overlay_format), ..Default::default() });
            self.layer.lay(&self.ctx, &mut encoder, &source, &dest, size);
        }
        if overlay {
            let over = frame
                .texture
                .create_view(&wgpu::TextureViewDescriptor { format: Some(self.overlay_format), ..Default::default() });
            let copy = self.config.usage.contains(wgpu::TextureUsages::COPY_DST);
            self.layer.composite(&mut encoder, (&frame.texture, &over), copy, &mut self.timer);
        }
        self.timer.resolve(&mut encoder);
        self.ctx.queue.submit([encoder.finish()]);
        self.demo.submitted();
        self.ctx.wait_idle()?;
        let wall = start.elapsed();
        let passes = self.timer.read(&self.ctx)?;
        self.ctx.queue.present(frame);
        Ok(Some(Drawn { wall, passes, cpu, repaint_after, image }))
    }

    /// A texture like the surface's that can be read back, for a screenshot
    /// where the surface cannot.
    fn offscreen(&self, (width, height): (u32, u32)) -> (wgpu::Texture, wgpu::TextureView) {
        let texture = self.ctx.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("screenshot"),
            size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.config.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[self.overlay_format],
        });
        let view = texture.create_view(&Default::default());
        (texture, view)
    }
}
