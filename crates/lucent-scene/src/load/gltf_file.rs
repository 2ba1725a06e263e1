//! glTF 2.0 (`.gltf` with its buffers, or `.glb`), read through the `gltf`
//! crate's parser and validator.
//!
//! Buffers are loaded with `gltf::import_buffers` rather than `gltf::import`,
//! which would also decode every texture image that lucent does not use.
//! Before the `gltf` crate reads anything, this module checks the inputs on
//! which it would panic: see [`check_glb_header`], [`check_position_indices`],
//! [`check_buffer_uris`] and [`check_accessor`].

use super::{Given, base64, check_savable, finish, mesh_name, parse_error, read_file, write_file};
use crate::{Aabb, Mesh, MeshLimits, SceneError, Vertex};
use glam::Vec3;
use gltf::accessor::{Accessor, DataType, Dimensions};
use gltf::buffer;
use gltf::mesh::{Mode, Primitive, Semantic};
use std::io::{self, Write};
use std::path::Path;

pub(super) const FORMAT: &str = "glTF";

/// glTF's tangent `w` relative to this crate's. glTF normal textures put +y
/// up in the image, that is towards -v since glTF's UV origin is the top
/// left, so a glTF bitangent `w * cross(n, t)` points along -v where
/// lucent's points along +v (the MikkTSpace output for UVs as stored). The
/// loader and writer multiply `w` by this, so files stay glTF-conformant.
const GLTF_W: f32 = -1.0;

/// Reads every triangle primitive of every mesh in a glTF or GLB file, as one
/// mesh each, named `path#k (mesh name)`.
///
/// Meshes are returned in their own (mesh-local) coordinates: node
/// transforms are not applied, and a mesh that several nodes instance comes
/// back once, because lucent places meshes with [`crate::Object`]s itself.
/// Triangle strips and fans become lists; points and lines are skipped.
/// Only POSITION, NORMAL, TEXCOORD_0, TANGENT and the indices are read; UVs
/// are kept as stored (origin top left). Missing normals are computed as
/// smooth normals ([`Mesh::compute_normals`]), and then, as the glTF
/// specification asks, stored tangents are ignored and recomputed; missing
/// tangents are computed with MikkTSpace ([`Mesh::compute_tangents`]).
/// Stored tangents have their `w` negated into this crate's convention (see
/// [`save_gltf`]). Sparse accessors are refused with an error. Triangles
/// without area are removed and zero or NaN normals replaced
/// ([`Mesh::repair`], logged as a warning with the counts); NaN or infinite
/// positions and UVs are refused with [`SceneError::InvalidMesh`].
///
/// Buffer URIs must stay inside the model's folder (see [`GltfOptions`]).
pub fn load_gltf(path: impl AsRef<Path>) -> Result<Vec<Mesh>, SceneError> {
    load_gltf_with(path, GltfOptions::default())
}

/// How far a glTF file's references may reach.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GltfOptions {
    /// Buffers may be data: URIs or files inside the model's folder only
    /// (no `../`, absolute paths, `file:` URIs, or links leading out), so
    /// that a model from elsewhere cannot make lucent read any file on the
    /// machine. On by default; turn it off only for files you trust.
    pub confine_to_folder: bool,
    /// The file size and the vertex and index counts its accessors may
    /// claim, checked before any buffer is read.
    pub limits: MeshLimits,
}

impl Default for GltfOptions {
    fn default() -> Self {
        Self { confine_to_folder: true, limits: MeshLimits::default() }
    }
}

/// [`load_gltf`] with explicit [`GltfOptions`].
pub fn load_gltf_with(path: impl AsRef<Path>, options: GltfOptions) -> Result<Vec<Mesh>, SceneError> {
    let path = path.as_ref();
    parse_gltf(&read_file(path, &options.limits)?, path, options)
}

