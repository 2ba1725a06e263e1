//! Meshes on the GPU.

use crate::{GpuContext, GpuError};
use lucent_scene::{Mesh, Vertex};

/// How [`Vertex`] is laid out in a vertex buffer: locations 0 to 3 are
/// position, normal, uv and tangent.
pub const VERTEX_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: std::mem::size_of::<Vertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2, 3 => Float32x4],
};

/// A mesh uploaded once; drawing it needs no further transfers.
pub struct GpuMesh {
    /// Interleaved [`Vertex`] data.
    pub vertices: wgpu::Buffer,
    /// u32 indices.
    pub indices: wgpu::Buffer,
    /// Number of indices to draw.
    pub index_count: u32,
}

impl GpuMesh {
    /// Validates and uploads `mesh`: a mesh whose buffers would exceed the
    /// device's `max_buffer_size` is an error naming the mesh and the
    /// limit, and the buffers are made inside an error scope.
    pub fn upload(ctx: &GpuContext, mesh: &Mesh) -> Result<Self, GpuError> {
        mesh.validate()?;
        let index_count = u32::try_from(mesh.indices.len())
            .map_err(|_| GpuError::Scene(format!("mesh {} has more than 2^32 indices", mesh.name)))?;
        check_fits(mesh, ctx.device.limits().max_buffer_size)?;
        let what = format!("uploading mesh {}", mesh.name);
        let (vertices, indices) = ctx.checked(&what, |_| {
            let vertices =
                ctx.buffer_with(&mesh.name, bytemuck::cast_slice(&mesh.vertices), wgpu::BufferUsages::VERTEX);
            let indices = ctx.buffer_with(&mesh.name, bytemuck::cast_slice(&mesh.indices), wgpu::BufferUsages::INDEX);
            (vertices, indices)
        })?;
        Ok(Self { vertices, indices, index_count })
    }

    /// Binds the buffers and draws every triangle.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..self.index_count, 0, 0..1);
    }
}

/// A mesh uploaded at each of its levels of detail
/// ([`lucent_scene::LevelsOfDetail`]): the full mesh, and for a mesh of at
/// least [`lucent_scene::LOD_MIN_TRIANGLES`] triangles its coarser levels,
/// each with the bound of how far its surface lies from the full one. A
/// pass that knows how large a mesh unit is on its target draws
/// [`Self::within`] the error it can show; one that does not draws
/// [`Self::full`].
pub struct GpuLods {
    levels: Vec<(f32, GpuMesh)>,
    /// The full mesh's bounds, so that a pass choosing a level each frame
    /// does not walk a million vertices to find them.
    bounds: Option<lucent_scene::Aabb>,
}

impl GpuLods {
    /// Makes `mesh`'s levels and uploads each.
    pub fn upload(ctx: &GpuContext, mesh: &Mesh) -> Result<Self, GpuError> {
        Self::upload_levels(ctx, mesh, &lucent_scene::coarser_levels(mesh))
    }

    /// Uploads `mesh` and `coarser`, its levels after the full mesh
    /// ([`lucent_scene::coarser_levels`]), for a caller that keeps them on
    /// the CPU as well.
    pub fn upload_levels(ctx: &GpuContext, mesh: &Mesh, coarser: &[lucent_scene::Level]) -> Result<Self, GpuError> {
        let mut levels = vec![(0.0, GpuMesh::upload(ctx, mesh)?)];
        for level in coarser {
            levels.push((level.max_error, GpuMesh::upload(ctx, &level.mesh)?));
        }
        Ok(Self { levels, bounds: mesh.bounds() })
    }

    /// The level within `tolerance_px` pixels of the full mesh on a target
    /// `height` pixels tall, drawn with `to_clip` (object to clip space):
    /// [`Self::within`] the [`lucent_scene::allowed_error`] there.
    pub fn for_target(&self, to_clip: glam::Mat4, height: u32, tolerance_px: f32) -> (usize, &GpuMesh) {
        match self.bounds {
            Some(b) if self.levels.len() > 1 => {
                self.within(lucent_scene::allowed_error(to_clip, height, b, tolerance_px))
            }
            _ => (0, self.full()),
        }
    }

    /// The full mesh.
    pub fn full(&self) -> &GpuMesh {
        &self.levels[0].1
    }

    /// The coarsest level whose surface is within `max_error` (mesh units)
    /// of the full mesh's, with its index (0 is the full mesh, also for a
    /// bound that is not a positive number).
    pub fn within(&self, max_error: f32) -> (usize, &GpuMesh) {
        let k = self.levels.iter().rposition(|(e, _)| *e <= max_error).unwrap_or(0);
        (k, &self.levels[k].1)
    }

    /// Level `k`, or the coarsest there is.
    pub fn within_level(&self, k: usize) -> &GpuMesh {
        &self.levels[k.min(self.levels.len() - 1)].1
    }

    /// How many levels there are (1: the full mesh alone).
    pub fn len(&self) -> usize {
        self.levels.len()
    }

    /// Whether there are none; never, as the full mesh is always there.
    pub fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }

    /// The indices of level `k`, if it exists: what a draw of it costs.
    pub fn index_count(&self, k: usize) -> Option<u32> {
        self.levels.get(k).map(|(_, m)| m.index_count)
    }
}

/// Whether `mesh`'s vertex and index buffers fit a device whose largest
/// buffer is `max_buffer_size` bytes.
pub fn check_fits(mesh: &Mesh, max_buffer_size: u64) -> Result<(), GpuError> {
    let vertex_bytes = (mesh.vertices.len() as u64).saturating_mul(std::mem::size_of::<Vertex>() as u64);
    let index_bytes = (mesh.indices.len() as u64).saturating_mul(4);
    for (what, bytes) in [("vertex", vertex_bytes), ("index", index_bytes)] {
        if bytes > max_buffer_size {
            return Err(GpuError::MeshTooLarge { mesh: mesh.name.clone(), buffer: what, bytes, max: max_buffer_size });
        }
    }
    Ok(())
}

/// A cheap fingerprint of `mesh`'s content: its counts, and the bits of up
/// to 64 vertices and 64 indices spread over it. Two meshes that differ in
/// size, or anywhere a sample falls, differ; the forward renderer compares
/// it each frame to see that a scene's mesh is the one it uploaded.
pub fn fingerprint(mesh: &Mesh) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    eat(mesh.vertices.len() as u64);
    eat(mesh.indices.len() as u64);
    let step = |n: usize| (n / 64).max(1);
    for v in mesh.vertices.iter().step_by(step(mesh.vertices.len())) {
        for x in v.position.iter().chain(&v.normal).chain(&v.uv) {
            eat(u64::from(x.to_bits()));
        }
    }
    for &i in mesh.indices.iter().step_by(step(mesh.indices.len())) {
        eat(u64::from(i));
    }
    h
}

/// A number that changes whenever the disc elements (or what a cube face
/// sees) would: every object's mesh (by its content's fingerprint) and
/// transform.
pub fn geometry_key(scene: &lucent_scene::Scene) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for o in &scene.objects {
        o.transform.to_cols_array().map(f32::to_bits).hash(&mut h);
        scene.mesh(o.mesh).ok().map(fingerprint).hash(&mut h);
    }
    h.finish()
}
