//! The one error type of the crate, so that callers match on what went wrong
//! and show its message to a person as it is.

use std::path::PathBuf;
use thiserror::Error;

/// Why a texture or cube map could not be loaded, built or uploaded.
#[derive(Debug, Error)]
pub enum TextureError {
    /// The file could not be opened or read.
    #[error("cannot read {path}: {source}; check that the file exists and is readable")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The file is larger than any image within the limits can be.
    #[error(
        "{path} is {size} bytes, more than the {limit} bytes any image within lucent's texture limits takes; give a smaller image, or raise TextureLimits"
    )]
    FileTooLarge {
        /// The file.
        path: PathBuf,
        /// Its size (or the bytes read from a pipe before the bound).
        size: u64,
        /// The bound, `TextureLimits::file_bytes`.
        limit: u64,
    },
    /// The file is not a valid image of the format it was read as: truncated,
    /// corrupt, too large to decode, or of another format than the loader
    /// called expects.
    #[error("{path} is not a valid {format} image: {reason}")]
    Decode {
        /// The file (or the name given to in-memory data).
        path: PathBuf,
        /// "PNG", "JPEG" or "HDR".
        format: &'static str,
        /// What the decoder reported, and what to do.
        reason: String,
    },
    /// The file is an image lucent-texture does not read, or a variant of a
    /// format it does not handle.
    #[error(
        "{path} is {what}, which lucent-texture does not read; it reads PNG, JPEG and Radiance HDR (.hdr) \
         images, so convert it to one of those"
    )]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// What kind of file it is ("a TIFF image").
        what: String,
    },
    /// Raw pixels whose count does not match the dimensions given with them.
    #[error(
        "{name}: {width}x{height} RGBA texels need {expected} values, but {actual} were given; \
         pass width * height * 4 values, row by row from the top"
    )]
    RawSize {
        /// The texture's name.
        name: String,
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
        /// `width * height * 4`.
        expected: usize,
        /// The length of the data.
        actual: usize,
    },
    /// An image with no texels, which no GPU texture can hold.
    #[error("{name} has no texels (its width or height is 0); a texture needs at least 1x1")]
    EmptyImage {
        /// The texture's name.
        name: String,
    },
    /// A cube face that is not square.
    #[error("cube face {face} ({name}) is {}x{}, but cube faces must be square; crop or resize it to NxN", size.0, size.1)]
    CubeFaceNotSquare {
        /// The face, as "+X", "-Y" and so on.
        face: &'static str,
        /// The face's texture name (its file when loaded).
        name: String,
        /// Its width and height.
        size: (u32, u32),
    },
    /// A cube face whose size differs from face +X's.
    #[error(
        "cube face {face} ({name}) is {}x{}, but face +X is {expected}x{expected}; \
         all six faces must have the same size",
        size.0,
        size.1
    )]
    CubeFaceSize {
        /// The face, as "+X", "-Y" and so on.
        face: &'static str,
        /// The face's texture name (its file when loaded).
        name: String,
        /// Its width and height.
        size: (u32, u32),
        /// The side of face +X, which the others must match.
        expected: u32,
    },
    /// A cube face whose texel format or role differs from face +X's.
    #[error(
        "cube face {face} ({name}) is {found}, but face +X is {expected}; \
         load all six faces with the same role from the same kind of file"
    )]
    CubeFaceFormat {
        /// The face, as "+X", "-Y" and so on.
        face: &'static str,
        /// The face's texture name (its file when loaded).
        name: String,
        /// Its format and role.
        found: String,
        /// Face +X's format and role.
        expected: String,
    },
    /// An image that cannot be a horizontal cross of six square faces.
    #[error(
        "{name} is {}x{}, which is not a horizontal cube cross: expected width:height = 4:3 with the width a \
         multiple of 4 (for example 1024x768 for 256x256 faces){}",
        size.0,
        size.1,
        cross_hint(*size)
    )]
    CrossProportions {
        /// The image's name (its file when loaded).
        name: String,
        /// Its width and height.
        size: (u32, u32),
    },
    /// An image that cannot be an equirectangular panorama.
    #[error(
        "{name} is {}x{}, but an equirectangular panorama is twice as wide as it is high \
         (2:1, for example 2048x1024); crop or resize it",
        size.0,
        size.1
    )]
    EquirectProportions {
        /// The image's name (its file when loaded).
        name: String,
        /// Its width and height.
        size: (u32, u32),
    },
    /// A texture (or an image's header) larger than lucent's
    /// [`TextureLimits`](crate::TextureLimits), refused before allocating it.
    #[error(
        "{name} is {width}x{height}, over lucent's texture limits ({} texels a side, {} texels in all); \
         downscale the image, or load it with larger TextureLimits if you trust it",
        limits.max_dimension, limits.max_texels
    )]
    OverLimit {
        /// The texture's name (its file when loaded).
        name: String,
        /// The width claimed.
        width: u32,
        /// The height claimed.
        height: u32,
        /// The limits it broke.
        limits: crate::TextureLimits,
    },
    /// A filter or wrap mode named by a word lucent-texture does not know.
    #[error("unknown {what} {given:?}; use one of: {valid}")]
    UnknownName {
        /// "filter" or "wrap mode".
        what: &'static str,
        /// The word given.
        given: String,
        /// The words accepted.
        valid: &'static str,
    },
    /// A texture larger than the device can hold.
    #[error(
        "{name} is {width}x{height}, larger than the device's max_texture_dimension_2d limit of {limit}; \
         downscale the image, or request a device with a higher limit"
    )]
    TooLarge {
        /// The texture's name (its file when loaded).
        name: String,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// The device's `max_texture_dimension_2d`.
        limit: u32,
    },
}

/// A vertical cross is the common mistake, so it gets named.
fn cross_hint((w, h): (u32, u32)) -> &'static str {
    if w > 0 && u64::from(w) * 4 == u64::from(h) * 3 {
        "; this looks like a vertical cross (3:4), which is not supported: rearrange it into the horizontal layout"
    } else {
        ""
    }
}
