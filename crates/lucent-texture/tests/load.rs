//! Loading PNG, JPEG and HDR files by role, and every bad input of the
//! brief giving its typed error (never a panic), with the messages snapshotted.

mod common;

use common::scratch;
use image::{DynamicImage, ImageBuffer, ImageFormat, Luma, Rgb, Rgba};
use lucent_texture::glam::Vec4;
use lucent_texture::{
    CubeMap, Role, TexelFormat, Texture2d, TextureError, decode, load, load_cube_cross, load_cube_faces, load_equirect,
    load_hdr, load_jpeg, load_png,
};
use std::path::{Path, PathBuf};

fn rgba_image(w: u32, h: u32) -> image::RgbaImage {
    ImageBuffer::from_fn(w, h, |x, y| Rgba([(x * 40) as u8, (y * 60) as u8, 200, 255 - x as u8]))
}

fn save(img: &DynamicImage, path: PathBuf, format: ImageFormat) -> PathBuf {
    img.save_with_format(&path, format).expect("write test image");
    path
}

fn png_bytes(img: &DynamicImage) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, ImageFormat::Png).expect("encode");
    out.into_inner()
}

#[test]
fn png_keeps_its_bytes_and_takes_the_role() {
    let dir = scratch("png");
    let img = rgba_image(5, 3);
    let path = save(&DynamicImage::ImageRgba8(img.clone()), dir.join("a.png"), ImageFormat::Png);
    for role in [Role::Color, Role::Normal, Role::Data] {
        let t = load_png(&path, role).unwrap();
        assert_eq!((t.width(), t.height(), t.format(), t.role()), (5, 3, TexelFormat::Rgba8, role));
        assert_eq!(t.mips()[0].bytes(), img.as_raw().as_slice());
        assert_eq!(t.name(), path.display().to_string());
    }
    let colour = load(&path, Role::Color).unwrap();
    let data = load(&path, Role::Data).unwrap();
    assert_eq!(colour.wgpu_format(), lucent_texture::wgpu_types::TextureFormat::Rgba8UnormSrgb);
    assert_eq!(data.wgpu_format(), lucent_texture::wgpu_types::TextureFormat::Rgba8Unorm);
    // Same bytes, different meaning: colour decodes sRGB, data does not. Alpha is linear in both.
    let (c, d) = (colour.texel(0, 1, 1), data.texel(0, 1, 1));
    assert!((d.x - 40.0 / 255.0).abs() < 1e-6 && (c.x - lucent_texture::srgb_to_linear(40.0 / 255.0)).abs() < 1e-6);
    assert_eq!(c.w, d.w);
}

#[test]
fn other_png_layouts_become_rgba8() {
    let dir = scratch("layouts");
    let grey: ImageBuffer<Luma<u8>, _> = ImageBuffer::from_fn(3, 2, |x, y| Luma([(x * 50 + y * 7) as u8]));
    let t = load(save(&DynamicImage::ImageLuma8(grey), dir.join("g.png"), ImageFormat::Png), Role::Data).unwrap();
    assert_eq!(&t.mips()[0].bytes()[4..8], [50, 50, 50, 255]);
    let rgb: ImageBuffer<Rgb<u8>, _> = ImageBuffer::from_fn(2, 2, |x, _| Rgb([x as u8 * 100, 1, 2]));
    let t = load(save(&DynamicImage::ImageRgb8(rgb), dir.join("rgb.png"), ImageFormat::Png), Role::Color).unwrap();
    assert_eq!(&t.mips()[0].bytes()[4..8], [100, 1, 2, 255]);
    let deep: ImageBuffer<Luma<u16>, _> = ImageBuffer::from_fn(2, 1, |x, _| Luma([x as u16 * 0xffff]));
    let t = load(save(&DynamicImage::ImageLuma16(deep), dir.join("deep.png"), ImageFormat::Png), Role::Data).unwrap();
    assert_eq!(t.mips()[0].bytes(), [0, 0, 0, 255, 255, 255, 255, 255]);
}