/// [`load_gltf_with`] of a file's bytes already in memory (`.gltf` JSON or
/// `.glb`); `path` names it in messages and is where its external buffers
/// are looked for (inside its folder, under `options`).
pub fn parse_gltf(bytes: &[u8], path: impl AsRef<Path>, options: GltfOptions) -> Result<Vec<Mesh>, SceneError> {
    let path = path.as_ref();
    let Opened { document, buffers, .. } = open_document(bytes, path, options)?;
    let err = |reason: String| parse_error(path, FORMAT, format!("{reason}; re-export the model as glTF 2.0"));
    let mut meshes = Vec::new();
    for mesh in document.meshes() {
        for primitive in mesh.primitives() {
            let name = mesh_name(path, meshes.len(), mesh.name());
            let at = |e: String| err(format!("mesh {} primitive {}: {e}", mesh.index(), primitive.index()));
            if let Some((read, given)) = read_primitive(&primitive, &buffers, name).map_err(at)? {
                meshes.push(finish(read, given)?);
            }
        }
    }
    // A mesh whose every triangle had no area is empty after its repair.
    meshes.retain(|m| !m.indices.is_empty());
    if meshes.is_empty() {
        return Err(SceneError::Empty { path: path.to_owned() });
    }
    Ok(meshes)
}

/// A glTF document that passed the checks before its buffers were read,
/// with its buffers and the folder they were read from.
pub(super) struct Opened {
    pub(super) document: gltf::Document,
    pub(super) buffers: Vec<buffer::Data>,
    pub(super) base: std::path::PathBuf,
}

/// Parses and validates `bytes` and reads the buffers, after every check
/// that keeps the `gltf` crate from panicking or reading outside the
/// model's folder: what [`parse_gltf`] and [`super::parse_gltf_scene`]
/// share.
pub(super) fn open_document(bytes: &[u8], path: &Path, options: GltfOptions) -> Result<Opened, SceneError> {
    MeshLimits::check(path, "bytes", bytes.len() as u64, options.limits.file_bytes, "file_bytes")?;
    let err = |reason: String| parse_error(path, FORMAT, format!("{reason}; re-export the model as glTF 2.0"));
    if bytes.is_empty() {
        return Err(err("the file is empty".into()));
    }
    check_glb_header(bytes).map_err(err)?;
    let gltf::Gltf { document, blob } =
        gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| err(describe(e)))?;
    check_required_extensions(document.as_json()).map_err(|reason| parse_error(path, FORMAT, reason))?;
    check_position_indices(document.as_json()).map_err(err)?;
    check_counts(document.as_json(), path, &options.limits)?;
    let document = gltf::Document::from_json(document.into_json()).map_err(|e| err(describe(e)))?;
    let base = path.parent().unwrap_or(Path::new(".")).to_owned();
    check_buffer_uris(&document, path, &base, options)?;
    let buffers =
        gltf::import_buffers(&document, Some(&base), blob).map_err(|e| err(format!("cannot load its buffers: {e}")))?;
    Ok(Opened { document, buffers, base })
}

/// Writes `mesh` as a self-contained `.gltf` (JSON) file whatever the
/// extension of `path`: one mesh, node and scene, and one buffer embedded as
/// a base64 data URI, so that the file can be moved or attached alone.
/// POSITION, NORMAL, TEXCOORD_0 (as stored), TANGENT and u32 indices;
/// [`load_gltf`] reads back exactly the same vertices and indices.
///
/// Tangent `w` is written negated, and negated again on loading: glTF's
/// normal textures put +y up in the image, towards -v, so a glTF bitangent
/// `w * cross(n, t)` points along -v where this crate's points along +v.
pub fn save_gltf(mesh: &Mesh, path: impl AsRef<Path>) -> Result<(), SceneError> {
    let path = path.as_ref();
    check_savable(mesh)?;
    write_file(path, |mut out| write_gltf(mesh, &mut out))
}

/// `gltf`'s error, said as what is wrong with the file.
fn describe(e: gltf::Error) -> String {
    match e {
        gltf::Error::Deserialize(e) => format!("its JSON does not describe a glTF asset: {e}"),
        gltf::Error::Binary(e) => format!("its GLB container is damaged: {e}"),
        // The validation list ends each entry with a semicolon.
        e => e.to_string().trim_end_matches(';').to_owned(),
    }
}

