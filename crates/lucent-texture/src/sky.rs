//! A sky cube map whose faces say which face they are, for checking the
//! orientation of environment mapping by eye rather than trusting a table.

use crate::TextureError;
use crate::cube::{CubeMap, texel_direction};
use crate::texture::{Role, TexelFormat};
use glam::Vec3;

/// 5x7 glyphs, one row per byte, most significant of the 5 bits on the left.
fn glyph(c: char) -> [u8; 7] {
    match c {
        '+' => [0b00000, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0b00000],
        '-' => [0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000],
        'X' => [0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001],
        'Y' => [0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100, 0b00100],
        'Z' => [0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111],
        _ => [0; 7],
    }
}

/// Whether cell (cx, cy) of a two-glyph label (11x7 cells: glyph, gap, glyph) is set.
fn label_cell(label: &str, cx: i64, cy: i64) -> bool {
    if !(0..11).contains(&cx) || !(0..7).contains(&cy) || cx == 5 {
        return false;
    }
    let (ch, col) = if cx < 5 { (0, cx) } else { (1, cx - 6) };
    let Some(c) = label.chars().nth(ch) else { return false };
    glyph(c)[cy as usize] >> (4 - col) & 1 == 1
}

/// The face tints, in layer order.
const HUES: [Vec3; 6] = [
    Vec3::new(0.9, 0.1, 0.1),
    Vec3::new(0.1, 0.8, 0.8),
    Vec3::new(0.1, 0.8, 0.1),
    Vec3::new(0.8, 0.1, 0.8),
    Vec3::new(0.1, 0.2, 0.9),
    Vec3::new(0.85, 0.8, 0.1),
];

/// The sky without labels or tint: zenith blue to a pale horizon, then a
/// dark ground below it.
fn gradient(dir: Vec3) -> Vec3 {
    let e = dir.normalize_or_zero().y;
    if e >= 0.0 {
        Vec3::new(0.75, 0.82, 0.9).lerp(Vec3::new(0.1, 0.25, 0.7), e.sqrt())
    } else {
        Vec3::new(0.35, 0.3, 0.25).lerp(Vec3::new(0.08, 0.06, 0.05), (-e).sqrt())
    }
}

/// The labelled sky cube map, `size` texels a side, sRGB colour.
///
/// Each face has its own hue (the two faces of an axis complementary: +X
/// red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow) over a sky
/// gradient that follows the direction's elevation (blue zenith, pale
/// horizon, dark ground), so a mirror shows both which face it reflects and
/// which way is up. The label ("+X", ...) is drawn upright and unmirrored in
/// the face image, white with a black outline, over about half the face. In
/// lucent's right-handed world it therefore reads mirrored when the sky is
/// seen directly and correctly in a mirror (see [`CubeMap`]).
pub fn sky_cube(size: u32) -> Result<CubeMap, TextureError> {
    // The label spans about half the face: 11 cells of `scale` texels, centred.
    let scale = (size / 22).max(1);
    let origin = |extent: u32| (i64::from(size) - i64::from(extent * scale)) / 2;
    let (ox, oy) = (origin(11), origin(7));
    CubeMap::from_fn("sky cube", size, TexelFormat::Rgba8, Role::Color, |face, x, y| {
        let base = gradient(texel_direction(size, face, x, y)).lerp(HUES[face as usize], 0.4);
        let cell = |dx: i64, dy: i64| {
            let (px, py) = (i64::from(x) + dx - ox, i64::from(y) + dy - oy);
            label_cell(face.label(), px.div_euclid(i64::from(scale)), py.div_euclid(i64::from(scale)))
        };
        let colour = if cell(0, 0) {
            Vec3::ONE
        } else if (-1..=1).any(|dy| (-1..=1).any(|dx| cell(dx, dy))) {
            Vec3::ZERO
        } else {
            base
        };
        colour.extend(1.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cube::CubeFace;

    #[test]
    fn labels_are_two_glyphs_with_a_gap() {
        let row =
            |label: &str, y: i64| (0..11).map(|x| if label_cell(label, x, y) { '#' } else { '.' }).collect::<String>();
        assert_eq!(row("+X", 3), "#####...#..");
        assert_eq!(row("-Z", 0), "......#####");
        assert_eq!(row("+Y", 6), "........#..");
    }

    #[test]
    fn every_face_has_a_label() {
        for f in CubeFace::ALL {
            assert!((0..7).any(|y| (0..11).any(|x| label_cell(f.label(), x, y))), "{}", f.label());
        }
    }
}
