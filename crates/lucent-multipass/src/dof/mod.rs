//! Depth of field: the passes (`passes.rs`, with `dof.wgsl` and
//! `dof_accumulate.wgsl`) and the whole frame a renderer with a thin lens
//! records (`frame.rs`: the scene into the images the passes hand on, one
//! method, the present pass). The CPU twin of the circle of confusion is
//! lucent-scene's `ThinLens`.

mod frame;
mod passes;

pub use frame::{DofFrame, DofMethod};
pub use passes::{
    DOF_ACCUMULATE_WGSL, DOF_FORMAT, DOF_WGSL, DepthOfField, DofAccumulator, DofInputs, DofPass, DofUniforms, DofView,
};
