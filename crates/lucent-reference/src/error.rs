//! The one error type of the crate: every way a render can be refused.

use lucent_light::LightError;
use lucent_math::PerspectiveError;
use std::path::PathBuf;
use thiserror::Error;

/// Why a render could not be made or saved. Each message names the input
/// and says what to do; no input makes the tracer panic.
#[derive(Debug, Error)]
pub enum ReferenceError {
    /// Width or height is zero, or the image is too large to allocate.
    #[error(
        "image size {width}x{height} is invalid; width and height must be at least 1 \
         and width * height at most {max} pixels"
    )]
    ImageSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Largest pixel count accepted.
        max: u64,
    },
    /// A sample count of zero, which would average nothing.
    #[error("{what} = 0; it must be at least 1")]
    ZeroSamples {
        /// Which setting.
        what: &'static str,
    },
    /// An ambient-occlusion distance that is not a positive number.
    #[error(
        "ambient occlusion max_distance = {0} is invalid; use a positive distance in scene units \
         (f64::INFINITY for no limit)"
    )]
    AoDistance(f64),
    /// A light for [`crate::light_visibility`] that cannot be sampled.
    #[error("{0}")]
    Light(String),
    /// [`crate::ambient_occlusion`] was called without AO settings.
    #[error("ambient_occlusion needs settings.ao; set it to Some(AoSettings {{ samples, max_distance }})")]
    AoMissing,
    /// A thin lens that cannot focus.
    #[error(
        "lens aperture_radius = {aperture_radius}, focus_distance = {focus_distance} is invalid; \
         need a finite aperture_radius >= 0 (0 is a pinhole) and a finite focus_distance > 0"
    )]
    Lens {
        /// The aperture radius given.
        aperture_radius: f64,
        /// The focus distance given.
        focus_distance: f64,
    },
    /// A background colour with NaN or infinity in it.
    #[error("background colour {0:?} has a non-finite component; every component must be a finite number")]
    Background([f64; 3]),
    /// A recursion depth so large that a glass path tree could not finish.
    #[error(
        "max_depth = {depth} exceeds {max}; glass splits every path in two, so use a depth of at most {max} \
         (8 is plenty for most scenes)"
    )]
    MaxDepth {
        /// The depth given.
        depth: u32,
        /// The largest accepted.
        max: u32,
    },
    /// The camera's lens parameters cannot make a projection.
    #[error("scene camera: {0}")]
    Camera(#[source] PerspectiveError),
    /// The camera frame has a NaN or infinite component.
    #[error(
        "scene camera frame (rotation {rotation:?}, origin {origin:?}) is not finite or has a zero rotation; \
         build it with Frame::look_at or Frame::new"
    )]
    CameraFrame {
        /// The rotation quaternion.
        rotation: [f32; 4],
        /// The origin.
        origin: [f32; 3],
    },
    /// The scene's lights cannot be turned into eye-space lights.
    #[error("scene lights: {0}")]
    Lights(#[from] LightError),
    /// An object's mesh is not one of the scene's.
    #[error("object {object}: {source}")]
    Mesh {
        /// Index of the object in `Scene::objects`.
        object: usize,
        /// What is wrong with its handle.
        source: lucent_scene::SceneError,
    },
    /// A mesh that cannot be traced.
    #[error("object {object} uses mesh {mesh:?}: {reason}")]
    InvalidMesh {
        /// Index of the object in `Scene::objects`.
        object: usize,
        /// The mesh's name.
        mesh: String,
        /// What is wrong, and what to do.
        reason: String,
    },
    /// An object transform that produces non-finite positions.
    #[error(
        "object {object} has a transform that gives non-finite eye-space positions; \
         use a finite matrix (a zero scale is fine, NaN and infinity are not)"
    )]
    Transform {
        /// Index of the object in `Scene::objects`.
        object: usize,
    },
    /// More triangles than a 32-bit index can name.
    #[error("the scene has {count} triangles, more than the tracer's limit of 2^32 - 1; split or decimate it")]
    TooManyTriangles {
        /// How many there are.
        count: usize,
    },
    /// A dielectric whose index of refraction is not a positive number.
    #[error("object {object} is a dielectric with ior = {ior}; use a finite index of refraction > 0 (glass is 1.5)")]
    Ior {
        /// Index of the object in `Scene::objects`.
        object: usize,
        /// The ior given (or computed by a dispersion model).
        ior: f64,
    },
    /// An object's material has a field out of range (set directly).
    #[error("object {object} has an invalid material: {source}; build it with Material::new or fix the field")]
    Material {
        /// Its index in `Scene::objects`.
        object: usize,
        /// What is wrong with it.
        source: LightError,
    },
    /// A spectrum the spectral renderer cannot integrate over.
    #[error("spectrum: {0}")]
    Spectrum(String),
    /// The PNG could not be written.
    #[error("cannot write {path}: {source}; check that its folder exists and is writable")]
    Png {
        /// The file.
        path: PathBuf,
        /// What the encoder reported.
        source: image::ImageError,
    },
}
