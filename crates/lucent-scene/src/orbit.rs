//! An orbit camera: what a viewer drags around a scene (and, fixed, the
//! view a headless render starts from).

use crate::Camera;
use glam::Vec3;
use lucent_math::{Frame, Perspective};

/// A camera circling a target: drag to orbit, scroll to zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Point looked at.
    pub target: Vec3,
    /// Angle about +y, radians; 0 looks from +z.
    pub yaw: f32,
    /// Angle above the horizon, radians, kept inside (-89, 89) degrees so
    /// the view never flips over the pole.
    pub pitch: f32,
    /// Distance from the target.
    pub distance: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Default for Orbit {
    fn default() -> Self {
        Self { target: Vec3::ZERO, yaw: 0.0, pitch: 0.35, distance: 6.0, fov_y: 45f32.to_radians() }
    }
}

const PITCH_LIMIT: f32 = 89.0 * std::f32::consts::PI / 180.0;

impl Orbit {
    /// Where the eye is.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(sy * cp, sp, cy * cp)
    }

    /// The camera for a viewport of the given aspect. Near and far hug the
    /// orbit so that depth precision is not wasted.
    pub fn camera(&self, aspect: f32) -> Camera {
        Camera {
            frame: Frame::look_at(self.eye(), self.target, Vec3::Y),
            lens: Perspective {
                fov_y: self.fov_y,
                aspect,
                near: (self.distance * 0.05).max(0.01),
                far: self.distance * 4.0 + 10.0,
            },
            mirrored: false,
            shear: glam::Vec2::ZERO,
        }
    }

    /// Mouse drag by (dx, dy) pixels.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw -= dx * 0.01;
        self.pitch = (self.pitch + dy * 0.01).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Scroll by `lines` (positive zooms in).
    pub fn zoom(&mut self, lines: f32) {
        if !lines.is_finite() {
            return;
        }
        self.distance = (self.distance * 0.9f32.powf(lines)).clamp(0.5, 100.0);
    }
}
