//! Ambient occlusion on the GPU after lucent-ao, a file a part: the
//! geometry pass (`gbuffer.rs`, `gbuffer.wgsl`), Bunnell's disc elements
//! and their tree's passes in compute (`disc.rs`), the full-screen passes:
//! the disc gather per pixel, GTAO's horizon search, its denoise and the
//! present pass (`screen.rs`, `ao.wgsl`), the multisampled present pass
//! that anti-aliases the image (`present.rs`, `present.wgsl`), what they share (`common.rs`:
//! the images and their readback), the level of detail each object is
//! drawn and made elements at (`levels.rs`), and the whole frame (`frame.rs`: the
//! geometry pass, one method, the present pass; the disc tree brought up
//! to date only in a frame whose geometry changed, object by object as
//! `trees.rs` keeps it).

mod common;
mod disc;
mod frame;
mod gbuffer;
mod levels;
mod present;
mod screen;
mod trees;

pub use common::{AO_FORMAT, AoImages, GBufferViews, clear_ao, clear_ao_view, read_ao};
pub use disc::{DiscAo, DiscBuffers, DiscLayout, DiscUniforms, ao_element_wgsl, scene_elements};
pub use frame::{AoFrameRecorder, AoMethod, AoSettings, TREE_BUILD, TREE_PASS};
pub use gbuffer::{AoGeometry, GBUFFER_FORMATS, GBUFFER_WGSL};
pub use levels::AoDetail;
pub use present::{AO_PRESENT_WGSL, AoPresent, MsaaPresent, ao_present_wgsl};
pub use screen::{AO_WGSL, AoScreen, ScreenAo, ScreenPass, ao_screen_wgsl};
pub use trees::TreeCache;
