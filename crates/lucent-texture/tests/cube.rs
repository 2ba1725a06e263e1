//! Cube-map orientation: the 26 axis, edge and corner directions land on the
//! face and texel the documentation gives; non-tie directions follow the
//! documented face bases exactly; texel directions round-trip; the cross and
//! equirectangular layouts are continuous and unmirrored.

mod common;

use common::num;
use lucent_texture::glam::{Vec2, Vec3, Vec4};
use lucent_texture::{
    CubeFace, CubeMap, Filter, Role, SamplerPreset, TexelFormat, Texture2d, TextureError, Wrap, equirect_direction,
};
use std::fmt::Write;

use CubeFace::{NegX, NegY, NegZ, PosX, PosY, PosZ};

/// The module docs' table, written out again: outward axis, +s, +t.
fn documented_basis(face: CubeFace) -> (Vec3, Vec3, Vec3) {
    match face {
        PosX => (Vec3::X, -Vec3::Z, -Vec3::Y),
        NegX => (-Vec3::X, Vec3::Z, -Vec3::Y),
        PosY => (Vec3::Y, Vec3::X, Vec3::Z),
        NegY => (-Vec3::Y, Vec3::X, -Vec3::Z),
        PosZ => (Vec3::Z, Vec3::X, -Vec3::Y),
        NegZ => (-Vec3::Z, -Vec3::X, -Vec3::Y),
    }
}

/// A direction, its face, (s, t) and texel.
type Documented = ([i8; 3], CubeFace, [f32; 2], [u32; 2]);

/// The 26 directions with the face, (s, t) and texel of a 3x3 face that the
/// documentation gives (ties: z beats y and x, y beats x; texel indices
/// clamped to the face).
#[rustfmt::skip]
const TWENTY_SIX: [Documented; 26] = [
    // The six axes: face centres.
    ([ 1,  0,  0], PosX, [0.5, 0.5], [1, 1]),
    ([-1,  0,  0], NegX, [0.5, 0.5], [1, 1]),
    ([ 0,  1,  0], PosY, [0.5, 0.5], [1, 1]),
    ([ 0, -1,  0], NegY, [0.5, 0.5], [1, 1]),
    ([ 0,  0,  1], PosZ, [0.5, 0.5], [1, 1]),
    ([ 0,  0, -1], NegZ, [0.5, 0.5], [1, 1]),
    // The four edges around z = 0: y beats x.
    ([ 1,  1,  0], PosY, [1.0, 0.5], [2, 1]),
    ([-1,  1,  0], PosY, [0.0, 0.5], [0, 1]),
    ([ 1, -1,  0], NegY, [1.0, 0.5], [2, 1]),
    ([-1, -1,  0], NegY, [0.0, 0.5], [0, 1]),
    // The eight edges with z: z beats x and y.
    ([ 1,  0,  1], PosZ, [1.0, 0.5], [2, 1]),
    ([-1,  0,  1], PosZ, [0.0, 0.5], [0, 1]),
    ([ 0,  1,  1], PosZ, [0.5, 0.0], [1, 0]),
    ([ 0, -1,  1], PosZ, [0.5, 1.0], [1, 2]),
    ([ 1,  0, -1], NegZ, [0.0, 0.5], [0, 1]),
    ([-1,  0, -1], NegZ, [1.0, 0.5], [2, 1]),
    ([ 0,  1, -1], NegZ, [0.5, 0.0], [1, 0]),
    ([ 0, -1, -1], NegZ, [0.5, 1.0], [1, 2]),
    // The eight corners: z wins.
    ([ 1,  1,  1], PosZ, [1.0, 0.0], [2, 0]),
    ([-1,  1,  1], PosZ, [0.0, 0.0], [0, 0]),
    ([ 1, -1,  1], PosZ, [1.0, 1.0], [2, 2]),
    ([-1, -1,  1], PosZ, [0.0, 1.0], [0, 2]),
    ([ 1,  1, -1], NegZ, [0.0, 0.0], [0, 0]),
    ([-1,  1, -1], NegZ, [1.0, 0.0], [2, 0]),
    ([ 1, -1, -1], NegZ, [0.0, 1.0], [0, 2]),
    ([-1, -1, -1], NegZ, [1.0, 1.0], [2, 2]),
];

fn dir(d: [i8; 3]) -> Vec3 {
    Vec3::new(d[0].into(), d[1].into(), d[2].into())
}

