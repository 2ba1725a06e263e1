//! The tracer's f64 lanes in AVX2 registers: `lucent_light`'s [`Lanes`]
//! for `pulp`'s `V3` token, so that the batch shading
//! (`Model::shade_columns`), the hits resolved four at a time
//! (`Geometry::surfaces`) and the rays made in lanes run four lanes' f64
//! arithmetic one instruction a step (the plain arrays of
//! `Model::shade4` compile to two-lane SSE2 at best). Each
//! operation is the IEEE one of the scalar models, lane by lane: no fused
//! multiply-add, ordered quiet comparisons as Rust's, `max(x, 0)` as
//! `maxpd` takes it (x where x > 0, else +0, NaN included: what
//! `f64::max(x, 0.0)` compiles to), negation as a sign flip; rows turned
//! into columns by shuffles, which move bits and compute nothing.

use lucent_light::lanes::{LANES, Lanes};
use pulp::x86::V3;
use std::arch::x86_64::{__m256d, _CMP_EQ_OQ, _CMP_GT_OQ};

/// Four `f64` lanes in an AVX register, with the token that proves the
/// CPU has it (a zero-sized value).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx {
    simd: V3,
    v: __m256d,
}

/// Four lanes of comparison results (all ones or all zeros).
#[derive(Clone, Copy, Debug)]
pub(crate) struct AvxMask {
    simd: V3,
    v: __m256d,
}

avx_operators!(Avx: Add add _mm256_add_pd, Sub sub _mm256_sub_pd, Mul mul _mm256_mul_pd, Div div _mm256_div_pd);

impl Avx {
    #[inline(always)]
    fn with(self, v: __m256d) -> Self {
        Avx { simd: self.simd, v }
    }
}

impl Lanes for Avx {
    type Token = V3;
    type Mask = AvxMask;

    #[inline(always)]
    fn splat(simd: V3, v: f64) -> Self {
        Avx { simd, v: simd.avx._mm256_set1_pd(v) }
    }

    #[inline(always)]
    fn from_array(simd: V3, v: [f64; LANES]) -> Self {
        Avx { simd, v: pulp::cast(v) }
    }

    #[inline(always)]
    fn to_array(self) -> [f64; LANES] {
        pulp::cast(self.v)
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        self.with(self.simd.avx._mm256_sqrt_pd(self.v))
    }

    #[inline(always)]
    fn max0(self) -> Self {
        let avx = self.simd.avx;
        self.with(avx._mm256_max_pd(self.v, avx._mm256_setzero_pd()))
    }

    #[inline(always)]
    fn neg(self) -> Self {
        let avx = self.simd.avx;
        self.with(avx._mm256_xor_pd(self.v, avx._mm256_set1_pd(-0.0)))
    }

    #[inline(always)]
    fn gt(self, o: Self) -> AvxMask {
        AvxMask { simd: self.simd, v: self.simd.avx._mm256_cmp_pd::<_CMP_GT_OQ>(self.v, o.v) }
    }

    #[inline(always)]
    fn eq(self, o: Self) -> AvxMask {
        AvxMask { simd: self.simd, v: self.simd.avx._mm256_cmp_pd::<_CMP_EQ_OQ>(self.v, o.v) }
    }

    #[inline(always)]
    fn and(a: AvxMask, b: AvxMask) -> AvxMask {
        AvxMask { simd: a.simd, v: a.simd.avx._mm256_and_pd(a.v, b.v) }
    }

    #[inline(always)]
    fn select(mask: AvxMask, a: Self, b: Self) -> Self {
        a.with(a.simd.avx._mm256_blendv_pd(b.v, a.v, mask.v))
    }

    #[inline(always)]
    fn columns(simd: V3, rows: &[[f64; LANES]; LANES]) -> [Self; 3] {
        let avx = simd.avx;
        let [r0, r1, r2, r3]: [__m256d; LANES] =
            [pulp::cast(rows[0]), pulp::cast(rows[1]), pulp::cast(rows[2]), pulp::cast(rows[3])];
        // Pairs of rows interleaved, then their halves joined.
        let (even01, odd01) = (avx._mm256_unpacklo_pd(r0, r1), avx._mm256_unpackhi_pd(r0, r1));
        let (even23, odd23) = (avx._mm256_unpacklo_pd(r2, r3), avx._mm256_unpackhi_pd(r2, r3));
        [
            Avx { simd, v: avx._mm256_permute2f128_pd::<0x20>(even01, even23) },
            Avx { simd, v: avx._mm256_permute2f128_pd::<0x20>(odd01, odd23) },
            Avx { simd, v: avx._mm256_permute2f128_pd::<0x31>(even01, even23) },
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::Avx;

    /// The AVX2 lanes give every model's scalar result, bit for bit, on
    /// lucent-light's random and degenerate batches (where the CPU has
    /// AVX2; elsewhere the tracer never runs them).
    #[test]
    fn avx_batches_shade_as_the_scalar_models_bit_for_bit() {
        let Some(v3) = pulp::x86::V3::try_new() else {
            eprintln!("no AVX2 on this CPU: the tracer shades with lucent-light's arrays (tested there)");
            return;
        };
        for seed in [35, 37] {
            let compared = v3.vectorize(Check { token: v3, seed }).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
            assert_eq!(compared.rows, (200 + 100 + 12) * 16 * 4);
            assert_eq!(compared.columns, (200 + 12) * 3 * 4);
        }
    }

    /// The check compiled with AVX2 enabled, as the tracer's batches are.
    struct Check {
        token: pulp::x86::V3,
        seed: u64,
    }

    impl pulp::NullaryFnOnce for Check {
        type Output = Result<lucent_light::Compared, String>;
        #[inline(always)]
        fn call(self) -> Self::Output {
            lucent_light::lanes_against_scalar::<Avx>(self.token, self.seed)
        }
    }
}
