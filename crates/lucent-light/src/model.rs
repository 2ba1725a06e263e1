//! The lighting models a forward pipeline can be built for, and how each is
//! called from WGSL and on the CPU.

use crate::{
    Lights, Material, ModelTextures, SurfacePoint, aniso_lut, classic, diffuse, kajiya_kay, shiny, textured,
    thin_film_surface,
};
use glam::DVec3;

/// A lighting model. Each has an f64 CPU reference and a WGSL twin; the
/// pipeline key of the forward pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    /// Lambert: `color * max(0, n.l)`, no view vector.
    Diffuse,
    /// The lecture's Phong: diffuse plus `pow(max(0, B(l).v), e)` in a separate colour.
    Shiny,
    /// Fixed-function ambient, diffuse, specular and shininess (the material chart).
    Classic,
    /// A textured shiny surface, specular before or after the texture.
    Textured,
    /// Analytic Kajiya-Kay anisotropy along the tangent.
    KajiyaKay,
    /// Kajiya-Kay read from a lookup table indexed by (t.l, t.v).
    AnisoLut,
    /// A diffuse base with reflections coloured by thin-film interference.
    ThinFilm,
}

impl Model {
    /// Every model, in a stable order.
    pub const ALL: [Model; 7] = [
        Model::Diffuse,
        Model::Shiny,
        Model::Classic,
        Model::Textured,
        Model::KajiyaKay,
        Model::AnisoLut,
        Model::ThinFilm,
    ];

    /// The WGSL expression that shades with this model, given a `Surface`
    /// `s`, a `Material` `m`, `lights`, and the object's texture bound as
    /// `material_texture` with `material_sampler`.
    pub fn wgsl_call(self) -> &'static str {
        match self {
            Model::Diffuse => "diffuse(s.normal, s.position, m, lights)",
            Model::Shiny => "shiny(s.normal, s.position, m, lights)",
            Model::Classic => "classic(s.normal, s.position, m, lights)",
            Model::Textured => "textured(s.normal, s.position, s.uv, m, lights, material_texture, material_sampler)",
            Model::KajiyaKay => "kajiya_kay(s.normal, s.tangent.xyz, s.position, m, lights)",
            Model::AnisoLut => {
                "aniso_lut(s.normal, s.tangent.xyz, s.position, m, lights, material_texture, material_sampler)"
            }
            Model::ThinFilm => "thin_film_surface(s.normal, s.position, m, lights, material_texture, material_sampler)",
        }
    }

    /// Whether the model reads the object's texture.
    pub fn uses_texture(self) -> bool {
        matches!(self, Model::Textured | Model::AnisoLut | Model::ThinFilm)
    }

    /// The CPU reference of this model at `s`, reading what it needs of
    /// `textures` (the object's textures and the environment).
    pub fn shade(self, s: &SurfacePoint, material: &Material, lights: &Lights, textures: &ModelTextures<'_>) -> DVec3 {
        let texture = textures.albedo;
        match self {
            Model::Diffuse => diffuse(s.normal, s.position, material, lights),
            Model::Shiny => shiny(s.normal, s.position, material, lights),
            Model::Classic => classic(s.normal, s.position, material, lights),
            Model::Textured => textured(s.normal, s.position, s.uv, material, lights, texture),
            Model::KajiyaKay => kajiya_kay(s.normal, s.tangent.truncate(), s.position, material, lights),
            Model::AnisoLut => aniso_lut(s.normal, s.tangent.truncate(), s.position, material, lights, texture),
            Model::ThinFilm => thin_film_surface(s.normal, s.position, material, lights, texture),
        }
    }
}
