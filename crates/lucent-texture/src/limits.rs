//! How large a texture lucent agrees to make, checked before anything is
//! allocated.
//!
//! An image header can claim any size: a 100-byte PNG may say it is
//! 100,000 x 100,000, and decoding it would ask for 40 GB. Every loader reads
//! the header first and refuses sizes over these limits with a typed error;
//! the decoder then runs under the same limits, so a lying header cannot
//! allocate past them either.

use crate::TextureError;

/// The largest texture lucent makes. The defaults cover every texture a GPU
/// commonly takes (16384 per side) up to 64 M texels (8192 x 8192: 256 MiB
/// as 8-bit RGBA, 1 GiB while an HDR image is decoded as f32); raise them for
/// larger images you trust.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureLimits {
    /// The longest side, in texels.
    pub max_dimension: u32,
    /// Width times height.
    pub max_texels: u64,
}

impl Default for TextureLimits {
    fn default() -> Self {
        Self { max_dimension: 16384, max_texels: 1 << 26 }
    }
}

impl TextureLimits {
    /// `width x height` within the limits, or [`TextureError::OverLimit`]
    /// naming `name`.
    pub fn check(&self, name: &str, width: u32, height: u32) -> Result<(), TextureError> {
        let texels = u64::from(width) * u64::from(height);
        if width > self.max_dimension || height > self.max_dimension || texels > self.max_texels {
            return Err(TextureError::OverLimit { name: name.to_owned(), width, height, limits: *self });
        }
        Ok(())
    }

    /// The largest file read for a texture under these limits: the largest
    /// image at 8 bytes a texel (16-bit RGBA) stored without compression,
    /// and 1 MiB for headers and chunks. A file over it is refused from its
    /// size before a byte is read; a pipe is cut there.
    pub fn file_bytes(&self) -> u64 {
        self.max_texels.saturating_mul(8).saturating_add(1 << 20)
    }

    /// The decoder's own limits: the same sides, and an allocation cap of
    /// the largest decoded image (16 bytes a texel, f32 RGBA) plus slack for
    /// the decoder's buffers.
    pub(crate) fn decoder(&self) -> image::Limits {
        let mut l = image::Limits::default();
        l.max_image_width = Some(self.max_dimension);
        l.max_image_height = Some(self.max_dimension);
        l.max_alloc = Some(self.max_texels.saturating_mul(16).saturating_add(64 << 20));
        l
    }
}

/// `width * height * bytes_per_texel` without overflow, as a `usize`.
pub(crate) fn byte_size(width: u32, height: u32, bytes_per_texel: u32) -> Option<usize> {
    u64::from(width)
        .checked_mul(u64::from(height))?
        .checked_mul(u64::from(bytes_per_texel))
        .and_then(|n| usize::try_from(n).ok())
}
