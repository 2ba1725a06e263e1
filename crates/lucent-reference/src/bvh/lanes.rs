//! The rays' side of the walks in four or eight SIMD lanes: one type of
//! each width with the same lane-wise IEEE operations, so that a packet's
//! slab and triangle tests give every lane the same bits at either width.
//!
//! Four lanes are glam's `Vec4` (SSE2, every x86-64 and most other CPUs).
//! Eight are AVX's 256-bit registers, reached from safe code through
//! `pulp`'s `V3` token: the token exists only where the CPU was found to
//! have AVX2 and FMA (at run time), its methods are the intrinsics, and
//! `V3::vectorize` runs a walk compiled for those features. The walks use
//! no fused multiply-add (it would round once where the four-lane path
//! rounds twice): only what the four lanes compute, lane by lane.

use glam::{BVec4A, Vec3, Vec4};
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};

/// The walks' lane width: [`LaneWidth::detect`] picks it, and a tracer can
/// be made to use either ([`crate::Prepared::with_lanes`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LaneWidth {
    /// Four lanes (SSE2 on x86-64): everywhere.
    Four,
    /// Eight lanes (AVX2): where the CPU has it.
    Eight,
}

impl LaneWidth {
    /// The environment variable that forces a width: `LUCENT_LANES=4` runs
    /// the four-lane walks on a CPU with eight (to compare the two).
    pub const ENV: &str = "LUCENT_LANES";

    /// Eight lanes where the CPU has AVX2 and FMA, four elsewhere or where
    /// [`Self::ENV`] says `4`.
    pub fn detect() -> Self {
        let forced_four = std::env::var(Self::ENV).is_ok_and(|v| v.trim() == "4");
        if !forced_four && Simd::eight().is_some() { LaneWidth::Eight } else { LaneWidth::Four }
    }
}

/// How a BVH's walks run: four lanes, or eight with the CPU's token.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Simd {
    Four,
    #[cfg(target_arch = "x86_64")]
    Eight(pulp::x86::V3),
}

impl Simd {
    /// The eight-lane token, where the CPU has AVX2 and FMA.
    fn eight() -> Option<Simd> {
        #[cfg(target_arch = "x86_64")]
        if let Some(v3) = pulp::x86::V3::try_new() {
            return Some(Simd::Eight(v3));
        }
        None
    }

    /// `width`, or four lanes where the CPU has no eight.
    pub(crate) fn of(width: LaneWidth) -> Simd {
        match width {
            LaneWidth::Four => Simd::Four,
            LaneWidth::Eight => Simd::eight().unwrap_or(Simd::Four),
        }
    }

    /// The width these walks run at.
    pub(crate) fn width(self) -> LaneWidth {
        match self {
            Simd::Four => LaneWidth::Four,
            #[cfg(target_arch = "x86_64")]
            Simd::Eight(_) => LaneWidth::Eight,
        }
    }
}

/// A lane mask of comparisons.
pub(crate) trait Mask: Copy + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self> {
    /// Bit `i` set where lane `i` is true.
    fn bitmask(self) -> u32;
}

