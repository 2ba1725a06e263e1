//! What CPU code samples textures through: the lighting models' CPU twins
//! (lucent-light) read textures through these traits, and lucent-texture
//! implements them for its textures. They live here, below both, so that
//! neither crate depends on the other.

use glam::{DVec2, DVec3, DVec4};

/// A texture plus its sampler, as a CPU model sees it.
pub trait TextureSampler {
    /// The filtered texel at `uv` (mip level 0), in linear values.
    fn sample(&self, uv: DVec2) -> DVec4;
    /// Width and height in texels, as WGSL's `textureDimensions`.
    fn dimensions(&self) -> (usize, usize);
    /// The filtered texel at `uv` with the mip level the screen-space
    /// derivatives `dx`, `dy` of `uv` select, as WGSL's `textureSampleGrad`.
    /// Textures without mips read level 0.
    fn sample_grad(&self, uv: DVec2, _dx: DVec2, _dy: DVec2) -> DVec4 {
        self.sample(uv)
    }
}

/// A cube map plus its sampler, as a CPU model sees it.
pub trait CubeSampler {
    /// The filtered texel in world direction `dir` (any length), level 0.
    fn sample_dir(&self, dir: DVec3) -> DVec4;
}

/// A slice of texels is a one-row texture (an empty one reads black).
impl TextureSampler for [[f32; 4]] {
    fn dimensions(&self) -> (usize, usize) {
        (self.len(), 1)
    }

    fn sample(&self, uv: DVec2) -> DVec4 {
        if self.is_empty() {
            return DVec4::ZERO;
        }
        let x = uv.x.clamp(0.0, 1.0) * self.len() as f64 - 0.5;
        let i = x.floor();
        let f = x - i;
        let at = |k: f64| DVec4::from(self[k.clamp(0.0, self.len() as f64 - 1.0) as usize].map(f64::from));
        at(i).lerp(at(i + 1.0), f)
    }
}

impl TextureSampler for Vec<[f32; 4]> {
    fn dimensions(&self) -> (usize, usize) {
        self.as_slice().dimensions()
    }

    fn sample(&self, uv: DVec2) -> DVec4 {
        self.as_slice().sample(uv)
    }
}
