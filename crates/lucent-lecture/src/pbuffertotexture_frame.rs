//! A whole render-to-texture frame: one scene drawn into an offscreen
//! image kept between frames, then the screen, whose textured objects
//! show that image, planned by lucent-graph.
//!
//! The image is a persistent graph resource under a key the caller
//! chooses (what it shows), so a frame whose key did not change draws only
//! the screen.

use lucent_gpu::{
    DEPTH_FORMAT, ForwardRenderer, FrameTarget, GpuContext, GpuError, GpuTexture, PassTimer, TextureSlot, wgpu,
};
use lucent_graph::{Access, Executor, FrameGraph, PassStatus, Plan, Sub, TextureDesc};
use lucent_multipass::msaa::{Multisampled, RESOLVE_PASS};
use lucent_scene::Scene;
use std::cell::RefCell;

/// The offscreen image of one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffscreenImage {
    /// Texels per side (square).
    pub size: u32,
    /// What the image shows: it is drawn again only when this changes.
    pub key: u64,
    /// How the screen's objects sample it.
    pub filter: wgpu::FilterMode,
}

/// The timer's names of the two passes.
pub(crate) const OFFSCREEN_PASSES: [&str; 2] = ["offscreen", "textured cube"];

/// The pass that resolves the multisampled offscreen picture (`msaa` above 1).
const OFFSCREEN_RESOLVE: &str = "resolve offscreen";

/// The offscreen pass, the screen pass and the image they share.
pub struct OffscreenFrame {
    /// Draws the offscreen scene (its background is the image's).
    pub renderer: ForwardRenderer,
    format: wgpu::TextureFormat,
    executor: Executor,
    /// The sampler for the last filter, remade only when it changes.
    sampler: Option<(wgpu::FilterMode, wgpu::Sampler)>,
    /// How many frames drew the offscreen pass.
    pub offscreen_draws: u64,
    /// The plan of the last frame (what ran, what was skipped or culled).
    pub last_plan: Option<Plan>,
}

impl OffscreenFrame {
    /// A frame whose offscreen image has `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Self {
        let renderer = ForwardRenderer::new(ctx, format);
        Self { renderer, format, executor: Executor::new(), sampler: None, offscreen_draws: 0, last_plan: None }
    }

    /// Records one frame: `offscreen` (seen by its camera) into the image
    /// when `image.key` changed, then `screen` (seen by its camera) into
    /// `target` with `screen_renderer`, every object whose model reads a
    /// texture bound to the image. Call [`OffscreenFrame::submitted`] once
    /// the encoder is submitted.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        offscreen: &Scene,
        screen_renderer: &mut ForwardRenderer,
        screen: &Scene,
        image: OffscreenImage,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<&Plan, GpuError> {
        if self.sampler.as_ref().is_none_or(|(f, _)| *f != image.filter) {
            let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
                mag_filter: image.filter,
                min_filter: image.filter,
                ..Default::default()
            });
            self.sampler = Some((image.filter, sampler));
        }
        let sampler = self.sampler.as_ref().map(|(_, s)| s.clone()).expect("made above");
        let readers: Vec<usize> =
            (0..screen.objects.len()).filter(|&i| screen.objects[i].model.uses_texture()).collect();
        let (size, inner, timer) = (image.size, &mut self.renderer, RefCell::new(timer));
        // Both passes draw at the frame's samples a pixel, each resolved
        // into what it draws (the kept picture, whose key says at how many
        // samples it was drawn, and the screen).
        let samples = target.samples;
        inner.set_samples(samples);
        screen_renderer.set_samples(samples);
        let mut g = FrameGraph::new();
        let key = image.key ^ u64::from(samples).rotate_left(48);
        let picture = g.persistent("offscreen scene", TextureDesc::d2(size, size, self.format), key);
        let picture_msaa = Multisampled::declare(&mut g, "offscreen", (size, size), self.format, samples);
        let picture_depth = match picture_msaa {
            Some(m) => m.depth,
            None => g.transient("offscreen depth", TextureDesc::d2(size, size, DEPTH_FORMAT)),
        };
        let out =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        let [first, second] = OFFSCREEN_PASSES;
        let drawn = picture_msaa.map_or(picture, |m| m.color);
        g.pass(first).write(drawn, Sub::All, Access::Color).write(picture_depth, Sub::All, Access::Depth).record(
            |pc| {
                let view = inner.prepare(ctx, offscreen)?;
                let (color, depth) = (pc.view(drawn, Sub::All)?.clone(), pc.view(picture_depth, Sub::All)?.clone());
                inner.encode(&view, pc.encoder, &color, &depth, timer.borrow_mut().pass(first))?;
                Ok(())
            },
        );
        if let Some(m) = picture_msaa {
            m.resolve(&mut g, OFFSCREEN_RESOLVE, picture, Sub::All, &timer);
        }
        let screen_msaa = Multisampled::declare(&mut g, "screen", target.size, target.format, samples);
        let pass = g.pass(second).read(picture, Sub::All, Access::Sampled);
        let pass = match screen_msaa {
            Some(m) => pass.write(m.color, Sub::All, Access::Color).write(m.depth, Sub::All, Access::Depth),
            None => pass.write(out, Sub::All, Access::Color),
        };
        pass.record(|pc| {
            let (texture, view) = (pc.texture(picture)?.clone(), pc.view(picture, Sub::All)?.clone());
            let texture = GpuTexture { texture, view, sampler };
            let view = screen_renderer.prepare(ctx, screen)?;
            for &i in &readers {
                screen_renderer.set_texture(ctx, i, TextureSlot::Albedo, &texture)?;
            }
            let (color, depth) = match screen_msaa {
                Some(m) => (pc.view(m.color, Sub::All)?.clone(), pc.view(m.depth, Sub::All)?.clone()),
                None => (target.color.clone(), target.depth.clone()),
            };
            screen_renderer.encode(&view, pc.encoder, &color, &depth, timer.borrow_mut().pass(second))?;
            Ok(())
        });
        if let Some(m) = screen_msaa {
            m.resolve(&mut g, RESOLVE_PASS, out, Sub::All, &timer);
        }
        let plan = self.executor.run(g, &ctx.device, &ctx.queue, encoder)?;
        if plan.passes[0].status == PassStatus::Run {
            self.offscreen_draws += 1;
        }
        Ok(self.last_plan.insert(plan))
    }

    /// Tells the graph that the last recorded frame was submitted: only then
    /// does the kept image count as holding what its key says.
    pub fn submitted(&mut self) {
        self.executor.submitted();
    }
}
