//! The procedural textures: exact patterns, the brick normal map's
//! directions, the labelled sky, and the upload description of a texture.

use lucent_texture::glam::{Vec3, Vec4};
use lucent_texture::wgpu_types::{TextureDimension, TextureFormat, TextureUsages};
use lucent_texture::{
    CubeFace, GreenConvention, Role, Texture2d, TextureError, brick, checker, decode_normal, grid, sky_cube,
};
use std::fmt::Write;

const RED: Vec4 = Vec4::new(1.0, 0.0, 0.0, 1.0);
const BLUE: Vec4 = Vec4::new(0.0, 0.0, 1.0, 1.0);

#[test]
fn checker_squares() {
    let t = checker(8, 4, RED, BLUE, Role::Color).unwrap();
    assert_eq!((t.width(), t.height(), t.wgpu_format()), (8, 8, TextureFormat::Rgba8UnormSrgb));
    for (x, y, c) in [(0, 0, RED), (1, 1, RED), (2, 0, BLUE), (0, 2, BLUE), (2, 2, RED), (7, 7, RED), (7, 0, BLUE)] {
        assert_eq!(t.texel(0, x, y), c, "({x}, {y})");
    }
    // Sizes that do not divide evenly still give `squares` squares.
    let t = checker(10, 3, RED, BLUE, Role::Data).unwrap();
    let row: Vec<bool> = (0..10).map(|x| t.texel(0, x, 0) == RED).collect();
    assert_eq!(row, [true, true, true, true, false, false, false, true, true, true]);
    assert!(matches!(checker(0, 4, RED, BLUE, Role::Color), Err(TextureError::EmptyImage { .. })));
    assert_eq!(checker(4, 0, RED, BLUE, Role::Color).unwrap().texel(0, 3, 3), RED, "0 squares is 1");
}

#[test]
fn grid_lines_tile() {
    let t = grid(16, 4, 2.0, Vec4::ONE, Vec4::new(0.0, 0.0, 0.0, 1.0), Role::Color).unwrap();
    let row: String = (0..16).map(|x| if t.texel(0, x, 2).x > 0.5 { '#' } else { '.' }).collect();
    assert_eq!(row, "#..##..##..##..#");
    let col: String = (0..16).map(|y| if t.texel(0, 2, y).x > 0.5 { '#' } else { '.' }).collect();
    assert_eq!(col, row);
}

#[test]
fn brick_normals_point_out_of_the_grooves() {
    let size = 128;
    let (albedo, normal) = brick(size).unwrap();
    assert_eq!((albedo.role(), normal.role()), (Role::Color, Role::Normal));
    assert_eq!(
        (albedo.wgpu_format(), normal.wgpu_format()),
        (TextureFormat::Rgba8UnormSrgb, TextureFormat::Rgba8Unorm)
    );
    let texel = |x: u32, y: u32| {
        let b = &normal.mips()[0].bytes()[((y * size + x) * 4) as usize..][..3];
        [b[0], b[1], b[2]]
    };
    let n = |x, y| decode_normal(texel(x, y), GreenConvention::OpenGl);
    let flat = |x, y| (n(x, y) - Vec3::Z).length() < 0.01;
    // 4 courses 32 texels high of bricks 64 wide; course 0 has joints at
    // x = 0 and 64. Mortar reaches 2 texels either side of a joint, then a
    // bevel of 2.7 texels rises to the brick's face.
    assert!(flat(32, 16), "a brick's face is flat: {}", n(32, 16));
    assert!(flat(0, 16) && flat(127, 16), "so is the mortar, on both sides of the seam");
    assert!(n(3, 16).x < -0.3, "the left bevel of a brick faces -x: {}", n(3, 16));
    assert!(n(60, 16).x > 0.3, "the right bevel faces +x: {}", n(60, 16));
    assert!(n(32, 3).y > 0.3, "the top bevel faces up the image, +y in OpenGL: {}", n(32, 3));
    assert!(n(32, 28).y < -0.3, "the bottom bevel faces -y: {}", n(32, 28));
    assert!(decode_normal(texel(32, 3), GreenConvention::DirectX).y < -0.3, "read as DirectX it would face down");
    // Course 1 is offset by half a brick: its joints are at x = 32 and 96.
    assert!(n(35, 48).x < -0.3 && flat(3, 48), "{} {}", n(35, 48), n(3, 48));
    // Mortar is lighter than brick in the albedo, and bricks differ.
    assert!(albedo.texel(0, 0, 16).y > albedo.texel(0, 32, 16).y);
    let bricks: Vec<Vec4> =
        [(32, 16), (96, 16), (0, 48), (64, 48)].iter().map(|&(x, y)| albedo.texel(0, x, y)).collect();
    assert!(bricks.windows(2).any(|w| w[0] != w[1]));
    // Every texel is a unit normal facing out of the surface.
    for y in 0..size {
        for x in 0..size {
            assert!(n(x, y).z > 0.5, "({x}, {y}): {}", n(x, y));
        }
    }
}

