//! What the models sample textures through, on the CPU.
//!
//! WGSL models take a `texture_2d<f32>` and a `sampler`; their CPU twins
//! take a [`TextureSampler`], so the reference can sample exactly what the
//! GPU samples (lucent-texture implements it for real textures, and
//! [`Lut2d`] here for generated lookup tables). The traits are
//! lucent-math's, re-exported, so lucent-texture implements them without
//! depending on this crate.

use crate::LightError;
use glam::{DVec2, DVec3, DVec4};
pub use lucent_math::{CubeSampler, TextureSampler};

/// Every texture a model may read, as the forward pass binds them: the
/// albedo or lookup table, the normal map, and the environment cube map.
/// Models read only the ones they document.
#[derive(Clone, Copy)]
pub struct ModelTextures<'a> {
    /// The object's texture (albedo, lookup table, fringes).
    pub albedo: &'a dyn TextureSampler,
    /// The object's tangent-space normal map.
    pub normal: &'a dyn TextureSampler,
    /// The environment around the scene, in world directions.
    pub environment: &'a dyn CubeSampler,
    /// The shadow light's depth map.
    pub shadow: &'a dyn crate::DepthMap,
    /// Its moments, for variance shadow maps.
    pub moments: &'a dyn TextureSampler,
}

/// The white texture the forward pass binds when an object has none.
pub static WHITE: ConstantTexture = ConstantTexture(DVec4::ONE);
/// A flat normal map texel, (0.5, 0.5, 1) encoding +z.
pub static FLAT_NORMAL: ConstantTexture = ConstantTexture(DVec4::new(0.5, 0.5, 1.0, 1.0));
/// The white environment bound when a scene has none.
pub static WHITE_CUBE: ConstantCube = ConstantCube(DVec4::ONE);

impl Default for ModelTextures<'static> {
    /// What the forward pass binds by default: white, flat, white.
    fn default() -> Self {
        Self {
            albedo: &WHITE,
            normal: &FLAT_NORMAL,
            environment: &WHITE_CUBE,
            shadow: &crate::shadow::FAR_DEPTH,
            moments: &crate::shadow::FAR_MOMENTS,
        }
    }
}

impl<'a> ModelTextures<'a> {
    /// The defaults with another albedo.
    pub fn albedo(albedo: &'a dyn TextureSampler) -> Self {
        Self { albedo, ..ModelTextures::default() }
    }
}

/// A cube map of one colour in every direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantCube(pub DVec4);

impl CubeSampler for ConstantCube {
    fn sample_dir(&self, _dir: DVec3) -> DVec4 {
        self.0
    }
}

/// A texture of constant value, for models that take one but are given none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantTexture(pub DVec4);

impl TextureSampler for ConstantTexture {
    fn sample(&self, _uv: DVec2) -> DVec4 {
        self.0
    }

    fn dimensions(&self) -> (usize, usize) {
        (1, 1)
    }
}

/// A grid of RGBA values sampled bilinearly with clamp-to-edge, the way
/// WebGPU filters (texel centres at `(i + 0.5) / width`): lookup tables
/// that models generate and upload as float textures.
///
/// The fields are private so that a table always has at least one texel and
/// exactly `width * height` of them: sampling never indexes out of bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Lut2d {
    width: usize,
    height: usize,
    texels: Vec<[f32; 4]>,
}

impl Lut2d {
    /// A table of `width x height` row-major `texels` (row 0 is v = 0).
    pub fn new(width: usize, height: usize, texels: Vec<[f32; 4]>) -> Result<Self, LightError> {
        let expected = width.checked_mul(height).filter(|&n| n > 0);
        match expected {
            Some(n) if n == texels.len() => Ok(Self { width, height, texels }),
            _ => Err(LightError::LutSize { width, height, texels: texels.len() }),
        }
    }

    /// Texels per row.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Row-major texels, `width * height` of them; row 0 is v = 0.
    pub fn texels(&self) -> &[[f32; 4]] {
        &self.texels
    }

    /// The same table with `f` applied to every texel (for example the
    /// rounding of an upload to half floats).
    pub fn map(&self, f: impl Fn([f32; 4]) -> [f32; 4]) -> Self {
        Self { width: self.width, height: self.height, texels: self.texels.iter().map(|&t| f(t)).collect() }
    }

    /// A table whose texel at (i, j) is `f(u, v)` at the texel's centre.
    pub fn from_fn(width: usize, height: usize, f: impl Fn(f64, f64) -> [f32; 4]) -> Self {
        let (width, height) = (width.max(1), height.max(1));
        let mut texels = Vec::with_capacity(width * height);
        for j in 0..height {
            for i in 0..width {
                texels.push(f((i as f64 + 0.5) / width as f64, (j as f64 + 0.5) / height as f64));
            }
        }
        Self { width, height, texels }
    }

    /// A one-row table (a 1D lookup, such as the thin-film fringes).
    pub fn row(texels: Vec<[f32; 4]>) -> Self {
        let texels = if texels.is_empty() { vec![[0.0; 4]] } else { texels };
        Self { width: texels.len(), height: 1, texels }
    }

    fn texel(&self, i: isize, j: isize) -> DVec4 {
        let i = i.clamp(0, self.width as isize - 1) as usize;
        let j = j.clamp(0, self.height as isize - 1) as usize;
        DVec4::from(self.texels[j * self.width + i].map(f64::from))
    }
}

impl TextureSampler for Lut2d {
    fn dimensions(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    fn sample(&self, uv: DVec2) -> DVec4 {
        let p = uv.clamp(DVec2::ZERO, DVec2::ONE) * DVec2::new(self.width as f64, self.height as f64) - 0.5;
        let base = p.floor();
        let f = p - base;
        let (i, j) = (base.x as isize, base.y as isize);
        let top = self.texel(i, j).lerp(self.texel(i + 1, j), f.x);
        let bottom = self.texel(i, j + 1).lerp(self.texel(i + 1, j + 1), f.x);
        top.lerp(bottom, f.y)
    }
}
