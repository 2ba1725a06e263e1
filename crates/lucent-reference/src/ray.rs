//! Rays prepared for traversal.

use glam::Vec3;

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

impl Ray {
    /// A ray from `origin` along `dir`. A zero or non-finite `dir` (or
    /// origin) gives a ray that hits nothing, instead of NaN hits.
    ///
    /// Always inlined: the tracer makes rays straight into its arrays, and
    /// a ray returned from a call is read back in other widths than it was
    /// written, which stalls every load of it.
    #[inline(always)]
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        let valid = origin.is_finite() && dir.is_finite() && dir != Vec3::ZERO;
        let inv = |d: f32| if d == 0.0 { f32::MAX.copysign(d) } else { 1.0 / d };
        let inv = Vec3::new(inv(dir.x), inv(dir.y), inv(dir.z));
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
        let shear = if valid { Vec3::new(dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0 / dir[kz]) } else { Vec3::ZERO };
        let k = [kx as u8, ky as u8, kz as u8];
        Self { origin, dir, inv_dir: inv, k, shear, valid }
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
