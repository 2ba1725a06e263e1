//! Ambient occlusion on the GPU after lucent-ao: the passes (`passes.rs`:
//! the geometry pass of `gbuffer.wgsl`, Bunnell's element passes from
//! lucent-ao's `disc_passes.wgsl` in compute with the per-pixel gather,
//! GTAO's horizon search and its denoise from `ao.wgsl`) and the whole
//! frame (`frame.rs`: the geometry pass, one method, the present pass; the
//! disc tree rebuilt only in a frame whose geometry changed).

mod frame;
mod passes;

pub use frame::{AoFrameRecorder, AoMethod, AoSettings};
pub use passes::{
    AO_FORMAT, AO_WGSL, AoGeometry, AoImages, AoScreen, DiscAo, DiscUniforms, GBUFFER_FORMATS, GBUFFER_WGSL, ScreenAo,
    ScreenPass, ao_element_wgsl, ao_screen_wgsl, clear_ao, read_ao, scene_elements,
};
