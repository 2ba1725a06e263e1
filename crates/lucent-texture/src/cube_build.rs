//! Cube maps from six face images, a horizontal cross or an equirectangular
//! panorama.
//!
//! The layouts are documented on the constructors that read them.

use crate::cube::{CubeFace, CubeMap, texel_direction};
use crate::sampler::{Wrap, address};
use crate::texture::{MipLevel, Role, TexelFormat, Texture2d};
use crate::{TextureError, TextureLimits, load};
use glam::{Vec2, Vec3, Vec4};
use std::f32::consts::PI;
use std::path::Path;

/// The cross cell (column, row) of each face, in layer order.
const CROSS_CELLS: [(u32, u32); 6] = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];

impl CubeMap {
    /// A cube from six faces in layer order (+X, -X, +Y, -Y, +Z, -Z). Only
    /// level 0 of each is kept; call [`with_mips`](Self::with_mips) for a chain.
    pub fn from_faces(name: impl Into<String>, faces: [Texture2d; 6]) -> Result<Self, TextureError> {
        let first = &faces[0];
        let expected = first.width();
        for (face, tex) in CubeFace::ALL.iter().zip(&faces) {
            let size = (tex.width(), tex.height());
            let (label, name) = (face.label(), tex.name().to_owned());
            if size.0 != size.1 {
                return Err(TextureError::CubeFaceNotSquare { face: label, name, size });
            }
            if size.0 != expected {
                return Err(TextureError::CubeFaceSize { face: label, name, size, expected });
            }
            if (tex.format(), tex.role()) != (first.format(), first.role()) {
                return Err(TextureError::CubeFaceFormat {
                    face: label,
                    name,
                    found: tex.kind(),
                    expected: first.kind(),
                });
            }
        }
        let faces = faces.map(|mut t| {
            t.mips.truncate(1);
            t
        });
        Ok(Self { name: name.into(), faces })
    }

    /// A cube from a horizontal cross: a 4:3 image of 4x3 square cells, the
    /// faces copied unrotated from these cells:
    ///
    /// ```text
    ///         +----+
    ///         | +Y |
    ///    +----+----+----+----+
    ///    | -X | +Z | +X | -Z |
    ///    +----+----+----+----+
    ///         | -Y |
    ///         +----+
    /// ```
    ///
    /// This is the layout in which every edge shared by two cells is the same
    /// edge of the cube under the face table (the right edge of -X is the left
    /// edge of +Z, the top of +Z the bottom of +Y, and so on), so the cross is a
    /// continuous unfolding; crosses written by CubeMapGen, cmft and most HDR
    /// tools in the OpenGL/D3D convention load as they are. Any other
    /// proportions are a [`TextureError::CrossProportions`], never a guess.
    pub fn from_horizontal_cross(image: &Texture2d) -> Result<Self, TextureError> {
        let (w, h) = (image.width(), image.height());
        if w % 4 != 0 || u64::from(w) * 3 != u64::from(h) * 4 {
            return Err(TextureError::CrossProportions { name: image.name().to_owned(), size: (w, h) });
        }
        let n = w / 4;
        let faces = CubeFace::ALL.map(|f| {
            let (col, row) = CROSS_CELLS[f as usize];
            crop(image, col * n, row * n, n, format!("{} {}", image.name(), f.label()))
        });
        Self::from_faces(image.name(), faces)
    }

