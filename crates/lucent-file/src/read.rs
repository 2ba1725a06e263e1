use crate::FileError;
use std::io::Read;
use std::path::Path;

/// Reads the whole of `path`, once, refusing more than `limit` bytes.
///
/// A regular file's size is checked before a byte is read (a 1 GB file
/// given as a texture is refused at once, not after reading it); a pipe or
/// a device, whose size is unknown, is read through a bound of `limit + 1`
/// bytes, so `/dev/zero` ends as an error and `/dev/stdin` works.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, FileError> {
    let fail = |source| FileError::Read { path: path.to_path_buf(), source };
    let file = std::fs::File::open(path).map_err(fail)?;
    let meta = file.metadata().map_err(fail)?;
    if meta.is_dir() {
        return Err(FileError::Folder { path: path.to_path_buf() });
    }
    let too_large = |size| FileError::TooLarge { path: path.to_path_buf(), size, limit };
    if meta.is_file() && meta.len() > limit {
        return Err(too_large(meta.len()));
    }
    let mut bytes = Vec::new();
    if meta.is_file() {
        // Sized by the file, already known to be within the bound.
        bytes.try_reserve_exact(meta.len() as usize).map_err(|e| fail(std::io::Error::other(e)))?;
    }
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes).map_err(fail)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}
