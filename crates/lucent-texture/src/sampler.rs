//! Sampler presets (the lecture's "lin/const, mipmap, wrapping rules") and a
//! CPU sampler that follows the WebGPU/Vulkan sampling rules, so a CPU
//! reference samples what the GPU samples. The rules are stated on
//! [`Texture2d::sample`].

use crate::texture::Texture2d;
use glam::{Vec2, Vec4};
use wgpu_types as wgt;

/// Texel filtering, for magnification, minification and between mip levels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The texel under the coordinate: blocky, exact texel values.
    Nearest,
    /// Bilinear within a level, and linear between levels when mipmapping
    /// (trilinear).
    Linear,
}

/// What happens outside [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Wrap {
    /// The texture tiles.
    Repeat,
    /// The edge texels extend forever (`ClampToEdge`).
    Clamp,
    /// The texture tiles, every other copy mirrored, so edges always meet.
    Mirror,
}

/// `nearest` or `linear`, as a command line or a settings file says it.
impl std::str::FromStr for Filter {
    type Err = crate::TextureError;
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "nearest" => Ok(Self::Nearest),
            "linear" => Ok(Self::Linear),
            _ => Err(crate::TextureError::UnknownName { what: "filter", given: name.into(), valid: "nearest, linear" }),
        }
    }
}

/// `repeat`, `clamp` or `mirror`.
impl std::str::FromStr for Wrap {
    type Err = crate::TextureError;
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        match name {
            "repeat" => Ok(Self::Repeat),
            "clamp" => Ok(Self::Clamp),
            "mirror" => Ok(Self::Mirror),
            _ => Err(crate::TextureError::UnknownName {
                what: "wrap mode",
                given: name.into(),
                valid: "repeat, clamp, mirror",
            }),
        }
    }
}

/// A sampler preset: filter, mipmaps on or off, and wrapping on both axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct SamplerPreset {
    /// Filtering within and between levels.
    pub filter: Filter,
    /// With `false` only level 0 is read, whatever the level of detail.
    pub mipmaps: bool,
    /// Addressing outside [0, 1].
    pub wrap: Wrap,
}

impl SamplerPreset {
    /// Nearest texel, level 0 only, clamped: inspecting texels.
    pub const NEAREST_CLAMP: Self = Self::new(Filter::Nearest, false, Wrap::Clamp);
    /// Bilinear, level 0 only, clamped: wgpu's default addressing.
    pub const LINEAR_CLAMP: Self = Self::new(Filter::Linear, false, Wrap::Clamp);
    /// Trilinear and tiling: the usual preset for surface textures.
    pub const TRILINEAR_REPEAT: Self = Self::new(Filter::Linear, true, Wrap::Repeat);

    /// A preset from its three choices.
    pub const fn new(filter: Filter, mipmaps: bool, wrap: Wrap) -> Self {
        Self { filter, mipmaps, wrap }
    }

    /// Every combination, for sweeps and tests.
    pub fn all() -> impl Iterator<Item = Self> {
        [Filter::Nearest, Filter::Linear].into_iter().flat_map(|filter| {
            [false, true].into_iter().flat_map(move |mipmaps| {
                [Wrap::Repeat, Wrap::Clamp, Wrap::Mirror].map(|wrap| Self { filter, mipmaps, wrap })
            })
        })
    }

