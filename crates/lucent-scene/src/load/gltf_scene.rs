//! A glTF file as its author placed it: every triangle primitive of every
//! node of its scene with the node's world matrix, the material each names,
//! and the encoded images those materials sample.
//!
//! [`super::load_gltf`] returns each mesh once in its own coordinates, which
//! is what a program placing meshes itself wants; a model from a modelling
//! tool is only right with its node hierarchy (a Y-up conversion at the
//! root, a scale of 0.01 from centimetres, a part instanced twice), so this
//! reads that too. Images are returned encoded, not decoded: whoever
//! decodes them (lucent-texture, under its size limits) checks the header
//! before allocating, and a model whose images are not needed costs nothing
//! to load.

use super::gltf_file::{FORMAT, Opened, open_document, read_primitive, uri_reference};
use super::{base64, finish, mesh_name, parse_error, read_file};
use crate::{Mesh, MeshLimits, SceneError};
use glam::Mat4;
use gltf::texture::{MagFilter, MinFilter, WrappingMode};
use std::collections::HashMap;
use std::path::Path;

/// A glTF scene's triangle geometry, placed, with what it is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct GltfScene {
    /// One part per triangle primitive per node that shows it, in the
    /// order of a depth-first walk of the scene's nodes.
    pub parts: Vec<GltfPart>,
    /// The file's materials, indexed by [`GltfPart::material`].
    pub materials: Vec<GltfMaterial>,
    /// The file's images, encoded (PNG or JPEG bytes), indexed by
    /// [`GltfTexture::image`].
    pub images: Vec<GltfImage>,
}

/// One primitive where one node puts it.
#[derive(Clone, Debug, PartialEq)]
pub struct GltfPart {
    /// The primitive in its mesh's own coordinates, completed as
    /// [`super::load_gltf`] completes it (normals, tangents, repairs).
    pub mesh: Mesh,
    /// The product of the node's matrix and all its ancestors'.
    pub to_world: Mat4,
    /// Index into [`GltfScene::materials`]; `None` is glTF's default
    /// material (white, not textured).
    pub material: Option<usize>,
}

/// What lucent reads of a glTF material: its base colour.
#[derive(Clone, Debug, PartialEq)]
pub struct GltfMaterial {
    /// The material's name in the file.
    pub name: Option<String>,
    /// `baseColorFactor`, linear RGBA.
    pub base_color: [f32; 4],
    /// `baseColorTexture`, multiplied by the factor.
    pub base_color_texture: Option<GltfTexture>,
}

/// A texture reference: which image, read how.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GltfTexture {
    /// Index into [`GltfScene::images`].
    pub image: usize,
    /// Which `TEXCOORD_n` set it reads (lucent reads set 0 only).
    pub tex_coord: u32,
    /// How it is filtered and wrapped.
    pub sampler: GltfSampler,
}

/// A glTF sampler in the terms of a GPU sampler.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GltfSampler {
    /// Along u.
    pub wrap_u: GltfWrap,
    /// Along v.
    pub wrap_v: GltfWrap,
    /// Magnification filter: linear (true) or nearest; glTF leaves it to
    /// the implementation when absent, and lucent takes linear.
    pub mag_linear: bool,
    /// Minification filter within a level: linear or nearest.
    pub min_linear: bool,
    /// Between mip levels: `None` reads level 0 only, `Some(linear)` picks
    /// or blends levels. Absent in the file, lucent takes trilinear.
    pub mip_linear: Option<bool>,
}

/// A glTF wrapping mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GltfWrap {
    /// `REPEAT`, glTF's default.
    Repeat,
    /// `CLAMP_TO_EDGE`.
    Clamp,
    /// `MIRRORED_REPEAT`.
    Mirror,
}

/// An image as the file stores it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GltfImage {
    /// The encoded bytes.
    pub bytes: Vec<u8>,
    /// The MIME type the file gives, or its data URI's, if any
    /// (`image/png`, `image/jpeg`).
    pub mime_type: Option<String>,
}

impl GltfImage {
    /// Whether the bytes are PNG or JPEG, the formats lucent's textures
    /// decode, by their signatures: a file's MIME type may be wrong or
    /// absent, and a WebP or KTX2 image (extensions lucent does not read)
    /// must not reach a decoder that would fail on it later, far from the
    /// file's name.
    pub fn is_readable(&self) -> bool {
        self.bytes.starts_with(b"\x89PNG\r\n\x1a\n") || self.bytes.starts_with(&[0xff, 0xd8, 0xff])
    }
}