/// A cube whose every texel holds its own face and position, so a sample
/// says which texel it read.
fn id_cube(n: u32) -> CubeMap {
    CubeMap::from_fn("ids", n, TexelFormat::Rgba16Float, Role::Data, |f, x, y| {
        Vec4::new(f.index() as f32, x as f32, y as f32, 1.0)
    })
    .unwrap()
}

fn id_of(v: Vec4) -> (CubeFace, u32, u32) {
    let v = v.round();
    (CubeFace::from_index(v.x as u32).expect("a face"), v.y as u32, v.z as u32)
}

#[test]
fn twenty_six_directions_hit_the_documented_face_and_texel() {
    let cube = id_cube(3);
    let nearest = SamplerPreset::NEAREST_CLAMP;
    for (d, face, st, texel) in TWENTY_SIX {
        for length in [1.0, 0.01, 1000.0] {
            let v = dir(d) * length;
            let (f, uv) = CubeMap::direction_to_face_uv(v);
            assert_eq!(f, face, "{d:?}");
            assert!((uv - Vec2::from(st)).length() < 1e-6, "{d:?}: uv {uv}, documented {st:?}");
            assert_eq!(cube.texel_at(v), (face, texel[0], texel[1]), "{d:?}");
            assert_eq!(id_of(cube.sample_with(&nearest, v, 0.0)), (face, texel[0], texel[1]), "{d:?} sampled");
        }
        // The normalised direction (components no longer integers) gives the same.
        assert_eq!(CubeMap::direction_to_face_uv(dir(d).normalize()).0, face, "{d:?} normalised");
    }
}

#[test]
fn ties_are_only_ever_between_the_faces_that_meet() {
    // What a GPU with another tie rule may return: any face whose axis has
    // the largest magnitude. The CPU's choice is always one of them.
    for (d, face, _, _) in TWENTY_SIX {
        let m = d.map(|c| c.abs()).into_iter().max().unwrap();
        let candidates: Vec<CubeFace> = (0..3)
            .filter(|&a| d[a].abs() == m)
            .map(|a| CubeFace::from_index(2 * a as u32 + u32::from(d[a] < 0)).unwrap())
            .collect();
        assert!(candidates.contains(&face), "{d:?}: {face:?} is not among {candidates:?}");
    }
}

#[test]
fn non_tie_directions_follow_the_documented_bases() {
    // Every tie direction, nudged so that each of its non-zero axes in turn
    // wins; and a spread of general directions.
    let mut dirs = Vec::new();
    for (d, ..) in TWENTY_SIX {
        for a in 0..3 {
            if d[a] != 0 {
                let mut v = dir(d);
                v[a] *= 1.01;
                dirs.push(v);
            }
        }
    }
    for i in 0..2000 {
        let t = i as f32;
        dirs.push(Vec3::new((t * 0.73).sin() * 3.0, (t * 1.31).cos() * 2.0, (t * 0.37).sin() * 2.5 + 0.1));
    }
    for v in dirs {
        // The oracle: the face whose axis has the unique largest |component|.
        let a = v.abs();
        let axis = if a.x > a.y && a.x > a.z {
            0
        } else if a.y > a.z {
            1
        } else {
            2
        };
        let face = CubeFace::from_index(2 * axis + u32::from(v[axis as usize] < 0.0)).unwrap();
        let (n, right, down) = documented_basis(face);
        let p = v / v.dot(n); // on the face plane
        let expected = Vec2::new((p.dot(right) + 1.0) / 2.0, (p.dot(down) + 1.0) / 2.0);
        let (f, uv) = CubeMap::direction_to_face_uv(v);
        assert_eq!(f, face, "{v}");
        assert!((uv - expected).length() < 1e-5, "{v}: {uv} vs documented {expected}");
        assert_eq!(f.basis(), documented_basis(f));
    }
}

#[test]
fn texel_directions_round_trip() {
    for n in [1, 2, 3, 4, 5, 16] {
        let cube = id_cube(n);
        for face in CubeFace::ALL {
            for y in 0..n {
                for x in 0..n {
                    let d = cube.texel_direction(face, x, y);
                    assert!((d.length() - 1.0).abs() < 1e-6);
                    assert_eq!(cube.texel_at(d), (face, x, y), "n {n}: {d}");
                    assert_eq!(id_of(cube.sample(d)), (face, x, y), "n {n}: bilinear at a texel centre");
                }
            }
        }
    }
    // Texel (0, 0) is the top-left: on +Z (looking along +z, +x to the right
    // of the image and +y up) it points to -x, +y.
    let d = id_cube(4).texel_direction(PosZ, 0, 0);
    assert!(d.x < 0.0 && d.y > 0.0 && d.z > 0.0, "{d}");
}