/// A file may only be read by a loader that knows every extension it marks
/// required (the glTF specification, 3.12): compressed geometry (Draco,
/// meshopt), quantised attributes or texture transforms read without their
/// extension give wrong triangles or wrong texels, not a worse picture.
/// lucent reads no extension, so each required one is refused by name.
fn check_required_extensions(root: &gltf::json::Root) -> Result<(), String> {
    match root.extensions_required.as_slice() {
        [] => Ok(()),
        names => Err(format!(
            "it requires the extension(s) {}, which lucent does not read; re-export the model \
             without them (for Draco or meshopt, turn off the exporter's compression)",
            names.join(", ")
        )),
    }
}

/// `gltf` subtracts the 12 header bytes from the length a GLB header
/// declares without checking it first, which panics in a debug build.
fn check_glb_header(bytes: &[u8]) -> Result<(), String> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let Some(length) = bytes.get(8..12).and_then(|b| b.try_into().ok()).map(u32::from_le_bytes) else {
        return Err(format!("its GLB header is cut short after {} of 12 bytes", bytes.len()));
    };
    if length < 12 {
        return Err(format!("its GLB header declares a total length of {length} bytes, less than the header itself"));
    }
    Ok(())
}

/// `gltf`'s validator looks up each primitive's POSITION accessor by
/// indexing, before it checks that the index exists, and so panics on a
/// dangling one; this runs first and reports it.
fn check_position_indices(root: &gltf::json::Root) -> Result<(), String> {
    use gltf::json::mesh::Semantic;
    use gltf::json::validation::Checked;
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            if let Some(index) = primitive.attributes.get(&Checked::Valid(Semantic::Positions))
                && index.value() >= root.accessors.len()
            {
                return Err(format!(
                    "mesh {m} primitive {p}: its POSITION refers to accessor {}, but the file has {} accessors",
                    index.value(),
                    root.accessors.len()
                ));
            }
        }
    }
    Ok(())
}

/// The vertex and index counts each primitive's accessors claim, against
/// `limits`, before any buffer is read (a POSITION accessor of count 2^31
/// fails here, not in an allocation).
fn check_counts(root: &gltf::json::Root, path: &Path, limits: &MeshLimits) -> Result<(), SceneError> {
    use gltf::json::mesh::Semantic;
    use gltf::json::validation::Checked;
    let count = |index: usize| root.accessors.get(index).map_or(0, |a| a.count.0);
    for mesh in &root.meshes {
        for primitive in &mesh.primitives {
            for (semantic, index) in &primitive.attributes {
                if matches!(semantic, Checked::Valid(Semantic::Positions)) {
                    MeshLimits::check(path, "vertices", count(index.value()), limits.vertices, "vertices")?;
                }
            }
            if let Some(index) = &primitive.indices {
                MeshLimits::check(path, "indices", count(index.value()), limits.indices, "indices")?;
            }
        }
    }
    Ok(())
}

/// Checks each buffer a glTF file keeps in a file beside it. `gltf` unwraps
/// the %-decoding of the URI, which panics when the escapes are not UTF-8;
/// and its error for a missing file does not say which file, where this one
/// names it.
fn check_buffer_uris(
    document: &gltf::Document,
    path: &Path,
    base: &Path,
    options: GltfOptions,
) -> Result<(), SceneError> {
    for buffer in document.buffers() {
        let buffer::Source::Uri(uri) = buffer.source() else { continue };
        if uri.starts_with("data:") {
            continue;
        }
        if uri.contains(':') {
            // `file:` (which `gltf` reads, absolute paths included) or a
            // scheme `gltf` reports as an error itself.
            if options.confine_to_folder {
                return Err(outside(path, base, uri));
            }
            continue;
        }
        uri_reference(path, base, &format!("buffer {}", buffer.index()), uri, options)?;
    }
    Ok(())
}

fn outside(path: &Path, base: &Path, uri: &str) -> SceneError {
    SceneError::OutsideFolder {
        path: path.to_owned(),
        uri: uri.to_owned(),
        folder: if base.as_os_str().is_empty() { Path::new(".").to_owned() } else { base.to_owned() },
    }
}

