//! Lighting models of the lecture, each as an f64 CPU reference beside its
//! WGSL twin.
//!
//! Every model lives in a pair of files with the same name: `diffuse.rs` and
//! `diffuse.wgsl`, `shiny.rs` and `shiny.wgsl`, and `common.rs` with
//! `common.wgsl` for the shared light and material types and the numeric
//! guards. The CPU half is the ground truth that GPU output is tested
//! against, and it is what the reference renderer shades with.
//!
//! All vectors are in the eye frame, as in the lecture: the eye is at the
//! origin, so the view vector of a point `p` is `-p`.
//!
//! ```
//! use lucent_light::{Light, Lights, Material, diffuse, glam::DVec3};
//! let lights = Lights::new(DVec3::ZERO, vec![Light::point(DVec3::new(0.0, 5.0, 0.0), DVec3::ONE)]).unwrap();
//! let red = Material::matte(DVec3::new(1.0, 0.0, 0.0));
//! let c = diffuse(DVec3::Y, DVec3::ZERO, &red, &lights); // lit from straight above
//! assert_eq!(c, DVec3::new(1.0, 0.0, 0.0));
//! ```

// Every `pub` item is reachable from outside the crate, so that `pub`
// says what the crate exports and nothing else (`pub(crate)` otherwise).
#![warn(unreachable_pub)]

mod cie;
mod classic;
mod common;
mod diffuse;
mod dispersion;
mod error;
mod film;
mod fresnel;
mod glass;
mod gpu;
mod inputs;
mod kajiya_kay;
pub mod lanes;
#[cfg(feature = "test-util")]
mod lanes_check;
mod mirror;
mod model;
mod normal_mapped;
mod params;
mod projector;
#[cfg(feature = "test-util")]
mod random;
pub mod shadow;
mod shiny;
mod texture;
mod textured;
mod thin_film;
mod unlit;

pub use classic::{ClassicParams, classic};
pub use common::{
    EnvironmentProxy, Light, Lights, MAX_LIGHTS, Material, SlideProjector, SurfacePoint, bounce, orthonormal_tangent,
    safe_normalize, safe_pow,
};
pub use diffuse::{diffuse, lambert};
pub use dispersion::{
    DISPERSION_MAX_ETA, DISPERSION_MAX_SAMPLES, DISPERSION_MIN_ETA, DISPERSION_RGB_WAVELENGTHS_NM, DispersionMethod,
    DispersionParams, dispersion, dispersion_cauchy, dispersion_eta, dispersion_refracted,
};
pub use error::LightError;
pub use film::{FilmMethod, ThinFilmParams, film_color, thin_film_surface, thin_film_surface_with};
pub use glass::{GLASS_MAX_IOR, GLASS_MIN_IOR, GlassFresnel, GlassParams, glass, glass_fresnel};
pub use gpu::{GpuLight, GpuLights, GpuMaterial};
pub use inputs::ModelInput;
pub use kajiya_kay::{
    BrushParams, aniso_lut, aniso_lut_table, aniso_lut_uv, brush_direction, kajiya_kay, kajiya_kay_terms, self_shadow,
};
pub use lanes::LaneShade;
#[cfg(feature = "test-util")]
pub use lanes_check::{Compared, lanes_against_scalar};
pub use mirror::{EnvironmentFrame, environment_direction, environment_sample, mirror, parallax_direction, skybox};
pub use model::{Model, ModelDef};
pub use normal_mapped::{
    NORMAL_MAP_MIN_LENGTH2, NormalMapGreen, NormalMapParams, TANGENT_MIN_SIN2, normal_mapped, perturbed_normal,
    tangent_space_normal,
};
pub use params::{ModelParams, Slots};
pub use projector::{
    PROJECTION_BEHIND, PROJECTION_INSIDE, PROJECTION_OUTSIDE, ProjectedParams, projected, projective_lookup,
    slide_color,
};
#[cfg(feature = "test-util")]
pub use random::{SplitMix64, random_inputs};
pub use shadow::{
    DepthMap, ShadowBiasKind, ShadowFilterKind, ShadowLens, ShadowLookup, ShadowMaps, ShadowedOutput, shadowed,
};
pub use shiny::{phong, shiny};
pub use texture::{
    ConstantCube, ConstantTexture, CubeSampler, FLAT_NORMAL, Lut2d, ModelTextures, TextureSampler, WHITE, WHITE_CUBE,
};
pub use textured::{SpecularSum, textured};
pub use unlit::unlit;

pub use glam;

