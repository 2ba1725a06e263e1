//! Files the demos write, written so that a failure never passes for
//! success and never leaves half a file under the name asked for.

use crate::DemoError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Writes `path` through a temporary file in the same folder: `write`
/// fills it, then it is flushed, synced and renamed over `path`. Any error
/// on the way (a full disk, a file-size limit) is returned naming `path`,
/// the temporary file is removed and whatever `path` held stays as it was.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>,
) -> Result<(), DemoError> {
    let fail = |e: std::io::Error| DemoError::Output { path: path.display().to_string(), reason: e.to_string() };
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
    let temp = folder.join(format!(".{name}.{}.lucent-tmp", std::process::id()));
    let result = (|| {
        let file = File::create(&temp)?;
        let mut out = BufWriter::new(file);
        write(&mut out)?;
        out.flush()?;
        let file = out.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        std::fs::rename(&temp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result.map_err(fail)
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
            use std::io::Write;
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
