//! The `diffuse` demo (the lecture's diffuse shader): Lambert's cosine law
//! on a sphere and a torus under the light rig the knobs describe.

use crate::lit::{LightRig, LitKnobs};
use crate::user_files::ModelFile;
use crate::{DemoError, LitDemo, LitRecipe};
use glam::DVec3;
use lucent_light::{Material, Model};

/// The `diffuse` demo.
pub type Diffuse = LitDemo<DiffuseRecipe>;

/// The lecture's diffuse shader.
pub struct DiffuseRecipe;

crate::knob_table! {
    /// The `diffuse` demo's knobs.
    pub struct DiffuseKnobs {
        knobs rig: LightRig "the key light and the fill lights";
        float ambient(0.0, 1.0, 0.05, 0.0) "grey ambient light, reflected by the surface colour";
        color color(1.0, [0.85, 0.45, 0.25]) "surface colour (uColor)";
        knobs model: ModelFile "a user's model in place of the sphere and the torus";
    }
}

impl LitRecipe for DiffuseRecipe {
    const NAME: &'static str = "diffuse";

    type Knobs = DiffuseKnobs;

    fn lit(knobs: &DiffuseKnobs) -> LitKnobs<'_> {
        LitKnobs { rig: &knobs.rig, ambient: knobs.ambient, model: &knobs.model }
    }

    fn material(knobs: &DiffuseKnobs) -> Result<(Model, Material), DemoError> {
        Ok((Model::DIFFUSE, Material::matte(DVec3::from_array(knobs.color))))
    }
}
