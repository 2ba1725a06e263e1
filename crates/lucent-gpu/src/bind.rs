//! Bind groups and their layouts from lists in binding order.
//!
//! Almost every group here binds its resources at 0, 1, 2, … in the order
//! the shader declares them, so writing each `binding: N` out only adds a
//! number to keep in step with the list (and a place for the two to drift
//! apart). These helpers number a list in order instead; the `_from`
//! forms start at another binding, for the shaders whose entry points share
//! a module and so take up bindings part way along (a compute pass over
//! bindings 3 to 6 of `disc_passes.wgsl`).
//!
//! They take a `wgpu::Device` rather than a [`crate::GpuContext`], so that
//! they serve where only the device is at hand: inside
//! [`crate::GpuContext::checked`], or for the operation counter, made while
//! its context is being set up.
//!
//! ```no_run
//! use lucent_gpu::{bind, wgpu};
//! # fn f(device: &wgpu::Device, params: &wgpu::Buffer, view: &wgpu::TextureView, sampler: &wgpu::Sampler) {
//! let d2 = wgpu::TextureViewDimension::D2;
//! let types = [bind::UNIFORM, bind::texture(true, d2), bind::FILTERING_SAMPLER];
//! let layout = bind::layout(device, "blur", wgpu::ShaderStages::FRAGMENT, &types);
//! let resources = [
//!     params.as_entire_binding(),
//!     wgpu::BindingResource::TextureView(view),
//!     wgpu::BindingResource::Sampler(sampler),
//! ];
//! let group = bind::group(device, "blur", &layout, &resources);
//! # }
//! ```

/// A bind group of `resources` at bindings 0, 1, 2, … in the order given.
pub fn group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    resources: &[wgpu::BindingResource<'_>],
) -> wgpu::BindGroup {
    group_from(device, label, layout, 0, resources)
}

/// [`group`] with the first resource at binding `first`, the rest after it
/// in order.
pub fn group_from(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    first: u32,
    resources: &[wgpu::BindingResource<'_>],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry<'_>> = (first..)
        .zip(resources)
        .map(|(binding, resource)| wgpu::BindGroupEntry { binding, resource: resource.clone() })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor { label: Some(label), layout, entries: &entries })
}

/// A bind group layout of `types` at bindings 0, 1, 2, … in the order
/// given, each seen by the stages `visibility` (no layout in lucent needs
/// stages per binding) and none an array.
pub fn layout(
    device: &wgpu::Device,
    label: &str,
    visibility: wgpu::ShaderStages,
    types: &[wgpu::BindingType],
) -> wgpu::BindGroupLayout {
    layout_from(device, label, visibility, 0, types)
}

/// [`layout`] with the first type at binding `first`, the rest after it in
/// order.
pub fn layout_from(
    device: &wgpu::Device,
    label: &str,
    visibility: wgpu::ShaderStages,
    first: u32,
    types: &[wgpu::BindingType],
) -> wgpu::BindGroupLayout {
    let entries: Vec<wgpu::BindGroupLayoutEntry> = (first..)
        .zip(types)
        .map(|(binding, &ty)| wgpu::BindGroupLayoutEntry { binding, visibility, ty, count: None })
        .collect();
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some(label), entries: &entries })
}

/// A uniform buffer at a fixed offset, with no minimum size: wgpu then
/// checks the bound range against the shader's struct at each draw or
/// dispatch, so the layout need not repeat the struct's size.
pub const UNIFORM: wgpu::BindingType = wgpu::BindingType::Buffer {
    ty: wgpu::BufferBindingType::Uniform,
    has_dynamic_offset: false,
    min_binding_size: None,
};

/// A storage buffer at a fixed offset, with no minimum size (as [`UNIFORM`]).
pub const fn storage(read_only: bool) -> wgpu::BindingType {
    wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Storage { read_only },
        has_dynamic_offset: false,
        min_binding_size: None,
    }
}

/// A single-sampled float texture of `view_dimension`. Not `filterable`
/// where the shader only loads texels (`textureLoad`) or reads a depth
/// texture as floats, which cannot be filtered.
pub const fn texture(filterable: bool, view_dimension: wgpu::TextureViewDimension) -> wgpu::BindingType {
    wgpu::BindingType::Texture {
        sample_type: wgpu::TextureSampleType::Float { filterable },
        view_dimension,
        multisampled: false,
    }
}

/// A sampler that may filter: what every sampler here is but the shadow
/// map's comparison sampler.
pub const FILTERING_SAMPLER: wgpu::BindingType = wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering);
