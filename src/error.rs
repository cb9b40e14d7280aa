//! The crate's error type.
//!
//! Every failure a user can cause (a malformed file, a non-manifold mesh, a bad
//! argument) is an [`Error`] with enough context to fix the input: the file, the
//! line, the offending simplex. The CLI maps input errors to exit code 2.

use std::fmt;

/// Errors raised by reebcat.
#[derive(Debug)]
pub enum Error {
    /// A file could not be parsed: `file:line: message`.
    Parse { file: String, line: usize, msg: String },
    /// The tetrahedra do not form a combinatorial 3-manifold (possibly with boundary).
    NonManifold { context: String, msg: String },
    /// An argument or value is out of range or inconsistent.
    Input(String),
    /// An operating-system I/O failure on `path`.
    Io { path: String, source: std::io::Error },
    /// A catalogue file is corrupt, truncated or of an unknown version.
    Catalog(String),
    /// An internal invariant failed: a bug in reebcat, never the user's fault.
    Internal(String),
    /// The caller stopped the computation ([`crate::cancel::Cancel`]).
    Cancelled,
}

impl Error {
    /// Process exit code for this error: 2 for anything caused by input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Parse { .. }
            | Error::NonManifold { .. }
            | Error::Input(_)
            | Error::Io { .. }
            | Error::Catalog(_) => 2,
            Error::Internal(_) => 1,
            // As a shell reports a process ended by SIGINT.
            Error::Cancelled => 130,
        }
    }

    /// Shorthand for a parse error.
    pub fn parse(file: impl Into<String>, line: usize, msg: impl Into<String>) -> Self {
        Error::Parse { file: file.into(), line, msg: msg.into() }
    }

    /// Shorthand for an I/O error on `path`.
    pub fn io(path: impl AsRef<std::path::Path>, source: std::io::Error) -> Self {
        Error::Io { path: path.as_ref().display().to_string(), source }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse { file, line, msg } => write!(f, "{file}:{line}: {msg}"),
            Error::NonManifold { context, msg } => write!(f, "{context}: not a 3-manifold: {msg}"),
            Error::Input(msg) => write!(f, "{msg}"),
            Error::Io { path, source } => write!(f, "{path}: {source}"),
            Error::Catalog(msg) => write!(f, "catalogue: {msg}"),
            Error::Internal(msg) => write!(f, "internal error (a bug in reebcat): {msg}"),
            Error::Cancelled => write!(f, "interrupted"),
        }
    }
}

/// A copy of the error: an I/O error keeps its kind and message (the OS error
/// itself cannot be copied). The catalogue index hands the error of a part that
/// failed to open to every query of it (`catalog::lookup`).
impl Clone for Error {
    fn clone(&self) -> Error {
        match self {
            Error::Parse { file, line, msg } => Error::Parse { file: file.clone(), line: *line, msg: msg.clone() },
            Error::NonManifold { context, msg } => Error::NonManifold { context: context.clone(), msg: msg.clone() },
            Error::Input(m) => Error::Input(m.clone()),
            Error::Io { path, source } => {
                Error::Io { path: path.clone(), source: std::io::Error::new(source.kind(), source.to_string()) }
            }
            Error::Catalog(m) => Error::Catalog(m.clone()),
            Error::Internal(m) => Error::Internal(m.clone()),
            Error::Cancelled => Error::Cancelled,
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;