#[test]
fn degenerate_directions_do_not_panic() {
    let cube = id_cube(3);
    for d in [Vec3::ZERO, Vec3::NAN, Vec3::INFINITY, Vec3::new(f32::NAN, 1.0, 0.0), Vec3::new(-0.0, -0.0, -0.0)] {
        let (f, uv) = CubeMap::direction_to_face_uv(d);
        assert_eq!((f, uv), (PosZ, Vec2::splat(0.5)), "{d}");
        for preset in SamplerPreset::all() {
            assert!(cube.sample_with(&preset, d, 0.0).is_finite());
        }
    }
}

/// A smooth function of direction for resampling tests.
fn smooth(d: Vec3) -> Vec4 {
    (d.normalize() * 0.5 + Vec3::splat(0.5)).extend(1.0)
}

/// Directions spread over the sphere, including near edges and corners.
fn spread(n: usize) -> impl Iterator<Item = Vec3> {
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    (0..n).map(move |i| {
        let z = 1.0 - 2.0 * (i as f32 + 0.5) / n as f32;
        let r = (1.0 - z * z).sqrt();
        Vec3::new(r * (golden * i as f32).cos(), r * (golden * i as f32).sin(), z)
    })
}

#[test]
fn bilinear_is_seamless_across_edges() {
    // A cube of a smooth function sampled anywhere, edges and corners
    // included, is within the interpolation error of the function: a face
    // joined to the wrong neighbour (or mirrored) would be off by ~1 there.
    let n = 16;
    let cube = CubeMap::from_direction_fn("smooth", n, TexelFormat::Rgba16Float, Role::Data, smooth).unwrap();
    let mut worst = 0.0f32;
    for d in spread(20_000)
        .chain([[1.0, 0.999, 0.0], [1.0, 1.0, 0.999], [-0.999, 1.0, 1.0], [0.0, -1.0, 0.9995]].map(Vec3::from_array))
    {
        let err = (cube.sample(d) - smooth(d)).abs().max_element();
        worst = worst.max(err);
    }
    assert!(worst < 0.02, "worst bilinear error {worst}");
}

#[test]
fn trilinear_on_cubes() {
    let cube = id_cube(4).with_mips();
    assert_eq!(cube.level_count(), 3);
    let d = Vec3::new(0.3, -0.2, 1.0);
    let tri = SamplerPreset::TRILINEAR_REPEAT;
    let l1 = cube.sample_level(Filter::Linear, d, 1);
    let l2 = cube.sample_level(Filter::Linear, d, 2);
    common::assert_close(cube.sample_with(&tri, d, 1.25), l1.lerp(l2, 0.25), 1e-3, "lod 1.25");
    // Level 2 is 1x1: nearest reads the face's mean, bilinear blends it with
    // the neighbouring faces' (seamless filtering, as on the GPU).
    assert_eq!(cube.sample_level(Filter::Nearest, d, 2), cube.face(PosZ).texel(2, 0, 0));
    assert!(l2.x != 4.0 && (3.0..5.0).contains(&l2.x), "{l2}");
}

/// A cross image whose cell of each face holds (face, x, y) in float texels,
/// and -1 in the six empty cells.
fn id_cross(n: u32) -> Texture2d {
    let cells = [(PosY, 1, 0), (NegX, 0, 1), (PosZ, 1, 1), (PosX, 2, 1), (NegZ, 3, 1), (NegY, 1, 2)];
    Texture2d::from_fn("cross.hdr", 4 * n, 3 * n, TexelFormat::Rgba16Float, Role::Data, |x, y| {
        match cells.iter().find(|c| c.1 == x / n && c.2 == y / n) {
            Some(c) => Vec4::new(c.0.index() as f32, (x % n) as f32, (y % n) as f32, 1.0),
            None => Vec4::splat(-1.0),
        }
    })
    .unwrap()
}

#[test]
fn cross_cells_are_the_documented_faces_unrotated() {
    let n = 4;
    let cube = CubeMap::from_horizontal_cross(&id_cross(n)).unwrap();
    assert_eq!(cube.size(), n);
    for face in CubeFace::ALL {
        for y in 0..n {
            for x in 0..n {
                assert_eq!(id_of(cube.face(face).texel(0, x, y)), (face, x, y));
            }
        }
    }
}

