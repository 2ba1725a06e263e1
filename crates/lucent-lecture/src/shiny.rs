//! The `shiny` demo (the lecture's shiny shader): Phong's highlight over
//! the diffuse term, on a sphere and a torus under the light rig.

use crate::lit::{LightRig, LitKnobs};
use crate::user_files::ModelFile;
use crate::{DemoError, LitDemo, LitRecipe};
use glam::DVec3;
use lucent_light::{Material, Model};

/// The `shiny` demo.
pub type Shiny = LitDemo<ShinyRecipe>;

/// The lecture's shiny shader.
pub struct ShinyRecipe;

crate::knob_table! {
    /// The `shiny` demo's knobs.
    pub struct ShinyKnobs {
        knobs rig: LightRig "the key light and the fill lights";
        float ambient(0.0, 1.0, 0.05, 0.2) "grey ambient light, reflected by the surface colour";
        color color(1.0, [0.85, 0.45, 0.25]) "surface colour (uColor)";
        float exponent(0.0, 512.0, 8.0, 64.0) "Phong exponent: larger is a tighter highlight (0 gives pow(0,0) = 1)";
        color specular(1.0, [0.4, 0.4, 0.4]) "highlight colour, independent of the surface colour";
        knobs model: ModelFile "a user's model in place of the sphere and the torus";
    }
}

impl LitRecipe for ShinyRecipe {
    const NAME: &'static str = "shiny";

    type Knobs = ShinyKnobs;

    fn lit(knobs: &ShinyKnobs) -> LitKnobs<'_> {
        LitKnobs { rig: &knobs.rig, ambient: knobs.ambient, model: &knobs.model }
    }

    fn material(knobs: &ShinyKnobs) -> Result<(Model, Material), DemoError> {
        let m = Material::new(DVec3::from_array(knobs.color), DVec3::from_array(knobs.specular), knobs.exponent)?;
        Ok((Model::SHINY, m))
    }
}
