//! Cube maps: six square faces in wgpu's layer order, the direction-to-texel
//! mapping the GPU uses, and a CPU sampler over it.
//!
//! The convention is documented on [`CubeMap`], where users of the crate see it.

use crate::TextureError;
use crate::sampler::{Filter, SamplerPreset, levels};
use crate::texture::{Role, TexelFormat, Texture2d, Upload, descriptor, wgpu_format};
use glam::{Vec2, Vec3, Vec4};
use wgpu_types as wgt;

/// One face of a cube map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// Layer 0.
    PosX,
    /// Layer 1.
    NegX,
    /// Layer 2.
    PosY,
    /// Layer 3.
    NegY,
    /// Layer 4.
    PosZ,
    /// Layer 5.
    NegZ,
}

impl CubeFace {
    /// Every face in layer order.
    pub const ALL: [CubeFace; 6] =
        [CubeFace::PosX, CubeFace::NegX, CubeFace::PosY, CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ];

    /// The array layer (0 to 5).
    pub const fn index(self) -> u32 {
        self as u32
    }

    /// "+X", "-X", "+Y", "-Y", "+Z" or "-Z".
    pub const fn label(self) -> &'static str {
        ["+X", "-X", "+Y", "-Y", "+Z", "-Z"][self as usize]
    }

    /// The face at a layer index, if it is one.
    pub fn from_index(i: u32) -> Option<Self> {
        Self::ALL.get(i as usize).copied()
    }

    /// The face's outward axis, and the world directions of +s (right in the
    /// face image) and +t (down): the table on [`CubeMap`].
    pub const fn basis(self) -> (Vec3, Vec3, Vec3) {
        match self {
            CubeFace::PosX => (Vec3::X, Vec3::NEG_Z, Vec3::NEG_Y),
            CubeFace::NegX => (Vec3::NEG_X, Vec3::Z, Vec3::NEG_Y),
            CubeFace::PosY => (Vec3::Y, Vec3::X, Vec3::Z),
            CubeFace::NegY => (Vec3::NEG_Y, Vec3::X, Vec3::NEG_Z),
            CubeFace::PosZ => (Vec3::Z, Vec3::X, Vec3::NEG_Y),
            CubeFace::NegZ => (Vec3::NEG_Z, Vec3::NEG_X, Vec3::NEG_Y),
        }
    }

    /// The unit direction through `uv` on this face (the inverse of
    /// [`CubeMap::direction_to_face_uv`]). `uv` outside [0, 1] extends the
    /// face's plane, reaching into the neighbouring faces.
    pub fn direction(self, uv: Vec2) -> Vec3 {
        self.plane_point(uv).normalize()
    }

    fn plane_point(self, uv: Vec2) -> Vec3 {
        let (n, right, down) = self.basis();
        n + right * (2.0 * uv.x - 1.0) + down * (2.0 * uv.y - 1.0)
    }
}

/// A cube map: six faces of one size, format, role and mip count.
///
/// # Face order and orientation
///
/// Layers are +X, -X, +Y, -Y, +Z, -Z (indices 0 to 5), as WebGPU, Vulkan,
/// D3D and OpenGL all number them. A direction `(x, y, z)` picks the face of
/// its largest-magnitude component, and then
///
/// | face | layer | `sc` | `tc` | `ma` | +s (right in the image) | +t (down in the image) |
/// |------|-------|------|------|------|-------------------------|------------------------|
/// | +X   | 0     | -z   | -y   | x    | -Z                      | -Y                     |
/// | -X   | 1     | +z   | -y   | x    | +Z                      | -Y                     |
/// | +Y   | 2     | +x   | +z   | y    | +X                      | +Z                     |
/// | -Y   | 3     | +x   | -z   | y    | +X                      | -Z                     |
/// | +Z   | 4     | +x   | -y   | z    | +X                      | -Y                     |
/// | -Z   | 5     | -x   | -y   | z    | -X                      | -Y                     |
///
/// with `s = (sc / |ma| + 1) / 2` and `t = (tc / |ma| + 1) / 2`. Texel (0, 0),
/// the first in memory, is at `s = t = 0`: the top-left of the face image, and
/// texel `(i, j)` of an `n`-texel face has its centre at
/// `((i + 0.5) / n, (j + 0.5) / n)`. This is the Vulkan specification's table
/// (section "Cube Map Face Selection"), identical to OpenGL's and D3D's.
///
/// The convention is left-handed: seen from inside the cube in lucent's
/// right-handed world, every face image appears mirrored. A mirror reflects
/// once more, so text drawn upright in a face image reads correctly in a
/// mirror-ball reflection (see [`sky_cube`](crate::sky_cube)).
///
/// # Ties
///
/// When two or three components have the same magnitude (edges and corners),
/// Vulkan recommends, and this crate implements: z wins over y and x, and y
/// wins over x. Implementations may choose other deterministic rules, so on a
/// GPU an exact edge or corner direction may land on any of the faces that
/// meet there (at the equal-position texel); only non-tie directions are
/// guaranteed to agree exactly. On the chosen face the CPU clamps the texel
/// index to the face (`min(floor(s * n), n - 1)`), so an edge direction reads
/// the chosen face's edge texel.
#[derive(Debug, Clone, PartialEq)]
pub struct CubeMap {
    pub(crate) name: String,
    pub(crate) faces: [Texture2d; 6],
}

