//! The projector's lens, `Ps`: perspective for a slide projector or a spot
//! light, orthographic for a directional light.

use crate::ProjectorError;
use glam::{Mat4, Vec4};
use lucent_math::perspective_wgpu;

/// How a projector maps its own space (looking down -z) to clip space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lens {
    /// A pinhole: a slide projector or a spot light.
    Perspective {
        /// Vertical field of view in radians, in (0, pi).
        fov_y: f32,
        /// Width over height of the slide, > 0.
        aspect: f32,
        /// Distance to the near plane, > 0.
        near: f32,
        /// Distance to the far plane, > near.
        far: f32,
    },
    /// Parallel rays: a directional light. The window may be off-centre, so
    /// a fitted frustum need not move the light to centre it.
    Orthographic {
        /// Left edge of the window, in the projector's x.
        left: f32,
        /// Right edge, > left.
        right: f32,
        /// Bottom edge, in the projector's y.
        bottom: f32,
        /// Top edge, > bottom.
        top: f32,
        /// Depth of the near plane along -z (may be negative: behind the origin).
        near: f32,
        /// Depth of the far plane, > near.
        far: f32,
    },
}

impl Lens {
    /// Checks the parameters, so that `Ps` is finite and invertible.
    pub fn validate(&self) -> Result<(), ProjectorError> {
        match *self {
            Lens::Perspective { fov_y, aspect, near, far } => {
                if !(fov_y.is_finite() && fov_y > 0.0 && fov_y < std::f32::consts::PI) {
                    return Err(ProjectorError::FieldOfView(fov_y));
                }
                if !(aspect.is_finite() && aspect > 0.0) {
                    return Err(ProjectorError::Aspect(aspect));
                }
                if !(near.is_finite() && far.is_finite() && near > 0.0 && far > near) {
                    return Err(ProjectorError::DepthRange { near, far });
                }
            }
            Lens::Orthographic { left, right, bottom, top, near, far } => {
                let finite = [left, right, bottom, top].iter().all(|v| v.is_finite());
                if !(finite && left < right && bottom < top) {
                    return Err(ProjectorError::Window { left, right, bottom, top });
                }
                if !(near.is_finite() && far.is_finite() && far > near) {
                    return Err(ProjectorError::DepthRange { near, far });
                }
            }
        }
        Ok(())
    }

    /// `Ps`: projector space -> clip space with wgpu's [0, 1] depth. Only
    /// called on validated lenses.
    pub(crate) fn matrix(&self) -> Mat4 {
        match *self {
            Lens::Perspective { fov_y, aspect, near, far } => perspective_wgpu(fov_y, aspect, near, far),
            Lens::Orthographic { left, right, bottom, top, near, far } => {
                orthographic_wgpu(left, right, bottom, top, near, far)
            }
        }
    }

    /// The near and far distances.
    pub fn depth_range(&self) -> (f32, f32) {
        match *self {
            Lens::Perspective { near, far, .. } | Lens::Orthographic { near, far, .. } => (near, far),
        }
    }
}

/// Projector space -> clip for wgpu, orthographic: x in [left, right] and y
/// in [bottom, top] go to [-1, 1], the depth `-z` in [near, far] to [0, 1],
/// and w stays 1.
///
/// Written out by hand, like [`perspective_wgpu`], so the depth mapping is
/// visible. The caller guarantees `left < right`, `bottom < top` and
/// `near < far`; [`Lens::validate`] checks values that come from a user.
pub fn orthographic_wgpu(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    let (w, h, d) = (right - left, top - bottom, far - near);
    Mat4::from_cols(
        Vec4::new(2.0 / w, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / h, 0.0, 0.0),
        // z_clip = (-z - near) / (far - near).
        Vec4::new(0.0, 0.0, -1.0 / d, 0.0),
        Vec4::new(-(right + left) / w, -(top + bottom) / h, -near / d, 1.0),
    )
}