    /// A cube resampled from an equirectangular panorama, `face_size` texels
    /// a side, in linear light.
    ///
    /// The panorama is 2:1 (within 1%), column `u` the longitude
    /// `atan2(x, -z) / 2pi + 0.5` and row `v` the polar angle `acos(y) / pi`
    /// (see [`equirect_uv`]): the image centre looks along -Z (lucent's
    /// default view direction), +X is three quarters of the way across and +Y
    /// is the top row, so a viewer inside the cube sees the panorama the right
    /// way round.
    ///
    /// A panorama much larger than the faces is first box-filtered down its
    /// mip chain until at most 4 of its texels (at the equator) fall across a
    /// face texel; each face texel then averages a grid of bilinear samples
    /// at least as fine as those texels, so fine detail averages out instead
    /// of aliasing. Towards the poles, where longitudes crowd together, the
    /// footprint is undersampled in longitude, as with any fixed-level
    /// resampling.
    pub fn from_equirect(image: &Texture2d, face_size: u32) -> Result<Self, TextureError> {
        let (w, h) = (image.width(), image.height());
        if h == 0 || (w as f32 / h as f32 - 2.0).abs() > 0.01 {
            return Err(TextureError::EquirectProportions { name: image.name().to_owned(), size: (w, h) });
        }
        // Six faces of face_size squared: refused over the limits before
        // any face is allocated (and 4 * face_size cannot overflow below them).
        let six = face_size.saturating_mul(6);
        TextureLimits::default().check(&format!("{} as a cube map", image.name()), face_size, six)?;
        let ratio = w as f32 / (4 * face_size.max(1)) as f32; // panorama texels per face texel
        let level = if ratio > 4.0 { (ratio / 4.0).log2().ceil() as u32 } else { 0 };
        let filtered;
        let (source, level) = if level > 0 {
            filtered = image.clone().with_mips();
            let level = level.min(filtered.level_count() - 1);
            (&filtered, level)
        } else {
            (image, 0)
        };
        let ss = ((ratio / (1u32 << level) as f32).ceil() as u32).clamp(1, 4);
        Self::from_fn(image.name(), face_size, image.format(), image.role(), |face, x, y| {
            let mut sum = Vec4::ZERO;
            for sy in 0..ss {
                for sx in 0..ss {
                    let uv = Vec2::new(
                        (x as f32 + (sx as f32 + 0.5) / ss as f32) / face_size as f32,
                        (y as f32 + (sy as f32 + 0.5) / ss as f32) / face_size as f32,
                    );
                    sum += sample_equirect(source, level, face.direction(uv));
                }
            }
            sum / (ss * ss) as f32
        })
    }

    /// A cube whose texel (x, y) of each face is `f(face, x, y)`, a linear
    /// value (see [`Texture2d::from_fn`]); [`texel_direction`](Self::texel_direction)
    /// gives the direction of each texel.
    pub fn from_fn(
        name: impl Into<String>,
        size: u32,
        format: TexelFormat,
        role: Role,
        mut f: impl FnMut(CubeFace, u32, u32) -> Vec4,
    ) -> Result<Self, TextureError> {
        let name = name.into();
        if size == 0 {
            return Err(TextureError::EmptyImage { name });
        }
        let mut faces = Vec::with_capacity(6);
        for face in CubeFace::ALL {
            faces.push(Texture2d::from_fn(format!("{name} {}", face.label()), size, size, format, role, |x, y| {
                f(face, x, y)
            })?);
        }
        let faces: [Texture2d; 6] = faces.try_into().unwrap_or_else(|_| unreachable!("six faces were pushed"));
        Ok(Self { name, faces })
    }

    /// A cube from a function of direction: each texel is `f` at its centre direction.
    pub fn from_direction_fn(
        name: impl Into<String>,
        size: u32,
        format: TexelFormat,
        role: Role,
        mut f: impl FnMut(Vec3) -> Vec4,
    ) -> Result<Self, TextureError> {
        Self::from_fn(name, size, format, role, |face, x, y| f(texel_direction(size, face, x, y)))
    }
}

/// The panorama coordinates of a direction, as [`CubeMap::from_equirect`] reads them.
pub fn equirect_uv(dir: Vec3) -> Vec2 {
    let d = dir.try_normalize().unwrap_or(Vec3::NEG_Z);
    Vec2::new(d.x.atan2(-d.z) / (2.0 * PI) + 0.5, d.y.clamp(-1.0, 1.0).acos() / PI)
}

