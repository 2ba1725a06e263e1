//! Slide projectors and light frusta for wgpu: the lecture's `Ps * Ms`, the
//! unit-square remap, eye-linear texture matrices, the projective lookup and
//! frusta fitted to a scene.
//!
//! A projector is a camera that throws an image instead of taking one. The
//! same matrices serve projector texture mapping (the slide lands wherever a
//! surface is, with no texture coordinates on the mesh) and shadow mapping
//! (the light's depth image is looked up the same way). This crate holds only
//! that geometry: glam and lucent-math, no GPU stack, so a renderer of any
//! kind can take it.
//!
//! ```
//! use lucent_projector::{Projector, ProjectiveLookup, glam::{Vec3, Vec4}};
//! let slide = Projector::perspective(Vec3::new(0.0, 3.0, 3.0), Vec3::ZERO, Vec3::Y, 0.8, 1.0, 0.5, 20.0)?;
//! let world_to_texture = slide.texture_matrix(); // remap * Ps * Ms
//! let q = world_to_texture * Vec4::new(0.0, 0.0, 0.0, 1.0); // the target lands mid-slide
//! assert!(matches!(ProjectiveLookup::of(q.as_dvec4()), ProjectiveLookup::Inside { uv, .. } if (uv - 0.5).abs().max_element() < 1e-6));
//! # Ok::<(), lucent_projector::ProjectorError>(())
//! ```
//!
//! Conventions: right-handed, the projector looks down its own -z like
//! lucent's cameras, clip depth is wgpu's [0, 1], and texture v grows
//! downwards (row 0 is the top of a wgpu texture), so the remap flips y.

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod error;
mod fit;
mod lens;
mod lookup;
mod projector;
mod remap;

pub use error::ProjectorError;
pub use fit::Bounds;
pub use lens::{Lens, orthographic_wgpu};
pub use lookup::ProjectiveLookup;
pub use projector::Projector;
pub use remap::UNIT_SQUARE_REMAP;

/// Re-exported so that users name the same `glam` version as lucent.
pub use glam;
