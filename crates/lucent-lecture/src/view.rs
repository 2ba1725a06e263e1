//! A scene drawn by the forward pass: what most demos are.

use crate::{DemoError, Frame};
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, PreparedView, TextureSlot, wgpu};
use lucent_scene::{Camera, Scene};
use lucent_texture::SamplerPreset;

/// A scene and the renderer that draws it.
pub(crate) struct ForwardView {
    pub scene: Scene,
    pub renderer: ForwardRenderer,
    /// What the last [`Self::prepare`] made ready.
    prepared: Option<PreparedView>,
}

impl ForwardView {
    pub(crate) fn new(ctx: &GpuContext, format: wgpu::TextureFormat, scene: Scene) -> Self {
        Self { scene, renderer: ForwardRenderer::new(ctx, format), prepared: None }
    }

    /// Uploads what is new and writes the frame's uniforms for `camera` on
    /// a target `height` pixels tall (a model far denser than that is drawn
    /// at a level of detail within half a pixel); textures can be bound
    /// between this and [`Self::encode`].
    pub(crate) fn prepare(&mut self, ctx: &GpuContext, camera: &Camera, height: u32) -> Result<(), DemoError> {
        self.scene.camera = *camera;
        self.prepared = Some(self.renderer.prepare_at(ctx, &self.scene, height)?);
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

    /// Records the forward pass, timed as "forward"; call [`Self::prepare`] first.
    pub(crate) fn encode(&self, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { target, encoder, timer, .. } = frame;
        let view = self.prepared.as_ref().ok_or_else(|| {
            DemoError::Usage("a forward view was encoded before it was prepared (a bug in the demo)".into())
        })?;
        self.renderer.encode(view, encoder, target.color, target.depth, timer.pass("forward"))?;
        Ok(())
    }

    /// [`Self::prepare`] then [`Self::encode`].
    pub(crate) fn draw(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        self.prepare(frame.ctx, camera, frame.target.size.1)?;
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
