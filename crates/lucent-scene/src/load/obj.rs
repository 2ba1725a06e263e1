//! Wavefront OBJ, read through `tobj`.
//!
//! OBJ stores no tangents, so [`load_obj`] always computes them; and `tobj`'s
//! single-index mode numbers vertices in the order the faces first use them,
//! so a save and load round trip reproduces every triangle corner (position,
//! normal, UV) exactly, but not necessarily the vertex order.

use super::{Given, check_savable, finish, mesh_name, parse_error, read_file, write_file};
use crate::{Mesh, MeshLimits, SceneError, Vertex};
use std::io::Write;
use std::path::Path;

const FORMAT: &str = "OBJ";

/// The three index slots of an OBJ face entry `v/vt/vn`, for messages.
const SLOTS: [(&str, &str); 3] =
    [("vertex", "vertices"), ("texture coordinate", "texture coordinates"), ("normal", "normals")];

/// Reads every object or group of an OBJ file that has triangles, as one
/// mesh each, named `path#k (object name)`.
///
/// Polygons are triangulated as fans; points and polylines (`l`) are
/// dropped, as they have no surface. Material libraries are not read:
/// lucent gives materials per [`crate::Object`]. Missing normals are
/// computed ([`Mesh::compute_normals`]), tangents always are
/// ([`Mesh::compute_tangents`]), and without UVs each vertex gets UV (0, 0)
/// and an arbitrary tangent. UVs are kept as stored, without flipping v.
/// Triangles without area are removed and zero or NaN normals replaced
/// ([`Mesh::repair`], logged as a warning with the counts); NaN or infinite
/// positions and UVs are refused with [`SceneError::InvalidMesh`].
pub fn load_obj(path: impl AsRef<Path>) -> Result<Vec<Mesh>, SceneError> {
    load_obj_with(path, &MeshLimits::default())
}

/// [`load_obj`] under explicit [`MeshLimits`].
pub fn load_obj_with(path: impl AsRef<Path>, limits: &MeshLimits) -> Result<Vec<Mesh>, SceneError> {
    let path = path.as_ref();
    parse_obj(&read_file(path, limits)?, path, limits)
}

/// [`load_obj`] of a file's bytes already in memory; `path` names it in
/// messages and meshes. The bytes are checked against `limits` first: their
/// length, the vertices they declare (`v` lines) and the indices their
/// faces imply (3 per triangle of each fan), before anything is built.
pub fn parse_obj(bytes: &[u8], path: impl AsRef<Path>, limits: &MeshLimits) -> Result<Vec<Mesh>, SceneError> {
    let path = path.as_ref();
    MeshLimits::check(path, "bytes", bytes.len() as u64, limits.file_bytes, "file_bytes")?;
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        parse_error(
            path,
            FORMAT,
            format!("byte {at} is not UTF-8 text, so this is not an OBJ file; export the model as OBJ"),
        )
    })?;
    // tobj turns an `l` line of three or more points into a filled polygon;
    // blanking the line keeps line numbers and drops the polyline.
    let faces_only: String;
    let text = if text.lines().any(|l| l.split_whitespace().next() == Some("l")) {
        faces_only = text
            .lines()
            .map(|l| if l.split_whitespace().next() == Some("l") { "" } else { l })
            .collect::<Vec<_>>()
            .join("\n");
        faces_only.as_str()
    } else {
        text
    };
    check_counts(text, path, limits)?;
    check_faces(text).map_err(|reason| parse_error(path, FORMAT, reason))?;
    let options = tobj::LoadOptions { single_index: true, triangulate: true, ignore_points: true, ignore_lines: true };
    // Material libraries are never opened: lucent does not use them, and
    // tobj's MTL parser panics on a colour line with fewer than three numbers.
    let (models, _materials) =
        tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| parse_error(path, FORMAT, describe(e)))?;
    let mut meshes = Vec::new();
    for model in models.into_iter().filter(|m| !m.mesh.indices.is_empty()) {
        let named = Some(model.name.as_str()).filter(|n| *n != "unnamed_object");
        let label = named.map_or(format!("object {}", meshes.len()), |n| format!("object {} ({n})", meshes.len()));
        let name = mesh_name(path, meshes.len(), named);
        meshes.push(convert(model.mesh, name, &label, path)?);
    }
    // A mesh whose every triangle had no area is empty after its repair.
    meshes.retain(|m| !m.indices.is_empty());
    if meshes.is_empty() {
        return Err(SceneError::Empty { path: path.to_owned() });
    }
    Ok(meshes)
}

/// Writes `mesh` as OBJ: one `o` object with `v`, `vt` and `vn` lines per
/// vertex and `f v/vt/vn` faces, with numbers in the shortest form that
/// reads back to the same `f32`. Tangents are not stored (OBJ has no place
/// for them); [`load_obj`] recomputes them.
pub fn save_obj(mesh: &Mesh, path: impl AsRef<Path>) -> Result<(), SceneError> {
    let path = path.as_ref();
    check_savable(mesh)?;
    write_file(path, |mut out| write_obj(mesh, &mut out))
}

fn write_obj(mesh: &Mesh, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "# written by lucent-scene")?;
    let name = mesh.name.replace(|c: char| c.is_control(), " ");
    if !name.trim().is_empty() {
        writeln!(out, "o {}", name.trim())?;
    }
    for v in &mesh.vertices {
        let ([x, y, z], [nx, ny, nz], [s, t]) = (v.position, v.normal, v.uv);
        writeln!(out, "v {x} {y} {z}\nvt {s} {t}\nvn {nx} {ny} {nz}")?;
    }
    for tri in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| i + 1);
        writeln!(out, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")?;
    }
    Ok(())
}

