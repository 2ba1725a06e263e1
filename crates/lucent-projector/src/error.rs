//! Why a projector or a fitted frustum cannot be built.

use glam::Vec3;

/// A projector whose matrices would be singular or hold NaN. Every variant
/// names the value given and what to give instead.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum ProjectorError {
    /// The projector looks at its own position: no viewing direction.
    #[error(
        "projector at {position} looks at its own position; move the target away from the projector (or pass a direction)"
    )]
    AtTarget {
        /// The position (and target) given.
        position: Vec3,
    },
    /// The up vector is zero or parallel to the viewing direction, so the
    /// slide's rotation about that direction is undefined.
    #[error(
        "projector up vector {up} is zero or parallel to the viewing direction {direction}; pass an up vector that is not (for a projector looking straight down, Vec3::Z)"
    )]
    UpParallel {
        /// The up vector given.
        up: Vec3,
        /// The viewing direction (unit length).
        direction: Vec3,
    },
    /// The vertical field of view is not in (0, 180) degrees.
    #[error(
        "projector fov_y = {0} rad ({deg:.1} degrees) is outside (0, pi); pass a field of view between 0 and 180 degrees, such as 0.8 rad",
        deg = .0.to_degrees()
    )]
    FieldOfView(f32),
    /// The aspect ratio is not a positive finite number.
    #[error("projector aspect = {0} must be a positive finite width/height ratio, such as 1.0 for a square slide")]
    Aspect(f32),
    /// The depth range is empty, reversed, or (for a perspective lens)
    /// reaches the projector's centre.
    #[error(
        "projector depth range near = {near}, far = {far} is invalid; need 0 < near < far for a perspective lens and near < far for an orthographic one"
    )]
    DepthRange {
        /// The near distance given.
        near: f32,
        /// The far distance given.
        far: f32,
    },
    /// An orthographic window of zero or negative width or height.
    #[error(
        "orthographic window x [{left}, {right}], y [{bottom}, {top}] is empty; need left < right and bottom < top"
    )]
    Window {
        /// Left edge.
        left: f32,
        /// Right edge.
        right: f32,
        /// Bottom edge.
        bottom: f32,
        /// Top edge.
        top: f32,
    },
    /// A position, target, direction or bound holds NaN or Inf.
    #[error("projector {what} = {value} is not finite; pass finite coordinates")]
    NotFinite {
        /// Which input.
        what: &'static str,
        /// Its value.
        value: Vec3,
    },
    /// A frustum was to be fitted to no points, or to none in front of the light.
    #[error("cannot fit a light frustum: {0}; fit it to the bounds of the geometry that casts or receives shadows")]
    NothingToFit(&'static str),
}