/// The file a relative URI of the model at `path` names, once it is known
/// to exist, to be a file and (under `options`) to lie inside `base`, the
/// model's folder: buffers and images alike.
pub(super) fn uri_reference(
    path: &Path,
    base: &Path,
    what: &str,
    uri: &str,
    options: GltfOptions,
) -> Result<std::path::PathBuf, SceneError> {
    if uri.contains(':') {
        if options.confine_to_folder {
            return Err(outside(path, base, uri));
        }
        let reason =
            format!("{what} has the URI `{uri}`, which names a scheme lucent does not read; use a relative path");
        return Err(parse_error(path, FORMAT, reason));
    }
    let Some(relative) = percent_decode(uri) else {
        let reason = format!("{what} has the URI `{uri}`, whose %-escapes are not UTF-8; rename the file");
        return Err(parse_error(path, FORMAT, reason));
    };
    let escapes = Path::new(&relative)
        .components()
        .any(|c| !matches!(c, std::path::Component::Normal(_) | std::path::Component::CurDir));
    if options.confine_to_folder && (escapes || relative.starts_with('\\')) {
        return Err(outside(path, base, uri));
    }
    let referenced = base.join(relative);
    let problem = match std::fs::metadata(&referenced) {
        Ok(meta) if meta.is_file() => {
            if options.confine_to_folder && !inside(&referenced, base) {
                return Err(outside(path, base, uri)); // a link that leads out of the folder
            }
            return Ok(referenced);
        }
        Ok(_) => io::Error::new(io::ErrorKind::InvalidInput, "it is not a file"),
        Err(e) => e,
    };
    Err(SceneError::MissingReference { path: path.to_owned(), referenced, source: problem })
}

/// Whether `file`, links resolved, lies in `folder`, links resolved.
fn inside(file: &Path, folder: &Path) -> bool {
    let folder = if folder.as_os_str().is_empty() { Path::new(".") } else { folder };
    match (file.canonicalize(), folder.canonicalize()) {
        (Ok(f), Ok(d)) => f.starts_with(d),
        _ => false,
    }
}

