//! The detail the AO passes model a mesh at: the coarsest level of detail
//! whose surface is within a tolerance in pixels of the full mesh's, chosen
//! per object each frame, is both what the geometry pass draws and what the
//! disc method makes its elements from. Bunnell's elements are a mesh's
//! vertices; a million-triangle scan 300 pixels tall has dozens of them a
//! pixel, and the element passes cost O(n log n) in them. A level within
//! half a pixel moves no point the screen can place by more than that, and
//! the vertices' AO is interpolated over the very triangles that are drawn,
//! so nothing need be mapped back to the full mesh.

use lucent_gpu::{GpuContext, GpuLods, GpuMesh};
use lucent_scene::{Level, Mesh, coarser_levels};

/// How finely the AO passes model each object, as a distance in pixels on
/// the target: each is drawn at the coarsest level of detail within
/// `drawn_px` of the full mesh, and its disc elements are made from the
/// coarsest within `elements_px`. 0 takes the full mesh. A mesh under
/// `lucent_scene::LOD_MIN_TRIANGLES` triangles has no coarser level.
///
/// The gather per pixel reads the elements wherever they come from; the
/// AO interpolated from the vertices needs the elements to be the drawn
/// vertices, so a frame of that method takes both from `drawn_px`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AoDetail {
    /// The geometry drawn: half a pixel moves no silhouette the screen can place.
    pub drawn_px: f32,
    /// The disc elements: AO varies over the occluders' distance, not
    /// pixels, and a coarser level costs the element passes and the
    /// gather O(n log n) less (`demos/tests`' and the `ao-detail` chart's
    /// figures set the default).
    pub elements_px: f32,
}

impl AoDetail {
    /// Every mesh in full.
    pub const FULL: Self = Self { drawn_px: 0.0, elements_px: 0.0 };
}

/// A scene mesh as the AO passes draw it: the full mesh and its coarser
/// levels, each uploaded (lucent-gpu's `GpuLods`, which chooses among
/// them); the coarser are kept on the CPU as well, since their vertices
/// are the disc elements.
pub(super) struct AoMesh {
    /// The full mesh's fingerprint (`lucent_gpu::fingerprint`).
    pub(super) key: u64,
    lods: GpuLods,
    coarser: Vec<Level>,
}

impl AoMesh {
    /// Makes `mesh`'s levels ([`coarser_levels`]: none under
    /// `lucent_scene::LOD_MIN_TRIANGLES` triangles) and uploads each.
    pub(super) fn upload(ctx: &GpuContext, mesh: &Mesh, key: u64) -> Result<Self, lucent_gpu::GpuError> {
        let coarser = coarser_levels(mesh);
        Ok(Self { key, lods: GpuLods::upload_levels(ctx, mesh, &coarser)?, coarser })
    }

    /// The level within `tolerance_px` pixels of the full mesh on a target
    /// `height` pixels tall, drawn with `to_clip` (object to clip space):
    /// `GpuLods::for_target`'s; 0, the full mesh, for a tolerance of 0.
    pub(super) fn choose(&self, to_clip: glam::Mat4, height: u32, tolerance_px: f32) -> usize {
        self.lods.for_target(to_clip, height, tolerance_px).0
    }

    /// Level `k` on the GPU (0 the full mesh; past the coarsest, the coarsest).
    pub(super) fn gpu(&self, k: usize) -> &GpuMesh {
        self.lods.within_level(k)
    }

    /// Level `k` on the CPU, `full` (the scene's own mesh) for 0.
    pub(super) fn mesh<'a>(&'a self, full: &'a Mesh, k: usize) -> &'a Mesh {
        match k.checked_sub(1) {
            None => full,
            Some(c) => self.coarser.get(c).or(self.coarser.last()).map_or(full, |l| &l.mesh),
        }
    }
}
