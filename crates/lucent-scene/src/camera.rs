//! A pinhole camera: a frame in the world plus a lens.

use glam::{Mat4, Vec2, Vec3, Vec4};
use lucent_math::{Frame, Perspective, PerspectiveError};

/// A camera placed in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye frame in world coordinates; the eye looks down its -z.
    pub frame: Frame,
    /// Projection parameters.
    pub lens: Perspective,
    /// Mirror the image left to right. Cube-map faces need it: their
    /// layout is left-handed (seen from inside, each face is a mirror
    /// image), which no rotation of a right-handed camera produces. A
    /// mirrored image also reverses triangle winding, which renderers must
    /// account for when culling.
    pub mirrored: bool,
    /// The image plane's shear: a pinhole moved across a lens aperture by
    /// `offset` (eye x, y) keeps the plane at distance `F` where it was by
    /// shearing its frustum by `offset / F` ([`Camera::through_lens`]). Zero
    /// for an ordinary camera.
    pub shear: Vec2,
}

/// The cube-map face table of Vulkan, WebGPU and OpenGL, for face index
/// 0..6 (+X, -X, +Y, -Y, +Z, -Z): the face's axis, then the directions in
/// which its texel column (s) and row (t) grow. It is the table lucent-texture
/// documents on `CubeMap`, and a test checks the two agree.
pub const CUBE_FACES: [(Vec3, Vec3, Vec3); 6] = [
    (Vec3::X, Vec3::NEG_Z, Vec3::NEG_Y),
    (Vec3::NEG_X, Vec3::Z, Vec3::NEG_Y),
    (Vec3::Y, Vec3::X, Vec3::Z),
    (Vec3::NEG_Y, Vec3::X, Vec3::NEG_Z),
    (Vec3::Z, Vec3::X, Vec3::NEG_Y),
    (Vec3::NEG_Z, Vec3::NEG_X, Vec3::NEG_Y),
];

impl Camera {
    /// A 45-degree camera at `eye` looking at `target` with the given aspect.
    pub fn looking_at(eye: Vec3, target: Vec3, aspect: f32) -> Self {
        Self {
            frame: Frame::look_at(eye, target, Vec3::Y),
            lens: Perspective { fov_y: 45f32.to_radians(), aspect, near: 0.1, far: 100.0 },
            mirrored: false,
            shear: Vec2::ZERO,
        }
    }

    /// The camera that renders face `face` (0..6, +X..-Z) of a cube map
    /// seen from `center`: 90 degrees square, looking along the face's
    /// axis, so that pixel (x, y) of its image is texel (x, y) of the face.
    /// `face` is taken modulo 6.
    pub fn cube_face(center: Vec3, face: usize, near: f32, far: f32) -> Self {
        let (axis, s, t) = CUBE_FACES[face % 6];
        // Image up is where t shrinks; a right-handed frame then has its x
        // along -s, and the mirrored projection turns the image back so
        // that x grows along s.
        let up = -t;
        let back = -axis;
        let right = up.cross(back);
        debug_assert!(right.abs_diff_eq(-s, 1e-6));
        let rotation = glam::Quat::from_mat3(&glam::Mat3::from_cols(right, up, back));
        Self {
            frame: Frame::new(rotation, center),
            lens: Perspective { fov_y: std::f32::consts::FRAC_PI_2, aspect: 1.0, near, far },
            mirrored: true,
            shear: Vec2::ZERO,
        }
    }

    /// The camera at a projector or shadow light, seeing what its depth
    /// pass sees (an orthographic lens is shown through a 1-radian
    /// perspective from its pose), for an image of `aspect`.
    pub fn at_projector(projector: &lucent_projector::Projector, aspect: f32) -> Self {
        use lucent_projector::Lens;
        let (fov_y, near, far) = match projector.lens() {
            Lens::Perspective { fov_y, near, far, .. } => (fov_y, near, far),
            Lens::Orthographic { near, far, .. } => (1.0, near.max(0.01), far),
        };
        Self {
            frame: projector.frame(),
            lens: Perspective { fov_y, aspect, near, far },
            mirrored: false,
            shear: Vec2::ZERO,
        }
    }

    /// World -> eye.
    pub fn view(&self) -> Mat4 {
        self.frame.inverse().to_mat4()
    }

    /// Eye -> clip (wgpu depth), mirrored left to right if `mirrored`, its
    /// frustum sheared by `shear`.
    pub fn projection(&self) -> Result<Mat4, PerspectiveError> {
        let shear = Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(-self.shear.x, -self.shear.y, 1.0, 0.0), Vec4::W);
        let p = self.lens.to_mat4()? * shear;
        Ok(if self.mirrored { Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)) * p } else { p })
    }

    /// This camera's pinhole moved to point `offset` (eye x, y) of a lens
    /// aperture, looking through the same window on the plane at eye depth
    /// `focus`: points on that plane land on the same pixels, everything
    /// else shifts in proportion to its distance from it. Averaging such
    /// frames over the aperture is the accumulation depth of field.
    pub fn through_lens(&self, offset: Vec2, focus: f32) -> Camera {
        let mut c = *self;
        c.frame.origin += self.frame.rotation * offset.extend(0.0);
        c.shear = offset / focus;
        c
    }
}
