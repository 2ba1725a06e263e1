//! Seeded random numbers and the sample warps the tracer needs.
//!
//! The generator is SplitMix64: one 64-bit word of state, statistically good
//! enough for Monte Carlo integration, and trivially seeded from a hash. Every
//! pixel gets its own generator seeded from `(seed, x, y)`, so a pixel's
//! samples do not depend on which thread renders it or in which order, which
//! is what makes renders bit-identical across thread counts.

use glam::{DVec2, DVec3};
use std::f64::consts::FRAC_PI_4;

/// A small deterministic random number generator (SplitMix64).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng {
    state: u64,
}

/// The SplitMix64 finaliser: a bijective mix of all 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator whose sequence is fixed by `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: mix(seed) }
    }

    /// The generator of pixel `(x, y)` of a render seeded with `seed`.
    ///
    /// Hashing the pixel (rather than handing out consecutive streams)
    /// keeps neighbouring pixels uncorrelated.
    pub fn for_pixel(seed: u64, x: u32, y: u32) -> Self {
        let pixel = (u64::from(y) << 32) | u64::from(x);
        Self::new(mix(seed) ^ mix(pixel.wrapping_add(0x9e37_79b9_7f4a_7c15)))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        mix(self.state)
    }

    /// A uniform number in [0, 1), with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Moves past the next `n` numbers without computing them: where a
    /// draw is made only to keep the sequence of later draws (a pinhole
    /// camera's lens sample), the state a step after is all that counts.
    pub fn skip(&mut self, n: u64) {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15u64.wrapping_mul(n));
    }

    /// Two uniform numbers in [0, 1).
    pub fn next_2d(&mut self) -> DVec2 {
        let a = self.next_f64();
        DVec2::new(a, self.next_f64())
    }
}

/// A cosine-weighted direction on the hemisphere around +z, from `u` in [0, 1)^2.
///
/// Malley's method: a uniform point on the unit disk lifted onto the
/// hemisphere. Its density is `cos(theta) / pi`, so an ambient-occlusion
/// estimate is the plain fraction of unoccluded samples. `z > 0` for every
/// `u` in [0, 1)^2, so a sample never lies in the tangent plane.
pub fn cosine_hemisphere(u: DVec2) -> DVec3 {
    let d = concentric_disk(u);
    let z = (1.0 - d.length_squared()).max(0.0).sqrt();
    DVec3::new(d.x, d.y, z)
}

/// A uniform point on the unit disk, from `u` in [0, 1)^2.
///
/// Shirley and Chiu's concentric map keeps strata compact, unlike the polar
/// map, which squeezes them near the centre.
pub fn concentric_disk(u: DVec2) -> DVec2 {
    let o = 2.0 * u - DVec2::ONE;
    if o.x == 0.0 && o.y == 0.0 {
        return DVec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, FRAC_PI_4 * (o.y / o.x))
    } else {
        (o.y, 2.0 * FRAC_PI_4 - FRAC_PI_4 * (o.x / o.y))
    };
    r * DVec2::new(theta.cos(), theta.sin())
}

/// Two unit vectors that make a right-handed orthonormal frame with the unit `n`.
///
/// Duff et al.'s branchless construction: continuous everywhere except
/// where it flips sign at `n.z = 0`, and exact for axis-aligned normals.
pub fn orthonormal_basis(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x), DVec3::new(b, sign + n.y * n.y * a, -n.y))
}

#[cfg(test)]
mod tests {
    use super::Rng;

    /// Skipping `n` numbers leaves the generator where `n` draws would,
    /// for the counts a render skips and for ones that wrap the state.
    #[test]
    fn skipping_is_drawing_without_the_numbers() {
        for seed in [0, 1, 42, u64::MAX] {
            for n in [0, 1, 2, 3, 17, 1000] {
                let (mut drawn, mut skipped) = (Rng::new(seed), Rng::new(seed));
                for _ in 0..n {
                    drawn.next_u64();
                }
                skipped.skip(n);
                assert_eq!(drawn, skipped, "seed {seed}, {n} numbers");
                assert_eq!(drawn.next_u64(), skipped.next_u64(), "the next draw after {n}");
            }
        }
    }
}