#[test]
fn sky_faces_are_labelled_and_tinted() {
    let sky = sky_cube(48).unwrap();
    assert_eq!((sky.size(), sky.role(), sky.wgpu_format()), (48, Role::Color, TextureFormat::Rgba8UnormSrgb));
    // The label sits at the face centre: white ink there, the axis direction.
    let mut means = Vec::new();
    for f in CubeFace::ALL {
        let face = sky.face(f);
        let white = face.level_linear(0).iter().filter(|v| v.truncate().min_element() > 0.99).count();
        assert!(white > 30, "{}: {white} label texels", f.label());
        means.push(face.level_linear(0).iter().copied().sum::<Vec4>() / (48.0 * 48.0));
    }
    // The hue of each face wins in its own channel mix: +X is the reddest, +Z the bluest.
    let reddest = (0..6).max_by(|&a, &b| (means[a].x - means[a].z).total_cmp(&(means[b].x - means[b].z))).unwrap();
    let bluest = (0..6).max_by(|&a, &b| (means[a].z - means[a].x).total_cmp(&(means[b].z - means[b].x))).unwrap();
    assert_eq!((reddest, bluest), (0, 4));
    // Up is sky, down is ground.
    let (up, down) = (sky.sample(Vec3::new(0.8, 1.0, 0.8)), sky.sample(Vec3::new(0.8, -1.0, 0.8)));
    assert!(up.z > down.z && up.length() > down.length(), "{up} {down}");
}

#[test]
fn sky_labels() {
    // At 22 texels a side the label is 11x7 texels, one per glyph cell: the
    // snapshot shows each face image as stored (row 0 at the top), so "+X"
    // reads left to right on the face image.
    let sky = sky_cube(22).unwrap();
    let mut s = String::new();
    for f in CubeFace::ALL {
        writeln!(s, "{}:", f.label()).unwrap();
        for y in 6..16 {
            let row: String = (4..18)
                .map(|x| {
                    let v = sky.face(f).texel(0, x, y).truncate();
                    if v.min_element() > 0.99 {
                        '#'
                    } else if v.max_element() < 0.01 {
                        'o'
                    } else {
                        '.'
                    }
                })
                .collect();
            writeln!(s, "  {row}").unwrap();
        }
    }
    insta::assert_snapshot!(s);
}

#[test]
fn texture_upload_description() {
    let t = checker(64, 8, RED, BLUE, Role::Color).unwrap().with_mips();
    let d = t.descriptor(Some("checker"));
    assert_eq!((d.label, d.size.width, d.size.height, d.size.depth_or_array_layers), (Some("checker"), 64, 64, 1));
    assert_eq!((d.mip_level_count, d.sample_count, d.dimension), (7, 1, TextureDimension::D2));
    assert_eq!(
        (d.format, d.usage),
        (TextureFormat::Rgba8UnormSrgb, TextureUsages::TEXTURE_BINDING | TextureUsages::COPY_DST)
    );
    let uploads = t.uploads();
    assert_eq!(uploads.len(), 7);
    for (level, u) in uploads.iter().enumerate() {
        let side = 64 >> level;
        assert_eq!(
            (u.level, u.layer, u.size.width, u.layout.bytes_per_row, u.layout.rows_per_image),
            (level as u32, 0, side, Some(side * 4), Some(side))
        );
        assert_eq!(u.bytes.len() as u32, side * side * 4);
        assert_eq!(t.bytes_per_row(level as u32), Some(side * 4));
    }
    assert_eq!(t.bytes_per_row(7), None);
    assert!(t.check_limit(64).is_ok());
    let e = t.check_limit(63).unwrap_err();
    assert!(e.to_string().contains("max_texture_dimension_2d limit of 63"), "{e}");
    let n = Texture2d::from_rgba8("n", 1, 1, vec![128, 128, 255, 255], Role::Normal).unwrap();
    assert_eq!(n.descriptor(None).format, TextureFormat::Rgba8Unorm);
}
