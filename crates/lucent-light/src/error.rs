use thiserror::Error;

/// Why a light set or a material cannot be built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LightError {
    /// More lights than the shaders' fixed-size array holds.
    #[error("{count} lights given, but the shaders hold at most {max}; merge or drop lights")]
    TooManyLights {
        /// How many were given.
        count: usize,
        /// The shaders' limit.
        max: usize,
    },
    /// A specular exponent that `pow` cannot take safely.
    #[error("specular exponent {0} is invalid; use a finite value >= 0 (the lecture uses 64)")]
    Exponent(f64),
    /// A lookup table whose texel count is not `width * height`, or is zero.
    #[error(
        "a {width}x{height} lookup table needs width * height texels (at least one), but {texels} were given; \
         pass one texel per cell, row by row"
    )]
    LutSize {
        /// Texels per row given.
        width: usize,
        /// Rows given.
        height: usize,
        /// Texels given.
        texels: usize,
    },
    /// A colour or vector with a NaN or infinite component.
    #[error("{what} = {value:?} has a non-finite component; every component must be a finite number")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// Its value.
        value: [f64; 4],
    },
}
