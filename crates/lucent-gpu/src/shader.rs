//! WGSL sources of lucent-gpu and how they are composed with the models.
//!
//! WGSL has no `#include`, so a shader is assembled from text: the lighting
//! models of `lucent-light`, a one-line `shade` function naming the model,
//! and the entry points. The entry points call `shade` and so work with any
//! model that has the common signature.

use lucent_light::Model;

/// The forward-lit pass's vertex and fragment entry points.
pub const FORWARD: &str = include_str!("forward.wgsl");
/// The compute entry point that evaluates a model on arbitrary inputs.
pub const PROBE: &str = include_str!("probe.wgsl");

/// The models, then `shade` bound to `model`, then `entry`.
pub fn compose(model: Model, entry: &str) -> String {
    format!(
        "{models}\n// lucent: `shade` is the {name} model.\n\
         fn shade(normal: vec3<f32>, position: vec3<f32>, material: Material, lights: Lights) -> vec3<f32> {{\n    \
         return {name}(normal, position, material, lights);\n}}\n\n{entry}",
        models = lucent_light::wgsl::all_models(),
        name = model.wgsl_function(),
    )
}

/// Every model a pipeline can be built for.
pub const MODELS: [Model; 2] = [Model::Diffuse, Model::Shiny];
