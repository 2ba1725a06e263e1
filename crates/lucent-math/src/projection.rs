//! Perspective projection for wgpu's clip space.

use glam::{Mat4, Vec4};
use std::fmt;

/// A symmetric perspective camera lens.
///
/// wgpu (like Vulkan, Metal and D3D) clips depth to [0, 1], not OpenGL's
/// [-1, 1]; using a GL matrix would silently lose the near half of the depth
/// range. The eye looks down -z (right-handed), matching [`crate::Frame::look_at`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Perspective {
    /// Vertical field of view in radians, in (0, pi).
    pub fov_y: f32,
    /// Width over height, > 0.
    pub aspect: f32,
    /// Distance to the near plane, > 0.
    pub near: f32,
    /// Distance to the far plane, > near.
    pub far: f32,
}

/// Why a [`Perspective`] cannot be turned into a matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PerspectiveError {
    /// The field of view is not in (0, pi) radians.
    FieldOfView(f32),
    /// The aspect ratio is not a positive finite number.
    Aspect(f32),
    /// `near` must be positive and `far` larger than `near`.
    DepthRange {
        /// The near distance given.
        near: f32,
        /// The far distance given.
        far: f32,
    },
}

impl fmt::Display for PerspectiveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::FieldOfView(v) => write!(
                f,
                "perspective fov_y = {v} rad is outside (0, pi); pass a vertical field of view such as 60 degrees (1.047 rad)"
            ),
            Self::Aspect(a) => write!(f, "perspective aspect = {a} must be a positive finite width/height ratio"),
            Self::DepthRange { near, far } => write!(
                f,
                "perspective depth range near = {near}, far = {far} is invalid; need 0 < near < far (a tighter range keeps more depth precision)"
            ),
        }
    }
}

impl std::error::Error for PerspectiveError {}

impl Perspective {
    /// Checks the parameters, so that the matrix has no NaN or Inf.
    pub fn validate(&self) -> Result<(), PerspectiveError> {
        let fov_ok = self.fov_y.is_finite() && self.fov_y > 0.0 && self.fov_y < std::f32::consts::PI;
        if !fov_ok {
            return Err(PerspectiveError::FieldOfView(self.fov_y));
        }
        if !(self.aspect.is_finite() && self.aspect > 0.0) {
            return Err(PerspectiveError::Aspect(self.aspect));
        }
        let depth_ok = self.near.is_finite() && self.far.is_finite() && self.near > 0.0 && self.far > self.near;
        if !depth_ok {
            return Err(PerspectiveError::DepthRange { near: self.near, far: self.far });
        }
        Ok(())
    }

    /// The eye -> clip matrix, after validation.
    pub fn to_mat4(&self) -> Result<Mat4, PerspectiveError> {
        self.validate()?;
        Ok(perspective_wgpu(self.fov_y, self.aspect, self.near, self.far))
    }
}

/// Eye -> clip for wgpu: right-handed, depth 0 at `near` and 1 at `far`.
///
/// The caller guarantees valid parameters; use [`Perspective::to_mat4`] for
/// values that come from a user.
pub fn perspective_wgpu(fov_y: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    // Written out rather than taken from a library so that the depth mapping
    // is visible: z_clip / w_clip = (far (z + near)) / (z (far - near)) sends
    // z = -near to 0 and z = -far to 1, and w_clip = -z is the eye distance.
    let f = 1.0 / (0.5 * fov_y).tan();
    let range = near - far;
    Mat4::from_cols(
        Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, far / range, -1.0),
        Vec4::new(0.0, 0.0, near * far / range, 0.0),
    )
}
