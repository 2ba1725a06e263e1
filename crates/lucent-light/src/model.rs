//! The lighting models a forward pipeline can be built for, and how each is
//! called from WGSL and on the CPU.

use crate::lanes::LaneShade;
use crate::wgsl::Part;
use crate::{Lights, Material, ModelTextures, SurfacePoint};
use glam::DVec3;

/// A lighting model: a handle to its [`ModelDef`], the pipeline key of the
/// forward pass. lucent-light's own models are the constants below
/// ([`Model::ALL`]); another crate's is `Model::new(&ITS_DEF)`, and the
/// forward renderer, the compute probe and lucent-reference treat both
/// alike. Two models are equal when their names are.
#[derive(Clone, Copy)]
pub struct Model(&'static ModelDef);

/// Everything lucent needs to know of a lighting model: its WGSL twin, how
/// a fragment calls it, its CPU twin and which textures it reads. Every
/// model is one, lucent-light's own included (each defined in its file
/// beside its functions, `glass.rs` with `glass.wgsl`); adding one is one
/// file pair and, for a built-in model, one line in [`Model::ALL`]'s list.
///
/// The WGSL half is `wgsl`, which defines the model's functions and may
/// call those of `needs` (lucent-light's own parts: `Surface`, `Material`,
/// `lights`, `safe_normalize` and `safe_pow` come with
/// [`crate::wgsl::Part::Common`], always included); `call` is the
/// expression that shades a fragment, given a `Surface` `s` and a
/// `Material` `m`. The CPU half is `shade`, with [`Model::shade`]'s
/// signature. Its parameters are a [`crate::ModelParams`] type of its own
/// (or raw [`crate::Slots`]). A model is known by its `name`: two models of
/// one name are one model to a pipeline cache.
///
/// ```
/// use lucent_light::{Model, ModelDef, glam::DVec3, wgsl::Part};
/// static FLAT: ModelDef = ModelDef::new("flat", "flat(m)", &[Part::Common], |_, m, _, _| m.color)
///     .with_wgsl("fn flat(m: Material) -> vec3<f32> { return m.color; }");
/// let model = Model::new(&FLAT);
/// assert_eq!(model.name(), "flat");
/// ```
pub struct ModelDef {
    /// Its name, unique among the models a renderer draws.
    pub name: &'static str,
    /// The WGSL that defines it, after its `needs` (empty for lucent-light's
    /// models, whose WGSL is a part of their own).
    pub wgsl: &'static str,
    /// The WGSL expression that shades with it, in terms of `s: Surface`
    /// and `m: Material` (and the bound textures). The CPU twin reads of
    /// the surface point only the fields this names (or all, where it hands
    /// `s` whole to a function): renderers resolve no more
    /// ([`Model::reads_surface`]).
    pub call: &'static str,
    /// The parts of lucent-light's WGSL that `wgsl` or `call` calls.
    pub needs: &'static [crate::wgsl::Part],
    /// The CPU twin.
    pub shade: fn(&SurfacePoint, &Material, &Lights, &ModelTextures<'_>) -> DVec3,
    /// Whether it reads the object's texture (`material_texture`).
    pub uses_texture: bool,
    /// Whether it reads the environment cube map (`environment_texture`).
    pub uses_environment: bool,
    /// Its version in lanes for [`Model::shade4`] (lucent-light's diffuse,
    /// shiny and classic; `None` shades four points one at a time).
    pub lanes: Option<LaneShade>,
}

impl ModelDef {
    /// A model shading with `shade` on the CPU and `call` in WGSL, whose
    /// WGSL is `needs` alone, reading no texture and no environment, shaded
    /// a point at a time; the methods below say more.
    pub const fn new(
        name: &'static str,
        call: &'static str,
        needs: &'static [crate::wgsl::Part],
        shade: fn(&SurfacePoint, &Material, &Lights, &ModelTextures<'_>) -> DVec3,
    ) -> Self {
        Self { name, wgsl: "", call, needs, shade, uses_texture: false, uses_environment: false, lanes: None }
    }

    /// With WGSL of its own after its `needs`.
    pub const fn with_wgsl(mut self, wgsl: &'static str) -> Self {
        self.wgsl = wgsl;
        self
    }

    /// Reading the object's texture.
    pub const fn reading_texture(mut self) -> Self {
        self.uses_texture = true;
        self
    }

    /// Reading the environment cube map.
    pub const fn reading_environment(mut self) -> Self {
        self.uses_environment = true;
        self
    }

    /// Shaded four points at a time by lucent-light's lane version.
    pub(crate) const fn in_lanes(mut self, lanes: LaneShade) -> Self {
        self.lanes = Some(lanes);
        self
    }
}

impl PartialEq for Model {
    fn eq(&self, other: &Self) -> bool {
        self.0.name == other.0.name
    }
}

impl Eq for Model {}

impl std::hash::Hash for Model {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.0.name.hash(state);
    }
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0.name)
    }
}

impl std::fmt::Debug for ModelDef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.name)
    }
}

