//! The disc tree kept between frames, object by object: a still model
//! costs nothing when a small object moves beside it, and a moving object
//! costs O(its nodes), not a new O(n log n) build over the whole scene.
//!
//! Three levels, each keyed by what it depends on:
//! - each mesh's tree in its own space, by the mesh's fingerprint (built
//!   once, whatever moves);
//! - each object's tree in world space, by that fingerprint and the bits
//!   of its transform (placed anew only when the object moved);
//! - the scene's tree, assembled from the objects' ([`SceneTree`]), and
//!   what of it went into which GPU buffers, so that a frame writes only
//!   the ranges that changed.
//!
//! The frame graph keys the tree's buffers by the whole scene's geometry
//! (`lucent_gpu::geometry_key`, every mesh and transform): the uploaded
//! tree depends on all of them, so the tree pass must run whenever any
//! object moved; what it redoes is decided here.

use super::disc::{DiscAo, DiscBuffers};
use crate::MultipassError;
use lucent_ao::{Change, DiscNode, DiscTree, Part, SceneTree, Similarity, elements_from_triangles};
use lucent_gpu::{GpuContext, GpuError, fingerprint, wgpu};
use lucent_scene::glam::Mat4;
use lucent_scene::{Mesh, Scene, SceneError};
use std::collections::HashMap;
use std::sync::Arc;

/// An object's tree in world space and what it was made from.
#[derive(Clone)]
struct Placed {
    /// The mesh's fingerprint and the transform's bits.
    key: (u64, [u32; 16]),
    tree: Arc<DiscTree>,
}

/// The trees kept between frames and the counts a caller may report.
#[derive(Default)]
pub struct TreeCache {
    /// Each mesh's tree in its own space, by fingerprint.
    shapes: HashMap<u64, Arc<DiscTree>>,
    /// Each object's tree in world space (`None` for a mesh without
    /// vertices), in object order.
    objects: Vec<Option<Placed>>,
    scene: Option<SceneTree>,
    /// The nodes, leaves and order buffers the scene's tree was last
    /// written into in full or in part: ranges may be written only into
    /// these, which hold the rest already.
    written: Option<[wgpu::Buffer; 3]>,
    /// Trees built from elements (each O(n log n)): one per mesh in its
    /// own space, and one per pose of an object that is not a similarity.
    pub builds: u64,
    /// Objects whose world-space tree the last update made anew.
    pub placed: usize,
    /// Bytes the last [`Self::write`] queued (nodes, leaves and order).
    pub written_bytes: u64,
}

/// The disc elements of `mesh` (object `object` of the scene) placed by `transform`.
fn mesh_elements(mesh: &Mesh, object: usize, transform: Mat4) -> Result<Vec<lucent_ao::Element>, MultipassError> {
    let positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.position).collect();
    let normals: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.normal).collect();
    elements_from_triangles(&positions, &normals, &mesh.indices, transform).map_err(|source| MultipassError::AoMesh {
        object,
        mesh: mesh.name.clone(),
        source,
    })
}

impl TreeCache {
    /// Brings the scene's tree up to `scene`: each object's tree made anew
    /// only where its mesh or transform changed, the scene's tree patched
    /// where its grouping holds. Returns what changed in it. On an error
    /// nothing kept is trusted to match the buffers any more.
    pub fn update(&mut self, scene: &Scene) -> Result<Change, MultipassError> {
        let meshes = scene
            .objects
            .iter()
            .enumerate()
            .map(|(i, o)| scene.mesh(o.mesh).map_err(|e| SceneError::Object { object: i, source: Box::new(e) }))
            .collect::<Result<Vec<_>, _>>()?;
        self.update_drawn(scene, &meshes)
    }

    /// [`Self::update`] with each object `i` of `scene` modelled by
    /// `meshes[i]` instead of its own mesh: the level of detail it is drawn
    /// at (`AoGeometry::drawn_mesh`). Each level's tree is kept apart, by
    /// its own fingerprint.
    pub fn update_drawn(&mut self, scene: &Scene, meshes: &[&Mesh]) -> Result<Change, MultipassError> {
        let result = self.try_update(scene, meshes);
        if result.is_err() {
            (self.scene, self.written) = (None, None);
        }
        result
    }

