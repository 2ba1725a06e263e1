//! What the models sample textures through, on the CPU.
//!
//! WGSL models take a `texture_2d<f32>` and a `sampler`; their CPU twins
//! take a [`TextureSampler`], so the reference can sample exactly what the
//! GPU samples (lucent-texture implements it for real textures, and
//! [`Lut2d`] here for generated lookup tables).

use glam::{DVec2, DVec4};

/// A texture plus its sampler, as a CPU model sees it.
pub trait TextureSampler {
    /// The filtered texel at `uv` (mip level 0), in linear values.
    fn sample(&self, uv: DVec2) -> DVec4;
}

/// A texture of constant value, for models that take one but are given none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantTexture(pub DVec4);

impl TextureSampler for ConstantTexture {
    fn sample(&self, _uv: DVec2) -> DVec4 {
        self.0
    }
}

/// A square grid of RGBA values sampled bilinearly with clamp-to-edge, the
/// way WebGPU filters (texel centres at `(i + 0.5) / size`): lookup tables
/// that models generate and upload as float textures.
#[derive(Clone, Debug, PartialEq)]
pub struct Lut2d {
    /// Texels per side.
    pub size: usize,
    /// Row-major texels, `size * size` of them; row 0 is v = 0.
    pub texels: Vec<[f32; 4]>,
}

impl Lut2d {
    /// A table whose texel at (i, j) is `f(u, v)` at the texel's centre.
    pub fn from_fn(size: usize, f: impl Fn(f64, f64) -> [f32; 4]) -> Self {
        let size = size.max(1);
        let mut texels = Vec::with_capacity(size * size);
        for j in 0..size {
            for i in 0..size {
                texels.push(f((i as f64 + 0.5) / size as f64, (j as f64 + 0.5) / size as f64));
            }
        }
        Self { size, texels }
    }

    fn texel(&self, i: isize, j: isize) -> DVec4 {
        let c = |k: isize| k.clamp(0, self.size as isize - 1) as usize;
        DVec4::from(self.texels[c(j) * self.size + c(i)].map(f64::from))
    }
}

impl TextureSampler for Lut2d {
    fn sample(&self, uv: DVec2) -> DVec4 {
        let p = uv.clamp(DVec2::ZERO, DVec2::ONE) * self.size as f64 - 0.5;
        let base = p.floor();
        let f = p - base;
        let (i, j) = (base.x as isize, base.y as isize);
        let top = self.texel(i, j).lerp(self.texel(i + 1, j), f.x);
        let bottom = self.texel(i, j + 1).lerp(self.texel(i + 1, j + 1), f.x);
        top.lerp(bottom, f.y)
    }
}
