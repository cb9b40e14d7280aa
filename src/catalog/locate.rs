//! Where the default catalogue is (docs/CATALOG.md, "Finding the catalogue"):
//! what every reader opens without `--catalog` (Python: `Catalog.load()`
//! without a path) — the complete published catalogue, the split form with every
//! kind of the boundary.
//!
//! In order: `$REEBCAT_CATALOG` (a file, or a split catalogue's folder; set but
//! missing is an error), the user's data folder
//! (`$XDG_DATA_HOME/reebcat/catalogue`, else `~/.local/share/reebcat/catalogue`;
//! `%APPDATA%\reebcat\catalogue` on Windows), `catalog/v2/split` under the
//! working directory, `share/reebcat/catalogue` of the installation prefix
//! (beside the executable's `bin`), `catalog/v2/split` under every ancestor of the
//! executable's folder (a build tree's `target/release`), and last the source
//! tree the binary was compiled from (`CARGO_MANIFEST_DIR`, so a binary of
//! `cargo install --path .` finds the clone it was built from). The error names
//! every place looked at and how to get the catalogue.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// The environment variable naming the default catalogue.
pub const CATALOG_ENV: &str = "REEBCAT_CATALOG";

/// The published catalogue's folder inside a source tree.
pub const PUBLISHED: &str = "catalog/v2/split";

/// The catalogue's folder inside a data folder (the user's, or an installation's `share`).
pub const DATA_FOLDER: &str = "reebcat/catalogue";

/// The user's data folder (`$XDG_DATA_HOME`, else `~/.local/share`; `%APPDATA%`
/// on Windows), if the environment names one.
pub fn user_data_dir() -> Option<PathBuf> {
    let absolute = |v: std::ffi::OsString| Some(PathBuf::from(v)).filter(|p| p.is_absolute());
    if cfg!(windows) {
        return std::env::var_os("APPDATA").and_then(absolute);
    }
    std::env::var_os("XDG_DATA_HOME")
        .and_then(absolute)
        .or_else(|| std::env::var_os("HOME").and_then(absolute).map(|h| h.join(".local/share")))
}

/// Where the default catalogue is looked for after `$REEBCAT_CATALOG`, in order.
pub fn candidates() -> Vec<PathBuf> {
    let mut v = Vec::new();
    v.extend(user_data_dir().map(|d| d.join(DATA_FOLDER)));
    // Absolute, so that what a reader reports as its catalogue names one folder
    // whatever the working directory later is.
    v.push(std::env::current_dir().map(|d| d.join(PUBLISHED)).unwrap_or_else(|_| PathBuf::from(PUBLISHED)));
    if let Ok(exe) = std::env::current_exe() {
        if let Some(bin) = exe.parent() {
            v.extend(bin.parent().map(|prefix| prefix.join("share").join(DATA_FOLDER)));
            v.extend(bin.ancestors().map(|dir| dir.join(PUBLISHED)));
        }
    }
    v.push(Path::new(env!("CARGO_MANIFEST_DIR")).join(PUBLISHED));
    let mut seen = std::collections::HashSet::new();
    v.retain(|p| seen.insert(p.clone()));
    v
}

/// Whether `path` holds a catalogue: a file, or a folder with a manifest.
pub fn holds_catalogue(path: &Path) -> bool {
    path.is_file() || path.join("manifest.json").is_file()
}

/// How to get the published catalogue (every "not found" error ends with it).
pub fn how_to_get() -> String {
    let data = user_data_dir()
        .map(|d| d.join(DATA_FOLDER).display().to_string())
        .unwrap_or_else(|| format!("$XDG_DATA_HOME/{DATA_FOLDER}"));
    format!(
        "the catalogue is not part of the reebcat package: it is the folder {PUBLISHED} of the reebcat repository. \
         Get it by cloning the repository (a binary run in the clone, or built or installed from it, finds it), \
         then `reebcat catalog install CLONE/{PUBLISHED}` copies it, checked and indexed, to {data}, where every \
         reebcat finds it; or set {CATALOG_ENV} or give --catalog to name a catalogue; or build it from nothing \
         with `reebcat enumerate` (scripts/regenerate-catalog and scripts/regenerate-degree-9 in the repository). \
         docs/CATALOG.md, \"Finding the catalogue\", has the details"
    )
}

/// The catalogue to read: `explicit` (a `--catalog` flag), else
/// `$REEBCAT_CATALOG`, else the first of [`candidates`] holding one; the error
/// lists every place looked at and [`how_to_get`] the catalogue.
pub fn find(explicit: Option<&Path>) -> Result<PathBuf> {
    if let Some(p) = explicit {
        return Ok(p.to_path_buf());
    }
    let tried = candidates();
    let list = || tried.iter().map(|c| c.display().to_string()).collect::<Vec<_>>().join(", ");
    if let Some(v) = std::env::var_os(CATALOG_ENV) {
        let p = PathBuf::from(v);
        // As `--catalog`: a file, or the folder of the split form (issue 27, item 15).
        if p.is_file() || p.is_dir() {
            return Ok(p);
        }
        return Err(Error::Input(format!(
            "no catalogue: {CATALOG_ENV}={} is neither a file nor a split catalogue's folder (give --catalog PATH, or unset {CATALOG_ENV} to search {})",
            p.display(),
            list()
        )));
    }
    tried.iter().find(|p| holds_catalogue(p)).cloned().ok_or_else(|| {
        Error::Input(format!("no catalogue found; looked at {CATALOG_ENV} (unset), {}; {}", list(), how_to_get()))
    })
}
