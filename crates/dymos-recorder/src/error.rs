//! Errors of the recorder: each names the file and what to do about it.

/// What can go wrong writing or reading a case file. Every message names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecorderError {
    /// The file could not be opened or created.
    #[error(
        "case file {path}: cannot open it: {source} (check that the path exists and is readable/writable)"
    )]
    Open {
        /// The file.
        path: String,
        /// SQLite's error.
        source: rusqlite::Error,
    },
    /// The file is not an SQLite database, or not one this recorder wrote.
    #[error(
        "case file {path}: not a dymos-rs case recording ({reason}); write one with `dymos run <problem> --record {path}`"
    )]
    NotARecording {
        /// The file.
        path: String,
        /// What is missing or wrong.
        reason: String,
    },
    /// A directory was given where the recording file is needed.
    #[error(
        "case file {path}: is a directory, not a dymos-rs case recording; give the recording file itself, the FILE of `--record FILE`"
    )]
    IsADirectory {
        /// The directory.
        path: String,
    },
    /// The recording has a schema version this build does not read.
    #[error(
        "case file {path}: recording schema version {found}, but this build reads versions 1 to {supported}; re-record it with this dymos-rs"
    )]
    UnsupportedVersion {
        /// The file.
        path: String,
        /// The version in the file.
        found: i64,
        /// The newest version this build reads (and the one it writes).
        supported: i64,
    },
    /// The recording is damaged (a value of the wrong shape).
    #[error("case file {path}: damaged recording: {reason}; re-record it")]
    Corrupt {
        /// The file.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// A statement failed.
    #[error("case file {path}: {what} failed: {source}")]
    Sqlite {
        /// The file.
        path: String,
        /// What was being done.
        what: &'static str,
        /// SQLite's error.
        source: rusqlite::Error,
    },
    /// The caller passed something the recorder cannot store.
    #[error("case file {path}: {reason}")]
    Invalid {
        /// The file.
        path: String,
        /// What is wrong with the input.
        reason: String,
    },
}

/// A result of the recorder.
pub type Result<T> = std::result::Result<T, RecorderError>;

/// The mapper of an SQLite error met while doing `what` to the file `path`.
pub(crate) fn sql_err<'a>(
    path: &'a str,
    what: &'static str,
) -> impl FnOnce(rusqlite::Error) -> RecorderError + 'a {
    move |source| RecorderError::Sqlite {
        path: path.to_string(),
        what,
        source,
    }
}
