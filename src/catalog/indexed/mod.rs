//! The index of a split catalogue (docs/CATALOG.md, "Index"): derived from the
//! published shards, so that an entry is found by id, by canonical signature and
//! by site without parsing the rest of the catalogue.
//!
//! `DIR/index/` beside the manifest holds `index.json` (this module's
//! [`IndexManifest`]: the SHA-256 of the manifest it was built from, and per
//! shard its table file with size and head hash) and one table file per shard
//! ([`format`]): the shard's entries as deflate-compressed blocks of records and
//! two sorted key tables, by id and by signature text, each key the first 64 bits
//! of the SHA-256 of the text. A lookup reads the index manifest, one table's
//! head, a key page and a block — a few hundred kilobytes — whatever the size of
//! the catalogue.
//!
//! The layout is that of a sorted string table (LevelDB's table files: sorted
//! keys, data blocks, a head describing them, every block checksummed), built
//! from what the crate already uses: SHA-256 (sha2) in place of CRC32, as
//! everywhere in the catalogue, and deflate (flate2), as the shards. No new
//! dependency: an embedded database (SQLite) would bring a C library and its own
//! file format without per-page hashes; memory-mapping would need `unsafe` and
//! would still need the checks below.
//!
//! Trust: the index is believed only as far as it is checked. Opening it checks
//! the index manifest against the catalogue's manifest (a stale index — the
//! manifest or a shard changed since — is refused) and each table's size and
//! head hash; reading a page or block checks its hash, and every record read is
//! re-derived as a shard's entries are (well-formed signature, id, class,
//! Jacobi type, sheets, `equivalent_to` and name from the signature, of the
//! shard's kind and degree) and must carry the key it was found by. The build
//! ([`build`]) runs every check of a full load, the whole catalogue's content
//! hash included; [`check`] rebuilds and compares byte for byte.

pub mod format;
mod table;
mod write;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

pub use table::Table;
pub use write::{build, check, install, split};

use super::shards::{self, Opened, Shard};
use crate::error::{Error, Result};

/// The index's folder inside a split catalogue's folder.
pub use super::shards::INDEX_DIR;
/// The index manifest's file name inside [`INDEX_DIR`].
pub const INDEX_MANIFEST: &str = "index.json";
/// The `format` of an index manifest.
pub const INDEX_FORMAT: &str = "reebcat catalogue index";
/// The layout version this build writes and reads ([`format::MAGIC`]'s last byte).
pub const INDEX_VERSION: u32 = 1;
/// An index manifest longer than this is refused (the published one is 10 KB).
const MAX_INDEX_MANIFEST_BYTES: u64 = 16 << 20;

/// `index/index.json`: what the index was built from, and its table files.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct IndexManifest {
    pub format: String,
    pub version: u32,
    /// SHA-256 of the bytes of the catalogue's `manifest.json` it was built from.
    pub manifest_sha256: String,
    /// The catalogue's content hash, which the build checked.
    pub content_sha256: String,
    /// One table per shard, in the manifest's order.
    pub tables: Vec<TableRecord>,
}

/// One table file of the index.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TableRecord {
    /// The shard it indexes, with the shard's SHA-256 and entry count.
    pub shard: String,
    pub shard_sha256: String,
    pub entries: u64,
    /// The table file's name inside [`INDEX_DIR`], size and the SHA-256 of its head.
    pub file: String,
    pub bytes: u64,
    pub head_sha256: String,
}

/// The remedy every index error names.
pub fn rebuild_hint(dir: &Path) -> String {
    let dir = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    format!("rebuild it with `reebcat catalog index {}`", dir.display())
}

/// The index of the split catalogue `opened`, checked against its manifest; `None`
/// when it has no index folder. A folder without its index manifest, an index
/// manifest of another format or version, or one built from another manifest or
/// other shards (stale) is refused, naming the remedy.
pub fn open(opened: &Opened) -> Result<Option<IndexManifest>> {
    let dir = &opened.dir;
    let folder = dir.join(INDEX_DIR);
    if std::fs::symlink_metadata(&folder).is_err() {
        return Ok(None);
    }
    let manifest = opened.name();
    let hint = rebuild_hint(dir);
    let rel = format!("{INDEX_DIR}/{INDEX_MANIFEST}");
    let missing = |p: &Path| {
        Error::Catalog(format!("{}: missing, so the index in {} is incomplete; {hint}", p.display(), folder.display()))
    };
    let path = shards::file_inside(dir, &rel, &manifest, "index file", &missing)?;
    let f = shards::open_regular(&path).map_err(|e| Error::io(&path, e))?;
    let meta = f.metadata().map_err(|e| Error::io(&path, e))?;
    let name = path.display().to_string();
    if !meta.is_file() || meta.len() > MAX_INDEX_MANIFEST_BYTES {
        return Err(Error::Catalog(format!("{name}: not a regular file of at most {MAX_INDEX_MANIFEST_BYTES} bytes; {hint}")));
    }
    let mut text = String::new();
    std::io::Read::read_to_string(&mut std::io::Read::take(f, MAX_INDEX_MANIFEST_BYTES), &mut text)
        .map_err(|e| Error::io(&path, e))?;
    let im: IndexManifest = serde_json::from_str(&text)
        .map_err(|e| Error::Catalog(format!("{name}: not an index manifest (line {}): {e}; {hint}", e.line())))?;
    if im.format != INDEX_FORMAT || im.version != INDEX_VERSION {
        return Err(Error::Catalog(format!(
            "{name}: format '{}' version {} is not '{INDEX_FORMAT}' version {INDEX_VERSION} (written by another reebcat); {hint}",
            im.format, im.version
        )));
    }
    let m = &opened.manifest;
    if im.manifest_sha256 != opened.sha256 || im.content_sha256 != m.content_sha256 {
        return Err(Error::Catalog(format!(
            "{name}: stale: built from a manifest with SHA-256 {}, but {manifest} has {} (the catalogue changed since the index was built); {hint}",
            im.manifest_sha256, opened.sha256
        )));
    }
    if im.tables.len() != m.shards.len() {
        return Err(Error::Catalog(format!(
            "{name}: {} tables for the manifest's {} shards; {hint}",
            im.tables.len(),
            m.shards.len()
        )));
    }
    for (t, s) in im.tables.iter().zip(&m.shards) {
        if t.shard != s.file || t.shard_sha256 != s.sha256 || t.entries != s.entries {
            return Err(Error::Catalog(format!(
                "{name}: stale: its table {} indexes {} ({} entries, SHA-256 {}), but the manifest lists {} ({} entries, SHA-256 {}); {hint}",
                t.file, t.shard, t.entries, t.shard_sha256, s.file, s.entries, s.sha256
            )));
        }
    }
    Ok(Some(im))
}

/// The table file name of a shard: its file name without `.json.gz`, `/` as `-`,
/// and `.idx`.
pub fn table_file(s: &Shard) -> String {
    format!("{}.idx", s.file.strip_suffix(".json.gz").unwrap_or(&s.file).replace('/', "-"))
}

/// The index folder of the split catalogue in `dir`.
pub fn folder(dir: &Path) -> PathBuf {
    dir.join(INDEX_DIR)
}
