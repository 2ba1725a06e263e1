//! Rays prepared for traversal.

use crate::bvh::{Lanes, Mask as _};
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
pub(crate) const AXES: [[u8; 3]; 6] = [[1, 2, 0], [2, 1, 0], [2, 0, 1], [0, 2, 1], [0, 1, 2], [1, 0, 2]];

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

    /// What the triangle test reads of this ray.
    #[inline(always)]
    pub(crate) fn probe(&self) -> Probe {
        Probe { origin: self.origin, shear: self.shear, k: self.k }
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

/// Four rows as columns: a matrix's transpose, shuffles (not twelve
/// inserts). A function, not a closure: the eight-lane walks call it, and
/// a closure may be compiled apart from them, without AVX.
#[inline(always)]
pub(crate) fn columns([a, b, c, d]: [Vec3; 4]) -> [Vec4; 3] {
    let m = glam::Mat4::from_cols(a.extend(0.0), b.extend(0.0), c.extend(0.0), d.extend(0.0)).transpose();
    [m.x_axis, m.y_axis, m.z_axis]
}

/// What the watertight triangle test reads of a ray: its origin, shear and
/// axis permutation (see [`Ray`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Probe {
    pub(crate) origin: Vec3,
    pub(crate) shear: Vec3,
    pub(crate) k: [u8; 3],
}

/// Four rays side by side, a column a field: what the tracer makes in
/// lanes and the beam walks load ([`crate::bvh::Bvh::intersect_fours`]),
/// with no row of [`Ray`] written between. Each lane holds what
/// [`Ray::new`] gives, bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct Rays4 {
    pub(crate) origin: [Vec4; 3],
    pub(crate) dir: [Vec4; 3],
    pub(crate) inv_dir: [Vec4; 3],
    pub(crate) shear: [Vec4; 3],
    /// The triangle test's permutations as lane masks: bit `i` of `kz_x`
    /// set where ray `i`'s dominant axis is x, of `kz_y` where it is y
    /// (neither: z), of `swap` where kx and ky are swapped ([`Ray::k`]).
    /// Masks, not four permutations: making them is three movemasks, and
    /// whether a packet's rays share one is a comparison of masks.
    pub(crate) kz_x: u32,
    pub(crate) kz_y: u32,
    pub(crate) swap: u32,
    /// Bit `i` set where ray `i` is valid.
    pub(crate) valid: u32,
}

/// [`Ray::k`] of a ray whose dominant axis is x (`on_x`) or y (`on_y`, not
/// both) or z (neither), its other two swapped where `swap`.
#[inline(always)]
pub(crate) fn axes_of(on_x: bool, on_y: bool, swap: bool) -> [u8; 3] {
    AXES[axes_index(on_x, on_y, swap)]
}

/// Where [`axes_of`]'s permutation lies in [`AXES`].
#[inline(always)]
pub(crate) fn axes_index(on_x: bool, on_y: bool, swap: bool) -> usize {
    // kz is 0 on x, 1 on y, else 2; the permutation `axes` makes of it, by table.
    let kz = 2 - 2 * usize::from(on_x) - usize::from(on_y);
    2 * kz + usize::from(swap)
}

/// `x` where the lane's dominant axis is x (`on_x`), `y` where it is y, else `z`.
#[inline(always)]
fn pick<L: Lanes>(on_x: L::Mask, on_y: L::Mask, x: L, y: L, z: L) -> L {
    L::select(on_x, x, L::select(on_y, y, z))
}

/// Lanes `4 j..4 j + 4` of each of three columns.
#[inline(always)]
fn fours_of<L: Lanes>(c: &[L; 3], j: usize) -> [Vec4; 3] {
    [c[0].four(j), c[1].four(j), c[2].four(j)]
}

impl Rays4 {
    /// Four rays that hit nothing.
    pub const NONE: Rays4 = Rays4 {
        origin: [Vec4::ZERO; 3],
        dir: [Vec4::ZERO; 3],
        inv_dir: [Vec4::splat(f32::MAX); 3],
        shear: [Vec4::ZERO; 3],
        kz_x: 0b1111,
        kz_y: 0,
        swap: 0,
        valid: 0,
    };

    /// [`Ray::new`] of four rays given as columns (lane `i` of `origin[c]`
    /// is ray `i`'s origin on axis `c`): its six divisions a ray done four
    /// rays at a time in `Vec4`'s lanes, the same f32 divisions and
    /// comparisons (NaN compares false in both), so the same rays.
    #[inline(always)]
    pub fn new(origin: [Vec4; 3], dir: [Vec4; 3]) -> Self {
        let mut out = [Self::NONE];
        Self::made::<Vec4>((), origin, dir, &mut out);
        out[0]
    }