/// Turns one `tobj` mesh into a lucent mesh, refusing files whose faces mix
/// `v/vt/vn` with `v//vn` or `v`: `tobj` then leaves the attribute arrays
/// shorter than the positions, and no vertex can say which value it lacks.
fn convert(src: tobj::Mesh, name: String, label: &str, path: &Path) -> Result<Mesh, SceneError> {
    let n = src.positions.len() / 3;
    let present = |len: usize, per: usize, what: &str| match len {
        0 => Ok(false),
        l if l == n * per => Ok(true),
        _ => Err(parse_error(
            path,
            FORMAT,
            format!(
                "some faces of {label} give {what} and others do not; \
                 write every face in the same v/vt/vn form"
            ),
        )),
    };
    let normals = present(src.normals.len(), 3, "normals")?;
    let uvs = present(src.texcoords.len(), 2, "texture coordinates")?;
    let vertices = (0..n)
        .map(|i| Vertex {
            position: [src.positions[3 * i], src.positions[3 * i + 1], src.positions[3 * i + 2]],
            normal: if normals {
                [src.normals[3 * i], src.normals[3 * i + 1], src.normals[3 * i + 2]]
            } else {
                [0.0; 3]
            },
            uv: if uvs { [src.texcoords[2 * i], src.texcoords[2 * i + 1]] } else { [0.0; 2] },
            tangent: [0.0; 4],
        })
        .collect();
    finish(Mesh { name, vertices, indices: src.indices }, Given { normals, uvs, tangents: false })
}

/// Checks every face index before `tobj` sees it: `tobj` resolves a far
/// negative (relative) `vt` or `vn` index to a huge number and overflows on
/// it, which panics in a debug build. Checking here also gives the line.
///
/// Absolute indices may point forward, as `tobj` allows; relative ones count
/// back from the line they are on.
/// The vertices the text declares and the indices its faces imply, against
/// `limits`: a face of `k` corners is `k - 2` triangles. (tobj's single-index
/// mode makes one vertex per distinct corner, so the index count bounds the
/// vertices it builds too.)
fn check_counts(text: &str, path: &Path, limits: &MeshLimits) -> Result<(), SceneError> {
    let (mut positions, mut indices) = (0u64, 0u64);
    for line in text.lines() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => positions += 1,
            Some("f") => indices += 3 * (words.count() as u64).saturating_sub(2),
            _ => {}
        }
    }
    MeshLimits::check(path, "vertices", positions, limits.vertices, "vertices")?;
    MeshLimits::check(path, "indices", indices, limits.indices, "indices")
}

fn check_faces(text: &str) -> Result<(), String> {
    let mut totals = [0usize; 3];
    for line in text.lines() {
        if let Some(slot) = slot_of(line.split_whitespace().next()) {
            totals[slot] += 1;
        }
    }
    let mut seen = [0usize; 3];
    for (number, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let first = words.next();
        if let Some(slot) = slot_of(first) {
            seen[slot] += 1;
        } else if first == Some("f") {
            for word in words {
                check_entry(word, &seen, &totals).map_err(|why| {
                    format!("line {}: face entry `{word}` {why}; fix the face or re-export the model", number + 1)
                })?;
            }
        }
    }
    Ok(())
}

fn slot_of(keyword: Option<&str>) -> Option<usize> {
    match keyword {
        Some("v") => Some(0),
        Some("vt") => Some(1),
        Some("vn") => Some(2),
        _ => None,
    }
}

fn check_entry(word: &str, seen: &[usize; 3], totals: &[usize; 3]) -> Result<(), String> {
    let parts: Vec<&str> = word.split('/').collect();
    if parts.len() > 3 {
        return Err("has more than three `/`-separated indices".into());
    }
    for (slot, part) in parts.iter().enumerate() {
        let (one, many) = SLOTS[slot];
        let counted = |n: i64| if n == 1 { format!("1 {one}") } else { format!("{n} {many}") };
        if part.is_empty() {
            if slot == 0 {
                return Err("has no vertex index".into());
            }
            continue;
        }
        let Ok(x) = part.parse::<i64>() else {
            return Err(format!("has `{part}` where a {one} index belongs"));
        };
        let (count, total) = (seen[slot] as i64, totals[slot] as i64);
        if x == 0 {
            return Err(format!("has {one} index 0, but OBJ counts from 1"));
        } else if x > total {
            return Err(format!("refers to {one} {x}, but the file defines {}", counted(total)));
        } else if x < 0 && count + x < 0 {
            return Err(format!("refers to {one} {x} (counting back), but the lines before define {}", counted(count)));
        }
    }
    Ok(())
}

/// `tobj`'s error, said as what is wrong with the file and what to do.
fn describe(e: tobj::LoadError) -> String {
    use tobj::LoadError as E;
    let what = match e {
        E::PositionParseError => "a `v` line does not hold three numbers (is the file cut short?)".to_owned(),
        E::ScalingByZeroError => "a `v` line has a w of 0, which divides by zero".to_owned(),
        E::ColorParseError => "a `v` line has a wrong number of colour values (0 or 3 after x y z)".to_owned(),
        E::NormalParseError => "a `vn` line does not hold three numbers (is the file cut short?)".to_owned(),
        E::TexcoordParseError => "a `vt` line does not hold two numbers (is the file cut short?)".to_owned(),
        E::FaceParseError => "a face line is malformed".to_owned(),
        E::InvalidPolygon => "an `f` line lists no vertices".to_owned(),
        E::MaterialParseError => "a `usemtl` line names no material".to_owned(),
        other => format!("the OBJ reader reports: {other}"),
    };
    format!("{what}; fix that line or re-export the model")
}
