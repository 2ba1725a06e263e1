//! A material's model parameters: one typed value per model, kept in the
//! two slots the WGSL `Material` has for them.
//!
//! One uniform layout serves every forward pipeline, so the GPU material has
//! room for four reals (`params: vec4<f32>`) and four codes
//! (`options: vec4<u32>`) that only some models read. On the CPU nobody
//! handles those slots: each model names its parameters in a type of its
//! own (`GlassParams`, `ThinFilmParams`, ...) that says how it packs them,
//! beside the model's functions, and a material is given one with
//! [`Material::with`](crate::Material::with). A model's CPU twin reads them
//! back with [`Material::params`](crate::Material::params); its WGSL twin
//! reads the slots the type's [`ModelParams::to_slots`] documents.

use glam::DVec4;

/// The two parameter slots of a material as the GPU sees them. Only a
/// model's own parameter type (and a custom model's) packs or reads them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Slots {
    /// `params` in WGSL: four reals, rounded to f32 on upload.
    pub reals: DVec4,
    /// `options` in WGSL: four codes (switches and counts).
    pub codes: [u32; 4],
}

impl Slots {
    /// One code in the first option slot (`options.x`), nothing else: the
    /// slots of a model whose one parameter is a switch.
    pub const fn code(code: u32) -> Self {
        Self { reals: DVec4::ZERO, codes: [code, 0, 0, 0] }
    }

    /// One real in the first parameter slot (`params.x`), nothing else.
    pub const fn real(x: f64) -> Self {
        Self { reals: DVec4::new(x, 0.0, 0.0, 0.0), codes: [0; 4] }
    }
}

/// A model's parameters, as it stores them in a material's [`Slots`].
///
/// `from_slots` is total: a model's WGSL twin reads any slot values
/// somehow, and the CPU twin must read them the same way (the twin tests
/// feed raw [`Slots`]), so a code a type does not use falls back the way
/// the WGSL does.
pub trait ModelParams: Copy {
    /// Packs the parameters in the layout the WGSL twin reads.
    fn to_slots(self) -> Slots;
    /// Reads them back, as the WGSL twin reads the slots.
    fn from_slots(slots: &Slots) -> Self;
}

/// Raw slots are parameters too: what a custom model without a type of
/// its own, and the tests that feed every model arbitrary slots, use.
impl ModelParams for Slots {
    fn to_slots(self) -> Slots {
        self
    }
    fn from_slots(slots: &Slots) -> Self {
        *slots
    }
}