    /// [`Rays4::new`] of `L::N` rays at once, into `out[..L::N / 4]`: at
    /// eight lanes, two fours in one pass of AVX (the same operations a
    /// lane, so the same rays).
    #[inline(always)]
    pub(crate) fn made<L: Lanes>(t: L::Token, origin: [L; 3], dir: [L; 3], out: &mut [Rays4]) {
        // No closures: at eight lanes one would be compiled without AVX.
        let ([ox, oy, oz], [dx, dy, dz]) = (origin, dir);
        let (zero, one, max) = (L::splat(t, 0.0), L::splat(t, 1.0), L::splat(t, f32::MAX));
        let finite = ox.finite() & oy.finite() & oz.finite() & dx.finite() & dy.finite() & dz.finite();
        // `!=` is `!(==)`, NaN included (and `finite` leaves NaN out anyway).
        let valid = finite & !(dx.cmpeq(zero) & dy.cmpeq(zero) & dz.cmpeq(zero));
        let inv = [
            L::select(dx.cmpeq(zero), max.copysign(dx), one / dx),
            L::select(dy.cmpeq(zero), max.copysign(dy), one / dy),
            L::select(dz.cmpeq(zero), max.copysign(dz), one / dz),
        ];
        let (ax, ay, az) = (dx.abs(), dy.abs(), dz.abs());
        let on_x = ax.cmpge(ay) & ax.cmpge(az);
        let on_y = !on_x & ay.cmpge(az);
        // kz's component, and kx's and ky's before the swap: (kz + 1) % 3, (kz + 2) % 3.
        let (den, next, last) =
            (pick(on_x, on_y, dx, dy, dz), pick(on_x, on_y, dy, dz, dx), pick(on_x, on_y, dz, dx, dy));
        let swap = den.cmplt(zero);
        let (num_x, num_y) = (L::select(swap, last, next), L::select(swap, next, last));
        // `1 / den` is the inverse direction's `kz` component where the ray
        // is valid (its dominant component is not zero); an invalid ray's
        // shear is zero.
        let shear = [
            L::select(valid, num_x / den, zero),
            L::select(valid, num_y / den, zero),
            L::select(valid, pick(on_x, on_y, inv[0], inv[1], inv[2]), zero),
        ];
        let masks = [on_x.bitmask(), on_y.bitmask(), swap.bitmask(), valid.bitmask()];
        for (j, four) in out.iter_mut().enumerate().take(L::N / 4) {
            let bits = |m: u32| m >> (4 * j) & 0b1111;
            *four = Self {
                origin: fours_of(&origin, j),
                dir: fours_of(&dir, j),
                inv_dir: fours_of(&inv, j),
                shear: fours_of(&shear, j),
                kz_x: bits(masks[0]),
                kz_y: bits(masks[1]),
                swap: bits(masks[2]),
                valid: bits(masks[3]),
            };
        }
    }

    /// Up to four rays side by side; lanes past them hit nothing.
    #[inline(always)]
    pub fn of(rays: &[Ray]) -> Self {
        let [a, b, c, d] = match rays {
            [a, b, c, d, ..] => [a, b, c, d],
            _ => {
                let mut out = Self::NONE;
                for (i, r) in rays.iter().enumerate() {
                    out.set(i, r);
                }
                return out;
            }
        };
        let mut masks = [0; 3];
        let mut valid = 0;
        for (i, r) in [a, b, c, d].into_iter().enumerate() {
            for (mask, on) in masks.iter_mut().zip(Self::masks(r.k)) {
                *mask |= u32::from(on) << i;
            }
            valid |= u32::from(r.valid) << i;
        }
        let [kz_x, kz_y, swap] = masks;
        Self {
            origin: columns([a.origin, b.origin, c.origin, d.origin]),
            dir: columns([a.dir, b.dir, c.dir, d.dir]),
            inv_dir: columns([a.inv_dir, b.inv_dir, c.inv_dir, d.inv_dir]),
            shear: columns([a.shear, b.shear, c.shear, d.shear]),
            kz_x,
            kz_y,
            swap,
            valid,
        }
    }

