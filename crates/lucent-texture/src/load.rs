//! PNG, JPEG and Radiance HDR files to [`Texture2d`], with every decoder
//! failure turned into a [`TextureError`] that names the file.

use crate::texture::{Role, Texture2d};
use crate::{TextureError, TextureLimits};
use image::{ImageError, ImageFormat};
use std::path::{Path, PathBuf};

/// The formats lucent-texture decodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Png,
    Jpeg,
    Hdr,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Png => "PNG",
            Kind::Jpeg => "JPEG",
            Kind::Hdr => "HDR",
        }
    }
    fn image_format(self) -> ImageFormat {
        match self {
            Kind::Png => ImageFormat::Png,
            Kind::Jpeg => ImageFormat::Jpeg,
            Kind::Hdr => ImageFormat::Hdr,
        }
    }
}

/// Loads a PNG, JPEG or HDR file, whichever it is.
///
/// The format is read from the file's first bytes, not its extension, so a
/// mislabelled file is still decoded (or named for what it is); the
/// extension is only a fallback for data too damaged to recognise. 8-bit and
/// 16-bit PNGs and JPEGs become [`TexelFormat::Rgba8`](crate::TexelFormat)
/// (16-bit channels are rounded to 8, the precision of the GPU format they
/// are uploaded to); HDR becomes `Rgba16Float` in linear light. Embedded gamma
/// and ICC profiles are ignored: 8-bit colour is taken to be sRGB, as nearly
/// every texture is. The texture has one level; call
/// [`with_mips`](Texture2d::with_mips) for a chain.
///
/// Images over [`TextureLimits::default`] are refused from their header,
/// before anything is allocated; [`load_with`] takes other limits.
pub fn load(path: impl AsRef<Path>, role: Role) -> Result<Texture2d, TextureError> {
    load_with(path, role, &TextureLimits::default())
}

/// [`load`] under `limits`.
pub fn load_with(path: impl AsRef<Path>, role: Role, limits: &TextureLimits) -> Result<Texture2d, TextureError> {
    let path = path.as_ref();
    let bytes = read(path, limits)?;
    let kind = sniff(&bytes, path)?;
    decode_as(&bytes, kind, path, role, limits)
}

/// Loads a PNG file; anything else is an error naming what it is.
pub fn load_png(path: impl AsRef<Path>, role: Role) -> Result<Texture2d, TextureError> {
    load_expecting(path.as_ref(), Kind::Png, role)
}

/// Loads a JPEG file; anything else is an error naming what it is.
pub fn load_jpeg(path: impl AsRef<Path>, role: Role) -> Result<Texture2d, TextureError> {
    load_expecting(path.as_ref(), Kind::Jpeg, role)
}

/// Loads a Radiance HDR (RGBE) file as linear half floats.
pub fn load_hdr(path: impl AsRef<Path>, role: Role) -> Result<Texture2d, TextureError> {
    load_expecting(path.as_ref(), Kind::Hdr, role)
}

/// Decodes an encoded PNG, JPEG or HDR image held in memory (an
/// `include_bytes!` asset, say); `name` stands for the file in messages.
pub fn decode(bytes: &[u8], name: &str, role: Role) -> Result<Texture2d, TextureError> {
    decode_with(bytes, name, role, &TextureLimits::default())
}

/// [`decode`] under `limits`.
pub fn decode_with(bytes: &[u8], name: &str, role: Role, limits: &TextureLimits) -> Result<Texture2d, TextureError> {
    let path = Path::new(name);
    decode_as(bytes, sniff(bytes, path)?, path, role, limits)
}

fn load_expecting(path: &Path, expected: Kind, role: Role) -> Result<Texture2d, TextureError> {
    let bytes = read(path, &TextureLimits::default())?;
    if image::guess_format(&bytes).is_err() {
        // Unrecognisable bytes go to the decoder asked for, which says what is wrong.
        return decode_as(&bytes, expected, path, role, &TextureLimits::default());
    }
    match sniff(&bytes, path)? {
        kind if kind == expected => decode_as(&bytes, kind, path, role, &TextureLimits::default()),
        kind => Err(TextureError::Decode {
            path: path.to_owned(),
            format: expected.name(),
            reason: format!(
                "it is a {} image; call lucent_texture::load, which reads PNG, JPEG and HDR alike",
                kind.name()
            ),
        }),
    }
}