#[test]
fn jpeg_and_hdr() {
    let dir = scratch("jpeg_hdr");
    let flat: ImageBuffer<Rgb<u8>, _> = ImageBuffer::from_pixel(16, 8, Rgb([180, 90, 30]));
    let jpeg = save(&DynamicImage::ImageRgb8(flat), dir.join("a.jpg"), ImageFormat::Jpeg);
    let t = load_jpeg(&jpeg, Role::Color).unwrap();
    assert_eq!(
        (t.width(), t.height(), t.wgpu_format()),
        (16, 8, lucent_texture::wgpu_types::TextureFormat::Rgba8UnormSrgb)
    );
    let b = &t.mips()[0].bytes()[..4];
    assert!(b[0].abs_diff(180) <= 3 && b[1].abs_diff(90) <= 3 && b[2].abs_diff(30) <= 3 && b[3] == 255, "{b:?}");

    let hdr_image: ImageBuffer<Rgb<f32>, _> =
        ImageBuffer::from_fn(4, 2, |x, y| Rgb([x as f32 * 10.0, 0.25, y as f32 + 0.5]));
    let hdr = save(&DynamicImage::ImageRgb32F(hdr_image), dir.join("sky.hdr"), ImageFormat::Hdr);
    for t in [load_hdr(&hdr, Role::Color).unwrap(), load(&hdr, Role::Color).unwrap()] {
        assert_eq!(
            (t.format(), t.wgpu_format()),
            (TexelFormat::Rgba16Float, lucent_texture::wgpu_types::TextureFormat::Rgba16Float)
        );
        assert_eq!(t.bytes_per_row(0), Some(4 * 8));
        let v = t.texel(0, 3, 1);
        // RGBE keeps 8 bits of mantissa per channel: within 1%.
        let expected = Vec4::new(30.0, 0.25, 1.5, 1.0);
        assert!(((v - expected) / expected).abs().max_element() < 0.01, "{v}");
    }
}

#[test]
fn in_memory_images() {
    let bytes = png_bytes(&DynamicImage::ImageRgba8(rgba_image(2, 2)));
    let t = decode(&bytes, "embedded.png", Role::Data).unwrap();
    assert_eq!((t.width(), t.name()), (2, "embedded.png"));
    let raw = Texture2d::from_rgba8("raw", 1, 2, vec![1, 2, 3, 4, 5, 6, 7, 8], Role::Data).unwrap();
    assert_eq!(raw.texel(0, 0, 1), Vec4::new(5.0, 6.0, 7.0, 8.0) / 255.0);
    let f = Texture2d::from_rgba_f32("raw", 1, 1, &[1.5, -2.0, 1e6, 0.0], Role::Data).unwrap();
    assert_eq!(f.texel(0, 0, 0), Vec4::new(1.5, -2.0, 65504.0, 0.0));
}

/// What a loader or constructor made of one bad input.
type Outcome = Result<(), TextureError>;

fn ok<T>(r: Result<T, TextureError>) -> Outcome {
    r.map(|_| ())
}

fn write(path: PathBuf, bytes: &[u8]) -> PathBuf {
    std::fs::write(&path, bytes).expect("write test file");
    path
}

/// A PNG header claiming a 100000x100000 image: within the format, beyond any decoder's memory budget.
fn huge_png() -> Vec<u8> {
    let mut bytes = png_bytes(&DynamicImage::ImageRgba8(rgba_image(1, 1)));
    bytes[16..20].copy_from_slice(&100_000u32.to_be_bytes());
    bytes[20..24].copy_from_slice(&100_000u32.to_be_bytes());
    let crc = crc32(&bytes[12..29]);
    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    bytes
}

fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xffff_ffffu32;
    for &b in data {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xedb8_8320 } else { crc >> 1 };
        }
    }
    !crc
}