#[test]
fn cross_unfolds_continuously() {
    // Any two neighbouring cross pixels in different face cells must be
    // neighbours on the cube: their directions about one texel apart. A
    // mirrored or rotated cell would put them up to a whole face apart.
    let n = 8u32;
    let cross = id_cross(n);
    let cube = CubeMap::from_horizontal_cross(&cross).unwrap();
    let direction = |x: u32, y: u32| {
        let v = cross.texel(0, x, y);
        (v.x >= 0.0).then(|| {
            let (f, i, j) = id_of(v);
            cube.texel_direction(f, i, j)
        })
    };
    let texel_angle = 2.0 / n as f32;
    let mut seams = 0;
    for y in 0..3 * n {
        for x in 0..4 * n {
            for (nx, ny) in [(x + 1, y), (x, y + 1)] {
                if nx >= 4 * n || ny >= 3 * n || (nx / n, ny / n) == (x / n, y / n) {
                    continue;
                }
                if let (Some(a), Some(b)) = (direction(x, y), direction(nx, ny)) {
                    let angle = a.angle_between(b);
                    assert!(angle < 1.5 * texel_angle, "({x}, {y}) and ({nx}, {ny}) are {angle} rad apart");
                    seams += 1;
                }
            }
        }
    }
    assert_eq!(seams, 5 * n, "the cross has five shared edges");
}

#[test]
fn equirect_is_resampled_by_direction() {
    // A panorama of a smooth function of direction becomes a cube of the same function.
    let (w, h) = (256, 128);
    let pano = Texture2d::from_fn("pano", w, h, TexelFormat::Rgba16Float, Role::Data, |x, y| {
        smooth(equirect_direction(Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32)))
    })
    .unwrap();
    let cube = CubeMap::from_equirect(&pano, 16).unwrap();
    let mut worst = 0.0f32;
    for d in spread(5000) {
        worst = worst.max((cube.sample(d) - smooth(d)).abs().max_element());
    }
    assert!(worst < 0.03, "worst error {worst}");
    // The panorama's centre looks along -Z, its top row is +Y, and +X is three quarters across.
    let marked = Texture2d::from_fn("marks", w, h, TexelFormat::Rgba16Float, Role::Data, |x, y| {
        let u = (x as f32 + 0.5) / w as f32;
        Vec4::new(
            if (0.45..0.55).contains(&u) { 1.0 } else { 0.0 },
            if (0.7..0.8).contains(&u) { 1.0 } else { 0.0 },
            if y < 16 { 1.0 } else { 0.0 },
            1.0,
        )
    })
    .unwrap();
    let cube = CubeMap::from_equirect(&marked, 8).unwrap();
    let (front, right, up) = (cube.sample(-Vec3::Z), cube.sample(Vec3::X), cube.sample(Vec3::Y));
    assert!(front.x > 0.9 && right.y > 0.9 && up.z > 0.9, "{front} {right} {up}");
    assert!(cube.sample(Vec3::Z).x < 0.1 && cube.sample(-Vec3::X).y < 0.1 && cube.sample(-Vec3::Y).z < 0.1);
}

#[test]
fn equirect_colour_is_filtered_in_linear_light() {
    // Fine black/white columns average to linear 0.5 (sRGB 188), not 128.
    let pano = Texture2d::from_fn("stripes", 512, 256, TexelFormat::Rgba8, Role::Color, |x, _| {
        if x % 2 == 0 { Vec4::new(0.0, 0.0, 0.0, 1.0) } else { Vec4::ONE }
    })
    .unwrap();
    let cube = CubeMap::from_equirect(&pano, 4).unwrap();
    let code = cube.face(PosX).mips()[0].bytes()[0];
    assert!((183..=193).contains(&code), "{code}");
}

fn face_of_size(name: &str, w: u32, h: u32) -> Texture2d {
    Texture2d::from_rgba8(name, w, h, vec![255; (w * h * 4) as usize], Role::Color).unwrap()
}