/// The physics the models are built from, for renderers that need it
/// alone (lucent-reference's dielectrics and spectra): Fresnel's
/// equations and refraction, the CIE 1931 observer and sRGB, and thin-film
/// interference.
pub mod optics {
    pub use crate::cie::{
        D65_WHITE_XYZ, SPECTRAL_MAX_NM, SPECTRAL_MIN_NM, SRGB_FROM_XYZ, cie_cmf, spectral_wavelength, spectrum_to_rgb,
        xyz_to_linear_srgb, xyz_to_srgb_white_balanced,
    };
    pub use crate::fresnel::{
        FRESNEL_GRAZING_COS, FRESNEL_MIN_INDEX_RATIO, fresnel_dielectric, fresnel_polarized, fresnel_schlick,
        refract_dir,
    };
    pub use crate::thin_film::{
        THIN_FILM_GRAZING_COS, THIN_FILM_LOOKUP_EPSILON, THIN_FILM_MAX_INDEX, THIN_FILM_MAX_SAMPLES,
        THIN_FILM_MAX_THICKNESS_NM, THIN_FILM_RGB_WAVELENGTHS_NM, fringe_texture, thin_film_reflectance, thin_film_rgb,
        thin_film_spectral, thin_film_texture_lookup,
    };
}

/// The WGSL sources, in the order a shader must include them.
pub mod wgsl {
    /// Light and material structs, `safe_normalize`, `safe_pow`, `bounce`.
    pub const COMMON: &str = include_str!("common.wgsl");
    /// `lambert` and `diffuse`; needs [`COMMON`].
    pub const DIFFUSE: &str = include_str!("diffuse.wgsl");
    /// `phong` and `shiny`; needs [`COMMON`] and [`DIFFUSE`].
    pub const SHINY: &str = include_str!("shiny.wgsl");
    /// `fresnel_dielectric`, `fresnel_polarized`, `fresnel_schlick`, `refract_dir`; needs [`COMMON`].
    pub const FRESNEL: &str = include_str!("fresnel.wgsl");
    /// `cie_cmf`, `xyz_to_linear_srgb`, `xyz_to_srgb_white_balanced`, `spectral_wavelength`; needs nothing.
    pub const CIE: &str = include_str!("cie.wgsl");
    /// `thin_film_reflectance`, `thin_film_rgb`, `thin_film_spectral`, `thin_film_texture_lookup`; needs [`CIE`].
    pub const THIN_FILM: &str = include_str!("thin_film.wgsl");
    /// `classic`; needs [`SHINY`].
    pub const CLASSIC: &str = include_str!("classic.wgsl");
    /// `textured`; needs [`SHINY`].
    pub const TEXTURED: &str = include_str!("textured.wgsl");
    /// `kajiya_kay` and `aniso_lut`; needs [`COMMON`].
    pub const KAJIYA_KAY: &str = include_str!("kajiya_kay.wgsl");
    /// `film_color` and `thin_film_surface`; needs [`SHINY`] and [`THIN_FILM`].
    pub const FILM: &str = include_str!("film.wgsl");
    /// `unlit`; needs [`COMMON`].
    pub const UNLIT: &str = include_str!("unlit.wgsl");
    /// `tangent_space_normal`, `perturbed_normal` and `normal_mapped`; needs [`SHINY`].
    pub const NORMAL_MAPPED: &str = include_str!("normal_mapped.wgsl");
    /// `environment_direction`, `environment_sample`, `mirror` and `skybox`; needs [`COMMON`].
    pub const MIRROR: &str = include_str!("mirror.wgsl");
    /// `glass_fresnel` and `glass`; needs [`FRESNEL`] and [`MIRROR`].
    pub const GLASS: &str = include_str!("glass.wgsl");
    /// `dispersion_cauchy`, `dispersion_eta`, `dispersion_refracted` and `dispersion`; needs
    /// [`FRESNEL`], [`CIE`] and [`MIRROR`].
    pub const DISPERSION: &str = include_str!("dispersion.wgsl");

    /// `lights` for a module with no uniform of its own (validation, a compute
    /// probe that fills it per invocation). Every model reads the module-scope
    /// `lights` in place instead of taking it as a parameter (see
    /// `common.wgsl`); a render pass declares its uniform under that name:
    /// `@group(0) @binding(1) var<uniform> lights: Lights;`.
    pub const PRIVATE_LIGHTS: &str = "var<private> lights: Lights;";

    /// `projective_lookup`, `slide_color` and `projected`; needs [`COMMON`] and [`DIFFUSE`].
    pub const PROJECTOR: &str = include_str!("projector.wgsl");

    /// `shadow_visibility`, `spot_factor`, `shadowed` and their helpers; needs
    /// [`COMMON`], [`DIFFUSE`] and [`PROJECTOR`].
    pub const SHADOW: &str = include_str!("shadow.wgsl");

    /// Every model in one module, ready to be prepended to an entry point
    /// that declares `lights` (what validation tests compile; a pipeline
    /// compiles only its model's parts, [`assemble`]).
    pub fn all_models() -> String {
        assemble(&Part::ALL)
    }