/// A minimal little-endian TIFF header for a 16-bit greyscale image.
fn tiff16() -> Vec<u8> {
    let mut t = b"II*\0".to_vec();
    t.extend(8u32.to_le_bytes());
    t.extend(2u16.to_le_bytes()); // two entries
    t.extend([0, 1, 3, 0, 1, 0, 0, 0, 4, 0, 0, 0]); // ImageWidth = 4
    t.extend([2, 1, 3, 0, 1, 0, 0, 0, 16, 0, 0, 0]); // BitsPerSample = 16
    t.extend(0u32.to_le_bytes());
    t
}

/// Every bad input of the brief: what it is and what came of it.
fn bad_inputs(dir: &Path) -> Vec<(&'static str, Outcome)> {
    let good_png = png_bytes(&DynamicImage::ImageRgba8(rgba_image(8, 8)));
    let mut flipped = good_png.clone();
    let mid = flipped.len() / 2;
    for b in &mut flipped[mid..mid + 8] {
        *b ^= 0x5a;
    }
    let mut jpeg = std::io::Cursor::new(Vec::new());
    DynamicImage::ImageRgb8(ImageBuffer::from_pixel(32, 32, Rgb([9, 99, 199])))
        .write_to(&mut jpeg, ImageFormat::Jpeg)
        .unwrap();
    let jpeg = jpeg.into_inner();
    let mut hdr = std::io::Cursor::new(Vec::new());
    DynamicImage::ImageRgb32F(ImageBuffer::from_pixel(8, 8, Rgb([1.0, 2.0, 3.0])))
        .write_to(&mut hdr, ImageFormat::Hdr)
        .unwrap();
    let hdr = hdr.into_inner();
    std::fs::create_dir_all(dir.join("folder.png")).unwrap();
    let garbage = [0x13, 0x37, 0xde, 0xad, 0xbe, 0xef, 0, 1, 2, 3, 4, 5, 6, 7];
    let faces = |name: &str, odd: Option<(usize, u32, u32)>| -> [PathBuf; 6] {
        std::array::from_fn(|i| {
            let (w, h) = match odd {
                Some((k, w, h)) if k == i => (w, h),
                _ => (8, 8),
            };
            let path = dir.join(format!("{name}{i}.png"));
            save(&DynamicImage::ImageRgba8(rgba_image(w, h)), path, ImageFormat::Png)
        })
    };
    let cross = |w, h| {
        save(&DynamicImage::ImageRgba8(rgba_image(w, h)), dir.join(format!("cross{w}x{h}.png")), ImageFormat::Png)
    };
    vec![
        ("missing file", ok(load(dir.join("missing.png"), Role::Color))),
        ("a directory", ok(load(dir.join("folder.png"), Role::Color))),
        ("empty .png", ok(load(write(dir.join("empty.png"), b""), Role::Color))),
        ("PNG cut in half", ok(load(write(dir.join("half.png"), &good_png[..good_png.len() / 2]), Role::Color))),
        ("PNG cut after its header", ok(load(write(dir.join("header.png"), &good_png[..40]), Role::Color))),
        ("PNG with corrupt image data", ok(load(write(dir.join("flipped.png"), &flipped), Role::Color))),
        ("garbage named .png", ok(load(write(dir.join("garbage.png"), &garbage), Role::Color))),
        ("garbage named .jpg", ok(load(write(dir.join("garbage.jpg"), &garbage), Role::Color))),
        ("garbage named .dat", ok(load(write(dir.join("garbage.dat"), &garbage), Role::Color))),
        ("garbage, no extension", ok(load(write(dir.join("garbage"), &garbage), Role::Color))),
        ("JPEG cut after its header", ok(load(write(dir.join("cut.jpg"), &jpeg[..20]), Role::Color))),
        ("HDR cut in its header", ok(load(write(dir.join("cut.hdr"), &hdr[..12]), Role::Color))),
        ("HDR cut in its pixels", ok(load(write(dir.join("pixels.hdr"), &hdr[..hdr.len() - 40]), Role::Color))),
        ("PNG claiming 100000x100000", ok(load(write(dir.join("huge.png"), &huge_png()), Role::Color))),
        ("16-bit greyscale TIFF", ok(load(write(dir.join("grey16.tif"), &tiff16()), Role::Data))),
        ("BMP", ok(load(write(dir.join("image.bmp"), b"BM\x3a\0\0\0\0\0\0\0\x36\0\0\0"), Role::Color))),
        ("a PNG given to load_jpeg", ok(load_jpeg(write(dir.join("really.jpg"), &good_png), Role::Color))),
        ("a JPEG given to load_png", ok(load_png(write(dir.join("really.png"), &jpeg), Role::Color))),
        ("raw pixels of the wrong length", ok(Texture2d::from_rgba8("raw", 4, 4, vec![0; 60], Role::Data))),
        ("raw pixels, 0x3", ok(Texture2d::from_rgba8("raw", 0, 3, vec![], Role::Data))),
        ("float pixels of the wrong length", ok(Texture2d::from_rgba_f32("floats", 2, 2, &[0.0; 4], Role::Data))),
        (
            "texture over the device limit",
            Texture2d::from_rgba8("big.png", 4096, 16, vec![0; 4096 * 16 * 4], Role::Color)
                .and_then(|t| t.check_limit(2048)),
        ),
        ("cube face -Y of another size", ok(load_cube_faces(faces("size", Some((3, 16, 16))), Role::Color))),
        ("cube face +Z not square", ok(load_cube_faces(faces("oblong", Some((4, 8, 6))), Role::Color))),
        (
            "cube faces missing one file",
            ok(load_cube_faces(
                std::array::from_fn::<_, 6, _>(|i| {
                    if i == 5 { dir.join("gone.png") } else { faces("one", None)[i].clone() }
                }),
                Role::Color,
            )),
        ),
        ("cross 16x16 (square)", ok(load_cube_cross(cross(16, 16), Role::Color))),
        ("cross 12x16 (vertical cross)", ok(load_cube_cross(cross(12, 16), Role::Color))),
        ("cross 15x9 (4:3 but not 4 faces wide)", ok(load_cube_cross(cross(15, 9), Role::Color))),
        ("equirect 64x64", ok(load_equirect(cross(64, 64), Role::Color, 16))),
        (
            "cube over the device limit",
            CubeMap::from_fn("big cube", 64, TexelFormat::Rgba8, Role::Color, |_, _, _| Vec4::ONE)
                .and_then(|c| c.check_limit(32)),
        ),
    ]
}

