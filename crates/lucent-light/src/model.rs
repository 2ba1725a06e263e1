//! The lighting models a forward pipeline can be built for, and how each is
//! called from WGSL and on the CPU.

use crate::wgsl::Part;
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
    /// A model defined outside lucent: its own WGSL and CPU twin.
    Custom(&'static CustomModel),
}

/// A lighting model another crate adds, used like a built-in one: put
/// `Model::Custom(&MY_MODEL)` on an object and the forward renderer, the
/// compute probe and lucent-reference shade with it.
///
/// The WGSL half is `wgsl`, which defines the model's functions and may
/// call those of `needs` (lucent-light's own parts: `Surface`, `Material`,
/// `lights`, `safe_normalize` and `safe_pow` come with
/// [`crate::wgsl::Part::Common`], always included); `call` is the
/// expression that shades a fragment, given a `Surface` `s` and a
/// `Material` `m`, exactly as [`Model::wgsl_call`] is for the built-in
/// models. The CPU half is `shade`, with [`Model::shade`]'s signature. A
/// model is known by its `name`: two models of one name are one model to
/// a pipeline cache.
///
/// ```
/// use lucent_light::{CustomModel, Model, glam::DVec3, wgsl::Part};
/// static FLAT: CustomModel = CustomModel {
///     name: "flat",
///     wgsl: "fn flat(m: Material) -> vec3<f32> { return m.color; }",
///     call: "flat(m)",
///     needs: &[Part::Common],
///     shade: |_, m, _, _| m.color,
///     uses_texture: false,
///     uses_environment: false,
/// };
/// let model = Model::Custom(&FLAT);
/// assert_eq!(model.name(), "flat");
/// ```
pub struct CustomModel {
    /// Its name, unique among the models a renderer draws.
    pub name: &'static str,
    /// The WGSL that defines it.
    pub wgsl: &'static str,
    /// The WGSL expression that shades with it, in terms of `s: Surface`
    /// and `m: Material` (and the bound textures).
    pub call: &'static str,
    /// The parts of lucent-light's WGSL that `wgsl` calls.
    pub needs: &'static [crate::wgsl::Part],
    /// The CPU twin.
    pub shade: fn(&SurfacePoint, &Material, &Lights, &ModelTextures<'_>) -> DVec3,
    /// Whether it reads the object's texture (`material_texture`).
    pub uses_texture: bool,
    /// Whether it reads the environment cube map (`environment_texture`).
    pub uses_environment: bool,
}

impl PartialEq for CustomModel {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl Eq for CustomModel {}

impl std::hash::Hash for CustomModel {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.name.hash(state);
    }
}

impl std::fmt::Debug for CustomModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.name)
    }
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
            Model::Custom(m) => m.call,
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

    /// The name of a custom model, else the built-in one's variant name.
    pub fn name(self) -> String {
        match self {
            Model::Custom(m) => m.name.to_string(),
            _ => format!("{self:?}"),
        }
    }

    /// The parts of lucent-light's WGSL the model's call needs; a pipeline
    /// compiles these (and what they need), not every model.
    pub fn wgsl_parts(self) -> &'static [Part] {
        match self {
            Model::Diffuse => &[Part::Diffuse],
            Model::Shiny => &[Part::Shiny],
            Model::Classic => &[Part::Classic],
            Model::Textured => &[Part::Textured],
            Model::KajiyaKay | Model::AnisoLut => &[Part::KajiyaKay],
            Model::ThinFilm => &[Part::Film],
            Model::Unlit => &[Part::Unlit],
            Model::NormalMapped => &[Part::NormalMapped],
            Model::Mirror | Model::Skybox => &[Part::Mirror],
            Model::Glass => &[Part::Glass],
            Model::Dispersion => &[Part::Dispersion],
            Model::Projected => &[Part::Projector],
            Model::Shadowed => &[Part::Shadow],
            Model::Custom(m) => m.needs,
        }
    }

    /// The model's WGSL: its parts, and a custom model's own text after them.
    pub fn wgsl(self) -> String {
        let parts = crate::wgsl::assemble(self.wgsl_parts());
        match self {
            Model::Custom(m) => format!("{parts}\n// lucent: the custom model {}.\n{}", m.name, m.wgsl),
            _ => parts,
        }
    }

    /// Whether the model reads the environment cube map
    /// (`environment_texture`, [`ModelTextures::environment`]).
    pub fn uses_environment(self) -> bool {
        match self {
            Model::Custom(m) => m.uses_environment,
            _ => matches!(self, Model::Mirror | Model::Glass | Model::Dispersion | Model::Skybox),
        }
    }

    /// Whether the model reads the object's texture.
    pub fn uses_texture(self) -> bool {
        if let Model::Custom(m) = self {
            return m.uses_texture;
        }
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
            Model::Custom(m) => (m.shade)(s, material, lights, textures),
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
