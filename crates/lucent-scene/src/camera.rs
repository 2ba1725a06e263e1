//! A pinhole camera: a frame in the world plus a lens.

use glam::{Mat4, Vec3};
use lucent_math::{Frame, Perspective, PerspectiveError};

/// A camera placed in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye frame in world coordinates; the eye looks down its -z.
    pub frame: Frame,
    /// Projection parameters.
    pub lens: Perspective,
}

impl Camera {
    /// A 45-degree camera at `eye` looking at `target` with the given aspect.
    pub fn looking_at(eye: Vec3, target: Vec3, aspect: f32) -> Self {
        Self {
            frame: Frame::look_at(eye, target, Vec3::Y),
            lens: Perspective { fov_y: 45f32.to_radians(), aspect, near: 0.1, far: 100.0 },
        }
    }

    /// World -> eye.
    pub fn view(&self) -> Mat4 {
        self.frame.inverse().to_mat4()
    }

    /// Eye -> clip (wgpu depth).
    pub fn projection(&self) -> Result<Mat4, PerspectiveError> {
        self.lens.to_mat4()
    }
}