fn kind(e: &TextureError) -> &'static str {
    match e {
        TextureError::Io { .. } => "Io",
        TextureError::Decode { .. } => "Decode",
        TextureError::Unsupported { .. } => "Unsupported",
        TextureError::RawSize { .. } => "RawSize",
        TextureError::EmptyImage { .. } => "EmptyImage",
        TextureError::CubeFaceNotSquare { .. } => "CubeFaceNotSquare",
        TextureError::CubeFaceSize { .. } => "CubeFaceSize",
        TextureError::CubeFaceFormat { .. } => "CubeFaceFormat",
        TextureError::CrossProportions { .. } => "CrossProportions",
        TextureError::EquirectProportions { .. } => "EquirectProportions",
        TextureError::TooLarge { .. } => "TooLarge",
        TextureError::OverLimit { .. } => "OverLimit",
        TextureError::FileTooLarge { .. } => "FileTooLarge",
        TextureError::UnknownName { .. } => "UnknownName",
    }
}

#[test]
fn every_bad_input_gives_its_error() {
    let dir = scratch("bad_kinds");
    let expected = [
        ("missing file", "Io"),
        ("a directory", "Io"),
        ("empty .png", "Decode"),
        ("PNG cut in half", "Decode"),
        ("PNG cut after its header", "Decode"),
        ("PNG with corrupt image data", "Decode"),
        ("garbage named .png", "Decode"),
        ("garbage named .jpg", "Decode"),
        ("garbage named .dat", "Unsupported"),
        ("garbage, no extension", "Unsupported"),
        ("JPEG cut after its header", "Decode"),
        ("HDR cut in its header", "Decode"),
        ("HDR cut in its pixels", "Decode"),
        ("PNG claiming 100000x100000", "OverLimit"),
        ("16-bit greyscale TIFF", "Unsupported"),
        ("BMP", "Unsupported"),
        ("a PNG given to load_jpeg", "Decode"),
        ("a JPEG given to load_png", "Decode"),
        ("raw pixels of the wrong length", "RawSize"),
        ("raw pixels, 0x3", "EmptyImage"),
        ("float pixels of the wrong length", "RawSize"),
        ("texture over the device limit", "TooLarge"),
        ("cube face -Y of another size", "CubeFaceSize"),
        ("cube face +Z not square", "CubeFaceNotSquare"),
        ("cube faces missing one file", "Io"),
        ("cross 16x16 (square)", "CrossProportions"),
        ("cross 12x16 (vertical cross)", "CrossProportions"),
        ("cross 15x9 (4:3 but not 4 faces wide)", "CrossProportions"),
        ("equirect 64x64", "EquirectProportions"),
        ("cube over the device limit", "TooLarge"),
    ];
    let got = bad_inputs(&dir);
    assert_eq!(got.len(), expected.len());
    for ((what, outcome), (name, want)) in got.iter().zip(expected) {
        assert_eq!(*what, name);
        match outcome {
            Ok(()) => panic!("{what}: accepted"),
            Err(e) => assert_eq!(kind(e), want, "{what}: {e}"),
        }
    }
}

