//! The `diffuse` demo (the lecture's diffuse shader): Lambert's cosine law
//! on a sphere and a torus under the light rig the knobs describe.

use crate::lit::{color, light_knobs};
use crate::{DemoError, KnobSpec, Knobs, LitDemo, LitRecipe};
use lucent_light::{Material, Model};

/// The `diffuse` demo.
pub type Diffuse = LitDemo<DiffuseRecipe>;

/// The lecture's diffuse shader.
pub struct DiffuseRecipe;

impl LitRecipe for DiffuseRecipe {
    const NAME: &'static str = "diffuse";

    fn knob_specs() -> Vec<KnobSpec> {
        light_knobs(0.0)
    }

    fn material(knobs: &Knobs) -> Result<(Model, Material), DemoError> {
        Ok((Model::Diffuse, Material::matte(color(knobs, "color"))))
    }
}
