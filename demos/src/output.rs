//! Files the demos write, written so that a failure never passes for
//! success and never leaves half a file under the name asked for.

use crate::DemoError;
use std::io::Write;
use std::path::Path;

/// Writes `path` through lucent-file (a temporary file in the same folder,
/// flushed, synced and renamed over `path`): any error on the way (a full
/// disk, a file-size limit) names `path`, and whatever `path` held stays.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), DemoError> {
    lucent_file::write_atomically(path, write).map_err(|e| written(path, e))
}

/// An 8-bit image as PNG, the same way.
pub(crate) fn write_png(path: &Path, image: &image::RgbaImage) -> Result<(), DemoError> {
    lucent_eval::write_png(path, image).map_err(|e| written(path, e))
}

/// The largest WGSL file read: lucent's largest is a few kilobytes, and
/// anything far larger is not a shader.
const WGSL_BYTES: u64 = 1 << 20;

/// A WGSL file's text, read once with a bound on its size (a pipe, or
/// `/dev/zero` given by mistake, is cut there instead of filling memory).
pub(crate) fn read_wgsl(path: &Path) -> Result<String, String> {
    let bytes = lucent_file::read_bounded(path, WGSL_BYTES).map_err(|e| match e {
        lucent_file::FileError::TooLarge { .. } => {
            format!("{}: too large for a WGSL file (at most {WGSL_BYTES} bytes)", path.display())
        }
        other => other.to_string(),
    })?;
    String::from_utf8(bytes).map_err(|e| format!("{}: it is not UTF-8 text ({e}); WGSL files are", path.display()))
}

fn written(path: &Path, e: lucent_file::FileError) -> DemoError {
    let reason = match e {
        lucent_file::FileError::Write { source, .. } => format!(
            "{source}; nothing was written under that name (an old file there is as it was): free some space, raise the file-size limit or choose another folder"
        ),
        other => other.to_string(),
    };
    DemoError::Output { path: path.display().to_string(), reason }
}

#[cfg(test)]
mod tests {
    use super::write_atomically;

    /// A write that fails half way leaves the old file whole and no
    /// temporary file behind.
    #[test]
    fn a_failed_write_keeps_the_old_file() {
        let dir = std::env::temp_dir().join(format!("lucent-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.png");
        std::fs::write(&path, b"the good image").unwrap();
        let e = write_atomically(&path, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("a.png") && e.to_string().contains("disk full"), "{e}");
        assert_eq!(std::fs::read(&path).unwrap(), b"the good image");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "the temporary file was removed");
        write_atomically(&path, |w| std::io::Write::write_all(w, b"new")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