    /// A stable name such as `"linear-mips-repeat"`, used as the sampler label.
    pub fn label(&self) -> &'static str {
        const LABELS: [[[&str; 3]; 2]; 2] = [
            [
                ["nearest-nomips-repeat", "nearest-nomips-clamp", "nearest-nomips-mirror"],
                ["nearest-mips-repeat", "nearest-mips-clamp", "nearest-mips-mirror"],
            ],
            [
                ["linear-nomips-repeat", "linear-nomips-clamp", "linear-nomips-mirror"],
                ["linear-mips-repeat", "linear-mips-clamp", "linear-mips-mirror"],
            ],
        ];
        LABELS[self.filter as usize][self.mipmaps as usize][self.wrap as usize]
    }

    /// The wgpu sampler descriptor. Mipmaps off is `lod_max_clamp = 0`, which
    /// reads level 0 of a texture that has a chain; mipmaps on uses the same
    /// filter between levels as within them (nearest or trilinear).
    pub fn descriptor(&self) -> wgt::SamplerDescriptor<Option<&'static str>> {
        let address = match self.wrap {
            Wrap::Repeat => wgt::AddressMode::Repeat,
            Wrap::Clamp => wgt::AddressMode::ClampToEdge,
            Wrap::Mirror => wgt::AddressMode::MirrorRepeat,
        };
        let (filter, mipmap_filter) = match self.filter {
            Filter::Nearest => (wgt::FilterMode::Nearest, wgt::MipmapFilterMode::Nearest),
            Filter::Linear => (wgt::FilterMode::Linear, wgt::MipmapFilterMode::Linear),
        };
        wgt::SamplerDescriptor {
            label: Some(self.label()),
            address_mode_u: address,
            address_mode_v: address,
            address_mode_w: address,
            mag_filter: filter,
            min_filter: filter,
            mipmap_filter,
            lod_min_clamp: 0.0,
            lod_max_clamp: if self.mipmaps { 32.0 } else { 0.0 },
            compare: None,
            anisotropy_clamp: 1,
            border_color: None,
        }
    }
}

/// Applies the address mode to an integer texel index, as Vulkan does.
pub(crate) fn address(i: i64, n: u32, wrap: Wrap) -> u32 {
    let n = i64::from(n);
    let i = match wrap {
        Wrap::Repeat => i.rem_euclid(n),
        Wrap::Clamp => i.clamp(0, n - 1),
        Wrap::Mirror => {
            let t = i.rem_euclid(2 * n);
            if t < n { t } else { 2 * n - 1 - t }
        }
    };
    i as u32
}

/// The levels and weights an explicit level of detail reads: one level for
/// nearest mipmapping, two and a blend for linear.
pub(crate) fn levels(preset: &SamplerPreset, lod: f32, level_count: u32) -> (u32, u32, f32) {
    if !preset.mipmaps {
        return (0, 0, 0.0);
    }
    let q = (level_count - 1) as f32;
    let d = if lod.is_nan() { 0.0 } else { lod.clamp(0.0, q) };
    match preset.filter {
        Filter::Nearest => {
            let l = ((d + 0.5).ceil() - 1.0).max(0.0) as u32;
            (l, l, 0.0)
        }
        Filter::Linear => {
            let hi = d.floor() as u32;
            let lo = (hi + 1).min(level_count - 1);
            (hi, lo, d - d.floor())
        }
    }
}

/// Integer texel index pairs and the blend weight for one axis.
fn linear_axis(coord: f32, n: u32, wrap: Wrap) -> (u32, u32, f32) {
    let u = coord * n as f32 - 0.5;
    let f = u.floor();
    let i0 = f as i64; // saturating, NaN -> 0: never panics
    let frac = if (u - f).is_finite() { u - f } else { 0.0 };
    (address(i0, n, wrap), address(i0.saturating_add(1), n, wrap), frac)
}

impl Texture2d {
    /// Samples the texture at `uv` (texel (0, 0) at the top-left, `v` down)
    /// with an explicit level of detail, as WGSL's `textureSampleLevel` does,
    /// returning linear values (see [`texel`](Self::texel)).
    ///
    /// The rules are the Vulkan specification's, which WebGPU follows:
    /// texel `i` of a level `w` wide has its centre at `(i + 0.5) / w`;
    /// nearest picks `floor(u * w)`; linear blends texels `floor(u * w - 0.5)`
    /// and the next by the fraction; the address mode applies to the integer
    /// texel indices; the level of detail is clamped to the chain, then
    /// rounded (`ceil(lod + 0.5) - 1`) for nearest mipmapping or split into
    /// two levels and a fraction for linear; sRGB texels are decoded before
    /// filtering. The result matches the GPU's up to its 8-bit sub-texel and
    /// mip-fraction precision and its sRGB decoding, that is to within about
    /// 1/256 of the texel contrast.
    pub fn sample(&self, preset: &SamplerPreset, uv: Vec2, lod: f32) -> Vec4 {
        let (hi, lo, t) = levels(preset, lod, self.level_count());
        let a = self.sample_level(preset.filter, preset.wrap, uv, hi);
        if t == 0.0 { a } else { a.lerp(self.sample_level(preset.filter, preset.wrap, uv, lo), t) }
    }