impl GltfScene {
    /// Every part in world coordinates, as one mesh (indices offset),
    /// named after the file: what a renderer that draws the model as one
    /// object needs.
    pub fn world_mesh(&self, name: impl Into<String>) -> Mesh {
        let mut merged = Mesh { name: name.into(), vertices: Vec::new(), indices: Vec::new() };
        for part in &self.parts {
            let placed = part.mesh.transformed(part.to_world);
            let base = merged.vertices.len() as u32;
            merged.indices.extend(placed.indices.iter().map(|i| base + i));
            merged.vertices.extend(placed.vertices);
        }
        merged
    }
}

/// Reads a glTF or GLB file's default scene (or its first, or every mesh
/// unplaced when it has no scene) with the default [`super::GltfOptions`].
/// Checks as [`super::load_gltf`] does, and also: a node hierarchy with a
/// cycle is refused, the vertices placed in all may not pass
/// `limits.vertices` (a part instanced many times counts each time), and
/// image files must lie inside the model's folder.
pub fn load_gltf_scene(path: impl AsRef<Path>) -> Result<GltfScene, SceneError> {
    load_gltf_scene_with(path, super::GltfOptions::default())
}

/// [`load_gltf_scene`] with explicit options.
pub fn load_gltf_scene_with(path: impl AsRef<Path>, options: super::GltfOptions) -> Result<GltfScene, SceneError> {
    let path = path.as_ref();
    parse_gltf_scene(&read_file(path, &options.limits)?, path, options)
}

/// [`load_gltf_scene_with`] of bytes already in memory; `path` names the
/// file in messages and is where its buffers and images are looked for.
pub fn parse_gltf_scene(
    bytes: &[u8],
    path: impl AsRef<Path>,
    options: super::GltfOptions,
) -> Result<GltfScene, SceneError> {
    let path = path.as_ref();
    let Opened { document, buffers, base } = open_document(bytes, path, options)?;
    let err = |reason: String| parse_error(path, FORMAT, format!("{reason}; re-export the model as glTF 2.0"));
    let mut parts = Vec::new();
    let mut placed_vertices = 0u64;
    // Each primitive is read and completed once, however many nodes
    // instance it (tangent generation is the costly part of a load).
    let mut completed: HashMap<(usize, usize), Option<Mesh>> = HashMap::new();
    let mut place = |node: gltf::Node<'_>, to_world: Mat4| -> Result<(), SceneError> {
        let Some(mesh) = node.mesh() else { return Ok(()) };
        for primitive in mesh.primitives() {
            let key = (mesh.index(), primitive.index());
            if !completed.contains_key(&key) {
                let name = mesh_name(path, completed.len(), mesh.name());
                let at = |e: String| err(format!("mesh {} primitive {}: {e}", key.0, key.1));
                let read = read_primitive(&primitive, &buffers, name).map_err(at)?;
                let done = read.map(|(read, given)| finish(read, given)).transpose()?;
                completed.insert(key, done.filter(|m| !m.indices.is_empty()));
            }
            let Some(Some(mesh)) = completed.get(&key) else { continue };
            placed_vertices += mesh.vertices.len() as u64;
            MeshLimits::check(path, "placed vertices", placed_vertices, options.limits.vertices, "vertices")?;
            parts.push(GltfPart { mesh: mesh.clone(), to_world, material: primitive.material().index() });
        }
        Ok(())
    };
    match document.default_scene().or_else(|| document.scenes().next()) {
        Some(scene) => {
            // Depth-first with an explicit stack: a file may nest nodes
            // deeper than the thread's stack, and may (invalidly) make a
            // node its own ancestor, which a depth beyond the node count
            // proves.
            let limit = document.nodes().len();
            let mut stack: Vec<(gltf::Node<'_>, Mat4, usize)> =
                scene.nodes().map(|n| (n, Mat4::IDENTITY, 1)).collect::<Vec<_>>().into_iter().rev().collect();
            // A hierarchy that shares children (a DAG) is walked once per
            // path, which doubles with each shared level: bound the walk
            // as the placed vertices are bounded.
            let max_visits = (limit as u64).max(options.limits.vertices);
            let mut visits = 0u64;
            while let Some((node, parent, depth)) = stack.pop() {
                visits += 1;
                if visits > max_visits {
                    return Err(err(format!(
                        "its node hierarchy places nodes more than {max_visits} times (children shared at many levels)"
                    )));
                }
                if depth > limit {
                    return Err(err(format!(
                        "node {} is its own ancestor (the node hierarchy has a cycle)",
                        node.index()
                    )));
                }
                let to_world = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
                if !to_world.is_finite() {
                    return Err(err(format!("node {} has a transform that is not finite", node.index())));
                }
                let children: Vec<_> = node.children().collect();
                stack.extend(children.into_iter().rev().map(|c| (c, to_world, depth + 1)));
                place(node, to_world)?;
            }
        }
        None => {
            for node in document.nodes() {
                if node.mesh().is_some() {
                    place(node, Mat4::IDENTITY)?;
                }
            }
        }
    }
    if parts.is_empty() {
        return Err(SceneError::Empty { path: path.to_owned() });
    }
    let mut materials: Vec<GltfMaterial> = document.materials().map(material).collect();
    let images = document
        .images()
        .map(|image| match image.source() {
            gltf::image::Source::View { view, mime_type } => {
                let data = buffers.get(view.buffer().index()).map(|d| &d.0[..]).unwrap_or(&[]);
                let bytes = data
                    .get(view.offset()..view.offset() + view.length())
                    .ok_or_else(|| err(format!("image {} lies outside its buffer view's buffer", image.index())))?;
                Ok(GltfImage { bytes: bytes.to_vec(), mime_type: Some(mime_type.to_owned()) })
            }
            gltf::image::Source::Uri { uri, mime_type } => {
                let mut mime_type = mime_type.map(str::to_owned);
                let bytes = match uri.strip_prefix("data:") {
                    Some(data) => {
                        let (media, encoded) = data
                            .split_once(";base64,")
                            .ok_or_else(|| err(format!("image {} has a data URI that is not base64", image.index())))?;
                        mime_type = mime_type.or_else(|| (!media.is_empty()).then(|| media.to_owned()));
                        base64::decode(encoded).ok_or_else(|| {
                            err(format!("image {} has a data URI whose base64 is malformed", image.index()))
                        })?
                    }
                    None => {
                        let what = format!("image {}", image.index());
                        read_file(&uri_reference(path, &base, &what, uri, options)?, &options.limits)?
                    }
                };
                Ok(GltfImage { bytes, mime_type })
            }
        })
        .collect::<Result<Vec<_>, SceneError>>()?;
    for (k, image) in images.iter().enumerate() {
        if image.is_readable() {
            continue;
        }
        let what = image.mime_type.as_deref().map_or("neither PNG nor JPEG by its first bytes".to_owned(), |m| {
            format!("{m}, not PNG or JPEG by its first bytes")
        });
        let mut users = 0;
        for m in &mut materials {
            if m.base_color_texture.as_ref().is_some_and(|t| t.image == k) {
                m.base_color_texture = None;
                users += 1;
            }
        }
        log::warn!(
            "{}: image {k} is {what}, which lucent does not read; the {users} material(s) using it keep only their \
             base colour factor (convert the image to PNG or JPEG to see it)",
            path.display()
        );
    }
    Ok(GltfScene { parts, materials, images })
}

