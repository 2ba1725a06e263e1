//! The window's watch on WGSL files: the ones the demo's pipelines were
//! assembled from, and the user's `--shader` file. A poll every few
//! hundred milliseconds compares modification times, which is all a
//! handful of files needs (no file-system notification crate).

use lucent_gpu::live::LiveShaders;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// How often the files are looked at.
pub(super) const POLL: Duration = Duration::from_millis(300);

/// A file that changed since the last look.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) enum Changed {
    /// One of lucent's WGSL files, by its build-time path.
    Source(String),
    /// The `--shader` file.
    User(PathBuf),
}

/// The files watched and what they were last seen as.
pub(super) struct Watch {
    user: Option<PathBuf>,
    seen: HashMap<PathBuf, Option<SystemTime>>,
    pub next: Instant,
}

impl Watch {
    /// How many files are watched, and how many of them exist where they
    /// are looked for (a binary moved from its source tree watches none).
    pub(super) fn watched(&self) -> (usize, usize) {
        (self.seen.len(), self.seen.values().filter(|t| t.is_some()).count())
    }
}

/// Where build-time path `path` of one of lucent's WGSL files is read:
/// itself, or under `LUCENT_WGSL_ROOT` (a copy of the source tree, as the
/// window tests edit) at the same place relative to the workspace.
pub(super) fn source_path(path: &str) -> PathBuf {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap_or(Path::new("/"));
    match (std::env::var_os("LUCENT_WGSL_ROOT"), Path::new(path).strip_prefix(workspace)) {
        (Some(root), Ok(relative)) => Path::new(&root).join(relative),
        _ => PathBuf::from(path),
    }
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

impl Watch {
    /// A watch on the `--shader` file, if any, and on the demo's files as
    /// its pipelines are compiled.
    pub(super) fn new(user: Option<PathBuf>) -> Self {
        let mut seen = HashMap::new();
        if let Some(u) = &user {
            seen.insert(u.clone(), modified(u));
        }
        Self { user, seen, next: Instant::now() + POLL }
    }

    /// The files that changed since the last poll. A file seen for the
    /// first time (a pipeline newly compiled from it) is noted, not reported.
    pub(super) fn poll(&mut self, live: &LiveShaders) -> Vec<Changed> {
        self.next = Instant::now() + POLL;
        let mut changed = Vec::new();
        let sources = live.files_used().into_iter().map(|f| (source_path(f.path), Changed::Source(f.path.into())));
        let user = self.user.clone().map(|u| (u.clone(), Changed::User(u)));
        for (path, change) in sources.chain(user) {
            let now = modified(&path);
            match self.seen.insert(path, now) {
                Some(before) if before != now => changed.push(change),
                _ => {}
            }
        }
        changed
    }
}

/// A WGSL file's text (see [`crate::output::read_wgsl`]).
pub(super) fn read(path: &Path) -> Result<String, String> {
    crate::output::read_wgsl(path)
}
