//! [`CubeMap`] as the lighting models' [`lucent_math::CubeSampler`].

use crate::cube::{CubeFace, CubeMap};
use glam::{DVec3, DVec4, Vec2, Vec4};

/// The environment-mapped models (`lucent_light::mirror`, `glass`,
/// `dispersion`, `skybox`) read a cube map through this on the CPU: level 0,
/// seamless bilinear, what their WGSL twins read with
/// `textureSampleLevel(cube, linear_sampler, dir, 0.0)` from the cube
/// uploaded by `lucent_gpu::GpuTexture::from_cube`. The direction is rounded
/// to f32 first, as the GPU is given it.
///
/// It is [`CubeMap::sample`] except at the eight cube corners: where the
/// bilinear footprint reaches past two edges of a face at once, the fourth
/// texel (which no face holds) is the average of the other three, the
/// corner texels of the three faces that meet there, as the Vulkan
/// specification's cube-map edge handling has it and GPUs do.
/// ([`CubeMap::sample`] takes it from one neighbour; the two differ by a
/// fraction of the step between neighbouring texels, within a texel of a
/// corner.) A zero or non-finite direction reads the centre of +Z (see
/// [`CubeMap::direction_to_face_uv`]); the models never pass one.
impl lucent_math::CubeSampler for CubeMap {
    fn sample_dir(&self, dir: DVec3) -> DVec4 {
        let n = self.size();
        let (face, uv) = CubeMap::direction_to_face_uv(dir.as_vec3());
        let (u, v) = (uv.x * n as f32 - 0.5, uv.y * n as f32 - 0.5);
        let (i0, j0) = (u.floor() as i64, v.floor() as i64);
        let (a, b) = (u - u.floor(), v - v.floor());
        let inside = |k: i64| (0..i64::from(n)).contains(&k);
        let mut t = [[Vec4::ZERO; 2]; 2];
        for (dj, row) in t.iter_mut().enumerate() {
            for (di, texel) in row.iter_mut().enumerate() {
                let (i, j) = (i0 + di as i64, j0 + dj as i64);
                if inside(i) || inside(j) {
                    *texel = seamless_texel(self, face, i, j, n);
                }
            }
        }
        // The corner texel, if the footprint has one: the mean of the other three.
        for (dj, di) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            if !inside(i0 + di as i64) && !inside(j0 + dj as i64) {
                t[dj][di] = (t[dj][1 - di] + t[1 - dj][di] + t[1 - dj][1 - di]) / 3.0;
            }
        }
        let top = t[0][0].lerp(t[0][1], a);
        let bottom = t[1][0].lerp(t[1][1], a);
        top.lerp(bottom, b).as_dvec4()
    }
}

/// Texel (i, j) of `face` at level 0, or, one row or column past an edge,
/// the texel of the neighbouring face that the extended face plane reaches.
fn seamless_texel(cube: &CubeMap, face: CubeFace, i: i64, j: i64, n: u32) -> Vec4 {
    let inside = |k: i64| (0..i64::from(n)).contains(&k);
    if inside(i) && inside(j) {
        return cube.face(face).texel(0, i as u32, j as u32);
    }
    let uv = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
    let (other, uv) = CubeMap::direction_to_face_uv(face.direction(uv));
    let k = |c: f32| ((c * n as f32).floor().max(0.0) as u32).min(n - 1);
    cube.face(other).texel(0, k(uv.x), k(uv.y))
}

#[cfg(test)]
mod tests {
    use crate::{Role, TexelFormat};
    use glam::DVec3;
    use lucent_math::CubeSampler;

    #[test]
    fn the_cube_sampler_is_the_bilinear_level_zero_sample() {
        let cube = crate::CubeMap::from_direction_fn("smooth", 8, TexelFormat::Rgba16Float, Role::Data, |d| {
            (d * 0.5 + 0.5).extend(1.0)
        })
        .unwrap();
        for d in [DVec3::new(0.3, -0.7, 0.2), DVec3::X, DVec3::new(-1.0, 1.0, 1.0)] {
            let a = cube.sample_dir(d);
            if d.abs().max_element() * 0.9 > d.abs().min_element() {
                // Away from the corners, CubeMap::sample itself.
                assert_eq!(a.as_vec4(), cube.sample(d.as_vec3()));
            }
            assert!((a.truncate() - (d.normalize() * 0.5 + 0.5)).abs().max_element() < 0.06, "{d}: {a}");
        }
        assert_eq!(cube.sample_dir(DVec3::ZERO).as_vec4(), cube.sample(glam::Vec3::Z));
    }
}