fn material(m: gltf::Material<'_>) -> GltfMaterial {
    let pbr = m.pbr_metallic_roughness();
    GltfMaterial {
        name: m.name().map(str::to_owned),
        base_color: pbr.base_color_factor(),
        base_color_texture: pbr.base_color_texture().map(|info| GltfTexture {
            image: info.texture().source().index(),
            tex_coord: info.tex_coord(),
            sampler: sampler(&info.texture().sampler()),
        }),
    }
}

fn sampler(s: &gltf::texture::Sampler<'_>) -> GltfSampler {
    let wrap = |w: WrappingMode| match w {
        WrappingMode::Repeat => GltfWrap::Repeat,
        WrappingMode::ClampToEdge => GltfWrap::Clamp,
        WrappingMode::MirroredRepeat => GltfWrap::Mirror,
    };
    let (min_linear, mip_linear) = match s.min_filter() {
        Some(MinFilter::Nearest) => (false, None),
        Some(MinFilter::Linear) => (true, None),
        Some(MinFilter::NearestMipmapNearest) => (false, Some(false)),
        Some(MinFilter::LinearMipmapNearest) => (true, Some(false)),
        Some(MinFilter::NearestMipmapLinear) => (false, Some(true)),
        Some(MinFilter::LinearMipmapLinear) | None => (true, Some(true)),
    };
    GltfSampler {
        wrap_u: wrap(s.wrap_s()),
        wrap_v: wrap(s.wrap_t()),
        mag_linear: !matches!(s.mag_filter(), Some(MagFilter::Nearest)),
        min_linear,
        mip_linear,
    }
}