    /// `parallel` moved to start at each of four origins (columns), as
    /// [`Ray::moved_to`] moves it: a directional light's shadow rays.
    #[inline(always)]
    pub(crate) fn moved(parallel: &Ray, origin: [Vec4; 3]) -> Self {
        let splat = |v: Vec3| [Vec4::splat(v.x), Vec4::splat(v.y), Vec4::splat(v.z)];
        let finite = origin[0].is_finite_mask() & origin[1].is_finite_mask() & origin[2].is_finite_mask();
        let valid = if parallel.valid { finite.bitmask() } else { 0 };
        let shear =
            splat(parallel.shear).map(|v| Vec4::select(finite & glam::BVec4A::splat(parallel.valid), v, Vec4::ZERO));
        let [kz_x, kz_y, swap] = Self::masks(parallel.k).map(|on| if on { 0b1111 } else { 0 });
        Self { origin, dir: splat(parallel.dir), inv_dir: splat(parallel.inv_dir), shear, kz_x, kz_y, swap, valid }
    }

    /// Whether a ray of permutation `k` is dominant in x, in y, and swapped:
    /// what [`axes_of`] makes `k` of.
    #[inline(always)]
    pub(crate) fn masks(k: [u8; 3]) -> [bool; 3] {
        let kz = k[2];
        [kz == 0, kz == 1, k[0] != (kz + 1) % 3]
    }

    /// Ray `i`'s permutation ([`Ray::k`]).
    #[inline(always)]
    pub(crate) fn k(&self, i: usize) -> [u8; 3] {
        axes_of(self.kz_x >> i & 1 == 1, self.kz_y >> i & 1 == 1, self.swap >> i & 1 == 1)
    }

    /// Lane `i` as a ray.
    #[inline(always)]
    pub fn ray(&self, i: usize) -> Ray {
        let lane = |c: &[Vec4; 3]| Vec3::new(c[0].as_ref()[i], c[1].as_ref()[i], c[2].as_ref()[i]);
        Ray {
            origin: lane(&self.origin),
            dir: lane(&self.dir),
            inv_dir: lane(&self.inv_dir),
            k: self.k(i),
            shear: lane(&self.shear),
            valid: self.valid >> i & 1 == 1,
        }
    }

    /// Lane `i` as the triangle test reads it.
    #[inline(always)]
    pub(crate) fn probe(&self, i: usize) -> Probe {
        // Loads of the lane where it lies, not a vector stored to be read.
        let lane = |c: &[Vec4; 3]| Vec3::new(c[0].as_ref()[i], c[1].as_ref()[i], c[2].as_ref()[i]);
        Probe { origin: lane(&self.origin), shear: lane(&self.shear), k: self.k(i) }
    }