/// The unit direction at panorama coordinates `uv`, the inverse of [`equirect_uv`].
pub fn equirect_direction(uv: Vec2) -> Vec3 {
    let (phi, theta) = ((uv.x - 0.5) * 2.0 * PI, uv.y * PI);
    Vec3::new(theta.sin() * phi.sin(), theta.cos(), -theta.sin() * phi.cos())
}

/// Bilinear in the panorama, tiling across the 0/360 degree seam and clamped
/// at the poles.
fn sample_equirect(image: &Texture2d, level: u32, dir: Vec3) -> Vec4 {
    let uv = equirect_uv(dir);
    let m = &image.mips()[level as usize];
    let (w, h) = (m.width(), m.height());
    let (u, v) = (uv.x * w as f32 - 0.5, uv.y * h as f32 - 0.5);
    let (i0, j0) = (u.floor() as i64, v.floor() as i64);
    let (a, b) = (u - u.floor(), v - v.floor());
    let t = |di: i64, dj: i64| image.texel(level, address(i0 + di, w, Wrap::Repeat), address(j0 + dj, h, Wrap::Clamp));
    t(0, 0).lerp(t(1, 0), a).lerp(t(0, 1).lerp(t(1, 1), a), b)
}

/// An `n`x`n` block of level 0, bytes copied as they are.
fn crop(image: &Texture2d, x0: u32, y0: u32, n: u32, name: String) -> Texture2d {
    let bpt = image.format().bytes_per_texel() as usize;
    let src = &image.mips()[0];
    let row = src.width() as usize * bpt;
    let mut bytes = Vec::with_capacity(n as usize * n as usize * bpt);
    for y in y0..y0 + n {
        let start = y as usize * row + x0 as usize * bpt;
        bytes.extend_from_slice(&src.bytes()[start..start + n as usize * bpt]);
    }
    Texture2d { name, format: image.format(), role: image.role(), mips: vec![MipLevel { width: n, height: n, bytes }] }
}

/// Loads six face files in layer order (+X, -X, +Y, -Y, +Z, -Z).
pub fn load_cube_faces<P: AsRef<Path>>(paths: [P; 6], role: Role) -> Result<CubeMap, TextureError> {
    let mut faces = Vec::with_capacity(6);
    for p in &paths {
        faces.push(load(p, role)?);
    }
    let name = paths[0].as_ref().display().to_string();
    let faces: [Texture2d; 6] = faces.try_into().unwrap_or_else(|_| unreachable!("six faces were loaded"));
    CubeMap::from_faces(name, faces)
}

/// Loads a horizontal-cross image (see [`CubeMap::from_horizontal_cross`] for the layout).
pub fn load_cube_cross(path: impl AsRef<Path>, role: Role) -> Result<CubeMap, TextureError> {
    CubeMap::from_horizontal_cross(&load(path, role)?)
}

/// Loads an equirectangular panorama and resamples it to a cube.
pub fn load_equirect(path: impl AsRef<Path>, role: Role, face_size: u32) -> Result<CubeMap, TextureError> {
    CubeMap::from_equirect(&load(path, role)?, face_size)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equirect_mapping_round_trips() {
        for j in 1..16 {
            for i in 0..32 {
                let uv = Vec2::new((i as f32 + 0.5) / 32.0, (j as f32) / 16.0);
                let back = equirect_uv(equirect_direction(uv));
                assert!((back - uv).length() < 1e-4, "{uv} -> {back}");
            }
        }
        assert!((equirect_uv(Vec3::NEG_Z) - Vec2::new(0.5, 0.5)).length() < 1e-6);
        assert!((equirect_uv(Vec3::X) - Vec2::new(0.75, 0.5)).length() < 1e-6);
        assert!(equirect_uv(Vec3::Y).y.abs() < 1e-6);
    }
}
