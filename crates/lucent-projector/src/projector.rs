//! A projector: a pose (`Ms`) and a lens (`Ps`).

use crate::{Lens, ProjectorError, UNIT_SQUARE_REMAP};
use glam::{Mat4, Vec3};
use lucent_math::Frame;

/// A slide projector or a light that casts shadows: where it is, where it
/// looks, and its lens. Built only through validated constructors, so every
/// matrix it gives is finite and invertible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projector {
    frame: Frame,
    lens: Lens,
}

/// Below this, a direction or an up vector counts as zero or parallel: the
/// rotation it would give is dominated by rounding.
const PARALLEL_SINE: f32 = 1e-6;

fn finite(what: &'static str, value: Vec3) -> Result<Vec3, ProjectorError> {
    if value.is_finite() { Ok(value) } else { Err(ProjectorError::NotFinite { what, value }) }
}

impl Projector {
    /// A projector with the pose `frame` (projector -> world; it looks down
    /// the frame's -z) and `lens`.
    pub fn new(frame: Frame, lens: Lens) -> Result<Self, ProjectorError> {
        lens.validate()?;
        finite("position", frame.origin)?;
        Ok(Self { frame, lens })
    }

    /// The pose at `position` looking at `target`, its image's up towards
    /// `up`. Unlike [`Frame::look_at`], which quietly picks a direction for
    /// degenerate input, a projector rejects it: a slide spun by an arbitrary
    /// angle is a bug the user should hear about.
    pub fn pose(position: Vec3, target: Vec3, up: Vec3) -> Result<Frame, ProjectorError> {
        let position = finite("position", position)?;
        let target = finite("target", target)?;
        let up = finite("up", up)?;
        Self::pose_along(position, target - position, up)
    }

    /// The pose at `position` looking along `direction`.
    pub fn pose_along(position: Vec3, direction: Vec3, up: Vec3) -> Result<Frame, ProjectorError> {
        let position = finite("position", position)?;
        let direction = finite("direction", direction)?;
        let up = finite("up", up)?;
        let scale = position.abs().max_element().max(1.0);
        if direction.length() <= f32::EPSILON * scale {
            return Err(ProjectorError::AtTarget { position });
        }
        let forward = direction.normalize();
        let sine = forward.cross(up).length();
        if up.length() == 0.0 || sine <= PARALLEL_SINE * up.length() {
            return Err(ProjectorError::UpParallel { up, direction: forward });
        }
        Ok(Frame::look_at(position, position + forward, up))
    }

    /// A perspective projector (a slide projector or a spot light) at
    /// `position` aimed at `target`, with vertical field of view `fov_y`
    /// (radians), slide `aspect` (width / height) and depth range.
    pub fn perspective(
        position: Vec3,
        target: Vec3,
        up: Vec3,
        fov_y: f32,
        aspect: f32,
        near: f32,
        far: f32,
    ) -> Result<Self, ProjectorError> {
        Self::new(Self::pose(position, target, up)?, Lens::Perspective { fov_y, aspect, near, far })
    }

    /// The pose: projector -> world.
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// The lens.
    pub fn lens(&self) -> Lens {
        self.lens
    }

    /// `Ms`: world -> projector. For object coordinates, as in the lecture's
    /// equation (2), multiply by the object's object -> world matrix.
    pub fn view(&self) -> Mat4 {
        self.frame.inverse().to_mat4()
    }

    /// `Ps`: projector -> clip (wgpu depth in [0, 1]).
    pub fn projection(&self) -> Mat4 {
        self.lens.matrix()
    }

    /// `Ps * Ms`: world -> the projector's clip space. The matrix a shadow
    /// map's depth pass renders with.
    pub fn view_projection(&self) -> Mat4 {
        self.projection() * self.view()
    }

    /// `remap * Ps * Ms`: world -> texture coordinates `(u w, v w, z, w)`,
    /// ready for [`crate::ProjectiveLookup::of`].
    pub fn texture_matrix(&self) -> Mat4 {
        UNIT_SQUARE_REMAP * self.view_projection()
    }

    /// `remap * Ps * Ms * inverse(view)`: eye-space positions -> texture
    /// coordinates, the lecture's eye-linear texgen. `eye` is the camera's
    /// frame (eye -> world), so its matrix is the inverse of the camera's
    /// view matrix; a shader that shades in eye space then needs nothing
    /// but the eye-space position it already has.
    pub fn eye_texture_matrix(&self, eye: &Frame) -> Mat4 {
        self.texture_matrix() * eye.to_mat4()
    }
}
