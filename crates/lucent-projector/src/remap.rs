//! The unit-square remap: from the canonical square [-1, 1]^2 of clip space
//! to the texture's unit square [0, 1]^2.

use glam::{Mat4, Vec4};

/// Clip -> texture coordinates for wgpu, applied before the divide by w:
///
/// ```text
/// u w = 0.5 x + 0.5 w        u = 0.5 x/w + 0.5
/// v w = -0.5 y + 0.5 w       v = 0.5 - 0.5 y/w   (v flipped)
/// z   = z                    wgpu's clip depth is already in [0, 1]
/// w   = w
/// ```
///
/// The lecture's OpenGL version maps y the same way as x, because OpenGL's
/// texture origin is the bottom-left corner. A wgpu texture's row 0 is its
/// top, and clip y = +1 is the top of the projected image, so v must flip or
/// every slide (and every shadow map read) comes out upside down. Depth is
/// not remapped: OpenGL's [-1, 1] needed the same 0.5 z + 0.5 as x; wgpu's
/// projection already writes [0, 1].
pub const UNIT_SQUARE_REMAP: Mat4 = Mat4::from_cols(
    Vec4::new(0.5, 0.0, 0.0, 0.0),
    Vec4::new(0.0, -0.5, 0.0, 0.0),
    Vec4::new(0.0, 0.0, 1.0, 0.0),
    Vec4::new(0.5, 0.5, 0.0, 1.0),
);
