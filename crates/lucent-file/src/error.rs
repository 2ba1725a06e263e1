use std::path::PathBuf;

/// What went wrong with a file, naming it and saying what to do.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// Writing failed on the way; whatever the file held before is intact.
    #[error(
        "cannot write {path}: {source}; nothing was written under that name (an old file there is as it was): free some space, raise the file-size limit or choose another folder"
    )]
    Write {
        /// The file asked for.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// Reading failed.
    #[error("cannot read {path}: {source}; give a file that exists and can be read")]
    Read {
        /// The file given.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The file is larger than anything of its kind lucent takes.
    #[error("{path} is {size} bytes, more than the {limit} bytes lucent reads for it; give a smaller file")]
    TooLarge {
        /// The file given.
        path: PathBuf,
        /// Its size, or the bytes read before the bound was passed.
        size: u64,
        /// The bound.
        limit: u64,
    },
    /// A folder where a file was expected.
    #[error("{path} is a folder; give a file")]
    Folder {
        /// The path given.
        path: PathBuf,
    },
    /// Standard output could not be written.
    #[error("cannot write to standard output: {source}; send it to a file or a pipe that takes it")]
    Stdout {
        /// The operating system's error.
        source: std::io::Error,
    },
}