    /// One of the WGSL files above, as a unit a shader includes whole.
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
    pub enum Part {
        /// [`COMMON`].
        Common,
        /// [`DIFFUSE`].
        Diffuse,
        /// [`SHINY`].
        Shiny,
        /// [`CLASSIC`].
        Classic,
        /// [`TEXTURED`].
        Textured,
        /// [`KAJIYA_KAY`].
        KajiyaKay,
        /// [`FRESNEL`].
        Fresnel,
        /// [`CIE`].
        Cie,
        /// [`THIN_FILM`].
        ThinFilm,
        /// [`FILM`].
        Film,
        /// [`UNLIT`].
        Unlit,
        /// [`NORMAL_MAPPED`].
        NormalMapped,
        /// [`MIRROR`].
        Mirror,
        /// [`GLASS`].
        Glass,
        /// [`DISPERSION`].
        Dispersion,
        /// [`PROJECTOR`].
        Projector,
        /// [`SHADOW`].
        Shadow,
    }

    impl Part {
        /// Every part, in the order a shader includes them (each after
        /// what it needs).
        pub const ALL: [Part; 17] = [
            Part::Common,
            Part::Diffuse,
            Part::Shiny,
            Part::Classic,
            Part::Textured,
            Part::KajiyaKay,
            Part::Fresnel,
            Part::Cie,
            Part::ThinFilm,
            Part::Film,
            Part::Unlit,
            Part::NormalMapped,
            Part::Mirror,
            Part::Glass,
            Part::Dispersion,
            Part::Projector,
            Part::Shadow,
        ];

        /// The WGSL text.
        pub fn source(self) -> &'static str {
            match self {
                Part::Common => COMMON,
                Part::Diffuse => DIFFUSE,
                Part::Shiny => SHINY,
                Part::Classic => CLASSIC,
                Part::Textured => TEXTURED,
                Part::KajiyaKay => KAJIYA_KAY,
                Part::Fresnel => FRESNEL,
                Part::Cie => CIE,
                Part::ThinFilm => THIN_FILM,
                Part::Film => FILM,
                Part::Unlit => UNLIT,
                Part::NormalMapped => NORMAL_MAPPED,
                Part::Mirror => MIRROR,
                Part::Glass => GLASS,
                Part::Dispersion => DISPERSION,
                Part::Projector => PROJECTOR,
                Part::Shadow => SHADOW,
            }
        }

        /// The source file the part was compiled from, by its path at build
        /// time (what a live-shader window watches for edits).
        pub fn path(self) -> &'static str {
            macro_rules! path {
                ($file:literal) => {
                    concat!(env!("CARGO_MANIFEST_DIR"), "/src/", $file)
                };
            }
            match self {
                Part::Common => path!("common.wgsl"),
                Part::Diffuse => path!("diffuse.wgsl"),
                Part::Shiny => path!("shiny.wgsl"),
                Part::Classic => path!("classic.wgsl"),
                Part::Textured => path!("textured.wgsl"),
                Part::KajiyaKay => path!("kajiya_kay.wgsl"),
                Part::Fresnel => path!("fresnel.wgsl"),
                Part::Cie => path!("cie.wgsl"),
                Part::ThinFilm => path!("thin_film.wgsl"),
                Part::Film => path!("film.wgsl"),
                Part::Unlit => path!("unlit.wgsl"),
                Part::NormalMapped => path!("normal_mapped.wgsl"),
                Part::Mirror => path!("mirror.wgsl"),
                Part::Glass => path!("glass.wgsl"),
                Part::Dispersion => path!("dispersion.wgsl"),
                Part::Projector => path!("projector.wgsl"),
                Part::Shadow => path!("shadow.wgsl"),
            }
        }

        /// The parts this one calls directly (as each constant's doc says).
        pub fn needs(self) -> &'static [Part] {
            match self {
                Part::Common | Part::Cie => &[],
                Part::Diffuse | Part::Fresnel | Part::KajiyaKay | Part::Unlit | Part::Mirror => &[Part::Common],
                Part::Shiny | Part::Projector => &[Part::Common, Part::Diffuse],
                Part::Classic | Part::Textured | Part::NormalMapped => &[Part::Shiny],
                Part::ThinFilm => &[Part::Cie],
                Part::Film => &[Part::Shiny, Part::ThinFilm],
                Part::Glass => &[Part::Fresnel, Part::Mirror],
                Part::Dispersion => &[Part::Fresnel, Part::Cie, Part::Mirror],
                Part::Shadow => &[Part::Common, Part::Diffuse, Part::Projector],
            }
        }
    }

    /// `parts` and everything they need, each once, in [`Part::ALL`]'s
    /// order, as one WGSL text. `Common` is always included: every entry
    /// point uses its `Surface`, `Material` and `Lights`.
    pub fn assemble(parts: &[Part]) -> String {
        let mut wanted = [false; Part::ALL.len()];
        let mut stack: Vec<Part> = parts.to_vec();
        stack.push(Part::Common);
        while let Some(p) = stack.pop() {
            if !std::mem::replace(&mut wanted[p as usize], true) {
                stack.extend_from_slice(p.needs());
            }
        }
        Part::ALL.iter().filter(|p| wanted[**p as usize]).map(|p| p.source()).collect::<Vec<_>>().join("\n")
    }
}
