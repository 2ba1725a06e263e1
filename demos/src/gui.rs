//! egui drawn into a texture: the tessellation, the texture uploads and the
//! render pass, the same for the window's overlay and its snapshot test.

use lucent_gpu::{GpuContext, PassTimer, wgpu};

/// Draws egui's output with egui-wgpu into targets of one format.
pub struct Painter {
    renderer: egui_wgpu::Renderer,
}

/// Where egui draws: a view of the painter's format and its size in pixels.
#[derive(Clone, Copy)]
pub struct PaintTarget<'a> {
    /// The view; its contents are kept under what egui draws.
    pub view: &'a wgpu::TextureView,
    /// Its size in pixels.
    pub size: (u32, u32),
}

impl Painter {
    /// A painter for targets of `format`. On a non-sRGB format egui blends
    /// in gamma space, as it prefers (the window gives it a non-sRGB view
    /// of its sRGB surface where the surface allows one); on an sRGB
    /// format it uses its linear-framebuffer shader. Rendering is egui's
    /// predictable one (no dithering, filtering in the shader), so the
    /// overlay's snapshot is the same on every backend and run.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Self {
        Self { renderer: egui_wgpu::Renderer::new(&ctx.device, format, egui_wgpu::RendererOptions::PREDICTABLE) }
    }

    /// Records egui's `output` into `target` as the pass "overlay ui",
    /// timed by `timer`. Texture uploads go through the queue before the
    /// encoder is submitted. Returns the pixels drawn into, `[x, y, width,
    /// height]` (with a pixel of margin for feathered edges), or `None`
    /// when egui drew nothing (the pass is then left out).
    pub fn paint(
        &mut self,
        ctx: &GpuContext,
        egui: &egui::Context,
        output: egui::FullOutput,
        encoder: &mut wgpu::CommandEncoder,
        target: PaintTarget<'_>,
        timer: &mut PassTimer,
    ) -> Option<[u32; 4]> {
        let pixels_per_point = output.pixels_per_point;
        let jobs = egui.tessellate(output.shapes, pixels_per_point);
        let (w, h) = target.size;
        let screen = egui_wgpu::ScreenDescriptor { size_in_pixels: [w, h], pixels_per_point };
        let mut textures = output.textures_delta;
        self.upload(ctx, &mut textures);
        let extra = self.renderer.update_buffers(&ctx.device, &ctx.queue, encoder, &jobs, &screen);
        // lucent registers no paint callbacks, so there are no extra command buffers to submit.
        debug_assert!(extra.is_empty());
        let rect = drawn_rect(&jobs, pixels_per_point, target.size);
        if rect.is_some() {
            let writes = timer.pass("overlay ui");
            let pass = lucent_gpu::begin_pass(encoder, "overlay ui", target.view, wgpu::LoadOp::Load, writes);
            self.renderer.render(&mut pass.forget_lifetime(), &jobs, &screen);
        }
        self.free(&mut textures);
        rect
    }

    /// Applies egui's new and changed textures (through the queue, so they
    /// are in place even for an output that is then not drawn).
    fn upload(&mut self, ctx: &GpuContext, textures: &mut egui::TexturesDelta) {
        for (id, deltas) in textures.set.drain() {
            for delta in &deltas {
                self.renderer.update_texture(&ctx.device, &ctx.queue, id, delta);
            }
        }
    }

    /// Frees the textures egui is done with.
    fn free(&mut self, textures: &mut egui::TexturesDelta) {
        for id in textures.free.drain() {
            self.renderer.free_texture(&id);
        }
    }

    /// Drops an output that will not be painted, keeping egui's textures in
    /// step with its atlas.
    pub fn skip(&mut self, ctx: &GpuContext, mut output: egui::FullOutput) {
        self.upload(ctx, &mut output.textures_delta);
        self.free(&mut output.textures_delta);
    }
}

/// The pixels `jobs` cover (each mesh's bounds within its clip rectangle),
/// with a pixel of margin (feathered edges reach half a pixel past a
/// shape), kept inside `size`.
fn drawn_rect(jobs: &[egui::ClippedPrimitive], pixels_per_point: f32, size: (u32, u32)) -> Option<[u32; 4]> {
    let mut covered = egui::Rect::NOTHING;
    for job in jobs {
        if let egui::epaint::Primitive::Mesh(mesh) = &job.primitive
            && !mesh.vertices.is_empty()
        {
            covered = covered.union(mesh.calc_bounds().intersect(job.clip_rect));
        }
    }
    pixel_rect(covered.expand(1.0 / pixels_per_point), pixels_per_point, size, true)
}

/// `rect` (in points) in whole pixels within `size`, `[x, y, width,
/// height]`: rounded out to every pixel it touches (`outward`) or in to
/// the pixels it covers whole.
pub fn pixel_rect(rect: egui::Rect, pixels_per_point: f32, size: (u32, u32), outward: bool) -> Option<[u32; 4]> {
    if !rect.is_positive() {
        return None;
    }
    type Round = fn(f32) -> f32;
    let (lo, hi): (Round, Round) = if outward { (f32::floor, f32::ceil) } else { (f32::ceil, f32::floor) };
    let px = |v: f32, round: Round, max: u32| (round(v * pixels_per_point).max(0.0) as u32).min(max);
    let (x0, y0) = (px(rect.min.x, lo, size.0), px(rect.min.y, lo, size.1));
    let (x1, y1) = (px(rect.max.x, hi, size.0), px(rect.max.y, hi, size.1));
    (x1 > x0 && y1 > y0).then_some([x0, y0, x1 - x0, y1 - y0])
}
