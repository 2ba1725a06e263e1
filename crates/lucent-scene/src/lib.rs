//! Meshes, cameras, lights and the scene description shared by the GPU
//! renderer and the CPU reference.
//!
//! A [`Scene`] holds only what a frame uses: meshes, objects that place a
//! mesh with a material, lights, an ambient term and a camera. Meshes come
//! from procedural generators or from OBJ and glTF files; every loader
//! returns a [`SceneError`] naming the file and the problem instead of
//! panicking on a bad file. What is safe to repair (triangles without area,
//! zero or NaN normals) is repaired and logged as a warning through the
//! `log` crate ([`Mesh::repair`]); install any logger to see it.
//!
//! glTF needs the `gltf` feature, which is on by default: a project that
//! reads only OBJ files or builds its meshes can turn it off
//! (`default-features = false`) and skip compiling the glTF parser.
//!
//! ```
//! use lucent_scene::{Mesh, Scene, Object, Camera, WorldLight, glam::Vec3};
//! let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0));
//! let sphere = scene.add_mesh(Mesh::sphere(1.0, 32, 16));
//! scene.objects.push(Object::new(sphere));
//! scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 2.0), Vec3::ONE));
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod camera;
mod error;
mod load;
mod lod;
mod mesh;
mod normals;
mod orbit;
mod procedural;
mod repair;
mod scene;
mod skybox;
mod tangents;
mod tessellation;
mod thin_lens;

pub use camera::{CUBE_FACES, Camera};
pub use error::SceneError;
#[cfg(feature = "gltf")]
pub use load::{
    GltfImage, GltfMaterial, GltfOptions, GltfPart, GltfSampler, GltfScene, GltfTexture, GltfWrap, load_gltf,
    load_gltf_scene, load_gltf_scene_with, load_gltf_with, parse_gltf, parse_gltf_scene, save_gltf,
};
pub use load::{MeshLimits, load_obj, load_obj_with, parse_obj, save_obj};
pub use lod::{LOD_MIN_TRIANGLES, Level, LevelsOfDetail, coarser_levels};
pub use mesh::{Aabb, Mesh, Vertex};
pub use orbit::Orbit;
pub use procedural::MAX_DIVISIONS;
pub use repair::Repairs;
pub use scene::{MeshId, Object, Scene, ShadowBias, ShadowFilter, ShadowLight, Slide, Surface, WorldLight};
pub use skybox::skybox_transform;
pub use tessellation::{ScreenTolerance, allowed_error, chord_error, pixels_per_unit};
pub use thin_lens::{ThinLens, circle_of_confusion, concentric_disk};

pub use glam;