/// Decodes `%xx` escapes the way the `urlencoding` crate behind `gltf` does
/// (a `%` without two hex digits stays as it is); `None` when the result is
/// not UTF-8.
fn percent_decode(uri: &str) -> Option<String> {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |k: usize| bytes.get(k).and_then(|b| char::from(*b).to_digit(16));
        match (bytes[i], hex(i + 1), hex(i + 2)) {
            (b'%', Some(hi), Some(lo)) => {
                out.push((hi * 16 + lo) as u8);
                i += 3;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8(out).ok()
}

/// Checks an accessor before `gltf` reads it: its reader hits
/// `unreachable!` on an unexpected component type, and in a debug build it
/// asserts on a mismatched element size or stride and overflows on a zero
/// count. Checking here turns each of those into an error that says which
/// accessor is wrong.
fn check_accessor(
    a: &Accessor,
    what: &str,
    types: &[DataType],
    dims: Dimensions,
    buffers: &[buffer::Data],
) -> Result<(), String> {
    let id = format!("its {what} accessor {}", a.index());
    if !types.contains(&a.data_type()) || a.dimensions() != dims {
        let wanted: Vec<String> = types.iter().map(|t| format!("{t:?}")).collect();
        return Err(format!(
            "{id} holds {:?} {:?} values, where lucent reads {} {dims:?} values",
            a.data_type(),
            a.dimensions(),
            wanted.join(" or ")
        ));
    }
    if a.sparse().is_some() {
        return Err(format!("{id} is sparse, which lucent does not read"));
    }
    let Some(view) = a.view() else {
        return Err(format!("{id} has no buffer view"));
    };
    if a.count() == 0 {
        return Err(format!("{id} is empty"));
    }
    let size = a.size();
    let stride = view.stride().unwrap_or(size);
    if stride < size {
        return Err(format!("{id} has a stride of {stride} bytes, less than its {size}-byte elements"));
    }
    let end =
        stride.checked_mul(a.count() - 1).and_then(|b| b.checked_add(size)).and_then(|b| b.checked_add(a.offset()));
    if end.is_none_or(|end| end > view.length()) {
        return Err(format!("{id} reaches past the end of its buffer view {}", view.index()));
    }
    let available = buffers.get(view.buffer().index()).map_or(0, |d| d.len());
    if view.offset().checked_add(view.length()).is_none_or(|end| end > available) {
        return Err(format!("buffer view {} reaches past the end of buffer {}", view.index(), view.buffer().index()));
    }
    Ok(())
}

/// One primitive as a mesh still to [`finish`], or `None` for points and lines.
pub(super) fn read_primitive(
    p: &Primitive,
    buffers: &[buffer::Data],
    name: String,
) -> Result<Option<(Mesh, Given)>, String> {
    let mode = p.mode();
    if !matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan) {
        return Ok(None);
    }
    let position = p.get(&Semantic::Positions).ok_or("it has no POSITION attribute")?;
    check_accessor(&position, "POSITION", &[DataType::F32], Dimensions::Vec3, buffers)?;
    let optional = [
        (Semantic::Normals, "NORMAL", &[DataType::F32][..], Dimensions::Vec3),
        (Semantic::TexCoords(0), "TEXCOORD_0", &[DataType::F32, DataType::U8, DataType::U16][..], Dimensions::Vec2),
        (Semantic::Tangents, "TANGENT", &[DataType::F32][..], Dimensions::Vec4),
    ];
    for (semantic, what, types, dims) in optional {
        if let Some(a) = p.get(&semantic) {
            check_accessor(&a, what, types, dims, buffers)?;
            if a.count() != position.count() {
                return Err(format!("it has {} {what} values for {} positions", a.count(), position.count()));
            }
        }
    }
    if let Some(a) = p.indices() {
        check_accessor(&a, "index", &[DataType::U8, DataType::U16, DataType::U32], Dimensions::Scalar, buffers)?;
    }

    let reader = p.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
    let unreadable = |what: &str| format!("its {what} data cannot be read");
    let positions: Vec<[f32; 3]> = reader.read_positions().ok_or_else(|| unreadable("POSITION"))?.collect();
    let normals: Option<Vec<[f32; 3]>> = reader.read_normals().map(Iterator::collect);
    let uvs: Option<Vec<[f32; 2]>> = reader.read_tex_coords(0).map(|t| t.into_f32().collect());
    let tangents: Option<Vec<[f32; 4]>> = reader.read_tangents().map(Iterator::collect);
    let n = positions.len();
    let given = Given { normals: normals.is_some(), uvs: uvs.is_some(), tangents: tangents.is_some() };
    if normals.is_none() {
        // Said, not silent: glTF's rule for a primitive without normals is
        // flat ones, and lucent makes smooth ones. (An OBJ without normals,
        // a scan like the bunny, is the usual case there and says nothing.)
        log::warn!(
            "mesh {name}: it has no NORMAL attribute; computed smooth normals from its faces where glTF asks for \
             flat ones (export normals to choose the shading)"
        );
    }
    let vertices = (0..n)
        .map(|i| Vertex {
            position: positions[i],
            normal: normals.as_ref().and_then(|v| v.get(i)).copied().unwrap_or_default(),
            uv: uvs.as_ref().and_then(|v| v.get(i)).copied().unwrap_or_default(),
            tangent: tangents.as_ref().and_then(|v| v.get(i)).map_or([0.0; 4], |&[x, y, z, w]| [x, y, z, w * GLTF_W]),
        })
        .collect();
    let listed: Vec<u32> = match reader.read_indices() {
        Some(indices) => indices.into_u32().collect(),
        None => (0..n as u32).collect(),
    };
    Ok(Some((Mesh { name, vertices, indices: triangle_list(mode, listed) }, given)))
}

/// The triangles of a list, strip or fan as a list, in the glTF
/// specification's winding for each.
fn triangle_list(mode: Mode, i: Vec<u32>) -> Vec<u32> {
    let corners = i.len().saturating_sub(2);
    match mode {
        Mode::TriangleStrip => (0..corners)
            .flat_map(|k| if k % 2 == 0 { [i[k], i[k + 1], i[k + 2]] } else { [i[k], i[k + 2], i[k + 1]] })
            .collect(),
        Mode::TriangleFan => (0..corners).flat_map(|k| [i[k + 1], i[k + 2], i[0]]).collect(),
        _ => i,
    }
}

fn write_gltf(mesh: &Mesh, out: &mut impl Write) -> io::Result<()> {
    let n = mesh.vertices.len();
    let mut bin: Vec<u8> = Vec::with_capacity(n * std::mem::size_of::<Vertex>() + 4 * mesh.indices.len());
    let mut views = Vec::new();
    let mut view = |bin: &mut Vec<u8>, data: &[u8]| {
        views.push((bin.len(), data.len()));
        bin.extend_from_slice(data);
    };
    let column = |f: fn(&Vertex) -> Vec<f32>| -> Vec<u8> {
        mesh.vertices.iter().flat_map(f).flat_map(f32::to_le_bytes).collect()
    };
    view(&mut bin, &column(|v| v.position.to_vec()));
    view(&mut bin, &column(|v| v.normal.to_vec()));
    view(&mut bin, &column(|v| v.uv.to_vec()));
    view(
        &mut bin,
        &column(|v| {
            let [x, y, z, w] = v.tangent;
            vec![x, y, z, w * GLTF_W]
        }),
    );
    let indices: Vec<u8> = mesh.indices.iter().flat_map(|i| i.to_le_bytes()).collect();
    view(&mut bin, &indices);

    let bounds = mesh.bounds().unwrap_or(Aabb { min: Vec3::ZERO, max: Vec3::ZERO });
    let list = |v: Vec3| format!("[{}, {}, {}]", v.x, v.y, v.z);
    let m = mesh.indices.len();
    writeln!(out, "{{")?;
    writeln!(out, r#"  "asset": {{ "version": "2.0", "generator": "lucent-scene" }},"#)?;
    writeln!(out, r#"  "scene": 0, "scenes": [{{ "nodes": [0] }}], "nodes": [{{ "mesh": 0 }}],"#)?;
    writeln!(out, r#"  "meshes": [{{ "name": {}, "primitives": [{{"#, json_string(&mesh.name))?;
    writeln!(out, r#"    "attributes": {{ "POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3 }},"#)?;
    writeln!(out, r#"    "indices": 4, "mode": 4 }}] }}],"#)?;
    writeln!(out, r#"  "accessors": ["#)?;
    let (min, max) = (list(bounds.min), list(bounds.max));
    writeln!(
        out,
        r#"    {{ "bufferView": 0, "componentType": 5126, "count": {n}, "type": "VEC3", "min": {min}, "max": {max} }},"#
    )?;
    writeln!(out, r#"    {{ "bufferView": 1, "componentType": 5126, "count": {n}, "type": "VEC3" }},"#)?;
    writeln!(out, r#"    {{ "bufferView": 2, "componentType": 5126, "count": {n}, "type": "VEC2" }},"#)?;
    writeln!(out, r#"    {{ "bufferView": 3, "componentType": 5126, "count": {n}, "type": "VEC4" }},"#)?;
    writeln!(out, r#"    {{ "bufferView": 4, "componentType": 5125, "count": {m}, "type": "SCALAR" }}"#)?;
    writeln!(out, "  ],")?;
    writeln!(out, r#"  "bufferViews": ["#)?;
    for (k, (offset, length)) in views.iter().enumerate() {
        let (target, comma) = if k == 4 { (34963, "") } else { (34962, ",") };
        writeln!(
            out,
            r#"    {{ "buffer": 0, "byteOffset": {offset}, "byteLength": {length}, "target": {target} }}{comma}"#
        )?;
    }
    writeln!(out, "  ],")?;
    let data = base64::encode(&bin);
    writeln!(
        out,
        r#"  "buffers": [{{ "byteLength": {}, "uri": "data:application/octet-stream;base64,{data}" }}]"#,
        bin.len()
    )?;
    writeln!(out, "}}")
}

/// `s` as a JSON string literal.
fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if u32::from(c) < 0x20 => out.push_str(&format!("\\u{:04x}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
