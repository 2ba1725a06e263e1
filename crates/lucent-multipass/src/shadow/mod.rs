//! Shadow mapping: the passes (`passes.rs` with `shadow.wgsl`: every
//! caster's depth from the light with the hardware's bias, VSM's moments
//! and their box blur, the map's grey debug view), the maps an eye pass
//! reads (`maps.rs`), and the whole frame (`frame.rs`: the depth pass into
//! a map that is a persistent lucent-graph resource keyed by what it
//! shows, then the eye pass or the debug view). The lookups themselves are
//! lucent-light's `Shadowed` model.

mod frame;
mod maps;
mod passes;

pub use frame::{ShadowFrame, ShadowView};
pub use maps::ShadowMaps;
pub use passes::{DepthBias, DepthMapView, MomentBlur, SHADOW_WGSL, ShadowPass};