/// `N` f32 lanes with the lane-wise operations the walks use. Each is the
/// same IEEE operation on every lane at any width, with the same operand
/// order (which decides `min` and `max` of NaN and of zeros of two signs).
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// Lanes.
    const N: usize;
    /// What making a vector needs: the CPU's token for eight lanes.
    type Token: Copy;
    type Mask: Mask;
    /// The packets a beam of 32 rays holds at this width (eight of four
    /// lanes, four of eight), so that a beam makes no packet it cannot use.
    type Packets: Copy + AsRef<[super::packet::Packet<Self>]> + AsMut<[super::packet::Packet<Self>]>;
    /// A beam's packets, each `p`.
    fn packets(p: super::packet::Packet<Self>) -> Self::Packets;
    /// The beam of this width `kept` holds, made there the first time.
    fn kept_beam(token: Self::Token, kept: &mut super::WalkScratch) -> &mut super::beam::Beam<Self>;
    fn splat(token: Self::Token, v: f32) -> Self;
    /// Lane `i` is `v[i]`; `v` holds at least `N`.
    fn from_slice(token: Self::Token, v: &[f32]) -> Self;
    /// Lanes `4 j..4 j + 4` from `parts[j]`; `parts` holds `N / 4`.
    fn fours(token: Self::Token, parts: &[Vec4]) -> Self;
    /// Per axis, lane `i` is `f(rays[i])` on that axis; `rays` holds `N`.
    fn columns(token: Self::Token, rays: &[&crate::Ray], f: fn(&crate::Ray) -> Vec3) -> [Self; 3];
    fn min(self, o: Self) -> Self;
    fn max(self, o: Self) -> Self;
    fn abs(self) -> Self;
    fn lane(self, i: usize) -> f32;
    fn set_lane(&mut self, i: usize, v: f32);
    fn min_element(self) -> f32;
    fn max_element(self) -> f32;
    fn cmpeq(self, o: Self) -> Self::Mask;
    fn cmplt(self, o: Self) -> Self::Mask;
    fn cmpgt(self, o: Self) -> Self::Mask;
    fn cmple(self, o: Self) -> Self::Mask;
    fn cmpge(self, o: Self) -> Self::Mask;
    /// `a` where `mask`, else `b`, lane by lane.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// Each lane's magnitude with the sign of `sign`'s (glam's `copysign`).
    fn copysign(self, sign: Self) -> Self;
    /// Where each lane is finite.
    fn finite(self) -> Self::Mask;
    /// Lanes `4 j..4 j + 4`.
    fn four(self, j: usize) -> Vec4;
}

impl Mask for BVec4A {
    #[inline(always)]
    fn bitmask(self) -> u32 {
        BVec4A::bitmask(self)
    }
}

impl Lanes for Vec4 {
    const N: usize = 4;
    type Token = ();
    type Mask = BVec4A;
    type Packets = [super::packet::Packet<Self>; 8];

    #[inline(always)]
    fn packets(p: super::packet::Packet<Self>) -> Self::Packets {
        [p; 8]
    }

    #[inline(always)]
    fn kept_beam((): (), kept: &mut super::WalkScratch) -> &mut super::beam::Beam<Self> {
        kept.four.get_or_insert_with(|| Box::new(super::beam::Beam::empty(())))
    }

    #[inline(always)]
    fn splat((): (), v: f32) -> Self {
        Vec4::splat(v)
    }

    #[inline(always)]
    fn from_slice((): (), v: &[f32]) -> Self {
        Vec4::from_slice(v)
    }

    #[inline(always)]
    fn fours((): (), parts: &[Vec4]) -> Self {
        parts[0]
    }

    #[inline(always)]
    fn columns((): (), rays: &[&crate::Ray], f: fn(&crate::Ray) -> Vec3) -> [Self; 3] {
        crate::ray::columns([f(rays[0]), f(rays[1]), f(rays[2]), f(rays[3])])
    }

    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Vec4::min(self, o)
    }

    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Vec4::max(self, o)
    }

    #[inline(always)]
    fn abs(self) -> Self {
        Vec4::abs(self)
    }

    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        // An array read: glam indexes with a `match`, a branch per lane.
        self.to_array()[i]
    }

    #[inline(always)]
    fn set_lane(&mut self, i: usize, v: f32) {
        let mut lanes = self.to_array();
        lanes[i] = v;
        *self = Vec4::from_array(lanes);
    }

    #[inline(always)]
    fn min_element(self) -> f32 {
        Vec4::min_element(self)
    }

    #[inline(always)]
    fn max_element(self) -> f32 {
        Vec4::max_element(self)
    }

    #[inline(always)]
    fn cmpeq(self, o: Self) -> BVec4A {
        Vec4::cmpeq(self, o)
    }

    #[inline(always)]
    fn cmplt(self, o: Self) -> BVec4A {
        Vec4::cmplt(self, o)
    }

    #[inline(always)]
    fn cmpgt(self, o: Self) -> BVec4A {
        Vec4::cmpgt(self, o)
    }

    #[inline(always)]
    fn cmple(self, o: Self) -> BVec4A {
        Vec4::cmple(self, o)
    }

    #[inline(always)]
    fn cmpge(self, o: Self) -> BVec4A {
        Vec4::cmpge(self, o)
    }

    #[inline(always)]
    fn select(mask: BVec4A, a: Self, b: Self) -> Self {
        Vec4::select(mask, a, b)
    }

    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        Vec4::copysign(self, sign)
    }

    #[inline(always)]
    fn finite(self) -> BVec4A {
        self.is_finite_mask()
    }

    #[inline(always)]
    fn four(self, _: usize) -> Vec4 {
        self
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) use eight::Eight;

