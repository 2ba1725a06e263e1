//! Equation (1) of the lecture: `B(w) = 2 (w . n) n - w`.

use glam::{DVec3, Vec3};

/// The bounce (mirror) vector of `w` about the unit normal `n`.
///
/// `w` need not be unit length and points *away* from the surface (towards
/// the light or the eye), which is why this is not WGSL's `reflect`, whose
/// incident vector points towards the surface: `bounce(w, n) == -reflect(w, n)`.
/// The result has the length of `w`, and makes the same angle with `n` as `w`.
#[inline]
pub fn bounce(w: Vec3, n: Vec3) -> Vec3 {
    2.0 * w.dot(n) * n - w
}

/// [`bounce`] in f64, for the CPU reference models.
#[inline]
pub fn bounce_f64(w: DVec3, n: DVec3) -> DVec3 {
    2.0 * w.dot(n) * n - w
}
