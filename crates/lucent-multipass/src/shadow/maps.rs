//! What the eye pass of a shadowed scene reads, kept and bound once: the
//! depth map drawn from the light (or, while nothing can cast a shadow, a
//! map at the far plane that shadows nothing), and variance shadow maps'
//! moments with their blur.
//!
//! The maps themselves are the caller's (a frame graph's persistent
//! textures, say), so that it decides when they are redrawn; this records
//! their passes and binds them to a [`ForwardRenderer`] only when the
//! textures it is handed change.

use super::{MomentBlur, ShadowPass};
use crate::MultipassError;
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, wgpu};
use lucent_scene::Scene;

/// A shadow light's maps as the forward pass reads them.
pub struct ShadowMaps {
    comparison: wgpu::Sampler,
    moments_sampler: wgpu::Sampler,
    blur: MomentBlur,
    far_depth: GpuTexture,
    bound_map: Option<wgpu::Texture>,
    bound_moments: Option<wgpu::Texture>,
}

impl ShadowMaps {
    /// The samplers, the blur's pipeline and the far-plane map.
    pub fn new(ctx: &GpuContext) -> Result<Self, MultipassError> {
        Ok(Self {
            comparison: lucent_gpu::comparison_sampler(ctx),
            moments_sampler: lucent_gpu::moments_sampler(ctx),
            blur: MomentBlur::new(ctx)?,
            far_depth: GpuTexture::far_depth(ctx),
            bound_map: None,
            bound_moments: None,
        })
    }

    /// Records `pass` (prepared for `scene`, drawing the meshes `renderer`
    /// uploaded) into the depth map `depth`, and with VSM into `moments`
    /// (texture and view) too, which is then blurred by `blur` texels.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        pass: &ShadowPass,
        scene: &Scene,
        renderer: &ForwardRenderer,
        depth: &wgpu::TextureView,
        moments: Option<(wgpu::Texture, wgpu::TextureView)>,
        blur: u32,
        timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> Result<(), MultipassError> {
        let moments = moments.map(|(texture, view)| self.sampled(texture, view, &self.moments_sampler));
        pass.encode(scene, renderer, encoder, depth, moments.as_ref().map(|m| &m.view), timestamps)?;
        if let Some(moments) = &moments {
            self.blur.encode(ctx, encoder, moments, blur);
        }
        Ok(())
    }

    /// Binds the depth map `map` (`None`: nothing casts a shadow, so the
    /// far-plane map) and VSM's `moments` to every object of `renderer`,
    /// unless the same textures are bound already.
    pub fn bind(
        &mut self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        map: Option<(wgpu::Texture, wgpu::TextureView)>,
        moments: Option<(wgpu::Texture, wgpu::TextureView)>,
    ) -> Result<(), MultipassError> {
        match map {
            Some((texture, view)) if self.bound_map.as_ref() != Some(&texture) => {
                renderer.set_shadow_map(ctx, &self.sampled(texture.clone(), view, &self.comparison))?;
                self.bound_map = Some(texture);
            }
            // A map bound for an earlier scene would still shadow this one.
            None if self.bound_map.take().is_some() => renderer.set_shadow_map(ctx, &self.far_depth)?,
            _ => {}
        }
        if let Some((texture, view)) = moments
            && self.bound_moments.as_ref() != Some(&texture)
        {
            renderer.set_shadow_moments(ctx, &self.sampled(texture.clone(), view, &self.moments_sampler))?;
            self.bound_moments = Some(texture);
        }
        Ok(())
    }

    fn sampled(&self, texture: wgpu::Texture, view: wgpu::TextureView, sampler: &wgpu::Sampler) -> GpuTexture {
        GpuTexture { texture, view, sampler: sampler.clone() }
    }
}
