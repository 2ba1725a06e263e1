//! The X Window Dump format, as `xwd` writes a window of a 24-bit TrueColor
//! screen (Xvfb's): a big-endian header of 25 words, the window's name, the
//! colour map, then ZPixmap rows of 32-bit pixels.

use image::RgbaImage;

fn word(bytes: &[u8], i: usize) -> Result<u32, String> {
    let b = bytes.get(i * 4..i * 4 + 4).ok_or("the header is cut short")?;
    Ok(u32::from_be_bytes([b[0], b[1], b[2], b[3]]))
}

/// The image of an XWD file (24-bit depth, 32 bits a pixel).
pub fn decode(bytes: &[u8]) -> Result<RgbaImage, String> {
    let header_size = word(bytes, 0)? as usize;
    let (version, format, depth) = (word(bytes, 1)?, word(bytes, 2)?, word(bytes, 3)?);
    let (width, height) = (word(bytes, 4)?, word(bytes, 5)?);
    let byte_order = word(bytes, 7)?;
    let bits_per_pixel = word(bytes, 11)?;
    let bytes_per_line = word(bytes, 12)? as usize;
    let (red, green, blue) = (word(bytes, 14)?, word(bytes, 15)?, word(bytes, 16)?);
    let colors = word(bytes, 19)? as usize;
    if version != 7 || format != 2 || depth != 24 || bits_per_pixel != 32 {
        return Err(format!(
            "version {version}, format {format}, depth {depth}, {bits_per_pixel} bits a pixel: \
             only 24-bit ZPixmap dumps (version 7) are read"
        ));
    }
    let pixels = header_size + colors * 12;
    let need = pixels + bytes_per_line * height as usize;
    if bytes.len() < need {
        return Err(format!("{} bytes, {need} expected for {width}x{height}", bytes.len()));
    }
    let channel = |p: u32, mask: u32| ((p & mask) >> mask.trailing_zeros()) as u8;
    let mut image = RgbaImage::new(width, height);
    for (y, row) in bytes[pixels..need].chunks_exact(bytes_per_line).enumerate() {
        for x in 0..width as usize {
            let b = [row[x * 4], row[x * 4 + 1], row[x * 4 + 2], row[x * 4 + 3]];
            let p = if byte_order == 0 { u32::from_le_bytes(b) } else { u32::from_be_bytes(b) };
            let rgba = [channel(p, red), channel(p, green), channel(p, blue), 255];
            image.put_pixel(x as u32, y as u32, image::Rgba(rgba));
        }
    }
    Ok(image)
}