impl CubeMap {
    /// The face and its (s, t) for a direction (of any non-zero length), by
    /// the table and tie rule on [`CubeMap`]. The zero vector and
    /// non-finite directions, for which the GPU result is undefined, give the
    /// centre of +Z.
    pub fn direction_to_face_uv(dir: Vec3) -> (CubeFace, Vec2) {
        let a = dir.abs();
        if !dir.is_finite() || a.max_element() <= 0.0 {
            return (CubeFace::PosZ, Vec2::splat(0.5));
        }
        let face = if a.z >= a.x && a.z >= a.y {
            if dir.z > 0.0 { CubeFace::PosZ } else { CubeFace::NegZ }
        } else if a.y >= a.x {
            if dir.y > 0.0 { CubeFace::PosY } else { CubeFace::NegY }
        } else if dir.x > 0.0 {
            CubeFace::PosX
        } else {
            CubeFace::NegX
        };
        let (x, y, z) = (dir.x, dir.y, dir.z);
        let (sc, tc, ma) = match face {
            CubeFace::PosX => (-z, -y, a.x),
            CubeFace::NegX => (z, -y, a.x),
            CubeFace::PosY => (x, z, a.y),
            CubeFace::NegY => (x, -z, a.y),
            CubeFace::PosZ => (x, -y, a.z),
            CubeFace::NegZ => (-x, -y, a.z),
        };
        (face, Vec2::new(0.5 * (sc / ma) + 0.5, 0.5 * (tc / ma) + 0.5))
    }

    /// The unit direction through the centre of texel (x, y) of `face` at level 0.
    pub fn texel_direction(&self, face: CubeFace, x: u32, y: u32) -> Vec3 {
        texel_direction(self.size(), face, x, y)
    }

    /// The level-0 texel a direction reads with nearest filtering.
    pub fn texel_at(&self, dir: Vec3) -> (CubeFace, u32, u32) {
        let (face, uv) = Self::direction_to_face_uv(dir);
        let (x, y) = face_texel(uv, self.size());
        (face, x, y)
    }

    /// The name used in labels and error messages.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The side of level 0, in texels.
    pub fn size(&self) -> u32 {
        self.faces[0].width()
    }
    /// How texels are stored.
    pub fn format(&self) -> TexelFormat {
        self.faces[0].format()
    }
    /// What the texels mean.
    pub fn role(&self) -> Role {
        self.faces[0].role()
    }
    /// The number of mip levels of every face.
    pub fn level_count(&self) -> u32 {
        self.faces[0].level_count()
    }
    /// One face.
    pub fn face(&self, face: CubeFace) -> &Texture2d {
        &self.faces[face as usize]
    }
    /// The faces in layer order.
    pub fn faces(&self) -> &[Texture2d; 6] {
        &self.faces
    }

    /// Gives every face its full mip chain (each face filtered on its own, as
    /// the GPU's cube mips are; see [`Texture2d::with_mips`]).
    pub fn with_mips(self) -> Self {
        let Self { name, faces } = self;
        Self { name, faces: faces.map(Texture2d::with_mips) }
    }

    /// The wgpu format (as for [`Texture2d::wgpu_format`]).
    pub fn wgpu_format(&self) -> wgt::TextureFormat {
        wgpu_format(self.format(), self.role())
    }

