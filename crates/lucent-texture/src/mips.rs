//! Mip chains by an exact box filter, in linear light.
//!
//! Averaging sRGB codes darkens every edge (a black/white checker would fade
//! to 128, which displays as 22% grey instead of 50%), so colour is decoded,
//! averaged and re-encoded. Normal maps are averaged as vectors and
//! renormalised, since the mean of unit vectors is shorter than one and would
//! dim the lighting of distant surfaces.
//!
//! Sizes follow WebGPU: each level is `max(1, floor(size / 2))`. An odd size
//! therefore maps 2n+1 texels onto n; each destination texel covers 2 + 1/n
//! source texels, and the filter weighs the three it touches by their exact
//! overlap, so no source texel counts more than another and the mean is kept.
//! Each level is built from the previous one before quantisation, so rounding
//! does not accumulate down the chain.

use crate::texture::{MipLevel, Role, Texture2d, encode_texel};
use glam::{Vec3, Vec4};

impl Texture2d {
    /// Replaces any levels past 0 with the full chain down to 1x1.
    ///
    /// Sizes follow WebGPU (`max(1, floor(size / 2))`). Each level is a box
    /// filter of the one above in linear light: sRGB colour is decoded,
    /// averaged and re-encoded, normal maps are averaged as vectors and
    /// renormalised, and an odd size weighs the three source texels under a
    /// destination texel by their exact overlap, so every level keeps the
    /// mean of level 0.
    pub fn with_mips(mut self) -> Self {
        let (mut w, mut h) = (self.width(), self.height());
        let mut values = self.level_linear(0);
        self.mips.truncate(1);
        while w > 1 || h > 1 {
            let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
            values = downsample(&values, w, h, nw, nh, self.role);
            let mut bytes = Vec::with_capacity(values.len() * self.format.bytes_per_texel() as usize);
            for &v in &values {
                encode_texel(self.format, self.role, v, &mut bytes);
            }
            self.mips.push(MipLevel { width: nw, height: nh, bytes });
            (w, h) = (nw, nh);
        }
        self
    }
}

/// The source texels under destination texel `i` and their weights (which sum to 1).
fn taps(src: u32, i: u32) -> [(u32, f32); 3] {
    if src == 1 {
        [(0, 1.0), (0, 0.0), (0, 0.0)]
    } else if src.is_multiple_of(2) {
        [(2 * i, 0.5), (2 * i + 1, 0.5), (2 * i, 0.0)]
    } else {
        let n = (src / 2) as f32;
        let d = src as f32;
        let fi = i as f32;
        [(2 * i, (n - fi) / d), (2 * i + 1, n / d), (2 * i + 2, (fi + 1.0) / d)]
    }
}

fn downsample(src: &[Vec4], w: u32, h: u32, nw: u32, nh: u32, role: Role) -> Vec<Vec4> {
    let mut out = Vec::with_capacity(nw as usize * nh as usize);
    for y in 0..nh {
        let ty = taps(h, y);
        for x in 0..nw {
            let tx = taps(w, x);
            let mut sum = Vec4::ZERO;
            for &(sy, wy) in &ty {
                for &(sx, wx) in &tx {
                    let weight = wx * wy;
                    if weight > 0.0 {
                        let v = src[(sy * w + sx) as usize];
                        sum += weight * if role == Role::Normal { to_vector(v) } else { v };
                    }
                }
            }
            out.push(if role == Role::Normal { renormalise(sum) } else { sum });
        }
    }
    out
}

/// A normal-map texel's [0, 1] encoding as a [-1, 1] vector (alpha kept).
fn to_vector(v: Vec4) -> Vec4 {
    (v.truncate() * 2.0 - Vec3::ONE).extend(v.w)
}

fn renormalise(v: Vec4) -> Vec4 {
    let n = crate::normal::unit_or_z(v.truncate());
    (n * 0.5 + Vec3::splat(0.5)).extend(v.w)
}

#[cfg(test)]
mod tests {
    use super::taps;

    #[test]
    fn tap_weights_cover_every_source_texel_equally() {
        for src in 1..40u32 {
            let dst = (src / 2).max(1);
            let mut coverage = vec![0.0f32; src as usize];
            for i in 0..dst {
                let t = taps(src, i);
                let total: f32 = t.iter().map(|t| t.1).sum();
                assert!((total - 1.0).abs() < 1e-6, "src {src} texel {i}: weights sum to {total}");
                for (s, w) in t {
                    coverage[s as usize] += w;
                }
            }
            let each = dst as f32 / src as f32;
            for (s, c) in coverage.iter().enumerate() {
                assert!((c - each).abs() < 1e-6, "src {src}: texel {s} counts {c}, not {each}");
            }
        }
    }
}