/// lucent-light's own models: each a constant of [`Model`] and an entry of
/// [`Model::ALL`], from the definition in its file.
macro_rules! built_in {
    ($($(#[$doc:meta])* $name:ident = $path:path;)*) => {
        impl Model {
            $($(#[$doc])* pub const $name: Model = Model(&$path);)*
            /// Every built-in model, in a stable order.
            pub const ALL: [Model; [$(stringify!($name)),*].len()] = [$(Model::$name),*];
        }
    };
}

built_in! {
    /// Lambert: `color * max(0, n.l)`, no view vector.
    DIFFUSE = crate::diffuse::DIFFUSE;
    /// The lecture's Phong: diffuse plus `pow(max(0, B(l).v), e)` in a separate colour.
    SHINY = crate::shiny::SHINY;
    /// Fixed-function ambient, diffuse, specular and shininess (the material chart).
    CLASSIC = crate::classic::CLASSIC;
    /// A textured shiny surface, specular before or after the texture.
    TEXTURED = crate::textured::TEXTURED;
    /// Analytic Kajiya-Kay anisotropy along the tangent.
    KAJIYA_KAY = crate::kajiya_kay::KAJIYA_KAY;
    /// Kajiya-Kay read from a lookup table indexed by (t.l, t.v).
    ANISO_LUT = crate::kajiya_kay::ANISO_LUT;
    /// A diffuse base with reflections coloured by thin-film interference.
    THIN_FILM = crate::film::THIN_FILM;
    /// The texture sent straight to the framebuffer: `color * texture(uv)`, no lighting.
    UNLIT = crate::unlit::UNLIT;
    /// A tangent-space normal map and an albedo texture, lit by the shiny model.
    NORMAL_MAPPED = crate::normal_mapped::NORMAL_MAPPED;
    /// The lecture's mirror: the environment cube map looked up along `B(v)`, tinted.
    MIRROR = crate::mirror::MIRROR;
    /// Glass: reflection and refraction of the environment mixed by Fresnel (exact or Schlick).
    GLASS = crate::glass::GLASS;
    /// Refraction with an index per wavelength (3 channels or N wavelengths), plus reflection.
    DISPERSION = crate::dispersion::DISPERSION;
    /// The background: the environment looked up along the view ray.
    SKYBOX = crate::mirror::SKYBOX;
    /// A diffuse surface with the scene's slide projector (`Lights::projector`)
    /// throwing the object's texture onto it, found from positions alone.
    PROJECTED = crate::projector::PROJECTED;
    /// Diffuse, with the first light a spot light that casts shadows through
    /// the scene's shadow map (`Lights::shadow`) and projects the object's
    /// texture when the scene has a slide projector.
    SHADOWED = crate::shadow::SHADOWED;
}

impl Model {
    /// The model `def` defines (another crate's, or one of lucent-light's).
    pub const fn new(def: &'static ModelDef) -> Model {
        Model(def)
    }

    /// Its definition.
    pub fn def(self) -> &'static ModelDef {
        self.0
    }

    /// The WGSL expression that shades with this model, given a `Surface`
    /// `s` and a `Material` `m`, reading the module-scope `lights` (see
    /// [`crate::wgsl::PRIVATE_LIGHTS`]), and the object's texture bound as
    /// `material_texture` with `material_sampler`.
    pub fn wgsl_call(self) -> &'static str {
        self.0.call
    }

    /// Its name (the built-in models': `Diffuse`, `NormalMapped`, ...).
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// The parts of lucent-light's WGSL the model's call needs; a pipeline
    /// compiles these (and what they need), not every model.
    pub fn wgsl_parts(self) -> &'static [Part] {
        self.0.needs
    }

    /// The model's WGSL: its parts, and its own text after them.
    pub fn wgsl(self) -> String {
        let parts = crate::wgsl::assemble(self.wgsl_parts());
        match self.0.wgsl {
            "" => parts,
            own => format!("{parts}\n// lucent: the custom model {}.\n{own}", self.0.name),
        }
    }

    /// Whether the model reads the environment cube map
    /// (`environment_texture`, [`ModelTextures::environment`]).
    pub fn uses_environment(self) -> bool {
        self.0.uses_environment
    }

    /// Whether the model reads the object's texture.
    pub fn uses_texture(self) -> bool {
        self.0.uses_texture
    }

    /// Whether the model reads `field` of the surface point (`tangent`,
    /// `uv`, ...): its call names `s.field`, or hands `s` whole to a
    /// function, which may read anything. A renderer resolves only what a
    /// model reads: lucent-reference interpolates a hit's tangent and
    /// texture coordinates only for the models that read them. The CPU twin
    /// reads what its WGSL call passes, no more (lucent-light's tests check
    /// that of every model here).
    pub fn reads_surface(self, field: &str) -> bool {
        surface_reads(self.0.call, field)
    }

    /// The CPU reference of this model at `s`, reading what it needs of
    /// `textures` (the object's textures and the environment).
    #[inline]
    pub fn shade(self, s: &SurfacePoint, material: &Material, lights: &Lights, textures: &ModelTextures<'_>) -> DVec3 {
        (self.0.shade)(s, material, lights, textures)
    }
}

/// Whether the WGSL expression `call` reads `field` of `s`: an `s.field`,
/// or an `s` not followed by a field.
fn surface_reads(call: &str, field: &str) -> bool {
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let bytes = call.as_bytes();
    (0..bytes.len()).filter(|&i| bytes[i] == b's').any(|i| {
        let alone =
            (i == 0 || !(ident(bytes[i - 1]) || bytes[i - 1] == b'.')) && bytes.get(i + 1).is_none_or(|&c| !ident(c));
        let rest = &call[i + 1..];
        alone
            && match rest.strip_prefix('.') {
                Some(after) => {
                    let end = after.bytes().position(|c| !ident(c)).unwrap_or(after.len());
                    &after[..end] == field
                }
                None => true,
            }
    })
}

impl From<&'static ModelDef> for Model {
    fn from(def: &'static ModelDef) -> Model {
        Model(def)
    }
}