    /// The descriptor: a 2D texture with six layers.
    pub fn descriptor<'a>(
        &self,
        label: Option<&'a str>,
    ) -> wgt::TextureDescriptor<Option<&'a str>, &'static [wgt::TextureFormat]> {
        descriptor(label, self.size(), self.size(), 6, self.level_count(), self.wgpu_format())
    }

    /// The view descriptor that makes the six layers a cube for `texture_cube`.
    pub fn view_descriptor<'a>(&self, label: Option<&'a str>) -> wgt::TextureViewDescriptor<Option<&'a str>> {
        wgt::TextureViewDescriptor { label, dimension: Some(wgt::TextureViewDimension::Cube), ..Default::default() }
    }

    /// One upload per face and level, layer = face index.
    pub fn uploads(&self) -> Vec<Upload<'_>> {
        CubeFace::ALL.iter().flat_map(|&f| self.faces[f as usize].layer_uploads(f.index())).collect()
    }

    /// Checks the face size against the device's `max_texture_dimension_2d`,
    /// which WebGPU applies to cube faces too.
    pub fn check_limit(&self, max_texture_dimension_2d: u32) -> Result<(), TextureError> {
        if self.size() > max_texture_dimension_2d {
            return Err(TextureError::TooLarge {
                name: self.name.clone(),
                width: self.size(),
                height: self.size(),
                limit: max_texture_dimension_2d,
            });
        }
        Ok(())
    }

    /// Bilinear sample of level 0 in direction `dir`, linear values, as WGSL's
    /// `textureSampleLevel(cube, linear_sampler, dir, 0.0)`.
    pub fn sample(&self, dir: Vec3) -> Vec4 {
        self.sample_level(Filter::Linear, dir, 0)
    }

    /// Samples with a preset's filter and mipmapping at an explicit level of
    /// detail. The preset's wrapping is ignored: WebGPU cube sampling is always
    /// seamless, and so is this one (a bilinear footprint that crosses an edge
    /// reads the neighbouring face; at the eight corners, where three faces
    /// meet, the missing fourth texel is taken from one neighbour, where a
    /// GPU averages the three).
    pub fn sample_with(&self, preset: &SamplerPreset, dir: Vec3, lod: f32) -> Vec4 {
        let (hi, lo, t) = levels(preset, lod, self.level_count());
        let a = self.sample_level(preset.filter, dir, hi);
        if t == 0.0 { a } else { a.lerp(self.sample_level(preset.filter, dir, lo), t) }
    }

    /// One level, nearest or seamless bilinear.
    pub fn sample_level(&self, filter: Filter, dir: Vec3, level: u32) -> Vec4 {
        let level = level.min(self.level_count() - 1);
        let n = self.faces[0].mips[level as usize].width;
        let (face, uv) = Self::direction_to_face_uv(dir);
        match filter {
            Filter::Nearest => {
                let (x, y) = face_texel(uv, n);
                self.faces[face as usize].texel(level, x, y)
            }
            Filter::Linear => {
                let (u, v) = (uv.x * n as f32 - 0.5, uv.y * n as f32 - 0.5);
                let (i0, j0) = (u.floor() as i64, v.floor() as i64);
                let (a, b) = (u - u.floor(), v - v.floor());
                let t = |di, dj| self.seamless_texel(face, i0 + di, j0 + dj, level, n);
                let top = t(0, 0).lerp(t(1, 0), a);
                let bottom = t(0, 1).lerp(t(1, 1), a);
                top.lerp(bottom, b)
            }
        }
    }

    /// A texel of `face`, or for indices past its edge the texel of the
    /// neighbouring face that the extended face plane reaches.
    fn seamless_texel(&self, face: CubeFace, i: i64, j: i64, level: u32, n: u32) -> Vec4 {
        let inside = |k: i64| (0..i64::from(n)).contains(&k);
        if inside(i) && inside(j) {
            return self.faces[face as usize].texel(level, i as u32, j as u32);
        }
        let uv = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
        let (other, uv) = Self::direction_to_face_uv(face.plane_point(uv));
        let (x, y) = face_texel(uv, n);
        self.faces[other as usize].texel(level, x, y)
    }
}

/// The centre direction of texel (x, y) of an `n`-texel face.
pub(crate) fn texel_direction(n: u32, face: CubeFace, x: u32, y: u32) -> Vec3 {
    face.direction(Vec2::new((x as f32 + 0.5) / n as f32, (y as f32 + 0.5) / n as f32))
}

/// Nearest texel of an `n`-texel face, clamped to the face.
fn face_texel(uv: Vec2, n: u32) -> (u32, u32) {
    let k = |c: f32| ((c * n as f32).floor().max(0.0) as u32).min(n - 1);
    (k(uv.x), k(uv.y))
}