#[test]
fn bad_cubes_name_the_face_or_the_proportions() {
    let faces = |w: [(u32, u32); 6]| {
        let names = ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"];
        std::array::from_fn(|i| face_of_size(names[i], w[i].0, w[i].1))
    };
    let ok = [(8, 8); 6];
    assert!(CubeMap::from_faces("ok", faces(ok)).is_ok());
    let mut other = ok;
    other[3] = (16, 16);
    match CubeMap::from_faces("cube", faces(other)) {
        Err(TextureError::CubeFaceSize { face: "-Y", size: (16, 16), expected: 8, name }) => assert_eq!(name, "ny.png"),
        r => panic!("{r:?}"),
    }
    let mut oblong = ok;
    oblong[5] = (8, 4);
    assert!(matches!(
        CubeMap::from_faces("cube", faces(oblong)),
        Err(TextureError::CubeFaceNotSquare { face: "-Z", size: (8, 4), .. })
    ));
    let mut first_oblong = ok;
    first_oblong[0] = (8, 9);
    assert!(matches!(
        CubeMap::from_faces("cube", faces(first_oblong)),
        Err(TextureError::CubeFaceNotSquare { face: "+X", .. })
    ));
    let mut mixed = faces(ok);
    mixed[2] = Texture2d::from_rgba8("py.png", 8, 8, vec![0; 256], Role::Data).unwrap();
    assert!(matches!(CubeMap::from_faces("cube", mixed), Err(TextureError::CubeFaceFormat { face: "+Y", .. })));

    for (w, h) in [(12, 8), (16, 16), (15, 9), (10, 6), (6, 8), (4, 2)] {
        let r = CubeMap::from_horizontal_cross(&face_of_size("cross.png", w, h));
        assert!(matches!(r, Err(TextureError::CrossProportions { size, .. }) if size == (w, h)), "{w}x{h}: {r:?}");
    }
    assert!(CubeMap::from_horizontal_cross(&face_of_size("cross.png", 4, 3)).is_ok());
    for (w, h) in [(100, 100), (300, 100), (99, 50)] {
        let r = CubeMap::from_equirect(&face_of_size("pano.png", w, h), 8);
        assert!(matches!(r, Err(TextureError::EquirectProportions { .. })), "{w}x{h}: {r:?}");
    }
    assert!(CubeMap::from_equirect(&face_of_size("pano.png", 64, 32), 8).is_ok());
    assert!(matches!(
        CubeMap::from_equirect(&face_of_size("pano.png", 64, 32), 0),
        Err(TextureError::EmptyImage { .. })
    ));
}

#[test]
fn upload_layout() {
    let cube = id_cube(8).with_mips();
    let d = cube.descriptor(Some("sky"));
    assert_eq!((d.size.width, d.size.height, d.size.depth_or_array_layers, d.mip_level_count), (8, 8, 6, 4));
    assert_eq!(cube.view_descriptor(None).dimension, Some(lucent_texture::wgpu_types::TextureViewDimension::Cube));
    let uploads = cube.uploads();
    assert_eq!(uploads.len(), 24);
    for u in &uploads {
        let side = 8 >> u.level;
        assert_eq!((u.size.width, u.size.height), (side, side));
        assert_eq!(u.layout.bytes_per_row, Some(side * 8));
        assert_eq!(u.bytes.len(), (side * side * 8) as usize);
        assert_eq!(u.bytes, cube.face(CubeFace::from_index(u.layer).unwrap()).mips()[u.level as usize].bytes());
    }
    assert!(cube.check_limit(8).is_ok());
    assert!(matches!(cube.check_limit(4), Err(TextureError::TooLarge { limit: 4, .. })));
}

#[test]
fn cube_face_table() {
    let cube = id_cube(3);
    let mut s = String::from("direction      face  (s, t)            texel of 3x3\n");
    for (d, ..) in TWENTY_SIX {
        let (f, uv) = CubeMap::direction_to_face_uv(dir(d));
        let (_, x, y) = cube.texel_at(dir(d));
        writeln!(s, "{:<14} {:<5} ({}, {})  ({x}, {y})", format!("{d:?}"), f.label(), num(uv.x), num(uv.y)).unwrap();
    }
    s.push_str("\nface  layer  outward  +s (right)  +t (down)\n");
    for f in CubeFace::ALL {
        let (n, r, dn) = f.basis();
        writeln!(s, "{:<5} {:<6} {:<8} {:<11} {}", f.label(), f.index(), label(n), label(r), label(dn)).unwrap();
    }
    insta::assert_snapshot!(s);
}

fn label(v: Vec3) -> String {
    let axis = ["X", "Y", "Z"][v.abs().max_position()];
    format!("{}{axis}", if v.max_element() > 0.0 { "+" } else { "-" })
}

#[test]
fn wrap_is_ignored_by_cubes() {
    let cube = id_cube(4);
    let d = Vec3::new(1.0, 0.99, 0.3);
    let a = cube.sample_with(&SamplerPreset::new(Filter::Linear, false, Wrap::Repeat), d, 0.0);
    let b = cube.sample_with(&SamplerPreset::new(Filter::Linear, false, Wrap::Mirror), d, 0.0);
    assert_eq!(a, b);
}
