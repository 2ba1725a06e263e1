//! Rigid frames and the object -> world -> eye chain.

use glam::{Mat3, Mat4, Quat, Vec3};

/// A rigid-body transform: a rotation followed by a translation.
///
/// A `Frame` describes a coordinate system by where its origin and axes sit in
/// the parent's coordinates, the way the lecture talks about "the eye frame" or
/// "an object frame". Keeping the rotation as a quaternion (rather than a
/// general matrix) means a frame can never pick up scale or shear by accident,
/// and its inverse is exact and cheap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Orientation of the frame's axes, expressed in the parent's coordinates.
    pub rotation: Quat,
    /// Position of the frame's origin in the parent's coordinates.
    pub origin: Vec3,
}

impl Default for Frame {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Frame {
    /// The parent's own frame.
    pub const IDENTITY: Frame = Frame { rotation: Quat::IDENTITY, origin: Vec3::ZERO };

    /// A frame from its orientation and origin.
    pub fn new(rotation: Quat, origin: Vec3) -> Self {
        // A quaternion that drifted from unit length would scale; renormalise
        // once here instead of at every use.
        Self { rotation: rotation.normalize(), origin }
    }

    /// A frame translated by `origin`, axes aligned with the parent.
    pub fn from_translation(origin: Vec3) -> Self {
        Self::new(Quat::IDENTITY, origin)
    }

    /// A camera frame at `eye` whose -z axis points at `target` and whose +y
    /// axis leans towards `up`.
    ///
    /// Degenerate inputs never produce NaN: if `target == eye` the camera looks
    /// down the parent's -z, and if `up` is parallel to the viewing direction
    /// another up vector perpendicular to it is chosen.
    pub fn look_at(eye: Vec3, target: Vec3, up: Vec3) -> Self {
        let forward = (target - eye).try_normalize().unwrap_or(Vec3::NEG_Z);
        let right = forward.cross(up).try_normalize().unwrap_or_else(|| forward.any_orthonormal_vector());
        let true_up = right.cross(forward);
        // Columns are the frame's x, y, z axes; the camera looks down -z.
        let basis = Mat3::from_cols(right, true_up, -forward);
        Self::new(Quat::from_mat3(&basis), eye)
    }

    /// The matrix taking coordinates in this frame to the parent's.
    pub fn to_mat4(&self) -> Mat4 {
        Mat4::from_rotation_translation(self.rotation, self.origin)
    }

    /// The frame of the parent seen from this frame.
    pub fn inverse(&self) -> Frame {
        let rotation = self.rotation.inverse();
        Frame { rotation, origin: -(rotation * self.origin) }
    }

    /// `self * child`: the child's frame expressed in `self`'s parent.
    pub fn then(&self, child: &Frame) -> Frame {
        Frame::new(self.rotation * child.rotation, self.origin + self.rotation * child.origin)
    }

    /// A point given in this frame, expressed in the parent.
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        self.rotation * p + self.origin
    }

    /// A direction given in this frame, expressed in the parent.
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        self.rotation * v
    }

    /// The frame's axes (x, y, z) in the parent's coordinates.
    pub fn axes(&self) -> [Vec3; 3] {
        [self.rotation * Vec3::X, self.rotation * Vec3::Y, self.rotation * Vec3::Z]
    }
}

/// The matrix that carries normals through the affine map `m`.
///
/// Normals transform by the inverse transpose of the linear part of `m`, which
/// keeps them perpendicular to transformed tangents under non-uniform scale.
/// lucent uses the *cofactor* matrix (inverse transpose times the determinant)
/// with the determinant's sign: it has the same direction, needs no division,
/// so it stays finite even for a singular `m` (a scale of zero on one axis),
/// and it keeps normals pointing outwards under a mirroring transform. The
/// length of the result is therefore not preserved; shaders normalise anyway.
pub fn normal_matrix(m: Mat4) -> Mat3 {
    let l = Mat3::from_mat4(m);
    let (a, b, c) = (l.x_axis, l.y_axis, l.z_axis);
    let cofactor = Mat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
    let sign = if l.determinant() < 0.0 { -1.0 } else { 1.0 };
    cofactor * sign
}

/// The object -> world -> eye chain for one object seen by one camera.
///
/// Shaders receive `model_view` (object to eye) and its normal matrix, so all
/// lighting runs in the eye frame where the view vector is `-position`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectToEye {
    /// Object coordinates to eye coordinates.
    pub model_view: Mat4,
    /// Carries object-space normals to eye space (see [`normal_matrix`]).
    pub normal: Mat3,
}

impl ObjectToEye {
    /// Chains `object_to_world` (which may scale) with the camera's world frame.
    pub fn new(object_to_world: Mat4, eye: &Frame) -> Self {
        let model_view = eye.inverse().to_mat4() * object_to_world;
        Self { model_view, normal: normal_matrix(model_view) }
    }
}
