//! The `shiny` demo (the lecture's shiny shader): Phong's highlight over
//! the diffuse term, on a sphere and a torus under the light rig.

use crate::lit::{color, light_knobs};
use crate::{DemoError, KnobSpec, Knobs, LitDemo, LitRecipe};
use lucent_light::{Material, Model};

/// The `shiny` demo.
pub type Shiny = LitDemo<ShinyRecipe>;

/// The lecture's shiny shader.
pub struct ShinyRecipe;

impl LitRecipe for ShinyRecipe {
    const NAME: &'static str = "shiny";

    fn knob_specs() -> Vec<KnobSpec> {
        let mut knobs = light_knobs(0.2);
        knobs.extend(crate::knob_table! {
            float exponent(0.0, 512.0, 8.0, 64.0) "Phong exponent: larger is a tighter highlight (0 gives pow(0,0) = 1)";
            color specular(1.0, [0.4, 0.4, 0.4]) "highlight colour, independent of the surface colour";
        });
        knobs
    }

    fn material(knobs: &Knobs) -> Result<(Model, Material), DemoError> {
        let m = Material::new(color(knobs, "color"), color(knobs, "specular"), knobs.float("exponent"))?;
        Ok((Model::Shiny, m))
    }
}
