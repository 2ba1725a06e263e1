//! Procedural textures for the demos and tests: they need no asset files, and
//! their exact content is known, so a render of them can be checked.
//!
//! Every pattern tiles: the last texel of a row meets the first.

use crate::TextureError;
use crate::normal::{GreenConvention, encode_normal};
use crate::texture::{Role, TexelFormat, Texture2d};
use glam::{Vec3, Vec4};

/// A `size`x`size` checkerboard of `squares` squares a side (at least 1),
/// starting with `a` at the top-left. Colours are linear values, stored in
/// the role's encoding (sRGB for [`Role::Color`]).
pub fn checker(size: u32, squares: u32, a: Vec4, b: Vec4, role: Role) -> Result<Texture2d, TextureError> {
    let squares = u64::from(squares.max(1));
    let cell = |c: u32| u64::from(c) * squares / u64::from(size.max(1));
    Texture2d::from_fn(format!("checker {size} x{squares}"), size, size, TexelFormat::Rgba8, role, |x, y| {
        if (cell(x) + cell(y)) % 2 == 0 { a } else { b }
    })
}

/// A `size`x`size` grid of `cells` cells a side (at least 1): lines
/// `line_width` texels wide in `line` on `background`. Lines are centred on
/// the cell boundaries, half at each side of the texture's edge, so the grid
/// tiles with every line the same width.
pub fn grid(
    size: u32,
    cells: u32,
    line_width: f32,
    line: Vec4,
    background: Vec4,
    role: Role,
) -> Result<Texture2d, TextureError> {
    let cell = size as f32 / cells.max(1) as f32;
    let half = line_width.max(0.0) / 2.0;
    let on_line = |c: u32| {
        let p = (c as f32 + 0.5).rem_euclid(cell);
        p < half || p > cell - half
    };
    Texture2d::from_fn(format!("grid {size} x{cells}"), size, size, TexelFormat::Rgba8, role, |x, y| {
        if on_line(x) || on_line(y) { line } else { background }
    })
}

/// Running-bond brickwork: an sRGB albedo and its tangent-space normal map
/// (OpenGL convention), `size`x`size`, 4 courses of 2 bricks, odd courses
/// offset by half a brick.
///
/// The normal map is the gradient of a height field (1 on a brick face, 0 in
/// the mortar, a smooth bevel between), by central differences that wrap, so
/// it tiles like the albedo. The bevels slope at about 45 degrees.
pub fn brick(size: u32) -> Result<(Texture2d, Texture2d), TextureError> {
    let s = size as f32;
    let mortar = (s / 64.0).max(0.5); // half the mortar joint
    let bevel = (s / 48.0).max(1.0);
    let (rows, cols) = (4.0, 2.0);
    // The brick under a texel centre, and the distance (texels) to its nearest joint.
    let at = |x: f32, y: f32| {
        let fy = (y / s * rows).rem_euclid(rows);
        let row = fy.floor();
        let fx = (x / s * cols + if row as u32 % 2 == 1 { 0.5 } else { 0.0 }).rem_euclid(cols);
        let col = fx.floor();
        let dx = (fx - col).min(1.0 - (fx - col)) * s / cols;
        let dy = (fy - row).min(1.0 - (fy - row)) * s / rows;
        (row as u32, col as u32, dx.min(dy))
    };
    let height = |x: f32, y: f32| smoothstep(mortar, mortar + bevel, at(x, y).2);
    let albedo =
        Texture2d::from_fn(format!("brick {size} albedo"), size, size, TexelFormat::Rgba8, Role::Color, |x, y| {
            let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
            let (row, col, _) = at(cx, cy);
            let shade = 0.75 + 0.5 * hash(row, col);
            let brick = Vec3::new(0.42, 0.11, 0.06) * shade;
            let mortar = Vec3::new(0.45, 0.43, 0.40);
            mortar.lerp(brick, height(cx, cy)).extend(1.0)
        })?;
    let normal =
        Texture2d::from_fn(format!("brick {size} normal"), size, size, TexelFormat::Rgba8, Role::Normal, |x, y| {
            let (cx, cy) = (x as f32 + 0.5, y as f32 + 0.5);
            let dhdx = (height(cx + 1.0, cy) - height(cx - 1.0, cy)) / 2.0;
            let dhdy = (height(cx, cy + 1.0) - height(cx, cy - 1.0)) / 2.0; // image rows go down
            // Height rises by `bevel` texels across the bevel: 45 degrees. +y is up
            // the image (OpenGL), the opposite of the row direction.
            let n = Vec3::new(-dhdx * bevel, dhdy * bevel, 1.0);
            let [r, g, b] = encode_normal(n, GreenConvention::OpenGl);
            Vec3::new(f32::from(r), f32::from(g), f32::from(b)).extend(255.0) / 255.0
        })?;
    Ok((albedo, normal))
}

fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A deterministic value in [0, 1) per brick, so bricks differ but every
/// build of the texture is identical.
fn hash(a: u32, b: u32) -> f32 {
    let mut h = a.wrapping_mul(0x9e37_79b9) ^ b.wrapping_mul(0x85eb_ca6b);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2c1b_3c6d);
    h ^= h >> 12;
    (h >> 8) as f32 / (1u32 << 24) as f32
}