/// Once, bounded by `limits`' file size (lucent-file): a 1 GB file is
/// refused before it is read, and `/dev/stdin` or a pipe can be given.
fn read(path: &Path, limits: &TextureLimits) -> Result<Vec<u8>, TextureError> {
    lucent_file::read_bounded(path, limits.file_bytes()).map_err(|e| match e {
        lucent_file::FileError::TooLarge { size, limit, .. } => {
            TextureError::FileTooLarge { path: path.to_owned(), size, limit }
        }
        lucent_file::FileError::Read { source, .. } => TextureError::Io { path: path.to_owned(), source },
        lucent_file::FileError::Folder { .. } => TextureError::Io {
            path: path.to_owned(),
            source: std::io::Error::new(std::io::ErrorKind::IsADirectory, "it is a folder, not a file"),
        },
        other => TextureError::Io {
            path: path.to_owned(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, other.to_string()),
        },
    })
}

/// The format from the magic bytes, falling back to the extension so that a
/// damaged `.png` is reported as a corrupt PNG rather than as "not an image".
fn sniff(bytes: &[u8], path: &Path) -> Result<Kind, TextureError> {
    let unsupported = |what: String| TextureError::Unsupported { path: path.to_owned(), what };
    match image::guess_format(bytes) {
        Ok(ImageFormat::Png) => Ok(Kind::Png),
        Ok(ImageFormat::Jpeg) => Ok(Kind::Jpeg),
        Ok(ImageFormat::Hdr) => Ok(Kind::Hdr),
        Ok(other) => Err(unsupported(format!("a {} image", format_name(other)))),
        Err(_) => {
            let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
            match ext.as_deref() {
                Some("png") => Ok(Kind::Png),
                Some("jpg" | "jpeg") => Ok(Kind::Jpeg),
                Some("hdr" | "pic") => Ok(Kind::Hdr),
                Some(ext) => Err(unsupported(format!("not a PNG, JPEG or HDR image (its extension is .{ext})"))),
                None => Err(unsupported("not a PNG, JPEG or HDR image".to_owned())),
            }
        }
    }
}

fn format_name(f: ImageFormat) -> String {
    match f {
        ImageFormat::Tiff => "TIFF".to_owned(),
        ImageFormat::OpenExr => "OpenEXR".to_owned(),
        ImageFormat::WebP => "WebP".to_owned(),
        ImageFormat::Pnm => "PNM".to_owned(),
        ImageFormat::Qoi => "QOI".to_owned(),
        ImageFormat::Dds => "DDS".to_owned(),
        ImageFormat::Avif => "AVIF".to_owned(),
        ImageFormat::Bmp => "BMP".to_owned(),
        ImageFormat::Gif => "GIF".to_owned(),
        ImageFormat::Ico => "ICO".to_owned(),
        ImageFormat::Tga => "TGA".to_owned(),
        other => format!("{other:?}"),
    }
}

fn decode_as(
    bytes: &[u8],
    kind: Kind,
    path: &Path,
    role: Role,
    limits: &TextureLimits,
) -> Result<Texture2d, TextureError> {
    let name = path.display().to_string();
    // The header alone first: a size over the limits is refused before the
    // decoder allocates anything.
    let reader = || image::ImageReader::with_format(std::io::Cursor::new(bytes), kind.image_format());
    let (w, h) = reader().into_dimensions().map_err(|e| error(e, kind, path))?;
    limits.check(&name, w, h)?;
    let mut decoder = reader();
    decoder.limits(limits.decoder());
    let image = decoder.decode().map_err(|e| error(e, kind, path))?;
    let (w, h) = (image.width(), image.height());
    if w == 0 || h == 0 {
        return Err(TextureError::EmptyImage { name });
    }
    match kind {
        Kind::Hdr => Texture2d::from_rgba_f32(name, w, h, image.to_rgba32f().as_raw(), role),
        Kind::Png | Kind::Jpeg => Texture2d::from_rgba8(name, w, h, image.to_rgba8().into_raw(), role),
    }
}

fn error(e: ImageError, kind: Kind, path: &Path) -> TextureError {
    let path: PathBuf = path.to_owned();
    let corrupt = |what: &str| TextureError::Decode {
        path: path.clone(),
        format: kind.name(),
        reason: format!("{what}; the file is truncated or corrupt, so re-export it"),
    };
    match e {
        ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            corrupt("the data ends before the image does")
        }
        ImageError::Unsupported(u) => TextureError::Unsupported {
            path: path.clone(),
            what: format!("a {} image using something the decoder does not support ({})", kind.name(), tidy(&u)),
        },
        ImageError::Limits(l) => TextureError::Decode {
            path: path.clone(),
            format: kind.name(),
            reason: format!("{}: its header claims more texels than fit in memory; downscale the image", tidy(&l)),
        },
        other => corrupt(&tidy(&other)),
    }
}

/// A decoder's message on one line, without a trailing full stop, so it
/// reads as part of a sentence.
fn tidy(e: &dyn std::fmt::Display) -> String {
    let text = e.to_string().split_whitespace().collect::<Vec<_>>().join(" ");
    text.trim_end_matches('.').to_owned()
}
