//! The catalogue: one entry per class of local Reeb space neighbourhood, with
//! counting certificates (THEORY §5, §6). Schema: docs/CATALOG.md.
//!
//! * [`model`]: the file's data types (schema version 2).
//! * [`legacy`]: schema-1 files (before the singular mark): loading and the id map.
//! * [`build`]: entries from the enumeration's tallies: ids, names, sorting.
//! * [`json`]: the JSON form with its SHA-256 content hash; loading checks both.
//! * [`codec`]: the binary form (bincode 2), the only place bincode is named.
//! * [`shards`]: the split form: a manifest and gzip'd shards per kind and degree.
//! * [`indexed`]: the index of the split form: per shard its entries by id and
//!   by signature, read without parsing the rest.
//! * [`summary`]: the summary table (classes per kind and site).
//! * [`locate`]: where the default catalogue is.
//! * [`partition`]: what each part of a split run owns; merge checks its parts by it.
//! * [`simplify`]: removing a sheet, and the transitions table (THEORY §5).
//! * [`lookup`]: the catalogue index answering "which entry is this?", the one
//!   front door of every reader.
//! * [`verify`]: re-runs the enumeration and rechecks a file's certificates.
//! * [`certfiles`]: the certificate data files of `proofs/certificates/`.
//! * [`draw`]: SVG pictures of entries; [`html`]: the browsable catalogue site;
//!   [`show`]: one entry as text, its sheets by name.

pub mod build;
pub mod certfiles;
pub mod codec;
pub mod draw;
pub mod html;
pub mod indexed;
pub mod json;
pub mod legacy;
pub mod locate;
pub mod lookup;
pub mod model;
pub mod partition;
pub mod shards;
pub mod show;
pub mod simplify;
pub mod summary;
pub mod verify;

pub use model::*;

use std::path::Path;

use crate::error::{Error, Result};
use json::Loaded;

/// Loads a current-schema catalogue file (JSON, or the binary form when it
/// starts with the codec's magic); a schema-1 file is refused with
/// [`json::predates_mark`].
pub fn load(path: &Path) -> Result<Catalogue> {
    load_any(path)?.current(&path.display().to_string())
}

/// Loads a catalogue file of any schema this build reads.
pub fn load_any(path: &Path) -> Result<Loaded> {
    if path.is_dir() {
        return Ok(Loaded::Current(shards::load(path, &|_, _| true)?.0));
    }
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    if shards::is_manifest(&bytes) {
        return Ok(Loaded::Current(shards::load(path, &|_, _| true)?.0));
    }
    let name = path.display().to_string();
    if codec::is_binary(&bytes) {
        return codec::decode_any(&bytes, &name);
    }
    let text =
        String::from_utf8(bytes).map_err(|_| Error::Catalog(format!("{name}: not UTF-8 text")))?;
    json::from_json_any(&text, &name)
}

