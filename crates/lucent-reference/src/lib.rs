//! The CPU ground truth: a ray tracer over lucent's scene description.
//!
//! Every real-time technique in lucent is measured against something exact.
//! For single shading evaluations that is the f64 half of `lucent_light`;
//! for whole images it is this crate. It traces the same [`lucent_scene::Scene`]
//! through the same camera (pixel centres, the same wgpu projection, near and
//! far clipping) with the same conventions as the GPU forward pass (vertex
//! normals carried by the normal matrix and interpolated, shading in eye
//! space by the object's `lucent_light` model, called rather than copied),
//! so that for a scene without shadows or reflections the two images agree.
//! Beyond the rasteriser it adds what the later lecture techniques
//! approximate: exact hard shadows from point and directional lights,
//! perfect mirrors and glass with exact Fresnel ([`lucent_scene::Surface`]),
//! Monte Carlo ambient occlusion, thin-lens depth of field, and a
//! per-wavelength path for dispersion and thin films ([`render_spectral`]).
//!
//! Renders are deterministic: every pixel draws from its own generator
//! seeded by `(seed, x, y)`, so the image is the same bit for bit on any
//! number of threads. Rows are rendered in parallel with rayon; a long
//! render shows a progress bar when stderr is a terminal.
//!
//! From another project (`lucent-reference` and `lucent-scene` as dependencies):
//!
//! ```
//! use lucent_reference::{render, RenderSettings, Uniform, glam::DVec3};
//! use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight, glam::Vec3};
//! let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0));
//! let sphere = scene.add_mesh(Mesh::sphere(1.0, 32, 16));
//! scene.objects.push(Object::new(sphere));
//! scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 2.0), Vec3::ONE));
//! let image = render(&scene, &RenderSettings::new(64, 64), &Uniform(DVec3::ZERO))?;
//! image.save_png(std::env::temp_dir().join("lucent-reference-sphere.png"))?;
//! # Ok::<(), lucent_reference::ReferenceError>(())
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

/// The arithmetic operators of an AVX lane type, `$lanes { simd: V3, v }`
/// (the walks' `Eight`, the batch shading's `Avx`), each the token's
/// intrinsic on the register.
#[cfg(target_arch = "x86_64")]
macro_rules! avx_operators {
    ($lanes:ident: $($trait:ident $method:ident $intrinsic:ident),+) => {$(
        impl std::ops::$trait for $lanes {
            type Output = $lanes;
            #[inline(always)]
            fn $method(self, o: $lanes) -> $lanes {
                $lanes { simd: self.simd, v: self.simd.avx.$intrinsic(self.v, o.v) }
            }
        }
    )+};
}

mod camera;
mod cie;
mod environment;
mod error;
mod geometry;
mod ray;
mod render;
#[cfg(target_arch = "x86_64")]
mod shade_lanes;
mod spectral;
mod textures;
mod visibility;

pub mod benchmark;
pub mod bvh;
pub mod sampling;

pub use bvh::LaneWidth;
pub use camera::{CameraRay, CameraRays, Lens};
pub use cie::{CIE_TABLE_MAX_NM, CIE_TABLE_MIN_NM, cie_1931, cie_1931_table};
pub use environment::{CubeEnvironment, Environment, EnvironmentCube, FaceColors, Uniform};
pub use error::ReferenceError;
pub use ray::{Ray, Rays4};
pub use render::{
    AoSettings, Background, Image, MAX_DEPTH, MAX_PIXELS, Prepared, RenderSettings, RenderStats, ambient_occlusion,
    render, render_textured, srgb_encode,
};
pub use spectral::{Dispersion, NoDispersion, SpectralSample, Spectrum, render_spectral, thin_film_color};
pub use textures::Textures;
pub use visibility::{DiscLight, light_visibility};

pub use glam;
