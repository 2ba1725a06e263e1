use std::path::{Path, PathBuf};

/// A fresh folder for one test's (or one run's) files under the system's
/// temporary folder, named by the process and a label so that parallel
/// tests and parallel runs never share one; removed with what it holds
/// when dropped, so a passing test leaves nothing behind.
pub struct Scratch(PathBuf);

impl Scratch {
    /// `TMP/PREFIX-PID-LABEL`, emptied if it was there.
    pub fn new(prefix: &str, label: &str) -> std::io::Result<Self> {
        let dir = std::env::temp_dir().join(format!("{prefix}-{}-{label}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir)?;
        Ok(Self(dir))
    }
}

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