    /// Makes lane `i` the ray `r`.
    #[inline(always)]
    pub(crate) fn set(&mut self, i: usize, r: &Ray) {
        let put = |c: &mut [Vec4; 3], v: Vec3| {
            for (axis, col) in c.iter_mut().enumerate() {
                col[i] = v.to_array()[axis];
            }
        };
        put(&mut self.origin, r.origin);
        put(&mut self.dir, r.dir);
        put(&mut self.inv_dir, r.inv_dir);
        put(&mut self.shear, r.shear);
        let bit = |mask: &mut u32, on: bool| *mask = *mask & !(1 << i) | u32::from(on) << i;
        let [on_x, on_y, swap] = Self::masks(r.k);
        bit(&mut self.kz_x, on_x);
        bit(&mut self.kz_y, on_y);
        bit(&mut self.swap, swap);
        bit(&mut self.valid, r.valid);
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

    /// The awkward directions: zero, negative zero and tied components, a
    /// zero, infinite or NaN direction.
    const ODD: [Vec3; 10] = [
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

    /// Random origins and directions with the awkward ones, and an infinite
    /// origin now and then, in groups of four.
    fn fours() -> Vec<([Vec3; 4], [Vec3; 4])> {
        let mut rng = Rng::new(4);
        let mut c = || (rng.next_f64() * 4.0 - 2.0) as f32;
        let mut dirs: Vec<Vec3> = (0..400).map(|_| Vec3::new(c(), c(), c())).collect();
        dirs.extend(ODD.iter().chain(ODD.iter().rev()));
        let origins: Vec<Vec3> = (0..dirs.len())
            .map(|i| if i % 37 == 5 { Vec3::new(f32::INFINITY, 0.0, 0.0) } else { Vec3::new(c(), c(), c()) })
            .collect();
        (0..dirs.len())
            .step_by(4)
            .map(|start| {
                let at = |i: usize| (start + i).min(dirs.len() - 1);
                (std::array::from_fn(|i| origins[at(i)]), std::array::from_fn(|i| dirs[at(i)]))
            })
            .collect()
    }

    fn columns(v: &[Vec3; 4]) -> [Vec4; 3] {
        [0, 1, 2].map(|c| Vec4::new(v[0][c], v[1][c], v[2][c], v[3][c]))
    }

    /// `Rays4::new` makes `Ray::new`'s rays bit for bit, in every lane, and
    /// `Rays4::of` and `set` keep them so.
    #[test]
    fn four_rays_at_a_time_are_one_at_a_time_bit_for_bit() {
        for (o, d) in fours() {
            let four = Rays4::new(columns(&o), columns(&d));
            let rays: [Ray; 4] = std::array::from_fn(|i| Ray::new(o[i], d[i]));
            for (i, ray) in rays.iter().enumerate() {
                assert_eq!(bits(&four.ray(i)), bits(ray), "ray {i} from {} of {:?}", o[i], d[i]);
            }
            for len in [4, 3, 1] {
                let of = Rays4::of(&rays[..len]);
                let none = Ray::new(Vec3::ZERO, Vec3::ZERO);
                for (i, ray) in rays.iter().enumerate() {
                    let want = if i < len { *ray } else { none };
                    assert_eq!(bits(&of.ray(i)), bits(&want), "lane {i} of {len} rays");
                }
            }
        }
    }

    /// `Rays4::made` at eight lanes (AVX, where the CPU has it) makes two
    /// fours as `Rays4::new` makes each, bit for bit, masks included.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn eight_rays_made_at_once_are_two_fours() {
        let Some(v3) = pulp::x86::V3::try_new() else {
            eprintln!("no AVX2 on this CPU: rays are made four at a time (tested above)");
            return;
        };
        let fours = fours();
        for pair in fours.chunks_exact(2) {
            let [(o0, d0), (o1, d1)] = [pair[0], pair[1]];
            let want = [Rays4::new(columns(&o0), columns(&d0)), Rays4::new(columns(&o1), columns(&d1))];
            let got =
                v3.vectorize(MadeInEight { v3, o: [columns(&o0), columns(&o1)], d: [columns(&d0), columns(&d1)] });
            for (j, (got, want)) in got.iter().zip(&want).enumerate() {
                let masks = |r: &Rays4| [r.kz_x, r.kz_y, r.swap, r.valid];
                assert_eq!(masks(got), masks(want), "four {j} of {:?}", [d0, d1][j]);
                for i in 0..4 {
                    assert_eq!(bits(&got.ray(i)), bits(&want.ray(i)), "ray {i} of four {j} of {:?}", [d0, d1][j]);
                }
            }
        }
    }

    /// `Rays4::made` compiled with AVX2 enabled, as the tracer runs it.
    #[cfg(target_arch = "x86_64")]
    struct MadeInEight {
        v3: pulp::x86::V3,
        o: [[Vec4; 3]; 2],
        d: [[Vec4; 3]; 2],
    }

    #[cfg(target_arch = "x86_64")]
    impl pulp::NullaryFnOnce for MadeInEight {
        type Output = [Rays4; 2];

        #[inline(always)]
        fn call(self) -> [Rays4; 2] {
            use crate::bvh::{Eight, Lanes as _};
            let join = |c: usize, of: &[[Vec4; 3]; 2]| Eight::fours(self.v3, &[of[0][c], of[1][c]]);
            let (o, d) = ([0, 1, 2].map(|c| join(c, &self.o)), [0, 1, 2].map(|c| join(c, &self.d)));
            let mut out = [Rays4::NONE; 2];
            Rays4::made::<Eight>(self.v3, o, d, &mut out);
            out
        }
    }

    /// `Rays4::moved` is `Ray::moved_to` in every lane: directions valid or
    /// not, origins finite or not.
    #[test]
    fn parallel_rays_moved_in_lanes_are_moved_one_at_a_time() {
        for (o, d) in fours() {
            for parallel in d.map(|d| Ray::new(Vec3::ZERO, d)) {
                let four = Rays4::moved(&parallel, columns(&o));
                for (i, o) in o.iter().enumerate() {
                    assert_eq!(bits(&four.ray(i)), bits(&parallel.moved_to(*o)), "{:?} from {o}", parallel.dir);
                }
            }
        }
    }
}