    /// Bilinear sampling of one level with clamped addressing (wgpu's default).
    pub fn sample_bilinear(&self, uv: Vec2, level: u32) -> Vec4 {
        self.sample_level(Filter::Linear, Wrap::Clamp, uv, level)
    }

    /// One level, nearest or bilinear, with the given addressing.
    pub fn sample_level(&self, filter: Filter, wrap: Wrap, uv: Vec2, level: u32) -> Vec4 {
        let level = level.min(self.level_count() - 1);
        let m = &self.mips[level as usize];
        match filter {
            Filter::Nearest => {
                let x = address((uv.x * m.width as f32).floor() as i64, m.width, wrap);
                let y = address((uv.y * m.height as f32).floor() as i64, m.height, wrap);
                self.texel(level, x, y)
            }
            Filter::Linear => {
                let (x0, x1, a) = linear_axis(uv.x, m.width, wrap);
                let (y0, y1, b) = linear_axis(uv.y, m.height, wrap);
                let top = self.texel(level, x0, y0).lerp(self.texel(level, x1, y0), a);
                let bottom = self.texel(level, x0, y1).lerp(self.texel(level, x1, y1), a);
                top.lerp(bottom, b)
            }
        }
    }
}

/// A texture with the sampler it is read through, as the CPU twins of the
/// lighting models take it: `sample` reads mip level 0 (WGSL's
/// `textureSampleLevel(.., 0.0)`), `sample_grad` the level the derivatives
/// select (`textureSampleGrad`), see [`Sampled::lod`].
#[derive(Clone, Copy, Debug)]
pub struct Sampled<'a> {
    /// The texture.
    pub texture: &'a Texture2d,
    /// How it is filtered and wrapped.
    pub preset: SamplerPreset,
}

impl Sampled<'_> {
    /// The level of detail that the screen-space derivatives `dx` and `dy`
    /// of `uv` select, before the sampler clamps it: the Vulkan
    /// specification's isotropic rule, which WebGPU follows,
    ///
    /// ```text
    /// lod = log2(max(|dx * size|, |dy * size|))
    /// ```
    ///
    /// with `size` the width and height of level 0 and `|.|` the Euclidean
    /// length (the exact value; the specification lets hardware approximate
    /// it). Zero derivatives give `-inf` (level 0); [`Texture2d::sample`]
    /// clamps the result to the chain, honours the preset's mipmaps on or
    /// off, and picks the nearest level or blends two.
    pub fn lod(&self, dx: glam::DVec2, dy: glam::DVec2) -> f64 {
        let size = glam::DVec2::new(f64::from(self.texture.width()), f64::from(self.texture.height()));
        (dx * size).length().max((dy * size).length()).log2()
    }
}

impl lucent_math::TextureSampler for Sampled<'_> {
    fn sample(&self, uv: glam::DVec2) -> glam::DVec4 {
        self.texture.sample_level(self.preset.filter, self.preset.wrap, uv.as_vec2(), 0).as_dvec4()
    }

    fn dimensions(&self) -> (usize, usize) {
        (self.texture.width() as usize, self.texture.height() as usize)
    }

    fn sample_grad(&self, uv: glam::DVec2, dx: glam::DVec2, dy: glam::DVec2) -> glam::DVec4 {
        self.texture.sample(&self.preset, uv.as_vec2(), self.lod(dx, dy) as f32).as_dvec4()
    }
}