    fn try_update(&mut self, scene: &Scene, meshes: &[&Mesh]) -> Result<Change, MultipassError> {
        if meshes.len() != scene.objects.len() {
            return Err(MultipassError::from(GpuError::Misuse {
                call: "TreeCache::update_drawn",
                rule: format!("give one mesh an object ({} meshes for {} objects)", meshes.len(), scene.objects.len()),
            }));
        }
        let mut objects = Vec::with_capacity(scene.objects.len());
        let (mut moved, mut vertices) = (Vec::new(), Vec::new());
        for (i, (object, &mesh)) in scene.objects.iter().zip(meshes).enumerate() {
            vertices.push(mesh.vertices.len() as u32);
            if mesh.vertices.is_empty() {
                objects.push(None);
                moved.push(false);
                continue;
            }
            let key = (fingerprint(mesh), object.transform.to_cols_array().map(f32::to_bits));
            let kept = self.objects.get(i).and_then(Option::as_ref).filter(|p| p.key == key).cloned();
            moved.push(kept.is_none());
            let placed = match kept {
                Some(p) => p,
                None => Placed { key, tree: Arc::new(self.place(mesh, i, key.0, object.transform)?) },
            };
            objects.push(Some(placed));
        }
        let used: std::collections::HashSet<u64> = objects.iter().flatten().map(|p| p.key.0).collect();
        self.shapes.retain(|fp, _| used.contains(fp));
        let mut parts = Vec::with_capacity(objects.len());
        let mut base = 0u32;
        for (placed, (&moved, &n)) in objects.iter().zip(moved.iter().zip(&vertices)) {
            if let Some(p) = placed {
                parts.push(Part { tree: &p.tree, vertex_base: base, moved });
            }
            base += n;
        }
        let change = match &mut self.scene {
            Some(tree) => tree.update(&parts)?,
            None => {
                self.scene = Some(SceneTree::assemble(&parts)?);
                Change::Whole
            }
        };
        self.placed = moved.iter().filter(|&&m| m).count();
        self.objects = objects;
        Ok(change)
    }

    /// Object `object`'s tree in world space: its mesh's own tree moved
    /// where the transform is a similarity (the own tree built the first
    /// time its mesh is seen), else built from the world-space elements.
    fn place(&mut self, mesh: &Mesh, object: usize, fp: u64, transform: Mat4) -> Result<DiscTree, MultipassError> {
        if let Some(s) = Similarity::of(transform) {
            let own = match self.shapes.get(&fp) {
                Some(own) => own.clone(),
                None => {
                    let own = Arc::new(DiscTree::build(&mesh_elements(mesh, object, Mat4::IDENTITY)?)?);
                    self.builds += 1;
                    self.shapes.insert(fp, own.clone());
                    own
                }
            };
            if let Some(tree) = own.placed(&s) {
                return Ok(tree);
            }
        }
        self.builds += 1;
        Ok(DiscTree::build(&mesh_elements(mesh, object, transform)?)?)
    }

    /// The scene's tree of the last [`Self::update`].
    pub fn tree(&self) -> Option<&DiscTree> {
        self.scene.as_ref().map(SceneTree::tree)
    }

    /// Writes what `change` names of the scene's tree into `b`: the ranges
    /// where `b` are the buffers written last (which hold the rest), else
    /// everything.
    pub fn write(
        &mut self,
        ctx: &GpuContext,
        disc: &DiscAo,
        change: &Change,
        b: &DiscBuffers,
    ) -> Result<(), MultipassError> {
        let tree = self.scene.as_ref().map(SceneTree::tree).ok_or_else(|| {
            MultipassError::from(GpuError::Misuse {
                call: "TreeCache::write",
                rule: "update the cache (TreeCache::update) before writing its tree".into(),
            })
        })?;
        let (Some(leaves), Some(order)) = (b.leaves.clone(), b.order.clone()) else {
            // `write_tree` names the missing buffer.
            return disc.write_tree(ctx, tree, b);
        };
        let buffers = [b.nodes.clone(), leaves, order];
        let same = self.written.take().is_some_and(|w| w == buffers);
        let node = std::mem::size_of::<DiscNode>();
        let mut bytes = 0;
        let mut write = |buffer: &wgpu::Buffer, offset: usize, data: &[u8]| {
            ctx.queue.write_buffer(buffer, offset as u64, data);
            bytes += data.len() as u64;
        };
        match change {
            Change::Ranges { nodes, leaves } if same => {
                for r in nodes {
                    write(&buffers[0], r.start * node, bytemuck::cast_slice(&tree.nodes[r.clone()]));
                }
                for r in leaves {
                    write(&buffers[1], r.start * node, bytemuck::cast_slice(&tree.elements[r.clone()]));
                    write(&buffers[2], r.start * 4, bytemuck::cast_slice(&tree.order[r.clone()]));
                }
            }
            _ => {
                disc.write_tree(ctx, tree, b)?;
                bytes = ((tree.nodes.len() + tree.elements.len()) * node + 4 * tree.order.len()) as u64;
            }
        }
        self.written_bytes = bytes;
        self.written = Some(buffers);
        Ok(())
    }
}
