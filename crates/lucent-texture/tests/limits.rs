//! Sizes are checked before anything is allocated: a header that claims a
//! huge image, a procedural texture or cube map asked for at an absurd size,
//! and raw data whose claimed size overflows, each give
//! `TextureError::OverLimit` at once instead of an allocation failure, a
//! wrapped size or a panic.

use image::{DynamicImage, ImageBuffer, ImageFormat, Rgba};
use lucent_texture::glam::Vec4;
use lucent_texture::{CubeMap, Role, TexelFormat, Texture2d, TextureError, TextureLimits, decode, decode_with};
use std::time::{Duration, Instant};

fn png(w: u32, h: u32) -> Vec<u8> {
    let img = DynamicImage::ImageRgba8(ImageBuffer::from_fn(w, h, |x, y| Rgba([x as u8, y as u8, 7, 255])));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, ImageFormat::Png).unwrap();
    out.into_inner()
}

/// CRC-32 (IEEE), as PNG chunks carry it.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
        }
    }
    !crc
}

/// A real 1x1 PNG whose IHDR says `w x h` (with a valid CRC, so only the
/// size lies).
fn lying_png(w: u32, h: u32) -> Vec<u8> {
    let mut bytes = png(1, 1);
    assert_eq!(&bytes[12..16], b"IHDR");
    bytes[16..20].copy_from_slice(&w.to_be_bytes());
    bytes[20..24].copy_from_slice(&h.to_be_bytes());
    let crc = crc32(&bytes[12..29]);
    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    bytes
}

fn over_limit<T: std::fmt::Debug>(r: Result<T, TextureError>, what: &str) -> String {
    match r {
        Err(e @ TextureError::OverLimit { .. }) => e.to_string(),
        other => panic!("{what}: expected OverLimit, got {other:?}"),
    }
}

#[test]
fn a_header_claiming_a_huge_image_is_refused_before_decoding() {
    let start = Instant::now();
    let msg = over_limit(decode(&lying_png(100_000, 100_000), "huge.png", Role::Color), "PNG 100000x100000");
    assert!(msg.contains("huge.png is 100000x100000") && msg.contains("TextureLimits"), "{msg}");
    // The RGBE header of a Radiance file, with no pixels behind it.
    let hdr = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n";
    over_limit(decode(hdr, "huge.hdr", Role::Color), "HDR 100000x100000");
    // Within the side limit but over the texel count.
    over_limit(decode(&lying_png(16_000, 16_000), "wide.png", Role::Color), "PNG 16000x16000");
    // Refused from the header alone: no time spent decoding 10^10 texels.
    assert!(start.elapsed() < Duration::from_secs(2), "took {:?}", start.elapsed());
}

#[test]
fn limits_can_be_tightened_and_raised() {
    let four = png(4, 4);
    assert!(decode(&four, "four.png", Role::Color).is_ok());
    let tight = TextureLimits { max_dimension: 3, ..TextureLimits::default() };
    over_limit(decode_with(&four, "four.png", Role::Color, &tight), "a 4x4 under a 3-texel side");
    let few = TextureLimits { max_texels: 15, ..TextureLimits::default() };
    over_limit(decode_with(&four, "four.png", Role::Color, &few), "16 texels under 15");
    let raised = TextureLimits { max_dimension: 1 << 20, max_texels: 1 << 40 };
    assert!(raised.check("big", 20_000, 20_000).is_ok());
    assert!(TextureLimits::default().check("big", 20_000, 20_000).is_err());
}

#[test]
fn absurd_sizes_and_overflowing_raw_data_are_errors_not_panics() {
    // 2^31 x 2^31 texels: 2^64 bytes at 4 a texel, which wraps to 0 in u64.
    let side = 1u32 << 31;
    over_limit(
        Texture2d::from_fn("procedural", side, side, TexelFormat::Rgba8, Role::Color, |_, _| Vec4::ONE),
        "from_fn 2^31 x 2^31",
    );
    over_limit(Texture2d::from_rgba8("raw", u32::MAX, u32::MAX, vec![0; 16], Role::Color), "raw u32::MAX squared");
    // Over the side limit: refused before the data is even looked at (so a
    // later bytes-per-row product cannot overflow u32).
    over_limit(Texture2d::from_rgba8("raw", 1 << 30, 1, vec![], Role::Color), "raw 2^30 x 1");
    // Large but representable: the data simply does not match the size.
    let r = Texture2d::from_rgba_f32("raw f32", 64, 2, &[0.0; 16], Role::Data);
    assert!(matches!(r, Err(TextureError::RawSize { expected: 512, actual: 16, .. })), "{r:?}");
    // A cube map of 2^30-texel faces from a small panorama.
    let panorama = Texture2d::from_fn("sky", 8, 4, TexelFormat::Rgba8, Role::Color, |_, _| Vec4::ONE).unwrap();
    over_limit(CubeMap::from_equirect(&panorama, 1 << 30), "cube faces of 2^30");
    // Ordinary sizes still work.
    assert!(CubeMap::from_equirect(&panorama, 4).is_ok());
}

/// A file larger than any image within the limits can be is refused from
/// its size, before a byte is read (it was read whole first: 1.1 GB
/// resident for a 1 GB file); a pipe is read once, through the bound.
#[test]
fn a_huge_file_is_refused_unread_and_a_pipe_is_read_once() {
    let dir = std::env::temp_dir().join(format!("lucent-texture-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let huge = dir.join("huge.png");
    // Sparse: 1 GiB in size, nothing on disk.
    std::fs::File::create(&huge).unwrap().set_len(1 << 30).unwrap();
    let start = Instant::now();
    let r = lucent_texture::load(&huge, Role::Color);
    assert!(start.elapsed() < Duration::from_millis(200), "refused from its size: {:?}", start.elapsed());
    let limit = TextureLimits::default().file_bytes();
    assert!(
        matches!(&r, Err(TextureError::FileTooLarge { size, limit: l, .. }) if *size == 1 << 30 && *l == limit),
        "{r:?}"
    );
    let e = r.unwrap_err().to_string();
    assert!(e.contains("huge.png") && e.contains("give a smaller image"), "{e}");

    let fifo = dir.join("slide.png");
    let _ = std::fs::remove_file(&fifo);
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let bytes = png(5, 3);
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::write(fifo, bytes).unwrap())
    };
    let t = lucent_texture::load(&fifo, Role::Color).unwrap();
    assert_eq!((t.width(), t.height()), (5, 3));
    writer.join().unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}
