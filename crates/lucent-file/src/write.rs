use crate::FileError;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

/// Writes `path` with what `fill` writes, atomically where the target is a
/// file: through a temporary file in the same folder that is flushed, synced
/// and renamed over `path`. On any error the temporary file is removed and
/// `path` keeps what it held.
///
/// A symbolic link is followed (the file it points to is replaced, the link
/// stays). A target that exists and is not a regular file (`/dev/stdout`, a
/// pipe, a device) cannot be replaced by a rename: it is written in place,
/// and its errors (`/dev/full`'s ENOSPC) are still returned.
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), FileError> {
    let fail = |source| FileError::Write { path: path.to_path_buf(), source };
    let target = resolve(path).map_err(fail)?;
    if let Ok(meta) = std::fs::metadata(&target) {
        if meta.is_dir() {
            return Err(FileError::Folder { path: path.to_path_buf() });
        }
        if !meta.is_file() {
            let file = OpenOptions::new().write(true).open(&target).map_err(fail)?;
            return fill_and_flush(file, fill).map(drop).map_err(fail);
        }
    }
    let temp = temporary_beside(&target);
    let result = (|| {
        let file = OpenOptions::new().write(true).create_new(true).open(&temp)?;
        let file = fill_and_flush(file, fill)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&temp, &target)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result.map_err(fail)
}

fn fill_and_flush(file: File, fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> std::io::Result<File> {
    let mut out = BufWriter::new(file);
    fill(&mut out)?;
    // `into_inner` flushes; its error is the disk's answer to the last bytes.
    out.into_inner().map_err(|e| e.into_error())
}

/// The file a path names, through any symbolic links (a dangling link
/// names the file it would create).
fn resolve(path: &Path) -> std::io::Result<PathBuf> {
    let mut target = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&target) {
            Ok(meta) if meta.file_type().is_symlink() => {
                let link = std::fs::read_link(&target)?;
                target = match target.parent() {
                    Some(folder) => folder.join(link),
                    None => link,
                };
            }
            _ => return Ok(target),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// How a temporary file's name ends, so that a stray one is recognised.
pub(crate) const TEMPORARY: &str = ".lucent-tmp";

/// `.NAME.PID.K.lucent-tmp` in the target's folder: the same file system,
/// so the rename is atomic; hidden, and named so a stray one is recognised.
fn temporary_beside(target: &Path) -> PathBuf {
    static NEXT: AtomicU32 = AtomicU32::new(0);
    let folder = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
    // A target named near the 255-byte limit still gets a temporary file.
    let mut end = name.len().min(160);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    name.truncate(end);
    let k = NEXT.fetch_add(1, Ordering::Relaxed);
    folder.join(format!(".{name}.{}.{k}{TEMPORARY}", std::process::id()))
}
