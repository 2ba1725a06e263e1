//! Rays prepared for traversal.

use glam::{Vec3, Vec4};

/// A ray in f32, with what every box and triangle test of it reuses.
///
/// Geometry is stored in f32 (as the GPU draws it), so rays are traversed in
/// f32 too; the tracer keeps hit points, normals and shading in f64.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub(crate) origin: Vec3,
    pub(crate) dir: Vec3,
    /// `1 / dir` with zero components replaced by a huge finite value of
    /// the same sign, so that the slab test never computes `0 * inf = NaN`.
    pub(crate) inv_dir: Vec3,
    /// The watertight triangle test's axis permutation: `kz` is the
    /// dominant axis of `dir`, `kx` and `ky` the others (swapped to keep
    /// the winding when `dir[kz] < 0`). Bytes, to keep a ray small: the
    /// walks copy rays into packets and beams.
    pub(crate) k: [u8; 3],
    /// The shear that maps `dir` to +z: `(dir[kx] / dir[kz], dir[ky] / dir[kz], 1 / dir[kz])`.
    pub(crate) shear: Vec3,
    /// False for a zero or non-finite direction, which hits nothing.
    pub(crate) valid: bool,
}

/// [`Ray::axes`] by `2 kz + swapped`: kx and ky are the axes after kz,
/// swapped where `dir[kz] < 0`.
const AXES: [[u8; 3]; 6] = [[1, 2, 0], [2, 1, 0], [2, 0, 1], [0, 2, 1], [0, 1, 2], [1, 0, 2]];

