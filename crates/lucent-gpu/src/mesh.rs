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
        mesh.validate().map_err(|e| GpuError::Scene(e.to_string()))?;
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

/// Whether `mesh`'s vertex and index buffers fit a device whose largest
/// buffer is `max_buffer_size` bytes.
pub fn check_fits(mesh: &Mesh, max_buffer_size: u64) -> Result<(), GpuError> {
    let vertex_bytes = (mesh.vertices.len() as u64).saturating_mul(std::mem::size_of::<Vertex>() as u64);
    let index_bytes = (mesh.indices.len() as u64).saturating_mul(4);
    for (what, bytes) in [("vertex", vertex_bytes), ("index", index_bytes)] {
        if bytes > max_buffer_size {
            return Err(GpuError::Scene(format!(
                "mesh {}: its {what} buffer would be {bytes} bytes, over this device's max_buffer_size of \
                 {max_buffer_size}; split the mesh or simplify it",
                mesh.name
            )));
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