#[test]
fn error_messages() {
    let dir = scratch("bad_messages");
    let tmp = dir.display().to_string();
    let mut s = String::new();
    for (what, outcome) in bad_inputs(&dir) {
        let message = outcome.err().map_or("accepted".to_owned(), |e| e.to_string().replace(&tmp, "<tmp>"));
        s.push_str(&format!("{what}:\n  {message}\n"));
    }
    insta::assert_snapshot!(s);
}

#[test]
fn the_size_error_names_the_face_and_what_it_should_be() {
    let dir = scratch("face_message");
    let (_, outcome) = bad_inputs(&dir).into_iter().find(|(w, _)| *w == "cube face -Y of another size").unwrap();
    let message = outcome.unwrap_err().to_string();
    assert!(
        message.contains("cube face -Y") && message.contains("16x16") && message.contains("+X is 8x8"),
        "{message}"
    );
}

/// No prefix and no single corrupted byte of a valid file makes a decoder
/// panic; each gives an image or an error.
#[test]
fn damaged_files_never_panic() {
    let img = DynamicImage::ImageRgba8(rgba_image(9, 7));
    for format in [ImageFormat::Png, ImageFormat::Jpeg, ImageFormat::Hdr] {
        let img = if format == ImageFormat::Png { img.clone() } else { DynamicImage::ImageRgb32F(img.to_rgb32f()) };
        let img = if format == ImageFormat::Jpeg { DynamicImage::ImageRgb8(img.to_rgb8()) } else { img };
        let mut out = std::io::Cursor::new(Vec::new());
        img.write_to(&mut out, format).unwrap();
        let bytes = out.into_inner();
        let name = format!("damaged.{}", format.extensions_str()[0]);
        for len in 0..bytes.len() {
            let _ = decode(&bytes[..len], &name, Role::Color);
        }
        for i in 0..bytes.len() {
            for flip in [0xff, 0x01, 0x80] {
                let mut b = bytes.clone();
                b[i] ^= flip;
                if let Ok(t) = decode(&b, &name, Role::Color) {
                    assert!(t.width() > 0 && t.height() > 0);
                }
            }
        }
        assert!(decode(&bytes, &name, Role::Color).is_ok(), "{name} itself decodes");
    }
}