impl Ray {
    /// A ray from `origin` along `dir`. A zero or non-finite `dir` (or
    /// origin) gives a ray that hits nothing, instead of NaN hits.
    ///
    /// Always inlined: the tracer makes rays straight into its arrays, and
    /// a ray returned from a call is read back in other widths than it was
    /// written, which stalls every load of it.
    #[inline(always)]
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        let valid = Self::is_valid(origin, dir);
        let inv = |d: f32| if d == 0.0 { f32::MAX.copysign(d) } else { 1.0 / d };
        let inv = Vec3::new(inv(dir.x), inv(dir.y), inv(dir.z));
        let [kx, ky, kz] = Self::axes(dir);
        // `1 / dir[kz]` is `inv[kz]`: a valid ray's dominant component is not zero.
        let shear = if valid { Vec3::new(dir[kx] / dir[kz], dir[ky] / dir[kz], inv[kz]) } else { Vec3::ZERO };
        let k = [kx as u8, ky as u8, kz as u8];
        Self { origin, dir, inv_dir: inv, k, shear, valid }
    }

    /// [`Self::new`] of up to four rays into `out` (ray `i` from
    /// `origin[i]` along `dir[i]`): [`Self::new4_columns`] of their columns.
    #[inline(always)]
    pub(crate) fn new4(origin: &[Vec3; 4], dir: &[Vec3; 4], out: &mut [Ray]) {
        let lanes = |v: &[Vec3; 4], c: usize| Vec4::new(v[0][c], v[1][c], v[2][c], v[3][c]);
        let columns = |v: &[Vec3; 4]| [lanes(v, 0), lanes(v, 1), lanes(v, 2)];
        Self::new4_columns(columns(origin), columns(dir), out);
    }

    /// [`Self::new`] of up to four rays into `out`, given as columns (lane
    /// `i` of `origin[c]` is ray `i`'s origin on axis `c`), as the tracer
    /// makes them in lanes: its six divisions a ray done four rays at a
    /// time in `Vec4`'s lanes, the same f32 divisions, so the same rays
    /// bit for bit. Written with loops into `out`, not arrays built by
    /// closures, which the compiler leaves as calls that copy rays.
    #[inline(always)]
    pub(crate) fn new4_columns(origin: [Vec4; 3], dir: [Vec4; 3], out: &mut [Ray]) {
        let ([ox, oy, oz], [dx, dy, dz]) = (origin, dir);
        // `is_valid`, `axes` and the divisions of `new`, lane by lane, with
        // the same comparisons (NaN compares false in both).
        let finite = ox.is_finite_mask() & oy.is_finite_mask() & oz.is_finite_mask();
        let finite = finite & dx.is_finite_mask() & dy.is_finite_mask() & dz.is_finite_mask();
        let valid = finite & (dx.cmpne(Vec4::ZERO) | dy.cmpne(Vec4::ZERO) | dz.cmpne(Vec4::ZERO));
        let inv = |d: Vec4| Vec4::select(d.cmpeq(Vec4::ZERO), Vec4::splat(f32::MAX).copysign(d), Vec4::ONE / d);
        let inv = [inv(dx), inv(dy), inv(dz)];
        let (ax, ay, az) = (dx.abs(), dy.abs(), dz.abs());
        let on_x = ax.cmpge(ay) & ax.cmpge(az);
        let on_y = !on_x & ay.cmpge(az);
        // kz's component, and kx's and ky's before the swap: (kz + 1) % 3, (kz + 2) % 3.
        let pick = |x: Vec4, y: Vec4, z: Vec4| Vec4::select(on_x, x, Vec4::select(on_y, y, z));
        let (den, next, last) = (pick(dx, dy, dz), pick(dy, dz, dx), pick(dz, dx, dy));
        let swap = den.cmplt(Vec4::ZERO);
        let (num_x, num_y) = (Vec4::select(swap, last, next), Vec4::select(swap, next, last));
        // `1 / den` is the inverse direction's `kz` component where the ray
        // is valid (its dominant component is not zero); an invalid ray's
        // shear is zero.
        let shear = [num_x / den, num_y / den, pick(inv[0], inv[1], inv[2])].map(|v| Vec4::select(valid, v, Vec4::ZERO));
        let (valid, on_x, on_y, swap) = (valid.bitmask(), on_x.bitmask(), on_y.bitmask(), swap.bitmask());
        // Each lane's fields as a row: transposes, not lane reads.
        let rows = |c: [Vec4; 3]| glam::Mat4::from_cols(c[0], c[1], c[2], Vec4::ZERO).transpose();
        let (origin, dir, inv, shear) = (rows(origin), rows(dir), rows(inv), rows(shear));
        for (i, ray) in out.iter_mut().enumerate().take(4) {
            // kz is 0 on x, 1 on y (the two are exclusive), else 2; the
            // permutation `axes` makes of it, by table.
            let kz = 2 - 2 * (on_x >> i & 1) - (on_y >> i & 1);
            *ray = Self {
                origin: origin.col(i).truncate(),
                dir: dir.col(i).truncate(),
                inv_dir: inv.col(i).truncate(),
                k: AXES[(2 * kz + (swap >> i & 1)) as usize],
                shear: shear.col(i).truncate(),
                valid: valid >> i & 1 == 1,
            };
        }
    }

    #[inline(always)]
    fn is_valid(origin: Vec3, dir: Vec3) -> bool {
        origin.is_finite() && dir.is_finite() && dir != Vec3::ZERO
    }

    /// The watertight test's axes `[kx, ky, kz]` for `dir` (see [`Self::k`]).
    #[inline(always)]
    fn axes(dir: Vec3) -> [usize; 3] {
        let a = dir.abs();
        let kz = if a.x >= a.y && a.x >= a.z {
            0
        } else if a.y >= a.z {
            1
        } else {
            2
        };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        [kx, ky, kz]
    }

    /// This ray moved to start at `origin`: what `Ray::new(origin, dir)`
    /// gives for this ray's `dir`, without its divisions again (a
    /// directional light's shadow rays share one direction). `self` must
    /// have a finite origin, so that its validity is its direction's.
    #[inline(always)]
    pub(crate) fn moved_to(&self, origin: Vec3) -> Ray {
        let valid = self.valid && origin.is_finite();
        Ray { origin, shear: if valid { self.shear } else { Vec3::ZERO }, valid, ..*self }
    }

    /// Where the ray starts.
    pub fn origin(&self) -> Vec3 {
        self.origin
    }

    /// Its direction; need not be unit length, and hit distances are
    /// measured in units of it. Read-only because the traversal data is
    /// derived from it.
    pub fn dir(&self) -> Vec3 {
        self.dir
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Rng;

    /// Every field's bits, to compare two rays exactly (NaN included).
    fn bits(r: &Ray) -> ([u32; 12], [u8; 3], bool) {
        let v = [r.origin, r.dir, r.inv_dir, r.shear].map(|v| v.to_array().map(f32::to_bits));
        (v.concat().try_into().expect("twelve floats"), r.k, r.valid)
    }

    /// `Ray::new4` makes `Ray::new`'s rays bit for bit: random directions,
    /// and the awkward ones (zero, negative zero and tied components, a
    /// zero, infinite or NaN direction, an infinite origin), in every lane
    /// and for batches shorter than four.
    #[test]
    fn four_rays_at_a_time_are_one_at_a_time_bit_for_bit() {
        let mut rng = Rng::new(4);
        let mut c = || (rng.next_f64() * 4.0 - 2.0) as f32;
        let mut dirs: Vec<Vec3> = (0..400).map(|_| Vec3::new(c(), c(), c())).collect();
        let odd = [
            Vec3::ZERO,
            Vec3::new(-0.0, 0.0, -1.0),
            Vec3::new(0.5, -0.5, 0.5),
            Vec3::new(-0.5, 0.5, -0.5),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(0.0, -2.0, 2.0),
            Vec3::new(f32::INFINITY, 0.0, 1.0),
            Vec3::new(f32::NAN, 1.0, 0.0),
            Vec3::new(1e-30, -1e-38, 0.0),
            Vec3::new(3.0, -3.0, -3.0),
        ];
        dirs.extend(odd.iter().chain(odd.iter().rev()));
        let origins: Vec<Vec3> = (0..dirs.len())
            .map(|i| if i % 37 == 5 { Vec3::new(f32::INFINITY, 0.0, 0.0) } else { Vec3::new(c(), c(), c()) })
            .collect();
        let none = Ray::new(Vec3::ZERO, Vec3::ZERO);
        for start in (0..dirs.len()).step_by(4) {
            let at = |i: usize| (start + i).min(dirs.len() - 1);
            let (o, d): ([Vec3; 4], [Vec3; 4]) =
                (std::array::from_fn(|i| origins[at(i)]), std::array::from_fn(|i| dirs[at(i)]));
            for len in [4, 3, 1] {
                let mut out = [none; 4];
                Ray::new4(&o, &d, &mut out[..len]);
                for i in 0..len {
                    assert_eq!(bits(&out[i]), bits(&Ray::new(o[i], d[i])), "ray {i} from {} of {:?}", o[i], d[i]);
                }
            }
        }
    }
}
