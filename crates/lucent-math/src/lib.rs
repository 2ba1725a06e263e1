//! Frames and the transforms of the lecture's "basic setup".
//!
//! Shading in lucent happens in eye space, as in the lecture: the eye sits at
//! the origin looking down -z, so the view vector of a surface point `p` is
//! simply `-p`. This crate holds the small amount of linear algebra needed to
//! get there (object -> world -> eye), to carry normals correctly through a
//! non-uniform scale, and the bounce vector of equation (1).
//!
//! It depends on `glam` alone, so another project can take it without any GPU
//! stack:
//!
//! ```
//! use lucent_math::{bounce, Frame, glam::{Vec3, Quat}};
//! let n = Vec3::Y;
//! let b = bounce(Vec3::new(1.0, 1.0, 0.0), n); // mirror about n
//! assert!((b - Vec3::new(-1.0, 1.0, 0.0)).length() < 1e-6);
//! let eye = Frame::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y);
//! let view = eye.inverse().to_mat4(); // world -> eye
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod bounce;
mod frame;
mod projection;
mod sampler;

pub use bounce::{bounce, bounce_f64};
pub use frame::{Frame, ObjectToEye, normal_matrix};
pub use projection::{Perspective, PerspectiveError, perspective_wgpu};
pub use sampler::{CubeSampler, TextureSampler};

/// Re-exported so that users name the same `glam` version as lucent.
pub use glam;
