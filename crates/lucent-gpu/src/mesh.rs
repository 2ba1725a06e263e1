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
    /// Validates and uploads `mesh`.
    pub fn upload(ctx: &GpuContext, mesh: &Mesh) -> Result<Self, GpuError> {
        mesh.validate().map_err(|e| GpuError::Scene(e.to_string()))?;
        let index_count = u32::try_from(mesh.indices.len())
            .map_err(|_| GpuError::Scene(format!("mesh {} has more than 2^32 indices", mesh.name)))?;
        let vertices = ctx.buffer_with(&mesh.name, bytemuck::cast_slice(&mesh.vertices), wgpu::BufferUsages::VERTEX);
        let indices = ctx.buffer_with(&mesh.name, bytemuck::cast_slice(&mesh.indices), wgpu::BufferUsages::INDEX);
        Ok(Self { vertices, indices, index_count })
    }

    /// Binds the buffers and draws every triangle.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..self.index_count, 0, 0..1);
    }
}