#[cfg(target_arch = "x86_64")]
mod eight {
    use super::{Lanes, Mask};
    use glam::Vec3;
    use pulp::x86::V3;
    use std::arch::x86_64::{__m256, _CMP_EQ_OQ, _CMP_GE_OS, _CMP_GT_OS, _CMP_LE_OS, _CMP_LT_OS};
    use std::ops::{BitAnd, BitOr, Not};

    /// Eight f32 lanes in an AVX register, with the token that proves the
    /// CPU has AVX2 (a zero-sized value).
    #[derive(Clone, Copy)]
    pub(crate) struct Eight {
        simd: V3,
        v: __m256,
    }

    /// Eight lanes of comparison results (all ones or all zeros).
    #[derive(Clone, Copy)]
    pub(crate) struct Mask8 {
        simd: V3,
        v: __m256,
    }

    impl Eight {
        /// Lanes 0 to 3 from `lo`, 4 to 7 from `hi`.
        #[inline(always)]
        fn join(simd: V3, lo: glam::Vec4, hi: glam::Vec4) -> Self {
            Eight { simd, v: simd.avx._mm256_setr_m128(lo.into(), hi.into()) }
        }

        #[inline(always)]
        fn cmp<const IMM: i32>(self, o: Self) -> Mask8 {
            Mask8 { simd: self.simd, v: self.simd.avx._mm256_cmp_ps::<IMM>(self.v, o.v) }
        }
    }

    avx_operators!(Eight: Add add _mm256_add_ps, Sub sub _mm256_sub_ps, Mul mul _mm256_mul_ps, Div div _mm256_div_ps);

    impl BitAnd for Mask8 {
        type Output = Mask8;
        #[inline(always)]
        fn bitand(self, o: Mask8) -> Mask8 {
            Mask8 { simd: self.simd, v: self.simd.avx._mm256_and_ps(self.v, o.v) }
        }
    }

    impl BitOr for Mask8 {
        type Output = Mask8;
        #[inline(always)]
        fn bitor(self, o: Mask8) -> Mask8 {
            Mask8 { simd: self.simd, v: self.simd.avx._mm256_or_ps(self.v, o.v) }
        }
    }

    impl Not for Mask8 {
        type Output = Mask8;
        #[inline(always)]
        fn not(self) -> Mask8 {
            let ones = self
                .simd
                .avx
                ._mm256_cmp_ps::<_CMP_EQ_OQ>(self.simd.avx._mm256_set1_ps(0.0), self.simd.avx._mm256_set1_ps(0.0));
            Mask8 { simd: self.simd, v: self.simd.avx._mm256_xor_ps(self.v, ones) }
        }
    }

    impl Mask for Mask8 {
        #[inline(always)]
        fn bitmask(self) -> u32 {
            self.simd.avx._mm256_movemask_ps(self.v) as u32
        }
    }

    impl Lanes for Eight {
        const N: usize = 8;
        type Token = V3;
        type Mask = Mask8;
        type Packets = [super::super::packet::Packet<Self>; 4];

        #[inline(always)]
        fn packets(p: super::super::packet::Packet<Self>) -> Self::Packets {
            [p; 4]
        }

        #[inline(always)]
        fn kept_beam(simd: V3, kept: &mut super::super::WalkScratch) -> &mut super::super::beam::Beam<Self> {
            // Made once a scratch (a closure, compiled without AVX, is no matter there).
            kept.eight.get_or_insert_with(|| Box::new(super::super::beam::Beam::empty(simd)))
        }

