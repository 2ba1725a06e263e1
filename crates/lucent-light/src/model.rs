//! The lighting models a forward pipeline can be built for, and how each is
//! called from WGSL and on the CPU.

use crate::{
    Lights, Material, ModelTextures, SurfacePoint, aniso_lut, classic, diffuse, dispersion, glass, kajiya_kay, mirror,
    normal_mapped, projected, shadowed, shiny, skybox, textured, thin_film_surface, unlit,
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
    /// The texture sent straight to the framebuffer: `color * texture(uv)`, no lighting.
    Unlit,
    /// A tangent-space normal map and an albedo texture, lit by the shiny model.
    NormalMapped,
    /// The lecture's mirror: the environment cube map looked up along `B(v)`, tinted.
    Mirror,
    /// Glass: reflection and refraction of the environment mixed by Fresnel (exact or Schlick).
    Glass,
    /// Refraction with an index per wavelength (3 channels or N wavelengths), plus reflection.
    Dispersion,
    /// The background: the environment looked up along the view ray.
    Skybox,
    /// A diffuse surface with the scene's slide projector (`Lights::projector`)
    /// throwing the object's texture onto it, found from positions alone.
    Projected,
    /// Diffuse, with the first light a spot light that casts shadows through
    /// the scene's shadow map (`Lights::shadow`) and projects the object's
    /// texture when the scene has a slide projector.
    Shadowed,
}

impl Model {
    /// Every model, in a stable order.
    pub const ALL: [Model; 15] = [
        Model::Diffuse,
        Model::Shiny,
        Model::Classic,
        Model::Textured,
        Model::KajiyaKay,
        Model::AnisoLut,
        Model::ThinFilm,
        Model::Unlit,
        Model::NormalMapped,
        Model::Mirror,
        Model::Glass,
        Model::Dispersion,
        Model::Skybox,
        Model::Projected,
        Model::Shadowed,
    ];

    /// The WGSL expression that shades with this model, given a `Surface`
    /// `s` and a `Material` `m`, reading the module-scope `lights` (see
    /// [`crate::wgsl::PRIVATE_LIGHTS`]), and the object's texture bound as
    /// `material_texture` with `material_sampler`.
    pub fn wgsl_call(self) -> &'static str {
        match self {
            Model::Diffuse => "diffuse(s.normal, s.position, m)",
            Model::Shiny => "shiny(s.normal, s.position, m)",
            Model::Classic => "classic(s.normal, s.position, m)",
            Model::Textured => "textured(s.normal, s.position, s.uv, s.uv_grad, m, material_texture, material_sampler)",
            Model::KajiyaKay => "kajiya_kay(s.normal, s.tangent.xyz, s.position, m)",
            Model::AnisoLut => "aniso_lut(s.normal, s.tangent.xyz, s.position, m, material_texture, material_sampler)",
            Model::ThinFilm => "thin_film_surface(s.normal, s.position, m, material_texture, material_sampler)",
            Model::Unlit => "unlit(s.uv, s.uv_grad, m, material_texture, material_sampler)",
            Model::NormalMapped => {
                "normal_mapped(s.normal, s.tangent, s.position, s.uv, s.uv_grad, m, \
                 material_texture, material_sampler, normal_texture, normal_sampler)"
            }
            Model::Mirror => "mirror(s.normal, s.position, m, environment_texture, environment_sampler)",
            Model::Glass => "glass(s.normal, s.position, m, environment_texture, environment_sampler)",
            Model::Dispersion => "dispersion(s.normal, s.position, m, environment_texture, environment_sampler)",
            Model::Skybox => "skybox(s.position, m, environment_texture, environment_sampler)",
            Model::Projected => "projected(s.normal, s.position, m, material_texture, material_sampler)",
            Model::Shadowed => {
                "shadowed(s.normal, s.position, m, material_texture, material_sampler, shadow_map, shadow_sampler, \
                 shadow_depths, shadow_moments, shadow_moments_sampler)"
            }
        }
    }

    /// Whether the model reads the environment cube map
    /// (`environment_texture`, [`ModelTextures::environment`]).
    pub fn uses_environment(self) -> bool {
        matches!(self, Model::Mirror | Model::Glass | Model::Dispersion | Model::Skybox)
    }

    /// Whether the model reads the object's texture.
    pub fn uses_texture(self) -> bool {
        matches!(
            self,
            Model::Textured
                | Model::AnisoLut
                | Model::ThinFilm
                | Model::Unlit
                | Model::NormalMapped
                | Model::Projected
                | Model::Shadowed
        )
    }

    /// The CPU reference of this model at `s`, reading what it needs of
    /// `textures` (the object's textures and the environment).
    pub fn shade(self, s: &SurfacePoint, material: &Material, lights: &Lights, textures: &ModelTextures<'_>) -> DVec3 {
        let texture = textures.albedo;
        match self {
            Model::Diffuse => diffuse(s.normal, s.position, material, lights),
            Model::Shiny => shiny(s.normal, s.position, material, lights),
            Model::Classic => classic(s.normal, s.position, material, lights),
            Model::Textured => textured(s.normal, s.position, s.uv, s.uv_grad, material, lights, texture),
            Model::KajiyaKay => kajiya_kay(s.normal, s.tangent.truncate(), s.position, material, lights),
            Model::AnisoLut => aniso_lut(s.normal, s.tangent.truncate(), s.position, material, lights, texture),
            Model::ThinFilm => thin_film_surface(s.normal, s.position, material, lights, texture),
            Model::Unlit => unlit(s.uv, s.uv_grad, material, texture),
            Model::NormalMapped => normal_mapped(
                s.normal,
                s.tangent,
                s.position,
                s.uv,
                s.uv_grad,
                material,
                lights,
                texture,
                textures.normal,
            ),
            Model::Mirror => mirror(s.normal, s.position, material, lights, textures.environment),
            Model::Glass => glass(s.normal, s.position, material, lights, textures.environment),
            Model::Dispersion => dispersion(s.normal, s.position, material, lights, textures.environment),
            Model::Skybox => skybox(s.position, material, lights, textures.environment),
            Model::Projected => projected(s.normal, s.position, material, lights, texture),
            Model::Shadowed => {
                let maps = crate::ShadowMaps { depth: textures.shadow, moments: textures.moments };
                shadowed(s.normal, s.position, material, lights, texture, &maps)
            }
        }
    }
}
