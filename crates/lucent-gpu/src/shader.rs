//! WGSL sources of lucent-gpu and how they are composed with the models.
//!
//! WGSL has no `#include`, so a shader is assembled from text: the parts of
//! `lucent-light` the chosen lighting model needs, a one-line `shade(Surface, Material)` that
//! calls the chosen model with what it needs, and the entry points, which
//! call `shade` and so work with every model. The entry declares the
//! module-scope `lights` the models read.

use lucent_light::Model;

/// The forward-lit pass's vertex and fragment entry points.
pub const FORWARD: &str = include_str!("forward.wgsl");
#[cfg(feature = "measure")]
pub use crate::measure::PROBE;

/// `model`'s WGSL (only the parts of lucent-light it needs, and a custom
/// model's own text), then `shade` bound to it, then `entry`. The entry must
/// declare `lights: Lights` at module scope, and `material_texture:
/// texture_2d<f32>` and `material_sampler`, which the models that read a
/// texture are given.
pub fn compose(model: Model, entry: &str) -> String {
    format!(
        "{models}\n// lucent: `shade` is the {model:?} model.\n\
         fn shade(s: Surface, m: Material) -> vec3<f32> {{\n    return {call};\n}}\n\n{entry}",
        models = model.wgsl(),
        call = model.wgsl_call(),
    )
}

/// Every model a pipeline can be built for.
pub const MODELS: [Model; Model::ALL.len()] = Model::ALL;