        #[inline(always)]
        fn splat(simd: V3, v: f32) -> Self {
            Eight { simd, v: simd.avx._mm256_set1_ps(v) }
        }

        #[inline(always)]
        fn from_slice(simd: V3, v: &[f32]) -> Self {
            let v = &v[..8];
            Eight { simd, v: simd.avx._mm256_setr_ps(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]) }
        }

        #[inline(always)]
        fn fours(simd: V3, parts: &[glam::Vec4]) -> Self {
            Self::join(simd, parts[0], parts[1])
        }

        #[inline(always)]
        fn columns(simd: V3, rays: &[&crate::Ray], f: fn(&crate::Ray) -> Vec3) -> [Self; 3] {
            // Each half's four vectors as a matrix's columns, transposed (as
            // four lanes make theirs), and the halves' rows side by side:
            // shuffles, not 24 inserts. No closures here: one would be
            // compiled without AVX.
            let r = &rays[..8];
            let lo = crate::ray::columns([f(r[0]), f(r[1]), f(r[2]), f(r[3])]);
            let hi = crate::ray::columns([f(r[4]), f(r[5]), f(r[6]), f(r[7])]);
            [Self::join(simd, lo[0], hi[0]), Self::join(simd, lo[1], hi[1]), Self::join(simd, lo[2], hi[2])]
        }

        #[inline(always)]
        fn min(self, o: Self) -> Self {
            Eight { simd: self.simd, v: self.simd.avx._mm256_min_ps(self.v, o.v) }
        }

        #[inline(always)]
        fn max(self, o: Self) -> Self {
            Eight { simd: self.simd, v: self.simd.avx._mm256_max_ps(self.v, o.v) }
        }

        #[inline(always)]
        fn abs(self) -> Self {
            // As glam's: the sign bit cleared.
            let sign = self.simd.avx._mm256_set1_ps(-0.0);
            Eight { simd: self.simd, v: self.simd.avx._mm256_andnot_ps(sign, self.v) }
        }

        #[inline(always)]
        fn lane(self, i: usize) -> f32 {
            // Lane `i` moved to lane 0, in registers.
            let avx = self.simd.avx;
            avx._mm256_cvtss_f32(self.simd.avx2._mm256_permutevar8x32_ps(self.v, avx._mm256_set1_epi32(i as i32)))
        }

        #[inline(always)]
        fn set_lane(&mut self, i: usize, v: f32) {
            // A blend, in registers: a lane written to memory and the
            // vector read back would stall on the store.
            let avx = self.simd.avx;
            let index = avx._mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
            let at = avx._mm256_cmp_ps::<_CMP_EQ_OQ>(index, avx._mm256_set1_ps(i as f32));
            self.v = avx._mm256_blendv_ps(self.v, avx._mm256_set1_ps(v), at);
        }

        #[inline(always)]
        fn min_element(self) -> f32 {
            // `f32::min` over the lanes (NaN lanes left out, as it leaves
            // them out) in three steps of shuffles: NaN lanes become +inf
            // first (`minps` gives its second operand where one is NaN),
            // and then the order of a minimum does not change it (except
            // which of -0 and +0, which compare equal, as the walks use it).
            let (avx, sse) = (self.simd.avx, self.simd.sse);
            let v = avx._mm256_min_ps(self.v, avx._mm256_set1_ps(f32::INFINITY));
            let m = sse._mm_min_ps(avx._mm256_castps256_ps128(v), avx._mm256_extractf128_ps::<1>(v));
            let m = sse._mm_min_ps(m, sse._mm_movehl_ps(m, m));
            let m = sse._mm_min_ps(m, sse._mm_shuffle_ps::<0b01>(m, m));
            sse._mm_cvtss_f32(m)
        }

