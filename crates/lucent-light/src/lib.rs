//! Lighting models of the lecture, each as an f64 CPU reference beside its
//! WGSL twin.
//!
//! Every model lives in a pair of files with the same name: `diffuse.rs` and
//! `diffuse.wgsl`, `shiny.rs` and `shiny.wgsl`, and `common.rs` with
//! `common.wgsl` for the shared light and material types and the numeric
//! guards. The CPU half is the ground truth that GPU output is tested
//! against, and it is what the reference renderer shades with.
//!
//! All vectors are in the eye frame, as in the lecture: the eye is at the
//! origin, so the view vector of a point `p` is `-p`.
//!
//! ```
//! use lucent_light::{Light, Lights, Material, diffuse, glam::DVec3};
//! let lights = Lights::new(DVec3::ZERO, vec![Light::point(DVec3::new(0.0, 5.0, 0.0), DVec3::ONE)]).unwrap();
//! let red = Material::matte(DVec3::new(1.0, 0.0, 0.0));
//! let c = diffuse(DVec3::Y, DVec3::ZERO, &red, &lights); // lit from straight above
//! assert_eq!(c, DVec3::new(1.0, 0.0, 0.0));
//! ```

mod common;
mod diffuse;
mod error;
mod gpu;
mod inputs;
mod shiny;

pub use common::{Light, Lights, MAX_LIGHTS, Material, bounce, safe_normalize, safe_pow};
pub use diffuse::{diffuse, lambert};
pub use error::LightError;
pub use gpu::{GpuLight, GpuLights, GpuMaterial};
pub use inputs::{ModelInput, SplitMix64, random_inputs};
pub use shiny::{phong, shiny};

pub use glam;

/// The WGSL sources, in the order a shader must include them.
pub mod wgsl {
    /// Light and material structs, `safe_normalize`, `safe_pow`, `bounce`.
    pub const COMMON: &str = include_str!("common.wgsl");
    /// `lambert` and `diffuse`; needs [`COMMON`].
    pub const DIFFUSE: &str = include_str!("diffuse.wgsl");
    /// `phong` and `shiny`; needs [`COMMON`] and [`DIFFUSE`].
    pub const SHINY: &str = include_str!("shiny.wgsl");

    /// Every model in one module, ready to be prepended to an entry point.
    pub fn all_models() -> String {
        [COMMON, DIFFUSE, SHINY].join("\n")
    }
}

/// The lighting models a forward pipeline can be built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    /// Lambert: `color * max(0, n.l)`, no view vector.
    Diffuse,
    /// The lecture's Phong: diffuse plus `pow(max(0, B(l).v), e)` in a separate colour.
    Shiny,
}

impl Model {
    /// The WGSL function implementing this model, with the signature
    /// `fn(normal: vec3f, position: vec3f, material: Material, lights: Lights) -> vec3f`.
    pub fn wgsl_function(self) -> &'static str {
        match self {
            Model::Diffuse => "diffuse",
            Model::Shiny => "shiny",
        }
    }

    /// The CPU reference of this model.
    pub fn shade(
        self,
        normal: glam::DVec3,
        position: glam::DVec3,
        material: &Material,
        lights: &Lights,
    ) -> glam::DVec3 {
        match self {
            Model::Diffuse => diffuse(normal, position, material, lights),
            Model::Shiny => shiny(normal, position, material, lights),
        }
    }
}
