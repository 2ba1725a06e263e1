//! A scene drawn by the forward pass: what most demos are.

use crate::{DemoError, FrameTarget};
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, PassTimer, TextureSlot, wgpu};
use lucent_scene::{Camera, Scene};

/// A scene and the renderer that draws it.
pub(crate) struct ForwardView {
    pub scene: Scene,
    pub renderer: ForwardRenderer,
}

impl ForwardView {
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat, scene: Scene) -> Self {
        Self { scene, renderer: ForwardRenderer::new(ctx, format) }
    }

    /// Uploads what is new and writes the frame's uniforms for `camera`;
    /// textures can be bound between this and [`Self::encode`].
    pub fn prepare(&mut self, ctx: &GpuContext, camera: &Camera) -> Result<(), DemoError> {
        self.scene.camera = *camera;
        self.renderer.prepare(ctx, &self.scene)?;
        Ok(())
    }

    /// Binds `texture` in `slot` for every object of the scene (a demo's one
    /// albedo, slide or lookup table); call after [`Self::prepare`].
    pub fn set_texture_everywhere(
        &mut self,
        ctx: &GpuContext,
        slot: TextureSlot,
        texture: &GpuTexture,
    ) -> Result<(), DemoError> {
        for i in 0..self.scene.objects.len() {
            self.renderer.set_texture(ctx, i, slot, texture)?;
        }
        Ok(())
    }

    /// Records the forward pass, timed as "forward".
    pub fn encode(&self, target: &FrameTarget<'_>, encoder: &mut wgpu::CommandEncoder, timer: &mut PassTimer) {
        self.renderer.encode(&self.scene, encoder, target.color, target.depth, timer.pass("forward"));
    }

    /// [`Self::prepare`] then [`Self::encode`].
    pub fn draw(
        &mut self,
        ctx: &GpuContext,
        camera: &Camera,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<(), DemoError> {
        self.prepare(ctx, camera)?;
        self.encode(target, encoder, timer);
        Ok(())
    }
}
