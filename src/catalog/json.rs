//! The JSON form of the catalogue and its content hash.
//!
//! `content_sha256` is the SHA-256 of the compact JSON of the catalogue with that
//! field set to the empty string. Loading checks, in order: well-formed JSON (a
//! truncated file fails here), the schema version, the structure, the hash, then
//! [`check_structure`] (well-formed signature graphs, unique ids).

use std::path::Path;

use sha2::{Digest, Sha256};

use super::model::{Catalogue, SCHEMA_VERSION};
use crate::error::{Error, Result};

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let d = Sha256::digest(bytes);
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// The content hash of `cat` (ignoring its current `content_sha256`).
pub fn content_hash(cat: &Catalogue) -> String {
    let mut c = cat.clone();
    c.content_sha256 = String::new();
    let bytes = serde_json::to_vec(&c).expect("catalogue serialises");
    sha256_hex(&bytes)
}

/// Sets `content_sha256`.
pub fn seal(cat: &mut Catalogue) {
    cat.content_sha256 = content_hash(cat);
}

/// Pretty, stable JSON text (entries are already sorted; keys are in struct order).
pub fn to_json(cat: &Catalogue) -> String {
    let mut s = serde_json::to_string_pretty(cat).expect("catalogue serialises");
    s.push('\n');
    s
}

/// Parses and checks a catalogue from JSON text; `name` labels errors.
pub fn from_json(text: &str, name: &str) -> Result<Catalogue> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| {
        let what = if e.is_eof() { "truncated" } else { "malformed" };
        Error::Catalog(format!(
            "{name}: {what} JSON at line {} column {}: {e}",
            e.line(),
            e.column()
        ))
    })?;
    match value.get("schema_version").and_then(|v| v.as_u64()) {
        Some(v) if v == SCHEMA_VERSION as u64 => {}
        Some(v) => {
            return Err(Error::Catalog(format!(
                "{name}: schema version {v} is not supported (this reebcat reads version {SCHEMA_VERSION})"
            )))
        }
        None => return Err(Error::Catalog(format!("{name}: no schema_version: not a reebcat catalogue"))),
    }
    let cat: Catalogue = serde_json::from_value(value).map_err(|e| {
        Error::Catalog(format!(
            "{name}: does not match schema {SCHEMA_VERSION}: {e}"
        ))
    })?;
    let h = content_hash(&cat);
    if h != cat.content_sha256 {
        return Err(Error::Catalog(format!(
            "{name}: content hash mismatch (file says {}, content is {h}): the file was modified or corrupted",
            cat.content_sha256
        )));
    }
    check_structure(&cat, name)?;
    Ok(cat)
}

/// Checks what the types cannot: every entry's signature graph is well formed
/// (partners in range, so later code may index by them), its text is its graph's,
/// and ids are unique. A file with a valid hash can still have been written by a
/// different program, so this runs on every load. Complexity: O(file size).
pub fn check_structure(cat: &Catalogue, name: &str) -> Result<()> {
    let mut ids = std::collections::HashSet::new();
    for (i, e) in cat.entries.iter().enumerate() {
        let bad = |m: String| Error::Catalog(format!("{name}: entry {i} ({}): {m}", e.id));
        e.signature
            .graph
            .validate()
            .map_err(|m| bad(format!("invalid signature graph: {m}")))?;
        if e.signature.graph.to_text() != e.signature.text {
            return Err(bad("signature text and graph disagree".into()));
        }
        if !ids.insert(e.id.as_str()) {
            return Err(bad("duplicate id".into()));
        }
    }
    Ok(())
}

/// Loads a catalogue file (JSON, or the binary form when it starts with the codec's magic).
pub fn load(path: &Path) -> Result<Catalogue> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let name = path.display().to_string();
    if super::codec::is_binary(&bytes) {
        return super::codec::decode(&bytes, &name);
    }
    let text =
        String::from_utf8(bytes).map_err(|_| Error::Catalog(format!("{name}: not UTF-8 text")))?;
    from_json(&text, &name)
}

/// Writes the JSON form atomically.
pub fn save(path: &Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, to_json(cat).as_bytes())
}
