//! A scene drawn by the forward pass: what most demos are.

use crate::{DemoError, Frame};
use lucent_gpu::{ForwardRenderer, FrameTarget, GpuContext, GpuTexture, PreparedView, TextureSlot, wgpu};
use lucent_graph::{Access, Executor, FrameGraph, Sub, TextureDesc};
use lucent_multipass::msaa::{Multisampled, RESOLVE_PASS};
use lucent_scene::{Camera, Scene};
use lucent_texture::SamplerPreset;
use std::cell::RefCell;

/// A scene and the renderer that draws it.
pub(crate) struct ForwardView {
    pub scene: Scene,
    pub renderer: ForwardRenderer,
    /// What the last [`Self::prepare`] made ready.
    prepared: Option<PreparedView>,
    /// Plans a multisampled frame: the forward pass into the pool's
    /// multisampled attachments, then its resolve into the target.
    executor: Executor,
}

impl ForwardView {
    pub(crate) fn new(ctx: &GpuContext, format: wgpu::TextureFormat, scene: Scene) -> Self {
        Self { scene, renderer: ForwardRenderer::new(ctx, format), prepared: None, executor: Executor::new() }
    }

    /// Uploads what is new and writes the frame's uniforms for `camera`,
    /// for `target`'s samples a pixel and its height (a model far denser
    /// than that is drawn at a level of detail within half a pixel);
    /// textures can be bound between this and [`Self::encode`].
    pub(crate) fn prepare(
        &mut self,
        ctx: &GpuContext,
        camera: &Camera,
        target: &FrameTarget<'_>,
    ) -> Result<(), DemoError> {
        self.scene.camera = *camera;
        self.renderer.set_samples(target.samples);
        self.prepared = Some(self.renderer.prepare_at(ctx, &self.scene, target.size.1)?);
        Ok(())
    }

    /// Binds `texture` in `slot` for every object of the scene, now and
    /// when added (a demo's one albedo, slide or lookup table).
    pub(crate) fn set_texture_everywhere(
        &mut self,
        ctx: &GpuContext,
        slot: TextureSlot,
        texture: &GpuTexture,
    ) -> Result<(), DemoError> {
        Ok(self.renderer.set_texture_for_all(ctx, slot, texture)?)
    }

    /// Records the forward pass, timed as "forward"; call [`Self::prepare`]
    /// first. At more than one sample a pixel the pass draws into
    /// multisampled attachments and a resolve pass ("resolve") averages
    /// them into the target; at one it draws into the target itself.
    pub(crate) fn encode(&mut self, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        let view =
            self.prepared.as_ref().ok_or(DemoError::Internal("a forward view was encoded before it was prepared"))?;
        let renderer = &self.renderer;
        let mut g = FrameGraph::new();
        let Some(msaa) = Multisampled::declare(&mut g, "forward", target.size, target.format, target.samples) else {
            renderer.encode(view, encoder, target.color, target.depth, timer.pass("forward"))?;
            return Ok(());
        };
        let timer = RefCell::new(timer);
        let screen =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        let timers = &timer;
        g.pass("forward").write(msaa.color, Sub::All, Access::Color).write(msaa.depth, Sub::All, Access::Depth).record(
            move |pc| {
                let (color, depth) = (pc.view(msaa.color, Sub::All)?.clone(), pc.view(msaa.depth, Sub::All)?.clone());
                renderer.encode(view, pc.encoder, &color, &depth, timers.borrow_mut().pass("forward"))?;
                Ok(())
            },
        );
        msaa.resolve(&mut g, RESOLVE_PASS, screen, Sub::All, timers);
        self.executor.run(g, &ctx.device, &ctx.queue, encoder).map_err(lucent_gpu::GpuError::from)?;
        Ok(())
    }

    /// [`Self::prepare`] then [`Self::encode`].
    pub(crate) fn draw(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.prepare(frame.ctx, camera, frame.target)?;
        self.encode(frame)
    }
}

/// A texture a demo makes from its knobs and binds to every object: made
/// again, and rebound, only when the knobs it depends on (its key) change.
pub(crate) struct KnobTexture<K> {
    slot: TextureSlot,
    made: Option<(GpuTexture, K)>,
    /// The sampler bound with it, for [`Self::bind_sampled`].
    preset: Option<SamplerPreset>,
}

impl<K: PartialEq + Clone> KnobTexture<K> {
    /// Nothing made yet; the texture goes in `slot`.
    pub(crate) fn new(slot: TextureSlot) -> Self {
        Self { slot, made: None, preset: None }
    }

    /// Makes the texture for `key` with `make` unless it was made for that
    /// key last, and binds it to every object `renderer` draws.
    pub(crate) fn bind(
        &mut self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        key: &K,
        make: impl FnOnce(&K) -> Result<GpuTexture, DemoError>,
    ) -> Result<(), DemoError> {
        if self.made.as_ref().is_none_or(|(_, made_for)| made_for != key) {
            let texture = make(key)?;
            renderer.set_texture_for_all(ctx, self.slot, &texture)?;
            self.made = Some((texture, key.clone()));
        }
        Ok(())
    }

    /// As [`Self::bind`] for a texture read through `preset`: when only
    /// the preset changed, the same texels are bound again through a new
    /// sampler, and nothing is uploaded.
    pub(crate) fn bind_sampled(
        &mut self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        key: &K,
        preset: SamplerPreset,
        make: impl FnOnce(&K) -> Result<GpuTexture, DemoError>,
    ) -> Result<(), DemoError> {
        let fresh = self.made.as_ref().is_none_or(|(_, made_for)| made_for != key);
        if fresh {
            self.made = Some((make(key)?, key.clone()));
        }
        if fresh || self.preset != Some(preset) {
            let (texture, _) = self.made.as_mut().expect("made above");
            if !fresh {
                texture.sampler = ctx.device.create_sampler(&preset.descriptor());
            }
            renderer.set_texture_for_all(ctx, self.slot, texture)?;
            self.preset = Some(preset);
        }
        Ok(())
    }
}
