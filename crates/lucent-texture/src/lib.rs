//! Textures on the CPU, ready for wgpu: loading by role, mip chains in linear
//! light, sampler presets, normal maps, cube maps and procedural textures.
//!
//! A [`Texture2d`] holds its texels exactly as they will be uploaded, with
//! [`Texture2d::descriptor`] and [`Texture2d::uploads`] giving lucent-gpu all
//! it needs, and decodes the same bytes on read ([`Texture2d::texel`],
//! [`Texture2d::sample`]) so a CPU reference samples what the shader samples.
//! The [`Role`] decides the colour space: colour is sRGB, normal maps and data
//! are linear. Nothing here touches a device, and bad input is a
//! [`TextureError`] naming the input and the problem, never a panic.
//!
//! From another project, on a clone of lucent (the README's "Using one crate
//! from another project"; `tests/consumer` builds this way in CI):
//!
//! ```toml
//! [dependencies]
//! lucent-texture = { path = "path/to/lucent/crates/lucent-texture" }
//! ```
//!
//! ```
//! use lucent_texture::{brick, sky_cube, SamplerPreset, glam::{Vec2, Vec3}};
//! let (albedo, normals) = brick(256)?;
//! let albedo = albedo.with_mips(); // 9 levels, averaged in linear light
//! let colour = albedo.sample(&SamplerPreset::TRILINEAR_REPEAT, Vec2::new(0.3, 0.7), 2.5);
//! let sky = sky_cube(64)?.sample(Vec3::new(0.0, 1.0, -1.0)); // linear RGB of the sky, up and ahead
//! # let _ = (normals, colour, sky);
//! # Ok::<(), lucent_texture::TextureError>(())
//! ```
//!
//! Where the conventions are stated: colour spaces on [`Role`], the sampling
//! rules on [`Texture2d::sample`], mip filtering on [`Texture2d::with_mips`],
//! the green channel on [`GreenConvention`], the cube face order,
//! orientation and tie rule on [`CubeMap`], the cross and panorama layouts on
//! [`CubeMap::from_horizontal_cross`] and [`CubeMap::from_equirect`].
//!
//! lucent-gpu uploads these textures; this crate depends on wgpu-types only,
//! never on wgpu, so it builds and tests without a GPU stack.

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod color;
mod cube;
mod cube_build;
mod cube_sampler;
mod error;
mod limits;
mod load;
mod mips;
mod normal;
mod procedural;
mod sampler;
mod sky;
mod texture;

pub use color::{f16_to_f32, f32_to_f16, linear_to_srgb, srgb_to_linear};
pub use cube::{CubeFace, CubeMap};
pub use cube_build::{equirect_direction, equirect_uv, load_cube_cross, load_cube_faces, load_equirect};
pub use error::TextureError;
pub use limits::TextureLimits;
pub use load::{decode, decode_with, load, load_hdr, load_jpeg, load_png, load_with};
pub use normal::{GreenConvention, decode_normal, decode_normal_value, encode_normal};
pub use procedural::{brick, checker, grid};
pub use sampler::{Filter, Sampled, SamplerPreset, Wrap};
pub use sky::sky_cube;
pub use texture::{MipLevel, Role, TexelFormat, Texture2d, Upload, mip_level_count};

pub use glam;
pub use wgpu_types;