        #[inline(always)]
        fn max_element(self) -> f32 {
            // As `min_element`, NaN lanes -inf first.
            let (avx, sse) = (self.simd.avx, self.simd.sse);
            let v = avx._mm256_max_ps(self.v, avx._mm256_set1_ps(f32::NEG_INFINITY));
            let m = sse._mm_max_ps(avx._mm256_castps256_ps128(v), avx._mm256_extractf128_ps::<1>(v));
            let m = sse._mm_max_ps(m, sse._mm_movehl_ps(m, m));
            let m = sse._mm_max_ps(m, sse._mm_shuffle_ps::<0b01>(m, m));
            sse._mm_cvtss_f32(m)
        }

        #[inline(always)]
        fn cmpeq(self, o: Self) -> Mask8 {
            self.cmp::<_CMP_EQ_OQ>(o)
        }

        #[inline(always)]
        fn cmplt(self, o: Self) -> Mask8 {
            self.cmp::<_CMP_LT_OS>(o)
        }

        #[inline(always)]
        fn cmpgt(self, o: Self) -> Mask8 {
            self.cmp::<_CMP_GT_OS>(o)
        }

        #[inline(always)]
        fn cmple(self, o: Self) -> Mask8 {
            self.cmp::<_CMP_LE_OS>(o)
        }

        #[inline(always)]
        fn cmpge(self, o: Self) -> Mask8 {
            self.cmp::<_CMP_GE_OS>(o)
        }

        #[inline(always)]
        fn select(mask: Mask8, a: Self, b: Self) -> Self {
            Eight { simd: a.simd, v: a.simd.avx._mm256_blendv_ps(b.v, a.v, mask.v) }
        }

        #[inline(always)]
        fn copysign(self, sign: Self) -> Self {
            // As glam's: the magnitude's bits but the sign bit, and the sign's.
            let avx = self.simd.avx;
            let bit = avx._mm256_set1_ps(-0.0);
            let v = avx._mm256_or_ps(avx._mm256_and_ps(sign.v, bit), avx._mm256_andnot_ps(bit, self.v));
            Eight { simd: self.simd, v }
        }

        #[inline(always)]
        fn finite(self) -> Mask8 {
            // `|x| < inf`, as glam's `is_finite_mask` (NaN compares false).
            let inf = Self::splat(self.simd, f32::INFINITY);
            self.abs().cmplt(inf)
        }

        #[inline(always)]
        fn four(self, j: usize) -> glam::Vec4 {
            let avx = self.simd.avx;
            let half = if j == 0 { avx._mm256_castps256_ps128(self.v) } else { avx._mm256_extractf128_ps::<1>(self.v) };
            half.into()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{LaneWidth, Lanes};

    /// The eight lanes' reductions are `f32::min` and `f32::max` folded
    /// over the lanes, NaN lanes left out (an all-NaN vector gives the
    /// fold's start, +inf or -inf), on random lanes with NaN, infinities
    /// and zeros of both signs among them; where the CPU has no AVX2 the
    /// walks do not use them.
    #[test]
    fn eight_lane_reductions_are_the_scalar_folds() {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = pulp::x86::V3::try_new() {
            let mut rng = crate::sampling::Rng::new(8);
            let odd = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.0, -0.0, f32::MAX, -1e-38];
            for round in 0..2000 {
                let lanes: [f32; 8] = std::array::from_fn(|k| match rng.next_u64() % 4 {
                    0 => odd[(rng.next_u64() % odd.len() as u64) as usize],
                    _ if round % 97 == 0 && k % 2 == 0 => f32::NAN,
                    _ => (rng.next_f64() * 200.0 - 100.0) as f32,
                });
                let lanes = if round == 5 { [f32::NAN; 8] } else { lanes };
                let v = super::Eight::from_slice(simd, &lanes);
                let (min, max) = (
                    lanes.iter().copied().fold(f32::INFINITY, f32::min),
                    lanes.iter().copied().fold(f32::NEG_INFINITY, f32::max),
                );
                // Equal as values: which zero a tie of -0 and +0 gives is not fixed.
                assert!(v.min_element() == min, "{lanes:?}: min {} against {min}", v.min_element());
                assert!(v.max_element() == max, "{lanes:?}: max {} against {max}", v.max_element());
            }
            return;
        }
        assert_eq!(LaneWidth::detect(), LaneWidth::Four, "no AVX2, so the walks run four lanes");
    }
}
